//! Posture planning with feedforward correction (thesis eq. 3–12, docs/model.md §3–4), and
//! Reach's refinement after it, instance generation (docs/model.md §4).
//!
//! A [`Planner`] holds what does not change while one task is planned: where each stored
//! posture puts the contact point, and the travel cost of moving to it from the start posture.
//! Each correction cycle then only measures spatial errors and blends, in buffers allocated
//! once per task.

use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::blend::{self, Blend};
use super::body::ContactPoint;
use super::cost::{self, CostParams};
use super::job::{self, Work};
use super::math;
use super::{Body, InputError, KnowledgeBase, Posture};

/// Default acceptable distance A (cm): the thesis's 3 px ≈ 0.45 in (docs/model.md §4).
pub const DEFAULT_ACCEPTABLE_DISTANCE: f64 = 1.14;
/// Default gain β of eq. 12.
pub const DEFAULT_BETA: f64 = 0.5;
/// Default largest number of target postures computed for one target.
pub const DEFAULT_MAX_CYCLES: u32 = 20;
/// The most correction cycles accepted.
pub const MAX_CYCLES: u32 = 1000;
/// Default budget of postures instance generation may generate for one blend (the "deadline").
pub const DEFAULT_REFINE_BUDGET: u32 = 300;
/// The largest budget accepted.
pub const MAX_REFINE_BUDGET: u32 = 100_000;
/// Instance generation's first spread, per joint (degrees).
pub const INITIAL_SPREAD: f64 = 10.0;
/// The spread shrinks by this factor after [`SHRINK_AFTER`] postures in a row without
/// improvement.
pub const SHRINK: f64 = 0.6;
/// See [`SHRINK`].
pub const SHRINK_AFTER: u32 = 20;
/// A posture instance generation generates, counted in stored postures' costs in a blend (its
/// joints, contact point and checks against the obstacles), for [`Work::spend`].
const GENERATED_POSTURE_WORK: usize = 16;
/// A stored posture's contact location and travel cost, counted likewise: measured, about
/// eight times a blend's share.
const PREPARED_POSTURE_WORK: usize = 8;
/// How many stored postures instance generation starts again from when its first run ends
/// without meeting A.
pub const RESTARTS: usize = 4;

/// What follows eq. 12 when it ends without meeting A (docs/model.md §4); `params.refine` in a
/// scenario file.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Refine {
    /// Reach's refinement: postures generated near the most accurate cycle's.
    #[default]
    InstanceGeneration,
    /// Eq. 12 as printed: the last cycle's posture is adopted.
    None,
}

impl Refine {
    /// `"instance_generation"` or `"none"`, as in a scenario file.
    pub const fn name(self) -> &'static str {
        match self {
            Refine::InstanceGeneration => "instance_generation",
            Refine::None => "none",
        }
    }
}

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
    /// What follows eq. 12 when it misses A.
    pub refine: Refine,
    /// The most postures instance generation generates for one blend.
    pub refine_budget: u32,
}

impl Default for Correction {
    fn default() -> Self {
        Self {
            acceptable_distance: DEFAULT_ACCEPTABLE_DISTANCE,
            beta: DEFAULT_BETA,
            max_cycles: DEFAULT_MAX_CYCLES,
            refine: Refine::InstanceGeneration,
            refine_budget: DEFAULT_REFINE_BUDGET,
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
        if !(1..=MAX_REFINE_BUDGET).contains(&self.refine_budget) {
            return Err(InputError::new(
                "params.refine_budget",
                format!(
                    "the budget of generated postures must be from 1 to {MAX_REFINE_BUDGET}, got {}",
                    self.refine_budget
                ),
            ));
        }
        Ok(())
    }

    /// Eq. 12 as printed: the same settings without a refinement.
    pub fn as_printed(&self) -> Self {
        Self {
            refine: Refine::None,
            ..*self
        }
    }
}

/// Whether the target posture brought the contact point within the acceptable distance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Within A of the target.
    Reached,
    /// Not within A after `max_cycles` target postures and the refinement (docs/model.md §4:
    /// eq. 12 as written does not always converge).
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

/// Where instance generation starts when no cycle's posture passes the checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Start {
    /// Only from a cycle whose posture passed: with none, there is no refinement (a whole
    /// blend that collides is partitioned instead, as the thesis does).
    Accepted,
    /// From the most accurate cycle all the same, keeping the first posture that passes
    /// (a class's blend, which has nothing left to fall back on).
    Closest,
}

