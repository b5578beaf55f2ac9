//! The app's address: opening a link, the link of the current state (written to the address
//! bar as it changes, copied whole), and the same link outside embed mode.

use super::link::{AppLink, ExerciseLink, Presenting};
use super::{LousaApp, Presenter};
use crate::i18n::Language;

impl LousaApp {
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
        self.playback.playing = false;
        self.exercises.open = None;
        self.playback.key_chain = None;
        if let Some((spec, seed)) = opened.exercise {
            // The link's lesson keys, when it has any, are the student's own state (see
            // `link`): they stay; a link without them opens the exercise's scene.
            self.start_exercise(spec, seed, link.state.is_empty());
        }
        self.code = link.code;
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

    /// The link of the current state (with the open exercise, and presenter mode).
    pub fn current_link(&mut self) -> String {
        self.app_link().to_hash()
    }

    /// The current state as a link: the lesson's state and the shell's keys (the language
    /// where it is not the default one).
    pub(super) fn app_link(&mut self) -> AppLink {
        let language = (self.lang != Language::default()).then_some(self.lang);
        let exercise = self.exercises.open.as_ref().map(|e| ExerciseLink {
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
            code: self.code,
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
        self.platform.full_link(&link)
    }

    /// What "Copy link" copies: the whole address where the platform has one (a link pasted
    /// in an e-mail then opens the app), the hash otherwise.
    pub fn link_to_copy(&mut self) -> String {
        let hash = self.current_link();
        self.platform.full_link(&hash)
    }

    /// Writes the state's link into the address bar when it changed, from the second frame
    /// on: a browser takes a while to replace the address, and the first frame is the one
    /// a student waits for.
    pub(super) fn sync_link(&mut self, ctx: &egui::Context) {
        if ctx.cumulative_frame_nr() == 0 {
            ctx.request_repaint();
            return;
        }
        let link = self.current_link();
        if link != self.written_link {
            self.platform.write(&link);
            self.written_link = link;
        }
    }
}
