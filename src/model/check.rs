//! Ground truth beside the model (docs/model.md §7): an exhaustive check of whether a task can
//! be done at all, so that the model's verdict can be labelled confirmed or not. The check
//! never takes part in the model's decision.
//!
//! - **Postures.** The closest collision-free posture to the target within the joint ranges:
//!   the hip angle is swept finely and the joints that move the contact point are solved
//!   analytically for the rest (both elbow branches, and the arm's best postures at its joint
//!   limits); when none of those that are collision-free meets the target, the closest
//!   collision-free postures of a joint-space grid join them as seeds; the best seeds are
//!   refined locally by a pattern search that stays collision-free. Fig. 20's postures A and B
//!   are the closest collision-free postures above and below the obstacle that the sweep's best
//!   posture (obstacles ignored) touches, by Fig. 9's partitioning rule.
//! - **Movement.** The straight joint-space line from the start to the closest posture, or else
//!   a weighted A* search over a grid of about 2° cells of joint space (Lozano-Pérez's
//!   configuration space, which the thesis's chapter 3 reviews) from the start posture to a
//!   posture within A. Every line between two postures is checked like a movement of the model
//!   (`Scene::first_collision`): where the gap at its ends is less than half the most any point
//!   of the body can move along it, it is halved until the gap proves clear or a contact is
//!   found, so no contact hides between grid postures.
//!
//! [`CheckRun`] does the work a piece at a time (the page runs it between frames); [`check`]
//! does it at once.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::body::{ContactPoint, JOINT_COUNT};
use super::math;
use super::obstacle::{Collider, Hit, Obstacle};
use super::partition::{JtoLine, Side};
use super::task::{ReachStatus, Task};
use super::{Body, InputError, Posture};

/// The joint-space grid's cell (degrees) when the grid's size allows it.
pub const CELL_DEGREES: f64 = 2.0;
/// The most grid postures the search holds; wider joint ranges get larger cells.
pub const MAX_NODES: usize = 1 << 21;
/// The hip angle's step in the analytic sweep (degrees), when the range allows it.
pub const SWEEP_DEGREES: f64 = 0.1;
/// The most hip angles the analytic sweep visits.
const MAX_SWEEP: usize = 4000;
/// The spacing (degrees) of the values tried for a joint that does not move the contact point.
const FREE_JOINT_DEGREES: f64 = 10.0;
/// Rounding allowed when comparing spatial errors (cm).
const TOLERANCE: f64 = 1e-9;
/// An edge whose halves are this short (cm of body movement) and still too close counts as a
/// contact, as between a movement's samples.
const FINEST_STEP: f64 = 1e-3;
/// The pattern search's first and last step (degrees): the last moves no point of a
/// default body more than 3·10⁻⁶ cm.
const REFINE_FIRST: f64 = 1.0;
const REFINE_LAST: f64 = 1e-6;
/// The most moves one pattern search makes.
const REFINE_MOVES: usize = 4000;
/// Random directions the pattern search tries at a step where the cube's 26 give nothing.
const RANDOM_DIRECTIONS: usize = 100;
/// The seed of the pattern search's random directions.
const RANDOM_SEED: u64 = 20;
/// How many seeds of each class the pattern search refines.
const SEEDS: usize = 4;
/// The most grid postures of a layer tried for a seed, closest first.
const LAYER_TRIES: usize = 1000;
/// The pieces of a step, each about a millisecond's work natively at most, so that a step in
/// the page (wasm, on a busy machine, several times slower) stays within a frame's budget:
/// hip angles of the analytic sweep per step;
const SWEEP_CHUNK: usize = 250;
/// grid postures expanded per step of the search (each expansion checks its edges against
/// the obstacles);
const SEARCH_CHUNK: usize = 500;
/// the most grid postures whose spatial error one step measures;
const LAYER_CHUNK: usize = 12_500;
/// the most sweeps of the pattern search one step makes (26 postures each).
const REFINE_SWEEPS: usize = 50;

/// A posture, where it puts the contact point, and how far that is from the target (cm).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closest {
    pub posture: Posture,
    pub contact: DVec2,
    pub error: f64,
}

/// Fig. 20's postures A and B: the closest collision-free postures on either side of the
/// obstacle that the family's best posture touches, by the partitioning rule of Fig. 9 for that
/// obstacle's JTO line (docs/model.md §7); `None` for a side no collision-free posture is on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extremes {
    /// Posture A: the closest collision-free posture above the obstacle.
    pub above: Option<Closest>,
    /// Posture B: the closest collision-free posture below it.
    pub below: Option<Closest>,
}

/// What the check found.
#[derive(Clone, Debug, PartialEq)]
pub struct Check {
    /// The closest collision-free posture to the target.
    pub closest: Closest,
    /// Whether a collision-free posture brings the contact point within A of the target.
    pub within_a: bool,
    /// Fig. 20's postures A and B; `None` when the family's best posture (the closest with
    /// obstacles ignored) is collision-free.
    pub extremes: Option<Extremes>,
    /// A collision-free joint-space path from the start posture to a posture within A (the
    /// postures it passes through, in order, straight lines in joint space between them);
    /// `None` when the grid search finds none.
    pub path: Option<Vec<Posture>>,
    /// The grid's cell in degrees, per joint.
    pub cell: [f64; JOINT_COUNT],
}

/// How close (cm) a posture of [`postures_reaching`] brings the contact point to the target.
pub const EXACT_CM: f64 = 0.1;

