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
use crate::i18n::Catalog;
use crate::lesson::Lesson;
use crate::scene::OrbitCamera;

fn catalog() -> &'static Catalog {
    crate::bundled_catalog!("instances.toml")
}

/// The lesson and its state.
pub struct Instances {
    part: Part,
    rows: Vec<Instance>,
    selected: usize,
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
    fn id(&self) -> &'static str {
        "instances"
    }

    fn catalog(&self) -> &'static Catalog {
        catalog()
    }

    fn notable_states(&self) -> &'static [&'static str] {
        &[
            "i1=none",
            "sel=7",
            "i1=sphere,1,1,1,0,0,0,0,1,0&i2=cone,0.5,2,0.5,90,0,45,2,1,0&sel=2",
            "part=car",
            "part=car&model=flat",
            "part=car&model=flat&dx=1.5",
            "part=car&play=1&speed=-720&r=1",
            "part=car&angle=36000&r=0.2",
        ]
    }

    fn exercises(&self) -> &'static [crate::exercise::Spec] {
        exercises::SPECS
    }
}
