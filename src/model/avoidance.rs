//! Obstacle avoidance (thesis ch. 4, docs/model.md §7): plan a collision-free target posture
//! (partitioning the work-space when the blend collides or misses A), move straight in joint
//! space, and only if that collides (Fig. 10) go through a via point: two motor plans summed in
//! joint space (Fig. 13), searched over delays (Fig. 14) and then clearances (Fig. 15), then on
//! the other side of the obstacle, or the task is insoluble (Fig. 20). Every attempt is kept so
//! that it can be drawn.
//!
//! Several obstacles (the thesis's "Multiple Obstacles", beyond it): every check covers all of
//! them; when the movement through a via point stops hitting the obstacle it serves but hits
//! another, that via posture is kept and the search repeats from it for the next obstacle, for
//! up to [`MAX_VIA_POINTS`] via points. The same happens around one obstacle once more (Reach's
//! second via point, docs/model.md §7) when the movement reached its via posture and hit the
//! obstacle after it.

use std::cell::OnceCell;

use glam::DVec2;
use serde::{Deserialize, Serialize};

use super::body::ContactPoint;
use super::bounds::{self, SearchSize};
use super::cost::{self, CostParams};
use super::job::Work;
use super::movement::{self, MotorPlan, Trajectory};
use super::obstacle::{Collider, Hit, Obstacle};
use super::partition::{JtoLine, Side};
use super::planning::{
    Correction, PlanSummary, Planner, Prepared, Start, Status, TargetPlan, Travel,
};
use super::via::{ViaPoint, via_point};
use super::{Body, InputError, Joints, KnowledgeBase, Posture};

/// Default clearance of the first via point (cm).
pub const DEFAULT_CLEARANCE: f64 = 5.0;
/// Default step by which the clearance grows (cm).
pub const DEFAULT_CLEARANCE_STEP: f64 = 5.0;
/// Default largest clearance tried (cm).
pub const DEFAULT_MAX_CLEARANCE: f64 = 40.0;
/// The delays searched: 10 % … 100 % of the first movement, in steps of 10 %.
pub const DELAYS: [f64; 10] = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0];
/// The most via points one reach goes through.
pub const MAX_VIA_POINTS: usize = 4;
/// The most via points around one obstacle: the first, and a second from the first's via
/// posture when the movement reached it and hit the obstacle after it (docs/model.md §7).
pub const VIA_POINTS_PER_OBSTACLE: usize = 2;

/// The most via points a reach among `obstacles` obstacles goes through: one for each and a
/// second around one of them, at most [`MAX_VIA_POINTS`].
pub fn via_stages(obstacles: usize) -> usize {
    (obstacles + 1).min(MAX_VIA_POINTS)
}
/// The most clearances one search tries.
pub const MAX_CLEARANCES: usize = 100;
/// Between two samples, the gap is refined down to intervals in which no point moves more than
/// this (cm); a gap that stays smaller than that counts as a contact.
const FINEST_STEP: f64 = 1e-3;

/// What the two class-wise target postures compete on when the work-space is partitioned
/// (`"spatial_error"`, `"travel_cost"` or `"total_cost"` in a scenario file).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Criterion {
    SpatialError,
    TravelCost,
    #[default]
    TotalCost,
}

/// The settings of the search (docs/model.md §7), as the scenario file's `avoidance` holds them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AvoidanceParams {
    /// Distance of the first via point from the beams' intersection (cm).
    pub clearance: f64,
    /// Growth of the clearance after every delay failed (cm).
    pub clearance_step: f64,
    /// The largest clearance tried (cm).
    pub max_clearance: f64,
    /// A fixed delay (0 to 1), or `None` to search 10 % … 100 %.
    pub delay: Option<f64>,
    /// Limbs' thickness (cm): 0 makes them segments, more makes them capsules.
    pub limb_thickness: f64,
    pub partition_by: Criterion,
    /// Whether the via posture anticipates the rest of the reach: its travel cost averages
    /// the move from the start and the move on to the target posture (eq. 20, Fig. 12A), or,
    /// when `false`, counts the move from the start alone (Fig. 12B, the thesis's contrast).
    pub anticipation: bool,
}

impl Default for AvoidanceParams {
    fn default() -> Self {
        Self {
            clearance: DEFAULT_CLEARANCE,
            clearance_step: DEFAULT_CLEARANCE_STEP,
            max_clearance: DEFAULT_MAX_CLEARANCE,
            delay: None,
            limb_thickness: 0.0,
            partition_by: Criterion::TotalCost,
            anticipation: true,
        }
    }
}

