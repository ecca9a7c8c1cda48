//! The view: how the model's world (cm, y up) maps to the target's pixels (y down).

use glam::DVec2;

/// A uniform scale and a translation from world centimetres to target pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Target size in physical pixels.
    pub size_px: [u32; 2],
    /// Pixels per centimetre.
    pub scale: f64,
    /// Where the world origin falls, in pixels from the target's top-left corner.
    pub origin_px: DVec2,
}

impl View {
    /// The largest view that shows the world box `min`..`max` whole and centred in a target of
    /// `size_px`, leaving `margin_px` free on every side.
    pub fn fit(min: DVec2, max: DVec2, size_px: [u32; 2], margin_px: f64) -> Self {
        let size = DVec2::new(f64::from(size_px[0]), f64::from(size_px[1]));
        let room = (size - 2.0 * margin_px).max(DVec2::ONE);
        let extent = (max - min).max(DVec2::splat(f64::EPSILON));
        let scale = (room / extent).min_element();
        let centre = (min + max) / 2.0;
        let origin_px = size / 2.0 - DVec2::new(centre.x, -centre.y) * scale;
        Self {
            size_px,
            scale,
            origin_px,
        }
    }

    /// A view of `scale` pixels per cm with the world point `centre` in the middle of a target
    /// of `size_px`.
    pub fn centered(size_px: [u32; 2], centre: DVec2, scale: f64) -> Self {
        let size = DVec2::new(f64::from(size_px[0]), f64::from(size_px[1]));
        Self {
            size_px,
            scale,
            origin_px: size / 2.0 - DVec2::new(centre.x, -centre.y) * scale,
        }
    }

    /// The world point in the middle of the target.
    pub fn centre(&self) -> DVec2 {
        let size = DVec2::new(f64::from(self.size_px[0]), f64::from(self.size_px[1]));
        self.to_world(size / 2.0)
    }

    /// The view zoomed by `factor` about the pixel `at`, which keeps showing the same world point.
    pub fn zoomed(&self, factor: f64, at: DVec2) -> Self {
        let fixed = self.to_world(at);
        let scale = self.scale * factor;
        Self {
            size_px: self.size_px,
            scale,
            origin_px: at - DVec2::new(fixed.x, -fixed.y) * scale,
        }
    }

    /// The pixel position of a world point (continuous: pixel (i, j) covers [i, i+1) × [j, j+1)).
    pub fn to_px(&self, world: DVec2) -> DVec2 {
        self.origin_px + DVec2::new(world.x, -world.y) * self.scale
    }

    /// The world point at a pixel position; the inverse of [`View::to_px`].
    pub fn to_world(&self, px: DVec2) -> DVec2 {
        let d = (px - self.origin_px) / self.scale;
        DVec2::new(d.x, -d.y)
    }

    /// The affine map world → clip space as `(scale.x, scale.y, offset.x, offset.y)`:
    /// clip = world · scale + offset, for the vertex shader.
    pub fn clip_transform(&self) -> [f32; 4] {
        let w = f64::from(self.size_px[0]);
        let h = f64::from(self.size_px[1]);
        [
            (2.0 * self.scale / w) as f32,
            (2.0 * self.scale / h) as f32,
            (2.0 * self.origin_px.x / w - 1.0) as f32,
            (1.0 - 2.0 * self.origin_px.y / h) as f32,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_shows_the_box_whole_and_centred() {
        let view = View::fit(
            DVec2::new(-10.0, 0.0),
            DVec2::new(30.0, 20.0),
            [400, 400],
            0.0,
        );
        assert_eq!(view.scale, 10.0);
        assert_eq!(view.to_px(DVec2::new(-10.0, 10.0)), DVec2::new(0.0, 200.0));
        assert_eq!(view.to_px(DVec2::new(30.0, 10.0)), DVec2::new(400.0, 200.0));
        assert_eq!(view.to_px(DVec2::new(10.0, 20.0)), DVec2::new(200.0, 100.0));
    }

    #[test]
    fn zooming_keeps_the_point_under_the_cursor() {
        let view = View::fit(
            DVec2::new(-40.0, -50.0),
            DVec2::new(130.0, 130.0),
            [640, 480],
            12.0,
        );
        let at = DVec2::new(100.0, 300.0);
        let zoomed = view.zoomed(2.5, at);
        assert!((zoomed.to_world(at) - view.to_world(at)).length() < 1e-9);
        assert_eq!(zoomed.scale, view.scale * 2.5);
        let again = View::centered(view.size_px, zoomed.centre(), zoomed.scale);
        assert!((again.origin_px - zoomed.origin_px).length() < 1e-9);
    }

    #[test]
    fn to_world_inverts_to_px() {
        let view = View::fit(
            DVec2::new(-40.0, -50.0),
            DVec2::new(130.0, 130.0),
            [640, 480],
            12.0,
        );
        let p = DVec2::new(12.5, -7.25);
        assert!((view.to_world(view.to_px(p)) - p).length() < 1e-12);
    }

    #[test]
    fn the_clip_transform_maps_the_corners_of_the_target() {
        let view = View::fit(DVec2::ZERO, DVec2::new(2.0, 1.0), [200, 100], 0.0);
        let [sx, sy, ox, oy] = view.clip_transform();
        let clip = |w: DVec2| (w.x as f32 * sx + ox, w.y as f32 * sy + oy);
        assert_eq!(clip(DVec2::ZERO), (-1.0, -1.0));
        assert_eq!(clip(DVec2::new(2.0, 1.0)), (1.0, 1.0));
    }
}
