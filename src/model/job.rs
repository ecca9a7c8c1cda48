//! Work carried out a step at a time, so that a caller with a frame to keep (the page) can spread
//! it over time and show how far it has come: a plan ([`PlanJob`], a [`Work`] budget a step)
//! and the learning experiments ([`PosturesRun`], one plan a step, and
//! [`LearningRun`], one presentation a step), and the ground-truth check ([`CheckRun`], one
//! grid layer or part of the grid search a step). Each runs the same
//! numbers as its all-at-once form, so a stepped run gives the same result.
//!
//! A plan is written once, as an `async fn` that counts its work on a [`Work`] as it goes
//! ([`Work::spend`]); a step polls it until its budget is spent ([`Stepped`]), and the plan at
//! once polls it to its end ([`at_once`]). Nothing in it depends on where the steps fall, so
//! the stepped plan and the plan at once are the same computation.

use std::cell::Cell;
use std::future::Future;
use std::pin::{Pin, pin};
use std::rc::Rc;
use std::task::{Context, Poll, Waker};

use super::InputError;
use super::check::CheckRun;
use super::learning::{LearningRun, PosturesRun};
use super::task::{Outcome, Task};

/// Resumable work.
pub trait Job {
    /// Carries the work on by one step; whether it is over (then further steps do nothing).
    fn step(&mut self) -> bool;
    /// Steps done, and steps in all at most.
    fn progress(&self) -> (usize, usize);
}

/// Steps `job` until it is over or `out_of_time` says to stop (asked after each step, so every
/// call makes progress); whether the job is over.
pub fn run(job: &mut dyn Job, mut out_of_time: impl FnMut() -> bool) -> bool {
    loop {
        if job.step() {
            return true;
        }
        if out_of_time() {
            return false;
        }
    }
}

/// The work a plan's step does at most, in posture costs (docs/model.md §9: one stored
/// posture's cost in one blend, one generated posture, one posture or sample checked against
/// one obstacle): under a millisecond natively, a few in the page (where wasm and a busy
/// machine make it several times slower), so that a frame's budget is overrun by no more than
/// that. A single blend is never split: with the most stored postures the page plans, one
/// blend is one step.
pub const STEP_WORK: usize = 5_000;

/// The work a step may still do, and how far the whole has come, shared between a stepped
/// `async fn` (which [`Work::spend`]s) and whoever steps it.
#[derive(Debug)]
pub struct Work {
    budget: usize,
    left: Cell<usize>,
    progress: Cell<(usize, usize)>,
}

impl Work {
    /// `budget` posture costs a step (at least 1).
    pub fn new(budget: usize) -> Self {
        Self {
            budget: budget.max(1),
            left: Cell::new(budget.max(1)),
            progress: Cell::new((0, 0)),
        }
    }

    /// No budget: the work never pauses.
    pub fn unlimited() -> Self {
        Self::new(usize::MAX)
    }

    /// Counts `units` posture costs done; once the step's budget is spent, pauses (the step
    /// ends) and the next step starts with the whole budget again.
    pub async fn spend(&self, units: usize) {
        let left = self.left.get().saturating_sub(units);
        if left > 0 {
            self.left.set(left);
            return;
        }
        self.left.set(self.budget);
        Pause(false).await;
    }

    /// Says how far the work has come: `done` of at most `total` parts (none said yet: 0 of
    /// 0).
    pub fn report(&self, done: usize, total: usize) {
        self.progress.set((done, total));
    }

    /// What [`Work::report`] last said.
    pub fn progress(&self) -> (usize, usize) {
        self.progress.get()
    }
}

/// Pending once, then ready: the end of a step.
struct Pause(bool);

impl Future for Pause {
    type Output = ();

    fn poll(mut self: Pin<&mut Self>, _: &mut Context<'_>) -> Poll<()> {
        if self.0 {
            Poll::Ready(())
        } else {
            self.0 = true;
            Poll::Pending
        }
    }
}

/// Polls `future` once (nothing wakes it: whoever steps it polls it again).
fn poll_once<T>(future: Pin<&mut dyn Future<Output = T>>) -> Poll<T> {
    future.poll(&mut Context::from_waker(Waker::noop()))
}

/// Carries `future` out to its end at once (its [`Work`] may pause it: it goes straight on).
pub fn at_once<T>(future: impl Future<Output = T>) -> T {
    let mut future = pin!(future);
    loop {
        if let Poll::Ready(output) = poll_once(future.as_mut()) {
            return output;
        }
    }
}

/// An `async` computation over a [`Work`], carried out a step (one budget) at a time.
pub struct Stepped<T> {
    work: Rc<Work>,
    future: Pin<Box<dyn Future<Output = T>>>,
    output: Option<T>,
}

impl<T> Stepped<T> {
    /// The computation `start` makes of a [`Work`] of `budget` posture costs a step; nothing
    /// runs before the first step.
    pub fn new<F>(budget: usize, start: impl FnOnce(Rc<Work>) -> F) -> Self
    where
        F: Future<Output = T> + 'static,
    {
        let work = Rc::new(Work::new(budget));
        Self {
            future: Box::pin(start(Rc::clone(&work))),
            work,
            output: None,
        }
    }

    /// What the computation gave; steps what is left first, if anything is.
    pub fn finish(mut self) -> T {
        while !Job::step(&mut self) {}
        self.output.expect("a finished computation has its output")
    }
}

