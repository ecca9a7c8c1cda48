//! The page's state and its loop: the scenario (the one source of truth, mirrored in the URL),
//! the task and outcome planned from it, what is shown (layers, camera, time), and the drawing.
//! Every change goes through [`App::change`], which plans the new scenario and keeps the previous
//! state if the new one is invalid. Plans too heavy for one frame are carried out a via point at
//! a time, between frames, with a progress bar.

use std::cell::RefCell;
use std::rc::Rc;

use glam::DVec2;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{HtmlCanvasElement, HtmlElement};

use super::controls::Controls;
use super::dom;
use super::gpu::{Gpu, Preference};
use super::interaction::{self, decode_layers, encode_layers, scenario_for_url};
use super::learning::{LearningJob, LearningPanel};
use super::plots::Plot;
use super::presets::{PRESETS, Panel};
use crate::model::avoidance::{Search, Stage};
use crate::model::report::PlanReport;
use crate::model::scenario::KnowledgeCache;
use crate::model::task::{Mode, Outcome, Planning, ReachStatus, Task};
use crate::model::{InputError, Scenario};
use crate::render::cspace::{self, Slice, SpaceMap};
use crate::render::reach::{self as reach_scene, Handle, Layers, ReachInput};
use crate::render::{Renderer, Scene, View};

/// Free room around the work-space, in CSS pixels.
const MARGIN_CSS_PX: f64 = 12.0;
/// Knowledge bases larger than this are planned between frames.
const HEAVY_COUNT: usize = 20_000;
/// Time a frame may spend on a heavy plan (ms).
const FRAME_BUDGET_MS: f64 = 12.0;
/// The URL is rewritten at most this often (ms): each rewrite costs the browser a millisecond
/// or two, and browsers throttle pages that rewrite it on every frame.
const URL_INTERVAL_MS: f64 = 250.0;

/// The page elements Reach works with.
#[derive(Clone)]
pub struct Page {
    pub canvas: HtmlCanvasElement,
    pub status: HtmlElement,
}

impl Page {
    /// Finds the canvas and the status line by id.
    pub fn find(canvas_id: &str, status_id: &str) -> Result<Self, JsValue> {
        Ok(Self {
            canvas: dom::by_id(canvas_id)?,
            status: dom::by_id(status_id)?,
        })
    }

    /// Shows `message` in the status line as normal news.
    pub fn show_status(&self, message: &str) {
        self.show(message, false);
    }

    /// Shows `message` in the status line as an error.
    pub fn show_error(&self, message: &str) {
        self.show(message, true);
    }

    /// Writes the status line only when it changes, so that a steady one costs no layout.
    fn show(&self, message: &str, error: bool) {
        if self.status.text_content().as_deref() != Some(message) {
            self.status.set_text_content(Some(message));
        }
        let _ = self.status.class_list().toggle_with_force("error", error);
    }
}

/// How the pointer is moving things.
#[derive(Clone, Copy, Debug)]
enum Dragging {
    Handle(Handle),
    Pan { last_px: DVec2 },
}

/// A heavy plan under way.
struct Job {
    scenario: Scenario,
    task: Task,
    search: Box<Search>,
}

/// Everything the page shows, and what it draws with.
pub struct App {
    pub page: Page,
    gpu: Gpu,
    renderer: Renderer,
    space_map: SpaceMap,
    /// The configuration-space panel's hip angle, and whether it follows the movement instead.
    pub space_hip: f64,
    pub space_follows: bool,
    plots: Option<(Plot, Plot)>,
    pub controls: Option<Controls>,
    learning_panel: Option<LearningPanel>,
    learning: Option<LearningJob>,
    /// The figure preset open, and which of its scenarios.
    pub preset: Option<(usize, usize)>,
    /// The panel open beside the drawing.
    pub panel: Panel,
    scenario: Scenario,
    cache: KnowledgeCache,
    task: Task,
    outcome: Outcome,
    pub layers: Layers,
    /// The camera, or `None` to fit the work-space.
    camera: Option<(DVec2, f64)>,
    time_ms: f64,
    playing: bool,
    speed: f64,
    last_tick: Option<f64>,
    pub focus: Handle,
    /// Whether the canvas has the keyboard focus (then the focused handle is ringed).
    canvas_focused: bool,
    dragging: Option<Dragging>,
    job: Option<Job>,
    /// An error to keep showing in the status line until the next successful change.
    notice: Option<String>,
    /// Whether the URL lags behind the scenario or layers, and when it was last written.
    url_due: bool,
    url_written: f64,
    frames: u32,
    dirty: bool,
}