/// Fig. 1's degrees of freedom problem: up to `count` postures within the joint ranges that
/// bring the contact point onto the target (within [`EXACT_CM`]; obstacles ignored), as far
/// apart as the ranges allow. They are the analytic sweep's exact arm solutions over the hip's
/// range (docs/model.md §7), taken at even steps along it, none within 15° of one taken
/// already in every joint. Far inside the work-space there are many; at the edge of reach, where the
/// torso must lean as far as it goes with the arm straight, one.
pub fn postures_reaching(task: &Task, count: usize) -> Vec<Posture> {
    let setting = Setting::of(task);
    let exact: Vec<Posture> = setting
        .hip_angles()
        .into_iter()
        .flat_map(|hip| setting.candidates(hip))
        .filter(|p| setting.closest(*p).error <= EXACT_CM)
        .collect();
    let mut taken: Vec<Posture> = Vec::new();
    let last = exact.len().saturating_sub(1) as f64;
    for k in 0..count.min(exact.len()) {
        let at = (k as f64 * last / (count.max(2) - 1) as f64).round() as usize;
        let posture = exact[at];
        let apart = |p: &Posture| (0..JOINT_COUNT).any(|j| (p.0[j] - posture.0[j]).abs() >= 15.0);
        if taken.iter().all(apart) {
            taken.push(posture);
        }
    }
    taken
}

/// Checks `task` at once (see [`CheckRun`]).
pub fn check(task: &Task) -> Result<Check, InputError> {
    let mut run = CheckRun::begin(task)?;
    while !run.step() {}
    Ok(run.finish())
}

/// What the model's outcome comes to, given the check (docs/model.md §7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Verdict {
    /// The model reached the target.
    Reached,
    /// The model gave up, and the check agrees that no reach exists.
    Confirmed { gave_up: GaveUp, proof: Proof },
    /// The model gave up, but the check found a collision-free posture within A and a path to it.
    Missed { gave_up: GaveUp },
}

/// How the model gave up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GaveUp {
    /// Among obstacles: `insoluble`.
    Insoluble,
    /// Without obstacles: `not_within_tolerance`.
    NotWithinTolerance,
}

/// Why no reach exists.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Proof {
    /// No collision-free posture comes within A; the closest misses by `closest` cm.
    NoPosture { closest: f64 },
    /// Collision-free postures come within A, but the grid search finds no collision-free path
    /// from the start to any of them.
    NoPath,
}

impl Verdict {
    /// The verdict on `status` given `check`.
    pub fn new(status: &ReachStatus, check: &Check) -> Self {
        let gave_up = match status {
            ReachStatus::Reached => return Verdict::Reached,
            ReachStatus::Insoluble(_) => GaveUp::Insoluble,
            ReachStatus::NotWithinTolerance => GaveUp::NotWithinTolerance,
        };
        if !check.within_a {
            let closest = check.closest.error;
            let proof = Proof::NoPosture { closest };
            return Verdict::Confirmed { gave_up, proof };
        }
        match check.path {
            None => Verdict::Confirmed {
                gave_up,
                proof: Proof::NoPath,
            },
            Some(_) => Verdict::Missed { gave_up },
        }
    }

    /// Short code for scripts: `reached`, `confirmed_no_posture`, `confirmed_no_path` or
    /// `missed`.
    pub fn code(&self) -> &'static str {
        match self {
            Verdict::Reached => "reached",
            Verdict::Confirmed {
                proof: Proof::NoPosture { .. },
                ..
            } => "confirmed_no_posture",
            Verdict::Confirmed {
                proof: Proof::NoPath,
                ..
            } => "confirmed_no_path",
            Verdict::Missed { .. } => "missed",
        }
    }

    /// A sentence for people, e.g. "insoluble — confirmed: no collision-free posture comes
    /// within A (closest 2.30 cm)".
    pub fn sentence(&self) -> String {
        let name = |g: &GaveUp| match g {
            GaveUp::Insoluble => "insoluble",
            GaveUp::NotWithinTolerance => "not within tolerance",
        };
        match self {
            Verdict::Reached => "reached".into(),
            Verdict::Confirmed {
                gave_up,
                proof: Proof::NoPosture { closest },
            } => format!(
                "{} — confirmed: no collision-free posture comes within A (closest {closest:.2} cm)",
                name(gave_up)
            ),
            Verdict::Confirmed {
                gave_up,
                proof: Proof::NoPath,
            } => format!(
                "{} — confirmed: collision-free postures come within A, but no collision-free \
                 path on a {CELL_DEGREES}° joint grid leads to one from the start",
                name(gave_up)
            ),
            Verdict::Missed { gave_up } => {
                format!("{} — the model found no way, but one exists", name(gave_up))
            }
        }
    }
}

/// The joints that move the contact point, and how far along the last of them it lies (cm).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Lever {
    /// The contact point is the hip: no joint moves it.
    Hip,
    /// On the torso, `r` from the hip: the hip angle alone moves it.
    Torso(f64),
    /// On the upper arm, `r` from the shoulder: the hip and shoulder move it.
    UpperArm(f64),
    /// On the line of the forearm (or of a tool extending it), `r` from the elbow.
    Forearm(f64),
}

impl Lever {
    fn of(body: &Body, contact: &ContactPoint) -> Self {
        let l = body.segments();
        let (segment, r) = match *contact {
            ContactPoint::Fingertip => (2, l[2]),
            ContactPoint::Tool { length } => (2, l[2] + length),
            ContactPoint::OnSegment { segment, fraction } => (segment, fraction * l[segment]),
        };
        // A point at the proximal end of a segment is the distal end of the one before.
        match (segment, r > 0.0) {
            (2, true) => Lever::Forearm(r),
            (2, false) => Lever::UpperArm(l[1]),
            (1, true) => Lever::UpperArm(r),
            (1, false) => Lever::Torso(l[0]),
            (_, true) => Lever::Torso(r),
            (_, false) => Lever::Hip,
        }
    }
}

