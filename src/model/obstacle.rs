//! Obstacles (thesis ch. 4, docs/model.md §7): circles and rectangles (optionally rotated), and
//! whether a posture brings any moving segment into contact with one.
//!
//! The thesis tests limbs against an obstacle's sides with its linear interpolation (eq. 14–19),
//! which misses a limb wholly inside and divides by zero for a horizontal limb; Reach asks
//! parry2d's distance query instead, which treats obstacles as solids, and keeps eq. 14–19 as a
//! cross-check in the tests. Limbs are segments, or capsules when they have a thickness.

use glam::DVec2;
use parry2d_f64::math::Pose;
use parry2d_f64::query;
use parry2d_f64::shape::{Ball, Cuboid, Segment, Shape};

use super::body::{ContactPoint, JOINT_COUNT, Joints, SEGMENT_NAMES};
use super::math;
use super::{Body, InputError};

/// The most obstacles a scenario may hold.
pub const MAX_OBSTACLES: usize = 32;
/// The largest obstacle dimension and distance from the hip accepted (cm).
pub const MAX_EXTENT: f64 = 100_000.0;

/// A circle or a rectangle in the work-space (cm, degrees).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Obstacle {
    Circle {
        center: DVec2,
        radius: f64,
    },
    /// `size` is width × height before the rectangle is turned counter-clockwise by `angle`.
    Rect {
        center: DVec2,
        size: DVec2,
        angle: f64,
    },
}

/// Which moving segment touches which obstacle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Hit {
    /// 0 torso, 1 upper arm, 2 forearm, 3 a hand-held tool.
    pub segment: usize,
    /// The obstacle's index in the scenario.
    pub obstacle: usize,
}

impl Hit {
    /// The segment's name.
    pub fn segment_name(&self) -> &'static str {
        SEGMENT_NAMES.get(self.segment).copied().unwrap_or("tool")
    }
}

impl Obstacle {
    /// The obstacle's centre.
    pub fn center(&self) -> DVec2 {
        match *self {
            Obstacle::Circle { center, .. } | Obstacle::Rect { center, .. } => center,
        }
    }

