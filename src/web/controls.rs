//! The HTML controls, built from [`CONTROLS`], [`LAYERS`] and friends: each labelled, operable
//! with the keyboard, its value and unit shown; and the playback bar. Every control only sends
//! a [`Msg`]; [`Controls::sync`] shows the state's values again after every change.

use std::rc::Rc;

use wasm_bindgen::JsCast;
use web_sys::{
    Element, Event, HtmlButtonElement, HtmlElement, HtmlInputElement, HtmlSelectElement,
};

use super::dom::{self, append, element, listen, typed};
use super::inbox::Inbox;
use super::interaction::{CONTROLS, ControlKind};
use super::presets::{Panel, Term, glossary, presets};
use super::print;
use super::state::{
    Choice, Export, Msg, ObstacleSlider, State, contact_name, handle_id, handle_name,
};
use crate::model::Scenario;
use crate::model::avoidance::Criterion;
use crate::model::planning::Refine;
use crate::model::scenario::ObstacleSpec;
use crate::model::task::Mode;
use crate::render::layer::LAYERS;
use crate::render::reach::handles;

/// A slider and the text that shows its value.
struct Slider {
    input: HtmlInputElement,
    output: Element,
}

/// The obstacle controls act on the selected obstacle.
struct ObstacleControls {
    list: HtmlSelectElement,
    shape: HtmlSelectElement,
    size: Slider,
    height: Slider,
    angle: Slider,
    remove: HtmlButtonElement,
}

/// The tour through the thesis's figures.
struct Tour {
    list: HtmlSelectElement,
    variants: Element,
    caption: Element,
    /// The figure's "try this" question (a `details` whose summary asks and whose body is the
    /// answer, revealed on opening).
    question: Element,
    ask: Element,
    answer: Element,
    panels: [(Panel, HtmlButtonElement); 2],
    hip: Slider,
    follow: HtmlInputElement,
}

/// The controls' elements, kept to show the scenario's values.
pub struct Controls {
    tour: Tour,
    sliders: Vec<(usize, Slider)>,
    mode: HtmlSelectElement,
    refine: HtmlSelectElement,
    criterion: HtmlSelectElement,
    delay_mode: HtmlSelectElement,
    contact: HtmlSelectElement,
    obstacles: ObstacleControls,
    focus: HtmlSelectElement,
    layers: Vec<HtmlInputElement>,
    play: HtmlButtonElement,
    time: Slider,
}

type Shared = Rc<Inbox>;

