//! Lesson 3b — projection normalization, perspective (docs/lessons.md §3b), id `frustum`.
//!
//! glFrustum's (or gluPerspective's) frustum is taken to the canonical cube by a projective
//! map P = S·T·N: N turns the frustum into a box (after ÷w), S·T is the orthographic lesson's
//! normalization of that box. The files: `state.rs` (parameters, link keys — listed in
//! README.md —, settle), `report.rs` (N, T, S, P beside the manual page's glFrustum, the
//! chain with ÷w, clipping in homogeneous coordinates, notices), `scene.rs` (the frustum and
//! the objects morphing into the cube, the window view), `ui.rs` (controls and the plot of
//! z_ndc against z_eye), `math.rs` (pure formulas).

mod code;
mod exercises;
pub mod math;
mod report;
mod scene;
mod state;
mod ui;

use self::math::Planes;
use self::state::{
    Mode, ASPECT, BOTTOM, CAMERA, CHAIN, FAR, FOVY, LEFT, MORPH, NEAR, RIGHT, TOP, TRACK,
};
use crate::lesson::{About, Lesson};
use crate::lessons::ortho::math::Volume;
use crate::scene::OrbitCamera;

/// The lesson and its state.
pub struct Frustum {
    mode: Mode,
    /// glFrustum's planes (in field-of-view mode only near and far are used).
    planes: Planes,
    fovy_deg: f32,
    aspect: f32,
    step: usize,
    morph: f32,
    /// The followed corner of the far cube (0-based).
    tracked: u8,
    camera: OrbitCamera,
    /// The last frustum that exists: the picture keeps it while there is none.
    last_valid: Planes,
}

impl Default for Frustum {
    fn default() -> Self {
        let sides = [LEFT, RIGHT, BOTTOM, TOP, NEAR, FAR].map(|side| side.default);
        let planes = Planes::from_box(Volume::from_array(sides));
        Self {
            mode: Mode::Planes,
            planes,
            fovy_deg: FOVY.default,
            aspect: ASPECT.default,
            step: CHAIN.default,
            morph: MORPH.default,
            tracked: TRACK.default,
            camera: CAMERA.default_camera(),
            last_valid: planes,
        }
    }
}

impl Lesson for Frustum {
    fn about(&self) -> &'static About {
        &ABOUT
    }
}

/// The lesson's id, texts, exercises and the states its tests open.
const ABOUT: About = About {
    id: "frustum",
    catalog: || crate::bundled_catalog!("frustum.toml"),
    exercises: exercises::SPECS,
    notable_states: include_str!("notable_states.txt"),
};
