//! The page's side of the drawing worker ([`super::paint_worker`], started from
//! `web/paint.js`): the page's canvas is handed to the worker, and each drawing is sent to it as
//! a [`Frame`]'s bytes, paced by [`Pacing`]: while the worker draws one frame only the newest
//! made meanwhile is kept, and after each it rests twice as long as the frame took. A frame
//! the worker could not draw (the canvas gave it no texture, as it may just after a resize) is
//! sent again, up to [`RETRIES`] times, unless a newer one has been made meanwhile: else the
//! canvas would go on showing an older frame, or one stretched from an older size.

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{HtmlCanvasElement, ImageBitmap, MessageEvent, Worker, WorkerOptions, WorkerType};

use super::dom;
use super::gpu::Preference;
use super::pacing::Pacing;
use super::wire::{field, object};
use crate::render::frame::Frame;

/// The drawing worker's script, relative to the page (index.html and bench.html both sit
/// beside web/).
const WORKER_SCRIPT: &str = "web/paint.js";

/// How many times a frame the worker could not draw is sent again before its problem is shown.
pub const RETRIES: u8 = 3;

/// What the worker said.
pub enum Reply {
    /// A frame was drawn (and, if it was the last sent, the canvas shows it).
    Drawn,
    /// The canvas as drawn for the frame numbered `id`, or why it could not be copied.
    Image {
        id: u32,
        bitmap: Result<ImageBitmap, String>,
    },
    /// A frame could not be drawn, even sent again [`RETRIES`] times, and why.
    Problem(String),
    /// A frame could not be drawn and waits to be sent again (at the next [`Painter::flush`]).
    Retrying,
    /// The worker panicked, with the message to show.
    Panic(String),
}

/// The page's handle on its drawing worker.
pub struct Painter {
    worker: Worker,
    /// The backend the worker draws with, as the status line names it.
    pub backend: &'static str,
    /// Whether the canvas's format encodes sRGB (frames must be built for it).
    pub srgb_target: bool,
    /// The frames (their bytes) on their way to the worker.
    pacing: Pacing<Vec<u8>>,
    next_id: u32,
    /// The newest frame sent (its bytes), to send again if it could not be drawn.
    last: Option<Vec<u8>>,
    /// How many times in a row a frame could not be drawn.
    failures: u8,
}

impl Painter {
    /// Hands `canvas` to a new drawing worker and waits until it can draw with the first backend
    /// of `preference` that works; when a try used up the canvas, a fresh copy of it takes its
    /// place for the next. The error says what each backend answered.
    pub async fn connect(
        canvas: &HtmlCanvasElement,
        preference: Preference,
    ) -> Result<Self, String> {
        let (mut canvas, mut preference) = (canvas.clone(), preference);
        loop {
            let worker = start_worker()?;
            let answer = first_answer(&worker, &canvas, preference).await?;
            match field(&answer, "kind").as_string().as_deref() {
                Some("ready") => {
                    return Ok(Self {
                        worker,
                        backend: backend_name(&field(&answer, "backend")),
                        srgb_target: field(&answer, "srgb").is_truthy(),
                        pacing: Pacing::default(),
                        next_id: 0,
                        last: None,
                        failures: 0,
                    });
                }
                _ => {
                    worker.terminate();
                    let problem = field(&answer, "problem").as_string().unwrap_or_default();
                    let retry = field(&answer, "retry").as_string();
                    match retry.and_then(|r| Preference::parse(&r).ok()) {
                        Some(next) => {
                            canvas = fresh_copy(&canvas)?;
                            preference = next;
                        }
                        None => return Err(problem),
                    }
                }
            }
        }
    }

    /// Calls `handle` with each thing the worker says, for the life of the page.
    pub fn listen(&self, mut handle: impl FnMut(&JsValue) + 'static) {
        let on_message = Closure::<dyn FnMut(MessageEvent)>::new(move |event: MessageEvent| {
            handle(&event.data());
        });
        self.worker
            .set_onmessage(Some(on_message.as_ref().unchecked_ref()));
        on_message.forget();
    }

    /// Whether every frame sent has been drawn (the canvas shows the newest).
    pub fn idle(&self) -> bool {
        self.pacing.idle()
    }

    /// Has `frame` drawn: now if the worker is idle and rested, else once it is (replacing
    /// any frame already waiting; [`Self::flush`] sends it).
    pub fn paint(&mut self, frame: &Frame) {
        self.pacing.hold(frame.to_bytes());
        self.flush();
    }

