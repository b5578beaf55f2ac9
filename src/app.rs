//! The shell: lesson list, language switch, notices, the views beside the matrix panel,
//! deep-link sync, PNG export. Lessons plug in through [`crate::lesson::Lesson`].

use std::collections::HashMap;
use std::sync::Arc;

use egui::RichText;

use crate::exercise::progress::{MemoryStore, Progress, ProgressStore};
use crate::exercise::ui::Session;
use crate::exercise::{Answer, Kind, Spec};
use crate::i18n::{tr, warning_text, Language};
use crate::lesson::Lesson;
use crate::lessons::registry;
use crate::platform::LinkBridge;
use crate::render::callback::RenderResources;
use crate::render::readback::Readback;
use crate::report::camera_entries;
use crate::report::Severity;
use crate::ui::theme::{Look, ThemeChoice};
use crate::ui::viewport::{view_widget, ViewEvent};
use crate::ui::{
    chain::chain_card, matrix_view::matrix_card, palette, prose, vertex::vertex_table,
};
use crate::url_state::Warning;

mod embed;
pub mod link;
mod presenter;

use self::link::{AppLink, Embedding, ExerciseLink, Presenting};

/// Seconds between steps while a chain plays.
const PLAY_INTERVAL_S: f64 = 1.2;
/// Below this width (points) the layout stacks and the lesson list becomes a menu.
const NARROW_WIDTH: f32 = 820.0;

struct PendingPng {
    file_name: String,
    readback: Readback,
    /// What was drawn, for the labels burnt into the picture.
    scene: Arc<crate::scene::Scene>,
    view: crate::scene::View,
    /// Pixels per point of label text.
    label_scale: f32,
}

/// Where the device keeps the theme and the text scale.
const THEME_STORAGE_KEY: &str = "lousa.theme";
const TEXT_SCALE_STORAGE_KEY: &str = "lousa.text_scale";

/// Presenter mode: which view is shown large, and which chain beside it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Presenter {
    pub view: Option<String>,
    pub chain: Option<String>,
}

/// The application.
#[expect(
    clippy::struct_excessive_bools,
    reason = "the shell's independent switches: playing, menus open, the GPU there"
)]
pub struct LousaApp {
    lessons: Vec<Box<dyn Lesson>>,
    current: usize,
    lang: Language,
    link_warnings: Vec<Warning>,
    written_link: String,
    bridge: Option<Box<dyn LinkBridge>>,
    playing: bool,
    next_play_time: f64,
    /// Each view's size on screen (points), for the cameras' aspect and PNG export.
    view_sizes: HashMap<&'static str, egui::Vec2>,
    pending_png: Option<PendingPng>,
    status: Option<String>,
    show_lesson_menu: bool,
    show_glossary: bool,
    show_progress: bool,
    /// The views' pictures (`None` without a GPU).
    pictures: Option<crate::render::callback::Pictures>,
    /// The open exercise.
    exercise: Option<Session>,
    progress: Progress,
    progress_store: Box<dyn ProgressStore>,
    look: Look,
    /// The look last applied to the context.
    applied_look: Option<Look>,
    /// Presenter mode, when on.
    presenter: Option<Presenter>,
    /// Embed mode (inside a course page), when on.
    embedding: Option<Embedding>,
    /// The chain ← / → step: the last one the student used (the first one until then).
    key_chain: Option<String>,
    /// A chain stepped from the keyboard: its card is scrolled into view.
    reveal_chain: bool,
}

impl LousaApp {
    /// Builds the app, opening `link` (`#<lesson>?<state>`) when given.
    pub fn new(
        cc: &eframe::CreationContext<'_>,
        link: Option<&str>,
        bridge: Option<Box<dyn LinkBridge>>,
    ) -> Self {
        crate::ui::install_fonts(&cc.egui_ctx);
        // Ctrl + / Ctrl − scale the text (the shell's own, remembered), not egui's zoom.
        cc.egui_ctx.options_mut(|o| o.zoom_with_keyboard = false);
        let pictures = match &cc.wgpu_render_state {
            Some(render_state) => {
                RenderResources::install(render_state);
                // A software adapter (lavapipe) computes, but slower than the CPU step.
                let hardware =
                    render_state.adapter.get_info().device_type != egui_wgpu::wgpu::DeviceType::Cpu;
                crate::scene::particles::set_gpu_compute_available(
                    hardware && crate::render::compute::supported(&render_state.device),
                );
                Some(crate::render::callback::Pictures::new(render_state))
            }
            None => None,
        };
        let mut app = Self {
            lessons: registry(),
            current: 0,
            lang: Language::Pt,
            link_warnings: Vec::new(),
            written_link: String::new(),
            bridge,
            playing: false,
            next_play_time: 0.0,
            view_sizes: HashMap::new(),
            pending_png: None,
            status: None,
            show_lesson_menu: false,
            show_glossary: false,
            show_progress: false,
            pictures,
            exercise: None,
            progress: Progress::default(),
            progress_store: Box::new(MemoryStore::default()),
            look: Look::default(),
            applied_look: None,
            presenter: None,
            embedding: None,
            key_chain: None,
            reveal_chain: false,
        };
        app.look = app.remembered_look();
        // Before the first pass: its fonts are then made once, with the look's text options.
        crate::ui::theme::apply(&cc.egui_ctx, app.look);
        app.applied_look = Some(app.look);
        let remembered = app.bridge.as_ref().and_then(|b| b.remembered_language());
        app.set_language(remembered.unwrap_or_default());
        if let Some(link) = link.filter(|l| !l.trim().trim_start_matches('#').is_empty()) {
            app.open(link);
        }
        if let Some(render_state) = &cc.wgpu_render_state {
            let lesson = app.lesson();
            RenderResources::warm_up(
                render_state,
                &lesson.scene(app.lang),
                &lesson.views(app.lang),
            );
        }
        // `written_link` stays empty, so the first frame writes the normalized link.
        app
    }

    /// Keeps the student's progress in `store` (the browser's localStorage, a file), and
    /// reads what it holds.
    pub fn with_progress_store(mut self, store: Box<dyn ProgressStore>) -> Self {
        self.progress = store
            .load()
            .map(|text| Progress::from_json(&text))
            .unwrap_or_default();
        self.progress_store = store;
        self
    }

