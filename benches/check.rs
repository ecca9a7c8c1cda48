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
//! The page runs the check as a [`CheckRun`] between frames: "page pieces" measures the pieces
//! one frame holds for Fig. 20, the begin (the analytic sweep) and a grid layer's step, each of
//! which must fit well within a frame.

use criterion::BatchSize;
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

fn page_pieces(c: &mut Criterion) {
    let mut group = c.benchmark_group("check, page pieces (Fig. 20)");
    let task = task(&file("scenarios/figures/fig20-insoluble.json"));
    group.bench_function("begin (the analytic sweep)", |b| {
        b.iter(|| CheckRun::begin(&task).unwrap())
    });
    group.bench_function("one step (a grid layer)", |b| {
        b.iter_batched(
            || CheckRun::begin(&task).unwrap(),
            |mut run| run.step(),
            BatchSize::LargeInput,
        )
    });
    group.finish();
}

criterion_group!(benches, checks, page_pieces);
criterion_main!(benches);