    /// Sends the frame waiting, if the worker is idle and rested (the shell asks every
    /// animation frame).
    pub fn flush(&mut self) {
        if let Some(bytes) = self.pacing.due(dom::now()) {
            self.post(&bytes, false);
            self.last = Some(bytes);
        }
    }

    /// Has `frame` drawn and sent back as an image ([`Reply::Image`] with the number returned);
    /// never dropped for a newer frame.
    pub fn paint_for_image(&mut self, frame: &Frame) -> u32 {
        if let Some(waiting) = self.pacing.take() {
            self.post(&waiting, false);
        }
        self.post(&frame.to_bytes(), true)
    }

    /// Reads what the worker said in `message` (a frame drawn, or one it could not draw, begins
    /// the worker's rest).
    pub fn read(&mut self, message: &JsValue) -> Reply {
        let text = |name| field(message, name).as_string().unwrap_or_default();
        match text("kind").as_str() {
            "drawn" => {
                self.pacing.drawn(dom::now());
                self.failures = 0;
                Reply::Drawn
            }
            "image" => Reply::Image {
                id: field(message, "id").as_f64().unwrap_or(-1.0) as u32,
                bitmap: field(message, "bitmap")
                    .dyn_into::<ImageBitmap>()
                    .map_err(|_| text("problem")),
            },
            "panic" => Reply::Panic(text("message")),
            _ => {
                // A frame that could not be drawn is done with all the same: counting it keeps
                // the next frame from waiting for an answer that will not come.
                self.pacing.drawn(dom::now());
                self.failures = self.failures.saturating_add(1);
                match self.last.clone() {
                    Some(last) if self.failures <= RETRIES => {
                        self.pacing.hold_unless_newer(last);
                        Reply::Retrying
                    }
                    _ => Reply::Problem(text("problem")),
                }
            }
        }
    }

    /// Sends one frame's bytes (moved, not copied, to the worker); returns its number.
    fn post(&mut self, bytes: &[u8], image: bool) -> u32 {
        let id = self.next_id;
        self.next_id = self.next_id.wrapping_add(1);
        let array = js_sys::Uint8Array::from(bytes);
        let message = object(&[
            ("id", id.into()),
            ("frame", array.clone().into()),
            ("image", image.into()),
        ]);
        let transfer = js_sys::Array::of1(&array.buffer());
        if self
            .worker
            .post_message_with_transfer(&message, &transfer)
            .is_ok()
        {
            self.pacing.sent(dom::now());
        }
        id
    }
}

fn start_worker() -> Result<Worker, String> {
    let options = WorkerOptions::new();
    options.set_type(WorkerType::Module);
    Worker::new_with_options(WORKER_SCRIPT, &options)
        .map_err(|_| "the browser could not start the drawing worker".to_owned())
}

/// Hands `canvas` to `worker` with `preference` and the wasm module, and waits for its first
/// answer (`ready` or `failed`); a worker that cannot load is an error.
async fn first_answer(
    worker: &Worker,
    canvas: &HtmlCanvasElement,
    preference: Preference,
) -> Result<JsValue, String> {
    let offscreen = canvas
        .transfer_control_to_offscreen()
        .map_err(|_| "the canvas could not be handed to the drawing worker")?;
    let answered = js_sys::Promise::new(&mut |resolve, reject| {
        worker.set_onmessage(Some(&resolve));
        worker.set_onerror(Some(&reject));
    });
    let start = object(&[
        ("module", wasm_bindgen::module()),
        ("canvas", offscreen.clone().into()),
        ("preference", preference.name().into()),
    ]);
    worker
        .post_message_with_transfer(&start, &js_sys::Array::of1(&offscreen))
        .map_err(|_| "the canvas could not be sent to the drawing worker")?;
    let event = wasm_bindgen_futures::JsFuture::from(answered)
        .await
        .map_err(|_| format!("the drawing worker ({WORKER_SCRIPT}) could not be loaded"))?;
    worker.set_onmessage(None);
    worker.set_onerror(None);
    Ok(field(&event, "data"))
}

/// The status line's name for the backend the worker reported.
fn backend_name(name: &JsValue) -> &'static str {
    match name.as_string().as_deref() {
        Some("WebGPU") => "WebGPU",
        _ => "WebGL2",
    }
}

/// Puts a new canvas with the same attributes in place of `canvas` and returns it.
fn fresh_copy(canvas: &HtmlCanvasElement) -> Result<HtmlCanvasElement, String> {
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
