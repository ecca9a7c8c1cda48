//! What to draw, as plain data: a background and a list of capsules (a segment with a radius;
//! a disc is a capsule whose ends coincide), drawn in order, later ones on top.

use glam::DVec2;

use super::Color;
use crate::model::{Body, Posture};

/// A segment from `a` to `b` (cm) thickened by `radius` (cm) on every side: a thick line with
/// round caps, or a disc when `a == b`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capsule {
    pub a: DVec2,
    pub b: DVec2,
    pub radius: f64,
    pub color: Color,
}

/// Background colour of the scene.
pub const BACKGROUND: Color = Color::hex(0xf8f6f1);
/// Colour of the scenery: thigh and shank, which do not move.
pub const SCENERY: Color = Color::hex(0xb8b2a7);
/// Colour of the moving segments: torso, upper arm, forearm.
pub const LIMB: Color = Color::hex(0x2b4c7e);
/// Colour of the joint discs.
pub const JOINT: Color = Color::hex(0x14213d);
/// Colour of the fingertip mark.
pub const FINGERTIP: Color = Color::hex(0xe63946);

/// Half the thickness of a drawn limb (cm).
pub const LIMB_RADIUS: f64 = 2.0;
/// Radius of a joint disc (cm).
pub const JOINT_RADIUS: f64 = 3.0;
/// Radius of the fingertip mark (cm).
pub const FINGERTIP_RADIUS: f64 = 2.2;

/// A background and the capsules drawn over it, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub background: Color,
    pub capsules: Vec<Capsule>,
}

impl Scene {
    /// The seated figure at `posture`: thigh and shank as scenery, torso, upper arm and forearm
    /// as thick lines, the joints as discs and the fingertip marked (thesis Fig. 2).
    pub fn figure(body: &Body, posture: &Posture) -> Self {
        let joints = body.joints(posture);
        let [hip, knee, foot] = body.scenery();
        let mut capsules = vec![
            line(hip, knee, LIMB_RADIUS, SCENERY),
            line(knee, foot, LIMB_RADIUS, SCENERY),
        ];
        capsules.extend(
            joints
                .segments()
                .iter()
                .map(|&(a, b)| line(a, b, LIMB_RADIUS, LIMB)),
        );
        capsules.extend(
            joints.0[..joints.0.len() - 1]
                .iter()
                .map(|&p| disc(p, JOINT_RADIUS, JOINT)),
        );
        capsules.push(disc(joints.fingertip(), FINGERTIP_RADIUS, FINGERTIP));
        Self {
            background: BACKGROUND,
            capsules,
        }
    }

    /// The world box that a view of `body` should show: everything its contact point can reach
    /// around the hip, down to the floor under the feet.
    pub fn workspace(body: &Body) -> (DVec2, DVec2) {
        let reach = body.reach();
        let hip = body.hip();
        let floor = body.scenery()[2].y - JOINT_RADIUS;
        (
            DVec2::new(hip.x - reach, floor),
            DVec2::new(hip.x + reach, hip.y + reach),
        )
    }
}

fn line(a: DVec2, b: DVec2, radius: f64, color: Color) -> Capsule {
    Capsule {
        a,
        b,
        radius,
        color,
    }
}

fn disc(centre: DVec2, radius: f64, color: Color) -> Capsule {
    line(centre, centre, radius, color)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::body::DEFAULT_START;

    #[test]
    fn the_figure_draws_scenery_limbs_joints_and_the_fingertip_in_order() {
        let body = Body::default();
        let scene = Scene::figure(&body, &DEFAULT_START);
        let colours: Vec<Color> = scene.capsules.iter().map(|c| c.color).collect();
        assert_eq!(
            colours,
            [
                SCENERY, SCENERY, LIMB, LIMB, LIMB, JOINT, JOINT, JOINT, FINGERTIP
            ]
        );
        let tip = scene.capsules.last().unwrap();
        assert_eq!(tip.a, body.joints(&DEFAULT_START).fingertip());
    }

    #[test]
    fn the_workspace_holds_every_reachable_point_and_the_feet() {
        let body = Body::default();
        let (min, max) = Scene::workspace(&body);
        assert!(min.x <= -128.0 && max.x >= 128.0 && max.y >= 128.0);
        assert!(min.y <= body.scenery()[2].y);
    }
}
