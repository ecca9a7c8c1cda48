//! Learning (thesis Fig. 5 and 6, docs/model.md §6): how the number of stored postures changes
//! planning time and accuracy, and how the strength-and-replacement process makes stored
//! postures migrate toward a practised target.
//!
//! Eq. 13 as printed, S(t) = S(t−1) + (1−λ) g(t) with S starting at ω, can never fall below ω,
//! so no posture would ever be replaced. This module implements Reach's reading (labelled as
//! such): strength is a slow running average of the posture's normalised weight m·g,
//! S(t) = λ S(t−1) + (1−λ) m g(t) with λ = 0.99; a new posture starts at S₀ = 1, and after each
//! task every posture with S < ω = 0.5 is replaced by a new random one starting at S₀. g is the
//! weight from the cycle that produced the adopted target posture.

use glam::DVec2;

use super::body::{ContactPoint, DEFAULT_START};
use super::cost::CostParams;
use super::knowledge::PostureSource;
use super::math;
use super::planning::{Correction, Planner, Refine, Status};
use super::task::MAX_TARGET_DISTANCE;
use super::{Body, InputError, KnowledgeBase, Posture};

/// Default λ of eq. 13.
pub const DEFAULT_LAMBDA: f64 = 0.99;
/// The strength S₀ a new posture starts with: an average contribution (m·g = 1).
pub const INITIAL_STRENGTH: f64 = 1.0;
/// ω: a posture whose strength falls below this is replaced.
pub const REPLACE_BELOW: f64 = 0.5;
/// Default number of practice targets spread around the practised location.
pub const DEFAULT_PRACTICE_TARGETS: usize = 50;
/// Radius around the practised target within which stored hand locations count as "near" (cm).
pub const NEAR_RADIUS: f64 = 15.0;
/// Default radius of the disc over which several practice targets are spread (cm).
pub const DEFAULT_SPREAD: f64 = 5.0;
/// The most targets, trials or presentations an experiment accepts.
pub const MAX_RUNS: usize = 100_000;
/// The most stored-posture costs one experiment may compute (one posture in one correction
/// cycle, counting every cycle a plan may take): about a minute natively, so that no accepted
/// experiment runs for hours (docs/model.md §9).
pub const MAX_EXPERIMENT_COSTS: f64 = 3e9;

/// Checks that an experiment of `costs` stored-posture costs at most is within
/// [`MAX_EXPERIMENT_COSTS`]; `field` names what to lower.
fn check_costs(costs: f64, field: &str, what: &str) -> Result<(), InputError> {
    if costs <= MAX_EXPERIMENT_COSTS {
        return Ok(());
    }
    Err(InputError::new(
        field,
        format!(
            "the experiment would compute up to {costs:.1e} posture costs ({what}), more than \
             {MAX_EXPERIMENT_COSTS:e} (about a minute); make it smaller"
        ),
    ))
}

/// How planning time and accuracy depend on the number of stored postures (Fig. 5).
#[derive(Clone, Debug, PartialEq)]
pub struct PosturesExperiment {
    /// The knowledge-base sizes m to compare.
    pub counts: Vec<usize>,
    /// Reachable targets planned for with each knowledge base.
    pub targets: usize,
    /// Independent knowledge bases of each size, averaged over.
    pub trials: usize,
    pub seed: u64,
    /// What follows eq. 12: by default nothing, the thesis's experiment as printed.
    pub refine: Refine,
}

impl Default for PosturesExperiment {
    fn default() -> Self {
        Self {
            counts: vec![50, 200, 600, 2000],
            targets: 100,
            trials: 3,
            seed: 1,
            refine: Refine::None,
        }
    }
}

/// One line of Fig. 5: means over every target and trial for one knowledge-base size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PosturesRow {
    pub count: usize,
    /// Mean number of target postures computed (Fig. 5A); a target never brought within A
    /// counts `max_cycles`.
    pub mean_cycles: f64,
    /// Mean spatial error after the first cycle, before any correction (Fig. 5B), cm.
    pub mean_first_error: f64,
    /// How many of the plans never came within A.
    pub not_within_tolerance: usize,
    /// Plans made (targets × trials).
    pub plans: usize,
}

