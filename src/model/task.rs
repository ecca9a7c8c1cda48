//! A reaching task, validated, and its outcome: the target posture planned with feedforward
//! correction (eq. 3–12) and the movement that carries it out (docs/model.md §5), around obstacles
//! when there are any (docs/model.md §7).

use std::sync::Arc;

use glam::DVec2;
use serde::{Deserialize, Serialize};

use super::avoidance::{self, Avoidance, AvoidanceParams, Insoluble, Scene};
use super::body::ContactPoint;
use super::body::Joints;
use super::bounds;
use super::cost::{self, CostParams};
use super::job::{self, Work};
use super::movement::{MotorPlan, Trajectory};
use super::obstacle::{self, Obstacle};
use super::partition::{self, JtoLine, Side};
use super::planning::{Correction, Planner, Start, Status, TargetPlan, Travel};
use super::{Body, InputError, KnowledgeBase, Posture};

/// The farthest a target may lie from the hip (cm): far beyond any reach, but finite.
pub const MAX_TARGET_DISTANCE: f64 = 100_000.0;

/// How the corrections of eq. 12 show in the movement (docs/model.md §4); `"covert"` or `"overt"` in
/// a scenario file.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// All cycles are planned mentally; the body moves only to the final target posture.
    #[default]
    Covert,
    /// The body moves through each cycle's target posture in turn. Among obstacles the
    /// intermediate postures could collide, so there the movement is the avoidance movement
    /// to the final posture, as in covert mode.
    Overt,
}

/// Everything one reach needs. Checked by [`Task::validate`], which [`Task::plan`] calls.
#[derive(Clone, Debug, PartialEq)]
pub struct Task {
    pub body: Body,
    pub start: Posture,
    pub target: DVec2,
    pub contact: ContactPoint,
    /// Shared, so that tasks that differ only in their target or obstacles need not copy it.
    pub knowledge: Arc<KnowledgeBase>,
    pub params: CostParams,
    pub correction: Correction,
    pub mode: Mode,
    pub obstacles: Vec<Obstacle>,
    pub avoidance: AvoidanceParams,
}

/// How a reach ended.
#[derive(Clone, Debug, PartialEq)]
pub enum ReachStatus {
    /// The contact point ends within A of the target, touching no obstacle on the way.
    Reached,
    /// A was not met by eq. 12 and the refinement (docs/model.md §4), with no obstacles or
    /// with obstacles that no stored posture touches, which leave the target posture as it
    /// would be without them (docs/model.md §7); the body still moves to it.
    NotWithinTolerance,
    /// Among obstacles, no collision-free reach within A exists (Fig. 20); nothing moves.
    Insoluble(Insoluble),
}

