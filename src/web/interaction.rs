//! What the page's controls, pointer and keys do to the scenario, free of the DOM so that it is
//! tested natively: picking a handle, dragging it, nudging it with the keyboard, the numeric
//! controls and their ranges, adding and removing obstacles.

use glam::DVec2;

use crate::model::Scenario;
use crate::model::cost::MAX_EXPENSE;
use crate::model::planning::MAX_REFINE_BUDGET;
use crate::model::scenario::{CircleSpec, ObstacleSpec, RectSpec};
use crate::model::task::Task;
use crate::render::View;
use crate::render::reach::{Handle, handles};

/// How near (in CSS pixels) a pointer must come to a handle to pick it up.
pub const PICK_RADIUS_PX: f64 = 14.0;
/// The smallest obstacle size the handles allow (cm).
pub const MIN_SIZE: f64 = 1.0;

/// The handle under `px` (physical pixels), if any: the nearest within `radius_px`; failing
/// that, an obstacle whose inside `px` is in (picked by its centre handle).
pub fn pick(task: &Task, view: &View, px: DVec2, radius_px: f64) -> Option<Handle> {
    let nearest = handles(task)
        .into_iter()
        .map(|(h, at)| (h, view.to_px(at).distance(px)))
        .filter(|(_, d)| *d <= radius_px)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(h, _)| h);
    nearest.or_else(|| {
        let world = view.to_world(px);
        task.obstacles
            .iter()
            .rposition(|o| o.contains(world))
            .map(Handle::Obstacle)
    })
}

/// Moves `handle` to the pointer at `world` (cm): the target or an obstacle's centre there, an
/// obstacle's rim or corner there (resizing it), a rectangle's rotation handle toward it, or a
/// start-posture joint turned toward it, within its joint's range.
pub fn drag(scenario: &mut Scenario, task: &Task, handle: Handle, world: DVec2) {
    match handle {
        Handle::Target => scenario.target = world.to_array(),
        Handle::Obstacle(i) => {
            if let Some(spec) = scenario.obstacles.get_mut(i) {
                *center_mut(spec) = world.to_array();
            }
        }
        Handle::ObstacleSize(i) => {
            if let Some(spec) = scenario.obstacles.get_mut(i) {
                resize(spec, world);
            }
        }
        Handle::ObstacleAngle(i) => {
            if let Some(ObstacleSpec::Rect(r)) = scenario.obstacles.get_mut(i) {
                let d = world - DVec2::from_array(r.center);
                if d.length() > 1e-9 {
                    r.angle = d.y.atan2(d.x).to_degrees();
                }
            }
        }
        Handle::Joint(k) => {
            let joints = task.body.joints(&task.start);
            let parent = joints.0[k - 1];
            let d = world - parent;
            if d.length() > 1e-9 {
                let before: f64 = task.start.0[..k - 1].iter().sum();
                let wanted = d.y.atan2(d.x).to_degrees() - before;
                scenario.start[k - 1] = into_range(wanted, task.body.limits()[k - 1]);
            }
        }
    }
}

fn center_mut(spec: &mut ObstacleSpec) -> &mut [f64; 2] {
    match spec {
        ObstacleSpec::Circle(c) => &mut c.center,
        ObstacleSpec::Rect(r) => &mut r.center,
    }
}

fn resize(spec: &mut ObstacleSpec, world: DVec2) {
    match spec {
        ObstacleSpec::Circle(c) => {
            c.radius = world.distance(DVec2::from_array(c.center)).max(MIN_SIZE)
        }
        ObstacleSpec::Rect(r) => {
            let local = DVec2::from_angle(-r.angle.to_radians())
                .rotate(world - DVec2::from_array(r.center));
            r.size = (local.abs() * 2.0).max(DVec2::splat(MIN_SIZE)).to_array();
        }
    }
}

/// The angle equivalent to `angle` (mod 360°) that lies within `[low, high]`, or the nearest
/// end of the range.
pub fn into_range(angle: f64, [low, high]: [f64; 2]) -> f64 {
    let middle = (low + high) / 2.0;
    let turned = angle + 360.0 * ((middle - angle) / 360.0).round();
    turned.clamp(low, high)
}

/// A key that moves the focused handle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Nudge {
    Left,
    Right,
    Up,
    Down,
    Grow,
    Shrink,
    TurnLeft,
    TurnRight,
}