fn check_runs(value: usize, field: &str) -> Result<(), InputError> {
    if (1..=MAX_RUNS).contains(&value) {
        Ok(())
    } else {
        Err(InputError::new(
            field,
            format!("must be from 1 to {MAX_RUNS}, got {value}"),
        ))
    }
}

/// Reachable targets in front of the body: the fingertips of random postures that land at
/// least 10 cm in front of the hip and not below it (not in the lap), so that every target can
/// be reached exactly.
pub fn reachable_targets(body: &Body, count: usize, seed: u64) -> Vec<DVec2> {
    let mut source = PostureSource::new(seed ^ 0x5eed_7a46_e75f_0000);
    let mut targets = Vec::with_capacity(count);
    while targets.len() < count {
        let tip = body.contact(&source.draw(body), &ContactPoint::Fingertip);
        if tip.x >= body.hip().x + 10.0 && tip.y >= body.hip().y {
            targets.push(tip);
        }
    }
    targets
}

impl PosturesExperiment {
    /// Runs the experiment for the default body, start posture, costs and correction; calls
    /// `progress(done, total)` after each plan.
    pub fn run(
        &self,
        mut progress: impl FnMut(usize, usize),
    ) -> Result<Vec<PosturesRow>, InputError> {
        let mut run = PosturesRun::new(self)?;
        loop {
            let over = run.step();
            let (done, total) = run.progress();
            progress(done, total);
            if over {
                return Ok(run.rows());
            }
        }
    }
}

/// The number-of-postures experiment carried out a plan at a time (the page spreads it over
/// frames); [`PosturesExperiment::run`] runs it at once.
pub struct PosturesRun {
    experiment: PosturesExperiment,
    body: Body,
    targets: Vec<DVec2>,
    /// For each size begun: the sums of cycles and first errors, the misses, the plans.
    sums: Vec<(f64, f64, usize, usize)>,
    /// Where the run is: which size, which trial, which target.
    at: (usize, usize, usize),
    knowledge: Option<KnowledgeBase>,
    done: usize,
}

impl PosturesRun {
    /// Checks the experiment and draws its targets.
    pub fn new(experiment: &PosturesExperiment) -> Result<Self, InputError> {
        check_runs(experiment.targets, "targets")?;
        check_runs(experiment.trials, "trials")?;
        if experiment.counts.is_empty() {
            return Err(InputError::new(
                "counts",
                "name at least one knowledge-base size",
            ));
        }
        let max = super::knowledge::MAX_COUNT;
        if let Some(&count) = experiment.counts.iter().find(|c| !(1..=max).contains(*c)) {
            return Err(InputError::new(
                "counts",
                format!("each size must be from 1 to {max}, got {count}"),
            ));
        }
        let postures: usize = experiment.counts.iter().sum();
        let cycles = f64::from(Correction::default().max_cycles);
        let plans = (experiment.trials * experiment.targets) as f64;
        check_costs(
            postures as f64 * plans * cycles,
            "trials",
            "sizes × trials × targets × cycles",
        )?;
        let body = Body::default();
        Ok(Self {
            targets: reachable_targets(&body, experiment.targets, experiment.seed),
            experiment: experiment.clone(),
            body,
            sums: Vec::new(),
            at: (0, 0, 0),
            knowledge: None,
            done: 0,
        })
    }

    /// Plans done and plans in all.
    pub fn progress(&self) -> (usize, usize) {
        let e = &self.experiment;
        (self.done, e.counts.len() * e.trials * self.targets.len())
    }

