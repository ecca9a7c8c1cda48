//! The two plots under the scene, drawn with the canvas's 2-D context: the hand's speed over
//! time with its peaks marked (thesis Fig. 13B) and the joint angles over time as three small
//! plots, one per joint with its own scale (the hip's few degrees would otherwise lie flat
//! under the shoulder's sweep), each with named axes, their ranges and units, and a cursor at
//! the time shown. With a figure of several panels open, each plot has a line per panel
//! ([`plot_lines`]), named in its caption, so that the panels' movements are compared.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, Element, HtmlCanvasElement};

use super::dom;
use super::figure::PanelShown;
use super::plot_lines::{self, PlotLine, Style};
use crate::render::Color;
use crate::render::reach::palette;
use crate::render::scene::{JOINT, SCENERY};

/// A canvas's displayed size in physical pixels, kept between draws: `None` until measured,
/// then set from the page's resize observer's entries (`shell.rs`), so that a draw never forces
/// the browser to lay the page out.
pub type KeptSize = Rc<Cell<Option<(u32, u32)>>>;

/// A plot canvas and its context.
pub struct Plot {
    canvas: HtmlCanvasElement,
    context: CanvasRenderingContext2d,
    /// The canvas's size, where it is kept between draws ([`Plot::keep_size`]).
    kept: Option<KeptSize>,
    /// The plot's caption, what it says alone, and the key it shows now.
    caption: Option<Caption>,
}

/// A plot's caption: its own words alone, those words and the key to the panels' lines when
/// the plot compares panels.
struct Caption {
    element: Element,
    own: String,
    /// What the caption and the canvas's `data-lines` say now (written only when it changes).
    shown: RefCell<(String, String)>,
}

impl Plot {
    /// The plot in the canvas with `id`, captioned by the element after it.
    pub fn find(id: &str) -> Result<Self, String> {
        let mut plot = Self::on(dom::by_id(id)?)?;
        plot.caption = plot.canvas.next_element_sibling().map(|element| Caption {
            own: element.inner_html(),
            element,
            shown: RefCell::default(),
        });
        Ok(plot)
    }

    /// A plot in `canvas`.
    pub fn on(canvas: HtmlCanvasElement) -> Result<Self, String> {
        let context = canvas
            .get_context("2d")
            .ok()
            .flatten()
            .and_then(|c| c.dyn_into::<CanvasRenderingContext2d>().ok())
            .ok_or("the browser gave no 2-D context for the plots")?;
        Ok(Self {
            canvas,
            context,
            kept: None,
            caption: None,
        })
    }

    /// Keeps the canvas's size between draws, so that drawing reads no layout (a read after
    /// the page changed forces the browser to lay it out at once, and again at the frame's
    /// end); the size is measured again at the first draw after the returned cell is cleared,
    /// which whoever watches the canvas's resizes does.
    pub fn keep_size(&mut self) -> KeptSize {
        Rc::clone(self.kept.get_or_insert_with(Rc::default))
    }

    /// The canvas's displayed size in physical pixels: the kept one, else measured.
    fn size(&self) -> (u32, u32) {
        let Some(kept) = &self.kept else {
            return dom::physical_size(&self.canvas);
        };
        let size = kept
            .get()
            .unwrap_or_else(|| dom::physical_size(&self.canvas));
        kept.set(Some(size));
        size
    }

    /// The plot's canvas.
    pub fn canvas(&self) -> &HtmlCanvasElement {
        &self.canvas
    }

    /// The canvas's 2-D context.
    pub fn context(&self) -> &CanvasRenderingContext2d {
        &self.context
    }

    /// Sizes the canvas to its displayed size and clears it; returns its size in CSS pixels.
    pub fn begin(&self) -> (f64, f64) {
        let (w, h) = self.size();
        if self.canvas.width() != w || self.canvas.height() != h {
            self.canvas.set_width(w);
            self.canvas.set_height(h);
        }
        let ratio = dom::pixel_ratio();
        let c = &self.context;
        let _ = c.set_transform(ratio, 0.0, 0.0, ratio, 0.0, 0.0);
        let (w, h) = (f64::from(w) / ratio, f64::from(h) / ratio);
        c.clear_rect(0.0, 0.0, w, h);
        (w, h)
    }

