//! The page's whole state and everything that can happen to it, free of the DOM and the GPU so
//! that it is tested natively (after iced's `game_of_life`: an `enum Msg`, one `update`, work
//! in progress tagged with a version so that stale results are dropped).
//!
//! The scenario is the one source of truth, mirrored in the link. Only a change of the scenario
//! replans; selection, layers, camera and playback never do. Every plan goes through one
//! stepped [`PlanJob`]: a light one is over within the message that asked for it, a heavy one
//! (a long obstacle-avoidance search) goes on a frame's budget at a time, with progress, as do
//! the learning runs. The shell ([`super::shell`], wasm only) turns DOM events into [`Msg`]s,
//! carries out the [`Effect`]s and draws what [`State`] shows.

use glam::DVec2;

use super::figure::{self, Label, LabelKind, LegendEntry, PanelShown};
use super::gesture::{Gesture, Touches};
use super::interaction::{self, CONTROLS, Nudge};
use super::learning::{self, LearningJob, Run};
use super::link;
use super::presets::{Frame, Panel, Preset, presets};
use crate::model::avoidance::{Criterion, Stage};
use crate::model::check::{Check, CheckRun, Verdict};
use crate::model::job::{self, Job, PlanJob};
use crate::model::knowledge::{DEFAULT_COUNT, KnowledgeRun};
use crate::model::planning::Refine;
use crate::model::report::PlanReport;
use crate::model::scenario::{ContactSpec, KnowledgeCache, ObstacleSpec};
use crate::model::task::{Mode, Outcome, ReachStatus, Task};
use crate::model::{InputError, Scenario};
use crate::render::reach::{Handle, Layers, ReachInput, handles};
use crate::render::{Scene, View};

/// Free room around the work-space, in CSS pixels.
const MARGIN_CSS_PX: f64 = 12.0;

/// Free room around a framed panel's content, in CSS pixels: the labels beside the target and
/// the via points, up to 30 pixels up and to the right of them, stay in the panel. A small
/// panel (a phone's) gives up to an eighth of its smaller side and no less than
/// [`FRAMED_MIN_MARGIN_CSS_PX`], so that the margin does not take most of it.
const FRAMED_MARGIN_CSS_PX: f64 = 40.0;
const FRAMED_MIN_MARGIN_CSS_PX: f64 = 24.0;

/// Time a frame, or a message, may spend on stepped work (ms): with the drawing, a frame stays
/// a small part of the 100 ms a task may take even when a busy machine runs it several times
/// slower.
pub const FRAME_BUDGET_MS: f64 = 8.0;
/// The link is rewritten at most this often (ms): each rewrite costs the browser a millisecond
/// or two, and browsers throttle pages that rewrite it on every frame.
const URL_INTERVAL_MS: f64 = 250.0;
/// The most stored postures the page plans. Planning is stepped (a blend of them all is one
/// step), but drawing a new knowledge base's postures is one main-thread task, linear in this
/// number; past it that task would hold the page up for too long. `reach plan` takes up to
/// 1,000,000.
pub const PAGE_MAX_POSTURES: usize = 100_000;
/// Up to this many stored postures × obstacles a plan is begun and stepped within the message
/// that asks for it, so that a drag is answered at once; heavier ones wait for the next frame.
const LIGHT_POSTURE_OBSTACLES: usize = 20_000;
/// Up to this many stored postures a new random knowledge base is drawn within the message;
/// a larger one is drawn between frames, a step at a time, before its plan begins.
const LIGHT_KNOWLEDGE: usize = 5_000;
/// Among obstacles, the most stored postures × obstacles the page plans, so that the search
/// (its collision tests of every stored posture, stepped) ends within seconds.
pub const PAGE_MAX_POSTURE_OBSTACLES: usize = 200_000;

/// Something that happened in the page.
#[derive(Clone, Debug, PartialEq)]
pub enum Msg {
    /// The canvas's size in physical pixels and the device pixel ratio.
    Resize {
        size: [u32; 2],
        pixel_ratio: f64,
    },
    /// A pointer went down, moved (with a button held) or came up, at a canvas pixel.
    PointerDown(DVec2),
    PointerMove(DVec2),
    PointerUp,
    /// The wheel: zoom by `factor` about the canvas pixel `at`.
    Wheel {
        factor: f64,
        at: DVec2,
    },
    /// A finger touched, moved on or left the canvas (pointer id, canvas pixel): see
    /// [`Touches`] for what one and two fingers do.
    TouchDown {
        id: i32,
        at: DVec2,
    },
    TouchMove {
        id: i32,
        at: DVec2,
    },
    TouchUp(i32),
    /// The canvas gained or lost the keyboard focus.
    CanvasFocus(bool),
    /// A key pressed while the canvas has the focus.
    Key {
        key: String,
        shift: bool,
    },
    /// `CONTROLS[control]` moved to `position`.
    Control {
        control: usize,
        position: f64,
    },
    /// A choice among named values.
    Choice {
        choice: Choice,
        value: String,
    },
    /// An obstacle slider of the selected obstacle.
    ObstacleSlider {
        slider: ObstacleSlider,
        value: f64,
    },
    /// The obstacle list's choice.
    SelectObstacle(usize),
    /// The object the keys move (a value of [`handle_id`]).
    Focus(String),
    AddObstacle {
        rectangle: bool,
    },
    RemoveObstacle,
    NewKnowledge,
    /// Layer `LAYERS[index]` switched on or off.
    Layer {
        index: usize,
        on: bool,
    },
    /// Figure preset `index`, its scenario `variant`.
    Preset {
        index: usize,
        variant: usize,
    },
    /// The tour's Previous (-1) or Next (+1).
    PresetStep(isize),
    /// Another scenario of the open preset.
    PresetVariant(usize),
    /// Opens `panel`, or closes it if it is open.
    TogglePanel(Panel),
    SpaceHip(f64),
    SpaceFollows(bool),
    TogglePlay,
    Step,
    Replay,
    /// Shows the movement at this fraction of its duration.
    Scrub(f64),
    Speed(f64),
    /// An animation frame at `now` (ms): playback, stepped work, the link.
    Tick {
        now: f64,
    },
    /// A scenario file's text (or `None` when it could not be read).
    Import(Option<String>),
    /// The target moved to (x, y) cm, as a drag does (the benchmark and tests).
    SetTarget([f64; 2]),
    Reset,
    Export(Export),
    SavePng,
    /// Save the figure for print: its panels, labels and caption at A4 width and 300 dpi.
    SaveFigure,
    /// Starts a learning run with its fields' values.
    RunLearning {
        run: Run,
        values: [f64; 3],
    },
    CancelLearning,
    /// Run the ground-truth check on the scenario shown.
    RunCheck,
    /// The shell could not carry out an effect.
    Failed(String),
}

/// The page's choices among named values (the select elements).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Choice {
    Mode,
    /// `params.refine`: `instance_generation` or `none`.
    Refine,
    Contact,
    DelayMode,
    Criterion,
    ObstacleShape,
}

/// The selected obstacle's sliders.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ObstacleSlider {
    /// A circle's radius or a rectangle's width.
    Size,
    Height,
    Angle,
}

impl ObstacleSlider {
    /// The three, in the order the page shows them.
    pub const ALL: [Self; 3] = [Self::Size, Self::Height, Self::Angle];

    /// The element id, the label and the range (min, max, step: cm, or degrees for the angle).
    pub fn control(self) -> (&'static str, &'static str, [f64; 3]) {
        match self {
            Self::Size => ("obstacle-size", "radius", [1.0, 80.0, 0.5]),
            Self::Height => ("obstacle-height", "height", [1.0, 200.0, 0.5]),
            Self::Angle => ("obstacle-angle", "angle", [-180.0, 180.0, 1.0]),
        }
    }
}