impl App {
    /// Connects to the GPU, restores the scenario from the URL (or the default), plans it, and
    /// starts the controls and the frame loop.
    pub async fn launch(mut page: Page) -> Result<(), String> {
        let preference = Preference::parse(&query_parameter("backend").unwrap_or_default())?;
        let gpu = Gpu::connect(page.canvas.clone(), preference).await?;
        page.canvas = gpu.canvas.clone();
        let renderer = Renderer::new(&gpu.device, gpu.config.format);
        let space_map = SpaceMap::new(&gpu.device, gpu.config.format);
        let (scenario, layers, notice) = from_url();
        let mut cache = KnowledgeCache::default();
        let (scenario, task, outcome, notice) = match plan_light(&scenario, &mut cache) {
            Ok((task, outcome)) => (scenario, task, outcome, notice),
            Err(e) => {
                let fallback = Scenario::default();
                let (task, outcome) =
                    plan_light(&fallback, &mut cache).map_err(|e| e.to_string())?;
                (
                    fallback,
                    task,
                    outcome,
                    Some(format!(
                        "the link's scenario was refused ({e}); showing the default instead"
                    )),
                )
            }
        };
        let plots = Plot::find("speed-plot")
            .ok()
            .zip(Plot::find("angle-plot").ok());
        let app = Rc::new(RefCell::new(Self {
            page,
            gpu,
            renderer,
            space_map,
            space_hip: 90.0,
            space_follows: true,
            plots,
            controls: None,
            learning_panel: None,
            learning: None,
            preset: None,
            panel: Panel::None,
            scenario,
            cache,
            task,
            outcome,
            layers,
            camera: None,
            time_ms: 0.0,
            playing: true,
            speed: 1.0,
            last_tick: None,
            focus: Handle::Target,
            canvas_focused: false,
            dragging: None,
            job: None,
            notice,
            url_due: true,
            url_written: f64::NEG_INFINITY,
            frames: 0,
            dirty: true,
        }));
        let controls = Controls::build(&app)?;
        let learning_panel = LearningPanel::build(&app)?;
        {
            let mut a = app.borrow_mut();
            a.controls = Some(controls);
            a.learning_panel = Some(learning_panel);
            a.sync_controls();
            a.fit_canvas();
        }
        super::input::attach(&app);
        observe_resizes(&app)?;
        start_loop(&app);
        APP.with(|slot| *slot.borrow_mut() = Some(Rc::clone(&app)));
        Ok(())
    }

    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    pub fn task(&self) -> &Task {
        &self.task
    }

    /// Applies `edit` to a copy of the scenario and plans it; if the result is invalid, says so
    /// in the status line and keeps everything as it was.
    pub fn change(&mut self, edit: impl FnOnce(&mut Scenario)) {
        let mut next = self.scenario.clone();
        edit(&mut next);
        self.replace(next);
    }

    /// Makes `next` the scenario, planning it (between frames when it is heavy).
    pub fn replace(&mut self, next: Scenario) {
        let heavy = next.knowledge.count.unwrap_or(0) > HEAVY_COUNT && !next.obstacles.is_empty();
        let planned = if heavy {
            self.begin_heavy(next)
        } else {
            plan_light(&next, &mut self.cache)
                .map(|(task, outcome)| self.commit(next, task, outcome))
        };
        if let Err(e) = planned {
            self.refuse(&e.to_string());
        }
        self.sync_controls();
        self.dirty = true;
    }

