//! The page's state: the figure, the renderer and the canvas it draws into, redrawn whenever the
//! canvas changes size, at the screen's full pixel density.

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{HtmlCanvasElement, HtmlElement};

use super::gpu::{Gpu, Preference};
use crate::model::body::DEFAULT_START;
use crate::model::{Body, Posture};
use crate::render::{Renderer, Scene, View};

/// Free room around the work-space, in CSS pixels.
const MARGIN_CSS_PX: f64 = 12.0;

/// The page elements Reach works with.
#[derive(Clone)]
pub struct Page {
    pub canvas: HtmlCanvasElement,
    pub status: HtmlElement,
}

impl Page {
    /// Finds the canvas and the status line by id.
    pub fn find(canvas_id: &str, status_id: &str) -> Result<Self, JsValue> {
        let document = web_sys::window()
            .and_then(|w| w.document())
            .ok_or("Reach needs a browser window with a document")?;
        let canvas = document
            .get_element_by_id(canvas_id)
            .and_then(|e| e.dyn_into::<HtmlCanvasElement>().ok())
            .ok_or_else(|| format!("the page has no canvas with id \"{canvas_id}\""))?;
        let status = document
            .get_element_by_id(status_id)
            .and_then(|e| e.dyn_into::<HtmlElement>().ok())
            .ok_or_else(|| format!("the page has no status element with id \"{status_id}\""))?;
        Ok(Self { canvas, status })
    }

    /// Shows `message` in the status line as normal news.
    pub fn show_status(&self, message: &str) {
        self.status.set_text_content(Some(message));
        let _ = self.status.class_list().remove_1("error");
    }

    /// Shows `message` in the status line as an error.
    pub fn show_error(&self, message: &str) {
        self.status.set_text_content(Some(message));
        let _ = self.status.class_list().add_1("error");
    }
}

/// Everything the page draws, and what it draws with.
pub struct App {
    page: Page,
    gpu: Gpu,
    renderer: Renderer,
    body: Body,
    posture: Posture,
    frames: u32,
}

impl App {
    /// Connects to the GPU, draws the first frame and keeps the drawing fitted to the canvas.
    pub async fn launch(mut page: Page) -> Result<(), String> {
        let preference = Preference::parse(&query_parameter("backend").unwrap_or_default())?;
        let gpu = Gpu::connect(page.canvas.clone(), preference).await?;
        page.canvas = gpu.canvas.clone();
        let renderer = Renderer::new(&gpu.device, gpu.config.format);
        let app = Rc::new(RefCell::new(Self {
            page,
            gpu,
            renderer,
            body: Body::default(),
            posture: DEFAULT_START,
            frames: 0,
        }));
        app.borrow_mut().fit_canvas();
        observe_resizes(&app)?;
        Ok(())
    }

    /// Sizes the drawing buffer to the canvas's displayed size in physical pixels, then redraws;
    /// does nothing once a panic has stopped the page.
    fn fit_canvas(&mut self) {
        if super::panic::happened() {
            return;
        }
        let (width, height) = physical_size(&self.gpu.canvas);
        self.gpu.resize(width, height);
        self.draw();
    }

    fn draw(&mut self) {
        let frame = match self.gpu.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(frame)
            | wgpu::CurrentSurfaceTexture::Suboptimal(frame) => frame,
            other => {
                self.page.show_error(&format!(
                    "the canvas gave no frame to draw into ({other:?})"
                ));
                return;
            }
        };
        let target = frame
            .texture
            .create_view(&wgpu::TextureViewDescriptor::default());
        let view = self.view();
        let scene = Scene::figure(&self.body, &self.posture);
        self.renderer
            .draw(&self.gpu.device, &self.gpu.queue, &target, &scene, &view);
        self.gpu.queue.present(frame);
        self.frames += 1;
        self.publish(&view);
    }

    fn view(&self) -> View {
        let (min, max) = Scene::workspace(&self.body);
        let size = [self.gpu.config.width, self.gpu.config.height];
        View::fit(min, max, size, MARGIN_CSS_PX * device_pixel_ratio())
    }

    /// Tells the status line, and tests, what was drawn: the backend, the frame count and the
    /// view's world-to-pixel map (as `data-` attributes of the canvas).
    fn publish(&self, view: &View) {
        let tip = self.body.joints(&self.posture).fingertip();
        let [hip, shoulder, elbow] = self.posture.0;
        self.page.show_status(&format!(
            "{} · start posture ({hip}°, {shoulder}°, {elbow}°) · fingertip at ({:.1}, {:.1}) cm",
            self.gpu.backend, tip.x, tip.y
        ));
        let canvas = &self.gpu.canvas;
        let _ = canvas.set_attribute("data-backend", self.gpu.backend);
        let _ = canvas.set_attribute("data-frames", &self.frames.to_string());
        let _ = canvas.set_attribute(
            "data-view",
            &format!(
                "{{\"scale\":{},\"originX\":{},\"originY\":{}}}",
                view.scale, view.origin_px.x, view.origin_px.y
            ),
        );
    }
}

/// Redraws `app` whenever its canvas changes size, for the life of the page.
fn observe_resizes(app: &Rc<RefCell<App>>) -> Result<(), String> {
    let handle = Rc::clone(app);
    let on_resize = Closure::<dyn FnMut()>::new(move || handle.borrow_mut().fit_canvas());
    let observer = web_sys::ResizeObserver::new(on_resize.as_ref().unchecked_ref())
        .map_err(|_| "this browser has no ResizeObserver")?;
    observer.observe(&app.borrow().gpu.canvas);
    on_resize.forget();
    Ok(())
}

fn device_pixel_ratio() -> f64 {
    web_sys::window().map_or(1.0, |w| w.device_pixel_ratio())
}

/// The canvas's displayed size in physical pixels, so that drawing is crisp on high-DPI screens.
fn physical_size(canvas: &HtmlCanvasElement) -> (u32, u32) {
    let rect = canvas.get_bounding_client_rect();
    let ratio = device_pixel_ratio();
    (
        (rect.width() * ratio).round().max(1.0) as u32,
        (rect.height() * ratio).round().max(1.0) as u32,
    )
}

fn query_parameter(name: &str) -> Option<String> {
    let search = web_sys::window()?.location().search().ok()?;
    web_sys::UrlSearchParams::new_with_str(&search)
        .ok()?
        .get(name)
}