/// A file to export.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Export {
    Scenario,
    Result,
    Trajectory,
}

/// What the shell must do for the state.
#[derive(Clone, Debug, PartialEq)]
pub enum Effect {
    /// Offer `contents` as a file to download.
    Download {
        name: &'static str,
        mime: &'static str,
        contents: String,
    },
    /// Draw now and offer the canvas as `reach.png`.
    SavePng,
    /// Draw the figure at print size ([`print`](super::print)) and offer it, with its labels
    /// and caption band, as `name`.
    SaveFigure { name: String },
    /// Replace the address's fragment.
    WriteUrl(String),
    /// Give the canvas the keyboard focus.
    FocusCanvas,
    /// Move the keyboard focus to the element with this id (into a panel that opened, back to
    /// the button that closed it).
    Focus(&'static str),
}

/// How the pointer is moving things.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Dragging {
    Handle(Handle),
    Pan { last_px: DVec2 },
}

/// Stepped work and the version of the state it was begun for.
struct Running<J> {
    job: J,
    version: u64,
}

/// The movement shown.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Playback {
    pub time_ms: f64,
    pub playing: bool,
    pub speed: f64,
    last_tick: Option<f64>,
}

/// The page's state.
pub struct State {
    scenario: Scenario,
    cache: KnowledgeCache,
    task: Task,
    outcome: Outcome,
    layers: Layers,
    /// The camera, or `None` to fit the work-space.
    camera: Option<(DVec2, f64)>,
    size: [u32; 2],
    pixel_ratio: f64,
    playback: Playback,
    focus: Handle,
    canvas_focused: bool,
    dragging: Option<Dragging>,
    touches: Touches,
    /// The figure preset open, and which of its panels the controls edit (the live panel).
    preset: Option<(usize, usize)>,
    /// The open figure's panels other than the live one, planned when it opened (`None` at
    /// the live panel's place, which is `task` and `outcome`).
    figure_panels: Vec<Option<(Task, Outcome)>>,
    /// The world box each panel of the open figure is framed on, planned when it opened (so
    /// that editing the live panel never moves its view), or empty to fit the work-space.
    frames: Vec<(DVec2, DVec2)>,
    panel: Panel,
    /// The configuration-space panel's hip angle, and whether it follows the movement instead.
    space_hip: f64,
    space_follows: bool,
    /// Bumped by every scenario change: a plan or check begun for an older version is dropped.
    /// (A learning run takes the target when it starts and needs nothing more of the scenario,
    /// so it goes on, and is shown, whatever changes.)
    version: u64,
    /// The plan under way and the scenario it is for.
    plan: Option<Running<(PlanJob, Scenario)>>,
    /// The knowledge base being drawn, between frames, for the scenario to plan next.
    building: Option<Running<(KnowledgeRun, Scenario)>>,
    learning: Option<LearningJob>,
    /// The ground-truth check under way on the task shown, and the last one's result with its
    /// verdict on the outcome (docs/model.md §7).
    check: Option<Running<CheckRun>>,
    /// Whether the check of an insoluble verdict just shown begins at the next frame (the
    /// frame that shows a new plan does no other stepped work).
    check_due: bool,
    checked: Option<(Check, Verdict)>,
    learning_shown: learning::Shown,
    /// An error to keep showing in the status line until the next successful change.
    notice: Option<String>,
    /// Whether the link lags behind the scenario or layers, when it was last written, and
    /// whether the last one was too long to write.
    url_due: bool,
    url_written: f64,
    link_too_long: bool,
    /// The scenario the address holds: a committed plan of the same scenario does not rewrite
    /// it (a link opens without being rewritten, so never longer).
    in_link: Option<Scenario>,
    /// The link's scenario, read at start-up, to plan at the first frame.
    linked: Option<Scenario>,
    backend: &'static str,
    clock: fn() -> f64,
    changed: Change,
}

/// What changed since the page last showed the state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
pub enum Change {
    /// Nothing: the page shows the state as it is.
    #[default]
    Nothing,
    /// Only how far the work under way (the plan, the check, a learning run) has come: the
    /// status line and the panels' text change, the picture does not. Redrawing it would cost
    /// a frame its drawing for nothing (and, where the browser composites the canvas in
    /// software, a read-back of its pixels: the longest part of such a frame).
    Progress,
    /// Anything, the picture included.
    All,
}

impl State {
    /// The page opened at the link fragment `hash`, drawing with `backend`, timing stepped work
    /// with `clock` (ms). The link's scenario is planned like any change, so a heavy one goes
    /// on between frames; one that cannot be read or is refused leaves the default, with a
    /// notice saying why.
    pub fn open(hash: &str, backend: &'static str, clock: fn() -> f64) -> Self {
        let scenario = Scenario::default();
        let mut cache = KnowledgeCache::default();
        let task = scenario
            .to_task_cached(&mut cache)
            .expect("the default scenario is valid");
        let outcome = task.plan(true).expect("the default scenario plans");
        let fragment = link::read(hash);
        let mut state = Self {
            playback: Playback {
                time_ms: outcome.movement_time,
                playing: true,
                speed: 1.0,
                last_tick: None,
            },
            scenario,
            cache,
            task,
            outcome,
            layers: fragment.layers.unwrap_or(Layers::FIRST),
            camera: None,
            size: [1, 1],
            pixel_ratio: 1.0,
            focus: Handle::Target,
            canvas_focused: false,
            dragging: None,
            touches: Touches::default(),
            preset: None,
            figure_panels: Vec::new(),
            frames: Vec::new(),
            panel: Panel::None,
            space_hip: 90.0,
            space_follows: true,
            version: 0,
            plan: None,
            building: None,
            check_due: false,
            learning: None,
            check: None,
            checked: None,
            learning_shown: learning::Shown::default(),
            notice: fragment.problem,
            url_due: fragment.scenario.is_none(),
            url_written: f64::NEG_INFINITY,
            link_too_long: false,
            in_link: None,
            linked: None,
            backend,
            clock,
            changed: Change::All,
        };
        if let Some(text) = fragment.scenario {
            state.open_link(&text);
        }
        state.playback.playing = true;
        state.playback.time_ms = 0.0;
        state
    }

    /// Reads the link's scenario and checks the page's limits at once (so a notice shows from
    /// the first frame); its planning waits for the first frame, so that start-up is quick.
    fn open_link(&mut self, text: &str) {
        let read = Scenario::from_json(text)
            .map_err(|e| format!("could not be read ({e})"))
            .and_then(|s| {
                check_page_limits(&s)
                    .map(|()| s)
                    .map_err(|e| format!("was refused ({e})"))
            });
        match read {
            Ok(scenario) => self.linked = Some(scenario),
            Err(problem) => self.refuse_link(&problem),
        }
    }

    fn refuse_link(&mut self, problem: &str) {
        self.notice = Some(format!(
            "the link's scenario {problem}; showing the default instead"
        ));
        self.in_link = None;
        self.url_due = true;
    }

    /// Plans the link's scenario, read by [`State::open`], and plays its movement.
    fn plan_link(&mut self, scenario: Scenario) {
        self.in_link = Some(scenario.clone());
        match self.replace(scenario) {
            Ok(()) => self.play_from_start(),
            Err(e) => self.refuse_link(&format!("was refused ({e})")),
        }
    }

