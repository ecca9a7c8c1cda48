//! The thesis's chapter-4 and chapter-5 figures as behaviour, on the scenarios in
//! `scenarios/figures/` (the page's figure presets open the same files).
#![cfg(not(target_arch = "wasm32"))]

#[path = "support/recheck.rs"]
mod recheck;

use glam::DVec2;
use reach::model::avoidance::{Insoluble, Stage};
use reach::model::body::DEFAULT_START;
use reach::model::check;
use reach::model::movement::MotorPlan;
use reach::model::obstacle::{Collider, Obstacle};
use reach::model::partition::{JtoLine, Side};
use reach::model::planning::Planner;
use reach::model::scenario::ObstacleSpec;
use reach::model::task::{Outcome, ReachStatus};
use reach::model::via::ViaMethod;
use reach::model::{Body, Posture, Scenario, Task};
use reach::render::scene::LIMB_RADIUS;

fn scenario(name: &str) -> Scenario {
    let path = format!(
        "{}/scenarios/figures/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    Scenario::from_json(&std::fs::read_to_string(&path).unwrap()).unwrap()
}

fn solve(scenario: &Scenario) -> (Task, Outcome) {
    let task = scenario.to_task().unwrap();
    let outcome = task.plan(true).unwrap();
    (task, outcome)
}

fn without_obstacles(scenario: &Scenario) -> Scenario {
    Scenario {
        obstacles: Vec::new(),
        ..scenario.clone()
    }
}

/// Checks that a reached outcome's movement misses every obstacle when re-checked ten times
/// finer with the independent geometry of `support/recheck.rs`, stays within the joint ranges
/// and ends within A.
fn assert_collision_free(task: &Task, outcome: &Outcome) {
    assert_eq!(outcome.status, ReachStatus::Reached);
    let samples = &outcome.trajectory.samples;
    let touch = recheck::movement_touch(task, outcome);
    assert_eq!(
        touch, None,
        "the movement touches an obstacle at {touch:?} ms"
    );
    for s in samples {
        assert!(
            task.body.check_posture(&s.posture, "sample").is_ok(),
            "{:?}",
            s.posture
        );
    }
    let end = samples.last().unwrap().contact;
    assert!(end.distance(task.target) <= task.correction.acceptable_distance + 1e-9);
}

#[test]
fn fig7_an_obstacle_removes_some_stored_postures_from_the_choice() {
    let with = scenario("fig07-obstacle-reduces-choice");
    let (task, outcome) = solve(&with);
    let panel_a = scenario("fig07-no-obstacle");
    assert_eq!(
        panel_a,
        without_obstacles(&with),
        "panel A is panel B without the obstacle"
    );
    let (_, free) = solve(&panel_a);
    let collider = Collider::new(&task.obstacles, 0.0);
    let weights = outcome.weights.as_ref().unwrap();
    let mut colliding = 0;
    for (posture, w) in task.knowledge.postures().iter().zip(weights) {
        let limbs = Collider::segments(&task.body, &task.body.joints(posture), &task.contact);
        if collider.hit(&limbs).is_some() {
            colliding += 1;
            assert_eq!(*w, 0.0, "a colliding posture takes part");
        }
    }
    assert!(colliding > 10, "only {colliding} stored postures collide");
    assert_collision_free(&task, &outcome);
    // The obstacle stands where panel A's arm goes: the posture chosen without it would touch
    // it, so panel B's choice is a visibly different posture (the torso leant further).
    let (with_it, without) = (
        outcome.plan.unwrap().final_cycle().posture,
        free.plan.unwrap().final_cycle().posture,
    );
    let limbs = Collider::segments(&task.body, &task.body.joints(&without), &task.contact);
    assert!(
        collider.hit(&limbs).is_some(),
        "panel A's target posture clears the obstacle"
    );
    let lean = without.0[0] - with_it.0[0];
    assert!(lean > 10.0, "the torso leans only {lean}° further in B");
}

#[test]
fn fig9_postures_are_classified_by_the_shoulder_and_flipped_by_each_crossing() {
    let body = Body::default();
    let jto = JtoLine {
        hip: DVec2::ZERO,
        center: DVec2::new(60.0, 30.0),
    };
    // A: upright, arm raised forward: shoulder above the JTO line, no segment crosses it.
    assert_eq!(
        jto.classify(&body.joints(&Posture([90.0, 290.0, 20.0])), None),
        Side::Above
    );
    // B: leaning forward with the upper arm hanging straight down: the shoulder is above the
    // line, but the upper arm crosses the segment from the hip to the centre.
    let b = body.joints(&Posture([45.0, 225.0, 0.0]));
    assert!(jto.offset(b.0[1]) > 0.0 && jto.offset(b.0[2]) < 0.0);
    assert_eq!(jto.classify(&b, None), Side::Below);
    // The same arm crossing the JTO line beyond the centre does not cross the segment.
    let far = JtoLine {
        hip: DVec2::ZERO,
        center: DVec2::new(20.0, 10.0),
    };
    assert_eq!(far.classify(&b, None), Side::Above);
}

#[test]
fn fig9_when_the_blend_collides_each_class_is_blended_and_the_best_collision_free_one_wins() {
    let (task, outcome) = solve(&scenario("fig09-partitioning"));
    let avoidance = outcome.avoidance.as_ref().unwrap();
    let sides: Vec<Side> = avoidance.candidates.iter().map(|c| c.side).collect();
    assert_eq!(sides, [Side::Above, Side::Below]);
    let chosen = outcome.plan.as_ref().unwrap().final_cycle().posture;
    let winner = avoidance
        .candidates
        .iter()
        .find(|c| c.plan.final_cycle().posture == chosen)
        .unwrap();
    assert!(winner.hit.is_none());
    for other in &avoidance.candidates {
        assert!(
            other.hit.is_some() || other.score >= winner.score,
            "{:?} beats the winner",
            other.side
        );
    }
    assert_collision_free(&task, &outcome);
}

#[test]
fn fig10_the_straight_joint_move_collides_and_the_blended_move_does_not() {
    let (task, outcome) = solve(&scenario("fig10-straight-move-collides"));
    let avoidance = outcome.avoidance.as_ref().unwrap();
    let (straight, collision) = avoidance.straight.as_ref().unwrap();
    let collision = collision.expect("the straight move collides");
    assert!(collision.sample > 0 && collision.sample < straight.samples.len());
    let spacing = straight.duration_ms() / straight.samples.len() as f64 / 10.0;
    let plan = MotorPlan::between(
        &task.start,
        &outcome.plan.as_ref().unwrap().final_cycle().posture,
        0.0,
        straight.duration_ms(),
    );
    assert!(
        recheck::first_touch(
            &task.body,
            &task.contact,
            &task.start,
            &[plan],
            &task.obstacles,
            spacing
        )
        .is_some()
    );
    assert_eq!(avoidance.via_steps.len(), 1);
    assert_collision_free(&task, &outcome);
}

#[test]
fn fig11_the_via_line_of_a_circle_passes_through_its_centre() {
    let (task, outcome) = solve(&scenario("fig11-via-line-circle"));
    let step = &outcome.avoidance.as_ref().unwrap().via_steps[0];
    assert_eq!(step.via.method, ViaMethod::Beams);
    let x = step.via.intersection.unwrap();
    let centre = task.obstacles[0].center();
    let off_line = (centre - x).perp_dot(step.via.direction).abs();
    assert!(
        off_line < 1e-9,
        "the centre is {off_line} cm off the via-point line"
    );
    assert!((step.via.point.distance(x) - step.clearance).abs() < 1e-9);
    assert!(
        step.via.point.distance(centre) > x.distance(centre),
        "the via point lies beyond the intersection"
    );
}

#[test]
fn fig11_the_via_line_of_a_rectangle_is_set_by_its_corners() {
    let (task, outcome) = solve(&scenario("fig11-via-line-rect"));
    let step = &outcome.avoidance.as_ref().unwrap().via_steps[0];
    assert_eq!(step.via.method, ViaMethod::Beams);
    let Obstacle::Rect {
        center,
        size,
        angle,
    } = task.obstacles[0]
    else {
        panic!("a rectangle")
    };
    let corners = recheck::rect_corners(center, size, angle);
    for touching in step.via.touching.unwrap() {
        assert!(
            corners.iter().any(|c| c.distance(touching) < 1e-9),
            "{touching} is not a corner"
        );
    }
    // The beams from the two hand locations through those corners meet where the line starts.
    let from = task.body.contact(&task.start, &task.contact);
    let to = outcome.plan.as_ref().unwrap().final_cycle().contact;
    let [t1, t2] = step.via.touching.unwrap();
    let x = step.via.intersection.unwrap();
    assert!((t1 - from).perp_dot(x - from).abs() < 1e-6 && (t2 - to).perp_dot(x - to).abs() < 1e-6);
}

#[test]
fn fig12_anticipating_the_second_movement_changes_the_via_posture() {
    let (task, outcome) = solve(&scenario("fig12-anticipation"));
    let step = &outcome.avoidance.as_ref().unwrap().via_steps[0];
    let goal = outcome.plan.as_ref().unwrap().final_cycle().posture;
    let collider = Collider::new(&task.obstacles, 0.0);
    let free = |p: &Posture| {
        collider
            .hit(&Collider::segments(
                &task.body,
                &task.body.joints(p),
                &task.contact,
            ))
            .is_none()
    };
    let frees: Vec<bool> = task.knowledge.postures().iter().map(free).collect();
    let mut anticipating = Planner::for_via(
        &task.body,
        &task.knowledge,
        &task.start,
        &goal,
        task.contact,
        &task.params,
    );
    anticipating.select(|i| frees[i]);
    let mut alone = Planner::new(
        &task.body,
        &task.knowledge,
        &task.start,
        task.contact,
        &task.params,
    );
    alone.select(|i| frees[i]);
    let sequential = anticipating
        .plan(step.via.point, &task.correction)
        .unwrap()
        .final_cycle()
        .posture;
    let single = alone
        .plan(step.via.point, &task.correction)
        .unwrap()
        .final_cycle()
        .posture;
    assert_eq!(
        sequential, step.posture,
        "the model's via posture is the anticipating one"
    );
    let (_, not_sequential) = solve(&scenario("fig12-no-anticipation"));
    let other = &not_sequential.avoidance.as_ref().unwrap().via_steps[0];
    assert!(
        other.via.point.distance(step.via.point) < 1e-9,
        "both panels pass through the same via point, V1: only the via posture differs"
    );
    let alone_there = alone
        .plan(other.via.point, &task.correction)
        .unwrap()
        .final_cycle()
        .posture;
    assert_eq!(
        other.posture, alone_there,
        "panel B's via posture is planned alone"
    );
    assert_ne!(other.posture, step.posture);
    let apart = (0..3)
        .map(|j| (sequential.0[j] - single.0[j]).abs())
        .fold(0.0, f64::max);
    assert!(apart > 5.0, "the via postures differ by only {apart}°");
    let to_goal = |p: &Posture| (0..3).map(|j| (p.0[j] - goal.0[j]).abs()).sum::<f64>();
    assert!(
        to_goal(&sequential) < to_goal(&single),
        "anticipation moves the via posture toward the target posture"
    );
}

#[test]
fn fig13_at_10_percent_one_speed_peak_and_a_straighter_path_at_60_two_peaks_through_the_via() {
    let (task, early) = solve(&scenario("fig13-delay-10"));
    let (late_task, late) = solve(&scenario("fig13-delay-60"));
    assert_eq!(task.obstacles, late_task.obstacles);
    assert_eq!(task.target, late_task.target);
    assert_collision_free(&task, &early);
    assert_collision_free(&late_task, &late);
    let step = |o: &Outcome| o.avoidance.as_ref().unwrap().via_steps[0].clone();
    let (a, b) = (step(&early), step(&late));
    assert_eq!((a.delay, b.delay), (0.1, 0.6));
    assert_eq!(
        early.trajectory.speed_peaks().len(),
        1,
        "delay 10 %: one speed peak"
    );
    assert_eq!(
        late.trajectory.speed_peaks().len(),
        2,
        "delay 60 %: two speed peaks"
    );
    let body = &task.body;
    let miss = |o: &Outcome, via: DVec2| {
        o.trajectory
            .contact_path()
            .iter()
            .map(|p| p.distance(via))
            .fold(f64::INFINITY, f64::min)
    };
    let bulge = |o: &Outcome| {
        let from = body.contact(&task.start, &task.contact);
        let to = o.trajectory.contact_path().last().copied().unwrap();
        o.trajectory
            .contact_path()
            .iter()
            .map(|p| recheck::distance_to_segment(*p, from, to))
            .fold(0.0, f64::max)
    };
    assert!(
        bulge(&early) < bulge(&late),
        "the early overlap is straighter: {} vs {}",
        bulge(&early),
        bulge(&late)
    );
    let via = |s: &reach::model::avoidance::ViaStep| body.contact(&s.posture, &task.contact);
    assert!(
        miss(&late, via(&b)) < miss(&early, via(&a)),
        "the late overlap passes closer to its via posture's hand"
    );
}

#[test]
fn fig14_the_hand_paths_of_delays_10_and_20_percent_cross_the_obstacle_and_30_percent_misses_it() {
    let (task, outcome) = solve(&scenario("fig14-changing-the-delay"));
    let avoidance = outcome.avoidance.as_ref().unwrap();
    assert_eq!(avoidance.stage, Some(Stage::Delay));
    let first_clearance = task.avoidance.clearance;
    let tried: Vec<_> = avoidance
        .attempts
        .iter()
        .filter(|a| a.clearance == first_clearance)
        .collect();
    let delays: Vec<_> = tried.iter().map(|a| a.delay).collect();
    assert_eq!(
        delays,
        [Some(0.1), Some(0.2), Some(0.3)],
        "as in the thesis"
    );
    let (last, failed) = tried.split_last().unwrap();
    let obstacle = &task.obstacles[0];
    for attempt in failed {
        assert!(attempt.collision.is_some(), "{:?} collides", attempt.delay);
        // The thesis's picture: the hand path itself goes through the obstacle, by a
        // centimetre or more, not only a limb touching it.
        let nearest = attempt
            .path
            .iter()
            .map(|p| p.distance(obstacle.center()))
            .fold(f64::INFINITY, f64::min);
        let depth = obstacle.bounding_radius() - nearest;
        assert!(
            depth > 1.0,
            "{:?}'s hand path enters by {depth}",
            attempt.delay
        );
    }
    assert!(last.collision.is_none());
    assert_collision_free(&task, &outcome);
}

#[test]
fn fig15_a_case_that_only_a_larger_clearance_solves_the_third_via_point() {
    let (task, outcome) = solve(&scenario("fig15-moving-the-via-point"));
    let avoidance = outcome.avoidance.as_ref().unwrap();
    assert_eq!(avoidance.stage, Some(Stage::Clearance));
    let first = task.avoidance.clearance;
    let at_first: Vec<_> = avoidance
        .attempts
        .iter()
        .filter(|a| a.clearance == first)
        .collect();
    assert_eq!(
        at_first.len(),
        10,
        "every delay is tried at the first clearance"
    );
    assert!(at_first.iter().all(|a| a.collision.is_some()));
    // As in the thesis: the movements through V1 and through V2 all collide; V3 works.
    let step = task.avoidance.clearance_step;
    let through_v2 = avoidance
        .attempts
        .iter()
        .filter(|a| (a.clearance - (first + step)).abs() < 1e-9);
    assert!(through_v2.clone().count() > 0 && through_v2.clone().all(|a| a.collision.is_some()));
    assert!((avoidance.via_steps[0].clearance - (first + 2.0 * step)).abs() < 1e-9);
    assert_collision_free(&task, &outcome);
}

/// How far the torso leans back past its start during the movement (°): θ1's highest value
/// above the start's.
fn lean_back(outcome: &Outcome) -> f64 {
    outcome
        .trajectory
        .samples
        .iter()
        .map(|s| s.posture.0[0] - DEFAULT_START.0[0])
        .fold(0.0, f64::max)
}

/// How far (degrees) the hip angle strays from its start at any time in the movement.
fn torso_excursion(outcome: &Outcome) -> f64 {
    outcome
        .trajectory
        .samples
        .iter()
        .map(|s| (s.posture.0[0] - DEFAULT_START.0[0]).abs())
        .fold(0.0, f64::max)
}

/// The thesis's Fig. 16: "in Panel A … most changes … were made to the trajectory of the upper
/// and lower arm while the torso remained relatively stable"; in Panel B "the whole body was
/// employed and the torso was also recruited to move the body backwards". With the small
/// obstacle the torso never leans back and strays under 8° from its start, less than half as
/// far as with no obstacle; with the large one it leans back over 10° and ends over 20° from
/// where it ends with none.
#[test]
fn fig16_a_large_obstacle_recruits_the_torso() {
    let large = scenario("fig16-large-obstacle");
    let (task, with_large) = solve(&large);
    let (_, with_small) = solve(&scenario("fig16-small-obstacle"));
    let (_, free) = solve(&without_obstacles(&large));
    assert_collision_free(&task, &with_large);
    let (l, s, f) = (
        lean_back(&with_large),
        lean_back(&with_small),
        lean_back(&free),
    );
    assert!(
        l > 10.0 && s < 1.0 && f < 1.0,
        "the torso leans back {l}° with the large obstacle, {s}° with the small, {f}° with none"
    );
    let (small, none) = (torso_excursion(&with_small), torso_excursion(&free));
    assert!(
        small < 8.0 && small < none / 2.0,
        "the torso strays {small}° from its start with the small obstacle, {none}° with none"
    );
    let hip = |o: &Outcome| o.trajectory.samples.last().unwrap().posture.0[0];
    assert!(
        hip(&with_large) - hip(&free) > 20.0,
        "the hip ends at {}° with the large obstacle, {}° with none",
        hip(&with_large),
        hip(&free)
    );
}

/// The thesis's Fig. 16: "the target postures adopted at the end of the obstacle-avoidance
/// movements in both tasks were markedly different from those adopted for the corresponding
/// tasks in the absence of an obstacle": with each obstacle some joint ends over 15° from
/// where it ends with none.
#[test]
fn fig16_both_target_postures_differ_markedly_from_the_one_with_no_obstacle() {
    let (_, free) = solve(&scenario("fig16-no-obstacle"));
    let end = |o: &Outcome| o.trajectory.samples.last().unwrap().posture.0;
    for name in ["fig16-small-obstacle", "fig16-large-obstacle"] {
        let (_, outcome) = solve(&scenario(name));
        let apart = (0..3)
            .map(|k| (end(&outcome)[k] - end(&free)[k]).abs())
            .fold(0.0, f64::max);
        assert!(
            apart > 15.0,
            "{name}: the target postures differ by at most {apart}°"
        );
    }
}

/// The thesis's Fig. 16 (docs/model.md §8): a via point with the small and the large obstacle,
/// and with the large one the torso leaning back (θ1 above its start) to bring the elbow around.
#[test]
fn fig16_both_obstacles_need_a_via_point_and_the_large_one_leans_the_torso_back() {
    let free = scenario("fig16-no-obstacle");
    for name in ["fig16-small-obstacle", "fig16-large-obstacle"] {
        let s = scenario(name);
        assert_eq!(
            without_obstacles(&s),
            free,
            "{name}: the same task without it"
        );
        let (task, outcome) = solve(&s);
        assert_collision_free(&task, &outcome);
        assert!(
            !outcome.avoidance.as_ref().unwrap().via_steps.is_empty(),
            "{name}: a via point"
        );
    }
    let (task, large) = solve(&scenario("fig16-large-obstacle"));
    let highest = large
        .trajectory
        .samples
        .iter()
        .map(|s| s.posture.0[0])
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(
        highest > task.start.0[0] + 5.0,
        "θ1 reaches {highest}°, start {}°",
        task.start.0[0]
    );
}

/// The body parts that the straight move to the target posture (docs/model.md §6) brings into
/// an obstacle, as segment indices (0 torso, 1 upper arm, 2 forearm), each once, in the order
/// they first touch.
fn parts_at_risk(task: &Task, outcome: &Outcome) -> Vec<usize> {
    let avoidance = outcome.avoidance.as_ref().unwrap();
    let (straight, _) = avoidance.straight.as_ref().unwrap();
    let collider = Collider::new(&task.obstacles, task.avoidance.limb_thickness);
    let mut parts = Vec::new();
    for sample in &straight.samples {
        let segments = Collider::segments(&task.body, &sample.joints, &task.contact);
        for (k, segment) in segments.iter().enumerate() {
            let gap = collider.clearance(std::slice::from_ref(segment), 0.0);
            if gap.is_some_and(|(gap, _)| gap <= 0.0) && !parts.contains(&k) {
                parts.push(k);
            }
        }
    }
    parts
}

/// Fig. 16 A: the small obstacle stands on the hand's path without it, so that the hand is
/// seen to go around it: somewhere the path with it lies over 5 cm from every point of the path
/// without it.
#[test]
fn fig16_the_small_obstacle_bends_the_hand_path() {
    let (_, with_small) = solve(&scenario("fig16-small-obstacle"));
    let (_, free) = solve(&scenario("fig16-no-obstacle"));
    let path =
        |o: &Outcome| -> Vec<DVec2> { o.trajectory.samples.iter().map(|s| s.contact).collect() };
    let free_path = path(&free);
    let apart = path(&with_small)
        .iter()
        .map(|p| {
            free_path
                .iter()
                .map(|q| p.distance(*q))
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max);
    assert!(apart > 5.0, "the paths lie at most {apart} cm apart");
}

/// The thesis's Fig. 16: "in Panel A, the lower arm was mostly at risk of collision … In Panel
/// B, however, the upper arm was also at risk". The straight move past the small obstacle
/// touches it with the forearm alone; past the large one with the forearm and then the upper
/// arm too.
#[test]
fn fig16_the_small_obstacle_puts_the_forearm_at_risk_and_the_large_one_the_upper_arm_too() {
    let at_risk = |name: &str| {
        let (task, outcome) = solve(&scenario(name));
        parts_at_risk(&task, &outcome)
    };
    assert_eq!(
        at_risk("fig16-small-obstacle"),
        [2],
        "the small one: the forearm only"
    );
    assert_eq!(
        at_risk("fig16-large-obstacle"),
        [2, 1],
        "the large one: the forearm, then the upper arm too"
    );
}

#[test]
fn fig17_rectangles_and_circles_are_both_avoided_through_a_via_point() {
    for name in ["fig17-circle", "fig17-rect"] {
        let (task, outcome) = solve(&scenario(name));
        let avoidance = outcome.avoidance.as_ref().unwrap();
        assert!(
            avoidance.straight.as_ref().unwrap().1.is_some(),
            "{name}: the straight move collides"
        );
        assert_eq!(avoidance.via_steps.len(), 1, "{name}");
        assert_eq!(
            avoidance.via_steps[0].via.method,
            ViaMethod::Beams,
            "{name}"
        );
        assert_collision_free(&task, &outcome);
    }
    let at_risk = |name: &str| {
        let (_, outcome) = solve(&scenario(name));
        let avoidance = outcome.avoidance.unwrap();
        avoidance.straight.unwrap().1.unwrap().hit.segment
    };
    assert_ne!(
        at_risk("fig17-rect"),
        at_risk("fig17-circle"),
        "different body parts are at risk"
    );
}

/// Fig. 17's figure, drawn where the movement ends, keeps off the obstacle: every limb's gap
/// from it is at least the drawn limb's half-width. With lines for limbs, the upper arm passed
/// the square's corner by 0.9 cm and was drawn across it, so the square's reach plans with
/// limbs 1 cm thick (docs/model.md §8).
#[test]
fn fig17s_figure_as_drawn_keeps_off_the_obstacle() {
    for name in ["fig17-circle", "fig17-rect"] {
        let (task, outcome) = solve(&scenario(name));
        let end = outcome.trajectory.samples.last().unwrap().posture;
        let joints = task.body.joints(&end);
        for (k, pair) in joints.0[..4].windows(2).enumerate() {
            let gap = (0..=400)
                .map(|i| pair[0].lerp(pair[1], f64::from(i) / 400.0))
                .map(|p| task.obstacles[0].gap(p))
                .fold(f64::INFINITY, f64::min);
            assert!(
                gap >= LIMB_RADIUS,
                "{name}: segment {k} is drawn {gap:.2} cm from the obstacle"
            );
        }
    }
}

/// Checks a reach around the obstacle on `side`: the avoidance side, the via point and the
/// hand's closest approach to the obstacle all lie on that side of the JTO line.
fn assert_goes_around(name: &str, side: Side) {
    let (task, outcome) = solve(&scenario(name));
    assert_collision_free(&task, &outcome);
    let avoidance = outcome.avoidance.as_ref().unwrap();
    let step = &avoidance.via_steps[0];
    assert_eq!(step.side, side);
    assert!(side.sign() * step.jto.offset(step.via.point) > 0.0);
    let centre = task.obstacles[0].center();
    let closest = outcome
        .trajectory
        .contact_path()
        .into_iter()
        .min_by(|a, b| a.distance(centre).total_cmp(&b.distance(centre)))
        .unwrap();
    assert!(
        side.sign() * step.jto.offset(closest) > 0.0,
        "the hand passes the obstacle on the other side"
    );
}

#[test]
fn fig18_reaching_under_an_obstacle() {
    assert_goes_around("fig18-reaching-under", Side::Below);
}

/// Fig. 19 goes over its circle, and its via point lies clear of the figure's joints where the
/// reach ends: the first scenario's via point lay 2 cm from the elbow, under its disc.
#[test]
fn fig19_reaching_over_a_circular_obstacle() {
    let s = scenario("fig19-reaching-over");
    assert!(matches!(s.obstacles[..], [ObstacleSpec::Circle(_)]));
    assert_goes_around("fig19-reaching-over", Side::Above);
    let (task, outcome) = solve(&s);
    let via = outcome.avoidance.as_ref().unwrap().via_steps[0].via.point;
    let end = outcome.trajectory.samples.last().unwrap().posture;
    let joints = task.body.joints(&end);
    let nearest = joints.0[..3]
        .iter()
        .map(|j| j.distance(via))
        .fold(f64::INFINITY, f64::min);
    assert!(nearest > 8.0, "the via point {nearest:.1} cm from a joint");
}

#[test]
fn fig20_a_target_near_the_edge_of_the_work_space_is_insoluble_before_anything_moves() {
    let insoluble = scenario("fig20-insoluble");
    let target = DVec2::from_array(insoluble.target);
    assert!(
        target.length() > 0.85 * Body::default().reach(),
        "the target is near the edge of reach"
    );
    let (_, free) = solve(&without_obstacles(&insoluble));
    assert_eq!(free.status, ReachStatus::Reached);
    let (_, outcome) = solve(&insoluble);
    assert!(
        matches!(
            outcome.status,
            ReachStatus::Insoluble(Insoluble::NotWithinTolerance { .. })
        ),
        "{:?}",
        outcome.status
    );
    assert_eq!(
        outcome.trajectory.samples.len(),
        1,
        "reported before moving"
    );
    assert_eq!(outcome.movement_time, 0.0);
    assert_eq!(insoluble.params.acceptable_distance, 1.9, "A = 1.9 cm");
    let (task, _) = solve(&insoluble);
    let check = check::check(&task).unwrap();
    assert!(
        !check.within_a,
        "the check confirms: no posture within A is free"
    );
    let extremes = check
        .extremes
        .expect("the best posture touches the obstacle");
    for (name, extreme) in [("A", extremes.above), ("B", extremes.below)] {
        let extreme = extreme.unwrap_or_else(|| panic!("extreme posture {name}"));
        assert!(
            extreme.error > task.correction.acceptable_distance,
            "{name} misses A: {} cm",
            extreme.error
        );
    }
}

#[test]
fn several_obstacles_get_a_via_point_each_in_the_order_they_are_hit() {
    let path = format!(
        "{}/scenarios/multiple-obstacles.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let scenario = Scenario::from_json(&std::fs::read_to_string(path).unwrap()).unwrap();
    let (task, outcome) = solve(&scenario);
    let steps = &outcome.avoidance.as_ref().unwrap().via_steps;
    let served: Vec<usize> = steps.iter().map(|s| s.obstacle).collect();
    assert_eq!(served.len(), 2);
    assert_ne!(served[0], served[1]);
    assert_eq!(outcome.plans.len(), 3, "start → via → via → target");
    assert_collision_free(&task, &outcome);
}

#[test]
fn a_start_posture_touching_an_obstacle_is_an_error_naming_the_obstacle_and_segment() {
    let mut s = scenario("fig10-straight-move-collides");
    s.obstacles
        .push(reach::model::scenario::ObstacleSpec::Circle(
            reach::model::scenario::CircleSpec {
                center: [20.0, 17.0],
                radius: 3.0,
            },
        ));
    let err = s.to_task().unwrap().plan(false).unwrap_err();
    assert_eq!(err.field, "obstacles[1]");
    assert!(err.problem.contains("forearm"), "{}", err.problem);
}

#[test]
fn a_search_spread_over_steps_ends_where_planning_at_once_does() {
    use reach::model::job::{Job, PlanJob};
    for name in [
        "fig15-moving-the-via-point",
        "fig20-insoluble",
        "fig16-large-obstacle",
    ] {
        let (task, at_once) = solve(&scenario(name));
        let mut job = PlanJob::with_budget(task, true, 5_000).unwrap();
        let mut steps = 0;
        while !job.step() {
            let (done, total) = job.progress();
            assert!(done <= total);
            steps += 1;
        }
        assert!(steps > 1, "{name}");
        assert_eq!(job.finish().1, at_once, "{name}");
    }
}
