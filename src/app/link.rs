//! The app's link, `#<lesson>?<lesson keys>&<shell keys>`: one type that reads and writes it.
//!
//! A link is a public interface (teachers type them into slides), so reading never fails:
//! what cannot be used becomes a [`Warning`] and the rest still applies. The lesson's own
//! keys stay as they are written (the lesson reads them, `State::load_state`); the shell's
//! keys ([`SHELL_KEYS`]) are taken out here and nowhere else.
//!
//! **An exercise link's lesson keys.** `ex=<id>&seed=<n>` opens an exercise. When the link
//! also holds lesson keys, they are the student's state (the app writes the whole state
//! beside the exercise), and they win: a student who moved things and reloads finds them as
//! they were. A link with no lesson keys opens the exercise's own scene.

use crate::exercise::SEEDS;
use crate::i18n::Language;
use crate::lesson::Lesson;
use crate::url_state::{pairs, percent_decode, Expected, Warning};

/// `lang=pt|en`: the interface language.
pub const LANGUAGE_KEY: &str = "lang";
/// `ex=<exercise id>`: an exercise of the lesson.
pub const EXERCISE_KEY: &str = "ex";
/// `seed=<n>` after `ex`: the exercise's numbers (before `ex`, or without one, a `seed` is
/// the lesson's own — the particles' emitter has one).
pub const EXERCISE_SEED_KEY: &str = "seed";
/// `present=1`: presenter mode.
pub const PRESENT_KEY: &str = "present";
/// `view=<view id>`: the view shown large (presenter mode) or alone (embed mode).
pub const VIEW_KEY: &str = "view";
/// `embed=1`, with `panel=1` and `host=<origin>`: embed mode.
pub const EMBED_KEY: &str = "embed";
pub const EMBED_PANEL_KEY: &str = "panel";
pub const EMBED_HOST_KEY: &str = "host";
/// `code=gl|webgl2`: the Code panel open on that flavour.
pub const CODE_KEY: &str = "code";

/// Every key the shell reads. No lesson uses one, with one exception that the position
/// decides: the particles' own `seed` (an exercise's `seed` comes after `ex`).
pub const SHELL_KEYS: [&str; 9] = [
    LANGUAGE_KEY,
    CODE_KEY,
    EXERCISE_KEY,
    EXERCISE_SEED_KEY,
    PRESENT_KEY,
    VIEW_KEY,
    EMBED_KEY,
    EMBED_PANEL_KEY,
    EMBED_HOST_KEY,
];

/// Keys kept for the shell's coming features (tours, a learning platform, the graphics
/// backend): no lesson may take them either.
pub const RESERVED_KEYS: [&str; 4] = ["tour", "stop", "lms", "backend"];

/// An exercise a link opens.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExerciseLink {
    pub id: String,
    pub seed: u32,
}

/// What a link asks of presenter mode.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Presenting {
    /// The view shown large (checked against the lesson's views by the shell).
    pub view: Option<String>,
}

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

/// A whole link: the lesson, its state, and the shell's keys.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct AppLink {
    /// The lesson's id (empty: the first lesson).
    pub lesson: String,
    /// The lesson's own keys, as the link writes them (`d=-2&p=1,0.5,-4`).
    pub state: String,
    /// The interface language, when the link names one.
    pub language: Option<Language>,
    pub exercise: Option<ExerciseLink>,
    pub presenting: Option<Presenting>,
    pub embedding: Option<Embedding>,
    /// The Code panel's flavour, when it is open.
    pub code: Option<crate::code::Flavor>,
}

/// What a link opened in the list of lessons.
pub struct Opened {
    /// The lesson's index in the list.
    pub index: usize,
    /// The exercise the link names, found among the lesson's.
    pub exercise: Option<(crate::exercise::Spec, u32)>,
    /// What could not be used, in plain language.
    pub warnings: Vec<Warning>,
}

impl AppLink {
    /// The link of a lesson's current state: its id and its whole state.
    pub fn of(lesson: &mut dyn Lesson) -> Self {
        Self {
            lesson: lesson.id().to_owned(),
            state: lesson.state_query(),
            ..Self::default()
        }
    }

