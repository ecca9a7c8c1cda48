//! One reach planned with feedforward correction (eq. 3–12), for knowledge bases of 600 to
//! 500,000 stored postures (the most accepted): `cargo bench --bench plan`.
//!
//! - `from scratch`: each iteration builds the planner (every stored posture's contact location
//!   by forward kinematics, and its travel cost from the start, eq. 4–7) and runs every
//!   correction cycle. The knowledge base itself is made beforehand.
//! - `new target`: the planner is kept, as when a student drags the target and nothing else
//!   changes; each iteration runs the correction cycles alone.
//! - `plan with instance generation, 600 postures`: a whole plan from scratch where eq. 12 misses
//!   A and instance generation (docs/model.md §4) follows: "typical" is the reachable target of
//!   300 that needs the median number of generated postures, "worst" a target beyond reach,
//!   which spends the whole budget of 300 from the best cycle and again from each of the
//!   [`RESTARTS`](reach::model::planning::RESTARTS) stored postures closest to it.
//! - `the worst accepted plans`: whole tasks at the most stored postures the work bounds accept
//!   (docs/model.md §9), each the slowest of its kind found: with no obstacle, 500,000 postures
//!   and a target out of reach (every correction cycle, then instance generation); around one
//!   obstacle at the default search, the slowest of 60 random insoluble tasks, which tries
//!   every via point, clearance and delay on both sides. Each must plan in under a second.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec2;
use reach::model::avoidance::AvoidanceParams;
use reach::model::body::DEFAULT_START;
use reach::model::bounds;
use reach::model::cost::CostParams;
use reach::model::knowledge::MAX_COUNT;
use reach::model::knowledge::PostureSource;
use reach::model::learning::reachable_targets;
use reach::model::planning::{Correction, Planner};
use reach::model::{Body, ContactPoint, KnowledgeBase, Scenario};

/// A target that the first blend brings within A, and one that needs correcting.
const TARGETS: [(&str, [f64; 2]); 2] = [("typical", [60.0, 45.0]), ("correcting", [55.0, 60.0])];

fn plan(c: &mut Criterion) {
    let body = Body::default();
    let params = CostParams::default();
    let correction = Correction::default();
    let mut group = c.benchmark_group("plan with feedforward");
    for count in [600, 10_000, 100_000, 500_000] {
        let kb = KnowledgeBase::random(&body, count, &mut PostureSource::new(1)).unwrap();
        group.throughput(Throughput::Elements(count as u64));
        if count >= 100_000 {
            group.sample_size(10);
        }
        for (name, target) in TARGETS {
            let target = DVec2::from_array(target);
            let cycles = Planner::new(&body, &kb, &DEFAULT_START, ContactPoint::Fingertip, &params)
                .plan_unobstructed(target, &correction)
                .cycles();
            let id = BenchmarkId::new(format!("from scratch, {name} ({cycles} cycles)"), count);
            group.bench_with_input(id, &target, |b, &target| {
                b.iter(|| {
                    let mut planner =
                        Planner::new(&body, &kb, &DEFAULT_START, ContactPoint::Fingertip, &params);
                    planner.plan_unobstructed(target, &correction)
                })
            });
            let mut planner =
                Planner::new(&body, &kb, &DEFAULT_START, ContactPoint::Fingertip, &params);
            let id = BenchmarkId::new(format!("new target, {name} ({cycles} cycles)"), count);
            group.bench_with_input(id, &target, |b, &target| {
                b.iter(|| planner.plan_unobstructed(target, &correction))
            });
        }
    }
    group.finish();
}

fn refined(c: &mut Criterion) {
    let body = Body::default();
    let params = CostParams::default();
    let correction = Correction::default();
    let kb = KnowledgeBase::random(&body, 600, &mut PostureSource::new(1)).unwrap();
    let plan = |target: DVec2| {
        Planner::new(&body, &kb, &DEFAULT_START, ContactPoint::Fingertip, &params)
            .plan_unobstructed(target, &correction)
    };
    let mut needing: Vec<(u32, DVec2)> = reachable_targets(&body, 300, 3)
        .into_iter()
        .filter_map(|t| plan(t).refinement.map(|r| (r.generated, t)))
        .collect();
    needing.sort_by_key(|(generated, _)| *generated);
    let typical = needing[needing.len() / 2].1;
    let mut group = c.benchmark_group("plan with instance generation, 600 postures");
    for (name, target) in [("typical", typical), ("worst", DVec2::new(200.0, 50.0))] {
        let summary = plan(target).summary().text();
        group.bench_function(format!("{name} ({summary})"), |b| b.iter(|| plan(target)));
    }
    group.finish();
}

/// The most stored postures the work bounds accept around `obstacles` obstacles at the default
/// search (docs/model.md §9), within the knowledge base's own limit.
fn most_postures(obstacles: usize) -> usize {
    let cycles = Correction::default().max_cycles;
    bounds::most_postures(cycles, obstacles, &AvoidanceParams::default()).min(MAX_COUNT)
}

fn worst(c: &mut Criterion) {
    let obstacle =
        r#"{"rect": {"center": [40.486, 34.461], "size": [5.652, 54.977], "angle": 87.283}}"#;
    let tasks = [
        ("no obstacle, target out of reach", "[200, 60]", None),
        (
            "one obstacle, insoluble after the whole search",
            "[117.56, 24.33]",
            Some(obstacle),
        ),
    ];
    let mut group = c.benchmark_group("the worst accepted plans");
    group.sample_size(10);
    for (label, target, obstacle) in tasks {
        let count = most_postures(usize::from(obstacle.is_some()));
        let obstacles = obstacle.unwrap_or_default();
        let json = format!(
            r#"{{"target": {target}, "obstacles": [{obstacles}], "knowledge": {{"count": {count}, "seed": 1}}}}"#
        );
        let task = || Scenario::from_json(&json).unwrap().to_task().unwrap();
        let status = task().plan(false).unwrap().status;
        group.bench_function(format!("{label}, {count} postures ({status:?})"), |b| {
            b.iter(|| task().plan(false).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, plan, refined, worst);
criterion_main!(benches);
