//! Work carried out a step at a time, so that a caller with a frame to keep (the page) can spread
//! it over time and show how far it has come: the search for a reach among obstacles
//! ([`PlanJob`], one via point a step) and the learning experiments
//! ([`PosturesRun`], one plan a step, and
//! [`LearningRun`], one presentation a step), and the ground-truth check ([`CheckRun`], one
//! grid layer or part of the grid search a step). Each runs the same
//! numbers as its all-at-once form, so a stepped run gives the same result.

use super::InputError;
use super::avoidance::Search;
use super::check::CheckRun;
use super::learning::{LearningRun, PosturesRun};
use super::task::{Outcome, Planning, Task};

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

/// A plan whose obstacle-avoidance search is carried out a via point at a time.
pub struct PlanJob {
    task: Task,
    planning: Planning,
}

impl PlanJob {
    /// Plans the target posture and tries the straight move (all of it, without obstacles);
    /// the via points are left to the steps.
    pub fn begin(task: Task, with_weights: bool) -> Result<Self, InputError> {
        let planning = task.begin_plan(with_weights)?;
        Ok(Self { task, planning })
    }

    /// The task being planned.
    pub fn task(&self) -> &Task {
        &self.task
    }

    /// The task and its outcome; steps what is left first, if anything is.
    pub fn finish(mut self) -> (Task, Outcome) {
        while !self.step() {}
        let outcome = match self.planning {
            Planning::Ready(outcome) => *outcome,
            Planning::Searching(search) => self.task.finish(search),
        };
        (self.task, outcome)
    }

    fn search(&self) -> Option<&Search> {
        match &self.planning {
            Planning::Ready(_) => None,
            Planning::Searching(search) => Some(search),
        }
    }
}

impl Job for PlanJob {
    fn step(&mut self) -> bool {
        match &mut self.planning {
            Planning::Ready(_) => true,
            Planning::Searching(search) => self.task.step(search),
        }
    }

    fn progress(&self) -> (usize, usize) {
        self.search().map_or((1, 1), Search::progress)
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
        let mut job = PlanJob::begin(task.clone(), true).unwrap();
        let mut steps = 0;
        let mut seen = Vec::new();
        while !run(&mut job, || true) {
            steps += 1;
            seen.push(job.progress());
        }
        assert!(steps > 3, "the search took {steps} steps");
        assert!(seen.windows(2).all(|w| w[0] <= w[1]), "{seen:?}");
        let (planned, outcome) = job.finish();
        assert_eq!(planned, task);
        assert_eq!(outcome, task.plan(true).unwrap());
    }

    #[test]
    fn without_obstacles_the_plan_is_ready_at_once() {
        let task = task("{}");
        let mut job = PlanJob::begin(task.clone(), false).unwrap();
        assert!(job.step());
        assert_eq!(job.progress(), (1, 1));
        assert_eq!(job.finish().1, task.plan(false).unwrap());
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
