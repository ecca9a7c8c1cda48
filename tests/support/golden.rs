//! Comparing a plan with the golden one that the native build wrote: the same structure, the
//! same strings, and every number within a tolerance.
//!
//! - `plan.json`: `reach plan tests/golden/scenario.json --weights > tests/golden/plan.json`.
//! - `obstacle-plan.json`: the plan of `obstacle-scenario.json` (a reach under an obstacle),
//!   summarised by [`summary`] to keep the file small; `REACH_WRITE_GOLDEN=1 cargo test --test
//!   determinism` rewrites it.
//! - `slow-plan.json`: the same summary for `slow-scenario.json`, a plan whose feedforward
//!   correction (eq. 12) runs all 20 cycles without settling (the target Fig. 16 had before):
//!   the slower the convergence, the further a last-bit difference in sin or cos travels, so this
//!   is the plan that shows the browser and the native build evaluate the same functions.

use serde_json::Value;

pub const SCENARIO: &str = include_str!("../golden/scenario.json");
pub const PLAN: &str = include_str!("../golden/plan.json");
pub const OBSTACLE_SCENARIO: &str = include_str!("../golden/obstacle-scenario.json");
pub const OBSTACLE_PLAN: &str = include_str!("../golden/obstacle-plan.json");
pub const SLOW_SCENARIO: &str = include_str!("../golden/slow-scenario.json");
pub const SLOW_PLAN: &str = include_str!("../golden/slow-plan.json");

/// A plan without the quantities derived from each sample's posture (joint positions, contact
/// points, speeds): every trajectory keeps its times and postures, which determine the rest.
pub fn summary(plan: &Value) -> Value {
    match plan {
        Value::Object(fields) => {
            let is_trajectory = fields.contains_key("t_ms") && fields.contains_key("postures");
            Value::Object(
                fields
                    .iter()
                    .filter(|(k, _)| !is_trajectory || matches!(k.as_str(), "t_ms" | "postures"))
                    .map(|(k, v)| (k.clone(), summary(v)))
                    .collect(),
            )
        }
        Value::Array(items) => Value::Array(items.iter().map(summary).collect()),
        other => other.clone(),
    }
}

/// The first place where `found` and `expected` differ by more than `tolerance`, if any.
pub fn first_difference(
    found: &Value,
    expected: &Value,
    tolerance: f64,
    path: &str,
) -> Option<String> {
    match (found, expected) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64()?, b.as_f64()?);
            ((a - b).abs() > tolerance).then(|| format!("{path}: {a} vs {b}"))
        }
        (Value::Array(a), Value::Array(b)) => {
            if a.len() != b.len() {
                return Some(format!("{path}: {} items vs {}", a.len(), b.len()));
            }
            a.iter()
                .zip(b)
                .enumerate()
                .find_map(|(i, (x, y))| first_difference(x, y, tolerance, &format!("{path}[{i}]")))
        }
        (Value::Object(a), Value::Object(b)) => {
            if a.len() != b.len() {
                return Some(format!("{path}: fields {:?} vs {:?}", a.keys(), b.keys()));
            }
            a.iter().find_map(|(k, x)| match b.get(k) {
                Some(y) => first_difference(x, y, tolerance, &format!("{path}.{k}")),
                None => Some(format!("{path}.{k}: missing from the golden plan")),
            })
        }
        _ => (found != expected).then(|| format!("{path}: {found} vs {expected}")),
    }
}
