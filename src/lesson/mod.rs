//! The lesson interface and the one list of lessons.
//!
//! A lesson owns its state (its parameters, listed once: [`State`]), its pure math, its
//! controls and its text; it describes what to draw as data ([`Scene`], [`View`]) and never
//! touches wgpu. The interface is six small traits, one per file of a lesson's folder:
//! [`Lesson`] (`mod.rs`), [`State`] (`state.rs`), [`Explain`] (`report.rs`), [`Picture`]
//! (`scene.rs`), [`Controls`] (`ui.rs`) and [`Code`] (`code.rs`). The list of lessons is
//! [`crate::lessons::registry`].

pub mod fields;
pub mod params;

/// The six traits of a lesson, for code that uses every side of one (`use
/// crate::lesson::prelude::*`).
pub mod prelude {
    pub use super::{Code, Controls, Explain, Lesson, Picture, State};
}

use glam::Vec3;

pub use self::fields::State;
use crate::i18n::{Catalog, Language, Text};
use crate::report::Report;
use crate::scene::{Scene, View};

/// What a lesson is, whatever its state: one constant in each lesson's `mod.rs`.
pub struct About {
    /// Stable id used in links (`#<id>?...`) and on the command line.
    pub id: &'static str,
    /// The lesson's texts (`lessons/<id>.toml`): at least `title`, `summary` and `body`.
    pub catalog: fn() -> &'static Catalog,
    /// The lesson's exercises (see [`crate::exercise`]).
    pub exercises: &'static [crate::exercise::Spec],
    /// Link queries of states worth checking — every degenerate input and preset — one a
    /// line (`#` starts a comment), from the lesson's `notable_states.txt`. Tests open each:
    /// all texts exist in both languages, nothing is non-finite, the link reads back.
    pub notable_states: &'static str,
}

/// One lesson of the course.
pub trait Lesson: State + Explain + Picture + Controls + Code {
    /// What the lesson is: id, texts, exercises, notable states.
    fn about(&self) -> &'static About;

    /// [`About::id`].
    fn id(&self) -> &'static str {
        self.about().id
    }

    /// [`About::catalog`].
    fn catalog(&self) -> &'static Catalog {
        (self.about().catalog)()
    }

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

    /// The queries of [`About::notable_states`], comments and blank lines left out.
    fn notable_states(&self) -> Vec<&'static str> {
        self.about()
            .notable_states
            .lines()
            .map(str::trim)
            .filter(|line| !line.is_empty() && !line.starts_with('#'))
            .collect()
    }

    /// [`About::exercises`].
    fn exercises(&self) -> &'static [crate::exercise::Spec] {
        self.about().exercises
    }
}

/// What a lesson shows beside its views (`report.rs`).
pub trait Explain {
    /// Matrices, chains, the tracked vertex, facts and notices for the current state.
    fn report(&self, lang: Language) -> Report;
}

/// What a lesson draws (`scene.rs`).
pub trait Picture {
    /// What to draw.
    fn scene(&self, lang: Language) -> Scene;

    /// Where to look from: the first view is the main one (exported, rendered by default).
    fn views(&self, lang: Language) -> Vec<View>;
}

/// The code that draws the lesson's current state (`code.rs`): the lecture's OpenGL 1.x
/// calls and the WebGL2 + GLSL of the world view, every number the lesson's own (see
/// [`crate::code`]).
pub trait Code {
    /// The listing of `flavor`, its comments in `lang`; `aspect` is the world view's width
    /// over its height (the camera's projection depends on it).
    fn code(
        &self,
        flavor: crate::code::Flavor,
        lang: Language,
        aspect: f32,
    ) -> crate::code::Listing;
}

/// How the student changes a lesson besides its links (`ui.rs`): controls, presets,
/// handles in the views, the lesson's own animation.
pub trait Controls {
    /// The parameter controls (sliders, toggles).
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language);

    /// The names of the lesson's presets, in order (the digit keys pick them in presenter
    /// mode).
    fn presets(&self, _lang: Language) -> Vec<String> {
        Vec::new()
    }

    /// Applies preset `index` of [`Controls::presets`], as its button does (an index out of
    /// range does nothing).
    fn apply_preset(&mut self, _index: usize) {}

    /// Starts or stops the lesson's own animation (the particles' run); `false` when it has
    /// none (the shell then plays the chain).
    fn toggle_play(&mut self) -> bool {
        false
    }

    /// Whether [`Controls::toggle_play`] has an animation to start (what the space key does
    /// in a lesson without a chain).
    fn has_own_animation(&self) -> bool {
        false
    }

    /// A handle (see [`crate::scene::Handle`]) was dragged to a new world position.
    fn drag_handle(&mut self, _handle: u32, _point_in_world: Vec3) {}

    /// A handle was clicked (e.g. to follow that vertex through the chain).
    fn pick_handle(&mut self, _handle: u32) {}

    /// A view was clicked away from any handle: the world-space ray under the pointer
    /// (e.g. to pick a point on a surface).
    fn click(&mut self, _view: &str, _ray_origin: Vec3, _ray_direction: Vec3) {}

    /// Time passed (seconds); returns whether the lesson is animating (then the app keeps
    /// repainting; otherwise nothing repaints while nothing moves).
    fn tick(&mut self, _dt: f32) -> bool {
        false
    }
}
