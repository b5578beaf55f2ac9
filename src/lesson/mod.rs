//! The lesson interface and the one list of lessons.
//!
//! A lesson owns its state (serialisable to the link), its pure math, its controls and its
//! text; it describes what to draw as data ([`Scene`], [`View`]) and never touches wgpu.
//! The list of lessons is [`crate::lessons::registry`].

pub mod params;

use glam::Vec3;

use crate::i18n::{Catalog, Language, Text};
use crate::lesson::params::{Chain, OrbitParams};
use crate::report::Report;
use crate::scene::{OrbitCamera, Scene, View};
use crate::url_state::Warning;

/// One lesson of the course.
pub trait Lesson {
    /// Stable id used in links (`#<id>?...`) and on the command line.
    fn id(&self) -> &'static str;

    /// The lesson's texts (`lessons/<id>.toml`): at least `title`, `summary` and `body`.
    fn catalog(&self) -> &'static Catalog;

    /// The lesson's texts in one language.
    fn text(&self, lang: Language) -> Text {
        Text {
            catalog: self.catalog(),
            lang,
        }
    }

    /// Title in a language.
    fn title(&self, lang: Language) -> String {
        self.catalog().get(lang, "title").to_owned()
    }

    /// Resets to the defaults, then applies a link's query. Unusable values are reported and
    /// keep their defaults; the rest still applies.
    fn load_state(&mut self, query: &str) -> Vec<Warning>;

    /// The full state as a normalized link query (every key, fixed order).
    fn state_query(&self) -> String;

    /// Link queries of states worth checking — every degenerate input and preset. Tests open
    /// each: all texts exist in both languages, nothing is non-finite, the link reads back.
    fn notable_states(&self) -> &'static [&'static str] {
        &[]
    }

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

    /// The orbit camera of `view` with its limits, where the student may turn that view.
    fn orbit_mut(&mut self, _view: &str) -> Option<(OrbitParams, &mut OrbitCamera)> {
        None
    }

    /// An orbit view was turned or zoomed: kept within its limits (see [`Lesson::orbit_mut`]).
    fn set_orbit(&mut self, view: &str, camera: OrbitCamera) {
        if let Some((params, slot)) = self.orbit_mut(view) {
            *slot = params.settle(camera);
        }
    }

    /// Time passed (seconds); returns whether the lesson is animating (then the app keeps
    /// repainting; otherwise nothing repaints while nothing moves).
    fn tick(&mut self, _dt: f32) -> bool {
        false
    }

    /// The step of the chain `chain` with its description, where the lesson has that chain.
    fn chain_mut(&mut self, _chain: &str) -> Option<(Chain, &mut usize)> {
        None
    }

    /// A chain was stepped (0 = nothing applied): kept within the chain (see
    /// [`Lesson::chain_mut`]).
    fn set_step(&mut self, chain: &str, step: usize) {
        if let Some((params, slot)) = self.chain_mut(chain) {
            *slot = params.settle(step);
        }
    }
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
