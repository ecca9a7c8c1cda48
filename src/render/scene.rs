//! What to draw, as plain data: a background and a list of primitives (capsules, that is thick
//! lines and discs, and rotated rectangles, filled or outlined), drawn in order, later ones on
//! top.

use glam::DVec2;

use super::Color;
use crate::model::{Body, Joints, Posture};

/// A shape in world centimetres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// The segment `a`–`b` thickened by `radius` on every side: a thick line with round caps,
    /// or a disc when `a == b`.
    Capsule { a: DVec2, b: DVec2, radius: f64 },
    /// A rectangle of half-size `half` around `center`, turned counter-clockwise by `angle`
    /// radians.
    Rect {
        center: DVec2,
        half: DVec2,
        angle: f64,
    },
}

/// A shape, filled or outlined, in one colour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Primitive {
    pub shape: Shape,
    /// 0 fills the shape; more draws only a band this wide (cm) inside its edge.
    pub outline: f64,
    pub color: Color,
}

/// Background colour of the scene.
pub const BACKGROUND: Color = Color::hex(0xf8f6f1);
/// Colour of the scenery: thigh and shank, which do not move.
pub const SCENERY: Color = Color::hex(0x8a8479);
/// Colour of the moving segments: torso, upper arm, forearm.
pub const LIMB: Color = Color::hex(0x2b4c7e);
/// Colour of the joint discs.
pub const JOINT: Color = Color::hex(0x14213d);
/// Colour of the fingertip mark.
pub const FINGERTIP: Color = Color::hex(0xd55e00);

/// Half the thickness of a drawn limb (cm). The model's limbs are lines (a limb thickness of 0,
/// docs/model.md §7), so the stick figure is drawn thin, as the thesis's is: drawn 4 cm thick,
/// a limb that clears an obstacle by under 2 cm looked as if it touched it (Fig. 16–18).
pub const LIMB_RADIUS: f64 = 1.0;
/// Radius of a joint disc (cm).
pub const JOINT_RADIUS: f64 = 1.8;
/// Radius of the fingertip mark (cm).
pub const FINGERTIP_RADIUS: f64 = 1.5;
/// The least half-thickness of a drawn limb (pixels): where a centimetre is under 3.5 pixels
/// (the whole work-space on a laptop, any figure on a phone), the figure is drawn thicker, in
/// proportion, so that its 2 cm limbs do not thin to a hairline ([`Scene::thick_at`]).
pub const LEAST_LIMB_PX: f64 = 3.5;

/// A background and the primitives drawn over it, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub background: Color,
    pub primitives: Vec<Primitive>,
    /// How many times thicker than [`LIMB_RADIUS`] and the joints' radii the figure and the
    /// seat are drawn (1, or more at a small scale: [`Scene::thick_at`]).
    pub figure_scale: f64,
}

impl Scene {
    /// The seated figure at `posture`: thigh and shank as scenery, torso, upper arm and forearm
    /// as thick lines, the joints as discs and the fingertip marked (thesis Fig. 2).
    pub fn figure(body: &Body, posture: &Posture) -> Self {
        let mut scene = Self::new(BACKGROUND);
        scene.scenery(body);
        scene.figure_at(&body.joints(posture), FigureStyle::SOLID);
        scene
    }

    /// An empty scene.
    pub fn new(background: Color) -> Self {
        Self {
            background,
            primitives: Vec::new(),
            figure_scale: 1.0,
        }
    }

    /// Draws the figure and the seat no thinner than [`LEAST_LIMB_PX`] a limb's half at a view
    /// of `px` cm a pixel.
    pub fn thick_at(&mut self, px: f64) {
        self.figure_scale = (LEAST_LIMB_PX * px / LIMB_RADIUS).max(1.0);
    }

    /// How wide the figure is drawn at `px_per_cm` pixels a centimetre, as [`Scene::thick_at`]
    /// draws it: a limb's half-thickness and a joint disc's radius, in pixels. A name must keep
    /// this far off a limb's line, which is all the model knows of it.
    pub fn figure_radii_px(px_per_cm: f64) -> [f64; 2] {
        let limb = (LIMB_RADIUS * px_per_cm).max(LEAST_LIMB_PX);
        [limb, limb * JOINT_RADIUS / LIMB_RADIUS]
    }