    /// What the student has tried and solved.
    pub fn progress(&self) -> &Progress {
        &self.progress
    }

    /// Opens a deep link (unknown parts become notices).
    pub fn open(&mut self, hash: &str) {
        let (link, mut warnings) = AppLink::parse(hash);
        let opened = link.open(&mut self.lessons);
        warnings.extend(opened.warnings);
        self.current = opened.index;
        self.link_warnings = warnings;
        if let Some(lang) = link.language {
            self.set_language(lang);
        }
        self.playing = false;
        self.exercise = None;
        self.key_chain = None;
        if let Some((spec, seed)) = opened.exercise {
            // The link's lesson keys, when it has any, are the student's own state (see
            // `link`): they stay; a link without them opens the exercise's scene.
            self.start_exercise(spec, seed, link.state.is_empty());
        }
        self.set_presenter(link.presenting.map(|p| Presenter {
            view: p.view,
            chain: None,
        }));
        // Embedded once, embedded for good: a host page's `lousa:set` sends lesson links
        // without the embed keys.
        if let Some(embedding) = link.embedding {
            self.set_embedding(Some(embedding));
        }
    }

    /// Embed mode on (one view, the host page allowed to drive the app) or off.
    pub fn set_embedding(&mut self, embedding: Option<Embedding>) {
        if let Some(bridge) = &mut self.bridge {
            bridge.set_host(embedding.as_ref().and_then(|e| e.host.as_deref()));
        }
        self.embedding = embedding;
    }

    /// Embed mode, when on.
    pub fn embedding(&self) -> Option<&Embedding> {
        self.embedding.as_ref()
    }

    /// The theme and text scale kept on the device.
    fn remembered_look(&self) -> Look {
        let recall = |key| self.bridge.as_ref().and_then(|b| b.recall(key));
        Look {
            theme: recall(THEME_STORAGE_KEY)
                .and_then(|c| ThemeChoice::from_code(&c))
                .unwrap_or_default(),
            presenter: false,
            text_scale: recall(TEXT_SCALE_STORAGE_KEY)
                .and_then(|s| s.parse::<f32>().ok())
                .map_or(1.0, crate::ui::theme::clamp_text_scale),
        }
    }

    /// The look in use (theme, presenter mode, text scale).
    pub fn look(&self) -> Look {
        self.look
    }

    /// Chooses the theme (remembered on the device).
    pub fn set_theme(&mut self, theme: ThemeChoice) {
        self.look.theme = theme;
        if let Some(bridge) = &mut self.bridge {
            bridge.remember(THEME_STORAGE_KEY, theme.code());
        }
    }

    /// Sets the text scale (kept within its limits, remembered on the device).
    pub fn set_text_scale(&mut self, scale: f32) {
        self.look.text_scale = crate::ui::theme::clamp_text_scale(scale);
        if let Some(bridge) = &mut self.bridge {
            bridge.remember(
                TEXT_SCALE_STORAGE_KEY,
                &format!("{:.1}", self.look.text_scale),
            );
        }
    }

    /// Presenter mode on (with its view and chain) or off.
    pub fn set_presenter(&mut self, presenter: Option<Presenter>) {
        if presenter.is_none() && self.presenter.is_some() {
            if let Some(bridge) = &mut self.bridge {
                bridge.set_fullscreen(false);
            }
        }
        self.look.presenter = presenter.is_some();
        self.presenter = presenter;
    }

    /// Presenter mode, when on.
    pub fn presenter(&self) -> Option<&Presenter> {
        self.presenter.as_ref()
    }

    /// Opens an exercise of the current lesson: its scene in the lesson's views.
    pub fn open_exercise(&mut self, spec: Spec, seed: u32) {
        self.start_exercise(spec, seed, true);
    }

    /// Opens an exercise, with its scene in the lesson's views or (`scene` false) the
    /// lesson's state as it is.
    fn start_exercise(&mut self, spec: Spec, seed: u32, scene: bool) {
        let lesson_id = self.lesson().id();
        let problem = spec.problem(seed, self.lesson().text(self.lang));
        if scene {
            let warnings = self.lesson_mut().load_state(&problem.scene_state);
            if !warnings.is_empty() {
                log::warn!("exercise {} scene: {warnings:?}", spec.id);
            }
        }
        self.playing = false;
        self.exercise = Some(Session::new(lesson_id, spec, seed, problem, self.lang));
    }

    /// The open exercise's problem in the interface's language (made again only when the
    /// language changed since it was made).
    fn refresh_problem(&mut self) {
        let lang = self.lang;
        let text = self.lesson().text(lang);
        if let Some(session) = self.exercise.as_mut().filter(|s| s.language != lang) {
            session.problem = session.spec.problem(session.seed, text);
            session.language = lang;
        }
    }

    /// Whether the lesson's numbers (matrices, chains, the tracked vertex, facts, notices) are held
    /// back because they would give away the open exercise's answer: until it is solved or
    /// its solution shown. The controls stay for a place exercise (they are what the
    /// student moves), and go for the others.
    pub fn answer_hidden(&self) -> bool {
        self.exercise
            .as_ref()
            .is_some_and(|e| !e.solution_shown && !e.verdict.as_ref().is_some_and(|v| v.correct))
    }

    /// What the views draw: the lesson's scene, with an open placing exercise's goal marked.
    pub fn scene(&self) -> crate::scene::Scene {
        let mut scene = self.lesson().scene(self.lang);
        self.mark_exercise_goal(&mut scene);
        scene
    }

    /// Marks a placing exercise's goal in every view (a point and the word "goal").
    fn mark_exercise_goal(&self, scene: &mut crate::scene::Scene) {
        let Some(session) = &self.exercise else {
            return;
        };
        for at in crate::exercise::goal_marks(&session.problem) {
            scene
                .point(
                    at,
                    crate::scene::palette::GOAL,
                    16.0,
                    crate::scene::LAYER_ALL,
                )
                .on_top = true;
            scene.label(
                at + glam::Vec3::new(0.0, 0.25, 0.0),
                tr(self.lang, "exercise_goal_mark"),
                crate::scene::palette::GOAL,
                crate::scene::LAYER_ALL,
            );
        }
    }

