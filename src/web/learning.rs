//! The learning panel: the Fig. 5 experiment (cycles and first-cycle error against the number
//! of stored postures) and the Fig. 6 practice (hand locations migrating toward a practised
//! target), run in the page a step at a time between frames, with a progress bar, a cancel
//! button, a plot and the same CSV that `reach experiment` prints.

use std::cell::RefCell;
use std::rc::Rc;

use glam::DVec2;
use web_sys::{
    Element, Event, HtmlButtonElement, HtmlCanvasElement, HtmlElement, HtmlInputElement,
};

use super::app::App;
use super::dom::{self, append, element, listen, typed};
use super::plots::Plot;
use crate::model::learning::{LearningExperiment, LearningRun, PosturesExperiment, PosturesRun};
use crate::model::report;

/// A learning run under way.
pub enum LearningJob {
    Postures(Box<PosturesRun>),
    Practice(Box<LearningRun>),
}

impl LearningJob {
    /// One step; whether the run is over.
    pub fn step(&mut self) -> bool {
        match self {
            LearningJob::Postures(run) => run.step(),
            LearningJob::Practice(run) => run.step(),
        }
    }

    fn progress(&self) -> (usize, usize) {
        match self {
            LearningJob::Postures(run) => run.progress(),
            LearningJob::Practice(run) => run.progress(),
        }
    }
}

/// The panel's elements.
pub struct LearningPanel {
    section: HtmlElement,
    progress: Element,
    state: Element,
    data: Element,
    plot: Plot,
    targets: HtmlInputElement,
    trials: HtmlInputElement,
    seed: HtmlInputElement,
    presentations: HtmlInputElement,
    practice_targets: HtmlInputElement,
    practice_seed: HtmlInputElement,
}

type Shared = Rc<RefCell<App>>;

fn number(
    parent: &Element,
    id: &str,
    label: &str,
    value: u32,
    min: u32,
    max: u32,
) -> HtmlInputElement {
    append(parent, &element("label", &[("for", id)], Some(label)));
    let input: HtmlInputElement = typed(
        "input",
        &[
            ("type", "number"),
            ("id", id),
            ("min", &min.to_string()),
            ("max", &max.to_string()),
            ("value", &value.to_string()),
        ],
        None,
    );
    append(parent, &input);
    input
}

/// A whole number from `input`, within its `min`…`max`, or a message naming it.
fn read(input: &HtmlInputElement, name: &str) -> Result<usize, String> {
    let v = input.value_as_number();
    let (min, max) = (
        input.min().parse::<f64>().unwrap_or(1.0),
        input.max().parse::<f64>().unwrap_or(f64::MAX),
    );
    if v.is_finite() && v.fract() == 0.0 && (min..=max).contains(&v) {
        Ok(v as usize)
    } else {
        Err(format!(
            "{name}: must be a whole number from {min} to {max}, got {}",
            input.value()
        ))
    }
}

