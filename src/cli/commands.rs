//! What each command does: the JSON, the pictures, the sheets and the timings the command
//! line prints or writes (the app's own code, so what a teacher gets is what the app shows).

use crate::app::link::AppLink;
use crate::i18n::{tr, warning_text, Language};
use crate::lesson::Lesson;
use crate::lesson::State;
use crate::lessons::registry;
use crate::math::rows_of;
use crate::report::camera_entries;
use crate::url_state::Warning;

use super::CliError;
use crate::render::RenderError;

/// The lesson list, one `id<TAB>title` line each.
pub fn lessons_text(lang: Language) -> String {
    registry().iter().fold(String::new(), |mut text, lesson| {
        text.push_str(lesson.id());
        text.push('\t');
        text.push_str(&lesson.title(lang));
        text.push('\n');
        text
    })
}

/// A lesson (by id) in the given state, with what could not be used of the state.
fn lesson_in_state(
    lesson_id: &str,
    state: &str,
) -> Result<(Box<dyn Lesson>, Vec<Warning>), CliError> {
    let mut lessons = registry();
    if !lessons.iter().any(|l| l.id() == lesson_id) {
        return Err(CliError::Input(format!(
            "unknown lesson {lesson_id}; try `lousa lessons`"
        )));
    }
    let (link, mut warnings) = AppLink::parse(&format!("#{lesson_id}?{state}"));
    let opened = link.open(&mut lessons);
    warnings.extend(opened.warnings);
    let mut lesson = lessons.swap_remove(opened.index);
    settle_in_time(lesson.as_mut());
    Ok((lesson, warnings))
}

/// A lesson by id with its exercises, or the error the command prints.
fn lesson_with_exercises(lesson_id: &str) -> Result<Box<dyn Lesson>, CliError> {
    let mut lessons = registry();
    let index = lessons
        .iter()
        .position(|l| l.id() == lesson_id)
        .ok_or_else(|| {
            CliError::Input(format!("unknown lesson {lesson_id}; try `lousa lessons`"))
        })?;
    Ok(lessons.swap_remove(index))
}

/// `exercises <lesson>`: `[{"id","kind","title"}]`.
pub fn exercises_json(lesson_id: &str, lang: Language) -> Result<serde_json::Value, CliError> {
    let lesson = lesson_with_exercises(lesson_id)?;
    let text = lesson.text(lang);
    Ok(serde_json::Value::Array(
        lesson
            .exercises()
            .iter()
            .map(|s| serde_json::json!({"id": s.id, "kind": s.kind.code(), "title": text.get(&s.title_key())}))
            .collect(),
    ))
}

/// `exercise <lesson> <id> --seed N`: the problem and its answer; with `answer`, the
/// verdict `{"correct","mistake","feedback"}` of the app's own checker.
pub fn exercise_json(
    lesson_id: &str,
    id: &str,
    seed: u32,
    lang: Language,
    answer: Option<&str>,
) -> Result<serde_json::Value, CliError> {
    use serde_json::json;
    let lesson = lesson_with_exercises(lesson_id)?;
    let ids: Vec<&str> = lesson.exercises().iter().map(|s| s.id).collect();
    let spec = crate::exercise::find(lesson.exercises(), id).ok_or_else(|| {
        CliError::Input(format!(
            "unknown exercise {id}; {lesson_id} has: {}",
            ids.join(", ")
        ))
    })?;
    let problem = spec.problem(seed, lesson.text(lang));
    if let Some(answer) = answer {
        let value: serde_json::Value = serde_json::from_str(answer)
            .map_err(|e| CliError::Input(format!("--answer is not JSON: {e}")))?;
        let answer = problem.parse_answer(&value).map_err(CliError::Input)?;
        let verdict = crate::exercise::check(&problem, &answer, lang);
        return Ok(json!({
            "correct": verdict.correct,
            "mistake": verdict.mistake,
            "feedback": verdict.feedback,
        }));
    }
    let given: serde_json::Map<String, serde_json::Value> = problem
        .given
        .iter()
        .map(|(name, g)| (name.clone(), crate::exercise::given_json(g)))
        .collect();
    Ok(json!({
        "lesson": lesson_id,
        "id": spec.id,
        "kind": spec.kind.code(),
        "seed": seed,
        "prompt": problem.prompt,
        "given": given,
        "answer": problem.reference_json(),
    }))
}

