//! Every input is safe: the hostile and careless inputs of issue 13, each refused with one
//! short line naming the field or planned within the documented bounds (README "What is
//! refused, and why").
#![cfg(not(target_arch = "wasm32"))]

#[path = "support/recheck.rs"]
mod recheck;
#[path = "support/run.rs"]
mod run;

use std::process::Output;

use reach::model::avoidance::{ATTEMPT_PATH_POINTS, Stage};
use reach::model::bounds::SearchSize;
use reach::model::movement::{MAX_SAMPLE_STEP, MAX_SAMPLES};
use reach::model::report::PlanReport;
use reach::model::task::ReachStatus;
use reach::model::{Scenario, Task};

/// `reach` with `args`, given `stdin` on standard input.
fn reach(args: &[&str], stdin: &str) -> Output {
    run::reach(args, Some(stdin))
}

/// Exit status 2 and one short printable line of stderr naming `field`; returns the line.
fn assert_refused(output: &Output, field: &str) -> String {
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert_eq!(output.status.code(), Some(2), "stderr: {stderr:.500}");
    let line = stderr.strip_suffix('\n').expect("a line");
    assert!(!line.chars().any(char::is_control), "{line:.500?}");
    assert!(line.chars().count() <= 600, "{} characters", line.len());
    assert!(
        line.starts_with(&format!("reach: {field}: ")),
        "{line:.500}"
    );
    assert!(output.stdout.is_empty());
    line.to_owned()
}

fn plan(text: &str) -> (Task, reach::model::task::Outcome) {
    let task = Scenario::from_json(text).unwrap().to_task().unwrap();
    let outcome = task.plan(false).unwrap();
    (task, outcome)
}

fn corpus(name: &str) -> String {
    let path = format!(
        "{}/tests/fuzz-corpus/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(path).unwrap()
}

/// The worst body the ranges allow (500 cm segments and tool, ±720° joints) turning every
/// joint two full turns: the movement is capped at the documented number of samples, with a
/// longer step that it records.
#[test]
fn the_largest_movement_is_capped_at_the_documented_samples() {
    let (_, outcome) = plan(
        r#"{"body": {"segments": [500, 500, 500], "limits": [[-720, 720], [-720, 720], [-720, 720]]},
            "start": [-720, -720, -720], "target": [2000, 0], "contact": {"tool": 500},
            "params": {"acceptable_distance": 100000}}"#,
    );
    let trajectory = &outcome.trajectory;
    let samples = trajectory.samples.len();
    assert!(
        samples <= MAX_SAMPLES && samples > MAX_SAMPLES - 10,
        "{samples}: the cap was needed"
    );
    assert!(trajectory.max_step > 10.0 * MAX_SAMPLE_STEP);
    let last = trajectory.samples.last().unwrap();
    assert!((last.t_ms - outcome.movement_time).abs() < 1e-6);
}

/// The same body searching a hundred clearances around an obstacle, insoluble (the input
/// that took 3.5 GB): every movement tried shares the search's samples, attempts keep a short
/// path, and the whole report stays a few megabytes.
#[test]
fn the_largest_search_plans_in_bounded_samples_and_output() {
    let (task, outcome) = plan(&corpus("big-body-one-obstacle"));
    let avoidance = outcome.avoidance.as_ref().unwrap();
    let size = SearchSize::new(task.obstacles.len(), &task.avoidance);
    // One side's search, then the other side's (docs/model.md §7), each with up to two via
    // points around the obstacle.
    assert_eq!(size.movements, 2 * (1 + 2 * 1000));
    let straight = &avoidance.straight.as_ref().unwrap().0;
    assert!(straight.samples.len() <= size.samples_per_movement(1));
    assert!(straight.max_step > MAX_SAMPLE_STEP);
    assert_eq!(avoidance.attempts.len(), 2 * 1000);
    assert!(
        avoidance
            .attempts
            .iter()
            .all(|a| a.path.len() <= ATTEMPT_PATH_POINTS)
    );
    let json = PlanReport::new(&task, &outcome).to_json();
    assert!(json.len() < 20_000_000, "{} bytes", json.len());
}

/// A clearance search of 100 via points around the obstacle of Fig. 10 keeps each attempt's
/// movement as its motor plans and a short path; `--attempt N` prints one in full.
#[test]
fn a_long_clearance_search_keeps_attempts_small_and_prints_one_on_request() {
    let scenario = corpus("clearance-search-1000");
    let (task, outcome) = plan(&scenario);
    let attempts = &outcome.avoidance.as_ref().unwrap().attempts;
    let json = PlanReport::new(&task, &outcome).to_json();
    assert!(json.len() < 200 * attempts.len() * ATTEMPT_PATH_POINTS + 2_000_000);
    let output = reach(&["plan", "--attempt", "0", "-"], &scenario);
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let first = &report["attempts"][0];
    let samples = first["trajectory"]["t_ms"].as_array().unwrap().len();
    assert!(samples > first["path"].as_array().unwrap().len());
    assert!(report["attempts"][1].get("trajectory").is_none());
    let line = assert_refused(
        &reach(&["plan", "--attempt", "99999", "-"], &scenario),
        "attempt",
    );
    assert!(line.contains(&format!("there are {} attempts", attempts.len())));
}

