//! Lesson 3 — projection normalization, orthographic (docs/lessons.md §3), id `ortho`.
//!
//! glOrtho's view volume is taken to the canonical cube by P = S·T, and M_orth then drops z;
//! the scene morphs from as it is to as the factors applied so far leave it, and a corner of
//! cube B is followed through the whole pipeline. The files: `state.rs` (parameters, link
//! keys — listed in README.md —, settle, the morph's animation), `report.rs` (M_orth, S, T,
//! P beside glOrtho and the slide's errata, the chain M_orth·S·T, the pipeline stages,
//! notices), `scene.rs` (the objects, the morphing world, the window and top views), `ui.rs`
//! (controls), `math.rs` (pure formulas).

pub(crate) mod code;
mod exercises;
pub mod math;
pub(crate) mod report;
mod scene;
mod state;
mod ui;

use self::math::Volume;
use self::state::{BOTTOM, CAMERA, CHAIN, FAR, LEFT, MORPH, NEAR, RIGHT, TOP, TRACK};
use crate::lesson::{About, Lesson};
use crate::scene::OrbitCamera;

/// The lesson and its state.
pub struct Ortho {
    volume: Volume,
    step: usize,
    morph: f32,
    animating: bool,
    /// Direction of the animation: +1 towards the normalized scene, −1 back.
    animation_direction: f32,
    /// The followed corner of cube B (0-based).
    tracked: u8,
    camera: OrbitCamera,
    /// The last volume that is not flat: the picture keeps it while the volume is flat.
    last_valid: Volume,
}

impl Default for Ortho {
    fn default() -> Self {
        let volume =
            Volume::from_array([LEFT, RIGHT, BOTTOM, TOP, NEAR, FAR].map(|side| side.default));
        Self {
            volume,
            step: CHAIN.default,
            morph: MORPH.default,
            animating: false,
            animation_direction: 1.0,
            tracked: TRACK.default,
            camera: CAMERA.default_camera(),
            last_valid: volume,
        }
    }
}

impl Lesson for Ortho {
    fn about(&self) -> &'static About {
        &ABOUT
    }
}

/// The lesson's id, texts, exercises and the states its tests open.
const ABOUT: About = About {
    id: "ortho",
    catalog: || crate::bundled_catalog!("ortho.toml"),
    exercises: exercises::SPECS,
    notable_states: include_str!("notable_states.txt"),
};
