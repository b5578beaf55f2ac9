//! The lessons, one module each (see [`crate::lesson::registry`]).

pub mod hierarchy;
pub mod instances;
pub mod oblique;
pub mod ortho;
pub mod perspective;
pub mod robot;
pub mod shading;
pub mod shadow;
