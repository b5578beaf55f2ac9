//! Monkey testing through egui_kittest: in every lesson, random clicks, drags, wheel turns,
//! keys and text at random places, seeded and reproducible. Nothing may panic, and no
//! number in the accessibility tree (every label, value and description the app shows) may
//! be NaN or infinite. The normal tests run a short fixed run; `cargo xtask fuzz` runs 1 000
//! frames per lesson (`LOUSA_MONKEY_FRAMES`, `LOUSA_MONKEY_SEED` set them).

use std::panic::{catch_unwind, AssertUnwindSafe};

use egui_kittest::kittest::{By, NodeT, Queryable};
use egui_kittest::Harness;
use lousa::app::LousaApp;
use lousa::fuzz::Rng;
use lousa::lessons::registry;
use lousa::platform::Desktop;

const SIZE: egui::Vec2 = egui::vec2(1280.0, 860.0);

fn env_number(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

const KEYS: [egui::Key; 20] = [
    egui::Key::ArrowLeft,
    egui::Key::ArrowRight,
    egui::Key::ArrowUp,
    egui::Key::ArrowDown,
    egui::Key::P,
    egui::Key::Escape,
    egui::Key::F,
    egui::Key::Space,
    egui::Key::Num1,
    egui::Key::Num3,
    egui::Key::Num9,
    egui::Key::Tab,
    egui::Key::Enter,
    egui::Key::Backspace,
    egui::Key::Plus,
    egui::Key::Minus,
    egui::Key::Num0,
    egui::Key::Home,
    egui::Key::End,
    egui::Key::Delete,
];

const TEXTS: [&str; 8] = ["1", "-0.5", "1e40", "NaN", "abc", ",", "999999", "ã"];

fn position(rng: &mut Rng) -> egui::Pos2 {
    egui::pos2(
        rng.below(SIZE.x as usize) as f32,
        rng.below(SIZE.y as usize) as f32,
    )
}

/// One frame's worth of random input. `held` is the button held down (a drag in progress).
fn random_events(rng: &mut Rng, held: &mut Option<egui::Pos2>) -> Vec<egui::Event> {
    let none = egui::Modifiers::NONE;
    if let Some(at) = *held {
        // Go on dragging, or let go.
        let to = at + egui::vec2(rng.below(41) as f32 - 20.0, rng.below(41) as f32 - 20.0);
        if rng.below(6) == 0 {
            *held = None;
            return vec![egui::Event::PointerButton {
                pos: to,
                button: egui::PointerButton::Primary,
                pressed: false,
                modifiers: none,
            }];
        }
        *held = Some(to);
        return vec![egui::Event::PointerMoved(to)];
    }
    let at = position(rng);
    match rng.below(10) {
        0..=3 => {
            // A click.
            let press = |pressed| egui::Event::PointerButton {
                pos: at,
                button: egui::PointerButton::Primary,
                pressed,
                modifiers: none,
            };
            vec![egui::Event::PointerMoved(at), press(true), press(false)]
        }
        4..=5 => {
            // The start of a drag.
            *held = Some(at);
            vec![
                egui::Event::PointerMoved(at),
                egui::Event::PointerButton {
                    pos: at,
                    button: egui::PointerButton::Primary,
                    pressed: true,
                    modifiers: none,
                },
            ]
        }
        6 => vec![
            egui::Event::PointerMoved(at),
            egui::Event::MouseWheel {
                unit: egui::MouseWheelUnit::Point,
                delta: egui::vec2(0.0, rng.below(401) as f32 - 200.0),
                phase: egui::TouchPhase::Move,
                source: egui::MouseWheelSource::Wheel,
                modifiers: none,
            },
        ],
        7..=8 => {
            let key = KEYS[rng.below(KEYS.len())];
            let modifiers = if rng.below(5) == 0 {
                egui::Modifiers::COMMAND
            } else {
                none
            };
            let event = |pressed| egui::Event::Key {
                key,
                physical_key: None,
                pressed,
                repeat: false,
                modifiers,
            };
            vec![event(true), event(false)]
        }
        _ => vec![egui::Event::Text(TEXTS[rng.below(TEXTS.len())].to_owned())],
    }
}

fn check_tree(harness: &Harness<'_, LousaApp>, where_: &str) {
    for node in harness.query_all(By::new()) {
        let accesskit = node.accesskit_node();
        for text in [accesskit.label(), accesskit.value()].into_iter().flatten() {
            assert!(
                !lousa::fuzz::shows_non_finite(&text),
                "{where_}: the tree shows '{text}'"
            );
        }
        if let Some(v) = accesskit.numeric_value() {
            assert!(v.is_finite(), "{where_}: a widget's value is {v}");
        }
    }
}

fn monkey(lesson: &str, seed: u64, frames: u64) {
    let link = format!("#{lesson}");
    let mut harness = Harness::builder()
        .with_size(SIZE)
        .wgpu_setup(lousa::render::gpu::software_wgpu_setup())
        .build_eframe(move |cc| LousaApp::new(cc, Some(&link), Box::new(Desktop)));
    let mut rng = Rng::new(seed);
    let mut held = None;
    for frame in 0..frames {
        let where_ = format!("lesson {lesson}, seed {seed}, frame {frame}");
        let events = random_events(&mut rng, &mut held);
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            for event in events {
                harness.event(event);
            }
            harness.step();
        }));
        assert!(
            outcome.is_ok(),
            "the app panicked: {where_} (rerun with LOUSA_MONKEY_SEED)"
        );
        if frame % 10 == 9 || frame + 1 == frames {
            check_tree(&harness, &where_);
        }
    }
}

#[test]
fn random_input_in_every_lesson_never_panics_nor_shows_a_non_finite_number() {
    let frames = env_number("LOUSA_MONKEY_FRAMES", 60);
    let base = env_number("LOUSA_MONKEY_SEED", 1);
    for (i, lesson) in registry().iter().enumerate() {
        let seed = base + i as u64;
        eprintln!("monkey: {} with seed {seed}, {frames} frames", lesson.id());
        monkey(lesson.id(), seed, frames);
    }
}
