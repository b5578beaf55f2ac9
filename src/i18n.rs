//! Languages and the text catalogs in `lessons/*.toml`.
//!
//! Every catalog has a `[pt]` and an `[en]` table of `key = "text"`. Text may contain
//! `{name}` placeholders filled by [`Catalog::fill`]. A missing key shows the key itself
//! (tests make sure none is missing).

use std::collections::BTreeMap;

use crate::url_state::{Expected, Warning};

/// The interface language.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Language {
    /// Portuguese, the lecture's language and the default.
    #[default]
    Pt,
    En,
}

impl Language {
    pub const ALL: [Language; 2] = [Language::Pt, Language::En];

    /// Short code used on the command line (`pt`, `en`).
    pub fn code(self) -> &'static str {
        match self {
            Language::Pt => "pt",
            Language::En => "en",
        }
    }

    /// The BCP 47 tag a page's `<html lang>` takes (`pt-BR`, `en`).
    pub fn html_code(self) -> &'static str {
        match self {
            Language::Pt => "pt-BR",
            Language::En => "en",
        }
    }

    /// The language's own name, for the switch.
    pub fn native_name(self) -> &'static str {
        match self {
            Language::Pt => "Português",
            Language::En => "English",
        }
    }

    pub fn from_code(code: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|l| l.code().eq_ignore_ascii_case(code))
    }
}

/// One text file: its keys in both languages.
#[derive(Debug, Default)]
pub struct Catalog {
    pt: BTreeMap<String, String>,
    en: BTreeMap<String, String>,
}

/// Separators of the packed catalogs `build.rs` writes (unit, record).
const PACKED_UNIT: char = '\u{1f}';
const PACKED_RECORD: char = '\u{1e}';

impl Catalog {
    /// Reads a catalog as `build.rs` packs it from `lessons/*.toml`: records of language,
    /// key and text (the TOML is checked at build time, so the app needs no TOML parser).
    pub fn from_packed(source: &str) -> Result<Self, String> {
        let mut catalog = Self::default();
        for record in source.split(PACKED_RECORD).filter(|r| !r.is_empty()) {
            let mut parts = record.splitn(3, PACKED_UNIT);
            let (Some(lang), Some(key), Some(text)) = (parts.next(), parts.next(), parts.next())
            else {
                return Err(format!("a broken record: {record:?}"));
            };
            let table = match lang {
                "pt" => &mut catalog.pt,
                "en" => &mut catalog.en,
                other => return Err(format!("unexpected language {other}")),
            };
            table.insert(key.to_owned(), text.to_owned());
        }
        if catalog.pt.is_empty() || catalog.en.is_empty() {
            return Err("missing [pt] or [en] table".to_owned());
        }
        Ok(catalog)
    }

    /// Parses a catalog in TOML, as written in `lessons/` (for tests; the app reads the
    /// packed form).
    #[cfg(test)]
    pub fn parse(source: &str) -> Result<Self, String> {
        let mut tables: BTreeMap<String, BTreeMap<String, String>> =
            toml::from_str(source).map_err(|e| e.to_string())?;
        let pt = tables.remove("pt").ok_or("missing [pt] table")?;
        let en = tables.remove("en").ok_or("missing [en] table")?;
        if let Some(extra) = tables.keys().next() {
            return Err(format!("unexpected table [{extra}]"));
        }
        Ok(Self { pt, en })
    }

    /// Reads a bundled (packed) catalog; a broken one yields an empty catalog (keys shown
    /// as-is).
    pub fn bundled(source: &str) -> Self {
        Self::from_packed(source).unwrap_or_else(|err| {
            log::error!("broken text catalog: {err}");
            Self::default()
        })
    }

    fn table(&self, lang: Language) -> &BTreeMap<String, String> {
        match lang {
            Language::Pt => &self.pt,
            Language::En => &self.en,
        }
    }

    /// The text for `key`, or the key itself when it is missing.
    pub fn get<'a>(&'a self, lang: Language, key: &'a str) -> &'a str {
        self.table(lang).get(key).map_or(key, String::as_str)
    }

    /// The text for `key` with `{name}` placeholders replaced.
    pub fn fill(&self, lang: Language, key: &str, args: &[(&str, String)]) -> String {
        let mut text = self.get(lang, key).to_owned();
        for (name, value) in args {
            text = text.replace(&format!("{{{name}}}"), value);
        }
        text
    }

    /// Keys present in one language but not the other (for tests).
    pub fn mismatched_keys(&self) -> Vec<String> {
        let a = self.pt.keys().filter(|k| !self.en.contains_key(*k));
        let b = self.en.keys().filter(|k| !self.pt.contains_key(*k));
        a.chain(b).cloned().collect()
    }

    pub fn contains(&self, key: &str) -> bool {
        self.pt.contains_key(key) && self.en.contains_key(key)
    }

    /// All texts of one language (for tests that scan the prose).
    pub fn texts(&self, lang: Language) -> impl Iterator<Item = (&str, &str)> {
        self.table(lang)
            .iter()
            .map(|(k, v)| (k.as_str(), v.as_str()))
    }
}