    fn begin_heavy(&mut self, next: Scenario) -> Result<(), InputError> {
        let task = next.to_task_cached(&mut self.cache)?;
        match task.begin_plan(true)? {
            Planning::Ready(outcome) => self.commit(next, task, *outcome),
            Planning::Searching(search) => {
                self.job = Some(Job {
                    scenario: next,
                    task,
                    search,
                });
            }
        }
        Ok(())
    }

    /// Carries a heavy plan on for one frame's budget.
    fn work(&mut self, now: f64) {
        let Some(job) = self.job.as_mut() else { return };
        let performance = web_sys::window().and_then(|w| w.performance());
        let clock = || performance.as_ref().map_or(now, |p| p.now());
        let begun = clock();
        let mut done = false;
        while !done && clock() - begun < FRAME_BUDGET_MS {
            done = job.task.step(&mut job.search);
        }
        if done {
            let job = self.job.take().expect("a job is under way");
            let outcome = job.task.finish(job.search);
            self.commit(job.scenario, job.task, outcome);
            self.sync_controls();
        }
        self.dirty = true;
    }

    fn commit(&mut self, scenario: Scenario, task: Task, outcome: Outcome) {
        self.job = None;
        self.notice = None;
        self.scenario = scenario;
        self.task = task;
        self.outcome = outcome;
        self.playing = false;
        self.time_ms = self.outcome.movement_time;
        self.url_due = true;
    }

    fn refuse(&mut self, problem: &str) {
        self.notice = Some(format!(
            "Not applied: {problem}. The previous scenario is kept."
        ));
    }

    /// A control offered a value the scenario cannot take: say so and show the values in force.
    pub fn refuse_input(&mut self, problem: &str) {
        self.refuse(problem);
        self.sync_controls();
        self.dirty = true;
    }

    /// Replaces the whole scenario with the one in `json` (an imported file).
    pub fn import(&mut self, json: &str) {
        match Scenario::from_json(json) {
            Ok(scenario) => self.replace(scenario),
            Err(e) => {
                self.refuse(&format!("the file is not a scenario ({e})"));
                self.dirty = true;
            }
        }
    }

    /// Back to the default scenario, layers and view.
    pub fn reset(&mut self) {
        self.layers = Layers::FIRST;
        self.camera = None;
        self.focus = Handle::Target;
        self.preset = None;
        self.set_panel(Panel::None);
        self.replace(Scenario::default());
    }

    /// Opens figure preset `index` (0 for Fig. 1) with its scenario `variant`: the scenario,
    /// the layers and the panel of that figure, and its caption.
    pub fn open_preset(&mut self, index: usize, variant: usize) {
        let Some(preset) = PRESETS.get(index) else {
            return;
        };
        let Some((_, json)) = preset.scenarios.get(variant) else {
            return;
        };
        let scenario = Scenario::from_json(json).expect("the presets' scenarios are tested");
        self.preset = Some((index, variant));
        self.layers = preset.layers;
        self.camera = None;
        self.focus = Handle::Target;
        self.set_panel(preset.panel);
        self.replace(scenario);
        self.playing = true;
        self.time_ms = 0.0;
        self.last_tick = None;
    }

    /// Opens `panel` (or none) beside the drawing.
    pub fn set_panel(&mut self, panel: Panel) {
        self.panel = panel;
        if let Some(p) = &self.learning_panel {
            p.show(panel == Panel::Learning);
        }
        self.dirty = true;
    }

    /// Starts the Fig. 5 (or Fig. 6) run the learning panel describes.
    pub fn start_learning(&mut self, fig5: bool) {
        let Some(panel) = &self.learning_panel else {
            return;
        };
        match panel.job(fig5, DVec2::from_array(self.scenario.target)) {
            Ok(job) => {
                panel.show_job(&job, false);
                self.learning = Some(job);
            }
            Err(problem) => panel.say(&format!("not started: {problem}")),
        }
    }

    /// Stops the learning run under way.
    pub fn cancel_learning(&mut self) {
        if self.learning.take().is_some()
            && let Some(panel) = &self.learning_panel
        {
            panel.say("cancelled");
        }
    }

