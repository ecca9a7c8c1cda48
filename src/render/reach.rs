//! The scene of a planned reach: everything the model computed, as layers that can each be
//! switched off — the knowledge base's hand locations sized by weight (Fig. 3, 4), obstacles,
//! the JTO lines, beams and via-point lines (Fig. 9, 11), the tried movements (Fig. 15), the
//! straight move's collision (Fig. 10), ghost postures and a strobe of the movement (the
//! thesis's cartoons), the hand path, the target and the figure at the current time.

use crate::model::Joints;
use glam::DVec2;

use super::annotate;
use super::scene::{
    BACKGROUND, FINGERTIP, FINGERTIP_RADIUS, FigureStyle, JOINT, LIMB, LIMB_RADIUS, Scene,
};
use super::{Color, View};
use crate::model::avoidance::Avoidance;
use crate::model::check::{Check, postures_reaching};
use crate::model::movement::Trajectory;
use crate::model::obstacle::{Collider, Hit, Obstacle};
use crate::model::partition::Side;
use crate::model::task::Outcome;
use crate::model::{Posture, Task};

/// Colours of the layers (sRGB), shared with the page's legend: Okabe and Ito's palette for
/// colour-blind readers (blue, vermillion, reddish purple, bluish green, orange), darkened where
/// needed so that each shows at WCAG AA contrast (3:1 for graphics) over the drawing's
/// background; `palette_tests.rs` checks every ratio. Colour is never the only cue: the hand path
/// is solid, the straight move dashed, the tried movements dotted, the collision crossed, and
/// the target a ring with ticks.
pub mod palette {
    use super::Color;
    pub const KNOWLEDGE: Color = Color([92, 110, 140, 200]);
    /// The configuration-space map's colour of postures that collide (Fig. 8).
    pub const BLOCKED: Color = Color::hex(0x9a7070);
    /// The configuration-space map's colour of collision-free postures.
    pub const FREE: Color = Color::hex(0xf4f1ea);
    pub const OBSTACLE: Color = Color([201, 206, 214, 255]);
    pub const OBSTACLE_EDGE: Color = Color([92, 98, 112, 255]);
    /// Vermillion.
    pub const TARGET: Color = Color::hex(0xd55e00);
    /// Blue.
    pub const PATH: Color = Color::hex(0x0072b2);
    /// Reddish purple, darkened: the straight move; the tried movements more faintly.
    pub const STRAIGHT: Color = Color::hex(0xa8507f);
    pub const ATTEMPT: Color = Color([168, 80, 127, 200]);
    /// The straight move's colliding segment, a darker reddish purple, marked with a cross.
    pub const COLLISION: Color = Color::hex(0x6f2a55);
    pub const START: Color = Color([106, 111, 125, 220]);
    /// Orange, darkened: the via points and their postures.
    pub const VIA: Color = Color([158, 108, 0, 230]);
    /// Bluish green.
    pub const GOAL: Color = Color::hex(0x009e73);
    pub const STROBE: Color = Color([43, 76, 126, 170]);
    pub const CONSTRUCTION: Color = VIA;
    pub const JTO: Color = Color([92, 98, 112, 200]);
    pub const FOCUS: Color = Color::hex(0x000000);
    /// Sky blue, darkened: the hand locations of the postures instance generation kept.
    pub const REFINED: Color = Color([34, 113, 160, 230]);
    /// Near-black: the ground-truth check's postures and path.
    pub const TRUTH: Color = Color([40, 40, 40, 190]);
    /// The stored postures above and below the JTO line (Fig. 9), here and in the
    /// configuration-space panel: blue and vermillion, apart under every colour blindness, and
    /// drawn as discs and diamonds.
    pub const ABOVE: Color = Color([0, 114, 178, 200]);
    pub const BELOW: Color = Color([196, 82, 0, 230]);
    /// The outline of an obstacle's part within reach, dashed.
    pub const WITHIN: Color = super::JOINT;
    /// The scale bar.
    pub const SCALE: Color = super::JOINT;
    /// Text and axes of the plots, and the page's muted text.
    pub const MUTED: Color = Color::hex(0x5c6270);
    /// The joint-angle plot's hip, shoulder and elbow lines (and the speed line: the shoulder's),
    /// dark enough to be the legend's text colours too (4.5:1).
    pub const JOINT_LINES: [Color; 3] = [super::LIMB, Color::hex(0xa84500), Color::hex(0x007050)];
    /// The plots' lines of a figure's panels side by side, left to right: blue, vermillion
    /// and bluish green (as above), apart under every colour blindness, and drawn solid,
    /// dashed and dotted.
    pub const PANEL_LINES: [Color; 3] = [PATH, JOINT_LINES[1], JOINT_LINES[2]];

    /// The colours the page's style sheet (`web/style.css`) takes as custom properties, so
    /// that the page, the plots and the scene share one palette.
    /// The page around the drawing, and the panels' background.
    pub const PAGE: Color = Color::hex(0xebe7de);
    pub const PANEL: Color = Color::hex(0xf1ede4);
    /// Error messages.
    pub const ERROR: Color = Color::hex(0xb00020);

    /// The colours the page's style sheet (`web/style.css`) takes as custom properties, so
    /// that the page, the plots and the scene share one palette.
    pub const CSS_PROPERTIES: [(&str, Color); 14] = [
        ("--paper", super::BACKGROUND),
        ("--ink", super::JOINT),
        ("--muted", MUTED),
        ("--accent", super::LIMB),
        ("--hip", JOINT_LINES[0]),
        ("--shoulder", JOINT_LINES[1]),
        ("--elbow", JOINT_LINES[2]),
        ("--focus", FOCUS),
        ("--page", PAGE),
        ("--panel", PANEL),
        ("--error", ERROR),
        ("--obstacle", OBSTACLE),
        ("--above", ABOVE),
        ("--below", BELOW),
    ];
}

/// Which layers to draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layers {
    pub knowledge: bool,
    pub obstacles: bool,
    pub construction: bool,
    pub attempts: bool,
    pub straight: bool,
    pub ghosts: bool,
    pub strobe: bool,
    pub path: bool,
    pub target: bool,
    pub figure: bool,
    pub refinement: bool,
    pub truth: bool,
    pub angles: bool,
    pub classes: bool,
    pub within: bool,
    pub scale: bool,
    /// Fig. 1: postures that put the contact point on the target ([`postures_reaching`]).
    pub reaching: bool,
}