/// The angle equivalent to `angle` (mod 360°) within `[low, high]`, or the end of the range
/// nearest to it around the circle: the best value for a joint whose error is smallest at
/// `angle` and grows with the angular distance from it.
fn nearest_in_range(angle: f64, [low, high]: [f64; 2]) -> f64 {
    let above_low = low + (angle - low).rem_euclid(360.0);
    if above_low <= high {
        return above_low;
    }
    let past_high = above_low - high;
    let short_of_low = 360.0 - (above_low - low);
    if past_high <= short_of_low { high } else { low }
}

/// The direction of `v` in degrees.
fn direction(v: DVec2) -> f64 {
    math::atan2(v.y, v.x).to_degrees()
}

/// `count` values evenly spread over `[low, high]`, both ends included.
fn spread([low, high]: [f64; 2], count: usize) -> Vec<f64> {
    let n = count.max(2);
    (0..n)
        .map(|i| low + (high - low) * i as f64 / (n - 1) as f64)
        .collect()
}

/// The values tried for a joint that does not move the contact point.
fn free_joint_values(range: [f64; 2]) -> Vec<f64> {
    spread(
        range,
        ((range[1] - range[0]) / FREE_JOINT_DEGREES).ceil() as usize + 1,
    )
}

/// The joint-space grid: `counts[j]` postures along joint j, evenly spaced over its range.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Grid {
    counts: [usize; JOINT_COUNT],
    limits: [[f64; 2]; JOINT_COUNT],
}

impl Grid {
    fn new(limits: [[f64; 2]; JOINT_COUNT]) -> Self {
        let counts_for = |cell: f64| {
            limits.map(|[low, high]| ((high - low) / cell).ceil().max(1.0) as usize + 1)
        };
        let mut cell = CELL_DEGREES;
        while counts_for(cell).iter().product::<usize>() > MAX_NODES {
            cell *= 1.25;
        }
        Self {
            counts: counts_for(cell),
            limits,
        }
    }

    fn len(&self) -> usize {
        self.counts.iter().product()
    }

    fn cell(&self) -> [f64; JOINT_COUNT] {
        std::array::from_fn(|j| {
            let [low, high] = self.limits[j];
            (high - low) / (self.counts[j] - 1) as f64
        })
    }

    fn value(&self, joint: usize, index: usize) -> f64 {
        let [low, high] = self.limits[joint];
        low + (high - low) * index as f64 / (self.counts[joint] - 1) as f64
    }

    fn index(&self, [i, j, k]: [usize; JOINT_COUNT]) -> usize {
        (i * self.counts[1] + j) * self.counts[2] + k
    }

    fn coordinates(&self, node: usize) -> [usize; JOINT_COUNT] {
        let k = node % self.counts[2];
        let rest = node / self.counts[2];
        [rest / self.counts[1], rest % self.counts[1], k]
    }

    fn posture(&self, node: usize) -> Posture {
        let c = self.coordinates(node);
        Posture(std::array::from_fn(|j| self.value(j, c[j])))
    }

    /// The coordinates of the cell that holds `posture` (its lowest corner).
    fn cell_of(&self, posture: &Posture) -> [usize; JOINT_COUNT] {
        let cell = self.cell();
        std::array::from_fn(|j| {
            let at = ((posture.0[j] - self.limits[j][0]) / cell[j])
                .floor()
                .max(0.0) as usize;
            at.min(self.counts[j] - 1)
        })
    }

    /// The grid postures whose indices lie within `ring` cells of `posture`'s cell.
    fn around(&self, posture: &Posture, ring: usize) -> Vec<usize> {
        let at = self.cell_of(posture);
        let span: [(usize, usize); JOINT_COUNT] = std::array::from_fn(|j| {
            let low = at[j].saturating_sub(ring);
            (low, (at[j] + 1 + ring).min(self.counts[j] - 1))
        });
        let mut nodes = Vec::new();
        for i in span[0].0..=span[0].1 {
            for j in span[1].0..=span[1].1 {
                for k in span[2].0..=span[2].1 {
                    nodes.push(self.index([i, j, k]));
                }
            }
        }
        nodes
    }

    /// The grid postures next to `node` along one joint, with that joint.
    fn neighbours(&self, node: usize) -> impl Iterator<Item = (usize, usize)> + '_ {
        let c = self.coordinates(node);
        (0..JOINT_COUNT).flat_map(move |j| {
            let down = (c[j] > 0).then(|| {
                let mut d = c;
                d[j] -= 1;
                (self.index(d), j)
            });
            let up = (c[j] + 1 < self.counts[j]).then(|| {
                let mut u = c;
                u[j] += 1;
                (self.index(u), j)
            });
            down.into_iter().chain(up)
        })
    }
}

/// What the check needs of a task, owned, so that a run can outlive the borrow.
struct Setting {
    body: Body,
    start: Posture,
    target: DVec2,
    contact: ContactPoint,
    acceptable_distance: f64,
    obstacles: Vec<Obstacle>,
    collider: Collider,
    /// The JTO line that sorts postures into Fig. 20's two classes, when the family's best
    /// posture touches an obstacle.
    jto: Option<JtoLine>,
    lever: Lever,
    lever_arms: [f64; JOINT_COUNT],
}

impl Setting {
    fn of(task: &Task) -> Self {
        Setting {
            lever: Lever::of(&task.body, &task.contact),
            lever_arms: task.body.lever_arms(&task.contact),
            body: task.body.clone(),
            start: task.start,
            target: task.target,
            contact: task.contact,
            acceptable_distance: task.correction.acceptable_distance,
            collider: Collider::new(&task.obstacles, task.avoidance.limb_thickness),
            obstacles: task.obstacles.clone(),
            jto: None,
        }
    }

    fn closest(&self, posture: Posture) -> Closest {
        let contact = self.body.contact(&posture, &self.contact);
        Closest {
            posture,
            contact,
            error: contact.distance(self.target),
        }
    }