impl AvoidanceParams {
    /// Checks every field against its allowed range.
    pub fn validate(&self) -> Result<(), InputError> {
        let non_negative = |value: f64, field: &str, what: &str| {
            if value.is_finite() && (0.0..=1000.0).contains(&value) {
                Ok(())
            } else {
                Err(InputError::new(
                    format!("avoidance.{field}"),
                    format!("{what} must be a number of cm from 0 to 1000, got {value:?}"),
                ))
            }
        };
        non_negative(self.clearance, "clearance", "the clearance")?;
        non_negative(self.max_clearance, "max_clearance", "the largest clearance")?;
        non_negative(self.limb_thickness, "limb_thickness", "the limb thickness")?;
        if !(self.clearance_step.is_finite() && self.clearance_step > 0.0) {
            return Err(InputError::new(
                "avoidance.clearance_step",
                format!(
                    "the clearance step must be a number of cm greater than 0, got {}",
                    self.clearance_step
                ),
            ));
        }
        if self.max_clearance < self.clearance {
            return Err(InputError::new(
                "avoidance.max_clearance",
                format!(
                    "the largest clearance ({}) must be at least the first ({})",
                    self.max_clearance, self.clearance
                ),
            ));
        }
        if self.clearances().len() > MAX_CLEARANCES {
            return Err(InputError::new(
                "avoidance.clearance_step",
                format!(
                    "the search would try more than {MAX_CLEARANCES} clearances; take a larger step"
                ),
            ));
        }
        if let Some(d) = self.delay
            && !(d.is_finite() && (0.0..=1.0).contains(&d))
        {
            return Err(InputError::new(
                "avoidance.delay",
                format!(
                    "the delay must be a number from 0 to 1 (a share of the first movement), or null to search, got {d:?}"
                ),
            ));
        }
        Ok(())
    }

    /// The clearances tried, in order.
    pub fn clearances(&self) -> Vec<f64> {
        let steps = ((self.max_clearance - self.clearance) / self.clearance_step + 1e-9).floor();
        let count = (steps.max(0.0) as usize).min(MAX_CLEARANCES) + 1;
        (0..count)
            .map(|i| self.clearance + i as f64 * self.clearance_step)
            .collect()
    }

    fn delays(&self) -> Vec<f64> {
        self.delay.map_or(DELAYS.to_vec(), |d| vec![d])
    }
}

/// The first contact found in a movement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Collision {
    /// The sample at or just before the contact.
    pub sample: usize,
    /// When the contact is (ms); between samples when the refinement found it there.
    pub t_ms: f64,
    pub hit: Hit,
}

/// Which step of the search the reach was settled in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// The straight joint-space move was collision-free.
    Straight,
    /// A via point at the first clearance, with some delay (Fig. 14).
    Delay,
    /// A via point moved out to a larger clearance (Fig. 15).
    Clearance,
}

/// Why a task is insoluble, with the step that failed (Fig. 20).
#[derive(Clone, Debug, PartialEq)]
pub enum Insoluble {
    /// Every stored posture collides with an obstacle.
    NoCollisionFreePosture,
    /// The target postures blended from collision-free postures all collide, even by class.
    TargetPostureCollides,
    /// No collision-free target posture brings the contact point within A.
    NotWithinTolerance { error: f64 },
    /// No via point, clearance and delay gives a collision-free movement.
    NoCollisionFreeMovement,
}

impl Insoluble {
    /// Short code for scripts.
    pub fn code(&self) -> &'static str {
        match self {
            Insoluble::NoCollisionFreePosture => "no_collision_free_posture",
            Insoluble::TargetPostureCollides => "target_posture_collides",
            Insoluble::NotWithinTolerance { .. } => "target_posture_not_within_tolerance",
            Insoluble::NoCollisionFreeMovement => "no_collision_free_movement",
        }
    }

    /// Which step of the model failed.
    pub fn failed_step(&self) -> &'static str {
        match self {
            Insoluble::NoCollisionFreeMovement => "movement",
            _ => "target_posture",
        }
    }

    /// A sentence for people.
    pub fn explanation(&self) -> String {
        match self {
            Insoluble::NoCollisionFreePosture => "every stored posture touches an obstacle".into(),
            Insoluble::TargetPostureCollides => {
                "every target posture blended from collision-free postures, above and below the obstacle, touches it".into()
            }
            Insoluble::NotWithinTolerance { error } => format!(
                "no collision-free target posture, blended whole or above and below the obstacle and refined, brings the contact point within the acceptable distance (the best misses by {error:.2} cm)"
            ),
            Insoluble::NoCollisionFreeMovement => {
                "no via point, clearance and delay gives a movement that misses every obstacle".into()
            }
        }
    }
}

/// A class-wise target posture (Fig. 9) when partitioning was needed.
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    pub side: Side,
    pub plan: TargetPlan,
    /// The obstacle its final posture touches, if any.
    pub hit: Option<Hit>,
    /// Its score on the chosen criterion (lower is better).
    pub score: f64,
}

/// One try at a via point, clearance and delay.
#[derive(Clone, Debug, PartialEq)]
pub struct Attempt {
    /// The obstacle this via point goes around.
    pub serves: usize,
    pub clearance: f64,
    pub via: ViaPoint,
    /// The via posture, or `None` when none could be found that misses every obstacle.
    pub via_posture: Option<Posture>,
    pub delay: Option<f64>,
    /// The motor plans of the movement tried (none when there was no via posture): its full
    /// trajectory is [`Trajectory::sum_of`] them, rebuilt only on request, so that a search of
    /// thousands of attempts keeps kilobytes each (docs/model.md §7).
    pub plans: Vec<MotorPlan>,
    /// The contact point's path, cut to at most [`ATTEMPT_PATH_POINTS`] samples spread evenly
    /// over the movement, for drawing.
    pub path: Vec<DVec2>,
    /// The first contact, `None` for a collision-free movement.
    pub collision: Option<Collision>,
}

/// The most points of an attempt's contact path kept for drawing.
pub const ATTEMPT_PATH_POINTS: usize = 64;