/// `sheet <lesson>`: every exercise for every seed, and the answer key; returns the text.
pub fn sheet_text(
    lesson_id: &str,
    seeds: std::ops::RangeInclusive<u32>,
    lang: Language,
    format: crate::exercise::sheet::Format,
) -> Result<String, CliError> {
    let lesson = lesson_with_exercises(lesson_id)?;
    if lesson.exercises().is_empty() {
        return Err(CliError::Input(format!("{lesson_id} has no exercises")));
    }
    let text = lesson.text(lang);
    let mut entries = Vec::new();
    for seed in seeds {
        for spec in lesson.exercises() {
            entries.push(crate::exercise::sheet::Entry {
                exercise_title: text.get(&spec.title_key()).to_owned(),
                seed,
                problem: spec.problem(seed, text),
            });
        }
    }
    let title = format!("{} — {}", lesson.title(lang), tr(lang, "exercises"));
    Ok(crate::exercise::sheet::write(
        &title,
        tr(lang, "sheet_answer_key"),
        &entries,
        format,
        lang,
    ))
}

/// Lets a lesson finish what it does over frames in the app (the particles take a link's
/// steps so), without waiting for real time; an endless animation stops after a bound.
pub fn settle_in_time(lesson: &mut dyn Lesson) {
    for _ in 0..100_000 {
        if !lesson.tick(0.0) {
            break;
        }
    }
}

/// Times the particles' step in `state` as the JSON `bench particles --json` prints: the CPU
/// step on this thread, or (`gpu`) the compute shader on the GPU adapter.
pub fn simulation_bench_json(
    state: &str,
    steps: u32,
    gpu: bool,
) -> Result<serde_json::Value, CliError> {
    let mut lesson = crate::lessons::particles::Particles::default();
    let warnings = lesson.load_state(state);
    for w in &warnings {
        eprintln!("warning: {}", warning_text(Language::En, w));
    }
    let bench = crate::lessons::particles::bench::time_steps;
    let timing = if gpu {
        gpu_step_timing(lesson.config(), steps)?
    } else {
        bench(lesson.config(), steps)
    };
    Ok(serde_json::to_value(timing).unwrap_or_default())
}

/// The compute shader's step: milliseconds per step on the headless adapter (best of three
/// rounds of `steps` steps, waiting for the GPU each round).
fn gpu_step_timing(
    config: &crate::lessons::particles::state::Config,
    steps: u32,
) -> Result<crate::lessons::particles::bench::StepTiming, CliError> {
    use crate::lessons::particles::cloud::Cloud;
    use crate::lessons::particles::gpu_params::{
        params_bytes, ENTRY_POINT, STEP_WGSL, WORKGROUP_SIZE,
    };
    use crate::render::compute::{ColumnCompute, Columns};
    let gpu = crate::render::headless::HeadlessGpu::new()?;
    let cloud = Cloud::emit(&config.emitter(), config.seed_u32(), config.count);
    let params = params_bytes(
        &config.field(),
        Some(&config.emitter()),
        config.integrator,
        config.dt,
        config.seed_u32(),
        u32::try_from(cloud.len())
            .map_err(|_| CliError::Compute("too many particles".to_owned()))?,
    );
    let compute = ColumnCompute::new(
        &gpu.device,
        STEP_WGSL,
        ENTRY_POINT,
        WORKGROUP_SIZE,
        &params,
        &Columns {
            floats: [
                &cloud.x, &cloud.y, &cloud.z, &cloud.vx, &cloud.vy, &cloud.vz, &cloud.age,
            ],
            generation: &cloud.generation,
        },
    )
    .map_err(CliError::Compute)?;
    let steps = steps.max(1);
    let run = |steps: u32| -> Result<f64, CliError> {
        let started = std::time::Instant::now();
        let mut encoder = gpu
            .device
            .create_command_encoder(&egui_wgpu::wgpu::CommandEncoderDescriptor::default());
        compute.record(&mut encoder, steps);
        gpu.queue.submit([encoder.finish()]);
        gpu.device
            .poll(egui_wgpu::wgpu::PollType::Wait {
                submission_index: None,
                timeout: Some(std::time::Duration::from_mins(1)),
            })
            .map_err(RenderError::from)?;
        Ok(started.elapsed().as_secs_f64())
    };
    run(1)?;
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        best = best.min(run(steps)?);
    }
    eprintln!(
        "GPU step on {}: {:.3} ms per step",
        gpu.adapter_info.name,
        best * 1e3 / f64::from(steps)
    );
    Ok(crate::lessons::particles::bench::StepTiming {
        integrator: config.integrator.code(),
        particles: config.count,
        steps,
        ns_per_particle_step: best * 1e9 / (config.count.max(1) as f64 * f64::from(steps)),
    })
}

