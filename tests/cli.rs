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
        Some("presentation,share_near,first_error,replaced")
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
        (
            r#"{"obstacles": [{"circle": {"center": [50, 50], "radius": -1}}]}"#,
            "obstacles[0].radius",
        ),
        (
            r#"{"obstacles": [{"rect": {"center": [50, 50], "size": [0, 5]}}]}"#,
            "obstacles[0].size",
        ),
        (
            r#"{"obstacles": [{"rect": {"center": [50, 50], "size": [5, 5], "angle": 1e9}}]}"#,
            "obstacles[0].angle",
        ),
        (
            r#"{"obstacles": [{"triangle": {"center": [50, 50]}}]}"#,
            "obstacles[0]",
        ),
        (
            r#"{"obstacles": [{"circle": {"center": [20, 17], "radius": 3}}]}"#,
            "obstacles[0]",
        ),
        (r#"{"avoidance": {"delay": 1.5}}"#, "avoidance.delay"),
        (
            r#"{"avoidance": {"clearance_step": 0}}"#,
            "avoidance.clearance_step",
        ),
        (
            r#"{"avoidance": {"clearance": 10, "max_clearance": 5}}"#,
            "avoidance.max_clearance",
        ),
        (
            r#"{"avoidance": {"limb_thickness": -1}}"#,
            "avoidance.limb_thickness",
        ),
        (
            r#"{"avoidance": {"partition_by": "luck"}}"#,
            "avoidance.partition_by",
        ),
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
fn a_start_posture_touching_an_obstacle_names_the_obstacle_and_the_segment() {
    let output = plan_stdin(
        r#"{"obstacles": [{"circle": {"center": [90, 90], "radius": 5}}, {"circle": {"center": [20, 17], "radius": 3}}]}"#,
    );
    assert_rejected(&output, "obstacles[1]");
    assert!(String::from_utf8_lossy(&output.stderr).contains("forearm"));
}

#[test]
fn plan_reports_avoidance_and_every_attempt() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/figures");
    let output = reach(
        &[
            "plan",
            dir.join("fig14-changing-the-delay.json").to_str().unwrap(),
        ],
        None,
    );
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(json["status"], "reached");
    let avoidance = &json["avoidance"];
    assert_eq!(avoidance["stage"], "delay");
    assert!(avoidance["side"] == "above" || avoidance["side"] == "below");
    assert_eq!(avoidance["via_points"][0]["obstacle"], 0);
    assert!(avoidance["delay"].as_f64().unwrap() > 0.1);
    assert!(!avoidance["straight"]["collision"].is_null());
    let attempts = json["attempts"].as_array().unwrap();
    assert!(attempts.len() >= 2);
    let failed = &attempts[0]["collision"];
    assert!(failed["segment"].is_string() && failed["obstacle"] == 0 && failed["t_ms"].is_number());
    assert!(attempts.last().unwrap()["collision"].is_null());

    let output = reach(
        &["plan", dir.join("fig20-insoluble.json").to_str().unwrap()],
        None,
    );
    assert!(output.status.success());
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(json["status"], "insoluble");
    assert_eq!(json["reason"]["failed_step"], "target_posture");
    assert_eq!(
        json["reason"]["code"],
        "target_posture_not_within_tolerance"
    );
    assert_eq!(json["trajectory"]["t_ms"].as_array().unwrap().len(), 1);
}

#[test]
fn every_example_scenario_plans() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut count = 0;
    let files = std::fs::read_dir(&root)
        .unwrap()
        .chain(std::fs::read_dir(root.join("figures")).unwrap());
    for entry in files {
        let path = entry.unwrap().path();
        if path.is_dir() {
            continue;
        }
        let output = reach(&["plan", path.to_str().unwrap()], None);
        assert!(
            output.status.success(),
            "{}: {}",
            path.display(),
            String::from_utf8_lossy(&output.stderr)
        );
        count += 1;
    }
    assert!(count >= 20, "only {count} example scenarios");
}

#[test]
fn check_adds_the_ground_truth_and_the_verdict() {
    let fig20 = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/figures/fig20-insoluble.json"
    );
    let output = reach(&["plan", "--check", fig20], None);
    assert!(output.status.success());
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let check = &json["check"];
    assert_eq!(check["within_a"], false);
    assert!(check["closest"]["error"].as_f64().unwrap() > 1.9);
    assert_eq!(check["closest"]["posture"].as_array().unwrap().len(), 3);
    assert!(check["extremes"]["above"]["error"].as_f64().unwrap() > 1.9);
    assert!(check["extremes"]["below"]["error"].as_f64().unwrap() > 1.9);
    assert_eq!(check["path"]["exists"], false);
    assert_eq!(check["verdict"], "confirmed_no_posture");
    let sentence = check["sentence"].as_str().unwrap();
    assert!(
        sentence.starts_with(
            "insoluble — confirmed: no collision-free posture comes within A (closest "
        ),
        "{sentence}"
    );

    let output = plan_stdin(
        r#"{"target": [70, 20], "obstacles": [{"circle": {"center": [60, 25], "radius": 3}}]}"#,
    );
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert!(json.get("check").is_none(), "only with --check");
    let output = reach(
        &["plan", "--check", "-"],
        Some(
            r#"{"target": [70, 20], "obstacles": [{"circle": {"center": [60, 25], "radius": 3}}]}"#,
        ),
    );
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let path = json["check"]["path"]["postures"].as_array().unwrap();
    assert_eq!(json["check"]["path"]["exists"], !path.is_empty());
    assert_eq!(json["check"]["within_a"], true);
    assert_rejected(
        &reach(
            &["plan", "--check", "-"],
            Some(r#"{"start": [90, 100, 90]}"#),
        ),
        "start[1]",
    );
}
