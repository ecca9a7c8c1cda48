//! A figure on the canvas: its panels side by side, each in its own viewport under a title
//! band, the labels that name what is drawn (panel titles, the target T, via points V1,
//! V2, …, the stored postures A, B, C with their weights, "above"/"below" on the JTO line,
//! the joint angles, the scale bar's length, the configuration-space panel's axes) and the
//! legend of the layers drawn. Labels are plain data — a text and a position in CSS pixels from the
//! canvas's top-left corner, computed here from the model's coordinates — which the shell
//! places as HTML text over the canvas: crisp at any zoom and device pixel ratio, selectable,
//! and read by screen readers, with no glyph atlas to build (docs/model.md §9).

use glam::DVec2;

use crate::model::avoidance::{Avoidance, Stage};
use crate::model::check::{Check, Closest};
use crate::model::obstacle::{Collider, Hit, distance_to_segment};
use crate::model::task::Outcome;
use crate::model::{Body, Joints, Posture, Task, math};
use crate::render::annotate::{self, SCALE_BAR_CM};
use crate::render::layer::{LAYERS, Layer, Mark};
use crate::render::reach::{self, Handle, Layers, NAMED_POSTURES, palette};
use crate::render::scene::{FINGERTIP, FigureStyle, SCENERY, Scene};
use crate::render::{Color, View};

/// The height of the title band above the panels, in CSS pixels.
pub const TITLE_CSS_PX: f64 = 28.0;

/// What a label names, which the shell gives as its class (`label-<kind>`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LabelKind {
    /// A panel's title.
    Title,
    /// A point of the reach: the target T, a via point V1, V2, ….
    Point,
    /// A movement's delay (Fig. 14), "20 %": joined to its path by a leader line wherever it
    /// lies off it, as a posture's name is, since the paths tried lie a few pixels apart.
    Delay,
    /// A stored posture with its weight (Fig. 3).
    Posture,
    /// "above" on a JTO line (Fig. 9), on the side of the stored postures drawn as discs.
    Above,
    /// "below" on a JTO line, on the side of the stored postures drawn as diamonds.
    Below,
    /// Fig. 9's example posture above the JTO line, "A: above", underlined as "above" is.
    ExampleAbove,
    /// Fig. 9's example posture below it, "B: below (arm crosses)", underlined as "below" is.
    ExampleBelow,
    /// A joint angle's value (Fig. 2), in the panel's top-left corner.
    Angle,
    /// A joint angle's name at its arc.
    AngleTag,
    /// The scale bar's length.
    Scale,
    /// An axis's name or the end of its range.
    Axis,
}

impl LabelKind {
    pub fn name(self) -> &'static str {
        match self {
            Self::Title => "title",
            Self::Point => "point",
            Self::Delay => "delay",
            Self::Posture => "posture",
            Self::Above => "above",
            Self::Below => "below",
            Self::ExampleAbove => "example-above",
            Self::ExampleBelow => "example-below",
            Self::Angle => "angle",
            Self::AngleTag => "angle-tag",
            Self::Scale => "scale",
            Self::Axis => "axis",
        }
    }

    /// Whether a name of this kind starts at its `at` (web/style.css: a posture's weight, an
    /// angle's value); the others are centred on it.
    pub fn starts_at_point(self) -> bool {
        matches!(self, Self::Posture | Self::Angle)
    }
}

/// A text drawn over the canvas at `at` (CSS pixels from the canvas's top-left corner).
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    pub text: String,
    pub at: [f64; 2],
    pub kind: LabelKind,
    /// The point it names, for the names placed where the room is, away from it: a thin line
    /// joins the two where the name lies far from it ([`Label::leader_line`]).
    pub leader: Option<[f64; 2]>,
}

/// How far (CSS px) a name's box may lie from the point it names without a leader line (24 px
/// left Fig. 16's V1 30 px under its diamond, by the hip, with nothing to say whose it was).
const LEADER_AFTER_PX: f64 = 12.0;
/// How far (CSS px) a stored posture's name may lie from its hand without one, or a delay's
/// from its path: Fig. 3's hands, and Fig. 14's paths, lie a few pixels apart, and only the
/// line says which name is whose.
const POSTURE_LEADER_AFTER_PX: f64 = 6.0;

impl Label {
    /// This label, naming `point`.
    fn pointing(self, point: [f64; 2]) -> Self {
        Self {
            leader: Some(point),
            ..self
        }
    }

    /// The centre of its box (CSS px): `at`, or half its width right of it for a name that
    /// starts there.
    pub fn centre(&self) -> [f64; 2] {
        let shift = if self.kind.starts_at_point() {
            half_width(&self.text)
        } else {
            0.0
        };
        [self.at[0] + shift, self.at[1]]
    }

    /// The leader line from the point it names to the nearest point of its box, where the box
    /// lies more than [`LEADER_AFTER_PX`] from the point (a crowded corner: Fig. 20's names).
    pub fn leader_line(&self) -> Option<[[f64; 2]; 2]> {
        let point = DVec2::from(self.leader?);
        let half = DVec2::from(name_half(&self.text));
        let at = DVec2::from(self.centre());
        let end = point.clamp(at - half, at + half);
        let after = match self.kind {
            LabelKind::Posture | LabelKind::Delay => POSTURE_LEADER_AFTER_PX,
            // Always joined to its line (`side_leader`).
            LabelKind::Above | LabelKind::Below => 0.0,
            _ => LEADER_AFTER_PX,
        };
        (end.distance(point) > after).then_some([point.to_array(), end.to_array()])
    }
}

/// The viewports of `count` panels in a canvas of `size` physical pixels, each below a title
/// band of `title_px`: (x, y, width, height) each. The panels fill a grid of rows and columns,
/// each with its own title band: side by side on a wide canvas, one under another on a phone
/// held upright, two by two where that shows more (three panels on a phone). The grid chosen is
/// the one in which a drawing of `aspect` (width over height) fits largest; a last row with
/// fewer panels is centred.
pub fn panel_rects(count: usize, size: [u32; 2], title_px: u32, aspect: f64) -> Vec<[u32; 4]> {
    let count = count.max(1) as u32;
    let [width, height] = size;
    let aspect = if aspect.is_finite() && aspect > 0.0 {
        aspect
    } else {
        1.0
    };
    let cell = |columns: u32| {
        let rows = count.div_ceil(columns);
        let title = title_px.min((height / rows).saturating_sub(1));
        [
            (width / columns).max(1),
            (height / rows).saturating_sub(title).max(1),
            title,
        ]
    };
    let fitted = |columns: u32| {
        let [w, h, _] = cell(columns);
        f64::from(w).min(f64::from(h) * aspect)
    };
    let columns = (1..=count)
        .rev()
        .max_by(|&a, &b| fitted(a).total_cmp(&fitted(b)))
        .unwrap_or(1);
    let [w, h, title] = cell(columns);
    (0..count)
        .map(|i| {
            let (row, column) = (i / columns, i % columns);
            let in_row = columns.min(count - row * columns);
            let indent = (width - in_row * w) / 2 * u32::from(in_row < columns);
            [indent + column * w, row * (h + title) + title, w, h]
        })
        .collect()
}

/// The margin (cm) around what a panel framed on its obstacle shows.
const FRAME_MARGIN_CM: f64 = 3.0;

/// The world box (cm, `min`..`max`) that a panel framed on its obstacle shows (Fig. 11, 17):
/// the obstacles' bounding circles' boxes, the hand path, the target and each via point's
/// construction (the beams' tangent points, where the beams meet and the via point), with
/// [`FRAME_MARGIN_CM`] around them.
pub fn obstacle_frame(task: &Task, outcome: &Outcome) -> (DVec2, DVec2) {
    bounds(&obstacle_points(task, outcome))
}

/// The world box (cm) that a figure's panel shows unless it is framed on its obstacle: all it
/// draws, that is the seat, the figure at every sample of its movement, the target, the
/// obstacles, the via postures and each via point's construction, the straight move where it
/// is drawn and the stored hand locations where they are drawn, with [`FRAME_MARGIN_CM`]
/// around them. Framed so, the figure fills its panel; the whole work-space left most of a
/// panel empty, above and behind the seated figure.
pub fn content_frame(task: &Task, outcome: &Outcome, layers: &Layers) -> (DVec2, DVec2) {
    let body = &task.body;
    let mut points = obstacle_points(task, outcome);
    points.extend(body.scenery());
    for sample in &outcome.trajectory.samples {
        points.extend(sample.joints.0);
    }
    for step in outcome.avoidance.iter().flat_map(|a| &a.via_steps) {
        points.extend(body.joints(&step.posture).0);
    }
    if layers.straight
        && let Some((straight, _)) = outcome.avoidance.as_ref().and_then(|a| a.straight.as_ref())
    {
        points.extend(straight.samples.iter().flat_map(|s| s.joints.0));
    }
    if layers.knowledge {
        let stored = task.knowledge.postures().iter();
        points.extend(stored.map(|p| body.contact(p, &task.contact)));
    }
    bounds(&points)
}

/// The world box (cm) that a panel framed on its via points shows (Fig. 15): the target, the
/// obstacles' bounding circles' boxes and every via point tried, each with its construction,
/// with [`FRAME_MARGIN_CM`] around them. The hand paths run on beyond it, down to the start.
pub fn via_frame(task: &Task, outcome: &Outcome) -> (DVec2, DVec2) {
    let mut points = construction_points(task, outcome);
    let tried = outcome.avoidance.iter().flat_map(|a| &a.attempts);
    points.extend(tried.map(|a| a.via.point));
    bounds(&points)
}

/// What a panel framed on its obstacle must show: the hand path, the target, the obstacles'
/// bounding circles' boxes and each via point's construction.
fn obstacle_points(task: &Task, outcome: &Outcome) -> Vec<DVec2> {
    let mut points = construction_points(task, outcome);
    points.extend(outcome.trajectory.samples.iter().map(|s| s.contact));
    points
}

/// The target, the obstacles' bounding circles' boxes and each via point's construction.
fn construction_points(task: &Task, outcome: &Outcome) -> Vec<DVec2> {
    let mut points = vec![task.target];
    for obstacle in &task.obstacles {
        let reach = DVec2::splat(obstacle.bounding_radius());
        points.extend([obstacle.center() - reach, obstacle.center() + reach]);
    }
    for step in outcome.avoidance.iter().flat_map(|a| &a.via_steps) {
        let via = &step.via;
        points.push(via.point);
        points.extend(via.intersection);
        points.extend(via.touching.into_iter().flatten());
    }
    points
}

/// The box around `points`, with [`FRAME_MARGIN_CM`] on every side.
fn bounds(points: &[DVec2]) -> (DVec2, DVec2) {
    let min = points.iter().fold(DVec2::INFINITY, |m, p| m.min(*p));
    let max = points.iter().fold(DVec2::NEG_INFINITY, |m, p| m.max(*p));
    let margin = DVec2::splat(FRAME_MARGIN_CM);
    (min - margin, max + margin)
}

/// What one panel shows: its task and planned outcome, in its view, inside its viewport.
pub struct PanelShown<'a> {
    pub title: &'static str,
    pub task: &'a Task,
    pub outcome: &'a Outcome,
    pub view: View,
    pub rect: [u32; 4],
    /// Another panel's target posture drawn here too, named TP (Fig. 20).
    pub compared: Option<Posture>,
    /// The ground-truth check drawn here: the live task's, in its own panel only (Fig. 20's
    /// second panel, the task without the obstacle, must not show the first's A and B).
    pub check: Option<&'a Check>,
}

impl PanelShown<'_> {
    /// Where the world point (cm) lies in the canvas, in CSS pixels; `pixel_ratio` turns the
    /// view's physical pixels into CSS pixels.
    fn css(&self, pixel_ratio: f64) -> impl Fn(DVec2) -> [f64; 2] + '_ {
        let [x, y] = [self.rect[0], self.rect[1]].map(f64::from);
        move |world: DVec2| {
            let px = self.view.to_px(world);
            [(x + px.x) / pixel_ratio, (y + px.y) / pixel_ratio]
        }
    }
}

