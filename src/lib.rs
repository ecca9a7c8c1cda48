//! Reach: the Knowledge Model of human reaching (Rosenbaum et al., 1993) extended to obstacle
//! avoidance (Loukopoulos, 1994), as a library, a command-line tool and a web page.
//!
//! The crate is layered so that each layer knows only the one below it:
//! - [`model`]: the model itself, pure and deterministic (no GPU, no web, no I/O);
//! - [`render`]: wgpu drawing of the model's plain data into any texture view;
//! - [`web`]: the page: what its controls, pointer and keys do (on every target, so that it is
//!   tested natively) and, on wasm32, the wasm-bindgen surface over the layers below.

pub mod model;
pub mod render;
pub mod web;