    /// Carries the learning run on for one frame's budget.
    fn learn(&mut self, now: f64) {
        let (Some(job), Some(panel)) = (self.learning.as_mut(), &self.learning_panel) else {
            return;
        };
        let performance = web_sys::window().and_then(|w| w.performance());
        let clock = || performance.as_ref().map_or(now, |p| p.now());
        let begun = clock();
        let mut done = false;
        while !done && clock() - begun < FRAME_BUDGET_MS {
            done = job.step();
        }
        panel.show_job(job, done);
        if done {
            self.learning = None;
        }
    }

    /// The layers changed.
    pub fn set_layers(&mut self, layers: Layers) {
        self.layers = layers;
        self.url_due = true;
        self.dirty = true;
    }

    /// Starts or pauses the movement; starting at the end replays it.
    pub fn toggle_play(&mut self) {
        if !self.playing && self.time_ms >= self.outcome.movement_time {
            self.time_ms = 0.0;
        }
        self.playing = !self.playing;
        self.last_tick = None;
        self.sync_controls();
    }

    /// Plays the movement from its start.
    pub fn replay(&mut self) {
        self.time_ms = 0.0;
        self.playing = true;
        self.last_tick = None;
        self.sync_controls();
    }

    /// Moves on by a twentieth of the movement, paused.
    pub fn step(&mut self) {
        self.playing = false;
        let duration = self.outcome.movement_time;
        self.time_ms = if self.time_ms >= duration {
            0.0
        } else {
            (self.time_ms + duration / 20.0).min(duration)
        };
        self.sync_controls();
        self.dirty = true;
    }

    /// Shows the movement at `fraction` of its duration, paused.
    pub fn scrub(&mut self, fraction: f64) {
        self.playing = false;
        self.time_ms = fraction.clamp(0.0, 1.0) * self.outcome.movement_time;
        self.sync_controls();
        self.dirty = true;
    }

    pub fn set_speed(&mut self, speed: f64) {
        self.speed = speed.clamp(0.25, 2.0);
    }

    /// The time shown (ms) and the movement's duration.
    pub fn time(&self) -> (f64, f64) {
        (self.time_ms, self.outcome.movement_time)
    }

    pub fn playing(&self) -> bool {
        self.playing
    }

    /// Whether a heavy plan is under way.
    pub fn pending(&self) -> bool {
        self.job.is_some()
    }

    /// How far a heavy plan has come, if one is under way.
    pub fn progress(&self) -> Option<(usize, usize)> {
        self.job.as_ref().map(|j| j.search.progress())
    }

    /// One frame: advance the playback, carry on any heavy plan, redraw if anything changed.
    fn frame(&mut self, now: f64) {
        if self.job.is_some() {
            self.work(now);
        }
        if self.learning.is_some() {
            self.learn(now);
        }
        if self.url_due && now - self.url_written >= URL_INTERVAL_MS {
            self.write_url();
            self.url_due = false;
            self.url_written = now;
        }
        if self.playing {
            let elapsed = self.last_tick.map_or(0.0, |last| now - last);
            self.time_ms += elapsed * self.speed;
            if self.time_ms >= self.outcome.movement_time {
                self.time_ms = self.outcome.movement_time;
                self.playing = false;
            }
            self.last_tick = Some(now);
            self.sync_playback();
            self.dirty = true;
        }
        if self.dirty {
            self.draw();
        }
    }

    /// The view of the world on the canvas now.
    pub fn view(&self) -> View {
        let size = [self.gpu.config.width, self.gpu.config.height];
        let (min, max) = Scene::workspace(&self.task.body);
        let fit = View::fit(min, max, size, MARGIN_CSS_PX * dom::pixel_ratio());
        match self.camera {
            None => fit,
            Some((centre, zoom)) => View::centered(size, centre, fit.scale * zoom),
        }
    }

    /// Zooms by `factor` about the canvas pixel `at`.
    pub fn zoom(&mut self, factor: f64, at: DVec2) {
        let view = self.view();
        let fit_scale = view.scale / self.camera.map_or(1.0, |(_, z)| z);
        let zoomed = view.zoomed(factor, at);
        let zoom = (zoomed.scale / fit_scale).clamp(0.25, 20.0);
        self.camera = Some((zoomed.centre(), zoom));
        self.dirty = true;
    }