/// The labels of one panel, for the layers shown, at the time `time_ms`; `pixel_ratio` turns
/// the view's physical pixels into CSS pixels.
pub fn panel_labels(
    panel: &PanelShown,
    layers: Layers,
    time_ms: f64,
    pixel_ratio: f64,
) -> Vec<Label> {
    let [x, y, w, h] = panel.rect.map(f64::from);
    let css = panel.css(pixel_ratio);
    let mut labels = vec![Label {
        text: panel.title.to_owned(),
        at: [
            (x + w / 2.0) / pixel_ratio,
            y / pixel_ratio - TITLE_CSS_PX / 2.0,
        ],
        kind: LabelKind::Title,
        leader: None,
    }];
    let px = 1.0 / panel.view.scale;
    let extremes = panel
        .check
        .filter(|_| layers.truth)
        .map_or_else(Vec::new, extreme_postures);
    let compared = panel.compared.filter(|_| layers.ghosts);
    let stored = panel.task.knowledge.postures();
    let whole = (layers.knowledge && stored.len() <= NAMED_POSTURES).then_some(stored);
    // Fig. 9's example postures A and B, drawn with the classes.
    let examples = layers.classes.then(|| annotate::class_examples(panel.task));
    let also: Vec<Posture> = (extremes.iter().map(|(_, c)| c.posture))
        .chain(compared)
        .chain(whole.into_iter().flatten().copied())
        .chain(examples.flatten().into_iter().flatten())
        .collect();
    let room = Room::of(panel, layers, pixel_ratio, &also);
    // The scale bar's length first, where the bar stands: the names placed after keep off it
    // (Fig. 17's "upper arm would hit" ran into "10 cm").
    if layers.scale {
        let [a, b] = annotate::scale_bar(&panel.view, panel.task, panel.outcome);
        let [x, y] = css(a.lerp(b, 0.5));
        labels.push(Label {
            text: format!("{SCALE_BAR_CM:.0} cm"),
            at: [x, y - 8.0 / pixel_ratio - 8.0],
            kind: LabelKind::Scale,
            leader: None,
        });
    }
    let point = point_label;
    if layers.target {
        // Between two of the ring's ticks, just outside the ring (12 px), off the obstacles.
        let at = room.beside(
            css(panel.task.target),
            (14.0 + reach::target_growth_px(panel.view.scale)) / pixel_ratio + 6.0,
            POINT_HALF,
            &[],
        );
        labels.push(point("T".to_owned(), at));
    }
    // Fig. 9's example postures before the JTO line's sides, which then keep off their names
    // and leader lines ("above" by B's shoulder had pushed B's name out across it).
    if layers.classes {
        labels.extend(class_example_labels(panel, &css, &room, &labels));
    }
    if let (true, Some(avoidance)) = (layers.construction, &panel.outcome.avoidance) {
        let points: Vec<[f64; 2]> = via_points(avoidance, layers.attempts)
            .map(|(_, p)| css(p))
            .collect();
        let named: Vec<[f64; 2]> = labels.iter().skip(1).map(|l| l.at).collect();
        let row = layers
            .attempts
            .then(|| room.via_names(&points, &named))
            .flatten();
        let mut taken: Vec<[f64; 2]> = Vec::new();
        for (i, &p) in points.iter().enumerate() {
            let at = row.as_ref().map_or_else(
                || {
                    let at = room.beside(p, 5.0 / pixel_ratio + 6.0, POINT_HALF, &taken);
                    clear_of(at, &mut taken, 22.0)
                },
                |row| row[i],
            );
            labels.push(point(format!("V{}", i + 1), at).pointing(p));
        }
        let sides = side_labels(avoidance, px * pixel_ratio, &css, &labels, &room);
        labels.extend(sides);
    }
    if let (true, Some(avoidance)) = (layers.attempts, &panel.outcome.avoidance) {
        let delays = delay_labels(panel, avoidance, &css, &labels, &room);
        labels.extend(delays);
    }
    if let (true, Some(avoidance)) = (layers.straight, &panel.outcome.avoidance) {
        let width_css = w / pixel_ratio;
        labels.extend(collision_label(
            panel,
            avoidance,
            &css,
            (&room, width_css),
            &labels,
        ));
    }
    // Fig. 20's A and B before TP, which then keeps off their names and leader lines: named
    // after it, B's name was pushed out across TP's or onto a limb.
    let named = truth_labels(panel, &extremes, &css, &room, &labels);
    labels.extend(named);
    if layers.ghosts {
        let width_css = w / pixel_ratio;
        labels.extend(compared_label(panel, &css, (&room, width_css), &labels));
    }
    if layers.knowledge {
        let names = named_postures(panel, &css, (w / pixel_ratio, pixel_ratio), &room, &labels);
        labels.extend(names);
    }
    if layers.angles {
        let sample = panel.outcome.trajectory.sample_at(time_ms);
        let posture = sample.map_or(panel.task.start, |s| s.posture);
        let corner = [x / pixel_ratio, y / pixel_ratio];
        labels.extend(angle_labels(
            panel.task,
            &posture,
            (px, pixel_ratio),
            corner,
            &css,
            &room,
        ));
    }
    // Only what lies in the panel is named: framed on its obstacle (Fig. 11, 17), a JTO line's
    // "above" and "below" may lie beyond its edge, over the panel beside.
    let [left, top, right, bottom] = [x, y, x + w, y + h].map(|v| v / pixel_ratio);
    labels.retain(|l| {
        let inside = (left..right).contains(&l.at[0]) && (top..bottom).contains(&l.at[1]);
        l.kind == LabelKind::Title || inside
    });
    keep_inside(&mut labels, [left, right]);
    labels
}

/// Moves each name of a point, a posture or a side within `[left, right]` (CSS px), so that a
/// long one near the panel's side ("B = target posture", Fig. 9's B) is not cut at the edge of
/// the canvas or run over the panel beside. Names of postures start at their point
/// (web/style.css); the others are centred on it.
fn keep_inside(labels: &mut [Label], [left, right]: [f64; 2]) {
    let moved = [
        LabelKind::Point,
        LabelKind::Posture,
        LabelKind::Above,
        LabelKind::Below,
        LabelKind::ExampleAbove,
        LabelKind::ExampleBelow,
    ];
    for label in labels.iter_mut().filter(|l| moved.contains(&l.kind)) {
        let half = half_width(&label.text) + 2.0;
        let (low, high) = match label.kind {
            LabelKind::Posture => (left, right - 2.0 * half),
            _ => (left + half, right - half),
        };
        if low < high {
            label.at[0] = label.at[0].clamp(low, high);
        }
    }
}

/// Half the width and height (CSS px) of a name's box: [`half_width`], and 8 px a line.
fn name_half(text: &str) -> [f64; 2] {
    [half_width(text), 8.0 * text.lines().count().max(1) as f64]
}

/// Half the width (CSS px) of a name set in 12 px text, about 7 px a character, on its longest
/// line (a name may take two: Fig. 20's "B = target posture" and its miss).
fn half_width(text: &str) -> f64 {
    let longest = text.lines().map(|l| l.chars().count()).max().unwrap_or(0);
    3.5 * longest as f64
}

/// A name already placed, as the wide names placed after it keep off it: its centre, half
/// its size (CSS px, [`name_half`]) and its leader line, if it has one (Fig. 20's "A" lay
/// across TP's).
#[derive(Clone, Copy)]
struct Taken {
    at: [f64; 2],
    half: [f64; 2],
    leader: Option<Stroke>,
}

impl Taken {
    /// The name `text` centred at `at`.
    fn name(at: [f64; 2], text: &str) -> Self {
        Self {
            at,
            half: name_half(text),
            leader: None,
        }
    }

    /// `label`, by its centre, and its leader line.
    fn of(label: &Label) -> Self {
        Self {
            leader: Stroke::leader_of(label),
            ..Self::name(label.centre(), &label.text)
        }
    }

    /// Whether a name of half-size `half` at `p` meets this one, or its leader line: their
    /// boxes closer than `gap` across and up or down (a two-line name is twice as tall: Fig.
    /// 20's "B = target posture" lay 4 px under TP's name, and the two read as one).
    fn meets(&self, p: [f64; 2], half: [f64; 2], gap: [f64; 2]) -> bool {
        let reach = [
            half[0] + self.half[0] + gap[0],
            half[1] + self.half[1] + gap[1],
        ];
        overlap(self.at, p, reach) || self.leader.is_some_and(|l| l.meets(p, half))
    }
}

/// Whether the leader line from `point` to a name of half-size `half` centred at `centre`
/// ([`Stroke::leader`]) crosses any of the names `taken` (on a phone B's crossed TP's).
fn leader_crosses(taken: &[Taken], point: DVec2, centre: DVec2, half: [f64; 2]) -> bool {
    let leader = Stroke::leader(point, centre, half);
    taken.iter().any(|t| leader.meets(t.at, t.half))
}

/// Fig. 20's postures A and B, the check's closest collision-free postures above and below
/// the obstacle, named so, when the check found no path.
fn extreme_postures(check: &Check) -> Vec<(&'static str, Closest)> {
    let Some(extremes) = check.extremes.filter(|_| check.path.is_none()) else {
        return Vec::new();
    };
    [("A", extremes.above), ("B", extremes.below)]
        .into_iter()
        .filter_map(|(name, closest)| Some((name, closest?)))
        .collect()
}

/// Fig. 20's postures A and B (`extremes`), each named with how far it leaves the hand from T,
/// beside its elbow (where the two differ most), off the obstacle, the limbs drawn (theirs too)
/// and the names `named`: nearer its own elbow than the nearest other posture's drawn there
/// (TP's, the other extreme's, the start's: [`Room::name_away`]; A's name lay by TP's elbow),
/// else just beside it ([`Room::name_beside`]).
fn truth_labels(
    panel: &PanelShown,
    extremes: &[(&str, Closest)],
    css: &dyn Fn(DVec2) -> [f64; 2],
    room: &Room,
    named: &[Label],
) -> Vec<Label> {
    let planned = panel.outcome.plan.as_ref().map(|p| p.final_cycle().posture);
    let same = |posture: &Posture| {
        planned.is_some_and(|p| (0..3).all(|k| (p.0[k] - posture.0[k]).abs() < 3.0))
    };
    let mut taken: Vec<Taken> = named.iter().map(Taken::of).collect();
    let elbow_of = |posture: &Posture| css(panel.task.body.joints(posture).0[2]);
    let drawn = extremes.iter().map(|(_, c)| c.posture);
    let elbows: Vec<[f64; 2]> = drawn
        .chain(panel.compared)
        .chain([panel.task.start])
        .map(|p| elbow_of(&p))
        .collect();
    extremes
        .iter()
        .map(|&(name, Closest { posture, error, .. })| {
            // How far each leaves the hand from the target, to two decimals: beside the
            // acceptable distance (1.9 cm), a miss of 1.95 cm must not read as 1.9 or 2.0.
            let text = if same(&posture) {
                format!("{name} = target posture\n{error:.2} cm from T")
            } else {
                format!("{name}: {error:.2} cm from T")
            };
            let elbow = elbow_of(&posture);
            let d = |p: &&[f64; 2]| DVec2::from(**p).distance(DVec2::from(elbow));
            let others = elbows.iter().filter(|p| d(p) > 1.0);
            let nearest = others.min_by(|p, q| d(p).total_cmp(&d(q)));
            let away =
                nearest.and_then(|&from| room.name_away(elbow.into(), from.into(), &text, &taken));
            let at = away.unwrap_or_else(|| room.name_beside(elbow, &text, &taken));
            taken.push(Taken::name(at, &text));
            point_label(text, at).pointing(elbow)
        })
        .collect()
}

/// The straight move's first contact named at the segment it would hit, "forearm would hit"
/// (Fig. 10, 17: which body part is at risk), beside the segment's point nearest the obstacle
/// (in the panel even when it is framed close on the obstacle; [`Room::name_beside`]), on two
/// lines in a panel under [`NARROW_PANEL_CSS_PX`] wide (`width_css`): on a phone the one line
/// was nearly as wide as the panel, found no place clear of the figure, and lay on "below"
/// (Fig. 17).
fn collision_label(
    panel: &PanelShown,
    avoidance: &Avoidance,
    css: &dyn Fn(DVec2) -> [f64; 2],
    (room, width_css): (&Room, f64),
    named: &[Label],
) -> Option<Label> {
    let (trajectory, Some(collision)) = avoidance.straight.as_ref()? else {
        return None;
    };
    let sample = trajectory.samples.get(collision.sample)?;
    let text = format!(
        "{}{}would hit",
        collision.hit.segment_name(),
        line_break(width_css)
    );
    hit_label(
        panel,
        (&sample.joints, &collision.hit),
        text,
        (css, room),
        named,
    )
}

/// Fig. 20's TP, the posture of the panel this one compares with (the target without the
/// obstacle), named at the limb that would hit the obstacle here, "TP: forearm would hit" (on
/// two lines in a panel under [`NARROW_PANEL_CSS_PX`] wide, `width_css`: on a phone the one
/// line found no place by the target's crowded corner off the other names and their leader
/// lines), or at its hand if none would.
fn compared_label(
    panel: &PanelShown,
    css: &dyn Fn(DVec2) -> [f64; 2],
    (room, width_css): (&Room, f64),
    named: &[Label],
) -> Option<Label> {
    let (task, posture) = (panel.task, panel.compared?);
    let joints = task.body.joints(&posture);
    let Some(hit) = task.hit(&posture) else {
        let taken: Vec<Taken> = named.iter().map(Taken::of).collect();
        let at = room.name_beside(css(joints.fingertip()), "TP", &taken);
        return Some(point_label("TP".to_owned(), at));
    };
    let text = format!(
        "TP: {}{}would hit",
        hit.segment_name(),
        line_break(width_css)
    );
    hit_label(panel, (&joints, &hit), text, (css, room), named)
}

/// A panel narrower than this (CSS px), a phone's, sets its long names on two lines.
const NARROW_PANEL_CSS_PX: f64 = 420.0;

/// What parts a long name's two halves in a panel `width_css` wide: a new line in a panel
/// under [`NARROW_PANEL_CSS_PX`], else a space.
fn line_break(width_css: f64) -> &'static str {
    if width_css < NARROW_PANEL_CSS_PX {
        "\n"
    } else {
        " "
    }
}

/// `text` beside the point of the limb `hit` names (of the figure at `joints`) nearest the
/// obstacle it hits, off the names `named`.
fn hit_label(
    panel: &PanelShown,
    (joints, hit): (&Joints, &Hit),
    text: String,
    (css, room): (&dyn Fn(DVec2) -> [f64; 2], &Room),
    named: &[Label],
) -> Option<Label> {
    let segments = Collider::segments(&panel.task.body, joints, &panel.task.contact);
    let &(a, b) = segments.get(hit.segment)?;
    let touching = panel.task.obstacles.get(hit.obstacle)?.touching_point(a, b);
    let taken: Vec<Taken> = named.iter().map(Taken::of).collect();
    let at = room.name_beside(css(touching), &text, &taken);
    Some(point_label(text, at).pointing(css(touching)))
}

/// A name of a point of the reach (T, V1, a limb that would hit) at `at`.
fn point_label(text: String, at: [f64; 2]) -> Label {
    Label {
        text,
        at,
        kind: LabelKind::Point,
        leader: None,
    }
}

