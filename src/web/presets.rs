//! The figures: each figure of the thesis as a composition of panels, drawn side by side in
//! the one canvas with a title each (the thesis's Panel A, B, …), with the layers that make its
//! point, a caption (what the thesis shows, what to look for), a question whose answer the page
//! reveals, and, for Fig. 5, 6 and 8, the tool panel that makes it live. Each figure panel is a
//! file in `scenarios/figures/`, compiled in, which the native figure tests
//! (`tests/figures_*.rs`) read too, so that a figure cannot drift from the claim its test
//! asserts.

use crate::render::layer::layer_named;
use crate::render::reach::Layers;

/// A tool panel that a figure opens beside the drawing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Panel {
    None,
    /// The shoulder × elbow plane with its obstacle regions (Fig. 8).
    ConfigurationSpace,
    /// The learning runs (Fig. 5 and 6).
    Learning,
}

/// One panel of a figure: a scenario drawn in its own part of the canvas under its title.
pub struct FigurePanel {
    /// The title drawn above the panel, as the thesis labels it ("A: no obstacle").
    pub title: &'static str,
    /// The scenario file's name in `scenarios/figures/`, without `.json`.
    pub file: &'static str,
    /// The scenario (JSON).
    pub scenario: &'static str,
}

/// The "try this" question of a figure, with the model's answer that the page reveals.
pub struct Question {
    pub ask: &'static str,
    pub answer: &'static str,
}

/// One figure of the thesis.
pub struct Preset {
    pub figure: u32,
    pub title: &'static str,
    pub caption: &'static str,
    pub question: Question,
    /// The panels, left to right; the first is the one the controls edit when the figure opens.
    pub panels: &'static [FigurePanel],
    /// The layers the figure is seen with: their names in [`LAYERS`](crate::render::layer::LAYERS),
    /// separated by spaces.
    pub layer_names: &'static str,
    pub panel: Panel,
    /// Whether the joint angles are labelled with their values (Fig. 2).
    pub angles: bool,
}

/// A panel titled `$title` showing `scenarios/figures/$file.json`.
macro_rules! panel {
    ($title:literal, $file:literal) => {
        FigurePanel {
            title: $title,
            file: $file,
            scenario: include_str!(concat!("../../scenarios/figures/", $file, ".json")),
        }
    };
}

impl Preset {
    /// The layers the figure is seen with.
    pub fn layers(&self) -> Layers {
        let mut layers = Layers::NONE;
        for name in self.layer_names.split_whitespace() {
            let layer = layer_named(name).expect("the presets name known layers");
            (layer.set)(&mut layers, true);
        }
        layers
    }
}

