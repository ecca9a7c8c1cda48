//! Drawing without a window: a scene rendered into a texture and read back as RGBA pixels, for
//! native render tests (on software Vulkan where there is no GPU) and image output.

/// The texture format of offscreen images: 8-bit sRGB, as a PNG or a browser canvas stores it.
pub const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

/// An RGBA8 image, rows top to bottom, sRGB-encoded.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

impl Image {
    /// The pixel at column `x`, row `y` (from the top-left corner).
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = 4 * (y as usize * self.width as usize + x as usize);
        [
            self.rgba[i],
            self.rgba[i + 1],
            self.rgba[i + 2],
            self.rgba[i + 3],
        ]
    }
}

/// A device and queue with no surface, from any adapter wgpu can find (a software one included).
#[cfg(not(target_arch = "wasm32"))]
pub fn headless_device() -> Result<(wgpu::Device, wgpu::Queue, wgpu::AdapterInfo), String> {
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle());
    let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
        force_fallback_adapter: false,
        ..Default::default()
    }))
    .map_err(|e| {
        format!(
            "no graphics adapter ({e}); without a GPU install software Vulkan: \
             apt-get install mesa-vulkan-drivers"
        )
    })?;
    let info = adapter.get_info();
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        label: Some("reach offscreen"),
        required_limits:
            wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
        ..Default::default()
    }))
    .map_err(|e| format!("the adapter {} gave no device: {e}", info.name))?;
    Ok((device, queue, info))
}

/// Renders `scene` through `view` into a new texture of `view.size_px` and reads it back.
#[cfg(not(target_arch = "wasm32"))]
pub fn render_image(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    scene: &super::Scene,
    view: &super::View,
) -> Result<Image, String> {
    render_with(device, queue, view.size_px, |target| {
        super::Renderer::new(device, FORMAT).draw(device, queue, target, scene, view);
    })
}

/// Lets `draw` draw into a new texture of `size` (format [`FORMAT`]) and reads it back.
#[cfg(not(target_arch = "wasm32"))]
pub fn render_with(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    size: [u32; 2],
    draw: impl FnOnce(&wgpu::TextureView),
) -> Result<Image, String> {
    let [width, height] = size;
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("reach offscreen"),
        size: wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let target = texture.create_view(&wgpu::TextureViewDescriptor::default());
    draw(&target);

    let row = 4 * width;
    let padded_row =
        row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("reach readback"),
        size: u64::from(padded_row) * u64::from(height),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded_row),
                rows_per_image: Some(height),
            },
        },
        texture.size(),
    );
    queue.submit([encoder.finish()]);

    let (sender, receiver) = std::sync::mpsc::channel();
    buffer.map_async(wgpu::MapMode::Read, .., move |result| {
        let _ = sender.send(result);
    });
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| format!("waiting for the GPU failed: {e}"))?;
    receiver
        .recv()
        .map_err(|e| format!("the readback was dropped: {e}"))?
        .map_err(|e| format!("the readback buffer could not be mapped: {e}"))?;
    let mapped = buffer
        .get_mapped_range(..)
        .map_err(|e| format!("the readback buffer could not be read: {e}"))?;
    let rgba = mapped
        .chunks(padded_row as usize)
        .flat_map(|line| &line[..row as usize])
        .copied()
        .collect();
    Ok(Image {
        width,
        height,
        rgba,
    })
}
