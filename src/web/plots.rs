//! The two plots under the scene, drawn with the canvas's 2-D context: the hand's speed over
//! time with its peaks marked (thesis Fig. 13B) and the joint angles over time, each with a
//! cursor at the time shown.

use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use super::dom;
use crate::model::movement::Trajectory;
use crate::render::Color;
use crate::render::reach::palette;
use crate::render::scene::{JOINT, SCENERY};

const SPEED_COLOUR: Color = palette::JOINT_LINES[1];

/// A plot canvas and its context.
pub struct Plot {
    canvas: HtmlCanvasElement,
    context: CanvasRenderingContext2d,
}

impl Plot {
    /// The plot in the canvas with `id`.
    pub fn find(id: &str) -> Result<Self, String> {
        Self::on(dom::by_id(id)?)
    }

    /// A plot in `canvas`.
    pub fn on(canvas: HtmlCanvasElement) -> Result<Self, String> {
        let context = canvas
            .get_context("2d")
            .ok()
            .flatten()
            .and_then(|c| c.dyn_into::<CanvasRenderingContext2d>().ok())
            .ok_or("the browser gave no 2-D context for the plots")?;
        Ok(Self { canvas, context })
    }

    /// The canvas's 2-D context.
    pub fn context(&self) -> &CanvasRenderingContext2d {
        &self.context
    }

    /// Sizes the canvas to its displayed size and clears it; returns its size in CSS pixels.
    pub fn begin(&self) -> (f64, f64) {
        let (w, h) = dom::physical_size(&self.canvas);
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

    /// The hand's speed over time, its peaks circled, and a cursor at `time_ms`.
    pub fn speed(&self, trajectory: &Trajectory, time_ms: f64) {
        let (w, h) = self.begin();
        let times: Vec<f64> = trajectory.samples.iter().map(|s| s.t_ms).collect();
        let speed = trajectory.contact_speed();
        let top = speed.iter().copied().fold(0.0, f64::max).max(1.0);
        let frame = Frame::new(
            w,
            h,
            times.last().copied().unwrap_or(0.0).max(1.0),
            0.0,
            top,
        );
        frame.axes(&self.context, &format!("{top:.0} cm/s"));
        frame.line(&self.context, &times, &speed, SPEED_COLOUR);
        self.context.set_stroke_style_str(&SPEED_COLOUR.css());
        for i in trajectory.speed_peaks() {
            let (x, y) = frame.at(times[i], speed[i]);
            self.context.begin_path();
            let _ = self.context.arc(x, y, 4.0, 0.0, std::f64::consts::TAU);
            self.context.stroke();
        }
        frame.cursor(&self.context, time_ms);
    }

    /// The hip, shoulder and elbow angles over time, and a cursor at `time_ms`.
    pub fn angles(&self, trajectory: &Trajectory, time_ms: f64) {
        let (w, h) = self.begin();
        let times: Vec<f64> = trajectory.samples.iter().map(|s| s.t_ms).collect();
        let angles: Vec<[f64; 3]> = trajectory.samples.iter().map(|s| s.posture.0).collect();
        let low = angles
            .iter()
            .flatten()
            .copied()
            .fold(f64::INFINITY, f64::min);
        let high = angles
            .iter()
            .flatten()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        let (low, high) = if high - low < 10.0 {
            (low - 5.0, high + 5.0)
        } else {
            (low, high)
        };
        let frame = Frame::new(
            w,
            h,
            times.last().copied().unwrap_or(0.0).max(1.0),
            low,
            high,
        );
        frame.axes(&self.context, &format!("{low:.0}° … {high:.0}°"));
        for (j, colour) in palette::JOINT_LINES.into_iter().enumerate() {
            let values: Vec<f64> = angles.iter().map(|a| a[j]).collect();
            frame.line(&self.context, &times, &values, colour);
        }
        frame.cursor(&self.context, time_ms);
    }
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
    fn new(w: f64, h: f64, duration: f64, low: f64, high: f64) -> Self {
        Self {
            left: 6.0,
            right: w - 6.0,
            top: 14.0,
            bottom: h - 14.0,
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

    fn axes(&self, c: &CanvasRenderingContext2d, scale: &str) {
        c.set_stroke_style_str(&SCENERY.css());
        c.set_line_width(1.0);
        c.begin_path();
        c.move_to(self.left, self.top);
        c.line_to(self.left, self.bottom);
        c.line_to(self.right, self.bottom);
        c.stroke();
        c.set_fill_style_str(&palette::MUTED.css());
        c.set_font("11px system-ui, sans-serif");
        let _ = c.fill_text(scale, self.left + 4.0, self.top - 3.0);
        let _ = c.fill_text(
            &format!("{:.0} ms", self.duration),
            self.right - 50.0,
            self.bottom + 12.0,
        );
    }

    /// The line through the values, one point per pixel column at most, handed to the canvas
    /// as one SVG path rather than a call per point.
    fn line(&self, c: &CanvasRenderingContext2d, times: &[f64], values: &[f64], colour: Color) {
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
            c.set_stroke_style_str(&colour.css());
            c.set_line_width(1.5);
            c.stroke_with_path(&path);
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
