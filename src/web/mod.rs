//! The page. [`state`] is its whole state and everything that can happen to it (on every
//! target, so that it is tested natively), with what the controls, pointer and keys do to the
//! scenario ([`interaction`]), the link ([`link`]), the presets and the learning runs. On wasm32
//! with the `render` feature, [`shell`] connects it to the page: the canvas and the GPU (WebGPU
//! where the browser gives an adapter, else WebGL2), the controls, the animation loop, and the
//! [`Reach`] handle that `web/main.js`, the benchmark page and the tests hold.

pub mod describe;
pub mod figure;
pub mod gesture;
pub mod interaction;
pub mod learning;
pub mod link;
pub mod pacing;
pub mod parts;
pub mod plot_lines;
pub mod presets;
pub mod print;
pub mod state;

#[cfg(test)]
mod classroom_tests;

#[cfg(all(target_arch = "wasm32", feature = "render"))]
mod controls;
#[cfg(all(target_arch = "wasm32", feature = "render"))]
mod dom;
#[cfg(all(target_arch = "wasm32", feature = "render"))]
mod export;
#[cfg(all(target_arch = "wasm32", feature = "render"))]
mod gpu;
#[cfg(all(target_arch = "wasm32", feature = "render"))]
mod inbox;
#[cfg(all(target_arch = "wasm32", feature = "render"))]
mod input;
#[cfg(all(target_arch = "wasm32", feature = "render"))]
mod learning_panel;
#[cfg(all(target_arch = "wasm32", feature = "render"))]
mod paint_worker;
#[cfg(all(target_arch = "wasm32", feature = "render"))]
mod painter;
#[cfg(all(target_arch = "wasm32", feature = "render"))]
mod panic;
#[cfg(all(target_arch = "wasm32", feature = "render"))]
mod plots;
#[cfg(all(target_arch = "wasm32", feature = "render"))]
mod shell;
#[cfg(all(target_arch = "wasm32", feature = "render"))]
mod wire;

#[cfg(all(target_arch = "wasm32", feature = "render"))]
pub use paint_worker::paint;
#[cfg(all(target_arch = "wasm32", feature = "render"))]
pub use shell::{Reach, start};

/// Panics on purpose, so that tests can check that a panic reaches the page's status line.
#[cfg(all(target_arch = "wasm32", feature = "render"))]
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn panic_for_test() {
    panic!("panic_for_test was called");
}
