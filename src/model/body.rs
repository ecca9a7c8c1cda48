//! The seated stick figure (thesis Fig. 2, docs/model.md §1) and its forward kinematics (eq. 1–2).
//!
//! The figure is seen from its right side, facing +x. The hip joint is at `hip`; the thigh lies
//! along +x and does not move. Three segments move: torso (hip → shoulder), upper arm
//! (shoulder → elbow) and forearm with hand (elbow → fingertip).

use glam::DVec2;

use super::InputError;
use super::math;

/// Number of joints (and of moving segments) of the figure: hip, shoulder, elbow.
pub const JOINT_COUNT: usize = 3;

/// The joints' names, in posture order.
pub const JOINT_NAMES: [&str; JOINT_COUNT] = ["hip", "shoulder", "elbow"];

/// The moving segments' names, in posture order.
pub const SEGMENT_NAMES: [&str; JOINT_COUNT] = ["torso", "upper arm", "forearm"];

/// Default segment lengths in cm: torso, upper arm, forearm + hand (docs/model.md §1).
pub const DEFAULT_SEGMENTS: [f64; JOINT_COUNT] = [50.0, 33.0, 45.0];

/// Default joint ranges in degrees, `[low, high]` for hip, shoulder, elbow (docs/model.md §1).
pub const DEFAULT_LIMITS: [[f64; 2]; JOINT_COUNT] = [[30.0, 110.0], [120.0, 360.0], [0.0, 150.0]];

/// Default start posture: upright, upper arm hanging, forearm forward (docs/model.md §1).
pub const DEFAULT_START: Posture = Posture([90.0, 180.0, 90.0]);

/// Length of the thigh drawn as scenery along +x from the hip (cm). The thesis gives none; the
/// thigh never moves and takes no part in the model, so this only sets the picture.
pub const THIGH_LENGTH: f64 = 45.0;

/// Length of the shank drawn as scenery, hanging straight down from the knee (cm).
pub const SHANK_LENGTH: f64 = 45.0;

/// A posture P = (θ1, θ2, θ3) in degrees: hip, shoulder, elbow. Each angle is the
/// counter-clockwise rotation of a segment from the extension of the segment before it; θ1 is
/// measured from the thigh, i.e. from +x (docs/model.md §1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Posture(pub [f64; JOINT_COUNT]);

/// Each joint's rotation (cos θj, sin θj): all that forward kinematics needs of a posture.
pub type Rotations = [DVec2; JOINT_COUNT];

impl Posture {
    /// The joints' rotations (cos θj, sin θj).
    pub fn rotations(&self) -> Rotations {
        self.0.map(|angle| math::unit(angle.to_radians()))
    }
}

/// The point of the body (or of a hand-held tool) that the task brings to the target
/// (docs/model.md §1, the thesis's "contact point"). Forward kinematics is computed for it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum ContactPoint {
    /// The fingertip, the distal end of the forearm + hand (the default).
    #[default]
    Fingertip,
    /// A point on a moving segment (0 torso, 1 upper arm, 2 forearm), `fraction` of the way
    /// from its proximal joint (0) to its distal one (1).
    OnSegment { segment: usize, fraction: f64 },
    /// The tip of a hand-held tool `length` cm long that extends the forearm.
    Tool { length: f64 },
}

/// The longest hand-held tool accepted (cm).
pub const MAX_TOOL_LENGTH: f64 = 500.0;
/// The longest segment accepted (cm): a body several times a person's size.
pub const MAX_SEGMENT: f64 = 500.0;
/// The shortest segment accepted (cm): a tool's tip is found by extending the forearm by the
/// tool's length over the forearm's, a ratio that must stay finite.
pub const MIN_SEGMENT: f64 = 1.0;
/// The hip must lie within this distance of the origin (cm), as obstacles' centres must
/// (docs/model.md §1): far out, every coordinate of the body would round to the same few
/// values of f64, and distances between them to nothing.
pub const MAX_HIP_DISTANCE: f64 = 100_000.0;
/// Joint ranges must lie within ±this many degrees (two turns each way), so that a movement
/// turns each joint a bounded amount.
pub const MAX_ANGLE: f64 = 720.0;

/// The positions of the hip, shoulder, elbow and fingertip (cm), in that order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joints(pub [DVec2; JOINT_COUNT + 1]);

impl Joints {
    /// The hip joint.
    pub fn hip(&self) -> DVec2 {
        self.0[0]
    }

    /// The fingertip, the distal end of the forearm + hand.
    pub fn fingertip(&self) -> DVec2 {
        self.0[JOINT_COUNT]
    }