impl Controls {
    /// Builds the panel into `#controls` and the playback bar into `#playback`.
    pub fn build(app: &Shared) -> Result<Self, String> {
        let panel: HtmlElement = dom::by_id("controls")?;
        let playback: HtmlElement = dom::by_id("playback")?;
        let fields = |legend: &str| {
            let set = element("fieldset", &[], None);
            append(&set, &element("legend", &[], Some(legend)));
            append(&panel, &set);
            set
        };
        let mut sliders = Vec::new();
        let mut numeric = |set: &Element, id: &str| {
            let index = CONTROLS
                .iter()
                .position(|c| c.id == id)
                .expect("a known control");
            sliders.push((index, scenario_slider(app, set, index)));
        };

        let tour = tour_controls(app, &fields("Figures of the thesis"));

        let demands = fields("Task demands");
        numeric(&demands, "w_d");
        let expense = fields("Expense factors (Table 1)");
        for id in ["k_hip", "k_shoulder", "k_elbow"] {
            numeric(&expense, id);
        }
        let correction = fields("Feedforward correction (eq. 12)");
        for id in ["acceptable_distance", "beta", "max_cycles"] {
            numeric(&correction, id);
        }
        let mode = choice(app, &correction, Choice::Mode);
        numeric(&correction, "refine_budget");
        let refine = choice(app, &correction, Choice::Refine);

        let knowledge = fields("Knowledge base");
        numeric(&knowledge, "count");
        numeric(&knowledge, "seed");
        let renew = button(&knowledge, "new-knowledge", "New knowledge base");
        on_click(app, &renew, Msg::NewKnowledge);

        let contact_set = fields("Contact point");
        let contact = choice(app, &contact_set, Choice::Contact);
        numeric(&contact_set, "tool");

        let obstacles = obstacle_controls(app, &fields("Obstacles"));

        let avoidance = fields("Obstacle avoidance");
        numeric(&avoidance, "clearance");
        numeric(&avoidance, "max_clearance");
        let delay_mode = choice(app, &avoidance, Choice::DelayMode);
        numeric(&avoidance, "delay");
        numeric(&avoidance, "limb_thickness");
        let criterion = choice(app, &avoidance, Choice::Criterion);
        let check = button(&avoidance, "run-check", "Check the ground truth");
        on_click(app, &check, Msg::RunCheck);

        let keys = fields("Move with the keys");
        let focus = select(&keys, "focus", "object", &[]);
        {
            let a = Rc::clone(app);
            let list = focus.clone();
            listen(&focus, "change", move |_: Event| {
                a.send(Msg::Focus(list.value()))
            });
        }
        append(
            &keys,
            &element(
                "p",
                &[("class", "hint")],
                Some(
                    "Focus the drawing (click it or Tab to it), then: arrow keys move the object (Shift: 5 cm or 5°), + and − resize an obstacle, [ and ] turn a rectangle, Delete removes an obstacle. Drag with the mouse, a pen or a finger; the wheel zooms, dragging the background pans.",
                ),
            ),
        );

        let layers_set = fields("Layers");
        let _ = layers_set.class_list().add_1("layers");
        let layers = (0..LAYERS.len())
            .map(|index| layer_box(app, &layers_set, index))
            .collect();

        let share = fields("Share");
        share_buttons(app, &share);
        let reset = button(&panel, "reset", "Reset all");
        on_click(app, &reset, Msg::Reset);

        let (play, time) = playback_bar(app, &playback);
        Ok(Self {
            tour,
            sliders,
            mode,
            refine,
            criterion,
            delay_mode,
            contact,
            obstacles,
            focus,
            layers,
            play,
            time,
        })
    }

    /// Shows the state's scenario, focus and layers in the controls.
    pub fn sync(&self, app: &State) {
        self.sync_tour(app);
        let scenario = app.scenario();
        for (index, slider) in &self.sliders {
            let control = &CONTROLS[*index];
            let value = control.get(scenario);
            dom::set_number(&slider.input, control.position(value));
            if control.kind == ControlKind::Number {
                continue;
            }
            dom::set_text(
                &slider.output,
                &shown(control.id, value, control.unit, scenario),
            );
        }
        dom::set_choice(
            &self.mode,
            match scenario.params.mode {
                Mode::Covert => "covert",
                Mode::Overt => "overt",
            },
        );
        dom::set_choice(&self.refine, scenario.params.refine.name());
        dom::set_choice(
            &self.criterion,
            match scenario.avoidance.partition_by {
                Criterion::TotalCost => "total_cost",
                Criterion::SpatialError => "spatial_error",
                Criterion::TravelCost => "travel_cost",
            },
        );
        dom::set_choice(
            &self.delay_mode,
            if scenario.avoidance.delay.is_some() {
                "fixed"
            } else {
                "search"
            },
        );
        dom::set_choice(&self.contact, contact_name(&scenario.contact));
        self.sync_obstacles(app);
        self.sync_focus(app);
        for (layer, input) in LAYERS.iter().zip(&self.layers) {
            dom::set_checked(input, (layer.get)(&app.layers()));
        }
        self.sync_playback(app);
    }

