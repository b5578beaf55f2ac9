//! Fuzzing the links: a structured generator of links (lesson ids, every lesson's own keys
//! and the shell's, numbers at the edges, vectors of the wrong length, separators, unicode,
//! percent escapes, lengths up to 10 000 characters) and the check each one must pass — no
//! panic, the state it opens written and read back unchanged, nothing non-finite in what the
//! lesson reports. `lousa fuzz` runs millions (`cargo xtask fuzz`); the inputs that found
//! something new are kept in `tests/fuzz/corpus.jsonl`, which the normal tests replay.

use std::collections::HashSet;
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::app::link::AppLink;
use crate::i18n::Language;
use crate::lesson::Lesson;
use crate::url_state::Warning;

/// A small, fast, seedable generator (SplitMix64): the same seed gives the same inputs.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A number in `0..n` (0 for n = 0).
    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next_u64() % n as u64) as usize
        }
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }

    fn chance(&mut self, one_in: usize) -> bool {
        self.below(one_in) == 0
    }
}

/// Link keys the shell reads on every lesson.
const SHELL_KEYS: [&str; 10] = [
    "lang", "ex", "seed", "present", "view", "embed", "panel", "host", "step", "track",
];

const NUMBERS: [&str; 26] = [
    "0",
    "-0",
    "1",
    "-1",
    "0.5",
    "2",
    "-2",
    "10",
    "-10",
    "180",
    "-180",
    "360",
    "1e-7",
    "1e38",
    "-1e38",
    "3.4e39",
    "1e309",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "Infinity",
    "0x10",
    "1_000",
    "999999",
    "4294967296",
];

const WORDS: [&str; 18] = [
    "",
    "none",
    "dir",
    "spot",
    "point",
    "cube",
    "sphere",
    "box",
    "euler",
    "rk4",
    "verlet",
    "true",
    "false",
    "yes",
    "https://example.org",
    "javascript:alert(1)",
    "ортогональ",
    "🙂",
];

const SEPARATORS: [&str; 9] = ["&", "&&", "=", "==", "?", ",", ",,", "#", "%"];

const UNICODE: [&str; 8] = [
    "\u{0}", "\u{202e}", "é", "ß", "\u{FEFF}", "𝑥", "\u{300}", "€",
];

/// Whether a text shows a non-finite number: a word that is `NaN` or `inf` (any case, as
/// Rust prints them) or `Infinity` (as JavaScript does). The English word "infinity" and
/// words that merely start so ("infinite", "infinito") are fine.
pub fn shows_non_finite(text: &str) -> bool {
    text.split(|c: char| !c.is_alphanumeric()).any(|word| {
        word.eq_ignore_ascii_case("nan") || word.eq_ignore_ascii_case("inf") || word == "Infinity"
    })
}

/// A lesson's own link keys (every key its parameter list may write).
pub fn keys_of(lesson: &mut dyn Lesson) -> Vec<String> {
    crate::lesson::fields::keys(lesson)
        .into_iter()
        .map(|k| k.key)
        .collect()
}

fn number(rng: &mut Rng) -> String {
    match rng.below(4) {
        0 => (*rng.pick(&NUMBERS)).to_owned(),
        1 => format!("{}", (rng.next_u64() as i64 % 2000) as f64 / 10.0),
        2 => format!("{:e}", f64::from_bits(rng.next_u64())),
        _ => format!("{}", (rng.next_u64() % 20_000) as f64 / 1000.0 - 10.0),
    }
}

fn value(rng: &mut Rng) -> String {
    match rng.below(10) {
        0..=3 => number(rng),
        4..=5 => {
            let n = *rng.pick(&[1usize, 2, 3, 3, 3, 4, 9]);
            (0..n).map(|_| number(rng)).collect::<Vec<_>>().join(",")
        }
        6 => (*rng.pick(&WORDS)).to_owned(),
        7 => {
            // Percent escapes, valid and broken.
            let escapes = ["%20", "%2C", "%26", "%3D", "%", "%G1", "%E2%88%92", "%FF"];
            (0..=rng.below(4))
                .map(|_| *rng.pick(&escapes))
                .collect::<String>()
                + &number(rng)
        }
        8 => (0..=rng.below(6)).map(|_| *rng.pick(&UNICODE)).collect(),
        _ => {
            // Long: up to 10 000 characters.
            let unit = number(rng) + ",";
            unit.repeat(1 + rng.below(10_000 / unit.len().max(1)))
        }
    }
}

/// One generated link: `#<lesson>?<pairs>`, sometimes broken on purpose.
pub fn generate(rng: &mut Rng, lessons: &[(String, Vec<String>)]) -> String {
    let (id, keys) = rng.pick(lessons).clone();
    let id = match rng.below(12) {
        0 => String::new(),
        1 => format!("{id}x"),
        2 => id.to_uppercase(),
        _ => id,
    };
    let mut link = if rng.chance(10) { id } else { format!("#{id}") };
    if rng.chance(20) {
        return link;
    }
    link.push(if rng.chance(15) { '&' } else { '?' });
    let pairs = 1 + rng.below(12);
    for i in 0..pairs {
        if i > 0 {
            let separator = if rng.chance(10) {
                *rng.pick(&SEPARATORS)
            } else {
                "&"
            };
            link.push_str(separator);
        }
        let key = match rng.below(8) {
            0 => (*rng.pick(&SHELL_KEYS)).to_owned(),
            1 => value(rng),
            _ if keys.is_empty() => value(rng),
            _ => rng.pick(&keys).clone(),
        };
        link.push_str(&key);
        if !rng.chance(12) {
            link.push('=');
            link.push_str(&value(rng));
        }
    }
    link.chars().take(10_000).collect()
}

