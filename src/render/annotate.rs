//! The annotations that say what the drawing shows, each a layer and each computed from the
//! model's own numbers: the joint angles as arcs (thesis Fig. 2: each angle swept
//! counter-clockwise from the extension of the segment before), the stored postures coloured by
//! their class above or below the JTO line (Fig. 9), the obstacle's part within reach that the
//! JTO line and the beams use (docs/model.md §7), and a scale bar of [`SCALE_BAR_CM`].

use glam::DVec2;

use super::View;
use super::reach::{drawn_postures, palette};
use super::scene::{FigureStyle, Scene};
use crate::model::partition::Side;
use crate::model::task::Outcome;
use crate::model::{Body, Posture, Task};

/// One joint angle as drawn: an arc about the joint from the direction the angle is measured
/// from, swept counter-clockwise by the angle (degrees).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AngleArc {
    pub centre: DVec2,
    /// The direction of the extension of the segment before (the thigh's, +x, for the hip).
    pub from_degrees: f64,
    pub sweep_degrees: f64,
    /// The arc's radius in pixels, smaller farther along the chain so that arcs never meet.
    pub radius_px: f64,
}

impl AngleArc {
    /// The point on the arc's bisector `beyond_px` pixels outside it, in a view of `px` cm per
    /// pixel: where its value is written.
    pub fn label_at(&self, beyond_px: f64, px: f64) -> DVec2 {
        self.label_along(0.5, beyond_px, px)
    }

    /// The point `beyond_px` pixels outside the arc, `fraction` of the way along its sweep, in
    /// a view of `px` cm per pixel: where its value is written when the middle is taken.
    pub fn label_along(&self, fraction: f64, beyond_px: f64, px: f64) -> DVec2 {
        let at = (self.from_degrees + self.sweep_degrees * fraction).to_radians();
        self.centre + DVec2::from_angle(at) * (self.radius_px + beyond_px) * px
    }
}

/// The arcs' least radii at the hip, shoulder and elbow (pixels).
const ARC_RADII_PX: [f64; 3] = [34.0, 26.0, 20.0];
/// The arcs' radii where the figure is drawn large (cm): on a phone's dense screen the least
/// radii in pixels lay under the joints' discs, and the elbow's arc could not be seen (Fig. 2).
const ARC_RADII_CM: [f64; 3] = [7.0, 5.5, 4.5];

/// θ1, θ2 and θ3 of `posture` as arcs about the hip, shoulder and elbow (Fig. 2, eq. 1–2), in
/// a view of `px` cm per pixel: the direction each is measured from is the sum of the angles
/// before it; each radius is [`ARC_RADII_CM`], or [`ARC_RADII_PX`] where that is larger.
pub fn angle_arcs(body: &Body, posture: &Posture, px: f64) -> [AngleArc; 3] {
    let joints = body.joints(posture);
    let mut from = 0.0;
    std::array::from_fn(|k| {
        let arc = AngleArc {
            centre: joints.0[k],
            from_degrees: from,
            sweep_degrees: posture.0[k],
            radius_px: ARC_RADII_PX[k].max(ARC_RADII_CM[k] / px),
        };
        from += posture.0[k];
        arc
    })
}

/// Draws the arcs of [`angle_arcs`], each in its joint's colour in the joint-angle plot, with a
/// dashed line along the direction it is measured from (the segment before, extended).
pub fn angles(scene: &mut Scene, body: &Body, posture: &Posture, px: f64) {
    for (arc, colour) in angle_arcs(body, posture, px)
        .iter()
        .zip(palette::JOINT_LINES)
    {
        let steps = (arc.sweep_degrees.abs() / 4.0).ceil().max(2.0) as usize;
        let points: Vec<DVec2> = (0..=steps)
            .map(|i| {
                let angle = arc.from_degrees + arc.sweep_degrees * i as f64 / steps as f64;
                arc.centre + DVec2::from_angle(angle.to_radians()) * arc.radius_px * px
            })
            .collect();
        scene.path(&points, 1.5 * px, colour);
        let reference = DVec2::from_angle(arc.from_degrees.to_radians());
        let end = arc.centre + reference * (arc.radius_px + 8.0) * px;
        scene.dashed_path(&[arc.centre, end], 0.75 * px, [4.0 * px, 3.0 * px], colour);
    }
}

