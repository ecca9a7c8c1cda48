//! Properties of obstacle avoidance over random scenarios: every reached movement misses every
//! obstacle when re-checked ten times finer with independent geometry, stays in the joint
//! ranges and ends within A; parry2d's limb–rectangle answer agrees with the thesis's eq. 14–19.
#![cfg(not(target_arch = "wasm32"))]

#[path = "support/recheck.rs"]
mod recheck;

use glam::DVec2;
use proptest::prelude::*;
use reach::model::Scenario;
use reach::model::obstacle::{Collider, Obstacle};
use reach::model::scenario::{CircleSpec, ObstacleSpec, RectSpec};
use reach::model::task::ReachStatus;

fn obstacle() -> impl Strategy<Value = ObstacleSpec> {
    let center = (20.0..100.0f64, -10.0..100.0f64).prop_map(|(x, y)| [x, y]);
    prop_oneof![
        (center.clone(), 2.0..15.0f64)
            .prop_map(|(center, radius)| ObstacleSpec::Circle(CircleSpec { center, radius })),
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
    #![proptest_config(ProptestConfig::with_cases(40))]

    #[test]
    fn every_reached_movement_misses_every_obstacle_when_checked_ten_times_finer(
        target in (25.0..115.0f64, -10.0..110.0f64),
        obstacles in prop::collection::vec(obstacle(), 1..3),
        seed in 0u64..1000,
        thickness in prop_oneof![Just(0.0), 0.0..3.0f64],
        tool in prop::option::of(0.0..20.0f64),
    ) {
        let mut scenario = Scenario { target: [target.0, target.1], obstacles, ..Scenario::default() };
        scenario.knowledge.count = Some(300);
        scenario.knowledge.seed = Some(seed);
        scenario.avoidance.limb_thickness = thickness;
        scenario.contact.tool = tool;
        let task = scenario.to_task().unwrap();
        let Ok(outcome) = task.plan(false) else {
            // The start posture touches one of the random obstacles: an input error.
            return Ok(());
        };
        if matches!(outcome.status, ReachStatus::Insoluble(_)) {
            prop_assert_eq!(outcome.trajectory.samples.len(), 1, "an insoluble task does not move");
            return Ok(());
        }
        // A target out of reach, with obstacles no stored posture touches, is not insoluble:
        // the body moves to the target posture as without them (docs/model.md §7), and must
        // miss them all the same.
        let within = outcome.status == ReachStatus::Reached;
        let samples = &outcome.trajectory.samples;
        // The independent check ignores thickness: thickened limbs that miss, miss thin ones too.
        let touch = recheck::movement_touch(&task, &outcome);
        prop_assert_eq!(touch, None);
        for s in samples {
            prop_assert!(task.body.check_posture(&s.posture, "sample").is_ok());
        }
        let end = samples.last().unwrap().contact;
        let ends_within = end.distance(task.target) <= task.correction.acceptable_distance + 1e-9;
        prop_assert_eq!(ends_within, within, "reached exactly when the hand ends within A");
    }

    #[test]
    fn parry_agrees_with_eq_14_to_19_on_limbs_against_rectangles(
        a in (-40.0..40.0f64, -40.0..40.0f64),
        b in (-40.0..40.0f64, -40.0..40.0f64),
        center in (-20.0..20.0f64, -20.0..20.0f64),
        size in (1.0..30.0f64, 1.0..30.0f64),
        angle in -180.0..180.0f64,
    ) {
        let (a, b) = (DVec2::new(a.0, a.1), DVec2::new(b.0, b.1));
        let (center, size) = (DVec2::new(center.0, center.1), DVec2::new(size.0, size.1));
        let rect = Obstacle::Rect { center, size, angle };
        let corners = recheck::rect_corners(center, size, angle);
        let crosses_a_side = (0..4).any(|i| recheck::segments_cross(a, b - a, corners[i], corners[(i + 1) % 4] - corners[i]));
        let parry = Collider::new(&[rect], 0.0).hit(&[(a, b)]).is_some();
        if crosses_a_side {
            prop_assert!(parry, "eq. 14–19 find a crossing that parry misses");
        }
        let wholly_inside = rect.contains(a) && rect.contains(b);
        prop_assert_eq!(parry, crosses_a_side || wholly_inside);
    }
}

#[test]
fn a_horizontal_limb_defeats_eq_18_but_not_parry() {
    // Eq. 18 divides by D1y, which is 0 for a horizontal limb; parry answers all the same.
    let rect = Obstacle::Rect {
        center: DVec2::new(0.0, 0.0),
        size: DVec2::new(4.0, 4.0),
        angle: 0.0,
    };
    let limb = (DVec2::new(-10.0, 1.0), DVec2::new(10.0, 1.0));
    let d1 = limb.1 - limb.0;
    assert_eq!(d1.y, 0.0);
    assert!(Collider::new(&[rect], 0.0).hit(&[limb]).is_some());
    // A limb wholly inside crosses no side, so eq. 14–19 alone would miss it.
    let inside = (DVec2::new(-1.0, 0.0), DVec2::new(1.0, 0.5));
    let corners = recheck::rect_corners(DVec2::ZERO, DVec2::new(4.0, 4.0), 0.0);
    assert!(!(0..4).any(|i| recheck::segments_cross(
        inside.0,
        inside.1 - inside.0,
        corners[i],
        corners[(i + 1) % 4] - corners[i]
    )));
    assert!(Collider::new(&[rect], 0.0).hit(&[inside]).is_some());
}

#[test]
fn among_two_hundred_random_scenarios_some_need_a_via_point_and_every_reached_one_is_clear() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
    let (mut through_via, mut reached) = (0, 0);
    for _ in 0..200 {
        let center = [rng.random_range(25.0..90.0), rng.random_range(0.0..90.0)];
        let obstacle = if rng.random_bool(0.5) {
            ObstacleSpec::Circle(CircleSpec {
                center,
                radius: rng.random_range(3.0..12.0),
            })
        } else {
            ObstacleSpec::Rect(RectSpec {
                center,
                size: [rng.random_range(3.0..20.0), rng.random_range(3.0..20.0)],
                angle: rng.random_range(0.0..90.0),
            })
        };
        let target = [rng.random_range(30.0..100.0), rng.random_range(0.0..100.0)];
        let scenario = Scenario {
            target,
            obstacles: vec![obstacle],
            ..Scenario::default()
        };
        let task = scenario.to_task().unwrap();
        let Ok(outcome) = task.plan(false) else {
            continue;
        };
        if outcome.status != ReachStatus::Reached {
            continue;
        }
        reached += 1;
        through_via += usize::from(!outcome.avoidance.as_ref().unwrap().via_steps.is_empty());
        let touch = recheck::movement_touch(&task, &outcome);
        assert_eq!(touch, None, "{scenario:?}");
    }
    assert!(
        reached >= 60 && through_via >= 8,
        "{reached} reached, {through_via} through a via point"
    );
}
