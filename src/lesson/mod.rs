//! The lesson interface and the one list of lessons.
//!
//! A lesson owns its state (its parameters, listed once: [`State`]), its pure math, its
//! controls and its text; it describes what to draw as data ([`Scene`], [`View`]) and never
//! touches wgpu. The interface is five small traits, one per file of a lesson's folder:
//! [`Lesson`] (`mod.rs`), [`State`] (`state.rs`), [`Explain`] (`report.rs`), [`Picture`]
//! (`scene.rs`) and [`Controls`] (`ui.rs`). The list of lessons is
//! [`crate::lessons::registry`].

pub mod fields;
pub mod params;

/// The five traits of a lesson, for code that uses every side of one (`use
/// crate::lesson::prelude::*`).
pub mod prelude {
    pub use super::{Controls, Explain, Lesson, Picture, State};
}

use glam::Vec3;

pub use self::fields::State;
use crate::i18n::{Catalog, Language, Text};
use crate::report::Report;
use crate::scene::{Scene, View};
use crate::url_state::Warning;

/// One lesson of the course.
pub trait Lesson: State + Explain + Picture + Controls {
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

    /// Link queries of states worth checking — every degenerate input and preset. Tests open
    /// each: all texts exist in both languages, nothing is non-finite, the link reads back.
    fn notable_states(&self) -> &'static [&'static str] {
        &[]
    }

    /// The lesson's exercises (see [`crate::exercise`]).
    fn exercises(&self) -> &'static [crate::exercise::Spec] {
        &[]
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

/// Looks a lesson up by id.
pub fn find(lessons: &[Box<dyn Lesson>], id: &str) -> Option<usize> {
    lessons.iter().position(|l| l.id() == id)
}

/// The link key of the interface language, which every lesson's link may carry (`lang=en`).
pub const LANGUAGE_KEY: &str = "lang";

/// The link keys of an exercise (`ex=<id>&seed=<n>`), which the shell reads.
pub const EXERCISE_KEY: &str = "ex";
pub const EXERCISE_SEED_KEY: &str = "seed";

/// The link keys of presenter mode (`present=1&view=<view id>`), which the shell reads.
pub const PRESENT_KEY: &str = "present";
pub const PRESENT_VIEW_KEY: &str = "view";

/// The link keys of embed mode (`embed=1`, `panel=1`, `host=<origin>`; `view` as above).
pub const EMBED_KEY: &str = "embed";
pub const EMBED_PANEL_KEY: &str = "panel";
pub const EMBED_HOST_KEY: &str = "host";

/// What a link asks of embed mode (the app inside a course page's iframe).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Embedding {
    /// The one view shown.
    pub view: Option<String>,
    /// A compact panel (controls and the chain) under the view.
    pub panel: bool,
    /// The origin of the host page allowed to talk to the app (`https://course.example`);
    /// the app's own origin when none is named.
    pub host: Option<String>,
}

/// Whether `text` is an origin: `http://` or `https://`, a host, maybe a port, no path.
pub fn is_origin(text: &str) -> bool {
    let rest = text
        .strip_prefix("https://")
        .or_else(|| text.strip_prefix("http://"));
    rest.is_some_and(|r| {
        !r.is_empty()
            && r.len() <= 253
            && r.chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | ':' | '[' | ']'))
    })
}

fn flag(value: Option<&str>, key: &str, warnings: &mut Vec<Warning>) -> bool {
    match value {
        Some("1" | "true" | "yes") => true,
        None | Some("0" | "false" | "no" | "") => false,
        Some(other) => {
            warnings.push(Warning::Malformed {
                key: key.to_owned(),
                value: other.to_owned(),
                expected: crate::url_state::Expected::OneOf(vec!["1", "0"]),
            });
            false
        }
    }
}

/// What a link asks of presenter mode.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Presenting {
    /// The view shown large (checked against the lesson's views by the shell).
    pub view: Option<String>,
}

/// What a link opens.
pub struct Opened {
    /// Presenter mode, when the link asks for it.
    pub presenting: Option<Presenting>,
    /// Embed mode, when the link asks for it.
    pub embedding: Option<Embedding>,
    /// The exercise the link asks for, with its seed.
    pub exercise: Option<(crate::exercise::Spec, u32)>,
    /// The lesson's index in the list.
    pub index: usize,
    /// The language the link asks for, if it names one.
    pub language: Option<Language>,
    /// What could not be used, in plain language.
    pub warnings: Vec<Warning>,
}

