//! A full obstacle-avoidance plan with 600 stored postures and one obstacle:
//! `cargo bench --bench avoidance`. "typical": the straight move collides and a via point at
//! the first clearance succeeds at the third delay (`scenarios/figures/fig10-…`); "worst": the
//! whole search, 8 clearances × 10 delays, ends insoluble (`scenarios/insoluble-after-search.json`).
//! Each iteration plans from the scenario's task: collisions of every stored posture, the target
//! posture, the via postures and every movement tried.

use criterion::{Criterion, criterion_group, criterion_main};
use reach::model::Scenario;

fn task(path: &str) -> reach::model::Task {
    let text = std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    Scenario::from_json(&text).unwrap().to_task().unwrap()
}

fn avoidance(c: &mut Criterion) {
    let mut group = c.benchmark_group("avoidance plan, 600 postures, one obstacle");
    for (name, path) in [
        (
            "typical (3 attempts)",
            "scenarios/figures/fig10-straight-move-collides.json",
        ),
        (
            "worst (80 attempts, insoluble)",
            "scenarios/insoluble-after-search.json",
        ),
    ] {
        let task = task(path);
        group.bench_function(name, |b| b.iter(|| task.plan(false).unwrap()));
    }
    group.finish();
}

criterion_group!(benches, avoidance);
criterion_main!(benches);