    /// Carries out `msg`; what the shell must do for it.
    pub fn update(&mut self, msg: Msg) -> Vec<Effect> {
        let mut effects = Vec::new();
        match msg {
            Msg::Resize { size, pixel_ratio } => {
                self.size = size.map(|s| s.max(1));
                self.pixel_ratio = pixel_ratio;
            }
            Msg::PointerDown(px) => {
                self.press(px);
                effects.push(Effect::FocusCanvas);
            }
            Msg::PointerMove(px) => self.move_to(px),
            Msg::PointerUp => self.dragging = None,
            Msg::Wheel { factor, at } => self.zoom(factor, at),
            Msg::TouchDown { id, at } => {
                let gesture = self.touches.down(id, at);
                effects.extend(self.gesture(gesture));
            }
            Msg::TouchMove { id, at } => {
                let gesture = self.touches.moved(id, at);
                effects.extend(self.gesture(gesture));
            }
            Msg::TouchUp(id) => {
                if self.touches.up(id) == 0 {
                    self.dragging = None;
                }
            }
            Msg::CanvasFocus(focused) => self.canvas_focused = focused,
            Msg::Key { key, shift } => self.key(&key, shift),
            Msg::Control { control, position } => self.control(control, position),
            Msg::Choice { choice, value } => self.choose(choice, &value),
            Msg::ObstacleSlider { slider, value } => self.obstacle_slider(slider, value),
            Msg::SelectObstacle(i) if i < self.scenario.obstacles.len() => {
                self.focus = Handle::Obstacle(i);
            }
            Msg::SelectObstacle(_) => {}
            Msg::Focus(id) => {
                if let Some(h) = handles(&self.task)
                    .into_iter()
                    .map(|(h, _)| h)
                    .find(|h| handle_id(*h) == id)
                {
                    self.focus = h;
                }
            }
            Msg::AddObstacle { rectangle } => {
                let mut next = self.scenario.clone();
                let index = interaction::add_obstacle(&mut next, rectangle);
                if self.change_to(next) {
                    self.focus = Handle::Obstacle(index);
                }
            }
            Msg::RemoveObstacle => {
                if let Some(i) = self.selected_obstacle() {
                    self.remove_obstacle(i);
                }
            }
            Msg::NewKnowledge => {
                self.change(|s| s.knowledge.seed = Some(s.knowledge.seed.unwrap_or(1) + 1));
            }
            Msg::Layer { index, on } => {
                if let Some(layer) = crate::render::layer::LAYERS.get(index) {
                    (layer.set)(&mut self.layers, on);
                    self.url_due = true;
                }
            }
            Msg::Preset { index, variant } => self.open_preset(index, variant),
            Msg::PresetStep(step) => {
                let count = presets().len() as isize;
                let at = self
                    .preset
                    .map_or(if step > 0 { -1 } else { count }, |(i, _)| i as isize);
                self.open_preset((at + step).rem_euclid(count) as usize, 0);
            }
            Msg::PresetVariant(k) => {
                if let Some((i, _)) = self.preset {
                    self.open_preset(i, k);
                }
            }
            Msg::TogglePanel(panel) => {
                let closing = self.panel == panel;
                self.panel = if closing { Panel::None } else { panel };
                effects.push(Effect::Focus(panel_focus(panel, closing)));
            }
            Msg::SpaceHip(hip) if hip.is_finite() => {
                self.space_hip = hip;
                self.space_follows = false;
            }
            Msg::SpaceHip(_) => {}
            Msg::SpaceFollows(follows) => self.space_follows = follows,
            Msg::TogglePlay => self.toggle_play(),
            Msg::Step => self.step(),
            Msg::Replay => self.play_from_start(),
            Msg::Scrub(fraction) => {
                self.playback.playing = false;
                let fraction = if fraction.is_finite() { fraction } else { 0.0 };
                self.playback.time_ms = fraction.clamp(0.0, 1.0) * self.duration();
            }
            Msg::Speed(speed) if speed.is_finite() => self.playback.speed = speed.clamp(0.25, 2.0),
            Msg::Speed(_) => {}
            Msg::Tick { now } => return self.tick(now),
            Msg::Import(Some(text)) => self.import(&text),
            Msg::Import(None) => self.import(""),
            Msg::SetTarget(target) => {
                self.change(|s| s.target = target);
            }
            Msg::Reset => self.reset(),
            Msg::Export(export) => effects.push(self.export(export)),
            Msg::SavePng => effects.push(Effect::SavePng),
            Msg::SaveFigure => effects.push(Effect::SaveFigure {
                name: match self.preset {
                    Some((i, _)) => format!("reach-fig-{:02}.png", presets()[i].figure),
                    None => "reach-figure.png".to_owned(),
                },
            }),
            Msg::RunLearning { run, values } => {
                self.start_learning(run, values, DVec2::from_array(self.scenario.target));
            }
            Msg::CancelLearning => self.cancel_learning(),
            Msg::RunCheck => self.start_check(),
            Msg::Failed(problem) => self.notice = Some(problem),
        }
        self.changed = Change::All;
        effects
    }

    /// Applies `edit` to a copy of the scenario and plans it; if the result is invalid, says so
    /// in the status line and keeps everything as it was. Whether it was accepted.
    fn change(&mut self, edit: impl FnOnce(&mut Scenario)) -> bool {
        let mut next = self.scenario.clone();
        edit(&mut next);
        self.change_to(next)
    }

    fn change_to(&mut self, next: Scenario) -> bool {
        match self.replace(next) {
            Ok(()) => true,
            Err(e) => {
                self.refuse(&e.to_string());
                false
            }
        }
    }

    /// Makes `next` the scenario: plans it through a [`PlanJob`], at once if it is light and
    /// over within a frame's budget, else between frames (the scenario shown stays until then).
    fn replace(&mut self, next: Scenario) -> Result<(), InputError> {
        check_page_limits(&next)?;
        if let Some(run) = self.cache.stepped_build(&next, LIGHT_KNOWLEDGE)? {
            self.version += 1;
            self.plan = None;
            self.building = Some(Running {
                job: (run, next),
                version: self.version,
            });
            return Ok(());
        }
        let task = next.to_task_cached(&mut self.cache)?;
        let light = posture_count(&next).1 * next.obstacles.len().max(1) <= LIGHT_POSTURE_OBSTACLES;
        let job = PlanJob::begin(task, true)?;
        self.version += 1;
        self.plan = Some(Running {
            job: (job, next),
            version: self.version,
        });
        if light {
            self.work_on_plan(self.frame_end());
        }
        Ok(())
    }

    /// Carries the knowledge base being drawn on until `until` (at least a step); once it is
    /// drawn, keeps it and plans the scenario it is for.
    fn work_on_building(&mut self, until: f64) {
        let Some(running) = self.building.as_mut() else {
            return;
        };
        if !run_until(&mut running.job.0, self.clock, until) {
            return;
        }
        let Some(Running {
            job: (run, next),
            version,
        }) = self.building.take()
        else {
            return;
        };
        if version != self.version {
            return;
        }
        self.cache.keep(&next, run.finish());
        let linked = self.in_link.as_ref() == Some(&next);
        if let Err(e) = self.replace(next) {
            if linked {
                self.refuse_link(&format!("was refused ({e})"));
            } else {
                self.refuse(&e.to_string());
            }
        }
    }

    /// When a frame's budget for stepped work, begun now, ends (on the state's clock).
    fn frame_end(&self) -> f64 {
        (self.clock)() + FRAME_BUDGET_MS
    }