/// Opens a link (`#<id>?<state>`): picks the lesson (the first one when the id is unknown or
/// missing) and loads its state. Returns the lesson's index and what could not be used.
pub fn open_link(lessons: &mut [Box<dyn Lesson>], hash: &str) -> (usize, Vec<Warning>) {
    let opened = open_link_with_language(lessons, hash);
    (opened.index, opened.warnings)
}

/// [`open_link`], also reading the interface language (`lang=pt|en`), which is the shell's
/// and not the lesson's.
pub fn open_link_with_language(lessons: &mut [Box<dyn Lesson>], hash: &str) -> Opened {
    let mut link = crate::url_state::Link::parse(hash);
    let (language, query, language_warning) = take_language(&link.query);
    let (exercise, query) = take_exercise(&query);
    let (present, query) = take_key(&query, PRESENT_KEY);
    let (present_view, query) = take_key(&query, PRESENT_VIEW_KEY);
    let (embed, query) = take_key(&query, EMBED_KEY);
    let (panel, query) = take_key(&query, EMBED_PANEL_KEY);
    let (host, query) = take_key(&query, EMBED_HOST_KEY);
    link.query = query;
    let mut warnings: Vec<Warning> = language_warning.into_iter().collect();
    let embedding = flag(embed.as_deref(), EMBED_KEY, &mut warnings).then(|| {
        let host = host.filter(|h| {
            let ok = is_origin(h);
            if !ok {
                warnings.push(Warning::Malformed {
                    key: EMBED_HOST_KEY.to_owned(),
                    value: h.clone(),
                    expected: crate::url_state::Expected::OneOf(vec!["https://…"]),
                });
            }
            ok
        });
        Embedding {
            view: present_view.clone(),
            panel: flag(panel.as_deref(), EMBED_PANEL_KEY, &mut warnings),
            host,
        }
    });
    let presenting = flag(present.as_deref(), PRESENT_KEY, &mut warnings)
        .then_some(Presenting { view: present_view });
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
    let exercise = exercise.and_then(|(id, seed)| {
        let specs = lessons.get(index).map_or(&[][..], |l| l.exercises());
        let Some(spec) = crate::exercise::find(specs, &id) else {
            warnings.push(Warning::Malformed {
                key: EXERCISE_KEY.to_owned(),
                value: id,
                expected: crate::url_state::Expected::OneOf(specs.iter().map(|s| s.id).collect()),
            });
            return None;
        };
        let seed = match seed {
            None => 1,
            Some(text) => match text.trim().parse::<u32>() {
                Ok(seed) if crate::exercise::SEEDS.contains(&seed) => seed,
                _ => {
                    warnings.push(Warning::OutOfRange {
                        key: EXERCISE_SEED_KEY.to_owned(),
                        value: text,
                        min: *crate::exercise::SEEDS.start() as f32,
                        max: *crate::exercise::SEEDS.end() as f32,
                    });
                    1
                }
            },
        };
        Some((spec, seed))
    });
    Opened {
        presenting,
        embedding,
        exercise,
        index,
        language,
        warnings,
    }
}

/// Takes `ex=<id>` and, beside it, `seed=<n>` out of a link's query (without `ex`, `seed`
/// stays: it is then a lesson's own key, as the particles' seed is).
fn take_exercise(query: &str) -> (Option<(String, Option<String>)>, String) {
    let pairs: Vec<(String, String, &str)> = query
        .split('&')
        .filter(|p| !p.is_empty())
        .map(|pair| {
            let (key, value) = pair.split_once('=').unwrap_or((pair, ""));
            (
                crate::url_state::percent_decode(key).trim().to_owned(),
                crate::url_state::percent_decode(value).trim().to_owned(),
                pair,
            )
        })
        .collect();
    let Some(ex_at) = pairs.iter().position(|(k, _, _)| k == EXERCISE_KEY) else {
        return (None, query.to_owned());
    };
    let id = pairs[ex_at].1.clone();
    // The exercise's `seed` follows `ex` (a lesson's own `seed` may come before it).
    let seed_at = pairs
        .iter()
        .enumerate()
        .skip(ex_at)
        .find(|(_, (k, _, _))| k == EXERCISE_SEED_KEY)
        .map(|(i, _)| i);
    let seed = seed_at.map(|i| pairs[i].1.clone());
    let rest: Vec<&str> = pairs
        .iter()
        .enumerate()
        .filter(|(i, (k, _, _))| k != EXERCISE_KEY && Some(*i) != seed_at)
        .map(|(_, (_, _, pair))| *pair)
        .collect();
    (Some((id, seed)), rest.join("&"))
}

