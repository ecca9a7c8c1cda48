//! The figure presets: each figure of the thesis as one click, with the layers that show it,
//! a caption (what the figure shows and what to look for) and, for Fig. 5, 6 and 8, the panel
//! that makes it live. The scenarios are the files in `scenarios/figures/`, compiled in, which
//! the native figure tests read too, so that a preset cannot drift from what is tested.

use crate::render::layer::layer_named;
use crate::render::reach::Layers;

/// A panel that a preset opens beside the drawing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Panel {
    None,
    /// The shoulder × elbow plane with its obstacle regions (Fig. 8).
    ConfigurationSpace,
    /// The learning runs (Fig. 5 and 6).
    Learning,
}

/// One figure of the thesis.
pub struct Preset {
    pub figure: u32,
    pub title: &'static str,
    pub caption: &'static str,
    /// The scenarios, as (label, JSON); the first opens with the preset, the others are the
    /// figure's other panels.
    pub scenarios: &'static [(&'static str, &'static str)],
    /// The layers the figure is seen with: their names in [`LAYERS`](crate::render::layer::LAYERS),
    /// separated by spaces.
    pub layer_names: &'static str,
    pub panel: Panel,
}

macro_rules! scenario {
    ($file:literal) => {
        include_str!(concat!("../../scenarios/figures/", $file, ".json"))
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
        scenarios: &[("", scenario!("fig01-many-postures-one-point"))],
        layer_names: "knowledge ghosts path target figure",
        panel: Panel::None,
    },
    Preset {
        figure: 2,
        title: "Conventions for joint angles",
        caption: "Each angle turns a segment counter-clockwise from the extension of the one before: the hip θ1 from the thigh (90° upright), the shoulder θ2 from the torso's line (180° hangs the arm down), the elbow θ3 from the upper arm's line (90° points the forearm forward). Forward kinematics adds up the angles along the chain (eq. 1–2). Drag the joints to see the angles change.",
        scenarios: &[("", scenario!("fig02-conventions"))],
        layer_names: "ghosts figure",
        panel: Panel::None,
    },
    Preset {
        figure: 3,
        title: "Weights follow the task demands",
        caption: "Only three stored postures: A (cheap, 4 cm short of the target), B (exactly on it but costlier) and C (far off). With the spatial error weight wd = 0.79 B weighs most; set wd to 0.21 and the cheaper A takes over. C gets almost nothing either way. The dot sizes are the weights.",
        scenarios: &[("", scenario!("fig03-task-demands"))],
        layer_names: "knowledge ghosts target figure",
        panel: Panel::None,
    },
    Preset {
        figure: 4,
        title: "Hand locations of 600 random postures",
        caption: "Stored postures are drawn uniformly in joint space, but their hand locations are not spread evenly: they crowd near the body and thin out toward the edge of reach. Targets out there are harder to hit with a blend, which is why feedforward correction is needed. Try another seed.",
        scenarios: &[("", scenario!("fig04-hand-locations"))],
        layer_names: "knowledge figure",
        panel: Panel::None,
    },
    Preset {
        figure: 5,
        title: "More stored postures, faster and more accurate planning",
        caption: "Run Fig. 5 in the learning panel: for knowledge bases of 50 to 2000 postures it plans reaches to targets in front of the body and plots the mean number of correction cycles (planning time) and the mean error after the first cycle. Both fall as the knowledge base grows.",
        scenarios: &[("", scenario!("fig05-number-of-postures"))],
        layer_names: "knowledge target figure",
        panel: Panel::Learning,
    },
    Preset {
        figure: 6,
        title: "The development of expertise",
        caption: "Run Fig. 6 in the learning panel: the target at arm's length and shoulder height is presented again and again; postures that help are strengthened and weak ones replaced. Watch stored hand locations gather near the target and the first-cycle error there fall. (The strength rule is the project's reading of eq. 13, labelled as a guess.)",
        scenarios: &[("", scenario!("fig06-expertise"))],
        layer_names: "knowledge target figure",
        panel: Panel::Learning,
    },
    Preset {
        figure: 7,
        title: "An obstacle reduces the choice of postures",
        caption: "Stored postures that would touch the obstacle take no part in the blend (their dots shrink to the smallest size): the obstacle constrains which postures the figure can choose from. Drag the obstacle across the dots and watch the choice change.",
        scenarios: &[("", scenario!("fig07-obstacle-reduces-choice"))],
        layer_names: "knowledge obstacles path target figure",
        panel: Panel::None,
    },
    Preset {
        figure: 8,
        title: "Configuration space",
        caption: "The panel shows every shoulder × elbow combination at the hip angle chosen by its slider: shaded where some segment would touch the obstacle. Dots are the stored postures (colour: above or below the obstacle; size: weight); the line is the movement's path through joint space, which must stay out of the shaded regions.",
        scenarios: &[("", scenario!("fig08-configuration-space"))],
        layer_names: "obstacles ghosts path target figure",
        panel: Panel::ConfigurationSpace,
    },
    Preset {
        figure: 9,
        title: "Partitioning the work-space",
        caption: "The line from the hip through the obstacle (the JTO line) splits the postures into those passing above and below it: the shoulder's side decides, and each arm segment crossing the line flips it. Here the blend of all postures would hit the obstacle, so each side is blended apart and the better one wins.",
        scenarios: &[("", scenario!("fig09-partitioning"))],
        layer_names: "knowledge obstacles construction ghosts path target figure",
        panel: Panel::None,
    },
    Preset {
        figure: 10,
        title: "A straight joint-space move collides",
        caption: "The target posture is free of the obstacle, but moving straight there in joint space would pass through it: the faint red path and the red forearm show the first contact. The figure goes through a via point instead.",
        scenarios: &[("", scenario!("fig10-straight-move-collides"))],
        layer_names: "obstacles straight construction path target figure",
        panel: Panel::None,
    },
    Preset {
        figure: 11,
        title: "Finding the via point",
        caption: "From the start and the target hand locations, beams touch the obstacle on the avoidance side (tangents for a circle, corners for a rectangle). The via-point line bisects the angle where they meet, and the via point (diamond) lies on it at the clearance. Switch to the rectangle.",
        scenarios: &[
            ("circle", scenario!("fig11-via-line-circle")),
            ("rectangle", scenario!("fig11-via-line-rect")),
        ],
        layer_names: "obstacles construction ghosts path target figure",
        panel: Panel::None,
    },
    Preset {
        figure: 12,
        title: "Anticipation in sequential reaching",
        caption: "The via posture is chosen for the whole reach: its travel cost is the mean of moving to it from the start and moving on from it to the target posture (eq. 20), so it leans toward what comes next. The purple ghost is the via posture.",
        scenarios: &[("", scenario!("fig12-anticipation"))],
        layer_names: "obstacles construction ghosts path target figure",
        panel: Panel::None,
    },
    Preset {
        figure: 13,
        title: "The delay between two motor plans",
        caption: "Two minimum-jerk movements, start → via and via → target, are summed; the second starts after a delay. Fix the delay (Obstacle avoidance panel) and compare: at 10 % the hand path is nearly straight with one speed peak; at 60 % it curves through the via point and the speed plot shows two peaks.",
        scenarios: &[("", scenario!("fig13-delay"))],
        layer_names: "obstacles construction ghosts path target figure",
        panel: Panel::None,
    },
    Preset {
        figure: 14,
        title: "Changing the delay can avoid the obstacle",
        caption: "The first delays tried still collide (switch on 'every movement tried' to see them); a later, larger delay curves the movement enough to miss the obstacle. The status line gives the delay that worked.",
        scenarios: &[("", scenario!("fig14-changing-the-delay"))],
        layer_names: "obstacles attempts construction path target figure",
        panel: Panel::None,
    },
    Preset {
        figure: 15,
        title: "Moving the via point away from the obstacle",
        caption: "Here no delay works with the first via point: every one of its ten movements collides (faint lines). The via point then moves out along its line, a clearance step at a time, until a movement misses the obstacle.",
        scenarios: &[("", scenario!("fig15-moving-the-via-point"))],
        layer_names: "obstacles attempts construction path target figure",
        panel: Panel::None,
    },
    Preset {
        figure: 16,
        title: "A small and a large obstacle",
        caption: "With the large obstacle the torso is recruited: the hip moves far more than with the small one or none (watch the hip curve in the joint-angle plot). Switch between the two panels.",
        scenarios: &[
            ("large", scenario!("fig16-large-obstacle")),
            ("small", scenario!("fig16-small-obstacle")),
        ],
        layer_names: "obstacles strobe path target figure",
        panel: Panel::None,
    },
    Preset {
        figure: 17,
        title: "A circular and a rectangular obstacle",
        caption: "The same reach around a circle and around a square of the same size: the beams touch the circle tangentially and the square at its corners, so the via points and the movements differ. Switch between the panels.",
        scenarios: &[
            ("circle", scenario!("fig17-circle")),
            ("rectangle", scenario!("fig17-rect")),
        ],
        layer_names: "obstacles construction strobe path target figure",
        panel: Panel::None,
    },
    Preset {
        figure: 18,
        title: "Reaching under an obstacle",
        caption: "The target posture passes below the obstacle, so the avoidance side is 'below' (the mark on the JTO line) and the via point is placed on that side.",
        scenarios: &[("", scenario!("fig18-reaching-under"))],
        layer_names: "obstacles construction strobe path target figure",
        panel: Panel::None,
    },
    Preset {
        figure: 19,
        title: "Reaching over an obstacle",
        caption: "Here the target posture passes above the obstacle: the avoidance side is 'above' and the movement goes over it.",
        scenarios: &[("", scenario!("fig19-reaching-over"))],
        layer_names: "obstacles construction strobe path target figure",
        panel: Panel::None,
    },
    Preset {
        figure: 20,
        title: "An insoluble task",
        caption: "Near the edge of reach, every posture that would get the hand within the acceptable distance touches the obstacle. The model says so before moving at all: the figure stays in its start posture and the status line explains why. Move the obstacle a little to make the task soluble.",
        scenarios: &[("", scenario!("fig20-insoluble"))],
        layer_names: "knowledge obstacles ghosts target figure",
        panel: Panel::None,
    },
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
            assert!(!p.scenarios.is_empty() && p.caption.len() > 80 && !p.title.is_empty());
            assert!(p.layers().figure, "Fig. {} shows the figure", p.figure);
            assert!(
                p.layer_names
                    .split_whitespace()
                    .all(|n| layer_named(n).is_some())
            );
        }
    }

    #[test]
    fn every_preset_scenario_plans_and_only_fig20_is_insoluble() {
        for p in &PRESETS {
            for (label, json) in p.scenarios {
                let task = Scenario::from_json(json).unwrap().to_task().unwrap();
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
