//! The transcendental functions the model evaluates, from one implementation on every target:
//! the `libm` crate (docs/model.md §2). The standard library's `sin`, `exp`, `ln`… call the
//! platform's C library natively (glibc) but Rust's own port of musl's libm on
//! wasm32-unknown-unknown; the two differ in the last bit for some arguments, and a plan whose
//! correction converges slowly (eq. 12) can amplify that bit into degrees of target posture.
//! Square roots and the basic operations are correctly rounded everywhere and need nothing here.

use glam::DVec2;
use parry2d_f64::math::Rotation;

/// sin x (x in radians).
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// cos x (x in radians).
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// arcsin x, in radians.
pub fn asin(x: f64) -> f64 {
    libm::asin(x)
}

/// arccos x, in radians.
pub fn acos(x: f64) -> f64 {
    libm::acos(x)
}

/// The angle of the point (x, y) in radians, in (−π, π].
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// eˣ.
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// The natural logarithm ln x.
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

/// The unit vector (cos θ, sin θ) at angle θ (radians): glam's `DVec2::from_angle` without the
/// platform's trigonometry.
pub fn unit(angle: f64) -> DVec2 {
    DVec2::new(cos(angle), sin(angle))
}

/// The rotation by θ (radians) as parry2d keeps it: `Rot2::new` without the platform's
/// trigonometry.
pub fn rotation(angle: f64) -> Rotation {
    Rotation::from_cos_sin_unchecked(cos(angle), sin(angle))
}

/// Sorts `items` by the number `key` gives each, smallest first, items with equal numbers
/// keeping their order (the standard library's stable sort). Every `sort_by` with a closure of
/// its own compiles its own copy of that sort into the page; through a plain function for the
/// key, there is one copy per type sorted (README.md, "Page size and speed").
pub fn sort_by_number<T>(items: &mut [T], key: fn(&T) -> f64) {
    items.sort_by(|a, b| key(a).total_cmp(&key(b)));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sort_by_number_puts_the_smallest_first_and_keeps_ties_in_order() {
        let mut items = [(2.0, 'a'), (-1.0, 'b'), (2.0, 'c'), (0.5, 'd'), (-1.0, 'e')];
        sort_by_number(&mut items, |i| i.0);
        let order: String = items.iter().map(|i| i.1).collect();
        assert_eq!(order, "bedac");
    }

    #[test]
    fn the_functions_agree_with_the_platform_to_within_an_ulp_or_two() {
        for x in [0.1, 0.5, 1.0, 2.5, -3.0] {
            let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * b.abs().max(1.0);
            assert!(close(sin(x), x.sin()) && close(cos(x), x.cos()), "{x}");
            assert!(
                close(exp(x), x.exp()) && close(atan2(x, 0.7), x.atan2(0.7)),
                "{x}"
            );
            assert!(close(ln(x.abs()), x.abs().ln()), "{x}");
            assert!(close(asin(x / 4.0), (x / 4.0).asin()), "{x}");
            assert!(close(acos(x / 4.0), (x / 4.0).acos()), "{x}");
        }
    }

    #[test]
    fn unit_vectors_and_rotations_turn_by_the_angle() {
        let quarter = std::f64::consts::FRAC_PI_2;
        assert!((unit(quarter) - DVec2::Y).length() < 1e-15);
        let turned = rotation(quarter).transform_vector(DVec2::X);
        assert!((turned - DVec2::Y).length() < 1e-15, "{turned}");
    }
}
