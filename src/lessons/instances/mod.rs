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

use glam::Vec3;

pub use self::car::CarPart;
use self::math::Instance;
use self::state::{default_rows, ANGLE, CAMERA, OFFSET, RADIUS, SPEED, START};
pub use self::state::{Model, Part};
use crate::i18n::{Catalog, Language};
use crate::lesson::params::OrbitParams;
use crate::lesson::Lesson;
use crate::report::Report;
use crate::scene::{OrbitCamera, Scene, View};
use crate::url_state::Warning;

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
            wheel_angle_deg: ANGLE.default,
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

    fn load_state(&mut self, query: &str) -> Vec<Warning> {
        self.read_link(query)
    }

    fn state_query(&self) -> String {
        self.write_link()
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

    fn report(&self, lang: Language) -> Report {
        self.build_report(self.text(lang))
    }

    fn scene(&self, lang: Language) -> Scene {
        self.build_scene(self.text(lang))
    }

    fn views(&self, lang: Language) -> Vec<View> {
        self.build_views(self.text(lang))
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        self.controls(ui, lang);
    }

    fn drag_handle(&mut self, handle: u32, point_in_world: Vec3) {
        self.drag(handle, point_in_world);
    }

    fn pick_handle(&mut self, handle: u32) {
        self.pick(handle);
    }

    fn orbit_mut(&mut self, view: &str) -> Option<(OrbitParams, &mut OrbitCamera)> {
        (view == "world").then_some((CAMERA, &mut self.camera))
    }

    fn tick(&mut self, dt: f32) -> bool {
        self.roll(dt)
    }

    fn exercises(&self) -> &'static [crate::exercise::Spec] {
        exercises::SPECS
    }
}
