//! The native command line, for teachers and tests (`lousa --help` lists it): the app at a
//! link, the lessons, a state's matrices as JSON, a view rendered headlessly, timings, the
//! exercises and printable sheets, and the link fuzzer. Each command takes its own
//! arguments (clap); what it does is in [`commands`].
//!
//! `S` in `--state S` is the state part of a link, what follows `?` (`d=-2&p=1,0.5,-4`).

pub mod commands;
mod error;

use clap::{Args, Parser, Subcommand};

use crate::i18n::Language;

pub use self::error::CliError;

pub use self::commands::{
    bench, code_text, exercise_json, exercises_json, lessons_text, matrices_json, render_picture,
    render_png, settle_in_time, sheet_text, simulation_bench_json,
};

/// Lousa — interactive computer-graphics courseware.
#[derive(Parser, Debug, PartialEq)]
#[command(
    name = "lousa",
    version,
    about,
    after_help = "Exit codes: 0 done, 1 failed (an unknown lesson, view or exercise, a file not \
                  written), 2 a command line clap could not read, 3 no usable GPU (render, \
                  bench)."
)]
pub struct Cli {
    /// Open the app at this deep link (`#<lesson>?<state>`).
    #[arg(long, value_name = "LINK")]
    pub link: Option<String>,
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// A lesson in a state.
#[derive(Args, Debug, PartialEq)]
pub struct Lesson {
    /// The lesson's id (`lousa lessons` lists them).
    pub lesson: String,
    /// The lesson's state, as a link writes it after `?`.
    #[arg(long, value_name = "S", default_value = "", value_parser = state)]
    pub state: String,
}

/// The language of the texts.
#[derive(Args, Debug, PartialEq)]
pub struct Lang {
    /// `pt` (the lecture's) or `en`.
    #[arg(long, value_name = "pt|en", default_value = "pt", value_parser = language)]
    pub lang: Language,
}

/// What the command line does.
#[derive(Subcommand, Debug, PartialEq)]
pub enum Command {
    /// Lesson ids and titles, one per line.
    Lessons,
    /// Every matrix, chain and the tracked vertex of a state, as JSON.
    Matrices {
        #[command(flatten)]
        lesson: Lesson,
        #[command(flatten)]
        lang: Lang,
        /// The picture size the views' cameras are computed for.
        #[arg(long, value_name = "WxH", default_value = "800x600", value_parser = size)]
        size: [u32; 2],
    },
    /// A view rendered headlessly (a software GPU is fine), as a PNG.
    Render {
        #[command(flatten)]
        lesson: Lesson,
        /// The view's id (the first view when none is named).
        #[arg(long, value_name = "ID")]
        view: Option<String>,
        #[arg(long, value_name = "WxH", value_parser = size)]
        size: [u32; 2],
        #[arg(long, value_name = "FILE.png")]
        out: String,
    },
    /// Times the rendering of a view (ms per frame on the GPU); with `--json`, the particles'
    /// step instead ({integrator, particles, steps, ns_per_particle_step}).
    Bench {
        #[command(flatten)]
        lesson: Lesson,
        #[arg(long, value_name = "ID")]
        view: Option<String>,
        #[arg(long, value_name = "WxH", default_value = "1280x720", value_parser = size)]
        size: [u32; 2],
        /// Frames to time.
        #[arg(long, value_name = "N", default_value_t = 30,
              value_parser = clap::value_parser!(u32).range(1..=10_000))]
        frames: u32,
        /// Time the particles' step on one core, as JSON (the `particles` lesson only).
        #[arg(long)]
        json: bool,
        /// Steps to time (with `--json`).
        #[arg(long, value_name = "N", default_value_t = 20,
              value_parser = clap::value_parser!(u32).range(1..=100_000))]
        steps: u32,
        /// The compute shader on the GPU instead of the CPU step (with `--json`).
        #[arg(long)]
        gpu: bool,
    },
    /// The lesson's exercises (id, kind, title), as JSON.
    Exercises {
        /// The lesson's id.
        lesson: String,
        #[command(flatten)]
        lang: Lang,
    },
    /// The problem a student with that seed sees and its answer, or (with `--answer`) the
    /// verdict on an answer, as JSON (the app's own checker).
    Exercise {
        /// The lesson's id.
        lesson: String,
        /// The exercise's id (`lousa exercises <lesson>`).
        id: String,
        /// The seed of the problem's numbers.
        #[arg(long, value_name = "N", value_parser = seed)]
        seed: u32,
        #[command(flatten)]
        lang: Lang,
        /// An answer as JSON, of the reference's shape.
        #[arg(long, value_name = "JSON")]
        answer: Option<String>,
    },
    /// The code that draws a state: the lecture's OpenGL 1.x calls (`gl`) or WebGL2 + GLSL
    /// (`webgl2`); with `--page`, the standalone HTML page that runs the WebGL2 code.
    Code {
        #[command(flatten)]
        lesson: Lesson,
        #[arg(long, value_name = "gl|webgl2", default_value = "gl", value_parser = flavor)]
        flavor: crate::code::Flavor,
        #[command(flatten)]
        lang: Lang,
        /// The world view's size (its aspect sets the camera's projection).
        #[arg(long, value_name = "WxH", default_value = "800x600", value_parser = size)]
        size: [u32; 2],
        /// Write the standalone page (WebGL2) instead of printing the code.
        #[arg(long, requires = "out")]
        page: bool,
        /// Where the code or the page goes (printed when not given).
        #[arg(long, value_name = "FILE")]
        out: Option<String>,
    },
    /// A printable problem sheet, one variant per seed, with an answer key (`.tex` or `.md`).
    Sheet {
        /// The lesson's id.
        lesson: String,
        /// The seeds, `A..B` (at most 500).
        #[arg(long, value_name = "A..B", value_parser = seeds)]
        seeds: std::ops::RangeInclusive<u32>,
        #[command(flatten)]
        lang: Lang,
        #[arg(long, value_name = "FILE.tex|FILE.md")]
        out: String,
    },
    /// Generated links through every lesson: no panic, states re-read unchanged, nothing
    /// non-finite.
    Fuzz {
        /// How many links.
        #[arg(long, value_name = "N", default_value_t = 100_000,
              value_parser = clap::value_parser!(u64).range(1..=100_000_000))]
        inputs: u64,
        /// The generator's seed.
        #[arg(long = "fuzz-seed", value_name = "S", default_value_t = 1)]
        seed: u64,
        /// Where the interesting links are added (JSON lines).
        #[arg(long, value_name = "FILE.jsonl")]
        corpus: Option<String>,
    },
}