    /// Checks that the obstacle is finite, of positive size and within reach of sense;
    /// `field` names it in errors (e.g. `obstacles[2]`).
    pub fn validate(&self, field: &str) -> Result<(), InputError> {
        let center = self.center();
        if !(center.is_finite() && center.length() <= MAX_EXTENT) {
            return Err(InputError::new(
                format!("{field}.center"),
                format!(
                    "the centre must be two finite numbers of cm within {MAX_EXTENT} cm of the origin, got [{}, {}]",
                    center.x, center.y
                ),
            ));
        }
        match *self {
            Obstacle::Circle { radius, .. } => {
                if !(radius.is_finite() && radius > 0.0 && radius <= MAX_EXTENT) {
                    return Err(InputError::new(
                        format!("{field}.radius"),
                        format!(
                            "the radius must be a number of cm greater than 0 and at most {MAX_EXTENT}, got {radius:?}"
                        ),
                    ));
                }
            }
            Obstacle::Rect { size, angle, .. } => {
                if !(size.is_finite()
                    && size.min_element() > 0.0
                    && size.max_element() <= MAX_EXTENT)
                {
                    return Err(InputError::new(
                        format!("{field}.size"),
                        format!(
                            "the width and height must be numbers of cm greater than 0 and at most {MAX_EXTENT}, got [{}, {}]",
                            size.x, size.y
                        ),
                    ));
                }
                if !(angle.is_finite() && angle.abs() <= 360.0) {
                    return Err(InputError::new(
                        format!("{field}.angle"),
                        format!(
                            "the angle must be a number of degrees from -360 to 360, got {angle:?}"
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// A circle around the obstacle: its centre and the radius that holds it.
    pub fn bounding_radius(&self) -> f64 {
        match *self {
            Obstacle::Circle { radius, .. } => radius,
            Obstacle::Rect { size, .. } => size.length() / 2.0,
        }
    }

    /// A rectangle's corners, counter-clockwise; empty for a circle.
    pub fn corners(&self) -> Vec<DVec2> {
        match *self {
            Obstacle::Circle { .. } => Vec::new(),
            Obstacle::Rect {
                center,
                size,
                angle,
            } => {
                let half = size / 2.0;
                let turn = math::unit(angle.to_radians());
                [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                    .into_iter()
                    .map(|(sx, sy)| center + turn.rotate(DVec2::new(sx * half.x, sy * half.y)))
                    .collect()
            }
        }
    }

    /// The obstacle's point farthest in `direction` (a support point).
    pub fn extreme_point(&self, direction: DVec2) -> DVec2 {
        let d = direction.normalize_or(DVec2::X);
        match *self {
            Obstacle::Circle { center, radius } => center + radius * d,
            Obstacle::Rect { .. } => self
                .corners()
                .into_iter()
                .max_by(|a, b| a.dot(d).total_cmp(&b.dot(d)))
                .expect("a rectangle has corners"),
        }
    }

    /// Whether `point` is inside the obstacle or on its boundary.
    pub fn contains(&self, point: DVec2) -> bool {
        match *self {
            Obstacle::Circle { center, radius } => point.distance(center) <= radius,
            Obstacle::Rect { size, .. } => self.local(point).abs().cmple(size / 2.0).all(),
        }
    }

    /// How far `point` is from the obstacle (cm); 0 inside it or on its boundary.
    pub fn gap(&self, point: DVec2) -> f64 {
        match *self {
            Obstacle::Circle { center, radius } => (point.distance(center) - radius).max(0.0),
            Obstacle::Rect { size, .. } => (self.local(point).abs() - size / 2.0)
                .max(DVec2::ZERO)
                .length(),
        }
    }

    /// Where the segment from `a` to `b` meets the obstacle, or comes nearest it: the middle
    /// of its points (at twentieths of the way) that lie nearest, so the middle of the part
    /// inside where it enters. Fig. 10's and 20's limb that would hit is crossed and named
    /// there, on the obstacle, rather than at its middle, which may lie well outside.
    pub fn touching_point(&self, a: DVec2, b: DVec2) -> DVec2 {
        let points: Vec<DVec2> = (0..=20).map(|i| a.lerp(b, f64::from(i) / 20.0)).collect();
        let least = points
            .iter()
            .map(|&p| self.gap(p))
            .fold(f64::INFINITY, f64::min);
        let nearest: Vec<DVec2> = points
            .into_iter()
            .filter(|&p| self.gap(p) <= least + 1e-9)
            .collect();
        nearest[nearest.len() / 2]
    }

    /// `point` in a rectangle's own frame (its centre at the origin, its sides along the
    /// axes); a circle's frame is the world's, moved to its centre.
    fn local(&self, point: DVec2) -> DVec2 {
        match *self {
            Obstacle::Circle { center, .. } => point - center,
            Obstacle::Rect { center, angle, .. } => {
                math::unit(-angle.to_radians()).rotate(point - center)
            }
        }
    }

    /// The obstacle as a parry2d shape and its pose.
    fn shape(&self) -> (Pose, Box<dyn Shape>) {
        match *self {
            Obstacle::Circle { center, radius } => {
                (Pose::from_translation(center), Box::new(Ball::new(radius)))
            }
            Obstacle::Rect {
                center,
                size,
                angle,
            } => (
                Pose::from_parts(center, math::rotation(angle.to_radians())),
                Box::new(Cuboid::new(size / 2.0)),
            ),
        }
    }
}

/// The obstacles of a task, ready for collision queries against a body's segments.
pub struct Collider {
    obstacles: Vec<(Obstacle, Pose, Box<dyn Shape>)>,
    /// Half a limb's thickness (cm): limbs are capsules of this radius.
    limb_radius: f64,
}

impl Collider {
    /// Prepares `obstacles` for limbs `limb_thickness` cm thick.
    pub fn new(obstacles: &[Obstacle], limb_thickness: f64) -> Self {
        Self {
            obstacles: obstacles
                .iter()
                .map(|o| {
                    let (pose, shape) = o.shape();
                    (*o, pose, shape)
                })
                .collect(),
            limb_radius: limb_thickness / 2.0,
        }
    }

    /// Whether there is nothing to collide with.
    pub fn is_empty(&self) -> bool {
        self.obstacles.is_empty()
    }

    /// The moving segments at `joints`, with the tool when the contact point is one.
    pub fn segments(body: &Body, joints: &Joints, contact: &ContactPoint) -> Vec<(DVec2, DVec2)> {
        let mut segments = joints.segments().to_vec();
        if let ContactPoint::Tool { .. } = contact {
            segments.push((joints.fingertip(), body.contact_location(joints, contact)));
        }
        segments
    }

    /// The smallest gap (cm) between any of `segments` (thickened) and any obstacle, with the
    /// segment and obstacle that make it; a gap ≤ 0 is a collision. Gaps known to exceed
    /// `enough` are not computed exactly: any value above `enough` may stand for them.
    pub fn clearance(&self, segments: &[(DVec2, DVec2)], enough: f64) -> Option<(f64, Hit)> {
        let mut best: Option<(f64, Hit)> = None;
        for (k, &(a, b)) in segments.iter().enumerate() {
            for (i, (obstacle, pose, shape)) in self.obstacles.iter().enumerate() {
                let rough = distance_to_segment(obstacle.center(), a, b)
                    - obstacle.bounding_radius()
                    - self.limb_radius;
                let gap = if rough > enough {
                    rough
                } else {
                    self.exact_gap(a, b, pose, shape.as_ref())
                };
                if best.is_none_or(|(g, _)| gap < g) {
                    best = Some((
                        gap,
                        Hit {
                            segment: k,
                            obstacle: i,
                        },
                    ));
                }
            }
        }
        best
    }

    /// The distance from the segment a–b to `shape` at `pose`, less the limbs' radius. These
    /// are the two functions parry's `query::distance` picks for a segment and a ball or a
    /// cuboid; called directly, its dispatcher, with every other pair of shapes it can measure,
    /// stays out of the page's wasm (README.md, "Page size and speed").
    fn exact_gap(&self, a: DVec2, b: DVec2, pose: &Pose, shape: &dyn Shape) -> f64 {
        let segment = Segment::new(a, b);
        let pos12 = Pose::IDENTITY.inv_mul(pose);
        let distance = match (shape.as_ball(), shape.as_support_map()) {
            (Some(ball), _) => {
                query::details::distance_convex_polyhedron_ball(&pos12, &segment, ball)
            }
            (None, Some(solid)) => {
                query::details::distance_support_map_support_map(&pos12, &segment, solid)
            }
            (None, None) => 0.0,
        };
        distance - self.limb_radius
    }

    /// The first segment (from the torso outward) that touches an obstacle, if any.
    pub fn hit(&self, segments: &[(DVec2, DVec2)]) -> Option<Hit> {
        for (k, &(a, b)) in segments.iter().enumerate() {
            for (i, (obstacle, pose, shape)) in self.obstacles.iter().enumerate() {
                let rough = distance_to_segment(obstacle.center(), a, b)
                    - obstacle.bounding_radius()
                    - self.limb_radius;
                if rough <= 0.0 && self.exact_gap(a, b, pose, shape.as_ref()) <= 0.0 {
                    return Some(Hit {
                        segment: k,
                        obstacle: i,
                    });
                }
            }
        }
        None
    }
}

/// The distance from `p` to the segment `a`–`b`.
pub fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let t = if ab.length_squared() > 0.0 {
        ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    p.distance(a + t * ab)
}

/// Checks a list of obstacles: at most [`MAX_OBSTACLES`], each valid.
pub fn validate_all(obstacles: &[Obstacle]) -> Result<(), InputError> {
    if obstacles.len() > MAX_OBSTACLES {
        return Err(InputError::new(
            "obstacles",
            format!("at most {MAX_OBSTACLES} obstacles, got {}", obstacles.len()),
        ));
    }
    for (i, o) in obstacles.iter().enumerate() {
        o.validate(&format!("obstacles[{i}]"))?;
    }
    Ok(())
}

/// The moving segments' count, the tool included when there is one.
pub fn segment_count(contact: &ContactPoint) -> usize {
    JOINT_COUNT + usize::from(matches!(contact, ContactPoint::Tool { .. }))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A limb through a circle is touched in the middle of its part inside; one that passes
    /// by, at its point nearest the circle (Fig. 10's and 20's cross).
    #[test]
    fn a_segment_touches_an_obstacle_in_the_middle_of_its_part_inside() {
        let circle = Obstacle::Circle {
            center: DVec2::new(30.0, 0.0),
            radius: 5.0,
        };
        let through = circle.touching_point(DVec2::new(0.0, 0.0), DVec2::new(40.0, 0.0));
        assert!(through.distance(DVec2::new(30.0, 0.0)) < 2.1, "{through}");
        let past = circle.touching_point(DVec2::new(0.0, 8.0), DVec2::new(40.0, 8.0));
        assert!(past.distance(DVec2::new(30.0, 8.0)) < 1e-9, "{past}");
    }

    fn circle(x: f64, y: f64, r: f64) -> Obstacle {
        Obstacle::Circle {
            center: DVec2::new(x, y),
            radius: r,
        }
    }

    #[test]
    fn a_segment_through_a_circle_or_wholly_inside_it_collides() {
        let collider = Collider::new(&[circle(0.0, 0.0, 5.0)], 0.0);
        let through = [(DVec2::new(-10.0, 0.0), DVec2::new(10.0, 0.0))];
        let inside = [(DVec2::new(-1.0, 0.0), DVec2::new(1.0, 0.0))];
        let outside = [(DVec2::new(-10.0, 6.0), DVec2::new(10.0, 6.0))];
        assert!(collider.hit(&through).is_some());
        assert!(collider.hit(&inside).is_some());
        assert!(collider.hit(&outside).is_none());
        let (gap, _) = collider.clearance(&outside, f64::INFINITY).unwrap();
        assert!((gap - 1.0).abs() < 1e-9, "{gap}");
    }

    #[test]
    fn thickness_makes_a_near_miss_a_hit() {
        let near = [(DVec2::new(-10.0, 6.0), DVec2::new(10.0, 6.0))];
        assert!(
            Collider::new(&[circle(0.0, 0.0, 5.0)], 1.0)
                .hit(&near)
                .is_none()
        );
        assert!(
            Collider::new(&[circle(0.0, 0.0, 5.0)], 2.5)
                .hit(&near)
                .is_some()
        );
    }

    #[test]
    fn a_horizontal_limb_against_a_rotated_rectangle() {
        let rect = Obstacle::Rect {
            center: DVec2::new(0.0, 0.0),
            size: DVec2::new(10.0, 2.0),
            angle: 90.0,
        };
        let collider = Collider::new(&[rect], 0.0);
        // Turned upright, the rectangle reaches y = ±5: a horizontal limb at y = 4 hits it.
        assert!(
            collider
                .hit(&[(DVec2::new(-3.0, 4.0), DVec2::new(3.0, 4.0))])
                .is_some()
        );
        assert!(
            collider
                .hit(&[(DVec2::new(-3.0, 5.5), DVec2::new(3.0, 5.5))])
                .is_none()
        );
        assert!(rect.contains(DVec2::new(0.5, 4.0)) && !rect.contains(DVec2::new(2.0, 0.0)));
    }

    #[test]
    fn the_rough_bound_never_hides_a_closer_gap() {
        let rect = Obstacle::Rect {
            center: DVec2::new(20.0, 0.0),
            size: DVec2::new(4.0, 30.0),
            angle: 30.0,
        };
        let collider = Collider::new(&[rect], 0.0);
        let segment = [(DVec2::new(0.0, 0.0), DVec2::new(10.0, 3.0))];
        let (exact, _) = collider.clearance(&segment, f64::INFINITY).unwrap();
        let (bounded, _) = collider.clearance(&segment, -f64::INFINITY).unwrap();
        assert!(bounded <= exact + 1e-9);
    }

    #[test]
    fn bad_obstacles_name_their_field() {
        let err = |o: Obstacle| o.validate("obstacles[0]").unwrap_err().field;
        assert_eq!(err(circle(0.0, 0.0, -1.0)), "obstacles[0].radius");
        assert_eq!(err(circle(f64::NAN, 0.0, 1.0)), "obstacles[0].center");
        let flat = Obstacle::Rect {
            center: DVec2::ZERO,
            size: DVec2::new(3.0, 0.0),
            angle: 0.0,
        };
        assert_eq!(err(flat), "obstacles[0].size");
    }
}
