//! The input contract, fuzzed (README "What is refused, and why"): whatever JSON `reach plan`
//! is given, it either plans (exit 0) or refuses it (exit 2) with one short printable line
//! naming the field; every number it prints is finite; a reached movement starts at the start
//! posture, stays within the joint ranges, ends within A of the target and touches no
//! obstacle, re-checked by the independent geometry of `support/recheck.rs`.
//!
//! Inputs: arbitrary JSON values, valid scenarios with some part replaced by an arbitrary
//! value, and valid scenarios at the edges of the accepted ranges; plus the reproducers of
//! every input that once broke the contract (`tests/fuzz-corpus/*.json`), replayed through
//! the `reach` binary on every run. A normal run tries a few dozen cases of each kind; a long
//! one takes the count from the environment:
//!
//! ```sh
//! REACH_FUZZ_CASES=20000 cargo test --release --test fuzz
//! ```
//!
//! or for a time rather than a count (each kind new random cases in batches until the minutes
//! are up, `--nocapture` printing how many; four test threads, so that every kind runs for the
//! whole time at once, rather than two after the other two):
//!
//! ```sh
//! REACH_FUZZ_MINUTES=60 cargo test --release --test fuzz -- --nocapture --test-threads=4
//! ```
#![cfg(not(target_arch = "wasm32"))]

#[path = "support/recheck.rs"]
mod recheck;

use std::process::{Command, Stdio};

use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};
use reach::model::report::PlanReport;
use reach::model::task::ReachStatus;
use reach::model::{Body, ContactPoint, InputError, Posture, Scenario};
use serde_json::{Value, json};

/// The longest error line accepted (characters).
const MAX_LINE: usize = 600;

/// Cases of each kind: `REACH_FUZZ_CASES`, or a short run's.
fn cases(short: u32) -> u32 {
    std::env::var("REACH_FUZZ_CASES")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(short)
}

fn runner(short: u32) -> TestRunner {
    TestRunner::new(Config {
        cases: cases(short),
        failure_persistence: None,
        ..Config::default()
    })
}

/// An error as `reach` prints it must be one short printable line naming a field.
fn check_refusal(error: &InputError) -> Result<(), String> {
    let line = format!("reach: {error}");
    if line.chars().any(char::is_control) {
        return Err(format!("a control character in {line:?}"));
    }
    if line.chars().count() > MAX_LINE {
        return Err(format!("{} characters: {line:.200}", line.chars().count()));
    }
    if error.field.is_empty() || error.problem.is_empty() {
        return Err(format!("no field or no problem: {line}"));
    }
    Ok(())
}

/// Keys whose value may be null in a plan's report; any other null is a number that was not
/// finite (serde_json writes NaN and infinities as null).
const NULLABLE: [&str; 15] = [
    "reason",
    "target_posture",
    "contact",
    "spatial_error",
    "stage",
    "side",
    "straight",
    "delay",
    "clearance",
    "collision",
    "via_posture",
    "touching",
    "intersection",
    "refinement",
    "fallback",
];

fn check_finite(value: &Value, key: &str) -> Result<(), String> {
    match value {
        Value::Null if NULLABLE.contains(&key) => Ok(()),
        Value::Null => Err(format!("a null (non-finite) number at {key:?}")),
        Value::Array(items) => items.iter().try_for_each(|v| match v {
            Value::Null => Err(format!("a null (non-finite) number in {key:?}")),
            v => check_finite(v, key),
        }),
        Value::Object(map) => map.iter().try_for_each(|(k, v)| check_finite(v, k)),
        _ => Ok(()),
    }
}

/// What became of one input that kept the contract.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Verdict {
    Refused,
    Planned,
    Reached,
}

