//! The figures: each figure of the thesis as a composition of panels, drawn side by side in
//! the one canvas with a title each (the thesis's Panel A, B, …), with the layers that make its
//! point, a caption (what the thesis shows, what to look for), a question whose answer the page
//! reveals, and, for Fig. 5, 6 and 8, the tool panel that makes it live. The figures' words are
//! data, in `src/web/figures.json` (with the glossary of the model's words the captions use),
//! parsed once when the page first asks for them. Each figure panel is a file in
//! `scenarios/figures/`, compiled in, which the native figure tests (`tests/figures_*.rs`) read
//! too, so that a figure cannot drift from the claim its test asserts.

use std::sync::LazyLock;

use serde::Deserialize;

use crate::render::layer::layer_named;
use crate::render::reach::Layers;

/// A tool panel that a figure opens beside the drawing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
pub enum Panel {
    #[serde(rename = "none")]
    None,
    /// The shoulder × elbow plane with its obstacle regions (Fig. 8).
    #[serde(rename = "configuration space")]
    ConfigurationSpace,
    /// The learning runs (Fig. 5 and 6).
    #[serde(rename = "learning")]
    Learning,
}

/// What a figure's panels are framed on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
pub enum Frame {
    /// What the figure's panels draw, the same box for all of them, so that they compare at
    /// one scale ([`content_frame`](super::figure::content_frame)).
    #[default]
    #[serde(rename = "content")]
    Content,
    /// The whole work-space.
    #[serde(rename = "work-space")]
    WorkSpace,
    /// The obstacle, the hand path and the via-point construction, with a margin
    /// ([`obstacle_frame`](super::figure::obstacle_frame)): the beams, their tangent points and
    /// the via-point line of Fig. 11 and 17 lie a few centimetres apart, a few pixels in the
    /// whole work-space.
    #[serde(rename = "obstacle")]
    Obstacle,
    /// What the figure's panels draw but the stored hand locations, the same box for all of
    /// them: where the figure's postures are the point (Fig. 7, 9), the whole knowledge base
    /// left the figure a few dozen pixels tall; the stored postures are seen around it as far
    /// as the frame reaches.
    #[serde(rename = "figure")]
    Figure,
    /// The obstacle, the target and every via point tried with its construction, but not the
    /// hand path ([`via_frame`](super::figure::via_frame)): Fig. 15's via points lie a
    /// clearance step, 5 cm, apart, under 15 pixels when the frame reaches down to where the
    /// movement starts; Fig. 14's small obstacle was 40 pixels across.
    #[serde(rename = "via points")]
    ViaPoints,
}

/// One panel of a figure: a scenario drawn in its own part of the canvas under its title.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FigurePanel {
    /// The title drawn above the panel, as the thesis labels it ("A: no obstacle").
    pub title: String,
    /// The scenario file's name in `scenarios/figures/`, without `.json`.
    pub file: String,
    /// The scenario (JSON), found by `file` among [`SCENARIOS`].
    #[serde(skip)]
    pub scenario: &'static str,
    /// Another panel of the figure (its index) whose target posture this one draws too, named
    /// TP (Fig. 20: the target posture without the obstacle, its forearm through it).
    #[serde(default)]
    pub compare: Option<usize>,
}

/// The "try this" question of a figure, with the model's answer that the page reveals.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Question {
    pub ask: String,
    pub answer: String,
}

/// One figure of the thesis.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Preset {
    pub figure: u32,
    pub title: String,
    pub caption: String,
    pub question: Question,
    /// The panels, left to right; the first is the one the controls edit when the figure opens.
    pub panels: Vec<FigurePanel>,
    /// The layers the figure is seen with: their names in [`LAYERS`](crate::render::layer::LAYERS).
    #[serde(rename = "layers")]
    pub layer_names: Vec<String>,
    /// The tool panel opened beside the drawing.
    #[serde(rename = "tool")]
    pub panel: Panel,
    /// What the panels' views fit: the whole work-space unless the figure says otherwise.
    #[serde(default)]
    pub view: Frame,
}

/// A word of the model as the captions use it, with its plain meaning (docs/model.md).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Term {
    pub term: String,
    pub meaning: String,
}