    /// The open exercise.
    pub fn exercise(&self) -> Option<&Session> {
        self.exercise.as_ref()
    }

    /// Checks an answer to the open exercise given as JSON (the shape `lousa exercise
    /// --answer` takes) as if typed: the verdict is shown and the attempt recorded. For a
    /// host page or a test driving the app from outside.
    pub fn answer_json(&mut self, json: &str) -> Result<crate::exercise::Verdict, String> {
        let lang = self.lang;
        self.refresh_problem();
        let mut session = self.exercise.take().ok_or("no exercise is open")?;
        let problem = session.problem.clone();
        let parsed = serde_json::from_str(json)
            .map_err(|e| e.to_string())
            .and_then(|value| problem.parse_answer(&value));
        let result = parsed.map(|answer| {
            crate::exercise::ui::apply_check(&mut session, &problem, &answer, lang);
            session.verdict.clone()
        });
        let lesson = session.lesson;
        let id = session.spec.id;
        let seed = session.seed;
        self.exercise = Some(session);
        let verdict = result?.ok_or("no verdict")?;
        self.record_attempt(lesson, id, seed, verdict.correct);
        Ok(verdict)
    }

    /// What "Copy link" copies: the whole address where the platform has one (a link pasted
    /// in an e-mail then opens the app), the hash otherwise.
    pub fn link_to_copy(&mut self) -> String {
        let hash = self.current_link();
        match &self.bridge {
            Some(bridge) => bridge.full_link(&hash),
            None => hash,
        }
    }

    /// Switches the interface language (remembered where the platform can, and the page
    /// follows: title, `lang`).
    pub fn set_language(&mut self, lang: Language) {
        self.lang = lang;
        if let Some(bridge) = &mut self.bridge {
            bridge.language_changed(lang);
        }
    }

    /// The link of the current state (with the open exercise, and presenter mode).
    pub fn current_link(&mut self) -> String {
        self.app_link().to_hash()
    }

    /// The current state as a link: the lesson's state and the shell's keys (the language
    /// where it is not the default one).
    fn app_link(&mut self) -> AppLink {
        let language = (self.lang != Language::default()).then_some(self.lang);
        let exercise = self.exercise.as_ref().map(|e| ExerciseLink {
            id: e.spec.id.to_owned(),
            seed: e.seed,
        });
        let presenting = self.presenter.as_ref().map(|p| Presenting {
            view: p.view.clone(),
        });
        AppLink {
            language,
            exercise,
            presenting,
            embedding: self.embedding.clone(),
            ..AppLink::of(self.lesson_mut())
        }
    }

    /// The link of the current state outside embed mode (what "open in Lousa" opens).
    pub fn standalone_link(&mut self) -> String {
        let link = AppLink {
            presenting: None,
            embedding: None,
            ..self.app_link()
        }
        .to_hash();
        match &self.bridge {
            Some(bridge) => bridge.full_link(&link),
            None => link,
        }
    }

    /// An answer was checked: recorded, and saved on the device.
    fn record_attempt(&mut self, lesson: &str, exercise: &str, seed: u32, correct: bool) {
        if let Some(bridge) = &mut self.bridge {
            bridge.exercise_checked(lesson, exercise, seed, correct);
        }
        self.progress.record(lesson, exercise, correct);
        let text = self.progress.to_json();
        self.progress_store.save(&text);
    }

    /// The open exercise's panel (at the top of the matrix column) and what it asks for.
    fn exercise_panel(&mut self, ui: &mut egui::Ui) {
        let lang = self.lang;
        self.refresh_problem();
        let Some(mut session) = self.exercise.take() else {
            return;
        };
        let text = self.lesson().text(lang);
        let problem = session.problem.clone();
        let title = text.get(&session.spec.title_key()).to_owned();
        let action = crate::exercise::ui::panel(ui, lang, &mut session, &problem, &title);
        if let Some(answer) = action.check {
            let correct = crate::exercise::ui::apply_check(&mut session, &problem, &answer, lang);
            self.record_attempt(session.lesson, session.spec.id, session.seed, correct);
        }
        if action.check_state {
            let answer = Answer::State(self.lesson_mut().state_query());
            let was_right = session.verdict.as_ref().is_some_and(|v| v.correct);
            let correct = crate::exercise::ui::apply_check(&mut session, &problem, &answer, lang);
            // Reaching the goal counts once, and not after the solution was shown.
            if correct && !was_right && !session.solution_shown {
                self.record_attempt(session.lesson, session.spec.id, session.seed, true);
            }
        }
        if action.show_solution {
            let _ = self.lesson_mut().load_state(&problem.solution_state);
        }
        if action.close {
            return;
        }
        if action.another {
            let next = if session.seed >= *crate::exercise::SEEDS.end() {
                *crate::exercise::SEEDS.start()
            } else {
                session.seed + 1
            };
            self.open_exercise(session.spec, next);
            return;
        }
        self.exercise = Some(session);
    }

    /// The lesson's exercises with the student's record of each, when none is open.
    fn exercise_list(&mut self, ui: &mut egui::Ui) {
        let specs = self.lesson().exercises();
        if specs.is_empty() || self.exercise.is_some() {
            return;
        }
        let lang = self.lang;
        let lesson_id = self.lesson().id();
        let text = self.lesson().text(lang);
        let (solved, _) = self.progress.lesson_summary(lesson_id);
        let heading = format!(
            "{} — {}",
            tr(lang, "exercises"),
            crate::i18n::shell().fill(
                lang,
                "exercises_summary",
                &[
                    ("solved", solved.to_string()),
                    ("count", specs.len().to_string())
                ],
            )
        );
        let mut chosen = None;
        egui::CollapsingHeader::new(RichText::new(heading).strong())
            .id_salt("exercises")
            .default_open(false)
            .show(ui, |ui| {
                for spec in specs {
                    let record = self.progress.get(lesson_id, spec.id);
                    ui.horizontal_wrapped(|ui| {
                        if ui.button(text.get(&spec.title_key())).clicked() {
                            chosen = Some(*spec);
                        }
                        ui.label(
                            RichText::new(tr(lang, spec.kind.name_key()))
                                .color(palette::of(ui).secondary),
                        );
                        if record.solved {
                            ui.label(
                                RichText::new(tr(lang, "exercise_solved_mark"))
                                    .color(palette::of(ui).right),
                            );
                        } else if record.tried > 0 {
                            ui.label(crate::i18n::shell().fill(
                                lang,
                                "exercise_tried_mark",
                                &[("tried", record.tried.to_string())],
                            ));
                        }
                    });
                }
            });
        if let Some(spec) = chosen {
            // A new variant each time: the seed follows the attempts so far.
            let record = self.progress.get(lesson_id, spec.id);
            self.open_exercise(spec, 1 + record.tried % *crate::exercise::SEEDS.end());
        }
    }

