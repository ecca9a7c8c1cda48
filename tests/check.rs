//! The ground-truth check (docs/model.md §7) on cases whose answer is known by construction,
//! on Fig. 20, and against independent geometry: every edge of a path it finds is re-checked
//! with `support/recheck.rs`, and its closest posture is never farther than any collision-free
//! stored posture.
#![cfg(not(target_arch = "wasm32"))]

// The movement re-checks are for the model's movements; the check's paths need only the limbs.
#[allow(dead_code)]
#[path = "support/recheck.rs"]
mod recheck;

use glam::DVec2;
use proptest::prelude::*;
use reach::model::check::{self, Check, CheckRun, Verdict};
use reach::model::scenario::{CircleSpec, ObstacleSpec, RectSpec};
use reach::model::task::ReachStatus;
use reach::model::{Body, Posture, Scenario, Task};

fn task_of(json: &str) -> Task {
    Scenario::from_json(json).unwrap().to_task().unwrap()
}

fn figure(name: &str) -> Task {
    let path = format!(
        "{}/scenarios/figures/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    task_of(&std::fs::read_to_string(path).unwrap())
}

fn circle(center: [f64; 2], radius: f64) -> ObstacleSpec {
    ObstacleSpec::Circle(CircleSpec { center, radius })
}

fn scenario(target: [f64; 2], obstacles: Vec<ObstacleSpec>) -> Scenario {
    Scenario {
        target,
        obstacles,
        ..Scenario::default()
    }
}

/// Whether the straight joint-space line `a` → `b` touches an obstacle, sampled so that no
/// point of the body moves more than 0.05 cm between samples, with recheck's geometry.
fn line_touches(task: &Task, a: &Posture, b: &Posture) -> bool {
    let levers = task.body.lever_arms(&task.contact);
    let sweep: f64 = (0..3)
        .map(|j| levers[j] * (b.0[j] - a.0[j]).abs().to_radians())
        .sum();
    let steps = (sweep / 0.05).ceil().max(1.0) as usize;
    let obstacles = &task.obstacles;
    (0..=steps).any(|i| {
        let t = i as f64 / steps as f64;
        let p = Posture(std::array::from_fn(|j| a.0[j] + t * (b.0[j] - a.0[j])));
        recheck::limbs(&task.body, &task.contact, &p)
            .iter()
            .any(|&(a, b)| obstacles.iter().any(|o| recheck::limb_touches(a, b, o)))
    })
}

/// Checks everything a check claims with geometry of its own: the closest posture is within
/// the ranges, collision-free and as far from the target as it says; the path starts at the
/// start, ends within A, stays within the ranges and none of its edges touches an obstacle.
fn assert_sound(task: &Task, check: &Check) {
    let c = &check.closest;
    assert!(task.body.fits(&c.posture), "{:?}", c.posture);
    let contact = task.body.contact(&c.posture, &task.contact);
    assert!((contact.distance(task.target) - c.error).abs() < 1e-9);
    assert!((contact - c.contact).length() < 1e-9);
    assert!(
        !line_touches(task, &c.posture, &c.posture),
        "the closest posture collides"
    );
    let a = task.correction.acceptable_distance;
    assert_eq!(check.within_a, c.error <= a + 1e-9);
    let Some(path) = &check.path else { return };
    assert_eq!(path[0], task.start);
    let end = path.last().unwrap();
    assert!(task.body.contact(end, &task.contact).distance(task.target) <= a + 1e-9);
    for p in path {
        assert!(task.body.fits(p), "{p:?}");
    }
    for (i, edge) in path.windows(2).enumerate() {
        assert!(
            !line_touches(task, &edge[0], &edge[1]),
            "edge {i} of the path touches an obstacle: {:?} → {:?}",
            edge[0],
            edge[1]
        );
    }
}

fn checked(task: &Task) -> Check {
    let check = check::check(task).unwrap();
    assert_sound(task, &check);
    check
}

#[test]
fn without_obstacles_a_reachable_target_is_met_exactly_and_reached_straight() {
    for target in [[60.0, 45.0], [30.0, 60.0], [110.0, 20.0], [0.0, 120.0]] {
        let task = scenario(target, Vec::new()).to_task().unwrap();
        let check = checked(&task);
        assert!(
            check.closest.error < 1e-6,
            "{target:?}: {}",
            check.closest.error
        );
        assert!(check.within_a);
        assert_eq!(
            check.path.as_ref().map(Vec::len),
            Some(2),
            "straight from the start"
        );
        assert_eq!(check.extremes, None);
    }
}

#[test]
fn without_obstacles_a_far_target_misses_by_its_distance_beyond_reach() {
    let reach = Body::default().reach();
    for (direction, beyond) in [(30.0f64, 12.0), (60.0, 40.0), (45.0, 5.0)] {
        let d = DVec2::from_angle(direction.to_radians());
        let target = d * (reach + beyond);
        let task = scenario(target.to_array(), Vec::new()).to_task().unwrap();
        let check = checked(&task);
        assert!(
            (check.closest.error - beyond).abs() < 1e-6,
            "{direction}°: {} vs {beyond}",
            check.closest.error
        );
        assert!(!check.within_a);
        assert_eq!(check.path, None);
    }
}

#[test]
fn a_target_beyond_the_hip_range_misses_by_what_the_ranges_allow() {
    // Straight behind the hip at arm's length: the torso leans back to 110° at most and the
    // arm can point back, so the closest posture is found but not exact; nothing collides.
    let task = scenario([-100.0, 20.0], Vec::new()).to_task().unwrap();
    let check = checked(&task);
    let stored = task
        .knowledge
        .postures()
        .iter()
        .map(|p| task.body.contact(p, &task.contact).distance(task.target))
        .fold(f64::INFINITY, f64::min);
    assert!(
        check.closest.error <= stored,
        "{} > {stored}",
        check.closest.error
    );
}

#[test]
fn an_obstacle_enclosing_the_target_leaves_no_posture_within_a() {
    let task = scenario([70.0, 40.0], vec![circle([70.0, 40.0], 6.0)])
        .to_task()
        .unwrap();
    let check = checked(&task);
    assert!(!check.within_a);
    // The fingertip can come no nearer than the circle's edge.
    assert!(check.closest.error >= 6.0 - 1e-9, "{}", check.closest.error);
    assert!(check.closest.error < 6.5, "{}", check.closest.error);
    assert_eq!(check.path, None);
}

/// A post that the torso cannot lean past: a circle 30 cm from the hip in the direction 75°,
/// which every posture with a hip angle from about 71° to 79° touches with the torso.
fn post() -> ObstacleSpec {
    let at = 30.0 * DVec2::from_angle(75f64.to_radians());
    circle(at.to_array(), 2.0)
}

#[test]
fn a_post_the_torso_cannot_pass_leaves_a_posture_within_a_but_no_path() {
    // (100, 40) is beyond reach for a hip angle above 65° (the shoulder is then more than
    // 78 cm from it), so every reach leans forward past the post from the upright start.
    let task = scenario([100.0, 40.0], vec![post()]).to_task().unwrap();
    let check = checked(&task);
    assert!(
        check.within_a && check.closest.error < 1e-6,
        "{:?}",
        check.closest
    );
    assert!(check.closest.posture.0[0] < 71.0, "{:?}", check.closest);
    assert_eq!(check.path, None);
    let outcome = task.plan(false).unwrap();
    assert!(matches!(outcome.status, ReachStatus::Insoluble(_)));
    let verdict = Verdict::new(&outcome.status, &check);
    assert_eq!(
        verdict.code(),
        "confirmed_no_path",
        "{}",
        verdict.sentence()
    );
    // Without the post the same target is reached on a path.
    let free = checked(&scenario([100.0, 40.0], Vec::new()).to_task().unwrap());
    assert!(free.path.is_some());
}

#[test]
fn a_contact_on_the_torso_is_moved_by_the_hip_alone() {
    // The shoulder (the torso's end) to a point 40° up from the hip: possible only by leaning
    // to 40°, past a circle at 60° that the torso touches on the way.
    let mut s = scenario(
        (50.0 * DVec2::from_angle(40f64.to_radians())).to_array(),
        vec![circle(
            (25.0 * DVec2::from_angle(60f64.to_radians())).to_array(),
            3.0,
        )],
    );
    s.contact.segment = Some(0);
    s.contact.fraction = Some(1.0);
    let task = s.to_task().unwrap();
    let check = checked(&task);
    assert!(check.closest.error < 1e-6, "{:?}", check.closest);
    assert!((check.closest.posture.0[0] - 40.0).abs() < 1e-4);
    assert_eq!(check.path, None);
}

#[test]
fn every_kind_of_contact_point_meets_a_reachable_target_and_paths_avoid_an_obstacle() {
    let contacts: [(Option<usize>, Option<f64>, Option<f64>, [f64; 2]); 5] = [
        (Some(1), Some(0.5), None, [0.0, 66.0]),
        (Some(2), Some(0.5), None, [40.0, 60.0]),
        (Some(2), Some(0.0), None, [20.0, 70.0]),
        (None, None, Some(20.0), [120.0, 60.0]),
        (None, None, Some(0.0), [70.0, 50.0]),
    ];
    for (segment, fraction, tool, target) in contacts {
        let mut s = scenario(target, vec![circle([50.0, 30.0], 4.0)]);
        s.contact.segment = segment;
        s.contact.fraction = fraction;
        s.contact.tool = tool;
        let task = s.to_task().unwrap();
        let check = checked(&task);
        assert!(
            check.closest.error < 1e-6,
            "{target:?}: {:?}",
            check.closest
        );
        assert!(check.path.is_some(), "{target:?}");
    }
}

#[test]
fn fig20_is_insoluble_and_the_check_confirms_it_with_a_and_b_both_missing_a() {
    let task = figure("fig20-insoluble");
    let outcome = task.plan(false).unwrap();
    assert!(matches!(outcome.status, ReachStatus::Insoluble(_)));
    let check = checked(&task);
    let a = task.correction.acceptable_distance;
    assert!(!check.within_a, "closest {}", check.closest.error);
    let verdict = Verdict::new(&outcome.status, &check);
    assert_eq!(verdict.code(), "confirmed_no_posture");
    assert!(
        verdict
            .sentence()
            .starts_with("insoluble — confirmed: no collision-free posture comes within A"),
        "{}",
        verdict.sentence()
    );
    let extremes = check.extremes.expect("the family's best posture collides");
    let (pa, pb) = (
        extremes.above.expect("posture A"),
        extremes.below.expect("posture B"),
    );
    for extreme in [pa, pb] {
        assert!(extreme.error > a, "{extreme:?}");
        assert!(extreme.error >= check.closest.error - 1e-9);
        assert!(task.body.fits(&extreme.posture));
        assert!(!line_touches(&task, &extreme.posture, &extreme.posture));
    }
    assert!(
        (pa.error.min(pb.error) - check.closest.error).abs() < 1e-9,
        "the closest posture is the better of A and B"
    );
}

#[test]
fn the_resumable_run_gives_the_one_shot_answer_with_progress_that_grows() {
    let task = figure("fig10-straight-move-collides");
    let mut run = CheckRun::begin(&task).unwrap();
    let mut last = run.progress();
    assert_eq!(last.0, 0);
    let mut steps = 0;
    while !run.step() {
        let now = run.progress();
        assert!(
            now.0 >= last.0 && now.1 == last.1 && now.0 <= now.1,
            "{last:?} → {now:?}"
        );
        last = now;
        steps += 1;
    }
    assert!(steps > 10, "the work is spread over steps");
    assert_eq!(run.progress().0, run.progress().1);
    assert_eq!(run.finish(), check::check(&task).unwrap());
}

#[test]
fn bad_input_is_an_error_naming_the_field() {
    let mut task = figure("fig20-insoluble");
    task.start = Posture([90.0, 100.0, 90.0]);
    assert_eq!(check::check(&task).unwrap_err().field, "start[1]");
    let task = scenario([45.0, 17.0], vec![circle([0.0, 25.0], 3.0)])
        .to_task()
        .unwrap();
    let err = check::check(&task).unwrap_err();
    assert_eq!(err.field, "obstacles[0]", "the start's torso touches it");
}

fn kb_obstacle() -> impl Strategy<Value = ObstacleSpec> {
    let center = (20.0..100.0f64, -10.0..100.0f64).prop_map(|(x, y)| [x, y]);
    prop_oneof![
        (center.clone(), 2.0..15.0f64).prop_map(|(c, r)| circle(c, r)),
        (center, 2.0..30.0f64, 2.0..30.0f64, -90.0..90.0f64).prop_map(|(center, w, h, angle)| {
            ObstacleSpec::Rect(RectSpec {
                center,
                size: [w, h],
                angle,
            })
        }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// The check's closest posture is never farther from the target than any collision-free
    /// stored posture of the knowledge base (which the check never looks at).
    #[test]
    fn the_closest_posture_is_never_farther_than_any_collision_free_stored_posture(
        target in (-20.0..130.0f64, -20.0..130.0f64),
        obstacle in kb_obstacle(),
        seed in 0u64..1000,
        tool in prop::option::of(0.0..20.0f64),
    ) {
        let mut s = scenario([target.0, target.1], vec![obstacle]);
        s.knowledge.seed = Some(seed);
        s.contact.tool = tool;
        let task = s.to_task().unwrap();
        let Ok(check) = check::check(&task) else {
            // The start posture touches the random obstacle: an input error.
            return Ok(());
        };
        assert_sound(&task, &check);
        let stored = task
            .knowledge
            .postures()
            .iter()
            .filter(|p| !recheck::limbs(&task.body, &task.contact, p).iter().any(|&(a, b)| {
                task.obstacles.iter().any(|o| recheck::limb_touches(a, b, o))
            }))
            .map(|p| task.body.contact(p, &task.contact).distance(task.target))
            .fold(f64::INFINITY, f64::min);
        prop_assert!(check.closest.error <= stored + 1e-9, "{} > {stored}", check.closest.error);
    }
}