impl Layers {
    /// Every layer on.
    pub const ALL: Self = Self {
        knowledge: true,
        obstacles: true,
        construction: true,
        attempts: true,
        straight: true,
        ghosts: true,
        strobe: true,
        path: true,
        target: true,
        figure: true,
        refinement: true,
        truth: true,
        angles: true,
        classes: true,
        within: true,
        scale: true,
        reaching: true,
    };

    /// Every layer off: only the scenery and the handles are drawn.
    pub const NONE: Self = Self {
        knowledge: false,
        obstacles: false,
        construction: false,
        attempts: false,
        straight: false,
        ghosts: false,
        strobe: false,
        path: false,
        target: false,
        figure: false,
        refinement: false,
        truth: false,
        angles: false,
        classes: false,
        within: false,
        scale: false,
        reaching: false,
    };

    /// What the page shows at first: everything but the tried movements, the strobe, the
    /// joint angles and the stored postures' classes (Fig. 9's, which would recolour the
    /// knowledge base whenever there is an obstacle).
    pub const FIRST: Self = Self {
        attempts: false,
        strobe: false,
        angles: false,
        classes: false,
        reaching: false,
        ..Self::ALL
    };
}

/// Something on screen that can be picked up, for the focus ring.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Handle {
    Target,
    /// An obstacle's centre (moves it).
    Obstacle(usize),
    /// An obstacle's size handle: a circle's rim, a rectangle's corner.
    ObstacleSize(usize),
    /// A rectangle's rotation handle.
    ObstacleAngle(usize),
    /// A joint of the start posture: 1 shoulder (turns the hip), 2 elbow, 3 fingertip.
    Joint(usize),
}

/// What to draw and when.
pub struct ReachInput<'a> {
    pub task: &'a Task,
    pub outcome: &'a Outcome,
    /// The time shown (ms from movement onset).
    pub time_ms: f64,
    pub layers: Layers,
    pub view: &'a View,
    pub weights: Option<&'a [f64]>,
    pub focus: Option<Handle>,
    /// The ground-truth check of the task, once one has run.
    pub check: Option<&'a Check>,
    /// Another panel's target posture to draw with the ghosts (Fig. 20's TP, planned without
    /// the obstacle), its limb that would hit an obstacle here marked.
    pub compared: Option<Posture>,
}

/// The positions of every handle, in world cm, for picking and drawing.
pub fn handles(task: &Task) -> Vec<(Handle, DVec2)> {
    let mut handles = vec![(Handle::Target, task.target)];
    for (i, obstacle) in task.obstacles.iter().enumerate() {
        handles.push((Handle::Obstacle(i), obstacle.center()));
        handles.push((Handle::ObstacleSize(i), size_handle(obstacle)));
        if let Obstacle::Rect { .. } = obstacle {
            handles.push((Handle::ObstacleAngle(i), angle_handle(obstacle)));
        }
    }
    let joints = task.body.joints(&task.start);
    for k in 1..=3 {
        handles.push((Handle::Joint(k), joints.0[k]));
    }
    handles
}

/// Where a circle's rim handle or a rectangle's corner handle is.
pub fn size_handle(obstacle: &Obstacle) -> DVec2 {
    match *obstacle {
        Obstacle::Circle { center, radius } => center + DVec2::new(radius, 0.0),
        Obstacle::Rect { .. } => obstacle.corners()[2],
    }
}

/// Where a rectangle's rotation handle is: beyond the middle of its right side.
pub fn angle_handle(obstacle: &Obstacle) -> DVec2 {
    match *obstacle {
        Obstacle::Circle { center, .. } => center,
        Obstacle::Rect {
            center,
            size,
            angle,
        } => center + DVec2::from_angle(angle.to_radians()) * (size.x / 2.0 + 4.0),
    }
}

/// Half the width of the drawn hand path (pixels).
pub const PATH_HALF_PX: f64 = 1.5;

/// The scene for `input`.
pub fn scene(input: &ReachInput) -> Scene {
    drawn_scene(input).0
}

/// The scene for `input` and the layers that drew something in it: what its legend lists.
pub fn drawn_scene(input: &ReachInput) -> (Scene, Layers) {
    let px = 1.0 / input.view.scale;
    let mut drawing = Drawing {
        scene: Scene::new(BACKGROUND),
        drawn: Layers::NONE,
        on: input.layers,
    };
    drawing.scene.thick_at(px);
    let (task, outcome) = (input.task, input.outcome);
    drawing.layer(
        |l| &mut l.knowledge,
        |s| knowledge(s, task, input.weights, px),
    );
    drawing.layer(|l| &mut l.classes, |s| annotate::draw_classes(s, task, px));
    drawing.layer(|l| &mut l.reaching, |s| reaching(s, task));
    drawing.layer(|l| &mut l.obstacles, |s| obstacles(s, task));
    drawing.layer(|l| &mut l.within, |s| annotate::within_reach(s, task, px));
    if let Some(avoidance) = &outcome.avoidance {
        drawing.layer(|l| &mut l.attempts, |s| attempts(s, avoidance, px));
        drawing.layer(|l| &mut l.straight, |s| straight(s, task, avoidance, px));
    }
    drawing.scene.scenery(&task.body);
    drawing.layer(|l| &mut l.ghosts, |s| ghosts(s, input));
    if let Some(posture) = &input.compared {
        drawing.layer(|l| &mut l.ghosts, |s| compared(s, task, posture, px));
    }
    drawing.layer(|l| &mut l.refinement, |s| refinement(s, input, px));
    if let Some(check) = input.check {
        drawing.layer(|l| &mut l.truth, |s| truth(s, task, check, px));
    }
    drawing.layer(|l| &mut l.strobe, |s| strobe(s, task, &outcome.trajectory));
    drawing.layer(
        |l| &mut l.path,
        |s| {
            s.path(
                &outcome.trajectory.contact_path(),
                PATH_HALF_PX * px,
                palette::PATH,
            )
        },
    );
    let posture = outcome
        .trajectory
        .sample_at(input.time_ms)
        .map_or(task.start, |s| s.posture);
    drawing.layer(|l| &mut l.figure, |s| figure(s, task, &posture, px));
    // The construction over the figure, whose limbs would hide the beams and via points.
    if let Some(avoidance) = &outcome.avoidance {
        drawing.layer(|l| &mut l.construction, |s| construction(s, avoidance, px));
        drawing.layer(|l| &mut l.attempts, |s| tried_via_points(s, avoidance, px));
    }
    drawing.layer(
        |l| &mut l.angles,
        |s| annotate::angles(s, &task.body, &posture, px),
    );
    drawing.layer(|l| &mut l.target, |s| target(s, task.target, px));
    drawing.layer(|l| &mut l.obstacles, |s| obstacle_edges(s, task, px));
    drawing.layer(
        |l| &mut l.knowledge,
        |s| named_postures(s, task, input.weights, px),
    );
    drawing.layer(
        |l| &mut l.scale,
        |s| annotate::draw_scale_bar(s, input.view, task, outcome),
    );
    let Drawing {
        mut scene, drawn, ..
    } = drawing;
    handles_and_focus(&mut scene, input, px);
    (scene, drawn)
}