/// `trajectory`'s contact path cut to at most [`ATTEMPT_PATH_POINTS`] samples, the first and
/// the last among them.
fn sparse_path(trajectory: &Trajectory) -> Vec<DVec2> {
    let samples = &trajectory.samples;
    let last = samples.len().saturating_sub(1);
    let points = samples.len().min(ATTEMPT_PATH_POINTS);
    (0..points)
        .map(|i| samples[i * last / (points - 1).max(1)].contact)
        .collect()
}

/// A via point the final movement goes through.
#[derive(Clone, Debug, PartialEq)]
pub struct ViaStep {
    pub obstacle: usize,
    /// The avoidance side: the class of the target posture for this obstacle's JTO line.
    pub side: Side,
    /// The side of the JTO line the via point lies on: the avoidance side, or the other one
    /// when no via point there gave a collision-free movement (Reach's refinement,
    /// docs/model.md §7).
    pub around: Side,
    pub jto: JtoLine,
    pub via: ViaPoint,
    pub clearance: f64,
    pub delay: f64,
    pub posture: Posture,
    /// How the via posture was planned toward the via point (eq. 12 and instance generation).
    pub planning: PlanSummary,
}

/// The other side's try, after the whole delay and clearance search failed on the avoidance
/// side (Reach's refinement, docs/model.md §7).
#[derive(Clone, Debug, PartialEq)]
pub struct SideSwitch {
    /// The obstacle whose search failed.
    pub obstacle: usize,
    /// The side whose search found no collision-free movement.
    pub from: Side,
    /// The other side's class-wise target posture.
    pub candidate: Candidate,
    /// Whether it was collision-free and within A, so the search went on with it.
    pub taken: bool,
    /// When it was not taken: the search went on with the same target posture and the via
    /// points on the other side of the obstacle.
    pub around: bool,
    /// Whether the search then found a collision-free movement: the other side won.
    pub won: bool,
}

impl SideSwitch {
    /// Which side won and why, in a sentence.
    pub fn explanation(&self) -> String {
        let (from, to) = (self.from.name(), self.candidate.side.name());
        let error = self.candidate.plan.final_cycle().error;
        let why =
            format!("no delay and clearance gave a collision-free movement {from} the obstacle");
        match (self.taken, self.won) {
            (true, true) => format!(
                "{why}; the target posture {to} it ({error:.2} cm from the target) did, so {to} won"
            ),
            (true, false) => format!(
                "{why}, nor {to} it with the target posture there ({error:.2} cm from the target)"
            ),
            (false, _) => {
                let not_tried = if self.candidate.hit.is_some() {
                    format!("the target posture {to} it touches an obstacle, so it was not tried")
                } else {
                    format!(
                        "the target posture {to} it misses the target by {error:.2} cm, more than the acceptable distance, so it was not tried"
                    )
                };
                let around = match (self.around, self.won) {
                    (false, _) => String::new(),
                    (true, true) => format!(
                        "; with the same target posture, via points {to} the obstacle did, so going around {to} it won"
                    ),
                    (true, false) => format!(
                        "; with the same target posture, via points {to} the obstacle did not either"
                    ),
                };
                format!("{why}; {not_tried}{around}")
            }
        }
    }
}

/// Everything the search did, for the result and the page.
#[derive(Clone, Debug, PartialEq)]
pub struct Avoidance {
    /// The class-wise target postures when the first blend collided.
    pub candidates: Vec<Candidate>,
    /// Each obstacle's JTO line and the avoidance side of the target posture for it.
    pub sides: Vec<(JtoLine, Side)>,
    /// The straight joint-space move and its first contact (Fig. 10), when a target posture
    /// was found.
    pub straight: Option<(Trajectory, Option<Collision>)>,
    pub via_steps: Vec<ViaStep>,
    pub attempts: Vec<Attempt>,
    pub stage: Option<Stage>,
    /// The other side's try, when the search on the avoidance side failed.
    pub side_switch: Option<SideSwitch>,
}

/// What the search settled on.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    pub result: Result<(), Insoluble>,
    pub plan: Option<TargetPlan>,
    pub weights: Option<Vec<f64>>,
    pub plans: Vec<MotorPlan>,
    pub avoidance: Avoidance,
}

/// The pieces of a task the search needs.
pub struct Scene<'a> {
    pub body: &'a Body,
    pub start: &'a Posture,
    pub target: DVec2,
    pub contact: ContactPoint,
    pub knowledge: &'a KnowledgeBase,
    pub params: &'a CostParams,
    pub correction: &'a Correction,
    pub obstacles: &'a [Obstacle],
    pub avoidance: &'a AvoidanceParams,
}

