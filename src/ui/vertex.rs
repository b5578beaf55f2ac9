//! The vertex tracker: a picked vertex after every step, before and after ÷w.

use egui::RichText;

use super::palette;
use crate::i18n::{tr, Language};
use crate::numfmt;
use crate::report::VertexStage;

/// The table of stages. The row of the current step is highlighted; at a chain's final
/// `÷w` step (`current == stages.len()`), the last row's divided value is highlighted too.
pub fn vertex_table(ui: &mut egui::Ui, lang: Language, stages: &[VertexStage], current: usize) {
    let divided_step = current >= stages.len();
    let current = current.min(stages.len().saturating_sub(1));
    egui::Grid::new("vertex_stages")
        .striped(true)
        .spacing([10.0, 3.0])
        .show(ui, |ui| {
            ui.label(RichText::new(tr(lang, "stage")).strong());
            ui.label(RichText::new(tr(lang, "homogeneous")).strong());
            ui.label(RichText::new(tr(lang, "after_division")).strong());
            ui.end_row();
            for (i, stage) in stages.iter().enumerate() {
                let mut label = RichText::new(&stage.label).monospace();
                if i == current {
                    label = label
                        .background_color(palette::of(ui).applied)
                        .color(palette::of(ui).applied_text);
                }
                ui.label(label);
                match stage.homogeneous {
                    Some(h) => ui.label(RichText::new(numfmt::vec4(h, 2)).monospace()),
                    None => ui.label(RichText::new("—").weak()),
                };
                match (stage.divided, &stage.note) {
                    (Some(d), _) => {
                        let mut text = RichText::new(numfmt::vec3(d, 2)).monospace();
                        if divided_step && i == current {
                            text = text
                                .background_color(palette::of(ui).applied)
                                .color(palette::of(ui).applied_text);
                        }
                        ui.label(text)
                    }
                    (None, Some(note)) => {
                        ui.label(RichText::new(note).color(palette::of(ui).warning))
                    }
                    (None, None) => ui.label(RichText::new("—").weak()),
                };
                ui.end_row();
            }
        });
}
