//! The learning panel's runs, free of the DOM: the Fig. 5 experiment (cycles and first-cycle
//! error against the number of stored postures) and the Fig. 6 practice (hand locations
//! migrating toward a practised target), their inputs and ranges, and what the panel shows of
//! a run: progress, the same CSV that `reach experiment` prints, and the plot's data.

use glam::DVec2;

use crate::model::job::Job;
use crate::model::learning::{
    LearningExperiment, LearningRow, LearningRun, PosturesExperiment, PosturesRun,
};
use crate::model::report;

/// A whole-number input of the panel.
pub struct Field {
    pub id: &'static str,
    /// The label, which also names the field in messages.
    pub label: &'static str,
    pub value: u32,
    pub min: u32,
    pub max: u32,
}

/// Which run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Run {
    /// Fig. 5: targets, knowledge bases per size, seed.
    Postures,
    /// Fig. 6 at the scenario's target: presentations, practice targets, seed.
    Practice,
}

impl Run {
    /// The run's three inputs.
    pub fn fields(self) -> &'static [Field; 3] {
        match self {
            Run::Postures => &POSTURES_FIELDS,
            Run::Practice => &PRACTICE_FIELDS,
        }
    }

    /// The run's inputs as the panel first shows them.
    pub fn first_values(self) -> [f64; 3] {
        self.fields().each_ref().map(|f| f64::from(f.value))
    }

    /// The run that figure `figure` of the thesis shows, if one does.
    pub fn of_figure(figure: u32) -> Option<Self> {
        match figure {
            5 => Some(Run::Postures),
            6 => Some(Run::Practice),
            _ => None,
        }
    }

    /// What the status line calls the run.
    pub fn name(self) -> &'static str {
        match self {
            Run::Postures => "Fig. 5 run",
            Run::Practice => "Fig. 6 practice",
        }
    }
}

const POSTURES_FIELDS: [Field; 3] = [
    Field {
        id: "learning-targets",
        label: "targets",
        value: 100,
        min: 1,
        max: 100_000,
    },
    Field {
        id: "learning-trials",
        label: "knowledge bases per size",
        value: 3,
        min: 1,
        max: 1000,
    },
    Field {
        id: "learning-seed",
        label: "seed",
        value: 1,
        min: 0,
        max: 1_000_000,
    },
];

const PRACTICE_FIELDS: [Field; 3] = [
    Field {
        id: "learning-presentations",
        label: "presentations",
        value: 600,
        min: 1,
        max: 100_000,
    },
    Field {
        id: "learning-practice-targets",
        label: "practice targets",
        value: 1,
        min: 1,
        max: 1000,
    },
    Field {
        id: "learning-practice-seed",
        label: "seed",
        value: 1,
        min: 0,
        max: 1_000_000,
    },
];

/// A whole number within the field's range, or a message naming the field.
fn read(field: &Field, value: f64) -> Result<usize, String> {
    let (min, max) = (f64::from(field.min), f64::from(field.max));
    if value.is_finite() && value.fract() == 0.0 && (min..=max).contains(&value) {
        Ok(value as usize)
    } else {
        Err(format!(
            "{}: must be a whole number from {min} to {max}, got {value}",
            field.label
        ))
    }
}

/// A learning run under way.
pub enum LearningJob {
    Postures(Box<PosturesRun>),
    Practice(Box<LearningRun>),
}

impl LearningJob {
    /// The run `values` (the run's fields, in order) describe; Fig. 6 practises at `target`.
    pub fn new(run: Run, values: [f64; 3], target: DVec2) -> Result<Self, String> {
        let [a, b, seed] = [0, 1, 2].map(|i| read(&run.fields()[i], values[i]));
        let (a, b, seed) = (a?, b?, seed? as u64);
        match run {
            Run::Postures => PosturesRun::new(&PosturesExperiment {
                targets: a,
                trials: b,
                seed,
                ..PosturesExperiment::default()
            })
            .map(|r| LearningJob::Postures(Box::new(r))),
            Run::Practice => LearningRun::new(&LearningExperiment {
                target,
                presentations: a,
                targets: b,
                seed,
                ..LearningExperiment::default()
            })
            .map(|r| LearningJob::Practice(Box::new(r))),
        }
        .map_err(|e| e.to_string())
    }

    /// Which run it is.
    pub fn run(&self) -> Run {
        match self {
            LearningJob::Postures(_) => Run::Postures,
            LearningJob::Practice(_) => Run::Practice,
        }
    }

    fn job(&mut self) -> &mut dyn Job {
        match self {
            LearningJob::Postures(run) => run.as_mut(),
            LearningJob::Practice(run) => run.as_mut(),
        }
    }