/// Fig. 9's two example postures named beside their shoulders ("A: above", and "B: below",
/// whose shoulder lies above the JTO line but whose arm crosses it), where the two ghosts stand
/// apart from each other and from the figure, each on the side away from the other's
/// ([`Room::name_away`], else [`Room::name_beside`]), apart from the names already placed
/// (`named`); each underlined in its side's colour and dash, as the ghost is
/// drawn, so that name and posture pair up even where the figures cross.
fn class_example_labels(
    panel: &PanelShown,
    css: &dyn Fn(DVec2) -> [f64; 2],
    room: &Room,
    named: &[Label],
) -> Vec<Label> {
    let Some(examples) = annotate::class_examples(panel.task) else {
        return Vec::new();
    };
    let mut taken: Vec<Taken> = named.iter().map(Taken::of).collect();
    let names = [
        ("A: above", LabelKind::ExampleAbove),
        ("B: below (arm crosses)", LabelKind::ExampleBelow),
    ];
    let shoulders = examples.map(|p| DVec2::from(css(panel.task.body.joints(&p).0[1])));
    shoulders
        .iter()
        .zip(shoulders.iter().rev())
        .zip(names)
        .map(|((&shoulder, &other), (text, kind))| {
            let at = room
                .name_away(shoulder, other, text, &taken)
                .unwrap_or_else(|| room.name_beside(shoulder.to_array(), text, &taken));
            taken.push(Taken::name(at, text));
            Label {
                text: text.to_owned(),
                at,
                kind,
                leader: None,
            }
            .pointing(shoulder.to_array())
        })
        .collect()
}

/// How far (CSS px) a name of a posture or a body part may go from its point, joined to it by
/// a leader line, to keep off the limbs, before it is placed on them.
const FREE_WITHIN_PX: f64 = 100.0;

/// The ways out from a point that its name is tried in, in order: the diagonals, up and right
/// first, then the axes, as far out.
const AROUND: [[f64; 2]; 8] = [
    [1.0, -1.0],
    [1.0, 1.0],
    [-1.0, -1.0],
    [-1.0, 1.0],
    [0.0, -1.4],
    [0.0, 1.4],
    [1.4, 0.0],
    [-1.4, 0.0],
];

/// Half the width and height (CSS px) of a point's name: T, V1, "20 %".
const POINT_HALF: [f64; 2] = [12.0, 8.0];
/// Half the width and height (CSS px) of "above" or "below".
const SIDE_HALF: [f64; 2] = [20.0, 10.0];

/// What a panel's names must keep off: its obstacles, which a name would hide (the thesis's
/// point is often where the figure passes them). Positions are CSS pixels of the canvas.
pub(crate) struct Room<'a> {
    panel: &'a PanelShown<'a>,
    /// The panel's top-left corner in the canvas (physical pixels).
    corner: DVec2,
    pixel_ratio: f64,
    /// What a name must keep off (CSS px), each as wide as it is drawn: the limbs and joints
    /// of the start, via and target postures and the seat, and, where their layers are on, the
    /// hand path, the strobe's postures and the straight move's posture at its contact.
    limbs: Vec<Stroke>,
    /// The JTO lines, the beams and the via-point lines as drawn, with the via-point
    /// construction, where there are at most
    /// [`CAREFUL_LINES`]: a name across one read as ending it (Fig. 10's "forearm would
    /// hit"), and one on it left no place on the line for the dot of a side's leader but
    /// under that name (Fig. 16's V1 on a phone).
    lines: Vec<Stroke>,
    /// The target's mark, with its layer, as a disc (CSS px) out to its ring: a side's leader
    /// line through it read as naming the target (Fig. 10's "above").
    target: Option<(DVec2, f64)>,
    /// The target's ticks, as the cross they lie on (CSS px): a name by one read as the
    /// target's (Fig. 10's V1), and a side's leader dot past one as on its line (Fig. 12's
    /// "below").
    ticks: Vec<Stroke>,
}

/// How far apart (CSS px) the points of a path are that a name keeps off ([`Stroke::along`]).
const STROKE_STEP_PX: f64 = 3.0;

/// A drawn line a name must keep off: its ends (CSS px; one point for a joint's disc) and how
/// far out from the line it is drawn.
#[derive(Clone, Copy)]
struct Stroke {
    ends: [DVec2; 2],
    half: f64,
}

impl Stroke {
    /// The leader line of `label`, if it has one, 1 px wide each side.
    fn leader_of(label: &Label) -> Option<Self> {
        let [a, b] = label.leader_line()?;
        Some(Self {
            ends: [a, b].map(DVec2::from),
            half: 1.0,
        })
    }

    /// The leader line from `point` to the nearest point of a name of half-size `half`
    /// centred at `centre`, as [`Label::leader_line`] draws it, 1 px wide each side.
    fn leader(point: DVec2, centre: DVec2, half: [f64; 2]) -> Self {
        let half_size = DVec2::from(half);
        Self {
            ends: [point, point.clamp(centre - half_size, centre + half_size)],
            half: 1.0,
        }
    }

    /// The stroke from world point `a` to `b` (a disc where they are one), `half` CSS px wide
    /// each side, where `css` puts them in the canvas.
    fn between(css: &dyn Fn(DVec2) -> [f64; 2], a: DVec2, b: DVec2, half: f64) -> Self {
        Self {
            ends: [a, b].map(|j| DVec2::from(css(j))),
            half,
        }
    }

    /// The strokes along `points` (CSS px), `half` wide each side, one from each point kept to
    /// the next: a point is kept [`STROKE_STEP_PX`] or more from the one kept before it (and the
    /// last always), and each stroke is wider by as far as the points it passes over lie from
    /// it, so that a name that met the line through the points still meets the strokes. A hand
    /// path has a sample a millisecond, under a pixel apart, and a stroke per sample cost each
    /// place a name was tried hundreds of tests (Fig. 14, in every frame of the movement).
    fn along(points: &[DVec2], half: f64) -> Vec<Self> {
        let mut kept: Vec<usize> = Vec::new();
        for (i, p) in points.iter().enumerate() {
            let last = kept.last().map(|&k| points[k]);
            if last.is_none_or(|l| l.distance(*p) >= STROKE_STEP_PX) {
                kept.push(i);
            }
        }
        if kept.last().is_some_and(|&k| k + 1 < points.len()) {
            kept.push(points.len() - 1);
        }
        kept.windows(2)
            .map(|pair| {
                let ends = [points[pair[0]], points[pair[1]]];
                let off = points[pair[0]..pair[1]]
                    .iter()
                    .map(|&p| distance_to_segment(p, ends[0], ends[1]))
                    .fold(0.0, f64::max);
                Self {
                    ends,
                    half: half + off,
                }
            })
            .collect()
    }

    /// Whether the stroke touches a name of half-size `half` centred at `at`: its line passes
    /// through the name's box grown by the stroke's half-width (the segment clipped to the box,
    /// an axis at a time).
    fn meets(&self, at: [f64; 2], half: [f64; 2]) -> bool {
        let [a, b] = self.ends.map(|p| p - DVec2::from(at));
        let grown = DVec2::from(half) + self.half;
        let (mut enter, mut leave) = (0.0_f64, 1.0_f64);
        for (from, span, limit) in [(a.x, b.x - a.x, grown.x), (a.y, b.y - a.y, grown.y)] {
            if span.abs() < 1e-12 {
                if from.abs() >= limit {
                    return false;
                }
                continue;
            }
            let (t0, t1) = ((-limit - from) / span, (limit - from) / span);
            enter = enter.max(t0.min(t1));
            leave = leave.min(t0.max(t1));
        }
        enter <= leave
    }
}

impl<'a> Room<'a> {
    /// The room for names in `panel` with `layers` drawn: off its [`limbs`] and those of
    /// the postures `also` drawn (Fig. 20's A and B).
    fn of(panel: &'a PanelShown<'a>, layers: Layers, pixel_ratio: f64, also: &[Posture]) -> Self {
        let mut segments = limbs(panel, layers, pixel_ratio);
        segments.extend(figure_strokes(
            panel,
            also,
            FigureStyle::GHOST_SCALE,
            pixel_ratio,
        ));
        segments.extend(marks(panel, layers, pixel_ratio));
        let css = panel.css(pixel_ratio);
        let target = layers.target.then(|| {
            let ring = reach::target_ring_px(panel.view.scale);
            (DVec2::from(css(panel.task.target)), ring / pixel_ratio)
        });
        let reach = reach::target_reach_px(panel.view.scale) / pixel_ratio;
        let ticks = target.map_or_else(Vec::new, |(at, _)| {
            let cross = [DVec2::X, DVec2::Y].map(|d| [at - d * reach, at + d * reach]);
            cross.map(|ends| Stroke { ends, half: 1.0 }).to_vec()
        });
        let mut lines = Vec::new();
        let careful = (panel.outcome.avoidance.as_ref())
            .filter(|a| layers.construction && a.sides.len() <= CAREFUL_LINES);
        if let Some(a) = careful {
            for (jto, _) in &a.sides {
                lines.push([jto.hip, jto.hip.lerp(jto.center, reach::JTO_DRAWN_TO)]);
            }
            // Each beam from its hand to where the two meet, and the via-point line from there
            // to the via point, as `reach::construction` draws them (a beam drawn on to its
            // touching point, where that lies past the meeting point, is kept off to there):
            // V1 lay across its via-point line (Figs 13, 15, 17, 18).
            for via in a.via_steps.iter().map(|step| &step.via) {
                if let (Some(_), Some(x)) = (via.touching, via.intersection) {
                    lines.extend([[via.hands[0], x], [via.hands[1], x], [x, via.point]]);
                }
            }
        }
        Self {
            panel,
            corner: DVec2::new(f64::from(panel.rect[0]), f64::from(panel.rect[1])),
            pixel_ratio,
            limbs: segments,
            lines: (lines.iter())
                .map(|&[a, b]| Stroke::between(&css, a, b, 1.0))
                .collect(),
            ticks,
            target,
        }
    }

    /// Whether the line from `a` to `b` (CSS px) passes over the target's mark.
    fn crosses_target(&self, a: DVec2, b: DVec2) -> bool {
        (self.target).is_some_and(|(at, ring)| distance_to_segment(at, a, b) < ring + 2.0)
    }

    /// Whether a name of half-size `half` centred at `at` lies inside the panel, off the
    /// obstacles, the limbs of the start, via and target postures, the seat ([`Self::open`]),
    /// the JTO lines, the beams and the via-point lines, and the target's ticks.
    fn free(&self, at: [f64; 2], half: [f64; 2]) -> bool {
        let meets = |line: &Stroke| line.meets(at, half);
        self.open(at, half) && !self.lines.iter().any(meets) && !self.by_ticks(at, half)
    }

    /// Whether a name of half-size `half` centred at `at` meets the target's ticks.
    fn by_ticks(&self, at: [f64; 2], half: [f64; 2]) -> bool {
        self.ticks.iter().any(|tick| tick.meets(at, half))
    }

    /// Whether a name (or a leader's dot) of half-size `half` centred at `at` lies inside the
    /// panel, off the obstacles, the limbs, the seat and, with their layers, the hand path
    /// and the marks, wherever it lies on a JTO line.
    fn open(&self, at: [f64; 2], half: [f64; 2]) -> bool {
        let on_limb = |stroke: &Stroke| stroke.meets(at, half);
        self.inside(at, half) && !self.limbs.iter().any(on_limb) && !self.covers_obstacle(at, half)
    }

    /// Whether a name of half-size `half` centred at `at` lies wholly inside the panel.
    fn inside(&self, at: [f64; 2], half: [f64; 2]) -> bool {
        let [x, y, w, h] = self.panel.rect.map(|v| f64::from(v) / self.pixel_ratio);
        at[0] - half[0] >= x
            && at[0] + half[0] <= x + w
            && at[1] - half[1] >= y
            && at[1] + half[1] <= y + h
    }

    /// Whether a name of half-size `half` centred at `at` would cover an obstacle: some point
    /// of a 5 × 3 grid over it lies within half a grid step of one.
    fn covers_obstacle(&self, at: [f64; 2], half: [f64; 2]) -> bool {
        let view = &self.panel.view;
        let near = half[0].max(half[1]) / 2.0 * self.pixel_ratio / view.scale;
        let grid = (0..=4).flat_map(|i| (0..=2).map(move |j| (f64::from(i), f64::from(j))));
        grid.into_iter().any(|(i, j)| {
            let css = DVec2::new(
                at[0] + half[0] * (i / 2.0 - 1.0),
                at[1] + half[1] * (j - 1.0),
            );
            let world = view.to_world(css * self.pixel_ratio - self.corner);
            self.panel
                .task
                .obstacles
                .iter()
                .any(|o| o.gap(world) < near)
        })
    }

    /// Where a name of half-size `half` goes beside a mark at `at`, `off` CSS px out
    /// diagonally: up and right, else the first of the other diagonals, then one and a half and
    /// twice as far out; else the first of the diagonals or the axes ([`AROUND`]) one to five
    /// times as far out; each time the first that is [free](Self::free) and meets no name in
    /// `taken`; else up and right.
    fn beside(&self, at: [f64; 2], off: f64, half: [f64; 2], taken: &[[f64; 2]]) -> [f64; 2] {
        let place = |[dx, dy]: [f64; 2], out: f64| [at[0] + dx * off * out, at[1] + dy * off * out];
        let near = [1.0, 1.5, 2.0]
            .into_iter()
            .flat_map(|out| AROUND[..4].iter().map(move |&way| (way, out)));
        let far = [1.0, 1.5, 2.0, 3.0, 4.0, 5.0]
            .into_iter()
            .flat_map(|out| AROUND.map(|way| (way, out)));
        near.chain(far)
            .map(|(way, out)| place(way, out))
            .find(|&p| self.free(p, half) && !taken.iter().any(|t| overlap(*t, p, [22.0, 14.0])))
            .unwrap_or_else(|| place(AROUND[0], 1.0))
    }

