//! The thesis's chapter-2 figures and equations as behaviour: weights and task demands (Fig. 3),
//! the hand-location scatter (Fig. 4), the number of stored postures (Fig. 5), expertise
//! (Fig. 6), and planning's invariants over random knowledge bases.
#![cfg(not(target_arch = "wasm32"))]

use glam::DVec2;
use proptest::prelude::*;
use reach::model::body::DEFAULT_START;
use reach::model::cost::CostParams;
use reach::model::knowledge::PostureSource;
use reach::model::learning::{LearningExperiment, PosturesExperiment, hand_locations};
use reach::model::planning::{Correction, Planner};
use reach::model::{Body, ContactPoint, KnowledgeBase, Posture};

/// The shoulder and elbow angles that put the fingertip at `target` for hip angle `hip`, elbow
/// flexed counter-clockwise (two-link inverse kinematics; the test's own, not the model's).
fn arm_reaching(hip: f64, target: DVec2) -> Posture {
    let body = Body::default();
    let [torso, upper, fore] = body.segments();
    let shoulder = torso * DVec2::from_angle(hip.to_radians());
    let d = target - shoulder;
    let cos_elbow = (d.length_squared() - upper * upper - fore * fore) / (2.0 * upper * fore);
    let elbow = cos_elbow.clamp(-1.0, 1.0).acos();
    let aim = d.y.atan2(d.x) - (fore * elbow.sin()).atan2(upper + fore * elbow.cos());
    let shoulder_angle = (aim.to_degrees() - hip).rem_euclid(360.0);
    Posture([hip, shoulder_angle, elbow.to_degrees()])
}

fn weights_for(postures: &[Posture], target: DVec2, w_d: f64) -> Vec<f64> {
    let body = Body::default();
    let kb = KnowledgeBase::from_postures(&body, postures.to_vec()).unwrap();
    let params = CostParams {
        w_d,
        ..CostParams::default()
    };
    let mut planner = Planner::new(&body, &kb, &DEFAULT_START, ContactPoint::Fingertip, &params);
    planner.blend(target);
    planner.weights()
}

#[test]
fn fig3_task_demands_shift_the_weights_between_accuracy_and_economy() {
    let body = Body::default();
    // A: cheap (little travel from the start), its fingertip 4 cm below the target.
    let a = Posture([85.0, 200.0, 80.0]);
    let target = body.contact(&a, &ContactPoint::Fingertip) + DVec2::new(0.0, 4.0);
    // B: exactly on the target, but the torso leans forward further: a costlier move.
    let b = arm_reaching(80.0, target);
    assert!((body.contact(&b, &ContactPoint::Fingertip) - target).length() < 1e-9);
    // C: the arm overhead, far from the target and far from the start.
    let c = Posture([105.0, 340.0, 10.0]);
    let postures = [a, b, c];

    let accurate = weights_for(&postures, target, 0.79);
    assert!(
        accurate[1] > accurate[0],
        "wd = 0.79: B {} should outweigh A {}",
        accurate[1],
        accurate[0]
    );
    let economical = weights_for(&postures, target, 0.21);
    assert!(
        economical[0] > economical[1],
        "wd = 0.21: A {} should outweigh B {}",
        economical[0],
        economical[1]
    );
    for w in [&accurate, &economical] {
        assert!(w[2] < 1e-3, "C is far off and gets {}", w[2]);
        assert!(w[0] > 0.05 && w[1] > 0.05, "A and B both contribute: {w:?}");
    }
    assert!(
        accurate[1] > 0.8 && economical[0] > 0.8,
        "{accurate:?} {economical:?}"
    );
}

#[test]
fn fig4_hand_locations_are_denser_near_the_body_than_at_the_edge() {
    let body = Body::default();
    let kb = KnowledgeBase::random(&body, 600, &mut PostureSource::new(1)).unwrap();
    let locations = hand_locations(&body, kb.postures());
    let reach = body.reach();
    let density = |inner: f64, outer: f64| {
        let n = locations
            .iter()
            .filter(|p| (inner..outer).contains(&p.length()))
            .count();
        n as f64 / (std::f64::consts::PI * (outer * outer - inner * inner))
    };
    let near = density(0.0, 0.5 * reach);
    let edge = density(0.85 * reach, reach);
    assert!(
        near > 2.0 * edge,
        "near the hip {near:.5}/cm², at the edge {edge:.5}/cm²"
    );
}

#[test]
fn fig5_more_stored_postures_mean_fewer_cycles_and_smaller_first_errors() {
    let experiment = PosturesExperiment {
        counts: vec![50, 200, 600, 2000],
        targets: 100,
        trials: 2,
        seed: 1,
    };
    let rows = experiment.run(|_, _| {}).unwrap();
    for pair in rows.windows(2) {
        let (fewer, more) = (&pair[0], &pair[1]);
        assert!(
            more.mean_cycles < fewer.mean_cycles,
            "cycles: {fewer:?} then {more:?}"
        );
        assert!(
            more.mean_first_error < fewer.mean_first_error,
            "first error: {fewer:?} then {more:?}"
        );
    }
}

#[test]
fn fig6_practice_moves_stored_postures_toward_the_target_and_sharpens_accuracy_there() {
    let (mut before, mut after) = (0.0, 0.0);
    for seed in 1..=6 {
        let result = LearningExperiment {
            presentations: 600,
            every: 600,
            seed,
            ..LearningExperiment::default()
        }
        .run(|_, _| {})
        .unwrap();
        let (first, last) = (result.rows[0], *result.rows.last().unwrap());
        assert_eq!(last.presentation, 600);
        assert!(
            last.first_error < first.first_error,
            "seed {seed}: first-cycle error {} before, {} after",
            first.first_error,
            last.first_error
        );
        before += first.share_near;
        after += last.share_near;
    }
    assert!(
        after > before * 1.2,
        "share within 15 cm: {before} before, {after} after (summed over seeds)"
    );
}

fn task_strategy() -> impl Strategy<Value = (u64, usize, [f64; 2], [f64; 3])> {
    (
        any::<u64>(),
        1usize..300,
        prop::array::uniform2(-150.0..150.0f64),
        prop::array::uniform3(0.0..222.0f64),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn weights_sum_to_one_and_the_target_posture_stays_within_the_ranges(
        (seed, count, target, expense) in task_strategy(),
        w_d in 0.0..=1.0f64,
    ) {
        let body = Body::default();
        let kb = KnowledgeBase::random(&body, count, &mut PostureSource::new(seed)).unwrap();
        let params = CostParams { w_d, expense, movement_time: None };
        let mut planner = Planner::new(&body, &kb, &DEFAULT_START, ContactPoint::Fingertip, &params);
        let plan = planner.plan_unobstructed(DVec2::from_array(target), &Correction::default());
        let weights = planner.weights();
        prop_assert!((weights.iter().sum::<f64>() - 1.0).abs() < 1e-9);
        prop_assert!(weights.iter().all(|w| (0.0..=1.0).contains(w)));
        for cycle in &plan.history {
            prop_assert!(body.check_posture(&cycle.posture, "posture").is_ok(), "{:?}", cycle.posture);
        }
        prop_assert!(plan.cycles() >= 1 && plan.cycles() <= 20);
    }
}
