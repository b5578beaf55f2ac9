//! The teachers' command line, run as a real process.
#![expect(
    clippy::expect_used,
    reason = "helpers of tests stop at the line that failed, as the tests do"
)]

use std::process::Command;

fn lousa(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_lousa"))
        .args(args)
        .env(
            "XDG_RUNTIME_DIR",
            std::env::var("XDG_RUNTIME_DIR").unwrap_or_else(|_| "/tmp".into()),
        )
        .output()
        .expect("runs")
}

/// `lousa matrices <lesson> --state <state> --lang en`, which must succeed, as JSON.
fn matrices_json(lesson: &str, state: &str) -> serde_json::Value {
    let out = lousa(&["matrices", lesson, "--state", state, "--lang", "en"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("valid JSON")
}

#[test]
fn lessons_lists_ids_and_titles() {
    let out = lousa(&["lessons"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.lines()
            .any(|l| l == "perspective\tProjeção perspectiva simples"),
        "{text}"
    );
}

#[test]
fn matrices_prints_json_for_a_state() {
    let json = matrices_json("perspective", "d=-2&p=1,0.5,-4&step=2");
    assert_eq!(json["lesson"], "perspective");
    assert!(json["state"]
        .as_str()
        .is_some_and(|s| s.starts_with("d=-2&p=1,0.5,-4&step=2")));
    let m = &json["matrices"][0]["rows"];
    assert_eq!(m[3], serde_json::json!([0.0, 0.0, -0.5, 0.0]));
    assert_eq!(json["chains"][0]["factors"], serde_json::json!(["M"]));
    assert_eq!(
        json["vertex"][1]["homogeneous"],
        serde_json::json!([1.0, 0.5, -4.0, 2.0])
    );
    assert_eq!(
        json["vertex"][1]["divided"],
        serde_json::json!([0.5, 0.25, -2.0])
    );
    assert!(json["warnings"].as_array().is_some_and(Vec::is_empty));
}

#[test]
fn matrices_reports_bad_state_and_degenerate_cases_in_words() {
    let out = lousa(&[
        "matrices",
        "perspective",
        "--state",
        "d=0&p=1,2&zz=3",
        "--lang",
        "en",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(!text.contains("NaN") && !text.contains("inf,"), "{text}");
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    let warnings: Vec<&str> = json["warnings"]
        .as_array()
        .expect("array")
        .iter()
        .filter_map(|w| w.as_str())
        .collect();
    assert!(
        warnings.iter().any(|w| w.contains("\"zz\"")),
        "{warnings:?}"
    );
    assert!(warnings.iter().any(|w| w.contains("d = 0")), "{warnings:?}");
    assert!(json["matrices"][0]["rows"].is_null());
    assert!(lousa(&["matrices", "nope"]).status.code() == Some(1));
    assert!(lousa(&["bogus", "words", "here"]).status.code() == Some(2));
}

#[test]
fn render_writes_a_png_of_the_requested_size() {
    let dir = std::env::temp_dir().join(format!("lousa-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let out_path = dir.join("image.png");
    let out = lousa(&[
        "render",
        "perspective",
        "--state",
        "d=-2&p=1,0.5,-4",
        "--view",
        "image",
        "--size",
        "320x240",
        "--out",
        out_path.to_str().expect("utf-8 path"),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let picture =
        lousa::render::readback::Picture::decode_png(&std::fs::read(&out_path).expect("written"))
            .expect("a PNG");
    assert_eq!((picture.width, picture.height), (320, 240));
    // p' = (0.5, 0.25) is drawn in magenta somewhere right of and above the centre.
    let magenta = picture
        .rgba
        .chunks(4)
        .filter(|p| p[0] > 220 && p[1] < 100 && p[2] > 200)
        .count();
    assert!(magenta > 50, "{magenta}");
    let bad_view = lousa(&[
        "render",
        "perspective",
        "--view",
        "nope",
        "--size",
        "8x8",
        "--out",
        "/dev/null",
    ]);
    assert_eq!(bad_view.status.code(), Some(1));
    let _ = std::fs::remove_dir_all(&dir);
}

/// A machine without a usable GPU is told apart from a mistake in the command: exit code 3
/// and the hint, for both commands that need one (`noop` is a backend no machine offers
/// unless asked to).
#[test]
fn no_gpu_exits_with_its_own_code() {
    for args in [
        &[
            "render",
            "perspective",
            "--size",
            "8x8",
            "--out",
            "/dev/null",
        ][..],
        &["bench", "robot", "--frames", "1"][..],
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_lousa"))
            .args(args)
            .env("WGPU_BACKEND", "noop")
            .output()
            .expect("runs");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(3), "{args:?}: {stderr}");
        assert!(stderr.contains("no GPU adapter"), "{args:?}: {stderr}");
    }
}

#[test]
fn matrices_prints_the_shadow_chain_and_the_tracked_vertex() {
    let json = matrices_json("shadow", "light=2,4,-1&track=c8&step=3");
    assert_eq!(
        json["chains"][0]["factors"],
        serde_json::json!(["T(L)", "M", "T(−L)"])
    );
    let ids: Vec<&str> = json["matrices"]
        .as_array()
        .expect("array")
        .iter()
        .filter_map(|m| m["id"].as_str())
        .collect();
    assert_eq!(ids, ["T(−L)", "M", "T(L)", "S"]);
    // M has −1/y_l in row 4, column 2.
    assert_eq!(json["matrices"][1]["rows"][3][1], -0.25);
    // The tracked vertex: after the whole chain and ÷w it lies on the floor.
    let stages = json["vertex"].as_array().expect("array");
    assert_eq!(stages.len(), 4);
    let last = &stages[3]["divided"];
    assert!(last[1].as_f64().is_some_and(|y| y.abs() < 1e-5), "{last}");
    let facts = json["facts"].as_array().expect("array");
    assert_eq!(facts.len(), 2);
    assert_eq!(
        facts[0]["value"], facts[1]["value"],
        "chain and closed form disagree"
    );
}

#[test]
fn a_closed_pipe_ends_the_output_quietly() {
    // `lousa matrices robot | head -c1`: the reader is gone before the output is written.
    for args in [&["matrices", "robot"][..], &["lessons"][..]] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_lousa"))
            .args(args)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("starts");
        drop(child.stdout.take());
        let out = child.wait_with_output().expect("ends");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        assert_eq!(out.status.code(), Some(0), "{args:?}: {stderr}");
    }
}

/// A command that must succeed, as JSON.
fn json_of(args: &[&str]) -> serde_json::Value {
    let out = lousa(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("valid JSON")
}

#[test]
fn every_lesson_lists_exercises_and_each_prints_its_problem_and_judges_answers() {
    let lessons = String::from_utf8_lossy(&lousa(&["lessons"]).stdout).to_string();
    for lesson in lessons.lines().filter_map(|l| l.split('\t').next()) {
        let list = json_of(&["exercises", lesson, "--lang", "en"]);
        let list = list.as_array().expect("an array");
        assert!(list.len() >= 4, "{lesson}: {} exercises", list.len());
        let kinds: std::collections::BTreeSet<&str> =
            list.iter().filter_map(|e| e["kind"].as_str()).collect();
        assert!(kinds.len() >= 3, "{lesson}: kinds {kinds:?}");
        for entry in list {
            let id = entry["id"].as_str().expect("an id");
            assert!(entry["title"].as_str().is_some_and(|t| !t.is_empty()));
            let problem = json_of(&["exercise", lesson, id, "--seed", "17", "--lang", "en"]);
            for key in ["lesson", "id", "kind", "seed", "prompt", "given", "answer"] {
                assert!(
                    !problem[key].is_null(),
                    "{lesson}/{id}: no {key}: {problem}"
                );
            }
            assert_eq!(problem["seed"], 17);
            assert!(problem["given"].is_object());
            // The reference answer, given back, is right.
            let answer = problem["answer"].to_string();
            let verdict = json_of(&["exercise", lesson, id, "--seed", "17", "--answer", &answer]);
            assert_eq!(verdict["correct"], true, "{lesson}/{id}: {verdict}");
            assert!(verdict["mistake"].is_null());
            assert!(verdict["feedback"].as_str().is_some());
        }
    }
}

#[test]
fn exercise_errors_are_words_not_panics() {
    for args in [
        vec!["exercise", "shadow", "no_such", "--seed", "1"],
        vec!["exercise", "shadow", "x"],
        vec!["exercise", "shadow", "x", "--seed", "0"],
        vec!["exercises", "nowhere"],
        vec!["sheet", "shadow", "--seeds", "5..1", "--out", "/tmp/x.md"],
        vec![
            "sheet",
            "shadow",
            "--seeds",
            "1..9999",
            "--out",
            "/tmp/x.md",
        ],
    ] {
        let out = lousa(&args);
        assert!(!out.status.success(), "{args:?} succeeded");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !err.trim().is_empty() && !err.contains("panicked"),
            "{args:?}: {err}"
        );
    }
    // A malformed or mis-shaped answer is reported, not judged.
    let first = json_of(&["exercises", "shadow"]);
    let id = first[0]["id"].as_str().expect("an id").to_owned();
    for answer in ["not json", "[[1,2],[3]]", "\"words\""] {
        let out = lousa(&["exercise", "shadow", &id, "--seed", "1", "--answer", answer]);
        let text = String::from_utf8_lossy(&out.stdout);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !err.contains("panicked")
                && (!out.status.success() || text.contains("\"correct\": false")),
            "{answer}: {text} {err}"
        );
    }
}

#[test]
fn a_sheet_has_every_variant_and_its_answer_key_and_is_well_formed_latex() {
    let dir = std::env::temp_dir().join(format!("lousa-sheet-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp dir");
    let tex = dir.join("sheet.tex");
    let md = dir.join("sheet.md");
    for (path, lang) in [(&tex, "pt"), (&md, "en")] {
        let out = lousa(&[
            "sheet",
            "shadow",
            "--seeds",
            "1..3",
            "--out",
            path.to_str().expect("a path"),
            "--lang",
            lang,
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let text = std::fs::read_to_string(&tex).expect("the sheet");
    lousa::exercise::sheet::latex_is_well_formed(&text).expect("well-formed LaTeX");
    assert!(text.contains("Gabarito"));
    assert!(
        text.matches("(seed 2)").count() >= 4,
        "every exercise for seed 2"
    );
    let markdown = std::fs::read_to_string(&md).expect("the sheet");
    assert!(markdown.contains("# Answer key"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn every_lessons_sheet_compiles_with_pdflatex_in_both_languages() {
    // What a teacher does: `lousa sheet <lesson> --seeds 1..3 --out s.tex`, then pdflatex.
    // Any LaTeX error fails, and so does a character the fonts do not have (pdflatex only
    // warns about those, and the sheet would print with holes).
    let dir = std::env::temp_dir().join(format!("lousa-sheets-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp dir");
    let version = Command::new("pdflatex").arg("--version").output();
    assert!(
        version.is_ok_and(|o| o.status.success()),
        "pdflatex is missing: `cargo xtask install-deps` installs texlive-latex-base and \
         texlive-latex-recommended"
    );
    for lesson in lousa::lessons::registry() {
        for lang in ["pt", "en"] {
            let name = format!("{}-{lang}", lesson.id());
            let tex = dir.join(format!("{name}.tex"));
            let out = lousa(&[
                "sheet",
                lesson.id(),
                "--seeds",
                "1..3",
                "--out",
                tex.to_str().expect("a path"),
                "--lang",
                lang,
            ]);
            assert!(
                out.status.success(),
                "{name}: {}",
                String::from_utf8_lossy(&out.stderr)
            );
            let run = Command::new("pdflatex")
                .args(["-interaction=nonstopmode", "-halt-on-error"])
                .arg(format!("{name}.tex"))
                .current_dir(&dir)
                .output()
                .expect("pdflatex runs");
            let log = std::fs::read_to_string(dir.join(format!("{name}.log"))).unwrap_or_default();
            assert!(
                run.status.success(),
                "{name}: pdflatex failed:\n{}",
                String::from_utf8_lossy(&run.stdout)
            );
            for sign in ["Missing character", "not set up for use with LaTeX", "! "] {
                assert!(!log.contains(sign), "{name}: {sign:?} in the log:\n{log}");
            }
            assert!(dir.join(format!("{name}.pdf")).exists(), "{name}: no PDF");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn code_prints_either_flavour_and_writes_the_page() {
    let out = lousa(&["code", "frustum", "--state", "l=-1.5&r=0.5", "--lang", "en"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("glFrustum(-1.5, 0.5, -0.75, 0.75, 1.0, 6.0);"),
        "{text}"
    );
    assert!(text.contains("// = S · T · N"), "English comments: {text}");
    let out = lousa(&["code", "shading", "--flavor", "webgl2"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("const FRAGMENT_SHADER = `#version 300 es"),
        "{text}"
    );
    assert!(
        text.contains("// Phong: ilumina em cada fragmento"),
        "Portuguese comments: {text}"
    );
    let dir = std::env::temp_dir().join(format!("lousa-code-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a folder");
    let page = dir.join("shadow.html");
    let page_arg = page.to_string_lossy().into_owned();
    let out = lousa(&["code", "shadow", "--page", "--out", &page_arg]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let html = std::fs::read_to_string(&page).expect("the page");
    assert!(
        html.starts_with("<!doctype html>")
            && html.contains("function drawScene(gl, program, meshes)")
    );
    assert!(
        !html.contains("http://") && !html.contains("https://"),
        "the page fetches nothing"
    );
    let _ = std::fs::remove_dir_all(&dir);
    // `--page` needs `--out`; an unknown flavour or lesson is said so.
    assert_eq!(lousa(&["code", "shadow", "--page"]).status.code(), Some(2));
    assert_eq!(
        lousa(&["code", "shadow", "--flavor", "vulkan"])
            .status
            .code(),
        Some(2)
    );
    assert_eq!(lousa(&["code", "nope"]).status.code(), Some(1));
}
