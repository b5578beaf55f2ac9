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
use std::time::Instant;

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

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default()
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

/// Builds the browser app into `dist/` and returns the path of the wasm file.
fn build_web(release: bool) -> Result<PathBuf> {
    build_web_with(release, false)
}

/// [`build_web`], optionally linting the crate as it is compiled (see [`with_lints`]).
fn build_web_with(release: bool, lints: bool) -> Result<PathBuf> {
    ensure_rust_parts()?;
    let started = Instant::now();
    let profile = if release { "wasm-release" } else { "dev" };
    let mut command = cargo();
    // `cargo rustc --crate-type cdylib` applies LTO to the cdylib, which a plain
    // `cargo build` of a `["cdylib", "rlib"]` crate silently does not.
    command.args([
        "rustc",
        "--lib",
        "--package",
        "lousa",
        "--target",
        "wasm32-unknown-unknown",
        "--profile",
        profile,
        "--crate-type",
        "cdylib",
    ]);
    if lints {
        with_lints(&mut command);
    }
    run(command, &format!("compiling the wasm module ({profile})"))?;
    let dir = if release { "wasm-release" } else { "debug" };
    let wasm = target_dir()
        .join("wasm32-unknown-unknown")
        .join(dir)
        .join("lousa.wasm");
    let dist = root().join("dist");
    let _ = std::fs::remove_dir_all(&dist);
    std::fs::create_dir_all(dist.join("web")).map_err(|e| e.to_string())?;
    let mut bindgen = wasm_bindgen_cli_support::Bindgen::new();
    bindgen
        .input_path(&wasm)
        .web(true)
        .map_err(|e| e.to_string())?
        // Without this the generated `init()` has no default wasm URL.
        .omit_default_module_path(false)
        // LOUSA_KEEP_NAMES=1 keeps the function names, for a browser profile of the release build.
        .remove_name_section(release && std::env::var_os("LOUSA_KEEP_NAMES").is_none())
        .remove_producers_section(true)
        .typescript(false)
        .generate(&dist)
        .map_err(|e| format!("wasm-bindgen: {e}"))?;
    std::fs::copy(root().join("index.html"), dist.join("index.html")).map_err(|e| e.to_string())?;
    for entry in std::fs::read_dir(root().join("web"))
        .map_err(|e| e.to_string())?
        .flatten()
    {
        std::fs::copy(entry.path(), dist.join("web").join(entry.file_name()))
            .map_err(|e| e.to_string())?;
    }
    let wasm = fingerprint(&dist)?;
    compress_all(&dist)?;
    eprintln!(
        "xtask: dist/ ready in {:.0} s",
        started.elapsed().as_secs_f64()
    );
    Ok(wasm)
}

/// A short content hash (FNV-1a, 64 bits) for file names: a new build's files get new
/// names, so every file but the page and the service worker can be cached for ever.
fn content_hash(bytes: &[u8]) -> String {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for byte in bytes {
        hash ^= u64::from(*byte);
        hash = hash.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{hash:016x}")[..12].to_owned()
}

/// `name.ext` → `name.<hash>.ext`.
fn hashed_name(name: &str, hash: &str) -> String {
    match name.rsplit_once('.') {
        Some((stem, ext)) => format!("{stem}.{hash}.{ext}"),
        None => format!("{name}.{hash}"),
    }
}

fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))
}

