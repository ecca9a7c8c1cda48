//! The `reach` command: plans, knowledge bases and experiments from the command line; every
//! class of bad input exits with status 2 and one line naming the field and the problem.
#![cfg(not(target_arch = "wasm32"))]

use std::io::Write;
use std::process::{Command, Output, Stdio};

fn reach(args: &[&str], stdin: Option<&str>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_reach"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the reach binary runs");
    let mut input = child.stdin.take().unwrap();
    input.write_all(stdin.unwrap_or("").as_bytes()).unwrap();
    drop(input);
    child.wait_with_output().unwrap()
}

fn plan_stdin(scenario: &str) -> Output {
    reach(&["plan", "-"], Some(scenario))
}

/// Checks that bad input gave exit status 2 and one line of stderr naming `field`.
fn assert_rejected(output: &Output, field: &str) {
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "stderr: {stderr}");
    assert_eq!(
        stderr.lines().count(),
        1,
        "one line, no panic trace: {stderr}"
    );
    assert!(stderr.starts_with(&format!("reach: {field}: ")), "{stderr}");
    assert!(output.stdout.is_empty());
}

#[test]
fn plan_prints_the_result_as_json() {
    let output = plan_stdin(r#"{"target": [60, 45]}"#);
    assert!(output.status.success());
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(json["status"], "reached");
    for field in [
        "target_posture",
        "contact",
        "spatial_error",
        "cycles",
        "history",
        "movement_time",
    ] {
        assert!(!json[field].is_null(), "{field} is missing");
    }
    let trajectory = &json["trajectory"];
    let n = trajectory["t_ms"].as_array().unwrap().len();
    assert!(n > 10);
    assert_eq!(trajectory["postures"].as_array().unwrap().len(), n);
    assert_eq!(trajectory["joints"].as_array().unwrap().len(), n);
    assert!(json.get("weights").is_none());
}

#[test]
fn plan_reports_a_target_out_of_reach_as_not_within_tolerance() {
    let output = plan_stdin(r#"{"target": [200, 0]}"#);
    assert!(output.status.success());
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(json["status"], "not_within_tolerance");
    assert_eq!(json["cycles"], 20);
}

#[test]
fn weights_adds_every_stored_postures_weight() {
    let output = reach(
        &["plan", "--weights", "-"],
        Some(r#"{"knowledge": {"count": 50}}"#),
    );
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let weights: Vec<f64> = serde_json::from_value(json["weights"].clone()).unwrap();
    assert_eq!(weights.len(), 50);
    assert!((weights.iter().sum::<f64>() - 1.0).abs() < 1e-9);
}

#[test]
fn plan_reads_a_file() {
    let dir = std::env::temp_dir().join(format!("reach-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("scenario.json");
    std::fs::write(&file, r#"{"params": {"mode": "overt"}}"#).unwrap();
    let output = reach(&["plan", file.to_str().unwrap()], None);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert_rejected(
        &reach(&["plan", dir.join("missing.json").to_str().unwrap()], None),
        dir.join("missing.json").to_str().unwrap(),
    );
}

#[test]
fn kb_prints_postures_and_contact_locations_as_json_or_csv() {
    let scenario = r#"{"knowledge": {"count": 30, "seed": 3}}"#;
    let json: serde_json::Value =
        serde_json::from_slice(&reach(&["kb", "-"], Some(scenario)).stdout).unwrap();
    assert_eq!(json["postures"].as_array().unwrap().len(), 30);
    assert_eq!(json["contact"].as_array().unwrap().len(), 30);
    let csv =
        String::from_utf8(reach(&["kb", "--format", "csv", "-"], Some(scenario)).stdout).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "index,hip,shoulder,elbow,x,y");
    assert_eq!(lines.len(), 31);
    let first: Vec<f64> = lines[1].split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(first[1], json["postures"][0][0].as_f64().unwrap());
    assert_eq!(first[4], json["contact"][0][0].as_f64().unwrap());
}

#[test]
fn experiments_print_csv() {
    let postures = reach(
        &[
            "experiment",
            "postures",
            "--targets",
            "5",
            "--trials",
            "1",
            "--counts",
            "20,80",
        ],
        None,
    );
    assert!(postures.status.success());
    let csv = String::from_utf8(postures.stdout).unwrap();
    assert_eq!(
        csv.lines().next(),
        Some("count,mean_cycles,mean_first_error,not_within_tolerance,plans")
    );
    assert_eq!(csv.lines().count(), 3);
    let learning = reach(
        &["experiment", "learning", "--trials", "20", "--every", "10"],
        None,
    );
    let csv = String::from_utf8(learning.stdout).unwrap();
    assert_eq!(
        csv.lines().next(),
        Some("presentation,share_near,first_error")
    );
    assert_eq!(csv.lines().count(), 4);
    let locations = reach(
        &["experiment", "learning", "--trials", "5", "--locations"],
        None,
    );
    let csv = String::from_utf8(locations.stdout).unwrap();
    assert_eq!(csv.lines().count(), 1 + 2 * 600);
}

#[test]
fn every_class_of_bad_input_exits_2_naming_the_field() {
    let cases = [
        (r#"{"target": [1e999, 0]}"#, "target[0]"),
        (r#"{"target": [1e9, 0]}"#, "target"),
        (r#"{"start": [90, 100, 90]}"#, "start[1]"),
        (r#"{"start": [90, 180, -10]}"#, "start[2]"),
        (
            r#"{"body": {"segments": [50, -33, 45]}}"#,
            "body.segments[1]",
        ),
        (
            r#"{"body": {"limits": [[110, 30], [120, 360], [0, 150]]}}"#,
            "body.limits[0]",
        ),
        (r#"{"params": {"w_d": 1.5}}"#, "params.w_d"),
        (
            r#"{"params": {"expense": [207.2, 500, 196.9]}}"#,
            "params.expense[1]",
        ),
        (
            r#"{"params": {"acceptable_distance": -1}}"#,
            "params.acceptable_distance",
        ),
        (r#"{"params": {"max_cycles": 0}}"#, "params.max_cycles"),
        (
            r#"{"params": {"movement_time": 0}}"#,
            "params.movement_time",
        ),
        (r#"{"params": {"mode": "sideways"}}"#, "params.mode"),
        (r#"{"knowledge": {"count": 2000000}}"#, "knowledge.count"),
        (
            r#"{"knowledge": {"postures": [[90, 180, 90], [10, 180, 90]]}}"#,
            "knowledge.postures[1][0]",
        ),
        (r#"{"contact": {"segment": 5}}"#, "contact.segment"),
        (r#"{"contact": {"tool": -2}}"#, "contact.tool"),
        (r#"{"targett": [1, 2]}"#, "targett"),
        (r#"{"target": [1, 2"#, "target"),
        ("not json", "scenario"),
        ("", "scenario"),
    ];
    for (scenario, field) in cases {
        assert_rejected(&plan_stdin(scenario), field);
    }
    assert_rejected(
        &reach(&["kb", "-"], Some(r#"{"knowledge": {"count": 0}}"#)),
        "knowledge.count",
    );
    assert_rejected(
        &reach(&["experiment", "postures", "--targets", "0"], None),
        "targets",
    );
    assert_rejected(
        &reach(
            &["experiment", "learning", "--spread=-1", "--targets", "3"],
            None,
        ),
        "spread",
    );
    assert_rejected(&reach(&["plan"], None), "arguments");
    assert_rejected(
        &reach(&["experiment", "postures", "--targets", "many"], None),
        "arguments",
    );
}

#[test]
fn every_example_scenario_plans() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut count = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let output = reach(&["plan", path.to_str().unwrap()], None);
        assert!(
            output.status.success(),
            "{}: {}",
            path.display(),
            String::from_utf8_lossy(&output.stderr)
        );
        count += 1;
    }
    assert!(count >= 5, "only {count} example scenarios");
}
