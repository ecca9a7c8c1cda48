//! The thin wasm shell around [`State`]: it owns the GPU, the renderer, the DOM controls and the
//! [`Inbox`]. Listeners only send messages; one pump drains the inbox, updates the state,
//! carries out its effects, shows the state in the controls and draws. No borrow of the state
//! is held while an effect runs, so an event an effect dispatches (a focus, a click) only
//! queues its message. JavaScript holds the page through the [`Reach`] handle (after the
//! Rust-and-WebAssembly book's `Universe`), not through globals.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{Element, HtmlCanvasElement, HtmlElement, ImageBitmap};

use super::controls::Controls;
use super::describe::describe;
use super::dom;
use super::figure::{Label, LabelKind, LegendEntry};
use super::gpu::Preference;
use super::inbox::Inbox;
use super::learning_panel::LearningPanel;
use super::painter::{Painter, Reply};
use super::parts::{Due, Part};
use super::plots::{KeptSize, Plot};
use super::presets::Panel;
use super::print::PrintCaption;
use super::state::{Effect, Msg, State, status_code};
use super::{export, input, panic, print};
use crate::render::cspace::{self, Slice};
use crate::render::frame::{Batch, Frame, Pass, Place};
use crate::render::layer;
use crate::render::reach::{self as reach_scene, Layers};
use crate::render::scene::BACKGROUND;
use crate::render::{Scene, View};

/// A picture asked of the drawing worker, to be saved when it comes back.
enum Export {
    /// The canvas as it is, as `reach.png`.
    Png,
    /// The figure for print as `name`, with what it is composed with ([`export::compose`]).
    Figure {
        name: String,
        labels: Vec<Label>,
        legend: Vec<LegendEntry>,
        scale: f64,
        caption: PrintCaption,
    },
}

/// What the page draws with and shows the state in. Without a GPU (`drawing` is `None`) the
/// page runs all the same: the controls, captions, plots, status line and exports work, and
/// the drawing area says why the figure is missing.
struct Page {
    status: HtmlElement,
    canvas: HtmlCanvasElement,
    /// The drawing worker, which owns the GPU and the canvas.
    drawing: Option<Painter>,
    /// The pictures asked of the drawing worker and not yet saved, by frame number.
    exports: Vec<(u32, Export)>,
    /// The drawing's text alternative ([`describe`]).
    description: Option<Element>,
    plots: Option<(Plot, Plot)>,
    controls: Controls,
    learning: LearningPanel,
    /// The labels' layer over the canvas, and the labels it shows.
    labels: Element,
    labels_shown: Vec<Label>,
    /// The legend under the canvas, and the rows it shows.
    legend: Element,
    legend_shown: Vec<LegendEntry>,
    /// The layers the picture shown drew something in, for the legend.
    drawn: Layers,
    /// The parts of the page that still show an older state ([`Due`]).
    due: Due,
    /// Frames shown: drawn, or (while work goes on) with only its progress updated.
    frames: u32,
}

/// The state, the page, and the inbox between them.
struct Shell {
    inbox: Rc<Inbox>,
    state: RefCell<State>,
    page: RefCell<Page>,
    pumping: Cell<bool>,
    /// An element to focus once the state is shown (a panel is shown only then).
    focus_after_show: Cell<Option<&'static str>>,
}

/// The running page, as JavaScript holds it (`web/main.js`, the benchmark page and the tests).
#[wasm_bindgen]
pub struct Reach {
    shell: Rc<Shell>,
}

/// Starts Reach in the page: draws into the canvas with id `canvas_id` and reports in the
/// element with id `status_id`. Any failure is shown in the status line and also returned.
#[wasm_bindgen]
pub async fn start(canvas_id: String, status_id: String) -> Result<Reach, JsValue> {
    let canvas: HtmlCanvasElement = dom::by_id(&canvas_id).map_err(|e| JsValue::from_str(&e))?;
    let status: HtmlElement = dom::by_id(&status_id).map_err(|e| JsValue::from_str(&e))?;
    panic::install(status.clone());
    match launch(canvas, &canvas_id, status.clone()).await {
        Ok(shell) => Ok(Reach { shell }),
        Err(message) => {
            show(&status, &message, true);
            Err(JsValue::from_str(&message))
        }
    }
}