impl Nudge {
    /// The nudge a key stands for (`KeyboardEvent.key`).
    pub fn from_key(key: &str) -> Option<Self> {
        Some(match key {
            "ArrowLeft" => Nudge::Left,
            "ArrowRight" => Nudge::Right,
            "ArrowUp" => Nudge::Up,
            "ArrowDown" => Nudge::Down,
            "+" | "=" => Nudge::Grow,
            "-" | "_" => Nudge::Shrink,
            "[" => Nudge::TurnLeft,
            "]" => Nudge::TurnRight,
            _ => return None,
        })
    }
}

/// Moves the focused handle one step (1 cm or 1°, or 5 with `big`).
pub fn nudge(scenario: &mut Scenario, task: &Task, handle: Handle, nudge: Nudge, big: bool) {
    let step = if big { 5.0 } else { 1.0 };
    let arrow = match nudge {
        Nudge::Left => DVec2::new(-step, 0.0),
        Nudge::Right => DVec2::new(step, 0.0),
        Nudge::Up => DVec2::new(0.0, step),
        Nudge::Down => DVec2::new(0.0, -step),
        _ => DVec2::ZERO,
    };
    match handle {
        Handle::Joint(k) => {
            let turn = match nudge {
                Nudge::Left | Nudge::Down | Nudge::TurnRight | Nudge::Shrink => -step,
                _ => step,
            };
            scenario.start[k - 1] = (task.start.0[k - 1] + turn)
                .clamp(task.body.limits()[k - 1][0], task.body.limits()[k - 1][1]);
        }
        Handle::Target => {
            scenario.target = (DVec2::from_array(scenario.target) + arrow).to_array();
        }
        Handle::Obstacle(i) | Handle::ObstacleSize(i) | Handle::ObstacleAngle(i) => {
            let Some(spec) = scenario.obstacles.get_mut(i) else {
                return;
            };
            let grow = match nudge {
                Nudge::Grow => step,
                Nudge::Shrink => -step,
                _ => 0.0,
            };
            let turn = match nudge {
                Nudge::TurnLeft => step,
                Nudge::TurnRight => -step,
                _ => 0.0,
            };
            let center = center_mut(spec);
            *center = (DVec2::from_array(*center) + arrow).to_array();
            match spec {
                ObstacleSpec::Circle(c) => c.radius = (c.radius + grow).max(MIN_SIZE),
                ObstacleSpec::Rect(r) => {
                    r.size = r.size.map(|s| (s + 2.0 * grow).max(MIN_SIZE));
                    r.angle += turn;
                }
            }
        }
    }
}

/// Adds an obstacle of the given kind in front of the figure and returns its index.
pub fn add_obstacle(scenario: &mut Scenario, rectangle: bool) -> usize {
    let center = [55.0, 75.0 - 12.0 * (scenario.obstacles.len() % 4) as f64];
    scenario.obstacles.push(if rectangle {
        ObstacleSpec::Rect(RectSpec {
            center,
            size: [16.0, 10.0],
            angle: 0.0,
        })
    } else {
        ObstacleSpec::Circle(CircleSpec {
            center,
            radius: 7.0,
        })
    });
    scenario.obstacles.len() - 1
}

/// Turns obstacle `i` into the other shape, keeping its centre and roughly its size.
pub fn reshape(scenario: &mut Scenario, i: usize, rectangle: bool) {
    let Some(spec) = scenario.obstacles.get_mut(i) else {
        return;
    };
    *spec = match (&*spec, rectangle) {
        (ObstacleSpec::Circle(c), true) => ObstacleSpec::Rect(RectSpec {
            center: c.center,
            size: [2.0 * c.radius; 2],
            angle: 0.0,
        }),
        (ObstacleSpec::Rect(r), false) => ObstacleSpec::Circle(CircleSpec {
            center: r.center,
            radius: r.size[0].max(r.size[1]) / 2.0,
        }),
        (same, _) => same.clone(),
    };
}

/// How a numeric control is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControlKind {
    /// A slider over `min`…`max`.
    Slider,
    /// A slider over the logarithm of `min`…`max`, for ranges of several orders of magnitude.
    LogSlider,
    /// A number field.
    Number,
}

/// A numeric control of the page, with its value and unit shown.
pub struct Control {
    /// The scenario setting it edits.
    pub field: Setting,
    /// The element id (and the name tests use).
    pub id: &'static str,
    /// What the page calls it, also in messages.
    pub label: &'static str,
    /// Its unit, shown after the value ("" for none).
    pub unit: &'static str,
    /// How it shows the range of values it offers, the range and the step between them.
    pub kind: ControlKind,
    pub min: f64,
    pub max: f64,
    pub step: f64,
}