/// A scene being drawn layer by layer, noting which layers drew something.
struct Drawing {
    scene: Scene,
    drawn: Layers,
    on: Layers,
}

impl Drawing {
    /// Draws the layer whose flag `flag` picks, if it is on, with `draw`.
    fn layer(&mut self, flag: fn(&mut Layers) -> &mut bool, draw: impl FnOnce(&mut Scene)) {
        if !*flag(&mut self.on) {
            return;
        }
        let before = self.scene.primitives.len();
        draw(&mut self.scene);
        if self.scene.primitives.len() > before {
            *flag(&mut self.drawn) = true;
        }
    }
}

/// Every movement tried, dotted (Fig. 14, 15); their via points are drawn over the figure
/// ([`tried_via_points`]).
fn attempts(scene: &mut Scene, avoidance: &Avoidance, px: f64) {
    for attempt in &avoidance.attempts {
        scene.dashed_path_from_ends(
            &attempt.path,
            attempt.via.point,
            1.0 * px,
            DOTTED.map(|d| d * px),
            palette::ATTEMPT,
        );
    }
}

/// The via point of every movement tried but the via points the reach settled on (drawn
/// solid by [`construction`]), a hollow diamond filled with the paper's colour, over
/// the figure and the via-point line, whose arm and dashes pass through them and would hide
/// them (Fig. 15's V1 and V2 lay under its elbow; at 7 px, V1 was lost among the dashes).
fn tried_via_points(scene: &mut Scene, avoidance: &Avoidance, px: f64) {
    let size = DVec2::splat(VIA_MARK_PX * px);
    let settled = |p: DVec2| {
        avoidance
            .via_steps
            .iter()
            .any(|s| s.via.point.distance(p) < 1e-9)
    };
    for attempt in avoidance.attempts.iter().filter(|a| !settled(a.via.point)) {
        // On the paper's colour, so that a hollow diamond on a limb still reads as one.
        scene.rect(attempt.via.point, size, 45.0, 0.0, BACKGROUND);
        scene.rect(attempt.via.point, size, 45.0, 2.0 * px, palette::ATTEMPT);
    }
}

/// The side of a via point's diamond (pixels).
pub const VIA_MARK_PX: f64 = 9.0;
/// How wide the rim of the paper's colour around a via point's diamond is (pixels).
pub const VIA_MARK_RIM_PX: f64 = 1.5;
/// The radius of an obstacle's resize or turn handle (pixels).
pub const HANDLE_PX: f64 = 4.0;

/// The figure at `posture`, and the contact point where it is not the fingertip.
fn figure(scene: &mut Scene, task: &Task, posture: &Posture, px: f64) {
    let joints = task.body.joints(posture);
    scene.figure_at(&joints, FigureStyle::SOLID);
    let contact = task.body.contact(posture, &task.contact);
    if contact != joints.fingertip() {
        let radius = LIMB_RADIUS * 0.5 * scene.figure_scale;
        scene.line(joints.fingertip(), contact, radius, LIMB);
        scene.disc(contact, 3.0 * px, FINGERTIP);
    }
}

/// The focus ring around the focused handle, and the obstacles' size and angle handles.
fn handles_and_focus(scene: &mut Scene, input: &ReachInput, px: f64) {
    let task = input.task;
    if let Some(focus) = input.focus
        && let Some((_, at)) = handles(task).into_iter().find(|(h, _)| *h == focus)
    {
        scene.ring(at, 17.0 * px, 3.0 * px, palette::FOCUS);
    }
    for (handle, at) in handles(task) {
        let sized = matches!(handle, Handle::ObstacleSize(_) | Handle::ObstacleAngle(_));
        if sized && input.layers.obstacles {
            scene.disc(at, HANDLE_PX * px, palette::OBSTACLE_EDGE);
        }
    }
}

/// The straight move's dashes and gaps, and the tried movements' dots, in pixels.
const DASHED: [f64; 2] = [9.0, 5.0];
const DOTTED: [f64; 2] = [1.0, 5.0];

/// How far (pixels) the target's mark reaches from its centre, the ends of its ticks, where
/// the fingertip's disc is smaller than its ring ([`target_reach_px`]).
pub const TARGET_REACH_PX: f64 = 20.0;
/// The radius of the target's ring (pixels), where the fingertip's disc is smaller.
const TARGET_RING_PX: f64 = 12.0;

/// How far (pixels) the target's ring, and its ticks with it, lie further out where the
/// fingertip's disc, `px_per_cm` pixels a centimetre, would reach past it: in the close-ups on
/// a phone the hand's disc was over twice the ring's size and hid it.
pub fn target_growth_px(px_per_cm: f64) -> f64 {
    let [limb, _] = Scene::figure_radii_px(px_per_cm);
    let fingertip = limb * FINGERTIP_RADIUS / LIMB_RADIUS;
    (fingertip + 4.0 - TARGET_RING_PX).max(0.0)
}

/// The radius (pixels) of the target's ring at `px_per_cm`.
pub fn target_ring_px(px_per_cm: f64) -> f64 {
    TARGET_RING_PX + target_growth_px(px_per_cm)
}

/// How far (pixels) the target's mark reaches from its centre at `px_per_cm`.
pub fn target_reach_px(px_per_cm: f64) -> f64 {
    TARGET_REACH_PX + target_growth_px(px_per_cm)
}