    /// The rows so far (the last one averages the plans its size has had so far).
    pub fn rows(&self) -> Vec<PosturesRow> {
        self.sums
            .iter()
            .zip(&self.experiment.counts)
            .map(
                |(&(cycles, first_error, misses, plans), &count)| PosturesRow {
                    count,
                    mean_cycles: cycles / plans as f64,
                    mean_first_error: first_error / plans as f64,
                    not_within_tolerance: misses,
                    plans,
                },
            )
            .collect()
    }

    /// Plans the next target; returns whether the experiment is over.
    pub fn step(&mut self) -> bool {
        let (size, trial, target) = self.at;
        let Some(&count) = self.experiment.counts.get(size) else {
            return true;
        };
        let seed = self
            .experiment
            .seed
            .wrapping_add((count as u64) << 20)
            .wrapping_add(trial as u64);
        let body = &self.body;
        let knowledge = self.knowledge.get_or_insert_with(|| {
            KnowledgeBase::random(body, count, &mut PostureSource::new(seed))
                .expect("the size was checked")
        });
        let params = CostParams::default();
        let mut planner = Planner::new(
            body,
            knowledge,
            &DEFAULT_START,
            ContactPoint::Fingertip,
            &params,
        );
        let correction = Correction {
            refine: self.experiment.refine,
            ..Correction::default()
        };
        let plan = planner.plan_unobstructed(self.targets[target], &correction);
        if self.sums.len() <= size {
            self.sums.push((0.0, 0.0, 0, 0));
        }
        let sums = &mut self.sums[size];
        sums.0 += f64::from(plan.cycles());
        sums.1 += plan.history[0].error;
        sums.2 += usize::from(plan.status == Status::NotWithinTolerance);
        sums.3 += 1;
        self.done += 1;
        self.at = if target + 1 < self.targets.len() {
            (size, trial, target + 1)
        } else {
            self.knowledge = None;
            if trial + 1 < self.experiment.trials {
                (size, trial + 1, 0)
            } else {
                (size + 1, 0, 0)
            }
        };
        self.at.0 >= self.experiment.counts.len()
    }
}

/// Practice at one location, with strengths and replacement (Fig. 6).
#[derive(Clone, Debug, PartialEq)]
pub struct LearningExperiment {
    /// The practised location (cm); by default at arm's length (upper arm + forearm) in front
    /// of the upright shoulder, at shoulder height.
    pub target: DVec2,
    /// How many targets are presented in all.
    pub presentations: usize,
    /// How many practice targets, presented in turn: 1 is the location itself; more (by
    /// default [`DEFAULT_PRACTICE_TARGETS`]) are spread evenly over a disc of radius `spread`
    /// around it.
    pub targets: usize,
    /// Radius of that disc (cm).
    pub spread: f64,
    /// Measure every this many presentations.
    pub every: usize,
    /// Stored postures m.
    pub count: usize,
    /// λ of eq. 13, 0 ≤ λ ≤ 1.
    pub lambda: f64,
    pub seed: u64,
}

impl Default for LearningExperiment {
    fn default() -> Self {
        Self {
            target: DVec2::new(78.0, 50.0),
            presentations: 600,
            targets: DEFAULT_PRACTICE_TARGETS,
            spread: DEFAULT_SPREAD,
            every: 50,
            count: 600,
            lambda: DEFAULT_LAMBDA,
            seed: 1,
        }
    }
}

/// One measurement during practice.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LearningRow {
    /// Presentations so far.
    pub presentation: usize,
    /// Share of stored hand locations within [`NEAR_RADIUS`] of the practised target.
    pub share_near: f64,
    /// The first-cycle spatial error at the practised location (cm).
    pub first_error: f64,
    /// Postures replaced so far.
    pub replaced: usize,
}

/// What practice did: the measurements, and the stored hand locations before and after.
#[derive(Clone, Debug, PartialEq)]
pub struct LearningResult {
    pub rows: Vec<LearningRow>,
    pub locations_before: Vec<DVec2>,
    pub locations_after: Vec<DVec2>,
}