    /// The hand's speed over time in each of `panels`, its peaks circled, and a cursor at
    /// `time_ms`.
    pub fn speed(&self, panels: &[PanelShown], time_ms: f64) {
        let (w, h) = self.begin();
        let lines = plot_lines::lines(panels, plot_lines::SPEED);
        let speeds: Vec<Vec<f64>> = lines.iter().map(|l| l.trajectory.contact_speed()).collect();
        // An eighth above the fastest speed, so that a peak's circle stays clear of the
        // axis's name above the plotting area.
        let top = speeds
            .iter()
            .flatten()
            .copied()
            .fold(0.0, f64::max)
            .max(1.0)
            * 1.125;
        let frame = Frame::new([0.0, w], [14.0, h - 16.0], duration(&lines), [0.0, top]);
        frame.value_axis(&self.context, "hand speed (cm/s)", axis_colour(&lines));
        frame.time_axis(&self.context);
        for (line, speed) in lines.iter().zip(&speeds) {
            let times = times(line);
            frame.line(&self.context, &times, speed, line.style);
            self.context.set_stroke_style_str(&line.style.colour.css());
            for i in line.trajectory.speed_peaks() {
                let (x, y) = frame.at(times[i], speed[i]);
                self.context.begin_path();
                let _ = self.context.arc(x, y, 4.0, 0.0, std::f64::consts::TAU);
                self.context.stroke();
            }
        }
        frame.cursor(&self.context, time_ms);
        self.key(
            &lines,
            "Hand speed (cm/s) over time, peaks marked, a line per panel",
        );
    }

    /// The hip, shoulder and elbow angles over time in each of `panels`, one small plot per
    /// joint with its own scale, stacked with the time axis under the last, and a cursor at
    /// `time_ms`.
    pub fn angles(&self, panels: &[PanelShown], time_ms: f64) {
        let (w, h) = self.begin();
        let band = (h - 16.0) / 3.0;
        for (j, name) in JOINT_NAMES.into_iter().enumerate() {
            let lines = plot_lines::lines(panels, plot_lines::joint(j));
            let values: Vec<Vec<f64>> = lines
                .iter()
                .map(|l| {
                    l.trajectory
                        .samples
                        .iter()
                        .map(|s| s.posture.0[j])
                        .collect()
                })
                .collect();
            let top = band * j as f64 + 12.0;
            let frame = Frame::new(
                [0.0, w],
                [top, top + band - 14.0],
                duration(&lines),
                range(values.iter().flatten().copied()),
            );
            frame.value_axis(&self.context, name, axis_colour(&lines));
            for (line, values) in lines.iter().zip(&values) {
                frame.line(&self.context, &times(line), values, line.style);
            }
            frame.cursor(&self.context, time_ms);
            if j == 2 {
                frame.time_axis(&self.context);
            }
        }
        let lines = plot_lines::lines(panels, plot_lines::joint(0));
        self.key(
            &lines,
            "Joint angles (°) over time, each on its own scale, a line per panel",
        );
    }

    /// With several `lines`, says in the caption which line is which panel's (after `words`),
    /// else gives the caption's own words; and tells tests the lines drawn (`data-lines`).
    fn key(&self, lines: &[PlotLine], words: &str) {
        let Some(caption) = &self.caption else {
            return;
        };
        let html = if lines.len() > 1 {
            let items: String = lines.iter().map(key_item).collect();
            format!("{words}: {items}")
        } else {
            caption.own.clone()
        };
        let described = plot_lines::lines_json(lines);
        let mut shown = caption.shown.borrow_mut();
        if shown.0 != html {
            caption.element.set_inner_html(&html);
            shown.0 = html;
        }
        if shown.1 != described {
            let _ = self.canvas.set_attribute("data-lines", &described);
            shown.1 = described;
        }
    }
}

/// A line's swatch and its panel's title, for a plot's caption.
fn key_item(line: &PlotLine) -> String {
    format!(
        "<span class=\"plot-key\"><span class=\"mark mark-{}\" style=\"--mark:{}\"></span>{}</span>",
        line.style.mark.name(),
        line.style.colour.css(),
        line.name.replace('&', "&amp;").replace('<', "&lt;")
    )
}

/// The value axis's name in the line's colour when there is one line, else in ink (the
/// lines' colours are the panels').
fn axis_colour(lines: &[PlotLine]) -> Color {
    match lines {
        [line] => line.style.colour,
        _ => JOINT,
    }
}

/// A line's sample times.
fn times(line: &PlotLine) -> Vec<f64> {
    line.trajectory.samples.iter().map(|s| s.t_ms).collect()
}

/// The names of the joint-angle plots, with their unit.
const JOINT_NAMES: [&str; 3] = ["θ1 hip (°)", "θ2 shoulder (°)", "θ3 elbow (°)"];

/// The plots' time span: the longest of the lines' movements, at least 1 ms.
fn duration(lines: &[PlotLine]) -> f64 {
    lines
        .iter()
        .map(|l| l.trajectory.samples.last().map_or(0.0, |s| s.t_ms))
        .fold(1.0, f64::max)
}