/// The target: a ring with a dot in it and four ticks around it, a mark no path has; the
/// ring and the dot on rims of the paper's colour, since the fingertip's disc under them is
/// drawn in the target's colour (on a phone and in the close-ups it is larger than the ring,
/// and the ring was lost on it).
fn target(scene: &mut Scene, at: DVec2, px: f64) {
    let growth = target_growth_px(1.0 / px);
    let ring = target_ring_px(1.0 / px);
    scene.ring(at, ring * px, 5.0 * px, BACKGROUND);
    scene.ring(at, ring * px, 2.5 * px, palette::TARGET);
    scene.disc(at, 4.0 * px, BACKGROUND);
    scene.disc(at, 2.5 * px, palette::TARGET);
    for d in [DVec2::X, DVec2::Y, DVec2::NEG_X, DVec2::NEG_Y] {
        scene.line(
            at + d * (ring + 2.0) * px,
            at + d * (TARGET_REACH_PX + growth) * px,
            1.25 * px,
            palette::TARGET,
        );
    }
}

/// The most stored hand locations drawn: beyond it, an even selection of them is drawn (with
/// every posture of noticeable weight), so that a large knowledge base costs a frame no more
/// than this many dots.
pub const MAX_DRAWN_POSTURES: usize = 4000;

/// The stored postures to draw, with each one's weight as a share of the largest (0 without
/// weights): all of them up to [`MAX_DRAWN_POSTURES`], else an even selection and every one of
/// noticeable weight (a share of at least 1 %).
pub fn drawn_postures(count: usize, weights: Option<&[f64]>) -> impl Iterator<Item = (usize, f64)> {
    let largest = weights.map_or(0.0, |w| w.iter().copied().fold(0.0, f64::max));
    let stride = count.div_ceil(MAX_DRAWN_POSTURES).max(1);
    (0..count).filter_map(move |i| {
        let share = weights.map_or(0.0, |w| if largest > 0.0 { w[i] / largest } else { 0.0 });
        (i % stride == 0 || share >= 0.01).then_some((i, share))
    })
}

/// The most stored postures that are drawn whole and named (Fig. 3's A, B and C): a larger
/// knowledge base is drawn as its hand locations only.
pub const NAMED_POSTURES: usize = 5;

/// The most postures drawn reaching the target (Fig. 1).
pub const REACHING_DRAWN: usize = 5;

/// Fig. 1: up to [`REACHING_DRAWN`] postures, as different as the joint ranges allow, that put
/// the contact point on the target, each a thin figure: many far inside the work-space, one at
/// the edge of reach.
fn reaching(scene: &mut Scene, task: &Task) {
    for posture in postures_reaching(task, REACHING_DRAWN) {
        scene.figure_at(
            &task.body.joints(&posture),
            FigureStyle::ghost(palette::TRUTH),
        );
    }
}

/// The stored postures' hand locations (Fig. 4), each dot's area proportional to its weight
/// in the adopted cycle (Fig. 3) when weights are known, under the figure; a knowledge base of
/// at most [`NAMED_POSTURES`] is drawn whole, over it ([`named_postures`]).
fn knowledge(scene: &mut Scene, task: &Task, weights: Option<&[f64]>, px: f64) {
    let rotations = task.knowledge.rotations();
    if rotations.len() <= NAMED_POSTURES {
        return;
    }
    for (i, share) in drawn_postures(rotations.len(), weights) {
        hand(
            scene,
            task,
            &task.body.joints_from(&rotations[i]),
            share,
            px,
        );
    }
}

/// A knowledge base of at most [`NAMED_POSTURES`] (Fig. 3), each posture a thin figure with its
/// hand's dot, over the figure and the target, so that A, B and C are seen as postures: the
/// figure ends on B's limbs where B weighs most, and the hands that bid lie within a few
/// centimetres of the target, under its ring, where their weights (the dots' sizes) are the
/// figure's point.
fn named_postures(scene: &mut Scene, task: &Task, weights: Option<&[f64]>, px: f64) {
    let rotations = task.knowledge.rotations();
    if rotations.len() > NAMED_POSTURES {
        return;
    }
    for (i, share) in drawn_postures(rotations.len(), weights) {
        let joints = task.body.joints_from(&rotations[i]);
        scene.figure_at(&joints, FigureStyle::ghost(palette::KNOWLEDGE));
        hand(scene, task, &joints, share, px);
    }
}

/// One stored posture's hand location, a dot whose area is proportional to its `share` of the
/// largest weight.
fn hand(scene: &mut Scene, task: &Task, joints: &Joints, share: f64, px: f64) {
    let location = task.body.contact_location(joints, &task.contact);
    let radius = (1.5 + 6.0 * share.sqrt()) * px;
    scene.disc(location, radius, palette::KNOWLEDGE);
}

/// Each obstacle filled; its edge is drawn over the figure ([`obstacle_edges`]).
fn obstacles(scene: &mut Scene, task: &Task) {
    for obstacle in &task.obstacles {
        match *obstacle {
            Obstacle::Circle { center, radius } => scene.disc(center, radius, palette::OBSTACLE),
            Obstacle::Rect {
                center,
                size,
                angle,
            } => scene.rect(center, size, angle, 0.0, palette::OBSTACLE),
        }
    }
}

/// Each obstacle's edge, drawn again over the figure and the target: a small obstacle by the
/// target lay half under its ring (Fig. 20) and under the forearm (Fig. 16's small one on a
/// phone), and the edge keeps its whole shape in view where they cross it.
fn obstacle_edges(scene: &mut Scene, task: &Task, px: f64) {
    for obstacle in &task.obstacles {
        match *obstacle {
            Obstacle::Circle { center, radius } => {
                scene.ring(center, radius, 1.5 * px, palette::OBSTACLE_EDGE);
            }
            Obstacle::Rect {
                center,
                size,
                angle,
            } => scene.rect(center, size, angle, 1.5 * px, palette::OBSTACLE_EDGE),
        }
    }
}

/// How far the JTO line is drawn, as a fraction of the way from the hip to the obstacle's
/// centre: on past the obstacle, as the line that parts the postures runs on, so that the
/// names of its sides, which may lie beside it up to this far, lie beside the line drawn
/// (stopped at the centre, "above" and "below" past the obstacle read as naming its sides).
pub const JTO_DRAWN_TO: f64 = 1.35;

