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

/// A row of the table: the layer whose flag is `Layers::$name`.
macro_rules! layer {
    ($name:ident, $label:literal, $colour:expr) => {
        Layer {
            name: stringify!($name),
            label: $label,
            colour: $colour,
            get: |l| l.$name,
            set: |l, on| l.$name = on,
        }
    };
}

/// Every layer, in the order the page lists them.
pub const LAYERS: [Layer; 12] = [
    layer!(
        knowledge,
        "stored hand locations (size: weight)",
        palette::KNOWLEDGE
    ),
    layer!(obstacles, "obstacles", palette::OBSTACLE_EDGE),
    layer!(
        construction,
        "JTO lines, beams, via points",
        palette::CONSTRUCTION
    ),
    layer!(attempts, "every movement tried", palette::ATTEMPT),
    layer!(
        straight,
        "straight move and its collision",
        palette::STRAIGHT
    ),
    layer!(ghosts, "start, via and target postures", palette::GOAL),
    layer!(strobe, "strobe of the movement", palette::STROBE),
    layer!(path, "hand path", palette::PATH),
    layer!(target, "target", palette::TARGET),
    layer!(figure, "figure", LIMB),
    layer!(
        refinement,
        "hand locations instance generation kept",
        palette::REFINED
    ),
    layer!(
        truth,
        "ground truth: the check's postures A and B, or its path",
        palette::TRUTH
    ),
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