    /// Every lesson's solved and tried exercises, and a way to erase them.
    fn progress_window(&mut self, ctx: &egui::Context) {
        let lang = self.lang;
        let mut open = self.show_progress;
        let mut reset = false;
        egui::Window::new(tr(lang, "progress"))
            .open(&mut open)
            .collapsible(false)
            .default_width(380.0)
            .show(ctx, |ui| {
                ui.label(
                    RichText::new(tr(lang, "progress_title")).color(palette::of(ui).secondary),
                );
                egui::Grid::new("progress_grid")
                    .striped(true)
                    .show(ui, |ui| {
                        for lesson in &self.lessons {
                            let count = lesson.exercises().len();
                            if count == 0 {
                                continue;
                            }
                            let (solved, tried) = self.progress.lesson_summary(lesson.id());
                            ui.label(lesson.title(lang));
                            ui.label(crate::i18n::shell().fill(
                                lang,
                                "progress_lesson",
                                &[
                                    ("solved", solved.to_string()),
                                    ("count", count.to_string()),
                                    ("tried", tried.to_string()),
                                ],
                            ));
                            ui.end_row();
                        }
                    });
                if ui.button(tr(lang, "progress_reset")).clicked() {
                    reset = true;
                }
            });
        self.show_progress = open;
        if reset {
            self.progress = Progress::default();
            let text = self.progress.to_json();
            self.progress_store.save(&text);
        }
    }

    pub fn lesson(&self) -> &dyn Lesson {
        self.lessons[self.current].as_ref()
    }

    pub fn language(&self) -> Language {
        self.lang
    }

    /// Link warnings still shown.
    pub fn link_warnings(&self) -> &[Warning] {
        &self.link_warnings
    }

    pub fn lesson_mut(&mut self) -> &mut dyn Lesson {
        self.lessons[self.current].as_mut()
    }

    /// The chain the arrow keys step: the presenter's, or the one last used, or the first.
    fn keyed_chain(&self, report: &crate::report::Report) -> Option<crate::report::ChainEntry> {
        let wanted = self
            .presenter
            .as_ref()
            .and_then(|p| p.chain.clone())
            .or_else(|| self.key_chain.clone());
        wanted
            .and_then(|id| report.chains.iter().find(|c| c.id == id))
            .or(report.chains.first())
            .cloned()
    }

    fn step_keyed_chain(&mut self, delta: i64) {
        let report = self.lesson().report(self.lang);
        if let Some(chain) = self.keyed_chain(&report) {
            let step = (chain.step as i64 + delta).clamp(0, chain.step_count() as i64) as usize;
            self.key_chain = Some(chain.id.clone());
            self.reveal_chain = true;
            self.lesson_mut().set_step(&chain.id, step);
        }
    }

