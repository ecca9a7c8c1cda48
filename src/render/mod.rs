//! wgpu drawing of the model's plain data. The renderer takes a [`Scene`] and a texture view, so
//! the same code draws into the page's canvas and into an offscreen texture in native tests
//! (after wgpu's examples, whose `framework.rs` keeps the renderer apart from the window).

pub mod color;
pub mod cspace;
pub mod offscreen;
pub mod pipeline;
pub mod reach;
pub mod renderer;
pub mod scene;
pub mod view;

pub use color::Color;
pub use renderer::Renderer;
pub use scene::{Primitive, Scene, Shape};
pub use view::View;