fn write(path: &Path, bytes: &[u8]) -> Result {
    std::fs::write(path, bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// Writes `text` (with `from` replaced by `to`, which must occur) under a hashed name
/// beside `path`, removes `path`, and returns the new file name.
fn rewrite_hashed(path: &Path, text: &str) -> Result<String> {
    let name = path
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or("a file without a name")?;
    let hashed = hashed_name(name, &content_hash(text.as_bytes()));
    let dir = path.parent().ok_or("a file without a folder")?;
    write(&dir.join(&hashed), text.as_bytes())?;
    std::fs::remove_file(path).map_err(|e| e.to_string())?;
    Ok(hashed)
}

fn replace_once(text: &str, from: &str, to: &str, file: &str) -> Result<String> {
    if text.contains(from) {
        Ok(text.replace(from, to))
    } else {
        Err(format!("{file} no longer mentions {from}"))
    }
}

/// Content-hashed names for the wasm, the JS glue, the boot script and the style sheet
/// (each reference rewritten), and the service worker filled in with the build's id and
/// files. Returns the wasm's path.
fn fingerprint(dist: &Path) -> Result<PathBuf> {
    let wasm_bytes = std::fs::read(dist.join("lousa_bg.wasm")).map_err(|e| e.to_string())?;
    let wasm_name = hashed_name("lousa_bg.wasm", &content_hash(&wasm_bytes));
    std::fs::rename(dist.join("lousa_bg.wasm"), dist.join(&wasm_name))
        .map_err(|e| e.to_string())?;
    let js = read_text(&dist.join("lousa.js"))?;
    let js = replace_once(&js, "lousa_bg.wasm", &wasm_name, "lousa.js")?;
    let js_name = rewrite_hashed(&dist.join("lousa.js"), &js)?;
    let boot = read_text(&dist.join("web/boot.js"))?;
    let boot = replace_once(
        &boot,
        "\"../lousa.js\"",
        &format!("\"../{js_name}\""),
        "boot.js",
    )?;
    let boot_name = rewrite_hashed(&dist.join("web/boot.js"), &boot)?;
    let css = read_text(&dist.join("web/lousa.css"))?;
    let css_name = rewrite_hashed(&dist.join("web/lousa.css"), &css)?;
    let page = read_text(&dist.join("index.html"))?;
    let page = replace_once(
        &page,
        "web/boot.js",
        &format!("web/{boot_name}"),
        "index.html",
    )?;
    let page = replace_once(
        &page,
        "web/lousa.css",
        &format!("web/{css_name}"),
        "index.html",
    )?;
    let page = replace_once(
        &page,
        "\"lousa.js\"",
        &format!("\"{js_name}\""),
        "index.html",
    )?;
    let page = replace_once(
        &page,
        "\"lousa_bg.wasm\"",
        &format!("\"{wasm_name}\""),
        "index.html",
    )?;
    write(&dist.join("index.html"), page.as_bytes())?;
    // The manifest and the worker live at the root: the worker's scope is its folder.
    std::fs::rename(
        dist.join("web/manifest.webmanifest"),
        dist.join("manifest.webmanifest"),
    )
    .map_err(|e| e.to_string())?;
    let files = [
        js_name.clone(),
        wasm_name.clone(),
        format!("web/{boot_name}"),
        format!("web/{css_name}"),
        "web/favicon.svg".to_owned(),
        "web/icon-192.png".to_owned(),
        "web/icon-512.png".to_owned(),
        "manifest.webmanifest".to_owned(),
    ];
    let build = content_hash(files.join(" ").as_bytes());
    let list = format!(
        "[{}]",
        files
            .iter()
            .map(|f| format!("\"{f}\""))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let worker = read_text(&dist.join("web/sw.js"))?;
    let worker = replace_once(&worker, "__LOUSA_BUILD__", &build, "sw.js")?;
    let worker = replace_once(&worker, "__LOUSA_FILES__", &list, "sw.js")?;
    write(&dist.join("sw.js"), worker.as_bytes())?;
    std::fs::remove_file(dist.join("web/sw.js")).map_err(|e| e.to_string())?;
    Ok(dist.join(wasm_name))
}

/// Whether a file name carries a content hash (`name.<12 hex>.ext`).
fn is_hashed(name: &str) -> bool {
    let parts: Vec<&str> = name.split('.').collect();
    parts.len() >= 3
        && parts[parts.len() - 2].len() == 12
        && parts[parts.len() - 2]
            .chars()
            .all(|c| c.is_ascii_hexdigit())
}

/// Every file of `dir` (recursively).
fn files_in(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    if let Ok(entries) = std::fs::read_dir(dir) {
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                out.extend(files_in(&path));
            } else {
                out.push(path);
            }
        }
    }
    out
}

fn gzip(data: &[u8]) -> Result<Vec<u8>> {
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    std::io::Write::write_all(&mut gz, data).map_err(|e| e.to_string())?;
    gz.finish().map_err(|e| e.to_string())
}

fn brotli_best(data: &[u8]) -> Result<Vec<u8>> {
    let mut br = Vec::new();
    let params = brotli::enc::BrotliEncoderParams {
        quality: 11,
        lgwin: 22,
        ..Default::default()
    };
    brotli::BrotliCompress(&mut &data[..], &mut br, &params).map_err(|e| e.to_string())?;
    Ok(br)
}

/// `<file>.br` and `<file>.gz` beside every file, for servers that send them as they are.
fn compress_all(dist: &Path) -> Result {
    for path in files_in(dist) {
        let data = std::fs::read(&path).map_err(|e| e.to_string())?;
        let name = path.display().to_string();
        write(Path::new(&format!("{name}.br")), &brotli_best(&data)?)?;
        write(Path::new(&format!("{name}.gz")), &gzip(&data)?)?;
    }
    Ok(())
}

fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js" | "mjs") => "text/javascript; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("css") => "text/css; charset=utf-8",
        Some("png") => "image/png",
        Some("svg") => "image/svg+xml",
        Some("webmanifest") => "application/manifest+json",
        _ => "application/octet-stream",
    }
}

