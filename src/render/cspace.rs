//! The configuration-space panel (thesis Fig. 8): the shoulder × elbow plane at one hip angle,
//! its obstacle regions computed on the GPU in a fragment shader (`shaders/cspace.wgsl`, so it
//! runs on WebGL2 too) from the same geometry as the model, and over it, in angle coordinates,
//! the stored postures (colour: above or below the first obstacle; size: weight), the start,
//! via and target postures and the movement's path through joint space.

use super::View;
use super::frame::MapUniforms;
use super::pipeline::{UniformPipeline, begin_pass, uniform_pipeline};
use super::reach::palette;
use super::scene::Scene;
use crate::model::body::ContactPoint;
use crate::model::obstacle::Obstacle;
use crate::model::partition::Side;
use crate::model::task::Outcome;
use crate::model::{Body, Posture, Task};
use bytemuck::Zeroable;
use glam::DVec2;

/// The map's colours of postures that collide and of those that do not, kept with the rest of
/// the palette (the legend names them on every build).
pub use super::reach::palette::{BLOCKED, FREE};
/// The most obstacles the map shows: as many as a scenario may have (the shader's array holds
/// two entries each; a test checks that `shaders/cspace.wgsl` says the same).
pub use crate::model::obstacle::MAX_OBSTACLES;

/// What the map shows: the body, its contact point (a tool counts as a segment), the hip
/// angle of the slice, the obstacles and the limbs' thickness.
pub struct Slice<'a> {
    pub body: &'a Body,
    pub contact: ContactPoint,
    pub hip_angle: f64,
    pub obstacles: &'a [Obstacle],
    pub limb_thickness: f64,
}

/// The GPU pipeline that draws the map into a rectangle of a target.
pub struct SpaceMap {
    pipeline: wgpu::RenderPipeline,
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    srgb_target: bool,
}

impl SpaceMap {
    /// A map pipeline for targets of `format`.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let UniformPipeline {
            pipeline,
            uniforms,
            bind_group,
        } = uniform_pipeline(
            device,
            "reach configuration space",
            wgpu::ShaderModuleDescriptor {
                label: Some("shaders/cspace.wgsl"),
                // build.rs: the shader without its comments.
                source: wgpu::ShaderSource::Wgsl(
                    include_str!(concat!(env!("OUT_DIR"), "/cspace.wgsl")).into(),
                ),
            },
            bytemuck::bytes_of(&MapUniforms::zeroed()),
            &[],
            format,
            None,
        );
        Self {
            pipeline,
            uniforms,
            bind_group,
            srgb_target: format.is_srgb(),
        }
    }

    /// Whether this map's target format encodes sRGB ([`map_uniforms`] must be told).
    pub fn srgb_target(&self) -> bool {
        self.srgb_target
    }

    /// Draws the map of `slice` into the pixel rectangle `rect` ([x, y, width, height]) of
    /// `target`, whose size is `size`, keeping what is outside it.
    pub fn draw(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &wgpu::TextureView,
        size: [u32; 2],
        rect: [u32; 4],
        slice: &Slice,
    ) {
        let uniforms = map_uniforms(size, rect, slice, self.srgb_target);
        self.draw_uniforms(device, queue, target, &uniforms);
    }

    /// Draws the map that `uniforms` describe (built by [`map_uniforms`]).
    pub fn draw_uniforms(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &wgpu::TextureView,
        uniforms: &MapUniforms,
    ) {
        queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(uniforms));
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("reach configuration space"),
        });
        {
            let mut pass = begin_pass(
                &mut encoder,
                "reach configuration space",
                target,
                wgpu::LoadOp::Load,
            );
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &self.bind_group, &[]);
            pass.draw(0..6, 0..1);
        }
        queue.submit([encoder.finish()]);
    }
}