    fn sync_obstacles(&self, app: &State) {
        let o = &self.obstacles;
        let scenario = app.scenario();
        let selected = app.selected_obstacle();
        replace_options(
            &o.list,
            &scenario
                .obstacles
                .iter()
                .enumerate()
                .map(|(i, spec)| {
                    (
                        i.to_string(),
                        format!(
                            "obstacle {} ({})",
                            i + 1,
                            match spec {
                                ObstacleSpec::Circle(_) => "circle",
                                ObstacleSpec::Rect(_) => "rectangle",
                            }
                        ),
                    )
                })
                .collect::<Vec<_>>(),
        );
        let any = selected.is_some();
        for e in [
            o.list.unchecked_ref::<HtmlElement>(),
            o.shape.unchecked_ref(),
            o.remove.unchecked_ref(),
            o.size.input.unchecked_ref(),
        ] {
            set_disabled(e, !any);
        }
        let Some(i) = selected else {
            set_disabled(o.height.input.unchecked_ref(), true);
            set_disabled(o.angle.input.unchecked_ref(), true);
            return;
        };
        dom::set_choice(&o.list, &i.to_string());
        let rect = matches!(scenario.obstacles[i], ObstacleSpec::Rect(_));
        dom::set_choice(&o.shape, if rect { "rect" } else { "circle" });
        set_disabled(o.height.input.unchecked_ref(), !rect);
        set_disabled(o.angle.input.unchecked_ref(), !rect);
        let (size, height, angle) = match &scenario.obstacles[i] {
            ObstacleSpec::Circle(c) => (c.radius, 0.0, 0.0),
            ObstacleSpec::Rect(r) => (r.size[0], r.size[1], r.angle),
        };
        for (slider, value, unit) in [
            (&o.size, size, "cm"),
            (&o.height, height, "cm"),
            (&o.angle, angle, "°"),
        ] {
            dom::set_number(&slider.input, value);
            dom::set_text(&slider.output, &format!("{value:.1} {unit}"));
        }
        let label = o
            .size
            .input
            .parent_element()
            .and_then(|row| row.first_element_child());
        if let Some(label) = label {
            dom::set_text(&label, if rect { "width" } else { "radius" });
        }
    }

    fn sync_tour(&self, app: &State) {
        let t = &self.tour;
        let (value, caption) = match app.preset() {
            Some((i, _)) => (i.to_string(), presets()[i].caption.as_str()),
            None => (
                "none".to_owned(),
                "Choose a figure to open its scenario, with the layers that show it and what to look for. Previous and Next step through all twenty as a tour.",
            ),
        };
        dom::set_choice(&t.list, &value);
        dom::set_text(&t.caption, caption);
        // The figure's name, which the print stylesheet puts before the caption.
        let heading = print::caption(app).heading;
        let _ = t.caption.set_attribute("data-figure", &heading);
        let question = app.preset().map(|(i, _)| &presets()[i].question);
        let _ = t
            .question
            .toggle_attribute_with_force("hidden", question.is_none());
        if let Some(q) = question {
            if t.ask.text_content().as_deref() != Some(&format!("Try this: {}", q.ask)) {
                let _ = t.question.remove_attribute("open");
            }
            dom::set_text(&t.ask, &format!("Try this: {}", q.ask));
            dom::set_text(&t.answer, &format!("The model: {}", q.answer));
        }
        let labels: Vec<&str> =
            app.preset()
                .map_or(Vec::new(), |(i, _)| match presets()[i].panels.as_slice() {
                    [_] => Vec::new(),
                    panels => panels.iter().map(|p| p.title.as_str()).collect(),
                });
        let buttons = t.variants.children();
        let shown: Vec<String> = (0..buttons.length())
            .filter_map(|k| buttons.item(k))
            .map(|e| e.text_content().unwrap_or_default())
            .collect();
        if shown != labels {
            t.variants.set_inner_html("");
            for (k, label) in labels.iter().enumerate() {
                let b = button(&t.variants, &format!("preset-variant-{k}"), label);
                let _ = b.set_attribute("data-variant", &k.to_string());
            }
        }
        let variant = app.preset().map_or(0, |(_, v)| v);
        let buttons = t.variants.children();
        for k in 0..buttons.length() {
            if let Some(b) = buttons.item(k) {
                let pressed = if k as usize == variant {
                    "true"
                } else {
                    "false"
                };
                dom::set_attribute(&b, "aria-pressed", pressed);
            }
        }
        let hip = app.space_hip_angle();
        dom::set_number(&t.hip.input, hip);
        dom::set_text(&t.hip.output, &format!("{hip:.0}°"));
        dom::set_checked(&t.follow, app.space_follows());
        for (panel, b) in &t.panels {
            let pressed = if app.panel() == *panel {
                "true"
            } else {
                "false"
            };
            dom::set_attribute(b, "aria-pressed", pressed);
        }
    }