/// One catalog in one language, as a lesson's code reads it: `text.get("title")`,
/// `text.fill("notice_d_zero", &[("d", ...)])`.
#[derive(Clone, Copy)]
pub struct Text {
    pub catalog: &'static Catalog,
    pub lang: Language,
}

impl Text {
    /// The text for `key` (the key itself when it is missing).
    pub fn get(self, key: &str) -> &str {
        self.catalog.get(self.lang, key)
    }

    /// The text for `key` with its `{name}` placeholders filled; in Portuguese the numbers
    /// they bring take the decimal comma (see [`prose`]).
    pub fn fill(self, key: &str, args: &[(&str, String)]) -> String {
        let args: Vec<(&str, String)> = args
            .iter()
            .map(|(name, value)| (*name, prose(self.lang, value)))
            .collect();
        self.catalog.fill(self.lang, key, &args)
    }
}

/// A value as a sentence in `lang` shows it: in Portuguese, decimal commas (links, code and
/// the matrix cards keep the point; see [`crate::numfmt::decimal_comma`]).
pub fn prose(lang: Language, value: &str) -> String {
    match lang {
        Language::Pt => crate::numfmt::decimal_comma(value),
        Language::En => value.to_owned(),
    }
}

/// Whether a text shown on screen looks like a catalog key itself (`notice_light_below`):
/// what [`Catalog::get`] returns for a key it does not have. Tests scan displayed texts
/// with it.
pub fn looks_like_a_key(text: &str) -> bool {
    text.len() > 4
        && text.contains('_')
        && text
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
}

/// A bundled catalog from `lessons/<file>`, parsed once: `bundled_catalog!("shadow.toml")`.
#[macro_export]
macro_rules! bundled_catalog {
    ($file:literal) => {{
        static CATALOG: std::sync::OnceLock<$crate::i18n::Catalog> = std::sync::OnceLock::new();
        CATALOG.get_or_init(|| {
            $crate::i18n::Catalog::bundled(include_str!(concat!(
                env!("OUT_DIR"),
                "/catalogs/",
                $file,
                ".cat"
            )))
        })
    }};
}

/// The shell's own texts (menus, buttons, warnings).
pub fn shell() -> &'static Catalog {
    crate::bundled_catalog!("shell.toml")
}

