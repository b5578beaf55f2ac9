//! Lousa: interactive computer-graphics courseware (projections, shadows, normalization,
//! hierarchies, shading) for the browser (WebGL2) and the desktop.
//!
//! See ARCHITECTURE.md for the map of the modules.

pub mod export;
pub mod i18n;
pub mod math;
pub mod render;
pub mod report;
pub mod scene;
pub mod url_state;
pub mod lesson;
pub mod lessons;
pub mod numfmt;
pub mod cli;
#[cfg(not(target_arch = "wasm32"))]
pub mod native;
pub mod app;
pub mod platform;
pub mod ui;
#[cfg(target_arch = "wasm32")]
pub mod web;