/// The `matrices` JSON for a lesson and state. Errors on an unknown lesson id.
/// The code of a lesson's state in `flavor` (`size`: the world view's, for its aspect), or
/// with `page` the standalone page; a warning about the state goes to stderr.
pub fn code_text(
    lesson_id: &str,
    state: &str,
    flavor: crate::code::Flavor,
    lang: Language,
    size: [u32; 2],
    page: bool,
) -> Result<String, CliError> {
    let (lesson, warnings) = lesson_in_state(lesson_id, state)?;
    for warning in &warnings {
        eprintln!("{}", warning_text(lang, warning));
    }
    let aspect = size[0] as f32 / size[1].max(1) as f32;
    Ok(if page {
        crate::code::page::lesson_page(lesson.as_ref(), lang, aspect)
    } else {
        lesson.code(flavor, lang, aspect).text()
    })
}

pub fn matrices_json(
    lesson_id: &str,
    state: &str,
    lang: Language,
    size: [u32; 2],
) -> Result<serde_json::Value, CliError> {
    let (mut lesson, warnings) = lesson_in_state(lesson_id, state)?;
    let report = lesson.report(lang);
    let warnings: Vec<String> = warnings.iter().map(|w| warning_text(lang, w)).collect();
    let mut json = report.to_json(lesson.id(), &lesson.state_query(), &warnings);
    let aspect = size[0] as f32 / size[1].max(1) as f32;
    let scene = lesson.scene(lang);
    let views: Vec<serde_json::Value> = lesson
        .views(lang)
        .iter()
        .map(|view| {
            let entries = camera_entries(view, aspect, lang);
            let shown = |layers: u32| layers & view.layers != 0;
            let models: Vec<_> = scene
                .meshes
                .iter()
                .filter(|m| shown(m.layers))
                .map(|m| rows_of(&m.world_from_object))
                .collect();
            let shadow_models: Vec<_> = scene
                .shadows
                .iter()
                .filter(|s| shown(s.layers))
                .map(|s| rows_of(&(s.shadow_from_world * s.world_from_object)))
                .collect();
            serde_json::json!({
                "models": models,
                "shadow_models": shadow_models,
                "id": view.id,
                "title": view.title,
                "aspect": aspect,
                "matrices": entries.iter().map(|m| serde_json::json!({
                    "id": m.id, "name": m.name, "symbolic": m.symbolic,
                    "rows": m.value.as_ref().ok().map(rows_of),
                })).collect::<Vec<_>>(),
                "uploaded_rows": rows_of(&view.camera.gpu_clip_from_world(aspect)),
            })
        })
        .collect();
    json["views"] = serde_json::Value::Array(views);
    Ok(json)
}

/// Renders a lesson view to a PNG file. Returns a line describing what was done.
pub fn render_png(
    lesson_id: &str,
    state: &str,
    view_id: Option<&str>,
    size: [u32; 2],
    out: &str,
) -> Result<String, CliError> {
    let picture = render_picture(lesson_id, state, view_id, size)?;
    let bytes = picture.encode_png()?;
    std::fs::write(out, bytes).map_err(CliError::file(out))?;
    Ok(format!("wrote {out} ({}x{})", size[0], size[1]))
}

/// The lesson in `state`, its scene and the chosen view (the first one by default).
fn scene_and_view(
    lesson_id: &str,
    state: &str,
    view_id: Option<&str>,
) -> Result<(Box<dyn Lesson>, crate::scene::Scene, crate::scene::View), CliError> {
    let (lesson, warnings) = lesson_in_state(lesson_id, state)?;
    for w in &warnings {
        eprintln!("warning: {}", warning_text(Language::En, w));
    }
    let views = lesson.views(Language::Pt);
    let ids: Vec<&str> = views.iter().map(|v| v.id).collect();
    let message = format!("no such view; this lesson has: {}", ids.join(", "));
    let view = match view_id {
        None => views.into_iter().next(),
        Some(id) => views.into_iter().find(|v| v.id == id),
    }
    .ok_or(CliError::Input(message))?;
    let scene = lesson.scene(Language::Pt);
    Ok((lesson, scene, view))
}

