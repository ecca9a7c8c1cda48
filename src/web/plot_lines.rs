//! The plots' lines, free of the DOM (the shell's `plots` module draws them): one per panel of
//! the figure open, so that the plots make the comparison the thesis's figure makes — Fig. 13's
//! one speed peak at a 10 % delay against two at 60 %, Fig. 16's hip angle with and without the
//! obstacle. A lone panel's line keeps its plot's own style; side by side, each panel's line
//! has a colour of the palette's and a dash of its own (so that it is told apart without its
//! colour) and is named by the panel's title in the plot's caption.

use super::figure::PanelShown;
use crate::model::movement::Trajectory;
use crate::render::Color;
use crate::render::layer::Mark;
use crate::render::reach::palette;

/// How a line is drawn: its colour, its dash pattern (dash and gap in CSS pixels; none for a
/// solid line) and the legend swatch that shows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style {
    pub colour: Color,
    pub dash: &'static [f64],
    pub mark: Mark,
}

/// Solid, dashed and dotted, each with the swatch that shows it.
const DASHES: [(&[f64], Mark); 3] = [
    (&[], Mark::Line),
    (&[7.0, 4.0], Mark::Dashed),
    (&[2.0, 3.0], Mark::Dotted),
];

/// The `k`th of three styles: the `k`th of `colours` with the `k`th dash (solid, dashed,
/// dotted), repeating after three.
pub fn style(k: usize, colours: &[Color; 3]) -> Style {
    let (dash, mark) = DASHES[k % 3];
    Style {
        colour: colours[k % 3],
        dash,
        mark,
    }
}

/// The speed plot's own line: solid, in the shoulder's colour.
pub const SPEED: Style = Style {
    colour: palette::JOINT_LINES[1],
    dash: &[],
    mark: Mark::Line,
};

/// The joint-angle plot's own line for joint `j` (hip, shoulder, elbow): the joint's colour,
/// solid, dashed and dotted.
pub fn joint(j: usize) -> Style {
    style(j, &palette::JOINT_LINES)
}

/// One line of a plot: a panel's movement, named by the panel's title.
pub struct PlotLine<'a> {
    pub name: &'static str,
    pub trajectory: &'a Trajectory,
    pub style: Style,
}

/// The lines for `panels`, left to right: a lone panel's in the plot's `own` style, else each
/// panel's in the style of its place ([`palette::PANEL_LINES`]).
pub fn lines<'a>(panels: &[PanelShown<'a>], own: Style) -> Vec<PlotLine<'a>> {
    let alone = panels.len() == 1;
    panels
        .iter()
        .enumerate()
        .map(|(k, p)| PlotLine {
            name: p.title,
            trajectory: &p.outcome.trajectory,
            style: if alone {
                own
            } else {
                style(k, &palette::PANEL_LINES)
            },
        })
        .collect()
}

/// The lines as JSON, for the plot's `data-lines` attribute that tests read: each one's name,
/// colour, dash pattern and number of speed peaks (Fig. 13B).
pub fn lines_json(lines: &[PlotLine]) -> String {
    let lines: Vec<serde_json::Value> = lines
        .iter()
        .map(|l| {
            serde_json::json!({
                "name": l.name,
                "colour": l.style.colour.css(),
                "dash": l.style.dash,
                "speed_peaks": l.trajectory.speed_peaks().len(),
            })
        })
        .collect();
    serde_json::Value::from(lines).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_styles_differ_in_both_colour_and_dash_then_repeat() {
        let styles: Vec<Style> = (0..3).map(|k| style(k, &palette::PANEL_LINES)).collect();
        for (i, a) in styles.iter().enumerate() {
            for b in &styles[i + 1..] {
                assert_ne!(a.colour, b.colour);
                assert_ne!(a.dash, b.dash);
                assert_ne!(a.mark, b.mark);
            }
        }
        assert_eq!(style(3, &palette::PANEL_LINES), styles[0]);
        assert_eq!(joint(2).colour, palette::JOINT_LINES[2]);
        assert_eq!(joint(2).mark, Mark::Dotted);
    }
}