    /// The names of via points a clearance step apart (`points`, CSS px; Fig. 15's V1, V2,
    /// V3), each read as its own point's and none as its neighbour's, off the limbs as they are
    /// drawn wherever that fits: each name [nearest its own point](Self::own_places); else [in
    /// a row](Self::row_beside) beside their line, near it and then further out, joined to
    /// their points by leader lines (on a phone the figure's thick arm may cover every place
    /// near a point: Fig. 15's V2); else each joined to its own point from further out; else in
    /// a row near the line, where a limb may pass under a name. `None` for fewer than two
    /// points, or where none fits.
    fn via_names(&self, points: &[[f64; 2]], named: &[[f64; 2]]) -> Option<Vec<[f64; 2]>> {
        if points.len() < 2 {
            return None;
        }
        let near = [14.0, 24.0, 34.0, 46.0];
        self.own_places(points, named, false)
            .or_else(|| self.row_beside(points, named, &near, true))
            .or_else(|| self.row_beside(points, named, &[64.0, 84.0], true))
            .or_else(|| self.own_places(points, named, true))
            .or_else(|| self.row_beside(points, named, &near, false))
    }

    /// Each via point's name (`points`, CSS px) nearer its own point than any other: for each,
    /// the first place on a diagonal or an axis 14 to 56 px out that is [free](Self::free),
    /// meets no name in `named` or placed before, and is at most two thirds as far from its
    /// point as from any other; or, with `leaders`, where there is none, the nearest place 48 to
    /// 80 px out that is free, meets no name and covers no other point, and whose leader line
    /// passes 10 px or more from every other point and crosses no other name's line. `None`
    /// where some name has no such place.
    fn own_places(
        &self,
        points: &[[f64; 2]],
        named: &[[f64; 2]],
        leaders: bool,
    ) -> Option<Vec<[f64; 2]>> {
        let apart = [22.0, 14.0];
        let mut placed: Vec<[f64; 2]> = Vec::new();
        let mut lines: Vec<[DVec2; 2]> = Vec::new();
        for (i, p) in points.iter().enumerate() {
            let others: Vec<DVec2> = (points.iter().enumerate())
                .filter(|(j, _)| *j != i)
                .map(|(_, q)| DVec2::from(*q))
                .collect();
            let point = DVec2::from(*p);
            let open = |at: &[f64; 2]| {
                let meets = named.iter().chain(&placed).any(|t| overlap(*t, *at, apart));
                self.free(*at, POINT_HALF) && !meets
            };
            let own = |at: &[f64; 2]| {
                let d = DVec2::from(*at).distance(point);
                others
                    .iter()
                    .all(|q| d <= q.distance(DVec2::from(*at)) * 2.0 / 3.0)
            };
            let near = [10.0, 15.0, 20.0, 30.0, 40.0]
                .into_iter()
                .flat_map(|out| AROUND.map(|[dx, dy]| [p[0] + dx * out, p[1] + dy * out]))
                .find(|at| own(at) && open(at));
            let line = |at: &[f64; 2]| {
                let (at, half) = (DVec2::from(*at), DVec2::from(POINT_HALF));
                [point, point.clamp(at - half, at + half)]
            };
            let clear = |at: &[f64; 2]| {
                let grown = POINT_HALF.map(|h| h + 4.0);
                let covers = others.iter().any(|q| overlap(q.to_array(), *at, grown));
                let passes = others
                    .iter()
                    .any(|q| distance_to_segment(*q, line(at)[0], line(at)[1]) < 10.0);
                let crosses = lines.iter().any(|l| segments_cross(*l, line(at)));
                !covers && !passes && !crosses
            };
            // Ring by ring, so nearest first.
            let far = || {
                let mut far = [48.0, 64.0, 80.0].into_iter().flat_map(|out| {
                    (0..16).map(move |k| {
                        let turn = f64::from(k) * std::f64::consts::TAU / 16.0;
                        (point + DVec2::from_angle(turn) * out).to_array()
                    })
                });
                far.find(|at| open(at) && clear(at))
            };
            let at = near.or_else(|| leaders.then(far).flatten())?;
            lines.push(line(&at));
            placed.push(at);
        }
        Some(placed)
    }

    /// The names of via points a clearance step apart along their line (`points`, CSS px; Fig.
    /// 15's V1, V2, V3), in a row beside the line, each straight out from its own point, so
    /// that their order along the line reads at a glance: at the first distance in `outs`, on
    /// either side, where every name is [free](Self::free) (or, not `strict`, at least off the
    /// obstacles: a limb or the hand path may pass under a name) and meets no name in `named` or
    /// of the row; names closer together than a name's size go out alternately one step
    /// further. `None` where no such row fits.
    fn row_beside(
        &self,
        points: &[[f64; 2]],
        named: &[[f64; 2]],
        outs: &[f64],
        strict: bool,
    ) -> Option<Vec<[f64; 2]>> {
        let (first, last) = (DVec2::from(*points.first()?), DVec2::from(*points.last()?));
        let along = (last - first).try_normalize()?;
        let apart = [22.0, 14.0];
        let crowded = points.windows(2).any(|w| overlap(w[0], w[1], apart));
        let row = |normal: DVec2, out: f64| -> Vec<[f64; 2]> {
            let step = |i: usize| if crowded && i % 2 == 1 { 24.0 } else { 0.0 };
            let at = |(i, p): (usize, &[f64; 2])| DVec2::from(*p) + normal * (out + step(i));
            points
                .iter()
                .enumerate()
                .map(at)
                .map(|p| p.to_array())
                .collect()
        };
        let fits = |row: &Vec<[f64; 2]>| {
            row.iter().enumerate().all(|(i, p)| {
                let meets = named
                    .iter()
                    .chain(&row[..i])
                    .any(|t| overlap(*t, *p, apart));
                let room = if strict {
                    self.free(*p, POINT_HALF)
                } else {
                    self.inside(*p, POINT_HALF) && !self.covers_obstacle(*p, POINT_HALF)
                };
                room && !meets
            })
        };
        outs.iter()
            .flat_map(|&out| [along.perp(), -along.perp()].map(|normal| row(normal, out)))
            .find(fits)
    }

    /// Where a name `text` goes beside a point at `at` so that it is nearer `at` than `from`,
    /// another point it could be read as naming: out from `at` on the side away from `from`,
    /// straight away first and then up to 90° either side, near and then further out; the
    /// first place [free](Self::free) that meets no name in `taken`, `None` if none is.
    fn name_away(&self, at: DVec2, from: DVec2, text: &str, taken: &[Taken]) -> Option<[f64; 2]> {
        let half = name_half(text);
        let away = (at - from).try_normalize()?;
        let turns = [0.0_f64, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0];
        let places = [1.0, 1.5, 2.0].into_iter().flat_map(|out| {
            turns.map(|turn| {
                let way = DVec2::from_angle(turn.to_radians()).rotate(away);
                at + way * DVec2::new(half[0] + 8.0, half[1] + 8.0) * out
            })
        });
        // Off the other names, and its leader line across none of them.
        let apart = |p: &DVec2| {
            let meets = |t: &Taken| t.meets(p.to_array(), half, [8.0, 6.0]);
            !taken.iter().any(meets) && !leader_crosses(taken, at, *p, half)
        };
        places
            .filter(|p| p.distance(at) < p.distance(from))
            .find(|p| self.free(p.to_array(), half) && apart(p))
            .map(|p| p.to_array())
    }

    /// Where a name `text` (of a posture or a body part: wide) goes beside a point at `at`:
    /// its near end 10 px right of the point, else left of it, 18 px above or below it or on a
    /// diagonal, near and then a step further out (three times: 20 px across, 14 px up each); the
    /// first place [free](Self::free) that meets no name in `taken`, else the [nearest free
    /// place](Self::nearest_free_place) within [`FREE_WITHIN_PX`], else the first place beside
    /// it off the obstacles, else the nearest place in the panel off them.
    fn name_beside(&self, [x, y]: [f64; 2], text: &str, taken: &[Taken]) -> [f64; 2] {
        let half = name_half(text);
        let out = half[0] + 10.0;
        let ways = [
            [1.0, 0.0],
            [-1.0, 0.0],
            [0.0, -1.0],
            [0.0, 1.0],
            [1.0, -1.0],
            [1.0, 1.0],
            [-1.0, -1.0],
            [-1.0, 1.0],
        ];
        let places: Vec<[f64; 2]> = [0.0, 1.0, 2.0, 3.0]
            .into_iter()
            .flat_map(|step| {
                let (across, up) = (out + 20.0 * step, 18.0 + 14.0 * step);
                ways.map(|[dx, dy]| [x + dx * across, y + dy * up])
            })
            .collect();
        // A gap from the names beside, above and below, so that two do not read as one, and,
        // where there is such a place, a wider gap up and down (Fig. 20's TP and A, one over
        // the other 4 px apart, read as one name) and the leader line across none of them.
        let apart_by = |p: &[f64; 2], up: f64| !taken.iter().any(|t| t.meets(*p, half, [24.0, up]));
        let apart = |p: &[f64; 2]| apart_by(p, 4.0);
        let uncrossed = |p: &[f64; 2], up: f64| {
            apart_by(p, up) && !leader_crosses(taken, DVec2::new(x, y), DVec2::from(*p), half)
        };
        let clear = |up: f64| {
            let free = |p: &&[f64; 2]| self.free(**p, half) && uncrossed(p, up);
            places.iter().find(free).copied()
        };
        let off_obstacles =
            |p: &&[f64; 2]| !self.covers_obstacle(**p, half) && self.inside(**p, half) && apart(p);
        let near_and_free = || self.nearest_free_place([x, y], half, &|p| uncrossed(p, 4.0), true);
        let at = clear(10.0).or_else(|| clear(4.0)).or_else(near_and_free);
        at.or_else(|| places.iter().find(off_obstacles).copied())
            .or_else(|| self.nearest_free_place([x, y], half, &apart, false))
            .unwrap_or(places[0])
    }

    /// The place nearest `at`, on a 10 px grid over the panel, where a name of half-size
    /// `half` lies inside the panel, off the obstacles (and, `off_limbs`, [free](Self::free)
    /// and within [`FREE_WITHIN_PX`] and half its width of `at`), and is `apart` from the
    /// other names: for a name that no place beside its point can hold
    /// (crowded limbs by the target: Fig. 20's TP; an obstacle filling a close-up).
    fn nearest_free_place(
        &self,
        at: [f64; 2],
        half: [f64; 2],
        apart: &dyn Fn(&[f64; 2]) -> bool,
        off_limbs: bool,
    ) -> Option<[f64; 2]> {
        let [x, y, w, h] = self.panel.rect.map(|v| f64::from(v) / self.pixel_ratio);
        let (columns, rows) = ((w / 10.0) as u32, (h / 10.0) as u32);
        let grid = (0..=columns).flat_map(|i| (0..=rows).map(move |j| (i, j)));
        let d = |p: &[f64; 2]| (p[0] - at[0]).hypot(p[1] - at[1]);
        // Measured to the name's centre, so as far again as half a wide name: Fig. 17's "upper
        // arm would hit" found no place within 100 px clear of the figure, and lay on the torso.
        let within = if off_limbs {
            FREE_WITHIN_PX + half[0]
        } else {
            f64::INFINITY
        };
        let room = |p: &[f64; 2]| {
            let clear = self.inside(*p, half) && apart(p) && !self.covers_obstacle(*p, half);
            clear && (!off_limbs || self.free(*p, half))
        };
        grid.map(|(i, j)| [x + 10.0 * f64::from(i), y + 10.0 * f64::from(j)])
            .filter(|p| d(p) <= within && room(p))
            .min_by(|p, q| d(p).total_cmp(&d(q)))
    }
}

/// `at`, moved down a line at a time until it is clear of every label in `taken` (labels
/// `width` CSS pixels wide), which it joins: via points a clearance step apart, or stored
/// postures whose hands lie close, would otherwise have their names on top of each other
/// (Fig. 15, Fig. 3).
fn clear_of(mut at: [f64; 2], taken: &mut Vec<[f64; 2]>, width: f64) -> [f64; 2] {
    while taken.iter().any(|t| overlap(*t, at, [width, 14.0])) {
        at[1] += 15.0;
    }
    taken.push(at);
    at
}

