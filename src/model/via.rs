//! The via point (thesis Fig. 11, docs/model.md §7). From each of the start and target hand
//! locations, of the two beams that touch the obstacle (tangents for a circle, the extreme
//! corners for a rectangle; for an obstacle that reaches beyond the body's reach, the corners of
//! its part within reach) take the one whose touching point is on the avoidance side; the
//! via-point line bisects the angle between the two beams that holds the obstacle, oriented away
//! from the obstacle, and the via point lies on it at distance `clearance` from the beams'
//! intersection, on the side away from the obstacle. This holds wherever the beams meet: beyond
//! the obstacle (the hand chord crosses it) or between the hand chord and the obstacle (an arm
//! segment is what collides).
//!
//! Around an obstacle that reaches beyond the body's reach, the second via point (from a via
//! posture beside it) lies above its near end instead ([`ViaMethod::NearEnd`], Reach's
//! refinement).
//!
//! Fallback, only when the beams are parallel or the start or target hand is inside the
//! obstacle or within [`TOO_CLOSE`] of it (reported with its [`Fallback`] reason): the via point
//! is the obstacle's extreme point on the avoidance side of the line from the start hand to the
//! target hand, moved `clearance` further out along that line's normal.

use glam::DVec2;

use super::math;
use super::obstacle::Obstacle;
use super::partition::{self, JtoLine, Side};

/// How the via point was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViaMethod {
    /// From the beams' intersection along the bisector (Fig. 11).
    Beams,
    /// The documented fallback: the obstacle's extreme point on the avoidance side.
    ExtremePoint,
    /// Reach's refinement for a very large obstacle, from a via posture beside it: its near
    /// end's extreme point on the avoidance side, moved out along the JTO line's normal.
    NearEnd,
}

/// Why the fallback was used instead of the beams.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fallback {
    /// The two beams are parallel and never meet.
    ParallelBeams,
    /// The start hand is inside the obstacle or within [`TOO_CLOSE`] of it.
    StartHandTooClose,
    /// The target hand is inside the obstacle or within [`TOO_CLOSE`] of it.
    TargetHandTooClose,
}

impl Fallback {
    /// Short code for scripts.
    pub fn code(self) -> &'static str {
        match self {
            Fallback::ParallelBeams => "parallel_beams",
            Fallback::StartHandTooClose => "start_hand_too_close",
            Fallback::TargetHandTooClose => "target_hand_too_close",
        }
    }

    /// A sentence for people.
    pub fn explanation(self) -> String {
        match self {
            Fallback::ParallelBeams => "the two beams are parallel and never meet".to_owned(),
            Fallback::StartHandTooClose => {
                format!("the start hand is within {TOO_CLOSE} cm of the obstacle")
            }
            Fallback::TargetHandTooClose => {
                format!("the target hand is within {TOO_CLOSE} cm of the obstacle")
            }
        }
    }
}

/// A via point and the construction behind it, for drawing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViaPoint {
    pub point: DVec2,
    pub method: ViaMethod,
    /// Why the fallback was used, when it was.
    pub fallback: Option<Fallback>,
    /// The start and target hand locations the beams are drawn from.
    pub hands: [DVec2; 2],
    /// The beams' touching points on the obstacle, from the start and from the target hand.
    pub touching: Option<[DVec2; 2]>,
    /// Where the beams meet.
    pub intersection: Option<DVec2>,
    /// The via-point line's direction, pointing away from the obstacle.
    pub direction: DVec2,
}

/// A hand closer than this to an obstacle (cm) has no beams.
pub const TOO_CLOSE: f64 = 0.5;

/// The via point for going around `obstacle` on `side` of `jto`, from the hand at `start` to
/// the hand at `target`, `clearance` cm out, for a body whose farthest reach is `reach` cm.
/// `again` says that the start hand is a via posture's around the same obstacle (the second
/// via point, docs/model.md §7): around an obstacle that reaches beyond the body's reach the
/// via point is then [`near_end_via`]'s.
pub fn via_point(
    obstacle: &Obstacle,
    jto: &JtoLine,
    side: Side,
    hands: [DVec2; 2],
    (clearance, reach): (f64, f64),
    again: bool,
) -> ViaPoint {
    if again && let Some(outline) = partition::outline_within_reach(obstacle, jto.hip, reach) {
        return near_end_via(&outline, jto, side, hands, clearance);
    }
    beams_via(obstacle, jto, side, hands, clearance, reach).unwrap_or_else(|fallback| {
        extreme_point_via(obstacle, jto, side, hands, clearance, fallback)
    })
}