/// Plans `text` as `reach plan` does and checks the contract.
fn check(text: &str) -> Result<Verdict, String> {
    let task = match Scenario::from_json(text).and_then(|s| s.to_task()) {
        Ok(task) => task,
        Err(error) => return check_refusal(&error).map(|()| Verdict::Refused),
    };
    let outcome = match task.plan(false) {
        Ok(outcome) => outcome,
        Err(error) => return check_refusal(&error).map(|()| Verdict::Refused),
    };
    let report = PlanReport::new(&task, &outcome);
    let value: Value = serde_json::from_str(&report.to_json()).map_err(|e| e.to_string())?;
    check_finite(&value, "plan")?;
    let posture_known = report.target_posture.is_some();
    if report.contact.is_some() != posture_known || report.spatial_error.is_some() != posture_known
    {
        return Err("target posture, contact and spatial error are not all known".into());
    }
    if outcome.status != ReachStatus::Reached {
        return Ok(Verdict::Planned);
    }
    let samples = &outcome.trajectory.samples;
    let (first, last) = (samples.first(), samples.last());
    let (Some(first), Some(last)) = (first, last) else {
        return Err("a reached movement without samples".into());
    };
    if first.posture != task.start {
        return Err(format!("starts at {:?}", first.posture));
    }
    if let Some(s) = samples.iter().find(|s| !task.body.fits(&s.posture)) {
        return Err(format!("leaves the joint ranges at {:?}", s.posture));
    }
    let error = last.contact.distance(task.target);
    if error > task.correction.acceptable_distance + 1e-9 {
        return Err(format!("ends {error} cm from the target"));
    }
    if let Some(t) = recheck::movement_touch(&task, &outcome) {
        return Err(format!("touches an obstacle at {t} ms"));
    }
    Ok(Verdict::Reached)
}

/// How long a timed run lasts: `REACH_FUZZ_MINUTES`, if set.
fn minutes() -> Option<std::time::Duration> {
    let minutes: f64 = std::env::var("REACH_FUZZ_MINUTES").ok()?.parse().ok()?;
    Some(std::time::Duration::from_secs_f64(minutes * 60.0))
}

/// Checks `short` cases of `strategy` (or `REACH_FUZZ_CASES`, or batches of them until
/// `REACH_FUZZ_MINUTES` are up), and says how many were refused, planned and reached
/// (`--nocapture` shows it).
fn fuzz(name: &str, strategy: impl Strategy<Value = Value>, short: u32) {
    let tally = std::cell::RefCell::new(std::collections::BTreeMap::new());
    let started = std::time::Instant::now();
    loop {
        fuzz_batch(&strategy, short, &tally);
        if minutes().is_none_or(|m| started.elapsed() >= m) {
            break;
        }
    }
    eprintln!(
        "{name}: {:?} in {:.1} min",
        tally.borrow(),
        started.elapsed().as_secs_f64() / 60.0
    );
}

/// One run of [`runner`]'s cases of `strategy`, counted into `tally`; panics on the first
/// input that breaks the contract, naming it.
fn fuzz_batch(
    strategy: &impl Strategy<Value = Value>,
    short: u32,
    tally: &std::cell::RefCell<std::collections::BTreeMap<String, u32>>,
) {
    let result = runner(short).run(strategy, |value| {
        let text = value.to_string();
        let verdict =
            check(&text).map_err(|e| TestCaseError::fail(format!("{e}\n  input: {text:.2000}")))?;
        *tally
            .borrow_mut()
            .entry(format!("{verdict:?}"))
            .or_insert(0) += 1;
        Ok(())
    });
    if let Err(failure) = result {
        panic!("{failure}");
    }
}

/// Numbers at and beyond the edges of every range, and some ordinary ones.
fn number() -> impl Strategy<Value = Value> {
    prop_oneof![
        prop::sample::select(vec![
            0.0, -0.0, 1.0, -1.0, 0.5, 5e-324, 1e-300, 1e-9, 1e300, -1e300, 1e154, 1e5, -1e5,
            100_001.0, 500.0, 501.0, 720.0, -720.0, 1000.0, 222.0, 600_000.0, 1e6, 2e6,
        ])
        .prop_map(|x| json!(x)),
        (-1000.0..1000.0f64).prop_map(|x| json!(x)),
        (0u64..3_000_000).prop_map(|n| json!(n)),
        Just(json!(u64::MAX)),
        Just(json!(-1)),
    ]
}

