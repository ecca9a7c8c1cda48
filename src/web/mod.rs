//! The page's wasm-bindgen surface: [`start`] finds the canvas and the status line, connects to
//! the GPU (WebGPU where the browser gives an adapter, else WebGL2) and draws the figure, again
//! whenever the canvas changes size. A thin shell: the model and the renderer do the work.

pub mod interaction;

#[cfg(target_arch = "wasm32")]
mod app;
#[cfg(target_arch = "wasm32")]
mod gpu;
#[cfg(target_arch = "wasm32")]
mod panic;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen::prelude::*;

#[cfg(target_arch = "wasm32")]
/// Starts Reach in the page: draws into the canvas with id `canvas_id` and reports in the
/// element with id `status_id`. Any failure is shown in the status line and also returned.
#[wasm_bindgen]
pub async fn start(canvas_id: String, status_id: String) -> Result<(), JsValue> {
    let page = app::Page::find(&canvas_id, &status_id)?;
    panic::install(page.status.clone());
    match app::App::launch(page.clone()).await {
        Ok(()) => Ok(()),
        Err(message) => {
            page.show_error(&message);
            Err(JsValue::from_str(&message))
        }
    }
}

#[cfg(target_arch = "wasm32")]
/// Panics on purpose, so that tests can check that a panic reaches the page's status line.
#[wasm_bindgen]
pub fn panic_for_test() {
    panic!("panic_for_test was called");
}
