//! The physics of Lousa's particles lesson (EP #1), apart from the app: force fields, four
//! integrators, particles as columns with a step written to vectorise, deterministic
//! emitters, energy, one step traced stage by stage, the 2×2 step matrix of a linear field,
//! and the same step as a WGSL compute shader.
//!
//! A crate of its own: natively it is built at `opt-level = 3` (the workspace's
//! `Cargo.toml`), where its step vectorises. The browser build is one fat-LTO module
//! optimised for size, where LLVM does not vectorise loops; explicit SIMD would lift that.
//! The lesson (`lousa::lessons::particles`) re-exports these modules.

pub mod cloud;
pub mod emitter;
pub mod energy;
pub mod field;
pub mod gpu_params;
pub mod integrator;
pub mod kernel;
pub mod linear;
pub mod random;
pub mod trace;
