//! Deep links: the URL hash `#<lesson-id>?key=value&key=value`.
//!
//! Links are a public interface (teachers type them into slides), so parsing is forgiving
//! and never panics: every value that cannot be used becomes a [`Warning`] and falls back to
//! its default, while the rest of the link still applies.

use glam::{Vec3, Vec4};
use std::ops::RangeInclusive;

mod writer;
pub use self::writer::{decimals_for, snap, StateWriter};

/// One `key=value` piece of a link's query: the key and value decoded (`%XX`, `+`) and
/// trimmed, and the piece as it was written.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Pair {
    pub key: String,
    pub value: String,
    pub raw: String,
}

/// Splits a query into its pieces (`key=value&key=value`; empty pieces are skipped, a piece
/// without `=` has an empty value). The one tokenizer of links: the shell's keys and the
/// lessons' are both read from it.
pub fn pairs(query: &str) -> Vec<Pair> {
    query
        .split('&')
        .filter(|piece| !piece.trim().is_empty())
        .map(|piece| {
            let (key, value) = piece.trim().split_once('=').unwrap_or((piece.trim(), ""));
            Pair {
                key: percent_decode(key).trim().to_owned(),
                value: percent_decode(value).trim().to_owned(),
                raw: piece.to_owned(),
            }
        })
        .collect()
}

/// Why a part of a link was not used. Rendered in plain language by [`crate::i18n`].
#[derive(Clone, Debug, PartialEq)]
pub enum Warning {
    /// The lesson id is not in the registry.
    UnknownLesson(String),
    /// A key this lesson does not know, and the lesson's key it most looks like (a typo, or a
    /// long name for a short key: `left` for `l`).
    UnknownKey {
        key: String,
        suggestion: Option<String>,
    },
    /// The same key twice; the first one is used.
    DuplicateKey(String),
    /// A key that only means something beside another one (`l1p`, a light's position, needs
    /// `l1=point` or `l1=spot`): `needs` lists the links that would give it a meaning.
    Needs { key: String, needs: Vec<String> },
    /// The value could not be read as the expected kind.
    Malformed {
        key: String,
        value: String,
        expected: Expected,
    },
    /// A number outside the parameter's limits.
    OutOfRange {
        key: String,
        value: String,
        min: f32,
        max: f32,
    },
    /// A number between the parameter's steps, rounded to the nearest one.
    Rounded {
        key: String,
        value: String,
        used: String,
        step: f32,
    },
}