    fn within_a(&self, error: f64) -> bool {
        error <= self.acceptable_distance + TOLERANCE
    }

    /// The moving segments at `posture`, the tool's included, as [`Collider::segments`] has
    /// them but without allocating: the check asks for them hundreds of thousands of times.
    fn segments(&self, posture: &Posture) -> ([(DVec2, DVec2); JOINT_COUNT + 1], usize) {
        let joints = self.body.joints(posture);
        let [torso, upper, forearm] = joints.segments();
        match self.contact {
            ContactPoint::Tool { .. } => {
                let tip = self.body.contact_location(&joints, &self.contact);
                (
                    [torso, upper, forearm, (joints.fingertip(), tip)],
                    JOINT_COUNT + 1,
                )
            }
            _ => ([torso, upper, forearm, forearm], JOINT_COUNT),
        }
    }

    fn collides(&self, posture: &Posture) -> bool {
        self.collides_with(posture).is_some()
    }

    fn collides_with(&self, posture: &Posture) -> Option<Hit> {
        let (segments, count) = self.segments(posture);
        self.collider.hit(&segments[..count])
    }

    /// The smallest gap between the body at `posture` and any obstacle (cm; ≤ 0 is a contact;
    /// values above `enough` need not be exact).
    fn gap(&self, posture: &Posture, enough: f64) -> f64 {
        let (segments, count) = self.segments(posture);
        self.collider
            .clearance(&segments[..count], enough)
            .map_or(f64::INFINITY, |(gap, _)| gap)
    }

    /// The most any point of the body moves along the straight joint-space line `a` → `b` (cm).
    fn sweep_length(&self, a: &Posture, b: &Posture) -> f64 {
        (0..JOINT_COUNT)
            .map(|j| self.lever_arms[j] * (b.0[j] - a.0[j]).abs().to_radians())
            .sum()
    }

    /// Whether the straight joint-space line `a` → `b`, whose ends have gaps `ga` and `gb`,
    /// touches no obstacle: when a gap is smaller than half the most any point moves, the line
    /// is halved until every piece proves clear or one falls below [`FINEST_STEP`].
    fn line_clear(&self, (a, ga): (&Posture, f64), (b, gb): (&Posture, f64)) -> bool {
        let length = self.sweep_length(a, b);
        if ga <= 0.0 || gb <= 0.0 {
            return false;
        }
        if ga > length / 2.0 && gb > length / 2.0 {
            return true;
        }
        if length <= FINEST_STEP {
            return false;
        }
        let middle = Posture(std::array::from_fn(|j| (a.0[j] + b.0[j]) / 2.0));
        let gm = self.gap(&middle, length / 2.0);
        self.line_clear((a, ga), (&middle, gm)) && self.line_clear((&middle, gm), (b, gb))
    }

    /// [`Setting::line_clear`] for two postures whose gaps are not known yet.
    fn clear_between(&self, a: &Posture, b: &Posture) -> bool {
        let enough = self.sweep_length(a, b);
        self.line_clear((a, self.gap(a, enough)), (b, self.gap(b, enough)))
    }

    /// `path` with corners cut: from each posture, on to the farthest of the last posture and
    /// those 64, 32, …, 2 postures ahead that a clear straight line reaches.
    fn shortcut(&self, path: Vec<Posture>) -> Vec<Posture> {
        let last = path.len() - 1;
        let mut kept = vec![path[0]];
        let mut i = 0;
        while i < last {
            let ahead = std::iter::once(last)
                .chain((1..=6).rev().map(|e| (i + (1 << e)).min(last)))
                .find(|&j| j == i + 1 || self.clear_between(&path[i], &path[j]))
                .unwrap_or(i + 1);
            kept.push(path[ahead]);
            i = ahead;
        }
        kept
    }

    /// The analytic candidates at hip angle `hip`: for each, the posture; obstacles ignored.
    fn candidates(&self, hip: f64) -> Vec<Posture> {
        let limits = self.body.limits();
        let l = self.body.segments();
        let shoulder = self.body.hip() + l[0] * math::unit(hip.to_radians());
        match self.lever {
            Lever::Hip | Lever::Torso(_) => {
                let (s, e) = (free_joint_values(limits[1]), free_joint_values(limits[2]));
                s.iter()
                    .flat_map(|&s| e.iter().map(move |&e| Posture([hip, s, e])))
                    .collect()
            }
            Lever::UpperArm(_) => {
                let shoulder_angle =
                    nearest_in_range(direction(self.target - shoulder) - hip, limits[1]);
                free_joint_values(limits[2])
                    .into_iter()
                    .map(|e| Posture([hip, shoulder_angle, e]))
                    .collect()
            }
            Lever::Forearm(r) => self.arm_candidates(hip, shoulder, l[1], r),
        }
    }

