//! Drawing the model's plain data: the scene as data (what to draw, [`scene`], [`reach`],
//! [`layer`], [`view`], on every build) and, with the `render` feature, its wgpu half. The
//! renderer takes a [`Scene`] and a texture view, so the same code draws into the page's canvas
//! and into an offscreen texture in native tests (after wgpu's examples, whose `framework.rs`
//! keeps the renderer apart from the window).

pub mod annotate;
pub mod color;
#[cfg(feature = "render")]
pub mod cspace;
pub mod frame;
pub mod layer;
#[cfg(feature = "render")]
pub mod offscreen;
#[cfg(all(test, feature = "render"))]
mod palette_tests;
#[cfg(feature = "render")]
pub mod pipeline;
pub mod reach;
#[cfg(feature = "render")]
pub mod renderer;
pub mod scene;
pub mod view;

pub use color::Color;
#[cfg(feature = "render")]
pub use renderer::Renderer;
pub use scene::{Primitive, Scene, Shape};
pub use view::View;
