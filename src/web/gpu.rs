//! Connecting the page's canvas to the GPU, in the drawing worker ([`super::paint_worker`]):
//! WebGPU when the browser gives an adapter and a device, else WebGL2, chosen at run time. The
//! canvas comes as an `OffscreenCanvas` (its control transferred from the page's canvas). A
//! canvas that once gave out one kind of context cannot give the other, so when a try fails
//! after taking the canvas's context, the worker asks the page for a fresh canvas to try the
//! next backend on ([`Failure::retry`]).

use web_sys::OffscreenCanvas;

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

    /// The preference's name, as `parse` reads it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Auto => "auto",
            Self::WebGpu => "webgpu",
            Self::WebGl2 => "webgl2",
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
    pub canvas: OffscreenCanvas,
    pub surface: wgpu::Surface<'static>,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub config: wgpu::SurfaceConfiguration,
    /// The backend in use, as the status line names it.
    pub backend: &'static str,
}

/// Why no backend of a preference could draw: what each one answered, and the preference
/// left to try on a fresh canvas when a try took this canvas's context and failed after.
pub struct Failure {
    pub problem: String,
    pub retry: Option<Preference>,
}

impl Gpu {
    /// Connects `canvas` to the first backend of `preference` that works.
    pub async fn connect(canvas: OffscreenCanvas, preference: Preference) -> Result<Self, Failure> {
        let mut failures = Vec::new();
        for (i, &backends) in preference.tries().iter().enumerate() {
            match try_backend(canvas.clone(), backends).await {
                Ok(gpu) => return Ok(gpu),
                Err((problem, took_context)) => {
                    failures.push(format!("{}: {problem}", backend_name(backends)));
                    let rest = &preference.tries()[i + 1..];
                    if took_context && rest == [wgpu::Backends::GL] {
                        return Err(Failure {
                            problem: failures.join("; "),
                            retry: Some(Preference::WebGl2),
                        });
                    }
                }
            }
        }
        Err(Failure {
            problem: format!(
                "this browser could draw with neither WebGPU nor WebGL2 ({}). Try a current \
                 Chrome, Edge, Firefox or Safari with hardware acceleration turned on.",
                failures.join("; ")
            ),
            retry: None,
        })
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

/// Tries one backend on `canvas`; a failure says what went wrong and whether the canvas's
/// context was taken by then.
async fn try_backend(
    canvas: OffscreenCanvas,
    backends: wgpu::Backends,
) -> Result<Gpu, (String, bool)> {
    if backends == wgpu::Backends::BROWSER_WEBGPU
        && !wgpu::util::is_browser_webgpu_supported().await
    {
        return Err(("this browser offers no WebGPU adapter".into(), false));
    }
    connect_backend(canvas, backends)
        .await
        .map_err(|problem| (problem, true))
}

async fn connect_backend(canvas: OffscreenCanvas, backends: wgpu::Backends) -> Result<Gpu, String> {
    let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle();
    descriptor.backends = backends;
    let instance = wgpu::Instance::new(descriptor);
    let surface = instance
        .create_surface(wgpu::SurfaceTarget::OffscreenCanvas(canvas.clone()))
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