    /// Carries the plan under way on until `until` (at least a step); commits it when it is
    /// over.
    fn work_on_plan(&mut self, until: f64) {
        let Some(running) = self.plan.as_mut() else {
            return;
        };
        if !run_until(&mut running.job.0, self.clock, until) {
            return;
        }
        let Some(Running { job, version }) = self.plan.take() else {
            return;
        };
        if version != self.version {
            return;
        }
        let (plan, scenario) = job;
        let (task, outcome) = plan.finish();
        self.notice = None;
        self.scenario = scenario;
        self.task = task;
        self.outcome = outcome;
        self.playback.playing = false;
        self.playback.time_ms = self.duration();
        self.url_due |= self.in_link.as_ref() != Some(&self.scenario);
        if self.selected_obstacle().is_none() && !matches!(self.focus, Handle::Target) {
            self.focus = Handle::Target;
        }
        self.checked = None;
        self.check = None;
        self.check_due = matches!(self.outcome.status, ReachStatus::Insoluble(_));
    }

    /// Begins the ground-truth check of the task shown, to go on between frames.
    fn start_check(&mut self) {
        match CheckRun::begin(&self.task) {
            Ok(job) => {
                self.checked = None;
                self.check = Some(Running {
                    job,
                    version: self.version,
                });
            }
            Err(e) => self.notice = Some(format!("the check could not run: {e}")),
        }
    }

    /// Carries the check on for a frame's budget; keeps its result and verdict when it is over,
    /// unless the scenario changed since it began.
    fn work_on_check(&mut self, until: f64) {
        let Some(running) = self.check.as_mut() else {
            return;
        };
        if running.version != self.version {
            self.check = None;
            return;
        }
        if !run_until(&mut running.job, self.clock, until) {
            return;
        }
        if let Some(Running { job, .. }) = self.check.take() {
            let check = job.finish();
            let verdict = Verdict::new(&self.outcome.status, &check);
            self.checked = Some((check, verdict));
        }
    }

    fn refuse(&mut self, problem: &str) {
        self.notice = Some(format!(
            "Not applied: {problem}. The previous scenario is kept."
        ));
    }

    fn import(&mut self, json: &str) {
        match Scenario::from_json(json) {
            Ok(scenario) => {
                self.change_to(scenario);
            }
            Err(e) => self.refuse(&format!("the file is not a scenario ({e})")),
        }
    }

    /// Back to the default scenario, layers and view.
    fn reset(&mut self) {
        self.layers = Layers::FIRST;
        self.camera = None;
        self.focus = Handle::Target;
        self.preset = None;
        self.figure_panels.clear();
        self.frames.clear();
        self.panel = Panel::None;
        self.url_due = true;
        self.change_to(Scenario::default());
    }

    /// Opens figure preset `index` with its panel `variant` live: that panel's scenario, the
    /// other panels planned beside it, the layers and the tool panel of that figure, and its
    /// caption; the movement plays from its start.
    fn open_preset(&mut self, index: usize, variant: usize) {
        let Some(preset) = presets().get(index) else {
            return;
        };
        let Some(live) = preset.panels.get(variant) else {
            return;
        };
        let scenario =
            Scenario::from_json(live.scenario).expect("the presets' scenarios are tested");
        self.start_figure_run(preset, DVec2::from_array(scenario.target));
        self.figure_panels = preset
            .panels
            .iter()
            .enumerate()
            .map(|(k, p)| (k != variant).then(|| plan_panel(p.scenario, &mut self.cache)))
            .collect();
        self.frames = match preset.view {
            Frame::WorkSpace => Vec::new(),
            Frame::Obstacle => self.panel_frames(preset, variant, figure::obstacle_frame),
            Frame::ViaPoints => self.panel_frames(preset, variant, figure::via_frame),
            Frame::Content => self.content_frames(preset, variant, annotated(preset)),
            Frame::Figure => {
                let layers = Layers {
                    knowledge: false,
                    ..annotated(preset)
                };
                self.content_frames(preset, variant, layers)
            }
        };
        self.preset = Some((index, variant));
        self.layers = annotated(preset);
        self.camera = None;
        self.focus = Handle::Target;
        self.panel = preset.panel;
        self.url_due = true;
        self.change_to(scenario);
        self.play_from_start();
    }

    /// Opening a figure ends the learning run under way (a run belongs to its figure) and
    /// begins the figure's own, if it has one (Fig. 5's and Fig. 6's, with their fields' first
    /// values, Fig. 6 at the figure's `target`), stepped between frames like any run, so that
    /// its charts fill as the figure opens; the run button runs it again.
    fn start_figure_run(&mut self, preset: &Preset, target: DVec2) {
        self.cancel_learning();
        if let Some(run) = Run::of_figure(preset.figure) {
            self.start_learning(run, run.first_values(), target);
        }
    }

    /// Each panel of `preset` framed on its own by `frame` (on its obstacle: Fig. 11, 13, 14,
    /// 17; on its via points: Fig. 15), the live one `variant` planned here for it, the others
    /// as planned beside it.
    fn panel_frames(
        &mut self,
        preset: &Preset,
        variant: usize,
        frame: fn(&Task, &Outcome) -> (DVec2, DVec2),
    ) -> Vec<(DVec2, DVec2)> {
        let live = plan_panel(preset.panels[variant].scenario, &mut self.cache);
        self.figure_panels
            .iter()
            .map(|planned| {
                let (task, outcome) = planned.as_ref().unwrap_or(&live);
                frame(task, outcome)
            })
            .collect()
    }

    /// The frame of every panel of `preset`: one box around what all of them draw with `layers`
    /// (the live one `variant` planned here for it, the others as planned beside it), so that
    /// the panels compare at one scale.
    fn content_frames(
        &mut self,
        preset: &Preset,
        variant: usize,
        layers: Layers,
    ) -> Vec<(DVec2, DVec2)> {
        let live = plan_panel(preset.panels[variant].scenario, &mut self.cache);
        let boxes = self.figure_panels.iter().map(|planned| {
            let (task, outcome) = planned.as_ref().unwrap_or(&live);
            figure::content_frame(task, outcome, &layers)
        });
        let union = boxes.reduce(|(a, b), (c, d)| (a.min(c), b.max(d)));
        union.map_or(Vec::new(), |frame| vec![frame; self.figure_panels.len()])
    }

    fn remove_obstacle(&mut self, index: usize) {
        if self.change(|s| {
            if index < s.obstacles.len() {
                s.obstacles.remove(index);
            }
        }) {
            self.focus = Handle::Target;
        }
    }

    /// A numeric control moved: a slider's position, or a number typed into a field (refused
    /// with a message naming the control when out of range).
    fn control(&mut self, index: usize, position: f64) {
        let Some(control) = CONTROLS.get(index) else {
            return;
        };
        match control.from_position(position) {
            Ok(value) => {
                self.change(|s| control.set(s, value));
            }
            Err(problem) => self.refuse(&problem),
        }
    }

    fn choose(&mut self, choice: Choice, value: &str) {
        match choice {
            Choice::Mode => self.change(|s| {
                s.params.mode = if value == "overt" {
                    Mode::Overt
                } else {
                    Mode::Covert
                }
            }),
            Choice::Refine => self.change(|s| {
                s.params.refine = if value == Refine::None.name() {
                    Refine::None
                } else {
                    Refine::InstanceGeneration
                }
            }),
            Choice::Contact => self.change(|s| s.contact = contact_named(value, &s.contact)),
            Choice::DelayMode => self.change(|s| {
                s.avoidance.delay = (value == "fixed").then(|| s.avoidance.delay.unwrap_or(0.1))
            }),
            Choice::Criterion => self.change(|s| {
                s.avoidance.partition_by = match value {
                    "spatial_error" => Criterion::SpatialError,
                    "travel_cost" => Criterion::TravelCost,
                    _ => Criterion::TotalCost,
                }
            }),
            Choice::ObstacleShape => match self.selected_obstacle() {
                Some(i) => self.change(|s| interaction::reshape(s, i, value == "rect")),
                None => false,
            },
        };
    }