/// Takes `key=…` out of a link's query: its (decoded, trimmed) value, and the query without
/// it. A key given twice keeps its last value.
fn take_key(query: &str, key: &str) -> (Option<String>, String) {
    let mut value = None;
    let rest: Vec<&str> = query
        .split('&')
        .filter(|pair| {
            let (k, v) = pair.split_once('=').unwrap_or((pair, ""));
            if crate::url_state::percent_decode(k).trim() != key {
                return !pair.is_empty();
            }
            value = Some(crate::url_state::percent_decode(v).trim().to_owned());
            false
        })
        .collect();
    (value, rest.join("&"))
}

/// `link` with presenter mode's keys at the end (`present=1`, and the view shown large).
pub fn link_presenting(link: &str, view: Option<&str>) -> String {
    let separator = if link.contains('?') { "&" } else { "?" };
    match view {
        Some(view) => format!("{link}{separator}{PRESENT_KEY}=1&{PRESENT_VIEW_KEY}={view}"),
        None => format!("{link}{separator}{PRESENT_KEY}=1"),
    }
}

/// `link` with embed mode's keys at the end.
pub fn link_embedded(link: &str, embedding: &Embedding) -> String {
    let mut keys = vec![format!("{EMBED_KEY}=1")];
    if let Some(view) = &embedding.view {
        keys.push(format!("{PRESENT_VIEW_KEY}={view}"));
    }
    if embedding.panel {
        keys.push(format!("{EMBED_PANEL_KEY}=1"));
    }
    if let Some(host) = &embedding.host {
        keys.push(format!("{EMBED_HOST_KEY}={host}"));
    }
    let separator = if link.contains('?') { "&" } else { "?" };
    format!("{link}{separator}{}", keys.join("&"))
}

/// Takes `lang=…` out of a link's query: the language (a code that is not one is a
/// warning), and the query without it.
fn take_language(query: &str) -> (Option<Language>, String, Option<Warning>) {
    let mut language = None;
    let mut warning = None;
    let rest: Vec<&str> = query
        .split('&')
        .filter(|pair| {
            let (key, value) = pair.split_once('=').unwrap_or((pair, ""));
            if crate::url_state::percent_decode(key).trim() != LANGUAGE_KEY {
                return true;
            }
            let value = crate::url_state::percent_decode(value).trim().to_owned();
            match Language::from_code(&value) {
                Some(lang) => language = Some(lang),
                None => {
                    warning = Some(Warning::Malformed {
                        key: LANGUAGE_KEY.to_owned(),
                        value,
                        expected: crate::url_state::Expected::OneOf(
                            Language::ALL.iter().map(|l| l.code()).collect(),
                        ),
                    });
                }
            }
            false
        })
        .collect();
    (language, rest.join("&"), warning)
}

/// The link of a lesson's state in a language: [`link_of`], with `lang=en` at the end when
/// the language is not the default one.
pub fn link_in(lesson: &mut dyn Lesson, lang: Language) -> String {
    let link = link_of(lesson);
    if lang == Language::default() {
        link
    } else {
        let separator = if link.contains('?') { "&" } else { "?" };
        format!("{link}{separator}{LANGUAGE_KEY}={}", lang.code())
    }
}

/// [`link_in`] with an open exercise's `ex=<id>&seed=<n>` at the end.
pub fn link_with_exercise(
    lesson: &mut dyn Lesson,
    lang: Language,
    exercise: Option<(&str, u32)>,
) -> String {
    let link = link_in(lesson, lang);
    match exercise {
        None => link,
        Some((id, seed)) => {
            let separator = if link.contains('?') { "&" } else { "?" };
            format!("{link}{separator}{EXERCISE_KEY}={id}&{EXERCISE_SEED_KEY}={seed}")
        }
    }
}