/// A state as a link writes it (a `?` in front is dropped).
#[expect(
    clippy::unnecessary_wraps,
    reason = "the signature of a clap value parser"
)]
fn state(text: &str) -> Result<String, String> {
    Ok(text.trim_start_matches('?').to_owned())
}

fn flavor(key: &str) -> Result<crate::code::Flavor, String> {
    crate::code::Flavor::from_key(key)
        .ok_or_else(|| format!("unknown flavour {key} (use gl or webgl2)"))
}

fn language(code: &str) -> Result<Language, String> {
    Language::from_code(code).ok_or_else(|| format!("unknown language {code} (use pt or en)"))
}

fn seed(text: &str) -> Result<u32, String> {
    text.trim()
        .parse::<u32>()
        .ok()
        .filter(|n| crate::exercise::SEEDS.contains(n))
        .ok_or_else(|| "a seed is a number from 1 to 999999".to_owned())
}

/// `A..B` (or one seed) within the seeds a problem may have, at most 500 of them.
fn seeds(text: &str) -> Result<std::ops::RangeInclusive<u32>, String> {
    let message =
        || format!("--seeds needs A..B with 1 ≤ A ≤ B ≤ 999999 and at most 500 seeds, not {text}");
    let (a, b) = text.split_once("..").unwrap_or((text, text));
    let a = a.trim().parse::<u32>().map_err(|_| message())?;
    let b = b
        .trim()
        .trim_start_matches('=')
        .parse::<u32>()
        .map_err(|_| message())?;
    let ok = crate::exercise::SEEDS.contains(&a)
        && crate::exercise::SEEDS.contains(&b)
        && a <= b
        && b - a < 500;
    ok.then_some(a..=b).ok_or_else(message)
}

/// `WxH`, each side 1 … 4096.
fn size(text: &str) -> Result<[u32; 2], String> {
    let (w, h) = text
        .split_once(['x', 'X'])
        .ok_or("size must look like 800x600")?;
    let parse = |s: &str| {
        s.trim()
            .parse::<u32>()
            .ok()
            .filter(|v| (1..=4096).contains(v))
    };
    match (parse(w), parse(h)) {
        (Some(w), Some(h)) => Ok([w, h]),
        _ => Err("size must be WxH with both between 1 and 4096".to_owned()),
    }
}

