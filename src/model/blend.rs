//! Weights and the target posture (thesis eq. 9–11, docs/model.md §3): every evaluated posture's
//! total cost is placed on a Gaussian with μ = 0 and σ = the smallest total cost; the weights
//! are the Gaussian values normalised to sum to 1, and the blended posture is the weighted sum.
//!
//! The Gaussian's constant factor 1/(σ√2π) cancels in eq. 10, so it is never computed, and
//! since every cost is at least σ, exp(−C²/2σ²) ≤ exp(−½): the sum of Gaussian values can
//! neither overflow nor vanish. When σ = 0 the zero-cost postures share the weight equally.

use super::Posture;
use super::body::JOINT_COUNT;
use super::math;

/// Beyond C/σ = 40 the Gaussian value exp(−C²/2σ²) < exp(−800) is exactly 0 in f64, so the
/// exponential is skipped: the result is the same, bit for bit.
const NEGLIGIBLE_RATIO: f64 = 40.0;

/// The outcome of one blend (eq. 9–11).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Blend {
    /// P̄ = Σ g(Pi) Pi (eq. 11).
    pub posture: Posture,
    /// σ = the smallest total cost among the evaluated postures (eq. 9).
    pub sigma: f64,
}

/// Blends `postures` by their total costs `costs` (same order). Entries of `costs` that are
/// `None`-like, i.e. `f64::INFINITY`, are left out (weight 0): that is how postures excluded
/// from a blend (colliding ones, another partition class) are marked. `gaussian` receives each
/// posture's unnormalised weight, for [`normalise`]. Returns `None` when no posture is left.
pub fn blend(postures: &[Posture], costs: &[f64], gaussian: &mut [f64]) -> Option<Blend> {
    let sigma = costs.iter().copied().fold(f64::INFINITY, f64::min);
    if !sigma.is_finite() {
        return None;
    }
    let mut sum = [0.0; JOINT_COUNT];
    let mut total = 0.0;
    for ((posture, &cost), g) in postures.iter().zip(costs).zip(gaussian.iter_mut()) {
        *g = gaussian_value(cost, sigma);
        if *g > 0.0 {
            for (s, &angle) in sum.iter_mut().zip(&posture.0) {
                *s += *g * angle;
            }
            total += *g;
        }
    }
    Some(Blend {
        posture: Posture(sum.map(|s| s / total)),
        sigma,
    })
}

/// exp(−C²/2σ²) without the constant factor (eq. 9 with μ = 0); with σ = 0, 1 for a zero
/// cost and 0 for any other.
fn gaussian_value(cost: f64, sigma: f64) -> f64 {
    if sigma > 0.0 {
        let ratio = cost / sigma;
        if ratio > NEGLIGIBLE_RATIO {
            0.0
        } else {
            math::exp(-0.5 * ratio * ratio)
        }
    } else if cost == 0.0 {
        1.0
    } else {
        0.0
    }
}

/// The weights g(Pi) = G(Pi) / Σ G (eq. 10) from the unnormalised values [`blend`] wrote.
pub fn normalise(gaussian: &[f64]) -> Vec<f64> {
    let total: f64 = gaussian.iter().sum();
    gaussian.iter().map(|g| g / total).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_close(a: &Posture, b: &Posture) {
        assert!(
            a.0.iter().zip(&b.0).all(|(x, y)| (x - y).abs() < 1e-9),
            "{a:?} vs {b:?}"
        );
    }

    fn postures() -> Vec<Posture> {
        vec![
            Posture([90.0, 180.0, 90.0]),
            Posture([60.0, 270.0, 30.0]),
            Posture([100.0, 300.0, 10.0]),
        ]
    }

    #[test]
    fn weights_follow_the_gaussian_of_eq9_and_sum_to_one() {
        let costs = [0.2, 0.4, 0.9];
        let mut g = [0.0; 3];
        let blend = blend(&postures(), &costs, &mut g).unwrap();
        assert_eq!(blend.sigma, 0.2);
        let weights = normalise(&g);
        // eq. 9–10 by hand, with the constant factor kept: it cancels.
        let gauss =
            |c: f64| (-(c * c) / (2.0 * 0.04)).exp() / (0.2 * (2.0 * std::f64::consts::PI).sqrt());
        let by_hand: Vec<f64> = costs.iter().map(|&c| gauss(c)).collect();
        let sum: f64 = by_hand.iter().sum();
        for (w, h) in weights.iter().zip(&by_hand) {
            assert!((w - h / sum).abs() < 1e-12, "{w} vs {}", h / sum);
        }
        assert!((weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        let expected: [f64; 3] = std::array::from_fn(|j| {
            postures()
                .iter()
                .zip(&weights)
                .map(|(p, w)| w * p.0[j])
                .sum()
        });
        assert_close(&blend.posture, &Posture(expected));
    }

    #[test]
    fn zero_cost_postures_share_the_weight_when_sigma_is_zero() {
        let mut g = [0.0; 3];
        let blend = blend(&postures(), &[0.0, 0.5, 0.0], &mut g).unwrap();
        assert_eq!(normalise(&g), vec![0.5, 0.0, 0.5]);
        assert_eq!(blend.posture, Posture([95.0, 240.0, 50.0]));
    }

    #[test]
    fn excluded_postures_get_no_weight_and_nothing_left_gives_none() {
        let mut g = [0.0; 3];
        let blend = blend(&postures(), &[f64::INFINITY, 0.3, f64::INFINITY], &mut g).unwrap();
        assert_close(&blend.posture, &postures()[1]);
        assert_eq!(normalise(&g), vec![0.0, 1.0, 0.0]);
        assert!(super::blend(&postures(), &[f64::INFINITY; 3], &mut g).is_none());
    }

    #[test]
    fn tiny_and_huge_costs_give_finite_weights() {
        let mut g = [0.0; 3];
        let b = blend(&postures(), &[1e-300, 1e-290, 1e300], &mut g).unwrap();
        assert_close(&b.posture, &postures()[0]);
    }
}