    fn sync_focus(&self, app: &State) {
        let options: Vec<(String, String)> = handles(app.task())
            .into_iter()
            .map(|(h, _)| (handle_id(h), handle_name(h)))
            .collect();
        replace_options(&self.focus, &options);
        dom::set_choice(&self.focus, &handle_id(app.focus()));
    }

    /// Shows the time and whether the movement is playing.
    pub fn sync_playback(&self, app: &State) {
        let playback = app.playback();
        let (time, duration) = (playback.time_ms, app.duration());
        dom::set_text(&self.play, if playback.playing { "Pause" } else { "Play" });
        let fraction = if duration > 0.0 { time / duration } else { 1.0 };
        dom::set_number(&self.time.input, (fraction * 1000.0).round());
        dom::set_text(&self.time.output, &format!("{time:.0} / {duration:.0} ms"));
    }
}

fn tour_controls(app: &Shared, set: &Element) -> Tour {
    let mut options = vec![("none".to_owned(), "— choose a figure —".to_owned())];
    options.extend(
        presets()
            .iter()
            .enumerate()
            .map(|(i, p)| (i.to_string(), format!("Fig. {}: {}", p.figure, p.title))),
    );
    let list = select(set, "preset", "figure", &[]);
    replace_options(&list, &options);
    {
        let a = Rc::clone(app);
        let l = list.clone();
        listen(&list, "change", move |_: Event| {
            if let Ok(index) = l.value().parse::<usize>() {
                a.send(Msg::Preset { index, variant: 0 });
            }
        });
    }
    let row = element("div", &[("class", "row")], None);
    append(set, &row);
    let previous = button(&row, "preset-previous", "◀ Previous");
    let next = button(&row, "preset-next", "Next ▶");
    for (b, step) in [(previous, -1isize), (next, 1)] {
        let a = Rc::clone(app);
        listen(&b, "click", move |_: Event| a.send(Msg::PresetStep(step)));
    }
    let variants = element("span", &[("id", "preset-variants"), ("class", "row")], None);
    append(&row, &variants);
    {
        let a = Rc::clone(app);
        listen(&variants, "click", move |e: Event| {
            let chosen = e
                .target()
                .and_then(|t| t.dyn_into::<Element>().ok())
                .and_then(|t| t.get_attribute("data-variant"));
            if let Some(k) = chosen.and_then(|k| k.parse::<usize>().ok()) {
                a.send(Msg::PresetVariant(k));
            }
        });
    }
    let caption = element("p", &[("id", "caption"), ("aria-live", "polite")], None);
    append(set, &caption);
    let question = element("details", &[("id", "try-this"), ("hidden", "")], None);
    let ask = element("summary", &[], None);
    let answer = element("p", &[("id", "try-this-answer")], None);
    append(&question, &ask);
    append(&question, &answer);
    append(set, &question);
    append(set, &glossary_list());
    let panels_row = element("div", &[("class", "row")], None);
    append(set, &panels_row);
    let panels = [
        (
            Panel::ConfigurationSpace,
            "toggle-cspace",
            "Configuration space",
        ),
        (Panel::Learning, "toggle-learning", "Learning panel"),
    ]
    .map(|(panel, id, text)| {
        let b = button(&panels_row, id, text);
        let a = Rc::clone(app);
        listen(&b, "click", move |_: Event| a.send(Msg::TogglePanel(panel)));
        (panel, b)
    });
    let hip = slider(
        set,
        "space-hip",
        "configuration space: hip angle",
        30.0,
        110.0,
        1.0,
    );
    {
        let a = Rc::clone(app);
        let i = hip.input.clone();
        listen(&hip.input, "input", move |_: Event| {
            a.send(Msg::SpaceHip(i.value_as_number()))
        });
    }
    let follow_label = element("label", &[], None);
    let follow: HtmlInputElement = typed(
        "input",
        &[("type", "checkbox"), ("id", "space-follow")],
        None,
    );
    append(&follow_label, &follow);
    append(
        &follow_label,
        &element("span", &[], Some(" follow the movement's hip angle")),
    );
    append(set, &follow_label);
    {
        let a = Rc::clone(app);
        let f = follow.clone();
        listen(&follow, "change", move |_: Event| {
            a.send(Msg::SpaceFollows(f.checked()))
        });
    }
    Tour {
        list,
        variants,
        caption,
        question,
        ask,
        answer,
        panels,
        hip,
        follow,
    }
}

