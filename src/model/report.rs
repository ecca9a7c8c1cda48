//! The results as plain, serialisable data: what `reach plan` prints and the page exports.
//! Angles in degrees, positions in cm, times in ms, speeds in cm/s and degrees/s.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use super::avoidance::{Attempt, Avoidance, Candidate, Collision, SideSwitch, Stage, ViaStep};
use super::body::ContactPoint;
use super::check::{Check, Closest, Verdict};
use super::learning::{LearningRow, PosturesRow};
use super::movement::Trajectory;
use super::obstacle::Hit;
use super::planning::{Cycle, PlanSummary, TargetPlan};
use super::task::{Outcome, ReachStatus, Task};
use super::via::ViaMethod;
use super::{Body, InputError, KnowledgeBase};

/// The outcome of `reach plan`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlanReport {
    /// `reached`; `not_within_tolerance` when, with no obstacles, A was not met in
    /// `max_cycles` cycles; `insoluble` when obstacles leave no collision-free reach.
    pub status: String,
    /// Why an insoluble task is insoluble.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<ReasonReport>,
    pub target: [f64; 2],
    /// The adopted target posture P̄ (eq. 11 after eq. 12); null if every stored posture
    /// touches an obstacle.
    pub target_posture: Option<[f64; 3]>,
    /// Where the target posture puts the contact point.
    pub contact: Option<[f64; 2]>,
    /// Its distance from the target.
    pub spatial_error: Option<f64>,
    /// Target postures computed (the model's index of planning time).
    pub cycles: u32,
    pub acceptable_distance: f64,
    /// The movement's duration (ms); 0 when nothing moves.
    pub movement_time: f64,
    pub history: Vec<CycleReport>,
    pub trajectory: TrajectoryReport,
    /// Every stored posture's weight g (eq. 10) in the adopted cycle, with `--weights`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weights: Option<Vec<f64>>,
    /// What the obstacle-avoidance search did, when there are obstacles.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub avoidance: Option<AvoidanceReport>,
    /// Every via point, clearance and delay tried, in order, when there are obstacles.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub attempts: Option<Vec<AttemptReport>>,
    /// The ground-truth check beside the model (docs/model.md §7), with `--check`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub check: Option<CheckReport>,
    /// How the adopted target posture was planned: eq. 12 and instance generation
    /// (docs/model.md §4); null if every stored posture touches an obstacle.
    #[serde(default)]
    pub refinement: Option<RefinementReport>,
}

/// One blend that must meet A, in numbers: eq. 12's cycles and its most accurate one, what
/// instance generation did, and the error reached (docs/model.md §4).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RefinementReport {
    /// Eq. 12's cycles.
    pub cycles: u32,
    /// The most accurate cycle (0-based index into `history`) and its error (cm).
    pub best_cycle: usize,
    pub best_error: f64,
    /// Whether instance generation ran (not when eq. 12 met A, `params.refine` is `"none"`,
    /// or no cycle's posture passed the checks).
    pub refined: bool,
    /// Postures instance generation generated and kept (0 when it did not run).
    pub generated: u32,
    pub kept: u32,
    /// The adopted posture's error (cm).
    pub error: f64,
    /// The same in a line, e.g. "eq. 12: 20 cycles, best 3.9 cm · instance generation:
    /// 41 postures (5 kept) → 0.8 cm".
    pub summary: String,
    /// The postures instance generation kept, in order (the last is adopted).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub kept_postures: Vec<[f64; 3]>,
}

impl From<&PlanSummary> for RefinementReport {
    fn from(s: &PlanSummary) -> Self {
        Self {
            cycles: s.cycles,
            best_cycle: s.best_cycle,
            best_error: s.best_error,
            refined: s.generated.is_some(),
            generated: s.generated.map_or(0, |(generated, _)| generated),
            kept: s.generated.map_or(0, |(_, kept)| kept),
            error: s.error,
            summary: s.text(),
            kept_postures: Vec::new(),
        }
    }
}

impl From<&TargetPlan> for RefinementReport {
    fn from(plan: &TargetPlan) -> Self {
        Self {
            kept_postures: plan
                .refinement
                .iter()
                .flat_map(|r| &r.kept)
                .map(|p| p.0)
                .collect(),
            ..Self::from(&plan.summary())
        }
    }
}

