//! Lesson 2 — perspective shadows (docs/lessons.md §2), id `shadow`.
//!
//! The shadow of an object on the floor y = 0 cast by a point light L is the object drawn a
//! second time with `S = T(L) · M · T(−L)` as its model matrix; N such shadows from samples
//! over a disc make a soft one. The same on any plane π and from a directional light is the
//! lesson's general case. The files: `state.rs` (parameters, link keys — listed in
//! README.md —, settle, the objects), `report.rs` (T(−L), M, T(L), S, the chain on the
//! followed corner, the closed form beside it, notices), `scene.rs` (the floor or plane,
//! light, objects, shadows, the chain's steps and the three views), `ui.rs` (controls and
//! presets), `receiver.rs` (the plane and the light as drawn), `look.rs` (layers and colours), `math.rs` (the lecture's
//! formulas on the floor), `general.rs` (any plane, a
//! point or a directional light).

mod code;
mod exercises;
pub mod general;
mod look;
pub mod math;
mod receiver;
mod report;
mod scene;
mod state;
mod ui;

use glam::{Vec2, Vec3, Vec4};

use self::general::Setup;
pub use self::look::{SHADOW_OPACITY, SHADOW_POINT_COLOR};
use self::math::VertexShadow;
use self::state::{CAMERA, CHAIN, CUBE, LIGHT, PLANE, RADIUS, ROT, SAMPLES, SPHERE, TRACK};
use crate::lesson::State;
use crate::lesson::{About, Lesson};
use crate::scene::OrbitCamera;

/// The lesson and its state.
pub struct Shadow {
    /// L = (x, y, z, w): w = 1 a point light, w = 0 a direction towards the light.
    light: Vec4,
    /// π = (a, b, c, d): the plane that receives the shadow.
    plane: Vec4,
    step: usize,
    cube_center: Vec3,
    cube_turn_deg: f32,
    sphere_center: Vec3,
    samples: usize,
    area_radius: f32,
    /// The cube corner followed through the chain (0-based).
    tracked: u8,
    camera: OrbitCamera,
    /// The last light and plane with a defined shadow matrix: the picture keeps them while
    /// there is none (y_l = 0).
    last_valid: Setup,
}

impl Default for Shadow {
    fn default() -> Self {
        Self {
            light: LIGHT.default,
            plane: PLANE.default,
            step: CHAIN.default,
            cube_center: CUBE.default,
            cube_turn_deg: ROT.default,
            sphere_center: SPHERE.default,
            samples: SAMPLES.default,
            area_radius: RADIUS.default,
            tracked: TRACK.default,
            camera: CAMERA.default_camera(),
            last_valid: Setup {
                plane: PLANE.default,
                light: LIGHT.default,
            },
        }
    }
}

impl Lesson for Shadow {
    fn about(&self) -> &'static About {
        &ABOUT
    }
}

/// The lesson's id, texts, exercises and the states its tests open.
const ABOUT: About = About {
    id: "shadow",
    catalog: || crate::bundled_catalog!("shadow.toml"),
    exercises: exercises::SPECS,
    notable_states: include_str!("notable_states.txt"),
};

/// The shadow point of a state's followed vertex (for tests).
pub fn shadow_point_of(state: &str) -> Option<Vec3> {
    let mut lesson = Shadow::default();
    lesson.load_state(state);
    let (_, vertex) = lesson.tracked_vertex();
    match lesson.setup().shadow_of(vertex) {
        Ok(VertexShadow::OnFloor(q)) => Some(q),
        _ => None,
    }
}

/// The shadows of the cube's corners and centre for a state (for tests probing pixels).
pub fn cube_shadow_points(state: &str) -> (Vec<Vec2>, Vec2) {
    let mut lesson = Shadow::default();
    lesson.load_state(state);
    let setup = lesson.setup();
    let project = |p: Vec3| match setup.shadow_of(p) {
        Ok(VertexShadow::OnFloor(q)) => Some(Vec2::new(q.x, q.z)),
        _ => None,
    };
    let corners = lesson
        .cube_corners()
        .into_iter()
        .filter_map(project)
        .collect();
    let center = project(lesson.cube_center).unwrap_or(Vec2::ZERO);
    (corners, center)
}
