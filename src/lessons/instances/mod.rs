//! Lesson 5 — instances and the symbol–instance table, and the car (docs/lessons.md §5),
//! id `instances`.
//!
//! One symbol drawn many times, each instance placed by its row's M = T·R·S; and a car whose
//! wheels roll without slipping (distance = r·θ), described as a tree or as a flat list of
//! draw calls. The files: `state.rs` (parameters, link keys — listed in README.md —, the
//! rows in the link, settle, the handles), `car.rs` (the car's tree, its parts' matrices,
//! rolling and dragging it), `report.rs` (the matrices, facts and notices of either half),
//! `scene.rs` (what the views draw), `ui.rs` (the table's rows and the car's controls),
//! `math.rs` (pure formulas).

mod car;
mod code;
mod exercises;
pub mod math;
mod report;
mod scene;
mod state;
mod ui;

pub use self::car::CarPart;
use self::math::Instance;
use self::state::{default_rows, ANGLE, CAMERA, OFFSET, RADIUS, SPEED, START};
pub use self::state::{Model, Part};
use crate::lesson::{About, Lesson};
use crate::scene::OrbitCamera;

/// The lesson and its state.
pub struct Instances {
    part: Part,
    rows: Vec<Instance>,
    selected: usize,
    /// The normal probe on the selected row (see `math::normal_probe`).
    normals: bool,
    wheel_angle_deg: f32,
    speed_deg_s: f32,
    playing: bool,
    wheel_radius: f32,
    model: Model,
    start_x: f32,
    chassis_offset: f32,
    camera: OrbitCamera,
}

impl Default for Instances {
    fn default() -> Self {
        Self {
            part: Part::Table,
            rows: default_rows(),
            selected: 0,
            normals: false,
            wheel_angle_deg: ANGLE.0.default,
            speed_deg_s: SPEED.default,
            playing: false,
            wheel_radius: RADIUS.default,
            model: Model::Tree,
            start_x: START.default,
            chassis_offset: OFFSET.default,
            camera: CAMERA.default_camera(),
        }
    }
}

impl Lesson for Instances {
    fn about(&self) -> &'static About {
        &ABOUT
    }
}

/// The lesson's id, texts, exercises and the states its tests open.
const ABOUT: About = About {
    id: "instances",
    catalog: || crate::bundled_catalog!("instances.toml"),
    exercises: exercises::SPECS,
    notable_states: include_str!("notable_states.txt"),
};
