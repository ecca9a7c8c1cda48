//! Comparing a plan with the golden one that the native build wrote
//! (`reach plan tests/golden/scenario.json --weights > tests/golden/plan.json`): the same
//! structure, the same strings, and every number within a tolerance.

use serde_json::Value;

pub const SCENARIO: &str = include_str!("../golden/scenario.json");
pub const PLAN: &str = include_str!("../golden/plan.json");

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