    fn handle_keys_and_play(&mut self, ctx: &egui::Context) {
        self.text_scale_keys(ctx);
        if !ctx.egui_wants_keyboard_input() {
            let (left, right) = ctx.input(|i| {
                (
                    i.key_pressed(egui::Key::ArrowLeft),
                    i.key_pressed(egui::Key::ArrowRight),
                )
            });
            if left {
                self.playing = false;
                self.step_keyed_chain(-1);
            }
            if right {
                self.playing = false;
                self.step_keyed_chain(1);
            }
            self.presenter_keys(ctx);
        }
        if self.playing {
            let now = ctx.input(|i| i.time);
            if now >= self.next_play_time {
                let report = self.lesson().report(self.lang);
                let Some(chain) = self.keyed_chain(&report) else {
                    // Nothing to play (no chain): stop, and ask for no more frames.
                    self.playing = false;
                    return;
                };
                let next = if chain.step >= chain.step_count() {
                    0
                } else {
                    chain.step + 1
                };
                self.lesson_mut().set_step(&chain.id, next);
                self.next_play_time = now + PLAY_INTERVAL_S;
            }
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(
                (self.next_play_time - now).max(0.016),
            ));
        }
    }

    /// Ctrl + / Ctrl − / Ctrl 0: the text scale.
    fn text_scale_keys(&mut self, ctx: &egui::Context) {
        let command = egui::Modifiers::COMMAND;
        let (bigger, smaller, reset) = ctx.input_mut(|i| {
            (
                i.consume_key(command, egui::Key::Plus)
                    || i.consume_key(command, egui::Key::Equals)
                    || i.consume_key(command | egui::Modifiers::SHIFT, egui::Key::Equals),
                i.consume_key(command, egui::Key::Minus),
                i.consume_key(command, egui::Key::Num0),
            )
        });
        let step = crate::ui::theme::TEXT_SCALE_STEP;
        if bigger {
            self.set_text_scale(self.look.text_scale + step);
        }
        if smaller {
            self.set_text_scale(self.look.text_scale - step);
        }
        if reset {
            self.set_text_scale(1.0);
        }
    }

    /// P enters presenter mode; in it, digits pick presets, space plays, F is full screen
    /// and Esc leaves.
    fn presenter_keys(&mut self, ctx: &egui::Context) {
        let none = egui::Modifiers::NONE;
        let key = |k| ctx.input_mut(|i| i.consume_key(none, k));
        if key(egui::Key::P) {
            let next = match self.presenter {
                Some(_) => None,
                None => Some(Presenter::default()),
            };
            self.set_presenter(next);
            return;
        }
        if self.presenter.is_none() {
            return;
        }
        if key(egui::Key::Escape) {
            self.set_presenter(None);
            return;
        }
        if key(egui::Key::F) {
            self.toggle_fullscreen(ctx);
        }
        if key(egui::Key::Space) {
            self.toggle_play();
        }
        const DIGITS: [egui::Key; 9] = [
            egui::Key::Num1,
            egui::Key::Num2,
            egui::Key::Num3,
            egui::Key::Num4,
            egui::Key::Num5,
            egui::Key::Num6,
            egui::Key::Num7,
            egui::Key::Num8,
            egui::Key::Num9,
        ];
        for (index, digit) in DIGITS.into_iter().enumerate() {
            if key(digit) {
                self.lesson_mut().apply_preset(index);
            }
        }
    }

    /// Plays the lesson's own animation, or else its chain.
    fn toggle_play(&mut self) {
        if !self.lesson_mut().toggle_play() {
            self.playing = !self.playing;
            self.next_play_time = 0.0;
        }
    }

    fn toggle_fullscreen(&mut self, ctx: &egui::Context) {
        let on = !ctx.input(|i| i.viewport().fullscreen.unwrap_or(false));
        let handled = self.bridge.as_mut().is_some_and(|b| b.set_fullscreen(on));
        if !handled {
            ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(on));
        }
    }

    fn top_bar(&mut self, ui: &mut egui::Ui, narrow: bool) {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("Lousa").heading().strong());
            if narrow {
                let title = self.lesson().title(self.lang);
                ui.toggle_value(&mut self.show_lesson_menu, format!("{title} ▾"))
                    .on_hover_text(tr(self.lang, "lessons"));
            } else {
                ui.label(RichText::new(self.lesson().title(self.lang)).strong());
            }
            ui.separator();
            for lang in Language::ALL {
                let name = if narrow {
                    lang.code().to_uppercase()
                } else {
                    lang.native_name().to_owned()
                };
                let response = ui
                    .selectable_label(self.lang == lang, name)
                    .on_hover_text(lang.native_name());
                if response.clicked() {
                    self.set_language(lang);
                }
            }
            ui.separator();
            if ui
                .button(tr(self.lang, "copy_link"))
                .on_hover_text(tr(self.lang, "copy_link_hint"))
                .clicked()
            {
                let link = self.link_to_copy();
                ui.ctx().copy_text(link.clone());
                self.status = Some(format!("{} {link}", tr(self.lang, "link_copied")));
            }
            ui.toggle_value(&mut self.show_glossary, tr(self.lang, "glossary"))
                .on_hover_text(tr(self.lang, "glossary_hint"));
            ui.toggle_value(&mut self.show_progress, tr(self.lang, "progress"))
                .on_hover_text(tr(self.lang, "progress_hint"));
            ui.separator();
            self.look_controls(ui);
        });
    }

    /// Theme, text size and presenter mode.
    fn look_controls(&mut self, ui: &mut egui::Ui) {
        let lang = self.lang;
        let (next, name) = match self.look.theme {
            ThemeChoice::Dark => (ThemeChoice::Light, tr(lang, "theme_light")),
            ThemeChoice::Light => (ThemeChoice::Dark, tr(lang, "theme_dark")),
        };
        if ui
            .button(name)
            .on_hover_text(tr(lang, "theme_hint"))
            .clicked()
        {
            self.set_theme(next);
        }
        let step = crate::ui::theme::TEXT_SCALE_STEP;
        if ui
            .button("A−")
            .on_hover_text(tr(lang, "text_smaller"))
            .clicked()
        {
            self.set_text_scale(self.look.text_scale - step);
        }
        if ui
            .button("A+")
            .on_hover_text(tr(lang, "text_bigger"))
            .clicked()
        {
            self.set_text_scale(self.look.text_scale + step);
        }
        if ui
            .button(tr(lang, "present"))
            .on_hover_text(tr(lang, "present_hint"))
            .clicked()
        {
            self.set_presenter(Some(Presenter::default()));
        }
    }

    fn lesson_list(&mut self, ui: &mut egui::Ui) {
        ui.heading(tr(self.lang, "lessons"));
        let mut chosen = None;
        for (i, lesson) in self.lessons.iter().enumerate() {
            let response = ui.selectable_label(i == self.current, lesson.title(self.lang));
            let response = response.on_hover_text(lesson.catalog().get(self.lang, "summary"));
            if response.clicked() {
                chosen = Some(i);
            }
        }
        if let Some(i) = chosen {
            self.current = i;
            self.playing = false;
            self.exercise = None;
            self.show_lesson_menu = false;
            self.link_warnings.clear();
        }
    }

    fn notices(&mut self, ui: &mut egui::Ui, report: &crate::report::Report) {
        let mut dismiss = false;
        if !self.link_warnings.is_empty() {
            egui::Frame::group(ui.style()).show(ui, |ui| {
                ui.horizontal(|ui| {
                    ui.label(
                        RichText::new(tr(self.lang, "link_problems"))
                            .strong()
                            .color(palette::of(ui).warning),
                    );
                    dismiss = ui.small_button(tr(self.lang, "dismiss")).clicked();
                });
                for warning in &self.link_warnings {
                    ui.label(
                        RichText::new(warning_text(self.lang, warning))
                            .color(palette::of(ui).warning),
                    );
                }
            });
        }
        if dismiss {
            self.link_warnings.clear();
        }
        // The lesson's notices explain its state, which would give an exercise away.
        let notices = if self.answer_hidden() {
            &[][..]
        } else {
            &report.notices[..]
        };
        for notice in notices {
            let color = match notice.severity {
                Severity::Warning => palette::of(ui).warning,
                Severity::Info => palette::of(ui).info,
            };
            egui::Frame::group(ui.style()).show(ui, |ui| {
                ui.set_width(ui.available_width());
                crate::ui::prose::line(ui, &notice.text, color);
            });
        }
    }

    fn views(
        &mut self,
        ui: &mut egui::Ui,
        scene: &Arc<crate::scene::Scene>,
        views: &[crate::scene::View],
    ) -> Vec<(usize, ViewEvent)> {
        let mut events = Vec::new();
        if self.pictures.is_none() {
            egui::Frame::group(ui.style()).show(ui, |ui| {
                ui.label(RichText::new(tr(self.lang, "no_gpu")).color(palette::of(ui).warning));
            });
            return events;
        }
        let width = ui.available_width().max(120.0);
        let mut show = |app: &mut Self, ui: &mut egui::Ui, index: usize, size: egui::Vec2| {
            let shown = app.view_at(ui, &views[index], scene, size);
            events.extend(shown.into_iter().map(|event| (index, event)));
        };
        if views.is_empty() {
            return events;
        }
        let main_height = (width * 0.62).clamp(200.0, 560.0);
        show(self, ui, 0, egui::vec2(width, main_height));
        let rest = views.len() - 1;
        if rest > 0 {
            let per_row = if width > 900.0 {
                rest.min(3)
            } else if width > 520.0 {
                rest.min(2)
            } else {
                1
            };
            let gap = ui.spacing().item_spacing.x;
            let w = ((width - gap * (per_row as f32 - 1.0)) / per_row as f32).floor();
            let height = if per_row == 1 { w * 0.7 } else { w * 0.85 };
            let size = egui::vec2(w, height.floor());
            for row in (1..views.len()).collect::<Vec<_>>().chunks(per_row) {
                ui.horizontal(|ui| {
                    for &i in row {
                        show(self, ui, i, size);
                    }
                });
            }
        }
        events
    }

    /// One of the lesson's views at `size`: its picture (keyed by lesson and view, stable
    /// across frames) and its input; the size is remembered for the camera's aspect.
    fn view_at(
        &mut self,
        ui: &mut egui::Ui,
        view: &crate::scene::View,
        scene: &Arc<crate::scene::Scene>,
        size: egui::Vec2,
    ) -> Vec<ViewEvent> {
        let key = egui::Id::unique(("view", self.lesson().id(), view.id));
        self.view_sizes.insert(view.id, size);
        view_widget(
            ui,
            self.lang,
            key,
            view,
            scene,
            size,
            self.pictures.as_ref(),
        )
    }

    fn matrix_panel(
        &mut self,
        ui: &mut egui::Ui,
        report: &crate::report::Report,
        views: &[crate::scene::View],
    ) {
        let lang = self.lang;
        // Sliders wide enough for their steps (egui's default is 100 points: a 0.01 step over
        // −10…10 was a fifth of a pixel).
        ui.spacing_mut().slider_width = (ui.available_width() * 0.45).clamp(140.0, 260.0);
        self.exercise_panel(ui);
        self.exercise_list(ui);
        if self.answer_hidden() {
            ui.label(
                RichText::new(tr(lang, "exercise_answer_hidden")).color(palette::of(ui).secondary),
            );
            if self
                .exercise
                .as_ref()
                .is_some_and(|e| e.spec.kind != Kind::Place)
            {
                return;
            }
        }
        ui.heading(tr(lang, "parameters"));
        self.lesson_mut().controls_ui(ui, lang);
        ui.add_space(6.0);
        if self.answer_hidden() {
            return;
        }
        let keyed = self.keyed_chain(report).map(|c| c.id);
        for chain in &report.chains {
            let response = ui.scope(|ui| chain_card(ui, lang, report, chain, self.playing));
            let action = response.inner;
            if self.reveal_chain && keyed.as_ref() == Some(&chain.id) {
                // Stepped from the keyboard: the card comes into view with what it draws.
                response.response.scroll_to_me(None);
                self.reveal_chain = false;
            }
            self.apply_chain_action(&chain.id, action);
        }
        if !report.vertex.is_empty() {
            ui.add_space(6.0);
            ui.label(RichText::new(tr(lang, "tracked_vertex")).strong());
            let current = report.chains.first().map_or(0, |c| c.step);
            vertex_table(ui, lang, &report.vertex, current);
        }
        crate::ui::fold::unless_unseen_at_start(ui, |ui| {
            self.facts_and_matrices(ui, report, views);
        });
    }

    /// The matrix panel's second half: facts, every matrix, the cameras' matrices.
    fn facts_and_matrices(
        &self,
        ui: &mut egui::Ui,
        report: &crate::report::Report,
        views: &[crate::scene::View],
    ) {
        let lang = self.lang;
        if !report.facts.is_empty() {
            ui.add_space(6.0);
            egui::Grid::new("facts")
                .spacing([10.0, 3.0])
                .show(ui, |ui| {
                    for fact in &report.facts {
                        ui.label(&fact.label);
                        ui.label(RichText::new(&fact.value).monospace());
                        ui.end_row();
                    }
                });
        }
        ui.add_space(6.0);
        ui.heading(tr(lang, "matrices"));
        for entry in &report.matrices {
            matrix_card(ui, lang, entry, None);
        }
        egui::CollapsingHeader::new(tr(lang, "cameras"))
            .id_salt("cameras")
            .default_open(false)
            .show(ui, |ui| {
                ui.label(RichText::new(tr(lang, "cameras_hint")).weak());
                for view in views {
                    let aspect = self.aspect_of(view.id);
                    ui.label(RichText::new(format!("{} — Z · P · V", view.title)).strong());
                    for entry in camera_entries(view, aspect, lang) {
                        matrix_card(ui, lang, &entry, None);
                    }
                }
            });
    }

    /// The usual screen: the views (and the explanation) beside the matrix panel, or all of
    /// it stacked on a narrow screen.
    fn lesson_layout(&mut self, ui: &mut egui::Ui, frame: &eframe::Frame, narrow: bool) {
        let ctx = ui.ctx().clone();
        let lang = self.lang;
        let report = self.lesson().report(self.lang);
        let scene = Arc::new(self.scene());
        let views = self.lesson().views(self.lang);
        let mut events = Vec::new();
        egui::CentralPanel::default().show(ui, |ui| {
            if narrow {
                let output = egui::ScrollArea::vertical()
                    .id_salt("stacked")
                    .scroll_source(scroll_source(&ctx))
                    .show(ui, |ui| {
                        self.notices(ui, &report);
                        events = self.views(ui, &scene, &views);
                        crate::ui::fold::unless_unseen_at_start(ui, |ui| {
                            self.matrix_panel(ui, &report, &views);
                        });
                        self.explanation(ui);
                    });
                more_below_hint(ui, lang, &output);
            } else {
                let total = ui.available_width();
                let left = (total * 0.57).floor();
                ui.horizontal_top(|ui| {
                    ui.vertical(|ui| {
                        ui.set_width(left);
                        let output = egui::ScrollArea::vertical()
                            .id_salt("views_column")
                            .scroll_source(scroll_source(&ctx))
                            .show(ui, |ui| {
                                self.notices(ui, &report);
                                events = self.views(ui, &scene, &views);
                                self.explanation(ui);
                            });
                        more_below_hint(ui, lang, &output);
                    });
                    ui.separator();
                    ui.vertical(|ui| {
                        // Both ways: wide tables (the vertex tracker) scroll instead of being cut.
                        let output = egui::ScrollArea::both()
                            .id_salt("matrix_column")
                            .scroll_source(scroll_source(&ctx))
                            .show(ui, |ui| {
                                self.matrix_panel(ui, &report, &views);
                            });
                        more_below_hint(ui, lang, &output);
                    });
                });
            }
        });
        self.apply_view_events(&views, &scene, events, &ctx, frame);
    }

    /// A chain card's buttons: a step or play; that chain becomes the one the keys step.
    fn apply_chain_action(&mut self, chain: &str, action: crate::ui::chain::ChainAction) {
        if action.step.is_some() || action.toggle_play {
            self.key_chain = Some(chain.to_owned());
        }
        if let Some(step) = action.step {
            self.playing = false;
            self.lesson_mut().set_step(chain, step);
        }
        if action.toggle_play {
            self.playing = !self.playing;
            self.next_play_time = 0.0;
        }
    }

    /// A view's aspect ratio as last shown (4:3 before it was).
    fn aspect_of(&self, view: &str) -> f32 {
        self.view_sizes
            .get(view)
            .map_or(4.0 / 3.0, |s| s.x / s.y.max(1.0))
    }

    fn explanation(&self, ui: &mut egui::Ui) {
        crate::ui::fold::unless_unseen_at_start(ui, |ui| {
            egui::CollapsingHeader::new(tr(self.lang, "explanation"))
                .id_salt("explanation")
                .default_open(true)
                .show(ui, |ui| {
                    prose::show(ui, self.lesson().catalog().get(self.lang, "body"));
                });
        });
    }

    fn apply_view_events(
        &mut self,
        views: &[crate::scene::View],
        scene: &Arc<crate::scene::Scene>,
        events: Vec<(usize, ViewEvent)>,
        ctx: &egui::Context,
        frame: &eframe::Frame,
    ) {
        for (index, event) in events {
            match event {
                ViewEvent::Orbit(camera) => self.lesson_mut().set_orbit(views[index].id, camera),
                ViewEvent::DragHandle {
                    handle,
                    point_in_world,
                } => self.lesson_mut().drag_handle(handle, point_in_world),
                ViewEvent::PickHandle(handle) => self.lesson_mut().pick_handle(handle),
                ViewEvent::Click { origin, direction } => {
                    self.lesson_mut().click(views[index].id, origin, direction);
                }
                ViewEvent::ExportPng(scale) => {
                    self.start_png(ctx, frame, scene, &views[index], scale);
                }
            }
        }
    }

    /// Renders `view` offscreen at `scale` times its size on screen (within what the device
    /// allows) and starts reading it back; its labels are burnt in when it arrives.
    fn start_png(
        &mut self,
        ctx: &egui::Context,
        frame: &eframe::Frame,
        scene: &Arc<crate::scene::Scene>,
        view: &crate::scene::View,
        scale: u32,
    ) {
        let Some(render_state) = frame.wgpu_render_state() else {
            self.status = Some(tr(self.lang, "no_gpu").to_owned());
            return;
        };
        let points = self
            .view_sizes
            .get(view.id)
            .copied()
            .unwrap_or(egui::vec2(800.0, 600.0))
            .max(egui::vec2(16.0, 16.0));
        let device = &render_state.device;
        let limit = device.limits().max_texture_dimension_2d.min(8192) as f32;
        let wanted = points * ctx.pixels_per_point() * scale.max(1) as f32;
        // Kept within the device's largest texture, the aspect unchanged.
        let fit = (limit / wanted.x.max(wanted.y)).min(1.0);
        let pixels = wanted * fit;
        let size = [
            pixels.x.round().max(1.0) as u32,
            pixels.y.round().max(1.0) as u32,
        ];
        let label_scale = ctx.pixels_per_point() * scale.max(1) as f32 * fit;
        let mut renderer = render_state.renderer.write();
        let Some(resources) = renderer.callback_resources.get_mut::<RenderResources>() else {
            return;
        };
        let readback =
            resources
                .renderer
                .render_offscreen(device, &render_state.queue, scene, view, size);
        self.pending_png = Some(PendingPng {
            file_name: format!("lousa-{}-{}-{scale}x.png", self.lesson().id(), view.id),
            readback,
            scene: Arc::clone(scene),
            view: view.clone(),
            label_scale,
        });
    }

    fn poll_png(&mut self, ctx: &egui::Context, frame: &eframe::Frame) {
        let Some(pending) = &self.pending_png else {
            return;
        };
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(render_state) = frame.wgpu_render_state() {
            let _ = render_state.device.poll(egui_wgpu::wgpu::PollType::Poll);
        }
        #[cfg(target_arch = "wasm32")]
        let _ = frame;
        match pending.readback.try_take() {
            None => ctx.request_repaint_after(std::time::Duration::from_millis(30)),
            Some(result) => {
                let chip = self.look.palette().chip;
                let saved = result
                    .map(|mut picture| {
                        crate::ui::labels::burn(
                            ctx,
                            &mut picture,
                            &pending.view,
                            &pending.scene,
                            pending.label_scale,
                            chip,
                        );
                        picture
                    })
                    .and_then(|picture| picture.encode_png())
                    .and_then(|bytes| crate::platform::save_file(&pending.file_name, &bytes));
                self.status = Some(match saved {
                    Ok(place) => format!("{} {place}", tr(self.lang, "png_saved")),
                    Err(e) => format!("{} {e}", tr(self.lang, "png_failed")),
                });
                self.pending_png = None;
            }
        }
    }

    /// Writes the state's link into the address bar when it changed, from the second frame
    /// on: a browser takes a while to replace the address, and the first frame is the one
    /// a student waits for.
    fn sync_link(&mut self, ctx: &egui::Context) {
        if ctx.cumulative_frame_nr() == 0 {
            ctx.request_repaint();
            return;
        }
        let link = self.current_link();
        if link != self.written_link {
            if let Some(bridge) = &mut self.bridge {
                bridge.write(&link);
            }
            self.written_link = link;
        }
    }
}

