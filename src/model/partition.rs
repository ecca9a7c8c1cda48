//! Partitioning the work-space (thesis Fig. 9, docs/model.md §7): the JTO line runs from the hip
//! through the obstacle's centre (for a very large obstacle, the centre of its part within
//! reach); a posture is "above" or "below" by the shoulder's side of that line, and each arm
//! segment that crosses the segment from the hip to the centre flips the class.

use glam::DVec2;
use parry2d_f64::math::Pose;
use parry2d_f64::query;
use parry2d_f64::shape::Segment;

use super::Body;
use super::body::Joints;
use super::math;
use super::obstacle::Obstacle;

/// Which way around an obstacle a posture takes the body.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// To the left of the directed JTO line hip → centre (counter-clockwise side).
    Above,
    /// To the right of it.
    Below,
}

impl Side {
    pub fn flipped(self) -> Self {
        match self {
            Side::Above => Side::Below,
            Side::Below => Side::Above,
        }
    }

    /// `"above"` or `"below"`.
    pub fn name(self) -> &'static str {
        match self {
            Side::Above => "above",
            Side::Below => "below",
        }
    }

    /// +1 above, −1 below: the sign of the left normal of the JTO line that points to this side.
    pub fn sign(self) -> f64 {
        match self {
            Side::Above => 1.0,
            Side::Below => -1.0,
        }
    }
}

/// The JTO (joint-to-obstacle) line of one obstacle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JtoLine {
    pub hip: DVec2,
    /// The obstacle's centre, or the centre of its part within reach.
    pub center: DVec2,
}

impl JtoLine {
    /// The JTO line from the body's hip to `obstacle`'s centre within a reach of `reach` cm.
    pub fn new(body: &Body, obstacle: &Obstacle, reach: f64) -> Self {
        Self {
            hip: body.hip(),
            center: center_within_reach(obstacle, body.hip(), reach),
        }
    }

    /// The unit normal to the line on the "above" side (its left).
    pub fn above_normal(&self) -> DVec2 {
        (self.center - self.hip).perp().normalize_or(DVec2::Y)
    }

    /// Signed distance of `p` from the line, positive above.
    pub fn offset(&self, p: DVec2) -> f64 {
        (p - self.hip).dot(self.above_normal())
    }

    /// The class of a posture with these joints (Fig. 9): the shoulder's side of the line, then
    /// flipped by each arm segment (upper arm, forearm, and a tool if `tool_tip` is given) that
    /// crosses the segment hip → centre. A shoulder exactly on the line counts as above.
    pub fn classify(&self, joints: &Joints, tool_tip: Option<DVec2>) -> Side {
        let mut side = if self.offset(joints.0[1]) >= 0.0 {
            Side::Above
        } else {
            Side::Below
        };
        let jto = Segment::new(self.hip, self.center);
        let mut arm = vec![(joints.0[1], joints.0[2]), (joints.0[2], joints.0[3])];
        if let Some(tip) = tool_tip {
            arm.push((joints.0[3], tip));
        }
        for (a, b) in arm {
            let limb = Segment::new(a, b);
            // What parry's `query::intersection_test` picks for two segments, called directly
            // (see `Collider::exact_gap`).
            let pos12 = Pose::IDENTITY.inv_mul(&Pose::IDENTITY);
            if query::details::intersection_test_support_map_support_map(&pos12, &limb, &jto) {
                side = side.flipped();
            }
        }
        side
    }
}

/// The number of sides of the polygon that stands for the reach disc and for circles when an
/// obstacle is cut to its part within reach.
const DISC_SIDES: usize = 256;

/// The centre of the part of `obstacle` within `reach` of `hip`: the centre itself when the
/// obstacle lies wholly within reach, else the centroid of [`outline_within_reach`], or the
/// centre if nothing of it is within reach.
pub fn center_within_reach(obstacle: &Obstacle, hip: DVec2, reach: f64) -> DVec2 {
    outline_within_reach(obstacle, hip, reach)
        .and_then(|within| centroid(&within))
        .unwrap_or(obstacle.center())
}

/// The part of `obstacle` within `reach` of `hip`, as a convex polygon (the obstacle clipped to
/// the reach disc, circles as 256-gons), when the obstacle reaches beyond; `None` when it lies
/// wholly within reach.
pub fn outline_within_reach(obstacle: &Obstacle, hip: DVec2, reach: f64) -> Option<Vec<DVec2>> {
    let farthest = obstacle.center().distance(hip) + obstacle.bounding_radius();
    if farthest <= reach {
        return None;
    }
    let outline = match *obstacle {
        Obstacle::Circle { center, radius } => regular_polygon(center, radius),
        Obstacle::Rect { .. } => obstacle.corners(),
    };
    let within = clip_convex(&outline, &regular_polygon(hip, reach));
    (within.len() >= 3).then_some(within)
}

