//! The model and the view in real headless Chromium (wasm32), checked against the same values
//! as natively: forward kinematics (eq. 1–2) and the world-to-pixel map.
#![cfg(target_arch = "wasm32")]

use glam::DVec2;
use reach::model::body::DEFAULT_START;
use reach::model::{Body, Posture};
use reach::render::{Scene, View};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

#[wasm_bindgen_test]
fn the_default_posture_puts_the_fingertip_at_45_17_in_the_browser() {
    let tip = Body::default().joints(&DEFAULT_START).fingertip();
    assert!((tip - DVec2::new(45.0, 17.0)).length() < 1e-12, "{tip}");
}

#[wasm_bindgen_test]
fn forward_kinematics_in_the_browser_matches_the_native_digits() {
    // What the native build gives for this posture (tests/kinematics.rs checks the same digits).
    let tip = Body::default()
        .joints(&Posture([61.25, 247.5, 38.75]))
        .fingertip();
    let native = DVec2::new(88.63823334844031, 8.360367216095652);
    assert!((tip - native).length() < 1e-9, "{tip} vs {native}");
}

#[wasm_bindgen_test]
fn the_view_fits_the_workspace_in_the_browser() {
    let (min, max) = Scene::workspace(&Body::default());
    let view = View::fit(min, max, [800, 600], 10.0);
    let corner = view.to_px(DVec2::new(min.x, max.y));
    assert!(corner.x >= 9.999 && corner.y >= 9.999, "{corner}");
    assert!((view.to_world(view.to_px(max)) - max).length() < 1e-9);
}

#[path = "support/golden.rs"]
mod golden;

#[wasm_bindgen_test]
fn the_browser_reproduces_the_native_golden_plan_to_within_1e_9() {
    use reach::model::Scenario;
    use reach::model::report::PlanReport;
    let task = Scenario::from_json(golden::SCENARIO)
        .unwrap()
        .to_task()
        .unwrap();
    let report = PlanReport::new(&task, &task.plan(true).unwrap());
    let found = serde_json::to_value(&report).unwrap();
    let expected: serde_json::Value = serde_json::from_str(golden::PLAN).unwrap();
    if let Some(difference) = golden::first_difference(&found, &expected, 1e-9, "plan") {
        panic!("{difference}");
    }
}

/// Plans `scenario` in the browser and compares its summary with the native golden one.
fn assert_the_browser_matches_the_golden_summary(scenario: &str, golden_plan: &str) {
    use reach::model::Scenario;
    use reach::model::report::PlanReport;
    let task = Scenario::from_json(scenario).unwrap().to_task().unwrap();
    let report = PlanReport::new(&task, &task.plan(true).unwrap());
    let found = golden::summary(&serde_json::to_value(&report).unwrap());
    let expected: serde_json::Value = serde_json::from_str(golden_plan).unwrap();
    if let Some(difference) = golden::first_difference(&found, &expected, 1e-9, "plan") {
        panic!("{difference}");
    }
}

#[wasm_bindgen_test]
fn the_browser_reproduces_the_native_golden_obstacle_plan_to_within_1e_9() {
    assert_the_browser_matches_the_golden_summary(golden::OBSTACLE_SCENARIO, golden::OBSTACLE_PLAN);
}

/// 20 cycles of eq. 12 that never settle carry a last-bit difference in sin or cos into degrees
/// of target posture: this plan fails here unless both builds use one libm (docs/model.md §2).
#[wasm_bindgen_test]
fn the_browser_reproduces_the_native_slowly_converging_plan_to_within_1e_9() {
    assert_the_browser_matches_the_golden_summary(golden::SLOW_SCENARIO, golden::SLOW_PLAN);
}