/// "above" and "below" on either side of each JTO line (Fig. 9), 18 pixels out (else up to
/// [`SIDE_OFFSETS`]' last) from a point on the line from the hip to the obstacle: the first of
/// [`SIDE_PLACES`] where both names are [free](Room::free) (off the obstacles, the limbs drawn,
/// the hand path and the seat), meet neither each other nor a name already placed (`named`: T,
/// the via points) nor its leader line, and whose leader lines cross nothing drawn; else each
/// side at its own first such place; else at the nearest free place within
/// [`SIDE_FARTHEST_PX`] of the line on its side ([`own_side`]); else 60 % of the way and 18
/// pixels out; each with a leader line to a dot on its line ([`side_leader`]). In a view of
/// `px` cm per CSS pixel (per physical pixel, the offsets on a phone were half as far).
fn side_labels(
    avoidance: &Avoidance,
    px: f64,
    css: &dyn Fn(DVec2) -> [f64; 2],
    named: &[Label],
    room: &Room,
) -> Vec<Label> {
    let mut labels = Vec::new();
    let apart = |a: &[f64; 2], b: &[f64; 2]| !overlap(*a, *b, SIDE_HALF.map(|h| 2.0 * h + 4.0));
    let mut taken: Vec<Taken> = (named.iter())
        .filter(|l| l.kind != LabelKind::Title)
        .map(Taken::of)
        .collect();
    let careful = avoidance.sides.len() <= CAREFUL_LINES;
    // With more lines than that, the names of the sides keep off the names placed before
    // them only: each tried against every side's name too, they held the page (32 obstacles).
    let before = taken.len();
    for (jto, _) in &avoidance.sides {
        let seen = if careful { taken.len() } else { before };
        // Off the names placed and their leader lines, 24 px across and 4 px up or down from
        // a name (Fig. 9's "above", 10 px before "B: below (arm crosses)" on one line, read as
        // one name with it, and Fig. 16's "above", 16 px before "V2", as "above V2"), and
        // off what is drawn by 4 px more.
        let clear = |p: &[f64; 2]| {
            let on_name = taken[..seen]
                .iter()
                .any(|t| t.meets(*p, SIDE_HALF, [24.0, 4.0]));
            !on_name && room.free(*p, SIDE_HALF.map(|h| h + SIDE_KEEP_PX))
        };
        // The point `out` px from the line at fraction `f` of the way, on side `sign` (+1 above).
        let at = |f: f64, out: f64, sign: f64| {
            css(jto.hip.lerp(jto.center, f) + jto.above_normal() * (sign * out * px))
        };
        // Out by as much more as a tilted line comes nearer a name's box's corner than a level
        // one: 18 px out from a steep line, "above" lay across it (Figs 10, 11, 15 on a phone).
        let support = -side_measure(&at, 1.0, at(0.0, 0.0, 1.0)).2;
        let lean = (support - name_half("above")[1]).max(0.0);
        let away = |f: f64, out: f64, sign: f64| at(f, out + lean, sign);
        // Whether the leader line of a side's name at `p` has no fault worse than `most`
        // ([`SideLeader::fault`]).
        let leads = |sign: f64, p: &[f64; 2], taken: &[Taken], most: u8| {
            !careful || side_leader(&at, sign, *p, (room, taken)).fault <= most
        };
        // Each side's name at the first distance out that is clear, its leader line too.
        let side = |f: f64, sign: f64| {
            SIDE_OFFSETS
                .iter()
                .map(|&out| away(f, out, sign))
                .find(|p| clear(p) && leads(sign, p, &taken, 0))
        };
        let both = SIDE_PLACES.iter().find_map(|&f| {
            let (above, below) = (side(f, 1.0)?, side(f, -1.0)?);
            apart(&above, &below).then_some([above, below])
        });
        // Where no fraction fits both, each side's name on its own.
        let [above, below] = both.unwrap_or_else(|| {
            let (up, down) = (
                |p: &[f64; 2], most: u8| leads(1.0, p, &taken, most),
                |p: &[f64; 2], most: u8| leads(-1.0, p, &taken, most),
            );
            let (up, down): (Leads, Leads) = (&up, &down);
            let placing = (&away as _, &side as _, &clear as _);
            let above = own_side(1.0, placing, room, &|_| true, careful.then_some(up));
            let below = own_side(
                -1.0,
                placing,
                room,
                &|p| apart(p, &above),
                careful.then_some(down),
            );
            [above, below]
        });
        for (place, sign, text, kind) in [
            (above, 1.0, "above", LabelKind::Above),
            (below, -1.0, "below", LabelKind::Below),
        ] {
            let label = Label {
                text: text.to_owned(),
                at: place,
                kind,
                leader: side_leader(&at, sign, place, (room, &taken)).foot,
            };
            taken.push(Taken::of(&label));
            labels.push(label);
        }
    }
    labels
}

/// How far (CSS px) from its JTO line a side's name may lie, at most: farther, it seemed to
/// name something else (Fig. 9 on a laptop, where "above" lay by posture B's name).
const SIDE_FARTHEST_PX: f64 = 60.0;
/// How far a side's name may lie from its line where no place nearer is clear (a crowded
/// panel on a phone: Fig. 16's large obstacle), rather than on the obstacle or a via point.
const SIDE_LAST_RESORT_PX: f64 = 100.0;
/// How far out from the line (CSS px) a side's name is tried last of all, before it is put on
/// whatever lies 18 px out.
const SIDE_FAR_OFFSETS: [f64; 4] = [70.0, 90.0, 110.0, 130.0];

/// How far (CSS px) a side's name keeps off the limbs, the seat, the hand path and the
/// obstacles, beyond its box: Fig. 9's "above", 3 px from the winning figure's shoulder, read
/// as naming that figure (the "below" posture).
const SIDE_KEEP_PX: f64 = 4.0;

/// The place of the name of side `sign` (+1 above) of a JTO line (`at`: a point out from the
/// line; `side`: the first clear one at a fraction of the way, its leader line too), when no
/// fraction fits both names: its own first clear place along the line, else the nearest place
/// that is clear and `apart` from the other name, on its side and within [`SIDE_FARTHEST_PX`]
/// of the line (else [`SIDE_LAST_RESORT_PX`]: a crowded panel on a phone, Fig. 16's strobe
/// around the large obstacle), else [`SIDE_FAR_OFFSETS`] out: each first where its leader
/// line `leads` off the other names and the target, then wherever; else 60 % of the way and
/// 18 pixels out.
fn own_side(
    sign: f64,
    (at, side, clear): Placing,
    room: &Room,
    apart: &dyn Fn(&[f64; 2]) -> bool,
    leads: Option<Leads>,
) -> [f64; 2] {
    let first = at(SIDE_PLACES[0], SIDE_OFFSETS[0], sign);
    let along = (SIDE_PLACES.iter())
        .filter_map(|&f| side(f, sign))
        .find(|p| apart(p));
    let near_line = |p: &[f64; 2], farthest: f64| {
        let (out, f, _) = side_measure(at, sign, *p);
        (10.0..=farthest).contains(&out) && (0.0..=reach::JTO_DRAWN_TO).contains(&f)
    };
    // Each first where its leader line crosses nothing, then where it keeps off the other
    // names and the target, then wherever.
    let faults: &[u8] = if leads.is_some() { &[0, 1, 3] } else { &[3] };
    let placed = || {
        (faults.iter()).find_map(|&most| {
            let good = |p: &[f64; 2]| leads.is_none_or(|leads| leads(p, most));
            let fits = |p: &[f64; 2], farthest: f64| {
                near_line(p, farthest) && apart(p) && clear(p) && good(p)
            };
            let far = |f: f64| SIDE_FAR_OFFSETS.iter().map(move |&out| at(f, out, sign));
            [SIDE_FARTHEST_PX, SIDE_LAST_RESORT_PX]
                .into_iter()
                .find_map(|farthest| {
                    room.nearest_free_place(first, SIDE_HALF, &|p| fits(p, farthest), true)
                })
                .or_else(|| {
                    (SIDE_PLACES.iter())
                        .flat_map(|&f| far(f))
                        .find(|p| clear(p) && apart(p) && good(p))
                })
        })
    };
    along.or_else(placed).unwrap_or(first)
}

/// How a side's name is placed ([`own_side`]): the point `out` px from the JTO line at a
/// fraction of the way on a side, the first clear place out from a fraction of the way, and
/// whether a place is clear.
type Placing<'a> = (
    &'a dyn Fn(f64, f64, f64) -> [f64; 2],
    &'a dyn Fn(f64, f64) -> Option<[f64; 2]>,
    Test<'a>,
);

/// Whether a place (CSS px) will do.
type Test<'a> = &'a dyn Fn(&[f64; 2]) -> bool;

/// Whether the leader line of a side's name at a place (CSS px) has no fault worse than the
/// one given ([`SideLeader::fault`]).
type Leads<'a> = &'a dyn Fn(&[f64; 2], u8) -> bool;

/// How far out (CSS px) from a JTO line (`at`, as [`own_side`] takes it) on side `sign` a
/// side's name centred at `place` lies, at what fraction of the way, and how far its box's
/// nearest corner lies from the line.
fn side_measure(
    at: &dyn Fn(f64, f64, f64) -> [f64; 2],
    sign: f64,
    place: [f64; 2],
) -> (f64, f64, f64) {
    let hip = DVec2::from(at(0.0, 0.0, sign));
    let normal = DVec2::from(at(0.0, 1.0, sign)) - hip;
    let way = DVec2::from(at(1.0, 0.0, sign)) - hip;
    let d = DVec2::from(place) - hip;
    let out = d.dot(normal) / normal.length_squared();
    let [w, h] = name_half("above");
    let unit = normal.normalize_or_zero();
    (
        out,
        d.dot(way) / way.length_squared(),
        out - w * unit.x.abs() - h * unit.y.abs(),
    )
}

/// The point on its JTO line (`at`, side `sign`) that the leader line of the side's name at
/// `place` names (web/style.css draws a dot there), off everything else drawn where it can be.
/// Every side's name has one: a name 35 to 65 px out with a limb between read as naming the
/// limb (Figs 9, 12, 16 to 19), and one 20 px under an elbow with no leader, as naming the
/// elbow (Figs 11, 13, 17).
fn side_leader(
    at: &dyn Fn(f64, f64, f64) -> [f64; 2],
    sign: f64,
    place: [f64; 2],
    (room, taken): (&Room, &[Taken]),
) -> SideLeader {
    let (_, f, _) = side_measure(at, sign, place);
    // The nearest point of the line where nothing else is drawn and no name lies near, whose
    // leader line crosses no name (a leader through "V2" to a dot by "V1" read as naming V2,
    // Fig. 16 on a phone); else where nothing else is drawn; else off the obstacles: a dot on
    // the obstacle, the hip or the hand path read as naming that (Figs 16, 17, 18).
    let on_line = |g: f64| at(g.clamp(0.05, reach::JTO_DRAWN_TO), 0.0, sign);
    let points: Vec<[f64; 2]> = (0..56)
        .map(|k| on_line(f + f64::from((k + 1) / 2) * if k % 2 == 0 { 0.05 } else { -0.05 }))
        .collect();
    let half = name_half("above");
    let apart = |p: &[f64; 2]| {
        let meets = |t: &Taken| t.meets(*p, [3.0, 3.0], [FOOT_APART_PX, FOOT_APART_PX]);
        let leader = Stroke::leader(DVec2::from(*p), DVec2::from(place), half);
        let crosses = |t: &Taken| leader.meets(t.at, t.half.map(|h| h + LEADER_APART_PX));
        !taken.iter().any(|t| meets(t) || crosses(t))
    };
    // The first point apart and off everything drawn, else off it, else off the obstacles.
    let dot = [3.0, 3.0];
    let by_ticks = |p: &[f64; 2]| room.by_ticks(*p, dot.map(|h| h + FOOT_APART_PX));
    let open = |p: &&[f64; 2]| room.open(**p, dot) && !by_ticks(p);
    let kept = points.iter().find(|p| apart(p) && open(p));
    let foot = DVec2::from(
        *(kept.or_else(|| points.iter().find(open)))
            .or_else(|| points.iter().find(|p| !room.covers_obstacle(**p, dot)))
            .unwrap_or(&points[0]),
    );
    let [_, end] = Stroke::leader(foot, DVec2::from(place), half).ends;
    let steps = (foot.distance(end) / STROKE_STEP_PX).ceil();
    let blocked = (1..steps as usize)
        .any(|i| !room.open(foot.lerp(end, i as f64 / steps).to_array(), [0.5; 2]));
    let clear = kept.is_some() && !room.crosses_target(foot, end);
    SideLeader {
        foot: Some(foot.to_array()),
        fault: u8::from(blocked) + 2 * u8::from(!clear),
    }
}

/// The leader line of a side's name ([`side_leader`]): the point of the JTO line it names
/// (always there: `Some`, as a label's leader is), and its fault: 0 for none; 1 where it
/// crosses something drawn (a limb, the seat, the hand path: a leader across two forearms, or
/// the strobe, read as naming what it crossed, Figs 9, 10, 12, 16 to 19); 2 where its dot lies
/// by a name, or it runs across a name or the target; 3 for both.
struct SideLeader {
    foot: Option<[f64; 2]>,
    fault: u8,
}

/// The most JTO lines a panel's names keep off, and for which its side names are placed
/// with their leader lines tried at each place (off the other names and the target): the
/// figures have one to three; with 32 obstacles the lines and the trials, each against
/// every name placed, held the page 4 s.
const CAREFUL_LINES: usize = 4;

/// How far (CSS px) the dot at a side's leader's foot keeps from the other names.
const FOOT_APART_PX: f64 = 8.0;
/// How far (CSS px) a side's leader line passes from the other names at the least: 2 px
/// beside "V2" it read as running through it (Fig. 16 on a phone).
const LEADER_APART_PX: f64 = 5.0;

/// Whether the segments `[a, b]` and `[c, d]` cross.
fn segments_cross([a, b]: [DVec2; 2], [c, d]: [DVec2; 2]) -> bool {
    let side = |p: DVec2, q: DVec2, r: DVec2| (q - p).perp_dot(r - p);
    side(a, b, c) * side(a, b, d) < 0.0 && side(c, d, a) * side(c, d, b) < 0.0
}

/// Whether points `a` and `b` (CSS px) lie closer than `apart` across and up: two names
/// centred there, or a name and a point of a limb, meet.
fn overlap(a: [f64; 2], b: [f64; 2], apart: [f64; 2]) -> bool {
    (a[0] - b[0]).abs() < apart[0] && (a[1] - b[1]).abs() < apart[1]
}

