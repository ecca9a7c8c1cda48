//! Movement execution (docs/model.md §5): each joint moves from its start to its target angle along a
//! minimum-jerk profile θ(t) = θs + Δ·(10τ³ − 15τ⁴ + 6τ⁵), τ = t/MT, all joints starting and
//! ending together: a straight line in joint space with bell-shaped joint speeds.
//!
//! A trajectory is a start posture plus one or more [`MotorPlan`]s summed in joint space: one
//! plan for a plain reach, one per cycle in turn for overt correction, and two overlapping plans
//! through a via posture for obstacle avoidance (thesis Fig. 13).

use glam::DVec2;

use super::body::{ContactPoint, JOINT_COUNT, Joints};
use super::{Body, Posture};

/// No point of the body moves farther than this between two samples (cm), unless the movement
/// would then need more than [`MAX_SAMPLES`] samples.
pub const MAX_SAMPLE_STEP: f64 = 0.5;

/// The most samples of one movement (docs/model.md §5): a movement that would need more at
/// [`MAX_SAMPLE_STEP`] (a big body turning its joints far) is sampled with a longer step,
/// which its [`Trajectory::max_step`] says, so that a plan's memory and output stay bounded.
pub const MAX_SAMPLES: usize = 10_000;

/// The shortest time a motor plan takes (ms, docs/model.md §5): eq. 7 gives 0 when every
/// expense factor is 0, and a movement in no time would jump from its start to its end;
/// shorter plans are stretched to this.
pub const MIN_MOVEMENT_TIME: f64 = 1.0;

/// The largest value of the minimum-jerk profile's slope ds/dτ, reached at τ = ½.
pub const PEAK_SLOPE: f64 = 1.875;

/// The minimum-jerk profile s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ for τ clamped to [0, 1].
pub fn profile(tau: f64) -> f64 {
    let t = tau.clamp(0.0, 1.0);
    t * t * t * (10.0 + t * (-15.0 + 6.0 * t))
}

/// The profile's slope ds/dτ = 30τ² − 60τ³ + 30τ⁴, 0 outside [0, 1].
pub fn profile_slope(tau: f64) -> f64 {
    if (0.0..=1.0).contains(&tau) {
        30.0 * tau * tau * (1.0 - tau) * (1.0 - tau)
    } else {
        0.0
    }
}

/// One joint-space displacement `delta` (degrees) carried out along the minimum-jerk profile
/// from `start_ms` for `duration_ms`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotorPlan {
    pub delta: [f64; JOINT_COUNT],
    pub start_ms: f64,
    pub duration_ms: f64,
}

impl MotorPlan {
    /// The plan that moves from `from` to `to` in `duration_ms`, but no less than
    /// [`MIN_MOVEMENT_TIME`], starting at `start_ms`.
    pub fn between(from: &Posture, to: &Posture, start_ms: f64, duration_ms: f64) -> Self {
        Self {
            delta: std::array::from_fn(|j| to.0[j] - from.0[j]),
            start_ms,
            duration_ms: duration_ms.max(MIN_MOVEMENT_TIME),
        }
    }

    /// When the plan is complete (ms).
    pub fn end_ms(&self) -> f64 {
        self.start_ms + self.duration_ms
    }

    /// The fraction of the plan's displacement done at `t_ms`, and its rate (per ms).
    fn progress(&self, t_ms: f64) -> (f64, f64) {
        if self.duration_ms <= 0.0 {
            return (if t_ms >= self.start_ms { 1.0 } else { 0.0 }, 0.0);
        }
        let tau = (t_ms - self.start_ms) / self.duration_ms;
        (profile(tau), profile_slope(tau) / self.duration_ms)
    }

    /// The fastest any body point moves under this plan alone (cm/ms), given each joint's lever
    /// arm (the farthest body point from it, see [`Body::lever_arms`]).
    fn peak_point_speed(&self, levers: &[f64; JOINT_COUNT]) -> f64 {
        if self.duration_ms <= 0.0 {
            return 0.0;
        }
        let sweep: f64 = (0..JOINT_COUNT)
            .map(|j| self.delta[j].abs().to_radians() * levers[j])
            .sum();
        PEAK_SLOPE * sweep / self.duration_ms
    }
}

/// The body at one instant of a movement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Time from movement onset (ms).
    pub t_ms: f64,
    pub posture: Posture,
    /// Joint angular velocities (degrees per second).
    pub joint_velocity: [f64; JOINT_COUNT],
    /// Hip, shoulder, elbow and fingertip positions (cm).
    pub joints: Joints,
    /// The contact point's position (cm).
    pub contact: DVec2,
    /// The contact point's velocity (cm per second).
    pub contact_velocity: DVec2,
}

