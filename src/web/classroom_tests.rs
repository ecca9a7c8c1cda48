//! The page's classroom behaviour, natively: pinch-zoom and two-finger pan, the focus moving
//! into a panel and back, the configuration-space map beside the figure, and the drawing's
//! text alternative.

use glam::DVec2;

use super::describe::describe;
use super::presets::Panel;
use super::state::{Effect, Msg, State};
use crate::render::Scene;

fn still() -> f64 {
    0.0
}

fn opened(hash: &str, size: [u32; 2]) -> State {
    let mut state = State::open(hash, "WebGL2", still);
    state.update(Msg::Resize {
        size,
        pixel_ratio: 1.0,
    });
    state
}

fn touch(state: &mut State, id: i32, x: f64, y: f64) -> Vec<Effect> {
    state.update(Msg::TouchDown {
        id,
        at: DVec2::new(x, y),
    })
}

fn slide(state: &mut State, id: i32, x: f64, y: f64) {
    state.update(Msg::TouchMove {
        id,
        at: DVec2::new(x, y),
    });
}

#[test]
fn two_fingers_spreading_zoom_in_about_their_midpoint_without_replanning() {
    let mut state = opened("", [1000, 700]);
    let (scenario, before) = (state.scenario().clone(), state.view());
    // Two fingers on the empty space behind the figure.
    touch(&mut state, 1, 40.0, 40.0);
    touch(&mut state, 2, 140.0, 40.0);
    let middle = before.to_world(DVec2::new(90.0, 40.0));
    slide(&mut state, 2, 240.0, 40.0);
    let after = state.view();
    assert!(
        (after.scale / before.scale - 2.0).abs() < 1e-9,
        "{}",
        after.scale
    );
    let under = after.to_world(DVec2::new(140.0, 40.0));
    assert!(
        under.distance(middle) < 1e-9,
        "the old midpoint's world point follows the fingers"
    );
    assert_eq!(
        state.scenario(),
        &scenario,
        "a pinch never moves the target"
    );
    state.update(Msg::TouchUp(1));
    state.update(Msg::TouchUp(2));
}

#[test]
fn two_fingers_moving_together_pan() {
    let mut state = opened("", [1000, 700]);
    let before = state.view();
    touch(&mut state, 1, 40.0, 40.0);
    touch(&mut state, 2, 40.0, 140.0);
    let grabbed = before.to_world(DVec2::new(40.0, 40.0));
    slide(&mut state, 1, 100.0, 40.0);
    slide(&mut state, 2, 100.0, 140.0);
    let after = state.view();
    assert!((after.scale - before.scale).abs() < 1e-6 * before.scale);
    assert!(after.to_world(DVec2::new(100.0, 40.0)).distance(grabbed) < 1e-6);
}

#[test]
fn one_finger_drags_the_target_as_the_mouse_does() {
    let mut state = opened("", [1000, 700]);
    let view = state.view();
    let from = view.to_px(DVec2::new(60.0, 45.0));
    let effects = touch(&mut state, 5, from.x, from.y);
    assert_eq!(effects, vec![Effect::FocusCanvas]);
    let to = view.to_px(DVec2::new(70.0, 30.0));
    slide(&mut state, 5, to.x, to.y);
    state.update(Msg::TouchUp(5));
    let target = DVec2::from_array(state.scenario().target);
    assert!(target.distance(DVec2::new(70.0, 30.0)) < 1e-6, "{target}");
}

#[test]
fn a_second_finger_stops_the_first_fingers_drag() {
    let mut state = opened("", [1000, 700]);
    let view = state.view();
    let at = view.to_px(DVec2::new(60.0, 45.0));
    touch(&mut state, 1, at.x, at.y);
    touch(&mut state, 2, at.x + 100.0, at.y);
    slide(&mut state, 1, at.x - 50.0, at.y);
    assert_eq!(
        state.scenario().target,
        [60.0, 45.0],
        "the pinch moved the view, not the target"
    );
}

