//! Lesson 1 — simple perspective projection (docs/lessons.md §1), id `perspective`.
//!
//! A point p is projected through the origin onto the plane z = d by M(d) and the division
//! by w. The files: `state.rs` (parameters, link keys — listed in README.md —, settle),
//! `report.rs` (M, the chain (M · p) ÷ w, the closed form beside it, notices), `scene.rs`
//! (what the four views draw), `ui.rs` (controls and presets), `math.rs` (pure formulas).

mod code;
mod exercises;
pub mod math;
mod report;
mod scene;
mod state;
mod ui;

pub use self::scene::{CUBE_IMAGE_COLOR, POINT_COLOR};

use glam::{Vec3, Vec4};

use self::math::project;
use self::state::{CAMERA, CHAIN, D, O, P};
use crate::lesson::{About, Lesson};
use crate::scene::OrbitCamera;

/// The lesson and its state.
pub struct Perspective {
    d: f32,
    p: Vec3,
    step: usize,
    show_cube: bool,
    cube_center: Vec3,
    camera: OrbitCamera,
    /// The vertex followed through the chain: p (`None`) or a cube corner.
    tracked: Option<u8>,
    /// The last d with a defined projection: the picture keeps it while d = 0.
    last_valid_d: f32,
}

impl Default for Perspective {
    fn default() -> Self {
        Self {
            d: D.default,
            p: P.default,
            step: CHAIN.default,
            show_cube: true,
            cube_center: O.default,
            camera: CAMERA.default_camera(),
            tracked: None,
            last_valid_d: D.default,
        }
    }
}

impl Lesson for Perspective {
    fn about(&self) -> &'static About {
        &ABOUT
    }
}

/// The lesson's id, texts, exercises and the states its tests open.
const ABOUT: About = About {
    id: "perspective",
    catalog: || crate::bundled_catalog!("perspective.toml"),
    exercises: exercises::SPECS,
    notable_states: include_str!("notable_states.txt"),
};

/// The projected point of the default state, for tests that probe pixels.
pub fn default_image_point() -> Option<Vec4> {
    let lesson = Perspective::default();
    project(lesson.p, lesson.d)
        .ok()
        .and_then(|p| p.projected)
        .map(|p| p.extend(1.0))
}