impl Scene<'_> {
    fn collider(&self) -> Collider {
        Collider::new(self.obstacles, self.avoidance.limb_thickness)
    }

    fn segments(&self, posture: &Posture) -> Vec<(DVec2, DVec2)> {
        Collider::segments(self.body, &self.body.joints(posture), &self.contact)
    }

    pub(crate) fn reach(&self) -> f64 {
        self.body.lever_arms(&self.contact)[0]
    }

    /// One posture checked against every obstacle, in posture costs (see [`Work::spend`]).
    fn check_work(&self) -> usize {
        bounds::LIMBS * self.obstacles.len()
    }

    fn free(&self, collider: &Collider, posture: &Posture) -> bool {
        collider.hit(&self.segments(posture)).is_none()
    }

    /// The first obstacle a limb of the figure at `posture` touches, and the limb.
    pub(crate) fn hit(&self, posture: &Posture) -> Option<Hit> {
        self.collider().hit(&self.segments(posture))
    }

    pub(crate) fn jto(&self, obstacle: usize) -> JtoLine {
        JtoLine::new(self.body, &self.obstacles[obstacle], self.reach())
    }

    fn side_of(&self, jto: &JtoLine, posture: &Posture) -> Side {
        self.side_of_joints(jto, &self.body.joints(posture))
    }

    pub(crate) fn side_of_joints(&self, jto: &JtoLine, joints: &Joints) -> Side {
        let tool = matches!(self.contact, ContactPoint::Tool { .. })
            .then(|| self.body.contact_location(joints, &self.contact));
        jto.classify(joints, tool)
    }

    /// Every stored posture's class for `jto` (Fig. 9), each counted on `work`.
    async fn classes(&self, jto: &JtoLine, work: &Work) -> Vec<Side> {
        let mut sides = Vec::with_capacity(self.knowledge.len());
        for r in self.knowledge.rotations() {
            sides.push(self.side_of_joints(jto, &self.body.joints_from(r)));
            work.spend(1).await;
        }
        sides
    }

    /// Checks that the start posture touches no obstacle.
    pub fn check_start(&self) -> Result<(), InputError> {
        match self.collider().hit(&self.segments(self.start)) {
            None => Ok(()),
            Some(hit) => Err(InputError::new(
                format!("obstacles[{}]", hit.obstacle),
                format!(
                    "the start posture's {} already touches this obstacle; move the obstacle or change the start posture",
                    hit.segment_name()
                ),
            )),
        }
    }

    /// The movement `plans` make from the start posture, in at most `samples` samples.
    fn sampled(&self, plans: &[MotorPlan], samples: usize) -> Trajectory {
        Trajectory::sampled(self.body, &self.contact, self.start, plans, samples)
    }

    /// Motor plans through `stops` (the start first, the target posture last), each starting
    /// `delays[i]` of the way into the one before it.
    fn chain(&self, stops: &[Posture], delays: &[f64]) -> Vec<MotorPlan> {
        let mut plans: Vec<MotorPlan> = Vec::with_capacity(stops.len().saturating_sub(1));
        for (i, pair) in stops.windows(2).enumerate() {
            let duration = self
                .params
                .movement_time
                .unwrap_or_else(|| cost::travel(&pair[0], &pair[1], self.params).preferred_time);
            let start_ms = plans
                .last()
                .map_or(0.0, |p| p.start_ms + delays[i - 1] * p.duration_ms);
            plans.push(MotorPlan::between(&pair[0], &pair[1], start_ms, duration));
        }
        plans
    }

    /// The first contact of the movement `plans` make from the start posture: every sample is
    /// checked, and between two samples where the gap is smaller than half the most any point
    /// can move between them, the interval is halved until the gap proves clear or a contact
    /// is found (a gap below 0.5 µm counts as a contact), so none can hide between samples.
    pub async fn first_collision(
        &self,
        collider: &Collider,
        plans: &[MotorPlan],
        trajectory: &Trajectory,
        work: &Work,
    ) -> Option<Collision> {
        let gap_at = |joints: &Joints, enough: f64| {
            let segments = Collider::segments(self.body, joints, &self.contact);
            collider
                .clearance(&segments, enough)
                .expect("there are obstacles")
        };
        let samples = &trajectory.samples;
        let step = trajectory.max_step;
        let mut gaps = samples.iter().map(|s| gap_at(&s.joints, step));
        let mut previous = gaps.next()?;
        if previous.0 <= 0.0 {
            return Some(Collision {
                sample: 0,
                t_ms: 0.0,
                hit: previous.1,
            });
        }
        for (i, next) in gaps.enumerate() {
            work.spend(self.check_work()).await;
            let (a, b) = (&samples[i], &samples[i + 1]);
            if let Some((t_ms, hit)) =
                self.refine(plans, (a.t_ms, previous), (b.t_ms, next), step, &gap_at)
            {
                return Some(Collision {
                    sample: i,
                    t_ms,
                    hit,
                });
            }
            previous = next;
        }
        None
    }

    /// A contact between two instants whose gaps are known, when the bodies there may be
    /// `step` cm apart at most.
    fn refine(
        &self,
        plans: &[MotorPlan],
        (t0, g0): (f64, (f64, Hit)),
        (t1, g1): (f64, (f64, Hit)),
        step: f64,
        gap_at: &impl Fn(&Joints, f64) -> (f64, Hit),
    ) -> Option<(f64, Hit)> {
        if g1.0 <= 0.0 {
            return Some((t1, g1.1));
        }
        if g0.0 > step / 2.0 && g1.0 > step / 2.0 {
            return None;
        }
        if step <= FINEST_STEP {
            let closer = if g0.0 <= g1.0 { (t0, g0.1) } else { (t1, g1.1) };
            return Some(closer);
        }
        let middle = (t0 + t1) / 2.0;
        let joints =
            movement::sample_at(self.body, &self.contact, self.start, plans, middle).joints;
        let gm = gap_at(&joints, step / 2.0);
        self.refine(plans, (t0, g0), (middle, gm), step / 2.0, gap_at)
            .or_else(|| self.refine(plans, (middle, gm), (t1, g1), step / 2.0, gap_at))
    }
}