/// How the page scrolls: by dragging on a touch screen (egui's default), except while two
/// fingers turn a view.
fn scroll_source(ctx: &egui::Context) -> egui::scroll_area::ScrollSource {
    let two_fingers = ctx.input(|i| i.multi_touch().is_some_and(|t| t.num_touches >= 2));
    egui::scroll_area::ScrollSource {
        drag: if two_fingers {
            egui::scroll_area::DragScroll::Never
        } else if crate::ui::viewport::coarse_pointer(ctx) {
            // A phone: the very first swipe scrolls (egui learns of the touch screen only
            // from the first touch, one frame too late for that swipe).
            egui::scroll_area::DragScroll::Always
        } else {
            egui::scroll_area::DragScroll::OnTouch
        },
        ..Default::default()
    }
}

/// A "more below" chip at the foot of a scroll area whose content goes on past its bottom
/// (a view cut by the window edge otherwise looks like the whole picture).
fn more_below_hint<R>(
    ui: &egui::Ui,
    lang: crate::i18n::Language,
    output: &egui::scroll_area::ScrollAreaOutput<R>,
) {
    let hidden_below =
        output.content_size.y - (output.state.clamped_offset().y + output.inner_rect.height());
    if hidden_below <= 8.0 {
        return;
    }
    let palette = palette::of(ui);
    let rect = output.inner_rect;
    let font = egui::TextStyle::Small.resolve(ui.style());
    let painter = ui.painter_at(rect);
    // The last lines fade into the panel, so that the chip reads as "more below" rather than
    // as something laid over the text.
    const FADE: f32 = 32.0;
    let fade = egui::Rect::from_min_max(
        egui::pos2(rect.left(), rect.bottom() - FADE),
        rect.right_bottom(),
    );
    let mut mesh = egui::Mesh::default();
    let background = ui.visuals().panel_fill;
    for (corner, color) in [
        (fade.left_top(), egui::Color32::TRANSPARENT),
        (fade.right_top(), egui::Color32::TRANSPARENT),
        (fade.left_bottom(), background),
        (fade.right_bottom(), background),
    ] {
        mesh.colored_vertex(corner, color);
    }
    mesh.add_triangle(0, 1, 2);
    mesh.add_triangle(2, 1, 3);
    painter.add(mesh);
    let galley = painter.layout_no_wrap(tr(lang, "more_below").to_owned(), font, palette.chip_text);
    let at = egui::pos2(
        rect.center().x - galley.size().x / 2.0,
        rect.bottom() - galley.size().y - 8.0,
    );
    let chip = egui::Rect::from_min_size(at, galley.size()).expand2(egui::vec2(8.0, 3.0));
    painter.rect_filled(chip, 8.0, palette.chip.gamma_multiply(0.85));
    painter.galley(at, galley, palette.chip_text);
}

