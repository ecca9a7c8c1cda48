//! The layers as data: one table of what each layer is called (in the page's checkboxes, its
//! links and its tests), how the legend describes it and the colour and mark its swatch shows.
//! The presets, the link, the controls, the legend in the drawing and the benchmark all go
//! through it.

use super::Color;
use super::reach::{Layers, palette};
use super::scene::LIMB;

/// One layer of the scene.
pub struct Layer {
    /// The name in links and element ids (`layer-<name>`).
    pub name: &'static str,
    /// What the legend says it shows.
    pub label: &'static str,
    /// The legend swatch's colour: the layer's main colour in the scene.
    pub colour: Color,
    /// How the layer draws, so that the legend's swatch shows the same pattern and colour is
    /// never the only cue.
    pub mark: Mark,
    pub get: fn(&Layers) -> bool,
    pub set: fn(&mut Layers, bool),
}

/// A row of the table: the layer whose flag is `Layers::$name`.
macro_rules! layer {
    ($name:ident, $label:literal, $colour:expr, $mark:ident) => {
        Layer {
            name: stringify!($name),
            label: $label,
            colour: $colour,
            mark: Mark::$mark,
            get: |l| l.$name,
            set: |l, on| l.$name = on,
        }
    };
}

/// How a layer draws: what its legend swatch shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mark {
    /// A solid line.
    Line,
    /// A dashed line.
    Dashed,
    /// A dotted line.
    Dotted,
    /// Dots.
    Dots,
    /// A filled shape with an edge.
    Block,
    /// Thin copies of the figure.
    Ghost,
    /// The figure itself: thick segments.
    Figure,
    /// A ring.
    Ring,
    /// Lines and diamonds (the construction).
    Diamond,
    /// Arcs, one per joint, in the joints' colours.
    Arcs,
    /// Discs above and diamonds below, in the two classes' colours.
    Classes,
    /// A bar with ticks at its ends.
    Bar,
}

impl Mark {
    /// The name the page's style sheet knows the swatch by (`mark-<name>`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Line => "line",
            Self::Dashed => "dashed",
            Self::Dotted => "dotted",
            Self::Dots => "dots",
            Self::Block => "block",
            Self::Ghost => "ghost",
            Self::Figure => "figure",
            Self::Ring => "ring",
            Self::Diamond => "diamond",
            Self::Arcs => "arcs",
            Self::Classes => "classes",
            Self::Bar => "bar",
        }
    }
}

/// Every layer, in the order the page lists them; those added later come last, so that old
/// links of one digit per layer still read.
pub const LAYERS: [Layer; 17] = [
    layer!(
        knowledge,
        "stored hand locations (size: weight)",
        palette::KNOWLEDGE,
        Dots
    ),
    layer!(obstacles, "obstacles", palette::OBSTACLE_EDGE, Block),
    layer!(
        construction,
        "JTO lines, beams, via-point lines, via points",
        palette::CONSTRUCTION,
        Diamond
    ),
    layer!(attempts, "every movement tried", palette::ATTEMPT, Dotted),
    layer!(
        straight,
        "straight move and its collision (×)",
        palette::STRAIGHT,
        Dashed
    ),
    layer!(
        ghosts,
        "start, via and target postures",
        palette::GOAL,
        Ghost
    ),
    layer!(strobe, "strobe of the movement", palette::STROBE, Ghost),
    layer!(path, "hand path", palette::PATH, Line),
    layer!(target, "target", palette::TARGET, Ring),
    layer!(figure, "figure", LIMB, Figure),
    layer!(
        refinement,
        "hand locations instance generation kept",
        palette::REFINED,
        Dots
    ),
    layer!(
        truth,
        "ground truth: the check's postures A and B, or its path",
        palette::TRUTH,
        Ghost
    ),
    layer!(
        angles,
        "joint angles θ1, θ2, θ3",
        palette::JOINT_LINES[1],
        Arcs
    ),
    layer!(
        classes,
        "stored postures above / below the JTO line",
        palette::ABOVE,
        Classes
    ),
    layer!(
        within,
        "obstacle's part within reach",
        palette::WITHIN,
        Dashed
    ),
    layer!(scale, "scale bar: 10 cm", palette::SCALE, Bar),
    layer!(
        reaching,
        "postures that put the hand on the target",
        palette::TRUTH,
        Ghost
    ),
];

/// The layers on in `a` or in `b`.
pub fn union(a: Layers, b: Layers) -> Layers {
    let mut both = a;
    for layer in &LAYERS {
        if (layer.get)(&b) {
            (layer.set)(&mut both, true);
        }
    }
    both
}

/// The layer called `name`.
pub fn layer_named(name: &str) -> Option<&'static Layer> {
    LAYERS.iter().find(|l| l.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_layer_switches_its_own_flag_only() {
        for (i, layer) in LAYERS.iter().enumerate() {
            let mut layers = Layers::NONE;
            (layer.set)(&mut layers, true);
            let on: Vec<bool> = LAYERS.iter().map(|l| (l.get)(&layers)).collect();
            assert_eq!(on.iter().filter(|&&b| b).count(), 1, "{}", layer.name);
            assert!(on[i], "{}", layer.name);
        }
        let mut all = Layers::NONE;
        LAYERS.iter().for_each(|l| (l.set)(&mut all, true));
        assert_eq!(all, Layers::ALL, "the table covers every layer");
    }
}