/// Reach's refinement for a very large obstacle (a table reached from the lap, docs/model.md
/// §7), once a via posture has brought the hand beside it: the body can pass only its near end,
/// so the via point is the corner of its part within reach (`outline`) farthest to `side` of
/// the JTO line, moved `clearance` out along the outward normal of that corner's side that
/// faces `side` most (for a table, straight up from the near edge's top corner). The beams
/// would touch the part where the reach disc cuts it, and their bisector run along the table
/// and behind the body.
fn near_end_via(
    outline: &[DVec2],
    jto: &JtoLine,
    side: Side,
    hands: [DVec2; 2],
    clearance: f64,
) -> ViaPoint {
    let away = side.sign() * jto.above_normal();
    let score = |i: &usize| away.dot(outline[*i]);
    let end = (0..outline.len())
        .max_by(|a, b| score(a).total_cmp(&score(b)))
        .expect("a polygon has corners");
    let centroid = outline.iter().sum::<DVec2>() / outline.len() as f64;
    let n = outline.len();
    let normal = [outline[(end + n - 1) % n], outline[(end + 1) % n]]
        .map(|other| {
            let normal = (other - outline[end]).perp().normalize_or(away);
            if normal.dot(outline[end] - centroid) < 0.0 {
                -normal
            } else {
                normal
            }
        })
        .into_iter()
        .max_by(|a, b| a.dot(away).total_cmp(&b.dot(away)))
        .expect("a corner has two sides");
    ViaPoint {
        point: outline[end] + clearance * normal,
        method: ViaMethod::NearEnd,
        fallback: None,
        hands,
        touching: None,
        intersection: None,
        direction: normal,
    }
}

fn beams_via(
    obstacle: &Obstacle,
    jto: &JtoLine,
    side: Side,
    [start, target]: [DVec2; 2],
    clearance: f64,
    reach: f64,
) -> Result<ViaPoint, Fallback> {
    if obstacle.gap(start) < TOO_CLOSE {
        return Err(Fallback::StartHandTooClose);
    }
    if obstacle.gap(target) < TOO_CLOSE {
        return Err(Fallback::TargetHandTooClose);
    }
    let outline = partition::outline_within_reach(obstacle, jto.hip, reach);
    let t1 = touching_point(obstacle, outline.as_deref(), jto, side, start);
    let t2 = touching_point(obstacle, outline.as_deref(), jto, side, target);
    let (u1, u2) = ((t1 - start).normalize(), (t2 - target).normalize());
    let sine = u1.perp_dot(u2);
    if sine.abs() < 1e-12 {
        return Err(Fallback::ParallelBeams);
    }
    // start + s u1 = target + v u2.
    let intersection = start + (target - start).perp_dot(u2) / sine * u1;
    // The obstacle lies in one of the four angles the beams make at their intersection (each
    // beam is a supporting line): the one spanned by ±u1 and ±u2 that holds its centre.
    let to_centre = jto.center - intersection;
    let along1 = to_centre.perp_dot(u2) / sine;
    let along2 = u1.perp_dot(to_centre) / sine;
    let inward = (along1.signum() * u1 + along2.signum() * u2).normalize();
    Ok(ViaPoint {
        point: intersection - clearance * inward,
        method: ViaMethod::Beams,
        fallback: None,
        hands: [start, target],
        touching: Some([t1, t2]),
        intersection: Some(intersection),
        direction: -inward,
    })
}

/// Of the two beams from `from` that touch the obstacle (or `outline`, its part within reach),
/// the touching point farther to `side` of the JTO line. `from` is outside the obstacle.
fn touching_point(
    obstacle: &Obstacle,
    outline: Option<&[DVec2]>,
    jto: &JtoLine,
    side: Side,
    from: DVec2,
) -> DVec2 {
    let [a, b] = match (outline, *obstacle) {
        (Some(outline), _) => extreme_corners(outline, from),
        (None, Obstacle::Circle { center, radius }) => tangent_points(center, radius, from),
        (None, Obstacle::Rect { .. }) => extreme_corners(&obstacle.corners(), from),
    };
    let score = |p: DVec2| side.sign() * jto.offset(p);
    if score(a) >= score(b) { a } else { b }
}