impl LearningPanel {
    /// Builds the panel into `#learning`.
    pub fn build(app: &Shared) -> Result<Self, String> {
        let section: HtmlElement = dom::by_id("learning")?;
        let runs = element("div", &[("class", "runs")], None);
        append(&section, &runs);
        let five = element("div", &[("class", "row")], None);
        append(&runs, &element("strong", &[], Some("Fig. 5")));
        append(&runs, &five);
        let targets = number(&five, "learning-targets", "targets", 100, 1, 100_000);
        let trials = number(
            &five,
            "learning-trials",
            "knowledge bases per size",
            3,
            1,
            1000,
        );
        let seed = number(&five, "learning-seed", "seed", 1, 0, 1_000_000);
        let run5: HtmlButtonElement = typed(
            "button",
            &[("type", "button"), ("id", "run-fig5")],
            Some("Run Fig. 5"),
        );
        append(&five, &run5);
        let six = element("div", &[("class", "row")], None);
        append(
            &runs,
            &element("strong", &[], Some("Fig. 6 (at the target)")),
        );
        append(&runs, &six);
        let presentations = number(
            &six,
            "learning-presentations",
            "presentations",
            600,
            1,
            100_000,
        );
        let practice_targets = number(
            &six,
            "learning-practice-targets",
            "practice targets",
            1,
            1,
            1000,
        );
        let practice_seed = number(&six, "learning-practice-seed", "seed", 1, 0, 1_000_000);
        let run6: HtmlButtonElement = typed(
            "button",
            &[("type", "button"), ("id", "run-fig6")],
            Some("Run Fig. 6"),
        );
        append(&six, &run6);
        let controls = element("div", &[("class", "row")], None);
        append(&runs, &controls);
        let cancel: HtmlButtonElement = typed(
            "button",
            &[("type", "button"), ("id", "cancel-learning")],
            Some("Cancel"),
        );
        append(&controls, &cancel);
        let progress = element(
            "progress",
            &[("id", "learning-progress"), ("max", "1"), ("value", "0")],
            None,
        );
        append(&controls, &progress);
        let state = element(
            "span",
            &[("id", "learning-state"), ("aria-live", "polite")],
            Some("ready"),
        );
        append(&controls, &state);
        let canvas: HtmlCanvasElement = typed(
            "canvas",
            &[
                ("id", "learning-plot"),
                ("aria-label", "The learning run's plot"),
            ],
            None,
        );
        append(&section, &canvas);
        let data = element(
            "pre",
            &[
                ("id", "learning-data"),
                (
                    "aria-label",
                    "The learning run's data, as reach experiment prints it",
                ),
            ],
            None,
        );
        append(&section, &data);
        let plot = Plot::on(canvas)?;
        let a = Rc::clone(app);
        listen(&run5, "click", move |_: Event| {
            a.borrow_mut().start_learning(true)
        });
        let a = Rc::clone(app);
        listen(&run6, "click", move |_: Event| {
            a.borrow_mut().start_learning(false)
        });
        let a = Rc::clone(app);
        listen(&cancel, "click", move |_: Event| {
            a.borrow_mut().cancel_learning()
        });
        Ok(Self {
            section,
            progress,
            state,
            data,
            plot,
            targets,
            trials,
            seed,
            presentations,
            practice_targets,
            practice_seed,
        })
    }

    /// Shows or hides the panel.
    pub fn show(&self, shown: bool) {
        self.section.set_hidden(!shown);
    }

    /// The run its inputs describe: Fig. 5 or, at `target`, Fig. 6.
    pub fn job(&self, fig5: bool, target: DVec2) -> Result<LearningJob, String> {
        if fig5 {
            let experiment = PosturesExperiment {
                targets: read(&self.targets, "targets")?,
                trials: read(&self.trials, "knowledge bases per size")?,
                seed: read(&self.seed, "seed")? as u64,
                ..PosturesExperiment::default()
            };
            PosturesRun::new(&experiment)
                .map(|r| LearningJob::Postures(Box::new(r)))
                .map_err(|e| e.to_string())
        } else {
            let experiment = LearningExperiment {
                target,
                presentations: read(&self.presentations, "presentations")?,
                targets: read(&self.practice_targets, "practice targets")?,
                seed: read(&self.practice_seed, "seed")? as u64,
                ..LearningExperiment::default()
            };
            LearningRun::new(&experiment)
                .map(|r| LearningJob::Practice(Box::new(r)))
                .map_err(|e| e.to_string())
        }
    }

    /// Shows a message in the panel's state line.
    pub fn say(&self, text: &str) {
        dom::set_text(&self.state, text);
    }