/// A movement sampled finely enough that no point of the body moves more than `max_step`
/// between two samples.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    pub samples: Vec<Sample>,
    /// The farthest any point of the body moves between two samples (cm):
    /// [`MAX_SAMPLE_STEP`], or more for a movement capped at [`MAX_SAMPLES`].
    pub max_step: f64,
}

impl Trajectory {
    /// The movement made by summing `plans` onto `start` (joint space), sampled from time 0 to
    /// the end of the last plan.
    pub fn sum_of(
        body: &Body,
        contact: &ContactPoint,
        start: &Posture,
        plans: &[MotorPlan],
    ) -> Self {
        Self::sampled(body, contact, start, plans, MAX_SAMPLES)
    }

    /// [`Trajectory::sum_of`] in at most `max_samples` samples (at least 2 are taken).
    pub fn sampled(
        body: &Body,
        contact: &ContactPoint,
        start: &Posture,
        plans: &[MotorPlan],
        max_samples: usize,
    ) -> Self {
        let levers = body.lever_arms(contact);
        let (times, max_step) = sample_times(plans, &levers, max_samples);
        let samples = times
            .into_iter()
            .map(|t| sample_at(body, contact, start, plans, t))
            .collect();
        Self { samples, max_step }
    }

    /// No movement at all: no samples.
    pub fn empty() -> Self {
        Self {
            samples: Vec::new(),
            max_step: MAX_SAMPLE_STEP,
        }
    }

    /// A straight joint-space move from `from` to `to` in `duration_ms`.
    pub fn straight(
        body: &Body,
        contact: &ContactPoint,
        from: &Posture,
        to: &Posture,
        duration_ms: f64,
    ) -> Self {
        Self::sum_of(
            body,
            contact,
            from,
            &[MotorPlan::between(from, to, 0.0, duration_ms)],
        )
    }

    /// The movement's duration (ms).
    pub fn duration_ms(&self) -> f64 {
        self.samples.last().map_or(0.0, |s| s.t_ms)
    }

    /// The sample at or just before `time_ms` (the first before the start, the last after the
    /// end): what the figure shows at that time.
    pub fn sample_at(&self, time_ms: f64) -> Option<&Sample> {
        let after = self.samples.partition_point(|s| s.t_ms <= time_ms);
        self.samples.get(after.saturating_sub(1))
    }

    /// The contact point's path.
    pub fn contact_path(&self) -> Vec<DVec2> {
        self.samples.iter().map(|s| s.contact).collect()
    }

    /// The contact point's speed (cm/s) at each sample.
    pub fn contact_speed(&self) -> Vec<f64> {
        self.samples
            .iter()
            .map(|s| s.contact_velocity.length())
            .collect()
    }

    /// The samples where the contact point's speed has a peak (Fig. 13B): local maxima higher
    /// than a fifth of the fastest speed, so that ripples on a flank do not count.
    pub fn speed_peaks(&self) -> Vec<usize> {
        let speed = self.contact_speed();
        let top = speed.iter().copied().fold(0.0, f64::max);
        (1..speed.len().saturating_sub(1))
            .filter(|&i| {
                speed[i] > speed[i - 1] && speed[i] >= speed[i + 1] && speed[i] > 0.2 * top
            })
            .collect()
    }
}

/// Sample times from 0 to the end of the last plan, and the farthest any point moves between
/// two of them: between consecutive plan starts and ends the spacing is uniform and small
/// enough for the plans active there that no point moves more than [`MAX_SAMPLE_STEP`], or,
/// when that would take more than `max_samples` samples, every spacing is widened by the
/// same factor.
fn sample_times(
    plans: &[MotorPlan],
    levers: &[f64; JOINT_COUNT],
    max_samples: usize,
) -> (Vec<f64>, f64) {
    let mut breaks: Vec<f64> = std::iter::once(0.0)
        .chain(plans.iter().flat_map(|p| [p.start_ms, p.end_ms()]))
        .filter(|t| *t >= 0.0)
        .collect();
    breaks.sort_by(f64::total_cmp);
    breaks.dedup();
    let windows: Vec<(f64, f64, f64)> = breaks
        .windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let speed: f64 = plans
                .iter()
                .filter(|p| p.start_ms < b && p.end_ms() > a)
                .map(|p| p.peak_point_speed(levers))
                .sum();
            (a, b, speed * (b - a))
        })
        .collect();
    let sweep: f64 = windows.iter().map(|w| w.2 / MAX_SAMPLE_STEP).sum();
    let room = max_samples.saturating_sub(1 + windows.len()).max(1) as f64;
    let step = MAX_SAMPLE_STEP * (sweep / room).max(1.0);
    let mut times = vec![0.0];
    let mut max_step = MAX_SAMPLE_STEP;
    for (a, b, distance) in windows {
        let steps = (distance / step).ceil().max(1.0);
        max_step = max_step.max(distance / steps);
        let steps = steps as usize;
        times.extend((1..=steps).map(|i| a + (b - a) * i as f64 / steps as f64));
    }
    (times, max_step)
}