#[wasm_bindgen]
impl Reach {
    /// Moves the target to (x, y) cm, replans and redraws at once, as a drag does; whether the
    /// scenario took it.
    pub fn set_target(&self, x: f64, y: f64) -> bool {
        self.shell.inbox.send(Msg::SetTarget([x, y]));
        self.shell.state.borrow().scenario().target == [x, y]
    }

    /// Replaces the scenario with the one in `json`, as an import does; whether it was taken
    /// (or is being planned).
    pub fn load_scenario(&self, json: &str) -> bool {
        let before = self.shell.state.borrow().scenario().clone();
        self.shell.inbox.send(Msg::Import(Some(json.to_owned())));
        let state = self.shell.state.borrow();
        state.scenario() != &before || state.progress().is_some()
    }

    /// The current result, as `reach plan` prints it.
    pub fn result_json(&self) -> String {
        self.shell.state.borrow().report_json()
    }

    /// Every panel's result of the figure open, left to right, as `reach plan` prints it (a
    /// JSON array).
    pub fn panel_results_json(&self) -> String {
        self.shell.state.borrow().panel_reports_json()
    }

    /// The current scenario, in the scenario file format.
    pub fn scenario_json(&self) -> String {
        self.shell.state.borrow().scenario().to_json()
    }

    /// What the page shows, as JSON (see [`State::shown_json`]).
    pub fn shown(&self) -> String {
        self.shell.state.borrow().shown_json()
    }

    /// Frames shown so far (drawn, or with only the progress of work under way updated).
    pub fn frames(&self) -> u32 {
        self.shell.page.borrow().frames
    }
}

/// Connects to the GPU, opens the state at the link, builds the controls and starts the
/// listeners and the frame loop.
async fn launch(
    canvas: HtmlCanvasElement,
    canvas_id: &str,
    status: HtmlElement,
) -> Result<Rc<Shell>, String> {
    let preference = Preference::parse(&query_parameter("backend").unwrap_or_default())?;
    let drawing = match Painter::connect(&canvas, preference).await {
        Ok(painter) => Some(painter),
        Err(problem) => {
            explain_missing_figure(&problem);
            None
        }
    };
    // Trying a backend may have put a fresh canvas in the page: use the one there now.
    let canvas: HtmlCanvasElement = dom::by_id(canvas_id)?;
    let backend = drawing.as_ref().map_or(NO_GPU, |d| d.backend);
    let hash = web_sys::window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default();
    let state = State::open(&hash, backend, dom::now);
    let inbox = Rc::new(Inbox::default());
    let page = Page {
        status,
        plots: Plot::find("speed-plot")
            .ok()
            .zip(Plot::find("angle-plot").ok()),
        controls: Controls::build(&inbox)?,
        learning: LearningPanel::build(&inbox)?,
        description: dom::by_id("scene-description").ok(),
        canvas: canvas.clone(),
        drawing,
        exports: Vec::new(),
        labels: label_layer(&canvas)?,
        labels_shown: Vec::new(),
        legend: legend_strip(&canvas)?,
        legend_shown: Vec::new(),
        drawn: Layers::NONE,
        due: Due::default(),
        frames: 0,
    };
    let shell = Rc::new(Shell {
        inbox: Rc::clone(&inbox),
        state: RefCell::new(state),
        page: RefCell::new(page),
        pumping: Cell::new(false),
        focus_after_show: Cell::new(None),
    });
    let pumped = Rc::clone(&shell);
    inbox.wake_with(Box::new(move || pumped.pump()));
    if let Some(painter) = &shell.page.borrow().drawing {
        let weak = Rc::downgrade(&shell);
        painter.listen(move |message| {
            if let Some(shell) = weak.upgrade() {
                shell.hear_painter(message);
            }
        });
    }
    let keys = Rc::clone(&shell);
    let uses_key = move |key: &str| keys.state.try_borrow().is_ok_and(|s| s.uses_key(key));
    input::attach(&canvas, &inbox, Rc::new(uses_key));
    let plots = shell
        .page
        .borrow_mut()
        .plots
        .as_mut()
        .map(|(speed, angles)| {
            [
                (speed.canvas().clone(), speed.keep_size()),
                (angles.canvas().clone(), angles.keep_size()),
            ]
        });
    observe_resizes(&canvas, plots.into_iter().flatten(), &inbox)?;
    inbox.send(resize_msg(&canvas));
    start_loop(&inbox);
    Ok(shell)
}

