//! Instance generation and the verdicts around it (docs/model.md §4, §7): instance generation
//! brings reachable targets within A, "insoluble" comes only after every heuristic, an
//! obstacle no posture touches changes nothing, and every figure's via point comes from the
//! beams. (The sweep over random obstacle scenarios against the ground-truth check is in
//! `tests/verdicts.rs`.)
#![cfg(not(target_arch = "wasm32"))]

use reach::model::learning::reachable_targets;
use reach::model::obstacle::Collider;
use reach::model::planning::{RESTARTS, Refine};
use reach::model::scenario::{CircleSpec, ObstacleSpec};
use reach::model::task::{Outcome, ReachStatus};
use reach::model::via::ViaMethod;
use reach::model::{Body, Scenario, Task};

fn solve(scenario: &Scenario) -> (Task, Outcome) {
    let task = scenario.to_task().unwrap();
    let outcome = task.plan(false).unwrap();
    (task, outcome)
}

fn read(path: &str) -> Scenario {
    let path = format!("{}/{path}", env!("CARGO_MANIFEST_DIR"));
    Scenario::from_json(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn without_obstacles_instance_generation_brings_98_percent_of_reachable_targets_within_a() {
    let targets = reachable_targets(&Body::default(), 300, 3);
    let count = |refine: Refine| {
        let mut scenario = Scenario::default();
        scenario.params.refine = refine;
        targets
            .iter()
            .filter(|t| {
                scenario.target = t.to_array();
                solve(&scenario).1.status == ReachStatus::Reached
            })
            .count()
    };
    let (printed, refined) = (count(Refine::None), count(Refine::InstanceGeneration));
    println!(
        "within A at m = 600: eq. 12 as printed {printed}/300, with instance generation {refined}/300"
    );
    assert!(
        printed < 285,
        "eq. 12 as printed already meets A for {printed}"
    );
    assert!(
        refined >= 294,
        "instance generation meets A for only {refined}/300"
    );
}

#[test]
fn an_obstacle_no_stored_posture_touches_changes_nothing() {
    let behind = ObstacleSpec::Circle(CircleSpec {
        center: [-90.0, 40.0],
        radius: 8.0,
    });
    for refine in [Refine::None, Refine::InstanceGeneration] {
        for target in [[30.0, 60.0], [110.0, 20.0]] {
            let mut free = Scenario {
                target,
                ..Scenario::default()
            };
            free.params.refine = refine;
            let blocked = Scenario {
                obstacles: vec![behind.clone()],
                ..free.clone()
            };
            let (task, with) = solve(&blocked);
            let collider = Collider::new(&task.obstacles, 0.0);
            assert!(
                task.knowledge.postures().iter().all(|p| collider
                    .hit(&Collider::segments(
                        &task.body,
                        &task.body.joints(p),
                        &task.contact
                    ))
                    .is_none()),
                "the circle is out of every stored posture's way"
            );
            let (_, without) = solve(&free);
            assert_eq!(with.status, without.status, "{refine:?} {target:?}");
            assert_eq!(
                with.plan.as_ref().unwrap().final_cycle(),
                without.plan.as_ref().unwrap().final_cycle()
            );
            assert_eq!(with.trajectory, without.trajectory);
        }
    }
}

#[test]
fn every_figure_via_point_comes_from_the_beams() {
    let dir = format!("{}/scenarios/figures", env!("CARGO_MANIFEST_DIR"));
    let mut with_via = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        let (_, outcome) = solve(&Scenario::from_json(&text).unwrap());
        let Some(avoidance) = outcome.avoidance else {
            continue;
        };
        for step in &avoidance.via_steps {
            with_via += 1;
            assert_eq!(step.via.method, ViaMethod::Beams, "{}", path.display());
            assert_eq!(step.via.fallback, None);
        }
        for attempt in &avoidance.attempts {
            assert_eq!(attempt.via.method, ViaMethod::Beams, "{}", path.display());
        }
    }
    assert!(
        with_via >= 10,
        "only {with_via} figure scenarios have a via point"
    );
}

#[test]
fn an_insoluble_verdict_quotes_the_best_error_achieved_and_names_every_heuristic() {
    let (_, outcome) = solve(&read("scenarios/figures/fig20-insoluble.json"));
    let ReachStatus::Insoluble(why) = &outcome.status else {
        panic!("{:?}", outcome.status)
    };
    let plan = outcome.plan.as_ref().unwrap();
    let best = plan
        .history
        .iter()
        .map(|c| c.error)
        .fold(f64::INFINITY, f64::min);
    let adopted = plan.final_cycle().error;
    assert!(
        adopted <= best,
        "the refined posture is at least as good as every cycle"
    );
    assert!(
        why.explanation()
            .contains(&format!("misses by {adopted:.2} cm")),
        "{}",
        why.explanation()
    );
    let refinement = plan.refinement.as_ref().expect("instance generation ran");
    assert_eq!(
        refinement.generated,
        300 * (1 + RESTARTS as u32),
        "the whole budget, from the best cycle and from each restart"
    );
    let candidates = &outcome.avoidance.as_ref().unwrap().candidates;
    assert_eq!(candidates.len(), 2, "both classes were blended and refined");
    assert!(candidates.iter().all(|c| c.plan.refinement.is_some()));
}

#[test]
fn when_the_search_fails_on_one_side_the_other_sides_target_posture_is_weighed() {
    let (_, outcome) = solve(&read("scenarios/insoluble-after-search.json"));
    let avoidance = outcome.avoidance.as_ref().unwrap();
    let switch = avoidance
        .side_switch
        .as_ref()
        .expect("the other side was weighed");
    assert_ne!(switch.from, switch.candidate.side);
    assert!(!switch.won && outcome.status != ReachStatus::Reached);
    let text = switch.explanation();
    assert!(text.contains(switch.from.name()) && text.contains(switch.candidate.side.name()));
}

/// The thesis's very large obstacle: the hand in the lap under a table that reaches from 20 cm
/// in front of the hip to far beyond the reach, its top `top` cm above the hip, the target
/// 1 cm above the top. The reach succeeds, and every via point around the table lies above its
/// top and not behind the hip (docs/model.md §7).
fn reaches_onto_the_table(top: u32) {
    let (task, outcome) = solve(&read(&format!("scenarios/table-top-{top}.json")));
    assert_eq!(outcome.status, ReachStatus::Reached, "table top {top} cm");
    let hip = task.body.hip();
    for step in &outcome.avoidance.as_ref().unwrap().via_steps {
        let via = step.via.point;
        assert!(
            via.x >= hip.x && via.y > f64::from(top),
            "table top {top} cm: via point {via}"
        );
    }
}

#[test]
fn the_hand_in_the_lap_reaches_onto_a_table_25_cm_above_the_hip() {
    reaches_onto_the_table(25);
}

#[test]
fn the_hand_in_the_lap_reaches_onto_a_table_30_cm_above_the_hip() {
    reaches_onto_the_table(30);
}

#[test]
fn the_hand_in_the_lap_reaches_onto_a_table_35_cm_above_the_hip() {
    reaches_onto_the_table(35);
}