    fn obstacle_slider(&mut self, slider: ObstacleSlider, value: f64) {
        let (true, Some(i)) = (value.is_finite(), self.selected_obstacle()) else {
            return;
        };
        self.change(|s| match (&mut s.obstacles[i], slider) {
            (ObstacleSpec::Circle(c), ObstacleSlider::Size) => c.radius = value,
            (ObstacleSpec::Rect(r), ObstacleSlider::Size) => r.size[0] = value,
            (ObstacleSpec::Rect(r), ObstacleSlider::Height) => r.size[1] = value,
            (ObstacleSpec::Rect(r), ObstacleSlider::Angle) => r.angle = value,
            (ObstacleSpec::Circle(_), _) => {}
        });
    }

    /// Starts dragging whatever is under the canvas pixel `px`, or panning.
    fn press(&mut self, px: DVec2) {
        let px = self.in_live_panel(px);
        let radius = interaction::PICK_RADIUS_PX * self.pixel_ratio;
        self.dragging = Some(
            match interaction::pick(&self.task, &self.view(), px, radius) {
                Some(handle) => {
                    self.focus = handle;
                    Dragging::Handle(handle)
                }
                None => Dragging::Pan { last_px: px },
            },
        );
    }

    /// Moves what is being dragged to the canvas pixel `px`.
    fn move_to(&mut self, px: DVec2) {
        let px = self.in_live_panel(px);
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
            }
            None => {}
        }
    }

    /// Carries out a touch gesture: one finger as the mouse, two to pinch and pan.
    fn gesture(&mut self, gesture: Gesture) -> Option<Effect> {
        match gesture {
            Gesture::Press(at) => {
                self.press(at);
                return Some(Effect::FocusCanvas);
            }
            Gesture::Drag(at) => self.move_to(at),
            Gesture::Cancel => self.dragging = None,
            Gesture::Pinch { factor, from, at } => {
                let view = self.view();
                let zoom = self.camera.map_or(1.0, |(_, z)| z);
                let shift = view.to_world(from) - view.to_world(at);
                self.camera = Some((view.centre() + shift, zoom));
                self.zoom(factor, at);
            }
            Gesture::None => {}
        }
        None
    }

    /// Zooms by `factor` about the canvas pixel `at`.
    fn zoom(&mut self, factor: f64, at: DVec2) {
        if !(factor.is_finite() && factor > 0.0) {
            return;
        }
        let view = self.view();
        let fit_scale = view.scale / self.camera.map_or(1.0, |(_, z)| z);
        let zoomed = view.zoomed(factor, self.in_live_panel(at));
        let zoom = (zoomed.scale / fit_scale).clamp(0.25, 20.0);
        self.camera = Some((zoomed.centre(), zoom));
    }

    /// A key pressed while the canvas has the focus.
    fn key(&mut self, key: &str, big: bool) {
        if key == "Delete" || key == "Backspace" {
            if let Handle::Obstacle(i) | Handle::ObstacleSize(i) | Handle::ObstacleAngle(i) =
                self.focus
            {
                self.remove_obstacle(i);
            }
            return;
        }
        let Some(nudge) = Nudge::from_key(key) else {
            return;
        };
        let (task, focus) = (self.task.clone(), self.focus);
        self.change(|s| interaction::nudge(s, &task, focus, nudge, big));
    }

    /// Whether the canvas uses `key` (so that the page must not scroll or leave for it).
    pub fn uses_key(&self, key: &str) -> bool {
        let deletes = key == "Delete" || key == "Backspace";
        let obstacle = matches!(
            self.focus,
            Handle::Obstacle(_) | Handle::ObstacleSize(_) | Handle::ObstacleAngle(_)
        );
        Nudge::from_key(key).is_some() || (deletes && obstacle)
    }

    /// Starts or pauses the movement; starting at the end replays it.
    fn toggle_play(&mut self) {
        let duration = self.duration();
        let p = &mut self.playback;
        if !p.playing && p.time_ms >= duration {
            p.time_ms = 0.0;
        }
        p.playing = !p.playing;
        p.last_tick = None;
    }

    /// How long the playback runs (ms): the longest movement of the panels shown, so that
    /// every panel of a figure plays its movement to the end (the live panel's alone when no
    /// figure is open).
    pub fn duration(&self) -> f64 {
        self.figure_panels
            .iter()
            .flatten()
            .map(|(_, outcome)| outcome.movement_time)
            .fold(self.outcome.movement_time, f64::max)
    }

    fn play_from_start(&mut self) {
        self.playback.time_ms = 0.0;
        self.playback.playing = true;
        self.playback.last_tick = None;
    }

    /// Moves on by a twentieth of the movement, paused.
    fn step(&mut self) {
        let duration = self.duration();
        let p = &mut self.playback;
        p.playing = false;
        p.time_ms = if p.time_ms >= duration {
            0.0
        } else {
            (p.time_ms + duration / 20.0).min(duration)
        };
    }

    /// One animation frame: stepped work, the link, the playback.
    fn tick(&mut self, now: f64) -> Vec<Effect> {
        let mut effects = Vec::new();
        // The plan, the learning run and the check (its start included) share one frame's
        // budget; a frame that shows a new plan (its whole page to update) does no more.
        let until = self.frame_end();
        if let Some(scenario) = self.linked.take() {
            self.plan_link(scenario);
            self.note(Change::All);
        }
        if std::mem::take(&mut self.check_due) && self.plan.is_none() && self.building.is_none() {
            self.start_check();
        }
        let mut committed = false;
        if self.building.is_some() {
            self.work_on_building(until);
            self.note_work(self.building.is_none() && self.plan.is_none());
        }
        if self.plan.is_some() {
            self.work_on_plan(until);
            committed = self.plan.is_none();
            self.note_work(committed);
        }
        if self.learning.is_some() && !committed {
            self.work_on_learning(until);
            self.note_work(self.learning.is_none());
        }
        if self.check.is_some() && !committed {
            self.work_on_check(until);
            self.note_work(self.check.is_none());
        }
        if self.url_due && now - self.url_written >= URL_INTERVAL_MS {
            let hash = link::write(&self.scenario, &self.layers);
            self.link_too_long = hash.is_none();
            self.in_link = hash.is_some().then(|| self.scenario.clone());
            effects.extend(hash.map(Effect::WriteUrl));
            self.url_due = false;
            self.url_written = now;
        }
        let duration = self.duration();
        let p = &mut self.playback;
        if p.playing {
            let elapsed = p.last_tick.map_or(0.0, |last| now - last);
            p.time_ms += elapsed * p.speed;
            if p.time_ms >= duration {
                p.time_ms = duration;
                p.playing = false;
            }
            p.last_tick = Some(now);
            self.note(Change::All);
        }
        effects
    }

    /// Records `change` (the larger of it and what is already recorded).
    fn note(&mut self, change: Change) {
        self.changed = self.changed.max(change);
    }

    /// Records a frame's stepped work: its progress, or everything once it is `over` (its
    /// result is shown and may be drawn).
    fn note_work(&mut self, over: bool) {
        self.note(if over { Change::All } else { Change::Progress });
    }

    /// Starts learning run `run` with its fields' `values`; Fig. 6 practises at `target`.
    fn start_learning(&mut self, run: Run, values: [f64; 3], target: DVec2) {
        match LearningJob::new(run, values, target) {
            Ok(mut job) => {
                self.learning_shown = job.shown(false);
                self.learning = Some(job);
            }
            Err(problem) => self.learning_shown.state = format!("not started: {problem}"),
        }
    }

    fn cancel_learning(&mut self) {
        if self.learning.take().is_some() {
            self.learning_shown.state = "cancelled".into();
        }
    }

    /// Carries the learning run on until `until` (at least a step).
    fn work_on_learning(&mut self, until: f64) {
        let Some(job) = self.learning.as_mut() else {
            return;
        };
        let done = run_until(job, self.clock, until);
        self.learning_shown = job.shown(done);
        if done {
            self.learning = None;
        }
    }

    fn export(&self, export: Export) -> Effect {
        let (name, mime, contents) = match export {
            Export::Scenario => (
                "reach-scenario.json",
                "application/json",
                self.scenario.to_json(),
            ),
            Export::Result => ("reach-result.json", "application/json", self.report_json()),
            Export::Trajectory => ("reach-trajectory.csv", "text/csv", self.trajectory_csv()),
        };
        Effect::Download {
            name,
            mime,
            contents,
        }
    }

    /// The result as `reach plan` prints it.
    pub fn report_json(&self) -> String {
        PlanReport::new(&self.task, &self.outcome).to_json()
    }

    /// Every panel's result, left to right, as `reach plan` prints it: a JSON array (one
    /// element with no figure open).
    pub fn panel_reports_json(&self) -> String {
        let reports: Vec<String> = self
            .panels_shown()
            .iter()
            .map(|p| PlanReport::new(p.task, p.outcome).to_json())
            .collect();
        format!("[{}]", reports.join(","))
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

    /// What changed since the last call, for the page to show (and draw, if the picture
    /// changed).
    pub fn take_change(&mut self) -> Change {
        std::mem::take(&mut self.changed)
    }

    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    pub fn task(&self) -> &Task {
        &self.task
    }

    pub fn outcome(&self) -> &Outcome {
        &self.outcome
    }

    pub fn layers(&self) -> Layers {
        self.layers
    }

    pub fn playback(&self) -> Playback {
        self.playback
    }

    pub fn focus(&self) -> Handle {
        self.focus
    }

    pub fn preset(&self) -> Option<(usize, usize)> {
        self.preset
    }

    pub fn panel(&self) -> Panel {
        self.panel
    }

    pub fn space_follows(&self) -> bool {
        self.space_follows
    }

    pub fn size(&self) -> [u32; 2] {
        self.size
    }

    /// Physical pixels per CSS pixel.
    pub fn pixel_ratio(&self) -> f64 {
        self.pixel_ratio
    }

    pub fn learning(&self) -> &learning::Shown {
        &self.learning_shown
    }

    /// Whether a learning run is under way.
    pub fn learning_running(&self) -> bool {
        self.learning.is_some()
    }

    /// How far the plan under way has come, if one is ((0, 0) while its knowledge base is drawn).
    pub fn progress(&self) -> Option<(usize, usize)> {
        let building = || self.building.as_ref().map(|_| (0, 0));
        self.plan
            .as_ref()
            .map(|r| r.job.0.progress())
            .or_else(building)
    }

    /// How far the check under way has come, if one is.
    pub fn check_progress(&self) -> Option<(usize, usize)> {
        let due = || self.check_due.then_some((0, 1));
        self.check.as_ref().map(|r| r.job.progress()).or_else(due)
    }

    /// The last check's result and its verdict on the outcome shown, once it is over.
    pub fn checked(&self) -> Option<&(Check, Verdict)> {
        self.checked.as_ref()
    }

    /// The notice shown as an error, if any.
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_deref()
    }

    /// The view of the world in the live panel now (its pixels counted from the panel's
    /// viewport, which is the whole canvas when no figure is open).
    pub fn view(&self) -> View {
        let live = self.preset.map_or(0, |(_, k)| k);
        let [_, _, w, h] = self.panel_rects()[live];
        let fit = self.fit_view([w, h], live);
        match self.camera {
            None => fit,
            Some((centre, zoom)) => View::centered([w, h], centre, fit.scale * zoom),
        }
    }

    /// The view that fits panel `k`'s frame (the work-space, or what the figure is framed on)
    /// into a viewport of `size`.
    fn fit_view(&self, size: [u32; 2], k: usize) -> View {
        let smaller_css = f64::from(size[0].min(size[1])) / self.pixel_ratio;
        let ((min, max), margin) = match self.frames.get(k) {
            Some(&frame) => {
                let room = (smaller_css / 8.0).max(FRAMED_MIN_MARGIN_CSS_PX);
                (frame, FRAMED_MARGIN_CSS_PX.min(room))
            }
            None => (Scene::workspace(&self.task.body), MARGIN_CSS_PX),
        };
        View::fit(min, max, size, margin * self.pixel_ratio)
    }

    /// The panels' viewports in the canvas: one per panel of the open figure under a title
    /// band, or the whole canvas.
    pub fn panel_rects(&self) -> Vec<[u32; 4]> {
        let area = self.figure_area();
        match self.preset {
            Some((i, _)) => figure::panel_rects(
                presets()[i].panels.len(),
                area,
                (figure::TITLE_CSS_PX * self.pixel_ratio) as u32,
                self.frame_aspect(),
            ),
            None => figure::panel_rects(1, area, 0, 1.0),
        }
    }

    /// The width over the height of what the open figure's panels show: the widest and the
    /// tallest of their frames, or the work-space.
    fn frame_aspect(&self) -> f64 {
        let workspace = [Scene::workspace(&self.task.body)];
        let frames = if self.frames.is_empty() {
            &workspace[..]
        } else {
            &self.frames[..]
        };
        let size = frames
            .iter()
            .map(|(min, max)| *max - *min)
            .fold(DVec2::ZERO, DVec2::max);
        size.x / size.y
    }

    /// The canvas pixel `px` counted from the live panel's viewport.
    fn in_live_panel(&self, px: DVec2) -> DVec2 {
        let live = self.preset.map_or(0, |(_, k)| k);
        let [x, y, _, _] = self.panel_rects()[live];
        px - DVec2::new(f64::from(x), f64::from(y))
    }

    /// What each panel shows, left to right: the live one as edited, the others as planned
    /// when the figure opened, each fitted to its viewport.
    pub fn panels_shown(&self) -> Vec<PanelShown<'_>> {
        let rects = self.panel_rects();
        let Some((i, live)) = self.preset else {
            return vec![PanelShown {
                title: "",
                task: &self.task,
                outcome: &self.outcome,
                view: self.view(),
                rect: rects[0],
                compared: None,
                check: self.checked.as_ref().map(|(check, _)| check),
            }];
        };
        // A panel's target posture, as planned (the live one's here).
        let posture_of = |k: usize| {
            let found = self.figure_panels.get(k)?.as_ref();
            let outcome = found.map_or(&self.outcome, |(_, o)| o);
            Some(outcome.plan.as_ref()?.final_cycle().posture)
        };
        presets()[i]
            .panels
            .iter()
            .zip(&self.figure_panels)
            .zip(rects)
            .enumerate()
            .map(|(k, ((panel, planned), rect))| {
                let (task, outcome) = planned
                    .as_ref()
                    .map_or((&self.task, &self.outcome), |(t, o)| (t, o));
                let view = if k == live {
                    self.view()
                } else {
                    self.fit_view([rect[2], rect[3]], k)
                };
                PanelShown {
                    title: panel.title.as_str(),
                    task,
                    outcome,
                    view,
                    rect,
                    compared: panel.compare.and_then(posture_of),
                    check: (k == live)
                        .then(|| self.checked.as_ref().map(|(check, _)| check))
                        .flatten(),
                }
            })
            .collect()
    }

    /// What to draw in one of [`State::panels_shown`]: the focus ring and the ground-truth
    /// check, which is of the live task, only in the live one (Fig. 20's panel B, the task
    /// without its obstacle, must not show A's postures A and B); the posture of the panel it
    /// compares with (Fig. 20's TP).
    pub fn panel_input<'a>(&'a self, panel: &'a PanelShown<'a>) -> ReachInput<'a> {
        let live = std::ptr::eq(panel.task, &self.task);
        let shown = self.reach_input(&panel.view);
        ReachInput {
            task: panel.task,
            outcome: panel.outcome,
            view: &panel.view,
            weights: self.weights_shown(panel.outcome),
            focus: shown.focus.filter(|_| live),
            check: panel.check,
            compared: panel.compared,
            ..shown
        }
    }

    /// The legend of what the layers `drawn` and the `labels` show, and of the
    /// configuration-space map when it is open.
    pub fn legend(&self, drawn: Layers, labels: &[Label]) -> Vec<LegendEntry> {
        let mut entries = figure::legend(drawn, &self.panels_shown(), labels);
        if !self.layers.target {
            // The dots are all alike without their target (`weights_shown`).
            for entry in entries.iter_mut().filter(|e| e.name == "knowledge") {
                entry.label = "stored hand locations";
            }
        }
        if self.panel == Panel::ConfigurationSpace {
            entries.extend(figure::space_legend());
        }
        entries
    }

    /// The labels over the canvas: every panel's title and the names of what it draws, and
    /// the configuration-space panel's axes when it is open.
    pub fn labels(&self) -> Vec<Label> {
        let mut labels: Vec<Label> = self
            .panels_shown()
            .iter()
            .flat_map(|p| {
                figure::panel_labels(p, self.layers, self.playback.time_ms, self.pixel_ratio)
            })
            .filter(|l| !(l.kind == LabelKind::Title && l.text.is_empty()))
            .collect();
        if self.panel == Panel::ConfigurationSpace {
            let (rect, hip) = (self.space_rect(), self.space_hip_angle());
            labels.extend(figure::space_axes(
                &self.task.body,
                rect,
                hip,
                self.pixel_ratio,
            ));
        }
        labels
    }

    /// The stored postures' weights in `outcome`'s reach, which size their dots (Fig. 3), while
    /// the target they were weighed for is drawn; without it (Fig. 4, the hand locations alone)
    /// every dot is drawn the same size, as weights for an unseen target would only mislead.
    fn weights_shown<'a>(&self, outcome: &'a Outcome) -> Option<&'a [f64]> {
        outcome.weights.as_deref().filter(|_| self.layers.target)
    }

    /// What to draw now, in `view`.
    pub fn reach_input<'a>(&'a self, view: &'a View) -> ReachInput<'a> {
        ReachInput {
            task: &self.task,
            outcome: &self.outcome,
            time_ms: self.playback.time_ms,
            layers: self.layers,
            view,
            weights: self.weights_shown(&self.outcome),
            focus: (self.canvas_focused || self.dragging.is_some()).then_some(self.focus),
            check: self.checked.as_ref().map(|(check, _)| check),
            compared: None,
        }
    }

    /// The configuration-space panel's square in the canvas (pixels: x, y, width, height): a
    /// drawing of its own beside the figure (Fig. 8), right of it on a landscape canvas and
    /// under it on an upright one, as large as half the canvas allows.
    pub fn space_rect(&self) -> [u32; 4] {
        let [w, h] = self.size;
        let margin = self.space_margin();
        if w >= h {
            let side = h.min(w / 2).saturating_sub(2 * margin).max(1);
            [
                w.saturating_sub(side + margin),
                h.saturating_sub(side) / 2,
                side,
                side,
            ]
        } else {
            let side = w.min(h / 2).saturating_sub(2 * margin).max(1);
            [
                w.saturating_sub(side) / 2,
                h.saturating_sub(side + margin),
                side,
                side,
            ]
        }
    }

    /// The margin (canvas px) around the configuration-space panel's square.
    fn space_margin(&self) -> u32 {
        (8.0 * self.pixel_ratio) as u32
    }

    /// The part of the canvas (from its top left) that the figure's panels share: all of it,
    /// or, with the configuration-space panel open, what its square leaves beside or above it.
    fn figure_area(&self) -> [u32; 2] {
        let [w, h] = self.size;
        if self.panel != Panel::ConfigurationSpace {
            return [w, h];
        }
        let [x, y, _, _] = self.space_rect();
        let margin = self.space_margin();
        if w >= h {
            [x.saturating_sub(margin).max(1), h]
        } else {
            [w, y.saturating_sub(margin).max(1)]
        }
    }

    /// The hip angle the configuration-space map shows.
    pub fn space_hip_angle(&self) -> f64 {
        if self.space_follows {
            let sample = self.outcome.trajectory.sample_at(self.playback.time_ms);
            sample.map_or(self.task.start.0[0], |s| s.posture.0[0])
        } else {
            self.space_hip
        }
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

    /// The status line and whether it is an error: the plan under way, else the notice, else
    /// the outcome's summary.
    pub fn status_line(&self) -> (String, bool) {
        if let Some(running) = &self.building {
            let (drawn, count) = running.job.0.progress();
            let line = format!(
                "{} · drawing the {count} stored postures… {} %",
                self.backend,
                100 * drawn / count.max(1)
            );
            return (line, false);
        }
        match (&self.notice, self.progress()) {
            (_, Some((_, 0))) => (
                format!("{} · planning the target posture…", self.backend),
                false,
            ),
            (_, Some((done, total))) => (
                format!(
                    "{} · planning around the obstacle: via point {} of at most {total}…",
                    self.backend,
                    done + 1
                ),
                false,
            ),
            (Some(notice), None) => (notice.clone(), true),
            (None, None) => (self.summary(), false),
        }
    }

    /// The outcome and its numbers, then the backend.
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
        parts.extend(self.check_text());
        parts.extend(
            self.learning
                .as_ref()
                .map(|job| format!("{}: {}", job.run().name(), self.learning_shown.state)),
        );
        if let Some(plan) = &outcome.plan {
            let cycles = plan.cycles();
            parts.push(plan.summary().text());
            match self.overt_cycle() {
                Some(shown) if shown > cycles as usize => {
                    parts.push("showing instance generation's posture".to_owned());
                }
                Some(shown) => parts.push(format!("showing cycle {shown} of {cycles}")),
                None => {}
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
        if self.link_too_long {
            parts.push(format!(
                "too large for a link (over {} characters): export the scenario to share it",
                link::MAX_LINK_CHARS
            ));
        }
        parts.push(self.backend.to_owned());
        parts.join(" · ")
    }

    /// What the check says: its progress while under way, then the verdict sentence (for a
    /// reach, the closest collision-free posture the check found).
    fn check_text(&self) -> Option<String> {
        if let Some((done, total)) = self.check_progress() {
            return Some(format!(
                "checking the ground truth: step {done} of {total}…"
            ));
        }
        self.checked.as_ref().map(|(check, verdict)| match verdict {
            Verdict::Reached => format!(
                "check: a collision-free posture comes within {:.2} cm of the target",
                check.closest.error
            ),
            _ => verdict.sentence(),
        })
    }

    /// In overt correction without obstacles, the cycle whose movement is under way (1-based):
    /// the movement is one motor plan per cycle, one after the other, then one to the posture
    /// instance generation found, if it found one (numbered after the last cycle).
    fn overt_cycle(&self) -> Option<usize> {
        let overt = self.task.mode == Mode::Overt && self.outcome.avoidance.is_none();
        let plans = &self.outcome.plans;
        (overt && plans.len() > 1).then(|| {
            plans
                .iter()
                .take_while(|p| p.end_ms() < self.playback.time_ms)
                .count()
                .min(plans.len() - 1)
                + 1
        })
    }

    /// Each panel's viewport and view in CSS pixels, for the browser tests to find where the
    /// model's points are drawn: `rect` (x, y, width, height from the canvas's top-left corner),
    /// `px_per_cm` and `origin`, where the world origin falls counted from the rect's corner.
    fn views_json(&self) -> Vec<serde_json::Value> {
        let css = |v: f64| v / self.pixel_ratio;
        self.panels_shown()
            .iter()
            .map(|p| {
                serde_json::json!({
                    "rect": p.rect.map(|v| css(f64::from(v))),
                    "px_per_cm": css(p.view.scale),
                    "origin": [css(p.view.origin_px.x), css(p.view.origin_px.y)],
                })
            })
            .collect()
    }

    /// What the page shows, as JSON for the handle that tests and the benchmark use:
    /// `status` (the outcome's code), `pending` (a plan, or its knowledge base, under way), `progress`, `notice`,
    /// `summary` (the status line), `time_ms`, `movement_ms`, `playing`, `views` (each panel's
    /// viewport and view), `check` (the ground-truth check: `running`, `progress`, `verdict`'s
    /// code), `learning`.
    pub fn shown_json(&self) -> String {
        let (line, error) = self.status_line();
        serde_json::json!({
            "status": status_code(&self.outcome.status),
            "pending": self.plan.is_some() || self.building.is_some(),
            "progress": self.progress().map(|(d, t)| [d, t]),
            "notice": self.notice,
            "summary": line,
            "error": error,
            "time_ms": self.playback.time_ms,
            "movement_ms": self.outcome.movement_time,
            "playing": self.playback.playing,
            "views": self.views_json(),
            "check": {
                "running": self.check.is_some() || self.check_due,
                "progress": self.check_progress().map(|(d, t)| [d, t]),
                "verdict": self.checked.as_ref().map(|(_, v)| v.code()),
            },
            "learning": {
                "running": self.learning.is_some(),
                "state": self.learning_shown.state,
                "progress": [self.learning_shown.progress.0, self.learning_shown.progress.1],
            },
        })
        .to_string()
    }
}

/// Steps `job` until `clock` reaches `until` (at least one step); whether it is over.
fn run_until(job: &mut dyn Job, clock: fn() -> f64, until: f64) -> bool {
    job::run(job, || clock() >= until)
}

/// The layers figure `preset` opens with: its own (the joint angles among them where the
/// figure names them, Fig. 2) and the annotations that make its point — the scale bar always,
/// the part within reach of an obstacle that reaches beyond it, and the stored postures'
/// classes where it shows them with the JTO lines (Fig. 9), in place of their hand locations:
/// the same hands, grey and sized by weight, lay under the classes' discs and diamonds and,
/// near the target, looked like more obstacles.
fn annotated(preset: &Preset) -> Layers {
    let layers = preset.layers();
    let classes = layers.knowledge && layers.construction;
    Layers {
        scale: true,
        within: layers.obstacles,
        classes,
        knowledge: layers.knowledge && !classes,
        ..layers
    }
}

/// Plans a figure panel's scenario (the presets' scenarios are tested to plan).
fn plan_panel(json: &str, cache: &mut KnowledgeCache) -> (Task, Outcome) {
    let scenario = Scenario::from_json(json).expect("the presets' scenarios are tested");
    let task = scenario
        .to_task_cached(cache)
        .expect("the presets' scenarios are tested");
    let outcome = task.plan(true).expect("the presets' scenarios are tested");
    (task, outcome)
}

/// The outcome's code, as `reach plan` names it.
pub fn status_code(status: &ReachStatus) -> &'static str {
    match status {
        ReachStatus::Reached => "reached",
        ReachStatus::NotWithinTolerance => "not_within_tolerance",
        ReachStatus::Insoluble(_) => "insoluble",
    }
}