/// Plans a reach among obstacles, counting its work on `work` (so that it can be spread over
/// steps, [`super::job::PlanJob`]) and reporting there how many via points it has tried.
pub async fn solve(scene: &Scene<'_>, with_weights: bool, work: &Work) -> Solution {
    let mut search = Search::begin(scene, with_weights, work).await;
    loop {
        let (done, total) = search.progress();
        work.report(done, total);
        if search.step(scene, work).await {
            return search.finish();
        }
    }
}

/// A search for a reach among obstacles: [`Search::begin`] plans the target posture and
/// tries the straight move; each [`Search::step`] then tries one via point (one clearance, all
/// its delays); [`Search::finish`] gives the solution. Every part counts its work on a
/// [`Work`], so that the page can spread a heavy search over many frames.
pub struct Search {
    collider: Collider,
    with_weights: bool,
    hits: Vec<Option<Hit>>,
    clearances: Vec<f64>,
    delays: Vec<f64>,
    /// Via points tried so far, and the most the search may try: every clearance for each
    /// via point, on each of its two searches.
    tried: usize,
    most: usize,
    /// The most samples of each movement tried (docs/model.md §9).
    samples: usize,
    plan: Option<TargetPlan>,
    weights: Option<Vec<f64>>,
    avoidance: Avoidance,
    /// The postures the movement goes through so far: the start and the via postures kept.
    stops: Vec<Posture>,
    chosen_delays: Vec<f64>,
    stage: Option<ViaStage>,
    result: Option<Result<Vec<MotorPlan>, Insoluble>>,
}

/// The search around one obstacle.
struct ViaStage {
    obstacle: usize,
    jto: JtoLine,
    side: Side,
    /// The side the via points go around: first the avoidance side, then the other.
    around: Side,
    goal: Posture,
    clearance: usize,
    /// The first movement that cleared this obstacle but hit another, or that reached its via
    /// posture and hit this one after it, to go on from toward the obstacle it hit.
    next: Option<(ViaStep, usize)>,
    classes: OnceCell<Vec<Side>>,
    /// The via planner's contact locations and eq. 20 travel costs, the same for every via
    /// point around this obstacle.
    prepared: OnceCell<Prepared>,
}

impl Search {
    /// Plans the collision-free target posture and tries the straight move.
    async fn begin(scene: &Scene<'_>, with_weights: bool, work: &Work) -> Self {
        let collider = scene.collider();
        let mut hits = Vec::with_capacity(scene.knowledge.len());
        for r in scene.knowledge.rotations() {
            let joints = scene.body.joints_from(r);
            hits.push(collider.hit(&Collider::segments(scene.body, &joints, &scene.contact)));
            work.spend(scene.check_work()).await;
        }
        let mut search = Self {
            collider,
            with_weights,
            hits,
            clearances: scene.avoidance.clearances(),
            delays: scene.avoidance.delays(),
            tried: 0,
            most: 2 * via_stages(scene.obstacles.len()) * scene.avoidance.clearances().len(),
            samples: SearchSize::new(scene.obstacles.len(), scene.avoidance)
                .samples_per_movement(scene.obstacles.len()),
            plan: None,
            weights: None,
            avoidance: Avoidance {
                candidates: Vec::new(),
                sides: Vec::new(),
                straight: None,
                via_steps: Vec::new(),
                attempts: Vec::new(),
                stage: None,
                side_switch: None,
            },
            stops: vec![*scene.start],
            chosen_delays: Vec::new(),
            stage: None,
            result: None,
        };
        search.target_and_straight(scene, work).await;
        search
    }

    async fn target_and_straight(&mut self, scene: &Scene<'_>, work: &Work) {
        let found = target_posture(
            scene,
            &self.collider,
            &self.hits,
            self.with_weights,
            &mut self.avoidance,
            work,
        )
        .await;
        match found {
            Ok((plan, weights)) => self.go_to(scene, plan, weights, work).await,
            Err(failure) => {
                let (insoluble, plan, weights) = *failure;
                (self.plan, self.weights) = (plan, weights);
                self.result = Some(Err(insoluble));
            }
        }
    }

    /// Adopts `plan`'s target posture and tries the straight move to it, then a via point.
    async fn go_to(
        &mut self,
        scene: &Scene<'_>,
        plan: TargetPlan,
        weights: Option<Vec<f64>>,
        work: &Work,
    ) {
        let goal = plan.final_cycle().posture;
        (self.plan, self.weights) = (Some(plan), weights);
        self.avoidance.sides = (0..scene.obstacles.len())
            .map(|i| {
                let jto = scene.jto(i);
                (jto, scene.side_of(&jto, &goal))
            })
            .collect();
        let straight = scene.chain(&[*scene.start, goal], &[]);
        let trajectory = scene.sampled(&straight, self.samples);
        work.spend(trajectory.samples.len()).await;
        let collision = scene
            .first_collision(&self.collider, &straight, &trajectory, work)
            .await;
        self.avoidance.straight = Some((trajectory, collision));
        match collision {
            None => {
                self.avoidance.stage = Some(Stage::Straight);
                self.result = Some(Ok(straight));
            }
            Some(first) => self.around(scene, first.hit.obstacle, goal),
        }
    }