/// The glossary of the model's words, reachable from every caption: a `details` listing
/// the [`glossary`].
fn glossary_list() -> Element {
    let details = element("details", &[("id", "glossary")], None);
    append(
        &details,
        &element("summary", &[], Some("Glossary: the model's words")),
    );
    let list = element("dl", &[], None);
    for Term { term, meaning } in glossary() {
        append(&list, &element("dt", &[], Some(term)));
        append(&list, &element("dd", &[], Some(meaning)));
    }
    append(&details, &list);
    details
}

/// The text beside a slider: its value with its unit (and wv beside wd).
fn shown(id: &str, value: f64, unit: &str, scenario: &Scenario) -> String {
    let number = match id {
        "count" | "seed" | "max_cycles" | "refine_budget" => format!("{value:.0}"),
        "w_d" => format!("{value:.2} (wv {:.2})", 1.0 - value),
        "delay" if scenario.avoidance.delay.is_none() => return "searched".to_owned(),
        "tool" if scenario.contact.tool.is_none() => return "no tool".to_owned(),
        _ => format!("{value:.2}"),
    };
    if unit.is_empty() {
        number
    } else {
        format!("{number} {unit}")
    }
}

/// A labelled slider or number field for `CONTROLS[index]`, editing the scenario.
fn scenario_slider(app: &Shared, parent: &Element, index: usize) -> Slider {
    let control = &CONTROLS[index];
    let (min, max, step) = control.positions();
    let slider = slider(parent, control.id, control.label, min, max, step);
    let number = control.kind == ControlKind::Number;
    if number {
        let _ = slider.input.set_attribute("type", "number");
    }
    let a = Rc::clone(app);
    let input = slider.input.clone();
    listen(
        &slider.input,
        if number { "change" } else { "input" },
        move |_: Event| {
            a.send(Msg::Control {
                control: index,
                position: input.value_as_number(),
            })
        },
    );
    slider
}

fn slider(parent: &Element, id: &str, label: &str, min: f64, max: f64, step: f64) -> Slider {
    let row = element("div", &[("class", "control")], None);
    append(&row, &element("label", &[("for", id)], Some(label)));
    let output = element(
        "output",
        &[("for", id), ("id", &format!("{id}-value"))],
        None,
    );
    append(&row, &output);
    let input: HtmlInputElement = typed(
        "input",
        &[
            ("type", "range"),
            ("id", id),
            ("min", &min.to_string()),
            ("max", &max.to_string()),
            ("step", &step.to_string()),
        ],
        None,
    );
    append(&row, &input);
    append(parent, &row);
    Slider { input, output }
}

fn select(parent: &Element, id: &str, label: &str, options: &[(&str, &str)]) -> HtmlSelectElement {
    let row = element("div", &[("class", "row")], None);
    append(&row, &element("label", &[("for", id)], Some(label)));
    let select: HtmlSelectElement = typed("select", &[("id", id)], None);
    for (value, text) in options {
        append(&select, &element("option", &[("value", value)], Some(text)));
    }
    append(&row, &select);
    append(parent, &row);
    select
}

/// Gives `select` these options (value, text), unless it has them: what it was given last is
/// kept in its `data-options`, so that an unchanged list costs one attribute read a frame.
fn replace_options(select: &HtmlSelectElement, options: &[(String, String)]) {
    let key: String = options
        .iter()
        .map(|(value, text)| format!("{value}\u{1f}{text}\u{1e}"))
        .collect();
    if select.get_attribute("data-options").as_deref() == Some(key.as_str()) {
        return;
    }
    let _ = select.set_attribute("data-options", &key);
    select.set_inner_html("");
    for (value, text) in options {
        append(select, &element("option", &[("value", value)], Some(text)));
    }
}