/// A scenario setting a control edits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Setting {
    /// wd (eq. 3).
    SpatialErrorWeight,
    /// kj of joint j (eq. 7).
    Expense(usize),
    AcceptableDistance,
    /// β (eq. 12).
    CorrectionGain,
    MaxCycles,
    RefineBudget,
    Clearance,
    MaxClearance,
    /// The fixed delay, in percent of the first plan.
    Delay,
    LimbThickness,
    /// A tool's length; 0 for the fingertip.
    Tool,
    StoredPostures,
    Seed,
}

impl Setting {
    /// Its value in `s`.
    pub fn get(self, s: &Scenario) -> f64 {
        match self {
            Setting::SpatialErrorWeight => s.params.w_d,
            Setting::Expense(j) => s.params.expense[j],
            Setting::AcceptableDistance => s.params.acceptable_distance,
            Setting::CorrectionGain => s.params.beta,
            Setting::MaxCycles => f64::from(s.params.max_cycles),
            Setting::RefineBudget => f64::from(s.params.refine_budget),
            Setting::Clearance => s.avoidance.clearance,
            Setting::MaxClearance => s.avoidance.max_clearance,
            Setting::Delay => 100.0 * s.avoidance.delay.unwrap_or(0.1),
            Setting::LimbThickness => s.avoidance.limb_thickness,
            Setting::Tool => s.contact.tool.unwrap_or(0.0),
            Setting::StoredPostures => s.knowledge.count.unwrap_or(600) as f64,
            Setting::Seed => s.knowledge.seed.unwrap_or(1) as f64,
        }
    }

    /// Sets it to `v` in `s`, keeping what depends on it consistent (the clearance within the
    /// largest clearance; stored postures drawn again when their count or seed changes).
    pub fn set(self, s: &mut Scenario, v: f64) {
        match self {
            Setting::SpatialErrorWeight => s.params.w_d = v,
            Setting::Expense(j) => s.params.expense[j] = v,
            Setting::AcceptableDistance => s.params.acceptable_distance = v,
            Setting::CorrectionGain => s.params.beta = v,
            Setting::MaxCycles => s.params.max_cycles = v.round() as u32,
            Setting::RefineBudget => s.params.refine_budget = v.round() as u32,
            Setting::Clearance => {
                s.avoidance.clearance = v;
                s.avoidance.max_clearance = s.avoidance.max_clearance.max(v);
            }
            Setting::MaxClearance => {
                s.avoidance.max_clearance = v;
                s.avoidance.clearance = s.avoidance.clearance.min(v);
            }
            Setting::Delay => s.avoidance.delay = Some(v / 100.0),
            Setting::LimbThickness => s.avoidance.limb_thickness = v,
            Setting::Tool => {
                s.contact = Default::default();
                s.contact.tool = (v > 0.0).then_some(v);
            }
            Setting::StoredPostures => {
                s.knowledge.postures = None;
                s.knowledge.count = Some(v.round().max(1.0) as usize);
            }
            Setting::Seed => {
                s.knowledge.postures = None;
                s.knowledge.seed = Some(v.round().max(0.0) as u64);
            }
        }
    }
}

impl Control {
    /// The control of `field`, shown as `kind` with element id `id` over `[min, max, step]`.
    const fn new(
        field: Setting,
        id: &'static str,
        kind: ControlKind,
        label: &'static str,
        unit: &'static str,
        [min, max, step]: [f64; 3],
    ) -> Self {
        Self {
            field,
            id,
            kind,
            label,
            unit,
            min,
            max,
            step,
        }
    }

    /// Its value in `s`.
    pub fn get(&self, s: &Scenario) -> f64 {
        self.field.get(s)
    }

    /// Sets its value in `s` to `v`.
    pub fn set(&self, s: &mut Scenario, v: f64) {
        self.field.set(s, v)
    }

    /// The value a slider or field position stands for. A slider cannot leave its range; a
    /// number typed into a field can, and is refused with a message naming the control.
    pub fn from_position(&self, position: f64) -> Result<f64, String> {
        match self.kind {
            ControlKind::LogSlider => Ok(10f64.powf(position).round().clamp(self.min, self.max)),
            ControlKind::Slider => Ok(position.clamp(self.min, self.max)),
            ControlKind::Number => {
                let whole = self.step.fract() == 0.0;
                if position.is_finite()
                    && (self.min..=self.max).contains(&position)
                    && (!whole || position.fract() == 0.0)
                {
                    Ok(position)
                } else {
                    Err(format!(
                        "{}: must be a {}number from {} to {}, got {position}",
                        self.id,
                        if whole { "whole " } else { "" },
                        self.min,
                        self.max
                    ))
                }
            }
        }
    }