impl<T> Job for Stepped<T> {
    fn step(&mut self) -> bool {
        if self.output.is_none()
            && let Poll::Ready(output) = poll_once(self.future.as_mut())
        {
            self.output = Some(output);
        }
        self.output.is_some()
    }

    fn progress(&self) -> (usize, usize) {
        match self.output {
            Some(_) => (1, 1),
            None => self.work.progress(),
        }
    }
}

/// A plan carried out a [`Work`] budget at a time: the target posture's cycles, the search's
/// via points and delays, spread over as many steps as they need.
pub struct PlanJob {
    task: Task,
    planning: Stepped<Outcome>,
}

impl PlanJob {
    /// Validates `task` (as [`Task::plan`] does); the planning is left to the steps, each at
    /// most [`STEP_WORK`] posture costs.
    pub fn begin(task: Task, with_weights: bool) -> Result<Self, InputError> {
        Self::with_budget(task, with_weights, STEP_WORK)
    }

    /// [`PlanJob::begin`] with steps of `budget` posture costs.
    pub fn with_budget(task: Task, with_weights: bool, budget: usize) -> Result<Self, InputError> {
        task.validate_for_plan()?;
        let planned = task.clone();
        let planning = Stepped::new(budget, move |work| async move {
            planned.planned(with_weights, &work).await
        });
        Ok(Self { task, planning })
    }

    /// The task being planned.
    pub fn task(&self) -> &Task {
        &self.task
    }

    /// The task and its outcome; steps what is left first, if anything is.
    pub fn finish(self) -> (Task, Outcome) {
        (self.task, self.planning.finish())
    }
}

impl Job for PlanJob {
    fn step(&mut self) -> bool {
        self.planning.step()
    }

    fn progress(&self) -> (usize, usize) {
        self.planning.progress()
    }
}

impl Job for CheckRun {
    fn step(&mut self) -> bool {
        CheckRun::step(self)
    }

    fn progress(&self) -> (usize, usize) {
        CheckRun::progress(self)
    }
}

impl Job for PosturesRun {
    fn step(&mut self) -> bool {
        PosturesRun::step(self)
    }

    fn progress(&self) -> (usize, usize) {
        PosturesRun::progress(self)
    }
}

impl Job for LearningRun {
    fn step(&mut self) -> bool {
        LearningRun::step(self)
    }

    fn progress(&self) -> (usize, usize) {
        LearningRun::progress(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Scenario;

    fn task(json: &str) -> Task {
        Scenario::from_json(json).unwrap().to_task().unwrap()
    }

    #[test]
    fn a_stepped_plan_gives_the_outcome_of_the_plan_at_once() {
        let task = task(include_str!("../../scenarios/insoluble-after-search.json"));
        let mut job = PlanJob::with_budget(task.clone(), true, 1000).unwrap();
        let mut steps = 0;
        let mut seen = Vec::new();
        while !run(&mut job, || true) {
            steps += 1;
            seen.push(job.progress());
        }
        assert!(steps > 30, "the search took {steps} steps");
        assert!(seen.windows(2).all(|w| w[0] <= w[1]), "{seen:?}");
        let (planned, outcome) = job.finish();
        assert_eq!(planned, task);
        assert_eq!(outcome, task.plan(true).unwrap());
    }

    #[test]
    fn a_step_does_at_most_its_budget_and_one_blend_more() {
        let task = task(r#"{"knowledge": {"count": 3000}}"#);
        let mut job = PlanJob::with_budget(task.clone(), false, 2000).unwrap();
        let mut steps = 0;
        while !job.step() {
            steps += 1;
        }
        let cycles = task.plan(false).unwrap().plan.unwrap().cycles() as usize;
        assert!(steps >= cycles, "{steps} steps for {cycles} blends");
        assert_eq!(job.progress(), (1, 1));
        assert_eq!(job.finish().1, task.plan(false).unwrap());
    }

    #[test]
    fn a_plan_begins_only_once_it_is_valid() {
        let mut bad = task("{}");
        bad.correction.max_cycles = 0;
        let error = PlanJob::begin(bad, false).err().expect("refused");
        assert_eq!(error.field, "params.max_cycles");
    }

    #[test]
    fn work_pauses_once_its_budget_is_spent_and_starts_the_next_step_afresh() {
        let work = Work::new(10);
        let mut counting = pin!(async {
            for units in [4, 5, 1, 3, 20, 2] {
                work.spend(units).await;
            }
        });
        let mut polls = 1;
        while poll_once(counting.as_mut()).is_pending() {
            polls += 1;
        }
        assert_eq!(polls, 3, "paused after 4 + 5 + 1 and after 3 + 20");
        assert_eq!(work.left.get(), 8, "the last step began afresh");
    }

    #[test]
    fn running_stops_when_time_is_up_and_goes_on_later() {
        let experiment = crate::model::learning::PosturesExperiment {
            targets: 3,
            trials: 1,
            counts: vec![10, 20],
            ..Default::default()
        };
        let mut stepped = PosturesRun::new(&experiment).unwrap();
        let mut budget = 2;
        assert!(!run(&mut stepped, || {
            budget -= 1;
            budget == 0
        }));
        assert_eq!(Job::progress(&stepped), (2, 6));
        assert!(run(&mut stepped, || false));
        let mut whole = PosturesRun::new(&experiment).unwrap();
        while !whole.step() {}
        assert_eq!(stepped.rows(), whole.rows());
    }
}