/// The range a joint's plot shows: its values' range, widened to at least 10° about their
/// middle so that a joint that hardly moves is not blown up to fill its plot.
fn range(values: impl Iterator<Item = f64>) -> [f64; 2] {
    let (low, high) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(low, high), v| {
        (low.min(v), high.max(v))
    });
    if !(low.is_finite() && high.is_finite()) {
        return [0.0, 1.0];
    }
    let middle = (low + high) / 2.0;
    let half = ((high - low) / 2.0).max(5.0);
    [middle - half, middle + half]
}

/// The plotting area: time across, values up.
struct Frame {
    left: f64,
    right: f64,
    top: f64,
    bottom: f64,
    duration: f64,
    low: f64,
    high: f64,
}

impl Frame {
    /// A plotting area across `[left, right]` and down `[top, bottom]` (CSS pixels), leaving
    /// room on the left for the value axis's numbers, showing `duration` ms and the values
    /// `[low, high]`.
    fn new(
        [left, right]: [f64; 2],
        [top, bottom]: [f64; 2],
        duration: f64,
        [low, high]: [f64; 2],
    ) -> Self {
        Self {
            left: left + 34.0,
            right: right - 8.0,
            top,
            bottom: bottom.max(top + 1.0),
            duration,
            low,
            high: if high > low { high } else { low + 1.0 },
        }
    }

    fn at(&self, t: f64, v: f64) -> (f64, f64) {
        let x = self.left + (self.right - self.left) * t / self.duration;
        let y = self.bottom - (self.bottom - self.top) * (v - self.low) / (self.high - self.low);
        (x, y)
    }

    /// The value axis: a line up the left with the range's ends beside it and the quantity's
    /// name and unit above, in `colour`.
    fn value_axis(&self, c: &CanvasRenderingContext2d, name: &str, colour: Color) {
        c.set_stroke_style_str(&SCENERY.css());
        c.set_line_width(1.0);
        c.begin_path();
        c.move_to(self.left, self.top);
        c.line_to(self.left, self.bottom);
        c.line_to(self.right, self.bottom);
        c.stroke();
        c.set_font("10px system-ui, sans-serif");
        c.set_fill_style_str(&palette::MUTED.css());
        c.set_text_align("right");
        let _ = c.fill_text(
            &format!("{:.0}", self.high),
            self.left - 3.0,
            self.top + 8.0,
        );
        let _ = c.fill_text(&format!("{:.0}", self.low), self.left - 3.0, self.bottom);
        c.set_text_align("left");
        c.set_font("11px system-ui, sans-serif");
        c.set_fill_style_str(&colour.css());
        let _ = c.fill_text(name, self.left + 4.0, self.top - 2.0);
    }

    /// The time axis's name, unit and range, under the plotting area.
    fn time_axis(&self, c: &CanvasRenderingContext2d) {
        c.set_fill_style_str(&palette::MUTED.css());
        c.set_font("10px system-ui, sans-serif");
        let y = self.bottom + 11.0;
        let _ = c.fill_text("0", self.left, y);
        c.set_text_align("center");
        let _ = c.fill_text("time (ms)", (self.left + self.right) / 2.0, y);
        c.set_text_align("right");
        let _ = c.fill_text(&format!("{:.0}", self.duration), self.right, y);
        c.set_text_align("left");
    }

    /// The line through the values, one point per pixel column at most, handed to the canvas
    /// as one SVG path rather than a call per point.
    fn line(&self, c: &CanvasRenderingContext2d, times: &[f64], values: &[f64], style: Style) {
        let mut d = String::with_capacity(16 * times.len().min(2048));
        let mut last_x = f64::NEG_INFINITY;
        for (i, (&t, &v)) in times.iter().zip(values).enumerate() {
            let (x, y) = self.at(t, v);
            if i == 0 || x - last_x >= 1.0 || i + 1 == times.len() {
                d.push_str(&format!("{}{x:.1} {y:.1}", if i == 0 { 'M' } else { 'L' }));
                last_x = x;
            }
        }
        if let Ok(path) = web_sys::Path2d::new_with_path_string(&d) {
            c.set_stroke_style_str(&style.colour.css());
            c.set_line_width(2.0);
            let pattern: js_sys::Array = style.dash.iter().map(|&d| JsValue::from(d)).collect();
            let _ = c.set_line_dash(&pattern);
            c.stroke_with_path(&path);
            let _ = c.set_line_dash(&js_sys::Array::new());
        }
    }

    fn cursor(&self, c: &CanvasRenderingContext2d, time_ms: f64) {
        let (x, _) = self.at(time_ms.clamp(0.0, self.duration), self.low);
        c.set_stroke_style_str(&JOINT.css());
        c.set_line_width(1.0);
        c.begin_path();
        c.move_to(x, self.top);
        c.line_to(x, self.bottom);
        c.stroke();
    }
}