    /// Starts the search around `obstacle`, unless it has had its via point or the via points
    /// are used up.
    fn around(&mut self, scene: &Scene, obstacle: usize, goal: Posture) {
        let served = &self.avoidance.via_steps;
        let serves = served.iter().filter(|s| s.obstacle == obstacle).count();
        if served.len() >= via_stages(scene.obstacles.len()) || serves >= VIA_POINTS_PER_OBSTACLE {
            self.result = Some(Err(Insoluble::NoCollisionFreeMovement));
            return;
        }
        let jto = scene.jto(obstacle);
        let side = scene.side_of(&jto, &goal);
        self.stage = Some(ViaStage {
            obstacle,
            jto,
            side,
            around: side,
            goal,
            clearance: 0,
            next: None,
            classes: OnceCell::new(),
            prepared: OnceCell::new(),
        });
    }

    /// How far the search has come: (via points tried, the most it may try), or the whole
    /// when it is done.
    pub fn progress(&self) -> (usize, usize) {
        match self.result {
            None => (self.tried.min(self.most), self.most),
            Some(_) => (self.most, self.most),
        }
    }

    /// Tries the next via point; returns whether the search is over.
    async fn step(&mut self, scene: &Scene<'_>, work: &Work) -> bool {
        if self.result.is_some() {
            return true;
        }
        let Some(stage) = self.stage.as_mut() else {
            return true;
        };
        let (obstacle, goal) = (stage.obstacle, stage.goal);
        let Some(&clearance) = self.clearances.get(stage.clearance) else {
            match stage.next.take() {
                Some((step, other)) => {
                    self.stops.push(step.posture);
                    self.chosen_delays.push(step.delay);
                    self.avoidance.via_steps.push(step);
                    self.around(scene, other, goal);
                }
                None => {
                    let failed = (stage.obstacle, stage.side);
                    self.switch_side(scene, failed, work).await;
                }
            }
            return self.result.is_some();
        };
        let first_clearance = stage.clearance == 0;
        stage.clearance += 1;
        self.tried += 1;
        let from = *self.stops.last().expect("the start is a stop");
        let hands = [from, goal].map(|p| scene.body.contact(&p, &scene.contact));
        let again = self
            .avoidance
            .via_steps
            .iter()
            .any(|s| s.obstacle == obstacle);
        let via = via_point(
            &scene.obstacles[obstacle],
            &stage.jto,
            stage.around,
            hands,
            (clearance, scene.reach()),
            again,
        );
        let found = via_posture(
            scene,
            &self.collider,
            &self.hits,
            (&from, via.point),
            stage,
            work,
        )
        .await;
        let Some((posture, planning)) = found else {
            self.avoidance.attempts.push(Attempt {
                serves: obstacle,
                clearance,
                via,
                via_posture: None,
                delay: None,
                plans: Vec::new(),
                path: Vec::new(),
                collision: None,
            });
            return false;
        };
        let mut through = self.stops.clone();
        through.extend([posture, goal]);
        for &delay in &self.delays {
            let mut overlaps = self.chosen_delays.clone();
            overlaps.push(delay);
            let plans = scene.chain(&through, &overlaps);
            let trajectory = scene.sampled(&plans, self.samples);
            work.spend(trajectory.samples.len()).await;
            let collision = scene
                .first_collision(&self.collider, &plans, &trajectory, work)
                .await;
            self.avoidance.attempts.push(Attempt {
                serves: obstacle,
                clearance,
                via,
                via_posture: Some(posture),
                delay: Some(delay),
                path: sparse_path(&trajectory),
                plans: plans.clone(),
                collision,
            });
            let step = ViaStep {
                obstacle,
                side: stage.side,
                around: stage.around,
                jto: stage.jto,
                via,
                clearance,
                delay,
                posture,
                planning,
            };
            match collision {
                None => {
                    self.avoidance.via_steps.push(step);
                    self.avoidance.stage = Some(if first_clearance {
                        Stage::Delay
                    } else {
                        Stage::Clearance
                    });
                    self.result = Some(Ok(plans));
                    return true;
                }
                Some(hit) => {
                    let other = hit.hit.obstacle;
                    let serves = |o: usize| {
                        self.avoidance
                            .via_steps
                            .iter()
                            .filter(|s| s.obstacle == o)
                            .count()
                    };
                    let new = if other == obstacle {
                        let via_plan = &plans[self.stops.len() - 1];
                        delay >= 1.0 && hit.t_ms > via_plan.end_ms() && serves(other) == 0
                    } else {
                        serves(other) == 0
                    };
                    if new && stage.next.is_none() {
                        stage.next = Some((step, other));
                    }
                }
            }
        }
        false
    }