/// What instance generation did for one blend (docs/model.md §4).
#[derive(Clone, Debug, PartialEq)]
pub struct Refinement {
    /// The cycle it started from: the most accurate one whose posture passed the checks.
    pub from_cycle: usize,
    /// Postures generated.
    pub generated: u32,
    /// The postures kept, in order, each more accurate than the one before; the last one is
    /// the adopted target posture.
    pub kept: Vec<Posture>,
}

/// The outcome of planning a target posture for one target.
#[derive(Clone, Debug, PartialEq)]
pub struct TargetPlan {
    /// Whether the adopted target posture is within A.
    pub status: Status,
    /// Every eq. 12 cycle in order.
    pub history: Vec<Cycle>,
    /// The adopted target posture: the last cycle's, or the one instance generation found
    /// (its `virtual_target` and `sigma` are those of the cycle it started from).
    pub adopted: Cycle,
    /// What instance generation did, when it ran.
    pub refinement: Option<Refinement>,
}

/// A plan in numbers, for the report and the page's status line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanSummary {
    /// Eq. 12's cycles.
    pub cycles: u32,
    /// The most accurate cycle (0-based) and its error (cm).
    pub best_cycle: usize,
    pub best_error: f64,
    /// Postures instance generation generated and kept, when it ran.
    pub generated: Option<(u32, u32)>,
    /// The adopted target posture's error (cm).
    pub error: f64,
}

impl PlanSummary {
    /// One line: "eq. 12: 20 cycles, best 3.9 cm · instance generation: 41 postures (5 kept)
    /// → 0.8 cm".
    pub fn text(&self) -> String {
        let cycles = match self.cycles {
            1 => "1 cycle".to_owned(),
            n => format!("{n} cycles"),
        };
        match self.generated {
            None if self.best_cycle + 1 == self.cycles as usize => {
                format!("eq. 12: {cycles}, {:.1} cm", self.error)
            }
            None => format!(
                "eq. 12: {cycles}, best {:.1} cm, last {:.1} cm",
                self.best_error, self.error
            ),
            Some((generated, kept)) => format!(
                "eq. 12: {cycles}, best {:.1} cm · instance generation: {generated} postures ({kept} kept) → {:.1} cm",
                self.best_error, self.error
            ),
        }
    }
}

impl TargetPlan {
    /// The adopted target posture (see [`TargetPlan::adopted`]).
    pub fn final_cycle(&self) -> &Cycle {
        &self.adopted
    }

    /// The number of eq. 12 target postures computed, the model's index of planning time.
    pub fn cycles(&self) -> u32 {
        self.history.len() as u32
    }

    /// The cycle whose blend produced the adopted target posture: the one instance
    /// generation started from, or the last.
    pub fn adopted_cycle(&self) -> usize {
        self.refinement
            .as_ref()
            .map_or(self.history.len() - 1, |r| r.from_cycle)
    }

    /// The most accurate cycle (the first of equals) and its index.
    pub fn best_cycle(&self) -> (usize, &Cycle) {
        closest_cycle(self.history.iter().enumerate()).expect("a plan has at least one cycle")
    }

    /// The plan in numbers.
    pub fn summary(&self) -> PlanSummary {
        let (best_cycle, best) = self.best_cycle();
        PlanSummary {
            cycles: self.cycles(),
            best_cycle,
            best_error: best.error,
            generated: self
                .refinement
                .as_ref()
                .map(|r| (r.generated, r.kept.len() as u32)),
            error: self.adopted.error,
        }
    }
}

/// Where a planner's travel costs are measured from.
#[derive(Clone, Copy, Debug)]
pub enum Travel<'p> {
    /// V of eq. 6, from this posture.
    From(&'p Posture),
    /// The mean of eq. 20: the move from the first posture and the move on to the second.
    Via(&'p Posture, &'p Posture),
}