/// The presets, Fig. 1 to 20 in order.
pub const PRESETS: [Preset; 20] = [
    Preset {
        figure: 1,
        title: "The degrees of freedom problem",
        caption: "Many postures bring the hand to the same point. The dots are where the 600 stored postures put the hand, larger the more each weighs in this reach: several quite different postures near the target all bid, and the target posture blends them. Drag the target to the edge of reach, where only one posture will do.",
        question: Question {
            ask: "How many stored postures bid for the target in B, and how many could reach the point in A?",
            answer: "In B dozens of stored postures put the hand near the target and share the weight; in A, at the edge of reach, only one posture gets there: the torso leant as far as it goes with the arm straight.",
        },
        panels: &[
            panel!("A: at the edge of reach", "fig01-edge-of-reach"),
            panel!(
                "B: one point, many postures",
                "fig01-many-postures-one-point"
            ),
        ],
        layer_names: "knowledge ghosts path target figure",
        panel: Panel::None,
        angles: false,
    },
    Preset {
        figure: 2,
        title: "Conventions for joint angles",
        caption: "Each angle turns a segment counter-clockwise from the extension of the one before: the hip θ1 from the thigh (90° upright), the shoulder θ2 from the torso's line (180° hangs the arm down), the elbow θ3 from the upper arm's line (90° points the forearm forward). Forward kinematics adds up the angles along the chain (eq. 1–2). Drag the joints to see the angles change.",
        question: Question {
            ask: "If you bend only the hip, which angles change?",
            answer: "Only θ1: the shoulder and elbow angles are measured from the segment before, so they ride along unchanged while the whole arm turns with the torso.",
        },
        panels: &[panel!("Joint angles", "fig02-conventions")],
        layer_names: "ghosts figure",
        panel: Panel::None,
        angles: true,
    },
    Preset {
        figure: 3,
        title: "Weights follow the task demands",
        caption: "Only three stored postures: A (cheap, 4 cm short of the target), B (exactly on it but costlier) and C (far off). With the spatial error weight wd = 0.79 B weighs most; set wd to 0.21 and the cheaper A takes over. C gets almost nothing either way. The dot sizes are the weights.",
        question: Question {
            ask: "Which of A, B and C weighs most in each panel?",
            answer: "With wd = 0.79 posture B (on the target) weighs most; with wd = 0.21 the cheaper posture A does. C gets almost nothing in both.",
        },
        panels: &[
            panel!("A: accuracy matters (wd = 0.79)", "fig03-task-demands"),
            panel!("B: economy matters (wd = 0.21)", "fig03-economy"),
        ],
        layer_names: "knowledge ghosts target figure",
        panel: Panel::None,
        angles: false,
    },
    Preset {
        figure: 4,
        title: "Hand locations of 600 random postures",
        caption: "Stored postures are drawn uniformly in joint space, but their hand locations are not spread evenly: they crowd near the body and thin out toward the edge of reach. Targets out there are harder to hit with a blend, which is why feedforward correction is needed. Try another seed.",
        question: Question {
            ask: "Are the hand locations spread evenly over the work-space?",
            answer: "No: uniform in joint space is not uniform in space. They crowd near the body and thin out toward the edge of reach.",
        },
        panels: &[panel!("600 random postures", "fig04-hand-locations")],
        layer_names: "knowledge figure",
        panel: Panel::None,
        angles: false,
    },
    Preset {
        figure: 5,
        title: "More stored postures, faster and more accurate planning",
        caption: "Run Fig. 5 in the learning panel: for knowledge bases of 50 to 2000 postures it plans reaches to targets in front of the body and plots the mean number of correction cycles (planning time) and the mean error after the first cycle. Both fall as the knowledge base grows. The cycles are covert, made in planning before the one movement; switch the correction mode to overt to watch each cycle as a movement of its own.",
        question: Question {
            ask: "Will a knowledge base of 2000 postures need more or fewer correction cycles than one of 50?",
            answer: "Fewer: with more stored postures some lie close to any target, so the first blend is already accurate.",
        },
        panels: &[panel!(
            "Planning time and accuracy",
            "fig05-number-of-postures"
        )],
        layer_names: "knowledge target figure",
        panel: Panel::Learning,
        angles: false,
    },
    Preset {
        figure: 6,
        title: "The development of expertise",
        caption: "Run Fig. 6 in the learning panel: the target at arm's length and shoulder height is presented again and again; postures that help are strengthened and weak ones replaced. Watch stored hand locations gather near the target and the first-cycle error there fall. (The strength rule is the project's reading of eq. 13, labelled as a guess.)",
        question: Question {
            ask: "After many reaches to the same target, where will the stored hand locations be?",
            answer: "More of them gather near the practised target, and the first-cycle error there falls.",
        },
        panels: &[panel!("Practice at one target", "fig06-expertise")],
        layer_names: "knowledge target figure",
        panel: Panel::Learning,
        angles: false,
    },
    Preset {
        figure: 7,
        title: "An obstacle reduces the choice of postures",
        caption: "Stored postures that would touch the obstacle take no part in the blend (their dots shrink to the smallest size): the obstacle constrains which postures the figure can choose from. Drag the obstacle across the dots and watch the choice change.",
        question: Question {
            ask: "Will the figure adopt the same target posture with the obstacle as without it?",
            answer: "No: the postures that would touch the obstacle drop out of the blend, so the target posture in B differs from the one in A.",
        },
        panels: &[
            panel!("A: no obstacle", "fig07-no-obstacle"),
            panel!("B: an obstacle", "fig07-obstacle-reduces-choice"),
        ],
        layer_names: "knowledge obstacles path target figure",
        panel: Panel::None,
        angles: false,
    },
    Preset {
        figure: 8,
        title: "Configuration space",
        caption: "The panel shows every shoulder × elbow combination at the hip angle chosen by its slider: shaded where some segment would touch the obstacle. Dots are the stored postures (colour: above or below the obstacle; size: weight); the line is the movement's path through joint space, which must stay out of the shaded regions.",
        question: Question {
            ask: "Can a straight line in the shoulder × elbow map cross a shaded region?",
            answer: "Yes, and then the straight move collides; the path must bend around the shaded regions, which is what the via point does.",
        },
        panels: &[panel!("Configuration space", "fig08-configuration-space")],
        layer_names: "obstacles ghosts path target figure",
        panel: Panel::ConfigurationSpace,
        angles: false,
    },
    Preset {
        figure: 9,
        title: "Partitioning the work-space",
        caption: "The line from the hip through the obstacle (the JTO line) splits the postures into those passing above and below it: the shoulder's side decides, and each arm segment crossing the line flips it. Here the blend of all postures would hit the obstacle, so each side is blended apart and the better one wins.",
        question: Question {
            ask: "Does a posture whose shoulder is above the JTO line always count as 'above'?",
            answer: "No: each arm segment that crosses the JTO line flips the class, so a posture with the shoulder above and the upper arm across it is 'below'.",
        },
        panels: &[panel!("Above and below the JTO line", "fig09-partitioning")],
        layer_names: "knowledge obstacles construction ghosts path target figure",
        panel: Panel::None,
        angles: false,
    },
    Preset {
        figure: 10,
        title: "A straight joint-space move collides",
        caption: "The target posture is free of the obstacle, but moving straight there in joint space would pass through it: the faint red path and the red forearm show the first contact. The figure goes through a via point instead.",
        question: Question {
            ask: "The target posture is free of the obstacle. Is the movement to it?",
            answer: "No: moving straight in joint space sweeps the forearm through the obstacle (in red).",
        },
        panels: &[panel!("The straight move", "fig10-straight-move-collides")],
        layer_names: "obstacles straight construction path target figure",
        panel: Panel::None,
        angles: false,
    },
    Preset {
        figure: 11,
        title: "Finding the via point",
        caption: "From the start and the target hand locations, beams touch the obstacle on the avoidance side (tangents for a circle, corners for a rectangle). The via-point line bisects the angle where they meet, and the via point (diamond) lies on it at the clearance. Switch to the rectangle.",
        question: Question {
            ask: "Where do the beams touch a circle, and where a rectangle?",
            answer: "A circle at tangent points, a rectangle at its corners; the via-point line bisects the angle between the beams in both.",
        },
        panels: &[
            panel!("A: circle", "fig11-via-line-circle"),
            panel!("B: rectangle", "fig11-via-line-rect"),
        ],
        layer_names: "obstacles construction ghosts path target figure",
        panel: Panel::None,
        angles: false,
    },
    Preset {
        figure: 12,
        title: "Anticipation in sequential reaching",
        caption: "The via posture is chosen for the whole reach: its travel cost is the mean of moving to it from the start and moving on from it to the target posture (eq. 20), so it leans toward what comes next. The purple ghost is the via posture.",
        question: Question {
            ask: "Will the via posture be the same when it is planned for the whole reach and when it is planned alone?",
            answer: "No: planned for the whole reach it leans toward the target posture that comes next; planned alone it is simply the cheapest way to the via point.",
        },
        panels: &[
            panel!("A: sequential", "fig12-anticipation"),
            panel!("B: not sequential", "fig12-no-anticipation"),
        ],
        layer_names: "obstacles construction ghosts path target figure",
        panel: Panel::None,
        angles: false,
    },
    Preset {
        figure: 13,
        title: "The delay between two motor plans",
        caption: "Two minimum-jerk movements, start → via and via → target, are summed; the second starts after a delay. Fix the delay (Obstacle avoidance panel) and compare: at 10 % the hand path is nearly straight with one speed peak; at 60 % it curves through the via point and the speed plot shows two peaks.",
        question: Question {
            ask: "How many speed peaks will each movement have?",
            answer: "One at 10 %: the two movements overlap into one bell. Two at 60 %: the hand slows near the via point before the second movement takes over.",
        },
        panels: &[
            panel!("A: delay 10 %", "fig13-delay-10"),
            panel!("B: delay 60 %", "fig13-delay-60"),
        ],
        layer_names: "obstacles construction ghosts path target figure",
        panel: Panel::None,
        angles: false,
    },
    Preset {
        figure: 14,
        title: "Changing the delay can avoid the obstacle",
        caption: "The first delays tried still collide (switch on 'every movement tried' to see them); a later, larger delay curves the movement enough to miss the obstacle. The status line gives the delay that worked.",
        question: Question {
            ask: "Will the first delay tried (10 %) avoid the obstacle?",
            answer: "No: its path goes through the obstacle; a larger delay curves the movement enough to miss it.",
        },
        panels: &[panel!("Delays tried", "fig14-changing-the-delay")],
        layer_names: "obstacles attempts construction path target figure",
        panel: Panel::None,
        angles: false,
    },
    Preset {
        figure: 15,
        title: "Moving the via point away from the obstacle",
        caption: "Here no delay works with the first via point: every one of its ten movements collides (faint lines). The via point then moves out along its line, a clearance step at a time, until a movement misses the obstacle.",
        question: Question {
            ask: "When no delay works, what does the model change next?",
            answer: "The via point: it moves out along the via-point line, a clearance step at a time (V1, V2, …), until a movement misses the obstacle.",
        },
        panels: &[panel!("Via points V1, V2, …", "fig15-moving-the-via-point")],
        layer_names: "obstacles attempts construction path target figure",
        panel: Panel::None,
        angles: false,
    },
    Preset {
        figure: 16,
        title: "A small and a large obstacle",
        caption: "With the large obstacle the torso is recruited: the hip moves far more than with the small one or none (watch the hip curve in the joint-angle plot). Switch between the two panels.",
        question: Question {
            ask: "Which way will the torso move with the large obstacle?",
            answer: "Backwards: the upper arm is at risk too, so the hip angle rises above its start and the torso leans back to bring the elbow around.",
        },
        panels: &[
            panel!("No obstacle", "fig16-no-obstacle"),
            panel!("A: small obstacle", "fig16-small-obstacle"),
            panel!("B: large obstacle", "fig16-large-obstacle"),
        ],
        layer_names: "obstacles strobe path target figure",
        panel: Panel::None,
        angles: false,
    },
    Preset {
        figure: 17,
        title: "A circular and a rectangular obstacle",
        caption: "The same reach around a circle and around a square of the same size: the beams touch the circle tangentially and the square at its corners, so the via points and the movements differ. Switch between the panels.",
        question: Question {
            ask: "Is the same part of the body at risk in both panels?",
            answer: "No: the segment the straight move would hit (drawn red) differs between the two obstacles.",
        },
        panels: &[
            panel!("A: rectangle", "fig17-rect"),
            panel!("B: circle", "fig17-circle"),
        ],
        layer_names: "obstacles construction strobe path target figure",
        panel: Panel::None,
        angles: false,
    },
    Preset {
        figure: 18,
        title: "Reaching under an obstacle",
        caption: "The target posture passes below the obstacle, so the avoidance side is 'below' (the mark on the JTO line) and the via point is placed on that side.",
        question: Question {
            ask: "On which side of the JTO line will the via point lie?",
            answer: "Below: the target posture passes below the obstacle, so the via point is put on that side.",
        },
        panels: &[panel!("Reaching under", "fig18-reaching-under")],
        layer_names: "obstacles construction strobe path target figure",
        panel: Panel::None,
        angles: false,
    },
    Preset {
        figure: 19,
        title: "Reaching over an obstacle",
        caption: "Here the target posture passes above the obstacle: the avoidance side is 'above' and the movement goes over it.",
        question: Question {
            ask: "On which side of the JTO line will the via point lie?",
            answer: "Above: the target posture passes above the circle, so the movement goes over it.",
        },
        panels: &[panel!("Reaching over a circle", "fig19-reaching-over")],
        layer_names: "obstacles construction strobe path target figure",
        panel: Panel::None,
        angles: false,
    },
    Preset {
        figure: 20,
        title: "An insoluble task",
        caption: "Near the edge of reach, every posture that would get the hand within the acceptable distance touches the obstacle. The model says so before moving at all: the figure stays in its start posture and the status line explains why. Move the obstacle a little to make the task soluble.",
        question: Question {
            ask: "Can any posture reach within 1.9 cm of the target without touching the obstacle?",
            answer: "No: even the two extreme postures A and B that clear the obstacle leave the hand too far away, so the model reports the task insoluble before moving.",
        },
        panels: &[panel!("Insoluble (A = 1.9 cm)", "fig20-insoluble")],
        layer_names: "knowledge obstacles ghosts target figure",
        panel: Panel::None,
        angles: false,
    },
];