impl eframe::App for LousaApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        let pass = ctx.cumulative_pass_nr();
        if pass < 3 {
            crate::platform::mark(&format!("lousa-pass-{pass}-start"));
        }
        self.frame_ui(ui, frame);
        if pass < 3 {
            crate::platform::mark(&format!("lousa-pass-{pass}-end"));
        }
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}

impl LousaApp {
    /// One frame of the whole interface.
    fn frame_ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        if let Some(link) = self.bridge.as_mut().and_then(|b| b.take_external()) {
            if link != self.written_link {
                // The address bar now shows `link`; `sync_link` replaces it with the
                // normalized form of the state it opens.
                self.open(&link);
                self.written_link = link;
            }
        }
        if self.applied_look != Some(self.look) {
            crate::ui::theme::apply(&ctx, self.look);
            self.applied_look = Some(self.look);
        }
        self.handle_keys_and_play(&ctx);
        let dt = ctx.input(|i| i.stable_dt);
        if self.lesson_mut().tick(dt) {
            ctx.request_repaint();
        }
        if self.embedding.is_some() {
            self.embed_ui(ui, frame);
            self.poll_png(&ctx, frame);
            self.sync_link(&ctx);
            return;
        }
        if self.presenter.is_some() {
            self.presenter_ui(ui, frame);
            self.poll_png(&ctx, frame);
            self.sync_link(&ctx);
            return;
        }
        let narrow = ctx.content_rect().width() < NARROW_WIDTH;

        egui::Panel::top("top_bar").show(ui, |ui| self.top_bar(ui, narrow));
        if let Some(status) = self.status.clone() {
            egui::Panel::bottom("status_bar").show(ui, |ui| {
                ui.horizontal_wrapped(|ui| {
                    ui.label(status);
                    if ui.small_button(tr(self.lang, "dismiss")).clicked() {
                        self.status = None;
                    }
                });
            });
        }
        let lang = self.lang;
        egui::Window::new(tr(lang, "glossary"))
            .open(&mut self.show_glossary)
            .collapsible(false)
            .resizable(true)
            .default_width(440.0)
            .show(&ctx, |ui| crate::ui::glossary::show(ui, lang));
        self.progress_window(&ctx);
        if !narrow || self.show_lesson_menu {
            egui::Panel::left("lesson_list")
                .resizable(false)
                .default_size(210.0)
                .show(ui, |ui| self.lesson_list(ui));
        }

        self.lesson_layout(ui, frame, narrow);
        self.poll_png(&ctx, frame);
        self.sync_link(&ctx);
    }
}