    /// Reads `#<lesson>?<query>` (the `#` may be missing). Never fails: a shell key with a
    /// value that cannot be used is a warning (the lesson's keys are checked when the lesson
    /// reads them).
    pub fn parse(hash: &str) -> (Self, Vec<Warning>) {
        let hash = hash.trim();
        let hash = hash.strip_prefix('#').unwrap_or(hash);
        let (lesson, query) = hash.split_once('?').unwrap_or((hash, ""));
        let mut warnings = Vec::new();
        let mut link = Self {
            lesson: percent_decode(lesson).trim().to_owned(),
            ..Self::default()
        };
        let pieces = pairs(query);
        let exercise_at = pieces.iter().position(|p| p.key == EXERCISE_KEY);
        // The exercise's `seed` follows `ex` (a lesson's own `seed` may come before it).
        let seed_at = exercise_at.and_then(|at| {
            pieces
                .iter()
                .enumerate()
                .skip(at)
                .find(|(_, p)| p.key == EXERCISE_SEED_KEY)
                .map(|(i, _)| i)
        });
        let last = |key: &str| {
            pieces
                .iter()
                .rev()
                .find(|p| p.key == key)
                .map(|p| p.value.clone())
        };
        if let Some(value) = last(CODE_KEY) {
            link.code = crate::code::Flavor::from_key(&value);
            if link.code.is_none() {
                warnings.push(Warning::Malformed {
                    key: CODE_KEY.to_owned(),
                    value,
                    expected: Expected::OneOf(
                        crate::code::Flavor::ALL.iter().map(|f| f.key()).collect(),
                    ),
                });
            }
        }
        let (present, view, embed, panel, host) = (
            last(PRESENT_KEY),
            last(VIEW_KEY),
            last(EMBED_KEY),
            last(EMBED_PANEL_KEY),
            last(EMBED_HOST_KEY),
        );
        let mut state = Vec::new();
        for (i, piece) in pieces.iter().enumerate() {
            let key = piece.key.as_str();
            if key == LANGUAGE_KEY {
                if let Some(lang) = Language::from_code(&piece.value) {
                    link.language = Some(lang);
                } else {
                    // Of several bad languages, the last is said.
                    warnings.retain(|w| !is_language_warning(w));
                    warnings.push(Warning::Malformed {
                        key: LANGUAGE_KEY.to_owned(),
                        value: piece.value.clone(),
                        expected: Expected::OneOf(Language::ALL.iter().map(|l| l.code()).collect()),
                    });
                }
            } else if !(SHELL_KEYS.contains(&key)
                && (key != EXERCISE_SEED_KEY || Some(i) == seed_at))
            {
                state.push(piece.raw.as_str());
            }
        }
        link.state = state.join("&");
        if let Some(at) = exercise_at {
            let seed = seed_at.map(|i| pieces[i].value.clone());
            link.exercise = Some(ExerciseLink {
                id: pieces[at].value.clone(),
                seed: read_seed(seed, &mut warnings),
            });
        }
        link.embedding = flag(embed.as_deref(), EMBED_KEY, &mut warnings).then(|| {
            let host = host.filter(|h| {
                let ok = is_origin(h);
                if !ok {
                    warnings.push(Warning::Malformed {
                        key: EMBED_HOST_KEY.to_owned(),
                        value: h.clone(),
                        expected: Expected::OneOf(vec!["https://…"]),
                    });
                }
                ok
            });
            Embedding {
                view: view.clone(),
                panel: flag(panel.as_deref(), EMBED_PANEL_KEY, &mut warnings),
                host,
            }
        });
        link.presenting =
            flag(present.as_deref(), PRESENT_KEY, &mut warnings).then_some(Presenting { view });
        (link, warnings)
    }

    /// The link as the address bar holds it: the lesson's keys, then the shell's (`lang`,
    /// the exercise, presenter mode, embed mode), each once.
    pub fn to_hash(&self) -> String {
        let mut keys: Vec<String> = Vec::new();
        if !self.state.is_empty() {
            keys.push(self.state.clone());
        }
        if let Some(lang) = self.language {
            keys.push(format!("{LANGUAGE_KEY}={}", lang.code()));
        }
        if let Some(exercise) = &self.exercise {
            keys.push(format!("{EXERCISE_KEY}={}", exercise.id));
            keys.push(format!("{EXERCISE_SEED_KEY}={}", exercise.seed));
        }
        if let Some(flavor) = self.code {
            keys.push(format!("{CODE_KEY}={}", flavor.key()));
        }
        let mut view = None;
        if let Some(presenting) = &self.presenting {
            keys.push(format!("{PRESENT_KEY}=1"));
            view = presenting.view.as_ref();
        }
        if let Some(embedding) = &self.embedding {
            keys.push(format!("{EMBED_KEY}=1"));
            view = view.or(embedding.view.as_ref());
        }
        if let Some(view) = view {
            keys.push(format!("{VIEW_KEY}={view}"));
        }
        if let Some(embedding) = &self.embedding {
            if embedding.panel {
                keys.push(format!("{EMBED_PANEL_KEY}=1"));
            }
            if let Some(host) = &embedding.host {
                keys.push(format!("{EMBED_HOST_KEY}={host}"));
            }
        }
        if keys.is_empty() {
            format!("#{}", self.lesson)
        } else {
            format!("#{}?{}", self.lesson, keys.join("&"))
        }
    }