/// The other side's try after the search failed on the avoidance side (docs/model.md §7).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SideSwitchReport {
    pub obstacle: usize,
    /// The side whose delay and clearance search failed.
    pub from: String,
    /// The other side.
    pub to: String,
    /// Whether the other side's target posture was collision-free and within A and tried.
    pub taken: bool,
    /// When it was not taken: whether the search went on with the same target posture and
    /// the via points on the other side of the obstacle.
    #[serde(default)]
    pub around: bool,
    /// Whether the other side then gave a collision-free movement.
    pub won: bool,
    pub candidate: CandidateReport,
    /// Which side won and why.
    pub explanation: String,
}

impl From<&SideSwitch> for SideSwitchReport {
    fn from(s: &SideSwitch) -> Self {
        Self {
            obstacle: s.obstacle,
            from: s.from.name().to_owned(),
            to: s.candidate.side.name().to_owned(),
            taken: s.taken,
            around: s.around,
            won: s.won,
            candidate: CandidateReport::from(&s.candidate),
            explanation: s.explanation(),
        }
    }
}

/// The ground-truth check (docs/model.md §7) and the verdict it gives the model's outcome.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CheckReport {
    /// The closest collision-free posture to the target.
    pub closest: ClosestReport,
    /// Whether a collision-free posture comes within A.
    pub within_a: bool,
    /// Fig. 20's postures A (`above`) and B (`below`) the obstacle that the closest posture
    /// with obstacles ignored touches; null when that posture touches nothing.
    pub extremes: Option<ExtremesReport>,
    pub path: PathReport,
    /// The joint-space grid's cell (degrees), per joint.
    pub cell: [f64; 3],
    /// `reached`, `confirmed_no_posture`, `confirmed_no_path` or `missed`.
    pub verdict: String,
    /// The verdict as a sentence.
    pub sentence: String,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ClosestReport {
    pub posture: [f64; 3],
    pub contact: [f64; 2],
    /// Its distance from the target (cm).
    pub error: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExtremesReport {
    pub above: Option<ClosestReport>,
    pub below: Option<ClosestReport>,
}

/// A collision-free joint-space path from the start posture to a posture within A, straight
/// lines in joint space between its postures.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PathReport {
    pub exists: bool,
    /// Empty when none exists.
    pub postures: Vec<[f64; 3]>,
}

impl CheckReport {
    pub fn new(outcome: &Outcome, check: &Check) -> Self {
        let verdict = Verdict::new(&outcome.status, check);
        let path = check.path.as_deref().unwrap_or_default();
        Self {
            closest: ClosestReport::from(&check.closest),
            within_a: check.within_a,
            extremes: check.extremes.map(|e| ExtremesReport {
                above: e.above.as_ref().map(ClosestReport::from),
                below: e.below.as_ref().map(ClosestReport::from),
            }),
            path: PathReport {
                exists: check.path.is_some(),
                postures: path.iter().map(|p| p.0).collect(),
            },
            cell: check.cell,
            verdict: verdict.code().to_owned(),
            sentence: verdict.sentence(),
        }
    }
}

impl From<&Closest> for ClosestReport {
    fn from(c: &Closest) -> Self {
        Self {
            posture: c.posture.0,
            contact: c.contact.to_array(),
            error: c.error,
        }
    }
}

/// Why a task is insoluble.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReasonReport {
    /// `no_collision_free_posture`, `target_posture_collides`,
    /// `target_posture_not_within_tolerance` or `no_collision_free_movement`.
    pub code: String,
    /// `target_posture` or `movement`.
    pub failed_step: String,
    pub explanation: String,
}

/// One feedforward-correction cycle (eq. 12).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CycleReport {
    pub virtual_target: [f64; 2],
    pub posture: [f64; 3],
    pub contact: [f64; 2],
    pub error: f64,
    pub sigma: f64,
}

/// A sampled movement, one array per quantity, all of the same length.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrajectoryReport {
    pub t_ms: Vec<f64>,
    pub postures: Vec<[f64; 3]>,
    /// Hip, shoulder, elbow and fingertip at each sample.
    pub joints: Vec<[[f64; 2]; 4]>,
    /// The contact point at each sample.
    pub contact: Vec<[f64; 2]>,
    /// The contact point's speed (cm/s).
    pub contact_speed: Vec<f64>,
    /// Joint angular velocities (degrees/s).
    pub joint_velocity: Vec<[f64; 3]>,
}

