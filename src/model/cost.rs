//! The costs of a stored posture for a task (thesis eq. 3–8, docs/model.md §3): its spatial error,
//! and the travel cost of moving to it from the start posture with all joints starting and
//! stopping together.

use super::body::JOINT_COUNT;
use super::math;
use super::movement::MIN_MOVEMENT_TIME;
use super::{InputError, Posture};

/// The unit of angular displacement r in eq. 5 (1 degree).
pub const R_DEGREES: f64 = 1.0;
/// The unit of time s in eq. 5 (1 millisecond).
pub const S_MS: f64 = 1.0;

/// Default expense factors kj for hip, shoulder and elbow (Table 1).
pub const DEFAULT_EXPENSE: [f64; JOINT_COUNT] = [207.2, 135.1, 196.9];
/// The largest expense factor Table 1 allows.
pub const MAX_EXPENSE: f64 = 222.0;
/// Default spatial error weight wd (Table 1); the travel cost weight is wv = 1 − wd.
pub const DEFAULT_W_D: f64 = 0.79;
/// The longest external movement time accepted (ms): ten minutes, far beyond any reach.
pub const MAX_MOVEMENT_TIME: f64 = 600_000.0;

/// What the task demands of the costs: the weights of eq. 8, the expense factors of eq. 4–7
/// and, optionally, an externally imposed movement time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CostParams {
    /// Spatial error weight wd, 0 ≤ wd ≤ 1; wv = 1 − wd.
    pub w_d: f64,
    /// Expense factors kj (hip, shoulder, elbow), 0 ≤ kj ≤ 222.
    pub expense: [f64; JOINT_COUNT],
    /// An external movement time MTj for every joint (ms); `None` uses the common movement
    /// time T* of eq. 7.
    pub movement_time: Option<f64>,
}

impl Default for CostParams {
    fn default() -> Self {
        Self {
            w_d: DEFAULT_W_D,
            expense: DEFAULT_EXPENSE,
            movement_time: None,
        }
    }
}

impl CostParams {
    /// The travel cost weight wv = 1 − wd (eq. 8).
    pub fn w_v(&self) -> f64 {
        1.0 - self.w_d
    }

    /// Checks every field against its allowed range.
    pub fn validate(&self) -> Result<(), InputError> {
        if !(self.w_d.is_finite() && (0.0..=1.0).contains(&self.w_d)) {
            return Err(InputError::new(
                "params.w_d",
                format!(
                    "the spatial error weight must be a number from 0 to 1, got {}",
                    self.w_d
                ),
            ));
        }
        for (k, &e) in self.expense.iter().enumerate() {
            if !(e.is_finite() && (0.0..=MAX_EXPENSE).contains(&e)) {
                return Err(InputError::new(
                    format!("params.expense[{k}]"),
                    format!("expense factors must be numbers from 0 to {MAX_EXPENSE}, got {e:?}"),
                ));
            }
        }
        if let Some(mt) = self.movement_time
            && !(mt.is_finite() && (MIN_MOVEMENT_TIME..=MAX_MOVEMENT_TIME).contains(&mt))
        {
            return Err(InputError::new(
                "params.movement_time",
                format!(
                    "the movement time must be a number of ms from {MIN_MOVEMENT_TIME} to \
                     {MAX_MOVEMENT_TIME}, or null for the model's own, got {mt:?}"
                ),
            ));
        }
        Ok(())
    }
}

/// The travel cost of one move and the common movement time the model prefers for it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Travel {
    /// V = Σj Vj (eq. 6), dimensionless.
    pub cost: f64,
    /// T* of eq. 7 (ms): the expense-weighted mean of the joints' preferred times.
    pub preferred_time: f64,
}

/// Each joint's preferred time T*j = kj ln(αj + 1) for an angular displacement αj (eq. 4).
/// Written as eq. 4 writes it: `ln_1p` would gain nothing for displacements of degrees and is
/// three times slower.
pub fn preferred_time(expense: f64, displacement: f64) -> f64 {
    expense * math::ln(displacement + 1.0)
}

/// The common movement time T* = Σ kj αj T*j / Σ kj αj (eq. 7); 0 when nothing moves.
pub fn common_time(expense: &[f64; JOINT_COUNT], displacement: &[f64; JOINT_COUNT]) -> f64 {
    let preferred = std::array::from_fn(|j| preferred_time(expense[j], displacement[j]));
    weighted_time(expense, displacement, &preferred)
}

/// Eq. 7 from the joints' preferred times, already computed.
fn weighted_time(
    expense: &[f64; JOINT_COUNT],
    displacement: &[f64; JOINT_COUNT],
    preferred: &[f64; JOINT_COUNT],
) -> f64 {
    let mut weighted = 0.0;
    let mut total = 0.0;
    for j in 0..JOINT_COUNT {
        let ka = expense[j] * displacement[j];
        weighted += ka * preferred[j];
        total += ka;
    }
    if total > 0.0 { weighted / total } else { 0.0 }
}

