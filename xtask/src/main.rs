//! `cargo xtask <task>`: build the web app, serve it, run every test, measure it.
//!
//! - `build-web [--dev]`  builds `dist/` (wasm + JS glue + page);
//! - `serve [--port N]`   builds and serves `dist/` on 127.0.0.1, printing the URL;
//! - `test [--skip-browser]` installs what the tests need, then runs fmt, the native tests
//!   (software GPU) and the web build — both compiled through clippy, so each build also
//!   lints — and the headless-Chromium tests;
//! - `lint`               clippy alone, native and wasm (what `test` checks, without tests);
//! - `measure`            wasm size (raw, gzip, brotli), bytes on the wire, time to the first
//!   drawn frame, and the bare eframe app of ../shared/floor beside them;
//! - `fuzz [--inputs N]`  N generated links through every lesson, then the monkey test.

use std::path::{Path, PathBuf};
use std::process::Command;

mod measure;
mod serve;
mod web;

use measure::{bench, measure};
use serve::serve;
use web::{build_web, build_web_with};

type Result<T = ()> = std::result::Result<T, String>;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("build-web") => build_web(!args.iter().any(|a| a == "--dev")).map(|_| ()),
        Some("serve") => serve(port_arg(&args)),
        Some("test") => test(args.iter().any(|a| a == "--skip-browser")),
        Some("lint") => lint(),
        Some("measure") => measure(),
        Some("install-deps") => install_deps(),
        Some("bench") => bench(),
        Some("fuzz") => fuzz(count_arg(&args, "--inputs").unwrap_or(1_000_000)),
        _ => {
            eprintln!("usage: cargo xtask <build-web [--dev] | serve [--port N] | test [--skip-browser] | lint | measure | bench | fuzz [--inputs N] | install-deps>");
            Err("no task given".to_owned())
        }
    };
    if let Err(message) = result {
        eprintln!("xtask: {message}");
        std::process::exit(1);
    }
}

fn count_arg(args: &[String], name: &str) -> Option<u64> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .and_then(|n| n.parse().ok())
}

fn port_arg(args: &[String]) -> u16 {
    args.iter()
        .position(|a| a == "--port")
        .and_then(|i| args.get(i + 1))
        .and_then(|p| p.parse().ok())
        .unwrap_or(8080)
}

/// The workspace this task runs in: the one cargo finds from the current folder (not the
/// one this binary was compiled in — with a `CARGO_TARGET_DIR` shared by two checkouts,
/// cargo may run one checkout's xtask binary in the other).
fn root() -> PathBuf {
    static ROOT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    ROOT.get_or_init(|| {
        let here = std::env::current_dir().unwrap_or_default();
        workspace_of(&here).unwrap_or(here)
    })
    .clone()
}

/// The folder of the cargo workspace `dir` is in.
fn workspace_of(dir: &Path) -> Option<PathBuf> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    Command::new(cargo)
        .args(["locate-project", "--workspace", "--message-format", "plain"])
        .current_dir(dir)
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map(|manifest| PathBuf::from(manifest.trim()))
        .and_then(|manifest| manifest.parent().map(Path::to_path_buf))
}

/// Where cargo puts what it builds: `CARGO_TARGET_DIR`, or `target/` in the workspace.
fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .filter(|p| !p.as_os_str().is_empty())
        .map_or_else(|| root().join("target"), |p| root().join(p))
}

/// Compiles the workspace's own crates through clippy, with every warning an error, while
/// cargo builds as usual: one build both lints and produces what the tests run (instead of
/// a separate `cargo clippy` that checks every dependency once more). Dependencies are
/// compiled by plain rustc, so their artifacts are shared with ordinary builds.
fn with_lints(command: &mut Command) -> &mut Command {
    command
        .env("RUSTC_WORKSPACE_WRAPPER", "clippy-driver")
        .env("CLIPPY_ARGS", "-Dwarnings__CLIPPY_HACKERY__")
}