fn button(parent: &Element, id: &str, text: &str) -> HtmlButtonElement {
    let b: HtmlButtonElement = typed("button", &[("type", "button"), ("id", id)], Some(text));
    append(parent, &b);
    b
}

fn set_disabled(e: &HtmlElement, disabled: bool) {
    if disabled {
        let _ = e.set_attribute("disabled", "");
    } else {
        let _ = e.remove_attribute("disabled");
    }
}

/// A labelled select that sends its new value as `choice`.
fn choice(app: &Shared, parent: &Element, choice: Choice) -> HtmlSelectElement {
    let (id, label, options) = choice_text(choice);
    let list = select(parent, id, label, options);
    let s = list.clone();
    on(app, &list, "change", move || Msg::Choice {
        choice,
        value: s.value(),
    });
    list
}

const REFINE_OPTIONS: &[(&str, &str)] = &[
    (
        Refine::InstanceGeneration.name(),
        "instance generation near the best cycle",
    ),
    (Refine::None.name(), "none: eq. 12 as printed"),
];

/// A choice's element id, label and options (value, text).
fn choice_text(
    choice: Choice,
) -> (
    &'static str,
    &'static str,
    &'static [(&'static str, &'static str)],
) {
    match choice {
        Choice::Mode => (
            "mode",
            "correction shown",
            &[
                ("covert", "covert: move to the final posture"),
                ("overt", "overt: move through each cycle"),
            ],
        ),
        Choice::Refine => ("refine", "when eq. 12 misses A", REFINE_OPTIONS),
        Choice::Contact => (
            "contact",
            "reach with",
            &[
                ("fingertip", "the fingertip"),
                ("tool", "a hand-held tool"),
                ("forearm", "the middle of the forearm"),
                ("elbow", "the elbow"),
            ],
        ),
        Choice::DelayMode => (
            "delay-mode",
            "delay",
            &[("search", "search 10 % … 100 %"), ("fixed", "fixed")],
        ),
        Choice::Criterion => (
            "partition-by",
            "above or below chosen by",
            &[
                ("total_cost", "total cost"),
                ("spatial_error", "spatial error"),
                ("travel_cost", "travel cost"),
            ],
        ),
        Choice::ObstacleShape => (
            "obstacle-shape",
            "shape",
            &[("circle", "circle"), ("rect", "rectangle")],
        ),
    }
}

/// Sends what `msg` makes on every `event` at `target`.
fn on(app: &Shared, target: &web_sys::EventTarget, event: &str, msg: impl Fn() -> Msg + 'static) {
    let a = Rc::clone(app);
    listen(target, event, move |_: Event| a.send(msg()));
}

/// Sends `msg` on every click.
fn on_click(app: &Shared, button: &HtmlButtonElement, msg: Msg) {
    on(app, button, "click", move || msg.clone());
}

fn obstacle_controls(app: &Shared, set: &Element) -> ObstacleControls {
    let row = element("div", &[("class", "row")], None);
    append(set, &row);
    let add_circle = button(&row, "add-circle", "Add circle");
    on_click(app, &add_circle, Msg::AddObstacle { rectangle: false });
    let add_rect = button(&row, "add-rect", "Add rectangle");
    on_click(app, &add_rect, Msg::AddObstacle { rectangle: true });
    let list = select(set, "obstacle", "obstacle", &[]);
    {
        let a = Rc::clone(app);
        let l = list.clone();
        listen(&list, "change", move |_: Event| {
            if let Ok(i) = l.value().parse::<usize>() {
                a.send(Msg::SelectObstacle(i));
            }
        });
    }
    let shape = choice(app, set, Choice::ObstacleShape);
    let [size, height, angle] = ObstacleSlider::ALL.map(|which| obstacle_slider(app, set, which));
    let remove = button(set, "remove-obstacle", "Remove this obstacle");
    on_click(app, &remove, Msg::RemoveObstacle);
    ObstacleControls {
        list,
        shape,
        size,
        height,
        angle,
        remove,
    }
}