    /// Adds the thigh and shank, which never move.
    pub fn scenery(&mut self, body: &Body) {
        let [hip, knee, foot] = body.scenery();
        let radius = LIMB_RADIUS * self.figure_scale;
        self.line(hip, knee, radius, SCENERY);
        self.line(knee, foot, radius, SCENERY);
    }

    /// Adds the moving segments, the joints and the fingertip at `joints`, in `style`.
    pub fn figure_at(&mut self, joints: &Joints, style: FigureStyle) {
        let scale = style.scale * self.figure_scale;
        for (k, (a, b)) in joints.segments().into_iter().enumerate() {
            self.line(a, b, LIMB_RADIUS * scale, style.limbs[k]);
        }
        for &p in &joints.0[..joints.0.len() - 1] {
            self.disc(p, JOINT_RADIUS * scale, style.joints);
        }
        self.disc(
            joints.fingertip(),
            FINGERTIP_RADIUS * scale,
            style.fingertip,
        );
    }

    /// Adds a thick line.
    pub fn line(&mut self, a: DVec2, b: DVec2, radius: f64, color: Color) {
        self.primitives.push(Primitive {
            shape: Shape::Capsule { a, b, radius },
            outline: 0.0,
            color,
        });
    }

    /// Adds a filled disc.
    pub fn disc(&mut self, centre: DVec2, radius: f64, color: Color) {
        self.line(centre, centre, radius, color);
    }

    /// Adds a circle outline `width` wide.
    pub fn ring(&mut self, centre: DVec2, radius: f64, width: f64, color: Color) {
        self.primitives.push(Primitive {
            shape: Shape::Capsule {
                a: centre,
                b: centre,
                radius,
            },
            outline: width,
            color,
        });
    }

    /// Adds a rectangle, filled (`outline` 0) or outlined.
    pub fn rect(
        &mut self,
        center: DVec2,
        size: DVec2,
        angle_degrees: f64,
        outline: f64,
        color: Color,
    ) {
        self.primitives.push(Primitive {
            shape: Shape::Rect {
                center,
                half: size / 2.0,
                angle: angle_degrees.to_radians(),
            },
            outline,
            color,
        });
    }

    /// Adds a path through `points` as thick lines, skipping points closer than `radius` to
    /// the last one drawn so that long, finely sampled paths stay cheap to draw.
    pub fn path(&mut self, points: &[DVec2], radius: f64, color: Color) {
        let Some(&first) = points.first() else {
            return;
        };
        let mut last = first;
        for (i, &p) in points.iter().enumerate().skip(1) {
            if p.distance(last) >= radius || i + 1 == points.len() {
                self.line(last, p, radius, color);
                last = p;
            }
        }
    }

    /// Adds a dashed path through `points`: dashes `dash` long with `gap` between them (cm),
    /// so that paths are told apart by their pattern as well as their colour. Points closer
    /// than `radius` to the last one kept are skipped, as in [`Scene::path`].
    pub fn dashed_path(
        &mut self,
        points: &[DVec2],
        radius: f64,
        [dash, gap]: [f64; 2],
        color: Color,
    ) {
        let period = dash + gap;
        if !(dash > 0.0 && gap >= 0.0 && period.is_finite()) {
            return;
        }
        let mut kept: Vec<DVec2> = points.first().copied().into_iter().collect();
        for (i, &p) in points.iter().enumerate().skip(1) {
            if kept.last().is_some_and(|&l| p.distance(l) >= radius) || i + 1 == points.len() {
                kept.push(p);
            }
        }
        // Dashes are counted by their index along the whole path, so every step moves on by a
        // whole period and rounding can never stall the loop.
        let mut along = 0.0;
        for pair in kept.windows(2) {
            let (a, b, length) = (pair[0], pair[1], pair[0].distance(pair[1]));
            let end = along + length;
            let mut k = (along / period).floor();
            while k * period < end {
                let (from, to) = ((k * period).max(along), (k * period + dash).min(end));
                if to > from {
                    let at = |d: f64| a.lerp(b, (d - along) / length);
                    self.line(at(from), at(to), radius, color);
                }
                k += 1.0;
            }
            along = end;
        }
    }