/// The travel cost of moving from `from` to `to` (eq. 4–7): each joint's
/// Vj = (kj αj / r)(1 + (MTj − T*j)² / s²), summed over the joints, with MTj the external
/// movement time if one is set and T* (eq. 7) otherwise.
pub fn travel(from: &Posture, to: &Posture, params: &CostParams) -> Travel {
    let k = &params.expense;
    let displacement: [f64; JOINT_COUNT] = std::array::from_fn(|j| (to.0[j] - from.0[j]).abs());
    let preferred: [f64; JOINT_COUNT] =
        std::array::from_fn(|j| preferred_time(k[j], displacement[j]));
    let common = weighted_time(k, &displacement, &preferred);
    let movement_time = params.movement_time.unwrap_or(common);
    let cost = (0..JOINT_COUNT)
        .map(|j| {
            let gap = (movement_time - preferred[j]) / S_MS;
            (k[j] * displacement[j] / R_DEGREES) * (1.0 + gap * gap)
        })
        .sum();
    Travel {
        cost,
        preferred_time: common,
    }
}

/// One term of eq. 8 before its weight: `value / max`, or 0 when the maximum is 0.
pub fn normalised(value: f64, max: f64) -> f64 {
    if max > 0.0 { value / max } else { 0.0 }
}

/// Total cost C = wd D/MaxD + wv V/MaxV (eq. 8).
pub fn total_cost(w_d: f64, error: f64, max_error: f64, travel: f64, max_travel: f64) -> f64 {
    w_d * normalised(error, max_error) + (1.0 - w_d) * normalised(travel, max_travel)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn preferred_time_is_k_ln_alpha_plus_one() {
        // eq. 4 worked by hand: 100 ln(e − 1 + 1) = 100.
        assert!((preferred_time(100.0, std::f64::consts::E - 1.0) - 100.0).abs() < 1e-12);
        assert_eq!(preferred_time(207.2, 0.0), 0.0);
    }

    #[test]
    fn common_time_weights_each_joint_by_k_alpha() {
        // eq. 7 by hand: k = (1, 2, 0), α = (e − 1, e² − 1, 5): T*1 = 1, T*2 = 4, T*3 = 0;
        // weights k α = (e − 1, 2(e² − 1), 0).
        let e = std::f64::consts::E;
        let (a1, a2) = (e - 1.0, e * e - 1.0);
        let t = common_time(&[1.0, 2.0, 0.0], &[a1, a2, 5.0]);
        let by_hand = (a1 * 1.0 + 2.0 * a2 * 4.0) / (a1 + 2.0 * a2);
        assert!((t - by_hand).abs() < 1e-12, "{t} vs {by_hand}");
        assert_eq!(common_time(&DEFAULT_EXPENSE, &[0.0; 3]), 0.0);
    }

    #[test]
    fn travel_cost_adds_each_joints_eq5_cost_at_the_common_time() {
        // One joint moves 10°, one 20°, with k = (1, 2, 3) and the model's own time.
        let params = CostParams {
            w_d: 0.5,
            expense: [1.0, 2.0, 3.0],
            movement_time: None,
        };
        let travel = travel(
            &Posture([90.0, 180.0, 90.0]),
            &Posture([80.0, 180.0, 110.0]),
            &params,
        );
        let t1 = 11.0_f64.ln();
        let t3 = 3.0 * 21.0_f64.ln();
        let common = (10.0 * t1 + 60.0 * t3) / 70.0;
        let v = 10.0 * (1.0 + (common - t1).powi(2)) + 60.0 * (1.0 + (common - t3).powi(2));
        assert!((travel.preferred_time - common).abs() < 1e-12);
        assert!((travel.cost - v).abs() < 1e-9, "{} vs {v}", travel.cost);
    }

    #[test]
    fn an_external_movement_time_replaces_the_common_time_in_eq5() {
        let params = CostParams {
            w_d: 0.5,
            expense: [2.0, 0.0, 0.0],
            movement_time: Some(100.0),
        };
        let travel = travel(
            &Posture([90.0, 180.0, 90.0]),
            &Posture([100.0, 200.0, 90.0]),
            &params,
        );
        let t1 = 2.0 * 11.0_f64.ln();
        assert!((travel.cost - 20.0 * (1.0 + (100.0 - t1).powi(2))).abs() < 1e-9);
        assert!((travel.preferred_time - t1).abs() < 1e-12);
    }

    #[test]
    fn not_moving_costs_nothing() {
        let p = Posture([90.0, 180.0, 90.0]);
        assert_eq!(travel(&p, &p, &CostParams::default()).cost, 0.0);
    }

    #[test]
    fn total_cost_normalises_each_term_and_drops_zero_maxima() {
        assert!((total_cost(0.79, 2.0, 4.0, 3.0, 6.0) - 0.5).abs() < 1e-12);
        assert!((total_cost(0.79, 2.0, 4.0, 0.0, 0.0) - 0.395).abs() < 1e-12);
        assert_eq!(total_cost(0.3, 0.0, 0.0, 0.0, 0.0), 0.0);
    }

    #[test]
    fn bad_parameters_name_their_field() {
        let bad = |p: CostParams| p.validate().unwrap_err().field;
        let base = CostParams::default();
        assert_eq!(bad(CostParams { w_d: 1.5, ..base }), "params.w_d");
        assert_eq!(
            bad(CostParams {
                w_d: f64::NAN,
                ..base
            }),
            "params.w_d"
        );
        let expense = [207.2, 300.0, 1.0];
        assert_eq!(bad(CostParams { expense, ..base }), "params.expense[1]");
        let movement_time = Some(-5.0);
        assert_eq!(
            bad(CostParams {
                movement_time,
                ..base
            }),
            "params.movement_time"
        );
        assert!(base.validate().is_ok());
    }
}