    /// The slider or field position of a value.
    pub fn position(&self, value: f64) -> f64 {
        match self.kind {
            ControlKind::LogSlider => value.max(self.min).log10(),
            _ => value,
        }
    }

    /// The position's range and step: (min, max, step).
    pub fn positions(&self) -> (f64, f64, f64) {
        match self.kind {
            ControlKind::LogSlider => (self.min.log10(), self.max.log10(), 0.001),
            _ => (self.min, self.max, self.step),
        }
    }
}

use ControlKind::{LogSlider, Number, Slider};

/// Every numeric control, in the order the page shows them. The ranges are those the model
/// accepts (so a slider can never produce an invalid scenario), or narrower where the wider
/// range makes no sense to explore by hand.
#[rustfmt::skip]
pub const CONTROLS: &[Control] = &[
    Control::new(Setting::SpatialErrorWeight, "w_d", Slider, "spatial error weight wd", "", [0.0, 1.0, 0.01]),
    Control::new(Setting::Expense(0), "k_hip", Slider, "hip expense factor", "", [0.0, MAX_EXPENSE, 0.1]),
    Control::new(Setting::Expense(1), "k_shoulder", Slider, "shoulder expense factor", "", [0.0, MAX_EXPENSE, 0.1]),
    Control::new(Setting::Expense(2), "k_elbow", Slider, "elbow expense factor", "", [0.0, MAX_EXPENSE, 0.1]),
    Control::new(Setting::AcceptableDistance, "acceptable_distance", Slider, "acceptable distance A", "cm", [0.1, 10.0, 0.01]),
    Control::new(Setting::CorrectionGain, "beta", Slider, "correction gain β", "", [0.0, 2.0, 0.01]),
    Control::new(Setting::MaxCycles, "max_cycles", Slider, "most correction cycles", "", [1.0, 50.0, 1.0]),
    Control::new(Setting::RefineBudget, "refine_budget", LogSlider, "instance generation: most postures generated", "", [1.0, MAX_REFINE_BUDGET as f64, 1.0]),
    Control::new(Setting::Clearance, "clearance", Slider, "clearance", "cm", [0.0, 40.0, 0.5]),
    Control::new(Setting::MaxClearance, "max_clearance", Slider, "largest clearance", "cm", [0.0, 100.0, 0.5]),
    Control::new(Setting::Delay, "delay", Slider, "delay (when fixed)", "%", [0.0, 100.0, 1.0]),
    Control::new(Setting::LimbThickness, "limb_thickness", Slider, "limb thickness", "cm", [0.0, 10.0, 0.1]),
    Control::new(Setting::Tool, "tool", Slider, "tool length (0: fingertip)", "cm", [0.0, 60.0, 0.5]),
    Control::new(Setting::StoredPostures, "count", LogSlider, "stored postures m", "", [1.0, 100_000.0, 1.0]),
    Control::new(Setting::Seed, "seed", Number, "seed", "", [0.0, 1_000_000.0, 1.0]),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::scene::Scene;

    fn task(scenario: &Scenario) -> Task {
        scenario.to_task().unwrap()
    }

    fn view() -> View {
        let (min, max) = Scene::workspace(&crate::model::Body::default());
        View::fit(min, max, [1000, 700], 10.0)
    }

    #[test]
    fn the_target_and_an_obstacles_inside_can_be_picked() {
        let mut scenario = Scenario::default();
        add_obstacle(&mut scenario, false);
        let t = task(&scenario);
        let v = view();
        assert_eq!(
            pick(
                &t,
                &v,
                v.to_px(t.target) + DVec2::new(3.0, 0.0),
                PICK_RADIUS_PX
            ),
            Some(Handle::Target)
        );
        let inside = t.obstacles[0].center() + DVec2::new(0.0, 4.0);
        assert_eq!(
            pick(&t, &v, v.to_px(inside), PICK_RADIUS_PX),
            Some(Handle::Obstacle(0))
        );
        assert_eq!(pick(&t, &v, DVec2::new(2.0, 2.0), PICK_RADIUS_PX), None);
    }

    #[test]
    fn dragging_moves_resizes_and_turns_obstacles() {
        let mut scenario = Scenario::default();
        add_obstacle(&mut scenario, true);
        let t = task(&scenario);
        let moves = [
            (Handle::Obstacle(0), DVec2::new(40.0, 30.0)),
            (Handle::ObstacleSize(0), DVec2::new(45.0, 33.0)),
        ];
        for (handle, to) in moves {
            drag(&mut scenario, &t, handle, to);
        }
        let rect = |s: &Scenario| match &s.obstacles[0] {
            ObstacleSpec::Rect(r) => r.clone(),
            ObstacleSpec::Circle(_) => panic!("the obstacle became a circle"),
        };
        let r = rect(&scenario);
        assert_eq!(r.center, [40.0, 30.0]);
        assert!((r.size[0] - 10.0).abs() < 1e-9 && (r.size[1] - 6.0).abs() < 1e-9);
        let t = task(&scenario);
        drag(
            &mut scenario,
            &t,
            Handle::ObstacleAngle(0),
            DVec2::new(40.0, 50.0),
        );
        assert!((rect(&scenario).angle - 90.0).abs() < 1e-9);
    }

    #[test]
    fn dragging_a_joint_poses_the_start_posture_within_the_joint_ranges() {
        let mut scenario = Scenario::default();
        let t = task(&scenario);
        // The fingertip dragged up and forward of the elbow, at 45°: the forearm's direction
        // is θ1 + θ2 + θ3 = 90 + 180 + θ3 ≡ 45 (mod 360), so θ3 = 135 within [0, 150].
        let elbow = t.body.joints(&t.start).0[2];
        drag(
            &mut scenario,
            &t,
            Handle::Joint(3),
            elbow + DVec2::new(10.0, 10.0),
        );
        assert!(
            (scenario.start[2] - 135.0).abs() < 1e-9,
            "{:?}",
            scenario.start
        );
        // The shoulder dragged far behind the hip: the hip stops at its range's end.
        let t = task(&scenario);
        drag(&mut scenario, &t, Handle::Joint(1), DVec2::new(-50.0, 10.0));
        assert_eq!(scenario.start[0], 110.0);
        assert!(
            task(&scenario)
                .body
                .check_posture(&task(&scenario).start, "start")
                .is_ok()
        );
    }

    #[test]
    fn angles_are_brought_into_range_modulo_a_turn() {
        assert_eq!(into_range(-90.0, [120.0, 360.0]), 270.0);
        assert_eq!(into_range(400.0, [0.0, 150.0]), 40.0);
        assert_eq!(into_range(200.0, [0.0, 150.0]), 150.0);
    }

    #[test]
    fn keys_nudge_the_focused_handle() {
        let mut scenario = Scenario::default();
        add_obstacle(&mut scenario, false);
        let t = task(&scenario);
        nudge(&mut scenario, &t, Handle::Target, Nudge::Left, false);
        assert_eq!(scenario.target, [59.0, 45.0]);
        nudge(&mut scenario, &t, Handle::Obstacle(0), Nudge::Grow, true);
        let ObstacleSpec::Circle(c) = &scenario.obstacles[0] else {
            panic!()
        };
        assert_eq!(c.radius, 12.0);
        nudge(&mut scenario, &t, Handle::Joint(2), Nudge::Up, false);
        assert_eq!(scenario.start[1], 181.0);
        assert_eq!(Nudge::from_key("ArrowUp"), Some(Nudge::Up));
        assert_eq!(Nudge::from_key("q"), None);
    }

    #[test]
    fn every_control_stays_within_what_the_model_accepts() {
        for control in CONTROLS {
            for value in [control.min, control.max, (control.min + control.max) / 2.0] {
                let mut scenario = Scenario::default();
                control.set(&mut scenario, value);
                assert!(
                    control.get(&scenario) - value < control.step,
                    "{}",
                    control.id
                );
                let mut light = scenario.clone();
                light.knowledge.count = light.knowledge.count.map(|c| c.min(2000));
                assert!(
                    light.to_task().is_ok(),
                    "{} = {value}: {:?}",
                    control.id,
                    light.to_task().err()
                );
            }
        }
    }

    #[test]
    fn a_log_slider_spans_one_to_a_hundred_thousand_postures() {
        let count = CONTROLS.iter().find(|c| c.id == "count").unwrap();
        let (low, high, _) = count.positions();
        assert_eq!(count.from_position(low), Ok(1.0));
        assert_eq!(count.from_position(high), Ok(100_000.0));
        assert_eq!(count.from_position(count.position(600.0)), Ok(600.0));
        let seed = CONTROLS.iter().find(|c| c.id == "seed").unwrap();
        let refused = seed.from_position(-5.0).unwrap_err();
        assert!(
            refused.starts_with("seed: must be a whole number"),
            "{refused}"
        );
        assert!(seed.from_position(2.5).is_err());
        assert_eq!(seed.from_position(7.0), Ok(7.0));
    }
}
