//! The figure for print, composed in a 2-D canvas: the drawing (drawn at print size just
//! before), its labels drawn as text where the page places them over the canvas, and under it
//! the legend of the layers drawn and the caption band (the figure's number and title, its
//! caption) — one PNG that carries all the figure says (sizes in [`print`]).

use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement, ImageBitmap};

use super::dom;
use super::figure::{Label, LabelKind, LegendEntry};
use super::print::{self, PrintCaption};

/// The page's paper and ink (`--paper` and `--ink` in web/style.css).
const PAPER: &str = "#f8f6f1";
const INK: &str = "#14213d";
/// The labels' backing, the paper at 80 % (as `.label` in web/style.css).
const LABEL_BACKING: &str = "rgba(248, 246, 241, 0.8)";
/// The colour of a leader line: the ink at the page's 70 % opacity.
const LEADER: &str = "rgba(20, 33, 61, 0.7)";
const FONT: &str = "system-ui, sans-serif";

/// `drawing` (the canvas as the drawing worker drew it) as a PNG data URL.
pub fn png(drawing: &ImageBitmap) -> Result<String, String> {
    let sheet: HtmlCanvasElement = dom::typed("canvas", &[], None);
    sheet.set_width(drawing.width());
    sheet.set_height(drawing.height());
    context(&sheet)?
        .draw_image_with_image_bitmap(drawing, 0.0, 0.0)
        .map_err(|_| "the browser could not copy the picture")?;
    sheet
        .to_data_url_with_type("image/png")
        .map_err(|_| "the browser refused to save the picture".to_owned())
}

/// `figure` (the canvas as drawn at print size) with `labels` (placed in CSS pixels, `scale`
/// print pixels each), the `legend` and the caption band under it, as a PNG data URL.
pub fn compose(
    figure: &ImageBitmap,
    labels: &[Label],
    legend: &[LegendEntry],
    scale: f64,
    caption: &PrintCaption,
) -> Result<String, String> {
    let sheet: HtmlCanvasElement = dom::typed("canvas", &[], None);
    sheet.set_width(figure.width());
    let c = context(&sheet)?;
    let width = f64::from(figure.width());
    c.set_font(&format!("{}px {FONT}", print::TEXT_PX));
    let lines = print::wrap(&caption.text, width - 2.0 * print::MARGIN_PX, |s| {
        c.measure_text(s).map_or(0.0, |m| m.width())
    });
    c.set_font(&format!("{}px {FONT}", print::LEGEND_PX));
    let items: Vec<(&LegendEntry, f64)> = legend
        .iter()
        .map(|e| (e, c.measure_text(e.label).map_or(0.0, |m| m.width())))
        .collect();
    let rows = print::legend_rows(&items, width - 2.0 * print::MARGIN_PX);
    let legend_top = f64::from(figure.height());
    let top = legend_top + print::legend_height(rows.len());
    // Sizing the canvas clears it and its context's settings: size it before drawing.
    sheet.set_height((top + print::band_height(lines.len())).ceil() as u32);
    c.set_fill_style_str(PAPER);
    c.fill_rect(0.0, 0.0, width, f64::from(sheet.height()));
    c.draw_image_with_image_bitmap(figure, 0.0, 0.0)
        .map_err(|_| "the browser could not copy the figure for print")?;
    for line in labels.iter().filter_map(Label::leader_line) {
        draw_leader(&c, line, scale);
    }
    for label in labels {
        draw_label(&c, label, scale);
    }
    draw_legend(&c, &rows, legend_top);
    draw_caption(&c, caption, &lines, top, width);
    sheet
        .to_data_url_with_type("image/png")
        .map_err(|_| "the browser refused to save the figure".to_owned())
}

fn context(canvas: &HtmlCanvasElement) -> Result<CanvasRenderingContext2d, String> {
    canvas
        .get_context("2d")
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into::<CanvasRenderingContext2d>().ok())
        .ok_or_else(|| "the browser gave no 2-D context to compose the figure in".to_owned())
}

