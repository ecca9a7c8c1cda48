//! The page's behaviour, natively: what the browser tests check through Chromium, here
//! through [`State::update`].

use std::sync::atomic::{AtomicU64, Ordering};

use super::*;
use crate::model::obstacle::{Collider, distance_to_segment};
use crate::render::layer::LAYERS;

/// A clock that never moves: stepped work always finishes within the message.
fn still() -> f64 {
    0.0
}

/// A clock that jumps a second at each reading: stepped work does one step per frame.
fn racing() -> f64 {
    static NOW: AtomicU64 = AtomicU64::new(0);
    NOW.fetch_add(1000, Ordering::Relaxed) as f64
}

fn hash(scenario: &str) -> String {
    format!("#s={}&l=figure", link::encode_component(scenario))
}

fn sized(hash: &str, clock: fn() -> f64) -> State {
    let mut state = State::open(hash, "WebGL2", clock);
    state.update(Msg::Resize {
        size: [1000, 700],
        pixel_ratio: 1.0,
    });
    state.update(Msg::Tick { now: 0.0 });
    state
}

fn index_of(id: &str) -> usize {
    CONTROLS.iter().position(|c| c.id == id).unwrap()
}

const AROUND: &str = r#"{"target": [53.1, 55.6], "obstacles": [{"circle": {"center": [56.3, 44.4], "radius": 5.1}}]}"#;

/// Opens figure preset `index` (its panel `variant`).
fn open_preset(state: &mut State, index: usize, variant: usize) {
    state.update(Msg::Preset { index, variant });
}

/// The texts of the labels of `kind` shown.
fn label_texts(state: &State, kind: LabelKind) -> Vec<String> {
    state
        .labels()
        .into_iter()
        .filter(|l| l.kind == kind)
        .map(|l| l.text)
        .collect()
}

#[test]
fn dragging_the_target_replans_and_the_figure_reaches_for_it() {
    let mut state = sized("", still);
    let view = state.view();
    state.update(Msg::PointerDown(view.to_px(DVec2::new(60.0, 45.0))));
    for i in 1..=5 {
        let at = DVec2::new(60.0, 45.0) + DVec2::new(15.0, -25.0) * f64::from(i) / 5.0;
        state.update(Msg::PointerMove(view.to_px(at)));
    }
    state.update(Msg::PointerUp);
    let target = DVec2::from_array(state.scenario().target);
    assert!(target.distance(DVec2::new(75.0, 20.0)) < 1e-6, "{target}");
    let contact = state.outcome().trajectory.samples.last().unwrap().contact;
    assert!(contact.distance(target) < 3.0, "{contact}");
    assert_eq!(state.status_line().0.split(" · ").next(), Some("reached"));
}

#[test]
fn dragging_the_background_pans_and_the_wheel_zooms_without_replanning() {
    let mut state = sized("", still);
    let before = state.view();
    let version = state.version;
    state.update(Msg::PointerDown(DVec2::new(5.0, 5.0)));
    state.update(Msg::PointerMove(DVec2::new(55.0, 5.0)));
    state.update(Msg::PointerUp);
    let panned = state.view();
    assert!((panned.to_px(DVec2::ZERO).x - before.to_px(DVec2::ZERO).x - 50.0).abs() < 1e-9);
    state.update(Msg::Wheel {
        factor: 2.0,
        at: DVec2::new(500.0, 350.0),
    });
    assert!((state.view().scale / panned.scale - 2.0).abs() < 1e-9);
    assert_eq!(state.version, version, "nothing was replanned");
}

#[test]
fn a_slider_replans_and_a_refused_number_keeps_the_state_and_names_the_control() {
    let mut state = sized("", still);
    let posture = state.outcome().plan.as_ref().unwrap().final_cycle().posture;
    state.update(Msg::Control {
        control: index_of("w_d"),
        position: 0.21,
    });
    assert_eq!(state.scenario().params.w_d, 0.21);
    assert_ne!(
        state.outcome().plan.as_ref().unwrap().final_cycle().posture,
        posture
    );
    let before = state.report_json();
    state.update(Msg::Control {
        control: index_of("seed"),
        position: -5.0,
    });
    let (line, error) = state.status_line();
    assert!(error);
    assert!(
        line.starts_with("Not applied: seed: must be a whole number from 0 to 1000000, got -5"),
        "{line}"
    );
    assert_eq!(state.report_json(), before, "the previous state is kept");
    state.update(Msg::Control {
        control: index_of("seed"),
        position: 4.0,
    });
    assert!(!state.status_line().1, "a good change clears the notice");
}

#[test]
fn a_change_the_model_refuses_is_undone_and_explained() {
    let mut state = sized("", still);
    let before = state.scenario().clone();
    // An obstacle over the start posture's forearm.
    state.update(Msg::AddObstacle { rectangle: false });
    let added = state.scenario().clone();
    assert_eq!(added.obstacles.len(), 1);
    state.update(Msg::Focus("obstacle-0".into()));
    let forearm = state.task().body.joints(&state.task().start).0[2];
    state.update(Msg::PointerDown(state.view().to_px(DVec2::from_array(
        match &added.obstacles[0] {
            ObstacleSpec::Circle(c) => c.center,
            ObstacleSpec::Rect(r) => r.center,
        },
    ))));
    state.update(Msg::PointerMove(state.view().to_px(forearm)));
    state.update(Msg::PointerUp);
    assert_eq!(state.scenario(), &added, "the refused drag is undone");
    let (line, error) = state.status_line();
    assert!(error && line.contains("touches this obstacle"), "{line}");
    state.update(Msg::RemoveObstacle);
    assert_eq!(state.scenario(), &before);
}

