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
                    errors,
                } => self.plot_scatter(before, now, *target, *errors),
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
        // The sizes run, with half a size step's room each side (10 to 10,000 before any).
        let sizes = rows.iter().map(|r| r.0);
        let smallest = sizes.clone().fold(f64::INFINITY, f64::min);
        let largest = sizes.fold(0.0, f64::max);
        let (lo, hi) = if rows.is_empty() {
            (1.0, 4.0)
        } else {
            ((smallest / 1.5).log10(), (largest * 1.5).log10())
        };
        let x = |m: f64| left + (right - left) * (m.log10() - lo) / (hi - lo);
        let top_cycles = rows.iter().map(|r| r.1).fold(1.0, f64::max);
        let top_error = rows.iter().map(|r| r.2).fold(1.0, f64::max);
        c.set_fill_style_str(&palette::MUTED.css());
        // One label a line, so that they never overlap however narrow the chart.
        let _ = c.fill_text("■ solid: mean cycles (left axis)", 6.0, 12.0);
        let _ = c.fill_text("● dashed: first-cycle error, cm (right axis)", 6.0, 25.0);
        // A tick at each size run, but none within 28 px of the one before.
        c.set_text_align("center");
        let mut last = f64::NEG_INFINITY;
        for row in rows {
            if x(row.0) - last >= 28.0 {
                let _ = c.fill_text(&format!("{}", row.0), x(row.0), bottom + 13.0);
                last = x(row.0);
            }
        }
        let name = "stored postures m (log scale)";
        let _ = c.fill_text(name, (left + right) / 2.0, h - 3.0);
        // Each axis at 0, half its top and its top.
        for (fraction, y) in [(0.0, bottom), (0.5, (top + bottom) / 2.0), (1.0, top)] {
            c.set_text_align("right");
            let _ = c.fill_text(
                &format!("{:.1}", top_cycles * fraction),
                left - 4.0,
                y + 4.0,
            );
            c.set_text_align("left");
            let _ = c.fill_text(
                &format!("{:.1}", top_error * fraction),
                right + 4.0,
                y + 4.0,
            );
        }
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

    /// Fig. 6 as the thesis draws it: the stored hand locations before practice (panel A,
    /// grey squares) and now (panel B, blue discs), side by side at one scale, each with the
    /// practised target (a vermillion ring 15 cm in radius); over them, the first-cycle error
    /// at the target before practice and now (`errors`, cm), which the thesis says falls.
    fn plot_scatter(&self, before: &[DVec2], now: &[DVec2], target: DVec2, errors: [f64; 2]) {
        let (w, h) = self.begin();
        let c = self.plot.context();
        let (top, bottom) = (54.0, h - 28.0);
        let width = ((w - 48.0) / 2.0).max(1.0);
        let scale = (width / 170.0).min((bottom - top) / 180.0);
        c.set_fill_style_str(&palette::MUTED.css());
        c.set_text_align("left");
        let _ = c.fill_text("hand locations; ring: 15 cm around the target", 6.0, 12.0);
        if errors.iter().all(|e| e.is_finite()) {
            let [before_error, now_error] = errors;
            let line =
                format!("first-cycle error at the target: {before_error:.2} → {now_error:.2} cm");
            let _ = c.fill_text(&line, 6.0, 25.0);
        }
        let panels = [("A: before practice", before, true), ("B: now", now, false)];
        for (k, (title, points, squares)) in panels.into_iter().enumerate() {
            let left = 30.0 + k as f64 * (width + 12.0);
            let panel = ScatterPanel {
                left,
                bottom,
                scale,
            };
            panel.draw(c, points, squares, target);
            panel.axes(c, title, k == 0);
        }
    }
}

/// One of Fig. 6's two scatter panels: the world from −45 to 125 cm forward and −50 to 130 cm
/// up, from `left` to the right and from `bottom` up (CSS px), at `scale` px per cm.
struct ScatterPanel {
    left: f64,
    bottom: f64,
    scale: f64,
}

impl ScatterPanel {
    fn to(&self, p: DVec2) -> (f64, f64) {
        (
            self.left + (p.x + 45.0) * self.scale,
            self.bottom - (p.y + 50.0) * self.scale,
        )
    }

    /// The hand locations (grey squares, or blue discs) and the target's ring, clipped to the
    /// panel's frame (a few hands lie behind the hip, beyond −45 cm).
    fn draw(&self, c: &CanvasRenderingContext2d, points: &[DVec2], squares: bool, target: DVec2) {
        let (x0, y0) = self.to(DVec2::new(-45.0, -50.0));
        let (x1, y1) = self.to(DVec2::new(125.0, 130.0));
        c.save();
        c.begin_path();
        c.rect(x0, y1, x1 - x0, y0 - y1);
        c.clip();
        let colour = if squares {
            palette::KNOWLEDGE
        } else {
            palette::PATH
        };
        c.set_fill_style_str(&colour.css());
        for &p in points {
            let (x, y) = self.to(p);
            if squares {
                c.fill_rect(x - 1.5, y - 1.5, 3.0, 3.0);
            } else {
                c.begin_path();
                let _ = c.arc(x, y, 2.0, 0.0, std::f64::consts::TAU);
                c.fill();
            }
        }
        let (x, y) = self.to(target);
        c.set_stroke_style_str(&palette::TARGET.css());
        c.set_line_width(2.0);
        c.begin_path();
        let _ = c.arc(x, y, 15.0 * self.scale, 0.0, std::f64::consts::TAU);
        c.stroke();
        c.restore();
    }

    /// The panel's title over it, its frame, the forward ticks under it and, on the first
    /// panel (`up`), the upward ticks left of it; each axis named with its unit.
    fn axes(&self, c: &CanvasRenderingContext2d, title: &str, up: bool) {
        let (x0, y0) = self.to(DVec2::new(-45.0, -50.0));
        let (x1, y1) = self.to(DVec2::new(125.0, 130.0));
        c.set_fill_style_str(&palette::MUTED.css());
        c.set_text_align("center");
        let _ = c.fill_text(title, (x0 + x1) / 2.0, y1 - 6.0);
        frame(c, [x0, x1, y1, y0], false);
        for cm in [-40.0, 40.0, 120.0] {
            let (x, y) = self.to(DVec2::splat(cm));
            // Panel B's −40 would run into panel A's 120, 12 px to its left: the panels share
            // one scale, so B is read from 40.
            if up || cm > 0.0 {
                c.set_text_align("center");
                let _ = c.fill_text(&format!("{cm:.0}"), x, y0 + 12.0);
            }
            if up {
                c.set_text_align("right");
                let _ = c.fill_text(&format!("{cm:.0}"), x0 - 3.0, y + 4.0);
            }
        }
        c.set_text_align("center");
        let _ = c.fill_text("forward (cm)", (x0 + x1) / 2.0, y0 + 25.0);
        if up {
            // Over the upward ticks, a line above the panel's title (centred over the panel),
            // which it would run into on a narrow chart.
            c.set_text_align("left");
            let _ = c.fill_text("up (cm)", 4.0, y1 - 18.0);
        }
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