/// Runs what the command line asked for; returns the process exit code.
pub fn run(cli: Cli) -> i32 {
    use commands::{print_json, print_out};
    let Some(command) = cli.command else {
        return exit_code(crate::native::run_app(cli.link).map_err(CliError::from));
    };
    let result = match command {
        Command::Lessons => print_out(&lessons_text(Language::Pt)),
        Command::Fuzz {
            inputs,
            seed,
            corpus,
        } => commands::fuzz(inputs, seed, corpus.as_deref()),
        Command::Matrices { lesson, lang, size } => {
            matrices_json(&lesson.lesson, &lesson.state, lang.lang, size).and_then(print_json)
        }
        Command::Render {
            lesson,
            view,
            size,
            out,
        } => render_png(&lesson.lesson, &lesson.state, view.as_deref(), size, &out)
            .map(|line| eprintln!("{line}")),
        Command::Bench {
            lesson,
            json: true,
            steps,
            gpu,
            ..
        } => {
            if lesson.lesson == "particles" {
                simulation_bench_json(&lesson.state, steps, gpu)
                    .and_then(|json| print_out(&(json.to_string() + "\n")))
            } else {
                Err(CliError::Input(
                    "--json times a simulation step; only `particles` has one".to_owned(),
                ))
            }
        }
        Command::Bench {
            lesson,
            view,
            size,
            frames,
            ..
        } => bench(
            &lesson.lesson,
            &lesson.state,
            view.as_deref(),
            size,
            frames as usize,
        )
        .and_then(|line| print_out(&(line + "\n"))),
        Command::Exercises { lesson, lang } => {
            exercises_json(&lesson, lang.lang).and_then(print_json)
        }
        Command::Exercise {
            lesson,
            id,
            seed,
            lang,
            answer,
        } => exercise_json(&lesson, &id, seed, lang.lang, answer.as_deref()).and_then(print_json),
        Command::Code {
            lesson,
            flavor,
            lang,
            size,
            page,
            out,
        } => code_text(&lesson.lesson, &lesson.state, flavor, lang.lang, size, page).and_then(
            |text| match out {
                Some(out) => {
                    std::fs::write(&out, text).map_err(CliError::file(&out))?;
                    eprintln!("wrote {out}");
                    Ok(())
                }
                None => print_out(&text),
            },
        ),
        Command::Sheet {
            lesson,
            seeds,
            lang,
            out,
        } => sheet_text(
            &lesson,
            seeds,
            lang.lang,
            crate::exercise::sheet::Format::for_path(&out),
        )
        .and_then(|text| {
            std::fs::write(&out, text).map_err(CliError::file(&out))?;
            eprintln!("wrote {out}");
            Ok(())
        }),
    };
    exit_code(result)
}

/// 0 on success; otherwise the error said on stderr and its [`CliError::exit_code`].
fn exit_code(result: Result<(), CliError>) -> i32 {
    match result {
        Ok(()) => 0,
        Err(error) => {
            eprintln!("error: {error}");
            error.exit_code()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    fn parse(s: &str) -> Result<Cli, clap::Error> {
        Cli::try_parse_from(std::iter::once("lousa").chain(s.split_whitespace()))
    }

    #[test]
    fn parses_the_documented_commands() {
        assert_eq!(
            parse("").map(|c| (c.link, c.command)).ok(),
            Some((None, None))
        );
        assert_eq!(
            parse("lessons").ok().and_then(|c| c.command),
            Some(Command::Lessons)
        );
        assert_eq!(
            parse("matrices perspective --state ?d=-2 --lang en")
                .ok()
                .and_then(|c| c.command),
            Some(Command::Matrices {
                lesson: Lesson {
                    lesson: "perspective".into(),
                    state: "d=-2".into(),
                },
                lang: Lang { lang: Language::En },
                size: [800, 600]
            })
        );
        assert!(
            parse("render perspective --size 10x10").is_err(),
            "no --out"
        );
        assert!(parse("render perspective --size 0x10 --out a.png").is_err());
        assert!(parse("--bogus").is_err());
        assert!(parse("exercise shadow x --seed 0").is_err());
        assert!(parse("sheet shadow --seeds 5..1 --out a.md").is_err());
        // Options belong to their command: `--frames` times frames, it does not matrices.
        assert!(parse("matrices perspective --frames 3").is_err());
        assert_eq!(
            parse("--help").map_err(|e| e.kind()).err(),
            Some(clap::error::ErrorKind::DisplayHelp)
        );
    }

    #[test]
    fn matrices_json_has_the_documented_shape() {
        let json = matrices_json(
            "perspective",
            "d=-2&p=1,0.5,-4&step=2",
            Language::En,
            [800, 600],
        )
        .expect("known lesson");
        assert_eq!(json["lesson"], "perspective");
        assert_eq!(json["matrices"][0]["id"], "M");
        assert_eq!(json["matrices"][0]["rows"][3][2], -0.5);
        assert_eq!(json["vertex"][1]["homogeneous"][3], 2.0);
        assert_eq!(json["vertex"][1]["divided"][0], 0.5);
        assert!(json["views"][0]["matrices"]
            .as_array()
            .is_some_and(|m| m.len() == 3));
        assert!(matrices_json("nope", "", Language::Pt, [1, 1]).is_err());
        let degenerate =
            matrices_json("perspective", "d=0", Language::En, [8, 6]).expect("known lesson");
        assert!(degenerate["matrices"][0]["rows"].is_null());
        assert!(!degenerate.to_string().contains("NaN"));
    }
}