/// The JTO lines, drawn [on past](JTO_DRAWN_TO) the obstacle, with a mark on each obstacle's avoidance side, the beams from the start and
/// target hands through their touching points to where they meet, each touching point ringed,
/// the via-point line dashed from there through the via point, and the via points (Fig. 9,
/// 11).
fn construction(scene: &mut Scene, avoidance: &Avoidance, px: f64) {
    for (jto, side) in &avoidance.sides {
        let end = jto.hip.lerp(jto.center, JTO_DRAWN_TO);
        scene.line(jto.hip, end, 0.75 * px, palette::JTO);
        let normal = jto.above_normal()
            * match side {
                Side::Above => 1.0,
                Side::Below => -1.0,
            };
        scene.line(
            jto.center,
            jto.center + normal * 30.0 * px,
            1.5 * px,
            palette::JTO,
        );
        scene.disc(jto.center + normal * 30.0 * px, 3.0 * px, palette::JTO);
    }
    for step in &avoidance.via_steps {
        let via = &step.via;
        if let (Some(touching), Some(x)) = (via.touching, via.intersection) {
            for (hand, touch) in via.hands.into_iter().zip(touching) {
                let far = if hand.distance(x) > hand.distance(touch) {
                    x
                } else {
                    touch
                };
                scene.line(hand, far, 1.5 * px, palette::CONSTRUCTION);
                scene.ring(touch, 5.0 * px, 1.5 * px, palette::CONSTRUCTION);
            }
            scene.dashed_path(
                &[x, via.point + via.direction * 12.0 * px],
                1.5 * px,
                DASHED.map(|d| d * px),
                palette::CONSTRUCTION,
            );
        }
        // On a rim of the paper's colour: the via posture's hand, in the same colour, lies on
        // the via point, and hid the diamond (Fig. 11).
        let rim = DVec2::splat((VIA_MARK_PX + 2.0 * VIA_MARK_RIM_PX) * px);
        scene.rect(via.point, rim, 45.0, 0.0, BACKGROUND);
        let size = DVec2::splat(VIA_MARK_PX * px);
        scene.rect(via.point, size, 45.0, 0.0, palette::CONSTRUCTION);
    }
}

/// The straight joint-space move's hand path and its first colliding posture, the touching
/// segment in red (Fig. 10).
fn straight(scene: &mut Scene, task: &Task, avoidance: &Avoidance, px: f64) {
    let Some((trajectory, Some(collision))) = &avoidance.straight else {
        return;
    };
    let path = trajectory.contact_path();
    scene.dashed_path(&path, 1.0 * px, DASHED.map(|d| d * px), palette::STRAIGHT);
    let Some(sample) = trajectory.samples.get(collision.sample) else {
        return;
    };
    let segments = Collider::segments(&task.body, &sample.joints, &task.contact);
    collision_figure(
        scene,
        task,
        (&sample.joints, &segments),
        Some(collision.hit),
        px,
    );
}

/// Fig. 20's TP, the target posture planned without the obstacle, as the straight move's
/// posture is drawn: a faint mauve figure, the limb that hits an obstacle here dark red and
/// crossed.
fn compared(scene: &mut Scene, task: &Task, posture: &Posture, px: f64) {
    let joints = task.body.joints(posture);
    let segments = Collider::segments(&task.body, &joints, &task.contact);
    collision_figure(scene, task, (&joints, &segments), task.hit(posture), px);
}

/// A faint mauve figure (at `joints`, its `segments`) with the limb `hit` dark red and
/// crossed where it meets the obstacle ([`Obstacle::touching_point`]): the straight move's
/// posture at its contact (Fig. 10), Fig. 20's TP. The cross, of the limb's colour, is drawn
/// on a rim of the paper's: on the limb alone it showed only its tips, and at the limb's
/// middle it lay well outside the obstacle.
fn collision_figure(
    scene: &mut Scene,
    task: &Task,
    (joints, segments): (&Joints, &[(DVec2, DVec2)]),
    hit: Option<Hit>,
    px: f64,
) {
    let mut style = FigureStyle::ghost(palette::STRAIGHT);
    if let Some(color) = hit.and_then(|h| style.limbs.get_mut(h.segment)) {
        *color = palette::COLLISION;
    }
    scene.figure_at(joints, style);
    let Some(hit) = hit else {
        return;
    };
    if let Some(&(a, b)) = segments.get(hit.segment) {
        scene.line(
            a,
            b,
            LIMB_RADIUS * 0.8 * scene.figure_scale,
            palette::COLLISION,
        );
        let at = task
            .obstacles
            .get(hit.obstacle)
            .map_or(a.lerp(b, 0.5), |o| o.touching_point(a, b));
        scene.cross(at, 9.0 * px, 3.0 * px, BACKGROUND);
        scene.cross(at, 9.0 * px, 1.5 * px, palette::COLLISION);
    }
}

/// Faint copies of the start, via and target postures.
fn ghosts(scene: &mut Scene, input: &ReachInput) {
    let body = &input.task.body;
    let mut ghost = |posture: &Posture, color: Color| {
        scene.figure_at(&body.joints(posture), FigureStyle::ghost(color));
    };
    ghost(&input.task.start, palette::START);
    if let Some(avoidance) = &input.outcome.avoidance {
        for step in &avoidance.via_steps {
            ghost(&step.posture, palette::VIA);
        }
    }
    if let Some(plan) = &input.outcome.plan {
        ghost(&plan.final_cycle().posture, palette::GOAL);
    }
}

/// The hand locations of the postures instance generation kept, each more accurate than the
/// one before (docs/model.md §4), joined in order.
fn refinement(scene: &mut Scene, input: &ReachInput, px: f64) {
    let Some(refined) = input
        .outcome
        .plan
        .as_ref()
        .and_then(|p| p.refinement.as_ref())
    else {
        return;
    };
    let task = input.task;
    let hands: Vec<DVec2> = refined
        .kept
        .iter()
        .map(|p| task.body.contact(p, &task.contact))
        .collect();
    scene.path(&hands, 0.75 * px, palette::REFINED);
    for hand in hands {
        scene.disc(hand, 2.0 * px, palette::REFINED);
    }
}