fn cargo() -> Command {
    let mut command = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned()));
    command.current_dir(root());
    command
}

fn run(mut command: Command, what: &str) -> Result {
    eprintln!("xtask: {what}");
    let status = command.status().map_err(|e| format!("{what}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{what} failed ({status})"))
    }
}

fn have(program: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {program} >/dev/null 2>&1")])
        .status()
        .is_ok_and(|s| s.success())
}

/// Makes sure the Rust pieces the tasks need are installed: the wasm target, clippy and
/// rustfmt (`rust-toolchain.toml` names them, but rustup may be told not to auto-install).
fn ensure_rust_parts() -> Result {
    let installed = Command::new("rustup")
        .args(["target", "list", "--installed"])
        .current_dir(root())
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).into_owned())
        .unwrap_or_default();
    if !installed
        .lines()
        .any(|l| l.trim() == "wasm32-unknown-unknown")
    {
        let mut command = Command::new("rustup");
        command
            .args(["target", "add", "wasm32-unknown-unknown"])
            .current_dir(root());
        run(command, "adding the wasm32-unknown-unknown target")?;
    }
    for (tool, component) in [("clippy", "clippy"), ("fmt", "rustfmt")] {
        let works = cargo()
            .args([tool, "--version"])
            .output()
            .is_ok_and(|o| o.status.success());
        if !works {
            let mut command = Command::new("rustup");
            command
                .args(["component", "add", component])
                .current_dir(root());
            run(command, &format!("adding the {component} component"))?;
        }
    }
    Ok(())
}

/// Debian packages the tests need: a software Vulkan driver and a browser.
fn install_deps() -> Result {
    install_deps_and(&[])
}