/// The model's words as the captions use them, each with a plain meaning (docs/model.md).
pub const GLOSSARY: [(&str, &str); 14] = [
    (
        "stored posture",
        "A posture (hip, shoulder and elbow angles) the figure remembers; the knowledge base holds hundreds of them.",
    ),
    (
        "target posture",
        "The posture planned to bring the hand to the target: a weighted blend of stored postures.",
    ),
    (
        "weight",
        "How much a stored posture counts in the blend: more for postures that are accurate and cheap to reach.",
    ),
    (
        "w_d",
        "The spatial error weight (wd): how much accuracy counts against travel cost (wv = 1 − wd). Table 1 fits 0.79.",
    ),
    (
        "feedforward",
        "Correction before moving: the blend is re-planned toward where it fell short, cycle after cycle, until it is within A.",
    ),
    (
        "covert",
        "Covert correction: the cycles happen in planning only; the figure makes one movement.",
    ),
    (
        "overt",
        "Overt correction: each cycle's posture is moved to, so the correction is seen as several movements.",
    ),
    (
        "blend",
        "The weighted sum of stored postures that gives the target posture.",
    ),
    (
        "A",
        "The acceptable distance: how close to the target the hand must end (cm).",
    ),
    (
        "minimum jerk",
        "The smooth bell-shaped speed profile of each movement (Flash and Hogan); two are summed to go through a via point.",
    ),
    (
        "JTO",
        "The joint-to-obstacle line from the hip through the obstacle; postures pass 'above' or 'below' it.",
    ),
    (
        "via point",
        "A point beside the obstacle the hand is sent through: on the via-point line, which bisects the angle between the two beams.",
    ),
    (
        "clearance",
        "How far the via point lies from where the beams meet; raised step by step when no delay works (Fig. 15).",
    ),
    (
        "delay",
        "When the second movement (via → target) starts, as a fraction of the first: small gives a straight path, large a curved one (Fig. 13).",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Scenario;
    use crate::model::task::ReachStatus;

    #[test]
    fn there_is_one_preset_per_figure_in_order() {
        let figures: Vec<u32> = PRESETS.iter().map(|p| p.figure).collect();
        assert_eq!(figures, (1..=20).collect::<Vec<_>>());
        for p in &PRESETS {
            assert!(!p.panels.is_empty() && p.caption.len() > 80 && !p.title.is_empty());
            assert!(!p.question.ask.is_empty() && !p.question.answer.is_empty());
            assert!(p.layers().figure, "Fig. {} shows the figure", p.figure);
            assert!(
                p.layer_names
                    .split_whitespace()
                    .all(|n| layer_named(n).is_some())
            );
        }
    }

    /// The tour never shows the same picture twice: no scenario opens two figures or two
    /// panels, and each panel's file is where the figure tests read it.
    #[test]
    fn every_panel_is_a_distinct_scenario_file() {
        let panels: Vec<&FigurePanel> = PRESETS.iter().flat_map(|p| p.panels).collect();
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
            let path = format!(
                "{}/scenarios/figures/{}.json",
                env!("CARGO_MANIFEST_DIR"),
                a.file
            );
            assert_eq!(std::fs::read_to_string(path).unwrap(), a.scenario);
        }
    }

    /// Every word of the glossary is one a caption or question uses.
    #[test]
    fn the_glossary_explains_words_the_figures_use() {
        let text: String = PRESETS
            .iter()
            .map(|p| format!("{} {} {} ", p.caption, p.question.ask, p.question.answer))
            .collect::<String>()
            .to_lowercase()
            .replace("wd", "w_d")
            .replace('-', " ");
        for (term, meaning) in GLOSSARY {
            assert!(text.contains(&term.to_lowercase()), "{term} is not used");
            assert!(meaning.len() > 30);
        }
    }

    #[test]
    fn every_preset_scenario_plans_and_only_fig20_is_insoluble() {
        for p in &PRESETS {
            for panel in p.panels {
                let label = panel.title;
                let task = Scenario::from_json(panel.scenario)
                    .unwrap()
                    .to_task()
                    .unwrap();
                let outcome = task.plan(false).unwrap();
                let insoluble = matches!(outcome.status, ReachStatus::Insoluble(_));
                assert_eq!(
                    insoluble,
                    p.figure == 20,
                    "Fig. {} {label}: {:?}",
                    p.figure,
                    outcome.status
                );
            }
        }
    }
}