/// Strings with what a message must not pass on: newlines, control bytes, long runs.
fn text() -> impl Strategy<Value = String> {
    prop_oneof![
        prop::sample::select(vec![
            "covert",
            "overt",
            "circle",
            "rect",
            "total_cost",
            "spatial_error",
            "w_d",
            "params",
            "body",
            "segments",
            "\n",
            "a\nb",
            "\u{1b}[31m",
            "\0",
            "\u{7f}",
            "\u{202e}",
            "",
        ])
        .prop_map(str::to_owned),
        "[a-z_]{0,12}",
        (1usize..2000).prop_map(|n| "x".repeat(n)),
        any::<String>(),
    ]
}

/// Arbitrary JSON, nested a few levels.
fn any_json() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        number(),
        text().prop_map(Value::String),
    ];
    leaf.prop_recursive(4, 48, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(Value::Array),
            prop::collection::vec((text(), inner), 0..6)
                .prop_map(|pairs| Value::Object(pairs.into_iter().collect())),
        ]
    })
}

/// A valid scenario, with a few obstacles, that plans quickly.
fn base_scenario() -> Value {
    json!({
        "body": { "segments": [50, 33, 45], "limits": [[30, 110], [120, 360], [0, 150]], "hip": [0, 0] },
        "start": [90, 180, 90],
        "target": [53.1, 55.6],
        "contact": {},
        "knowledge": { "count": 200, "seed": 1 },
        "params": { "w_d": 0.79, "expense": [207.2, 135.1, 196.9], "acceptable_distance": 1.14,
                    "beta": 0.5, "max_cycles": 20, "movement_time": null, "mode": "covert" },
        "obstacles": [ { "circle": { "center": [56.3, 44.4], "radius": 5.1 } },
                       { "rect": { "center": [70, 20], "size": [10, 30], "angle": 15 } } ],
        "avoidance": { "clearance": 5, "clearance_step": 5, "max_clearance": 40, "delay": null,
                       "limb_thickness": 0, "partition_by": "total_cost" }
    })
}

/// Every place in `value` that can be replaced: (path of keys and indices).
fn places(value: &Value, at: &mut Vec<String>, into: &mut Vec<Vec<String>>) {
    into.push(at.clone());
    let children: Vec<(String, &Value)> = match value {
        Value::Object(map) => map.iter().map(|(k, v)| (k.clone(), v)).collect(),
        Value::Array(items) => items
            .iter()
            .enumerate()
            .map(|(i, v)| (i.to_string(), v))
            .collect(),
        _ => Vec::new(),
    };
    for (key, child) in children {
        at.push(key);
        places(child, at, into);
        at.pop();
    }
}

fn replaced(mut value: Value, path: &[String], with: Value) -> Value {
    let mut slot = &mut value;
    for key in path {
        slot = match slot {
            Value::Object(map) => map.get_mut(key).expect("a place of this value"),
            Value::Array(items) => &mut items[key.parse::<usize>().expect("an index")],
            _ => unreachable!("places only lead into objects and arrays"),
        };
    }
    *slot = with;
    value
}

/// The base scenario with one part replaced by arbitrary JSON.
fn mutated_scenario() -> impl Strategy<Value = Value> {
    let base = base_scenario();
    let mut all = Vec::new();
    places(&base, &mut Vec::new(), &mut all);
    (prop::sample::select(all), any_json())
        .prop_map(move |(path, with)| replaced(base.clone(), &path, with))
}

/// Either end of a range, or a point inside it.
fn edge(low: f64, high: f64) -> impl Strategy<Value = f64> {
    prop_oneof![Just(low), Just(high), low..=high]
}