/// What a key's value should look like, used in [`Warning::Malformed`].
#[derive(Clone, Debug, PartialEq)]
pub enum Expected {
    Number,
    Vector(usize),
    /// `x,y,z` (a point) or `x,y,z,w` with w = 1 (a point) or 0 (a direction).
    Homogeneous,
    Integer,
    OneOf(Vec<&'static str>),
    Boolean,
}

/// Decodes `%XX` escapes and `+`; invalid escapes are kept as typed.
pub fn percent_decode(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'%' if i + 2 < bytes.len() => {
                let hex = std::str::from_utf8(&bytes[i + 1..i + 3])
                    .ok()
                    .and_then(|h| u8::from_str_radix(h, 16).ok());
                if let Some(byte) = hex {
                    out.push(byte);
                    i += 3;
                } else {
                    out.push(b'%');
                    i += 1;
                }
            }
            b'+' => {
                out.push(b' ');
                i += 1;
            }
            b => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Formats a number for a link: the shortest text that reads back as the same `f32`,
/// with `-0` written as `0`.
pub fn format_number(value: f32) -> String {
    if value == 0.0 || !value.is_finite() {
        "0".to_owned()
    } else {
        format!("{value}")
    }
}

/// Reads typed parameters out of a state query, collecting warnings.
///
/// Each getter takes the key's default and returns it whenever the link's value is missing
/// or unusable, so one bad value never spoils the others.
pub struct StateReader {
    pairs: Vec<(String, String)>,
    used: Vec<bool>,
    warnings: Vec<Warning>,
    /// Every key the lesson asked for, present or not: what an unknown key may have meant.
    asked: Vec<String>,
}

impl StateReader {
    /// Splits `key=value&key=value`. Empty pieces are ignored.
    pub fn new(query: &str) -> Self {
        let mut pairs: Vec<(String, String)> = Vec::new();
        let mut warnings = Vec::new();
        for Pair { key, value, .. } in self::pairs(query) {
            if pairs.iter().any(|(k, _)| *k == key) {
                warnings.push(Warning::DuplicateKey(key));
                continue;
            }
            pairs.push((key, value));
        }
        let used = vec![false; pairs.len()];
        Self {
            pairs,
            used,
            warnings,
            asked: Vec::new(),
        }
    }

    /// Whether the link has `key` and nobody has used it yet.
    pub fn unused(&self, key: &str) -> bool {
        self.pairs
            .iter()
            .zip(&self.used)
            .any(|((k, _), used)| k == key && !used)
    }

    /// Uses `key` and records that it only means something beside one of `needs`.
    pub fn needs(&mut self, key: &str, needs: Vec<String>) {
        if self.take(key).is_some() {
            self.warnings.push(Warning::Needs {
                key: key.to_owned(),
                needs,
            });
        }
    }

    /// Whether the link has `key` at all (without using it).
    pub fn has(&self, key: &str) -> bool {
        self.pairs.iter().any(|(k, _)| k == key)
    }

    /// Records that the lesson asked for `key` (an unknown key may have meant it), without
    /// using it.
    pub fn ask(&mut self, key: &str) {
        if !self.asked.iter().any(|k| k == key) {
            self.asked.push(key.to_owned());
        }
    }

    /// The value of `key`, without using it.
    pub fn peek(&self, key: &str) -> Option<&str> {
        self.pairs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// How many warnings there are so far.
    pub fn warning_count(&self) -> usize {
        self.warnings.len()
    }

    /// Whether a warning about `key` came after the first `since` warnings.
    pub fn warned_about(&self, key: &str, since: usize) -> bool {
        self.warnings.iter().skip(since).any(|w| match w {
            Warning::Malformed { key: k, .. } | Warning::OutOfRange { key: k, .. } => k == key,
            _ => false,
        })
    }

    /// Which of `names` the value of `key` is (any case); a value that is none of them is
    /// reported, and like an absent key gives `None`.
    pub fn name(&mut self, key: &str, names: &[&'static str]) -> Option<usize> {
        let text = self.take(key)?;
        let found = names
            .iter()
            .position(|name| name.eq_ignore_ascii_case(text.trim()));
        if found.is_none() {
            self.malformed(key, text, Expected::OneOf(names.to_vec()));
        }
        found
    }

    fn take(&mut self, key: &str) -> Option<String> {
        self.ask(key);
        let index = self.pairs.iter().position(|(k, _)| k == key)?;
        self.used[index] = true;
        Some(self.pairs[index].1.clone())
    }

    fn out_of_range(&mut self, key: &str, value: String, range: RangeInclusive<f32>) {
        self.warnings.push(Warning::OutOfRange {
            key: key.to_owned(),
            value,
            min: *range.start(),
            max: *range.end(),
        });
    }

    fn malformed(&mut self, key: &str, value: String, expected: Expected) {
        self.warnings.push(Warning::Malformed {
            key: key.to_owned(),
            value,
            expected,
        });
    }

    /// A number within `range`.
    pub fn scalar(&mut self, key: &str, range: RangeInclusive<f32>, default: f32) -> f32 {
        let Some(text) = self.take(key) else {
            return default;
        };
        match parse_number(&text) {
            Number::NotOne => {
                self.malformed(key, text, Expected::Number);
                default
            }
            Number::Finite(v) if range.contains(&v) => v,
            Number::Finite(_) | Number::TooLarge => {
                self.out_of_range(key, text, range);
                default
            }
        }
    }

    /// Three comma-separated numbers, each within `range`.
    pub fn vec3(&mut self, key: &str, range: RangeInclusive<f32>, default: Vec3) -> Vec3 {
        let Some(text) = self.take(key) else {
            return default;
        };
        let parts: Vec<Number> = text.split(',').map(parse_number).collect();
        let ranges = [range.clone(), range.clone(), range];
        self.components(key, text, &parts, ranges, Expected::Vector(3))
            .map_or(default, Vec3::from_array)
    }

    /// Four comma-separated numbers, component `i` within `min[i]..=max[i]`; with
    /// `implied_w` the fourth may be left out (`light=x,y,z` is a point, w = 1).
    pub fn vec4(
        &mut self,
        key: &str,
        (min, max): (Vec4, Vec4),
        implied_w: Option<f32>,
        default: Vec4,
    ) -> Vec4 {
        let Some(text) = self.take(key) else {
            return default;
        };
        let mut parts: Vec<Number> = text.split(',').map(parse_number).collect();
        if let (Some(w), 3) = (implied_w, parts.len()) {
            parts.push(Number::Finite(w));
        }
        let expected = match implied_w {
            Some(_) => Expected::Homogeneous,
            None => Expected::Vector(4),
        };
        let ranges = std::array::from_fn(|i| min[i]..=max[i]);
        self.components(key, text, &parts, ranges, expected)
            .map_or(default, Vec4::from_array)
    }

    /// The `N` numbers of `text` (split into `parts`), component `i` within `ranges[i]`;
    /// anything else is reported (as not `expected`, or out of its range) and gives `None`.
    fn components<const N: usize>(
        &mut self,
        key: &str,
        text: String,
        parts: &[Number],
        ranges: [RangeInclusive<f32>; N],
        expected: Expected,
    ) -> Option<[f32; N]> {
        if parts.len() != N || parts.contains(&Number::NotOne) {
            self.malformed(key, text, expected);
            return None;
        }
        let mut value = [0.0; N];
        for ((slot, part), range) in value.iter_mut().zip(parts).zip(ranges) {
            match part {
                Number::Finite(v) if range.contains(v) => *slot = *v,
                _ => {
                    self.out_of_range(key, text, range);
                    return None;
                }
            }
        }
        Some(value)
    }

    /// A whole number within `range`.
    pub fn int(&mut self, key: &str, range: RangeInclusive<i32>, default: i32) -> i32 {
        let Some(text) = self.take(key) else {
            return default;
        };
        match text.parse::<i32>() {
            Err(_) => {
                self.malformed(key, text, Expected::Integer);
                default
            }
            Ok(v) if !range.contains(&v) => {
                self.out_of_range(key, text, *range.start() as f32..=*range.end() as f32);
                default
            }
            Ok(v) => v,
        }
    }

    /// One of a fixed set of names.
    pub fn choice<T: Copy>(&mut self, key: &str, options: &[(&'static str, T)], default: T) -> T {
        let Some(text) = self.take(key) else {
            return default;
        };
        if let Some((_, value)) = options
            .iter()
            .find(|(name, _)| name.eq_ignore_ascii_case(&text))
        {
            *value
        } else {
            let names = options.iter().map(|(name, _)| *name).collect();
            self.malformed(key, text, Expected::OneOf(names));
            default
        }
    }

    /// `1`/`0`, `true`/`false`, `on`/`off`, `yes`/`no`.
    pub fn boolean(&mut self, key: &str, default: bool) -> bool {
        let Some(text) = self.take(key) else {
            return default;
        };
        match text.to_ascii_lowercase().as_str() {
            "1" | "true" | "on" | "yes" => true,
            "0" | "false" | "off" | "no" => false,
            _ => {
                self.malformed(key, text, Expected::Boolean);
                default
            }
        }
    }

    /// The raw text of a key, for values with a shape of their own (the caller parses it and
    /// reports a bad one with [`StateReader::reject`]).
    pub fn raw(&mut self, key: &str) -> Option<String> {
        self.take(key)
    }

    /// Records that a raw value could not be used.
    pub fn reject(&mut self, key: &str, value: String, expected: Expected) {
        self.malformed(key, value, expected);
    }

    /// Records that a value read from `key` was rounded to a step before use.
    pub fn rounded(&mut self, key: &str, value: String, used: String, step: f32) {
        self.warnings.push(Warning::Rounded {
            key: key.to_owned(),
            value,
            used,
            step,
        });
    }

    /// The warnings, including one for every key nobody asked for (with the asked key it
    /// most looks like).
    pub fn finish(mut self) -> Vec<Warning> {
        for ((key, _), used) in self.pairs.iter().zip(&self.used) {
            if !used {
                self.warnings.push(Warning::UnknownKey {
                    key: key.clone(),
                    suggestion: closest_key(key, &self.asked),
                });
            }
        }
        self.warnings
    }
}

/// The known key an unknown one most likely meant: one typo away (two for keys of four letters
/// or more), or the short key a long name starts with (`left` → `l`, `distance` → `dist`).
fn closest_key(unknown: &str, known: &[String]) -> Option<String> {
    let unknown_lower = unknown.to_lowercase();
    let by_typo = known
        .iter()
        .map(|k| (edit_distance(&unknown_lower, &k.to_lowercase()), k))
        .filter(|(d, k)| {
            let max_edits = if k.chars().count() <= 3 { 1 } else { 2 };
            k.as_str() != unknown && *d <= max_edits && *d < unknown.chars().count()
        })
        .min_by_key(|(d, _)| *d)
        .map(|(_, k)| k.clone());
    by_typo.or_else(|| {
        known
            .iter()
            .filter(|k| unknown_lower.starts_with(&k.to_lowercase()) && unknown.len() > k.len())
            .max_by_key(|k| k.len())
            .cloned()
    })
}

/// Levenshtein distance, by characters.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (diagonal + usize::from(ca != *cb))
                .min(above + 1)
                .min(row[j] + 1);
            diagonal = above;
        }
    }
    row[b.len()]
}

/// What a link's text for a number turned out to be.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Number {
    Finite(f32),
    /// Written as a number, but beyond what the app can hold (`1e309`).
    TooLarge,
    NotOne,
}

fn parse_number(text: &str) -> Number {
    let text = text.trim();
    // Rust also accepts "inf", "nan" and "infinity": a link must not smuggle those in.
    if text.is_empty()
        || text
            .chars()
            .any(|c| c.is_ascii_alphabetic() && c != 'e' && c != 'E')
    {
        return Number::NotOne;
    }
    match text.parse::<f32>() {
        Ok(v) if v.is_finite() => Number::Finite(v),
        Ok(_) => Number::TooLarge,
        Err(_) => Number::NotOne,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn a_query_splits_into_decoded_pieces_that_keep_their_text() {
        let pieces = pairs(" d=-2&&p=1%2C0.5,-4& step &a+b=%41");
        let keys: Vec<(&str, &str)> = pieces
            .iter()
            .map(|p| (p.key.as_str(), p.value.as_str()))
            .collect();
        assert_eq!(
            keys,
            [("d", "-2"), ("p", "1,0.5,-4"), ("step", ""), ("a b", "A")]
        );
        assert_eq!(pieces[1].raw, "p=1%2C0.5,-4");
    }

    #[test]
    fn reader_reads_values_and_reports_the_bad_ones() {
        let mut r = StateReader::new("d=-3&p=1,2,nan&step=9&obj=CUBE&zz=1&d=4&b=maybe");
        assert_eq!(r.scalar("d", -10.0..=10.0, -2.0), -3.0);
        assert_eq!(r.vec3("p", -10.0..=10.0, Vec3::ONE), Vec3::ONE);
        assert_eq!(r.int("step", 0..=2, 2), 2);
        assert_eq!(r.choice("obj", &[("none", 0), ("cube", 1)], 0), 1);
        assert!(r.boolean("b", true));
        let warnings = r.finish();
        assert_eq!(warnings.len(), 5, "{warnings:?}");
        assert!(warnings.contains(&Warning::DuplicateKey("d".into())));
        assert!(warnings.contains(&Warning::UnknownKey {
            key: "zz".into(),
            suggestion: None
        }));
        assert!(warnings
            .iter()
            .any(|w| matches!(w, Warning::OutOfRange { key, .. } if key == "step")));
        assert!(warnings
            .iter()
            .any(|w| matches!(w, Warning::Malformed { key, .. } if key == "p")));
    }

    #[test]
    fn a_number_too_large_to_hold_is_out_of_range_not_malformed() {
        for (link, read) in [
            ("theta=1e309", "scalar"),
            ("theta=-1e40", "scalar"),
            ("p=1,1e39,2", "vec3"),
        ] {
            let mut r = StateReader::new(link);
            match read {
                "scalar" => assert_eq!(r.scalar("theta", -180.0..=180.0, 7.0), 7.0),
                _ => assert_eq!(r.vec3("p", -10.0..=10.0, Vec3::ONE), Vec3::ONE),
            }
            let warnings = r.finish();
            assert!(
                matches!(warnings.as_slice(), [Warning::OutOfRange { .. }]),
                "{link}: {warnings:?}"
            );
        }
    }

    #[test]
    fn an_unknown_key_names_the_key_it_looks_like() {
        let known = [
            "l", "r", "b", "t", "n", "f", "step", "track", "yaw", "pitch", "dist",
        ];
        for (link, meant) in [
            ("left=abc", Some("l")),
            ("stpe=1", Some("step")),
            ("distance=3", Some("dist")),
            ("Pitch=3", Some("pitch")),
            ("zoom=2", None),
        ] {
            let mut r = StateReader::new(link);
            for key in known {
                r.raw(key);
            }
            let warnings = r.finish();
            let suggestion = match warnings.as_slice() {
                [Warning::UnknownKey { suggestion, .. }] => suggestion.clone(),
                other => panic!("{link}: {other:?}"),
            };
            assert_eq!(suggestion.as_deref(), meant, "{link}");
        }
    }

    #[test]
    fn non_finite_and_words_are_malformed() {
        for bad in ["inf", "-infinity", "NaN", "", "1,2", "0x10", "abc"] {
            let mut r = StateReader::new(&format!("d={bad}"));
            assert_eq!(r.scalar("d", -1e30..=1e30, 7.0), 7.0, "{bad}");
            assert_eq!(r.finish().len(), 1, "{bad}");
        }
        let mut r = StateReader::new("d=1e-3");
        assert_eq!(r.scalar("d", -1.0..=1.0, 7.0), 0.001);
    }

    #[test]
    fn percent_escapes_are_decoded() {
        assert_eq!(percent_decode("1%2C2%2c3"), "1,2,3");
        assert_eq!(percent_decode("%zz%"), "%zz%");
        assert_eq!(percent_decode("a+b"), "a b");
        let mut r = StateReader::new("p=1%2C%202,3");
        assert_eq!(
            r.vec3("p", -5.0..=5.0, Vec3::ZERO),
            Vec3::new(1.0, 2.0, 3.0)
        );
    }

    #[test]
    fn writer_round_trips_through_reader() {
        let mut w = StateWriter::new();
        w.scalar("d", -0.0)
            .vec3("p", Vec3::new(0.1, -2.5, 1e-3))
            .int("step", 1)
            .boolean("grid", false)
            .choice("obj", "cube");
        let q = w.finish();
        assert_eq!(q, "d=0&p=0.1,-2.5,0.001&step=1&grid=0&obj=cube");
        let mut r = StateReader::new(&q);
        assert_eq!(r.scalar("d", -1.0..=1.0, 5.0), 0.0);
        assert_eq!(
            r.vec3("p", -5.0..=5.0, Vec3::ZERO),
            Vec3::new(0.1, -2.5, 1e-3)
        );
        assert_eq!(r.int("step", 0..=3, 0), 1);
        assert!(!r.boolean("grid", true));
        assert_eq!(r.choice("obj", &[("none", 0), ("cube", 1)], 0), 1);
        assert!(r.finish().is_empty());
    }

    #[test]
    fn snap_gives_link_exact_values() {
        assert_eq!(snap(1.23456, 0.001), 1.235);
        assert_eq!(snap(-0.0001, 0.001), 0.0);
        assert_eq!(format_number(snap(0.1 + 0.2, 0.001)), "0.3");
    }

    proptest! {
        #[test]
        fn any_text_never_panics(s in "\\PC*") {
            let mut r = StateReader::new(&s);
            let d = r.scalar("d", -10.0..=10.0, -2.0);
            let p = r.vec3("p", -10.0..=10.0, Vec3::ONE);
            let _ = r.int("step", 0..=3, 0);
            let _ = r.boolean("b", false);
            let _ = r.finish();
            prop_assert!(d.is_finite() && (-10.0..=10.0).contains(&d));
            prop_assert!(p.is_finite());
        }

        #[test]
        fn structured_garbage_never_panics(
            pairs in proptest::collection::vec(("[a-z%&=,]{0,4}", "[-0-9.,e%&=a-z]{0,12}"), 0..8)
        ) {
            let q: Vec<String> = pairs.iter().map(|(k, v)| format!("{k}={v}")).collect();
            let mut r = StateReader::new(&q.join("&"));
            let p = r.vec3("p", -10.0..=10.0, Vec3::ONE);
            prop_assert!(p.abs().max_element() <= 10.0);
            let _ = r.finish();
        }

        #[test]
        fn numbers_round_trip(v in -10.0f32..10.0) {
            let mut w = StateWriter::new();
            w.scalar("v", v);
            let mut r = StateReader::new(&w.finish());
            prop_assert_eq!(r.scalar("v", -10.0..=10.0, 99.0), if v == 0.0 { 0.0 } else { v });
        }
    }
}
