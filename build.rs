//! Packs the text catalogs (`lessons/*.toml`) at build time into a plain format the app
//! reads without a TOML parser (smaller and faster to start in the browser). A broken
//! catalog — bad TOML, a table other than `[pt]` and `[en]` — stops the build.

#![expect(
    clippy::expect_used,
    clippy::panic,
    reason = "a build script stops the build by panicking, with the reason"
)]

use std::collections::BTreeMap;
use std::path::Path;

/// Separators of the packed format: unit (between lang, key and text) and record.
const UNIT: char = '\u{1f}';
const RECORD: char = '\u{1e}';

fn main() {
    println!("cargo:rerun-if-changed=lessons");
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    let dir = Path::new(&out).join("catalogs");
    std::fs::create_dir_all(&dir).expect("the catalogs folder");
    let mut files: Vec<_> = std::fs::read_dir("lessons")
        .expect("lessons/")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    for path in files {
        println!("cargo:rerun-if-changed={}", path.display());
        let source = std::fs::read_to_string(&path).expect("a readable catalog");
        let tables: BTreeMap<String, BTreeMap<String, String>> =
            toml::from_str(&source).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut packed = String::new();
        for (lang, table) in &tables {
            assert!(
                lang == "pt" || lang == "en",
                "{}: unexpected table [{lang}]",
                path.display()
            );
            for (key, text) in table {
                assert!(
                    !key.contains([UNIT, RECORD]) && !text.contains([UNIT, RECORD]),
                    "{}: {key} holds a control character",
                    path.display()
                );
                packed.push_str(lang);
                packed.push(UNIT);
                packed.push_str(key);
                packed.push(UNIT);
                packed.push_str(text);
                packed.push(RECORD);
            }
        }
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .expect("a file name");
        std::fs::write(dir.join(format!("{name}.cat")), packed).expect("the packed catalog");
    }
}