impl Shell {
    /// Drains the inbox, then shows the state; a call from inside a pump returns at once (its
    /// message is drained by the pump under way).
    fn pump(&self) {
        if panic::happened() || self.pumping.replace(true) {
            return;
        }
        while let Some(msg) = self.inbox.next() {
            let effects = self.state.borrow_mut().update(msg);
            for effect in effects {
                self.carry_out(effect);
            }
        }
        self.show();
        self.flush_painter();
        self.pumping.set(false);
        if self.page.borrow().due.contains(Part::Controls) {
            return;
        }
        if let Some(id) = self.focus_after_show.take()
            && let Ok(element) = dom::by_id::<HtmlElement>(id)
        {
            let _ = element.focus();
        }
    }

    fn carry_out(&self, effect: Effect) {
        let failed = match effect {
            Effect::Download {
                name,
                mime,
                contents,
            } => dom::download(name, mime, &contents).err(),
            Effect::SavePng => self.snapshot().err(),
            Effect::SaveFigure { name } => self.figure_for_print(name).err(),
            Effect::WriteUrl(hash) => {
                write_url(&hash);
                None
            }
            Effect::FocusCanvas => {
                let canvas = self.page.borrow().canvas.clone();
                let _ = canvas.focus();
                None
            }
            Effect::Focus(id) => {
                self.focus_after_show.set(Some(id));
                None
            }
        };
        if let Some(problem) = failed {
            self.inbox.send(Msg::Failed(problem));
        }
    }

    /// Asks the drawing worker for the canvas as drawn now, to save as `reach.png` when it
    /// comes back ([`Self::hear_painter`]).
    fn snapshot(&self) -> Result<(), String> {
        let state = self.state.borrow();
        let mut page = self.page.borrow_mut();
        let Some(painter) = &mut page.drawing else {
            return Err(format!("there is no picture to save: {NO_FIGURE}"));
        };
        let (frame, _) = frame(&state, &state.view(), painter.srgb_target);
        let id = painter.paint_for_image(&frame);
        page.exports.push((id, Export::Png));
        Ok(())
    }

    /// Asks the drawing worker for the figure drawn at print size ([`print::print_size`]), to
    /// compose with its labels and caption band and save as `name` when it comes back; the
    /// page is sized back and drawn as it was right after.
    fn figure_for_print(&self, name: String) -> Result<(), String> {
        let (size, pixel_ratio) = {
            let state = self.state.borrow();
            (state.size(), state.pixel_ratio())
        };
        let (print_size, scale) = print::print_size(size, pixel_ratio);
        let print_resize = Msg::Resize {
            size: print_size,
            pixel_ratio: scale,
        };
        self.state.borrow_mut().update(print_resize);
        let asked = {
            let state = self.state.borrow();
            let mut page = self.page.borrow_mut();
            match &mut page.drawing {
                None => Err(format!("there is no figure to save: {NO_FIGURE}")),
                Some(painter) => {
                    let (frame, drawn) = frame(&state, &state.view(), painter.srgb_target);
                    let id = painter.paint_for_image(&frame);
                    let labels = state.labels();
                    let legend = state.legend(drawn, &labels);
                    let caption = print::caption(&state);
                    let export = Export::Figure {
                        name,
                        labels,
                        legend,
                        scale,
                        caption,
                    };
                    page.exports.push((id, export));
                    Ok(())
                }
            }
        };
        self.state
            .borrow_mut()
            .update(Msg::Resize { size, pixel_ratio });
        asked
    }

    /// Sends the drawing worker the frame waiting for it, once it is free to draw it.
    fn flush_painter(&self) {
        let mut page = self.page.borrow_mut();
        if let Some(painter) = &mut page.drawing {
            painter.flush();
        }
    }

