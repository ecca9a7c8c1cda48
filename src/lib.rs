//! Reach: the Knowledge Model of human reaching (Rosenbaum et al., 1993) extended to obstacle
//! avoidance (Loukopoulos, 1994), as a library, a command-line tool and a web page.
//!
//! The crate is layered so that each layer knows only the one below it:
//! - [`model`]: the model itself, pure and deterministic (no GPU, no web, no I/O);
//! - [`render`]: wgpu drawing of the model's plain data into any texture view;
//! - `web` (wasm32 only): the page's wasm-bindgen surface over the two.

pub mod model;
pub mod render;
#[cfg(target_arch = "wasm32")]
mod web;
