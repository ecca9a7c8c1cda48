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
                format!("the acceptable distance must be a number of cm ≥ 0, got {a:?}"),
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

/// What a planner computes for each stored posture before any target is known: where it puts
/// the contact point, and its travel cost.
#[derive(Clone, Debug, PartialEq)]
pub struct Prepared {
    locations: Vec<DVec2>,
    travel: Vec<f64>,
}

/// Plans target postures for one body, knowledge base, start posture and contact point.
///
/// Every stored posture takes part unless [`Planner::select`] leaves it out: colliding
/// postures ("excluded from the weighted sum", total cost 1.0 and weight 0) and, when the work
/// space is partitioned, the other class. The normalisers MaxD and MaxV and σ are then taken
/// over the postures that take part (MODEL.md §7).
pub struct Planner<'a> {
    body: &'a Body,
    knowledge: &'a KnowledgeBase,
    contact: ContactPoint,
    w_d: f64,
    w_v: f64,
    locations: Vec<DVec2>,
    /// Each stored posture's travel cost: V of eq. 6, or the mean of eq. 20.
    travel: Vec<f64>,
    /// Which stored postures take part.
    selected: Vec<bool>,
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
        let travel = knowledge
            .postures()
            .iter()
            .map(|p| cost::travel(start, p, params).cost)
            .collect();
        Self::with_travel(body, knowledge, contact, params, travel)
    }

    /// A planner for the via posture (eq. 20): each stored posture's travel cost is the mean of
    /// moving to it from `from` and moving from it on to `to`, which anticipates the second
    /// movement (Fig. 12).
    pub fn for_via(
        body: &'a Body,
        knowledge: &'a KnowledgeBase,
        from: &Posture,
        to: &Posture,
        contact: ContactPoint,
        params: &CostParams,
    ) -> Self {
        let travel = knowledge
            .postures()
            .iter()
            .map(|p| (cost::travel(from, p, params).cost + cost::travel(p, to, params).cost) / 2.0)
            .collect();
        Self::with_travel(body, knowledge, contact, params, travel)
    }

    fn with_travel(
        body: &'a Body,
        knowledge: &'a KnowledgeBase,
        contact: ContactPoint,
        params: &CostParams,
        travel: Vec<f64>,
    ) -> Self {
        let locations = knowledge
            .rotations()
            .iter()
            .map(|r| body.contact_location(&body.joints_from(r), &contact))
            .collect();
        Self::from_prepared(
            body,
            knowledge,
            contact,
            params,
            Prepared { locations, travel },
        )
    }

    /// What this planner computed for each stored posture before any target, to start another
    /// planner for the same postures and costs at once.
    pub fn prepared(&self) -> Prepared {
        Prepared {
            locations: self.locations.clone(),
            travel: self.travel.clone(),
        }
    }

    /// A planner from what another one prepared (see [`Planner::prepared`]); every stored
    /// posture takes part.
    pub fn from_prepared(
        body: &'a Body,
        knowledge: &'a KnowledgeBase,
        contact: ContactPoint,
        params: &CostParams,
        prepared: Prepared,
    ) -> Self {
        let count = knowledge.len();
        let Prepared { locations, travel } = prepared;
        let mut planner = Self {
            body,
            knowledge,
            contact,
            w_d: params.w_d,
            w_v: params.w_v(),
            locations,
            travel,
            selected: vec![true; count],
            travel_term: vec![0.0; count],
            costs: vec![0.0; count],
            gaussian: vec![0.0; count],
        };
        planner.normalise_travel();
        planner
    }

    /// Lets only the stored postures for which `take_part(i)` is true take part from now on.
    pub fn select(&mut self, mut take_part: impl FnMut(usize) -> bool) {
        for (i, s) in self.selected.iter_mut().enumerate() {
            *s = take_part(i);
        }
        self.normalise_travel();
    }

    /// How many stored postures take part.
    pub fn selected_count(&self) -> usize {
        self.selected.iter().filter(|&&s| s).count()
    }

    /// Where each stored posture puts the contact point.
    pub fn locations(&self) -> &[DVec2] {
        &self.locations
    }

    /// MaxD and MaxV of eq. 8 for `aim` over the postures that take part.
    pub fn maxima(&self, aim: DVec2) -> (f64, f64) {
        let mut max = (0.0_f64, 0.0_f64);
        for ((location, &v), _) in self
            .locations
            .iter()
            .zip(&self.travel)
            .zip(&self.selected)
            .filter(|(_, s)| **s)
        {
            max = (max.0.max(location.distance(aim)), max.1.max(v));
        }
        max
    }

    /// The travel cost (V, or eq. 20's mean) of stored posture `i`.
    pub fn travel_cost(&self, i: usize) -> f64 {
        self.travel[i]
    }

    fn normalise_travel(&mut self) {
        let max_travel = self
            .travel
            .iter()
            .zip(&self.selected)
            .filter(|(_, s)| **s)
            .fold(0.0_f64, |m, (&v, _)| m.max(v));
        for ((term, &v), &s) in self
            .travel_term
            .iter_mut()
            .zip(&self.travel)
            .zip(&self.selected)
        {
            *term = if s {
                self.w_v * cost::normalised(v, max_travel)
            } else {
                f64::INFINITY
            };
        }
    }

    /// The blended posture for the point `aim` (eq. 3, 8–11); `None` when no stored posture
    /// takes part.
    pub fn blend(&mut self, aim: DVec2) -> Option<Blend> {
        let mut max_error = 0.0_f64;
        for ((c, location), &s) in self
            .costs
            .iter_mut()
            .zip(&self.locations)
            .zip(&self.selected)
        {
            *c = location.distance(aim);
            if s {
                max_error = max_error.max(*c);
            }
        }
        for (c, &v) in self.costs.iter_mut().zip(&self.travel_term) {
            *c = self.w_d * cost::normalised(*c, max_error) + v;
        }
        blend::blend(self.knowledge.postures(), &self.costs, &mut self.gaussian)
    }

    /// Plans the target posture for `target` with feedforward correction (eq. 12): while the
    /// contact point misses by more than A, aim at the virtual target T + B, where
    /// B(c) = B(c−1) + β (T − CP(c)), up to `max_cycles` target postures in all. `None` when
    /// no stored posture takes part.
    pub fn plan(&mut self, target: DVec2, correction: &Correction) -> Option<TargetPlan> {
        let mut bias = DVec2::ZERO;
        let mut history = Vec::with_capacity(correction.max_cycles as usize);
        loop {
            let aim = target + bias;
            let blend = self.blend(aim)?;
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
                return Some(TargetPlan {
                    status: Status::Reached,
                    history,
                });
            }
            if history.len() as u32 >= correction.max_cycles {
                return Some(TargetPlan {
                    status: Status::NotWithinTolerance,
                    history,
                });
            }
            bias += correction.beta * (target - contact);
        }
    }

    /// [`Planner::plan`] for a planner that has left no posture out, which always has a result
    /// (a knowledge base holds at least one posture).
    pub fn plan_unobstructed(&mut self, target: DVec2, correction: &Correction) -> TargetPlan {
        assert!(
            self.selected.iter().all(|&s| s),
            "plan_unobstructed after select"
        );
        self.plan(target, correction)
            .expect("a knowledge base holds at least one posture")
    }

    /// Every stored posture's weight g(Pi) (eq. 10) in the last blend.
    pub fn weights(&self) -> Vec<f64> {
        blend::normalise(&self.gaussian)
    }
}