/// What a link must do: open without panicking; the state it opens, written as a link, opens
/// the same state again without a warning; the matrices, facts and notices it reports are
/// finite. `fresh` is a second set of lessons to re-read the state in.
pub fn check(
    lessons: &mut [Box<dyn Lesson>],
    fresh: &mut [Box<dyn Lesson>],
    input: &str,
) -> Result<Vec<Warning>, String> {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        let (link, _) = AppLink::parse(input);
        let _ = link.to_hash();
        let opened = link.open(lessons);
        let lesson = lessons
            .get_mut(opened.index)
            .ok_or("the link opened no lesson")?;
        let written = lesson.state_query();
        let again = fresh.get_mut(opened.index).ok_or("no fresh lesson")?;
        let warnings = again.load_state(&written);
        if !warnings.is_empty() {
            return Err(format!(
                "the written state '{written}' reads back with warnings {warnings:?}"
            ));
        }
        let rewritten = again.state_query();
        if rewritten != written {
            return Err(format!("written '{written}', read back as '{rewritten}'"));
        }
        let report = lesson.report(Language::En);
        for entry in &report.matrices {
            if let Ok(m) = &entry.value {
                if !m.is_finite() {
                    return Err(format!("matrix {} is not finite", entry.id));
                }
            }
        }
        let texts = report
            .facts
            .iter()
            .map(|f| f.value.as_str())
            .chain(report.notices.iter().map(|n| n.text.as_str()));
        for text in texts {
            if shows_non_finite(text) {
                return Err(format!("a text shows a non-finite number: {text}"));
            }
        }
        Ok(opened.warnings)
    }));
    outcome.unwrap_or_else(|panic| {
        let message = panic
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| panic.downcast_ref::<&str>().map(|s| (*s).to_owned()))
            .unwrap_or_default();
        Err(format!("panic: {message}"))
    })
}

/// A short signature of what an input made the app say (lesson and the kinds of warning),
/// to keep only inputs that found something new.
fn signature(input: &str, warnings: &[Warning]) -> String {
    let lesson = input
        .trim_start_matches('#')
        .split(['?', '&'])
        .next()
        .unwrap_or("");
    let mut kinds: Vec<String> = warnings
        .iter()
        .map(|w| {
            let debug = format!("{w:?}");
            let kind: String = debug.chars().take_while(|c| c.is_alphanumeric()).collect();
            let key = match w {
                Warning::UnknownKey { key, .. }
                | Warning::DuplicateKey(key)
                | Warning::Needs { key, .. }
                | Warning::Malformed { key, .. }
                | Warning::OutOfRange { key, .. }
                | Warning::Rounded { key, .. } => key.chars().take(12).collect(),
                Warning::UnknownLesson(_) => String::new(),
            };
            format!("{kind}:{key}")
        })
        .collect();
    kinds.sort();
    kinds.dedup();
    format!("{lesson}|{}", kinds.join(","))
}

/// What a fuzzing run found.
#[derive(Debug, Default)]
pub struct Summary {
    pub inputs: u64,
    pub seconds: f64,
    /// Inputs that failed the check, with why.
    pub failures: Vec<(String, String)>,
    /// Inputs that made the app say something no earlier input had.
    pub interesting: Vec<String>,
}

/// Generates and checks `count` links from `seed`.
pub fn run(count: u64, seed: u64, keep_at_most: usize) -> Summary {
    let started = std::time::Instant::now();
    let mut lessons = crate::lessons::registry();
    let mut fresh = crate::lessons::registry();
    let keys: Vec<(String, Vec<String>)> = lessons
        .iter_mut()
        .map(|l| (l.id().to_owned(), keys_of(l.as_mut())))
        .collect();
    let mut rng = Rng::new(seed);
    let mut seen = HashSet::new();
    let mut summary = Summary::default();
    for _ in 0..count {
        let input = generate(&mut rng, &keys);
        summary.inputs += 1;
        match check(&mut lessons, &mut fresh, &input) {
            Ok(warnings) => {
                if seen.insert(signature(&input, &warnings))
                    && summary.interesting.len() < keep_at_most
                    && input.len() <= 2_000
                {
                    summary.interesting.push(input);
                }
            }
            Err(why) => {
                if summary.failures.len() < 20 {
                    summary.failures.push((input, why));
                }
            }
        }
    }
    summary.seconds = started.elapsed().as_secs_f64();
    summary
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_generator_is_reproducible_and_varied() {
        let mut lessons = crate::lessons::registry();
        let keys: Vec<(String, Vec<String>)> = lessons
            .iter_mut()
            .map(|l| (l.id().to_owned(), keys_of(l.as_mut())))
            .collect();
        let a: Vec<String> = {
            let mut rng = Rng::new(7);
            (0..200).map(|_| generate(&mut rng, &keys)).collect()
        };
        let b: Vec<String> = {
            let mut rng = Rng::new(7);
            (0..200).map(|_| generate(&mut rng, &keys)).collect()
        };
        assert_eq!(a, b);
        let distinct: HashSet<&String> = a.iter().collect();
        assert!(distinct.len() > 190);
        assert!(a.iter().all(|l| l.chars().count() <= 10_000));
    }

    #[test]
    fn a_short_run_finds_no_failure() {
        let summary = run(3_000, 1, 50);
        assert!(summary.failures.is_empty(), "{:?}", summary.failures);
        assert!(!summary.interesting.is_empty());
    }
}
