//! Lesson 7 — shading: light sources, materials and the Phong model (docs/lessons.md §7),
//! id `shading`.
//!
//! A subdivided sphere, a floor and a cylinder lit by point, directional and spot lights with
//! ambient + diffuse + specular, drawn colour-only, flat, Gouraud or Phong; at a picked point
//! l, v, n and r are drawn and every term is shown. The files: `state.rs` (the level, mode,
//! ambient light and camera parameters, link keys — listed in README.md —, settle, the
//! objects), `lights.rs` (the light list, kinds, their link keys and controls),
//! `materials.rs` (presets and coefficients, their link keys and controls), `picked.rs` (the
//! picked point, its search and the CPU reference there), `report.rs` (notices, the picked
//! point's terms, the cylinder's normal matrix), `scene.rs` (the four views: the sum and each
//! term alone), `ui.rs` (controls), `phong.rs` (the Phong formula), `pick.rs` (ray–triangle
//! picking).

mod code;
mod exercises;
mod lights;
mod materials;
pub mod phong;
pub mod pick;
mod picked;
mod report;
mod scene;
mod state;
mod ui;

use std::cell::RefCell;

use glam::Vec3;

use self::lights::AMBIENT;
pub use self::lights::{LightKind, LightProblem, LightSetting};
pub use self::materials::{Preset, PRESETS};
use self::picked::PickSearch;
pub use self::picked::{picked_reference, reference_at, Picked, PointReport};
pub use self::scene::LAYER_SUM;
pub use self::state::Object;
use self::state::{CAMERA, LEVEL};
use crate::lesson::{About, Lesson};
use crate::scene::{OrbitCamera, ShadingMode};

/// The lesson and its state.
pub struct Shading {
    /// The sphere's subdivision level.
    level: usize,
    mode: ShadingMode,
    ka: Vec3,
    kd: Vec3,
    ks: Vec3,
    alpha: f32,
    ambient: Vec3,
    lights: Vec<LightSetting>,
    picked: Picked,
    camera: OrbitCamera,
    /// The last picked-point search, reused while the pick and its mesh stay the same
    /// (the report and the scene both ask every frame; a level-7 sphere has 65 536 triangles).
    pick_cache: RefCell<Option<PickSearch>>,
    /// The last click landed on the cylinder (which cannot be picked); not in the link.
    clicked_cylinder: bool,
}

impl Default for Shading {
    fn default() -> Self {
        let plastic = &PRESETS[0];
        Self {
            level: LEVEL.default,
            mode: ShadingMode::Phong,
            ka: plastic.ka,
            kd: plastic.kd,
            ks: plastic.ks,
            alpha: plastic.alpha,
            ambient: AMBIENT.default,
            lights: vec![LightSetting::new(LightKind::Point)],
            picked: Picked::Sphere {
                lat_deg: 25.0,
                lon_deg: 30.0,
            },
            camera: CAMERA.default_camera(),
            pick_cache: RefCell::new(None),
            clicked_cylinder: false,
        }
    }
}

impl Lesson for Shading {
    fn about(&self) -> &'static About {
        &ABOUT
    }
}

/// The lesson's id, texts, exercises and the states its tests open.
const ABOUT: About = About {
    id: "shading",
    catalog: || crate::bundled_catalog!("shading.toml"),
    exercises: exercises::SPECS,
    notable_states: include_str!("notable_states.txt"),
};
