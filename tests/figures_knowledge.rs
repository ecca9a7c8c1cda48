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
use reach::model::{Body, ContactPoint, KnowledgeBase, Posture, Scenario};

fn scenario(name: &str) -> Scenario {
    let path = format!(
        "{}/scenarios/figures/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    Scenario::from_json(&std::fs::read_to_string(&path).unwrap()).unwrap()
}

#[test]
fn fig1_several_stored_postures_bring_the_hand_to_one_point() {
    let task = scenario("fig01-many-postures-one-point").to_task().unwrap();
    let near: Vec<&Posture> = task
        .knowledge
        .postures()
        .iter()
        .filter(|p| {
            task.body
                .contact(p, &ContactPoint::Fingertip)
                .distance(task.target)
                < 6.0
        })
        .collect();
    assert!(
        near.len() >= 3,
        "only {} stored postures come near the target",
        near.len()
    );
    let spread = |j: usize| {
        let angles = near.iter().map(|p| p.0[j]);
        angles.clone().fold(f64::NEG_INFINITY, f64::max) - angles.fold(f64::INFINITY, f64::min)
    };
    assert!(
        spread(0) > 10.0 && spread(1) > 20.0,
        "they reach it in different ways"
    );
}

#[test]
fn fig1_at_the_edge_of_reach_only_the_torso_leant_fully_with_the_arm_straight_gets_there() {
    let task = scenario("fig01-edge-of-reach").to_task().unwrap();
    let reach = task.body.reach();
    assert!(
        task.target.length() > reach - 1.0,
        "the target is at the edge"
    );
    // The one posture there: θ1 at its lower limit, the arm in line with the torso.
    let edge = Posture([30.0, 360.0, 0.0]);
    let hand = task.body.contact(&edge, &ContactPoint::Fingertip);
    assert!(hand.distance(task.target) < 1.0);
    // Any posture within 1 cm must be within a few degrees of it: the choice has collapsed.
    let near: Vec<&Posture> = task
        .knowledge
        .postures()
        .iter()
        .filter(|p| {
            task.body
                .contact(p, &ContactPoint::Fingertip)
                .distance(task.target)
                < 6.0
        })
        .collect();
    assert!(
        near.len() < 3,
        "{} stored postures come near the edge target",
        near.len()
    );
    let outcome = task.plan(false).unwrap();
    let adopted = outcome.plan.unwrap().final_cycle().posture;
    assert!(
        adopted.0[0] < 45.0 && adopted.0[2] < 25.0,
        "the adopted posture leans and straightens: {adopted:?}"
    );
}

/// The thesis's Fig. 2: each angle turns its segment counter-clockwise from the extension of
/// the segment before, so each segment's direction is the sum of the angles up to it. Fig. 2's
/// posture (75°, 230°, 60°) keeps the three segments apart: the torso leant 15° forward, the
/// upper arm at 305° (down and forward), the forearm at 365° = 5° (just above level); its
/// target is where that puts the fingertip, so nothing moves.
#[test]
fn fig2_angles_are_measured_from_the_segment_before() {
    let task = scenario("fig02-conventions").to_task().unwrap();
    assert_eq!(task.start.0, [75.0, 230.0, 60.0]);
    let joints = task.body.joints(&task.start);
    let [torso, upper, fore] = task.body.segments();
    let along = |degrees: f64, length: f64| length * DVec2::from_angle(degrees.to_radians());
    let shoulder = along(75.0, torso);
    let elbow = shoulder + along(75.0 + 230.0, upper);
    let tip = elbow + along(75.0 + 230.0 + 60.0, fore);
    for (k, wanted) in [(1, shoulder), (2, elbow), (3, tip)] {
        assert!(
            (joints.0[k] - wanted).length() < 1e-9,
            "joint {k}: {}",
            joints.0[k]
        );
    }
    let target = DVec2::from_array(scenario("fig02-conventions").target);
    assert!(
        (tip - target).length() < 1e-3,
        "the target is the fingertip: {tip}"
    );
}

/// The weights of the stored postures in Fig. 3's panel: A (`fig03-task-demands`, wd 0.79) or
/// B (`fig03-economy`, wd 0.21), the same postures and target.
fn weights_with(w_d: f64) -> Vec<f64> {
    let name = if w_d > 0.5 {
        "fig03-task-demands"
    } else {
        "fig03-economy"
    };
    let s = scenario(name);
    assert_eq!(s.params.w_d, w_d);
    let other = scenario("fig03-task-demands");
    assert_eq!((s.target, &s.knowledge), (other.target, &other.knowledge));
    s.to_task().unwrap().plan(true).unwrap().weights.unwrap()
}

#[test]
fn fig3_task_demands_shift_the_weights_between_accuracy_and_economy() {
    let task = scenario("fig03-task-demands").to_task().unwrap();
    let [a, b, c] = [0, 1, 2].map(|i| task.knowledge.postures()[i]);
    let error = |p: &Posture| {
        task.body
            .contact(p, &ContactPoint::Fingertip)
            .distance(task.target)
    };
    let travel = |p: &Posture| reach::model::cost::travel(&DEFAULT_START, p, &task.params).cost;
    // A is cheap but 4 cm off; B is on the target but costlier; C is far off.
    assert!(error(&b) < 1e-9 && (error(&a) - 4.0).abs() < 1e-9 && error(&c) > 50.0);
    assert!(travel(&a) < travel(&b));

    let accurate = weights_with(0.79);
    assert!(
        accurate[1] > accurate[0],
        "wd = 0.79: B {} should outweigh A {}",
        accurate[1],
        accurate[0]
    );
    let economical = weights_with(0.21);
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
    let task = scenario("fig04-hand-locations").to_task().unwrap();
    let body = &task.body;
    assert_eq!(task.knowledge.len(), 600);
    let locations = hand_locations(body, task.knowledge.postures());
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
        ..PosturesExperiment::default()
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

/// Eq. 13 in Reach's reading (docs/model.md §6): with targets spread 5 cm around (78, 50),
/// for every seed the share of stored hand locations within 15 cm of it rises from about 4 %
/// to at least 10 % in 600 presentations, the first-cycle error there falls, and about 1 % of
/// the stored postures is replaced per task.
#[test]
fn fig6_practice_moves_stored_postures_toward_the_target_and_sharpens_accuracy_there() {
    for seed in 1..=5 {
        let experiment = LearningExperiment {
            presentations: 600,
            every: 600,
            seed,
            ..LearningExperiment::default()
        };
        let result = experiment.run(|_, _| {}).unwrap();
        let (first, last) = (result.rows[0], *result.rows.last().unwrap());
        assert_eq!(last.presentation, 600);
        assert!(
            first.share_near < 0.07 && last.share_near >= 0.10,
            "seed {seed}: share within 15 cm {} before, {} after",
            first.share_near,
            last.share_near
        );
        assert!(
            last.first_error < first.first_error,
            "seed {seed}: first-cycle error {} before, {} after",
            first.first_error,
            last.first_error
        );
        let per_task = last.replaced as f64 / 600.0 / experiment.count as f64;
        assert!(
            (0.005..0.02).contains(&per_task),
            "seed {seed}: {:.2} % of the postures replaced per task",
            100.0 * per_task
        );
    }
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

/// The thesis's Fig. 1, the degrees of freedom problem: far inside the work-space many quite
/// different postures put the hand on one point (five drawn, their hip angles over 40° apart at
/// the extremes); at the edge of reach one does. Each lies within the joint ranges and puts the
/// fingertip on the target.
#[test]
fn fig1_many_postures_reach_a_point_inside_and_one_at_the_edge() {
    use reach::model::check::{EXACT_CM, postures_reaching};
    let reaching = |name: &str| {
        let task = scenario(name).to_task().unwrap();
        let postures = postures_reaching(&task, 5);
        for p in &postures {
            assert!(task.body.fits(p), "{name}: {p:?} within the ranges");
            let miss = task.body.contact(p, &task.contact).distance(task.target);
            assert!(miss <= EXACT_CM, "{name}: {p:?} misses by {miss} cm");
        }
        postures
    };
    let many = reaching("fig01-many-postures-one-point");
    assert_eq!(many.len(), 5);
    let hips: Vec<f64> = many.iter().map(|p| p.0[0]).collect();
    let spread = hips.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b))
        - hips.iter().fold(f64::INFINITY, |a, &b| a.min(b));
    assert!(spread > 40.0, "hip angles {hips:?}");
    assert_eq!(
        reaching("fig01-edge-of-reach").len(),
        1,
        "one posture at the edge"
    );
}