#[test]
fn opening_a_panel_moves_the_focus_into_it_and_closing_it_gives_it_back() {
    let mut state = opened("", [1000, 700]);
    let open = state.update(Msg::TogglePanel(Panel::Learning));
    assert_eq!(open, vec![Effect::Focus("learning-targets")]);
    assert_eq!(state.panel(), Panel::Learning);
    let close = state.update(Msg::TogglePanel(Panel::Learning));
    assert_eq!(close, vec![Effect::Focus("toggle-learning")]);
    let open = state.update(Msg::TogglePanel(Panel::ConfigurationSpace));
    assert_eq!(open, vec![Effect::Focus("space-hip")]);
    let close = state.update(Msg::TogglePanel(Panel::ConfigurationSpace));
    assert_eq!(close, vec![Effect::Focus("toggle-cspace")]);
}

#[test]
fn the_configuration_space_map_is_a_drawing_of_its_own_beside_the_work_space() {
    for size in [[1000, 700], [700, 1000], [360, 460], [1024, 420]] {
        let mut state = opened("", size);
        state.update(Msg::TogglePanel(Panel::ConfigurationSpace));
        let (min, max) = Scene::workspace(&state.task().body);
        let view = state.view();
        let (a, b) = (view.to_px(min), view.to_px(max));
        let [x, y, side, _] = state.space_rect().map(f64::from);
        let apart = a.x.max(b.x) <= x || a.y.max(b.y) <= y;
        assert!(
            apart,
            "{size:?}: work-space {a}..{b}, map at ({x}, {y}) side {side}"
        );
        let smaller = f64::from(size[0].min(size[1]));
        assert!(
            side >= smaller / 2.0,
            "{size:?}: the map's side {side} is under half the canvas's smaller side"
        );
        assert!(x + side <= f64::from(size[0]) && y + side <= f64::from(size[1]));
        let [w, h] = size.map(f64::from);
        assert!(
            a.x.min(b.x) >= 0.0 && a.x.max(b.x) <= w && a.y.max(b.y) <= h && a.y.min(b.y) >= 0.0
        );
    }
}

#[test]
fn the_text_alternative_names_figure_target_outcome_and_avoidance_side() {
    let mut state = opened("", [1000, 700]);
    let first = describe(&state);
    assert!(
        first.contains("target at 60.0 cm forward and 45.0 cm up"),
        "{first}"
    );
    assert!(
        first.contains("Outcome: the hand reaches the target"),
        "{first}"
    );
    assert!(
        !first.contains("passing"),
        "no obstacle, no avoidance side: {first}"
    );

    state.update(Msg::SetTarget([70.0, 30.0]));
    let moved = describe(&state);
    assert!(
        moved.contains("target at 70.0 cm forward and 30.0 cm up"),
        "{moved}"
    );

    state.update(Msg::Import(Some(
        r#"{"target": [53.1, 55.6], "obstacles": [{"circle": {"center": [56.3, 44.4], "radius": 5.1}}]}"#.into(),
    )));
    let around = describe(&state);
    assert!(
        around.contains("past a round obstacle of radius 5.1 cm at (56.3, 44.4) cm"),
        "{around}"
    );
    let side = state.outcome().avoidance.as_ref().unwrap().via_steps[0]
        .side
        .name();
    assert!(
        around.contains(&format!("passing {side} the obstacle")),
        "{around}"
    );

    state.update(Msg::Preset {
        index: 19,
        variant: 0,
    });
    let insoluble = describe(&state);
    assert!(insoluble.starts_with("Fig. 20: "), "{insoluble}");
    assert!(insoluble.contains("Outcome: insoluble"), "{insoluble}");

    state.update(Msg::TogglePlay);
    assert_eq!(
        describe(&state),
        insoluble,
        "playback leaves the description as it is"
    );
}