/// Refuses a scenario the page cannot plan without holding itself up (see
/// [`PAGE_MAX_POSTURES`]).
fn check_page_limits(scenario: &Scenario) -> Result<(), InputError> {
    let (field, count) = posture_count(scenario);
    if count > PAGE_MAX_POSTURES {
        return Err(InputError::new(
            field,
            format!(
                "the page plans at most {PAGE_MAX_POSTURES} stored postures, got {count}; \
                 `reach plan` takes up to 1000000"
            ),
        ));
    }
    let obstacles = scenario.obstacles.len();
    if count * obstacles > PAGE_MAX_POSTURE_OBSTACLES {
        return Err(InputError::new(
            field,
            format!(
                "among {obstacles} obstacles the page plans at most {} stored postures \
                 ({PAGE_MAX_POSTURE_OBSTACLES} postures × obstacles), got {count}; `reach \
                 plan` takes more",
                PAGE_MAX_POSTURE_OBSTACLES / obstacles
            ),
        ));
    }
    Ok(())
}

/// How many stored postures `scenario` has, and the field that says so.
fn posture_count(scenario: &Scenario) -> (&'static str, usize) {
    let knowledge = &scenario.knowledge;
    match &knowledge.postures {
        Some(list) => ("knowledge.postures", list.len()),
        None => ("knowledge.count", knowledge.count.unwrap_or(DEFAULT_COUNT)),
    }
}