/// The obstacle-avoidance search (docs/model.md §7).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AvoidanceReport {
    /// Where the reach was settled: `straight` (no via point needed), `delay` (a via point at
    /// the first clearance, Fig. 14) or `clearance` (a larger clearance, Fig. 15); null if
    /// insoluble.
    pub stage: Option<String>,
    /// The avoidance side (`above` or `below`) for the obstacle of the first via point, or
    /// for the first obstacle when none was needed; null if there is no target posture.
    pub side: Option<String>,
    /// For each obstacle: its JTO line and the target posture's side of it.
    pub sides: Vec<SideReport>,
    /// The class-wise target postures, when the first blend collided (Fig. 9).
    pub candidates: Vec<CandidateReport>,
    /// The straight joint-space move to the target posture and its first contact (Fig. 10).
    pub straight: Option<StraightReport>,
    /// The via points of the final movement, in order.
    pub via_points: Vec<ViaReport>,
    /// The delay and clearance of the last via point; null without one.
    pub delay: Option<f64>,
    pub clearance: Option<f64>,
    /// The other side's try, when the search on the avoidance side failed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub side_switch: Option<SideSwitchReport>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SideReport {
    pub obstacle: usize,
    pub side: String,
    /// The JTO line from the hip to the obstacle's centre (within reach).
    pub jto: [[f64; 2]; 2],
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CandidateReport {
    pub side: String,
    pub posture: [f64; 3],
    pub contact: [f64; 2],
    pub error: f64,
    pub cycles: u32,
    /// The obstacle the candidate touches, if any.
    pub collision: Option<HitReport>,
    /// Its score on `avoidance.partition_by` (lower is better).
    pub score: f64,
    /// How it was planned: eq. 12 and instance generation within the class.
    #[serde(default)]
    pub refinement: Option<RefinementReport>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StraightReport {
    pub collision: Option<CollisionReport>,
    pub trajectory: TrajectoryReport,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ViaReport {
    /// The obstacle this via point goes around.
    pub obstacle: usize,
    /// The side of the obstacle's JTO line the via point lies on (`above` or `below`): the
    /// avoidance side, or the other when every via point there failed.
    #[serde(default)]
    pub around: String,
    pub point: [f64; 2],
    /// `beams` (Fig. 11) or `extreme_point` (the fallback).
    pub method: String,
    /// Why the fallback was used (`parallel_beams`, `start_hand_too_close`,
    /// `target_hand_too_close`); null for beams.
    #[serde(default)]
    pub fallback: Option<String>,
    /// Where the beams touch the obstacle, from the start and from the target hand.
    pub touching: Option<[[f64; 2]; 2]>,
    /// Where the beams meet.
    pub intersection: Option<[f64; 2]>,
    /// The via-point line's direction, away from the obstacle.
    pub direction: [f64; 2],
    pub clearance: f64,
    pub delay: f64,
    pub posture: [f64; 3],
    /// How the via posture was planned toward the via point.
    #[serde(default)]
    pub refinement: Option<RefinementReport>,
}

/// One via point, clearance and delay tried.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AttemptReport {
    pub serves: usize,
    pub clearance: f64,
    pub via_point: [f64; 2],
    /// null when no via posture missed every obstacle.
    pub via_posture: Option<[f64; 3]>,
    pub delay: Option<f64>,
    /// The first contact; null for the collision-free attempt.
    pub collision: Option<CollisionReport>,
    /// The contact point's path, at most 64 points spread over the movement (for drawing).
    pub path: Vec<[f64; 2]>,
    /// The full movement, only for the attempt asked for (`reach plan --attempt N`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trajectory: Option<TrajectoryReport>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CollisionReport {
    /// The sample at or just before the contact.
    pub sample: usize,
    pub t_ms: f64,
    pub segment: String,
    pub obstacle: usize,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HitReport {
    pub segment: String,
    pub obstacle: usize,
}

impl PlanReport {
    pub fn new(task: &Task, outcome: &Outcome) -> Self {
        let last = outcome.plan.as_ref().map(TargetPlan::final_cycle);
        let (status, reason) = match &outcome.status {
            ReachStatus::Reached => ("reached", None),
            ReachStatus::NotWithinTolerance => ("not_within_tolerance", None),
            ReachStatus::Insoluble(why) => (
                "insoluble",
                Some(ReasonReport {
                    code: why.code().to_owned(),
                    failed_step: why.failed_step().to_owned(),
                    explanation: why.explanation(),
                }),
            ),
        };
        Self {
            status: status.to_owned(),
            reason,
            target: task.target.to_array(),
            target_posture: last.map(|c| c.posture.0),
            contact: last.map(|c| c.contact.to_array()),
            spatial_error: last.map(|c| c.error),
            cycles: outcome.plan.as_ref().map_or(0, TargetPlan::cycles),
            acceptable_distance: task.correction.acceptable_distance,
            movement_time: outcome.movement_time,
            history: outcome
                .plan
                .iter()
                .flat_map(|p| &p.history)
                .map(CycleReport::from)
                .collect(),
            trajectory: TrajectoryReport::from(&outcome.trajectory),
            weights: outcome.weights.clone(),
            avoidance: outcome.avoidance.as_ref().map(AvoidanceReport::from),
            attempts: outcome
                .avoidance
                .as_ref()
                .map(|a| a.attempts.iter().map(AttemptReport::from).collect()),
            check: None,
            refinement: outcome.plan.as_ref().map(RefinementReport::from),
        }
    }

    /// Adds attempt `index`'s full movement, rebuilt from its motor plans; the error says
    /// how many attempts there are.
    pub fn with_attempt_trajectory(
        mut self,
        task: &Task,
        outcome: &Outcome,
        index: usize,
    ) -> Result<Self, InputError> {
        let tried = outcome
            .avoidance
            .as_ref()
            .map_or(&[][..], |a| &a.attempts[..]);
        let (Some(attempt), Some(report)) = (
            tried.get(index),
            self.attempts.as_mut().and_then(|a| a.get_mut(index)),
        ) else {
            return Err(InputError::new(
                "attempt",
                format!(
                    "there are {} attempts (numbered from 0), got {index}",
                    tried.len()
                ),
            ));
        };
        let trajectory = Trajectory::sum_of(&task.body, &task.contact, &task.start, &attempt.plans);
        report.trajectory = Some(TrajectoryReport::from(&trajectory));
        Ok(self)
    }

    /// The report as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a report always serialises")
    }
}

impl From<&Avoidance> for AvoidanceReport {
    fn from(a: &Avoidance) -> Self {
        let last = a.via_steps.last();
        let side = a
            .via_steps
            .first()
            .map(|s| s.side)
            .or_else(|| a.sides.first().map(|(_, side)| *side));
        Self {
            stage: a.stage.map(|s| {
                match s {
                    Stage::Straight => "straight",
                    Stage::Delay => "delay",
                    Stage::Clearance => "clearance",
                }
                .to_owned()
            }),
            side: side.map(|s| s.name().to_owned()),
            sides: a
                .sides
                .iter()
                .enumerate()
                .map(|(obstacle, (jto, side))| SideReport {
                    obstacle,
                    side: side.name().to_owned(),
                    jto: [jto.hip.to_array(), jto.center.to_array()],
                })
                .collect(),
            candidates: a.candidates.iter().map(CandidateReport::from).collect(),
            straight: a
                .straight
                .as_ref()
                .map(|(trajectory, collision)| StraightReport {
                    collision: collision.as_ref().map(CollisionReport::from),
                    trajectory: TrajectoryReport::from(trajectory),
                }),
            via_points: a.via_steps.iter().map(ViaReport::from).collect(),
            delay: last.map(|s| s.delay),
            clearance: last.map(|s| s.clearance),
            side_switch: a.side_switch.as_ref().map(SideSwitchReport::from),
        }
    }
}

impl From<&Candidate> for CandidateReport {
    fn from(c: &Candidate) -> Self {
        let last = c.plan.final_cycle();
        Self {
            side: c.side.name().to_owned(),
            posture: last.posture.0,
            contact: last.contact.to_array(),
            error: last.error,
            cycles: c.plan.cycles(),
            collision: c.hit.as_ref().map(HitReport::from),
            score: c.score,
            refinement: Some(RefinementReport::from(&c.plan)),
        }
    }
}

impl From<&ViaStep> for ViaReport {
    fn from(s: &ViaStep) -> Self {
        Self {
            obstacle: s.obstacle,
            around: s.around.name().to_owned(),
            point: s.via.point.to_array(),
            method: match s.via.method {
                ViaMethod::Beams => "beams",
                ViaMethod::ExtremePoint => "extreme_point",
                ViaMethod::NearEnd => "near_end",
            }
            .to_owned(),
            fallback: s.via.fallback.map(|f| f.code().to_owned()),
            touching: s.via.touching.map(|t| t.map(|p| p.to_array())),
            intersection: s.via.intersection.map(|p| p.to_array()),
            direction: s.via.direction.to_array(),
            clearance: s.clearance,
            delay: s.delay,
            posture: s.posture.0,
            refinement: Some(RefinementReport::from(&s.planning)),
        }
    }
}

impl From<&Attempt> for AttemptReport {
    fn from(a: &Attempt) -> Self {
        Self {
            serves: a.serves,
            clearance: a.clearance,
            via_point: a.via.point.to_array(),
            via_posture: a.via_posture.map(|p| p.0),
            delay: a.delay,
            collision: a.collision.as_ref().map(CollisionReport::from),
            path: a.path.iter().map(|p| p.to_array()).collect(),
            trajectory: None,
        }
    }
}

impl From<&Collision> for CollisionReport {
    fn from(c: &Collision) -> Self {
        Self {
            sample: c.sample,
            t_ms: c.t_ms,
            segment: c.hit.segment_name().to_owned(),
            obstacle: c.hit.obstacle,
        }
    }
}

impl From<&Hit> for HitReport {
    fn from(h: &Hit) -> Self {
        Self {
            segment: h.segment_name().to_owned(),
            obstacle: h.obstacle,
        }
    }
}

impl From<&Cycle> for CycleReport {
    fn from(c: &Cycle) -> Self {
        Self {
            virtual_target: c.virtual_target.to_array(),
            posture: c.posture.0,
            contact: c.contact.to_array(),
            error: c.error,
            sigma: c.sigma,
        }
    }
}

impl From<&Trajectory> for TrajectoryReport {
    fn from(t: &Trajectory) -> Self {
        let s = &t.samples;
        Self {
            t_ms: s.iter().map(|s| s.t_ms).collect(),
            postures: s.iter().map(|s| s.posture.0).collect(),
            joints: s.iter().map(|s| s.joints.0.map(|p| p.to_array())).collect(),
            contact: s.iter().map(|s| s.contact.to_array()).collect(),
            contact_speed: s.iter().map(|s| s.contact_velocity.length()).collect(),
            joint_velocity: s.iter().map(|s| s.joint_velocity).collect(),
        }
    }
}

/// The knowledge base as `reach kb` prints it: each stored posture and where it puts the
/// contact point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct KnowledgeReport {
    pub postures: Vec<[f64; 3]>,
    pub contact: Vec<[f64; 2]>,
}

