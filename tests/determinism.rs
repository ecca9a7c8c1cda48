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

/// The summary of `scenario`'s plan; under `REACH_WRITE_GOLDEN` also written to
/// `tests/golden/{file}` (the comparison still reads the file as it was compiled in).
fn golden_summary(scenario: &str, file: &str) -> serde_json::Value {
    let found = golden::summary(&plan_value(scenario));
    if std::env::var_os("REACH_WRITE_GOLDEN").is_some() {
        let path = format!("{}/tests/golden/{file}", env!("CARGO_MANIFEST_DIR"));
        std::fs::write(path, serde_json::to_string(&found).unwrap()).unwrap();
    }
    found
}

#[test]
fn the_native_obstacle_plan_matches_the_golden_summary() {
    let found = golden_summary(golden::OBSTACLE_SCENARIO, "obstacle-plan.json");
    let expected: serde_json::Value = serde_json::from_str(golden::OBSTACLE_PLAN).unwrap();
    assert_eq!(
        expected["avoidance"]["stage"], "delay",
        "the golden plan goes through a via point"
    );
    if let Some(difference) = golden::first_difference(&found, &expected, 1e-9, "plan") {
        panic!("{difference}");
    }
}

#[test]
fn the_native_slowly_converging_plan_matches_the_golden_summary() {
    let found = golden_summary(golden::SLOW_SCENARIO, "slow-plan.json");
    let expected: serde_json::Value = serde_json::from_str(golden::SLOW_PLAN).unwrap();
    assert_eq!(
        expected["cycles"], 20,
        "the golden plan corrects for all 20 cycles"
    );
    if let Some(difference) = golden::first_difference(&found, &expected, 1e-9, "plan") {
        panic!("{difference}");
    }
}