/// The contact point a choice of the contact list names (`tool` keeps the tool's length).
fn contact_named(name: &str, now: &ContactSpec) -> ContactSpec {
    match name {
        "tool" => ContactSpec {
            tool: Some(now.tool.unwrap_or(20.0)),
            ..ContactSpec::default()
        },
        "forearm" => ContactSpec {
            segment: Some(2),
            fraction: Some(0.5),
            tool: None,
        },
        "elbow" => ContactSpec {
            segment: Some(1),
            fraction: Some(1.0),
            tool: None,
        },
        _ => ContactSpec::default(),
    }
}

/// The contact list's value for a contact point.
pub fn contact_name(contact: &ContactSpec) -> &'static str {
    match (contact.tool, contact.segment) {
        (Some(_), _) => "tool",
        (None, Some(2)) => "forearm",
        (None, Some(_)) => "elbow",
        _ => "fingertip",
    }
}

/// The focus list's value of a handle.
pub fn handle_id(handle: Handle) -> String {
    match handle {
        Handle::Target => "target".into(),
        Handle::Obstacle(i) => format!("obstacle-{i}"),
        Handle::ObstacleSize(i) => format!("obstacle-{i}-size"),
        Handle::ObstacleAngle(i) => format!("obstacle-{i}-angle"),
        Handle::Joint(k) => format!("joint-{k}"),
    }
}

/// Where the keyboard focus goes when `panel` opens (its first control) or closes (the button
/// that toggles it).
fn panel_focus(panel: Panel, closing: bool) -> &'static str {
    match (panel, closing) {
        (Panel::Learning, false) => "learning-targets",
        (Panel::Learning, true) => "toggle-learning",
        (Panel::ConfigurationSpace, false) => "space-hip",
        (Panel::ConfigurationSpace, true) => "toggle-cspace",
        (Panel::None, _) => "scene",
    }
}

/// The focus list's name of a handle.
pub fn handle_name(handle: Handle) -> String {
    match handle {
        Handle::Target => "the target".into(),
        Handle::Obstacle(i) => format!("obstacle {}", i + 1),
        Handle::ObstacleSize(i) => format!("obstacle {}'s size", i + 1),
        Handle::ObstacleAngle(i) => format!("obstacle {}'s angle", i + 1),
        Handle::Joint(1) => "the hip (by the shoulder)".into(),
        Handle::Joint(2) => "the shoulder (by the elbow)".into(),
        Handle::Joint(_) => "the elbow (by the fingertip)".into(),
    }
}

#[cfg(test)]
#[path = "state_tests.rs"]
mod tests;