    /// Shows how far `job` has come: the progress bar, the plot and the data so far.
    pub fn show_job(&self, job: &LearningJob, finished: bool) {
        let (done, total) = job.progress();
        let _ = self.progress.set_attribute("max", &total.to_string());
        let _ = self.progress.set_attribute("value", &done.to_string());
        self.say(&if finished {
            format!("done: {total} of {total}")
        } else {
            format!("{done} of {total}…")
        });
        match job {
            LearningJob::Postures(run) => {
                let rows = run.rows();
                dom::set_text(&self.data, &report::postures_csv(&rows));
                self.plot_postures(
                    &rows
                        .iter()
                        .map(|r| (r.count as f64, r.mean_cycles, r.mean_first_error))
                        .collect::<Vec<_>>(),
                );
            }
            LearningJob::Practice(run) => {
                dom::set_text(&self.data, &report::learning_csv(run.rows()));
                let (before, now) = run.locations();
                self.plot_scatter(before, &now, run.target());
            }
        }
    }

    fn begin(&self) -> (f64, f64) {
        let size = self.plot.begin();
        self.plot.context().set_font("11px system-ui, sans-serif");
        size
    }

    /// Fig. 5: mean cycles (blue) and first-cycle error (orange) against log m.
    fn plot_postures(&self, rows: &[(f64, f64, f64)]) {
        let (w, h) = self.begin();
        let c = self.plot.context();
        let (left, right, top, bottom) = (34.0, w - 34.0, 14.0, h - 18.0);
        let (lo, hi) = (10f64.log10(), 10_000f64.log10());
        let x = |m: f64| left + (right - left) * (m.log10() - lo) / (hi - lo);
        let top_cycles = rows.iter().map(|r| r.1).fold(1.0, f64::max);
        let top_error = rows.iter().map(|r| r.2).fold(1.0, f64::max);
        c.set_fill_style_str("#5c6270");
        let _ = c.fill_text("mean cycles", left, top - 2.0);
        let _ = c.fill_text("first-cycle error (cm)", right - 110.0, top - 2.0);
        for m in [10.0, 100.0, 1000.0, 10_000.0] {
            let _ = c.fill_text(&format!("{m}"), x(m) - 8.0, h - 4.0);
        }
        for (value, top_value, colour) in [(1, top_cycles, "#2b4c7e"), (2, top_error, "#e07a1f")] {
            c.set_stroke_style_str(colour);
            c.set_fill_style_str(colour);
            c.set_line_width(2.0);
            c.begin_path();
            for (i, row) in rows.iter().enumerate() {
                let v = if value == 1 { row.1 } else { row.2 };
                let (px, py) = (x(row.0), bottom - (bottom - top) * v / top_value);
                if i == 0 {
                    c.move_to(px, py);
                } else {
                    c.line_to(px, py);
                }
                c.fill_rect(px - 3.0, py - 3.0, 6.0, 6.0);
            }
            c.stroke();
        }
    }

    /// Fig. 6: the stored hand locations before practice (grey) and now (orange), and the
    /// practised target (red ring).
    fn plot_scatter(&self, before: &[DVec2], now: &[DVec2], target: DVec2) {
        let (w, h) = self.begin();
        let c = self.plot.context();
        let scale = (w / 170.0).min(h / 180.0);
        let to = |p: DVec2| {
            (
                w / 2.0 + (p.x - 40.0) * scale,
                h / 2.0 - (p.y - 40.0) * scale,
            )
        };
        for (points, colour) in [
            (before, "rgba(92, 110, 140, 0.45)"),
            (now, "rgba(224, 122, 31, 0.8)"),
        ] {
            c.set_fill_style_str(colour);
            for &p in points {
                let (x, y) = to(p);
                c.fill_rect(x - 1.5, y - 1.5, 3.0, 3.0);
            }
        }
        let (x, y) = to(target);
        c.set_stroke_style_str("#e63946");
        c.set_line_width(2.0);
        c.begin_path();
        let _ = c.arc(x, y, 15.0 * scale, 0.0, std::f64::consts::TAU);
        c.stroke();
        c.set_fill_style_str("#5c6270");
        let _ = c.fill_text(
            "hand locations: grey before practice, orange now; red: 15 cm around the target",
            6.0,
            12.0,
        );
    }
}
