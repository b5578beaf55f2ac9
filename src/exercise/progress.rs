//! What a student has tried and solved, per exercise — kept only on the student's device
//! (the browser's localStorage, a file natively), never sent anywhere.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// One exercise's record.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Record {
    /// Answers checked.
    pub tried: u32,
    pub solved: bool,
}

/// Every exercise's record, by `<lesson>/<exercise>`.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Progress {
    pub records: BTreeMap<String, Record>,
}

impl Progress {
    fn key(lesson: &str, exercise: &str) -> String {
        format!("{lesson}/{exercise}")
    }

    /// An answer was checked.
    pub fn record(&mut self, lesson: &str, exercise: &str, correct: bool) {
        let record = self.records.entry(Self::key(lesson, exercise)).or_default();
        record.tried = record.tried.saturating_add(1);
        record.solved |= correct;
    }

    pub fn get(&self, lesson: &str, exercise: &str) -> Record {
        self.records
            .get(&Self::key(lesson, exercise))
            .copied()
            .unwrap_or_default()
    }

    /// (solved, tried) exercises of a lesson.
    pub fn lesson_summary(&self, lesson: &str) -> (usize, usize) {
        let prefix = format!("{lesson}/");
        let of_lesson = self.records.iter().filter(|(k, _)| k.starts_with(&prefix));
        let (mut solved, mut tried) = (0, 0);
        for (_, r) in of_lesson {
            tried += usize::from(r.tried > 0);
            solved += usize::from(r.solved);
        }
        (solved, tried)
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Reads saved progress; anything unreadable is an empty record (never an error the
    /// student sees).
    pub fn from_json(text: &str) -> Self {
        serde_json::from_str(text).unwrap_or_default()
    }
}

/// Where progress is kept.
pub trait ProgressStore {
    fn load(&self) -> Option<String>;
    fn save(&mut self, text: &str);
}

/// Kept in memory only (tests, and a browser that refuses storage).
#[derive(Default)]
pub struct MemoryStore {
    pub text: Option<String>,
}

impl ProgressStore for MemoryStore {
    fn load(&self) -> Option<String> {
        self.text.clone()
    }

    fn save(&mut self, text: &str) {
        self.text = Some(text.to_owned());
    }
}

/// A file: `$LOUSA_PROGRESS`, or `lousa/progress.json` in the user's data directory
/// (`$XDG_DATA_HOME`, else `~/.local/share`).
#[cfg(not(target_arch = "wasm32"))]
pub struct FileStore {
    pub path: Option<std::path::PathBuf>,
}

#[cfg(not(target_arch = "wasm32"))]
impl FileStore {
    pub fn for_user() -> Self {
        use std::path::PathBuf;
        let path = std::env::var_os("LOUSA_PROGRESS")
            .map(PathBuf::from)
            .or_else(|| {
                std::env::var_os("XDG_DATA_HOME")
                    .map(PathBuf::from)
                    .or_else(|| {
                        std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".local/share"))
                    })
                    .map(|d| d.join("lousa/progress.json"))
            });
        Self { path }
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl ProgressStore for FileStore {
    fn load(&self) -> Option<String> {
        std::fs::read_to_string(self.path.as_ref()?).ok()
    }

    fn save(&mut self, text: &str) {
        let Some(path) = &self.path else {
            return;
        };
        if let Some(dir) = path.parent() {
            let _ = std::fs::create_dir_all(dir);
        }
        if let Err(e) = std::fs::write(path, text) {
            log::warn!("progress not saved to {}: {e}", path.display());
        }
    }
}

/// The browser's localStorage (key `lousa.progress`).
#[cfg(target_arch = "wasm32")]
pub struct LocalStore;

#[cfg(target_arch = "wasm32")]
const STORAGE_KEY: &str = "lousa.progress";

#[cfg(target_arch = "wasm32")]
impl ProgressStore for LocalStore {
    fn load(&self) -> Option<String> {
        web_sys::window()?
            .local_storage()
            .ok()??
            .get_item(STORAGE_KEY)
            .ok()?
    }

    fn save(&mut self, text: &str) {
        if let Some(storage) = web_sys::window().and_then(|w| w.local_storage().ok().flatten()) {
            let _ = storage.set_item(STORAGE_KEY, text);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn records_add_up_and_survive_a_round_trip() {
        let mut p = Progress::default();
        p.record("shadow", "enter_m", false);
        p.record("shadow", "enter_m", true);
        p.record("shadow", "order", false);
        p.record("robot", "tip", true);
        assert_eq!(
            p.get("shadow", "enter_m"),
            Record {
                tried: 2,
                solved: true
            }
        );
        assert_eq!(p.lesson_summary("shadow"), (1, 2));
        assert_eq!(Progress::from_json(&p.to_json()), p);
        assert_eq!(Progress::from_json("not json {"), Progress::default());
    }
}