    /// After the search around `obstacle` failed on `side`: the other side's class-wise target
    /// posture, and the search again with it if it is collision-free and within A; if it is
    /// not, the search again with the same target posture and the via points on the other
    /// side of the obstacle (Reach's refinements, docs/model.md §7); once per reach.
    async fn switch_side(
        &mut self,
        scene: &Scene<'_>,
        (obstacle, side): (usize, Side),
        work: &Work,
    ) {
        if self.avoidance.side_switch.is_some() {
            self.result = Some(Err(Insoluble::NoCollisionFreeMovement));
            return;
        }
        let mut planner = free_planner(scene, &self.hits, work).await;
        let partition = Partition::new(scene, &planner, obstacle, work).await;
        let other = side.flipped();
        let candidate = class_candidate(
            scene,
            &self.collider,
            &self.hits,
            (&mut planner, &partition),
            other,
            work,
        )
        .await;
        let Some(candidate) = candidate else {
            self.result = Some(Err(Insoluble::NoCollisionFreeMovement));
            return;
        };
        let taken = candidate.hit.is_none() && candidate.plan.status == Status::Reached;
        let weights = self
            .with_weights
            .then(|| planner.weights_of(&candidate.plan));
        let plan = candidate.plan.clone();
        self.avoidance.side_switch = Some(SideSwitch {
            obstacle,
            from: side,
            candidate,
            taken,
            around: false,
            won: false,
        });
        if !taken {
            self.go_around_the_other_way();
            return;
        }
        self.stops.truncate(1);
        self.chosen_delays.clear();
        self.avoidance.via_steps.clear();
        self.stage = None;
        self.go_to(scene, plan, weights, work).await;
    }

    /// The search around the current obstacle again from the first clearance, its via points
    /// on the other side of the JTO line from the avoidance side.
    fn go_around_the_other_way(&mut self) {
        let stage = self
            .stage
            .as_mut()
            .expect("a search around an obstacle failed");
        stage.around = stage.side.flipped();
        stage.clearance = 0;
        if let Some(switch) = self.avoidance.side_switch.as_mut() {
            switch.around = true;
        }
    }

    /// The solution, once [`Search::step`] has said the search is over (or as far as it got).
    pub fn finish(mut self) -> Solution {
        let (result, plans) = match self.result {
            Some(Ok(plans)) => (Ok(()), plans),
            Some(Err(insoluble)) => (Err(insoluble), Vec::new()),
            None => (Err(Insoluble::NoCollisionFreeMovement), Vec::new()),
        };
        if let Some(switch) = self.avoidance.side_switch.as_mut() {
            switch.won = (switch.taken || switch.around) && result.is_ok();
        }
        Solution {
            result,
            plan: self.plan,
            weights: self.weights,
            plans,
            avoidance: self.avoidance,
        }
    }
}

/// Why no target posture was adopted, with the plan and weights to show (boxed: it is large).
type TargetFailure = Box<(Insoluble, Option<TargetPlan>, Option<Vec<f64>>)>;

/// A planner over the collision-free stored postures, from the start posture.
async fn free_planner<'a>(scene: &Scene<'a>, hits: &[Option<Hit>], work: &Work) -> Planner<'a> {
    let travel = Travel::From(scene.start);
    let (body, knowledge) = (scene.body, scene.knowledge);
    let mut planner =
        Planner::prepare(body, knowledge, travel, (scene.contact, scene.params), work).await;
    planner.select(|i| hits[i].is_none());
    planner
}

/// The work-space partitioned by one obstacle's JTO line (Fig. 9): every stored posture's
/// class, and the normalisers of the unpartitioned blend, on which the candidates are scored.
struct Partition {
    jto: JtoLine,
    sides: Vec<Side>,
    maxima: (f64, f64),
}

impl Partition {
    async fn new(scene: &Scene<'_>, free: &Planner<'_>, obstacle: usize, work: &Work) -> Self {
        let jto = scene.jto(obstacle);
        let sides = scene.classes(&jto, work).await;
        Self {
            sides,
            jto,
            maxima: free.maxima(scene.target),
        }
    }
}

