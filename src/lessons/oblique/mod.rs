//! Lesson 4 — oblique projections and shear (docs/lessons.md §4), id `oblique`.
//!
//! An oblique projection is a shear H(θ, φ) followed by an orthographic one: the image by
//! slanted projectors and the image of the sheared scene are shown side by side, and H
//! straightens the oblique view volume into the ordinary box. The files: `state.rs`
//! (parameters, link keys — listed in README.md —, settle), `report.rs` (H_x, H, the two
//! routes, the chain M_orth·S·T·H, the projector direction, notices), `scene.rs` (the
//! objects, the world, the two image views), `ui.rs` (controls and presets), `math.rs`
//! (pure formulas).

mod code;
mod exercises;
pub mod math;
mod report;
mod scene;
mod state;
mod ui;

use self::state::{CAMERA, CHAIN, MORPH, PHI, THETA, TRACK};
use crate::lesson::{About, Lesson};
use crate::scene::OrbitCamera;

/// The lesson and its state.
pub struct Oblique {
    theta_deg: f32,
    phi_deg: f32,
    step: usize,
    morph: f32,
    /// The followed corner of the cube (0-based).
    tracked: u8,
    camera: OrbitCamera,
    /// The last (θ, φ) in degrees with a defined shear: the picture keeps them meanwhile.
    last_valid: (f32, f32),
}

impl Default for Oblique {
    fn default() -> Self {
        Self {
            theta_deg: THETA.default,
            phi_deg: PHI.default,
            step: CHAIN.default,
            morph: MORPH.default,
            tracked: TRACK.default,
            camera: CAMERA.default_camera(),
            last_valid: (THETA.default, PHI.default),
        }
    }
}

impl Lesson for Oblique {
    fn about(&self) -> &'static About {
        &ABOUT
    }
}

/// The lesson's id, texts, exercises and the states its tests open.
const ABOUT: About = About {
    id: "oblique",
    catalog: || crate::bundled_catalog!("oblique.toml"),
    exercises: exercises::SPECS,
    notable_states: include_str!("notable_states.txt"),
};
