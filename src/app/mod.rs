//! The shell: lesson list, language switch, notices, the views beside the matrix panel,
//! deep-link sync, PNG export. Lessons plug in through [`crate::lesson::Lesson`].
//!
//! This file holds the app's state and its frame; each concern has a file of its own:
//! `layout.rs` (the lesson layout), `presenter.rs` and `embed.rs` (the other two layouts),
//! `exercises.rs`, `keys.rs` (keyboard and playing), `export.rs` (PNG), `address.rs` (links
//! in and out) and `link.rs` (the link type, [`link::AppLink`]). What differs between the
//! browser and the desktop is behind [`crate::platform::Platform`].

use std::collections::HashMap;

use crate::exercise::progress::{MemoryStore, Progress, ProgressStore};
use crate::exercise::ui::Session;
use crate::i18n::{tr, Language};
use crate::lesson::Lesson;
use crate::lessons::registry;
use crate::platform::Platform;
use crate::render::callback::RenderResources;
use crate::ui::theme::{Look, ThemeChoice};
use crate::url_state::Warning;

mod address;
mod code;
mod embed;
mod exercises;
mod export;
mod keys;
mod layout;
pub mod link;
mod presenter;

use self::export::PendingPng;
use self::layout::NARROW_WIDTH;
use self::link::Embedding;

/// Where the device keeps the theme and the text scale.
const THEME_STORAGE_KEY: &str = "lousa.theme";
const TEXT_SCALE_STORAGE_KEY: &str = "lousa.text_scale";

/// Presenter mode: which view is shown large, and which chain beside it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Presenter {
    pub view: Option<String>,
    pub chain: Option<String>,
}

/// Playing a chain (or the lesson's own animation) and stepping it from the keyboard.
#[derive(Default)]
struct Playback {
    playing: bool,
    next_play_time: f64,
    /// The chain ← / → step: the last one the student used (the first one until then).
    key_chain: Option<String>,
    /// A chain stepped from the keyboard: its card is scrolled into view.
    reveal_chain: bool,
}

/// Which of the shell's menus and windows are open.
#[derive(Default)]
struct Menus {
    lessons: bool,
    glossary: bool,
    progress: bool,
}

/// The open exercise and what the student has solved.
struct Exercises {
    open: Option<Session>,
    progress: Progress,
    store: Box<dyn ProgressStore>,
}

/// The application.
pub struct LousaApp {
    lessons: Vec<Box<dyn Lesson>>,
    current: usize,
    lang: Language,
    link_warnings: Vec<Warning>,
    written_link: String,
    platform: Box<dyn Platform>,
    playback: Playback,
    menus: Menus,
    exercises: Exercises,
    /// Each view's size on screen (points), for the cameras' aspect and PNG export.
    view_sizes: HashMap<&'static str, egui::Vec2>,
    pending_png: Option<PendingPng>,
    status: Option<String>,
    /// The views' pictures (`None` without a GPU).
    pictures: Option<crate::render::callback::Pictures>,
    look: Look,
    /// The look last applied to the context.
    applied_look: Option<Look>,
    /// Presenter mode, when on.
    presenter: Option<Presenter>,
    /// Embed mode (inside a course page), when on.
    embedding: Option<Embedding>,
    /// The Code panel's flavour while it is open.
    code: Option<crate::code::Flavor>,
}

impl LousaApp {
    /// Builds the app, opening `link` (`#<lesson>?<state>`) when given.
    pub fn new(
        cc: &eframe::CreationContext<'_>,
        link: Option<&str>,
        platform: Box<dyn Platform>,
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
            platform,
            playback: Playback::default(),
            menus: Menus::default(),
            exercises: Exercises {
                open: None,
                progress: Progress::default(),
                store: Box::new(MemoryStore::default()),
            },
            view_sizes: HashMap::new(),
            pending_png: None,
            status: None,
            pictures,
            look: Look::default(),
            applied_look: None,
            presenter: None,
            embedding: None,
            code: None,
        };
        app.look = app.remembered_look();
        // Before the first pass: its fonts are then made once, with the look's text options.
        crate::ui::theme::apply(&cc.egui_ctx, app.look);
        app.applied_look = Some(app.look);
        let remembered = app.platform.remembered_language();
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

    /// Embed mode on (one view, the host page allowed to drive the app) or off.
    pub fn set_embedding(&mut self, embedding: Option<Embedding>) {
        self.platform
            .set_host(embedding.as_ref().and_then(|e| e.host.as_deref()));
        self.embedding = embedding;
    }

    /// Embed mode, when on.
    pub fn embedding(&self) -> Option<&Embedding> {
        self.embedding.as_ref()
    }

    /// The theme and text scale kept on the device.
    fn remembered_look(&self) -> Look {
        let recall = |key| self.platform.recall(key);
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
        self.platform.remember(THEME_STORAGE_KEY, theme.code());
    }

    /// Sets the text scale (kept within its limits, remembered on the device).
    pub fn set_text_scale(&mut self, scale: f32) {
        self.look.text_scale = crate::ui::theme::clamp_text_scale(scale);
        self.platform.remember(
            TEXT_SCALE_STORAGE_KEY,
            &format!("{:.1}", self.look.text_scale),
        );
    }

    /// Presenter mode on (with its view and chain) or off.
    pub fn set_presenter(&mut self, presenter: Option<Presenter>) {
        if presenter.is_none() && self.presenter.is_some() {
            self.platform.set_fullscreen(false);
        }
        self.look.presenter = presenter.is_some();
        self.presenter = presenter;
    }

    /// Presenter mode, when on.
    pub fn presenter(&self) -> Option<&Presenter> {
        self.presenter.as_ref()
    }

    /// Switches the interface language (remembered where the platform can, and the page
    /// follows: title, `lang`).
    pub fn set_language(&mut self, lang: Language) {
        self.lang = lang;
        self.platform.language_changed(lang);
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
        if let Some(link) = self.platform.take_external() {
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
            .open(&mut self.menus.glossary)
            .collapsible(false)
            .resizable(true)
            .default_width(440.0)
            .show(&ctx, |ui| crate::ui::glossary::show(ui, lang));
        self.progress_window(&ctx);
        if !narrow || self.menus.lessons {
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
