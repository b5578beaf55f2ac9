//! The lessons, one module each (see [`crate::lesson::registry`]).

pub mod perspective;
pub mod shading;
pub mod shadow;