    /// Two-link arm (upper arm `u`, contact `r` along the forearm) from `shoulder` at hip angle
    /// `hip`: both elbow branches of the exact solution, and, for each joint held at an end of
    /// its range (or the elbow straight or folded), the other joint's best angle. Together they
    /// hold the closest arm posture within the ranges: an interior minimum of the distance is
    /// an exact solution or an aligned arm, any other lies on an edge of the ranges' box.
    fn arm_candidates(&self, hip: f64, shoulder: DVec2, u: f64, r: f64) -> Vec<Posture> {
        let limits = self.body.limits();
        let d = self.target - shoulder;
        let mut postures = Vec::with_capacity(8);
        let cos_elbow = (d.length_squared() - u * u - r * r) / (2.0 * u * r);
        if cos_elbow.abs() <= 1.0 {
            let bend = math::acos(cos_elbow).to_degrees();
            for elbow in [bend, -bend] {
                let turn = direction(DVec2::new(u, 0.0) + r * math::unit(elbow.to_radians()));
                postures.push(Posture([
                    hip,
                    nearest_in_range(direction(d) - turn - hip, limits[1]),
                    nearest_in_range(elbow, limits[2]),
                ]));
            }
        }
        let [elbow_low, elbow_high] = limits[2];
        let elbows = [
            elbow_low,
            elbow_high,
            nearest_in_range(0.0, limits[2]),
            nearest_in_range(180.0, limits[2]),
        ];
        for elbow in elbows {
            let turn = direction(DVec2::new(u, 0.0) + r * math::unit(elbow.to_radians()));
            let shoulder_angle = nearest_in_range(direction(d) - turn - hip, limits[1]);
            postures.push(Posture([hip, shoulder_angle, elbow]));
        }
        for shoulder_angle in limits[1] {
            let upper = shoulder + u * math::unit((hip + shoulder_angle).to_radians());
            let elbow = nearest_in_range(
                direction(self.target - upper) - hip - shoulder_angle,
                limits[2],
            );
            postures.push(Posture([hip, shoulder_angle, elbow]));
        }
        postures
    }

    /// The hip angles of the analytic sweep.
    fn hip_angles(&self) -> Vec<f64> {
        let range = self.body.limits()[0];
        match self.lever {
            Lever::Hip => vec![self.start.0[0]],
            Lever::Torso(_) => {
                vec![nearest_in_range(
                    direction(self.target - self.body.hip()),
                    range,
                )]
            }
            Lever::UpperArm(_) | Lever::Forearm(_) => {
                let count =
                    (((range[1] - range[0]) / SWEEP_DEGREES).ceil() as usize + 1).min(MAX_SWEEP);
                spread(range, count)
            }
        }
    }

    /// The JTO line of the obstacle that the best of `candidates` (obstacles ignored) touches.
    fn reference_jto<'a>(&self, candidates: impl Iterator<Item = &'a Closest>) -> Option<JtoLine> {
        let best = candidates.min_by(|a, b| a.error.total_cmp(&b.error))?;
        let hit = self.collides_with(&best.posture)?;
        let reach = self.lever_arms[0];
        Some(JtoLine::new(
            &self.body,
            &self.obstacles[hit.obstacle],
            reach,
        ))
    }

    /// The hip angle's candidates with their spatial errors, obstacles ignored.
    fn evaluated(&self, hip: f64) -> Vec<Closest> {
        self.candidates(hip)
            .into_iter()
            .map(|p| self.closest(p))
            .collect()
    }

    /// The class of `posture` for Fig. 20's extremes: 0 above the JTO line of the obstacle
    /// that the family's best posture touches, 1 below (Fig. 9's rule); 0 for all when that
    /// posture touches nothing.
    fn class(&self, posture: &Posture) -> usize {
        let Some(jto) = &self.jto else { return 0 };
        let joints = &self.body.joints(posture);
        let tool = matches!(self.contact, ContactPoint::Tool { .. })
            .then(|| self.body.contact_location(joints, &self.contact));
        match jto.classify(joints, tool) {
            Side::Above => 0,
            Side::Below => 1,
        }
    }

    /// Pattern search from a seed ([`Refining::new`]), one sweep: steps along the 26
    /// directions of the joint-space cube, then along [`RANDOM_DIRECTIONS`] random ones, taking
    /// any that brings the contact point closer while staying within the ranges, collision-free
    /// and in the seed's class, halving the step when none does. The random directions let it
    /// slide along an obstacle's edge or a joint's limit where the descent lies between the
    /// cube's directions.
    fn sweep(&self, r: &mut Refining) {
        if r.over() {
            return;
        }
        let mut improved = false;
        for d in cube_directions() {
            improved |= self.try_step(r, d);
        }
        if !improved {
            for _ in 0..RANDOM_DIRECTIONS {
                let d = std::array::from_fn(|_| r.rng.random_range(-1.0..=1.0));
                improved |= self.try_step(r, d);
            }
        }
        if !improved {
            r.step /= 2.0;
        }
    }

    /// Takes the step `d` × the search's step from its best posture if that is better and
    /// allowed; whether it did.
    fn try_step(&self, r: &mut Refining, d: [f64; JOINT_COUNT]) -> bool {
        let limits = self.body.limits();
        let p = Posture(std::array::from_fn(|j| {
            (r.best.posture.0[j] + r.step * d[j]).clamp(limits[j][0], limits[j][1])
        }));
        let c = self.closest(p);
        if c.error < r.best.error && !self.collides(&p) && self.class(&p) == r.class {
            r.best = c;
            r.moves += 1;
            return true;
        }
        false
    }
}

/// A pattern search under way (see [`Setting::sweep`]).
struct Refining {
    /// The seed's class, which the search keeps to.
    class: usize,
    best: Closest,
    step: f64,
    moves: usize,
    /// The random directions' source, seeded alike for every search (the check is
    /// deterministic).
    rng: ChaCha8Rng,
}

impl Refining {
    /// The search from `seed`; a seed that meets the target already is kept as it is.
    fn new(setting: &Setting, seed: Closest) -> Self {
        Self {
            class: setting.class(&seed.posture),
            best: seed,
            step: if seed.error <= TOLERANCE {
                0.0
            } else {
                REFINE_FIRST
            },
            moves: 0,
            rng: ChaCha8Rng::seed_from_u64(RANDOM_SEED),
        }
    }

    /// Whether the step is down to [`REFINE_LAST`] or the moves are used up.
    fn over(&self) -> bool {
        !(self.step > REFINE_LAST && self.moves < REFINE_MOVES)
    }
}

/// The 26 steps from the centre of a 3×3×3 cube to its other cells.
fn cube_directions() -> impl Iterator<Item = [f64; JOINT_COUNT]> {
    (0..27).filter(|&n| n != 13).map(|n| {
        [
            (n / 9) as f64 - 1.0,
            ((n / 3) % 3) as f64 - 1.0,
            (n % 3) as f64 - 1.0,
        ]
    })
}