/// What `src/web/figures.json` holds.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Figures {
    pub figures: Vec<Preset>,
    pub glossary: Vec<Term>,
}

/// The figures' scenario files, compiled in: `(file, JSON)`.
macro_rules! scenario_files {
    ($($file:literal),* $(,)?) => {
        [$(($file, include_str!(concat!("../../scenarios/figures/", $file, ".json")))),*]
    };
}

/// Every scenario file a figure panel may name.
pub const SCENARIOS: [(&str, &str); 30] = scenario_files![
    "fig01-edge-of-reach",
    "fig01-many-postures-one-point",
    "fig02-conventions",
    "fig03-task-demands",
    "fig03-economy",
    "fig04-hand-locations",
    "fig05-number-of-postures",
    "fig06-expertise",
    "fig07-no-obstacle",
    "fig07-obstacle-reduces-choice",
    "fig08-configuration-space",
    "fig09-partitioning",
    "fig10-straight-move-collides",
    "fig11-via-line-circle",
    "fig11-via-line-rect",
    "fig12-anticipation",
    "fig12-no-anticipation",
    "fig13-delay-10",
    "fig13-delay-60",
    "fig14-changing-the-delay",
    "fig15-moving-the-via-point",
    "fig16-no-obstacle",
    "fig16-small-obstacle",
    "fig16-large-obstacle",
    "fig17-rect",
    "fig17-circle",
    "fig18-reaching-under",
    "fig19-reaching-over",
    "fig20-insoluble",
    "fig20-without-the-obstacle",
];

/// The figures' words, as the page is built with them: `src/web/figures.json` without its
/// indentation (build.rs).
pub const FIGURES_JSON: &str = include_str!(concat!(env!("OUT_DIR"), "/figures.json"));

impl Figures {
    /// Reads the figures from `json`: each panel's file must be one of [`SCENARIOS`] and each
    /// layer one of [`LAYERS`](crate::render::layer::LAYERS); the problem names the figure and
    /// the field otherwise.
    pub fn parse(json: &str) -> Result<Self, String> {
        let mut figures: Self = serde_json::from_str(json).map_err(|e| e.to_string())?;
        for preset in &mut figures.figures {
            let fig = preset.figure;
            if let Some(unknown) = preset.layer_names.iter().find(|n| layer_named(n).is_none()) {
                return Err(format!("Fig. {fig}: layers: no layer is named {unknown:?}"));
            }
            let count = preset.panels.len();
            for (k, panel) in preset.panels.iter_mut().enumerate() {
                if panel.compare.is_some_and(|j| j >= count || j == k) {
                    return Err(format!(
                        "Fig. {fig}: panels: compare must name another of its {count} panels"
                    ));
                }
                panel.scenario = SCENARIOS
                    .iter()
                    .find(|(file, _)| *file == panel.file)
                    .map(|(_, json)| *json)
                    .ok_or(format!(
                        "Fig. {fig}: panels: no scenario file {:?}",
                        panel.file
                    ))?;
            }
        }
        Ok(figures)
    }
}

static FIGURES: LazyLock<Figures> =
    LazyLock::new(|| Figures::parse(FIGURES_JSON).expect("src/web/figures.json is tested"));

/// The presets, Fig. 1 to 20 in order.
pub fn presets() -> &'static [Preset] {
    &FIGURES.figures
}

/// The model's words as the captions use them, each with a plain meaning.
pub fn glossary() -> &'static [Term] {
    &FIGURES.glossary
}