fn regular_polygon(center: DVec2, radius: f64) -> Vec<DVec2> {
    (0..DISC_SIDES)
        .map(|i| {
            let angle = std::f64::consts::TAU * i as f64 / DISC_SIDES as f64;
            center + radius * math::unit(angle)
        })
        .collect()
}

/// The part of the convex polygon `subject` inside the convex, counter-clockwise polygon
/// `clip` (Sutherland–Hodgman).
fn clip_convex(subject: &[DVec2], clip: &[DVec2]) -> Vec<DVec2> {
    let mut polygon = subject.to_vec();
    for (i, &a) in clip.iter().enumerate() {
        let b = clip[(i + 1) % clip.len()];
        let inside = |p: DVec2| (b - a).perp_dot(p - a) >= 0.0;
        let input = std::mem::take(&mut polygon);
        for (j, &p) in input.iter().enumerate() {
            let q = input[(j + 1) % input.len()];
            match (inside(p), inside(q)) {
                (true, true) => polygon.push(q),
                (true, false) => polygon.push(crossing(p, q, a, b)),
                (false, true) => polygon.extend([crossing(p, q, a, b), q]),
                (false, false) => {}
            }
        }
        if polygon.is_empty() {
            break;
        }
    }
    polygon
}

/// Where the segment p–q crosses the line through a and b.
fn crossing(p: DVec2, q: DVec2, a: DVec2, b: DVec2) -> DVec2 {
    let edge = b - a;
    let t = edge.perp_dot(a - p) / edge.perp_dot(q - p);
    p + t * (q - p)
}

/// The centroid of a simple polygon, or `None` if its area is 0.
fn centroid(polygon: &[DVec2]) -> Option<DVec2> {
    let mut area = 0.0;
    let mut sum = DVec2::ZERO;
    for (i, &p) in polygon.iter().enumerate() {
        let q = polygon[(i + 1) % polygon.len()];
        let cross = p.perp_dot(q);
        area += cross;
        sum += (p + q) * cross;
    }
    (area.abs() > 1e-12).then(|| sum / (3.0 * area))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Posture;

    fn line() -> JtoLine {
        JtoLine {
            hip: DVec2::ZERO,
            center: DVec2::new(60.0, 30.0),
        }
    }

    #[test]
    fn above_is_the_left_of_the_line_from_the_hip_to_the_centre() {
        let l = line();
        assert!(l.offset(DVec2::new(0.0, 50.0)) > 0.0);
        assert!(l.offset(DVec2::new(50.0, 0.0)) < 0.0);
    }

    #[test]
    fn an_upright_posture_reaching_over_is_above_and_one_whose_arm_crosses_the_line_is_below() {
        let body = Body::default();
        let l = line();
        // Upright, arm forward and up: shoulder above, no limb crosses hip → centre.
        let over = body.joints(&Posture([90.0, 290.0, 20.0]));
        assert_eq!(l.classify(&over, None), Side::Above);
        // Upright, arm pointing down-forward through the JTO segment: the upper arm or forearm
        // crosses it once, so the shoulder's "above" flips to "below".
        let under = body.joints(&Posture([90.0, 220.0, 0.0]));
        let crossings = [(under.0[1], under.0[2]), (under.0[2], under.0[3])]
            .iter()
            .filter(|(a, b)| {
                let (p, q) = (l.offset(*a), l.offset(*b));
                p.signum() != q.signum()
            })
            .count();
        assert_eq!(crossings, 1, "the test posture crosses the line once");
        assert_eq!(l.classify(&under, None), Side::Below);
    }

    #[test]
    fn a_small_obstacle_keeps_its_centre_and_a_table_beyond_reach_is_cut_to_reach() {
        let small = Obstacle::Circle {
            center: DVec2::new(50.0, 40.0),
            radius: 5.0,
        };
        assert_eq!(
            center_within_reach(&small, DVec2::ZERO, 128.0),
            small.center()
        );
        // A long table top from x = 30 to x = 530 at y = 0…4: within reach it ends near x = 128.
        let table = Obstacle::Rect {
            center: DVec2::new(280.0, 2.0),
            size: DVec2::new(500.0, 4.0),
            angle: 0.0,
        };
        let c = center_within_reach(&table, DVec2::ZERO, 128.0);
        assert!((c.x - 79.0).abs() < 0.5 && (c.y - 2.0).abs() < 0.1, "{c}");
    }

    #[test]
    fn clipping_a_square_to_a_half_plane_shaped_polygon() {
        let square = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(2.0, 2.0),
            DVec2::new(0.0, 2.0),
        ];
        let left = vec![
            DVec2::new(-10.0, -10.0),
            DVec2::new(1.0, -10.0),
            DVec2::new(1.0, 10.0),
            DVec2::new(-10.0, 10.0),
        ];
        let part = clip_convex(&square, &left);
        let c = centroid(&part).unwrap();
        assert!((c - DVec2::new(0.5, 1.0)).length() < 1e-12, "{c}");
    }
}