/// The analytic family swept so far: each hip angle's collision-free candidates, closest
/// first, and the closest candidate of all, obstacles ignored.
#[derive(Default)]
struct Swept {
    free: Vec<Vec<Closest>>,
    best: Option<Closest>,
}

/// Where a run is.
enum Phase {
    /// Sweeping the analytic family, [`SWEEP_CHUNK`] hip angles a step.
    Sweep(Swept),
    /// Seeding the refinement with each hip layer's best collision-free grid postures, one
    /// layer at a time (only when no collision-free candidate of the sweep meets the target
    /// exactly).
    /// The layer, and its postures' spatial errors so far, [`LAYER_CHUNK`] more a step.
    Grid(usize, Vec<(f64, usize)>),
    /// Refining the best seeds of each class, [`REFINE_SWEEPS`] sweeps a step: the searches
    /// begun and the one under way (the last).
    Refine(Vec<Refining>),
    Search,
    Done,
}

/// A check carried out a piece at a time: [`CheckRun::begin`] validates the task; each
/// [`CheckRun::step`] sweeps part of the analytic family, measures part of a hip layer of the
/// grid, refines the closest postures for a while, or expands part of the search;
/// [`CheckRun::finish`] gives the [`Check`].
pub struct CheckRun {
    setting: Setting,
    grid: Grid,
    phase: Phase,
    /// The hip angles of the analytic sweep.
    hips: Vec<f64>,
    /// How many grid layers the run fills before refining (0 or all; set once the family is
    /// swept).
    layers: usize,
    /// Each grid posture's gap to the obstacles (cm; ≤ 0 collides); NaN until needed.
    gaps: Vec<f64>,
    /// Seeds of the refinement: the sweep's best collision-free candidates per hip angle and
    /// class, then each filled layer's best collision-free grid postures per class.
    seeds: Vec<Closest>,
    /// Collision-free postures within A off the grid, by the grid postures around them.
    goals: HashMap<usize, Vec<usize>>,
    goal_postures: Vec<Posture>,
    /// The grid cells of some goal postures, which the search heads for.
    aims: Vec<[usize; JOINT_COUNT]>,
    closest: Option<Closest>,
    extremes: Option<Extremes>,
    /// The search: each reached grid posture's predecessor (`usize::MAX` for none yet,
    /// [`FROM_START`] for one joined to the start directly) and its number of edges from the
    /// start.
    parents: Vec<usize>,
    steps: Vec<u32>,
    open: BinaryHeap<Reverse<(u64, usize)>>,
    expanded: usize,
    path: Option<Vec<Posture>>,
}

/// A grid posture reached straight from the start.
const FROM_START: usize = usize::MAX - 1;
/// The most goal cells the search's heuristic measures the distance to.
const AIMS: usize = 32;

impl CheckRun {
    /// Validates `task` (as [`Task::plan`] does, the start posture collision-free included);
    /// the analytic family is swept by the first steps.
    pub fn begin(task: &Task) -> Result<Self, InputError> {
        task.validate()?;
        task.scene().check_start()?;
        let setting = Setting::of(task);
        let grid = Grid::new(setting.body.limits());
        let hips = setting.hip_angles();
        Ok(Self {
            phase: Phase::Sweep(Swept::default()),
            hips,
            setting,
            grid,
            layers: 0,
            gaps: vec![f64::NAN; grid.len()],
            seeds: Vec::new(),
            goals: HashMap::new(),
            goal_postures: Vec::new(),
            aims: Vec::new(),
            closest: None,
            extremes: None,
            parents: Vec::new(),
            steps: Vec::new(),
            open: BinaryHeap::new(),
            expanded: 0,
            path: None,
        })
    }

    /// Sweeps [`SWEEP_CHUNK`] more hip angles of the analytic family, keeping each one's
    /// collision-free candidates in order of spatial error, and the family's best candidate
    /// (obstacles ignored); once all are swept, [`CheckRun::seed`].
    fn sweep_some(&mut self) {
        let Phase::Sweep(swept) = &mut self.phase else {
            return;
        };
        let from = swept.free.len();
        let to = (from + SWEEP_CHUNK).min(self.hips.len());
        for &hip in &self.hips[from..to] {
            let candidates = self.setting.evaluated(hip);
            for c in &candidates {
                if swept
                    .best
                    .is_none_or(|b| c.error.total_cmp(&b.error).is_lt())
                {
                    swept.best = Some(*c);
                }
            }
            let mut free: Vec<Closest> = candidates
                .into_iter()
                .filter(|c| !self.setting.collides(&c.posture))
                .collect();
            math::sort_by_number(&mut free, |c| c.error);
            swept.free.push(free);
        }
        if swept.free.len() == self.hips.len() {
            let swept = std::mem::take(swept);
            self.seed(swept);
        }
    }

    /// Once the family is swept: takes the JTO line of its best posture, seeds the refinement
    /// with the start and each hip angle's best collision-free candidate of each class
    /// (keeping those within A as goal postures), and goes on to the grid layers only when
    /// none meets the target exactly.
    fn seed(&mut self, swept: Swept) {
        let setting = &mut self.setting;
        setting.jto = setting.reference_jto(swept.best.iter());
        self.seeds = vec![setting.closest(setting.start)];
        for free in &swept.free {
            self.goal_postures.extend(
                free.first()
                    .filter(|c| setting.within_a(c.error))
                    .map(|c| c.posture),
            );
            let mut best: [Option<Closest>; 2] = [None, None];
            for c in free {
                best[setting.class(&c.posture)].get_or_insert(*c);
                if best.iter().all(Option::is_some) {
                    break;
                }
            }
            self.seeds.extend(best.into_iter().flatten());
        }
        let inexact = !self.seeds.iter().any(|c| c.error <= TOLERANCE);
        self.layers = if inexact { self.grid.counts[0] } else { 0 };
        self.phase = if inexact {
            Phase::Grid(0, Vec::new())
        } else {
            Phase::Refine(Vec::new())
        };
    }