/// The target posture blended from the collision-free postures of one class, with feedforward
/// correction and instance generation that keeps to the class; scored on the chosen criterion.
async fn class_candidate(
    scene: &Scene<'_>,
    collider: &Collider,
    hits: &[Option<Hit>],
    (planner, partition): (&mut Planner<'_>, &Partition),
    side: Side,
    work: &Work,
) -> Option<Candidate> {
    planner.select(|i| hits[i].is_none() && partition.sides[i] == side);
    let accept = |p: &Posture| scene.free(collider, p) && scene.side_of(&partition.jto, p) == side;
    let plan = planner
        .plan_accepting(scene.target, scene.correction, Start::Closest, accept, work)
        .await?;
    let posture = plan.final_cycle().posture;
    let error = plan.final_cycle().error;
    let travel = cost::travel(scene.start, &posture, scene.params).cost;
    let (max_error, max_travel) = partition.maxima;
    let score = match scene.avoidance.partition_by {
        Criterion::SpatialError => error,
        Criterion::TravelCost => travel,
        Criterion::TotalCost => {
            cost::total_cost(scene.params.w_d, error, max_error, travel, max_travel)
        }
    };
    Some(Candidate {
        side,
        hit: collider.hit(&scene.segments(&posture)),
        plan,
        score,
    })
}

/// The smallest error of a collision-free posture among `plan`'s cycles and its adopted one.
fn best_free_error(scene: &Scene, collider: &Collider, plan: &TargetPlan) -> Option<f64> {
    plan.history
        .iter()
        .chain([plan.final_cycle()])
        .filter(|c| scene.free(collider, &c.posture))
        .map(|c| c.error)
        .min_by(f64::total_cmp)
}

/// The collision-free target posture within A (docs/model.md §7): blended from collision-free
/// postures with feedforward correction and instance generation; if that blend collides or
/// misses A, blended per class of the JTO line of the obstacle it touches (or the nearest one),
/// each class refined on its own, the candidates competing on the chosen criterion. When no
/// stored posture touches any obstacle, the target posture is as without obstacles, and one
/// that misses A is adopted all the same (an obstacle no posture touches changes nothing).
async fn target_posture(
    scene: &Scene<'_>,
    collider: &Collider,
    hits: &[Option<Hit>],
    with_weights: bool,
    avoidance: &mut Avoidance,
    work: &Work,
) -> Result<(TargetPlan, Option<Vec<f64>>), TargetFailure> {
    let mut planner = free_planner(scene, hits, work).await;
    let free = |p: &Posture| scene.free(collider, p);
    let first = planner
        .plan_accepting(scene.target, scene.correction, Start::Accepted, free, work)
        .await;
    let Some(first) = first else {
        return Err(Box::new((Insoluble::NoCollisionFreePosture, None, None)));
    };
    let segments = scene.segments(&first.final_cycle().posture);
    let first_hit = collider.hit(&segments);
    let untouched = hits.iter().all(Option::is_none);
    if first_hit.is_none() && (first.status == Status::Reached || untouched) {
        let weights = with_weights.then(|| planner.weights_of(&first));
        return Ok((first, weights));
    }
    let obstacle = first_hit.map_or_else(
        || {
            let (_, nearest) = collider
                .clearance(&segments, f64::INFINITY)
                .expect("there are obstacles");
            nearest.obstacle
        },
        |hit| hit.obstacle,
    );
    let partition = Partition::new(scene, &planner, obstacle, work).await;
    let mut best: Option<(TargetPlan, Option<Vec<f64>>, f64, bool)> = None;
    for side in [Side::Above, Side::Below] {
        let planning = (&mut planner, &partition);
        let candidate = class_candidate(scene, collider, hits, planning, side, work).await;
        let Some(candidate) = candidate else {
            continue;
        };
        let within = candidate.plan.status == Status::Reached;
        let better = candidate.hit.is_none()
            && best
                .as_ref()
                .is_none_or(|(_, _, s, w)| (within, -candidate.score) > (*w, -*s));
        if better {
            let weights = with_weights.then(|| planner.weights_of(&candidate.plan));
            best = Some((candidate.plan.clone(), weights, candidate.score, within));
        }
        avoidance.candidates.push(candidate);
    }
    if let Some((plan, weights, _, true)) = best {
        return Ok((plan, weights));
    }
    // Nothing within A: the most accurate collision-free posture found is what the verdict
    // quotes.
    let tried = [first].into_iter().chain(best.map(|(plan, ..)| plan));
    let closest = tried
        .filter_map(|plan| best_free_error(scene, collider, &plan).map(|error| (error, plan)))
        .min_by(|a, b| a.0.total_cmp(&b.0));
    match closest {
        Some((error, plan)) => Err(Box::new((
            Insoluble::NotWithinTolerance { error },
            Some(plan),
            None,
        ))),
        None => Err(Box::new((
            Insoluble::TargetPostureCollides,
            avoidance.candidates.first().map(|c| c.plan.clone()),
            None,
        ))),
    }
}

/// The via posture for the via point `via` (eq. 20): collision-free postures scored on their
/// error to the via point and the mean travel cost `from` → Pi → the stage's target posture,
/// with feedforward correction and instance generation toward the via point; if the blend
/// collides, the avoidance side's class alone; `None` if that too collides. The stage keeps
/// what does not change from one via point to the next (the planner's preparation, the
/// postures' classes).
async fn via_posture(
    scene: &Scene<'_>,
    collider: &Collider,
    hits: &[Option<Hit>],
    (from, via): (&Posture, DVec2),
    stage: &ViaStage,
    work: &Work,
) -> Option<(Posture, PlanSummary)> {
    let (body, knowledge, contact, params) =
        (scene.body, scene.knowledge, scene.contact, scene.params);
    let mut planner = match stage.prepared.get() {
        Some(prepared) => {
            Planner::from_prepared(body, knowledge, contact, params, prepared.clone())
        }
        None => {
            let travel = if scene.avoidance.anticipation {
                Travel::Via(from, &stage.goal)
            } else {
                Travel::From(from)
            };
            let planner = Planner::prepare(body, knowledge, travel, (contact, params), work).await;
            let _ = stage.prepared.set(planner.prepared());
            planner
        }
    };
    planner.select(|i| hits[i].is_none());
    let free = |p: &Posture| scene.free(collider, p);
    let plan = planner
        .plan_accepting(via, scene.correction, Start::Accepted, free, work)
        .await?;
    if free(&plan.final_cycle().posture) {
        return Some((plan.final_cycle().posture, plan.summary()));
    }
    if stage.classes.get().is_none() {
        let _ = stage.classes.set(scene.classes(&stage.jto, work).await);
    }
    let sides = stage.classes.get().expect("the classes were just found");
    planner.select(|i| hits[i].is_none() && sides[i] == stage.around);
    let in_class = |p: &Posture| free(p) && scene.side_of(&stage.jto, p) == stage.around;
    let plan = planner
        .plan_accepting(via, scene.correction, Start::Closest, in_class, work)
        .await?;
    let posture = plan.final_cycle().posture;
    free(&posture).then(|| (posture, plan.summary()))
}