/// Shorthand for a shell text.
pub fn tr(lang: Language, key: &'static str) -> &'static str {
    shell().get(lang, key)
}

/// A value from a link as a warning quotes it: long ones are cut (a hand-made link may hold
/// thousands of characters).
fn shown(text: &str) -> String {
    const LONGEST: usize = 40;
    if text.chars().count() <= LONGEST {
        text.to_owned()
    } else {
        let head: String = text.chars().take(LONGEST - 8).collect();
        format!("{head}… ({} characters)", text.chars().count())
    }
}

/// A link warning in plain language.
pub fn warning_text(lang: Language, warning: &Warning) -> String {
    let s = shell();
    match warning {
        Warning::UnknownLesson(id) => s.fill(lang, "warn_unknown_lesson", &[("id", shown(id))]),
        Warning::UnknownKey {
            key,
            suggestion: None,
        } => s.fill(lang, "warn_unknown_key", &[("key", shown(key))]),
        Warning::UnknownKey {
            key,
            suggestion: Some(suggestion),
        } => s.fill(
            lang,
            "warn_unknown_key_suggestion",
            &[("key", shown(key)), ("suggestion", suggestion.clone())],
        ),
        Warning::DuplicateKey(key) => s.fill(lang, "warn_duplicate_key", &[("key", shown(key))]),
        Warning::Needs { key, needs } => {
            let needs: Vec<String> = needs.iter().map(|n| format!("\"{n}\"")).collect();
            s.fill(
                lang,
                "warn_needs",
                &[
                    ("key", shown(key)),
                    ("needs", needs.join(s.get(lang, "word_or"))),
                ],
            )
        }
        Warning::Malformed {
            key,
            value,
            expected,
        } => {
            let expected = match expected {
                Expected::Number => s.get(lang, "expected_number").to_owned(),
                Expected::Vector(n) => s.fill(lang, "expected_vector", &[("n", n.to_string())]),
                Expected::Homogeneous => s.get(lang, "expected_homogeneous").to_owned(),
                Expected::Integer => s.get(lang, "expected_integer").to_owned(),
                Expected::Boolean => s.get(lang, "expected_boolean").to_owned(),
                Expected::OneOf(names) => {
                    s.fill(lang, "expected_one_of", &[("names", names.join(", "))])
                }
            };
            s.fill(
                lang,
                "warn_malformed",
                &[
                    ("key", shown(key)),
                    ("value", shown(value)),
                    ("expected", expected),
                ],
            )
        }
        Warning::OutOfRange {
            key,
            value,
            min,
            max,
        } => s.fill(
            lang,
            "warn_out_of_range",
            &[
                ("key", shown(key)),
                ("value", shown(value)),
                ("min", crate::url_state::format_number(*min)),
                ("max", crate::url_state::format_number(*max)),
            ],
        ),
        Warning::Rounded {
            key,
            value,
            used,
            step,
        } => s.fill(
            lang,
            "warn_rounded",
            &[
                ("key", shown(key)),
                ("value", shown(value)),
                ("used", used.clone()),
                ("step", crate::url_state::format_number(*step)),
            ],
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_packed_catalog_holds_what_the_toml_says() {
        let toml = Catalog::parse(include_str!("../lessons/shell.toml")).expect("parses");
        let packed = shell();
        for lang in Language::ALL {
            let a: Vec<_> = toml.texts(lang).collect();
            let b: Vec<_> = packed.texts(lang).collect();
            assert_eq!(a, b);
        }
        assert!(Catalog::from_packed("pt\u{1f}a").is_err());
    }

    #[test]
    fn shell_catalog_parses_and_is_complete() {
        let catalog = Catalog::parse(include_str!("../lessons/shell.toml")).expect("parses");
        assert!(
            catalog.mismatched_keys().is_empty(),
            "{:?}",
            catalog.mismatched_keys()
        );
        for (key, text) in catalog.texts(Language::Pt) {
            assert!(!text.trim().is_empty(), "empty text for {key}");
        }
    }

    #[test]
    fn fill_replaces_placeholders_and_missing_keys_show_themselves() {
        let c = Catalog::parse("[pt]\na = \"x={x}\"\n[en]\na = \"x is {x}\"\n").expect("parses");
        assert_eq!(c.fill(Language::En, "a", &[("x", "3".into())]), "x is 3");
        assert_eq!(c.get(Language::Pt, "nope"), "nope");
        assert!(Catalog::parse("[pt]\n").is_err());
    }

    #[test]
    fn a_missing_key_is_recognised_on_screen() {
        let c = Catalog::parse("[pt]\na = \"x\"\n[en]\na = \"x\"\n").expect("parses");
        assert!(looks_like_a_key(c.get(Language::Pt, "notice_light_below")));
        for shown in ["x_l", "M_orth", "Luz abaixo do chão", "v8", "T(−L)·v8"] {
            assert!(!looks_like_a_key(shown), "{shown}");
        }
    }

    #[test]
    fn every_warning_kind_reads_in_both_languages() {
        let warnings = [
            Warning::UnknownLesson("x".into()),
            Warning::UnknownKey {
                key: "k".into(),
                suggestion: None,
            },
            Warning::UnknownKey {
                key: "lefft".into(),
                suggestion: Some("left".into()),
            },
            Warning::DuplicateKey("k".into()),
            Warning::Needs {
                key: "l1p".into(),
                needs: vec!["l1=point".into(), "l1=spot".into()],
            },
            Warning::Malformed {
                key: "k".into(),
                value: "v".into(),
                expected: Expected::OneOf(vec!["a", "b"]),
            },
            Warning::OutOfRange {
                key: "k".into(),
                value: "99".into(),
                min: -1.0,
                max: 1.0,
            },
            Warning::Rounded {
                key: "d".into(),
                value: "-2.345".into(),
                used: "-2.35".into(),
                step: 0.01,
            },
        ];
        for lang in Language::ALL {
            for w in &warnings {
                let text = warning_text(lang, w);
                assert!(!text.contains('{'), "unfilled placeholder in {text}");
                assert!(!text.starts_with("warn_"), "missing key: {text}");
            }
        }
    }
}

#[cfg(test)]
mod source_scan {
    use super::*;

    /// Every `tr(lang, "key")` in the sources names a key the shell catalog has.
    #[test]
    fn every_shell_key_used_in_the_code_exists() {
        fn visit(dir: &std::path::Path, found: &mut Vec<(String, String)>) {
            let Ok(entries) = std::fs::read_dir(dir) else {
                return;
            };
            for entry in entries.flatten() {
                let path = entry.path();
                if path.is_dir() {
                    visit(&path, found);
                } else if path.extension().is_some_and(|e| e == "rs") {
                    let text = std::fs::read_to_string(&path).unwrap_or_default();
                    for (i, _) in text.match_indices("tr(") {
                        let line_start = text[..i].rfind('\n').map_or(0, |n| n + 1);
                        if text[line_start..i].trim_start().starts_with("//") {
                            continue;
                        }
                        let rest = &text[i + 3..];
                        let Some(open) = rest.find('"') else { continue };
                        if rest[..open].contains(')') || !rest[..open].trim_end().ends_with(',') {
                            continue;
                        }
                        let key: String =
                            rest[open + 1..].chars().take_while(|c| *c != '"').collect();
                        found.push((path.display().to_string(), key));
                    }
                }
            }
        }
        let mut found = Vec::new();
        visit(
            std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/src")),
            &mut found,
        );
        assert!(found.len() > 20, "scanner found too few keys: {found:?}");
        let missing: Vec<_> = found
            .iter()
            .filter(|(_, key)| !shell().contains(key))
            .collect();
        assert!(
            missing.is_empty(),
            "keys missing from lessons/shell.toml: {missing:?}"
        );
    }
}