fn obstacle_slider(app: &Shared, parent: &Element, which: ObstacleSlider) -> Slider {
    let (id, label, [min, max, step]) = which.control();
    let slider = slider(parent, id, label, min, max, step);
    let input = slider.input.clone();
    on(app, &slider.input, "input", move || Msg::ObstacleSlider {
        slider: which,
        value: input.value_as_number(),
    });
    slider
}

fn layer_box(app: &Shared, parent: &Element, index: usize) -> HtmlInputElement {
    let layer = &LAYERS[index];
    let label = element("label", &[], None);
    let input: HtmlInputElement = typed(
        "input",
        &[
            ("type", "checkbox"),
            ("id", &format!("layer-{}", layer.name)),
        ],
        None,
    );
    append(&label, &input);
    let swatch = format!("background: {}", layer.colour.css());
    append(
        &label,
        &element("span", &[("class", "swatch"), ("style", &swatch)], None),
    );
    append(&label, &element("span", &[], Some(layer.label)));
    append(parent, &label);
    let i = input.clone();
    on(app, &input, "change", move || Msg::Layer {
        index,
        on: i.checked(),
    });
    input
}

fn share_buttons(app: &Shared, set: &Element) {
    let row = element("div", &[("class", "row")], None);
    append(set, &row);
    for (id, text, msg) in [
        (
            "export-scenario",
            "Export scenario",
            Msg::Export(Export::Scenario),
        ),
        (
            "export-result",
            "Export result (JSON)",
            Msg::Export(Export::Result),
        ),
        (
            "export-csv",
            "Export trajectory (CSV)",
            Msg::Export(Export::Trajectory),
        ),
        ("save-png", "Save picture (PNG)", Msg::SavePng),
        (
            "save-figure",
            "Save figure for print (PNG)",
            Msg::SaveFigure,
        ),
    ] {
        on_click(app, &button(&row, id, text), msg);
    }
    let label = element(
        "label",
        &[("for", "import-scenario")],
        Some("Import scenario: "),
    );
    append(set, &label);
    let file: HtmlInputElement = typed(
        "input",
        &[
            ("type", "file"),
            ("id", "import-scenario"),
            ("accept", ".json,application/json"),
        ],
        None,
    );
    append(set, &file);
    let a = Rc::clone(app);
    let f = file.clone();
    listen(&file, "change", move |_: Event| {
        let Some(chosen) = f.files().and_then(|list| list.get(0)) else {
            return;
        };
        let a = Rc::clone(&a);
        let reading = chosen.text();
        wasm_bindgen_futures::spawn_local(async move {
            let text = wasm_bindgen_futures::JsFuture::from(reading).await;
            a.send(Msg::Import(text.ok().and_then(|t| t.as_string())));
        });
        f.set_value("");
    });
}

fn playback_bar(app: &Shared, bar: &Element) -> (HtmlButtonElement, Slider) {
    let play = button(bar, "play", "Play");
    on_click(app, &play, Msg::TogglePlay);
    let step = button(bar, "step", "Step");
    on_click(app, &step, Msg::Step);
    let replay = button(bar, "replay", "Replay");
    on_click(app, &replay, Msg::Replay);
    let speed = select(
        bar,
        "speed",
        "speed",
        &[
            ("0.25", "0.25×"),
            ("0.5", "0.5×"),
            ("1", "1× (real time)"),
            ("2", "2×"),
        ],
    );
    speed.set_value("1");
    {
        let a = Rc::clone(app);
        let s = speed.clone();
        listen(&speed, "change", move |_: Event| {
            if let Ok(v) = s.value().parse::<f64>() {
                a.send(Msg::Speed(v));
            }
        });
    }
    let time = slider(bar, "time", "time", 0.0, 1000.0, 1.0);
    {
        let a = Rc::clone(app);
        let i = time.input.clone();
        listen(&time.input, "input", move |_: Event| {
            a.send(Msg::Scrub(i.value_as_number() / 1000.0))
        });
    }
    (play, time)
}