    /// Opens the link in the list of lessons: picks the lesson (the first one when the id
    /// is unknown or missing), loads its state and finds the exercise.
    pub fn open(&self, lessons: &mut [Box<dyn Lesson>]) -> Opened {
        let mut warnings = Vec::new();
        let index = if self.lesson.is_empty() {
            0
        } else {
            lessons
                .iter()
                .position(|l| l.id() == self.lesson)
                .unwrap_or_else(|| {
                    warnings.push(Warning::UnknownLesson(self.lesson.clone()));
                    0
                })
        };
        let Some(lesson) = lessons.get_mut(index) else {
            return Opened {
                index,
                exercise: None,
                warnings,
            };
        };
        warnings.extend(lesson.load_state(&self.state));
        let exercise = self.exercise.as_ref().and_then(|exercise| {
            let specs = lesson.exercises();
            let found = crate::exercise::find(specs, &exercise.id);
            if found.is_none() {
                warnings.push(Warning::Malformed {
                    key: EXERCISE_KEY.to_owned(),
                    value: exercise.id.clone(),
                    expected: Expected::OneOf(specs.iter().map(|s| s.id).collect()),
                });
            }
            found.map(|spec| (spec, exercise.seed))
        });
        Opened {
            index,
            exercise,
            warnings,
        }
    }
}

fn is_language_warning(warning: &Warning) -> bool {
    matches!(warning, Warning::Malformed { key, .. } if key == LANGUAGE_KEY)
}

/// An exercise's seed: 1 when absent; one that is not a seed is reported, and 1 used.
fn read_seed(text: Option<String>, warnings: &mut Vec<Warning>) -> u32 {
    let Some(text) = text else {
        return 1;
    };
    match text.trim().parse::<u32>() {
        Ok(seed) if SEEDS.contains(&seed) => seed,
        _ => {
            warnings.push(Warning::OutOfRange {
                key: EXERCISE_SEED_KEY.to_owned(),
                value: text,
                min: *SEEDS.start() as f32,
                max: *SEEDS.end() as f32,
            });
            1
        }
    }
}