/// The map's uniforms: `slice` in the pixel rectangle `rect` of a target of `size` that is
/// sRGB-encoded or plain.
pub fn map_uniforms(
    size: [u32; 2],
    rect: [u32; 4],
    slice: &Slice,
    srgb_target: bool,
) -> MapUniforms {
    let [w, h] = size.map(|v| v as f32);
    let [x, y, rw, rh] = rect.map(|v| v as f32);
    let limits = slice.body.limits();
    let segments = slice.body.segments();
    let tool = match slice.contact {
        ContactPoint::Tool { length } => length,
        _ => 0.0,
    };
    let mut obstacles = [[0.0; 4]; 2 * MAX_OBSTACLES];
    for (i, o) in slice.obstacles.iter().take(MAX_OBSTACLES).enumerate() {
        let (first, second) = match *o {
            Obstacle::Circle { center, radius } => ([0.0, center.x, center.y, radius], [0.0; 4]),
            Obstacle::Rect {
                center,
                size,
                angle,
            } => (
                [1.0, center.x, center.y, size.x / 2.0],
                [size.y / 2.0, angle.to_radians(), 0.0, 0.0],
            ),
        };
        obstacles[2 * i] = first.map(|v| v as f32);
        obstacles[2 * i + 1] = second.map(|v| v as f32);
    }
    let hip = slice.body.hip();
    MapUniforms {
        rect: [
            2.0 * x / w - 1.0,
            1.0 - 2.0 * (y + rh) / h,
            2.0 * (x + rw) / w - 1.0,
            1.0 - 2.0 * y / h,
        ],
        ranges: [limits[1][0], limits[1][1], limits[2][0], limits[2][1]].map(|v| v as f32),
        hip: [hip.x, hip.y, slice.hip_angle, slice.limb_thickness / 2.0].map(|v| v as f32),
        lengths: [segments[0], segments[1], segments[2], tool].map(|v| v as f32),
        count: [
            slice.obstacles.len().min(MAX_OBSTACLES) as f32,
            0.0,
            0.0,
            0.0,
        ],
        free: FREE.for_target(srgb_target),
        blocked: BLOCKED.for_target(srgb_target),
        obstacles,
    }
}

/// The view that maps (shoulder, elbow) angles in degrees onto the pixel rectangle `rect` of a
/// target of `size`, as the map lays them out (shoulder across, elbow up).
pub fn angle_view(body: &Body, size: [u32; 2], rect: [u32; 4]) -> (View, DVec2) {
    let limits = body.limits();
    let span = DVec2::new(limits[1][1] - limits[1][0], limits[2][1] - limits[2][0]);
    let [x, y, w, h] = rect.map(f64::from);
    let stretch = DVec2::new(w / span.x, h / span.y);
    // A View scales both axes alike, so the elbow axis is pre-stretched into "shoulder degrees".
    let aspect = stretch.y / stretch.x;
    let view = View {
        size_px: size,
        scale: stretch.x,
        origin_px: DVec2::new(
            x - limits[1][0] * stretch.x,
            y + h + limits[2][0] * aspect * stretch.x,
        ),
    };
    (view, DVec2::new(1.0, aspect))
}

/// The overlay in angle coordinates: stored postures, start, via and target postures, and the
/// movement's path. `stretch` is [`angle_view`]'s second value.
pub fn overlay(
    task: &Task,
    outcome: &Outcome,
    weights: Option<&[f64]>,
    stretch: DVec2,
    px: f64,
) -> Scene {
    let mut scene = Scene::new(FREE);
    let at = |p: &Posture| DVec2::new(p.0[1], p.0[2]) * stretch;
    let jto = task.jto(0);
    let (postures, rotations) = (task.knowledge.postures(), task.knowledge.rotations());
    for (i, share) in super::reach::drawn_postures(postures.len(), weights) {
        let class = jto.map(|j| task.class_of(&j, &task.body.joints_from(&rotations[i])));
        let colour = match class {
            Some(Side::Below) => palette::BELOW,
            _ => palette::ABOVE,
        };
        scene.disc(at(&postures[i]), (1.2 + 5.0 * share.sqrt()) * px, colour);
    }
    let path: Vec<DVec2> = outcome
        .trajectory
        .samples
        .iter()
        .map(|s| at(&s.posture))
        .collect();
    scene.path(&path, 1.5 * px, palette::PATH);
    scene.ring(at(&task.start), 6.0 * px, 2.0 * px, palette::START);
    if let Some(avoidance) = &outcome.avoidance {
        for step in &avoidance.via_steps {
            scene.ring(at(&step.posture), 6.0 * px, 2.0 * px, palette::VIA);
        }
    }
    if let Some(plan) = &outcome.plan {
        scene.ring(
            at(&plan.final_cycle().posture),
            6.0 * px,
            2.0 * px,
            palette::GOAL,
        );
    }
    scene
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shader_and_its_uniform_block_hold_as_many_obstacles_as_the_model_allows() {
        let shader = include_str!("../../shaders/cspace.wgsl");
        assert!(
            shader.contains(&format!("const MAX_OBSTACLES: u32 = {MAX_OBSTACLES}u;")),
            "shaders/cspace.wgsl's MAX_OBSTACLES"
        );
        assert!(
            shader.contains(&format!(
                "obstacles: array<vec4<f32>, {}>",
                2 * MAX_OBSTACLES
            )),
            "shaders/cspace.wgsl's obstacle array"
        );
        // Seven vec4s, then two per obstacle, 16 bytes each, as WGSL lays the block out.
        assert_eq!(size_of::<MapUniforms>(), 16 * (7 + 2 * MAX_OBSTACLES));
    }
}
