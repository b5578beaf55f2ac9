//! The lesson interface and the one list of lessons.
//!
//! A lesson owns its state (serialisable to the link), its pure math, its controls and its
//! text; it describes what to draw as data ([`Scene`], [`View`]) and never touches wgpu.
//! Adding a lesson = one module under `src/lessons/` + one line in [`registry`].

pub mod params;

use glam::Vec3;

use crate::i18n::{Catalog, Language};
use crate::report::Report;
use crate::scene::{OrbitCamera, Scene, View};
use crate::url_state::Warning;

/// One lesson of the course.
pub trait Lesson {
    /// Stable id used in links (`#<id>?...`) and on the command line.
    fn id(&self) -> &'static str;

    /// The lesson's texts (`lessons/<id>.toml`): at least `title`, `summary` and `body`.
    fn catalog(&self) -> &'static Catalog;

    /// Title in a language.
    fn title(&self, lang: Language) -> String {
        self.catalog().get(lang, "title").to_owned()
    }

    /// Resets to the defaults, then applies a link's query. Unusable values are reported and
    /// keep their defaults; the rest still applies.
    fn load_state(&mut self, query: &str) -> Vec<Warning>;

    /// The full state as a normalized link query (every key, fixed order).
    fn state_query(&self) -> String;

    /// Matrices, chains, the tracked vertex, facts and notices for the current state.
    fn report(&self, lang: Language) -> Report;

    /// What to draw.
    fn scene(&self, lang: Language) -> Scene;

    /// Where to look from: the first view is the main one (exported, rendered by default).
    fn views(&self, lang: Language) -> Vec<View>;

    /// The parameter controls (sliders, toggles).
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language);

    /// A handle (see [`crate::scene::Handle`]) was dragged to a new world position.
    fn drag_handle(&mut self, _handle: u32, _point_in_world: Vec3) {}

    /// A handle was clicked (e.g. to follow that vertex through the chain).
    fn pick_handle(&mut self, _handle: u32) {}

    /// A view was clicked away from any handle: the world-space ray under the pointer
    /// (e.g. to pick a point on a surface).
    fn click(&mut self, _view: &str, _ray_origin: Vec3, _ray_direction: Vec3) {}

    /// An orbit view was turned or zoomed.
    fn set_orbit(&mut self, _view: &str, _camera: OrbitCamera) {}

    /// Time passed (seconds); returns whether the lesson is animating (then the app keeps
    /// repainting; otherwise nothing repaints while nothing moves).
    fn tick(&mut self, _dt: f32) -> bool {
        false
    }

    /// A chain was stepped (0 = nothing applied).
    fn set_step(&mut self, _chain: &str, _step: usize) {}
}

/// Every lesson, in course order. Each call gives fresh lessons in their default state.
pub fn registry() -> Vec<Box<dyn Lesson>> {
    vec![
        Box::new(crate::lessons::perspective::Perspective::default()),
        Box::new(crate::lessons::shadow::ShadowLesson::default()),
        Box::new(crate::lessons::ortho::Ortho::default()),
        Box::new(crate::lessons::oblique::Oblique::default()),
        Box::new(crate::lessons::instances::Instances::default()),
        Box::new(crate::lessons::robot::Robot::default()),
        Box::new(crate::lessons::shading::Shading7::default()),
    ]
}

/// Looks a lesson up by id.
pub fn find(lessons: &[Box<dyn Lesson>], id: &str) -> Option<usize> {
    lessons.iter().position(|l| l.id() == id)
}

/// Opens a link (`#<id>?<state>`): picks the lesson (the first one when the id is unknown or
/// missing) and loads its state. Returns the lesson's index and what could not be used.
pub fn open_link(lessons: &mut [Box<dyn Lesson>], hash: &str) -> (usize, Vec<Warning>) {
    let link = crate::url_state::Link::parse(hash);
    let mut warnings = Vec::new();
    let index = if link.lesson.is_empty() {
        0
    } else {
        find(lessons, &link.lesson).unwrap_or_else(|| {
            warnings.push(Warning::UnknownLesson(link.lesson.clone()));
            0
        })
    };
    if let Some(lesson) = lessons.get_mut(index) {
        warnings.extend(lesson.load_state(&link.query));
    }
    (index, warnings)
}

/// The link of a lesson's current state.
pub fn link_of(lesson: &dyn Lesson) -> String {
    crate::url_state::Link {
        lesson: lesson.id().to_owned(),
        query: lesson.state_query(),
    }
    .to_hash()
}

/// The three matrices of a view's camera, as uploaded: `Z · clip_from_eye · eye_from_world`.
pub fn camera_entries(view: &View, aspect: f32, lang: Language) -> Vec<crate::report::MatrixEntry> {
    use crate::i18n::tr;
    use crate::report::MatrixEntry;
    let prefix = view.id;
    vec![
        MatrixEntry::new(
            format!("{prefix}.Z"),
            tr(lang, "matrix_depth_remap"),
            "Z",
            Ok(crate::math::wgpu_from_gl_clip()),
        )
        .with_cells([
            ["1", "0", "0", "0"],
            ["0", "1", "0", "0"],
            ["0", "0", "½", "½"],
            ["0", "0", "0", "1"],
        ]),
        MatrixEntry::new(
            format!("{prefix}.P"),
            tr(lang, "matrix_clip_from_eye"),
            match view.camera {
                crate::scene::Camera::Orbit(_) => "P = perspective(fov, aspect, n, f)",
                crate::scene::Camera::Ortho { .. } => "P = ortho(l, r, b, t, n, f)",
                crate::scene::Camera::Projection { .. } => tr(lang, "symbolic_lesson_projection"),
            },
            Ok(view.camera.clip_from_eye(aspect)),
        ),
        MatrixEntry::new(
            format!("{prefix}.V"),
            tr(lang, "matrix_eye_from_world"),
            "V = lookAt(eye, target, up)",
            Ok(view.camera.eye_from_world()),
        ),
    ]
}