/// A leader line as the page draws it (`.leader` in web/style.css): a thin rule, under the
/// labels, from the point a name is placed away from to its box.
fn draw_leader(c: &CanvasRenderingContext2d, [from, to]: [[f64; 2]; 2], scale: f64) {
    c.set_stroke_style_str(LEADER);
    c.set_line_width(scale);
    c.begin_path();
    c.move_to(from[0] * scale, from[1] * scale);
    c.line_to(to[0] * scale, to[1] * scale);
    c.stroke();
}

/// A label as the page shows it (`.label` in web/style.css): centred on its point, or, for
/// postures and angles, starting there; on a backing of paper; a line at a time (Fig. 20's
/// "B = target posture" and its miss).
fn draw_label(c: &CanvasRenderingContext2d, label: &Label, scale: f64) {
    let (weight, size) = match label.kind {
        LabelKind::Title => ("600 ", 14.0),
        _ => ("", 12.0),
    };
    c.set_font(&format!("{weight}{}px {FONT}", size * scale));
    let starts_at_point = label.kind.starts_at_point();
    c.set_text_align(if starts_at_point { "left" } else { "center" });
    c.set_text_baseline("middle");
    let [x, centre] = label.at.map(|v| v * scale);
    let (pad, height) = (2.0 * scale, 1.05 * size * scale);
    let count = label.text.lines().count().max(1);
    for (k, line) in label.text.lines().enumerate() {
        let y = centre + height * (k as f64 - (count - 1) as f64 / 2.0);
        let text_width = c.measure_text(line).map_or(0.0, |m| m.width());
        let left = if starts_at_point {
            x
        } else {
            x - text_width / 2.0
        };
        c.set_fill_style_str(LABEL_BACKING);
        c.fill_rect(left - pad, y - height / 2.0, text_width + 2.0 * pad, height);
        c.set_fill_style_str(INK);
        let _ = c.fill_text(line, x, y);
    }
}

/// The legend's `rows` from `top`: each layer's swatches in their colours, then its name.
fn draw_legend(c: &CanvasRenderingContext2d, rows: &[Vec<(&LegendEntry, f64)>], top: f64) {
    c.set_font(&format!("{}px {FONT}", print::LEGEND_PX));
    c.set_text_align("left");
    c.set_text_baseline("middle");
    let line = print::LEGEND_PX * print::LINE_HEIGHT;
    for (row, items) in rows.iter().enumerate() {
        let y = top + print::MARGIN_PX / 2.0 + line * (row as f64 + 0.5);
        let mut x = print::MARGIN_PX;
        for (entry, text_width) in items {
            for (_, colour) in &entry.swatches {
                c.set_fill_style_str(&colour.css());
                c.fill_rect(
                    x,
                    y - print::SWATCH_PX / 2.0,
                    print::SWATCH_PX,
                    print::SWATCH_PX,
                );
                x += print::SWATCH_PX + print::GAP_PX / 2.0;
            }
            c.set_fill_style_str(INK);
            let _ = c.fill_text(entry.label, x, y);
            x += text_width + 2.0 * print::GAP_PX;
        }
    }
}

/// The caption band from `top`: a rule, the heading, then the caption's `lines`.
fn draw_caption(
    c: &CanvasRenderingContext2d,
    caption: &PrintCaption,
    lines: &[String],
    top: f64,
    width: f64,
) {
    let m = print::MARGIN_PX;
    c.set_fill_style_str(INK);
    c.fill_rect(m, top + m / 2.0, width - 2.0 * m, 2.0);
    c.set_text_align("left");
    c.set_text_baseline("top");
    c.set_font(&format!("600 {}px {FONT}", print::HEADING_PX));
    let _ = c.fill_text(&caption.heading, m, top + m);
    c.set_font(&format!("{}px {FONT}", print::TEXT_PX));
    let mut y = top + m + print::HEADING_PX * print::LINE_HEIGHT;
    for line in lines {
        let _ = c.fill_text(line, m, y);
        y += print::TEXT_PX * print::LINE_HEIGHT;
    }
}