    /// Adds a dashed path as [`Scene::dashed_path`] does, but with the dashes counted from
    /// both ends towards the point of the path nearest `corner`: paths that share their
    /// start or their end then share their dashes there. Fig. 15's movements through one via
    /// point, whose delays differ, run together from the start towards the via point and
    /// from near it to the target; with dashes counted from the start alone their dots fell
    /// in between each other's and read as one solid line.
    pub fn dashed_path_from_ends(
        &mut self,
        points: &[DVec2],
        corner: DVec2,
        radius: f64,
        pattern: [f64; 2],
        color: Color,
    ) {
        let Some(cut) = (0..points.len()).min_by(|&a, &b| {
            points[a]
                .distance(corner)
                .total_cmp(&points[b].distance(corner))
        }) else {
            return;
        };
        let back: Vec<DVec2> = points[cut..].iter().rev().copied().collect();
        self.dashed_path(&points[..=cut], radius, pattern, color);
        self.dashed_path(&back, radius, pattern, color);
    }

    /// Adds a cross (×) of arms `size` long centred on `at`: the mark of a collision.
    pub fn cross(&mut self, at: DVec2, size: f64, radius: f64, color: Color) {
        for d in [DVec2::new(1.0, 1.0), DVec2::new(1.0, -1.0)] {
            let arm = d.normalize() * size;
            self.line(at - arm, at + arm, radius, color);
        }
    }

    /// The world box that a view of `body` should show: everything its contact point can reach
    /// in front of the figure and above the floor, and a little behind its back, where reaches
    /// seldom go (zooming out shows the rest).
    pub fn workspace(body: &Body) -> (DVec2, DVec2) {
        let reach = body.reach();
        let hip = body.hip();
        let floor = body.scenery()[2].y - JOINT_RADIUS;
        (
            DVec2::new(hip.x - 0.3 * reach, floor),
            DVec2::new(hip.x + reach, hip.y + reach),
        )
    }
}

/// How a figure is drawn: one colour per segment (so that a colliding one can stand out),
/// the joints' and fingertip's colours, and a size factor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FigureStyle {
    pub limbs: [Color; 3],
    pub joints: Color,
    pub fingertip: Color,
    pub scale: f64,
}

impl FigureStyle {
    /// The figure itself.
    pub const SOLID: Self = Self {
        limbs: [LIMB; 3],
        joints: JOINT,
        fingertip: FINGERTIP,
        scale: 1.0,
    };

    /// A faint, thinner copy in `color` (ghost postures, strobes).
    /// How much thinner than the figure a ghost is drawn.
    pub const GHOST_SCALE: f64 = 0.6;

