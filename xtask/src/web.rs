//! `build-web`: the wasm and its glue, the page, content-hashed names, `.br`/`.gz`, the
//! service worker.

use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::{cargo, ensure_rust_parts, root, run, target_dir, with_lints, Result};

/// Builds the browser app into `dist/` and returns the path of the wasm file.
pub fn build_web(release: bool) -> Result<PathBuf> {
    build_web_with(release, false)
}

/// [`build_web`], optionally linting the crate as it is compiled (see [`with_lints`]).
pub fn build_web_with(release: bool, lints: bool) -> Result<PathBuf> {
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
pub fn content_hash(bytes: &[u8]) -> String {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for byte in bytes {
        hash ^= u64::from(*byte);
        hash = hash.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{hash:016x}")[..12].to_owned()
}

/// `name.ext` → `name.<hash>.ext`.
pub fn hashed_name(name: &str, hash: &str) -> String {
    match name.rsplit_once('.') {
        Some((stem, ext)) => format!("{stem}.{hash}.{ext}"),
        None => format!("{name}.{hash}"),
    }
}

pub fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))
}

pub fn write(path: &Path, bytes: &[u8]) -> Result {
    std::fs::write(path, bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// Writes `text` (with `from` replaced by `to`, which must occur) under a hashed name
/// beside `path`, removes `path`, and returns the new file name.
pub fn rewrite_hashed(path: &Path, text: &str) -> Result<String> {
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

pub fn replace_once(text: &str, from: &str, to: &str, file: &str) -> Result<String> {
    if text.contains(from) {
        Ok(text.replace(from, to))
    } else {
        Err(format!("{file} no longer mentions {from}"))
    }
}

/// Content-hashed names for the wasm, the JS glue, the boot script and the style sheet
/// (each reference rewritten), and the service worker filled in with the build's id and
/// files. Returns the wasm's path.
pub fn fingerprint(dist: &Path) -> Result<PathBuf> {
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
pub fn is_hashed(name: &str) -> bool {
    let parts: Vec<&str> = name.split('.').collect();
    parts.len() >= 3
        && parts[parts.len() - 2].len() == 12
        && parts[parts.len() - 2]
            .chars()
            .all(|c| c.is_ascii_hexdigit())
}

/// Every file of `dir` (recursively).
pub fn files_in(dir: &Path) -> Vec<PathBuf> {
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

pub fn gzip(data: &[u8]) -> Result<Vec<u8>> {
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    std::io::Write::write_all(&mut gz, data).map_err(|e| e.to_string())?;
    gz.finish().map_err(|e| e.to_string())
}

pub fn brotli_best(data: &[u8]) -> Result<Vec<u8>> {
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
pub fn compress_all(dist: &Path) -> Result {
    for path in files_in(dist) {
        let data = std::fs::read(&path).map_err(|e| e.to_string())?;
        let name = path.display().to_string();
        write(Path::new(&format!("{name}.br")), &brotli_best(&data)?)?;
        write(Path::new(&format!("{name}.gz")), &gzip(&data)?)?;
    }
    Ok(())
}