/// [`install_deps`], and the Debian packages named in `extra` whose command is missing
/// (the command and the package have the same name).
fn install_deps_and(extra: &[&'static str]) -> Result {
    let lavapipe = std::fs::read_dir("/usr/share/vulkan/icd.d").is_ok_and(|mut d| {
        d.any(|e| e.is_ok_and(|e| e.file_name().to_string_lossy().starts_with("lvp")))
    });
    let mut missing = Vec::new();
    if !lavapipe {
        missing.extend(["mesa-vulkan-drivers", "libvulkan1"]);
    }
    if !have("chromium") {
        missing.push("chromium");
    }
    if !have("node") || !have("npm") {
        missing.extend(["nodejs", "npm"]);
    }
    // The sheets' test compiles them as a teacher would.
    if !have("pdflatex") {
        missing.extend(["texlive-latex-base", "texlive-latex-recommended"]);
    }
    // The Code panel's GLSL ES 3.00 is compiled by the Khronos reference compiler (naga's
    // GLSL front end takes only desktop GLSL 440+).
    if !have("glslangValidator") {
        missing.push("glslang-tools");
    }
    missing.extend(extra.iter().copied().filter(|tool| !have(tool)));
    if !missing.is_empty() {
        let sudo = if Command::new("id")
            .arg("-u")
            .output()
            .is_ok_and(|o| o.stdout.starts_with(b"0"))
        {
            ""
        } else {
            "sudo "
        };
        let script = format!(
            "{sudo}apt-get update -qq && DEBIAN_FRONTEND=noninteractive {sudo}apt-get install -y -qq {}",
            missing.join(" ")
        );
        let mut command = Command::new("sh");
        command.args(["-c", &script]);
        run(command, &format!("installing {}", missing.join(", ")))?;
    }
    let browser = root().join("tests/browser");
    if !browser.join("node_modules/playwright-core").exists()
        || !browser.join("node_modules/pngjs").exists()
    {
        let mut command = Command::new("npm");
        command
            .args(["ci", "--no-audit", "--no-fund"])
            .current_dir(&browser);
        run(command, "installing the browser-test packages (npm ci)")?;
    }
    Ok(())
}

fn test(skip_browser: bool) -> Result {
    install_deps()?;
    ensure_rust_parts()?;
    let mut fmt = cargo();
    fmt.args(["fmt", "--all", "--", "--check"]);
    run(fmt, "checking formatting")?;
    let mut tests = cargo();
    with_lints(&mut tests)
        .args(["test", "--workspace"])
        .env("LOUSA_SOFTWARE_GPU", "1")
        .env(
            "WGPU_BACKEND",
            std::env::var("WGPU_BACKEND").unwrap_or_else(|_| "vulkan".to_owned()),
        )
        .env(
            "XDG_RUNTIME_DIR",
            std::env::var("XDG_RUNTIME_DIR").unwrap_or_else(|_| "/tmp".to_owned()),
        );
    run(
        tests,
        "clippy and the native tests (math, links, UI, software-GPU rendering)",
    )?;
    if skip_browser {
        return Ok(());
    }
    eprintln!("xtask: clippy and the web build");
    build_web_with(true, true)?;
    let mut browser = Command::new("node");
    browser
        .arg("tests/browser/run.mjs")
        .arg("dist")
        // The native binary the tests above built writes the Code panel's pages.
        .env("LOUSA_BIN", target_dir().join("debug/lousa"))
        .current_dir(root());
    run(browser, "browser tests (headless Chromium, WebGL2)")
}

/// Clippy alone, for the native targets and the wasm library (what `test` lints as it
/// builds).
fn lint() -> Result {
    ensure_rust_parts()?;
    let mut clippy = cargo();
    clippy.args([
        "clippy",
        "--workspace",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ]);
    run(clippy, "clippy")?;
    let mut clippy_web = cargo();
    clippy_web.args([
        "clippy",
        "--lib",
        "--target",
        "wasm32-unknown-unknown",
        "--",
        "-D",
        "warnings",
    ]);
    run(clippy_web, "clippy (wasm)")
}

/// The links fuzzed (`lousa fuzz`, release build) with `inputs` generated inputs, the new
/// interesting ones added to the corpus the normal tests replay; then the monkey test with
/// 1 000 frames of random input per lesson.
fn fuzz(inputs: u64) -> Result {
    let mut build = cargo();
    build.args(["build", "--release", "--bin", "lousa"]);
    run(build, "building the native binary (release)")?;
    let seed = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(1, |d| d.as_secs());
    let mut command = Command::new(target_dir().join("release/lousa"));
    command.args([
        "fuzz",
        "--inputs",
        &inputs.to_string(),
        "--fuzz-seed",
        &seed.to_string(),
        "--corpus",
        "tests/fuzz/corpus.jsonl",
    ]);
    command.current_dir(root());
    run(command, &format!("{inputs} generated links (seed {seed})"))?;
    let mut monkey = cargo();
    monkey
        .args(["test", "--release", "--test", "monkey"])
        .env("LOUSA_MONKEY_FRAMES", "1000")
        .env("LOUSA_MONKEY_SEED", seed.to_string())
        .env("LOUSA_SOFTWARE_GPU", "1")
        .env(
            "XDG_RUNTIME_DIR",
            std::env::var("XDG_RUNTIME_DIR").unwrap_or_else(|_| "/tmp".to_owned()),
        );
    run(monkey, "the monkey test, 1 000 frames per lesson")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Run from another checkout, the tasks work on that checkout (the binary may have been
    /// compiled in this one).
    #[test]
    fn the_workspace_is_found_from_where_the_task_runs() {
        let other = std::env::temp_dir().join(format!("lousa-xtask-{}", std::process::id()));
        std::fs::create_dir_all(other.join("inner")).unwrap();
        std::fs::write(other.join("Cargo.toml"), "[workspace]\nmembers = []\n").unwrap();
        let found = workspace_of(&other.join("inner")).map(|p| p.canonicalize().ok());
        assert_eq!(found, Some(other.canonicalize().ok()));
        let _ = std::fs::remove_dir_all(&other);
    }
}