    /// What the panel shows of the run so far.
    pub fn shown(&mut self, finished: bool) -> Shown {
        let (done, total) = self.job().progress();
        let state = if finished {
            format!("done: {total} of {total}")
        } else {
            format!("{done} of {total}…")
        };
        let (csv, plot) = match self {
            LearningJob::Postures(run) => {
                let rows = run.rows();
                let points = rows
                    .iter()
                    .map(|r| (r.count as f64, r.mean_cycles, r.mean_first_error))
                    .collect();
                (report::postures_csv(&rows), Plot::Postures(points))
            }
            LearningJob::Practice(run) => {
                let (before, now) = run.locations();
                let rows = run.rows();
                let error = |row: Option<&LearningRow>| row.map_or(f64::NAN, |r| r.first_error);
                let plot = Plot::Practice {
                    before: before.to_vec(),
                    now,
                    target: run.target(),
                    errors: [error(rows.first()), error(rows.last())],
                };
                (report::learning_csv(run.rows()), plot)
            }
        };
        Shown {
            state,
            progress: (done, total),
            csv,
            plot,
        }
    }
}

impl Job for LearningJob {
    fn step(&mut self) -> bool {
        self.job().step()
    }

    fn progress(&self) -> (usize, usize) {
        match self {
            LearningJob::Postures(run) => Job::progress(run.as_ref()),
            LearningJob::Practice(run) => Job::progress(run.as_ref()),
        }
    }
}

/// The learning plot's data.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Plot {
    #[default]
    None,
    /// Fig. 5: (stored postures, mean cycles, mean first-cycle error) per size.
    Postures(Vec<(f64, f64, f64)>),
    /// Fig. 6: stored hand locations before practice and now, the practised target, and the
    /// first-cycle error there (cm) before practice and now (NaN before the first row).
    Practice {
        before: Vec<DVec2>,
        now: Vec<DVec2>,
        target: DVec2,
        errors: [f64; 2],
    },
}

/// What the learning panel shows.
#[derive(Clone, Debug, PartialEq)]
pub struct Shown {
    /// The state line: ready, progress, done, cancelled or why a run did not start.
    pub state: String,
    pub progress: (usize, usize),
    /// The data so far, as `reach experiment` prints it.
    pub csv: String,
    pub plot: Plot,
}

impl Default for Shown {
    fn default() -> Self {
        Self {
            state: "ready".into(),
            progress: (0, 1),
            csv: String::new(),
            plot: Plot::None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inputs_out_of_range_are_refused_naming_the_field() {
        let target = DVec2::new(78.0, 50.0);
        let refused = LearningJob::new(Run::Practice, [0.0, 1.0, 1.0], target).err();
        assert_eq!(
            refused.as_deref(),
            Some("presentations: must be a whole number from 1 to 100000, got 0")
        );
        assert!(LearningJob::new(Run::Postures, [10.0, 2.5, 1.0], target).is_err());
        assert!(LearningJob::new(Run::Postures, [10.0, 1.0, f64::NAN], target).is_err());
        assert!(LearningJob::new(Run::Postures, [10.0, 1.0, 1.0], target).is_ok());
    }

    #[test]
    fn the_panel_shows_progress_then_the_experiments_csv() {
        let mut job = LearningJob::new(Run::Postures, [5.0, 1.0, 3.0], DVec2::ZERO).unwrap();
        job.step();
        let part = job.shown(false);
        assert_eq!(part.state, "1 of 20…");
        while !job.step() {}
        let whole = job.shown(true);
        assert_eq!(whole.state, "done: 20 of 20");
        let experiment = PosturesExperiment {
            targets: 5,
            trials: 1,
            seed: 3,
            ..PosturesExperiment::default()
        };
        let rows = experiment.run(|_, _| {}).unwrap();
        assert_eq!(whole.csv, report::postures_csv(&rows));
        assert!(matches!(whole.plot, Plot::Postures(ref p) if p.len() == 4));
    }

    /// Fig. 6's chart says the first-cycle error at the target before practice and now: the
    /// first and the last rows' (the thesis: expertise lowers it).
    #[test]
    fn the_practice_chart_carries_the_first_cycle_error_before_and_now() {
        let target = DVec2::new(78.0, 50.0);
        let mut job = LearningJob::new(Run::Practice, [100.0, 1.0, 1.0], target).unwrap();
        while !job.step() {}
        let LearningJob::Practice(run) = &job else {
            unreachable!("a practice run")
        };
        let rows = run.rows().to_vec();
        let Plot::Practice { errors, .. } = job.shown(true).plot else {
            panic!("Fig. 6's plot")
        };
        assert_eq!(
            errors,
            [rows[0].first_error, rows.last().unwrap().first_error]
        );
        assert!(rows.len() > 1 && errors[0] != errors[1], "{errors:?}");
    }
}