    /// How far the run has come: (steps done, steps in all), the grid layers and the search
    /// counted at their longest (a run that fills no layer skips them), so that the total
    /// never changes.
    pub fn progress(&self) -> (usize, usize) {
        let sweep = self.hips.len().div_ceil(SWEEP_CHUNK);
        let layers = self.grid.counts[0];
        let search = self.grid.len().div_ceil(SEARCH_CHUNK);
        let total = sweep + layers + 1 + search;
        let done = match &self.phase {
            Phase::Sweep(swept) => swept.free.len().div_ceil(SWEEP_CHUNK),
            &Phase::Grid(i, _) => sweep + i,
            Phase::Refine(_) => sweep + layers,
            Phase::Search => sweep + layers + 1 + self.expanded / SEARCH_CHUNK,
            Phase::Done => total,
        };
        (done, total)
    }

    /// Does the next piece of work; returns whether the check is over.
    pub fn step(&mut self) -> bool {
        match &self.phase {
            Phase::Sweep(_) => self.sweep_some(),
            &Phase::Grid(i, _) => {
                let Some(order) = self.measure_layer() else {
                    return false;
                };
                self.fill_layer(order);
                self.phase = if i + 1 < self.layers {
                    Phase::Grid(i + 1, Vec::new())
                } else {
                    Phase::Refine(Vec::new())
                };
            }
            Phase::Refine(_) => {
                if self.refine_some() {
                    self.phase = Phase::Search;
                    self.begin_search();
                }
            }
            Phase::Search => self.search(),
            Phase::Done => {}
        }
        matches!(self.phase, Phase::Done)
    }

    /// The check, once [`CheckRun::step`] has said it is over (or as far as it got: a search
    /// cut short has found no path).
    pub fn finish(mut self) -> Check {
        while self.closest.is_none() {
            self.step();
        }
        let closest = self.closest.expect("refined");
        Check {
            closest,
            within_a: self.setting.within_a(closest.error),
            extremes: self.extremes,
            path: self.path,
            cell: self.grid.cell(),
        }
    }

    /// The largest gap that needs to be exact: the longest edge's sweep.
    fn enough(&self) -> f64 {
        let cell = self.grid.cell();
        (0..JOINT_COUNT)
            .map(|j| self.setting.lever_arms[j] * cell[j].to_radians())
            .fold(0.0, f64::max)
    }

    /// Grid posture `node`'s gap, computed when first needed.
    fn gap(&mut self, node: usize) -> f64 {
        if self.gaps[node].is_nan() {
            let enough = self.enough();
            self.gaps[node] = self.setting.gap(&self.grid.posture(node), enough);
        }
        self.gaps[node]
    }

    /// The spatial errors of [`LAYER_CHUNK`] more postures of the grid layer under way; once
    /// a step has measured the last of them, all of the layer's, in order, at the next (which
    /// fills the layer).
    fn measure_layer(&mut self) -> Option<Vec<(f64, usize)>> {
        let grid = self.grid;
        let Phase::Grid(i, order) = &mut self.phase else {
            return None;
        };
        let layer = grid.counts[1] * grid.counts[2];
        if order.len() == layer {
            return Some(std::mem::take(order));
        }
        let from = *i * layer + order.len();
        let to = (from + LAYER_CHUNK).min((*i + 1) * layer);
        order.extend((from..to).map(|n| (self.setting.closest(grid.posture(n)).error, n)));
        None
    }

    /// Seeds from a grid layer (one hip angle) whose postures' spatial errors are `order`:
    /// its postures in order of spatial error, the first collision-free one of each class
    /// among the first [`LAYER_TRIES`] tried.
    fn fill_layer(&mut self, mut order: Vec<(f64, usize)>) {
        let grid = self.grid;
        if order.len() > LAYER_TRIES {
            order.select_nth_unstable_by(LAYER_TRIES, |a, b| a.0.total_cmp(&b.0));
            order.truncate(LAYER_TRIES);
        }
        math::sort_by_number(&mut order, |o| o.0);
        let classes = if self.setting.jto.is_some() { 2 } else { 1 };
        let mut best: [Option<Closest>; 2] = [None, None];
        for (_, n) in order {
            if self.gap(n) > 0.0 {
                let found = self.setting.closest(grid.posture(n));
                best[self.setting.class(&found.posture)].get_or_insert(found);
                if best.iter().flatten().count() == classes {
                    break;
                }
            }
        }
        self.seeds.extend(best.into_iter().flatten());
    }

    /// The seeds to refine: the best few of each class, in order of error.
    fn best_seeds(&self) -> Vec<Closest> {
        let s = &self.setting;
        let mut seeds = self.seeds.clone();
        math::sort_by_number(&mut seeds, |c| c.error);
        (0..2)
            .flat_map(|class| {
                seeds
                    .iter()
                    .filter(move |c| s.class(&c.posture) == class)
                    .take(SEEDS)
                    .copied()
            })
            .collect()
    }