    /// What the drawing worker said: a frame drawn, a picture to save, a problem or a panic.
    fn hear_painter(&self, message: &JsValue) {
        let mut page = self.page.borrow_mut();
        let Some(painter) = &mut page.drawing else {
            return;
        };
        match painter.read(message) {
            Reply::Drawn => page.publish_painted(),
            Reply::Image { id, bitmap } => {
                let Some(at) = page.exports.iter().position(|(i, _)| *i == id) else {
                    return;
                };
                let (_, export) = page.exports.remove(at);
                drop(page);
                if let Err(problem) = bitmap.and_then(|b| save(&b, export)) {
                    self.inbox.send(Msg::Failed(problem));
                }
            }
            Reply::Problem(problem) => {
                page.publish_painted();
                show(&page.status, &problem, true);
            }
            // The frame is sent again with the next tick's flush.
            Reply::Retrying => {}
            Reply::Panic(message) => show(
                &page.status,
                &format!(
                    "Reach stopped drawing because of an internal error: {message}. Reload the page."
                ),
                true,
            ),
        }
    }

    /// Brings the parts of the page that show an older state up to date, as many as this
    /// frame has time for ([`Due::show`]), and the status line; once all are, counts the frame
    /// and tells the page what is shown. While only the progress of work under way changed,
    /// the picture is left as it is drawn.
    fn show(&self) {
        let change = self.state.borrow_mut().take_change();
        let state = self.state.borrow();
        let mut page = self.page.borrow_mut();
        page.due.note(change);
        if page.due.is_empty() {
            return;
        }
        let mut due = page.due;
        let done = due.show(dom::now, |part| page.show_part(part, &state));
        page.due = due;
        let (line, error) = state.status_line();
        show(&page.status, &line, error);
        if done {
            page.frames += 1;
            page.publish(&state, &state.view());
        }
    }
}

impl Page {
    /// Shows `state` in `part` of the page.
    fn show_part(&mut self, part: Part, state: &State) {
        match part {
            Part::Scene => self.draw(state),
            Part::Labels => {
                let labels = state.labels();
                if self.drawing.is_some() {
                    self.show_legend(state.legend(self.drawn, &labels));
                }
                self.show_labels(labels);
            }
            Part::Plots => {
                if let Some((speed, angles)) = &self.plots {
                    let (panels, time) = (state.panels_shown(), state.playback().time_ms);
                    speed.speed(&panels, time);
                    angles.angles(&panels, time);
                }
            }
            Part::Controls => {
                self.controls.sync(state);
                self.learning
                    .sync(state.panel() == Panel::Learning, state.learning());
            }
        }
    }

    /// Builds the picture of `state` and sends it to the drawing worker (with a GPU).
    fn draw(&mut self, state: &State) {
        if panic::happened() {
            return;
        }
        if let Some(painter) = &mut self.drawing {
            let (frame, drawn) = frame(state, &state.view(), painter.srgb_target);
            painter.paint(&frame);
            self.drawn = drawn;
        }
    }
}

/// The drawing of the state as one frame for the drawing worker: every panel and the
/// configuration-space panel, built for a target that is sRGB-encoded or plain; with the
/// layers that drew something, for the legend.
fn frame(state: &State, view: &View, srgb_target: bool) -> (Frame, Layers) {
    let size = state.size();
    let mut passes = vec![Pass::Primitives(Batch::new(
        &Scene::new(BACKGROUND),
        view,
        Place::Whole,
        srgb_target,
    ))];
    let mut drawn = Layers::NONE;
    for panel in state.panels_shown() {
        let (scene, in_panel) = reach_scene::drawn_scene(&state.panel_input(&panel));
        drawn = layer::union(drawn, in_panel);
        let place = Place::Viewport(panel.rect);
        passes.push(Pass::Primitives(Batch::new(
            &scene,
            &panel.view,
            place,
            srgb_target,
        )));
    }
    if state.panel() == Panel::ConfigurationSpace {
        passes.extend(space_passes(state, size, srgb_target));
    }
    (Frame { size, passes }, drawn)
}

