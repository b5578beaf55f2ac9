//! Presenter mode, for a projector: a light, high-contrast look with text twice the size,
//! one view large and, beside it, the chain it shows with its matrix (or, with the bar's
//! "Code", the code that draws it). Everything is on the
//! keyboard (← → step, digits presets, space play, F full screen, Esc leave) and a legend at
//! the foot says so.

use std::sync::Arc;

use egui::RichText;

use super::LousaApp;
use crate::i18n::tr;
use crate::ui::{chain::chain_card, matrix_view, palette};

impl LousaApp {
    /// The whole screen in presenter mode.
    pub(super) fn presenter_ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        let lang = self.lang;
        let report = self.lesson().report(lang);
        let mut scene = self.scene();
        let mut views = self.lesson().views(lang);
        if let Some([r, g, b]) = self.look.palette().view_background {
            for view in &mut views {
                view.background = crate::scene::color::Rgba::rgb(r, g, b);
            }
            crate::scene::palette::for_light_background(&mut scene);
        }
        let scene = Arc::new(scene);
        let mut presenter = self.presenter.clone().unwrap_or_default();
        let mut leave = false;
        let view_index = presenter
            .view
            .as_deref()
            .and_then(|id| views.iter().position(|v| v.id == id))
            .unwrap_or(0);

        egui::Panel::top("presenter_bar").show(ui, |ui| {
            leave = self.presenter_bar(ui, &views, view_index, &report, &mut presenter);
        });
        egui::Panel::bottom("presenter_legend").show(ui, |ui| {
            let presets = self.lesson().presets(lang);
            let key = match (report.chains.is_empty(), self.lesson().has_own_animation()) {
                (false, _) => "present_keys",
                (true, true) => "present_keys_no_chain",
                // Nothing for the space key to play.
                (true, false) => "present_keys_still",
            };
            let mut legend = tr(lang, key).to_owned();
            if !presets.is_empty() {
                legend.push_str(&crate::i18n::shell().fill(
                    lang,
                    "present_keys_presets",
                    &[("last", presets.len().min(9).to_string())],
                ));
            }
            ui.label(
                RichText::new(legend)
                    .text_style(egui::TextStyle::Small)
                    .color(palette::of(ui).secondary),
            );
        });

        let mut events = Vec::new();
        egui::CentralPanel::default().show(ui, |ui| {
            let available = ui.available_size();
            let side = (available.x * 0.44).clamp(280.0, 900.0);
            let view_size = egui::vec2(
                (available.x - side - 16.0).max(120.0),
                available.y.max(120.0),
            );
            ui.horizontal_top(|ui| {
                match views.get(view_index) {
                    Some(view) if self.pictures.is_some() => {
                        for event in self.view_at(ui, view, &scene, view_size) {
                            events.push((view_index, event));
                        }
                    }
                    _ => {
                        ui.allocate_ui(view_size, |ui| {
                            ui.label(
                                RichText::new(tr(lang, "no_gpu")).color(palette::of(ui).warning),
                            );
                        });
                    }
                }
                ui.vertical(|ui| {
                    ui.set_width(side);
                    if self.code.is_some() {
                        // The code beside the view, in place of the chain (`code=` or the
                        // bar's "Code").
                        egui::ScrollArea::both()
                            .id_salt("presenter_code")
                            .show(ui, |ui| self.code_panel(ui, &report));
                    } else {
                        self.presenter_numbers(ui, &report);
                    }
                });
            });
        });
        // A view, chain or exit chosen in the bar.
        if leave {
            self.set_presenter(None);
        } else if self.presenter.is_some() {
            if presenter.chain.is_some() {
                self.playback.key_chain.clone_from(&presenter.chain);
            }
            self.presenter = Some(presenter);
        }
        self.apply_view_events(&views, &scene, events, &ctx, frame);
    }

    /// The bar: the lesson, which view and chain are shown, full screen, leave. Returns
    /// whether "leave" was pressed.
    fn presenter_bar(
        &mut self,
        ui: &mut egui::Ui,
        views: &[crate::scene::View],
        view_index: usize,
        report: &crate::report::Report,
        presenter: &mut super::Presenter,
    ) -> bool {
        let lang = self.lang;
        let mut leave = false;
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(self.lesson().title(lang)).strong());
            ui.separator();
            if views.len() > 1 {
                let shown = views.get(view_index).map_or("", |v| v.title.as_str());
                egui::ComboBox::from_label(tr(lang, "present_view"))
                    .selected_text(shown)
                    .show_ui(ui, |ui| {
                        for view in views {
                            if ui
                                .selectable_label(
                                    view.id == shown_id(views, view_index),
                                    &view.title,
                                )
                                .clicked()
                            {
                                presenter.view = Some(view.id.to_owned());
                            }
                        }
                    });
            }
            let chain = self.keyed_chain(report);
            if report.chains.len() > 1 {
                let shown = chain.as_ref().map_or(String::new(), |c| c.name.clone());
                egui::ComboBox::from_label(tr(lang, "present_chain"))
                    .selected_text(shown)
                    .show_ui(ui, |ui| {
                        for c in &report.chains {
                            let selected = chain.as_ref().is_some_and(|k| k.id == c.id);
                            if ui.selectable_label(selected, &c.name).clicked() {
                                presenter.chain = Some(c.id.clone());
                            }
                        }
                    });
            }
            if ui
                .selectable_label(self.code.is_some(), tr(lang, "code_panel"))
                .clicked()
            {
                self.code = match self.code {
                    Some(_) => None,
                    None => Some(crate::code::Flavor::Gl),
                };
            }
            if ui.button(tr(lang, "present_fullscreen")).clicked() {
                self.toggle_fullscreen(ui.ctx());
            }
            if ui.button(tr(lang, "present_leave")).clicked() {
                leave = true;
            }
        });
        leave
    }

    /// Beside the view: the chain with the product so far, and the matrix of the factor the
    /// last step applied (or, in a lesson without chains, its first matrices).
    fn presenter_numbers(&mut self, ui: &mut egui::Ui, report: &crate::report::Report) {
        let lang = self.lang;
        if self.answer_hidden() {
            ui.label(
                RichText::new(tr(lang, "exercise_answer_hidden")).color(palette::of(ui).secondary),
            );
            return;
        }
        let Some(chain) = self.keyed_chain(report) else {
            for entry in report.matrices.iter().take(2) {
                matrix_view::matrix_card_numbers(ui, lang, entry);
            }
            // What the numbers mean (eigenvalues, energy, …), as many as fit.
            egui::Grid::new("presenter_facts")
                .spacing([12.0, 4.0])
                .show(ui, |ui| {
                    for fact in report.facts.iter().take(6) {
                        ui.label(&fact.label);
                        ui.label(RichText::new(&fact.value).monospace());
                        ui.end_row();
                    }
                });
            return;
        };
        let action = chain_card(ui, lang, report, &chain, self.playback.playing);
        self.apply_chain_action(&chain.id, action);
        let applied = chain.factors_applied(chain.step.min(chain.step_count()));
        let n = chain.factors.len();
        // The factor applied last (the rightmost one before any step).
        let factor = if applied == 0 {
            n.checked_sub(1)
        } else {
            Some(n - applied)
        };
        if let Some(entry) = factor
            .and_then(|i| chain.factors.get(i))
            .and_then(|id| report.matrix(id))
        {
            ui.add_space(4.0);
            matrix_view::matrix_card_numbers(ui, lang, entry);
        }
    }
}

fn shown_id(views: &[crate::scene::View], index: usize) -> &'static str {
    views.get(index).map_or("", |v| v.id)
}
