//! The model, pure and deterministic: everything a figure needs is computed here and returned
//! as plain data. Units everywhere: centimetres, degrees, milliseconds (docs/model.md).

pub mod avoidance;
pub mod blend;
pub mod body;
pub mod bounds;
pub mod check;
pub mod cost;
pub mod error;
pub mod job;
pub mod knowledge;
pub mod learning;
pub mod math;
pub mod movement;
pub mod obstacle;
pub mod partition;
pub mod planning;
pub mod report;
pub mod scenario;
pub mod task;
pub mod via;

pub use body::{Body, ContactPoint, Joints, Posture};
pub use error::InputError;
pub use knowledge::KnowledgeBase;
pub use scenario::Scenario;
pub use task::Task;