/// What a reach came to.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    pub status: ReachStatus,
    /// The target posture's planning; `None` only when every stored posture collides.
    pub plan: Option<TargetPlan>,
    /// The movement time (ms): the common time T* of the move to the target posture (eq. 7),
    /// or the external one; in overt mode, the sum over the successive moves.
    pub movement_time: f64,
    /// The motor plans summed into the movement (docs/model.md §5, Fig. 13).
    pub plans: Vec<MotorPlan>,
    pub trajectory: Trajectory,
    /// Every stored posture's weight in the adopted cycle, when asked for.
    pub weights: Option<Vec<f64>>,
    /// What the obstacle-avoidance search did, when there are obstacles.
    pub avoidance: Option<Avoidance>,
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
        body.check_postures(self.knowledge.postures(), "knowledge.postures")?;
        self.params.validate()?;
        self.correction.validate()?;
        obstacle::validate_all(&self.obstacles)?;
        self.avoidance.validate()?;
        bounds::check(
            self.knowledge.len(),
            self.correction.max_cycles,
            self.obstacles.len(),
            &self.avoidance,
        )
    }

    pub(crate) fn scene(&self) -> Scene<'_> {
        Scene {
            body: &self.body,
            start: &self.start,
            target: self.target,
            contact: self.contact,
            knowledge: &self.knowledge,
            params: &self.params,
            correction: &self.correction,
            obstacles: &self.obstacles,
            avoidance: &self.avoidance,
        }
    }

    /// The class, above or below `jto`, of a posture with these joints (Fig. 9, docs/model.md
    /// §7), as the search partitions the knowledge base: by the shoulder's side, flipped by
    /// each arm segment (and tool) that crosses the line.
    pub fn class_of(&self, jto: &JtoLine, joints: &Joints) -> Side {
        self.scene().side_of_joints(jto, joints)
    }

    /// The first obstacle a limb of the figure at `posture` touches, and the limb, as the search
    /// checks postures (the limbs `avoidance.limb_thickness` thick): Fig. 20's TP, planned
    /// without the obstacle, drawn and named with its forearm through it.
    pub fn hit(&self, posture: &Posture) -> Option<obstacle::Hit> {
        self.scene().hit(posture)
    }

    /// The JTO line of obstacle `index` as the search draws it (Fig. 9): from the hip to the
    /// centre of the obstacle's part within the body's reach.
    pub fn jto(&self, index: usize) -> Option<JtoLine> {
        (index < self.obstacles.len()).then(|| self.scene().jto(index))
    }

    /// The part of obstacle `index` within the body's reach, as the search cuts it for its JTO
    /// line and beams (docs/model.md §7), when the obstacle reaches beyond.
    pub fn within_reach(&self, index: usize) -> Option<Vec<DVec2>> {
        let obstacle = self.obstacles.get(index)?;
        partition::outline_within_reach(obstacle, self.body.hip(), self.scene().reach())
    }

    /// Plans the target posture and the movement to it, around any obstacles; with
    /// `with_weights`, also returns every stored posture's weight in the adopted cycle. A start
    /// posture that touches an obstacle is an error naming the obstacle and the segment.
    pub fn plan(&self, with_weights: bool) -> Result<Outcome, InputError> {
        self.validate_for_plan()?;
        Ok(job::at_once(self.planned(with_weights, &Work::unlimited())))
    }

    /// What [`Task::plan`] checks before it plans: [`Task::validate`], and among obstacles a
    /// start posture that touches none.
    pub fn validate_for_plan(&self) -> Result<(), InputError> {
        self.validate()?;
        if self.obstacles.is_empty() {
            Ok(())
        } else {
            self.scene().check_start()
        }
    }

    /// [`Task::plan`] for a task [`Task::validate_for_plan`] passed, counting its work on
    /// `work`, so that it can be carried out a step at a time (see [`job::PlanJob`]).
    pub async fn planned(&self, with_weights: bool, work: &Work) -> Outcome {
        if !self.obstacles.is_empty() {
            let solution = avoidance::solve(&self.scene(), with_weights, work).await;
            return self.solved(solution);
        }
        let travel = Travel::From(&self.start);
        let costs = (self.contact, &self.params);
        let mut planner = Planner::prepare(&self.body, &self.knowledge, travel, costs, work).await;
        let plan = planner
            .plan_accepting(
                self.target,
                &self.correction,
                Start::Accepted,
                |_| true,
                work,
            )
            .await
            .expect("a knowledge base holds at least one posture");
        let weights = with_weights.then(|| planner.weights_of(&plan));
        let stops: Vec<Posture> = match self.mode {
            Mode::Covert => vec![plan.final_cycle().posture],
            Mode::Overt => overt_stops(&plan),
        };
        let status = match plan.status {
            Status::Reached => ReachStatus::Reached,
            Status::NotWithinTolerance => ReachStatus::NotWithinTolerance,
        };
        self.outcome(
            status,
            Some(plan),
            weights,
            self.successive_moves(&stops),
            None,
        )
    }

    fn solved(&self, solution: avoidance::Solution) -> Outcome {
        let within = solution
            .plan
            .as_ref()
            .is_some_and(|p| p.status == Status::Reached);
        let status = match solution.result {
            Ok(()) if within => ReachStatus::Reached,
            // Only when no stored posture touches an obstacle (docs/model.md §7).
            Ok(()) => ReachStatus::NotWithinTolerance,
            Err(insoluble) => ReachStatus::Insoluble(insoluble),
        };
        let avoidance = Some(solution.avoidance);
        self.outcome(
            status,
            solution.plan,
            solution.weights,
            solution.plans,
            avoidance,
        )
    }

    fn outcome(
        &self,
        status: ReachStatus,
        plan: Option<TargetPlan>,
        weights: Option<Vec<f64>>,
        plans: Vec<MotorPlan>,
        avoidance: Option<Avoidance>,
    ) -> Outcome {
        Outcome {
            status,
            plan,
            movement_time: plans.iter().map(MotorPlan::end_ms).fold(0.0, f64::max),
            trajectory: Trajectory::sum_of(&self.body, &self.contact, &self.start, &plans),
            plans,
            weights,
            avoidance,
        }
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

/// The postures overt correction moves through: every cycle's, then the one instance
/// generation found, if it found one.
fn overt_stops(plan: &TargetPlan) -> Vec<Posture> {
    let mut stops: Vec<Posture> = plan.history.iter().map(|c| c.posture).collect();
    if plan.refinement.as_ref().is_some_and(|r| !r.kept.is_empty()) {
        stops.push(plan.final_cycle().posture);
    }
    stops
}
