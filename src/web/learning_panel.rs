//! The learning panel's elements: the inputs of the Fig. 5 and Fig. 6 runs (from
//! [`Run::fields`]), the run and cancel buttons, which only send messages, and the progress
//! bar, state line, data and plot, which show [`learning::Shown`].

use std::rc::Rc;

use glam::DVec2;
use web_sys::{
    CanvasRenderingContext2d, Element, Event, HtmlButtonElement, HtmlCanvasElement, HtmlElement,
    HtmlInputElement,
};

use super::dom::{self, append, element, listen, typed};
use super::inbox::Inbox;
use super::learning::{self, Plot as Data, Run};
use super::plots::Plot;
use super::state::Msg;
use crate::render::reach::palette;
use crate::render::scene::{LIMB, SCENERY};

/// The panel's elements.
pub struct LearningPanel {
    section: HtmlElement,
    progress: Element,
    state: Element,
    data: Element,
    plot: Plot,
    shown: Option<learning::Shown>,
}

/// A row of a run's inputs and its button, which sends the inputs' values.
fn run_row(inbox: &Rc<Inbox>, runs: &Element, run: Run, title: &str, id: &str, text: &str) {
    let row = element("div", &[("class", "row")], None);
    append(runs, &element("strong", &[], Some(title)));
    append(runs, &row);
    let inputs: Vec<HtmlInputElement> = run
        .fields()
        .iter()
        .map(|f| {
            append(&row, &element("label", &[("for", f.id)], Some(f.label)));
            let input: HtmlInputElement = typed(
                "input",
                &[
                    ("type", "number"),
                    ("id", f.id),
                    ("min", &f.min.to_string()),
                    ("max", &f.max.to_string()),
                    ("value", &f.value.to_string()),
                ],
                None,
            );
            append(&row, &input);
            input
        })
        .collect();
    let button: HtmlButtonElement = typed("button", &[("type", "button"), ("id", id)], Some(text));
    append(&row, &button);
    let inbox = Rc::clone(inbox);
    listen(&button, "click", move |_: Event| {
        let values = [0, 1, 2].map(|i| inputs[i].value_as_number());
        inbox.send(Msg::RunLearning { run, values });
    });
}

