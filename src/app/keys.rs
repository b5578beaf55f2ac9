//! The keyboard and playing: the chain's ← / →, playing a chain or the lesson's own
//! animation, the text scale keys, and presenter mode's keys.

use super::{LousaApp, Presenter};

/// Seconds between steps while a chain plays.
const PLAY_INTERVAL_S: f64 = 1.2;

impl LousaApp {
    /// The chain the arrow keys step: the presenter's, or the one last used, or the first.
    pub(super) fn keyed_chain(
        &self,
        report: &crate::report::Report,
    ) -> Option<crate::report::ChainEntry> {
        let wanted = self
            .presenter
            .as_ref()
            .and_then(|p| p.chain.clone())
            .or_else(|| self.playback.key_chain.clone());
        wanted
            .and_then(|id| report.chains.iter().find(|c| c.id == id))
            .or(report.chains.first())
            .cloned()
    }

    pub(super) fn step_keyed_chain(&mut self, delta: i64) {
        let report = self.lesson().report(self.lang);
        if let Some(chain) = self.keyed_chain(&report) {
            let step = (chain.step as i64 + delta).clamp(0, chain.step_count() as i64) as usize;
            self.playback.key_chain = Some(chain.id.clone());
            self.playback.reveal_chain = true;
            self.lesson_mut().set_step(&chain.id, step);
        }
    }

    pub(super) fn handle_keys_and_play(&mut self, ctx: &egui::Context) {
        self.text_scale_keys(ctx);
        if !ctx.egui_wants_keyboard_input() {
            let (left, right) = ctx.input(|i| {
                (
                    i.key_pressed(egui::Key::ArrowLeft),
                    i.key_pressed(egui::Key::ArrowRight),
                )
            });
            if left {
                self.playback.playing = false;
                self.step_keyed_chain(-1);
            }
            if right {
                self.playback.playing = false;
                self.step_keyed_chain(1);
            }
            self.presenter_keys(ctx);
        }
        if self.playback.playing {
            let now = ctx.input(|i| i.time);
            if now >= self.playback.next_play_time {
                let report = self.lesson().report(self.lang);
                let Some(chain) = self.keyed_chain(&report) else {
                    // Nothing to play (no chain): stop, and ask for no more frames.
                    self.playback.playing = false;
                    return;
                };
                let next = if chain.step >= chain.step_count() {
                    0
                } else {
                    chain.step + 1
                };
                self.lesson_mut().set_step(&chain.id, next);
                self.playback.next_play_time = now + PLAY_INTERVAL_S;
            }
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(
                (self.playback.next_play_time - now).max(0.016),
            ));
        }
    }

    /// Ctrl + / Ctrl − / Ctrl 0: the text scale.
    pub(super) fn text_scale_keys(&mut self, ctx: &egui::Context) {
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
    pub(super) fn presenter_keys(&mut self, ctx: &egui::Context) {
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
    pub(super) fn toggle_play(&mut self) {
        if !self.lesson_mut().toggle_play() {
            self.playback.playing = !self.playback.playing;
            self.playback.next_play_time = 0.0;
        }
    }

    pub(super) fn toggle_fullscreen(&mut self, ctx: &egui::Context) {
        let on = !ctx.input(|i| i.viewport().fullscreen.unwrap_or(false));
        let handled = self.platform.set_fullscreen(on);
        if !handled {
            ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(on));
        }
    }

    /// A chain card's buttons: a step or play; that chain becomes the one the keys step.
    pub(super) fn apply_chain_action(
        &mut self,
        chain: &str,
        action: crate::ui::chain::ChainAction,
    ) {
        if action.step.is_some() || action.toggle_play {
            self.playback.key_chain = Some(chain.to_owned());
        }
        if let Some(step) = action.step {
            self.playback.playing = false;
            self.lesson_mut().set_step(chain, step);
        }
        if action.toggle_play {
            self.playback.playing = !self.playback.playing;
            self.playback.next_play_time = 0.0;
        }
    }
}
