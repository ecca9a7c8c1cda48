//! A plan carried out a step at a time, as the page does (docs/model.md §9), is the plan made at
//! once, exactly: the same numbers, whatever the steps' budget, for the example scenarios and
//! for the heaviest scenarios the page opens (issue 13's links).

use reach::model::Scenario;
use reach::model::job::{Job, PlanJob};

/// Plans `json` at once and stepped with each budget; asserts the outcomes are equal.
fn stepped_as_at_once(name: &str, json: &str, budgets: &[usize]) {
    let task = Scenario::from_json(json).unwrap().to_task().unwrap();
    let at_once = task.plan(true).unwrap();
    for &budget in budgets {
        let mut job = PlanJob::with_budget(task.clone(), true, budget).unwrap();
        let mut steps = 1;
        while !job.step() {
            steps += 1;
        }
        let (planned, outcome) = job.finish();
        assert_eq!(planned, task, "{name}");
        assert!(
            outcome == at_once,
            "{name}: the plan in {steps} steps of {budget} differs"
        );
    }
}

#[test]
fn every_example_scenario_plans_stepped_as_at_once() {
    for entry in std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "json") {
            let json = std::fs::read_to_string(&path).unwrap();
            stepped_as_at_once(&path.display().to_string(), &json, &[1, 777, 20_000]);
        }
    }
}

const OBSTACLE: &str = r#"{"rect": {"center": [21.8, 55.7], "size": [25.4, 23.7], "angle": 6}}"#;

#[test]
fn a_search_through_a_hundred_clearances_plans_stepped_as_at_once() {
    let json = format!(
        r#"{{"target": [100.2, 27.7], "obstacles": [{OBSTACLE}],
            "avoidance": {{"clearance": 0, "clearance_step": 0.4, "max_clearance": 39.6}}}}"#
    );
    stepped_as_at_once("100 clearances", &json, &[1, 5_000]);
}

#[test]
fn many_postures_among_many_obstacles_plan_stepped_as_at_once() {
    let rects: Vec<String> = (0..32)
        .map(|i| {
            let (x, y) = (-100 + 7 * (i % 8), 110 - 6 * (i / 8));
            format!(r#"{{"rect": {{"center": [{x}, {y}], "size": [3, 3], "angle": 0}}}}"#)
        })
        .collect();
    let json = format!(
        r#"{{"knowledge": {{"count": 6250}}, "obstacles": [{}]}}"#,
        rects.join(",")
    );
    stepped_as_at_once("6,250 postures, 32 obstacles", &json, &[1, 20_000]);
}

#[test]
fn a_large_knowledge_base_plans_stepped_as_at_once() {
    let json = format!(
        r#"{{"target": [100.2, 27.7], "obstacles": [{OBSTACLE}], "knowledge": {{"count": 20000, "seed": 1}}}}"#
    );
    stepped_as_at_once("20,000 postures, every via point", &json, &[1, 20_000]);
    stepped_as_at_once(
        "100,000 postures",
        r#"{"knowledge": {"count": 100000}}"#,
        &[1],
    );
}