/// The configuration-space map and its overlay, in the panel's square (Fig. 8).
fn space_passes(state: &State, size: [u32; 2], srgb_target: bool) -> [Pass; 2] {
    let rect = state.space_rect();
    let task = state.task();
    let slice = Slice {
        body: &task.body,
        contact: task.contact,
        hip_angle: state.space_hip_angle(),
        obstacles: &task.obstacles,
        limb_thickness: task.avoidance.limb_thickness,
    };
    let map = cspace::map_uniforms(size, rect, &slice, srgb_target);
    let (view, stretch) = cspace::angle_view(&task.body, size, rect);
    let outcome = state.outcome();
    let weights = outcome.weights.as_deref();
    let overlay = cspace::overlay(task, outcome, weights, stretch, 1.0 / view.scale);
    let batch = Batch::new(&overlay, &view, Place::Clip(rect), srgb_target);
    [Pass::SpaceMap(Box::new(map)), Pass::Primitives(batch)]
}

/// Saves a picture the drawing worker sent back, as `export` asked.
fn save(bitmap: &ImageBitmap, export: Export) -> Result<(), String> {
    match export {
        Export::Png => {
            let url = export::png(bitmap)?;
            dom::download_url("reach.png", &url);
        }
        Export::Figure {
            name,
            labels,
            legend,
            scale,
            caption,
        } => {
            let url = export::compose(bitmap, &labels, &legend, scale, &caption)?;
            dom::download_url(&name, &url);
        }
    }
    Ok(())
}

impl Page {
    /// Places the labels over the canvas as HTML text (rebuilt only when they change).
    fn show_labels(&mut self, labels: Vec<Label>) {
        if labels == self.labels_shown {
            return;
        }
        let html: String = labels
            .iter()
            .map(|l| {
                format!(
                    "{}<span class=\"label label-{}\" style=\"left:{:.1}px;top:{:.1}px\">{}</span>",
                    l.leader_line().map_or(String::new(), leader),
                    l.kind.name(),
                    l.at[0],
                    l.at[1],
                    escape(&l.text)
                )
            })
            .collect();
        self.labels.set_inner_html(&html);
        let panels = labels.iter().filter(|l| l.kind == LabelKind::Title).count();
        dom::set_attribute(
            &self.labels,
            "style",
            &format!("--panels: {}", panels.max(1)),
        );
        self.labels_shown = labels;
    }

    /// Lists the layers drawn in the legend under the canvas, each with its swatches (rebuilt
    /// only when they change); hidden when nothing is drawn.
    fn show_legend(&mut self, legend: Vec<LegendEntry>) {
        if legend == self.legend_shown {
            return;
        }
        let rows: String = legend
            .iter()
            .map(|entry| {
                let swatches: String = entry
                    .swatches
                    .iter()
                    .map(|(mark, colour)| {
                        format!(
                            "<span class=\"mark mark-{}\" style=\"--mark:{}\"></span>",
                            mark.name(),
                            colour.css()
                        )
                    })
                    .collect();
                let layer = entry
                    .layer
                    .map_or(String::new(), |l| format!(" data-layer=\"{l}\""));
                format!(
                    "<li data-item=\"{}\"{layer}>{swatches}<span>{}</span></li>",
                    entry.name,
                    escape(entry.label)
                )
            })
            .collect();
        self.legend
            .set_inner_html(&format!("<ul aria-label=\"legend\">{rows}</ul>"));
        let _ = self
            .legend
            .class_list()
            .toggle_with_force("empty", legend.is_empty());
        self.legend_shown = legend;
    }

    /// Tells screen readers, and tests, what is shown: the drawing's text alternative, the
    /// backend, the frame count and the view's world-to-pixel map (as `data-` attributes of
    /// the canvas).
    fn publish(&self, state: &State, view: &View) {
        if let Some(description) = &self.description {
            dom::set_text(description, &describe(state));
        }
        let canvas = &self.canvas;
        let backend = self.drawing.as_ref().map_or("none", |d| d.backend);
        let _ = canvas.set_attribute("data-backend", backend);
        self.publish_painted();
        let live = state.panel_rects()[state.preset().map_or(0, |(_, k)| k)];
        let _ = canvas.set_attribute("data-frames", &self.frames.to_string());
        let _ = canvas.set_attribute("data-status", status_code(&state.outcome().status));
        let _ = canvas.set_attribute(
            "data-view",
            &format!(
                "{{\"scale\":{},\"originX\":{},\"originY\":{}}}",
                view.scale,
                view.origin_px.x + f64::from(live[0]),
                view.origin_px.y + f64::from(live[1])
            ),
        );
        let time = state.playback().time_ms;
        let _ = canvas.set_attribute("data-time", &time.to_string());
        let space = if state.panel() == Panel::ConfigurationSpace {
            let [x, y, w, h] = state.space_rect();
            format!(
                "{{\"rect\":[{x},{y},{w},{h}],\"hip\":{}}}",
                state.space_hip_angle()
            )
        } else {
            "null".to_owned()
        };
        let _ = canvas.set_attribute("data-space", &space);
    }
}

