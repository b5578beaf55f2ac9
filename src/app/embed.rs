//! Embed mode, for a course page (Moodle, slides, a blog): no lesson list or top bar, one
//! view filling the frame, an optional compact panel (the controls and the chain) under it,
//! and a small link that opens the same state in the full app. The host page drives it with
//! `postMessage` (see `web.rs`).

use std::sync::Arc;

use egui::RichText;

use super::LousaApp;
use crate::i18n::tr;
use crate::ui::{chain::chain_card, palette};

impl LousaApp {
    /// The whole frame in embed mode.
    pub(super) fn embed_ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        let lang = self.lang;
        let report = self.lesson().report(lang);
        let scene = Arc::new(self.scene());
        let views = self.lesson().views(lang);
        let embedding = self.embedding.clone().unwrap_or_default();
        let view_index = embedding
            .view
            .as_deref()
            .and_then(|id| views.iter().position(|v| v.id == id))
            .unwrap_or(0);
        egui::Panel::bottom("embed_bar").show(ui, |ui| {
            ui.horizontal(|ui| {
                ui.label(
                    RichText::new(self.lesson().title(lang))
                        .text_style(egui::TextStyle::Small)
                        .color(palette::of(ui).secondary),
                );
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                    let link = self.standalone_link();
                    ui.add(
                        egui::Hyperlink::from_label_and_url(tr(lang, "embed_open"), link)
                            .open_in_new_tab(true),
                    );
                });
            });
        });
        let mut events = Vec::new();
        egui::CentralPanel::default().show(ui, |ui| {
            let available = ui.available_size();
            let view_height = if embedding.panel {
                (available.y * 0.62).max(120.0)
            } else {
                available.y
            };
            let size = egui::vec2(available.x.max(120.0), view_height.max(120.0));
            match views.get(view_index) {
                Some(view) if self.pictures.is_some() => {
                    for event in self.view_at(ui, view, &scene, size) {
                        events.push((view_index, event));
                    }
                }
                _ => {
                    ui.label(RichText::new(tr(lang, "no_gpu")).color(palette::of(ui).warning));
                }
            }
            if embedding.panel {
                egui::ScrollArea::vertical()
                    .id_salt("embed_panel")
                    .show(ui, |ui| {
                        ui.spacing_mut().slider_width =
                            (ui.available_width() * 0.45).clamp(120.0, 260.0);
                        self.lesson_mut().controls_ui(ui, lang);
                        if let Some(chain) = self.keyed_chain(&report) {
                            let action =
                                chain_card(ui, lang, &report, &chain, self.playback.playing);
                            self.apply_chain_action(&chain.id, action);
                        }
                    });
            }
        });
        self.apply_view_events(&views, &scene, events, &ctx, frame);
    }
}
