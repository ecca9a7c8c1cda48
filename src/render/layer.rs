//! The layers as data: one table of what each layer is called (in the page's checkboxes, its
//! links and its tests), how the legend describes it and the colour its swatch shows. The
//! presets, the link, the controls and the benchmark all go through it.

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
    pub get: fn(&Layers) -> bool,
    pub set: fn(&mut Layers, bool),
}

/// Every layer, in the order the page lists them.
pub const LAYERS: [Layer; 12] = [
    Layer {
        name: "knowledge",
        label: "stored hand locations (size: weight)",
        colour: palette::KNOWLEDGE,
        get: |l| l.knowledge,
        set: |l, on| l.knowledge = on,
    },
    Layer {
        name: "obstacles",
        label: "obstacles",
        colour: palette::OBSTACLE_EDGE,
        get: |l| l.obstacles,
        set: |l, on| l.obstacles = on,
    },
    Layer {
        name: "construction",
        label: "JTO lines, beams, via points",
        colour: palette::CONSTRUCTION,
        get: |l| l.construction,
        set: |l, on| l.construction = on,
    },
    Layer {
        name: "attempts",
        label: "every movement tried",
        colour: palette::ATTEMPT,
        get: |l| l.attempts,
        set: |l, on| l.attempts = on,
    },
    Layer {
        name: "straight",
        label: "straight move and its collision",
        colour: palette::STRAIGHT,
        get: |l| l.straight,
        set: |l, on| l.straight = on,
    },
    Layer {
        name: "ghosts",
        label: "start, via and target postures",
        colour: palette::GOAL,
        get: |l| l.ghosts,
        set: |l, on| l.ghosts = on,
    },
    Layer {
        name: "strobe",
        label: "strobe of the movement",
        colour: palette::STROBE,
        get: |l| l.strobe,
        set: |l, on| l.strobe = on,
    },
    Layer {
        name: "path",
        label: "hand path",
        colour: palette::PATH,
        get: |l| l.path,
        set: |l, on| l.path = on,
    },
    Layer {
        name: "target",
        label: "target",
        colour: palette::TARGET,
        get: |l| l.target,
        set: |l, on| l.target = on,
    },
    Layer {
        name: "figure",
        label: "figure",
        colour: LIMB,
        get: |l| l.figure,
        set: |l, on| l.figure = on,
    },
    Layer {
        name: "refinement",
        label: "hand locations instance generation kept",
        colour: palette::REFINED,
        get: |l| l.refinement,
        set: |l, on| l.refinement = on,
    },
    Layer {
        name: "truth",
        label: "ground truth: the check's postures A and B, or its path",
        colour: palette::TRUTH,
        get: |l| l.truth,
        set: |l, on| l.truth = on,
    },
];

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