/// The link of a lesson's current state.
pub fn link_of(lesson: &mut dyn Lesson) -> String {
    crate::url_state::Link {
        lesson: lesson.id().to_owned(),
        query: lesson.state_query(),
    }
    .to_hash()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_exercise_link_takes_its_own_seed_and_leaves_the_lesson_s() {
        let (exercise, rest) = take_exercise("n=5&seed=7&ex=enter_a&seed=3&dt=0.1");
        assert_eq!(exercise, Some(("enter_a".to_owned(), Some("3".to_owned()))));
        assert_eq!(rest, "n=5&seed=7&dt=0.1");
        let (none, rest) = take_exercise("n=5&seed=7");
        assert_eq!(none, None);
        assert_eq!(rest, "n=5&seed=7");
        let mut lessons = crate::lessons::registry();
        let opened = open_link_with_language(&mut lessons, "#shadow?n=4&ex=no_such_thing&seed=2");
        assert!(opened.exercise.is_none());
        assert!(matches!(
            opened.warnings.as_slice(),
            [Warning::Malformed { key, value, .. }] if key == "ex" && value == "no_such_thing"
        ));
        for lesson in &lessons {
            for spec in lesson.exercises() {
                let link = format!("#{}?ex={}&seed=999999999", lesson.id(), spec.id);
                let opened = open_link_with_language(&mut crate::lessons::registry(), &link);
                let Some((found, seed)) = opened.exercise else {
                    panic!("{link} opens no exercise");
                };
                assert_eq!((found.id, seed), (spec.id, 1), "{link}");
                assert!(matches!(
                    opened.warnings.as_slice(),
                    [Warning::OutOfRange { key, .. }] if key == "seed"
                ));
            }
        }
    }

    #[test]
    fn presenter_mode_travels_in_the_link_and_a_bad_value_is_reported() {
        let mut lessons = crate::lessons::registry();
        let opened =
            open_link_with_language(&mut lessons, "#shadow?present=1&view=side&light=1,4,1");
        assert_eq!(
            opened.presenting,
            Some(Presenting {
                view: Some("side".to_owned())
            })
        );
        assert!(opened.warnings.is_empty(), "{:?}", opened.warnings);
        let opened = open_link_with_language(&mut lessons, "#shadow?present=maybe");
        assert_eq!(opened.presenting, None);
        assert_eq!(opened.warnings.len(), 1);
        assert_eq!(
            link_presenting("#shadow?light=1,4,1", Some("world")),
            "#shadow?light=1,4,1&present=1&view=world"
        );
        assert_eq!(link_presenting("#shadow", None), "#shadow?present=1");
    }

    #[test]
    fn embed_mode_travels_in_the_link_and_a_bad_host_is_reported() {
        let mut lessons = crate::lessons::registry();
        let opened = open_link_with_language(
            &mut lessons,
            "#shadow?embed=1&view=world&panel=1&host=https://course.example:8443&light=1,4,1",
        );
        let embedding = opened.embedding.expect("embedded");
        assert_eq!(embedding.view.as_deref(), Some("world"));
        assert!(embedding.panel);
        assert_eq!(
            embedding.host.as_deref(),
            Some("https://course.example:8443")
        );
        assert!(opened.warnings.is_empty(), "{:?}", opened.warnings);
        assert_eq!(
            link_embedded("#shadow?light=1,4,1", &embedding),
            "#shadow?light=1,4,1&embed=1&view=world&panel=1&host=https://course.example:8443"
        );
        let opened =
            open_link_with_language(&mut lessons, "#shadow?embed=1&host=javascript:alert(1)");
        assert_eq!(opened.embedding.and_then(|e| e.host), None);
        assert_eq!(opened.warnings.len(), 1);
        assert!(!is_origin("https://a.example/path"));
        assert!(is_origin("http://127.0.0.1:8080"));
    }

    #[test]
    fn the_language_travels_in_the_link_and_a_bad_one_is_reported() {
        let mut lessons = crate::lessons::registry();
        let opened = open_link_with_language(&mut lessons, "#shadow?n=4&lang=en");
        assert_eq!(opened.language, Some(Language::En));
        assert!(opened.warnings.is_empty(), "{:?}", opened.warnings);
        let shadow = &mut lessons[opened.index];
        let link = link_in(shadow.as_mut(), Language::En);
        assert!(
            link.starts_with("#shadow?") && link.ends_with("&lang=en"),
            "{link}"
        );
        assert!(!link_in(shadow.as_mut(), Language::Pt).contains("lang="));
        let reopened = open_link_with_language(&mut lessons, &link);
        assert_eq!(reopened.language, Some(Language::En));
        assert!(reopened.warnings.is_empty());
        let bad = open_link_with_language(&mut lessons, "#shadow?lang=fr");
        assert_eq!(bad.language, None);
        assert!(matches!(
            bad.warnings.as_slice(),
            [Warning::Malformed { key, .. }] if key == "lang"
        ));
    }
}