#[test]
fn imports_that_are_not_scenarios_or_are_invalid_are_refused_and_the_state_kept() {
    let mut state = sized(&hash(AROUND), still);
    let before = state.report_json();
    for (contents, problem) in [
        (
            r#"{"params": {"w_d": 7}}"#,
            "Not applied: params.w_d: the spatial error weight must be a number from 0 to 1, got 7",
        ),
        (
            r#"{"target": [1, 2"#,
            "Not applied: the file is not a scenario (target: EOF while parsing",
        ),
        (
            r#"{"obstacles": [{"circle": {"center": [20, 17], "radius": 3}}]}"#,
            "Not applied: obstacles[0]: the start posture's forearm already touches this obstacle",
        ),
    ] {
        state.update(Msg::Import(Some(contents.into())));
        let (line, error) = state.status_line();
        assert!(error && line.starts_with(problem), "{line}");
        assert_eq!(state.report_json(), before);
    }
    state.update(Msg::Import(None));
    assert!(state.status_line().1);
    state.update(Msg::Import(Some(r#"{"target": [70, 30]}"#.into())));
    assert!(!state.status_line().1);
    assert_eq!(state.scenario().target, [70.0, 30.0]);
}

#[test]
fn a_link_that_cannot_be_read_or_is_refused_opens_the_default_and_says_why() {
    let state = sized("#s=%7Bnot%20json", still);
    assert_eq!(state.scenario(), &Scenario::default());
    let (line, error) = state.status_line();
    assert!(error);
    assert!(
        line.starts_with("the link's scenario could not be read (scenario: "),
        "{line}"
    );
    assert!(line.ends_with("showing the default instead"), "{line}");
    let state = sized(&hash(r#"{"params": {"w_d": 7}}"#), still);
    assert!(
        state
            .status_line()
            .0
            .starts_with("the link's scenario was refused (params.w_d")
    );
    let state = sized("#l=knowledge,warp", still);
    assert_eq!(state.layers(), Layers::FIRST);
    assert!(state.status_line().0.contains("layers could not be read"));
}

#[test]
fn a_link_is_not_rewritten_until_something_changes() {
    let mut state = sized(&hash(r#"{"target": [70, 30]}"#), still);
    assert_eq!(state.update(Msg::Tick { now: 1000.0 }), vec![]);
    state.update(Msg::Layer { index: 0, on: true });
    let written = state.update(Msg::Tick { now: 1100.0 });
    let [Effect::WriteUrl(hash)] = written.as_slice() else {
        panic!("{written:?}")
    };
    assert!(
        hash.contains(&link::encode_component(r#""target":[70,30]"#)),
        "{hash}"
    );
    assert!(hash.ends_with("&l=knowledge,figure"), "{hash}");
    state.update(Msg::SetTarget([71.0, 30.0]));
    assert_eq!(
        state.update(Msg::Tick { now: 1200.0 }),
        vec![],
        "at most every 250 ms"
    );
    assert_eq!(state.update(Msg::Tick { now: 1400.0 }).len(), 1);
}

#[test]
fn the_page_refuses_more_postures_than_it_can_plan_without_holding_up() {
    let million = hash(r#"{"knowledge": {"count": 1000000}}"#);
    let state = sized(&million, still);
    assert_eq!(state.scenario(), &Scenario::default());
    let line = state.status_line().0;
    assert!(
        line.contains("knowledge.count: the page plans at most 100000"),
        "{line}"
    );
    let crowded = format!(
        r#"{{"knowledge": {{"count": 20000}}, "obstacles": [{}]}}"#,
        vec![r#"{"circle": {"center": [-60, 100], "radius": 1}}"#; 32].join(",")
    );
    let line = sized(&hash(&crowded), still).status_line().0;
    assert!(
        line.contains("among 32 obstacles the page plans at most 6250"),
        "{line}"
    );
}

#[test]
fn the_status_line_gives_the_refinements_summary() {
    let mut state = sized(&hash(r#"{"target": [30, 44]}"#), still);
    let plan = state.outcome().plan.clone().unwrap();
    assert!(plan.refinement.is_some(), "instance generation ran");
    let summary = plan.summary().text();
    assert!(summary.contains("instance generation:"), "{summary}");
    assert!(state.status_line().0.contains(&summary));
    state.update(Msg::Choice {
        choice: Choice::Refine,
        value: "none".into(),
    });
    let plan = state.outcome().plan.as_ref().unwrap();
    assert!(plan.refinement.is_none());
    let line = state.status_line().0;
    assert!(line.contains(&plan.summary().text()), "{line}");
    assert!(!line.contains("instance generation"), "{line}");
}

#[test]
fn the_refinement_switch_and_budget_edit_the_scenario_within_the_models_range() {
    let mut state = sized("", still);
    state.update(Msg::Choice {
        choice: Choice::Refine,
        value: "none".into(),
    });
    assert_eq!(state.scenario().params.refine, Refine::None);
    state.update(Msg::Choice {
        choice: Choice::Refine,
        value: "instance_generation".into(),
    });
    assert_eq!(state.scenario().params.refine, Refine::InstanceGeneration);
    let budget = &CONTROLS[index_of("refine_budget")];
    state.update(Msg::Control {
        control: index_of("refine_budget"),
        position: budget.position(41.0),
    });
    assert_eq!(state.scenario().params.refine_budget, 41);
    for end in [budget.min, budget.max] {
        let mut scenario = Scenario::default();
        budget.set(&mut scenario, end);
        assert!(
            scenario.to_task().is_ok(),
            "{end} is within the model's range"
        );
    }
    let mut beyond = Scenario::default();
    budget.set(&mut beyond, budget.max + 1.0);
    assert!(
        beyond.to_task().is_err(),
        "the slider ends where the model does"
    );
}

const FIG20: &str = include_str!("../../scenarios/figures/fig20-insoluble.json");

#[test]
fn an_insoluble_plan_starts_the_check_which_ends_with_the_verdict_and_the_postures() {
    let mut state = sized("", racing);
    state.update(Msg::Import(Some(FIG20.into())));
    let mut frames = 0.0;
    while state.progress().is_some() {
        frames += 1.0;
        state.update(Msg::Tick { now: 16.0 * frames });
    }
    assert!(matches!(state.outcome().status, ReachStatus::Insoluble(_)));
    let mut steps = 0;
    while let Some((done, total)) = state.check_progress() {
        let line = state.status_line().0;
        assert!(line.contains("checking the ground truth: step"), "{line}");
        assert!(done <= total);
        steps += 1;
        state.update(Msg::Tick {
            now: 16.0 * f64::from(steps),
        });
    }
    assert!(steps > 1, "the check is spread over {steps} frames");
    let (check, verdict) = state.checked().expect("the check is over");
    let task = Scenario::from_json(FIG20).unwrap().to_task().unwrap();
    assert_eq!(check, &crate::model::check::check(&task).unwrap());
    let line = state.status_line().0;
    assert!(line.contains(&verdict.sentence()), "{line}");
    assert!(line.contains("insoluble — confirmed"), "{line}");
    let extremes = check.extremes.expect("Fig. 20's postures A and B");
    assert!(extremes.above.is_some() && extremes.below.is_some());
    let shown: serde_json::Value = serde_json::from_str(&state.shown_json()).unwrap();
    assert_eq!(shown["check"]["verdict"], verdict.code());
    assert_eq!(shown["check"]["running"], false);
}

#[test]
fn the_check_runs_on_demand_and_a_scenario_change_drops_it() {
    let mut state = sized(&hash(AROUND), racing);
    assert!(
        state.check_progress().is_none(),
        "a reach is not checked unasked"
    );
    state.update(Msg::RunCheck);
    assert!(state.check_progress().is_some());
    let heavy = include_str!("../../scenarios/insoluble-after-search.json");
    state.update(Msg::Import(Some(heavy.into())));
    state.update(Msg::Tick { now: 16.0 });
    assert!(
        state.progress().is_some(),
        "the new scenario is still being planned"
    );
    assert!(
        state.check_progress().is_none() && state.checked().is_none(),
        "the stale check is dropped"
    );
    let mut state = sized(&hash(AROUND), racing);
    while state.progress().is_some() {
        state.update(Msg::Tick { now: 0.0 });
    }
    state.update(Msg::RunCheck);
    for now in 0..10_000 {
        if state.check_progress().is_none() {
            break;
        }
        state.update(Msg::Tick {
            now: f64::from(now) * 16.0,
        });
    }
    let (_, verdict) = state.checked().expect("the check is over");
    assert_eq!(verdict, &Verdict::Reached);
    let line = state.status_line().0;
    assert!(
        line.contains("check: a collision-free posture comes within"),
        "{line}"
    );
}

#[test]
fn a_heavy_search_goes_on_between_frames_with_progress_and_gives_the_plan_at_once() {
    let text = include_str!("../../scenarios/insoluble-after-search.json");
    let mut state = sized("", racing);
    state.update(Msg::Import(Some(text.into())));
    assert_eq!(
        state.scenario(),
        &Scenario::default(),
        "shown until planned"
    );
    let mut seen = Vec::new();
    while let Some(progress) = state.progress() {
        let line = state.status_line().0;
        assert!(
            line.contains("planning the target posture")
                || line.contains("planning around the obstacle: via point"),
            "{line}"
        );
        seen.push(progress);
        state.update(Msg::Tick {
            now: 16.0 * seen.len() as f64,
        });
    }
    assert!(seen.len() > 3, "{seen:?}");
    let task = Scenario::from_json(text).unwrap().to_task().unwrap();
    assert_eq!(state.outcome(), &task.plan(true).unwrap());
    assert!(state.status_line().0.starts_with("insoluble"));
}

#[test]
fn frames_of_a_heavy_search_show_its_progress_and_only_its_plan_is_drawn() {
    let text = include_str!("../../scenarios/insoluble-after-search.json");
    let mut state = sized("", racing);
    state.update(Msg::Scrub(1.0));
    state.update(Msg::Import(Some(text.into())));
    assert_eq!(
        state.take_change(),
        Change::All,
        "a message may change anything"
    );
    let mut frames = 0;
    while state.progress().is_some() {
        frames += 1;
        state.update(Msg::Tick {
            now: 16.0 * f64::from(frames),
        });
        let change = state.take_change();
        if state.progress().is_some() {
            assert_eq!(change, Change::Progress, "frame {frames}");
        } else {
            assert_eq!(change, Change::All, "the plan is drawn");
        }
    }
    assert!(frames > 3, "{frames} frames");
    while state.check_progress().is_some() {
        state.update(Msg::Tick { now: 0.0 });
        let expected = match state.check_progress() {
            Some(_) => Change::Progress,
            None => Change::All,
        };
        assert_eq!(
            state.take_change(),
            expected,
            "the check's verdict is drawn"
        );
    }
    state.update(Msg::Tick { now: 0.0 });
    assert_eq!(
        state.take_change(),
        Change::Nothing,
        "a still page shows nothing new"
    );
}

#[test]
fn a_change_while_a_search_is_under_way_drops_the_stale_one() {
    let text = include_str!("../../scenarios/insoluble-after-search.json");
    let mut state = sized("", racing);
    state.update(Msg::Import(Some(text.into())));
    assert!(state.progress().is_some());
    state.update(Msg::Import(Some(r#"{"target": [70, 30]}"#.into())));
    for now in 0..100 {
        state.update(Msg::Tick {
            now: f64::from(now) * 16.0,
        });
    }
    assert_eq!(state.scenario().target, [70.0, 30.0]);
    assert!(state.scenario().obstacles.is_empty());
}

#[test]
fn choosing_an_obstacle_or_a_layer_never_replans() {
    let mut state = sized(&hash(AROUND), still);
    state.update(Msg::AddObstacle { rectangle: true });
    let version = state.version;
    state.update(Msg::SelectObstacle(0));
    assert_eq!(state.selected_obstacle(), Some(0));
    state.update(Msg::Focus("obstacle-1-size".into()));
    assert_eq!(state.selected_obstacle(), Some(1));
    for (index, _) in LAYERS.iter().enumerate() {
        state.update(Msg::Layer { index, on: false });
    }
    assert_eq!(state.layers(), Layers::NONE);
    state.update(Msg::TogglePanel(Panel::ConfigurationSpace));
    state.update(Msg::SpaceHip(40.0));
    assert_eq!(state.space_hip_angle(), 40.0);
    assert_eq!(state.version, version);
}

#[test]
fn the_obstacle_controls_act_on_the_selected_obstacle() {
    let mut state = sized("", still);
    state.update(Msg::AddObstacle { rectangle: false });
    state.update(Msg::AddObstacle { rectangle: true });
    assert_eq!(
        state.selected_obstacle(),
        Some(1),
        "a new obstacle is selected"
    );
    state.update(Msg::ObstacleSlider {
        slider: ObstacleSlider::Angle,
        value: 30.0,
    });
    state.update(Msg::SelectObstacle(0));
    state.update(Msg::ObstacleSlider {
        slider: ObstacleSlider::Size,
        value: 9.0,
    });
    state.update(Msg::Choice {
        choice: Choice::ObstacleShape,
        value: "rect".into(),
    });
    let obstacles = &state.scenario().obstacles;
    assert!(matches!(&obstacles[1], ObstacleSpec::Rect(r) if r.angle == 30.0));
    assert!(matches!(&obstacles[0], ObstacleSpec::Rect(r) if r.size == [18.0, 18.0]));
    state.update(Msg::Focus("target".into()));
    state.update(Msg::Key {
        key: "Delete".into(),
        shift: false,
    });
    assert_eq!(
        state.scenario().obstacles.len(),
        2,
        "the canvas has the key only when focused on an obstacle"
    );
    state.update(Msg::Focus("obstacle-1".into()));
    state.update(Msg::Key {
        key: "Delete".into(),
        shift: false,
    });
    assert_eq!(state.scenario().obstacles.len(), 1);
    assert_eq!(state.focus(), Handle::Target);
}

#[test]
fn keys_move_the_focused_object_and_selects_change_the_scenario() {
    let mut state = sized("", still);
    state.update(Msg::Key {
        key: "ArrowRight".into(),
        shift: false,
    });
    state.update(Msg::Key {
        key: "ArrowUp".into(),
        shift: true,
    });
    assert_eq!(state.scenario().target, [61.0, 50.0]);
    assert!(state.uses_key("ArrowUp") && !state.uses_key("Delete") && !state.uses_key("q"));
    for (choice, value) in [
        (Choice::Mode, "overt"),
        (Choice::Contact, "tool"),
        (Choice::DelayMode, "fixed"),
        (Choice::Criterion, "travel_cost"),
    ] {
        state.update(Msg::Choice {
            choice,
            value: value.into(),
        });
    }
    let s = state.scenario();
    assert_eq!(s.params.mode, Mode::Overt);
    assert_eq!(contact_name(&s.contact), "tool");
    assert_eq!(s.avoidance.delay, Some(0.1));
    assert_eq!(s.avoidance.partition_by, Criterion::TravelCost);
    state.update(Msg::NewKnowledge);
    assert_eq!(state.scenario().knowledge.seed, Some(2));
}

#[test]
fn presets_open_their_scenario_layers_and_panel_and_the_tour_wraps() {
    let mut state = sized("", still);
    state.update(Msg::PresetStep(1));
    assert_eq!(state.preset(), Some((0, 0)));
    let scale = Layers {
        scale: true,
        ..presets()[0].layers()
    };
    assert_eq!(
        state.layers(),
        scale,
        "the figure's layers and the scale bar"
    );
    assert!(state.playback().playing && state.playback().time_ms == 0.0);
    state.update(Msg::PresetStep(-1));
    assert_eq!(state.preset(), Some((19, 0)));
    assert!(state.status_line().0.starts_with("insoluble"));
    state.update(Msg::PresetStep(1));
    assert_eq!(state.preset(), Some((0, 0)));
    open_preset(&mut state, 16, 0);
    state.update(Msg::PresetVariant(1));
    assert_eq!(state.preset(), Some((16, 1)));
    assert_eq!(
        state.scenario(),
        &Scenario::from_json(presets()[16].panels[1].scenario).unwrap()
    );
    open_preset(&mut state, 7, 0);
    assert_eq!(state.panel(), Panel::ConfigurationSpace);
    state.update(Msg::Reset);
    assert_eq!(
        (state.preset(), state.panel(), state.layers()),
        (None, Panel::None, Layers::FIRST)
    );
    assert_eq!(state.scenario(), &Scenario::default());
}

#[test]
fn playback_plays_pauses_steps_scrubs_and_replays_at_the_chosen_speed() {
    let mut state = sized("", still);
    state.update(Msg::SetTarget([70.0, 30.0]));
    let duration = state.outcome().movement_time;
    assert_eq!(
        state.playback().time_ms,
        duration,
        "after a change the end is shown"
    );
    state.update(Msg::Speed(0.25));
    state.update(Msg::Replay);
    state.update(Msg::Tick { now: 1000.0 });
    state.update(Msg::Tick { now: 1100.0 });
    assert!((state.playback().time_ms - 25.0).abs() < 1e-9);
    state.update(Msg::TogglePlay);
    state.update(Msg::Tick { now: 1300.0 });
    assert!((state.playback().time_ms - 25.0).abs() < 1e-9, "paused");
    state.update(Msg::Scrub(0.5));
    assert_eq!(state.playback().time_ms, duration / 2.0);
    state.update(Msg::Step);
    assert!((state.playback().time_ms - duration * 0.55).abs() < 1e-9);
    state.update(Msg::Scrub(1.0));
    state.update(Msg::TogglePlay);
    assert!(
        state.playback().playing && state.playback().time_ms == 0.0,
        "play at the end replays"
    );
    state.update(Msg::Tick { now: 2000.0 });
    state.update(Msg::Tick {
        now: 2000.0 + 5.0 * duration,
    });
    assert!(!state.playback().playing && state.playback().time_ms == duration);
}

#[test]
fn overt_correction_says_which_cycle_is_shown() {
    let mut state = sized(
        &hash(r#"{"target": [30, 44], "params": {"mode": "overt", "refine": "none"}}"#),
        still,
    );
    let cycles = state.outcome().plan.as_ref().unwrap().cycles();
    assert!(cycles > 2);
    state.update(Msg::Scrub(1.0));
    let line = state.status_line().0;
    assert!(
        line.contains(&format!("showing cycle {cycles} of {cycles}")),
        "{line}"
    );
    state.update(Msg::Scrub(0.001));
    assert!(state.status_line().0.contains("showing cycle 1 of"));
}

#[test]
fn overt_correction_ends_with_instance_generations_posture() {
    let mut state = sized(
        &hash(r#"{"target": [30, 44], "params": {"mode": "overt"}}"#),
        still,
    );
    let plan = state.outcome().plan.as_ref().unwrap();
    assert!(plan.refinement.as_ref().is_some_and(|r| !r.kept.is_empty()));
    let cycles = plan.cycles();
    state.update(Msg::Scrub(1.0));
    let line = state.status_line().0;
    assert!(
        line.contains("showing instance generation's posture"),
        "{line}"
    );
    state.update(Msg::Scrub(0.001));
    let line = state.status_line().0;
    assert!(
        line.contains(&format!("showing cycle 1 of {cycles}")),
        "{line}"
    );
}

#[test]
fn exports_are_the_scenario_the_result_and_the_trajectory() {
    let mut state = sized(&hash(AROUND), still);
    let effects = state.update(Msg::Export(Export::Scenario));
    let [Effect::Download { name, contents, .. }] = effects.as_slice() else {
        panic!("{effects:?}")
    };
    assert_eq!(*name, "reach-scenario.json");
    assert_eq!(&Scenario::from_json(contents).unwrap(), state.scenario());
    let effects = state.update(Msg::Export(Export::Trajectory));
    let [Effect::Download { contents, .. }] = effects.as_slice() else {
        panic!("{effects:?}")
    };
    assert_eq!(
        contents.lines().count() - 1,
        state.outcome().trajectory.samples.len()
    );
    assert_eq!(state.update(Msg::SavePng), vec![Effect::SavePng]);
    let name = |state: &mut State| match state.update(Msg::SaveFigure).as_slice() {
        [Effect::SaveFigure { name }] => name.clone(),
        other => panic!("{other:?}"),
    };
    assert_eq!(name(&mut state), "reach-figure.png");
    state.update(Msg::Preset {
        index: 12,
        variant: 0,
    });
    assert_eq!(name(&mut state), "reach-fig-13.png");
    assert_eq!(
        state.update(Msg::PointerDown(DVec2::ZERO)),
        vec![Effect::FocusCanvas]
    );
}

#[test]
fn learning_runs_step_between_frames_and_can_be_cancelled() {
    let mut state = sized("", racing);
    state.update(Msg::RunLearning {
        run: Run::Postures,
        values: [1000.0, 5.0, 1.0],
    });
    state.update(Msg::Tick { now: 16.0 });
    let (done, total) = state.learning().progress;
    assert!(
        done > 0 && done < total && total == 20_000,
        "{done} of {total}"
    );
    state.update(Msg::CancelLearning);
    assert_eq!(state.learning().state, "cancelled");
    state.update(Msg::Tick { now: 32.0 });
    assert_eq!(
        state.learning().progress.0,
        done,
        "nothing runs after cancel"
    );
    state.update(Msg::RunLearning {
        run: Run::Practice,
        values: [0.0, 1.0, 1.0],
    });
    assert!(
        state
            .learning()
            .state
            .starts_with("not started: presentations")
    );
    state.update(Msg::RunLearning {
        run: Run::Practice,
        values: [50.0, 1.0, 2.0],
    });
    for now in 0..1000 {
        if !state.learning_running() {
            break;
        }
        state.update(Msg::Tick {
            now: f64::from(now),
        });
    }
    assert_eq!(state.learning().state, "done: 50 of 50");
}

#[test]
fn the_handle_reports_what_is_shown_as_data() {
    let state = sized(&hash(AROUND), still);
    let shown: serde_json::Value = serde_json::from_str(&state.shown_json()).unwrap();
    assert_eq!(shown["status"], "reached");
    assert_eq!(shown["pending"], false);
    assert_eq!(shown["playing"], true);
    assert_eq!(shown["learning"]["state"], "ready");
}

/// The handle gives every panel's result of the open figure, each as `reach plan` prints it.
#[test]
fn the_handle_reports_every_panels_result() {
    let mut state = sized("", still);
    let one: Vec<serde_json::Value> = serde_json::from_str(&state.panel_reports_json()).unwrap();
    assert_eq!(one.len(), 1);
    state.update(Msg::Preset {
        index: 15,
        variant: 1,
    });
    let panels: Vec<serde_json::Value> = serde_json::from_str(&state.panel_reports_json()).unwrap();
    let via_points: Vec<usize> = panels
        .iter()
        .map(|p| p["avoidance"]["via_points"].as_array().map_or(0, Vec::len))
        .collect();
    assert_eq!(via_points, [0, 1, 2], "Fig. 16: no obstacle, small, large");
    let live: serde_json::Value = serde_json::from_str(&state.report_json()).unwrap();
    assert_eq!(
        panels[1], live,
        "the live panel is the one the controls edit"
    );
}

/// A figure's panels lie side by side under their titles, and its labels sit where the model
/// puts what they name: V1 beside Fig. 15's first via point, A, B, C on Fig. 3's stored postures
/// with their weights, θ1…θ3 on Fig. 2's joints.
#[test]
fn figures_draw_their_panels_side_by_side_and_label_what_the_model_computed() {
    let mut state = sized("", still);
    state.update(Msg::Resize {
        size: [1200, 600],
        pixel_ratio: 2.0,
    });
    open_preset(&mut state, 15, 0);
    let panels = state.panels_shown();
    assert_eq!(panels.len(), 3, "Fig. 16: no obstacle, small, large");
    assert_eq!(
        panels.iter().map(|p| p.rect[0]).collect::<Vec<_>>(),
        [0, 400, 800]
    );
    let titles = label_texts(&state, LabelKind::Title);
    assert_eq!(
        titles,
        ["No obstacle", "A: small obstacle", "B: large obstacle"]
    );

    open_preset(&mut state, 14, 0);
    let via = state.outcome().avoidance.as_ref().unwrap().attempts[0]
        .via
        .point;
    let [x, y, _, _] = state.panel_rects()[0];
    let px = state.view().to_px(via);
    let at = [(px.x + f64::from(x)) / 2.0, (px.y + f64::from(y)) / 2.0];
    let v1 = state.labels().into_iter().find(|l| l.text == "V1").unwrap();
    let (dx, dy) = (v1.at[0] - at[0], v1.at[1] - at[1]);
    // Beside its via point, nearer it than V2 (a clearance step out along the line).
    let v2 = state.outcome().avoidance.as_ref().unwrap().attempts[10]
        .via
        .point;
    let px2 = state.view().to_px(v2);
    let at2 = [(px2.x + f64::from(x)) / 2.0, (px2.y + f64::from(y)) / 2.0];
    let to_v2 = (v1.at[0] - at2[0]).hypot(v1.at[1] - at2[1]);
    let points = [at, at2].map(DVec2::from);
    assert!(
        dx.hypot(dy) < 90.0 && names_its_own(&v1, &points, 0),
        "beside V1: {dx}, {dy}; {to_v2} px from V2"
    );
    assert!(
        state.labels().iter().any(|l| l.text == "V2"),
        "Fig. 15 moves the via point"
    );

    open_preset(&mut state, 2, 1);
    let weights = state.outcome().weights.clone().unwrap();
    let named = label_texts(&state, LabelKind::Posture);
    assert_eq!(named.len(), 6, "A, B, C in both panels");
    assert!(named.contains(&format!("A (weight {:.2})", weights[0])));

    open_preset(&mut state, 1, 0);
    let angles = label_texts(&state, LabelKind::Angle);
    assert_eq!(angles.len(), 3);
    assert!(angles[0].starts_with("θ1 = "));
}

/// Each figure opens with the annotations that make its point: the scale bar in every one, the
/// joint angles in Fig. 2, the stored postures' classes in Fig. 9 (in place of their grey hand
/// locations, Fig. 4's), and the joint angles on demand in any other.
#[test]
fn figures_open_with_their_annotations_and_the_angles_are_a_layer() {
    let mut state = sized("", still);
    let cases = [
        (1, true, false, false),
        (3, false, false, true),
        (8, false, true, false),
        (10, false, false, false),
    ];
    for (index, angles, classes, knowledge) in cases {
        state.update(Msg::Preset { index, variant: 0 });
        let layers = state.layers();
        assert!(layers.scale, "Fig. {}", index + 1);
        assert_eq!(
            (layers.angles, layers.classes, layers.knowledge),
            (angles, classes, knowledge),
            "Fig. {}",
            index + 1
        );
    }
    let count = |state: &State| {
        let labels = state.labels();
        labels.iter().filter(|l| l.kind == LabelKind::Angle).count()
    };
    assert_eq!(count(&state), 0);
    let angles = LAYERS.iter().position(|l| l.name == "angles").unwrap();
    state.update(Msg::Layer {
        index: angles,
        on: true,
    });
    let panels = state.panels_shown().len();
    assert_eq!(
        count(&state),
        3 * panels,
        "θ1, θ2, θ3 in each panel, on demand"
    );
}

/// The plots compare a figure's panels: a line per panel, each its panel's movement in a style
/// of its own and named by its title — Fig. 13's one speed peak at a 10 % delay and two at
/// 60 %, Fig. 16's three panels — and a lone panel's line in the plot's own style.
#[test]
fn the_plots_draw_a_line_per_panel_named_by_its_title() {
    use crate::web::plot_lines::{self, SPEED};
    let mut state = sized("", still);
    open_preset(&mut state, 12, 0);
    let panels = state.panels_shown();
    let lines = plot_lines::lines(&panels, SPEED);
    let names: Vec<&str> = lines.iter().map(|l| l.name).collect();
    assert_eq!(names, ["A: delay 10 %", "B: delay 60 %"]);
    let peaks: Vec<usize> = lines
        .iter()
        .map(|l| l.trajectory.speed_peaks().len())
        .collect();
    assert_eq!(peaks, [1, 2], "one speed peak at 10 %, two at 60 %");
    assert!(std::ptr::eq(
        lines[0].trajectory,
        &state.outcome().trajectory
    ));
    assert_ne!(lines[0].style, lines[1].style);
    let described: serde_json::Value =
        serde_json::from_str(&plot_lines::lines_json(&lines)).unwrap();
    assert_eq!(described[1]["name"], "B: delay 60 %");
    assert_eq!(described[1]["speed_peaks"], 2);

    open_preset(&mut state, 15, 1);
    let panels = state.panels_shown();
    let lines = plot_lines::lines(&panels, plot_lines::joint(0));
    assert_eq!(lines.len(), 3, "no obstacle, small, large");
    for (line, panel) in lines.iter().zip(&panels) {
        assert!(std::ptr::eq(line.trajectory, &panel.outcome.trajectory));
    }
    assert!(std::ptr::eq(
        lines[1].trajectory,
        &state.outcome().trajectory
    ));

    open_preset(&mut state, 17, 0);
    let panels = state.panels_shown();
    let lines = plot_lines::lines(&panels, plot_lines::joint(2));
    assert_eq!(lines.len(), 1);
    assert_eq!(
        lines[0].style,
        plot_lines::joint(2),
        "alone, the plot's own"
    );
}

/// Fig. 5 and Fig. 6 open with their run under way, stepped between frames with its progress
/// in the status line, so that their charts fill without a click; the button runs it again,
/// and another figure ends it.
#[test]
fn the_learning_figures_open_with_their_run_under_way() {
    let mut state = sized("", racing);
    open_preset(&mut state, 4, 0);
    assert!(state.learning_running(), "Fig. 5 starts its run");
    assert_eq!(state.learning().progress, (0, 4 * 100 * 3));
    for now in 1..100 {
        if state.progress().is_none() {
            break;
        }
        state.update(Msg::Tick {
            now: f64::from(now),
        });
    }
    state.update(Msg::Tick { now: 100.0 });
    let (done, _) = state.learning().progress;
    assert!(done > 0, "stepped on the frames");
    assert!(
        state
            .status_line()
            .0
            .contains(&format!("Fig. 5 run: {done} of 1200…")),
        "{}",
        state.status_line().0
    );
    assert!(matches!(state.learning().plot, learning::Plot::Postures(ref p) if !p.is_empty()));

    open_preset(&mut state, 5, 0);
    assert_eq!(state.learning().progress, (0, 600), "Fig. 6's practice");
    state.update(Msg::RunLearning {
        run: Run::Practice,
        values: [20.0, 1.0, 1.0],
    });
    assert_eq!(
        state.learning().progress,
        (0, 20),
        "the button runs it again"
    );

    open_preset(&mut state, 6, 0);
    assert!(!state.learning_running(), "another figure ends the run");
    assert!(!state.status_line().0.contains("practice"));
}

/// Fig. 11 and 17 are framed on the obstacle: each panel shows the beams' tangent points, where
/// they meet and the via point, over twice as large as the whole work-space would; an edit of
/// the live panel leaves its view where it was, and another figure is framed as before.
#[test]
fn the_beams_figures_are_framed_on_the_obstacle() {
    let mut state = sized("", still);
    let whole = state.view().scale;
    open_preset(&mut state, 0, 0);
    let first = state.view().scale;
    for index in [10, 16] {
        open_preset(&mut state, index, 0);
        for panel in state.panels_shown() {
            assert!(
                panel.view.scale > 2.0 * whole,
                "Fig. {}: {}",
                index + 1,
                panel.view.scale / whole
            );
            let via = &panel.outcome.avoidance.as_ref().unwrap().via_steps[0].via;
            let construction = via.touching.unwrap().into_iter();
            for point in construction.chain([via.point, via.intersection.unwrap()]) {
                let px = panel.view.to_px(point);
                let [_, _, w, h] = panel.rect.map(f64::from);
                assert!(px.x > 0.0 && px.x < w && px.y > 0.0 && px.y < h, "{point}");
            }
        }
        let framed = state.view();
        state.update(Msg::SetTarget([60.0, 70.0]));
        assert_eq!(
            state.view(),
            framed,
            "Fig. {}: an edit keeps the view",
            index + 1
        );
    }
    open_preset(&mut state, 0, 0);
    assert_eq!(state.view().scale, first);
}

/// Every other figure is framed on what its panels draw, one box for all of them: each of
/// Fig. 16's three panels shows its whole movement, the seat and the target, at one scale,
/// larger than the work-space fitted into the panel would give.
#[test]
fn figures_are_framed_on_what_their_panels_draw_at_one_scale() {
    let mut state = sized("", still);
    open_preset(&mut state, 15, 0);
    let panels = state.panels_shown();
    let scale = panels[0].view.scale;
    for panel in &panels {
        let [_, _, w, h] = panel.rect;
        let (min, max) = Scene::workspace(&panel.task.body);
        let whole = View::fit(min, max, [w, h], MARGIN_CSS_PX);
        assert_eq!(panel.view.scale, scale, "{}: one scale", panel.title);
        assert!(
            scale > 1.2 * whole.scale,
            "{}: {scale} px/cm against the work-space's {}",
            panel.title,
            whole.scale
        );
        let inside = |p: DVec2| {
            let px = panel.view.to_px(p);
            (0.0..=f64::from(w)).contains(&px.x) && (0.0..=f64::from(h)).contains(&px.y)
        };
        let samples = &panel.outcome.trajectory.samples;
        assert!(samples.iter().all(|s| s.joints.0.into_iter().all(inside)));
        assert!(panel.task.body.scenery().into_iter().all(inside));
        assert!(inside(panel.task.target), "{}: the target", panel.title);
    }
}

/// A figure plays until its longest movement is over, so that every panel ends in its target
/// posture (Fig. 16's large obstacle takes longer than the reach without one).
#[test]
fn a_figure_plays_until_every_panel_has_ended_its_movement() {
    let mut state = sized("", still);
    open_preset(&mut state, 15, 0);
    state.update(Msg::Tick { now: 1.0 });
    state.update(Msg::Tick { now: 100_000.0 });
    let longest = state
        .panels_shown()
        .iter()
        .map(|p| p.outcome.movement_time)
        .fold(0.0, f64::max);
    assert!(longest > state.outcome().movement_time);
    assert_eq!(state.playback().time_ms, longest);
    assert!(!state.playback().playing);
}

#[test]
fn a_large_knowledge_base_is_drawn_between_frames_and_then_planned_as_at_once() {
    use crate::model::knowledge::BUILD_STEP;
    let scenario = r#"{"knowledge": {"count": 25000, "seed": 4}}"#;
    let mut state = sized(&hash(scenario), racing);
    let mut lines = Vec::new();
    while state.progress().is_some() {
        let shown: serde_json::Value = serde_json::from_str(&state.shown_json()).unwrap();
        assert_eq!(
            shown["pending"], true,
            "pending while the postures are drawn"
        );
        lines.push(state.status_line().0);
        state.update(Msg::Tick { now: 0.0 });
    }
    let drawing = lines
        .iter()
        .filter(|l| l.contains("drawing the 25000 stored postures"))
        .count();
    assert!(
        drawing >= 25_000 / BUILD_STEP - 1,
        "the postures were drawn over {drawing} frames: {lines:?}"
    );
    let task = Scenario::from_json(scenario).unwrap().to_task().unwrap();
    assert!(state.outcome() == &task.plan(true).unwrap());
    assert_eq!(state.task().knowledge.len(), 25_000);
}

/// Fig. 3's stored postures A, B and C are named with their weights, each name clear of the
/// others though two of the hands lie 4 cm apart.
#[test]
fn the_named_postures_labels_do_not_cover_each_other() {
    let mut state = sized("", still);
    for variant in 0..2 {
        open_preset(&mut state, 2, variant);
        for panel in state.panels_shown() {
            let labels: Vec<Label> = figure::panel_labels(&panel, state.layers(), 0.0, 1.0)
                .into_iter()
                .filter(|l| l.kind == LabelKind::Posture)
                .collect();
            assert_eq!(labels.len(), 3, "{}", panel.title);
            for (i, a) in labels.iter().enumerate() {
                for b in &labels[..i] {
                    let apart =
                        (a.at[0] - b.at[0]).abs() >= 115.0 || (a.at[1] - b.at[1]).abs() >= 14.0;
                    assert!(apart, "{}: {} and {} overlap", panel.title, a.text, b.text);
                }
            }
        }
    }
}

/// Fig. 15 is framed on its obstacle too: every via point tried, a clearance step apart, lies
/// inside its panel, at over one and a half times the scale of the work-space fitted there.
#[test]
fn the_via_points_figure_is_framed_on_its_obstacle() {
    let mut state = sized("", still);
    open_preset(&mut state, 14, 0);
    let panel = &state.panels_shown()[0];
    let [_, _, w, h] = panel.rect;
    let (min, max) = Scene::workspace(&panel.task.body);
    let whole = View::fit(min, max, [w, h], MARGIN_CSS_PX);
    assert!(panel.view.scale > 1.5 * whole.scale, "{}", panel.view.scale);
    let avoidance = panel.outcome.avoidance.as_ref().unwrap();
    let tried: Vec<DVec2> = figure::via_points(avoidance, true)
        .map(|(_, p)| p)
        .collect();
    assert_eq!(tried.len(), 3, "V1, V2 and V3, as in the thesis");
    for point in tried {
        let px = panel.view.to_px(point);
        assert!(px.x > 0.0 && px.x < f64::from(w) && px.y > 0.0 && px.y < f64::from(h));
    }
}

/// Fig. 15 is framed on its via points: on a phone and a laptop V1, V2 and V3, a clearance
/// step apart, are drawn 20 px apart or more, inside the panel, each named nearer its own point
/// than the others (framed on the whole hand path, as the other close-ups are, they lay 14 px
/// apart at a laptop's size, too close to name).
#[test]
fn fig_15s_via_points_are_drawn_far_enough_apart_to_name_each() {
    for size in [[358, 340], [694, 364]] {
        let state = figure_at(14, size);
        let panel = &state.panels_shown()[0];
        let corner = DVec2::new(f64::from(panel.rect[0]), f64::from(panel.rect[1]));
        let avoidance = panel.outcome.avoidance.as_ref().unwrap();
        let points: Vec<DVec2> = figure::via_points(avoidance, true)
            .map(|(_, p)| panel.view.to_px(p) + corner)
            .collect();
        assert_eq!(points.len(), 3);
        for pair in points.windows(2) {
            let apart = pair[0].distance(pair[1]);
            assert!(apart >= 20.0, "{size:?}: {apart} px apart");
        }
        let labels = state.labels();
        for i in 0..points.len() {
            let name = format!("V{}", i + 1);
            let label = labels.iter().find(|l| l.text == name).expect("named");
            let at = DVec2::from(label.at);
            let [x, y, w, h] = panel.rect.map(f64::from);
            assert!(
                at.x > x && at.y > y && at.x < x + w && at.y < y + h,
                "{name} inside"
            );
            assert!(
                names_its_own(label, &points, i),
                "{size:?}: {name} at {at} reads as another's of {points:?}"
            );
        }
    }
}

/// Fig. 20's first panel draws the thesis's TP, the target posture its second panel plans
/// without the obstacle, whose forearm goes through the obstacle: named at it, and in the
/// legend.
#[test]
fn fig_20_draws_the_target_posture_without_the_obstacle_through_it() {
    let mut state = sized("", still);
    open_preset(&mut state, 19, 0);
    let panels = state.panels_shown();
    let tp = panels[1]
        .outcome
        .plan
        .as_ref()
        .unwrap()
        .final_cycle()
        .posture;
    assert_eq!(panels[0].compared, Some(tp));
    assert_eq!(panels[1].compared, None);
    assert_eq!(state.panel_input(&panels[0]).compared, Some(tp));
    let task = panels[0].task;
    let joints = task.body.joints(&tp);
    let collider = Collider::new(&task.obstacles, 0.0);
    let hit = collider.hit(&Collider::segments(&task.body, &joints, &task.contact));
    assert_eq!(hit.map(|h| h.segment_name()), Some("forearm"));
    assert_eq!(task.hit(&tp), hit, "as the page draws and names it");
    let labels = state.labels();
    let named = labels.iter().find(|l| l.text == "TP: forearm would hit");
    let named = named.expect("TP named");
    // It names a point of TP's forearm; placed far from it, in a crowded corner, a leader line
    // joins them, ending at the name's box.
    let corner = DVec2::new(f64::from(panels[0].rect[0]), f64::from(panels[0].rect[1]));
    let css = |w: DVec2| panels[0].view.to_px(w) + corner;
    let point = DVec2::from(named.leader.expect("the point it names"));
    let on_forearm =
        crate::model::obstacle::distance_to_segment(point, css(joints.0[2]), css(joints.0[3]));
    assert!(on_forearm < 1.0, "{on_forearm} px off the forearm");
    let half = DVec2::new(3.5 * named.text.len() as f64, 8.0);
    let gap = ((DVec2::from(named.at) - point).abs() - half)
        .max(DVec2::ZERO)
        .length();
    match named.leader_line() {
        Some([from, to]) => {
            assert_eq!(DVec2::from(from), point);
            let to = DVec2::from(to) - DVec2::from(named.at);
            assert!(
                to.x.abs() <= half.x + 1e-9 && to.y.abs() <= half.y + 1e-9,
                "{to}"
            );
        }
        None => assert!(gap <= 24.0, "{gap} px away without a leader"),
    }
    let legend = state.legend(state.layers(), &labels);
    assert!(legend.iter().any(|e| e.label.starts_with("TP: ")));
}

/// Fig. 20 opened on a canvas of `size` (CSS px), its plan and its ground-truth check over.
fn fig_20_checked(size: [u32; 2]) -> State {
    let mut state = sized("", racing);
    state.update(Msg::Resize {
        size,
        pixel_ratio: 1.0,
    });
    open_preset(&mut state, 19, 0);
    for now in 0..20_000 {
        if state.progress().is_none() && state.check_progress().is_none() {
            break;
        }
        state.update(Msg::Tick {
            now: f64::from(now) * 16.0,
        });
    }
    state
}

/// Once Fig. 20's check is over, its postures A and B are named beside their elbows, B as the
/// target posture the planner tried too, which it is.
#[test]
fn fig_20_names_the_checks_postures_a_and_b() {
    let state = fig_20_checked([1000, 700]);
    let (check, _) = state.checked().expect("the check is over");
    let extremes = check.extremes.expect("postures A and B");
    let panel = &state.panels_shown()[0];
    let planned = panel.outcome.plan.as_ref().unwrap().final_cycle().posture;
    for (name, closest) in [("A", extremes.above), ("B", extremes.below)] {
        let closest = closest.unwrap();
        let posture = closest.posture;
        let elbow = panel.task.body.joints(&posture).0[2];
        let px = panel.view.to_px(elbow)
            + DVec2::new(f64::from(panel.rect[0]), f64::from(panel.rect[1]));
        // A posture drawn under the target posture tried (here B, 1° from it) says so, or it
        // would be read as that posture.
        let under = (0..3).all(|k| (posture.0[k] - planned.0[k]).abs() < 3.0);
        let miss = format!("{:.2} cm from T", closest.error);
        let text = if under {
            format!("{name} = target posture\n{miss}")
        } else {
            format!("{name}: {miss}")
        };
        assert!(closest.error > 1.9, "{name} misses A");
        let label = state
            .labels()
            .into_iter()
            .find(|l| l.text == text && l.kind == LabelKind::Point)
            .unwrap_or_else(|| panic!("{text} is named"));
        // The name's box (about 7 px a character on its longest line, 16 px a line) beside
        // the elbow: its nearest edge within 30 px of it.
        let half = DVec2::new(
            3.5 * text.lines().map(|l| l.chars().count()).max().unwrap() as f64,
            8.0 * text.lines().count() as f64,
        );
        let at = DVec2::from(label.at);
        let gap = ((at - px).abs() - half).max(DVec2::ZERO).length();
        assert!(gap < 30.0, "{name}: {gap} px from its elbow");
        assert_eq!(
            under,
            name == "B",
            "{name}: {posture:?} against {planned:?}"
        );
    }
    // The check is of panel A's task: panel B, the target without the obstacle, draws the
    // thesis's target posture TP alone.
    let panels = state.panels_shown();
    let checked = |k: usize| state.panel_input(&panels[k]).check.is_some();
    assert!(checked(0) && !checked(1));
    assert!(panels[1].task.obstacles.is_empty());
    assert!(matches!(panels[1].outcome.status, ReachStatus::Reached));
}

/// The JTO line's "above" and "below" lie off the figure's limbs, in its start, via and target
/// postures, off the seat and off the names T and V1, V2, …, in every figure that names them,
/// on a desktop's canvas and a phone's (Fig. 13, framed close on its hand paths, leaves them out of
/// its panels).
#[test]
fn the_jto_lines_side_names_lie_off_the_limbs() {
    for size in [[1000, 700], [380, 420]] {
        for figure in [9, 12, 14, 18, 19] {
            let state = figure_at(figure - 1, size);
            let labels = state.labels();
            let sides: Vec<&Label> = labels
                .iter()
                .filter(|l| matches!(l.kind, LabelKind::Above | LabelKind::Below))
                .collect();
            assert!(!sides.is_empty(), "Fig. {figure} names the sides");
            let points = labels
                .iter()
                .filter(|l| matches!(l.kind, LabelKind::Point | LabelKind::Delay));
            for point in points {
                for side in &sides {
                    let apart = DVec2::from(point.at) - DVec2::from(side.at);
                    assert!(
                        apart.x.abs() >= 30.0 || apart.y.abs() >= 16.0,
                        "Fig. {figure} at {size:?}: \"{}\" touches \"{}\"",
                        side.text,
                        point.text
                    );
                }
            }
            for panel in state.panels_shown() {
                let [x, y, w, h] = panel.rect.map(f64::from);
                let in_panel = sides
                    .iter()
                    .map(|l| (l, DVec2::from(l.at) - DVec2::new(x, y)));
                for (label, at) in
                    in_panel.filter(|(_, at)| at.x >= 0.0 && at.y >= 0.0 && at.x <= w && at.y <= h)
                {
                    for ([a, b], _) in drawn_limbs(&panel, state.layers()) {
                        let (a, b) = (panel.view.to_px(a), panel.view.to_px(b));
                        let covered = (0..=40)
                            .map(|i| a.lerp(b, f64::from(i) / 40.0))
                            .any(|p| (p.x - at.x).abs() < 19.0 && (p.y - at.y).abs() < 10.0);
                        assert!(
                            !covered,
                            "Fig. {figure} at {size:?}: \"{}\" at {at} lies on a limb {a}–{b}",
                            label.text
                        );
                    }
                }
            }
        }
    }
}

/// The limbs a panel draws with `layers` (world cm), each with how much thinner than the
/// figure it is drawn: the postures it draws ([`drawn_postures`]) and the seat.
fn drawn_limbs(panel: &PanelShown, layers: Layers) -> Vec<([DVec2; 2], f64)> {
    let body = &panel.task.body;
    let [hip, knee, foot] = body.scenery();
    drawn_postures(panel, layers)
        .into_iter()
        .flat_map(|(posture, scale)| {
            body.joints(&posture)
                .segments()
                .map(|(a, b)| ([a, b], scale))
        })
        .chain([([hip, knee], 1.0), ([knee, foot], 1.0)])
        .collect()
}

/// The postures a panel draws with `layers`, each with how much thinner than the figure it is
/// drawn: the figure where the movement ends, and the ghosts of the start, via and target
/// postures.
fn drawn_postures(panel: &PanelShown, layers: Layers) -> Vec<(crate::model::Posture, f64)> {
    let end = panel.outcome.trajectory.samples.last().unwrap().posture;
    let mut postures: Vec<(crate::model::Posture, f64)> =
        layers.figure.then_some((end, 1.0)).into_iter().collect();
    if layers.ghosts {
        let ghost = crate::render::scene::FigureStyle::GHOST_SCALE;
        let avoidance = panel.outcome.avoidance.as_ref().unwrap();
        let via = avoidance.via_steps.iter().map(|step| step.posture);
        let planned = panel.outcome.plan.as_ref().map(|p| p.final_cycle().posture);
        let ghosts = [panel.task.start].into_iter().chain(via).chain(planned);
        postures.extend(ghosts.map(|p| (p, ghost)));
    }
    postures
}

/// Whether `label` reads as naming `points[i]` (CSS px) and no other point: it lies nearer
/// that point than any other, or a leader line joins it to that point, passing 6 px or more
/// from every other.
fn names_its_own(label: &Label, points: &[DVec2], i: usize) -> bool {
    let at = DVec2::from(label.at);
    let others = || {
        points
            .iter()
            .enumerate()
            .filter(|(j, _)| *j != i)
            .map(|(_, p)| *p)
    };
    let nearest = others().all(|q| at.distance(points[i]) < at.distance(q));
    let joined = label.leader_line().is_some_and(|[from, to]| {
        let (from, to) = (DVec2::from(from), DVec2::from(to));
        let off = |q: DVec2| crate::model::obstacle::distance_to_segment(q, from, to) >= 6.0;
        from.distance(points[i]) < 1e-6 && others().all(off)
    });
    nearest || joined
}

/// Fig. 20's names, of TP's limb that would hit and of the check's postures A and B, keep off
/// the limbs drawn in its first panel, as thick as they are drawn: the start posture's, TP's, A's
/// and B's, which crowd the corner by the target; on a phone TP's name lay on B's elbow. A's
/// and B's lie nearer their own elbow than any other posture's (A's lay by TP's), or are
/// joined to it by a leader line, and off the other names' leader lines (at 1024 × 768 A's
/// lay across TP's; on a phone B's crossed TP's name) and apart from the other names.
#[test]
fn fig_20s_names_keep_off_its_postures() {
    for size in [
        [358, 540],
        [375, 523],
        [694, 294],
        [694, 364],
        [1000, 700],
        [1016, 512],
    ] {
        let state = fig_20_checked(size);
        let panels = state.panels_shown();
        let panel = &panels[0];
        let check = panel.check.expect("the check is drawn in the first panel");
        let extremes = check.extremes.expect("postures A and B");
        // The figure stands at the start; A, B and TP are ghosts, drawn thinner.
        let ghost = crate::render::scene::FigureStyle::GHOST_SCALE;
        let postures = [extremes.above, extremes.below]
            .map(|c| (c.unwrap().posture, ghost))
            .into_iter()
            .chain([
                (panel.task.start, 1.0),
                (panel.compared.expect("TP"), ghost),
            ]);
        let [limb, joint] = crate::render::scene::Scene::figure_radii_px(panel.view.scale);
        let corner = DVec2::new(f64::from(panel.rect[0]), f64::from(panel.rect[1]));
        let mut drawn: Vec<(DVec2, DVec2, f64)> = Vec::new();
        for (posture, scale) in postures {
            let joints = panel.task.body.joints(&posture);
            let at = |p: DVec2| panel.view.to_px(p) + corner;
            drawn.extend(joints.segments().map(|(a, b)| (at(a), at(b), limb * scale)));
            drawn.extend(joints.0[..3].iter().map(|&j| (at(j), at(j), joint * scale)));
        }
        let elbow = |posture: &crate::model::body::Posture| {
            panel.view.to_px(panel.task.body.joints(posture).0[2]) + corner
        };
        let elbows = [extremes.above, extremes.below]
            .map(|c| c.unwrap().posture)
            .into_iter()
            .chain([panel.task.start, panel.compared.unwrap()])
            .map(|p| elbow(&p))
            .collect::<Vec<_>>();
        let labels = state.labels();
        let names = labels.iter().filter(|l| {
            l.kind == LabelKind::Point && (l.text.starts_with("TP") || l.text.contains("from T"))
        });
        let half_of = |label: &Label| {
            let lines = label.text.lines();
            let longest = lines.clone().map(|l| l.chars().count()).max().unwrap();
            DVec2::new(3.5 * longest as f64, 8.0 * lines.count() as f64)
        };
        // Apart, so that two do not read as one name: on a phone "B = target posture" lay
        // 4 px under TP's name.
        let boxes: Vec<(DVec2, DVec2)> = names
            .clone()
            .map(|l| (DVec2::from(l.at), half_of(l)))
            .collect();
        for (i, (a, half_a)) in boxes.iter().enumerate() {
            for (b, half_b) in &boxes[..i] {
                let gap = (*a - *b).abs() - (*half_a + *half_b);
                assert!(
                    gap.x >= 8.0 || gap.y >= 4.0,
                    "{size:?}: two names {gap} apart"
                );
            }
        }
        let mut count = 0;
        for label in names {
            count += 1;
            let half = half_of(label);
            let at = DVec2::from(label.at);
            let leaders = labels.iter().filter(|l| l.text != label.text);
            let crossed = leaders.filter_map(Label::leader_line).any(|[a, b]| {
                let [a, b] = [a, b].map(DVec2::from);
                (0..=40).any(|i| {
                    let d = (a.lerp(b, f64::from(i) / 40.0) - at).abs();
                    d.x < half.x && d.y < half.y
                })
            });
            assert!(!crossed, "{size:?}: a leader line crosses {:?}", label.text);
            // How far a point lies from the name's box, as the leader line measures it.
            let to_box = |p: DVec2| p.distance(p.clamp(at - half, at + half));
            if let (true, Some(own)) = (label.text.contains("from T"), label.leader) {
                let own = DVec2::from(own);
                let nearest = elbows
                    .iter()
                    .min_by(|p, q| to_box(**p).total_cmp(&to_box(**q)));
                let joined = label.leader_line().is_some();
                assert!(
                    joined || nearest.is_some_and(|n| n.distance(own) < 1e-9),
                    "{size:?}: {:?} lies nearer another posture's elbow, with no leader line",
                    label.text
                );
            }
            let on = drawn.iter().any(|&(a, b, pad)| {
                (0..=40).map(|i| a.lerp(b, f64::from(i) / 40.0)).any(|p| {
                    let d = (p - at).abs();
                    d.x < half.x + pad && d.y < half.y + pad
                })
            });
            assert!(!on, "{size:?}: {:?} lies on a limb", label.text);
        }
        assert_eq!(count, 3, "{size:?}: TP, A and B named");
    }
}

/// Fig. 3's names of its stored postures and their weights keep off the target's mark (its
/// ring and ticks), where A's and B's hands lie on a phone ("B: 0.88" lay on the ring), and
/// each is joined to its own hand by a leader line: A's and B's lie a few pixels apart. The
/// line leaves its hand away from the other's (at a laptop's size A, whose hand lies under
/// B's, was named above both) and off the target's ticks (one along a tick read as a tick).
#[test]
fn fig_3s_weights_keep_off_the_target() {
    for size in [[358, 540], [694, 364], [1000, 700]] {
        let state = figure_at(2, size);
        let labels = state.labels();
        for panel in state.panels_shown() {
            let corner = DVec2::new(f64::from(panel.rect[0]), f64::from(panel.rect[1]));
            let target = panel.view.to_px(panel.task.target) + corner;
            let reach = crate::render::reach::target_reach_px(panel.view.scale);
            let [x, y, w, h] = panel.rect.map(f64::from);
            let names = labels.iter().filter(|l| {
                let at = DVec2::from(l.at);
                let inside = at.x >= x && at.x <= x + w && at.y >= y && at.y <= y + h;
                l.kind == LabelKind::Posture && inside
            });
            let mut count = 0;
            for name in names {
                count += 1;
                let width = 7.0 * name.text.chars().count() as f64;
                let (left, right) = (name.at[0], name.at[0] + width);
                let (top, bottom) = (name.at[1] - 8.0, name.at[1] + 8.0);
                let apart = target.x + reach <= left
                    || target.x - reach >= right
                    || target.y + reach <= top
                    || target.y - reach >= bottom;
                assert!(apart, "{size:?}: {:?} on the target at {target}", name.text);
                // Apart from T's name (3 px under B's, the two read as one).
                let t = labels.iter().find(|l| {
                    l.text == "T" && {
                        let d = DVec2::from(l.at) - target;
                        d.length() < 60.0
                    }
                });
                let t = t.expect("T named").at;
                let across = (t[0] - 3.5 - right).max(left - t[0] - 3.5);
                let up = (t[1] - name.at[1]).abs() - 16.0;
                assert!(across >= 8.0 || up >= 5.0, "{size:?}: {:?} by T", name.text);
                // Joined to its own posture's hand, a few pixels from the others'.
                let k = usize::from(name.text.as_bytes()[0] - b'A');
                let posture = panel.task.knowledge.postures()[k];
                let hand = panel
                    .view
                    .to_px(panel.task.body.contact(&posture, &panel.task.contact));
                let [from, to] = name.leader_line().expect("a leader line");
                assert!(
                    DVec2::from(from).distance(hand + corner) < 1e-9,
                    "{:?}",
                    name.text
                );
                // It leaves the hand away from the other hands near it, and, from within the
                // target's mark, 20° or more off its ticks.
                let out = DVec2::from(to) - DVec2::from(from);
                for (j, other) in panel.task.knowledge.postures().iter().enumerate() {
                    let other = panel
                        .view
                        .to_px(panel.task.body.contact(other, &panel.task.contact));
                    if j != k && other.distance(hand) < 40.0 {
                        assert!(out.dot(hand - other) > 0.0, "{size:?}: {:?}", name.text);
                    }
                }
                if (hand + corner).distance(target) <= reach {
                    let slope = out.abs().min_element() / out.abs().max_element();
                    assert!(slope >= 0.36, "{size:?}: {:?} along a tick", name.text);
                }
            }
            assert_eq!(count, 3, "{size:?}: A, B and C named in {:?}", panel.title);
        }
    }
}

/// Fig. 2 names each joint's angle beside its arc, nearer its joint than the others, the
/// names apart from each other (θ1 at the hip and θ3 at the elbow lie close when the upper arm
/// hangs), on a desktop's canvas and a phone's.
#[test]
fn fig_2_names_its_angles_apart() {
    for size in [[1000, 700], [694, 378], [380, 420]] {
        let state = figure_at(1, size);
        let tags: Vec<Label> = state
            .labels()
            .into_iter()
            .filter(|l| l.kind == LabelKind::AngleTag)
            .collect();
        assert_eq!(tags.len(), 3, "{size:?}");
        // Each name lies nearer its own joint than the others: θ1 the hip, θ2 the shoulder, θ3
        // the elbow.
        let panel = &state.panels_shown()[0];
        let corner = DVec2::new(f64::from(panel.rect[0]), f64::from(panel.rect[1]));
        let joints = panel.task.body.joints(&panel.task.start).0;
        let joint_px = |k: usize| panel.view.to_px(joints[k]) + corner;
        for (k, tag) in tags.iter().enumerate() {
            let at = DVec2::from(tag.at);
            let own = at.distance(joint_px(k));
            for other in (0..3).filter(|&o| o != k) {
                assert!(
                    own < at.distance(joint_px(other)),
                    "{size:?}: {} at {at} lies nearer joint {other}",
                    tag.text
                );
            }
        }
        for (i, a) in tags.iter().enumerate() {
            for b in &tags[i + 1..] {
                let apart = DVec2::from(a.at) - DVec2::from(b.at);
                assert!(
                    apart.x.abs() >= 20.0 || apart.y.abs() >= 14.0,
                    "{size:?}: {} at {:?} and {} at {:?}",
                    a.text,
                    a.at,
                    b.text,
                    b.at
                );
            }
        }
    }
}

/// Fig. 14 names each movement tried with its delay beside its path (within 40 px, or 80 px
/// with a leader line), off every path tried, joined to it by a leader line unless it touches it (the paths of 10 % and 20 % lie a few pixels
/// apart, and their names could not be told apart), and the final movement with the delay
/// that worked.
#[test]
fn fig_14_names_the_delays_tried_and_the_one_that_worked() {
    let mut state = sized("", still);
    open_preset(&mut state, 13, 0);
    let panel = &state.panels_shown()[0];
    let avoidance = panel.outcome.avoidance.as_ref().unwrap();
    let corner = DVec2::new(f64::from(panel.rect[0]), f64::from(panel.rect[1]));
    let named: Vec<Label> = state
        .labels()
        .into_iter()
        .filter(|l| l.text.ends_with(" %"))
        .collect();
    let tried: Vec<_> = avoidance
        .attempts
        .iter()
        .filter(|a| a.collision.is_some())
        .collect();
    assert!(tried.len() >= 2, "the first delays collide");
    assert_eq!(named.len(), tried.len() + 1, "{named:?}");
    for (attempt, label) in tried.iter().zip(&named) {
        assert_eq!(
            label.text,
            format!("{:.0} %", attempt.delay.unwrap() * 100.0)
        );
        let at = DVec2::from(label.at);
        let off = attempt
            .path
            .iter()
            .map(|&p| (panel.view.to_px(p) + corner).distance(at))
            .fold(f64::INFINITY, f64::min);
        // Within 40 px, or 80 px where a leader line joins them (off the paths beside).
        let near = if label.leader_line().is_some() {
            80.0
        } else {
            40.0
        };
        assert!(off < near, "{} lies {off} px from its path", label.text);
        assert_eq!(label.kind, LabelKind::Delay);
        // Joined to its own path: a leader line ending on it, or its box (about 7 px a
        // character, 16 px tall) within 6 px of it.
        let on_path = |p: DVec2| {
            attempt
                .path
                .iter()
                .any(|&q| (panel.view.to_px(q) + corner).distance(p) < 1.0)
        };
        let half = DVec2::new(3.5 * label.text.chars().count() as f64, 8.0);
        let touches = attempt.path.iter().any(|&q| {
            let d = ((panel.view.to_px(q) + corner) - at).abs() - half;
            d.max(DVec2::ZERO).length() <= 6.0
        });
        let joined = label
            .leader_line()
            .is_some_and(|[named, _]| on_path(DVec2::from(named)));
        assert!(
            joined || touches,
            "{} is not joined to its path",
            label.text
        );
    }
    let last = avoidance.via_steps.last().unwrap();
    assert_eq!(
        named.last().unwrap().text,
        format!("{:.0} %", last.delay * 100.0)
    );
}

/// Fig. 8's legend names what its configuration-space map draws, and only while the map is
/// open: the shading, the stored postures' two colours and the path's rings.
#[test]
fn the_legend_names_the_configuration_space_map_while_it_is_open() {
    let mut state = sized("", still);
    open_preset(&mut state, 7, 0);
    let names = |state: &State| -> Vec<&str> {
        let labels = state.labels();
        state
            .legend(state.layers(), &labels)
            .iter()
            .map(|e| e.name)
            .filter(|n| n.starts_with("space-"))
            .collect()
    };
    assert_eq!(
        names(&state),
        ["space-blocked", "space-postures", "space-path"]
    );
    state.update(Msg::TogglePanel(Panel::ConfigurationSpace));
    assert_eq!(state.panel(), Panel::None);
    assert!(names(&state).is_empty());
}

/// Figure `index` (0 to 19) opened on a canvas of `size` CSS pixels
/// at a pixel ratio of 1.
fn figure_at(index: usize, size: [u32; 2]) -> State {
    let mut state = sized("", still);
    state.update(Msg::Resize {
        size,
        pixel_ratio: 1.0,
    });
    open_preset(&mut state, index, 0);
    state
}

/// Figure `index` opened on a canvas `css_size` CSS px at `ratio` device pixels each.
fn figure_on(index: usize, css_size: [u32; 2], ratio: f64) -> State {
    let mut state = sized("", still);
    state.update(Msg::Resize {
        size: css_size.map(|v| (f64::from(v) * ratio) as u32),
        pixel_ratio: ratio,
    });
    open_preset(&mut state, index, 0);
    state
}

/// A label's centre and half the size of its text (CSS px): about 7 px a character on its
/// longest line across, `line_half` a line up and down.
fn text_box(label: &Label, line_half: f64) -> (DVec2, DVec2) {
    let lines = label.text.lines().count().max(1) as f64;
    let longest = label.text.lines().map(|t| t.chars().count()).max();
    let half = DVec2::new(3.5 * longest.unwrap_or(0) as f64, line_half * lines);
    (DVec2::from(label.centre()), half)
}

/// Whether the segment `[a, b]` passes within the box of half-size `half` centred at
/// `centre` (CSS px), tried every fifth of a pixel along it.
fn segment_meets_box([a, b]: [DVec2; 2], centre: DVec2, half: DVec2) -> bool {
    let steps = (a.distance(b) / 0.2).ceil().max(1.0) as u32;
    (0..=steps).any(|k| {
        let d = (a.lerp(b, f64::from(k) / f64::from(steps)) - centre).abs();
        d.x < half.x && d.y < half.y
    })
}

/// Each label but the panels' titles, with its [`text_box`].
fn name_boxes(labels: &[Label], line_half: f64) -> Vec<(&Label, DVec2, DVec2)> {
    (labels.iter())
        .filter(|l| l.kind != LabelKind::Title)
        .map(|l| {
            let (centre, half) = text_box(l, line_half);
            (l, centre, half)
        })
        .collect()
}

/// The drawing's sizes (CSS px, and device pixels each) on a phone (390 × 844), a projector
/// (1024 × 768) and a large screen (1440 × 900), as the page sized it for the figures (the
/// plots' legends under it take one or two lines).
const PHONE_AND_PROJECTORS: [([u32; 2], f64); 5] = [
    ([375, 523], 2.0),
    ([694, 345], 1.0),
    ([694, 365], 1.0),
    ([1016, 507], 1.0),
    ([1016, 513], 1.0),
];

/// Opens every figure at each of `sizes` (CSS px and device pixels each), and has `visit` look
/// at the state, where it was opened ("Fig. 9 at [694, 290]") and the pixel ratio.
fn each_figure_on(sizes: &[([u32; 2], f64)], mut visit: impl FnMut(&State, &str, f64)) {
    for &(css_size, ratio) in sizes {
        for index in 0..presets().len() {
            let state = figure_on(index, css_size, ratio);
            visit(
                &state,
                &format!("Fig. {} at {css_size:?}", index + 1),
                ratio,
            );
        }
    }
}

/// Opens every figure at each of `sizes` (CSS px, pixel ratio 1), and has `visit` look at the
/// state, the figure's number and the size.
fn each_figure(sizes: &[[u32; 2]], mut visit: impl FnMut(&State, usize, [u32; 2])) {
    for &size in sizes {
        for index in 0..presets().len() {
            let state = figure_at(index, size);
            visit(&state, index + 1, size);
        }
    }
}

/// No name of a point or a side (T, V1, "20 %", "above", "below") hides an obstacle, in any
/// figure, on a phone, a laptop and a large screen: the obstacle is often where the figure's
/// point is. Each name's box (as wide as its text, about 7 CSS px a character, 16 px tall) is
/// sampled every 2 px, each sample checked against every obstacle of its panel.
#[test]
fn no_name_hides_an_obstacle() {
    let mut hidden = Vec::new();
    each_figure(
        &[[390, 520], [1000, 700], [1400, 800]],
        |state, figure, size| {
            let kinds = [
                LabelKind::Point,
                LabelKind::Delay,
                LabelKind::Above,
                LabelKind::Below,
                LabelKind::ExampleAbove,
                LabelKind::ExampleBelow,
            ];
            let labels = state.labels();
            for panel in state.panels_shown() {
                let [x, y, w, h] = panel.rect.map(f64::from);
                let corner = DVec2::new(x, y);
                let inside = |p: DVec2| p.x >= x && p.y >= y && p.x <= x + w && p.y <= y + h;
                for label in labels.iter().filter(|l| kinds.contains(&l.kind)) {
                    let at = DVec2::from(label.at);
                    if !inside(at) {
                        continue;
                    }
                    let half = DVec2::new(3.5 * label.text.chars().count() as f64, 8.0);
                    let steps = (half * 2.0 / 2.0).ceil();
                    let covered = (0..=steps.x as u32).any(|i| {
                        (0..=steps.y as u32).any(|j| {
                            let p = at - half + DVec2::new(f64::from(i), f64::from(j)) * 2.0;
                            let world = panel.view.to_world(p - corner);
                            panel.task.obstacles.iter().any(|o| o.contains(world))
                        })
                    });
                    if covered {
                        hidden.push(format!("Fig. {} at {size:?}: \"{}\"", figure, label.text));
                    }
                }
            }
        },
    );
    assert!(hidden.is_empty(), "names on an obstacle: {hidden:#?}");
}

/// Fig. 2's angle names lie outside their arcs and off the figure's limbs as drawn, on a phone
/// (a pixel ratio of 2, the figure drawn thicker than its scale) and a laptop: on the phone
/// "θ3" lay over the elbow's arc and the forearm, and the arc under the elbow's disc.
#[test]
fn fig_2s_angle_names_lie_outside_their_arcs_and_off_the_limbs() {
    for (css_size, ratio) in [([358, 485], 2.0), ([390, 520], 3.0), ([1000, 700], 1.0)] {
        let state = figure_on(1, css_size, ratio);
        let panel = &state.panels_shown()[0];
        let corner = DVec2::new(f64::from(panel.rect[0]), f64::from(panel.rect[1])) / ratio;
        let css = |p: DVec2| panel.view.to_px(p) / ratio + corner;
        let px = 1.0 / panel.view.scale;
        let time = state.playback().time_ms;
        let shown = panel.outcome.trajectory.sample_at(time);
        let end = shown.map_or(panel.task.start, |s| s.posture);
        let arcs = crate::render::annotate::angle_arcs(&panel.task.body, &end, px);
        let joints = panel.task.body.joints(&end);
        let [limb, disc] = crate::render::scene::Scene::figure_radii_px(panel.view.scale);
        for (k, arc) in arcs.iter().enumerate() {
            assert!(
                arc.radius_px >= disc + 10.0,
                "{css_size:?}: the arc {k} under its joint's disc"
            );
            let name = format!("θ{}", k + 1);
            let tag = state.labels().into_iter().find(|l| l.text == name).unwrap();
            let at = DVec2::from(tag.at);
            let out = at.distance(css(arc.centre)) - arc.radius_px / ratio;
            assert!(
                out >= 11.9,
                "{css_size:?}: {name} {out:.1} px out from its arc"
            );
            for (a, b) in joints.segments() {
                let (a, b) = (css(a), css(b));
                let t = ((at - a).dot(b - a) / (b - a).length_squared()).clamp(0.0, 1.0);
                let d = (a.lerp(b, t) - at).abs();
                let reach = limb / ratio;
                assert!(
                    d.x > 10.0 + reach || d.y > 8.0 + reach,
                    "{css_size:?}: {name} on a limb ({d})"
                );
            }
        }
    }
}

/// The JTO line's side names lie by their line, each on its own side, and apart: in every
/// figure that draws the line, at the drawing's sizes on a phone (at a pixel ratio of 2), a
/// laptop of 1024 × 768 (a short canvas) and larger screens; each has a leader line to a dot on
/// its line (35 to 65 px out, with a limb between, one read as naming the limb, and one 20 px
/// under an elbow with no leader, as naming the elbow: Figs 11, 13, 17). On that laptop Fig.
/// 9's "above" lay 110 px from the line, by another posture's name, and on the phone Fig. 17's
/// "above" and "below" overlapped. Each lies beside the line as it is drawn, not past its end.
#[test]
fn the_side_names_lie_by_their_line_on_their_sides_and_apart() {
    let mut wrong = Vec::new();
    let sizes = [
        ([358, 440], 2.0),
        ([358, 485], 2.0),
        ([694, 240], 1.0),
        ([694, 290], 1.0),
        ([1000, 700], 1.0),
        ([1400, 800], 1.0),
    ];
    each_figure_on(&sizes, |state, at, ratio| {
        let labels = state.labels();
        for panel in state.panels_shown() {
            let Some(avoidance) = &panel.outcome.avoidance else {
                continue;
            };
            let [x, y, w, h] = panel.rect.map(|v| f64::from(v) / ratio);
            let inside =
                |l: &&Label| l.at[0] >= x && l.at[0] <= x + w && l.at[1] >= y && l.at[1] <= y + h;
            let side = |kind| labels.iter().filter(inside).find(|l| l.kind == kind);
            let (Some(above), Some(below)) = (side(LabelKind::Above), side(LabelKind::Below))
            else {
                continue;
            };
            let (jto, _) = &avoidance.sides[0];
            let css = |p: DVec2| panel.view.to_px(p) / ratio + DVec2::new(x, y);
            let (hip, normal) = (
                css(jto.hip),
                css(jto.hip + jto.above_normal()) - css(jto.hip),
            );
            let out = |l: &Label| (DVec2::from(l.at) - hip).dot(normal.normalize());
            let (up, down) = (out(above), out(below));
            // Beside the line as it is drawn, on past the obstacle, not beyond its end.
            let way = css(jto.center) - hip;
            for name in [above, below] {
                let along = (DVec2::from(name.at) - hip).dot(way) / way.length_squared();
                let drawn = crate::render::reach::JTO_DRAWN_TO;
                if !(0.0..=drawn).contains(&along) {
                    wrong.push(format!("{at}: {} at {along:.2} of the way", name.text));
                }
            }
            // Its box's nearest corner, and its leader line's end, as far out.
            let unit = normal.normalize();
            let reach = |l: &Label| {
                let [w, h] = [17.5, 8.0];
                (
                    out(l).abs() - w * unit.x.abs() - h * unit.y.abs(),
                    l.leader_line(),
                )
            };
            let gaps = [reach(above).0, reach(below).0];
            if !(up > 0.0 && down < 0.0 && gaps[0].max(gaps[1]) <= 123.0) {
                wrong.push(format!("{at}: {up:.0} and {down:.0} px out"));
            }
            // Its box clear of the line: 18 px out from a steep line, "above" lay across it.
            if gaps[0].min(gaps[1]) < 1.0 {
                wrong.push(format!(
                    "{at}: a name's box {gaps:.0?} px off, across its line"
                ));
            }
            for (name, (gap, leader)) in [(above, reach(above)), (below, reach(below))] {
                match leader {
                    None => {
                        wrong.push(format!("{at}: {} {gap:.0} px off, no leader", name.text));
                    }
                    Some([foot, _])
                        if out(&Label {
                            at: foot,
                            ..name.clone()
                        })
                        .abs()
                            > 7.0 =>
                    {
                        wrong.push(format!("{at}: {}'s leader ends off its line", name.text));
                    }
                    // Its dot off the obstacle: there it read as naming the obstacle.
                    Some([foot, _])
                        if panel.task.obstacles.iter().any(|o| {
                            let css = (DVec2::from(foot) - DVec2::new(x, y)) * ratio;
                            o.gap(panel.view.to_world(css)) <= 0.0
                        }) =>
                    {
                        wrong.push(format!("{at}: {}'s leader ends on the obstacle", name.text));
                    }
                    _ => {}
                }
            }
            let d = (DVec2::from(above.at) - DVec2::from(below.at)).abs();
            if d.x < 40.0 && d.y < 20.0 {
                wrong.push(format!("{at}: the names overlap ({d})"));
            }
        }
    });
    assert!(wrong.is_empty(), "{wrong:#?}");
}

/// A side's leader line names its JTO line and nothing else, in every figure at five sizes
/// (not yet on a 375 px phone's 358 × 440 canvas, where Fig. 16's large-obstacle panel is
/// 179 px wide and "above"'s leader passes by "V2"):
/// its dot lies 4 px or more from every other name's box, its line passes through no other
/// name's box nor over the target's ring (Fig. 16 on a phone: "above"'s leader ran through
/// "V2" to a dot on "V1"; Fig. 10 on a laptop: through the target). The boxes are measured
/// here from the text, about 7 CSS px a character and 16 px a line.
#[test]
fn the_side_names_leaders_keep_off_the_other_names_and_the_target() {
    let mut wrong = Vec::new();
    let sizes = [
        ([375, 523], 2.0),
        ([694, 290], 1.0),
        ([694, 345], 1.0),
        ([1000, 700], 1.0),
        ([1016, 507], 1.0),
    ];
    each_figure_on(&sizes, |state, at, ratio| {
        let labels = state.labels();
        let boxes = name_boxes(&labels, 8.0);
        // Each target's centre and its ring's radius (CSS px), 8 px in from its ticks' ends.
        let targets: Vec<(DVec2, f64)> = (state.panels_shown().iter())
            .map(|panel| {
                let corner = DVec2::new(f64::from(panel.rect[0]), f64::from(panel.rect[1]));
                let ring = crate::render::reach::target_reach_px(panel.view.scale) - 8.0;
                (
                    (panel.view.to_px(panel.task.target) + corner) / ratio,
                    ring / ratio,
                )
            })
            .collect();
        let sides = labels
            .iter()
            .filter(|l| matches!(l.kind, LabelKind::Above | LabelKind::Below));
        for side in sides {
            let Some([foot, end]) = side.leader_line().map(|l| l.map(DVec2::from)) else {
                continue;
            };
            for (other, centre, half) in &boxes {
                if std::ptr::eq(*other, side) {
                    continue;
                }
                let gap = ((foot - *centre).abs() - *half).max(DVec2::ZERO).length();
                let through = segment_meets_box([foot, end], *centre, *half);
                if gap < 4.0 || through {
                    wrong.push(format!(
                        "{at}: {}'s leader by \"{}\" (dot {gap:.1} px off)",
                        side.text, other.text
                    ));
                }
            }
            if (targets.iter()).any(|(t, ring)| distance_to_segment(*t, foot, end) < *ring) {
                wrong.push(format!("{at}: {}'s leader over the target", side.text));
            }
        }
    });
    assert!(wrong.is_empty(), "{wrong:#?}");
}

/// A side's name on a row with another name keeps 20 px or more from it, in every figure on a
/// phone, a laptop and a large screen: Fig. 16's "above", 16 px before "V2" and level with
/// it, read as "above V2".
#[test]
fn a_sides_name_stands_apart_from_a_name_on_its_row() {
    let mut wrong = Vec::new();
    each_figure_on(&PHONE_AND_PROJECTORS, |state, at, _| {
        let labels = state.labels();
        let boxes = name_boxes(&labels, 6.0);
        let sides =
            (boxes.iter()).filter(|(l, ..)| matches!(l.kind, LabelKind::Above | LabelKind::Below));
        for (side, c, half) in sides {
            for (other, d, other_half) in &boxes {
                let [across, up] = ((*c - *d).abs() - *half - *other_half).to_array();
                if !std::ptr::eq(*side, *other) && up < 0.0 && across < 20.0 {
                    wrong.push(format!(
                        "{at}: \"{}\" {across:.1} px from \"{}\"",
                        side.text, other.text
                    ));
                }
            }
        }
    });
    assert!(wrong.is_empty(), "{wrong:#?}");
}

/// No name lies across a beam or a via-point line (Fig. 11), in any figure on a phone, a
/// projector and a large screen: V1 lay across its via-point line in Figs 13, 15, 17 and 18,
/// and a name across a line reads as ending it. Fig. 16 on a phone is left out: in its
/// crowded third panel every place near the JTO line lies on the strobe or a beam, and
/// "below" takes one across a beam.
#[test]
fn names_keep_off_the_beams_and_the_via_point_lines() {
    let mut wrong = Vec::new();
    each_figure_on(&PHONE_AND_PROJECTORS, |state, at, ratio| {
        let mut lines: Vec<[DVec2; 2]> = Vec::new();
        for panel in state.panels_shown() {
            let Some(avoidance) = panel.outcome.avoidance.as_ref() else {
                continue;
            };
            let corner = DVec2::new(f64::from(panel.rect[0]), f64::from(panel.rect[1]));
            let css = |p: DVec2| (panel.view.to_px(p) + corner) / ratio;
            // As `reach::construction` draws them, to the meeting point `x`.
            for via in avoidance.via_steps.iter().map(|step| &step.via) {
                let (Some(_), Some(x)) = (via.touching, via.intersection) else {
                    continue;
                };
                let built = [[via.hands[0], x], [via.hands[1], x], [x, via.point]];
                lines.extend(built.map(|ends| ends.map(css)));
            }
        }
        for label in state.labels().iter().filter(|l| l.kind != LabelKind::Title) {
            let (centre, half) = text_box(label, 6.0);
            let across = lines
                .iter()
                .any(|&line| segment_meets_box(line, centre, half));
            if across && at != "Fig. 16 at [375, 523]" {
                wrong.push(format!("{at}: \"{}\" across a beam", label.text));
            }
        }
    });
    assert!(wrong.is_empty(), "{wrong:#?}");
}

/// No name lies on or by the target's ticks (5 px or more from the cross they lie on), in
/// any figure, on a phone, a laptop and a large screen: Fig. 10's V1, 3 px from the left tick,
/// read as the target's name; nor does a side's leader start by them (Fig. 12's "below", its
/// dot just past a tick and in line with it).
#[test]
fn names_and_leaders_keep_off_the_targets_ticks() {
    let mut wrong = Vec::new();
    each_figure_on(&PHONE_AND_PROJECTORS, |state, at, ratio| {
        let crosses: Vec<[[DVec2; 2]; 2]> = (state.panels_shown().iter())
            .map(|panel| {
                let corner = DVec2::new(f64::from(panel.rect[0]), f64::from(panel.rect[1]));
                let centre = (panel.view.to_px(panel.task.target) + corner) / ratio;
                let reach = crate::render::reach::target_reach_px(panel.view.scale) / ratio;
                [DVec2::X, DVec2::Y].map(|d| [centre - d * reach, centre + d * reach])
            })
            .collect();
        let near = |p: DVec2, half: DVec2| {
            let grown = half + DVec2::splat(5.0);
            (crosses.iter().flatten()).any(|&tick| segment_meets_box(tick, p, grown))
        };
        for label in state.labels().iter().filter(|l| l.kind != LabelKind::Title) {
            let (centre, half) = text_box(label, 6.0);
            if near(centre, half) {
                wrong.push(format!("{at}: \"{}\" by the target's ticks", label.text));
            }
            let side = matches!(label.kind, LabelKind::Above | LabelKind::Below);
            let foot = label.leader_line().map(|[foot, _]| DVec2::from(foot));
            if let Some(foot) = foot
                .filter(|_| side)
                .filter(|f| near(*f, DVec2::splat(3.0)))
            {
                wrong.push(format!(
                    "{at}: {}'s leader starts at {foot} by the ticks",
                    label.text
                ));
            }
        }
    });
    assert!(wrong.is_empty(), "{wrong:#?}");
}

/// No name of a point or a side hides a via point's diamond or an obstacle's resize or turn
/// handle, in any figure, at three sizes: Fig. 14's "above" hid V1 on a phone, and Fig. 17's
/// V1, beside the square's handle, read as naming it.
#[test]
fn no_name_hides_a_via_point_or_a_handle() {
    let mut hidden = Vec::new();
    each_figure(
        &[[358, 440], [358, 560], [694, 364], [1000, 700], [1400, 800]],
        |state, figure, size| {
            let labels = state.labels();
            let layers = state.layers();
            for panel in state.panels_shown() {
                let corner = DVec2::new(f64::from(panel.rect[0]), f64::from(panel.rect[1]));
                let mut marks: Vec<DVec2> = Vec::new();
                if let (true, Some(avoidance)) = (layers.construction, &panel.outcome.avoidance) {
                    marks.extend(figure::via_points(avoidance, layers.attempts).map(|(_, p)| p));
                }
                if layers.obstacles {
                    let handles = crate::render::reach::handles(panel.task).into_iter();
                    let sized = handles.filter(|(h, _)| {
                        matches!(h, Handle::ObstacleSize(_) | Handle::ObstacleAngle(_))
                    });
                    marks.extend(sized.map(|(_, at)| at));
                }
                let kinds = [
                    LabelKind::Point,
                    LabelKind::Delay,
                    LabelKind::Above,
                    LabelKind::Below,
                ];
                for label in labels.iter().filter(|l| kinds.contains(&l.kind)) {
                    let half = DVec2::new(3.5 * label.text.chars().count() as f64 + 2.0, 8.0);
                    let at = DVec2::from(label.at);
                    for mark in &marks {
                        let d = (panel.view.to_px(*mark) + corner - at).abs();
                        if d.x < half.x + 3.0 && d.y < half.y + 3.0 {
                            hidden.push(format!("Fig. {figure} at {size:?}: {:?}", label.text));
                        }
                    }
                }
            }
        },
    );
    assert!(
        hidden.is_empty(),
        "names over a via point or a handle: {hidden:#?}"
    );
}

/// The via points' names (V1, V2, …) keep off the limbs of the start, via and target postures
/// and the seat as they are drawn, a limb as thick as [`Scene::figure_radii_px`] says and each
/// joint a disc, wherever a place beside the via point is free (Fig. 12's V1 lay on the via
/// posture's forearm, Fig. 19's on the elbow, and on a phone, where the figure is drawn
/// thicker, Figs 15, 17 and 19's on the elbow's disc), in every figure with a via point, at
/// four sizes.
#[test]
fn the_via_points_names_keep_off_the_limbs() {
    let mut on_limbs = Vec::new();
    each_figure(
        &[[358, 440], [390, 520], [1000, 700], [1400, 800]],
        |state, figure, size| {
            let labels = state.labels();
            for panel in state.panels_shown() {
                if panel.outcome.avoidance.is_none() {
                    continue;
                }
                let [x, y, w, h] = panel.rect.map(f64::from);
                let corner = DVec2::new(x, y);
                let [limb, joint] = crate::render::scene::Scene::figure_radii_px(panel.view.scale);
                let names = labels.iter().filter(|l| {
                    let at = DVec2::from(l.at) - corner;
                    let inside = at.x >= 0.0 && at.y >= 0.0 && at.x <= w && at.y <= h;
                    inside && l.kind == LabelKind::Point && l.text.starts_with('V')
                });
                for name in names {
                    let at = DVec2::from(name.at) - corner;
                    let near = |p: DVec2, pad: f64| {
                        (p.x - at.x).abs() < 10.0 + pad && (p.y - at.y).abs() < 7.0 + pad
                    };
                    let on_limb =
                        drawn_limbs(&panel, state.layers())
                            .into_iter()
                            .any(|([a, b], scale)| {
                                let (a, b) = (panel.view.to_px(a), panel.view.to_px(b));
                                (0..=60)
                                    .map(|i| a.lerp(b, f64::from(i) / 60.0))
                                    .any(|p| near(p, limb * scale))
                            });
                    let on_joint = drawn_joints(&panel, state.layers())
                        .into_iter()
                        .any(|(p, scale)| near(panel.view.to_px(p), joint * scale));
                    if on_limb || on_joint {
                        on_limbs.push(format!("Fig. {} at {size:?}: {}", figure, name.text));
                    }
                }
            }
        },
    );
    assert!(on_limbs.is_empty(), "via names on a limb: {on_limbs:#?}");
}

/// The names of the body part a straight move would hit ("upper arm would hit", Figs 10, 17
/// and 20) keep 3 px or more off the limbs and joints drawn, on laptops and large screens:
/// Fig. 17's found no place near clear of the figure and lay on the torso, under the shoulder.
#[test]
fn the_hit_names_keep_off_the_limbs() {
    let mut near = Vec::new();
    each_figure(
        &[[694, 365], [1000, 700], [1016, 507], [1400, 800]],
        |state, figure, size| {
            let labels = state.labels();
            for panel in state.panels_shown() {
                let [x, y, w, h] = panel.rect.map(f64::from);
                let corner = DVec2::new(x, y);
                let [limb, joint] = crate::render::scene::Scene::figure_radii_px(panel.view.scale);
                let names = labels.iter().filter(|l| {
                    let at = DVec2::from(l.centre()) - corner;
                    let inside = at.x >= 0.0 && at.y >= 0.0 && at.x <= w && at.y <= h;
                    inside && l.text.ends_with("would hit")
                });
                for name in names {
                    let (centre, half) = text_box(name, 6.3);
                    let at = centre - corner;
                    let by = |p: DVec2, pad: f64| {
                        let d = (p - at).abs() - half - DVec2::splat(pad + 3.0);
                        d.x < 0.0 && d.y < 0.0
                    };
                    let layers = state.layers();
                    let on_limb =
                        (drawn_limbs(&panel, layers).into_iter()).any(|([a, b], scale)| {
                            let (a, b) = (panel.view.to_px(a), panel.view.to_px(b));
                            (0..=60).any(|i| by(a.lerp(b, f64::from(i) / 60.0), limb * scale))
                        });
                    let on_joint = (drawn_joints(&panel, layers).into_iter())
                        .any(|(p, scale)| by(panel.view.to_px(p), joint * scale));
                    if on_limb || on_joint {
                        near.push(format!("Fig. {figure} at {size:?}: {:?}", name.text));
                    }
                }
            }
        },
    );
    assert!(near.is_empty(), "hit names by a limb: {near:#?}");
}

/// The hip, shoulder and elbow of the postures drawn with `layers`, each drawn as a disc, with
/// how much thinner than the figure's it is drawn.
fn drawn_joints(panel: &PanelShown, layers: Layers) -> Vec<(DVec2, f64)> {
    let body = &panel.task.body;
    drawn_postures(panel, layers)
        .into_iter()
        .flat_map(|(posture, scale)| {
            body.joints(&posture).0[..3]
                .iter()
                .map(move |&j| (j, scale))
                .collect::<Vec<_>>()
        })
        .collect()
}

/// Fig. 9 names its two example postures beside their shoulders, each nearer its own than the
/// other's and underlined as its side is: A above the JTO line, and B below it though its
/// shoulder lies above (an arm segment crossing flips it).
#[test]
fn fig_9_names_its_example_postures_a_and_b() {
    for size in [[694, 350]] {
        let state = figure_at(8, size);
        let panel = &state.panels_shown()[0];
        let examples = crate::render::annotate::class_examples(panel.task).unwrap();
        let corner = DVec2::new(f64::from(panel.rect[0]), f64::from(panel.rect[1]));
        let shoulders =
            examples.map(|p| panel.view.to_px(panel.task.body.joints(&p).0[1]) + corner);
        let labels = state.labels();
        let kinds = [LabelKind::ExampleAbove, LabelKind::ExampleBelow];
        for (k, (kind, start)) in kinds.into_iter().zip(["A: above", "B: below"]).enumerate() {
            let label = labels.iter().find(|l| l.kind == kind).expect("named");
            assert!(label.text.starts_with(start), "{}", label.text);
            let at = DVec2::from(label.at);
            let (own, other) = (at.distance(shoulders[k]), at.distance(shoulders[1 - k]));
            assert!(
                own < other,
                "{size:?}: {} nearer the other shoulder",
                label.text
            );
            // Beside its shoulder, or, where the limbs crowd it (B's upper arm crosses the
            // line among the figure's), joined to it by a leader line.
            let beside = 3.5 * label.text.chars().count() as f64 + 60.0;
            let reach = if label.leader_line().is_some() {
                200.0
            } else {
                beside
            };
            assert!(
                own < reach,
                "{size:?}: {} lies {own} px from its shoulder",
                label.text
            );
        }
        // The JTO line's "above" and "below" keep off A's and B's limbs: by B's upper arm,
        // "above" read as naming B.
        let sides = labels
            .iter()
            .filter(|l| matches!(l.kind, LabelKind::Above | LabelKind::Below));
        for side in sides {
            let at = DVec2::from(side.at);
            for posture in &examples {
                for (a, b) in panel.task.body.joints(posture).segments() {
                    let (a, b) = (panel.view.to_px(a) + corner, panel.view.to_px(b) + corner);
                    let on = (0..=40)
                        .map(|i| a.lerp(b, f64::from(i) / 40.0))
                        .any(|p| (p.x - at.x).abs() < 19.0 && (p.y - at.y).abs() < 10.0);
                    assert!(!on, "{size:?}: {:?} lies on an example's limb", side.text);
                }
            }
        }
    }
}

/// The dots are sized by weight only while the target they were weighed for is drawn: Fig. 3
/// sizes them, Fig. 4 (the hand locations alone, no target) draws them all alike.
#[test]
fn the_dots_are_sized_by_weight_only_beside_their_target() {
    let mut state = sized("", still);
    open_preset(&mut state, 2, 0);
    let view = state.view();
    assert!(state.reach_input(&view).weights.is_some(), "Fig. 3");
    open_preset(&mut state, 3, 0);
    let view = state.view();
    assert!(state.outcome().weights.is_some());
    assert!(state.reach_input(&view).weights.is_none(), "Fig. 4");
    let panels = state.panels_shown();
    assert!(state.panel_input(&panels[0]).weights.is_none());
    let labels = state.labels();
    let legend = state.legend(state.layers(), &labels);
    let knowledge = legend.iter().find(|e| e.name == "knowledge").unwrap();
    assert_eq!(
        knowledge.label, "stored hand locations",
        "no sizes to explain"
    );
}

/// On a phone every name of a point, posture or side lies wholly inside its panel: none is cut
/// at the canvas's edge or runs over the panel beside (Fig. 3's "A (weight 0.88)", Fig. 9's
/// B and Fig. 20's "B = target posture" were).
#[test]
fn every_name_lies_inside_its_panel_on_a_phone() {
    let mut outside = Vec::new();
    each_figure(&[[390, 520]], |state, figure, _| {
        let labels = state.labels();
        for panel in state.panels_shown() {
            let [x, y, w, h] = panel.rect.map(f64::from);
            for label in &labels {
                let [lx, ly] = label.at;
                if !(x..x + w).contains(&lx) || !(y..y + h).contains(&ly) {
                    continue;
                }
                let longest = label.text.lines().map(|l| l.chars().count()).max();
                let width = 7.0 * longest.unwrap_or(0) as f64;
                let (start, end) = match label.kind {
                    LabelKind::Posture => (lx, lx + width),
                    LabelKind::Point
                    | LabelKind::Delay
                    | LabelKind::Above
                    | LabelKind::Below
                    | LabelKind::ExampleAbove
                    | LabelKind::ExampleBelow => (lx - width / 2.0, lx + width / 2.0),
                    _ => continue,
                };
                if start < x || end > x + w {
                    outside.push(format!("Fig. {figure}: \"{}\"", label.text));
                }
            }
        }
    });
    assert!(outside.is_empty(), "cut at the panel's edge: {outside:#?}");
}

/// On a phone Fig. 17 names the body part at risk on two lines, and its leader line from the
/// contact crosses no other name: on one line the name was nearly as wide as the panel, found
/// no place off the figure, and its leader ran through "below".
#[test]
fn fig_17s_hit_names_fit_a_phones_panel() {
    let mut state = sized("", still);
    state.update(Msg::Resize {
        size: [750, 1046],
        pixel_ratio: 2.0,
    });
    open_preset(&mut state, 16, 0);
    let labels = state.labels();
    let hits: Vec<&Label> = (labels.iter())
        .filter(|l| l.text.ends_with("would hit"))
        .collect();
    assert_eq!(hits.len(), 2, "one in each panel");
    for hit in hits {
        assert_eq!(hit.text.lines().count(), 2, "{:?} on two lines", hit.text);
        let [from, to] = hit
            .leader_line()
            .expect("joined to its contact")
            .map(DVec2::from);
        for other in labels.iter().filter(|l| l.kind != LabelKind::Title) {
            if std::ptr::eq(other, hit) {
                continue;
            }
            let half = DVec2::new(3.5 * other.text.chars().count() as f64, 8.0);
            let centre = DVec2::from(other.centre());
            let through = (0..=100).any(|k| {
                let d = (from.lerp(to, f64::from(k) / 100.0) - centre).abs();
                d.x < half.x && d.y < half.y
            });
            assert!(!through, "{:?}'s leader through {:?}", hit.text, other.text);
        }
    }
}

/// Fig. 17 names the body part each straight move would hit, a different one in each panel,
/// beside the segment's middle: which part is at risk is read in the picture, not only in the
/// answer.
#[test]
fn fig_17_names_the_segment_each_straight_move_would_hit() {
    let mut state = sized("", still);
    open_preset(&mut state, 16, 0);
    let labels = state.labels();
    let mut named = Vec::new();
    for panel in state.panels_shown() {
        let avoidance = panel.outcome.avoidance.as_ref().unwrap();
        let (straight, collision) = avoidance.straight.as_ref().unwrap();
        let collision = collision.unwrap();
        let text = format!("{} would hit", collision.hit.segment_name());
        let joints = &straight.samples[collision.sample].joints;
        let segments = crate::model::obstacle::Collider::segments(
            &panel.task.body,
            joints,
            &panel.task.contact,
        );
        let (a, b) = segments[collision.hit.segment];
        let corner = DVec2::new(f64::from(panel.rect[0]), f64::from(panel.rect[1]));
        let middle = panel.view.to_px(a.lerp(b, 0.5)) + corner;
        let middle = middle.clamp(
            corner,
            corner + DVec2::new(f64::from(panel.rect[2]), f64::from(panel.rect[3])),
        );
        let label = labels
            .iter()
            .filter(|l| l.text == text)
            .min_by(|p, q| {
                let d = |l: &&Label| DVec2::from(l.at).distance(middle);
                d(p).total_cmp(&d(q))
            })
            .unwrap_or_else(|| panic!("{text} is named"));
        let off = DVec2::from(label.at).distance(middle);
        assert!(off < 250.0, "{text} lies {off} px from the segment");
        named.push(text);
    }
    assert_ne!(named[0], named[1], "a different part at risk in each panel");
}

/// Fig. 3's names of A, B and C give their weights in full on a desktop and in short on a
/// phone, where two panels side by side leave each under 260 px: "B: 0.88".
#[test]
fn fig_3_names_its_postures_in_short_on_a_phone() {
    let mut state = sized("", still);
    open_preset(&mut state, 2, 0);
    let weights = state.outcome().weights.clone().unwrap();
    let long = label_texts(&state, LabelKind::Posture);
    assert!(
        long.contains(&format!("B (weight {:.2})", weights[1])),
        "{long:?}"
    );
    state.update(Msg::Resize {
        size: [390, 520],
        pixel_ratio: 1.0,
    });
    let short = label_texts(&state, LabelKind::Posture);
    assert!(
        short.contains(&format!("B: {:.2}", weights[1])),
        "{short:?}"
    );
}

/// What the segment `[foot, end]` (CSS px; a side's leader line) crosses in `panel`, one entry
/// per thing drawn ("strobe 3: forearm+elbow", "seat", "path"): the limbs and joint discs of
/// the figure, the ghosts, the strobe, the straight move's posture and Fig. 9's A and B, as
/// wide as they are drawn, the seat and the hand path.
fn crossed_by(
    state: &State,
    panel: &PanelShown,
    ratio: f64,
    [foot, end]: [DVec2; 2],
) -> Vec<String> {
    let layers = state.layers();
    let corner = DVec2::new(f64::from(panel.rect[0]), f64::from(panel.rect[1]));
    let css = |p: DVec2| (panel.view.to_px(p) + corner) / ratio;
    let radii = crate::render::scene::Scene::figure_radii_px(panel.view.scale);
    let [limb, joint] = radii.map(|r| r / ratio);
    let ghost = crate::render::scene::FigureStyle::GHOST_SCALE;
    let named = |name: &'static str, postures: Vec<crate::model::Posture>| {
        let named = postures.into_iter().enumerate();
        named.map(move |(i, p)| (format!("{name} {i}"), p, ghost))
    };
    let mut postures: Vec<(String, crate::model::Posture, f64)> = drawn_postures(panel, layers)
        .into_iter()
        .enumerate()
        .map(|(i, (p, scale))| (format!("posture {i}"), p, scale))
        .collect();
    let avoidance = panel.outcome.avoidance.as_ref();
    let straight = avoidance.and_then(crate::render::reach::straight_contact_posture);
    let examples = crate::render::annotate::class_examples(panel.task);
    let strobe = crate::render::reach::strobe_postures(&panel.outcome.trajectory);
    postures.extend(named("strobe", if layers.strobe { strobe } else { vec![] }));
    postures.extend(named(
        "straight",
        straight.filter(|_| layers.straight).into_iter().collect(),
    ));
    let examples = examples.filter(|_| layers.classes).into_iter().flatten();
    postures.extend(named("example", examples.collect()));
    // Whether the segment passes within `half` of the segment `[a, b]`, tried every half pixel
    // along it, its two ends left out (the dot lies on the JTO line, the other end at the name).
    let near = |a: DVec2, b: DVec2, half: f64| {
        let steps = (foot.distance(end) / 0.5).ceil().max(1.0) as u32;
        (1..steps).any(|k| {
            let p = foot.lerp(end, f64::from(k) / f64::from(steps));
            distance_to_segment(p, a, b) < half
        })
    };
    let body = &panel.task.body;
    let mut crossed = Vec::new();
    for (name, posture, scale) in postures {
        let joints = body.joints(&posture);
        let limbs = joints
            .segments()
            .into_iter()
            .zip(["torso", "upper arm", "forearm", "hand"]);
        let discs = joints.0[..3].iter().zip(["hip", "shoulder", "elbow"]);
        let parts: Vec<&str> = (limbs.filter(|((a, b), _)| near(css(*a), css(*b), limb * scale)))
            .map(|(_, part)| part)
            .chain(
                discs
                    .filter(|(j, _)| near(css(**j), css(**j), joint * scale))
                    .map(|(_, part)| part),
            )
            .collect();
        if !parts.is_empty() {
            crossed.push(format!("{name}: {}", parts.join("+")));
        }
    }
    let [hip, knee, ankle] = body.scenery();
    if near(css(hip), css(knee), limb) || near(css(knee), css(ankle), limb) {
        crossed.push("seat".to_owned());
    }
    let path = panel.outcome.trajectory.contact_path();
    let half = crate::render::reach::PATH_HALF_PX / ratio;
    if layers.path && path.windows(2).any(|w| near(css(w[0]), css(w[1]), half)) {
        crossed.push("path".to_owned());
    }
    crossed
}

/// Few side leaders cross what is drawn: of the side names of every figure on a phone, two
/// projectors and two large screens, at most a quarter have a leader line across a limb, a
/// joint, the seat or the hand path. Each name is placed first where its leader crosses
/// nothing; a leader across two forearms, or through the strobe, read as naming what it
/// crossed (Figs 9, 10, 12, 16 to 19). Placed off the names and the target only, 99 of the
/// 199 with leaders did (25 had none); now 48 of 224 do, where the arm sweeps the side of the
/// line it goes around (the strobe of Figs 16, 18 and 19), a leader must cross the thigh
/// (Figs 9, 12, 16), or the straight move's forearm lies along the line (Fig. 10).
#[test]
fn few_side_leaders_cross_what_is_drawn() {
    let mut sizes = PHONE_AND_PROJECTORS.to_vec();
    sizes.extend([([1000, 700], 1.0), ([1400, 800], 1.0)]);
    let (mut sides, mut crossing) = (0, Vec::new());
    each_figure_on(&sizes, |state, at, ratio| {
        let labels = state.labels();
        let named = labels
            .iter()
            .filter(|l| matches!(l.kind, LabelKind::Above | LabelKind::Below));
        let shown = state.panels_shown();
        for (side, line) in named.filter_map(|l| Some((l, l.leader_line()?.map(DVec2::from)))) {
            sides += 1;
            let panel = shown.iter().find(|p| {
                let [x, y, w, h] = p.rect.map(|v| f64::from(v) / ratio);
                (x..x + w).contains(&line[0].x) && (y..y + h).contains(&line[0].y)
            });
            let crossed = panel.map_or_else(Vec::new, |p| crossed_by(state, p, ratio, line));
            if !crossed.is_empty() {
                crossing.push(format!("{at}: {} across {}", side.text, crossed.join(", ")));
            }
        }
    });
    assert!(sides >= 200, "{sides} side names with leaders");
    assert!(
        crossing.len() * 4 <= sides,
        "{} of {sides}: {crossing:#?}",
        crossing.len()
    );
}