impl Page {
    /// Tells tests whether the canvas shows the newest frame (`data-painted`): false while
    /// the drawing worker has one to draw.
    fn publish_painted(&self) {
        let painted = self.drawing.as_ref().is_none_or(|d| d.idle());
        let _ = self
            .canvas
            .set_attribute("data-painted", if painted { "true" } else { "false" });
    }
}

/// The status line's name for drawing without a GPU.
const NO_GPU: &str = "no GPU drawing";
/// Why the figure is missing, and what still works.
const NO_FIGURE: &str = "this browser gave the page neither WebGPU nor WebGL2, so the figure \
     cannot be drawn";

/// Says in the drawing area why the figure is missing and what to try; `problem` is what each
/// backend answered.
fn explain_missing_figure(problem: &str) {
    let Ok(message) = dom::by_id::<HtmlElement>("stage-message") else {
        return;
    };
    message.set_inner_html("");
    let title = dom::element("strong", &[], Some("The figure cannot be drawn here."));
    dom::append(&message, &title);
    let what = "This browser gave the page neither WebGPU nor WebGL2, so the figure cannot be \
         drawn. Everything else works: the controls, the figure captions and the tour, the \
         status line, the plots and the exports.";
    dom::append(&message, &dom::element("p", &[], Some(what)));
    let advice = "To see the figure: turn on hardware (graphics) acceleration in the browser's \
         settings and reload, update the graphics driver, or open the page in a current \
         Chrome, Edge, Firefox or Safari.";
    dom::append(&message, &dom::element("p", &[], Some(advice)));
    let details = format!("What the browser said: {problem}");
    dom::append(
        &message,
        &dom::element("p", &[("class", "hint")], Some(&details)),
    );
    message.set_hidden(false);
}

/// The legend's strip, right under the drawing (after the box that holds the canvas): there it
/// covers nothing drawn at any size, and a screenshot of the figure still shows it.
fn legend_strip(canvas: &HtmlCanvasElement) -> Result<Element, String> {
    let parent = canvas
        .parent_element()
        .ok_or("the canvas has no parent to put the legend after")?;
    let strip = dom::element("div", &[("id", "legend"), ("class", "legend empty")], None);
    parent
        .insert_adjacent_element("afterend", &strip)
        .map_err(|_| "the legend could not be placed under the canvas")?;
    Ok(strip)
}

/// The layer the labels are placed in: a box over the canvas, in the canvas's parent, that
/// lets the pointer through to the canvas.
fn label_layer(canvas: &HtmlCanvasElement) -> Result<Element, String> {
    let parent = canvas
        .parent_element()
        .ok_or("the canvas has no parent to hold its labels")?;
    let layer = dom::element("div", &[("id", "labels"), ("class", "labels")], None);
    dom::append(&parent, &layer);
    Ok(layer)
}

