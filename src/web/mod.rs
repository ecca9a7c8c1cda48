//! The page: what its controls, pointer and keys do to the scenario ([`interaction`], on every
//! target so that it is tested natively) and, on wasm32, the wasm-bindgen surface: [`start`]
//! connects the canvas to the GPU (WebGPU where the browser gives an adapter, else WebGL2),
//! builds the controls and runs the animation loop. A thin shell: the model and the renderer do
//! the work.

pub mod interaction;
pub mod presets;

#[cfg(target_arch = "wasm32")]
mod app;
#[cfg(target_arch = "wasm32")]
mod controls;
#[cfg(target_arch = "wasm32")]
mod dom;
#[cfg(target_arch = "wasm32")]
mod gpu;
#[cfg(target_arch = "wasm32")]
mod input;
#[cfg(target_arch = "wasm32")]
mod learning;
#[cfg(target_arch = "wasm32")]
mod panic;
#[cfg(target_arch = "wasm32")]
mod plots;

#[cfg(target_arch = "wasm32")]
pub use exports::*;

#[cfg(target_arch = "wasm32")]
mod exports {
    use wasm_bindgen::prelude::*;

    use super::app::{self, App};
    use super::panic;

    /// Starts Reach in the page: draws into the canvas with id `canvas_id` and reports in the
    /// element with id `status_id`. Any failure is shown in the status line and also returned.
    #[wasm_bindgen]
    pub async fn start(canvas_id: String, status_id: String) -> Result<(), JsValue> {
        let page = app::Page::find(&canvas_id, &status_id)?;
        panic::install(page.status.clone());
        match App::launch(page.clone()).await {
            Ok(()) => Ok(()),
            Err(message) => {
                page.show_error(&message);
                Err(JsValue::from_str(&message))
            }
        }
    }

    /// Moves the target to (x, y) cm, replans and redraws at once, as a drag does; whether the
    /// scenario accepted it. For the benchmark page and tests.
    #[wasm_bindgen]
    pub fn set_target(x: f64, y: f64) -> bool {
        app::with_app(|a| {
            a.change(|s| s.target = [x, y]);
            a.redraw();
            a.scenario().target == [x, y]
        })
        .unwrap_or(false)
    }

    /// Replaces the scenario with the one in `json`, as an import does; whether it was accepted.
    #[wasm_bindgen]
    pub fn load_scenario(json: &str) -> bool {
        app::with_app(|a| {
            let before = a.scenario().clone();
            a.import(json);
            a.redraw();
            a.scenario() != &before || a.pending()
        })
        .unwrap_or(false)
    }

    /// The current result, as `reach plan` prints it.
    #[wasm_bindgen]
    pub fn result_json() -> String {
        app::with_app(|a| a.report_json()).unwrap_or_default()
    }

    /// The current scenario, in the scenario file format.
    #[wasm_bindgen]
    pub fn scenario_json() -> String {
        app::with_app(|a| a.scenario().to_json()).unwrap_or_default()
    }

    /// Panics on purpose, so that tests can check that a panic reaches the page's status line.
    #[wasm_bindgen]
    pub fn panic_for_test() {
        panic!("panic_for_test was called");
    }
}