/// Valid scenarios at the edges of the accepted ranges: big and small bodies, wide joint
/// ranges, far hips, zero and largest expense, the shortest and longest movement times, long
/// searches; the target is where some posture within the ranges puts the contact point.
fn edge_scenario() -> impl Strategy<Value = Value> {
    let body = (
        prop::array::uniform3(edge(1.0, 500.0)),
        prop::array::uniform3((edge(-720.0, 0.0), edge(1.0, 720.0))),
        prop::array::uniform2(edge(-70_000.0, 70_000.0)),
    );
    let params = (
        prop::array::uniform3(edge(0.0, 222.0)),
        prop::option::of(edge(1.0, 600_000.0)),
        prop_oneof![Just(0.5), edge(0.0, 10.0)],
        1u32..60,
        prop_oneof![Just(0.79), edge(0.0, 1.0)],
        any::<bool>(),
    );
    let scene = (
        (
            prop::array::uniform3(0.0..=1.0f64),
            prop_oneof![Just(0.01), edge(0.0, 0.05)],
        ),
        prop::collection::vec((prop::array::uniform2(-1.0..1.0f64), 0.01..0.2f64), 0..4),
        prop::option::of(edge(0.0, 500.0)),
        (edge(0.0, 20.0), edge(0.5, 50.0), edge(0.0, 1.0)),
    );
    (body, params, scene, 1usize..300, any::<u64>()).prop_map(
        |((segments, limits, hip), params, scene, count, seed)| {
            let (expense, movement_time, beta, max_cycles, w_d, overt) = params;
            let ((aim, tolerance), obstacles, tool, (clearance, step, thickness)) = scene;
            let reach: f64 = segments.iter().sum();
            let at = |p: [f64; 2]| [hip[0] + p[0] * reach, hip[1] + p[1] * reach];
            let limits = limits.map(|(low, high)| [low, high]);
            let start = limits.map(|[low, high]| (low + high) / 2.0);
            let within = Posture(std::array::from_fn(|j| {
                limits[j][0] + aim[j] * (limits[j][1] - limits[j][0])
            }));
            let contact = tool.map_or(ContactPoint::Fingertip, |length| ContactPoint::Tool { length });
            let body = Body::new(segments, limits, hip).expect("a body within the ranges");
            json!({
                "body": { "segments": segments, "limits": limits, "hip": hip },
                "start": start,
                "target": body.contact(&within, &contact).to_array(),
                "contact": tool.map_or(json!({}), |t| json!({ "tool": t })),
                "knowledge": { "count": count, "seed": seed },
                "params": { "w_d": w_d, "expense": expense, "beta": beta, "max_cycles": max_cycles,
                            "acceptable_distance": tolerance * reach,
                            "movement_time": movement_time, "mode": if overt { "overt" } else { "covert" } },
                "obstacles": obstacles.iter().map(|(c, r)| json!({ "circle": { "center": at(*c), "radius": r * reach } })).collect::<Vec<_>>(),
                "avoidance": { "clearance": clearance, "clearance_step": step,
                               "max_clearance": clearance + 10.0 * step, "limb_thickness": thickness },
            })
        },
    )
}

#[test]
fn arbitrary_json_keeps_the_contract() {
    fuzz("arbitrary JSON", any_json(), 128);
}

#[test]
fn scenarios_with_a_part_replaced_keep_the_contract() {
    fuzz("a part replaced", mutated_scenario(), 32);
}

#[test]
fn scenarios_at_the_edges_of_the_ranges_keep_the_contract() {
    fuzz("range edges", edge_scenario(), 16);
}

/// The `reach` binary on `path`: exit 0 with a JSON plan, or exit 2 with one line naming a
/// field.
fn check_binary(path: &std::path::Path) -> Result<(), String> {
    let output = Command::new(env!("CARGO_BIN_EXE_reach"))
        .args(["plan", path.to_str().expect("a UTF-8 path")])
        .stdin(Stdio::null())
        .output()
        .map_err(|e| e.to_string())?;
    let stderr = String::from_utf8_lossy(&output.stderr);
    match output.status.code() {
        Some(0) => serde_json::from_slice::<Value>(&output.stdout)
            .map(drop)
            .map_err(|e| format!("exit 0 but not JSON: {e}")),
        Some(2) => {
            let line = stderr.strip_suffix('\n').unwrap_or(&stderr);
            let one_line = !line.contains('\n') && !line.chars().any(char::is_control);
            if one_line && line.starts_with("reach: ") && line.chars().count() <= MAX_LINE {
                Ok(())
            } else {
                Err(format!("not one short printable line: {line:.300?}"))
            }
        }
        code => Err(format!("exit {code:?}: {stderr:.300}")),
    }
}

#[test]
fn the_corpus_of_past_failures_keeps_the_contract() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz-corpus");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("the corpus")
        .map(|entry| entry.expect("a corpus file").path())
        .collect();
    files.sort();
    assert!(files.len() >= 10, "only {} corpus files", files.len());
    for path in files {
        let text = std::fs::read_to_string(&path).expect("a corpus file");
        let name = path.display();
        check(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        check_binary(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}