impl LearningPanel {
    /// Builds the panel into `#learning`.
    pub fn build(inbox: &Rc<Inbox>) -> Result<Self, String> {
        let section: HtmlElement = dom::by_id("learning")?;
        let runs = element("div", &[("class", "runs")], None);
        append(&section, &runs);
        run_row(
            inbox,
            &runs,
            Run::Postures,
            "Fig. 5",
            "run-fig5",
            "Run Fig. 5",
        );
        run_row(
            inbox,
            &runs,
            Run::Practice,
            "Fig. 6 (at the target)",
            "run-fig6",
            "Run Fig. 6",
        );
        let controls = element("div", &[("class", "row")], None);
        append(&runs, &controls);
        let cancel: HtmlButtonElement = typed(
            "button",
            &[("type", "button"), ("id", "cancel-learning")],
            Some("Cancel"),
        );
        append(&controls, &cancel);
        let i = Rc::clone(inbox);
        listen(&cancel, "click", move |_: Event| {
            i.send(Msg::CancelLearning)
        });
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
                // A labelled region that the keyboard can focus, so that its scrolled text
                // can be read and scrolled without a mouse.
                ("role", "region"),
                ("tabindex", "0"),
                (
                    "aria-label",
                    "The learning run's data, as reach experiment prints it",
                ),
            ],
            None,
        );
        append(&section, &data);
        Ok(Self {
            section,
            progress,
            state,
            data,
            plot: Plot::on(canvas)?,
            shown: None,
        })
    }

    /// Shows the panel (or hides it) and what `shown` says, redrawing only what changed.
    pub fn sync(&mut self, open: bool, shown: &learning::Shown) {
        self.section.set_hidden(!open);
        if self.shown.as_ref() == Some(shown) {
            return;
        }
        let (done, total) = shown.progress;
        let _ = self.progress.set_attribute("max", &total.to_string());
        let _ = self.progress.set_attribute("value", &done.to_string());
        dom::set_text(&self.state, &shown.state);
        let plot_changed = self.shown.as_ref().is_none_or(|s| s.plot != shown.plot);
        if self.shown.as_ref().is_none_or(|s| s.csv != shown.csv) {
            dom::set_text(&self.data, &shown.csv);
        }
        if plot_changed {
            match &shown.plot {
                Data::None => {}
                Data::Postures(rows) => self.plot_postures(rows),
                Data::Practice {
                    before,
                    now,
                    target,
                } => self.plot_scatter(before, now, *target),
            }
        }
        self.shown = Some(shown.clone());
    }

    fn begin(&self) -> (f64, f64) {
        let size = self.plot.begin();
        self.plot.context().set_font("11px system-ui, sans-serif");
        size
    }

    /// Fig. 5: mean cycles and first-cycle error against log m.
    fn plot_postures(&self, rows: &[(f64, f64, f64)]) {
        let (w, h) = self.begin();
        let c = self.plot.context();
        let (left, right, top, bottom) = (34.0, w - 40.0, 32.0, h - 30.0);
        let (lo, hi) = (10f64.log10(), 10_000f64.log10());
        let x = |m: f64| left + (right - left) * (m.log10() - lo) / (hi - lo);
        let top_cycles = rows.iter().map(|r| r.1).fold(1.0, f64::max);
        let top_error = rows.iter().map(|r| r.2).fold(1.0, f64::max);
        c.set_fill_style_str(&palette::MUTED.css());
        // One label a line, so that they never overlap however narrow the chart.
        let _ = c.fill_text("■ solid: mean cycles (left axis)", 6.0, 12.0);
        let _ = c.fill_text("● dashed: first-cycle error, cm (right axis)", 6.0, 25.0);
        for m in [10.0, 100.0, 1000.0, 10_000.0] {
            let _ = c.fill_text(&format!("{m}"), x(m) - 8.0, bottom + 13.0);
        }
        c.set_text_align("center");
        let name = "stored postures m (log scale)";
        let _ = c.fill_text(name, (left + right) / 2.0, h - 3.0);
        c.set_text_align("right");
        let _ = c.fill_text(&format!("{top_cycles:.1}"), left - 4.0, top + 4.0);
        let _ = c.fill_text("0", left - 4.0, bottom);
        c.set_text_align("left");
        let _ = c.fill_text(&format!("{top_error:.1}"), right + 4.0, top + 4.0);
        let _ = c.fill_text("0", right + 4.0, bottom);
        frame(c, [left, right, top, bottom], true);
        for (value, top_value, colour) in [(1, top_cycles, LIMB), (2, top_error, palette::PATH)] {
            c.set_stroke_style_str(&colour.css());
            c.set_fill_style_str(&colour.css());
            c.set_line_width(2.0);
            let dashes = js_sys::Array::new();
            if value == 2 {
                dashes.push(&6.0.into());
                dashes.push(&4.0.into());
            }
            let _ = c.set_line_dash(&dashes);
            c.begin_path();
            for (i, row) in rows.iter().enumerate() {
                let v = if value == 1 { row.1 } else { row.2 };
                let (px, py) = (x(row.0), bottom - (bottom - top) * v / top_value);
                if i == 0 {
                    c.move_to(px, py);
                } else {
                    c.line_to(px, py);
                }
            }
            c.stroke();
            let _ = c.set_line_dash(&js_sys::Array::new());
            for row in rows {
                let v = if value == 1 { row.1 } else { row.2 };
                let (px, py) = (x(row.0), bottom - (bottom - top) * v / top_value);
                if value == 1 {
                    c.fill_rect(px - 3.0, py - 3.0, 6.0, 6.0);
                } else {
                    c.begin_path();
                    let _ = c.arc(px, py, 3.5, 0.0, std::f64::consts::TAU);
                    c.fill();
                }
            }
        }
    }

    /// Fig. 6: the stored hand locations before practice (grey squares) and now (blue
    /// discs), and the practised target (a vermillion ring).
    fn plot_scatter(&self, before: &[DVec2], now: &[DVec2], target: DVec2) {
        let (w, h) = self.begin();
        let c = self.plot.context();
        // The world from −45 to 125 cm forward and −50 to 130 cm up, in the room the axes
        // leave.
        let (left, right, top, bottom) = (30.0, w - 6.0, 30.0, h - 28.0);
        let scale = ((right - left) / 170.0).min((bottom - top) / 180.0);
        let to = |p: DVec2| (left + (p.x + 45.0) * scale, bottom - (p.y + 50.0) * scale);
        c.set_fill_style_str(&palette::KNOWLEDGE.css());
        for &p in before {
            let (x, y) = to(p);
            c.fill_rect(x - 1.5, y - 1.5, 3.0, 3.0);
        }
        c.set_fill_style_str(&palette::PATH.css());
        for &p in now {
            let (x, y) = to(p);
            c.begin_path();
            let _ = c.arc(x, y, 2.0, 0.0, std::f64::consts::TAU);
            c.fill();
        }
        let (x, y) = to(target);
        c.set_stroke_style_str(&palette::TARGET.css());
        c.set_line_width(2.0);
        c.begin_path();
        let _ = c.arc(x, y, 15.0 * scale, 0.0, std::f64::consts::TAU);
        c.stroke();
        c.set_fill_style_str(&palette::MUTED.css());
        let _ = c.fill_text(
            "hand locations: grey squares before practice, blue discs now; ring: 15 cm around the target",
            6.0,
            12.0,
        );
        let (x0, y0) = to(DVec2::new(-45.0, -50.0));
        let (x1, y1) = to(DVec2::new(125.0, 130.0));
        frame(c, [x0, x1, y1, y0], false);
        for cm in [-40.0, 0.0, 40.0, 80.0, 120.0] {
            let (x, y) = to(DVec2::splat(cm));
            // Ticks along the frame, which holds every hand location drawn.
            c.set_text_align("center");
            let _ = c.fill_text(&format!("{cm:.0}"), x, y0 + 12.0);
            c.set_text_align("right");
            let _ = c.fill_text(&format!("{cm:.0}"), x0 - 3.0, y + 4.0);
        }
        c.set_text_align("center");
        let _ = c.fill_text("forward (cm)", (x0 + x1) / 2.0, y0 + 25.0);
        c.set_text_align("left");
        let _ = c.fill_text("up (cm)", 4.0, y1 - 10.0);
    }
}

/// The axes of a chart around `[left, right, top, bottom]` (CSS pixels): left and bottom, and
/// the right too where a second quantity is read against it.
fn frame(c: &CanvasRenderingContext2d, [left, right, top, bottom]: [f64; 4], right_axis: bool) {
    c.set_stroke_style_str(&SCENERY.css());
    c.set_line_width(1.0);
    c.begin_path();
    c.move_to(left, top);
    c.line_to(left, bottom);
    c.line_to(right, bottom);
    if right_axis {
        c.line_to(right, top);
    }
    c.stroke();
}