/// `text` with the characters HTML gives a meaning escaped.
/// A leader line from `from` to `to` (CSS px): a thin rule turned about its start.
fn leader([from, to]: [[f64; 2]; 2]) -> String {
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    format!(
        "<span class=\"leader\" style=\"left:{:.1}px;top:{:.1}px;width:{:.1}px;transform:rotate({:.1}deg)\"></span>",
        from[0],
        from[1],
        dx.hypot(dy),
        dy.atan2(dx).to_degrees()
    )
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Writes the status line (only when it changes, so that a steady one costs no layout).
fn show(status: &HtmlElement, message: &str, error: bool) {
    if status.text_content().as_deref() != Some(message) {
        status.set_text_content(Some(message));
    }
    let _ = status.class_list().toggle_with_force("error", error);
}

/// Rewrites the address's hash, in a task of its own: a rewrite can cost the browser tens of
/// milliseconds, which would otherwise add to a frame's.
fn write_url(hash: &str) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let hash = hash.to_owned();
    let rewrite = Closure::once_into_js(move || {
        let Some(window) = web_sys::window() else {
            return;
        };
        if let Ok(history) = window.history() {
            let search = window.location().search().unwrap_or_default();
            let url = format!("{search}{hash}");
            let _ = history.replace_state_with_url(&JsValue::NULL, "", Some(&url));
        }
    });
    let _ = window.set_timeout_with_callback(rewrite.unchecked_ref());
}

/// The canvas's displayed size in physical pixels, as a message.
fn resize_msg(canvas: &HtmlCanvasElement) -> Msg {
    let (width, height) = dom::physical_size(canvas);
    Msg::Resize {
        size: [width, height],
        pixel_ratio: dom::pixel_ratio(),
    }
}

/// Sends the canvas's size whenever it changes, and keeps each plot's size as the browser
/// reports it, for the life of the page: read from the observer's entries, after the
/// browser's own layout, so that no draw forces one.
fn observe_resizes(
    canvas: &HtmlCanvasElement,
    plots: impl Iterator<Item = (HtmlCanvasElement, KeptSize)>,
    inbox: &Rc<Inbox>,
) -> Result<(), String> {
    let plots: Vec<_> = plots.collect();
    let watched: Vec<HtmlCanvasElement> = plots.iter().map(|(plot, _)| plot.clone()).collect();
    let (i, c) = (Rc::clone(inbox), canvas.clone());
    let sent = Cell::new(None);
    let on_resize = Closure::<dyn FnMut(js_sys::Array)>::new(move |entries: js_sys::Array| {
        let mut plot_changed = false;
        for entry in entries.iter() {
            let entry: web_sys::ResizeObserverEntry = entry.unchecked_into();
            let target = entry.target();
            if let Some((_, kept)) = plots
                .iter()
                .find(|(plot, _)| plot.unchecked_ref::<Element>() == &target)
            {
                let rect = entry.content_rect();
                let ratio = dom::pixel_ratio();
                let px = |v: f64| (v * ratio).round().max(1.0) as u32;
                let size = Some((px(rect.width()), px(rect.height())));
                plot_changed |= kept.replace(size) != size;
            }
        }
        let msg = resize_msg(&c);
        if let Msg::Resize { size, pixel_ratio } = &msg {
            let now = Some((*size, pixel_ratio.to_bits()));
            if sent.replace(now) != now || plot_changed {
                i.send(msg);
            }
        }
    });
    let observer = web_sys::ResizeObserver::new(on_resize.as_ref().unchecked_ref())
        .map_err(|_| "this browser has no ResizeObserver")?;
    observer.observe(canvas);
    for plot in &watched {
        observer.observe(plot);
    }
    on_resize.forget();
    Ok(())
}

/// What the browser calls on every animation frame.
type FrameCallback = Closure<dyn FnMut(f64)>;

/// Sends a tick on every animation frame, for the life of the page (until a panic).
fn start_loop(inbox: &Rc<Inbox>) {
    let next: Rc<RefCell<Option<FrameCallback>>> = Rc::new(RefCell::new(None));
    let again = Rc::clone(&next);
    let inbox = Rc::clone(inbox);
    *next.borrow_mut() = Some(Closure::new(move |now: f64| {
        if panic::happened() {
            return;
        }
        inbox.send(Msg::Tick { now });
        request_frame(again.borrow().as_ref().expect("the loop closure is set"));
    }));
    request_frame(next.borrow().as_ref().expect("the loop closure is set"));
}

fn request_frame(callback: &FrameCallback) {
    if let Some(window) = web_sys::window() {
        let _ = window.request_animation_frame(callback.as_ref().unchecked_ref());
    }
}

fn query_parameter(name: &str) -> Option<String> {
    let search = web_sys::window()?.location().search().ok()?;
    web_sys::UrlSearchParams::new_with_str(&search)
        .ok()?
        .get(name)
}