/// What a panel's names keep off (CSS px), each as wide as it is drawn: the seat, and, with
/// `layers` on, the limbs and joints of the figure where it ends and of the start, via and
/// target postures' ghosts, the strobe's postures, the straight move's posture at its contact
/// and the hand path, which the names of the JTO line's sides and of the delays had lain on
/// (Fig. 14, 17, 18, 19). On a phone the figure is drawn thicker than its scale
/// ([`Scene::figure_radii_px`]): a name that cleared a limb's line lay on its elbow's disc.
fn limbs(panel: &PanelShown, layers: Layers, pixel_ratio: f64) -> Vec<Stroke> {
    let (task, outcome) = (panel.task, panel.outcome);
    let avoidance = outcome.avoidance.as_ref();
    // The figure where the movement ends (or stands, when nothing moves), and the ghosts: the
    // start, via and target postures.
    let end = outcome
        .trajectory
        .samples
        .last()
        .map_or(task.start, |s| s.posture);
    let figure: Vec<Posture> = layers.figure.then_some(end).into_iter().collect();
    let mut postures: Vec<Posture> = Vec::new();
    if layers.ghosts {
        let via = avoidance
            .iter()
            .flat_map(|a| &a.via_steps)
            .map(|step| step.posture);
        let planned = outcome.plan.as_ref().map(|p| p.final_cycle().posture);
        postures.extend([task.start].into_iter().chain(via).chain(planned));
    }
    if layers.strobe {
        postures.extend(reach::strobe_postures(&outcome.trajectory));
    }
    if layers.straight {
        postures.extend(avoidance.and_then(reach::straight_contact_posture));
    }
    let css = panel.css(pixel_ratio);
    let stroke = |(a, b): (DVec2, DVec2), half: f64| Stroke::between(&css, a, b, half);
    let [limb, _] = Scene::figure_radii_px(panel.view.scale).map(|r| r / pixel_ratio);
    let [hip, knee, foot] = task.body.scenery();
    let mut strokes = vec![stroke((hip, knee), limb), stroke((knee, foot), limb)];
    strokes.extend(figure_strokes(panel, &figure, 1.0, pixel_ratio));
    strokes.extend(figure_strokes(
        panel,
        &postures,
        FigureStyle::GHOST_SCALE,
        pixel_ratio,
    ));
    if layers.path {
        let path: Vec<DVec2> = outcome
            .trajectory
            .contact_path()
            .into_iter()
            .map(|p| css(p).into())
            .collect();
        strokes.extend(Stroke::along(&path, reach::PATH_HALF_PX / pixel_ratio));
    }
    strokes
}

/// How far (CSS px) a name keeps from a via point's centre: most of its 9 px diamond stays in
/// view, and its own name may still sit on the first diagonal beside it.
const VIA_MARK_KEEP_PX: f64 = 3.0;

/// The small marks a name must not hide, each as a disc (CSS px): the via points' diamonds
/// with the via-point construction or the movements tried (Fig. 14's "above" hid V1), and the
/// obstacles' resize and turn handles (Fig. 17's V1 sat by the square's handle, and read as
/// naming it).
fn marks(panel: &PanelShown, layers: Layers, pixel_ratio: f64) -> Vec<Stroke> {
    let css = panel.css(pixel_ratio);
    let disc = |p: DVec2, radius_px: f64| Stroke::between(&css, p, p, radius_px / pixel_ratio);
    let mut marks = Vec::new();
    if let (true, Some(avoidance)) = (layers.construction, &panel.outcome.avoidance) {
        let points = via_points(avoidance, layers.attempts).map(|(_, p)| disc(p, VIA_MARK_KEEP_PX));
        marks.extend(points);
    }
    if layers.obstacles {
        let sized = reach::handles(panel.task)
            .into_iter()
            .filter(|(h, _)| matches!(h, Handle::ObstacleSize(_) | Handle::ObstacleAngle(_)));
        marks.extend(sized.map(|(_, at)| disc(at, reach::HANDLE_PX)));
    }
    marks
}

/// The limbs and joint discs of the figure at each of `postures` (CSS px), as wide as they
/// are drawn: `scale` times the figure's width (1 for the figure, [`FigureStyle::GHOST_SCALE`] for a ghost, a stored posture or a strobe's).
fn figure_strokes(
    panel: &PanelShown,
    postures: &[Posture],
    scale: f64,
    pixel_ratio: f64,
) -> Vec<Stroke> {
    let css = panel.css(pixel_ratio);
    let [limb, joint] = Scene::figure_radii_px(panel.view.scale).map(|r| r * scale / pixel_ratio);
    let body = &panel.task.body;
    postures
        .iter()
        .flat_map(|p| {
            let joints = body.joints(p);
            let limbs = joints.segments().map(|(a, b)| (a, b, limb));
            let discs = joints.0[..3].iter().map(move |&j| (j, j, joint));
            limbs.into_iter().chain(discs).collect::<Vec<_>>()
        })
        .map(|(a, b, half)| Stroke::between(&css, a, b, half))
        .collect()
}

/// When the delay search settled the reach (Fig. 14), each movement tried named with its
/// delay, and the final movement with the delay that worked, each where its path lies farthest
/// from the others' and out on that side ([`farthest`]), or, where a name there would not be
/// [free](Room::free) or would meet a via point's diamond, a path tried or a name already
/// placed (`named`: T, V1), at the next farthest point that is; else at the [nearest free
/// place](Room::nearest_free_place) to the farthest point. Each is joined to its path by a
/// leader line where it lies far from it ("30 %" had covered V1 and the final path where it
/// passes the obstacle).
fn delay_labels(
    panel: &PanelShown,
    avoidance: &Avoidance,
    css: &dyn Fn(DVec2) -> [f64; 2],
    named: &[Label],
    room: &Room,
) -> Vec<Label> {
    let (Some(Stage::Delay), Some(last)) = (avoidance.stage, avoidance.via_steps.last()) else {
        return Vec::new();
    };
    let on_screen =
        |path: &[DVec2]| -> Vec<DVec2> { path.iter().map(|&p| css(p).into()).collect() };
    let tried: Vec<(f64, Vec<DVec2>)> = avoidance
        .attempts
        .iter()
        .filter(|a| a.collision.is_some())
        .filter_map(|a| Some((a.delay?, on_screen(&a.path))))
        .collect();
    let final_path: Vec<DVec2> = panel
        .outcome
        .trajectory
        .samples
        .iter()
        .map(|s| css(s.contact).into())
        .collect();
    let others: Vec<DVec2> = tried
        .iter()
        .flat_map(|(_, path)| path.iter().copied())
        .collect();
    let mut paths = tried
        .iter()
        .map(|(delay, path)| (*delay, farthest(path, &final_path)))
        .collect::<Vec<_>>();
    paths.push((last.delay, farthest(&final_path, &others)));
    // Off the names of points and of the JTO line's sides placed before.
    let mut taken: Vec<[f64; 2]> = named
        .iter()
        .filter(|l| {
            matches!(
                l.kind,
                LabelKind::Point | LabelKind::Above | LabelKind::Below
            )
        })
        .map(|l| l.at)
        .collect();
    // Off the via points' diamonds too, which V1 names, and off every path tried: a delay's
    // name on a neighbour's path, 10 px from its own, read as that one's ("20 %" on 10 %'s).
    let marks: Vec<[f64; 2]> = via_points(avoidance, true).map(|(_, p)| css(p)).collect();
    let lines: Vec<Stroke> = tried
        .iter()
        .flat_map(|(_, path)| Stroke::along(path, 1.0))
        .collect();
    let half = [17.0, 8.0];
    let apart = |at: &[f64; 2], taken: &[[f64; 2]]| {
        let on_mark = marks
            .iter()
            .any(|m| overlap(*m, *at, [half[0] + 6.0, half[1] + 6.0]));
        let on_path = lines.iter().any(|l| l.meets(*at, half));
        !on_mark && !on_path && !taken.iter().any(|t| overlap(*t, *at, [34.0, 16.0]))
    };
    paths
        .into_iter()
        .filter_map(|(delay, places)| {
            let &[first, best] = places.first()?;
            let beside = places.iter().find(|[at, _]| {
                let at = at.to_array();
                room.free(at, half) && apart(&at, &taken)
            });
            let (at, point) = match beside {
                Some([at, point]) => (at.to_array(), *point),
                None => {
                    let near =
                        room.nearest_free_place(best.into(), half, &|p| apart(p, &taken), true);
                    let fallback = || clear_of(first.to_array(), &mut taken.clone(), 34.0);
                    (near.unwrap_or_else(fallback), best)
                }
            };
            taken.push(at);
            let label = Label {
                text: format!("{:.0} %", delay * 100.0),
                at,
                kind: LabelKind::Delay,
                leader: None,
            };
            Some(label.pointing(point.to_array()))
        })
        .collect()
}

/// The points of `path` (CSS px), farthest from every point of `others` first, each moved
/// away from the nearest of them (16 to 40 px, as far as a delay's name needs to clear the
/// point), with the point itself: where a name of the path is read as its own, in order of
/// preference.
fn farthest(path: &[DVec2], others: &[DVec2]) -> Vec<[DVec2; 2]> {
    let nearest = |p: DVec2| {
        others
            .iter()
            .copied()
            .min_by(|a, b| a.distance(p).total_cmp(&b.distance(p)))
    };
    let mut places: Vec<(f64, [DVec2; 2])> = path
        .iter()
        .filter_map(|&p| {
            let from = nearest(p)?;
            let way = (p - from).normalize_or_zero();
            // Far enough out that the name's box (17 × 8 px each side of its centre) clears
            // its own path's point, whichever way the path runs.
            let out = (20.0 / way.x.abs())
                .min(11.0 / way.y.abs())
                .clamp(16.0, 40.0);
            Some((p.distance(from), [p + way * out, p]))
        })
        .collect();
    // Farthest first.
    math::sort_by_number(&mut places, |p| -p.0);
    places.into_iter().map(|(_, at)| at).collect()
}

/// Where on the line from the hip to the obstacle the JTO line's side names may go, as
/// fractions of the way, in order of preference, and how far out from it (CSS px).
const SIDE_PLACES: [f64; 8] = [0.6, 0.45, 0.75, 0.3, 0.9, 0.15, 1.05, 1.2];
const SIDE_OFFSETS: [f64; 4] = [18.0, 30.0, 42.0, 54.0];

/// The via points drawn, numbered from 1: with the tried movements shown, every via point in
/// the order it was tried, each clearance tried for an obstacle giving the next (Fig. 15's V1,
/// V2, V3); else only those of the final movement, in its order.
pub(crate) fn via_points(
    avoidance: &Avoidance,
    tried: bool,
) -> impl Iterator<Item = (usize, DVec2)> + '_ {
    let attempts = avoidance.attempts.iter().filter(move |_| tried);
    let points = attempts
        .map(|a| a.via.point)
        .chain(avoidance.via_steps.iter().map(|s| s.via.point));
    let mut seen: Vec<DVec2> = Vec::new();
    for p in points {
        if !seen.iter().any(|q| q.distance(p) < 1e-9) {
            seen.push(p);
        }
    }
    seen.into_iter().enumerate().map(|(i, p)| (i + 1, p))
}

/// With a knowledge base of a few postures (Fig. 3), each stored posture named A, B, C, … at
/// its hand location with its weight in the reach, in short in a panel under 260 CSS px wide
/// (`width_css`, at `pixel_ratio`): each name, top to bottom, at the place nearest its hand
/// that is [free](Room::free) (of the stored postures' limbs too), off the target's ring and
/// ticks and off the names `named` and those placed before, joined to the hand by a leader
/// line 8 px or more long that [leaves away](leaves_away) from the other hands near it and
/// [off the ticks](leaves_off_ticks) (A's and B's hands lie a few pixels apart, within the
/// target's ring on a phone: the line says whose is whose); else right of the hand, moved down
/// clear of the names above it.
fn named_postures(
    panel: &PanelShown,
    css: &dyn Fn(DVec2) -> [f64; 2],
    (width_css, pixel_ratio): (f64, f64),
    room: &Room,
    named: &[Label],
) -> Vec<Label> {
    let postures = panel.task.knowledge.postures();
    let Some(weights) = panel.outcome.weights.as_ref() else {
        return Vec::new();
    };
    if postures.len() > NAMED_POSTURES {
        return Vec::new();
    }
    // In a panel under 260 CSS px wide (two side by side on a phone) the names are short,
    // "B: 0.88", so that they fit beside the hand rather than over the figure.
    let narrow = width_css < 260.0;
    let text = |i: usize, w: f64| {
        let name = char::from(b'A' + i as u8);
        if narrow {
            format!("{name}: {w:.2}")
        } else {
            format!("{name} (weight {w:.2})")
        }
    };
    let hands: Vec<DVec2> = postures
        .iter()
        .map(|p| DVec2::from(css(panel.task.body.contact(p, &panel.task.contact))))
        .collect();
    let target = DVec2::from(css(panel.task.target));
    let ring = reach::target_reach_px(panel.view.scale) / pixel_ratio + 2.0;
    let mut taken: Vec<[f64; 2]> = named.iter().map(|l| l.at).collect();
    let mut fallback = Vec::new();
    let mut labels: Vec<Option<Label>> = vec![None; hands.len()];
    // Top to bottom.
    while let Some(i) = (0..hands.len())
        .filter(|&i| labels[i].is_none())
        .min_by(|&i, &j| hands[i].y.total_cmp(&hands[j].y))
    {
        let (text, hand) = (text(i, weights[i]), hands[i]);
        let half = DVec2::from(name_half(&text));
        let on_ring = |c: DVec2| overlap(c.to_array(), target.to_array(), (half + ring).into());
        // 6 px between one-line names up and down: at 15 px between centres, T's name lay
        // 3 px under B's, and the two read as one.
        let meets = |c: DVec2| {
            let apart = [half.x + 12.0, half.y + 14.0];
            taken.iter().any(|t| overlap(*t, c.to_array(), apart))
        };
        let gap = |c: DVec2| ((c - hand).abs() - half).max(DVec2::ZERO).length();
        let grid = (-15..=15).flat_map(|a| (-15..=15).map(move |b| DVec2::new(a as f64, b as f64)));
        let pointed = |c: DVec2| {
            leaves_away(hand, c, half, &hands) && leaves_off_ticks(hand, c, half, target, ring)
        };
        let free = |c: &DVec2| {
            room.free(c.to_array(), half.into()) && !on_ring(*c) && !meets(*c) && pointed(*c)
        };
        let places = grid.map(|d| hand + d * 6.0).filter(|&c| gap(c) >= 8.0);
        let nearest = places
            .filter(free)
            .min_by(|a, b| gap(*a).total_cmp(&gap(*b)));
        let centre = nearest.unwrap_or_else(|| {
            let [x, y] = clear_of([hand.x + 8.0, hand.y], &mut fallback, 115.0);
            DVec2::new(x + half.x, y)
        });
        // Each name's centre, as the other names' are: a posture's name starts at `at`.
        taken.push(centre.to_array());
        let label = Label {
            text,
            at: [centre.x - half.x, centre.y],
            kind: LabelKind::Posture,
            leader: None,
        };
        labels[i] = Some(label.pointing(hand.to_array()));
    }
    // Listed A, B, C, as a screen reader reads them.
    labels.into_iter().flatten().collect()
}