impl Preset {
    /// The layers the figure is seen with.
    pub fn layers(&self) -> Layers {
        let mut layers = Layers::NONE;
        for name in &self.layer_names {
            let layer = layer_named(name).expect("the presets name known layers");
            (layer.set)(&mut layers, true);
        }
        layers
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Scenario;
    use crate::model::task::ReachStatus;

    /// Every figure entry of `figures.json` parses, names known layers and scenario files, and
    /// has its words; Fig. 1 to 20 in order; each shows the figure, but Fig. 15, which draws
    /// the hand paths alone, as the thesis does (the arm lay over its via points).
    #[test]
    fn every_figure_parses_with_known_layers_and_scenarios_in_order() {
        let figures = Figures::parse(FIGURES_JSON).unwrap();
        let numbers: Vec<u32> = figures.figures.iter().map(|p| p.figure).collect();
        assert_eq!(numbers, (1..=20).collect::<Vec<_>>());
        for p in &figures.figures {
            assert!(!p.panels.is_empty() && p.caption.len() > 80 && !p.title.is_empty());
            assert!(!p.question.ask.is_empty() && !p.question.answer.is_empty());
            let paths_alone = p.figure == 15;
            assert_eq!(
                p.layers().figure,
                !paths_alone,
                "Fig. {} shows the figure",
                p.figure
            );
            assert!(p.panels.iter().all(|panel| !panel.title.is_empty()));
        }
    }

    #[test]
    fn an_unknown_layer_or_scenario_file_is_refused_by_name() {
        let unknown_layer = FIGURES_JSON.replacen("\"ghosts\"", "\"ghost\"", 1);
        let err = Figures::parse(&unknown_layer).err().unwrap();
        assert_eq!(err, "Fig. 1: layers: no layer is named \"ghost\"");
        let unknown_file = FIGURES_JSON.replacen("fig02-conventions", "fig02", 1);
        let err = Figures::parse(&unknown_file).err().unwrap();
        assert_eq!(err, "Fig. 2: panels: no scenario file \"fig02\"");
        let unknown_field = FIGURES_JSON.replacen("\"tool\"", "\"tools\"", 1);
        assert!(Figures::parse(&unknown_field).is_err());
        for bad in ["\"compare\": 2", "\"compare\": 0"] {
            let json = FIGURES_JSON.replacen("\"compare\": 1", bad, 1);
            let err = Figures::parse(&json).err().unwrap();
            assert_eq!(
                err,
                "Fig. 20: panels: compare must name another of its 2 panels"
            );
        }
    }

    /// The tour never shows the same picture twice: no scenario opens two figures or two
    /// panels; every scenario file in `scenarios/figures/` is compiled in, as it is on disk,
    /// and opens exactly one panel.
    #[test]
    fn every_panel_is_a_distinct_scenario_file() {
        let panels: Vec<&FigurePanel> = presets().iter().flat_map(|p| &p.panels).collect();
        for (i, a) in panels.iter().enumerate() {
            let scenario = Scenario::from_json(a.scenario).unwrap();
            for b in &panels[i + 1..] {
                assert_ne!(
                    scenario,
                    Scenario::from_json(b.scenario).unwrap(),
                    "{} and {} show the same scenario",
                    a.file,
                    b.file
                );
            }
        }
        let dir = format!("{}/scenarios/figures", env!("CARGO_MANIFEST_DIR"));
        let on_disk = std::fs::read_dir(&dir).unwrap().count();
        assert_eq!(
            on_disk,
            SCENARIOS.len(),
            "every file in {dir} is compiled in"
        );
        for (file, json) in SCENARIOS {
            let path = format!("{dir}/{file}.json");
            assert_eq!(std::fs::read_to_string(path).unwrap(), json);
            assert_eq!(
                panels.iter().filter(|p| p.file == file).count(),
                1,
                "{file}"
            );
        }
    }

    /// Every word of the glossary is one a caption or question uses.
    #[test]
    fn the_glossary_explains_words_the_figures_use() {
        let text: String = presets()
            .iter()
            .map(|p| format!("{} {} {} ", p.caption, p.question.ask, p.question.answer))
            .collect::<String>()
            .to_lowercase()
            .replace("wd", "w_d")
            .replace('-', " ");
        for Term { term, meaning } in glossary() {
            assert!(text.contains(&term.to_lowercase()), "{term} is not used");
            assert!(meaning.len() > 30);
        }
    }

    #[test]
    fn every_preset_scenario_plans_and_only_fig20s_panel_a_is_insoluble() {
        for p in presets() {
            for panel in &p.panels {
                let label = &panel.title;
                let task = Scenario::from_json(panel.scenario)
                    .unwrap()
                    .to_task()
                    .unwrap();
                let outcome = task.plan(false).unwrap();
                let insoluble = matches!(outcome.status, ReachStatus::Insoluble(_));
                assert_eq!(
                    insoluble,
                    panel.file == "fig20-insoluble",
                    "Fig. {} {label}: {:?}",
                    p.figure,
                    outcome.status
                );
            }
        }
    }
}
