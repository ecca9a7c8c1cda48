//! Connecting a canvas to the GPU: WebGPU when the browser gives an adapter and a device, else
//! WebGL2, chosen at run time. A canvas that once gave out one kind of context cannot give the
//! other, so each try after the first gets a fresh copy of the canvas in its place.

use web_sys::HtmlCanvasElement;

/// Which backends the page may try, from the `backend` query parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preference {
    /// WebGPU first, then WebGL2 (the default).
    Auto,
    /// WebGPU only.
    WebGpu,
    /// WebGL2 only.
    WebGl2,
}

impl Preference {
    /// Reads `auto`, `webgpu` or `webgl2`.
    pub fn parse(text: &str) -> Result<Self, String> {
        match text {
            "" | "auto" => Ok(Self::Auto),
            "webgpu" => Ok(Self::WebGpu),
            "webgl2" => Ok(Self::WebGl2),
            other => Err(format!(
                "backend={other} is not known: use auto, webgpu or webgl2"
            )),
        }
    }

    fn tries(self) -> &'static [wgpu::Backends] {
        match self {
            Self::Auto => &[wgpu::Backends::BROWSER_WEBGPU, wgpu::Backends::GL],
            Self::WebGpu => &[wgpu::Backends::BROWSER_WEBGPU],
            Self::WebGl2 => &[wgpu::Backends::GL],
        }
    }
}

/// A canvas connected to a device.
pub struct Gpu {
    pub canvas: HtmlCanvasElement,
    pub surface: wgpu::Surface<'static>,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub config: wgpu::SurfaceConfiguration,
    /// The backend in use, as the status line names it.
    pub backend: &'static str,
}

impl Gpu {
    /// Connects `canvas` to the first backend of `preference` that works; the error says what
    /// each one answered.
    pub async fn connect(
        canvas: HtmlCanvasElement,
        preference: Preference,
    ) -> Result<Self, String> {
        let mut canvas = canvas;
        let mut failures = Vec::new();
        for (i, &backends) in preference.tries().iter().enumerate() {
            if i > 0 {
                canvas = fresh_copy(&canvas)?;
            }
            match try_backend(canvas.clone(), backends).await {
                Ok(gpu) => return Ok(gpu),
                Err(e) => failures.push(format!("{}: {e}", backend_name(backends))),
            }
        }
        Err(format!(
            "this browser could draw with neither WebGPU nor WebGL2 ({}). Try a current \
             Chrome, Edge, Firefox or Safari with hardware acceleration turned on.",
            failures.join("; ")
        ))
    }

    /// Fits the drawing buffer to `width` × `height` physical pixels.
    pub fn resize(&mut self, width: u32, height: u32) {
        let limit = self.device.limits().max_texture_dimension_2d;
        self.config.width = width.clamp(1, limit);
        self.config.height = height.clamp(1, limit);
        self.canvas.set_width(self.config.width);
        self.canvas.set_height(self.config.height);
        self.surface.configure(&self.device, &self.config);
    }
}

fn backend_name(backends: wgpu::Backends) -> &'static str {
    if backends.contains(wgpu::Backends::BROWSER_WEBGPU) {
        "WebGPU"
    } else {
        "WebGL2"
    }
}

async fn try_backend(canvas: HtmlCanvasElement, backends: wgpu::Backends) -> Result<Gpu, String> {
    if backends == wgpu::Backends::BROWSER_WEBGPU
        && !wgpu::util::is_browser_webgpu_supported().await
    {
        return Err("this browser offers no WebGPU adapter".into());
    }
    let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle();
    descriptor.backends = backends;
    let instance = wgpu::Instance::new(descriptor);
    let surface = instance
        .create_surface(wgpu::SurfaceTarget::Canvas(canvas.clone()))
        .map_err(|e| format!("no surface ({e})"))?;
    let adapter = instance
        .request_adapter(&wgpu::RequestAdapterOptions {
            compatible_surface: Some(&surface),
            ..Default::default()
        })
        .await
        .map_err(|e| format!("no adapter ({e})"))?;
    let (device, queue) = adapter
        .request_device(&wgpu::DeviceDescriptor {
            label: Some("reach"),
            required_limits: wgpu::Limits::downlevel_webgl2_defaults()
                .using_resolution(adapter.limits()),
            ..Default::default()
        })
        .await
        .map_err(|e| format!("no device ({e})"))?;
    let width = canvas.width().max(1);
    let height = canvas.height().max(1);
    let mut config = surface
        .get_default_config(&adapter, width, height)
        .ok_or("the surface does not fit this adapter")?;
    // A plain (non-sRGB) format where the canvas offers one: the colours are chosen in sRGB
    // anyway (see `Color::for_target`), and WebGL2 then needs no conversion pass on present.
    let formats = surface.get_capabilities(&adapter).formats;
    if let Some(plain) = formats.iter().find(|f| !f.is_srgb()) {
        config.format = *plain;
    }
    surface.configure(&device, &config);
    Ok(Gpu {
        canvas,
        surface,
        device,
        queue,
        config,
        backend: backend_name(backends),
    })
}

/// Puts a new canvas with the same attributes in place of `canvas` and returns it.
fn fresh_copy(canvas: &HtmlCanvasElement) -> Result<HtmlCanvasElement, String> {
    use wasm_bindgen::JsCast;
    let copy = canvas
        .clone_node()
        .map_err(|_| "the canvas could not be copied")?
        .dyn_into::<HtmlCanvasElement>()
        .map_err(|_| "the canvas copy is not a canvas")?;
    canvas
        .replace_with_with_node_1(&copy)
        .map_err(|_| "the canvas could not be replaced")?;
    Ok(copy)
}
