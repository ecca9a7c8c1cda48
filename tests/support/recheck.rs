//! An independent check of a movement against obstacles, for tests: the movement re-sampled ten
//! times finer than the model samples it, each limb tested with plain geometry written here
//! (not parry2d): a segment meets a circle when its distance from the centre is at most the
//! radius; it meets a rectangle when it crosses a side (the thesis's eq. 14–19, solved without
//! dividing by D1y) or lies inside.

use glam::DVec2;
use reach::model::movement::{MotorPlan, sample_at};
use reach::model::obstacle::Obstacle;
use reach::model::{Body, ContactPoint, Posture};

pub fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let t = if ab.length_squared() > 0.0 {
        ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    p.distance(a + t * ab)
}

/// Eq. 14–19: the segments O1 + α D1 and O2 + β D2 share a point with 0 ≤ α, β ≤ 1. Solved by
/// Cramer's rule, which is eq. 18–19 rearranged so that no single component is a divisor.
pub fn segments_cross(o1: DVec2, d1: DVec2, o2: DVec2, d2: DVec2) -> bool {
    let det = d1.x * d2.y - d1.y * d2.x;
    if det.abs() < 1e-12 {
        return false;
    }
    let r = o2 - o1;
    let alpha = (r.x * d2.y - r.y * d2.x) / det;
    let beta = (r.x * d1.y - r.y * d1.x) / det;
    (0.0..=1.0).contains(&alpha) && (0.0..=1.0).contains(&beta)
}

pub fn rect_corners(center: DVec2, size: DVec2, angle: f64) -> [DVec2; 4] {
    let (s, c) = angle.to_radians().sin_cos();
    let rotate = |v: DVec2| DVec2::new(c * v.x - s * v.y, s * v.x + c * v.y);
    let h = size / 2.0;
    [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
        .map(|(x, y)| center + rotate(DVec2::new(x * h.x, y * h.y)))
}

fn inside_rect(p: DVec2, center: DVec2, size: DVec2, angle: f64) -> bool {
    let (s, c) = (-angle).to_radians().sin_cos();
    let d = p - center;
    let local = DVec2::new(c * d.x - s * d.y, s * d.x + c * d.y);
    local.x.abs() <= size.x / 2.0 && local.y.abs() <= size.y / 2.0
}

/// Whether the limb a–b touches `obstacle`.
pub fn limb_touches(a: DVec2, b: DVec2, obstacle: &Obstacle) -> bool {
    match *obstacle {
        Obstacle::Circle { center, radius } => distance_to_segment(center, a, b) <= radius,
        Obstacle::Rect {
            center,
            size,
            angle,
        } => {
            let corners = rect_corners(center, size, angle);
            (0..4).any(|i| segments_cross(a, b - a, corners[i], corners[(i + 1) % 4] - corners[i]))
                || inside_rect(a, center, size, angle)
        }
    }
}

/// The limbs of a posture: torso, upper arm, forearm, and the tool if the contact is one.
pub fn limbs(body: &Body, contact: &ContactPoint, posture: &Posture) -> Vec<(DVec2, DVec2)> {
    let joints = body.joints(posture);
    let mut limbs = joints.segments().to_vec();
    if let ContactPoint::Tool { .. } = contact {
        limbs.push((joints.fingertip(), body.contact_location(&joints, contact)));
    }
    limbs
}

/// The first instant (ms) at which the movement touches an obstacle, sampled every
/// `spacing_ms`, or `None`.
pub fn first_touch(
    body: &Body,
    contact: &ContactPoint,
    start: &Posture,
    plans: &[MotorPlan],
    obstacles: &[Obstacle],
    spacing_ms: f64,
) -> Option<f64> {
    let end = plans.iter().map(MotorPlan::end_ms).fold(0.0, f64::max);
    let steps = (end / spacing_ms).ceil().max(1.0) as usize;
    (0..=steps)
        .map(|i| end * i as f64 / steps as f64)
        .find(|&t| {
            let posture = sample_at(body, contact, start, plans, t).posture;
            limbs(body, contact, &posture)
                .iter()
                .any(|&(a, b)| obstacles.iter().any(|o| limb_touches(a, b, o)))
        })
}

/// The first touch of a planned movement, re-checked ten times finer than the model sampled it.
pub fn movement_touch(
    task: &reach::model::Task,
    outcome: &reach::model::task::Outcome,
) -> Option<f64> {
    let samples = outcome.trajectory.samples.len().max(2);
    let spacing = outcome.movement_time / (samples - 1) as f64 / 10.0;
    first_touch(
        &task.body,
        &task.contact,
        &task.start,
        &outcome.plans,
        &task.obstacles,
        spacing,
    )
}
