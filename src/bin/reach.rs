//! `reach`: the Knowledge Model from the command line. Plans reaches from scenario files,
//! prints knowledge bases, and runs the learning experiments of the thesis's Fig. 5 and 6.
//! Bad input exits with status 2 and one line naming the field and the problem.

use std::io::{Read, Write};
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use glam::DVec2;
use indicatif::{ProgressBar, ProgressStyle};
use reach::model::check;
use reach::model::learning::{DEFAULT_PRACTICE_TARGETS, LearningExperiment, PosturesExperiment};
use reach::model::planning::Refine;
use reach::model::report::{self, CheckReport, KnowledgeReport, PlanReport};
use reach::model::{InputError, Scenario};

#[derive(Parser)]
#[command(
    name = "reach",
    version,
    about = "The Knowledge Model of human reaching (Rosenbaum et al. 1993; Loukopoulos 1994)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Plan a reach: prints the target posture, the correction cycles and the movement as JSON.
    Plan {
        /// The scenario file (JSON), or - for standard input.
        file: String,
        /// Also print every stored posture's weight in the adopted cycle.
        #[arg(long)]
        weights: bool,
        /// Also run the ground-truth check beside the model (never part of its decision): the
        /// closest collision-free posture, whether one comes within A, Fig. 20's postures A and
        /// B, a collision-free joint-space path from the start found on a 2° grid, and the
        /// verdict on the model's outcome ("insoluble — confirmed: …" or "the model found no
        /// way, but one exists"), as `check` in the JSON.
        #[arg(long)]
        check: bool,
    },
    /// Print a scenario's knowledge base: each stored posture and where it puts the contact point.
    Kb {
        /// The scenario file (JSON), or - for standard input.
        file: String,
        #[arg(long, value_enum, default_value_t = Format::Json)]
        format: Format,
    },
    /// Run a learning experiment and print its data as CSV.
    Experiment {
        #[command(subcommand)]
        experiment: Experiment,
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum Format {
    Json,
    Csv,
}

#[derive(Clone, Copy, ValueEnum)]
enum RefineArg {
    None,
    InstanceGeneration,
}

impl From<RefineArg> for Refine {
    fn from(arg: RefineArg) -> Self {
        match arg {
            RefineArg::None => Refine::None,
            RefineArg::InstanceGeneration => Refine::InstanceGeneration,
        }
    }
}

#[derive(Subcommand)]
enum Experiment {
    /// Fig. 5: mean correction cycles and first-cycle error against the number of stored postures.
    Postures {
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Reachable targets in front of the body.
        #[arg(long, default_value_t = 100)]
        targets: usize,
        /// Knowledge bases of each size, averaged over.
        #[arg(long, default_value_t = 3)]
        trials: usize,
        /// Knowledge-base sizes, comma-separated.
        #[arg(long, value_delimiter = ',', default_values_t = [50, 200, 600, 2000])]
        counts: Vec<usize>,
        /// What follows eq. 12: none (the thesis's experiment as printed) or
        /// instance-generation (Reach's refinement).
        #[arg(long, value_enum, default_value_t = RefineArg::None)]
        refine: RefineArg,
    },
    /// Fig. 6: practice at one location; the share of stored hand locations within 15 cm of
    /// it and the first-cycle error there, every few presentations.
    Learning {
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Practice targets presented in turn: 1 is the location itself; more are spread
        /// evenly over a disc of radius --spread around it.
        #[arg(long, default_value_t = DEFAULT_PRACTICE_TARGETS)]
        targets: usize,
        /// Radius of the disc of practice targets (cm).
        #[arg(long, default_value_t = 5.0)]
        spread: f64,
        /// Presentations in all.
        #[arg(long, default_value_t = 600)]
        trials: usize,
        /// Measure every this many presentations.
        #[arg(long, default_value_t = 50)]
        every: usize,
        /// The practised target, x,y in cm.
        #[arg(long, value_delimiter = ',', num_args = 2, default_values_t = [78.0, 50.0])]
        target: Vec<f64>,
        /// Print the stored hand locations before and after practice instead (phase,x,y).
        #[arg(long)]
        locations: bool,
    },
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if e.use_stderr() => {
            // One line, like every other bad input; `reach help` has the rest.
            let text = e.to_string();
            let problem = text.split("\n\n").next().unwrap_or_default();
            let problem = problem.split_whitespace().collect::<Vec<_>>().join(" ");
            eprintln!(
                "reach: arguments: {}",
                problem.trim_start_matches("error: ")
            );
            return ExitCode::from(2);
        }
        Err(e) => e.exit(),
    };
    match run(cli) {
        Ok(output) => {
            // A reader that stops early (`| head`) is not an error worth a message.
            let _ = std::io::stdout().write_all(output.as_bytes());
            ExitCode::SUCCESS
        }
        Err(error) => {
            eprintln!("reach: {error}");
            ExitCode::from(2)
        }
    }
}

fn run(cli: Cli) -> Result<String, InputError> {
    match cli.command {
        Command::Plan {
            file,
            weights,
            check,
        } => {
            let task = read_scenario(&file)?.to_task()?;
            let outcome = task.plan(weights)?;
            let mut report = PlanReport::new(&task, &outcome);
            if check {
                report.check = Some(CheckReport::new(&outcome, &check::check(&task)?));
            }
            Ok(report.to_json() + "\n")
        }
        Command::Kb { file, format } => {
            let task = read_scenario(&file)?.to_task()?;
            let report = KnowledgeReport::new(&task.body, &task.knowledge, &task.contact);
            Ok(match format {
                Format::Json => serde_json::to_string_pretty(&report).expect("serialises") + "\n",
                Format::Csv => report.to_csv(),
            })
        }
        Command::Experiment { experiment } => run_experiment(experiment),
    }
}

fn read_scenario(file: &str) -> Result<Scenario, InputError> {
    let text = if file == "-" {
        let mut text = String::new();
        std::io::stdin()
            .read_to_string(&mut text)
            .map_err(|e| InputError::new("-", format!("standard input could not be read: {e}")))?;
        text
    } else {
        std::fs::read_to_string(file)
            .map_err(|e| InputError::new(file, format!("the file could not be read: {e}")))?
    };
    Scenario::from_json(&text)
}

fn run_experiment(experiment: Experiment) -> Result<String, InputError> {
    let bar = ProgressBar::new(0).with_style(
        ProgressStyle::with_template("{msg} {bar:40} {pos}/{len} ({eta})")
            .expect("a valid template"),
    );
    let progress = |done: usize, total: usize| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    };
    let csv = match experiment {
        Experiment::Postures {
            seed,
            targets,
            trials,
            counts,
            refine,
        } => {
            bar.set_message("planning");
            let rows = PosturesExperiment {
                counts,
                targets,
                trials,
                seed,
                refine: refine.into(),
            }
            .run(progress)?;
            report::postures_csv(&rows)
        }
        Experiment::Learning {
            seed,
            targets,
            spread,
            trials,
            every,
            target,
            locations,
        } => {
            bar.set_message("practising");
            let result = LearningExperiment {
                target: DVec2::new(target[0], target[1]),
                presentations: trials,
                targets,
                spread,
                every,
                seed,
                ..LearningExperiment::default()
            }
            .run(progress)?;
            if locations {
                report::locations_csv(&result.locations_before, &result.locations_after)
            } else {
                report::learning_csv(&result.rows)
            }
        }
    };
    bar.finish_and_clear();
    Ok(csv)
}
