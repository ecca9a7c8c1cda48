//! A reaching task, validated, and its outcome: the target posture planned with feedforward
//! correction (eq. 3–12) and the movement that carries it out (MODEL.md §5).

use glam::DVec2;

use super::body::ContactPoint;
use super::cost::{self, CostParams};
use super::movement::{MotorPlan, Trajectory};
use super::planning::{Correction, Planner, TargetPlan};
use super::{Body, InputError, KnowledgeBase, Posture};

/// The farthest a target may lie from the hip (cm): far beyond any reach, but finite.
pub const MAX_TARGET_DISTANCE: f64 = 100_000.0;

/// How the corrections of eq. 12 show in the movement (MODEL.md §4).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Mode {
    /// All cycles are planned mentally; the body moves only to the final target posture.
    #[default]
    Covert,
    /// The body moves through each cycle's target posture in turn.
    Overt,
}

/// Everything one reach needs. Checked by [`Task::validate`], which [`Task::plan`] calls.
#[derive(Clone, Debug, PartialEq)]
pub struct Task {
    pub body: Body,
    pub start: Posture,
    pub target: DVec2,
    pub contact: ContactPoint,
    pub knowledge: KnowledgeBase,
    pub params: CostParams,
    pub correction: Correction,
    pub mode: Mode,
}

/// What a reach came to.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    pub plan: TargetPlan,
    /// The movement time (ms): the common time T* of the move to the target posture (eq. 7),
    /// or the external one; in overt mode, the sum over the successive moves.
    pub movement_time: f64,
    pub trajectory: Trajectory,
    /// Every stored posture's weight in the adopted cycle, when asked for.
    pub weights: Option<Vec<f64>>,
}

impl Task {
    /// Checks the parts against each other: the start within the joint ranges, the contact
    /// point on the body, the knowledge base within the ranges, finite parameters.
    pub fn validate(&self) -> Result<(), InputError> {
        let body = &self.body;
        body.check_posture(&self.start, "start")?;
        body.check_contact(&self.contact)?;
        let t = self.target;
        if !(t.is_finite() && t.distance(body.hip()) <= MAX_TARGET_DISTANCE) {
            return Err(InputError::new(
                "target",
                format!(
                    "the target must be two finite numbers of cm within {MAX_TARGET_DISTANCE} cm \
                     of the hip, got [{}, {}]",
                    t.x, t.y
                ),
            ));
        }
        for (i, posture) in self.knowledge.postures().iter().enumerate() {
            body.check_posture(posture, &format!("knowledge.postures[{i}]"))?;
        }
        self.params.validate()?;
        self.correction.validate()
    }

    /// Plans the target posture and the movement to it; with `with_weights`, also returns every
    /// stored posture's weight in the adopted cycle.
    pub fn plan(&self, with_weights: bool) -> Result<Outcome, InputError> {
        self.validate()?;
        let mut planner = Planner::new(
            &self.body,
            &self.knowledge,
            &self.start,
            self.contact,
            &self.params,
        );
        let plan = planner.plan_unobstructed(self.target, &self.correction);
        let weights = with_weights.then(|| planner.weights());
        let stops: Vec<Posture> = match self.mode {
            Mode::Covert => vec![plan.final_cycle().posture],
            Mode::Overt => plan.history.iter().map(|c| c.posture).collect(),
        };
        let plans = self.successive_moves(&stops);
        let movement_time = plans.last().map_or(0.0, MotorPlan::end_ms);
        let trajectory = Trajectory::sum_of(&self.body, &self.contact, &self.start, &plans);
        Ok(Outcome {
            plan,
            movement_time,
            trajectory,
            weights,
        })
    }

    /// Motor plans through `stops` one after the other, each taking its own movement time.
    fn successive_moves(&self, stops: &[Posture]) -> Vec<MotorPlan> {
        let mut from = self.start;
        let mut at = 0.0;
        stops
            .iter()
            .map(|to| {
                let duration = self
                    .params
                    .movement_time
                    .unwrap_or_else(|| cost::travel(&from, to, &self.params).preferred_time);
                let plan = MotorPlan::between(&from, to, at, duration);
                from = *to;
                at += duration;
                plan
            })
            .collect()
    }
}
