//! The drawing's text alternative: what the canvas shows, in words, for readers who do not see
//! it (a screen reader reads it as the drawing's description). It names the figure open, the
//! target, the obstacles, the outcome and the avoidance side, and changes with them; playback
//! does not change it, so it stays quiet while the movement plays.

use super::presets::presets;
use super::state::State;
use crate::model::obstacle::Obstacle;
use crate::model::task::ReachStatus;

/// The scene of `state`, in a few sentences.
pub fn describe(state: &State) -> String {
    let mut text = match state.preset() {
        Some((i, _)) => format!("Fig. {}: {}. ", presets()[i].figure, presets()[i].title),
        None => String::new(),
    };
    let task = state.task();
    let [x, y] = state.scenario().target;
    text.push_str(&format!(
        "The seated figure, seen from its right side, reaches for the target at {x:.1} cm forward and {y:.1} cm up"
    ));
    match task.obstacles.as_slice() {
        [] => text.push_str(". "),
        obstacles => {
            let named: Vec<String> = obstacles.iter().map(obstacle).collect();
            text.push_str(&format!(", past {}. ", named.join(" and ")));
        }
    }
    text.push_str(&outcome(state));
    text
}

fn obstacle(obstacle: &Obstacle) -> String {
    match *obstacle {
        Obstacle::Circle { center, radius } => format!(
            "a round obstacle of radius {radius:.1} cm at ({:.1}, {:.1}) cm",
            center.x, center.y
        ),
        Obstacle::Rect { center, size, .. } => format!(
            "a rectangular obstacle {:.1} by {:.1} cm at ({:.1}, {:.1}) cm",
            size.x, size.y, center.x, center.y
        ),
    }
}

/// The outcome, with the avoidance side when the movement goes around obstacles.
fn outcome(state: &State) -> String {
    let outcome = state.outcome();
    let mut text = match &outcome.status {
        ReachStatus::Reached => "Outcome: the hand reaches the target".to_owned(),
        ReachStatus::NotWithinTolerance => {
            "Outcome: the hand ends short of the target, not within tolerance".to_owned()
        }
        ReachStatus::Insoluble(why) => format!("Outcome: insoluble, {}", why.explanation()),
    };
    if let Some(plan) = &outcome.plan {
        text.push_str(&format!(
            " (spatial error {:.2} cm)",
            plan.final_cycle().error
        ));
    }
    let side = outcome
        .avoidance
        .as_ref()
        .and_then(|a| a.via_steps.first())
        .map(|step| step.side.name());
    match side {
        Some(side) => text.push_str(&format!(
            ", passing {side} the obstacle through a via point."
        )),
        None => text.push('.'),
    }
    if state.progress().is_some() {
        text.push_str(" A new plan is being worked out.");
    }
    text
}