    /// Starts dragging whatever is under the canvas pixel `px`, or panning.
    pub fn press(&mut self, px: DVec2) {
        let radius = interaction::PICK_RADIUS_PX * dom::pixel_ratio();
        self.dragging = Some(
            match interaction::pick(&self.task, &self.view(), px, radius) {
                Some(handle) => {
                    self.focus = handle;
                    self.sync_controls();
                    Dragging::Handle(handle)
                }
                None => Dragging::Pan { last_px: px },
            },
        );
    }

    /// Moves what is being dragged to the canvas pixel `px`.
    pub fn move_to(&mut self, px: DVec2) {
        match self.dragging {
            Some(Dragging::Handle(handle)) => {
                let world = self.view().to_world(px);
                let task = self.task.clone();
                self.change(|s| interaction::drag(s, &task, handle, world));
            }
            Some(Dragging::Pan { last_px }) => {
                let view = self.view();
                let zoom = self.camera.map_or(1.0, |(_, z)| z);
                let shift = view.to_world(last_px) - view.to_world(px);
                self.camera = Some((view.centre() + shift, zoom));
                self.dragging = Some(Dragging::Pan { last_px: px });
                self.dirty = true;
            }
            None => {}
        }
    }

    pub fn release(&mut self) {
        self.dragging = None;
        self.dirty = true;
    }

    /// The canvas gained or lost the keyboard focus.
    pub fn set_canvas_focused(&mut self, focused: bool) {
        self.canvas_focused = focused;
        self.dirty = true;
    }

    /// A key pressed while the canvas has the focus; whether it was used.
    pub fn key(&mut self, key: &str, big: bool) -> bool {
        if key == "Delete" || key == "Backspace" {
            if let Handle::Obstacle(i) | Handle::ObstacleSize(i) | Handle::ObstacleAngle(i) =
                self.focus
            {
                self.remove_obstacle(i);
                return true;
            }
            return false;
        }
        let Some(nudge) = interaction::Nudge::from_key(key) else {
            return false;
        };
        let (task, focus) = (self.task.clone(), self.focus);
        self.change(|s| interaction::nudge(s, &task, focus, nudge, big));
        true
    }

    /// Adds a circle or a rectangle and focuses it.
    pub fn add_obstacle(&mut self, rectangle: bool) {
        let mut next = self.scenario.clone();
        let index = interaction::add_obstacle(&mut next, rectangle);
        self.focus = Handle::Obstacle(index);
        self.replace(next);
    }

    pub fn remove_obstacle(&mut self, index: usize) {
        self.focus = Handle::Target;
        self.change(|s| {
            if index < s.obstacles.len() {
                s.obstacles.remove(index);
            }
        });
    }

    /// The obstacle the obstacle controls act on: the focused one, else the first.
    pub fn selected_obstacle(&self) -> Option<usize> {
        match self.focus {
            Handle::Obstacle(i) | Handle::ObstacleSize(i) | Handle::ObstacleAngle(i)
                if i < self.scenario.obstacles.len() =>
            {
                Some(i)
            }
            _ => (!self.scenario.obstacles.is_empty()).then_some(0),
        }
    }

    /// The result as `reach plan` prints it.
    pub fn report_json(&self) -> String {
        PlanReport::new(&self.task, &self.outcome).to_json()
    }

    /// The trajectory as CSV: time, posture, joint positions, contact point and speed.
    pub fn trajectory_csv(&self) -> String {
        let mut csv = String::from(
            "t_ms,hip,shoulder,elbow,shoulder_x,shoulder_y,elbow_x,elbow_y,fingertip_x,fingertip_y,contact_x,contact_y,contact_speed\n",
        );
        for s in &self.outcome.trajectory.samples {
            let [h, sh, e] = s.posture.0;
            let j = s.joints.0;
            csv.push_str(&format!(
                "{},{h},{sh},{e},{},{},{},{},{},{},{},{},{}\n",
                s.t_ms,
                j[1].x,
                j[1].y,
                j[2].x,
                j[2].y,
                j[3].x,
                j[3].y,
                s.contact.x,
                s.contact.y,
                s.contact_velocity.length()
            ));
        }
        csv
    }

