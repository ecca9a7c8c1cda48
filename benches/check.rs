//! The ground-truth check beside the model (docs/model.md §7), with the defaults' 2° grid:
//! `cargo bench --bench check`. Goal: under 50 ms (median), so that the page can run it between
//! frames.
//!
//! - "typical": a straight move collides (`scenarios/figures/fig10-…`): the sweep finds
//!   collision-free postures that meet the target, and the grid search finds a path.
//! - "insoluble": Fig. 20 (`scenarios/figures/fig20-insoluble.json`): no posture meets the
//!   target, so every grid layer is filled to seed the closest postures above and below.
//! - "no path": a post the torso cannot lean past (as in `tests/check.rs`): a posture within A
//!   exists, and the search visits every grid posture it can reach before saying no path does.
//!
//! The page runs the check as a [`CheckRun`] between frames: "page pieces" measures its begin
//! and its longest step (the median over runs of each run's longest) for Fig. 20, for the
//! page's heaviest links (thirty-two obstacles; every via point tried), each of which must fit
//! well within a frame's 8 ms budget in the page's wasm, several times slower than native code:
//! goal, about 2 ms natively.

use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use reach::model::check::{self, CheckRun};
use reach::model::{Scenario, Task};

fn task(json: &str) -> Task {
    Scenario::from_json(json).unwrap().to_task().unwrap()
}

fn file(path: &str) -> String {
    std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

fn checks(c: &mut Criterion) {
    let mut group = c.benchmark_group("check, 2° grid, one obstacle");
    let post = r#"{"target": [100, 40], "obstacles": [{"circle": {"center": [7.7646, 28.9778], "radius": 2}}]}"#;
    for (name, json) in [
        (
            "typical",
            file("scenarios/figures/fig10-straight-move-collides.json"),
        ),
        (
            "insoluble (Fig. 20)",
            file("scenarios/figures/fig20-insoluble.json"),
        ),
        ("no path (a post the torso cannot pass)", post.to_owned()),
    ] {
        let task = task(&json);
        group.bench_function(name, |b| b.iter(|| check::check(&task).unwrap()));
    }
    group.finish();
}

/// Thirty-two small squares in eight columns and four rows, as the page's heaviest link with
/// obstacles has them (`tests/e2e/links.test.mjs`).
fn thirty_two_obstacles() -> String {
    let squares: Vec<String> = (0..32)
        .map(|i| {
            let (x, y) = (-100 + 7 * (i % 8), 110 - 6 * (i / 8));
            format!(r#"{{"rect": {{"center": [{x}, {y}], "size": [3, 3], "angle": 0}}}}"#)
        })
        .collect();
    format!(r#"{{"obstacles": [{}]}}"#, squares.join(","))
}

fn page_pieces(c: &mut Criterion) {
    let mut group = c.benchmark_group("check, page pieces");
    let heaviest = r#"{"target": [100.2, 27.7], "obstacles": [{"rect": {"center": [21.8, 55.7], "size": [25.4, 23.7], "angle": 6}}]}"#;
    for (name, json) in [
        ("Fig. 20", file("scenarios/figures/fig20-insoluble.json")),
        ("32 obstacles", thirty_two_obstacles()),
        ("the heaviest link's search", heaviest.to_owned()),
    ] {
        let task = task(&json);
        group.bench_function(format!("{name}: begin"), |b| {
            b.iter(|| CheckRun::begin(&task).unwrap())
        });
        // The time measured is the run's longest step, once per run.
        group.bench_function(format!("{name}: the longest step"), |b| {
            b.iter_custom(|runs| (0..runs).map(|_| longest_step(&task)).sum())
        });
    }
    group.finish();
}

/// The longest step of a check of `task`.
fn longest_step(task: &Task) -> Duration {
    let mut run = CheckRun::begin(task).unwrap();
    let mut longest = Duration::ZERO;
    loop {
        let started = Instant::now();
        let over = run.step();
        longest = longest.max(started.elapsed());
        if over {
            return longest;
        }
    }
}

criterion_group!(benches, checks, page_pieces);
criterion_main!(benches);