    pub fn ghost(color: Color) -> Self {
        Self {
            limbs: [color; 3],
            joints: color,
            fingertip: color,
            scale: Self::GHOST_SCALE,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::body::DEFAULT_START;

    /// Thin where a centimetre is many pixels, no thinner than 3.5 px a limb's half where it is
    /// few: at 2 px a centimetre the limbs are drawn 1.75 cm in half-thickness, and the joints
    /// in proportion.
    #[test]
    fn the_figure_is_never_drawn_thinner_than_its_least_pixels() {
        let body = Body::default();
        let radii = |px_per_cm: f64| {
            let mut scene = Scene::new(BACKGROUND);
            scene.thick_at(1.0 / px_per_cm);
            scene.figure_at(&body.joints(&DEFAULT_START), FigureStyle::SOLID);
            let radius = |k: usize| match scene.primitives[k].shape {
                Shape::Capsule { radius, .. } => radius,
                _ => unreachable!("limbs and joints are capsules"),
            };
            (radius(0), radius(3))
        };
        assert_eq!(radii(10.0), (LIMB_RADIUS, JOINT_RADIUS));
        let (limb, joint) = radii(2.0);
        assert!((limb * 2.0 - LEAST_LIMB_PX).abs() < 1e-12, "{limb}");
        assert!((joint / limb - JOINT_RADIUS / LIMB_RADIUS).abs() < 1e-12);
        for px_per_cm in [2.0, 10.0] {
            let [limb, joint] = Scene::figure_radii_px(px_per_cm);
            let (drawn_limb, drawn_joint) = radii(px_per_cm);
            assert!((limb - drawn_limb * px_per_cm).abs() < 1e-12, "{limb}");
            assert!((joint - drawn_joint * px_per_cm).abs() < 1e-12, "{joint}");
        }
    }

    #[test]
    fn the_figure_draws_scenery_limbs_joints_and_the_fingertip_in_order() {
        let body = Body::default();
        let scene = Scene::figure(&body, &DEFAULT_START);
        let colours: Vec<Color> = scene.primitives.iter().map(|c| c.color).collect();
        assert_eq!(
            colours,
            [
                SCENERY, SCENERY, LIMB, LIMB, LIMB, JOINT, JOINT, JOINT, FINGERTIP
            ]
        );
        let tip = scene.primitives.last().unwrap().shape;
        let fingertip = body.joints(&DEFAULT_START).fingertip();
        let radius = FINGERTIP_RADIUS;
        assert_eq!(
            tip,
            Shape::Capsule {
                a: fingertip,
                b: fingertip,
                radius
            }
        );
    }

    /// Fig. 15's bundles: two paths that share their first and last legs but not the length
    /// between share their dashes on both legs when the dashes are counted from the ends, and
    /// not on the last leg when they are counted from the start alone.
    #[test]
    fn dashes_counted_from_the_ends_coincide_where_paths_share_an_end() {
        let v = |x: f64, y: f64| DVec2::new(x, y);
        let short = [v(0.0, 0.0), v(0.0, 10.0), v(10.0, 10.0), v(10.0, 20.0)];
        let long = [
            v(0.0, 0.0),
            v(0.0, 10.0),
            v(5.0, 12.0),
            v(10.0, 10.0),
            v(10.0, 20.0),
        ];
        let on_leg = |scene: Scene, x: f64, ys: std::ops::Range<f64>| -> Vec<(DVec2, DVec2)> {
            let mut dashes: Vec<(DVec2, DVec2)> = scene
                .primitives
                .iter()
                .filter_map(|p| match p.shape {
                    Shape::Capsule { a, b, .. } => Some((a.min(b), a.max(b))),
                    Shape::Rect { .. } => None,
                })
                .filter(|(a, b)| a.x == x && b.x == x && ys.contains(&a.y) && b.y <= ys.end)
                .collect();
            dashes.sort_by(|p, q| p.0.y.total_cmp(&q.0.y));
            dashes
        };
        let drawn = |points: &[DVec2], from_ends: bool| {
            let mut scene = Scene::new(BACKGROUND);
            if from_ends {
                scene.dashed_path_from_ends(points, v(4.0, 11.0), 0.1, [1.0, 2.0], LIMB);
            } else {
                scene.dashed_path(points, 0.1, [1.0, 2.0], LIMB);
            }
            scene
        };
        let near = |a: &[(DVec2, DVec2)], b: &[(DVec2, DVec2)]| {
            a.len() == b.len()
                && a.iter()
                    .zip(b)
                    .all(|(p, q)| p.0.distance(q.0) < 1e-9 && p.1.distance(q.1) < 1e-9)
        };
        for (x, ys) in [(0.0, 0.0..10.0), (10.0, 10.0..20.0)] {
            let (a, b) = (
                on_leg(drawn(&short, true), x, ys.clone()),
                on_leg(drawn(&long, true), x, ys),
            );
            assert!(a.len() >= 3 && near(&a, &b), "{a:?} {b:?}");
        }
        let (a, b) = (
            on_leg(drawn(&short, false), 10.0, 10.0..20.0),
            on_leg(drawn(&long, false), 10.0, 10.0..20.0),
        );
        assert!(
            !near(&a, &b),
            "counted from the start, the last legs' dashes differ"
        );
    }

    #[test]
    fn a_path_skips_points_closer_than_its_width_but_keeps_its_ends() {
        let mut scene = Scene::new(BACKGROUND);
        let points: Vec<DVec2> = (0..=100)
            .map(|i| DVec2::new(f64::from(i) * 0.1, 0.0))
            .collect();
        scene.path(&points, 0.5, LIMB);
        assert_eq!(scene.primitives.len(), 20);
        let Shape::Capsule { b, .. } = scene.primitives.last().unwrap().shape else {
            panic!()
        };
        assert_eq!(b, DVec2::new(10.0, 0.0));
    }

    #[test]
    fn the_workspace_holds_every_reach_in_front_and_the_feet() {
        let body = Body::default();
        let (min, max) = Scene::workspace(&body);
        assert!(min.x < -30.0 && max.x >= 128.0 && max.y >= 128.0);
        assert!(min.y <= body.scenery()[2].y);
    }
}
