//! Lousa: interactive computer-graphics courseware (projections, shadows, normalization,
//! hierarchies, shading) for the browser (WebGL2) and the desktop.
//!
//! See ARCHITECTURE.md for the map of the modules.

#[cfg(target_arch = "wasm32")]
pub mod a11y_web;
pub mod app;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod code;
pub mod exercise;
pub mod export;
#[cfg(not(target_arch = "wasm32"))]
pub mod fuzz;
pub mod i18n;
pub mod lesson;
pub mod lessons;
pub mod math;
#[cfg(not(target_arch = "wasm32"))]
pub mod native;
pub mod numfmt;
pub mod platform;
pub mod render;
pub mod report;
pub mod scene;
pub mod ui;
pub mod url_state;
#[cfg(target_arch = "wasm32")]
pub mod web;