    /// The moving segments as (proximal, distal) joint pairs: torso, upper arm, forearm.
    pub fn segments(&self) -> [(DVec2, DVec2); JOINT_COUNT] {
        std::array::from_fn(|k| (self.0[k], self.0[k + 1]))
    }
}

/// The body: segment lengths, joint ranges and the hip's position. Built only through
/// [`Body::new`], so every `Body` is valid.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    segments: [f64; JOINT_COUNT],
    limits: [[f64; 2]; JOINT_COUNT],
    hip: DVec2,
}

impl Default for Body {
    fn default() -> Self {
        Self {
            segments: DEFAULT_SEGMENTS,
            limits: DEFAULT_LIMITS,
            hip: DVec2::ZERO,
        }
    }
}

impl Body {
    /// A body with the given segment lengths (cm), joint ranges (degrees, `[low, high]`) and hip
    /// position (cm). Lengths must be finite and positive; each range finite with low < high.
    pub fn new(
        segments: [f64; JOINT_COUNT],
        limits: [[f64; 2]; JOINT_COUNT],
        hip: [f64; 2],
    ) -> Result<Self, InputError> {
        for (k, &length) in segments.iter().enumerate() {
            if !(length.is_finite() && (MIN_SEGMENT..=MAX_SEGMENT).contains(&length)) {
                return Err(InputError::new(
                    format!("body.segments[{k}]"),
                    format!(
                        "the {} length must be a number of cm from {MIN_SEGMENT} to \
                         {MAX_SEGMENT}, got {length:?}",
                        SEGMENT_NAMES[k]
                    ),
                ));
            }
        }
        for (k, &[low, high]) in limits.iter().enumerate() {
            let within = |a: f64| a.is_finite() && a.abs() <= MAX_ANGLE;
            if !(within(low) && within(high) && low < high) {
                return Err(InputError::new(
                    format!("body.limits[{k}]"),
                    format!(
                        "the {} range must be two angles [low, high] in degrees from \
                         -{MAX_ANGLE} to {MAX_ANGLE} with low < high, got [{low}, {high}]",
                        JOINT_NAMES[k]
                    ),
                ));
            }
        }
        if !(hip[0].is_finite() && hip[1].is_finite())
            || DVec2::from_array(hip).length() > MAX_HIP_DISTANCE
        {
            return Err(InputError::new(
                "body.hip",
                format!(
                    "the hip position must be two finite numbers of cm within \
                     {MAX_HIP_DISTANCE} cm of the origin, got {hip:?}"
                ),
            ));
        }
        Ok(Self {
            segments,
            limits,
            hip: DVec2::from_array(hip),
        })
    }

    /// Segment lengths (cm): torso, upper arm, forearm + hand.
    pub fn segments(&self) -> [f64; JOINT_COUNT] {
        self.segments
    }

    /// Joint ranges (degrees), `[low, high]` for hip, shoulder, elbow.
    pub fn limits(&self) -> [[f64; 2]; JOINT_COUNT] {
        self.limits
    }

    /// The hip joint's position (cm).
    pub fn hip(&self) -> DVec2 {
        self.hip
    }

    /// The sum of the segment lengths: no contact point on the figure is farther from the hip.
    pub fn reach(&self) -> f64 {
        self.segments.iter().sum()
    }

    /// Whether `posture` is finite and within the joint ranges.
    pub fn fits(&self, posture: &Posture) -> bool {
        posture
            .0
            .iter()
            .zip(&self.limits)
            .all(|(angle, [low, high])| (low..=high).contains(&angle))
    }

    /// Checks that every posture of `postures` fits the joint ranges; the error names the first
    /// that does not as `{field}[i]`.
    pub fn check_postures(&self, postures: &[Posture], field: &str) -> Result<(), InputError> {
        match postures.iter().position(|p| !self.fits(p)) {
            Some(i) => self.check_posture(&postures[i], &format!("{field}[{i}]")),
            None => Ok(()),
        }
    }