/// The knowledge base being trained, with each stored posture's strength S (eq. 13 in Reach's
/// reading, docs/model.md §6).
pub struct Practice {
    body: Body,
    knowledge: KnowledgeBase,
    strength: Vec<f64>,
    source: PostureSource,
    lambda: f64,
    params: CostParams,
    correction: Correction,
}

impl Practice {
    /// A random knowledge base of `count` postures, every strength at S₀.
    pub fn new(count: usize, lambda: f64, seed: u64) -> Result<Self, InputError> {
        if !(lambda.is_finite() && (0.0..=1.0).contains(&lambda)) {
            return Err(InputError::new(
                "lambda",
                format!("λ must be a number from 0 to 1, got {lambda:?}"),
            ));
        }
        let body = Body::default();
        let mut source = PostureSource::new(seed);
        let knowledge = KnowledgeBase::random(&body, count, &mut source)?;
        Ok(Self {
            strength: vec![INITIAL_STRENGTH; count],
            body,
            knowledge,
            source,
            lambda,
            params: CostParams::default(),
            correction: Correction::default(),
        })
    }

    /// The stored postures now.
    pub fn knowledge(&self) -> &KnowledgeBase {
        &self.knowledge
    }

    /// One task at `target`: plan, strengthen by the adopted cycle's weights,
    /// S = λ S + (1−λ) m g, and replace every posture whose strength fell below ω.
    /// Returns how many postures were replaced.
    pub fn present(&mut self, target: DVec2) -> usize {
        let weights = {
            let mut planner = self.planner();
            let plan = planner.plan_unobstructed(target, &self.correction);
            planner.weights_of(&plan)
        };
        let m = self.knowledge.len() as f64;
        let mut replaced = 0;
        for (i, (s, g)) in self.strength.iter_mut().zip(weights).enumerate() {
            *s = self.lambda * *s + (1.0 - self.lambda) * m * g;
            if *s < REPLACE_BELOW {
                self.knowledge.replace(i, self.source.draw(&self.body));
                *s = INITIAL_STRENGTH;
                replaced += 1;
            }
        }
        replaced
    }

    /// Each stored posture's strength S now.
    pub fn strengths(&self) -> &[f64] {
        &self.strength
    }

    /// A planner for reaches with the fingertip from the default start posture.
    fn planner(&self) -> Planner<'_> {
        Planner::new(
            &self.body,
            &self.knowledge,
            &DEFAULT_START,
            ContactPoint::Fingertip,
            &self.params,
        )
    }

    /// Where each stored posture puts the fingertip.
    pub fn hand_locations(&self) -> Vec<DVec2> {
        hand_locations(&self.body, self.knowledge.postures())
    }

    /// The spatial error of the first cycle's target posture for `target` (no correction),
    /// without changing anything.
    pub fn first_cycle_error(&self, target: DVec2) -> f64 {
        let mut planner = self.planner();
        let once = Correction {
            max_cycles: 1,
            ..self.correction
        };
        planner.plan_unobstructed(target, &once).history[0].error
    }
}

/// Where each of `postures` puts the fingertip.
pub fn hand_locations(body: &Body, postures: &[Posture]) -> Vec<DVec2> {
    postures
        .iter()
        .map(|p| body.contact(p, &ContactPoint::Fingertip))
        .collect()
}

fn share_near(locations: &[DVec2], target: DVec2) -> f64 {
    let near = locations
        .iter()
        .filter(|l| l.distance(target) <= NEAR_RADIUS)
        .count();
    near as f64 / locations.len() as f64
}

/// `count` points spread evenly over the disc of `radius` around `centre` (a sunflower
/// pattern); one point is the centre itself.
fn spread_around(centre: DVec2, count: usize, radius: f64) -> Vec<DVec2> {
    if count == 1 {
        return vec![centre];
    }
    let golden = std::f64::consts::PI * (3.0 - 5.0_f64.sqrt());
    (0..count)
        .map(|i| {
            let r = radius * ((i as f64 + 0.5) / count as f64).sqrt();
            centre + r * math::unit(golden * i as f64)
        })
        .collect()
}