/// The ground-truth check (docs/model.md §7): the path it found, as the contact point's path
/// and its last posture; else Fig. 20's postures A and B; else the closest collision-free
/// posture.
fn truth(scene: &mut Scene, task: &Task, check: &Check, px: f64) {
    let ghost = |scene: &mut Scene, posture: &Posture| {
        scene.figure_at(
            &task.body.joints(posture),
            FigureStyle::ghost(palette::TRUTH),
        );
    };
    if let Some(path) = &check.path {
        let hands: Vec<DVec2> = path
            .iter()
            .map(|p| task.body.contact(p, &task.contact))
            .collect();
        scene.path(&hands, 1.0 * px, palette::TRUTH);
        path.last().into_iter().for_each(|p| ghost(scene, p));
        return;
    }
    let extremes = check.extremes.map(|e| [e.above, e.below]);
    let shown: Vec<Posture> = match extremes {
        Some(ends) => ends.iter().flatten().map(|c| c.posture).collect(),
        None => vec![check.closest.posture],
    };
    shown.iter().for_each(|p| ghost(scene, p));
}

/// Postures at even times along the movement, like the thesis's cartoons.
fn strobe(scene: &mut Scene, task: &Task, trajectory: &Trajectory) {
    for posture in strobe_postures(trajectory) {
        scene.figure_at(
            &task.body.joints(&posture),
            FigureStyle::ghost(palette::STROBE),
        );
    }
}

/// The postures the strobe draws: nine, at even times from the start to the end.
pub fn strobe_postures(trajectory: &Trajectory) -> Vec<Posture> {
    let duration = trajectory.duration_ms();
    if duration <= 0.0 {
        return Vec::new();
    }
    (0..=8)
        .filter_map(|i| trajectory.sample_at(duration * f64::from(i) / 8.0))
        .map(|sample| sample.posture)
        .collect()
}