impl Travel<'_> {
    fn cost(self, posture: &Posture, params: &CostParams) -> f64 {
        match self {
            Travel::From(start) => cost::travel(start, posture, params).cost,
            Travel::Via(from, to) => {
                (cost::travel(from, posture, params).cost + cost::travel(posture, to, params).cost)
                    / 2.0
            }
        }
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
/// over the postures that take part (docs/model.md §7).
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
        Self::prepared_at_once(body, knowledge, Travel::From(start), (contact, params))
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
        Self::prepared_at_once(body, knowledge, Travel::Via(from, to), (contact, params))
    }

    /// [`Planner::prepare`] run at once, without a work budget.
    fn prepared_at_once(
        body: &'a Body,
        knowledge: &'a KnowledgeBase,
        travel: Travel<'_>,
        (contact, params): (ContactPoint, &CostParams),
    ) -> Self {
        job::at_once(Self::prepare(
            body,
            knowledge,
            travel,
            (contact, params),
            &Work::unlimited(),
        ))
    }

    /// [`Planner::new`] or [`Planner::for_via`] as `travel` says, counting each stored
    /// posture on `work`.
    pub async fn prepare(
        body: &'a Body,
        knowledge: &'a KnowledgeBase,
        travel: Travel<'_>,
        (contact, params): (ContactPoint, &CostParams),
        work: &Work,
    ) -> Self {
        let mut prepared = Prepared {
            locations: Vec::with_capacity(knowledge.len()),
            travel: Vec::with_capacity(knowledge.len()),
        };
        for (p, r) in knowledge.postures().iter().zip(knowledge.rotations()) {
            let location = body.contact_location(&body.joints_from(r), &contact);
            prepared.locations.push(location);
            prepared.travel.push(travel.cost(p, params));
            work.spend(PREPARED_POSTURE_WORK).await;
        }
        Self::from_prepared(body, knowledge, contact, params, prepared)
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

    /// Plans the target posture for `target` with feedforward correction (eq. 12) and, when it
    /// misses A, the refinement `correction` names; every posture is acceptable (no obstacles).
    /// `None` when no stored posture takes part.
    pub fn plan(&mut self, target: DVec2, correction: &Correction) -> Option<TargetPlan> {
        let unlimited = Work::unlimited();
        job::at_once(self.plan_accepting(target, correction, Start::Accepted, |_| true, &unlimited))
    }

    /// [`Planner::plan`] where instance generation runs when the last cycle misses A or
    /// `accept` rejects it, keeps only postures that `accept` passes (collision-free, and of the
    /// class being blended when partitioned), and starts where `start` says.
    ///
    /// Feedforward correction (eq. 12): while the contact point misses by more than A, aim at
    /// the virtual target T + B, where B(c) = B(c−1) + β (T − CP(c)), up to `max_cycles` target
    /// postures in all. Each blend and each generated posture is counted on `work`, so that a
    /// caller can spread the planning over steps ([`job::Stepped`]).
    pub async fn plan_accepting(
        &mut self,
        target: DVec2,
        correction: &Correction,
        start: Start,
        mut accept: impl FnMut(&Posture) -> bool,
        work: &Work,
    ) -> Option<TargetPlan> {
        let history = self.correct(target, correction, work).await?;
        let last = *history.last().expect("at least one cycle");
        let within = |error: f64| error <= correction.acceptable_distance;
        let refine = correction.refine == Refine::InstanceGeneration
            && !(within(last.error) && accept(&last.posture));
        let accepted = closest_cycle(
            history
                .iter()
                .enumerate()
                .filter(|(_, c)| accept(&c.posture)),
        );
        let from = match (accepted, start) {
            _ if !refine => None,
            (Some((i, c)), _) => Some((i, *c, true)),
            (None, Start::Accepted) => None,
            (None, Start::Closest) => {
                closest_cycle(history.iter().enumerate()).map(|(i, c)| (i, *c, false))
            }
        };
        let (adopted, refinement) = match from {
            None => (last, None),
            Some((from_cycle, from, accepted)) => {
                let mut refinement = Refinement {
                    from_cycle,
                    generated: 0,
                    kept: Vec::new(),
                };
                let mut found: Option<Cycle> = None;
                let mut seeds = vec![(from, accepted)];
                let mut restarted = false;
                while let Some(seed) = seeds.pop() {
                    let run = self
                        .generate(
                            target,
                            seed,
                            correction,
                            &mut accept,
                            (&mut refinement, work),
                        )
                        .await;
                    if let Some(r) = run
                        && found.is_none_or(|f| r.error < f.error)
                    {
                        found = Some(r);
                    }
                    if found.is_some_and(|f| within(f.error)) {
                        break;
                    }
                    if !restarted {
                        restarted = true;
                        let restarts = self.restart_seeds(
                            target,
                            from,
                            correction,
                            found.as_ref(),
                            &mut accept,
                        );
                        seeds = restarts.into_iter().rev().map(|c| (c, true)).collect();
                    }
                }
                (found.unwrap_or(last), Some(refinement))
            }
        };
        Some(TargetPlan {
            status: if within(adopted.error) {
                Status::Reached
            } else {
                Status::NotWithinTolerance
            },
            history,
            adopted,
            refinement,
        })
    }

    /// Eq. 12's cycles, until one is within A or `max_cycles` have been computed.
    async fn correct(
        &mut self,
        target: DVec2,
        correction: &Correction,
        work: &Work,
    ) -> Option<Vec<Cycle>> {
        let mut bias = DVec2::ZERO;
        let mut history = Vec::with_capacity(correction.max_cycles as usize);
        loop {
            let aim = target + bias;
            let blend = self.blend(aim)?;
            work.spend(self.locations.len()).await;
            let contact = self.body.contact(&blend.posture, &self.contact);
            let error = contact.distance(target);
            history.push(Cycle {
                virtual_target: aim,
                posture: blend.posture,
                contact,
                error,
                sigma: blend.sigma,
            });
            if error <= correction.acceptable_distance
                || history.len() as u32 >= correction.max_cycles
            {
                return Some(history);
            }
            bias += correction.beta * (target - contact);
        }
    }

    /// Instance generation (docs/model.md §4): Gaussian steps in joint space from the best
    /// posture so far, the spread starting at [`INITIAL_SPREAD`] per joint and shrinking by
    /// [`SHRINK`] after every [`SHRINK_AFTER`] steps without improvement, clipped to the joint
    /// ranges; a posture is kept when `accept` passes it and it lowers the spatial error. Stops
    /// within A or when the budget is spent. Seeded from the target and the posture it starts
    /// from, so the same task always generates the same postures.
    /// `from` says whether its posture passed `accept`; when it did not, the first accepted
    /// posture is kept whatever its error. The result is the best accepted posture, `None`
    /// when none was; `refinement` counts what was generated, and records a posture as kept
    /// when it is more accurate than every one recorded before.
    async fn generate(
        &self,
        target: DVec2,
        (from, accepted): (Cycle, bool),
        correction: &Correction,
        accept: &mut impl FnMut(&Posture) -> bool,
        (refinement, work): (&mut Refinement, &Work),
    ) -> Option<Cycle> {
        let limits = self.body.limits();
        let mut rng = ChaCha8Rng::seed_from_u64(generation_seed(target, &from.posture));
        let mut best = from;
        let mut best_error = if accepted { from.error } else { f64::INFINITY };
        let mut spread = INITIAL_SPREAD;
        let mut stale = 0;
        let mut generated = 0;
        while best_error > correction.acceptable_distance && generated < correction.refine_budget {
            generated += 1;
            work.spend(GENERATED_POSTURE_WORK).await;
            let posture = Posture(std::array::from_fn(|j| {
                let [low, high] = limits[j];
                (best.posture.0[j] + spread * standard_normal(&mut rng)).clamp(low, high)
            }));
            let contact = self.body.contact(&posture, &self.contact);
            let error = contact.distance(target);
            if error < best_error && accept(&posture) {
                best_error = error;
                best = Cycle {
                    posture,
                    contact,
                    error,
                    ..best
                };
                let record = refinement
                    .kept
                    .last()
                    .is_none_or(|k| error < self.body.contact(k, &self.contact).distance(target));
                if record {
                    refinement.kept.push(posture);
                }
                stale = 0;
            } else {
                stale += 1;
                if stale == SHRINK_AFTER {
                    spread *= SHRINK;
                    stale = 0;
                }
            }
        }
        refinement.generated += generated;
        best_error.is_finite().then_some(best)
    }

    /// Where instance generation starts again when its first run ends without meeting A
    /// (docs/model.md §4): the [`RESTARTS`] most accurate stored postures that take part and
    /// that `accept` passes, each closer to the target than the best found so far, as cycles
    /// that keep `from`'s virtual target and σ.
    fn restart_seeds(
        &self,
        target: DVec2,
        from: Cycle,
        correction: &Correction,
        found: Option<&Cycle>,
        accept: &mut impl FnMut(&Posture) -> bool,
    ) -> Vec<Cycle> {
        if found.is_some_and(|f| f.error <= correction.acceptable_distance) {
            return Vec::new();
        }
        let mut order: Vec<(f64, usize)> = self
            .locations
            .iter()
            .zip(&self.selected)
            .enumerate()
            .filter(|(_, (_, s))| **s)
            .map(|(i, (l, _))| (l.distance(target), i))
            .collect();
        math::sort_by_number(&mut order, |o| o.0);
        let postures = self.knowledge.postures();
        order
            .into_iter()
            .filter(|&(_, i)| accept(&postures[i]))
            .take(RESTARTS)
            .map(|(error, i)| Cycle {
                posture: postures[i],
                contact: self.locations[i],
                error,
                ..from
            })
            .collect()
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

    /// Every stored posture's weight g(Pi) (eq. 10) in the cycle that produced `plan`'s
    /// adopted target posture (blended again when that was not the last), for a plan this
    /// planner just made with the postures it still selects.
    pub fn weights_of(&mut self, plan: &TargetPlan) -> Vec<f64> {
        let cycle = plan.adopted_cycle();
        if cycle + 1 != plan.history.len() {
            self.blend(plan.history[cycle].virtual_target);
        }
        self.weights()
    }
}

/// The most accurate of `cycles` (the first of equals).
fn closest_cycle<'c>(
    cycles: impl Iterator<Item = (usize, &'c Cycle)>,
) -> Option<(usize, &'c Cycle)> {
    cycles.min_by(|a, b| a.1.error.total_cmp(&b.1.error))
}

/// A seed for instance generation from the numbers it starts with: the target and the posture
/// (splitmix64 over their bits, the same on every platform).
fn generation_seed(target: DVec2, posture: &Posture) -> u64 {
    let words = [target.x, target.y]
        .into_iter()
        .chain(posture.0)
        .map(f64::to_bits);
    words.fold(0x9e37_79b9_7f4a_7c15, |state, word| {
        let mut z = (state ^ word).wrapping_add(0x9e37_79b9_7f4a_7c15);
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    })
}

/// A standard normal number (Box–Muller).
fn standard_normal(rng: &mut ChaCha8Rng) -> f64 {
    let u: f64 = 1.0 - rng.random::<f64>();
    let v: f64 = rng.random::<f64>();
    (-2.0 * math::ln(u)).sqrt() * math::cos(std::f64::consts::TAU * v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::body::DEFAULT_START;
    use crate::model::knowledge::PostureSource;

    /// A target eq. 12 misses at m = 600 with seed 1 (its bias runs off).
    fn missed() -> (Body, KnowledgeBase, DVec2) {
        let body = Body::default();
        let kb = KnowledgeBase::random(&body, 600, &mut PostureSource::new(1)).unwrap();
        let target = crate::model::learning::reachable_targets(&body, 300, 3)
            .into_iter()
            .find(|&t| {
                Planner::new(
                    &body,
                    &kb,
                    &DEFAULT_START,
                    ContactPoint::Fingertip,
                    &CostParams::default(),
                )
                .plan_unobstructed(t, &Correction::default().as_printed())
                .status
                    == Status::NotWithinTolerance
            })
            .expect("eq. 12 misses some target");
        (body, kb, target)
    }

    fn plan(body: &Body, kb: &KnowledgeBase, target: DVec2, correction: &Correction) -> TargetPlan {
        Planner::new(
            body,
            kb,
            &DEFAULT_START,
            ContactPoint::Fingertip,
            &CostParams::default(),
        )
        .plan_unobstructed(target, correction)
    }

    #[test]
    fn as_printed_the_last_cycle_is_adopted_and_nothing_is_generated() {
        let (body, kb, target) = missed();
        let printed = plan(&body, &kb, target, &Correction::default().as_printed());
        assert_eq!(printed.final_cycle(), printed.history.last().unwrap());
        assert!(printed.refinement.is_none());
        assert_eq!(printed.cycles(), DEFAULT_MAX_CYCLES);
    }

    #[test]
    fn instance_generation_starts_at_the_best_cycle_keeps_only_improvements_and_meets_a() {
        let (body, kb, target) = missed();
        let refined = plan(&body, &kb, target, &Correction::default());
        let r = refined.refinement.as_ref().unwrap();
        let (best, start) = refined.best_cycle();
        assert_eq!(r.from_cycle, best);
        let errors: Vec<f64> = std::iter::once(start.error)
            .chain(
                r.kept
                    .iter()
                    .map(|p| body.contact(p, &ContactPoint::Fingertip).distance(target)),
            )
            .collect();
        assert!(errors.windows(2).all(|w| w[1] < w[0]), "{errors:?}");
        assert!(r.kept.iter().all(|p| body.fits(p)));
        assert_eq!(refined.status, Status::Reached);
        assert_eq!(refined.final_cycle().posture, *r.kept.last().unwrap());
        assert!(r.generated <= DEFAULT_REFINE_BUDGET);
        assert_eq!(
            refined,
            plan(&body, &kb, target, &Correction::default()),
            "seeded"
        );
    }

    #[test]
    fn the_budget_bounds_generation_and_rejected_postures_are_never_kept() {
        let (body, kb, _) = missed();
        let beyond = DVec2::new(200.0, 50.0);
        let small = Correction {
            refine_budget: 17,
            ..Correction::default()
        };
        let r = plan(&body, &kb, beyond, &small).refinement.unwrap();
        assert_eq!(
            r.generated,
            17 * (1 + RESTARTS as u32),
            "the first run and every restart"
        );
        let mut planner = Planner::new(
            &body,
            &kb,
            &DEFAULT_START,
            ContactPoint::Fingertip,
            &CostParams::default(),
        );
        let (unlimited, correction) = (Work::unlimited(), Correction::default());
        let planned =
            planner.plan_accepting(beyond, &correction, Start::Closest, |_| false, &unlimited);
        let nothing = job::at_once(planned).unwrap();
        assert_eq!(nothing.final_cycle(), nothing.history.last().unwrap());
        assert!(nothing.refinement.unwrap().kept.is_empty());
    }

    #[test]
    fn the_summary_reads_as_the_status_line_says() {
        let summary = PlanSummary {
            cycles: 20,
            best_cycle: 3,
            best_error: 3.94,
            generated: Some((41, 6)),
            error: 0.81,
        };
        assert_eq!(
            summary.text(),
            "eq. 12: 20 cycles, best 3.9 cm · instance generation: 41 postures (6 kept) → 0.8 cm"
        );
        let direct = PlanSummary {
            cycles: 1,
            best_cycle: 0,
            best_error: 0.5,
            generated: None,
            error: 0.5,
        };
        assert_eq!(direct.text(), "eq. 12: 1 cycle, 0.5 cm");
    }

    #[test]
    fn a_budget_outside_one_to_a_hundred_thousand_names_its_field() {
        for budget in [0, MAX_REFINE_BUDGET + 1] {
            let bad = Correction {
                refine_budget: budget,
                ..Correction::default()
            };
            assert_eq!(bad.validate().unwrap_err().field, "params.refine_budget");
        }
    }
}