/// The classes of the stored postures for the first obstacle's JTO line (Fig. 9), as the
/// search partitions them: each drawn posture's hand location with its class, `None` without
/// an obstacle.
pub fn classes(task: &Task) -> Option<Vec<(DVec2, Side)>> {
    let jto = task.jto(0)?;
    let rotations = task.knowledge.rotations();
    let classified = drawn_postures(rotations.len(), None)
        .map(|(i, _)| {
            let joints = task.body.joints_from(&rotations[i]);
            let hand = task.body.contact_location(&joints, &task.contact);
            (hand, task.class_of(&jto, &joints))
        })
        .collect();
    Some(classified)
}

/// The stored postures by class: a disc above the JTO line, a diamond below, in the colours
/// the configuration-space panel gives them too; and the two examples of
/// [`class_examples`] drawn whole, each in its class's colour.
pub fn draw_classes(scene: &mut Scene, task: &Task, px: f64) {
    for (hand, side) in classes(task).into_iter().flatten() {
        match side {
            Side::Above => scene.disc(hand, 2.5 * px, palette::ABOVE),
            Side::Below => {
                scene.rect(hand, DVec2::splat(4.2 * px), 45.0, 0.0, palette::BELOW);
            }
        }
    }
    let colours = [palette::ABOVE, palette::BELOW];
    for (posture, colour) in class_examples(task).into_iter().flatten().zip(colours) {
        scene.figure_at(&task.body.joints(&posture), FigureStyle::ghost(colour));
    }
}

/// How far from the obstacle (cm) Fig. 9's posture B's upper arm should cross the JTO line, so
/// that the crossing is seen: a forearm crossing by the obstacle lay under its disc, the beams
/// and the hand path.
const EXAMPLE_CROSSING_GAP_CM: f64 = 8.0;

/// Fig. 9's two examples among the stored postures: A, above the first obstacle's JTO line as
/// its shoulder is, and B, below it although its shoulder lies above the line (an arm segment
/// crossing the line flips the class: the thesis's posture B), preferably one whose upper arm
/// crosses the line [`EXAMPLE_CROSSING_GAP_CM`] or more from the obstacle. Each is the stored
/// posture of its kind whose hand lies nearest the target; `None` without an obstacle, or where
/// the knowledge base has no posture of one kind.
pub fn class_examples(task: &Task) -> Option<[Posture; 2]> {
    let jto = task.jto(0)?;
    let obstacle = task.obstacles.first()?;
    // Whether the upper arm (shoulder to elbow) crosses the line from the hip to the obstacle
    // that far from it.
    let crosses_clear = |shoulder: DVec2, elbow: DVec2| {
        let (from, to) = (jto.offset(shoulder), jto.offset(elbow));
        if from < 0.0 || to >= 0.0 {
            return false;
        }
        let crossing = shoulder.lerp(elbow, from / (from - to));
        let way = jto.center - jto.hip;
        let along = (crossing - jto.hip).dot(way) / way.length_squared();
        (0.0..=1.0).contains(&along) && obstacle.gap(crossing) >= EXAMPLE_CROSSING_GAP_CM
    };
    let nearest = |side: Side, crossing_seen: bool| {
        let of_kind = task.knowledge.postures().iter().filter(|p| {
            let joints = task.body.joints(p);
            let seen = !crossing_seen || crosses_clear(joints.0[1], joints.0[2]);
            jto.offset(joints.0[1]) >= 0.0 && task.class_of(&jto, &joints) == side && seen
        });
        let gap = |p: &&Posture| task.body.contact(p, &task.contact).distance(task.target);
        of_kind.min_by(|a, b| gap(a).total_cmp(&gap(b))).copied()
    };
    let below = nearest(Side::Below, true).or_else(|| nearest(Side::Below, false));
    Some([nearest(Side::Above, false)?, below?])
}

/// The outline of each obstacle's part within reach, dashed, when the obstacle reaches beyond
/// (docs/model.md §7): the part the JTO line and the beams are drawn to.
pub fn within_reach(scene: &mut Scene, task: &Task, px: f64) {
    for index in 0..task.obstacles.len() {
        if let Some(mut outline) = task.within_reach(index) {
            outline.extend(outline.first().copied());
            scene.dashed_path(&outline, 1.5 * px, [8.0 * px, 4.0 * px], palette::WITHIN);
        }
    }
}

