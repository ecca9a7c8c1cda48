//! Posture planning with feedforward correction (thesis eq. 3–12, MODEL.md §3–4).
//!
//! A [`Planner`] holds what does not change while one task is planned: where each stored
//! posture puts the contact point, and the travel cost of moving to it from the start posture.
//! Each correction cycle then only measures spatial errors and blends, in buffers allocated
//! once per task.

use glam::DVec2;

use super::blend::{self, Blend};
use super::body::ContactPoint;
use super::cost::{self, CostParams};
use super::{Body, InputError, KnowledgeBase, Posture};

/// Default acceptable distance A (cm): the thesis's 3 px ≈ 0.45 in (MODEL.md §4).
pub const DEFAULT_ACCEPTABLE_DISTANCE: f64 = 1.14;
/// Default gain β of eq. 12.
pub const DEFAULT_BETA: f64 = 0.5;
/// Default largest number of target postures computed for one target.
pub const DEFAULT_MAX_CYCLES: u32 = 20;
/// The most correction cycles accepted.
pub const MAX_CYCLES: u32 = 1000;

/// The settings of feedforward correction (eq. 12).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Correction {
    /// Acceptable distance A (cm): a target posture whose contact point is within A of the
    /// target is adopted.
    pub acceptable_distance: f64,
    /// Gain β ≥ 0 of eq. 12.
    pub beta: f64,
    /// The most target postures computed; 1 means no correction.
    pub max_cycles: u32,
}

impl Default for Correction {
    fn default() -> Self {
        Self {
            acceptable_distance: DEFAULT_ACCEPTABLE_DISTANCE,
            beta: DEFAULT_BETA,
            max_cycles: DEFAULT_MAX_CYCLES,
        }
    }
}

impl Correction {
    /// Checks every field against its allowed range.
    pub fn validate(&self) -> Result<(), InputError> {
        let a = self.acceptable_distance;
        if !(a.is_finite() && a >= 0.0) {
            return Err(InputError::new(
                "params.acceptable_distance",
                format!("the acceptable distance must be a number of cm ≥ 0, got {a}"),
            ));
        }
        if !(self.beta.is_finite() && (0.0..=10.0).contains(&self.beta)) {
            return Err(InputError::new(
                "params.beta",
                format!(
                    "the gain β must be a number from 0 to 10, got {}",
                    self.beta
                ),
            ));
        }
        if !(1..=MAX_CYCLES).contains(&self.max_cycles) {
            return Err(InputError::new(
                "params.max_cycles",
                format!(
                    "the number of cycles must be from 1 to {MAX_CYCLES}, got {}",
                    self.max_cycles
                ),
            ));
        }
        Ok(())
    }
}

/// Whether the target posture brought the contact point within the acceptable distance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Within A of the target.
    Reached,
    /// Not within A after `max_cycles` target postures (MODEL.md §4: eq. 12 as written does
    /// not always converge).
    NotWithinTolerance,
}

/// One correction cycle: the target posture computed for a virtual target.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cycle {
    /// The point aimed at: the target plus the correction bias B (eq. 12).
    pub virtual_target: DVec2,
    /// The target posture P̄ blended for it (eq. 11).
    pub posture: Posture,
    /// Where P̄ puts the contact point.
    pub contact: DVec2,
    /// Its distance from the real target (cm).
    pub error: f64,
    /// σ of eq. 9 in this cycle.
    pub sigma: f64,
}

/// The outcome of planning a target posture for one target.
#[derive(Clone, Debug, PartialEq)]
pub struct TargetPlan {
    pub status: Status,
    /// Every cycle in order; the last one's posture is the adopted target posture.
    pub history: Vec<Cycle>,
}

impl TargetPlan {
    /// The adopted target posture: the last cycle's.
    pub fn final_cycle(&self) -> &Cycle {
        self.history.last().expect("a plan has at least one cycle")
    }

    /// The number of target postures computed, the model's index of planning time.
    pub fn cycles(&self) -> u32 {
        self.history.len() as u32
    }
}

/// Plans target postures for one body, knowledge base, start posture and contact point.
pub struct Planner<'a> {
    body: &'a Body,
    knowledge: &'a KnowledgeBase,
    contact: ContactPoint,
    w_d: f64,
    locations: Vec<DVec2>,
    /// The travel term of eq. 8, wv V/MaxV, the same in every cycle.
    travel_term: Vec<f64>,
    costs: Vec<f64>,
    gaussian: Vec<f64>,
}

impl<'a> Planner<'a> {
    /// Evaluates every stored posture's contact location and travel cost from `start`
    /// (eq. 4–7). The inputs must have been validated.
    pub fn new(
        body: &'a Body,
        knowledge: &'a KnowledgeBase,
        start: &Posture,
        contact: ContactPoint,
        params: &CostParams,
    ) -> Self {
        let postures = knowledge.postures();
        let locations = knowledge
            .rotations()
            .iter()
            .map(|r| body.contact_location(&body.joints_from(r), &contact))
            .collect();
        let travel: Vec<f64> = postures
            .iter()
            .map(|p| cost::travel(start, p, params).cost)
            .collect();
        let max_travel = travel.iter().copied().fold(0.0, f64::max);
        let travel_term = travel
            .iter()
            .map(|&v| params.w_v() * cost::normalised(v, max_travel))
            .collect();
        Self {
            body,
            knowledge,
            contact,
            w_d: params.w_d,
            locations,
            travel_term,
            costs: vec![0.0; postures.len()],
            gaussian: vec![0.0; postures.len()],
        }
    }

    /// The blended posture for the point `aim` (eq. 3, 8–11).
    pub fn blend(&mut self, aim: DVec2) -> Blend {
        let mut max_error = 0.0_f64;
        for (c, location) in self.costs.iter_mut().zip(&self.locations) {
            *c = location.distance(aim);
            max_error = max_error.max(*c);
        }
        for (c, &v) in self.costs.iter_mut().zip(&self.travel_term) {
            *c = self.w_d * cost::normalised(*c, max_error) + v;
        }
        blend::blend(self.knowledge.postures(), &self.costs, &mut self.gaussian)
            .expect("every stored posture takes part, and there is at least one")
    }

    /// Plans the target posture for `target` with feedforward correction (eq. 12): while the
    /// contact point misses by more than A, aim at the virtual target T + B, where
    /// B(c) = B(c−1) + β (T − CP(c)), up to `max_cycles` target postures in all.
    pub fn plan(&mut self, target: DVec2, correction: &Correction) -> TargetPlan {
        let mut bias = DVec2::ZERO;
        let mut history = Vec::with_capacity(correction.max_cycles as usize);
        loop {
            let aim = target + bias;
            let blend = self.blend(aim);
            let contact = self.body.contact(&blend.posture, &self.contact);
            let error = contact.distance(target);
            history.push(Cycle {
                virtual_target: aim,
                posture: blend.posture,
                contact,
                error,
                sigma: blend.sigma,
            });
            if error <= correction.acceptable_distance {
                return TargetPlan {
                    status: Status::Reached,
                    history,
                };
            }
            if history.len() as u32 >= correction.max_cycles {
                return TargetPlan {
                    status: Status::NotWithinTolerance,
                    history,
                };
            }
            bias += correction.beta * (target - contact);
        }
    }

    /// Every stored posture's weight g(Pi) (eq. 10) in the last blend.
    pub fn weights(&self) -> Vec<f64> {
        blend::normalise(&self.gaussian)
    }
}
