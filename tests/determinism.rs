//! Same seed, same result: a scenario planned twice gives identical JSON, and the native build
//! reproduces the golden plan (which tests/web.rs also checks in the browser).
#![cfg(not(target_arch = "wasm32"))]

#[path = "support/golden.rs"]
mod golden;

use reach::model::Scenario;
use reach::model::report::PlanReport;

fn plan_value(text: &str) -> serde_json::Value {
    serde_json::from_str(&plan_json(text)).unwrap()
}

fn plan_json(text: &str) -> String {
    let task = Scenario::from_json(text).unwrap().to_task().unwrap();
    PlanReport::new(&task, &task.plan(true).unwrap()).to_json()
}

#[test]
fn the_same_scenario_twice_gives_identical_json() {
    assert_eq!(plan_json(golden::SCENARIO), plan_json(golden::SCENARIO));
}

#[test]
fn another_seed_gives_another_knowledge_base_and_plan() {
    let other = golden::SCENARIO.replace("\"seed\": 7", "\"seed\": 8");
    assert_ne!(other, golden::SCENARIO);
    assert_ne!(plan_json(&other), plan_json(golden::SCENARIO));
}

#[test]
fn the_native_plan_matches_the_golden_plan() {
    let found: serde_json::Value = serde_json::from_str(&plan_json(golden::SCENARIO)).unwrap();
    let expected: serde_json::Value = serde_json::from_str(golden::PLAN).unwrap();
    assert_eq!(expected["status"], "reached");
    assert!(
        expected["cycles"].as_u64().unwrap() > 1,
        "the golden plan exercises correction"
    );
    if let Some(difference) = golden::first_difference(&found, &expected, 1e-9, "plan") {
        panic!("{difference}");
    }
}

#[test]
fn the_native_obstacle_plan_matches_the_golden_summary() {
    let found = golden::summary(&plan_value(golden::OBSTACLE_SCENARIO));
    if std::env::var_os("REACH_WRITE_GOLDEN").is_some() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/golden/obstacle-plan.json"
        );
        std::fs::write(path, serde_json::to_string(&found).unwrap()).unwrap();
    }
    let expected: serde_json::Value = serde_json::from_str(golden::OBSTACLE_PLAN).unwrap();
    assert_eq!(
        expected["avoidance"]["stage"], "delay",
        "the golden plan goes through a via point"
    );
    if let Some(difference) = golden::first_difference(&found, &expected, 1e-9, "plan") {
        panic!("{difference}");
    }
}
