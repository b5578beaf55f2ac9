//! README.md documents every lesson's link keys, exactly: each key a lesson writes is in its
//! table, and each key in the table is written by the lesson in some notable state.

use std::collections::BTreeSet;

use lousa::lesson::prelude::*;
use lousa::lessons::registry;

/// One documented key: a plain name, a numbered family (`i1` … `i8`) or a per-item key
/// (`l<i>p`, any digit where `<i>` stands).
#[derive(Debug)]
struct Documented {
    prefix: String,
    numbered: Option<(u32, u32)>,
    suffix: String,
}

impl Documented {
    fn matches(&self, key: &str) -> bool {
        let Some(rest) = key.strip_prefix(&self.prefix) else {
            return false;
        };
        let Some(middle) = rest.strip_suffix(&self.suffix) else {
            return false;
        };
        match self.numbered {
            None => middle.is_empty(),
            Some((low, high)) => middle
                .parse::<u32>()
                .is_ok_and(|n| (low..=high).contains(&n)),
        }
    }
}

/// The backticked names in the first column of each table row of the lesson's section.
fn documented_keys(readme: &str, lesson: &str) -> Vec<Documented> {
    let heading = format!("### `{lesson}`");
    let Some(start) = readme.find(&heading) else {
        return Vec::new();
    };
    let section = &readme[start + heading.len()..];
    let section = &section[..section.find("\n#").unwrap_or(section.len())];
    let mut keys = Vec::new();
    for row in section.lines().filter(|l| l.starts_with("| `")) {
        let first = row.split('|').nth(1).unwrap_or_default();
        let names: Vec<&str> = first.split('`').skip(1).step_by(2).collect();
        if first.contains('…') && names.len() == 2 {
            // A numbered family: `i1` … `i8`.
            let split = |n: &str| {
                let digits = n.trim_start_matches(|c: char| !c.is_ascii_digit());
                (
                    n[..n.len() - digits.len()].to_owned(),
                    digits.parse::<u32>().unwrap_or(0),
                )
            };
            let ((prefix, low), (_, high)) = (split(names[0]), split(names[1]));
            keys.push(Documented {
                prefix,
                numbered: Some((low, high)),
                suffix: String::new(),
            });
            continue;
        }
        for name in names {
            keys.push(match name.split_once("<i>") {
                Some((prefix, suffix)) => Documented {
                    prefix: prefix.to_owned(),
                    numbered: Some((0, 9)),
                    suffix: suffix.to_owned(),
                },
                None => Documented {
                    prefix: name.to_owned(),
                    numbered: None,
                    suffix: String::new(),
                },
            });
        }
    }
    keys
}

/// Every key a lesson's parameter list may write (each group, each place of each list).
fn written_keys(lesson: &mut dyn Lesson) -> BTreeSet<String> {
    lousa::lesson::fields::keys(lesson)
        .into_iter()
        .map(|k| k.key)
        .collect()
}

#[test]
fn every_lessons_link_keys_are_documented_exactly() {
    let readme = include_str!("../../README.md");
    for mut lesson in registry() {
        let id = lesson.id();
        let documented = documented_keys(readme, id);
        assert!(
            !documented.is_empty(),
            "README.md has no key table for `{id}`"
        );
        let written = written_keys(lesson.as_mut());
        for key in &written {
            assert!(
                documented.iter().any(|d| d.matches(key)),
                "`{id}` writes `{key}`, which README.md does not document"
            );
        }
        for doc in &documented {
            assert!(
                written.iter().any(|key| doc.matches(key)),
                "README.md documents {doc:?} for `{id}`, which the lesson never writes"
            );
        }
    }
}