impl KnowledgeReport {
    pub fn new(body: &Body, knowledge: &KnowledgeBase, contact: &ContactPoint) -> Self {
        let postures = knowledge.postures();
        Self {
            postures: postures.iter().map(|p| p.0).collect(),
            contact: postures
                .iter()
                .map(|p| body.contact(p, contact).to_array())
                .collect(),
        }
    }

    /// One line per stored posture: `index,hip,shoulder,elbow,x,y`, after a header.
    pub fn to_csv(&self) -> String {
        let mut csv = String::from("index,hip,shoulder,elbow,x,y\n");
        for (i, (p, c)) in self.postures.iter().zip(&self.contact).enumerate() {
            csv.push_str(&format!(
                "{i},{},{},{},{},{}\n",
                p[0], p[1], p[2], c[0], c[1]
            ));
        }
        csv
    }
}

/// Fig. 5's data as CSV: one line per knowledge-base size.
pub fn postures_csv(rows: &[PosturesRow]) -> String {
    let mut csv = String::from("count,mean_cycles,mean_first_error,not_within_tolerance,plans\n");
    for r in rows {
        csv += &format!(
            "{},{},{},{},{}\n",
            r.count, r.mean_cycles, r.mean_first_error, r.not_within_tolerance, r.plans
        );
    }
    csv
}

/// Fig. 6's measurements as CSV: one line per measurement.
pub fn learning_csv(rows: &[LearningRow]) -> String {
    let mut csv = String::from("presentation,share_near,first_error,replaced\n");
    for r in rows {
        csv += &format!(
            "{},{},{},{}\n",
            r.presentation, r.share_near, r.first_error, r.replaced
        );
    }
    csv
}

/// Fig. 6's scatter as CSV: the stored hand locations before and after practice.
pub fn locations_csv(before: &[DVec2], after: &[DVec2]) -> String {
    let mut csv = String::from("phase,x,y\n");
    for (phase, points) in [("before", before), ("after", after)] {
        for p in points {
            csv += &format!("{phase},{},{}\n", p.x, p.y);
        }
    }
    csv
}