/// The tangent points of the circle seen from `from`, outside it.
fn tangent_points(center: DVec2, radius: f64, from: DVec2) -> [DVec2; 2] {
    let to_center = center - from;
    let d = to_center.length();
    let half = math::asin(radius / d);
    let length = (d * d - radius * radius).sqrt();
    let base = to_center / d;
    [-1.0, 1.0].map(|sign| from + length * math::unit(sign * half).rotate(base))
}

/// The corners of a convex polygon at the extreme angles seen from `from`, outside it.
fn extreme_corners(corners: &[DVec2], from: DVec2) -> [DVec2; 2] {
    let centroid = corners.iter().sum::<DVec2>() / corners.len() as f64;
    let axis = (centroid - from).normalize_or(DVec2::X);
    let angle = |c: &&DVec2| math::atan2(axis.perp_dot(**c - from), axis.dot(**c - from));
    let by_angle = |a: &&DVec2, b: &&DVec2| angle(a).total_cmp(&angle(b));
    let min = corners
        .iter()
        .min_by(by_angle)
        .expect("a polygon has corners");
    let max = corners
        .iter()
        .max_by(by_angle)
        .expect("a polygon has corners");
    [*min, *max]
}

fn extreme_point_via(
    obstacle: &Obstacle,
    jto: &JtoLine,
    side: Side,
    [start, target]: [DVec2; 2],
    clearance: f64,
    fallback: Fallback,
) -> ViaPoint {
    let along = (target - start).normalize_or(jto.center - jto.hip);
    let mut normal = along.perp();
    if normal.dot(side.sign() * jto.above_normal()) < 0.0 {
        normal = -normal;
    }
    ViaPoint {
        point: obstacle.extreme_point(normal) + clearance * normal,
        method: ViaMethod::ExtremePoint,
        fallback: Some(fallback),
        hands: [start, target],
        touching: None,
        intersection: None,
        direction: normal,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const REACH: f64 = 128.0;

    fn jto(center: DVec2) -> JtoLine {
        JtoLine {
            hip: DVec2::ZERO,
            center,
        }
    }

    fn circle(x: f64, y: f64, radius: f64) -> Obstacle {
        Obstacle::Circle {
            center: DVec2::new(x, y),
            radius,
        }
    }

    #[test]
    fn beams_from_outside_touch_a_circle_tangentially() {
        let from = DVec2::new(20.0, 10.0);
        let center = DVec2::new(50.0, 40.0);
        for p in tangent_points(center, 8.0, from) {
            assert!((p.distance(center) - 8.0).abs() < 1e-9);
            assert!(
                (p - from).dot(p - center).abs() < 1e-9,
                "tangent: radius ⟂ beam"
            );
        }
    }

    #[test]
    fn the_via_point_is_on_the_avoidance_side_and_clearance_away_from_the_intersection() {
        let obstacle = circle(50.0, 40.0, 8.0);
        let line = jto(obstacle.center());
        let hands = [DVec2::new(20.0, 40.0), DVec2::new(80.0, 40.0)];
        for side in [Side::Above, Side::Below] {
            let via = via_point(&obstacle, &line, side, hands, (5.0, REACH), false);
            assert_eq!(via.method, ViaMethod::Beams);
            assert!(
                side.sign() * line.offset(via.point) > 0.0,
                "{side:?}: {}",
                via.point
            );
            let x = via.intersection.unwrap();
            assert!((via.point.distance(x) - 5.0).abs() < 1e-9);
            assert!(via.point.distance(obstacle.center()) > x.distance(obstacle.center()));
        }
    }

    #[test]
    fn beams_that_meet_between_the_hand_chord_and_the_obstacle_still_give_the_via_point() {
        // The chord y = 40 passes above the circle: the upper beams cross between the chord
        // and the circle, and the via point moves from there away from the circle (up).
        let obstacle = circle(50.0, 20.0, 5.0);
        let line = jto(obstacle.center());
        let hands = [DVec2::new(20.0, 40.0), DVec2::new(80.0, 40.0)];
        let via = via_point(&obstacle, &line, Side::Above, hands, (3.0, REACH), false);
        assert_eq!(via.method, ViaMethod::Beams);
        let x = via.intersection.unwrap();
        assert!((x.x - 50.0).abs() < 1e-9 && x.y > 25.0 && x.y < 40.0, "{x}");
        assert!((via.point - (x + DVec2::new(0.0, 3.0))).length() < 1e-9);
        assert!((via.direction - DVec2::Y).length() < 1e-9);
    }

    #[test]
    fn parallel_beams_fall_back_to_the_extreme_point() {
        // Start and target level with the circle's top: both beams run along y = 5, touching
        // it at (50, 5), and never cross.
        let obstacle = circle(50.0, 0.0, 5.0);
        let line = jto(obstacle.center());
        let hands = [DVec2::new(20.0, 5.0), DVec2::new(80.0, 5.0)];
        let via = via_point(&obstacle, &line, Side::Above, hands, (3.0, REACH), false);
        assert_eq!(via.method, ViaMethod::ExtremePoint);
        assert_eq!(via.fallback, Some(Fallback::ParallelBeams));
        assert!(
            (via.point - DVec2::new(50.0, 8.0)).length() < 1e-9,
            "{}",
            via.point
        );
    }

    #[test]
    fn a_hand_inside_or_near_the_obstacle_falls_back_to_the_extreme_point() {
        let rect = Obstacle::Rect {
            center: DVec2::new(50.0, 20.0),
            size: DVec2::new(20.0, 10.0),
            angle: 0.0,
        };
        let line = jto(rect.center());
        let inside = [DVec2::new(50.0, 20.0), DVec2::new(90.0, 20.0)];
        let via = via_point(&rect, &line, Side::Below, inside, (4.0, REACH), false);
        assert_eq!(via.method, ViaMethod::ExtremePoint);
        assert_eq!(via.fallback, Some(Fallback::StartHandTooClose));
        assert!(line.offset(via.point) < 0.0);
        let near = [DVec2::new(20.0, 0.0), DVec2::new(60.4, 20.0)];
        let via = via_point(&rect, &line, Side::Below, near, (4.0, REACH), false);
        assert_eq!(via.fallback, Some(Fallback::TargetHandTooClose));
        let clear = [DVec2::new(20.0, 0.0), DVec2::new(60.6, 20.0)];
        let via = via_point(&rect, &line, Side::Below, clear, (4.0, REACH), false);
        assert_eq!(via.method, ViaMethod::Beams);
    }

    /// A table top from x = 20 to x = 520 cm, y = 21 … 25 cm: far beyond reach.
    fn table_top() -> Obstacle {
        Obstacle::Rect {
            center: DVec2::new(270.0, 23.0),
            size: DVec2::new(500.0, 4.0),
            angle: 0.0,
        }
    }

    #[test]
    fn the_beams_of_a_table_beyond_reach_touch_its_near_part() {
        // A table top from x = 20 to x = 520, y = 21 … 25: from under it and from above it the
        // beams on the upper side touch its near edge, and the via point lies above that edge.
        let table = table_top();
        let line = JtoLine::new(&crate::model::Body::default(), &table, REACH);
        let hands = [DVec2::new(42.8, 3.0), DVec2::new(60.0, 27.0)];
        let via = via_point(&table, &line, Side::Above, hands, (5.0, REACH), false);
        assert_eq!(via.method, ViaMethod::Beams);
        for t in via.touching.unwrap() {
            assert!((t.x - 20.0).abs() < 1e-9, "{t}");
        }
        assert!(
            via.point.y > 25.0 && (0.0..30.0).contains(&via.point.x),
            "{}",
            via.point
        );
    }

    #[test]
    fn a_second_via_point_around_a_table_beyond_reach_lies_above_its_near_edge() {
        // From a via posture's hand beside the near edge, the via point rises straight up from
        // the edge's top corner (20, 25), whatever side of it the hand is on; an obstacle
        // within reach keeps the beams.
        let table = table_top();
        let line = JtoLine::new(&crate::model::Body::default(), &table, REACH);
        for hand in [DVec2::new(9.5, 26.0), DVec2::new(12.0, 18.0)] {
            let hands = [hand, DVec2::new(60.0, 26.0)];
            let via = via_point(&table, &line, Side::Above, hands, (30.0, REACH), true);
            assert_eq!(via.method, ViaMethod::NearEnd);
            assert!(
                (via.point - DVec2::new(20.0, 55.0)).length() < 1e-9,
                "{}",
                via.point
            );
            assert!((via.direction - DVec2::Y).length() < 1e-9);
            let first = via_point(&table, &line, Side::Above, hands, (30.0, REACH), false);
            assert_eq!(first.method, ViaMethod::Beams);
        }
        let small = circle(50.0, 40.0, 8.0);
        let hands = [DVec2::new(20.0, 40.0), DVec2::new(80.0, 40.0)];
        let via = via_point(
            &small,
            &jto(small.center()),
            Side::Above,
            hands,
            (5.0, REACH),
            true,
        );
        assert_eq!(via.method, ViaMethod::Beams);
    }
}