/// The scale bar's length (cm).
pub const SCALE_BAR_CM: f64 = 10.0;

/// The scale bar's ends in world cm: [`SCALE_BAR_CM`] long, level, 24 pixels in from a corner
/// of the view. The corner is the first of bottom-right, bottom-left, top-right and top-left
/// where neither the bar nor its name above it lies on the seat, the start or target posture's
/// limbs, the hand path or an obstacle; where none is clear, bottom-right.
pub fn scale_bar(view: &View, task: &Task, outcome: &Outcome) -> [DVec2; 2] {
    let [w, h] = view.size_px.map(f64::from);
    let bar = view.scale * SCALE_BAR_CM;
    let corners = [
        DVec2::new(w - 24.0, h - 24.0),
        DVec2::new(24.0 + bar, h - 24.0),
        DVec2::new(w - 24.0, 48.0),
        DVec2::new(24.0 + bar, 48.0),
    ];
    let drawn = drawn_points(task, outcome, view);
    let clear = |right: DVec2| {
        let (min, max) = bar_box(view, right);
        let inside = |p: &DVec2| p.cmpge(min).all() && p.cmple(max).all();
        let grid = (0..=8).flat_map(|i| (0..=4).map(move |j| DVec2::new(i as f64, j as f64)));
        let mut samples = grid.map(|ij| min + (max - min) * ij / DVec2::new(8.0, 4.0));
        !drawn.iter().any(inside)
            && !samples.any(|p| task.obstacles.iter().any(|o| o.contains(view.to_world(p))))
    };
    let right = corners
        .into_iter()
        .find(|&c| clear(c))
        .unwrap_or(corners[0]);
    let right = view.to_world(right);
    [right - DVec2::new(SCALE_BAR_CM, 0.0), right]
}

/// The box (pixels, top-left and bottom-right) that the scale bar ending at `right` (pixels)
/// and its name above it take, with 4 pixels to spare: at least 60 pixels wide for the name.
fn bar_box(view: &View, right: DVec2) -> (DVec2, DVec2) {
    let bar = view.scale * SCALE_BAR_CM;
    let half = (bar / 2.0).max(26.0) + 4.0;
    let middle = right.x - bar / 2.0;
    (
        DVec2::new(middle - half, right.y - 30.0),
        DVec2::new(middle + half, right.y + 10.0),
    )
}

/// The segments (world cm) of what every panel draws, whatever its layers: the seat's thigh and
/// shank, and the limbs of the start posture and of the posture the movement ends in (the start
/// when nothing moves). The scale bar keeps off them.
pub fn always_drawn(task: &Task, outcome: &Outcome) -> Vec<(DVec2, DVec2)> {
    let body = &task.body;
    let end = outcome
        .trajectory
        .samples
        .last()
        .map_or(task.start, |s| s.posture);
    let [hip, knee, foot] = body.scenery();
    let mut segments = vec![(hip, knee), (knee, foot)];
    for posture in [task.start, end] {
        segments.extend(body.joints(&posture).segments());
    }
    segments
}

/// Points (pixels) along what a panel always draws ([`always_drawn`]) and the hand path, each
/// segment sampled every few pixels.
fn drawn_points(task: &Task, outcome: &Outcome, view: &View) -> Vec<DVec2> {
    let mut points: Vec<DVec2> = outcome
        .trajectory
        .samples
        .iter()
        .map(|s| view.to_px(s.contact))
        .collect();
    for (a, b) in always_drawn(task, outcome) {
        let (a, b) = (view.to_px(a), view.to_px(b));
        let steps = (a.distance(b) / 4.0).ceil().max(1.0) as u32;
        points.extend((0..=steps).map(|i| a.lerp(b, f64::from(i) / f64::from(steps))));
    }
    points
}