/// The body at `t_ms` under `plans` summed onto `start`, each joint held at the end of its
/// range (and still) where the sum would carry it past (docs/model.md §5): rounding can, and
/// two overlapping plans of different durations can, since their sum is then not a weighted
/// mean of the stops.
pub fn sample_at(
    body: &Body,
    contact: &ContactPoint,
    start: &Posture,
    plans: &[MotorPlan],
    t_ms: f64,
) -> Sample {
    let mut angles = start.0;
    let mut velocity = [0.0; JOINT_COUNT];
    for plan in plans {
        let (done, rate) = plan.progress(t_ms);
        for j in 0..JOINT_COUNT {
            angles[j] += plan.delta[j] * done;
            velocity[j] += plan.delta[j] * rate * 1000.0;
        }
    }
    for (j, [low, high]) in body.limits().into_iter().enumerate() {
        if !(low..=high).contains(&angles[j]) {
            angles[j] = angles[j].clamp(low, high);
            velocity[j] = 0.0;
        }
    }
    let posture = Posture(angles);
    let joints = body.joints(&posture);
    let location = body.contact_location(&joints, contact);
    Sample {
        t_ms,
        posture,
        joint_velocity: velocity,
        joints,
        contact: location,
        contact_velocity: contact_velocity(&joints, contact, location, &velocity),
    }
}

/// The contact point's velocity from the joints' angular velocities (degrees/s): each joint
/// that carries the contact point turns it about that joint, v = Σ ωj × (c − jointj).
fn contact_velocity(
    joints: &Joints,
    contact: &ContactPoint,
    location: DVec2,
    velocity: &[f64; JOINT_COUNT],
) -> DVec2 {
    let carrying = match *contact {
        ContactPoint::OnSegment { segment, .. } => segment + 1,
        _ => JOINT_COUNT,
    };
    (0..carrying)
        .map(|j| velocity[j].to_radians() * (location - joints.0[j]).perp())
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_profile_runs_from_zero_to_one_with_zero_slope_at_both_ends() {
        assert_eq!(profile(0.0), 0.0);
        assert_eq!(profile(1.0), 1.0);
        assert_eq!(profile(0.5), 0.5);
        assert_eq!(profile_slope(0.0), 0.0);
        assert_eq!(profile_slope(1.0), 0.0);
        assert_eq!(profile_slope(0.5), PEAK_SLOPE);
    }

    #[test]
    fn the_slope_is_the_derivative_of_the_profile() {
        for i in 1..100 {
            let tau = f64::from(i) / 100.0;
            let h = 1e-6;
            let numeric = (profile(tau + h) - profile(tau - h)) / (2.0 * h);
            assert!((numeric - profile_slope(tau)).abs() < 1e-6);
        }
    }

    #[test]
    fn a_joint_the_plans_would_carry_past_its_range_stays_at_the_end() {
        let body = Body::default();
        let start = Posture([30.0, 180.0, 90.0]);
        let via = Posture([110.0, 180.0, 90.0]);
        let plans = [
            MotorPlan::between(&start, &via, 0.0, 1000.0),
            MotorPlan::between(&via, &start, 100.0, 200.0),
        ];
        let unclamped = start.0[0] + plans[0].progress(300.0).0 * 80.0 - 80.0;
        assert!(unclamped < 30.0, "the plans overshoot: {unclamped}");
        let trajectory = Trajectory::sum_of(&body, &ContactPoint::Fingertip, &start, &plans);
        assert!(trajectory.samples.iter().all(|s| body.fits(&s.posture)));
        let held = sample_at(&body, &ContactPoint::Fingertip, &start, &plans, 300.0);
        assert_eq!(held.posture.0[0], 30.0);
        assert_eq!(held.joint_velocity[0], 0.0);
    }

    #[test]
    fn the_contact_velocity_matches_the_change_of_position() {
        let body = Body::default();
        let from = Posture([90.0, 180.0, 90.0]);
        let to = Posture([60.0, 270.0, 20.0]);
        for contact in [
            ContactPoint::Fingertip,
            ContactPoint::Tool { length: 30.0 },
            ContactPoint::OnSegment {
                segment: 1,
                fraction: 0.5,
            },
        ] {
            let trajectory = Trajectory::straight(&body, &contact, &from, &to, 800.0);
            for pair in trajectory.samples.windows(2) {
                let dt = (pair[1].t_ms - pair[0].t_ms) / 1000.0;
                let numeric = (pair[1].contact - pair[0].contact) / dt;
                let mean = (pair[0].contact_velocity + pair[1].contact_velocity) / 2.0;
                assert!(
                    (numeric - mean).length() < 0.5,
                    "{contact:?}: {numeric} vs {mean}"
                );
            }
        }
    }
}
