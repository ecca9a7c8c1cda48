//! Native offscreen render tests: the figure drawn into a texture (software Vulkan where there is
//! no GPU) has its colours where forward kinematics, worked here independently, puts its
//! segments; the annotations lie where the model puts them.
#![cfg(not(target_arch = "wasm32"))]

use glam::DVec2;
use reach::model::obstacle::distance_to_segment;
use reach::model::{Body, Posture};
use reach::render::annotate;
use reach::render::offscreen::{Image, headless_device, render_image};
use reach::render::reach::{Layers, ReachInput, scene as reach_scene};
use reach::render::{Color, Scene, View, scene};

/// Joint positions for the default body, computed from eq. 1–2 without the library.
fn expected_joints(posture: [f64; 3]) -> [DVec2; 4] {
    let lengths = [50.0, 33.0, 45.0];
    let mut points = [DVec2::ZERO; 4];
    let mut direction = 0.0;
    for k in 0..3 {
        direction += posture[k];
        let rad = f64::to_radians(direction);
        points[k + 1] = points[k] + lengths[k] * DVec2::new(rad.cos(), rad.sin());
    }
    points
}

fn close(found: [u8; 4], wanted: Color) -> bool {
    found.iter().zip(wanted.0).all(|(&f, w)| f.abs_diff(w) <= 2)
}

fn pixel_at(image: &Image, view: &View, world: DVec2) -> [u8; 4] {
    let p = view.to_px(world);
    image.pixel(p.x.floor() as u32, p.y.floor() as u32)
}

/// What the test expects at a world point: the colour of the topmost shape that covers it with
/// room to spare, the background where no shape comes near, or nothing (`None`) on an edge.
fn expected_colour(shapes: &[(DVec2, DVec2, f64, Color)], p: DVec2, edge: f64) -> Option<Color> {
    let mut colour = Some(scene::BACKGROUND);
    for &(a, b, radius, c) in shapes {
        let d = distance_to_segment(p, a, b);
        if d < radius - edge {
            colour = Some(c);
        } else if d <= radius + edge {
            colour = None;
        }
    }
    colour
}

fn check_posture(device: &wgpu::Device, queue: &wgpu::Queue, posture: [f64; 3]) {
    let body = Body::default();
    let drawn = Scene::figure(&body, &Posture(posture));
    let (min, max) = Scene::workspace(&body);
    let view = View::fit(min, max, [480, 360], 8.0);
    let image = render_image(device, queue, &drawn, &view).expect("offscreen render");

    let j = expected_joints(posture);
    let (hip, knee, foot) = (DVec2::ZERO, DVec2::new(45.0, 0.0), DVec2::new(45.0, -45.0));
    let mut shapes = vec![
        (hip, knee, scene::LIMB_RADIUS, scene::SCENERY),
        (knee, foot, scene::LIMB_RADIUS, scene::SCENERY),
    ];
    shapes.extend((0..3).map(|k| (j[k], j[k + 1], scene::LIMB_RADIUS, scene::LIMB)));
    shapes.extend((0..3).map(|k| (j[k], j[k], scene::JOINT_RADIUS, scene::JOINT)));
    shapes.push((j[3], j[3], scene::FINGERTIP_RADIUS, scene::FINGERTIP));
    let edge = 1.5 / view.scale;

    let check = |world: DVec2, what: &str| -> Option<Color> {
        let wanted = expected_colour(&shapes, world, edge)?;
        let found = pixel_at(&image, &view, world);
        assert!(
            close(found, wanted),
            "posture {posture:?}: {what} at {world}: found {found:?}, expected {wanted:?}"
        );
        Some(wanted)
    };

    let mut on_limbs = 0;
    for k in 0..3 {
        for i in 0..=40 {
            let t = f64::from(i) / 40.0;
            if check(j[k].lerp(j[k + 1], t), "segment") == Some(scene::LIMB) {
                on_limbs += 1;
            }
        }
    }
    assert!(
        on_limbs > 40,
        "only {on_limbs} samples showed the limb colour"
    );
    for (k, &joint) in j.iter().enumerate() {
        assert!(check(joint, "joint").is_some(), "joint {k} is on an edge");
    }
    for t in [0.3, 0.6] {
        assert_eq!(check(hip.lerp(knee, t), "thigh"), Some(scene::SCENERY));
        assert_eq!(check(knee.lerp(foot, t), "shank"), Some(scene::SCENERY));
    }

    let mut background = 0;
    for y in (0..image.height).step_by(5) {
        for x in (0..image.width).step_by(5) {
            let world = view.to_world(DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5));
            if check(world, "grid") == Some(scene::BACKGROUND) {
                background += 1;
            }
        }
    }
    assert!(background > 5000, "only {background} background samples");
}

