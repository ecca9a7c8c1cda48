//! The via point (thesis Fig. 11, MODEL.md §7). From each of the start and target hand
//! locations, of the two beams that touch the obstacle (tangents for a circle, the extreme
//! corners for a rectangle) take the one whose touching point is on the avoidance side; the
//! via-point line bisects the angle between the two beams, and the via point lies on it at
//! distance `clearance` from the beams' intersection, away from the obstacle.
//!
//! Fallback, when the beams are parallel, do not meet beyond the obstacle, or the start or
//! target hand is too close to the obstacle for beams (inside it or within 1e-6 cm): the via
//! point is the obstacle's extreme point on the avoidance side of the line from the start hand
//! to the target hand, moved `clearance` further out along that line's normal.

use glam::DVec2;

use super::obstacle::Obstacle;
use super::partition::{JtoLine, Side};

/// How the via point was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViaMethod {
    /// From the beams' intersection along the bisector (Fig. 11).
    Beams,
    /// The documented fallback: the obstacle's extreme point on the avoidance side.
    ExtremePoint,
}

/// A via point and the construction behind it, for drawing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViaPoint {
    pub point: DVec2,
    pub method: ViaMethod,
    /// The beams' touching points on the obstacle, from the start and from the target hand.
    pub touching: Option<[DVec2; 2]>,
    /// Where the beams meet.
    pub intersection: Option<DVec2>,
    /// The via-point line's direction, pointing away from the obstacle.
    pub direction: DVec2,
}

/// Points closer than this to an obstacle have no beams (cm).
const TOO_CLOSE: f64 = 1e-6;

/// The via point for going around `obstacle` on `side` of `jto`, from the hand at `start` to
/// the hand at `target`, `clearance` cm out.
pub fn via_point(
    obstacle: &Obstacle,
    jto: &JtoLine,
    side: Side,
    start: DVec2,
    target: DVec2,
    clearance: f64,
) -> ViaPoint {
    beams_via(obstacle, jto, side, start, target, clearance)
        .unwrap_or_else(|| extreme_point_via(obstacle, jto, side, start, target, clearance))
}

fn beams_via(
    obstacle: &Obstacle,
    jto: &JtoLine,
    side: Side,
    start: DVec2,
    target: DVec2,
    clearance: f64,
) -> Option<ViaPoint> {
    let t1 = touching_point(obstacle, jto, side, start)?;
    let t2 = touching_point(obstacle, jto, side, target)?;
    let (d1, d2) = (t1 - start, t2 - target);
    let denominator = d1.perp_dot(d2);
    if denominator.abs() < 1e-12 * d1.length() * d2.length() {
        return None;
    }
    // start + s d1 = target + u d2; the intersection must lie beyond both touching points.
    let s = (target - start).perp_dot(d2) / denominator;
    let u = (target - start).perp_dot(d1) / denominator;
    if s < 1.0 - 1e-9 || u < 1.0 - 1e-9 {
        return None;
    }
    let intersection = start + s * d1;
    let inward = ((start - intersection).normalize_or_zero()
        + (target - intersection).normalize_or_zero())
    .try_normalize()?;
    Some(ViaPoint {
        point: intersection - clearance * inward,
        method: ViaMethod::Beams,
        touching: Some([t1, t2]),
        intersection: Some(intersection),
        direction: -inward,
    })
}

/// Of the two beams from `from` that touch the obstacle, the touching point farther to `side`
/// of the JTO line; `None` when `from` is too close to the obstacle for beams.
fn touching_point(obstacle: &Obstacle, jto: &JtoLine, side: Side, from: DVec2) -> Option<DVec2> {
    let [a, b] = beam_points(obstacle, from)?;
    let score = |p: DVec2| side.sign() * jto.offset(p);
    Some(if score(a) >= score(b) { a } else { b })
}

