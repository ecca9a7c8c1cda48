//! The model, pure and deterministic: everything a figure needs is computed here and returned
//! as plain data. Units everywhere: centimetres, degrees, milliseconds (MODEL.md).

pub mod body;
pub mod error;

pub use body::{Body, Joints, Posture};
pub use error::InputError;