#[test]
fn the_figure_is_drawn_where_forward_kinematics_puts_it() {
    let (device, queue, info) = headless_device().unwrap_or_else(|e| panic!("{e}"));
    eprintln!("rendering on {} ({:?})", info.name, info.backend);
    for posture in [
        [90.0, 180.0, 90.0],
        [60.0, 250.0, 40.0],
        [105.0, 330.0, 120.0],
    ] {
        check_posture(&device, &queue, posture);
    }
}

/// The scene of the default scenario at `posture` with only `layers` drawn, in a 480 × 360
/// view of the work-space, rendered offscreen.
fn render_layers(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    posture: [f64; 3],
    layers: Layers,
) -> (Image, View, reach::model::Task) {
    let json = format!("{{\"start\": {posture:?}}}");
    let task = reach::model::Scenario::from_json(&json)
        .unwrap()
        .to_task()
        .unwrap();
    let outcome = task.plan(false).unwrap();
    let (min, max) = Scene::workspace(&task.body);
    let view = View::fit(min, max, [480, 360], 8.0);
    let input = ReachInput {
        task: &task,
        outcome: &outcome,
        time_ms: 0.0,
        layers,
        view: &view,
        weights: None,
        focus: None,
        check: None,
        compared: None,
    };
    let image = render_image(device, queue, &reach_scene(&input), &view).expect("offscreen");
    (image, view, task)
}

/// The angle arcs are drawn about the joints, sweeping the joints' angles: the middle of the
/// elbow's arc shows the elbow's colour, the point opposite it on the same circle (outside the
/// sweep) the background; and the scale bar is 10 cm long at the view's scale.
#[test]
fn the_elbow_arc_is_at_the_elbow_and_the_scale_bar_measures_ten_centimetres() {
    let (device, queue, _) = headless_device().unwrap_or_else(|e| panic!("{e}"));
    let posture = [90.0, 180.0, 90.0];
    let angles = Layers {
        angles: true,
        ..Layers::NONE
    };
    let (image, view, task) = render_layers(&device, &queue, posture, angles);
    let elbow = expected_joints(posture)[2];
    // Worked here: the elbow's angle is measured from the upper arm's direction, θ1 + θ2 =
    // 270° (straight down), and sweeps θ3 = 90° counter-clockwise, to 360° (forward).
    let arcs = annotate::angle_arcs(
        &task.body,
        &reach::model::Posture(posture),
        1.0 / view.scale,
    );
    let on_circle = |degrees: f64| {
        let radius = arcs[2].radius_px / view.scale;
        elbow + radius * DVec2::from_angle(degrees.to_radians())
    };
    let colour = reach::render::reach::palette::JOINT_LINES[2];
    assert!(close(pixel_at(&image, &view, on_circle(315.0)), colour));
    assert!(close(
        pixel_at(&image, &view, on_circle(135.0)),
        scene::BACKGROUND
    ));
    assert!((arcs[2].centre - elbow).length() < 1e-9);

    let scale = Layers {
        scale: true,
        ..Layers::NONE
    };
    let (image, view, task) = render_layers(&device, &queue, posture, scale);
    let outcome = task.plan(false).unwrap();
    let [a, _] = annotate::scale_bar(&view, &task, &outcome);
    let row = view.to_px(a).y.floor() as u32;
    let bar: Vec<u32> = (0..image.width)
        .filter(|&x| close(image.pixel(x, row), reach::render::reach::palette::SCALE))
        .collect();
    let (first, last) = (bar[0], *bar.last().unwrap());
    // The bar is a capsule 1.5 px thick each side, so its ends overhang by 1.5 px.
    let measured = f64::from(last - first + 1) - 3.0;
    let wanted = annotate::SCALE_BAR_CM * view.scale;
    assert!(
        (measured - wanted).abs() <= 2.0,
        "{measured} px drawn for {wanted} px"
    );
    assert_eq!(bar.len() as u32, last - first + 1, "one unbroken bar");
}