    /// Carries the refinement on by at most [`REFINE_SWEEPS`] sweeps; when every seed is
    /// refined, keeps the result ([`CheckRun::refined`]); whether it is over.
    fn refine_some(&mut self) -> bool {
        if matches!(&self.phase, Phase::Refine(searches) if searches.is_empty()) {
            let seeds = self.best_seeds().into_iter();
            let searches = seeds.map(|seed| Refining::new(&self.setting, seed));
            self.phase = Phase::Refine(searches.collect());
        }
        let Phase::Refine(searches) = &mut self.phase else {
            return true;
        };
        for _ in 0..REFINE_SWEEPS {
            let Some(search) = searches.iter_mut().find(|r| !r.over()) else {
                break;
            };
            self.setting.sweep(search);
        }
        if searches.iter().any(|r| !r.over()) {
            return false;
        }
        let searches = std::mem::take(searches);
        self.refined(&searches);
        true
    }

    /// The closest posture of each class, the best of its refined seeds; the closest
    /// posture is the better of the two, and the two are Fig. 20's A and B.
    fn refined(&mut self, searches: &[Refining]) {
        let s = &self.setting;
        let refined: [Option<Closest>; 2] = std::array::from_fn(|class| {
            searches
                .iter()
                .filter(|r| r.class == class)
                .map(|r| r.best)
                .min_by(|a, b| a.error.total_cmp(&b.error))
        });
        let closest = refined
            .iter()
            .flatten()
            .min_by(|a, b| a.error.total_cmp(&b.error))
            .copied()
            .expect("the start is a seed");
        if s.within_a(closest.error) {
            self.goal_postures.push(closest.posture);
        }
        self.closest = Some(closest);
        self.extremes = s.jto.map(|_| Extremes {
            above: refined[0],
            below: refined[1],
        });
    }

    /// Starts the search: nothing to search for without a posture within A; a straight line
    /// from the start to the closest posture when that is clear; else the grid postures joined
    /// to the start become the search's first.
    fn begin_search(&mut self) {
        let closest = self.closest.expect("refined");
        let s = &self.setting;
        if !s.within_a(closest.error) {
            self.phase = Phase::Done;
            return;
        }
        if s.clear_between(&s.start, &closest.posture) {
            self.path = Some(vec![s.start, closest.posture]);
            self.phase = Phase::Done;
            return;
        }
        for (g, posture) in self.goal_postures.iter().enumerate() {
            for node in self.grid.around(posture, 0) {
                self.goals.entry(node).or_default().push(g);
            }
        }
        let every = self.goal_postures.len().div_ceil(AIMS).max(1);
        self.aims = self
            .goal_postures
            .iter()
            .step_by(every)
            .map(|p| self.grid.cell_of(p))
            .collect();
        self.parents = vec![usize::MAX; self.grid.len()];
        self.steps = vec![0; self.grid.len()];
        let start = self.setting.start;
        for node in self.grid.around(&start, 1) {
            if self.gap(node) > 0.0 && self.setting.clear_between(&start, &self.grid.posture(node))
            {
                self.parents[node] = FROM_START;
                self.push(node, 0);
            }
        }
    }

    /// Queues `node`, `steps` edges from the start, by its steps plus twice its distance in
    /// cells to the nearest aim (a weighted A*: any order finds a path if one exists on the
    /// grid; this one finds it sooner).
    fn push(&mut self, node: usize, steps: u32) {
        let c = self.grid.coordinates(node);
        let to_aim = self
            .aims
            .iter()
            .map(|a| (0..JOINT_COUNT).map(|j| c[j].abs_diff(a[j])).sum::<usize>())
            .min()
            .unwrap_or(0);
        self.steps[node] = steps;
        self.open
            .push(Reverse((u64::from(steps) + 2 * to_aim as u64, node)));
    }

    /// Expands up to [`SEARCH_CHUNK`] grid postures.
    fn search(&mut self) {
        for _ in 0..SEARCH_CHUNK {
            let Some(Reverse((_, node))) = self.open.pop() else {
                self.phase = Phase::Done;
                return;
            };
            self.expanded += 1;
            if let Some(goal) = self.goal_at(node) {
                let path = self.path_to(node, goal);
                self.path = Some(self.setting.shortcut(path));
                self.phase = Phase::Done;
                return;
            }
            let neighbours: Vec<(usize, usize)> = self.grid.neighbours(node).collect();
            for (next, joint) in neighbours {
                if self.parents[next] == usize::MAX && self.edge_clear(node, next, joint) {
                    self.parents[next] = node;
                    self.push(next, self.steps[node] + 1);
                }
            }
        }
    }

    /// Whether grid posture `node` is within A, or joined by a clear line to a posture within
    /// A: the goal posture reached, `None` for the grid posture itself.
    fn goal_at(&self, node: usize) -> Option<Option<Posture>> {
        let s = &self.setting;
        let here = self.grid.posture(node);
        if s.within_a(s.closest(here).error) {
            return Some(None);
        }
        self.goals.get(&node)?.iter().find_map(|&g| {
            let goal = self.goal_postures[g];
            s.clear_between(&here, &goal).then_some(Some(goal))
        })
    }

    fn edge_clear(&mut self, a: usize, b: usize, joint: usize) -> bool {
        let (ga, gb) = (self.gap(a), self.gap(b));
        if ga <= 0.0 || gb <= 0.0 {
            return false;
        }
        let half = self.setting.lever_arms[joint] * self.grid.cell()[joint].to_radians() / 2.0;
        if ga > half && gb > half {
            return true;
        }
        let (pa, pb) = (self.grid.posture(a), self.grid.posture(b));
        self.setting.line_clear((&pa, ga), (&pb, gb))
    }

    /// The path from the start through the grid to `node`, and on to `goal`.
    fn path_to(&self, node: usize, goal: Option<Posture>) -> Vec<Posture> {
        let mut nodes = vec![node];
        while let Some(&last) = nodes.last() {
            match self.parents[last] {
                FROM_START => break,
                parent => nodes.push(parent),
            }
        }
        let mut path = vec![self.setting.start];
        path.extend(nodes.iter().rev().map(|&n| self.grid.posture(n)));
        path.extend(goal);
        path
    }
}
