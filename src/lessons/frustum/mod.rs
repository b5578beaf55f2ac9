//! Lesson 3b — projection normalization, perspective (docs/lessons.md §3b), id `frustum`.
//!
//! glFrustum's (or gluPerspective's) frustum is taken to the canonical cube by a projective
//! map P = S·T·N: N turns the frustum into a box (after ÷w), S·T is the orthographic lesson's
//! normalization of that box. The files: `state.rs` (parameters, link keys — listed in
//! README.md —, settle), `report.rs` (N, T, S, P beside the manual page's glFrustum, the
//! chain with ÷w, clipping in homogeneous coordinates, notices), `scene.rs` (the frustum and
//! the objects morphing into the cube, the window view), `ui.rs` (controls and the plot of
//! z_ndc against z_eye), `math.rs` (pure formulas).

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
use crate::i18n::Catalog;
use crate::lesson::Lesson;
use crate::scene::OrbitCamera;

fn catalog() -> &'static Catalog {
    crate::bundled_catalog!("frustum.toml")
}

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
        let planes = Planes {
            left: LEFT.default,
            right: RIGHT.default,
            bottom: BOTTOM.default,
            top: TOP.default,
            near: NEAR.default,
            far: FAR.default,
        };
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
    fn id(&self) -> &'static str {
        "frustum"
    }

    fn catalog(&self) -> &'static Catalog {
        catalog()
    }

    fn notable_states(&self) -> &'static [&'static str] {
        &[
            "l=1&r=1",
            "b=0.5&t=0.5",
            "n=3&f=3",
            "n=0",
            "n=-1",
            "f=-2",
            "mode=perspective",
            "mode=perspective&fovy=0",
            "mode=perspective&fovy=180",
            "mode=perspective&aspect=0",
            "n=0.01&f=100",
            "step=0",
            "step=1",
            "step=3",
            "m=0.5",
            "track=c1",
        ]
    }

    fn exercises(&self) -> &'static [crate::exercise::Spec] {
        exercises::SPECS
    }
}