/// The two points where beams from `from` touch the obstacle: the tangent points of a circle,
/// or the corners of a rectangle at the extreme angles seen from `from`.
fn beam_points(obstacle: &Obstacle, from: DVec2) -> Option<[DVec2; 2]> {
    match *obstacle {
        Obstacle::Circle { center, radius } => {
            let to_center = center - from;
            let d = to_center.length();
            if d <= radius + TOO_CLOSE {
                return None;
            }
            let half = (radius / d).asin();
            let length = (d * d - radius * radius).sqrt();
            let base = to_center / d;
            Some(
                [-1.0, 1.0].map(|sign| from + length * DVec2::from_angle(sign * half).rotate(base)),
            )
        }
        Obstacle::Rect { .. } => {
            let corners = obstacle.corners();
            if obstacle.contains(from) || corners.iter().any(|c| c.distance(from) < TOO_CLOSE) {
                return None;
            }
            let axis = (obstacle.center() - from).normalize_or(DVec2::X);
            let angle = |c: &DVec2| axis.perp_dot(*c - from).atan2(axis.dot(*c - from));
            let min = corners
                .iter()
                .min_by(|a, b| angle(a).total_cmp(&angle(b)))?;
            let max = corners
                .iter()
                .max_by(|a, b| angle(a).total_cmp(&angle(b)))?;
            Some([*min, *max])
        }
    }
}

fn extreme_point_via(
    obstacle: &Obstacle,
    jto: &JtoLine,
    side: Side,
    start: DVec2,
    target: DVec2,
    clearance: f64,
) -> ViaPoint {
    let along = (target - start).normalize_or(jto.center - jto.hip);
    let mut normal = along.perp();
    if normal.dot(side.sign() * jto.above_normal()) < 0.0 {
        normal = -normal;
    }
    ViaPoint {
        point: obstacle.extreme_point(normal) + clearance * normal,
        method: ViaMethod::ExtremePoint,
        touching: None,
        intersection: None,
        direction: normal,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn jto(center: DVec2) -> JtoLine {
        JtoLine {
            hip: DVec2::ZERO,
            center,
        }
    }

    #[test]
    fn beams_from_outside_touch_a_circle_tangentially() {
        let circle = Obstacle::Circle {
            center: DVec2::new(50.0, 40.0),
            radius: 8.0,
        };
        let from = DVec2::new(20.0, 10.0);
        for p in beam_points(&circle, from).unwrap() {
            assert!((p.distance(circle.center()) - 8.0).abs() < 1e-9);
            assert!(
                (p - from).dot(p - circle.center()).abs() < 1e-9,
                "tangent: radius ⟂ beam"
            );
        }
        assert!(beam_points(&circle, DVec2::new(52.0, 40.0)).is_none());
    }

    #[test]
    fn the_via_point_is_on_the_avoidance_side_and_clearance_away_from_the_intersection() {
        let circle = Obstacle::Circle {
            center: DVec2::new(50.0, 40.0),
            radius: 8.0,
        };
        let line = jto(circle.center());
        let (start, target) = (DVec2::new(20.0, 40.0), DVec2::new(80.0, 40.0));
        for side in [Side::Above, Side::Below] {
            let via = via_point(&circle, &line, side, start, target, 5.0);
            assert_eq!(via.method, ViaMethod::Beams);
            assert!(
                side.sign() * line.offset(via.point) > 0.0,
                "{side:?}: {}",
                via.point
            );
            let x = via.intersection.unwrap();
            assert!((via.point.distance(x) - 5.0).abs() < 1e-9);
            assert!(via.point.distance(circle.center()) > x.distance(circle.center()));
        }
    }

    #[test]
    fn parallel_beams_fall_back_to_the_extreme_point() {
        // Start and target level with the circle's top: both beams run along y = 5, touching
        // it at (50, 5), and never cross.
        let circle = Obstacle::Circle {
            center: DVec2::new(50.0, 0.0),
            radius: 5.0,
        };
        let line = jto(circle.center());
        let via = via_point(
            &circle,
            &line,
            Side::Above,
            DVec2::new(20.0, 5.0),
            DVec2::new(80.0, 5.0),
            3.0,
        );
        assert_eq!(via.method, ViaMethod::ExtremePoint);
        assert!(
            (via.point - DVec2::new(50.0, 8.0)).length() < 1e-9,
            "{}",
            via.point
        );
    }

    #[test]
    fn a_hand_inside_the_obstacle_falls_back_to_the_extreme_point() {
        let rect = Obstacle::Rect {
            center: DVec2::new(50.0, 20.0),
            size: DVec2::new(20.0, 10.0),
            angle: 0.0,
        };
        let line = jto(rect.center());
        let via = via_point(
            &rect,
            &line,
            Side::Below,
            DVec2::new(50.0, 20.0),
            DVec2::new(90.0, 20.0),
            4.0,
        );
        assert_eq!(via.method, ViaMethod::ExtremePoint);
        assert!(line.offset(via.point) < 0.0);
    }
}