impl LearningExperiment {
    /// Runs the practice; calls `progress(done, total)` after each presentation.
    pub fn run(
        &self,
        mut progress: impl FnMut(usize, usize),
    ) -> Result<LearningResult, InputError> {
        let mut run = LearningRun::new(self)?;
        loop {
            let over = run.step();
            let (done, total) = run.progress();
            progress(done, total);
            if over {
                return Ok(run.result());
            }
        }
    }
}

/// Practice carried out a presentation at a time (the page spreads it over frames);
/// [`LearningExperiment::run`] runs it at once.
pub struct LearningRun {
    experiment: LearningExperiment,
    practice: Practice,
    targets: Vec<DVec2>,
    rows: Vec<LearningRow>,
    locations_before: Vec<DVec2>,
    done: usize,
    replaced: usize,
}

impl LearningRun {
    /// Checks the experiment, draws the knowledge base and measures it before practice.
    pub fn new(experiment: &LearningExperiment) -> Result<Self, InputError> {
        check_runs(experiment.presentations, "trials")?;
        check_runs(experiment.targets, "targets")?;
        check_runs(experiment.every, "every")?;
        if !experiment.target.is_finite() || experiment.target.length() > MAX_TARGET_DISTANCE {
            return Err(InputError::new(
                "target",
                format!(
                    "the target must be two finite numbers of cm within {MAX_TARGET_DISTANCE} cm"
                ),
            ));
        }
        if !(experiment.spread.is_finite()
            && (0.0..=MAX_TARGET_DISTANCE).contains(&experiment.spread))
        {
            return Err(InputError::new(
                "spread",
                format!(
                    "the spread must be a number of cm from 0 to {MAX_TARGET_DISTANCE}, got {}",
                    experiment.spread
                ),
            ));
        }
        let practice = Practice::new(experiment.count, experiment.lambda, experiment.seed)?;
        let cycles = f64::from(practice.correction.max_cycles);
        let measures = (experiment.presentations / experiment.every + 1) as f64;
        check_costs(
            experiment.count as f64 * (experiment.presentations as f64 * cycles + measures),
            "trials",
            "presentations × postures × cycles",
        )?;
        let mut run = Self {
            targets: spread_around(experiment.target, experiment.targets, experiment.spread),
            locations_before: practice.hand_locations(),
            experiment: experiment.clone(),
            practice,
            rows: Vec::new(),
            done: 0,
            replaced: 0,
        };
        run.measure();
        Ok(run)
    }

    fn measure(&mut self) {
        let target = self.experiment.target;
        self.rows.push(LearningRow {
            presentation: self.done,
            share_near: share_near(&self.practice.hand_locations(), target),
            first_error: self.practice.first_cycle_error(target),
            replaced: self.replaced,
        });
    }

    /// Presentations done and presentations in all.
    pub fn progress(&self) -> (usize, usize) {
        (self.done, self.experiment.presentations)
    }

    /// The measurements so far.
    pub fn rows(&self) -> &[LearningRow] {
        &self.rows
    }

    /// The practised location.
    pub fn target(&self) -> DVec2 {
        self.experiment.target
    }

    /// The stored hand locations before practice and now.
    pub fn locations(&self) -> (&[DVec2], Vec<DVec2>) {
        (&self.locations_before, self.practice.hand_locations())
    }

    /// Presents the next target; returns whether the practice is over.
    pub fn step(&mut self) -> bool {
        let total = self.experiment.presentations;
        if self.done >= total {
            return true;
        }
        self.replaced += self
            .practice
            .present(self.targets[self.done % self.targets.len()]);
        self.done += 1;
        if self.done.is_multiple_of(self.experiment.every) || self.done == total {
            self.measure();
        }
        self.done >= total
    }

    /// What practice did.
    pub fn result(self) -> LearningResult {
        LearningResult {
            rows: self.rows,
            locations_after: self.practice.hand_locations(),
            locations_before: self.locations_before,
        }
    }
}
