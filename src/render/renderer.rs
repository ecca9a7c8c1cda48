//! The wgpu renderer: one pipeline that draws a [`Scene`]'s primitives as instanced quads
//! (`shaders/capsule.wgsl`) into any texture view of the format it was built for.

use super::frame::{Batch, Globals, Instance, Place};
use super::pipeline::{UniformPipeline, begin_pass, uniform_pipeline};
use super::{Scene, View};
use bytemuck::Zeroable;

const INSTANCE_ATTRIBUTES: [wgpu::VertexAttribute; 4] =
    wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x2, 2 => Float32x4, 3 => Float32x4];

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
            wgpu::ShaderModuleDescriptor {
                label: Some("shaders/capsule.wgsl"),
                // build.rs: the shader without its comments.
                source: wgpu::ShaderSource::Wgsl(
                    include_str!(concat!(env!("OUT_DIR"), "/capsule.wgsl")).into(),
                ),
            },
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

    /// Whether this renderer's target format encodes sRGB (a [`Batch`] for it must be built
    /// so).
    pub fn srgb_target(&self) -> bool {
        self.srgb_target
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
        let batch = Batch::new(scene, view, Place::Whole, self.srgb_target);
        self.draw_batch(device, queue, target, &batch);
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
        let batch = Batch::new(scene, view, Place::Clip(clip), self.srgb_target);
        self.draw_batch(device, queue, target, &batch);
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
        let batch = Batch::new(scene, view, Place::Viewport(rect), self.srgb_target);
        self.draw_batch(device, queue, target, &batch);
    }

    /// Draws one pass of a frame (built for this renderer's format, see [`Self::srgb_target`]).
    pub fn draw_batch(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &wgpu::TextureView,
        batch: &Batch,
    ) {
        let instances = &batch.instances;
        if instances.len() > self.capacity {
            self.capacity = instances.len().next_power_of_two();
            self.instances = instance_buffer(device, self.capacity);
        }
        queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(&batch.globals));
        queue.write_buffer(&self.instances, 0, bytemuck::cast_slice(instances));
        let load = match batch.clear {
            Some([r, g, b, a]) => wgpu::LoadOp::Clear(wgpu::Color {
                r: f64::from(r),
                g: f64::from(g),
                b: f64::from(b),
                a: f64::from(a),
            }),
            None => wgpu::LoadOp::Load,
        };
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("reach frame"),
        });
        {
            let mut pass = begin_pass(&mut encoder, "reach scene", target, load);
            match batch.place {
                Place::Clip([x, y, w, h]) => pass.set_scissor_rect(x, y, w, h),
                Place::Viewport([x, y, w, h]) => {
                    pass.set_viewport(x as f32, y as f32, w as f32, h as f32, 0.0, 1.0);
                    pass.set_scissor_rect(x, y, w, h);
                }
                Place::Whole => {}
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

fn instance_buffer(device: &wgpu::Device, capacity: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("reach primitives"),
        size: (capacity * size_of::<Instance>()) as wgpu::BufferAddress,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}