    /// Redraws now and returns the canvas as a PNG data URL (drawn and read in one task, so
    /// that WebGL's drawing buffer is still there).
    pub fn snapshot(&mut self) -> Result<String, String> {
        self.draw();
        self.gpu
            .canvas
            .to_data_url_with_type("image/png")
            .map_err(|_| "the browser refused to save the canvas".to_owned())
    }

    /// Sizes the drawing buffer to the canvas's displayed size in physical pixels, then redraws;
    /// does nothing once a panic has stopped the page.
    fn fit_canvas(&mut self) {
        if super::panic::happened() {
            return;
        }
        let (width, height) = dom::physical_size(&self.gpu.canvas);
        self.gpu.resize(width, height);
        self.draw();
    }

    /// Draws now rather than at the next frame.
    pub fn redraw(&mut self) {
        self.draw();
    }

    fn draw(&mut self) {
        if super::panic::happened() {
            return;
        }
        self.dirty = false;
        let frame = match self.gpu.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(frame)
            | wgpu::CurrentSurfaceTexture::Suboptimal(frame) => frame,
            other => {
                self.page.show_error(&format!(
                    "the canvas gave no frame to draw into ({other:?})"
                ));
                return;
            }
        };
        let target = frame
            .texture
            .create_view(&wgpu::TextureViewDescriptor::default());
        let view = self.view();
        let scene = reach_scene::scene(&ReachInput {
            task: &self.task,
            outcome: &self.outcome,
            time_ms: self.time_ms,
            layers: self.layers,
            view: &view,
            weights: self.outcome.weights.as_deref(),
            focus: (self.canvas_focused || self.dragging.is_some()).then_some(self.focus),
        });
        self.renderer
            .draw(&self.gpu.device, &self.gpu.queue, &target, &scene, &view);
        if self.panel == Panel::ConfigurationSpace {
            self.draw_space(&target);
        }
        self.gpu.queue.present(frame);
        if let Some((speed, angles)) = &self.plots {
            speed.speed(&self.outcome.trajectory, self.time_ms);
            angles.angles(&self.outcome.trajectory, self.time_ms);
        }
        self.frames += 1;
        self.publish(&view);
    }

    /// The configuration-space panel's square in the canvas (pixels: x, y, width, height).
    pub fn space_rect(&self) -> [u32; 4] {
        let (w, h) = (self.gpu.config.width, self.gpu.config.height);
        let margin = (8.0 * dom::pixel_ratio()) as u32;
        let side = (f64::from(w.min(h)) * 0.45) as u32;
        [w.saturating_sub(side + margin), margin, side, side]
    }

    /// The hip angle the configuration-space map shows.
    pub fn space_hip_angle(&self) -> f64 {
        if self.space_follows {
            let sample = reach_scene::sample_at(&self.outcome.trajectory, self.time_ms);
            sample.map_or(self.task.start.0[0], |s| s.posture.0[0])
        } else {
            self.space_hip
        }
    }

    /// The configuration-space map and its overlay, in the panel's square (Fig. 8).
    fn draw_space(&mut self, target: &wgpu::TextureView) {
        let size = [self.gpu.config.width, self.gpu.config.height];
        let rect = self.space_rect();
        let slice = Slice {
            body: &self.task.body,
            contact: self.task.contact,
            hip_angle: self.space_hip_angle(),
            obstacles: &self.task.obstacles,
            limb_thickness: self.task.avoidance.limb_thickness,
        };
        self.space_map.draw(
            &self.gpu.device,
            &self.gpu.queue,
            target,
            size,
            rect,
            &slice,
        );
        let (view, stretch) = cspace::angle_view(&self.task.body, size, rect);
        let overlay = cspace::overlay(
            &self.task,
            &self.outcome,
            self.outcome.weights.as_deref(),
            stretch,
            1.0 / view.scale,
        );
        self.renderer.draw_over(
            &self.gpu.device,
            &self.gpu.queue,
            target,
            &overlay,
            &view,
            rect,
        );
    }

    /// Tells the status line, and tests, what is shown: the outcome, the backend, the frame
    /// count and the view's world-to-pixel map (as `data-` attributes of the canvas).
    fn publish(&self, view: &View) {
        match (&self.notice, self.progress()) {
            (_, Some((done, total))) => self.page.show_status(&format!(
                "{} · planning around the obstacle: via point {} of at most {total}…",
                self.gpu.backend,
                done + 1
            )),
            (Some(notice), None) => self.page.show_error(notice),
            (None, None) => self.page.show_status(&self.summary()),
        }
        let canvas = &self.gpu.canvas;
        let _ = canvas.set_attribute("data-backend", self.gpu.backend);
        let _ = canvas.set_attribute("data-frames", &self.frames.to_string());
        let _ = canvas.set_attribute("data-status", status_code(&self.outcome.status));
        let _ = canvas.set_attribute(
            "data-view",
            &format!(
                "{{\"scale\":{},\"originX\":{},\"originY\":{}}}",
                view.scale, view.origin_px.x, view.origin_px.y
            ),
        );
        let _ = canvas.set_attribute("data-time", &self.time_ms.to_string());
        let space = if self.panel == Panel::ConfigurationSpace {
            let [x, y, w, h] = self.space_rect();
            format!(
                "{{\"rect\":[{x},{y},{w},{h}],\"hip\":{}}}",
                self.space_hip_angle()
            )
        } else {
            "null".to_owned()
        };
        let _ = canvas.set_attribute("data-space", &space);
    }

    /// The status line: the outcome and its numbers, then the backend.
    fn summary(&self) -> String {
        let outcome = &self.outcome;
        let mut parts = Vec::new();
        match &outcome.status {
            ReachStatus::Reached => parts.push("reached".to_owned()),
            ReachStatus::NotWithinTolerance => parts.push("not within tolerance".to_owned()),
            ReachStatus::Insoluble(why) => parts.push(format!(
                "insoluble: {} (at the {} step)",
                why.explanation(),
                why.failed_step().replace('_', " ")
            )),
        }
        if let Some(plan) = &outcome.plan {
            let cycles = plan.cycles();
            parts.push(format!(
                "{cycles} cycle{}",
                if cycles == 1 { "" } else { "s" }
            ));
            parts.push(format!("spatial error {:.2} cm", plan.final_cycle().error));
            if let Some(shown) = self.overt_cycle() {
                parts.push(format!("showing cycle {shown} of {cycles}"));
            }
        }
        if let Some(avoidance) = &outcome.avoidance {
            if let Some(step) = avoidance.via_steps.first() {
                parts.push(format!("avoidance side {}", step.side.name()));
            }
            if let Some(step) = avoidance.via_steps.last() {
                parts.push(format!("delay {:.0} %", step.delay * 100.0));
                parts.push(format!("clearance {} cm", step.clearance));
            }
            if avoidance.stage == Some(Stage::Straight) {
                parts.push("straight move clears the obstacles".to_owned());
            }
        }
        parts.push(format!("movement {:.0} ms", outcome.movement_time));
        parts.push(self.gpu.backend.to_owned());
        parts.join(" · ")
    }

    /// In overt correction without obstacles, the cycle whose movement is under way (1-based):
    /// the movement is one motor plan per cycle, one after the other.
    fn overt_cycle(&self) -> Option<usize> {
        let overt = self.task.mode == Mode::Overt && self.outcome.avoidance.is_none();
        let plans = &self.outcome.plans;
        (overt && plans.len() > 1).then(|| {
            plans
                .iter()
                .take_while(|p| p.end_ms() < self.time_ms)
                .count()
                .min(plans.len() - 1)
                + 1
        })
    }

    fn write_url(&self) {
        let Some(window) = web_sys::window() else {
            return;
        };
        let json = js_sys::encode_uri_component(&scenario_for_url(&self.scenario));
        let hash = format!(
            "#s={}&l={}",
            String::from(json),
            encode_layers(&self.layers)
        );
        if let Ok(history) = window.history() {
            let search = window.location().search().unwrap_or_default();
            let _ = history.replace_state_with_url(
                &JsValue::NULL,
                "",
                Some(&format!("{search}{hash}")),
            );
        }
    }

    /// Shows the app's state in the controls again.
    pub fn sync_controls(&self) {
        if let Some(controls) = &self.controls {
            controls.sync(self);
        }
    }

    fn sync_playback(&self) {
        if let Some(controls) = &self.controls {
            controls.sync_playback(self);
        }
    }
}

