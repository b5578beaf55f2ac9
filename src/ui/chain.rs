//! A composition chain `A · B · C · p` with step back / forward / play: the factors applied
//! so far are highlighted, and the product so far is shown with the cells that the last
//! step changed.

use egui::RichText;

use super::matrix_view::{copy_menu, number_grid};
use super::palette;
use crate::export::{self, Format, Named};
use crate::i18n::{tr, Language};
use crate::report::{partial_product, ChainEntry, Report};

/// What the student asked for.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ChainAction {
    pub step: Option<usize>,
    pub toggle_play: bool,
}

/// The chain card. `playing` shows the play button as "pause".
pub fn chain_card(
    ui: &mut egui::Ui,
    lang: Language,
    report: &Report,
    chain: &ChainEntry,
    playing: bool,
) -> ChainAction {
    let mut action = ChainAction::default();
    let factors = report.chain_factors(chain);
    let n = chain.factors.len();
    let steps = chain.step_count();
    let step = chain.step.min(steps);
    let applied = chain.factors_applied(step);
    // The formula's size follows the text scale.
    let formula = 18.0 * crate::ui::theme::current(ui.ctx()).text_factor();
    egui::Frame::group(ui.style()).show(ui, |ui| {
        ui.label(RichText::new(&chain.name).strong());
        // The formula, factors applied so far highlighted (they apply right to left).
        ui.horizontal_wrapped(|ui| {
            ui.spacing_mut().item_spacing.x = 4.0;
            if chain.divide {
                let text = RichText::new("(").monospace().size(formula);
                ui.label(text);
            }
            for (i, id) in chain.factors.iter().enumerate() {
                let is_applied = i >= n - applied;
                let mut text = RichText::new(id).monospace().size(formula);
                if is_applied {
                    text = text
                        .background_color(palette::of(ui).applied)
                        .color(palette::of(ui).applied_text);
                }
                ui.label(text).on_hover_text(
                    report
                        .matrix(id)
                        .map_or_else(String::new, |m| format!("{} — {}", m.name, m.symbolic)),
                );
                ui.label(RichText::new("·").monospace().size(formula));
            }
            ui.label(RichText::new(&chain.vertex_name).monospace().size(formula));
            if chain.divide {
                let mut text = RichText::new(") ÷ w").monospace().size(formula);
                if step > n {
                    text = text
                        .background_color(palette::of(ui).applied)
                        .color(palette::of(ui).applied_text);
                }
                ui.label(text);
            }
        });
        ui.horizontal_wrapped(|ui| {
            if ui
                .add_enabled(step > 0, egui::Button::new(tr(lang, "step_first")))
                .clicked()
            {
                action.step = Some(0);
            }
            if ui
                .add_enabled(step > 0, egui::Button::new(tr(lang, "step_back")))
                .clicked()
            {
                action.step = Some(step - 1);
            }
            if ui
                .add_enabled(step < steps, egui::Button::new(tr(lang, "step_forward")))
                .clicked()
            {
                action.step = Some(step + 1);
            }
            let play = if playing {
                tr(lang, "pause")
            } else {
                tr(lang, "play")
            };
            if ui.button(play).clicked() {
                action.toggle_play = true;
            }
            ui.label(RichText::new(format!("{} {step} / {steps}", tr(lang, "step"))).weak());
        });
        if let Some(caption) = chain.captions.get(step) {
            ui.label(caption);
        }
        // The product of the applied factors, and what the last step changed.
        let so_far = partial_product(&factors, applied);
        let before = (applied > 0)
            .then(|| partial_product(&factors, applied - 1))
            .and_then(Result::ok);
        let names = if applied == 0 {
            "I".to_owned()
        } else {
            chain.factors[n - applied..].join("·")
        };
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(format!("{}: {names}", tr(lang, "applied_so_far"))).weak());
            copy_menu(ui, lang, &names, &so_far);
            copy_chain_menu(ui, lang, chain, &factors);
        });
        match &so_far {
            Ok(m) => number_grid(ui, ("chain", &chain.id), m, before.as_ref(), &names),
            Err(reason) => {
                ui.label(
                    RichText::new(crate::report::reason_text(lang, reason))
                        .color(palette::of(ui).warning),
                );
            }
        }
    });
    action
}

fn copy_chain_menu(
    ui: &mut egui::Ui,
    lang: Language,
    chain: &ChainEntry,
    factors: &[crate::report::MatrixValue],
) {
    let Ok(values) = factors.iter().cloned().collect::<Result<Vec<_>, _>>() else {
        return;
    };
    let Ok(product) = partial_product(factors, factors.len()) else {
        return;
    };
    ui.menu_button(tr(lang, "copy_chain_as"), |ui| {
        for format in Format::ALL {
            if ui.button(format.label()).clicked() {
                let named: Vec<Named> = chain
                    .factors
                    .iter()
                    .zip(&values)
                    .map(|(name, matrix)| Named {
                        name,
                        matrix: *matrix,
                    })
                    .collect();
                let text = export::chain(
                    format,
                    &named,
                    &Named {
                        name: &chain.id,
                        matrix: product,
                    },
                );
                ui.ctx().copy_text(text);
                ui.close();
            }
        }
    });
}
