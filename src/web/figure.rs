//! A figure on the canvas: its panels side by side, each in its own viewport under a title
//! band, and the labels that name what is drawn (panel titles, the target T, via points V1,
//! V2, …, the stored postures A, B, C with their weights, "above"/"below" on the JTO line,
//! the joint angles). Labels are plain data — a text and a position in CSS pixels from the
//! canvas's top-left corner, computed here from the model's coordinates — which the shell
//! places as HTML text over the canvas: crisp at any zoom and device pixel ratio, selectable,
//! and read by screen readers, with no glyph atlas to build (docs/model.md §9).

use glam::DVec2;

use crate::model::task::Outcome;
use crate::model::{Posture, Task};
use crate::render::View;
use crate::render::reach::Layers;

/// The height of the title band above the panels, in CSS pixels.
pub const TITLE_CSS_PX: f64 = 28.0;

/// What a label names, which the shell gives as its class (`label-<kind>`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LabelKind {
    /// A panel's title.
    Title,
    /// A point of the reach: the target T, a via point V1, V2, ….
    Point,
    /// A stored posture with its weight (Fig. 3).
    Posture,
    /// "above" or "below" on a JTO line (Fig. 9).
    Side,
    /// A joint angle's value (Fig. 2).
    Angle,
}

impl LabelKind {
    pub fn name(self) -> &'static str {
        match self {
            Self::Title => "title",
            Self::Point => "point",
            Self::Posture => "posture",
            Self::Side => "side",
            Self::Angle => "angle",
        }
    }
}

/// A text drawn over the canvas at `at` (CSS pixels from the canvas's top-left corner).
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    pub text: String,
    pub at: [f64; 2],
    pub kind: LabelKind,
}

/// The viewports of `count` panels side by side in a canvas of `size` physical pixels, below a
/// title band of `title_px`: (x, y, width, height) each.
pub fn panel_rects(count: usize, size: [u32; 2], title_px: u32) -> Vec<[u32; 4]> {
    let count = count.max(1) as u32;
    let width = (size[0] / count).max(1);
    let height = size[1].saturating_sub(title_px).max(1);
    (0..count)
        .map(|i| [i * width, title_px.min(size[1] - 1), width, height])
        .collect()
}

/// What one panel shows: its task and planned outcome, in its view, inside its viewport.
pub struct PanelShown<'a> {
    pub title: &'static str,
    pub task: &'a Task,
    pub outcome: &'a Outcome,
    pub view: View,
    pub rect: [u32; 4],
}

/// The labels of one panel, for the layers shown, at the time `time_ms`; `pixel_ratio` turns
/// the view's physical pixels into CSS pixels.
pub fn panel_labels(
    panel: &PanelShown,
    layers: Layers,
    angles: bool,
    time_ms: f64,
    pixel_ratio: f64,
) -> Vec<Label> {
    let [x, y, w, _] = panel.rect.map(f64::from);
    let css = |world: DVec2| {
        let px = panel.view.to_px(world);
        [(x + px.x) / pixel_ratio, (y + px.y) / pixel_ratio]
    };
    let mut labels = vec![Label {
        text: panel.title.to_owned(),
        at: [
            (x + w / 2.0) / pixel_ratio,
            y / pixel_ratio - TITLE_CSS_PX / 2.0,
        ],
        kind: LabelKind::Title,
    }];
    let point = |text: String, world: DVec2| Label {
        text,
        at: css(world),
        kind: LabelKind::Point,
    };
    if layers.target {
        labels.push(point("T".to_owned(), panel.task.target));
    }
    if let (true, Some(avoidance)) = (layers.construction, &panel.outcome.avoidance) {
        labels.extend(via_points(avoidance).map(|(i, p)| point(format!("V{i}"), p)));
        for step in &avoidance.via_steps {
            let (a, b) = (step.jto.hip, step.jto.center);
            let normal = (b - a).perp().normalize_or_zero() * 6.0;
            let mid = (a + b) / 2.0;
            labels.push(Label {
                text: "above".to_owned(),
                at: css(mid + normal),
                kind: LabelKind::Side,
            });
            labels.push(Label {
                text: "below".to_owned(),
                at: css(mid - normal),
                kind: LabelKind::Side,
            });
        }
    }
    if layers.knowledge {
        labels.extend(named_postures(panel, &css));
    }
    if angles {
        let sample = panel.outcome.trajectory.sample_at(time_ms);
        let posture = sample.map_or(panel.task.start, |s| s.posture);
        labels.extend(angle_labels(panel.task, &posture, &css));
    }
    labels
}

/// The via points in the order they were tried, numbered from 1: each clearance tried for an
/// obstacle gives the next (Fig. 15's V1, V2, V3).
fn via_points(
    avoidance: &crate::model::avoidance::Avoidance,
) -> impl Iterator<Item = (usize, DVec2)> + '_ {
    let mut seen: Vec<DVec2> = Vec::new();
    for a in &avoidance.attempts {
        if !seen.iter().any(|p| p.distance(a.via.point) < 1e-9) {
            seen.push(a.via.point);
        }
    }
    for s in &avoidance.via_steps {
        if !seen.iter().any(|p| p.distance(s.via.point) < 1e-9) {
            seen.push(s.via.point);
        }
    }
    seen.into_iter().enumerate().map(|(i, p)| (i + 1, p))
}

/// With a knowledge base of a few postures (Fig. 3), each stored posture named A, B, C, … at
/// its hand location with its weight in the reach.
fn named_postures(panel: &PanelShown, css: &dyn Fn(DVec2) -> [f64; 2]) -> Vec<Label> {
    const NAMED: usize = 5;
    let postures = panel.task.knowledge.postures();
    let Some(weights) = panel.outcome.weights.as_ref() else {
        return Vec::new();
    };
    if postures.len() > NAMED {
        return Vec::new();
    }
    postures
        .iter()
        .zip(weights)
        .enumerate()
        .map(|(i, (p, w))| {
            let hand = panel.task.body.contact(p, &panel.task.contact);
            let [x, y] = css(hand);
            Label {
                text: format!("{} (weight {w:.2})", char::from(b'A' + i as u8)),
                at: [x + 8.0, y],
                kind: LabelKind::Posture,
            }
        })
        .collect()
}

/// θ1, θ2 and θ3 of `posture` with their values, beside the hip, shoulder and elbow (Fig. 2).
fn angle_labels(task: &Task, posture: &Posture, css: &dyn Fn(DVec2) -> [f64; 2]) -> Vec<Label> {
    let joints = task.body.joints(posture);
    let at = [joints.0[0], joints.0[1], joints.0[2]];
    (0..3)
        .map(|j| {
            let [x, y] = css(at[j]);
            Label {
                text: format!("θ{} = {:.0}°", j + 1, posture.0[j]),
                at: [x + 10.0, y + 14.0],
                kind: LabelKind::Angle,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panels_share_the_width_below_the_title_band() {
        let rects = panel_rects(3, [1200, 800], 56);
        assert_eq!(
            rects,
            vec![[0, 56, 400, 744], [400, 56, 400, 744], [800, 56, 400, 744]]
        );
        assert_eq!(panel_rects(1, [640, 480], 0), vec![[0, 0, 640, 480]]);
    }
}
