//! `bench` and `measure`: frame and step timings, the download's size, the first frame, and
//! the same beside the bare eframe app of ../shared/floor.

use crate::serve::respond;
use crate::web::{brotli_best, files_in, gzip};
use std::path::Path;
use std::process::Command;

use crate::web::build_web;
use crate::{cargo, install_deps, install_deps_and, root, run, target_dir, Result};

/// Frame cost of the lessons' main views, natively (release build, any adapter; set
/// `WGPU_BACKEND` to choose), including the shading lesson at every subdivision level.
pub fn bench() -> Result {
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
pub fn bench_particles(binary: &Path) -> Result {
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

pub fn measure() -> Result {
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
pub fn floor_comparison() -> Result {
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