/// Draws the scale bar with a tick up at each end.
pub fn draw_scale_bar(scene: &mut Scene, view: &View, task: &Task, outcome: &Outcome) {
    let px = 1.0 / view.scale;
    let [a, b] = scale_bar(view, task, outcome);
    scene.line(a, b, 1.5 * px, palette::SCALE);
    for end in [a, b] {
        scene.line(end, end + DVec2::Y * 7.0 * px, 1.5 * px, palette::SCALE);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Scenario;

    /// However large the figure is drawn, each arc runs clear outside its joint's disc, by 10
    /// pixels at least (at 20 px a cm the elbow's arc of 20 px lay inside its 36 px disc).
    #[test]
    fn each_arc_runs_outside_its_joints_disc_at_any_scale() {
        let (body, posture) = (Body::default(), Posture([100.0, 250.0, 40.0]));
        for px_per_cm in [1.0, 2.0, 5.0, 7.0, 10.0, 20.0, 40.0] {
            let [_, joint] = Scene::figure_radii_px(px_per_cm);
            for arc in angle_arcs(&body, &posture, 1.0 / px_per_cm) {
                assert!(
                    arc.radius_px >= joint + 10.0,
                    "{px_per_cm} px/cm: an arc of {} px about a disc of {joint} px",
                    arc.radius_px
                );
            }
        }
    }

    #[test]
    fn each_arc_turns_about_its_joint_from_the_segment_before_by_its_angle() {
        let body = Body::default();
        let posture = Posture([100.0, 250.0, 40.0]);
        let joints = body.joints(&posture);
        let arcs = angle_arcs(&body, &posture, 1.0);
        for (k, arc) in arcs.iter().enumerate() {
            assert_eq!(arc.centre, joints.0[k], "joint {k}");
            assert_eq!(arc.sweep_degrees, posture.0[k]);
            // The arc ends along the segment the angle turns.
            let end = DVec2::from_angle((arc.from_degrees + arc.sweep_degrees).to_radians());
            let segment = (joints.0[k + 1] - joints.0[k]).normalize();
            assert!(
                (end - segment).length() < 1e-9,
                "joint {k}: {end} vs {segment}"
            );
        }
        assert_eq!(
            arcs[0].from_degrees, 0.0,
            "the hip's from the thigh, along +x"
        );
    }

    #[test]
    fn the_classes_drawn_are_the_partition_the_search_uses() {
        let json = r#"{"target": [53.1, 55.6], "obstacles": [{"circle": {"center": [56.3, 44.4], "radius": 5.1}}]}"#;
        let task = Scenario::from_json(json).unwrap().to_task().unwrap();
        let jto = task.jto(0).unwrap();
        let classes = classes(&task).unwrap();
        assert_eq!(classes.len(), task.knowledge.len());
        let mut counts = [0, 0];
        for ((hand, side), posture) in classes.iter().zip(task.knowledge.postures()) {
            let joints = task.body.joints(posture);
            // Worked here from the definition (Fig. 9): the shoulder's side of the line, flipped
            // by each arm segment that crosses the segment hip → centre.
            let crosses = |a: DVec2, b: DVec2| {
                let side = |p: DVec2| (jto.center - jto.hip).perp_dot(p - jto.hip).signum();
                let other = |p: DVec2| (b - a).perp_dot(p - a).signum();
                side(a) != side(b) && other(jto.hip) != other(jto.center)
            };
            let mut above = jto.offset(joints.0[1]) >= 0.0;
            for k in 1..3 {
                if crosses(joints.0[k], joints.0[k + 1]) {
                    above = !above;
                }
            }
            assert_eq!(*side == Side::Above, above, "posture {posture:?}");
            assert_eq!(*hand, joints.fingertip());
            counts[usize::from(above)] += 1;
        }
        assert!(
            counts[0] > 0 && counts[1] > 0,
            "both classes drawn: {counts:?}"
        );
        let mut scene = Scene::new(palette::PAGE);
        draw_classes(&mut scene, &task, 0.5);
        let colours = |c| scene.primitives.iter().filter(|p| p.color == c).count();
        // Beyond one mark per stored posture, each class's example drawn whole.
        let mut example = Scene::new(palette::PAGE);
        let [a, _] = class_examples(&task).unwrap();
        example.figure_at(&task.body.joints(&a), FigureStyle::ghost(palette::ABOVE));
        let whole = example.primitives.len();
        assert_eq!(
            [colours(palette::BELOW), colours(palette::ABOVE)],
            [counts[0] + whole, counts[1] + whole]
        );
    }

    /// Fig. 9's examples: A is classed above as its shoulder lies; B is classed below although
    /// its shoulder lies above the line, its upper arm crossing the line well clear of the
    /// obstacle and flipping its class; both are stored postures.
    #[test]
    fn fig_9s_example_b_is_below_though_its_shoulder_is_above() {
        let json = include_str!("../../scenarios/figures/fig09-partitioning.json");
        let task = Scenario::from_json(json).unwrap().to_task().unwrap();
        let jto = task.jto(0).unwrap();
        let [a, b] = class_examples(&task).expect("both examples");
        for (posture, side) in [(a, Side::Above), (b, Side::Below)] {
            let joints = task.body.joints(&posture);
            assert!(jto.offset(joints.0[1]) >= 0.0, "the shoulder is above");
            assert_eq!(task.class_of(&jto, &joints), side);
            assert!(task.knowledge.postures().contains(&posture));
        }
        // B's upper arm crosses the line, where it is seen: well clear of the obstacle.
        let joints = task.body.joints(&b);
        let (shoulder, elbow) = (joints.0[1], joints.0[2]);
        let (from, to) = (jto.offset(shoulder), jto.offset(elbow));
        assert!(to < 0.0, "B's elbow lies below the line");
        let crossing = shoulder.lerp(elbow, from / (from - to));
        let gap = task.obstacles[0].gap(crossing);
        assert!(
            gap >= EXAMPLE_CROSSING_GAP_CM,
            "B crosses {gap:.1} cm from it"
        );
        let none = Scenario::from_json(r#"{"target": [77.3, 18.1]}"#).unwrap();
        assert_eq!(class_examples(&none.to_task().unwrap()), None);
    }

    /// A task planned at `json`, for the scale bar to keep off.
    fn planned(json: &str) -> (Task, Outcome) {
        let task = Scenario::from_json(json).unwrap().to_task().unwrap();
        let outcome = task.plan(false).unwrap();
        (task, outcome)
    }

    #[test]
    fn the_scale_bar_is_ten_centimetres_at_the_views_scale() {
        let view = View::fit(
            DVec2::new(-40.0, -50.0),
            DVec2::new(130.0, 130.0),
            [640, 480],
            8.0,
        );
        let (task, outcome) = planned("{}");
        let [a, b] = scale_bar(&view, &task, &outcome);
        assert!((view.to_px(b).x - view.to_px(a).x - 10.0 * view.scale).abs() < 1e-9);
        assert_eq!(a.y, b.y);
        assert!((view.to_px(b) - DVec2::new(616.0, 456.0)).length() < 1e-9);
    }

    /// Framed close on the figure, the bottom-right corner lies on the seat's shank: the bar
    /// goes to the next corner, and neither it nor its name lies on anything drawn.
    #[test]
    fn the_scale_bar_keeps_off_the_seat_and_the_figure() {
        let (task, outcome) = planned(r#"{"target": [40, 85]}"#);
        let [_, knee, foot] = task.body.scenery();
        let view = View::fit(
            DVec2::new(-10.0, foot.y),
            DVec2::new(knee.x + 8.0, 90.0),
            [200, 240],
            0.0,
        );
        let drawn = drawn_points(&task, &outcome, &view);
        let on_bar = |right: DVec2| {
            let (min, max) = bar_box(&view, view.to_px(right));
            let inside = |p: &&DVec2| p.cmpge(min).all() && p.cmple(max).all();
            drawn.iter().find(inside).copied()
        };
        let corner = view.to_world(DVec2::new(176.0, 216.0));
        assert!(on_bar(corner).is_some(), "the corner is on the seat");
        let [_, b] = scale_bar(&view, &task, &outcome);
        assert_eq!(on_bar(b), None, "the bar ending at {b} lies on the figure");
    }

    #[test]
    fn only_an_obstacle_reaching_beyond_reach_has_its_part_within_reach_drawn() {
        let table = r#"{"obstacles": [{"rect": {"center": [270, 23], "size": [500, 4]}}]}"#;
        let small = r#"{"obstacles": [{"circle": {"center": [56.3, 44.4], "radius": 5.1}}]}"#;
        for (json, drawn) in [(table, true), (small, false)] {
            let task = Scenario::from_json(json).unwrap().to_task().unwrap();
            let mut scene = Scene::new(palette::PAGE);
            within_reach(&mut scene, &task, 0.5);
            assert_eq!(!scene.primitives.is_empty(), drawn, "{json}");
            let reach = task.body.lever_arms(&task.contact)[0];
            for p in &scene.primitives {
                if let crate::render::Shape::Capsule { a, .. } = p.shape {
                    assert!(a.distance(task.body.hip()) <= reach + 1e-6, "{a}");
                }
            }
        }
    }
}
