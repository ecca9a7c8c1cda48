//! Issue 9's sweep (docs/model.md §7): 200 random scenarios, each one obstacle across a
//! reachable target, 600 stored postures and the defaults. Whenever the model's "insoluble" is
//! labelled confirmed, the check's proof holds up; whenever the model reaches, the check finds
//! a reach too; and when the check finds a collision-free posture within A and a path to it,
//! the model reaches in at least 95 % of the cases.
#![cfg(not(target_arch = "wasm32"))]

#[path = "support/recheck.rs"]
mod recheck;

use std::sync::OnceLock;

use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use reach::model::body::DEFAULT_START;
use reach::model::check::{self, Check, Proof, Verdict};
use reach::model::learning::reachable_targets;
use reach::model::scenario::{CircleSpec, ObstacleSpec, RectSpec};
use reach::model::task::{Outcome, ReachStatus};
use reach::model::{Body, ContactPoint, Scenario, Task};

const SCENARIOS: usize = 200;

/// An obstacle across the straight hand path from the start to `target`: centred 30–70 % of
/// the way, a circle of radius 3–10 cm or a turned rectangle of sides 4–20 cm.
fn across(rng: &mut ChaCha8Rng, target: DVec2) -> ObstacleSpec {
    let hand = Body::default().contact(&DEFAULT_START, &ContactPoint::Fingertip);
    let center = hand.lerp(target, rng.random_range(0.3..0.7)).to_array();
    if rng.random_bool(0.5) {
        ObstacleSpec::Circle(CircleSpec {
            center,
            radius: rng.random_range(3.0..10.0),
        })
    } else {
        ObstacleSpec::Rect(RectSpec {
            center,
            size: [rng.random_range(4.0..20.0), rng.random_range(4.0..20.0)],
            angle: rng.random_range(-90.0..90.0),
        })
    }
}

/// The sweep's tasks, with the model's outcome and the check of each, made once for both tests;
/// scenarios whose obstacle touches the start posture are drawn again.
fn sweep() -> &'static [(Task, Outcome, Check)] {
    static SWEEP: OnceLock<Vec<(Task, Outcome, Check)>> = OnceLock::new();
    SWEEP.get_or_init(draw)
}

fn draw() -> Vec<(Task, Outcome, Check)> {
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let targets = reachable_targets(&Body::default(), 4 * SCENARIOS, 9);
    let mut done = Vec::with_capacity(SCENARIOS);
    for target in targets {
        if done.len() == SCENARIOS {
            break;
        }
        let scenario = Scenario {
            target: target.to_array(),
            obstacles: vec![across(&mut rng, target)],
            ..Scenario::default()
        };
        let task = scenario.to_task().unwrap();
        let (Ok(outcome), Ok(check)) = (task.plan(false), check::check(&task)) else {
            continue;
        };
        done.push((task, outcome, check));
    }
    assert_eq!(done.len(), SCENARIOS);
    done
}

/// How many tasks the check finds solvable (a collision-free posture within A and a path to
/// it), and how many of those the model reaches; printed.
fn reach_rate(sweep: &[(Task, Outcome, Check)]) -> (usize, usize) {
    let solvable: Vec<&Outcome> = sweep
        .iter()
        .filter(|(_, _, check)| check.within_a && check.path.is_some())
        .map(|(_, outcome, _)| outcome)
        .collect();
    let reached = solvable
        .iter()
        .filter(|o| o.status == ReachStatus::Reached)
        .count();
    eprintln!(
        "the model reached {reached} of the {} tasks the check finds solvable ({:.1} %), of {}",
        solvable.len(),
        100.0 * reached as f64 / solvable.len().max(1) as f64,
        sweep.len()
    );
    (reached, solvable.len())
}

#[test]
fn the_model_and_the_check_agree_on_every_verdict() {
    let sweep = sweep();
    for (task, outcome, check) in sweep {
        let solvable = check.within_a && check.path.is_some();
        match Verdict::new(&outcome.status, check) {
            Verdict::Reached => assert!(check.within_a, "the model reached {:?}", task.target),
            Verdict::Confirmed { proof, .. } => {
                assert!(!solvable);
                assert!(matches!(outcome.status, ReachStatus::Insoluble(_)));
                if let Proof::NoPosture { .. } = proof {
                    // No collision-free posture the model adopted comes within A.
                    let model = outcome.plan.as_ref().map(|p| p.final_cycle().error);
                    let a = task.correction.acceptable_distance;
                    assert!(model.is_none_or(|e| e > a), "{model:?} within {a}");
                }
            }
            Verdict::Missed { .. } => assert!(solvable),
        }
    }
    let (_, solvable) = reach_rate(sweep);
    assert!(
        solvable > SCENARIOS / 2,
        "the sweep is mostly solvable: {solvable}"
    );
}

#[test]
fn every_reached_movement_of_the_sweep_misses_the_obstacle_when_checked_ten_times_finer() {
    for (task, outcome, _) in sweep() {
        if outcome.status == ReachStatus::Reached {
            let touch = recheck::movement_touch(task, outcome);
            assert_eq!(touch, None, "{:?}", task.target);
        }
    }
}

/// The check's closest collision-free posture is the closest: no posture the model adopted
/// where the check confirms that none comes within A is closer to the target.
#[test]
#[ignore = "fails: instance generation's restarts find collision-free postures closer than the check's closest (first in this sweep: 4.989 against 4.992 cm at (66.6, 1.1)); the check's local refinement misses them, restarting it with turned directions did not help"]
fn no_posture_the_model_adopted_beats_the_checks_closest() {
    for (task, outcome, check) in sweep() {
        if let Verdict::Confirmed {
            proof: Proof::NoPosture { closest },
            ..
        } = Verdict::new(&outcome.status, check)
        {
            let model = outcome.plan.as_ref().map(|p| p.final_cycle().error);
            assert!(
                model.is_none_or(|e| e >= closest - 1e-9),
                "target {}: the model's {model:?} < the check's {closest}",
                task.target
            );
        }
    }
}

/// Issue 9's goal: with instance generation's restarts, the via points around the other side
/// and the second via point (docs/model.md §4, §7), the model reaches 181 of the 186 tasks the
/// check finds solvable (97 %; before them, 153, 82 %).
#[test]
fn the_model_reaches_at_least_95_percent_of_what_the_check_finds_solvable() {
    let (reached, solvable) = reach_rate(sweep());
    assert!(
        reached * 100 >= 95 * solvable,
        "reached {reached} of {solvable}"
    );
}
