//! The wgpu renderer: one pipeline that draws a [`Scene`]'s primitives as instanced quads
//! (`shaders/capsule.wgsl`) into any texture view of the format it was built for.

use super::pipeline::{UniformPipeline, begin_pass, uniform_pipeline};
use super::scene::{Primitive, Shape};
use super::{Scene, View};
use bytemuck::{Pod, Zeroable};

/// The shader's uniform block (`Globals` in `capsule.wgsl`).
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Globals {
    transform: [f32; 4],
    params: [f32; 4],
}

/// One primitive as the vertex shader reads it (`Primitive` in `capsule.wgsl`).
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Instance {
    p0: [f32; 2],
    p1: [f32; 2],
    /// radius, angle, outline, kind (0 capsule, 1 rectangle)
    shape: [f32; 4],
    color: [f32; 4],
}

const INSTANCE_ATTRIBUTES: [wgpu::VertexAttribute; 4] =
    wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x2, 2 => Float32x4, 3 => Float32x4];

impl Instance {
    fn new(primitive: &Primitive, srgb_target: bool) -> Self {
        let outline = primitive.outline as f32;
        let (p0, p1, shape) = match primitive.shape {
            Shape::Capsule { a, b, radius } => (a, b, [radius as f32, 0.0, outline, 0.0]),
            Shape::Rect {
                center,
                half,
                angle,
            } => (center, half, [0.0, angle as f32, outline, 1.0]),
        };
        Self {
            p0: p0.as_vec2().to_array(),
            p1: p1.as_vec2().to_array(),
            shape,
            color: primitive.color.for_target(srgb_target),
        }
    }
}

/// Draws scenes into texture views of one format.
pub struct Renderer {
    pipeline: wgpu::RenderPipeline,
    globals: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    instances: wgpu::Buffer,
    capacity: usize,
    srgb_target: bool,
}

impl Renderer {
    /// A renderer for targets of `format`. Needs only what WebGL2 offers.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let UniformPipeline {
            pipeline,
            uniforms: globals,
            bind_group,
        } = uniform_pipeline(
            device,
            "reach primitives",
            wgpu::include_wgsl!("../../shaders/capsule.wgsl"),
            bytemuck::bytes_of(&Globals::zeroed()),
            &[Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<Instance>() as wgpu::BufferAddress,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &INSTANCE_ATTRIBUTES,
            })],
            format,
            Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
        );
        let capacity = 64;
        Self {
            pipeline,
            globals,
            bind_group,
            instances: instance_buffer(device, capacity),
            capacity,
            srgb_target: format.is_srgb(),
        }
    }

    /// Draws `scene` as seen through `view` into `target`, clearing it to the background first.
    pub fn draw(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &wgpu::TextureView,
        scene: &Scene,
        view: &View,
    ) {
        self.pass(device, queue, target, scene, view, None);
    }

    /// Draws `scene`'s primitives over what `target` holds, inside the pixel rectangle `clip`
    /// ([x, y, width, height]) only; the scene's background is not drawn.
    pub fn draw_over(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &wgpu::TextureView,
        scene: &Scene,
        view: &View,
        clip: [u32; 4],
    ) {
        self.pass(device, queue, target, scene, view, Some(Place::Clip(clip)));
    }

    /// Draws `scene` over what `target` holds into the viewport `rect` ([x, y, width,
    /// height] pixels), with `view` counted from that viewport: one panel of a figure drawn
    /// beside the others.
    pub fn draw_in(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &wgpu::TextureView,
        scene: &Scene,
        view: &View,
        rect: [u32; 4],
    ) {
        self.pass(
            device,
            queue,
            target,
            scene,
            view,
            Some(Place::Viewport(rect)),
        );
    }

    fn pass(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &wgpu::TextureView,
        scene: &Scene,
        view: &View,
        place: Option<Place>,
    ) {
        let instances: Vec<Instance> = scene
            .primitives
            .iter()
            .map(|p| Instance::new(p, self.srgb_target))
            .collect();
        if instances.len() > self.capacity {
            self.capacity = instances.len().next_power_of_two();
            self.instances = instance_buffer(device, self.capacity);
        }
        let globals = Globals {
            transform: view.clip_transform(),
            params: [view.scale as f32, 0.0, 0.0, 0.0],
        };
        queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(&globals));
        queue.write_buffer(&self.instances, 0, bytemuck::cast_slice(&instances));

        let [r, g, b, a] = scene.background.for_target(self.srgb_target);
        let load = match place {
            Some(_) => wgpu::LoadOp::Load,
            None => wgpu::LoadOp::Clear(wgpu::Color {
                r: f64::from(r),
                g: f64::from(g),
                b: f64::from(b),
                a: f64::from(a),
            }),
        };
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("reach frame"),
        });
        {
            let mut pass = begin_pass(&mut encoder, "reach scene", target, load);
            match place {
                Some(Place::Clip([x, y, w, h])) => pass.set_scissor_rect(x, y, w, h),
                Some(Place::Viewport([x, y, w, h])) => {
                    pass.set_viewport(x as f32, y as f32, w as f32, h as f32, 0.0, 1.0);
                    pass.set_scissor_rect(x, y, w, h);
                }
                None => {}
            }
            if !instances.is_empty() {
                pass.set_pipeline(&self.pipeline);
                pass.set_bind_group(0, &self.bind_group, &[]);
                pass.set_vertex_buffer(0, self.instances.slice(..));
                pass.draw(0..6, 0..instances.len() as u32);
            }
        }
        queue.submit([encoder.finish()]);
    }
}

/// Where a pass draws over the target: clipped to a rectangle of the whole target's view, or
/// into a viewport with a view of its own.
#[derive(Clone, Copy)]
enum Place {
    Clip([u32; 4]),
    Viewport([u32; 4]),
}

fn instance_buffer(device: &wgpu::Device, capacity: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("reach primitives"),
        size: (capacity * size_of::<Instance>()) as wgpu::BufferAddress,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}