    /// Checks that `posture` is finite and within the joint ranges; `field` names it in the error.
    pub fn check_posture(&self, posture: &Posture, field: &str) -> Result<(), InputError> {
        for (k, (&angle, &[low, high])) in posture.0.iter().zip(&self.limits).enumerate() {
            if !(angle.is_finite() && (low..=high).contains(&angle)) {
                return Err(InputError::new(
                    format!("{field}[{k}]"),
                    format!(
                        "the {} angle must be a finite number of degrees within [{low}, {high}], \
                         got {angle:?}",
                        JOINT_NAMES[k]
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Checks that `contact` names a point of this body: a segment that exists and a fraction
    /// from 0 to 1, or a tool of finite, non-negative length.
    pub fn check_contact(&self, contact: &ContactPoint) -> Result<(), InputError> {
        match *contact {
            ContactPoint::Fingertip => Ok(()),
            ContactPoint::OnSegment { segment, fraction } => {
                if segment >= JOINT_COUNT {
                    return Err(InputError::new(
                        "contact.segment",
                        format!(
                            "the segment must be 0 (torso), 1 (upper arm) or 2 (forearm), got {segment}"
                        ),
                    ));
                }
                if !(fraction.is_finite() && (0.0..=1.0).contains(&fraction)) {
                    return Err(InputError::new(
                        "contact.fraction",
                        format!(
                            "the fraction of the segment must be from 0 to 1, got {fraction:?}"
                        ),
                    ));
                }
                Ok(())
            }
            ContactPoint::Tool { length } => {
                if !(length.is_finite() && (0.0..=MAX_TOOL_LENGTH).contains(&length)) {
                    return Err(InputError::new(
                        "contact.tool",
                        format!(
                            "the tool length must be from 0 to {MAX_TOOL_LENGTH} cm, got {length:?}"
                        ),
                    ));
                }
                Ok(())
            }
        }
    }

    /// Where `contact` is when the body's joints are at `joints`.
    pub fn contact_location(&self, joints: &Joints, contact: &ContactPoint) -> DVec2 {
        match *contact {
            ContactPoint::Fingertip => joints.fingertip(),
            ContactPoint::OnSegment { segment, fraction } => {
                joints.0[segment].lerp(joints.0[segment + 1], fraction)
            }
            ContactPoint::Tool { length } => {
                let (elbow, tip) = joints.segments()[JOINT_COUNT - 1];
                tip + (tip - elbow) * (length / self.segments[JOINT_COUNT - 1])
            }
        }
    }

    /// Forward kinematics of the contact point alone (eq. 1–2).
    pub fn contact(&self, posture: &Posture, contact: &ContactPoint) -> DVec2 {
        self.contact_location(&self.joints(posture), contact)
    }

    /// For each joint, the farthest any point of the body (tool included) lies from it: a
    /// rotation of that joint by δ radians moves no point farther than this times δ.
    pub fn lever_arms(&self, contact: &ContactPoint) -> [f64; JOINT_COUNT] {
        let tool = match *contact {
            ContactPoint::Tool { length } => length,
            _ => 0.0,
        };
        std::array::from_fn(|k| self.segments[k..].iter().sum::<f64>() + tool)
    }

    /// Forward kinematics (eq. 1–2): joint k+1 = joint k + ℓk (cos φk, sin φk), where the
    /// absolute direction of segment k is φk = θ1 + … + θk.
    pub fn joints(&self, posture: &Posture) -> Joints {
        self.joints_from(&posture.rotations())
    }

    /// Forward kinematics from the joints' rotations (cos θj, sin θj): the direction
    /// (cos φk, sin φk) is the product of the rotations up to joint k, as complex numbers, which
    /// is eq. 1–2 with the angle sums taken by rotating. Knowledge bases keep their postures'
    /// rotations, so that planning needs no trigonometry per posture.
    pub fn joints_from(&self, rotations: &Rotations) -> Joints {
        let mut points = [self.hip; JOINT_COUNT + 1];
        let mut direction = DVec2::X;
        for k in 0..JOINT_COUNT {
            direction = direction.rotate(rotations[k]);
            points[k + 1] = points[k] + self.segments[k] * direction;
        }
        Joints(points)
    }

    /// The fixed scenery: hip, knee and foot, the thigh along +x and the shank hanging down.
    pub fn scenery(&self) -> [DVec2; 3] {
        let knee = self.hip + DVec2::new(THIGH_LENGTH, 0.0);
        [self.hip, knee, knee - DVec2::new(0.0, SHANK_LENGTH)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_posture_puts_the_fingertip_at_45_17() {
        let tip = Body::default().joints(&DEFAULT_START).fingertip();
        assert!((tip - DVec2::new(45.0, 17.0)).length() < 1e-12, "{tip}");
    }

    #[test]
    fn an_upright_straight_arm_overhead_reaches_the_full_length_above_the_hip() {
        let tip = Body::default()
            .joints(&Posture([90.0, 360.0, 0.0]))
            .fingertip();
        assert!((tip - DVec2::new(0.0, 128.0)).length() < 1e-12, "{tip}");
    }

    #[test]
    fn a_straight_arm_forward_from_an_upright_torso_is_horizontal_at_shoulder_height() {
        let j = Body::default().joints(&Posture([90.0, 270.0, 0.0]));
        assert!((j.0[1] - DVec2::new(0.0, 50.0)).length() < 1e-12);
        assert!((j.fingertip() - DVec2::new(78.0, 50.0)).length() < 1e-12);
    }

    #[test]
    fn the_hip_position_shifts_every_joint() {
        let body = Body::new(DEFAULT_SEGMENTS, DEFAULT_LIMITS, [10.0, -5.0]).unwrap();
        let tip = body.joints(&DEFAULT_START).fingertip();
        assert!((tip - DVec2::new(55.0, 12.0)).length() < 1e-12, "{tip}");
    }

    #[test]
    fn bad_lengths_ranges_and_hips_name_their_field() {
        let bad_length = Body::new([50.0, -1.0, 45.0], DEFAULT_LIMITS, [0.0, 0.0]).unwrap_err();
        assert_eq!(bad_length.field, "body.segments[1]");
        let nan_length = Body::new([f64::NAN, 33.0, 45.0], DEFAULT_LIMITS, [0.0, 0.0]);
        assert_eq!(nan_length.unwrap_err().field, "body.segments[0]");
        let mut reversed = DEFAULT_LIMITS;
        reversed[2] = [150.0, 0.0];
        let err = Body::new(DEFAULT_SEGMENTS, reversed, [0.0, 0.0]).unwrap_err();
        assert_eq!(err.field, "body.limits[2]");
        let mut empty = DEFAULT_LIMITS;
        empty[0] = [90.0, 90.0];
        let err = Body::new(DEFAULT_SEGMENTS, empty, [0.0, 0.0]).unwrap_err();
        assert_eq!(err.field, "body.limits[0]");
        let err = Body::new(DEFAULT_SEGMENTS, DEFAULT_LIMITS, [0.0, f64::INFINITY]).unwrap_err();
        assert_eq!(err.field, "body.hip");
        let huge = Body::new([50.0, 1e300, 45.0], DEFAULT_LIMITS, [0.0, 0.0]).unwrap_err();
        assert_eq!(huge.field, "body.segments[1]");
        let tiny = Body::new([50.0, 33.0, 5e-324], DEFAULT_LIMITS, [0.0, 0.0]).unwrap_err();
        assert_eq!(tiny.field, "body.segments[2]");
        let far = Body::new(DEFAULT_SEGMENTS, DEFAULT_LIMITS, [1e300, 0.0]).unwrap_err();
        assert_eq!(far.field, "body.hip");
        assert!(far.problem.contains("within 100000 cm"), "{}", far.problem);
        assert!(Body::new(DEFAULT_SEGMENTS, DEFAULT_LIMITS, [-1e5, 0.0]).is_ok());
        let mut wide = DEFAULT_LIMITS;
        wide[1] = [-1e6, 1e6];
        let err = Body::new(DEFAULT_SEGMENTS, wide, [0.0, 0.0]).unwrap_err();
        assert_eq!(err.field, "body.limits[1]");
    }

    #[test]
    fn contact_points_on_segments_and_tools() {
        let body = Body::default();
        let on_upper_arm = ContactPoint::OnSegment {
            segment: 1,
            fraction: 0.5,
        };
        let p = body.contact(&DEFAULT_START, &on_upper_arm);
        assert!((p - DVec2::new(0.0, 33.5)).length() < 1e-12, "{p}");
        let tool = ContactPoint::Tool { length: 20.0 };
        let p = body.contact(&DEFAULT_START, &tool);
        assert!((p - DVec2::new(65.0, 17.0)).length() < 1e-12, "{p}");
        let tip = body.contact(&DEFAULT_START, &ContactPoint::Fingertip);
        assert!((tip - DVec2::new(45.0, 17.0)).length() < 1e-12);
        assert_eq!(body.lever_arms(&tool), [148.0, 98.0, 65.0]);
    }

    #[test]
    fn bad_contact_points_name_their_field() {
        let body = Body::default();
        let err = |c| body.check_contact(&c).unwrap_err().field;
        assert_eq!(
            err(ContactPoint::OnSegment {
                segment: 3,
                fraction: 0.5
            }),
            "contact.segment"
        );
        assert_eq!(
            err(ContactPoint::OnSegment {
                segment: 0,
                fraction: 1.5
            }),
            "contact.fraction"
        );
        assert_eq!(err(ContactPoint::Tool { length: -1.0 }), "contact.tool");
    }

    #[test]
    fn postures_outside_the_ranges_are_rejected() {
        let body = Body::default();
        assert!(body.check_posture(&DEFAULT_START, "start").is_ok());
        let err = body
            .check_posture(&Posture([90.0, 100.0, 90.0]), "start")
            .unwrap_err();
        assert_eq!(err.field, "start[1]");
        assert!(err.problem.contains("[120, 360]"), "{}", err.problem);
        let err = body
            .check_posture(&Posture([90.0, 180.0, f64::NAN]), "start")
            .unwrap_err();
        assert_eq!(err.field, "start[2]");
    }
}