fn status_code(status: &ReachStatus) -> &'static str {
    match status {
        ReachStatus::Reached => "reached",
        ReachStatus::NotWithinTolerance => "not_within_tolerance",
        ReachStatus::Insoluble(_) => "insoluble",
    }
}

/// Plans `scenario` at once.
fn plan_light(
    scenario: &Scenario,
    cache: &mut KnowledgeCache,
) -> Result<(Task, Outcome), InputError> {
    let task = scenario.to_task_cached(cache)?;
    let outcome = task.plan(true)?;
    Ok((task, outcome))
}

/// The scenario and layers in the URL's fragment (`#s=…&l=…`), or the defaults, with a notice
/// if the fragment could not be read.
fn from_url() -> (Scenario, Layers, Option<String>) {
    let hash = web_sys::window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default();
    let mut scenario = Scenario::default();
    let mut layers = Layers::FIRST;
    let mut notice = None;
    for part in hash
        .trim_start_matches('#')
        .split('&')
        .filter(|p| !p.is_empty())
    {
        let (key, value) = part.split_once('=').unwrap_or((part, ""));
        match key {
            "s" => {
                let text = js_sys::decode_uri_component(value)
                    .map(String::from)
                    .unwrap_or_default();
                match Scenario::from_json(&text) {
                    Ok(s) => scenario = s,
                    Err(e) => {
                        notice = Some(format!(
                            "the link's scenario could not be read ({e}); showing the default instead"
                        ))
                    }
                }
            }
            "l" => match decode_layers(value) {
                Some(l) => layers = l,
                None => {
                    notice = Some(
                        "the link's layers could not be read; showing the usual ones".to_owned(),
                    )
                }
            },
            _ => {}
        }
    }
    (scenario, layers, notice)
}