/// The posture the straight move is drawn in (Fig. 10, 17): at its first contact, if it has
/// one.
pub fn straight_contact_posture(avoidance: &Avoidance) -> Option<Posture> {
    let (trajectory, Some(collision)) = avoidance.straight.as_ref()? else {
        return None;
    };
    trajectory.samples.get(collision.sample).map(|s| s.posture)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Scenario;
    use crate::model::obstacle::distance_to_segment;
    use crate::render::Shape;

    fn solved(text: &str) -> (Task, Outcome) {
        let task = Scenario::from_json(text).unwrap().to_task().unwrap();
        let outcome = task.plan(true).unwrap();
        (task, outcome)
    }

    /// The target's ring lies outside the fingertip's disc at every scale, so that a hand on
    /// the target never hides it (Fig. 10 and 14 on a phone: a disc 27 px across on a ring of
    /// 12), and keeps its size where the disc is small.
    #[test]
    fn the_targets_ring_lies_outside_the_fingertips_disc_at_any_scale() {
        let (task, outcome) = solved(r#"{"target": [53.1, 55.6]}"#);
        let layers = Layers {
            figure: true,
            target: true,
            ..Layers::NONE
        };
        for (half_width_cm, grown) in [(200.0, false), (60.0, false), (10.0, true), (4.0, true)] {
            let centre = task.target;
            let reach = DVec2::splat(half_width_cm);
            let view = View::fit(centre - reach, centre + reach, [400, 400], 0.0);
            let primitives = scene(&input(&task, &outcome, &view, layers)).primitives;
            let radius = |colour: Color, outline: bool| {
                primitives
                    .iter()
                    .filter(|p| p.color == colour && (p.outline > 0.0) == outline)
                    .filter_map(|p| match p.shape {
                        Shape::Capsule { a, b, radius } if a == b => Some(radius),
                        _ => None,
                    })
                    .fold(0.0, f64::max)
                    * view.scale
            };
            let (ring, fingertip) = (radius(palette::TARGET, true), radius(FINGERTIP, false));
            assert!(
                ring >= fingertip + 4.0 - 1e-9,
                "{ring} px ring, {fingertip} px disc"
            );
            assert_eq!(
                ring > TARGET_RING_PX + 1e-9,
                grown,
                "{ring} px at {half_width_cm}"
            );
        }
    }

    #[test]
    fn switching_a_layer_off_removes_its_primitives() {
        let (task, outcome) = solved(
            r#"{"target": [53.1, 55.6], "obstacles": [{"circle": {"center": [56.3, 44.4], "radius": 5.1}}]}"#,
        );
        let view = View::fit(
            DVec2::new(-130.0, -50.0),
            DVec2::new(130.0, 130.0),
            [800, 600],
            10.0,
        );
        let input = |layers| ReachInput {
            task: &task,
            outcome: &outcome,
            time_ms: 0.0,
            layers,
            view: &view,
            weights: outcome.weights.as_deref(),
            focus: None,
            check: None,
            compared: None,
        };
        let all = scene(&input(Layers::ALL)).primitives.len();
        let without_knowledge = scene(&input(Layers {
            knowledge: false,
            ..Layers::ALL
        }))
        .primitives
        .len();
        assert_eq!(all - without_knowledge, task.knowledge.len());
        assert!(
            scene(&input(Layers::NONE)).primitives.len() < 10,
            "only the scenery and handles are left"
        );
    }

    #[test]
    fn the_refinement_and_ground_truth_layers_draw_the_kept_postures_and_the_checks() {
        let fig20 = include_str!("../../scenarios/figures/fig20-insoluble.json");
        for (json, refined) in [(r#"{"target": [30, 44]}"#, true), (fig20, false)] {
            let (task, outcome) = solved(json);
            let check = crate::model::check::check(&task).unwrap();
            let view = View::fit(DVec2::splat(-130.0), DVec2::splat(130.0), [800, 600], 10.0);
            let count = |layers, check| {
                let input = ReachInput {
                    task: &task,
                    outcome: &outcome,
                    time_ms: 0.0,
                    layers,
                    view: &view,
                    weights: None,
                    focus: None,
                    check,
                    compared: None,
                };
                scene(&input).primitives.len()
            };
            let none = count(Layers::NONE, Some(&check));
            let kept = outcome.plan.as_ref().unwrap().refinement.as_ref();
            let refinement = Layers {
                refinement: true,
                ..Layers::NONE
            };
            if refined {
                assert!(
                    count(refinement, None) > none,
                    "kept postures drawn: {kept:?}"
                );
            }
            let truth = Layers {
                truth: true,
                ..Layers::NONE
            };
            assert_eq!(count(truth, None), none, "nothing to draw before a check");
            assert!(count(truth, Some(&check)) > none, "the check drawn");
        }
    }

    #[test]
    fn a_large_knowledge_base_draws_an_even_selection_and_every_heavy_posture() {
        assert_eq!(drawn_postures(600, None).count(), 600);
        assert_eq!(drawn_postures(1_000_000, None).count(), MAX_DRAWN_POSTURES);
        let mut weights = vec![1e-6; 100_000];
        weights[12_345] = 1.0;
        weights[54_321] = 0.5;
        let drawn: Vec<(usize, f64)> = drawn_postures(weights.len(), Some(&weights)).collect();
        assert!(drawn.len() <= MAX_DRAWN_POSTURES + 2, "{}", drawn.len());
        assert!(drawn.contains(&(12_345, 1.0)) && drawn.contains(&(54_321, 0.5)));
    }

    #[test]
    fn the_style_sheet_takes_its_colours_from_the_palette() {
        let css = include_str!("../../web/style.css");
        for (name, colour) in palette::CSS_PROPERTIES {
            let declared = css
                .lines()
                .find_map(|l| l.trim().strip_prefix(&format!("{name}:")))
                .unwrap_or_else(|| panic!("web/style.css declares no {name}"));
            assert_eq!(
                declared.trim().trim_end_matches(';'),
                colour.css(),
                "{name}"
            );
        }
    }

    fn view() -> View {
        View::fit(DVec2::splat(-130.0), DVec2::splat(130.0), [800, 600], 10.0)
    }

    /// The primitives drawn for `task` and `outcome` with `layers`, in order.
    fn drawn(task: &Task, outcome: &Outcome, layers: Layers) -> Vec<crate::render::Primitive> {
        scene(&input(task, outcome, &view(), layers)).primitives
    }

    /// The colours of the primitives drawn for `task` and `outcome` with `layers`, in order.
    fn drawn_colours(task: &Task, outcome: &Outcome, layers: Layers) -> Vec<Color> {
        drawn(task, outcome, layers)
            .iter()
            .map(|p| p.color)
            .collect()
    }

    fn input<'a>(
        task: &'a Task,
        outcome: &'a Outcome,
        view: &'a View,
        layers: Layers,
    ) -> ReachInput<'a> {
        ReachInput {
            task,
            outcome,
            time_ms: 0.0,
            layers,
            view,
            weights: None,
            focus: None,
            check: None,
            compared: None,
        }
    }

    /// A posture compared with (Fig. 20's TP) is drawn with the ghosts, the limb that would hit
    /// the obstacle dark red; none without it.
    #[test]
    fn a_compared_posture_marks_the_limb_that_would_hit() {
        let (task, outcome) = solved(include_str!("../../scenarios/figures/fig20-insoluble.json"));
        let (_, free) = solved(include_str!(
            "../../scenarios/figures/fig20-without-the-obstacle.json"
        ));
        let tp = free.plan.as_ref().unwrap().final_cycle().posture;
        let view = view();
        let layers = Layers {
            ghosts: true,
            ..Layers::NONE
        };
        let red = |compared| {
            let shown = ReachInput {
                compared,
                ..input(&task, &outcome, &view, layers)
            };
            let drawn = scene(&shown);
            drawn
                .primitives
                .iter()
                .filter(|p| p.color == palette::COLLISION)
                .count()
        };
        assert_eq!(red(None), 0);
        assert!(red(Some(tp)) >= 3, "the forearm, its band and its cross");
    }

    /// Fig. 15's tried via points, V1 and V2, are drawn over the figure, whose elbow passes
    /// over them, each filled with the paper's colour; the movements tried stay under it.
    #[test]
    fn the_tried_via_points_are_drawn_over_the_figure_and_the_via_line() {
        let (task, outcome) = solved(include_str!(
            "../../scenarios/figures/fig15-moving-the-via-point.json"
        ));
        let layers = Layers {
            attempts: true,
            figure: true,
            ..Layers::NONE
        };
        let colours = drawn_colours(&task, &outcome, layers);
        let last_limb = colours.iter().rposition(|&c| c == LIMB).unwrap();
        let first_limb = colours.iter().position(|&c| c == LIMB).unwrap();
        let avoidance = outcome.avoidance.as_ref().unwrap();
        let settled = avoidance.via_steps[0].via.point;
        // V1 and V2's movements; V3's, which the reach settled on, are drawn solid.
        let tried = avoidance.attempts.iter();
        let tried = tried
            .filter(|a| a.via.point.distance(settled) > 1e-9)
            .count();
        assert!(tried > 0 && tried < avoidance.attempts.len());
        let after = colours[last_limb..]
            .iter()
            .filter(|&&c| c == palette::ATTEMPT);
        assert_eq!(
            after.count(),
            tried,
            "a diamond per movement tried, over the figure"
        );
        let before = colours[..first_limb]
            .iter()
            .filter(|&&c| c == palette::ATTEMPT);
        assert!(before.count() > tried, "the movements' dots under it");
        let filled = colours[last_limb..].windows(2);
        let filled = filled.filter(|w| w == &[BACKGROUND, palette::ATTEMPT]);
        assert_eq!(filled.count(), tried, "each filled with the paper's colour");
        let with_line = Layers {
            construction: true,
            ..layers
        };
        let colours = drawn_colours(&task, &outcome, with_line);
        let line = colours.iter().rposition(|&c| c == palette::CONSTRUCTION);
        let last_fill = colours.iter().rposition(|&c| c == BACKGROUND).unwrap();
        let first_diamond = last_fill + 2 - tried * 2;
        assert_eq!(colours[first_diamond], BACKGROUND);
        assert!(
            line.unwrap() < first_diamond,
            "the via line under the diamonds"
        );
    }

    /// Each obstacle is filled under the figure and the target and edged over them: Fig. 20's
    /// small obstacle lies half under the target's ring, and its edge must still be seen whole.
    #[test]
    fn an_obstacles_edge_is_drawn_over_the_figure_and_the_target() {
        let (task, outcome) = solved(include_str!(
            "../../scenarios/figures/fig16-small-obstacle.json"
        ));
        let layers = Layers {
            obstacles: true,
            figure: true,
            target: true,
            ..Layers::NONE
        };
        let drawn = drawn(&task, &outcome, layers);
        let at = |p: &crate::render::Primitive| match p.shape {
            Shape::Capsule { a, .. } => a,
            Shape::Rect { center, .. } => center,
        };
        let Obstacle::Circle { center, .. } = task.obstacles[0] else {
            panic!("a circle");
        };
        let edges: Vec<usize> = (0..drawn.len())
            .filter(|&k| drawn[k].color == palette::OBSTACLE_EDGE && drawn[k].outline > 0.0)
            .filter(|&k| at(&drawn[k]).distance(center) < 1e-9)
            .collect();
        assert_eq!(edges.len(), task.obstacles.len(), "one edge each");
        let fill = drawn
            .iter()
            .position(|p| p.color == palette::OBSTACLE)
            .unwrap();
        let first_limb = drawn.iter().position(|p| p.color == LIMB).unwrap();
        let last_limb = drawn.iter().rposition(|p| p.color == LIMB).unwrap();
        let last_target = drawn
            .iter()
            .rposition(|p| p.color == palette::TARGET)
            .unwrap();
        assert!(fill < first_limb, "filled under the figure");
        assert!(
            edges[0] > last_limb && edges[0] > last_target,
            "edged over it"
        );
    }

    /// Fig. 3's few stored postures are drawn whole, and their hands, the dots sized by weight,
    /// over the target's ring, which lies over A's and B's hands, a few centimetres from it.
    #[test]
    fn a_few_stored_postures_are_drawn_whole_over_the_figure_and_the_target() {
        let (task, outcome) = solved(include_str!(
            "../../scenarios/figures/fig03-task-demands.json"
        ));
        let layers = Layers {
            knowledge: true,
            target: true,
            ..Layers::NONE
        };
        // Each posture drawn whole over the figure, which ends on B's limbs, and the target.
        let with_figure = Layers {
            figure: true,
            ..layers
        };
        let drawn = drawn(&task, &outcome, with_figure);
        let last_target = drawn
            .iter()
            .rposition(|p| p.color == palette::TARGET)
            .unwrap();
        for posture in task.knowledge.postures() {
            let hand = task.body.contact(posture, &task.contact);
            let over = drawn[last_target..].iter().any(|p| {
                let at = matches!(p.shape, Shape::Capsule { a, b, .. } if a == b && a.distance(hand) < 1e-9);
                at && p.color == palette::KNOWLEDGE
            });
            assert!(over, "every hand over the target");
        }
        let last_limb = drawn.iter().rposition(|p| p.color == LIMB).unwrap();
        let ghosts = drawn[last_limb..].iter().filter(|p| {
            let ghost = FigureStyle::ghost(palette::KNOWLEDGE);
            ghost.limbs.contains(&p.color) && p.outline == 0.0
        });
        assert!(
            ghosts.count() >= 3 * task.knowledge.len(),
            "three limbs each over it"
        );
        assert!(
            !drawn[..last_limb]
                .iter()
                .any(|p| p.color == palette::KNOWLEDGE)
        );
        // A large knowledge base's dots stay under it, where 600 would hide it.
        let (task, outcome) = solved(include_str!(
            "../../scenarios/figures/fig04-hand-locations.json"
        ));
        let colours = drawn_colours(&task, &outcome, layers);
        let first_target = colours.iter().position(|&c| c == palette::TARGET).unwrap();
        assert!(!colours[first_target..].contains(&palette::KNOWLEDGE));
    }

    #[test]
    fn the_beams_run_from_the_hands_through_the_tangent_points_the_model_found() {
        let (task, outcome) = solved(include_str!(
            "../../scenarios/figures/fig11-via-line-circle.json"
        ));
        let Obstacle::Circle { center, radius } = task.obstacles[0] else {
            panic!("Fig. 11's first panel has a circle")
        };
        let view = view();
        let only = Layers {
            construction: true,
            ..Layers::NONE
        };
        let drawn = scene(&input(&task, &outcome, &view, only));
        let lines: Vec<(DVec2, DVec2)> = drawn
            .primitives
            .iter()
            .filter_map(|p| match p.shape {
                Shape::Capsule { a, b, .. } if a != b => Some((a, b)),
                _ => None,
            })
            .collect();
        let steps = &outcome.avoidance.as_ref().unwrap().via_steps;
        assert!(!steps.is_empty(), "Fig. 11 has a via point");
        for step in steps {
            let via = &step.via;
            let start_hand = task.body.contact(&task.start, &task.contact);
            assert!(via.hands[0].distance(start_hand) < 1e-9 || steps.len() > 1);
            for (hand, touch) in via.hands.into_iter().zip(via.touching.unwrap()) {
                // Tangent: on the circle, and the radius there square to the beam.
                assert!((touch.distance(center) - radius).abs() < 1e-9);
                assert!((touch - hand).dot(touch - center).abs() < 1e-6);
                let beam = lines
                    .iter()
                    .find(|(a, _)| *a == hand)
                    .expect("a beam from the hand");
                let along = distance_to_segment(touch, beam.0, beam.1);
                assert!(
                    along < 1e-9,
                    "the beam passes through its tangent point: {along}"
                );
                let x = via.intersection.unwrap();
                assert!(
                    distance_to_segment(x, beam.0, beam.1) < 1e-9,
                    "and reaches the intersection"
                );
            }
        }
    }

    #[test]
    fn the_scene_reports_the_layers_that_drew_something() {
        let view = view();
        let (free, planned) = solved("{}");
        let (_, drawn) = drawn_scene(&input(&free, &planned, &view, Layers::ALL));
        assert!(drawn.knowledge && drawn.path && drawn.figure && drawn.scale && drawn.angles);
        assert!(
            !(drawn.obstacles
                || drawn.construction
                || drawn.classes
                || drawn.within
                || drawn.truth),
            "nothing to draw without obstacles or a check: {drawn:?}"
        );
        let (task, outcome) = solved(include_str!(
            "../../scenarios/figures/fig09-partitioning.json"
        ));
        let classes = Layers {
            classes: true,
            ..Layers::FIRST
        };
        let (_, drawn) = drawn_scene(&input(&task, &outcome, &view, classes));
        assert!(drawn.obstacles && drawn.construction && drawn.classes);
        assert!(!drawn.angles && !drawn.attempts, "layers off are not drawn");
    }

    #[test]
    fn the_figure_follows_the_time() {
        let (_, outcome) = solved("{}");
        let t = &outcome.trajectory;
        assert_eq!(t.sample_at(-5.0).unwrap().t_ms, 0.0);
        assert_eq!(t.sample_at(1e9).unwrap().t_ms, t.duration_ms());
        let middle = t.sample_at(t.duration_ms() / 2.0).unwrap();
        assert!(middle.t_ms <= t.duration_ms() / 2.0);
    }
}