fn serve(port: u16) -> Result {
    build_web(true)?;
    let dist = root().join("dist");
    let (server, port) = (port..port.saturating_add(20))
        .find_map(|p| {
            tiny_http::Server::http(("127.0.0.1", p))
                .ok()
                .map(|s| (s, p))
        })
        .ok_or("no free port")?;
    println!("Lousa is served at http://127.0.0.1:{port}/  (Ctrl-C to stop)");
    println!("Example link: http://127.0.0.1:{port}/#perspective?d=-2&p=1,0.5,-4&step=2");
    for request in server.incoming_requests() {
        let response = respond(&dist, &request);
        let _ = request.respond(response);
    }
    Ok(())
}

fn header(name: &str, value: &str) -> Option<tiny_http::Header> {
    tiny_http::Header::from_bytes(name.as_bytes(), value.as_bytes()).ok()
}

/// What the server sends for a request: the file in the compressed form the browser accepts
/// (brotli, then gzip), its type, and how long it may be cached (for ever for files named by
/// their content, revalidated every time for the page, the worker and the rest).
fn respond(
    dist: &Path,
    request: &tiny_http::Request,
) -> tiny_http::Response<std::io::Cursor<Vec<u8>>> {
    let url = request
        .url()
        .split(['?', '#'])
        .next()
        .unwrap_or("/")
        .to_owned();
    let relative = url.trim_start_matches('/');
    let relative = if relative.is_empty() || relative.ends_with('/') {
        format!("{relative}index.html")
    } else {
        relative.to_owned()
    };
    let path = dist.join(&relative);
    let inside = path
        .canonicalize()
        .ok()
        .zip(dist.canonicalize().ok())
        .is_some_and(|(p, d)| p.starts_with(d));
    if !inside || !path.is_file() {
        return tiny_http::Response::from_string("not found").with_status_code(404);
    }
    let accepts = request
        .headers()
        .iter()
        .find(|h| h.field.equiv("Accept-Encoding"))
        .map(|h| h.value.as_str().to_owned())
        .unwrap_or_default();
    let encodings = [("br", ".br"), ("gzip", ".gz")];
    let chosen = encodings.iter().find(|(name, suffix)| {
        accepts
            .split(',')
            .any(|a| a.trim().split(';').next() == Some(name))
            && Path::new(&format!("{}{suffix}", path.display())).is_file()
    });
    let (bytes, encoding) = match chosen {
        Some((name, suffix)) => (
            std::fs::read(format!("{}{suffix}", path.display())).ok(),
            Some(*name),
        ),
        None => (std::fs::read(&path).ok(), None),
    };
    let Some(bytes) = bytes else {
        return tiny_http::Response::from_string("not found").with_status_code(404);
    };
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    let cache = if is_hashed(name) {
        "public, max-age=31536000, immutable"
    } else {
        "no-cache"
    };
    let mut response = tiny_http::Response::from_data(bytes);
    for h in [
        header("Content-Type", content_type(&path)),
        header("Cache-Control", cache),
        header("Vary", "Accept-Encoding"),
        encoding.and_then(|e| header("Content-Encoding", e)),
    ]
    .into_iter()
    .flatten()
    {
        response.add_header(h);
    }
    response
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

/// Frame cost of the lessons' main views, natively (release build, any adapter; set
/// `WGPU_BACKEND` to choose), including the shading lesson at every subdivision level.
fn bench() -> Result {
    let mut build = cargo();
    build.args(["build", "--release", "--bin", "lousa"]);
    run(build, "building the native binary (release)")?;
    let binary = target_dir().join("release/lousa");
    let mut cases: Vec<(String, String)> = vec![
        ("perspective".to_owned(), String::new()),
        ("shadow".to_owned(), "n=1".to_owned()),
        ("shadow".to_owned(), "n=16".to_owned()),
        ("shadow".to_owned(), "n=64".to_owned()),
    ];
    for level in 0..=7 {
        cases.push(("shading".to_owned(), format!("level={level}")));
    }
    for (lesson, state) in cases {
        let mut command = Command::new(&binary);
        command.args([
            "bench", &lesson, "--state", &state, "--size", "1280x720", "--frames", "30",
        ]);
        run(command, &format!("bench {lesson} {state}"))?;
    }
    bench_particles(&binary)
}

/// The particles' field of the speed target: gravity, two attractors and drag.
const BENCH_FIELD: &str = "spring=0&gravity=1&att=2&drag=1&emit=box&es=4&speed=1";

/// ns per particle-step of every integrator at 10k, 100k and 1M particles: natively on one
/// core, then in headless Chromium (the release wasm); and the GPU step where the adapter
/// computes.
fn bench_particles(binary: &Path) -> Result {
    println!("particles, CPU step on one core (native):");
    for integrator in ["euler", "symplectic", "verlet", "rk4"] {
        for (count, steps) in [(10_000, 400), (100_000, 60), (1_000_000, 8)] {
            let state = format!("{BENCH_FIELD}&int={integrator}&n={count}");
            let mut command = Command::new(binary);
            command.args(["bench", "particles", "--state", &state, "--json"]);
            command.args(["--steps", &steps.to_string()]);
            run(command, &format!("bench particles {state}"))?;
        }
    }
    let mut gpu = Command::new(binary);
    gpu.args([
        "bench",
        "particles",
        "--state",
        &format!("{BENCH_FIELD}&int=symplectic&n=1000000"),
        "--json",
        "--gpu",
        "--steps",
        "20",
    ]);
    if let Err(e) = run(gpu, "particles, GPU step") {
        println!("(no GPU step: {e})");
    }
    build_web(true)?;
    install_deps()?;
    println!("particles, CPU step in headless Chromium (wasm):");
    let mut browser = Command::new("node");
    browser
        .args(["tests/browser/bench.mjs", "dist", BENCH_FIELD])
        .current_dir(root());
    run(browser, "particles in headless Chromium")
}

fn measure() -> Result {
    let wasm = build_web(true)?;
    let bytes = std::fs::read(&wasm).map_err(|e| e.to_string())?;
    let js_path = files_in(&root().join("dist"))
        .into_iter()
        .find(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with("lousa."))
                && p.extension().is_some_and(|e| e == "js")
        })
        .ok_or("no lousa.<hash>.js in dist/")?;
    let js = std::fs::read(js_path).map_err(|e| e.to_string())?;
    for (name, data) in [("lousa_bg.wasm", &bytes), ("lousa.js", &js)] {
        println!(
            "{name}: raw {:.2} MB, gzip -9 {:.2} MB, brotli 11 {:.2} MB",
            data.len() as f64 / 1e6,
            gzip(data)?.len() as f64 / 1e6,
            brotli_best(data)?.len() as f64 / 1e6
        );
    }
    // The floor's size script compresses with the `brotli` command.
    install_deps_and(&["brotli"])?;
    // Served as `cargo xtask serve` serves it: the bytes a student downloads.
    let server = tiny_http::Server::http(("127.0.0.1", 0)).map_err(|e| e.to_string())?;
    let port = server
        .server_addr()
        .to_ip()
        .map(|a| a.port())
        .ok_or("no port")?;
    let dist = root().join("dist");
    std::thread::spawn(move || {
        for request in server.incoming_requests() {
            let response = respond(&dist, &request);
            let _ = request.respond(response);
        }
    });
    let mut wire = Command::new("node");
    wire.args([
        "tests/browser/wire.mjs",
        &format!("http://127.0.0.1:{port}/"),
    ])
    .current_dir(root());
    run(wire, "bytes on the wire (cold and warm load)")?;
    let mut browser = Command::new("node");
    browser
        .args(["tests/browser/run.mjs", "dist", "--measure"])
        .current_dir(root());
    run(browser, "time to first frame in headless Chromium")?;
    floor_comparison()
}

/// The budget: this build against the bare eframe + wgpu app in ../shared/floor (its
/// scripts measure both side by side), where that folder exists.
fn floor_comparison() -> Result {
    let floor = root().join("../shared/floor");
    if !floor.join("measure-size.sh").is_file() {
        println!("(no ../shared/floor here: the comparison with the bare eframe app is skipped)");
        return Ok(());
    }
    let dist = root().join("dist");
    for script in ["measure-size.sh", "first-frame.sh"] {
        let mut command = Command::new("bash");
        // A target folder of its own: the floor is another workspace, and sharing ours
        // would only make the two wait for each other's lock.
        command
            .arg(floor.join(script))
            .arg(&dist)
            .current_dir(&floor)
            .env("CARGO_TARGET_DIR", target_dir().join("floor"));
        run(command, &format!("{script} (Lousa against the bare app)"))?;
    }
    Ok(())
}