/// Whether a name centred at `centre` (half size `half`, CSS px) lies on the far side of
/// `hand` from every other hand of `hands` within [`CROWDED_HANDS_PX`]: its leader then leaves
/// the hand away from the others and crosses none of them (at a laptop's size Fig. 3's A,
/// whose hand lies under B's, was named above both, and read as B's name).
fn leaves_away(hand: DVec2, centre: DVec2, half: DVec2, hands: &[DVec2]) -> bool {
    let end = hand.clamp(centre - half, centre + half);
    hands.iter().all(|&other| {
        let apart = hand.distance(other);
        !(0.5..=CROWDED_HANDS_PX).contains(&apart) || (end - hand).dot(hand - other) > 0.0
    })
}

/// Hands closer than this (CSS px) are told apart by the side their names lie on.
const CROWDED_HANDS_PX: f64 = 40.0;

/// Whether the leader from `hand` to a name centred at `centre` (half size `half`) leaves,
/// where the hand lies within the target's mark (`ring`, its reach in CSS px, about
/// `target`), at 20° or more off the mark's horizontal and vertical ticks: one along a tick
/// read as a longer tick, not a pointer (Fig. 3's A at a laptop's size).
fn leaves_off_ticks(hand: DVec2, centre: DVec2, half: DVec2, target: DVec2, ring: f64) -> bool {
    if hand.distance(target) > ring {
        return true;
    }
    let d = (hand.clamp(centre - half, centre + half) - hand).abs();
    d.min_element() >= 20f64.to_radians().tan() * d.max_element()
}

/// Where along its arc an angle's name may go, as fractions of the sweep, in order of
/// preference.
const TAG_PLACES: [f64; 5] = [0.5, 0.25, 0.75, 0.1, 0.9];

/// How far out from its arc an angle's name is centred (CSS px), nearest first: at 9 px, the
/// name's box lay over the arc, which on a phone is drawn at its least radius.
const TAG_OUT_PX: [f64; 3] = [12.0, 20.0, 28.0];
/// Half the width and height (CSS px) of an angle's name (θ1).
const TAG_HALF: [f64; 2] = [10.0, 8.0];

/// θ1, θ2 and θ3 of `posture` (Fig. 2): each name outside its arc, at the middle or the first
/// of [`TAG_PLACES`], as near as [`TAG_OUT_PX`] allows, that is clear of the names before it
/// and of the other arcs, nearer its own joint than theirs (θ1 at the hip and θ3 at the elbow
/// lie close when the upper arm hangs) and, where there is such a place, off the limbs drawn
/// (`room`; θ3 lay on the forearm on a phone). In a view of `px` cm per pixel, at `pixel_ratio`
/// pixels a CSS pixel; the values one under the other from the panel's top-left corner
/// `corner` (CSS pixels), where they crowd neither the figure nor each other however close the
/// joints are.
fn angle_labels(
    task: &Task,
    posture: &Posture,
    (px, pixel_ratio): (f64, f64),
    corner: [f64; 2],
    css: &dyn Fn(DVec2) -> [f64; 2],
    room: &Room,
) -> Vec<Label> {
    let arcs = annotate::angle_arcs(&task.body, posture, px);
    let mut tags: Vec<Label> = Vec::new();
    for (j, arc) in arcs.iter().enumerate() {
        let place = |fraction, out: f64| css(arc.label_along(fraction, out * pixel_ratio, px));
        let clear = |at: &[f64; 2]| {
            let apart = |other: &[f64; 2]| !overlap(*other, *at, [20.0, 14.0]);
            let from = |other: &annotate::AngleArc| {
                let [x, y] = css(other.centre);
                DVec2::new(x - at[0], y - at[1]).length()
            };
            let own = from(arc);
            let off_arc = |other: &annotate::AngleArc| {
                let d = from(other);
                d > other.radius_px / pixel_ratio + 8.0 && d > own
            };
            tags.iter().all(|t| apart(&t.at))
                && arcs
                    .iter()
                    .enumerate()
                    .all(|(k, other)| k == j || off_arc(other))
        };
        let places = || {
            TAG_OUT_PX
                .into_iter()
                .flat_map(|out| TAG_PLACES.into_iter().map(move |f| (f, out)))
                .map(|(f, out)| place(f, out))
        };
        let at = places()
            .find(|p| clear(p) && room.free(*p, TAG_HALF))
            .or_else(|| places().find(clear))
            .unwrap_or_else(|| place(TAG_PLACES[0], TAG_OUT_PX[0]));
        tags.push(Label {
            text: format!("θ{}", j + 1),
            at,
            kind: LabelKind::AngleTag,
            leader: None,
        });
    }
    let values = (0..3).map(|j| Label {
        text: format!("θ{} = {:.0}°", j + 1, posture.0[j]),
        at: [corner[0] + 8.0, corner[1] + 14.0 + 16.0 * j as f64],
        kind: LabelKind::Angle,
        leader: None,
    });
    tags.extend(values);
    tags
}

/// The axes of the configuration-space panel in the canvas's square `rect` (physical pixels;
/// Fig. 8): the shoulder angle across and the elbow angle up, each named with its unit and
/// the ends of its range (the joints' limits), and its title with the hip angle of the slice
/// (the figure's panel title names the reach beside it), written inside
/// the square's edges so that none falls off the canvas.
pub fn space_axes(body: &Body, rect: [u32; 4], hip_angle: f64, pixel_ratio: f64) -> Vec<Label> {
    let [x, y, w, h] = rect.map(|v| f64::from(v) / pixel_ratio);
    let [_, shoulder, elbow] = body.limits();
    let (left, right, top, bottom) = (x + 4.0, x + w - 4.0, y + 10.0, y + h - 10.0);
    let axis = |text: String, at: [f64; 2]| Label {
        text,
        at,
        kind: LabelKind::Axis,
        leader: None,
    };
    vec![
        axis(
            format!("configuration space, hip θ1 = {hip_angle:.0}°"),
            [x + w / 2.0, top],
        ),
        axis("shoulder θ2 (°) →".to_owned(), [x + w / 2.0, bottom]),
        axis(format!("{:.0}", shoulder[0]), [left + 14.0, bottom]),
        axis(format!("{:.0}", shoulder[1]), [right - 14.0, bottom]),
        axis("elbow θ3 (°) ↑".to_owned(), [left + 40.0, y + h / 2.0]),
        axis(format!("{:.0}", elbow[0]), [left + 14.0, bottom - 34.0]),
        axis(format!("{:.0}", elbow[1]), [left + 14.0, top + 16.0]),
    ]
}

/// One row of the legend: something drawn, its swatches (mark and colour) and what it shows.
#[derive(Clone, Debug, PartialEq)]
pub struct LegendEntry {
    /// What the row names, for the page and its tests: the layer's name for a layer's row.
    pub name: &'static str,
    /// The layer that draws it, if one does (the seat is always drawn).
    pub layer: Option<&'static str>,
    pub label: &'static str,
    pub swatches: Vec<(Mark, Color)>,
}

/// The legend of what `panels` draw with the layers `drawn` and the `labels` over them, in
/// the layer table's order, each row with the marks and colours it is drawn in: the ghosts
/// layer's start, via and target postures each in its own colour (the via postures only where
/// a panel goes through a via point), the obstacles' handles after the obstacles, the
/// underlines of "above" and "below" after the construction that writes them, and the seat
/// (thigh and shank), which every panel draws, after the figure.
pub fn legend(drawn: Layers, panels: &[PanelShown], labels: &[Label]) -> Vec<LegendEntry> {
    let via = panels.iter().any(|p| {
        p.outcome
            .avoidance
            .as_ref()
            .is_some_and(|a| !a.via_steps.is_empty())
    });
    let target = panels.iter().any(|p| p.outcome.plan.is_some());
    let sides = labels.iter().any(|l| l.kind == LabelKind::Above);
    let mut entries = Vec::new();
    for layer in &LAYERS {
        let on = (layer.get)(&drawn);
        let part = |name, label, swatches| LegendEntry {
            name,
            layer: Some(layer.name),
            label,
            swatches,
        };
        match layer.name {
            "ghosts" if on => {
                let ghost = |colour| vec![(Mark::Ghost, colour)];
                entries.push(part("start", "start posture", ghost(palette::START)));
                if via {
                    entries.push(part("via", "via posture", ghost(palette::VIA)));
                }
                if target {
                    entries.push(part("goal", "target posture", ghost(palette::GOAL)));
                }
                if panels.iter().any(|p| p.compared.is_some()) {
                    let label = "TP: the target posture without the obstacle (×: would hit)";
                    entries.push(part("compared", label, ghost(palette::STRAIGHT)));
                }
            }
            // The figure's swatch shows its orange fingertip dot too; a longer name would
            // wrap the legend strip and take height from the drawing.
            "figure" if on => entries.push(part(
                "figure",
                "figure",
                vec![(Mark::Figure, layer.colour), (Mark::Dots, FINGERTIP)],
            )),
            _ if on => entries.push(part(layer.name, layer.label, swatches(layer))),
            _ => {}
        }
        match layer.name {
            "obstacles" if on => entries.push(part(
                "handles",
                "handles: resize, turn",
                vec![(Mark::Dots, palette::OBSTACLE_EDGE)],
            )),
            "construction" if on && sides => entries.push(part(
                "sides",
                "above / below: the JTO line's sides",
                vec![(Mark::Line, palette::ABOVE), (Mark::Dashed, palette::BELOW)],
            )),
            "figure" if !panels.is_empty() => entries.push(LegendEntry {
                name: "seat",
                layer: None,
                label: "seat: thigh and shank",
                swatches: vec![(Mark::Figure, SCENERY)],
            }),
            _ => {}
        }
    }
    entries
}

/// A layer's swatches: its mark in its colour; the joint angles in the joints' colours, the
/// classes in theirs, and the construction's grey JTO line beside its gold via points.
/// The legend of the configuration-space map (Fig. 8): its shading, its dots and its path
/// with the start, via and target postures' rings, in the colours `render::cspace` draws them in.
pub fn space_legend() -> Vec<LegendEntry> {
    let entry = |name, label, swatches| LegendEntry {
        name,
        layer: None,
        label,
        swatches,
    };
    vec![
        entry(
            "space-blocked",
            "map: shaded where a segment would touch an obstacle",
            vec![(Mark::Block, palette::BLOCKED)],
        ),
        entry(
            "space-postures",
            "map: stored postures above / below the obstacle (size: weight)",
            vec![(Mark::Dots, palette::ABOVE), (Mark::Dots, palette::BELOW)],
        ),
        entry(
            "space-path",
            "map: the path through joint space; start, via and target postures",
            vec![
                (Mark::Line, palette::PATH),
                (Mark::Ring, palette::START),
                (Mark::Ring, palette::VIA),
                (Mark::Ring, palette::GOAL),
            ],
        ),
    ]
}