fn flag(value: Option<&str>, key: &str, warnings: &mut Vec<Warning>) -> bool {
    match value {
        Some("1" | "true" | "yes") => true,
        None | Some("0" | "false" | "no" | "") => false,
        Some(other) => {
            warnings.push(Warning::Malformed {
                key: key.to_owned(),
                value: other.to_owned(),
                expected: Expected::OneOf(vec!["1", "0"]),
            });
            false
        }
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lessons::registry;
    use crate::scene::WORLD_VIEW;
    use proptest::prelude::*;

    fn open(hash: &str) -> (AppLink, Opened, Vec<Box<dyn Lesson>>) {
        let mut lessons = registry();
        let (link, mut warnings) = AppLink::parse(hash);
        let mut opened = link.open(&mut lessons);
        warnings.append(&mut opened.warnings);
        opened.warnings = warnings;
        (link, opened, lessons)
    }

    #[test]
    fn a_link_splits_into_its_lesson_its_state_and_the_shell_s_keys() {
        let (link, warnings) = AppLink::parse("#perspective?d=-2&lang=en&p=1,0.5,-4&step=2");
        assert!(warnings.is_empty());
        assert_eq!(link.lesson, "perspective");
        assert_eq!(link.state, "d=-2&p=1,0.5,-4&step=2");
        assert_eq!(link.language, Some(Language::En));
        assert_eq!(
            link.to_hash(),
            "#perspective?d=-2&p=1,0.5,-4&step=2&lang=en"
        );
        assert_eq!(AppLink::parse("").0.lesson, "");
        assert_eq!(AppLink::parse("shadow").0.to_hash(), "#shadow");
    }

    #[test]
    fn the_code_panel_s_flavour_is_a_shell_key_and_a_bad_one_is_said() {
        let (link, warnings) = AppLink::parse("#frustum?l=-2&code=webgl2");
        assert!(warnings.is_empty(), "{warnings:?}");
        assert_eq!(link.code, Some(crate::code::Flavor::WebGl2));
        assert_eq!(link.state, "l=-2");
        assert_eq!(link.to_hash(), "#frustum?l=-2&code=webgl2");
        let (link, warnings) = AppLink::parse("#frustum?code=vulkan&l=-2");
        assert_eq!(link.code, None);
        assert_eq!(link.state, "l=-2");
        assert!(matches!(
            warnings.as_slice(),
            [Warning::Malformed { key, value, .. }] if key == CODE_KEY && value == "vulkan"
        ));
    }

    #[test]
    fn an_exercise_link_takes_its_own_seed_and_leaves_the_lesson_s() {
        let (link, _) = AppLink::parse("#particles?n=5&seed=7&ex=enter_a&seed=3&dt=0.1");
        assert_eq!(
            link.exercise,
            Some(ExerciseLink {
                id: "enter_a".into(),
                seed: 3
            })
        );
        assert_eq!(link.state, "n=5&seed=7&dt=0.1");
        let (link, _) = AppLink::parse("#particles?n=5&seed=7");
        assert_eq!(link.exercise, None);
        assert_eq!(link.state, "n=5&seed=7");
        let (_, opened, _) = open("#shadow?n=4&ex=no_such_thing&seed=2");
        assert!(opened.exercise.is_none());
        assert!(matches!(
            opened.warnings.as_slice(),
            [Warning::Malformed { key, value, .. }] if key == "ex" && value == "no_such_thing"
        ));
        for lesson in registry() {
            for spec in lesson.exercises() {
                let hash = format!("#{}?ex={}&seed=999999999", lesson.id(), spec.id);
                let (_, opened, _) = open(&hash);
                let Some((found, seed)) = opened.exercise else {
                    panic!("{hash} opens no exercise");
                };
                assert_eq!((found.id, seed), (spec.id, 1), "{hash}");
                assert!(matches!(
                    opened.warnings.as_slice(),
                    [Warning::OutOfRange { key, .. }] if key == "seed"
                ));
            }
        }
    }

    #[test]
    fn presenter_mode_travels_in_the_link_and_a_bad_value_is_reported() {
        let (link, opened, _) = open("#shadow?present=1&view=side&light=1,4,1");
        assert_eq!(
            link.presenting,
            Some(Presenting {
                view: Some("side".to_owned())
            })
        );
        assert!(opened.warnings.is_empty(), "{:?}", opened.warnings);
        assert_eq!(link.to_hash(), "#shadow?light=1,4,1&present=1&view=side");
        let (link, warnings) = AppLink::parse("#shadow?present=maybe");
        assert_eq!(link.presenting, None);
        assert_eq!(warnings.len(), 1);
        let (link, _) = AppLink::parse("#shadow?present=1");
        assert_eq!(link.to_hash(), "#shadow?present=1");
    }

    #[test]
    fn embed_mode_travels_in_the_link_and_a_bad_host_is_reported() {
        let hash =
            "#shadow?embed=1&view=world&panel=1&host=https://course.example:8443&light=1,4,1";
        let (link, opened, _) = open(hash);
        let embedding = link.embedding.clone().expect("embedded");
        assert_eq!(embedding.view.as_deref(), Some(WORLD_VIEW));
        assert!(embedding.panel);
        assert_eq!(
            embedding.host.as_deref(),
            Some("https://course.example:8443")
        );
        assert!(opened.warnings.is_empty(), "{:?}", opened.warnings);
        assert_eq!(
            link.to_hash(),
            "#shadow?light=1,4,1&embed=1&view=world&panel=1&host=https://course.example:8443"
        );
        let (link, warnings) = AppLink::parse("#shadow?embed=1&host=javascript:alert(1)");
        assert_eq!(link.embedding.and_then(|e| e.host), None);
        assert_eq!(warnings.len(), 1);
        assert!(!is_origin("https://a.example/path"));
        assert!(is_origin("http://127.0.0.1:8080"));
    }

    #[test]
    fn the_language_travels_in_the_link_and_a_bad_one_is_reported() {
        let (link, opened, mut lessons) = open("#shadow?n=4&lang=en");
        assert_eq!(link.language, Some(Language::En));
        assert!(opened.warnings.is_empty(), "{:?}", opened.warnings);
        let written = AppLink {
            language: Some(Language::En),
            ..AppLink::of(lessons[opened.index].as_mut())
        }
        .to_hash();
        assert!(
            written.starts_with("#shadow?") && written.ends_with("&lang=en"),
            "{written}"
        );
        let (again, warnings) = AppLink::parse(&written);
        assert_eq!(again.language, Some(Language::En));
        assert!(warnings.is_empty());
        let (bad, warnings) = AppLink::parse("#shadow?lang=fr");
        assert_eq!(bad.language, None);
        assert!(matches!(
            warnings.as_slice(),
            [Warning::Malformed { key, .. }] if key == "lang"
        ));
    }

    /// The shell's keys and the lessons' never meet: a lesson's parameter list names none
    /// of them (the particles' `seed` is the one exception, told apart by its place: an
    /// exercise's `seed` follows `ex`), nor a key kept for the shell's coming features.
    #[test]
    fn no_lesson_uses_a_shell_key() {
        for mut lesson in registry() {
            let id = lesson.id();
            for key in crate::lesson::fields::keys(lesson.as_mut()) {
                let exception = id == "particles" && key.key == EXERCISE_SEED_KEY;
                assert!(
                    exception || !SHELL_KEYS.contains(&key.key.as_str()),
                    "{id} uses the shell's key {}",
                    key.key
                );
                assert!(
                    !RESERVED_KEYS.contains(&key.key.as_str()),
                    "{id} uses the reserved key {}",
                    key.key
                );
            }
        }
    }

    /// A link, from its parts: a lesson of the registry in one of its notable states, and
    /// any of the shell's keys.
    fn any_link() -> impl Strategy<Value = AppLink> {
        let lessons = registry().len();
        (
            0..lessons,
            any::<prop::sample::Index>(),
            prop::option::of(prop::sample::select(Language::ALL.to_vec())),
            prop::option::of((any::<prop::sample::Index>(), SEEDS)),
            prop::option::of(prop::option::of("[a-z]{1,6}")),
            prop::option::of((any::<bool>(), prop::option::of("[a-z]{1,6}"))),
            prop::option::of(prop::sample::select(crate::code::Flavor::ALL.to_vec())),
        )
            .prop_map(|(index, state, language, exercise, present, embed, code)| {
                let mut lessons = registry();
                let lesson = lessons[index].as_mut();
                let states: Vec<&str> =
                    std::iter::once("").chain(lesson.notable_states()).collect();
                let chosen = states[state.index(states.len())];
                lesson.load_state(chosen);
                let exercise = exercise.and_then(|(which, seed)| {
                    let specs = lesson.exercises();
                    (!specs.is_empty()).then(|| ExerciseLink {
                        id: which.get(specs).id.to_owned(),
                        seed,
                    })
                });
                let presenting = present.map(|view| Presenting { view });
                let embedding = embed.map(|(panel, host)| Embedding {
                    // Presenter and embed mode share `view`.
                    view: presenting.as_ref().and_then(|p| p.view.clone()),
                    panel,
                    host: host.map(|h| format!("https://{h}.example")),
                });
                AppLink {
                    language,
                    exercise,
                    presenting,
                    embedding,
                    code,
                    ..AppLink::of(lesson)
                }
            })
    }

    proptest! {
        #[test]
        fn a_link_reads_back_as_it_was_written(link in any_link()) {
            let hash = link.to_hash();
            let (read, warnings) = AppLink::parse(&hash);
            prop_assert!(warnings.is_empty(), "{hash}: {warnings:?}");
            prop_assert_eq!(&read, &link, "{}", hash);
            let mut lessons = registry();
            let opened = read.open(&mut lessons);
            prop_assert!(opened.warnings.is_empty(), "{hash}: {:?}", opened.warnings);
            prop_assert_eq!(AppLink::of(lessons[opened.index].as_mut()).state, link.state);
        }

        #[test]
        fn any_text_opens_without_panicking(text in "\\PC*") {
            let (link, _) = AppLink::parse(&text);
            let _ = link.to_hash();
            let _ = link.open(&mut registry());
        }
    }
}
