//! A figure for print: the size it is drawn at (A4's width at 300 dpi), the words of its caption
//! band (the figure's number, title and caption), and how they break into lines. The shell
//! draws the figure at this size, puts the labels and the caption band under it, and offers it
//! as a PNG (`Effect::SaveFigure`); this half is plain data, so that it is tested natively.

use super::figure::LegendEntry;
use super::presets::presets;
use super::state::State;

/// The print resolution, in dots per inch.
pub const DPI: f64 = 300.0;

/// The width of a figure for print, in pixels: A4's 210 mm at [`DPI`].
pub const PRINT_WIDTH_PX: u32 = 2480;

/// The caption band's margin, its heading's and its text's font sizes, in print pixels
/// (12 pt and 10 pt at [`DPI`]).
pub const MARGIN_PX: f64 = 80.0;
pub const HEADING_PX: f64 = 50.0;
pub const TEXT_PX: f64 = 42.0;
/// The caption band's line height, as a multiple of the font size.
pub const LINE_HEIGHT: f64 = 1.35;
/// The legend's font size, its swatches' side and the gap between its items, in print pixels.
pub const LEGEND_PX: f64 = 34.0;
pub const SWATCH_PX: f64 = 26.0;
pub const GAP_PX: f64 = 24.0;

/// The size of the figure for print, in pixels, and the print pixels per CSS pixel, for a
/// canvas of `size` physical pixels at `pixel_ratio` physical pixels per CSS pixel: as wide as
/// [`PRINT_WIDTH_PX`], as tall as the canvas's shape gives.
pub fn print_size(size: [u32; 2], pixel_ratio: f64) -> ([u32; 2], f64) {
    let css = size.map(|s| f64::from(s.max(1)) / pixel_ratio.max(f64::MIN_POSITIVE));
    let scale = f64::from(PRINT_WIDTH_PX) / css[0];
    let height = (css[1] * scale).round().max(1.0) as u32;
    ([PRINT_WIDTH_PX, height], scale)
}

/// The caption band's words: a heading and the caption.
#[derive(Clone, Debug, PartialEq)]
pub struct PrintCaption {
    pub heading: String,
    pub text: String,
}

/// What the caption band of the figure shown says: the open figure's number, title and
/// caption; with no figure open, Reach's name and the status line.
pub fn caption(state: &State) -> PrintCaption {
    match state.preset() {
        Some((i, _)) => {
            let p = &presets()[i];
            PrintCaption {
                heading: format!("Fig. {}: {}", p.figure, p.title),
                text: p.caption.clone(),
            }
        }
        None => PrintCaption {
            heading: "Reach".to_owned(),
            text: state.status_line().0,
        },
    }
}

/// `text` broken between words into lines no wider than `width` by `measure` (a word wider
/// than `width` stands on a line of its own).
pub fn wrap(text: &str, width: f64, measure: impl Fn(&str) -> f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let longer = if line.is_empty() {
            word.to_owned()
        } else {
            format!("{line} {word}")
        };
        if line.is_empty() || measure(&longer) <= width {
            line = longer;
        } else {
            lines.push(std::mem::replace(&mut line, word.to_owned()));
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// The legend's items (each with its swatches and its text's width) in rows no wider than
/// `width`, in order.
pub fn legend_rows<'a>(
    items: &[(&'a LegendEntry, f64)],
    width: f64,
) -> Vec<Vec<(&'a LegendEntry, f64)>> {
    let item_width = |(entry, text): &(&LegendEntry, f64)| {
        entry.swatches.len() as f64 * (SWATCH_PX + GAP_PX / 2.0) + text + 2.0 * GAP_PX
    };
    let mut rows: Vec<Vec<(&LegendEntry, f64)>> = Vec::new();
    let mut used = 0.0;
    for item in items {
        let w = item_width(item);
        match rows.last_mut() {
            Some(row) if used + w <= width => row.push(*item),
            _ => {
                rows.push(vec![*item]);
                used = 0.0;
            }
        }
        used += w;
    }
    rows
}

/// The legend's height for `rows` rows, in print pixels (none without a legend).
pub fn legend_height(rows: usize) -> f64 {
    if rows == 0 {
        return 0.0;
    }
    MARGIN_PX / 2.0 + LEGEND_PX * LINE_HEIGHT * rows as f64
}

/// The caption band's height for `lines` lines of text under the heading, in print pixels.
pub fn band_height(lines: usize) -> f64 {
    2.0 * MARGIN_PX + (HEADING_PX + TEXT_PX * lines as f64) * LINE_HEIGHT
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::web::state::Msg;

    #[test]
    fn a_figure_prints_at_a4_width_and_300_dpi_with_the_canvas_shape() {
        let (size, scale) = print_size([2560, 1600], 2.0);
        assert_eq!(size, [2480, 1550]);
        assert!((scale - 2480.0 / 1280.0).abs() < 1e-12);
        assert!((f64::from(PRINT_WIDTH_PX) / DPI * 25.4 - 210.0).abs() < 0.1);
    }

    #[test]
    fn text_breaks_between_words_within_the_width() {
        let measure = |s: &str| s.chars().count() as f64;
        let lines = wrap("one two three four  five", 9.0, measure);
        assert_eq!(lines, vec!["one two", "three", "four five"]);
        assert_eq!(wrap("", 9.0, measure), Vec::<String>::new());
        assert_eq!(
            wrap("a extraordinarily b", 5.0, measure),
            ["a", "extraordinarily", "b"]
        );
        assert!(band_height(3) > band_height(2));
    }

    #[test]
    fn the_legend_flows_into_rows_within_the_width() {
        let entries = crate::web::figure::legend(crate::render::reach::Layers::FIRST, &[], &[]);
        assert!(entries.len() >= 3);
        let items: Vec<(&LegendEntry, f64)> = entries.iter().map(|e| (e, 300.0)).collect();
        let one_each = legend_rows(&items, 1.0);
        assert_eq!(
            one_each.len(),
            items.len(),
            "an item wider than the row stands alone"
        );
        let wide = legend_rows(&items, 1e6);
        assert_eq!(wide.len(), 1);
        assert_eq!(wide[0].len(), items.len());
        assert_eq!(legend_height(0), 0.0);
        assert!(legend_height(2) > legend_height(1));
    }

    #[test]
    fn the_caption_band_names_the_figure_open_or_says_the_status() {
        let mut state = State::open("", "test", || 0.0);
        assert_eq!(caption(&state).heading, "Reach");
        assert_eq!(caption(&state).text, state.status_line().0);
        state.update(Msg::Preset {
            index: 15,
            variant: 0,
        });
        let shown = caption(&state);
        assert_eq!(shown.heading, "Fig. 16: A small and a large obstacle");
        assert_eq!(shown.text, presets()[15].caption);
    }
}