/// Times the rendering of a lesson view; returns a report line.
pub fn bench(
    lesson_id: &str,
    state: &str,
    view_id: Option<&str>,
    size: [u32; 2],
    frames: usize,
) -> Result<String, CliError> {
    let (lesson, scene, view) = scene_and_view(lesson_id, state, view_id)?;
    let mut gpu = crate::render::headless::HeadlessGpu::new()?;
    let mut times = gpu.time_frames(&scene, &view, size, frames)?;
    times.sort();
    let ms = |d: std::time::Duration| d.as_secs_f64() * 1000.0;
    let mean = times.iter().map(|d| ms(*d)).sum::<f64>() / times.len().max(1) as f64;
    // What the app also does every frame on the CPU: the lesson's report and scene.
    let mut cpu: Vec<std::time::Duration> = (0..frames.max(1))
        .map(|_| {
            let started = std::time::Instant::now();
            let report = lesson.report(Language::Pt);
            let scene = lesson.scene(Language::Pt);
            std::hint::black_box((report, scene));
            started.elapsed()
        })
        .collect();
    cpu.sort();
    let triangles: usize = scene
        .meshes
        .iter()
        .filter(|m| m.layers & view.layers != 0)
        .map(|m| match m.mesh {
            crate::scene::MeshKind::Custom(key) => scene
                .custom_meshes
                .get(&key)
                .map_or(0, |d| d.triangle_count()),
            kind => kind.build().triangle_count(),
        })
        .sum();
    Ok(format!(
        "{lesson_id} [{state}] view {} at {}x{} on {}: {triangles} mesh triangles, median {:.2} ms, mean {:.2} ms per frame ({frames} frames); lesson report + scene on the CPU: median {:.2} ms",
        view.id,
        size[0],
        size[1],
        gpu.adapter_info.name,
        ms(times[times.len() / 2]),
        mean,
        ms(cpu[cpu.len() / 2])
    ))
}

/// Renders a lesson view headlessly.
pub fn render_picture(
    lesson_id: &str,
    state: &str,
    view_id: Option<&str>,
    size: [u32; 2],
) -> Result<crate::render::readback::Picture, CliError> {
    let (_, scene, view) = scene_and_view(lesson_id, state, view_id)?;
    let mut gpu = crate::render::headless::HeadlessGpu::new()?;
    Ok(gpu.render(&scene, &view, size)?)
}

/// Prints JSON, pretty, with a newline.
#[expect(clippy::needless_pass_by_value, reason = "the end of a Result chain")]
pub fn print_json(json: serde_json::Value) -> Result<(), CliError> {
    print_out(&(serde_json::to_string_pretty(&json).unwrap_or_default() + "\n"))
}

/// Writes a command's output to stdout. A reader that went away (`lousa matrices robot |
/// head -c1`) ends the command quietly: a closed pipe is not an error of ours.
pub fn print_out(text: &str) -> Result<(), CliError> {
    use std::io::Write;
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(CliError::Output(e)),
        _ => Ok(()),
    }
}

/// `lousa fuzz`: the summary as JSON; the inputs that found something new are added to
/// `corpus` (JSON lines); an error when any input failed.
pub fn fuzz(inputs: u64, seed: u64, corpus: Option<&str>) -> Result<(), CliError> {
    // Panics are caught and reported with their input; their default message would only
    // repeat them.
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let summary = crate::fuzz::run(inputs, seed, 400);
    std::panic::set_hook(hook);
    if let Some(path) = corpus {
        let old = std::fs::read_to_string(path).unwrap_or_default();
        let mut lines: Vec<String> = old.lines().map(str::to_owned).collect();
        for input in &summary.interesting {
            let line = serde_json::to_string(input).unwrap_or_default();
            if !lines.contains(&line) {
                lines.push(line);
            }
        }
        std::fs::write(path, lines.join("\n") + "\n").map_err(CliError::file(path))?;
    }
    let json = serde_json::json!({
        "inputs": summary.inputs,
        "seed": seed,
        "seconds": summary.seconds,
        "inputs_per_second": summary.inputs as f64 / summary.seconds.max(1e-9),
        "failures": summary.failures.iter().map(|(input, why)| serde_json::json!({"input": input, "why": why})).collect::<Vec<_>>(),
        "kept": summary.interesting.len(),
    });
    print_out(&(serde_json::to_string_pretty(&json).unwrap_or_default() + "\n"))?;
    if summary.failures.is_empty() {
        Ok(())
    } else {
        Err(CliError::FuzzFailures(summary.failures.len()))
    }
}
