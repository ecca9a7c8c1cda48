//! The configuration-space map (Fig. 8) drawn by the GPU's fragment shader agrees with the
//! model's CPU collision test on a 256 × 256 grid of shoulder × elbow postures: on at least
//! 99.9 % of the cells, and the rest only at the edge of an obstacle region.
#![cfg(not(target_arch = "wasm32"))]

use reach::model::obstacle::Collider;
use reach::model::{Posture, Scenario, Task};
use reach::render::cspace::{BLOCKED, FREE, Slice, SpaceMap};
use reach::render::offscreen::{FORMAT, headless_device, render_with};

const N: u32 = 256;

fn scenario(name: &str) -> Scenario {
    let path = format!(
        "{}/scenarios/figures/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    Scenario::from_json(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// The CPU's answer for every cell: whether the posture at its centre collides.
fn cpu_map(task: &Task, hip: f64) -> Vec<bool> {
    let collider = Collider::new(&task.obstacles, task.avoidance.limb_thickness);
    let [_, shoulder, elbow] = task.body.limits();
    let mut map = Vec::with_capacity((N * N) as usize);
    for row in 0..N {
        for column in 0..N {
            let u = (f64::from(column) + 0.5) / f64::from(N);
            let v = 1.0 - (f64::from(row) + 0.5) / f64::from(N);
            let posture = Posture([
                hip,
                shoulder[0] + u * (shoulder[1] - shoulder[0]),
                elbow[0] + v * (elbow[1] - elbow[0]),
            ]);
            let limbs = Collider::segments(&task.body, &task.body.joints(&posture), &task.contact);
            map.push(collider.hit(&limbs).is_some());
        }
    }
    map
}

fn compare(task: &Task, hip: f64) -> (usize, usize, usize) {
    let (device, queue, _) = headless_device().unwrap_or_else(|e| panic!("{e}"));
    let map = SpaceMap::new(&device, FORMAT);
    let slice = Slice {
        body: &task.body,
        contact: task.contact,
        hip_angle: hip,
        obstacles: &task.obstacles,
        limb_thickness: task.avoidance.limb_thickness,
    };
    let image = render_with(&device, &queue, [N, N], |target| {
        map.draw(&device, &queue, target, [N, N], [0, 0, N, N], &slice)
    })
    .unwrap();
    let cpu = cpu_map(task, hip);
    let close = |found: [u8; 4], wanted: reach::render::Color| {
        found
            .iter()
            .zip(wanted.0)
            .take(3)
            .all(|(&f, w)| f.abs_diff(w) <= 2)
    };
    let (mut agree, mut blocked, mut off_edge) = (0, 0, 0);
    for row in 0..N {
        for column in 0..N {
            let i = (row * N + column) as usize;
            let pixel = image.pixel(column, row);
            let gpu = if close(pixel, BLOCKED) {
                true
            } else {
                assert!(
                    close(pixel, FREE),
                    "cell ({column}, {row}) is neither colour: {pixel:?}"
                );
                false
            };
            blocked += usize::from(cpu[i]);
            if gpu == cpu[i] {
                agree += 1;
                continue;
            }
            let neighbours =
                [(-1i32, 0i32), (1, 0), (0, -1), (0, 1)]
                    .iter()
                    .filter_map(|(dx, dy)| {
                        let (c, r) = (column as i32 + dx, row as i32 + dy);
                        ((0..N as i32).contains(&c) && (0..N as i32).contains(&r))
                            .then(|| cpu[(r as u32 * N + c as u32) as usize])
                    });
            if !neighbours.into_iter().any(|n| n != cpu[i]) {
                off_edge += 1;
            }
        }
    }
    (agree, blocked, off_edge)
}

#[test]
fn the_gpu_map_agrees_with_the_cpu_collision_test() {
    let mut with_rect = scenario("fig08-configuration-space");
    with_rect
        .obstacles
        .push(reach::model::scenario::ObstacleSpec::Rect(
            reach::model::scenario::RectSpec {
                center: [20.0, 75.0],
                size: [30.0, 8.0],
                angle: 25.0,
            },
        ));
    with_rect.avoidance.limb_thickness = 2.0;
    with_rect.contact.tool = Some(10.0);
    for (scenario, hips) in [
        (scenario("fig08-configuration-space"), [90.0, 60.0]),
        (with_rect, [80.0, 100.0]),
    ] {
        let task = scenario.to_task().unwrap();
        for hip in hips {
            let (agree, blocked, off_edge) = compare(&task, hip);
            let cells = (N * N) as usize;
            assert!(
                blocked > cells / 50 && blocked < cells,
                "hip {hip}°: {blocked} blocked cells: the map must show a region"
            );
            assert!(
                agree as f64 >= 0.999 * cells as f64,
                "hip {hip}°: only {agree} of {cells} cells agree"
            );
            assert_eq!(
                off_edge, 0,
                "hip {hip}°: disagreements away from a region's edge"
            );
        }
    }
}