#[test]
fn tiny_movement_times_are_refused_with_the_range() {
    for time in ["1e-308", "1e-300", "0.5"] {
        let scenario = format!(r#"{{"params": {{"movement_time": {time}}}}}"#);
        let line = assert_refused(&reach(&["plan", "-"], &scenario), "params.movement_time");
        assert!(line.contains("from 1 to 600000"), "{line}");
    }
}

#[test]
fn a_practice_spread_beyond_the_targets_range_is_refused() {
    let output = reach(
        &[
            "experiment",
            "learning",
            "--targets",
            "20",
            "--spread",
            "1e154",
        ],
        "",
    );
    assert_refused(&output, "spread");
}

/// With every expense factor 0, eq. 7 gives no time at all; the movement still takes the
/// shortest movement time, is sampled along its path, and so is seen to hit the obstacle of
/// Fig. 10 and goes around it.
#[test]
fn zero_expense_does_not_teleport_through_an_obstacle() {
    let (task, outcome) = plan(&corpus("zero-expense-fig10"));
    let avoidance = outcome.avoidance.as_ref().unwrap();
    let (straight, collision) = avoidance.straight.as_ref().unwrap();
    assert!(straight.samples.len() > 10);
    assert!(collision.is_some(), "the straight move hits the obstacle");
    assert_ne!(avoidance.stage, Some(Stage::Straight));
    assert!(outcome.movement_time >= 1.0);
    if outcome.status == ReachStatus::Reached {
        assert_eq!(recheck::movement_touch(&task, &outcome), None);
    }
}

#[test]
fn inputs_that_would_print_non_finite_numbers_are_refused() {
    assert_refused(
        &reach(&["plan", "-"], &corpus("tiny-forearm-tool")),
        "body.segments[2]",
    );
    assert_refused(
        &reach(&["plan", "-"], &corpus("movement-time-1e-300")),
        "params.movement_time",
    );
}

#[test]
fn arrays_are_not_read_as_objects_by_position() {
    for (scenario, field) in [
        ("[]", "scenario"),
        ("[{}, [90, 180, 90], [70, 20]]", "scenario"),
        (r#"{"contact": [2, 0.5], "params": [0.5]}"#, "contact"),
        (r#"{"params": [0.5]}"#, "params"),
        (
            r#"{"obstacles": [{"rect": [[50, 60], [5, 5], 0]}]}"#,
            "obstacles[0].rect",
        ),
    ] {
        let line = assert_refused(&reach(&["plan", "-"], scenario), field);
        assert!(line.contains("got an array"), "{line}");
    }
}

#[test]
fn messages_are_one_short_printable_line() {
    let line = assert_refused(&reach(&["plan", "-"], &corpus("key-with-newline")), "a\\nb");
    assert!(line.contains("unknown field"), "{line}");
    let line = assert_refused(
        &reach(&["plan", "-"], &corpus("key-with-control-bytes")),
        "\\u{1b}[31mred\\0",
    );
    assert!(!line.contains('\u{1b}'));
    let cut = format!("{}…", "k".repeat(80));
    let line = assert_refused(&reach(&["plan", "-"], &corpus("key-100000-chars")), &cut);
    assert!(line.contains(&format!("unknown field `{cut}`")), "{line}");
    let line = assert_refused(
        &reach(&["plan", "a\nb\u{1b}.json"], ""),
        "a\\nb\\u{1b}.json",
    );
    assert!(line.contains("could not be read"));
    let long = "9".repeat(5000);
    assert_refused(
        &reach(&["experiment", "postures", "--targets", &long], ""),
        "arguments",
    );
}

#[test]
fn a_hip_far_from_the_origin_is_refused() {
    let line = assert_refused(&reach(&["plan", "-"], &corpus("hip-far-away")), "body.hip");
    assert!(line.contains("within 100000 cm"), "{line}");
}

#[test]
fn the_target_option_takes_the_form_help_shows() {
    let help = String::from_utf8(reach(&["experiment", "learning", "--help"], "").stdout).unwrap();
    assert!(help.contains("78,50"), "{help}");
    let output = reach(
        &[
            "experiment",
            "learning",
            "--trials",
            "10",
            "--every",
            "5",
            "--target",
            "70,40",
        ],
        "",
    );
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert_eq!(String::from_utf8(output.stdout).unwrap().lines().count(), 4);
    let output = reach(
        &[
            "experiment",
            "learning",
            "--target",
            "-20,-5",
            "--trials",
            "5",
        ],
        "",
    );
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert_refused(
        &reach(&["experiment", "learning", "--target", "70"], ""),
        "target",
    );
}

#[test]
fn an_experiment_without_its_subcommand_says_what_is_missing() {
    let line = assert_refused(&reach(&["experiment"], ""), "arguments");
    assert!(
        line.contains("subcommand") && line.contains("postures"),
        "{line}"
    );
    let line = assert_refused(&reach(&[], ""), "arguments");
    assert!(
        line.contains("subcommand") && line.contains("plan"),
        "{line}"
    );
}

#[test]
fn experiments_that_would_run_for_hours_are_refused() {
    let line = assert_refused(
        &reach(&["experiment", "postures", "--trials", "100000"], ""),
        "trials",
    );
    assert!(line.contains("more than 3e9"), "{line}");
    let line = assert_refused(
        &reach(
            &[
                "experiment",
                "postures",
                "--counts",
                "500000",
                "--targets",
                "1000",
            ],
            "",
        ),
        "trials",
    );
    assert!(line.contains("posture costs"), "{line}");
}