fn swatches(layer: &Layer) -> Vec<(Mark, Color)> {
    match layer.mark {
        Mark::Arcs => palette::JOINT_LINES.map(|c| (Mark::Arcs, c)).to_vec(),
        Mark::Classes => vec![
            (Mark::Dots, palette::ABOVE),
            (Mark::Diamond, palette::BELOW),
        ],
        // In the order the layer names them: JTO lines, beams, via-point lines, via points.
        Mark::Diamond => vec![
            (Mark::Line, palette::JTO),
            (Mark::Line, layer.colour),
            (Mark::Dashed, layer.colour),
            (Mark::Diamond, layer.colour),
        ],
        mark => vec![(mark, layer.colour)],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panels_share_the_width_below_the_title_band() {
        let rects = panel_rects(3, [1200, 800], 56, 1.0);
        assert_eq!(
            rects,
            vec![[0, 56, 400, 744], [400, 56, 400, 744], [800, 56, 400, 744]]
        );
        assert_eq!(panel_rects(1, [640, 480], 0, 1.0), vec![[0, 0, 640, 480]]);
    }

    #[test]
    fn on_an_upright_canvas_two_panels_stack_each_under_its_own_title() {
        assert_eq!(
            panel_rects(2, [390, 500], 28, 1.0),
            vec![[0, 28, 390, 222], [0, 278, 390, 222]]
        );
        assert_eq!(panel_rects(1, [390, 660], 28, 1.0), vec![[0, 28, 390, 632]]);
    }

    /// Three panels on a phone: stacked, a drawing as tall as it is wide would be 145 px; two
    /// by two it is 195 px, and the third panel is centred under the first two.
    #[test]
    fn three_panels_on_a_phone_go_two_by_two() {
        assert_eq!(
            panel_rects(3, [390, 520], 28, 0.8),
            vec![[0, 28, 195, 232], [195, 28, 195, 232], [97, 288, 195, 232]]
        );
    }

    /// A stroke meets a name's box where its line, grown by its half-width, passes through
    /// the box: across it, beside it within the half-width, or a joint's disc at a corner.
    #[test]
    fn a_stroke_meets_a_name_it_passes_within_its_half_width() {
        let stroke = |a: [f64; 2], b: [f64; 2], half: f64| Stroke {
            ends: [a, b].map(DVec2::from),
            half,
        };
        let (at, half) = ([100.0, 50.0], [10.0, 5.0]);
        assert!(
            stroke([80.0, 70.0], [120.0, 30.0], 0.0).meets(at, half),
            "across"
        );
        assert!(!stroke([112.0, 20.0], [112.0, 80.0], 1.0).meets(at, half));
        assert!(stroke([112.0, 20.0], [112.0, 80.0], 3.0).meets(at, half));
        assert!(
            !stroke([112.0, 20.0], [112.0, 40.0], 3.0).meets(at, half),
            "ends short"
        );
        assert!(
            stroke([113.0, 57.0], [113.0, 57.0], 4.0).meets(at, half),
            "a disc"
        );
        assert!(!stroke([113.0, 58.0], [113.0, 58.0], 2.5).meets(at, half));
        assert!(
            !stroke([70.0, 20.0], [130.0, 30.0], 2.0).meets(at, half),
            "above"
        );
    }

    /// What fits largest depends on the drawing's shape: a wide one stacks, a tall one sits
    /// side by side, on the same canvas.
    #[test]
    fn the_grid_follows_the_drawings_shape() {
        let wide = panel_rects(2, [600, 600], 20, 3.0);
        assert_eq!(wide, vec![[0, 20, 600, 280], [0, 320, 600, 280]]);
        let tall = panel_rects(2, [600, 600], 20, 0.4);
        assert_eq!(tall, vec![[0, 20, 300, 580], [300, 20, 300, 580]]);
    }

    /// Panel "A" of `task` and `outcome` in `view`, 800 × 600 px under a 28 px title.
    fn panel_a<'a>(task: &'a Task, outcome: &'a Outcome, view: View) -> PanelShown<'a> {
        PanelShown {
            title: "A",
            task,
            outcome,
            view,
            rect: [0, 28, 800, 600],
            compared: None,
            check: None,
        }
    }

    fn planned(json: &str) -> (Task, Outcome) {
        let task = crate::model::Scenario::from_json(json)
            .unwrap()
            .to_task()
            .unwrap();
        let outcome = task.plan(true).unwrap();
        (task, outcome)
    }

    /// Fig. 15's V1, V2 and V3 are each named nearer their own point than any other, or,
    /// where the points lie too close for that (a phone's scale), joined to it by a leader line
    /// that passes no other point and crosses no other name's, or in their order along the
    /// via-point line, on one side of it; no two names overlap.
    #[test]
    fn fig15s_via_point_names_cannot_be_read_as_their_neighbours() {
        let json = include_str!("../../scenarios/figures/fig15-moving-the-via-point.json");
        let (task, outcome) = planned(json);
        let avoidance = outcome.avoidance.as_ref().unwrap();
        let world: Vec<DVec2> = via_points(avoidance, true).map(|(_, p)| p).collect();
        assert_eq!(world.len(), 3, "V1, V2, V3");
        for size in [[380, 300], [800, 600]] {
            let view = View::fit(DVec2::new(20.0, 30.0), DVec2::new(90.0, 110.0), size, 8.0);
            let panel = PanelShown {
                rect: [0, 28, size[0], size[1]],
                ..panel_a(&task, &outcome, view)
            };
            let labels = panel_labels(&panel, Layers::ALL, 0.0, 1.0);
            let css: Vec<DVec2> = world
                .iter()
                .map(|&w| view.to_px(w) + DVec2::new(0.0, 28.0))
                .collect();
            let names: Vec<&Label> = (1..=3)
                .map(|i| labels.iter().find(|l| l.text == format!("V{i}")))
                .map(|label| label.expect("named"))
                .collect();
            let named: Vec<DVec2> = names.iter().map(|l| DVec2::from(l.at)).collect();
            let leaders: Vec<Option<[DVec2; 2]>> = names
                .iter()
                .map(|l| l.leader_line().map(|line| line.map(DVec2::from)))
                .collect();
            let nearest = |i: usize, n: &DVec2| {
                let own = n.distance(css[i]);
                (0..3).all(|j| j == i || own <= n.distance(css[j]) * 2.0 / 3.0)
            };
            let joined = |i: usize| {
                leaders[i].is_some_and(|line| {
                    let others = (0..3).filter(|&j| j != i);
                    line[0].distance(css[i]) < 1e-9
                        && others
                            .clone()
                            .all(|j| distance_to_segment(css[j], line[0], line[1]) >= 6.0)
                        && others
                            .filter_map(|j| leaders[j])
                            .all(|l| !segments_cross(l, line))
                })
            };
            let each_own = named
                .iter()
                .enumerate()
                .all(|(i, n)| nearest(i, n) || joined(i));
            let along = (css[2] - css[0]).normalize();
            let order: Vec<f64> = named.iter().map(|n| (*n - css[0]).dot(along)).collect();
            let side: Vec<f64> = named
                .iter()
                .zip(&css)
                .map(|(n, p)| (*n - *p).perp_dot(along))
                .collect();
            let in_a_row = order[0] < order[1]
                && order[1] < order[2]
                && side
                    .iter()
                    .all(|s| s.signum() == side[0].signum() && s.abs() >= 14.0);
            assert!(each_own || in_a_row, "{size:?}: {named:?} for {css:?}");

            for (i, a) in named.iter().enumerate() {
                for b in &named[i + 1..] {
                    assert!(
                        (a.x - b.x).abs() >= 22.0 || (a.y - b.y).abs() >= 14.0,
                        "{size:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_target_and_via_labels_sit_beside_their_marks_and_the_angles_by_their_arcs() {
        let json = include_str!("../../scenarios/figures/fig11-via-line-rect.json");
        let (task, outcome) = planned(json);
        let view = View::fit(
            DVec2::new(-40.0, -50.0),
            DVec2::new(130.0, 130.0),
            [800, 600],
            8.0,
        );
        let panel = panel_a(&task, &outcome, view);
        // The final movement's one via point (the tried ones, Fig. 15's row, are another test's).
        let layers = Layers {
            attempts: false,
            ..Layers::ALL
        };
        let labels = panel_labels(&panel, layers, 0.0, 1.0);
        let css = |world: DVec2| view.to_px(world) + DVec2::new(0.0, 28.0);
        let named = |text: &str| {
            let label = labels.iter().find(|l| l.text == text).expect(text);
            DVec2::from(label.at)
        };
        // The target's ring is 12 px in radius (2.5 px wide), its ticks lie on the axes from 14
        // to 20 px out: the label's box (a 14 px "T", about 12 × 18 px) sits between the upper
        // and right ticks, clear of the ring, and close to it.
        let t = named("T") - css(task.target);
        let corner = t + DVec2::new(-6.0, 9.0);
        assert!(
            corner.x > 1.25 && corner.y < -1.25,
            "clear of the ticks: {t}"
        );
        assert!(corner.length() > 13.25, "clear of the ring: {t}");
        assert!(t.length() < 30.0, "beside the ring: {t}");
        let (_, via) = via_points(outcome.avoidance.as_ref().unwrap(), false)
            .next()
            .unwrap();
        // V1 on a diagonal beside its mark, up and right unless a limb lies there (here the
        // via posture's forearm, which ends at the via point): then further out.
        let v = named("V1") - css(via);
        assert!(
            v.x.abs() > 5.0 && v.y.abs() > 5.0 && v.length() < 35.0,
            "{v}"
        );
        let arcs = annotate::angle_arcs(&task.body, &task.start, 1.0 / view.scale);
        let shoulder = named("θ2") - css(arcs[1].centre);
        let out = |beyond: f64| TAG_OUT_PX.iter().any(|o| (beyond - o).abs() < 1e-9);
        let beyond = shoulder.length() - arcs[1].radius_px;
        assert!(out(beyond), "{shoulder}");
        // θ3 at the elbow, 17 cm above the hip, would cover θ1 there: it moves along its arc.
        let (hip, elbow) = (named("θ1"), named("θ3"));
        assert!((hip.x - elbow.x).abs() >= 20.0 || (hip.y - elbow.y).abs() >= 14.0);
        let beyond = (elbow - css(arcs[2].centre)).length() - arcs[2].radius_px;
        assert!(out(beyond), "{elbow}");
        let value = named(&format!("θ3 = {:.0}°", task.start.0[2]));
        assert_eq!(
            value,
            DVec2::new(8.0, 28.0 + 46.0),
            "the values from the corner"
        );
        let sides: Vec<LabelKind> = labels
            .iter()
            .filter(|l| matches!(l.kind, LabelKind::Above | LabelKind::Below))
            .map(|l| l.kind)
            .collect();
        assert_eq!(sides, [LabelKind::Above, LabelKind::Below], "one JTO line");
        assert!(labels.iter().any(|l| l.text == "10 cm"));
    }

    #[test]
    fn the_legend_lists_the_layers_drawn_with_their_marks() {
        let drawn = Layers {
            path: true,
            classes: true,
            angles: true,
            ..Layers::NONE
        };
        let legend = legend(drawn, &[], &[]);
        let names: Vec<&str> = legend.iter().map(|e| e.name).collect();
        assert_eq!(names, ["path", "angles", "classes"]);
        assert_eq!(legend[0].swatches, [(Mark::Line, palette::PATH)]);
        assert_eq!(legend[1].swatches.len(), 3, "one arc per joint");
        assert_eq!(
            legend[2].swatches,
            [
                (Mark::Dots, palette::ABOVE),
                (Mark::Diamond, palette::BELOW)
            ]
        );
        assert!(super::legend(Layers::NONE, &[], &[]).is_empty());
        // The figure's row names its orange fingertip dot too.
        let figure = Layers {
            figure: true,
            ..Layers::NONE
        };
        let row = super::legend(figure, &[], &[]).remove(0);
        assert_eq!(row.name, "figure");
        assert!(row.swatches.contains(&(Mark::Dots, FINGERTIP)), "{row:?}");
    }

    /// Every drawn thing has its row: each ghost posture in its own colour, the obstacle's
    /// handles, the underlines of "above" and "below", and the seat drawn in every panel.
    #[test]
    fn the_legend_names_each_posture_the_handles_the_sides_and_the_seat() {
        let json = include_str!("../../scenarios/figures/fig13-delay-60.json");
        let (task, outcome) = planned(json);
        let view = View::fit(DVec2::splat(-130.0), DVec2::splat(130.0), [800, 600], 8.0);
        let panel = panel_a(&task, &outcome, view);
        let drawn = Layers {
            obstacles: true,
            construction: true,
            ghosts: true,
            figure: true,
            ..Layers::NONE
        };
        let labels = panel_labels(&panel, drawn, 0.0, 1.0);
        let panels = [panel];
        let legend = legend(drawn, &panels, &labels);
        let row = |name: &str| legend.iter().find(|e| e.name == name).expect(name);
        let names: Vec<&str> = legend.iter().map(|e| e.name).collect();
        assert_eq!(
            names,
            [
                "obstacles",
                "handles",
                "construction",
                "sides",
                "start",
                "via",
                "goal",
                "figure",
                "seat"
            ]
        );
        for (name, colour) in [
            ("start", palette::START),
            ("via", palette::VIA),
            ("goal", palette::GOAL),
        ] {
            assert_eq!(row(name).swatches, [(Mark::Ghost, colour)], "{name}");
            assert_eq!(row(name).layer, Some("ghosts"));
        }
        assert_eq!(
            row("handles").swatches,
            [(Mark::Dots, palette::OBSTACLE_EDGE)]
        );
        assert_eq!(
            row("sides").swatches,
            [(Mark::Line, palette::ABOVE), (Mark::Dashed, palette::BELOW)]
        );
        assert_eq!(row("seat").layer, None);
        assert_eq!(row("seat").swatches, [(Mark::Figure, SCENERY)]);

        let without_sides: Vec<Label> = labels
            .into_iter()
            .filter(|l| l.kind != LabelKind::Above)
            .collect();
        let legend = super::legend(drawn, &panels, &without_sides);
        assert!(legend.iter().all(|e| e.name != "sides"), "no words, no row");
    }

    #[test]
    fn the_configuration_space_axes_name_both_angles_and_their_ranges() {
        let body = Body::default();
        let axes = space_axes(&body, [600, 8, 300, 300], 95.0, 2.0);
        let texts: Vec<&str> = axes.iter().map(|l| l.text.as_str()).collect();
        let [_, shoulder, elbow] = body.limits();
        for wanted in [
            "configuration space, hip θ1 = 95°".to_owned(),
            "shoulder θ2 (°) →".to_owned(),
            "elbow θ3 (°) ↑".to_owned(),
            format!("{:.0}", shoulder[0]),
            format!("{:.0}", shoulder[1]),
            format!("{:.0}", elbow[1]),
        ] {
            assert!(texts.contains(&wanted.as_str()), "{wanted} in {texts:?}");
        }
        for label in &axes {
            let [x, y] = label.at;
            assert!(
                (300.0..=450.0).contains(&x) && (4.0..=154.0).contains(&y),
                "{label:?}"
            );
        }
        // The two axes' lowest values, both in the map's bottom-left corner, stand apart:
        // "0" well above "120", not read as one with it.
        let tick = |text: String| axes.iter().find(|l| l.text == text).unwrap().at;
        let (low_elbow, low_shoulder) = (
            tick(format!("{:.0}", elbow[0])),
            tick(format!("{:.0}", shoulder[0])),
        );
        assert!(
            !overlap(low_elbow, low_shoulder, [16.0, 30.0]),
            "{low_elbow:?} {low_shoulder:?}"
        );
    }
}
