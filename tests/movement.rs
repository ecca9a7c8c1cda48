//! Movement execution (docs/model.md §5): synchronized minimum-jerk joint trajectories, sampled so
//! that no point of the body moves more than 0.5 cm between samples.
#![cfg(not(target_arch = "wasm32"))]

use glam::DVec2;
use proptest::prelude::*;
use reach::model::movement::{MAX_SAMPLE_STEP, MAX_SAMPLES};
use reach::model::scenario::Scenario;
use reach::model::task::Mode;
use reach::model::task::Outcome;
use reach::model::{Body, ContactPoint, Posture, Task};

fn plan(scenario: &Scenario) -> (Task, Outcome) {
    let task = scenario.to_task().unwrap();
    let outcome = task.plan(false).unwrap();
    (task, outcome)
}

#[test]
fn joint_speeds_are_bell_shaped_symmetric_and_peak_at_1_875_times_the_mean() {
    let (task, outcome) = plan(&Scenario::default());
    let samples = &outcome.trajectory.samples;
    let target = outcome.plan.as_ref().unwrap().final_cycle().posture;
    let duration = outcome.movement_time;
    assert!(duration > 100.0, "a reach takes a while: {duration} ms");
    assert_eq!(samples.first().unwrap().posture, task.start);
    for j in 0..3 {
        let delta = target.0[j] - task.start.0[j];
        assert!((samples.last().unwrap().posture.0[j] - target.0[j]).abs() < 1e-9);
        if delta.abs() < 1.0 {
            continue;
        }
        let speed: Vec<f64> = samples.iter().map(|s| s.joint_velocity[j].abs()).collect();
        let mean = delta.abs() / duration * 1000.0;
        let peak = speed.iter().copied().fold(0.0, f64::max);
        assert!(
            (peak / mean - 1.875).abs() < 0.005,
            "joint {j}: peak/mean = {}",
            peak / mean
        );
        let n = speed.len();
        for i in 0..n {
            assert!(
                (speed[i] - speed[n - 1 - i]).abs() < 1e-6 * peak,
                "joint {j} is not symmetric"
            );
        }
        let top = speed.iter().position(|&s| s == peak).unwrap();
        assert!(
            speed[..=top].windows(2).all(|w| w[0] <= w[1]),
            "joint {j} rises, then falls"
        );
        assert!(
            speed[top..].windows(2).all(|w| w[0] >= w[1]),
            "joint {j} rises, then falls"
        );
        assert_eq!(speed[0], 0.0);
        assert_eq!(speed[n - 1], 0.0);
    }
}

#[test]
fn all_joints_start_and_stop_together_on_a_straight_line_in_joint_space() {
    let (task, outcome) = plan(&Scenario::default());
    let target = outcome.plan.as_ref().unwrap().final_cycle().posture;
    for s in &outcome.trajectory.samples {
        let progress: Vec<f64> = (0..3)
            .map(|j| (s.posture.0[j] - task.start.0[j]) / (target.0[j] - task.start.0[j]))
            .collect();
        assert!(
            progress.iter().all(|p| (p - progress[0]).abs() < 1e-9),
            "{progress:?}"
        );
    }
}

#[test]
fn overt_correction_moves_through_each_cycles_posture_in_turn() {
    let mut scenario = Scenario {
        target: [30.0, 44.0],
        ..Scenario::default()
    };
    scenario.params.mode = Mode::Overt;
    let (_, overt) = plan(&scenario);
    assert!(
        overt.plan.as_ref().unwrap().cycles() > 2,
        "this target needs correcting: {} cycles",
        overt.plan.as_ref().unwrap().cycles()
    );
    for cycle in &overt.plan.as_ref().unwrap().history {
        let nearest = overt
            .trajectory
            .samples
            .iter()
            .map(|s| {
                (0..3)
                    .map(|j| (s.posture.0[j] - cycle.posture.0[j]).abs())
                    .fold(0.0, f64::max)
            })
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest < 1e-9,
            "the movement misses a cycle's posture by {nearest}°"
        );
    }
    scenario.params.mode = Mode::Covert;
    let (_, covert) = plan(&scenario);
    assert!(overt.movement_time > covert.movement_time);
    assert_eq!(overt.plan, covert.plan);
}

#[test]
fn an_external_movement_time_sets_the_duration() {
    let mut scenario = Scenario::default();
    scenario.params.movement_time = Some(1234.0);
    let (_, outcome) = plan(&scenario);
    assert_eq!(outcome.movement_time, 1234.0);
    assert_eq!(outcome.trajectory.duration_ms(), 1234.0);
}

/// Every point of the body that can move farthest between samples: the joints, and the tip of
/// a tool (a rigid segment's interior moves no farther than its ends).
fn extreme_points(body: &Body, contact: &ContactPoint, posture: &Posture) -> Vec<DVec2> {
    let joints = body.joints(posture);
    let mut points = joints.0.to_vec();
    points.push(body.contact_location(&joints, contact));
    points
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn no_point_of_the_body_moves_more_than_half_a_centimetre_between_samples_below_the_cap(
        seed in any::<u64>(),
        target in prop::array::uniform2(-100.0..150.0f64),
        segments in prop::array::uniform3(10.0..80.0f64),
        tool in prop::option::of(0.0..60.0f64),
        overt in any::<bool>(),
    ) {
        let mut scenario = Scenario { target, ..Scenario::default() };
        scenario.body.segments = segments;
        scenario.knowledge.count = Some(100);
        scenario.knowledge.seed = Some(seed);
        scenario.contact.tool = tool;
        scenario.params.mode = if overt { Mode::Overt } else { Mode::Covert };
        let (task, outcome) = plan(&scenario);
        let samples = &outcome.trajectory.samples;
        let step = outcome.trajectory.max_step;
        prop_assert!(samples.len() <= MAX_SAMPLES);
        prop_assert!(
            step == MAX_SAMPLE_STEP || samples.len() > MAX_SAMPLES - 50,
            "a longer step only at the cap: {} cm in {} samples", step, samples.len()
        );
        for pair in samples.windows(2) {
            let a = extreme_points(&task.body, &task.contact, &pair[0].posture);
            let b = extreme_points(&task.body, &task.contact, &pair[1].posture);
            for (p, q) in a.iter().zip(&b) {
                prop_assert!(p.distance(*q) <= step + 1e-9, "{} cm", p.distance(*q));
            }
            prop_assert!(pair[1].t_ms > pair[0].t_ms);
        }
        let last = samples.last().unwrap();
        prop_assert!((last.t_ms - outcome.movement_time).abs() < 1e-6);
        prop_assert!(last.contact.distance(outcome.plan.as_ref().unwrap().final_cycle().contact) < 1e-9);
    }
}
