//! The drawing worker (`web/paint.js` loads it): it owns the GPU and the page's canvas (as an
//! `OffscreenCanvas`) and draws the [`Frame`]s the page sends it. Drawing here rather than on
//! the page's thread keeps the browser's wait for the GPU off the thread that answers input:
//! where the browser composites in software it reads every drawn canvas back, and that wait
//! alone passes 100 ms a frame (docs/model.md §9). What it says back to the page is in
//! [`super::painter`]'s `Reply`.

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{DedicatedWorkerGlobalScope, MessageEvent, OffscreenCanvas};

use super::gpu::{Gpu, Preference};
use super::wire::{field, object};
use crate::render::Renderer;
use crate::render::cspace::SpaceMap;
use crate::render::frame::{Frame, Pass};

/// The GPU and the pipelines that draw with it.
struct Painting {
    gpu: Gpu,
    renderer: Renderer,
    space_map: SpaceMap,
}

/// Starts the worker with the page's first message (`canvas`: the `OffscreenCanvas`,
/// `preference`: the backends to try): connects to the GPU, answers `ready` (or `failed`), and
/// from then on draws each frame it is sent.
#[wasm_bindgen]
pub async fn paint(start: JsValue) {
    install_panic_hook();
    let canvas: OffscreenCanvas = match field(&start, "canvas").dyn_into() {
        Ok(canvas) => canvas,
        Err(_) => return failed("the drawing worker was given no canvas", None),
    };
    let preference = field(&start, "preference").as_string().unwrap_or_default();
    let preference = Preference::parse(&preference).unwrap_or(Preference::Auto);
    let gpu = match Gpu::connect(canvas, preference).await {
        Ok(gpu) => gpu,
        Err(failure) => return failed(&failure.problem, failure.retry),
    };
    let format = gpu.config.format;
    reply(&object(&[
        ("kind", "ready".into()),
        ("backend", gpu.backend.into()),
        ("srgb", format.is_srgb().into()),
    ]));
    let painting = Rc::new(RefCell::new(Painting {
        renderer: Renderer::new(&gpu.device, format),
        space_map: SpaceMap::new(&gpu.device, format),
        gpu,
    }));
    let on_message = Closure::<dyn FnMut(MessageEvent)>::new(move |event: MessageEvent| {
        painting.borrow_mut().receive(&event.data());
    });
    scope().set_onmessage(Some(on_message.as_ref().unchecked_ref()));
    on_message.forget();
}

impl Painting {
    /// Draws the frame in `message` (`frame`: its bytes; `id`: its number, answered with
    /// `drawn`; `image`: whether to send back what was drawn as an ImageBitmap).
    fn receive(&mut self, message: &JsValue) {
        let id = field(message, "id");
        let bytes = js_sys::Uint8Array::new(&field(message, "frame")).to_vec();
        let drawn = Frame::from_bytes(&bytes).and_then(|frame| self.draw(&frame));
        if let Err(problem) = drawn {
            reply(&object(&[
                ("kind", "error".into()),
                ("problem", problem.into()),
            ]));
            return;
        }
        if field(message, "image").is_truthy() {
            self.send_image(id.clone());
        }
        reply(&object(&[("kind", "drawn".into()), ("id", id)]));
    }

    fn draw(&mut self, frame: &Frame) -> Result<(), String> {
        let [width, height] = frame.size;
        let config = &self.gpu.config;
        if (config.width, config.height) != (width, height) {
            self.gpu.resize(width, height);
        }
        let texture = match self.gpu.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(texture)
            | wgpu::CurrentSurfaceTexture::Suboptimal(texture) => texture,
            // Named here rather than printed with `Debug`, whose code for the texture a
            // success holds cost the page's wasm more than these words.
            wgpu::CurrentSurfaceTexture::Timeout => return Err(NO_FRAME_TIMEOUT.to_owned()),
            wgpu::CurrentSurfaceTexture::Occluded => return Err(NO_FRAME_OCCLUDED.to_owned()),
            wgpu::CurrentSurfaceTexture::Outdated => return Err(NO_FRAME_OUTDATED.to_owned()),
            wgpu::CurrentSurfaceTexture::Lost => return Err(NO_FRAME_LOST.to_owned()),
            wgpu::CurrentSurfaceTexture::Validation => return Err(NO_FRAME_INVALID.to_owned()),
        };
        let target = texture
            .texture
            .create_view(&wgpu::TextureViewDescriptor::default());
        let (device, queue) = (&self.gpu.device, &self.gpu.queue);
        for pass in &frame.passes {
            match pass {
                Pass::Primitives(batch) => self.renderer.draw_batch(device, queue, &target, batch),
                Pass::SpaceMap(uniforms) => self
                    .space_map
                    .draw_uniforms(device, queue, &target, uniforms),
            }
        }
        queue.present(texture);
        Ok(())
    }

    /// Sends the canvas as just drawn back as an ImageBitmap (`image`, with the frame's `id`),
    /// for the page to save: taken in the task that drew it, while WebGL's buffer holds it.
    fn send_image(&self, id: JsValue) {
        let taken = scope().create_image_bitmap_with_offscreen_canvas(&self.gpu.canvas);
        let Ok(promise) = taken else {
            return reply(&object(&[
                ("kind", "image".into()),
                ("id", id),
                ("problem", "the browser could not copy the canvas".into()),
            ]));
        };
        wasm_bindgen_futures::spawn_local(async move {
            let answer = match wasm_bindgen_futures::JsFuture::from(promise).await {
                Ok(bitmap) => object(&[
                    ("kind", "image".into()),
                    ("id", id),
                    ("bitmap", bitmap.clone()),
                ]),
                Err(_) => object(&[
                    ("kind", "image".into()),
                    ("id", id),
                    ("problem", "the browser could not copy the canvas".into()),
                ]),
            };
            let bitmap = field(&answer, "bitmap");
            let transfer = js_sys::Array::new();
            if !bitmap.is_undefined() {
                transfer.push(&bitmap);
            }
            let _ = scope().post_message_with_transfer(&answer, &transfer);
        });
    }
}

/// Why the canvas gave no texture to draw a frame into, as the status line says it.
const NO_FRAME_TIMEOUT: &str = "the canvas gave no frame to draw into (it timed out)";
const NO_FRAME_OCCLUDED: &str = "the canvas gave no frame to draw into (it is hidden)";
const NO_FRAME_OUTDATED: &str = "the canvas gave no frame to draw into (its size changed)";
const NO_FRAME_LOST: &str = "the canvas gave no frame to draw into (it was lost)";
const NO_FRAME_INVALID: &str = "the canvas gave no frame to draw into (a validation error)";

fn scope() -> DedicatedWorkerGlobalScope {
    js_sys::global().unchecked_into()
}

fn reply(message: &JsValue) {
    let _ = scope().post_message(message);
}

fn failed(problem: &str, retry: Option<Preference>) {
    let retry = retry.map_or(JsValue::NULL, |p| p.name().into());
    reply(&object(&[
        ("kind", "failed".into()),
        ("problem", problem.into()),
        ("retry", retry),
    ]));
}

/// Sends any panic to the page (`panic`, with its message), which shows it in the status line.
fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let what = info.payload_as_str().unwrap_or("no message");
        let place = info
            .location()
            .map(|l| format!(", at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        let message = format!("the drawing worker stopped ({what}{place})");
        reply(&object(&[
            ("kind", "panic".into()),
            ("message", message.into()),
        ]));
    }));
}