thread_local! {
    /// The running app, for the exported functions that tests and the benchmark page call.
    pub static APP: RefCell<Option<Rc<RefCell<App>>>> = const { RefCell::new(None) };
}

/// Calls `f` with the running app, if Reach has started.
pub fn with_app<R>(f: impl FnOnce(&mut App) -> R) -> Option<R> {
    APP.with(|slot| slot.borrow().as_ref().map(|app| f(&mut app.borrow_mut())))
}

/// Redraws `app` whenever its canvas changes size, for the life of the page.
fn observe_resizes(app: &Rc<RefCell<App>>) -> Result<(), String> {
    let handle = Rc::clone(app);
    let on_resize = Closure::<dyn FnMut()>::new(move || handle.borrow_mut().fit_canvas());
    let observer = web_sys::ResizeObserver::new(on_resize.as_ref().unchecked_ref())
        .map_err(|_| "this browser has no ResizeObserver")?;
    observer.observe(&app.borrow().gpu.canvas);
    on_resize.forget();
    Ok(())
}

/// What the browser calls on every animation frame.
type FrameCallback = Closure<dyn FnMut(f64)>;

/// Calls [`App::frame`] on every animation frame, for the life of the page.
fn start_loop(app: &Rc<RefCell<App>>) {
    let next: Rc<RefCell<Option<FrameCallback>>> = Rc::new(RefCell::new(None));
    let again = Rc::clone(&next);
    let app = Rc::clone(app);
    *next.borrow_mut() = Some(Closure::new(move |now: f64| {
        if super::panic::happened() {
            return;
        }
        if let Ok(mut a) = app.try_borrow_mut() {
            a.frame(now);
        }
        request_frame(again.borrow().as_ref().expect("the loop closure is set"));
    }));
    request_frame(next.borrow().as_ref().expect("the loop closure is set"));
}

fn request_frame(callback: &Closure<dyn FnMut(f64)>) {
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
