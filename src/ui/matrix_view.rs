//! A 4×4 matrix: name, symbolic form, numbers (changed cells highlighted), or the reason it
//! is undefined; plus a menu to copy it in every export format.

use egui::{Color32, RichText};
use glam::Mat4;

use super::palette;
use crate::export::{self, Format, Named};
use crate::i18n::{tr, Language};
use crate::math::rows_of;
use crate::report::{MatrixEntry, MatrixValue};

/// A matrix entry as shown in a cell: integers without decimals, others with up to 3.
pub fn cell_text(v: f32) -> String {
    if !v.is_finite() {
        return "—".to_owned();
    }
    if (v - v.round()).abs() < 5e-4 {
        return crate::numfmt::num(v.round(), 0);
    }
    let s = crate::numfmt::num(v, 3);
    s.trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// The grid of numbers; cells differing from `previous` get a highlight.
pub fn number_grid(
    ui: &mut egui::Ui,
    id: impl std::hash::Hash + std::fmt::Debug,
    value: &Mat4,
    previous: Option<&Mat4>,
) {
    sized_number_grid(ui, id, value, previous, 4);
}

/// [`number_grid`] of the top-left `size`×`size` block.
fn sized_number_grid(
    ui: &mut egui::Ui,
    id: impl std::hash::Hash + std::fmt::Debug,
    value: &Mat4,
    previous: Option<&Mat4>,
    size: usize,
) {
    let rows = rows_of(value);
    let previous = previous.map(rows_of);
    egui::Grid::new(("numbers", id))
        .spacing([4.0, 2.0])
        .show(ui, |ui| {
            for (r, row) in rows.iter().enumerate().take(size) {
                for (c, v) in row.iter().enumerate().take(size) {
                    let mut text = RichText::new(format!("{:>6}", cell_text(*v))).monospace();
                    if previous.is_some_and(|p| (p[r][c] - v).abs() > 1e-6) {
                        text = text
                            .background_color(palette::CHANGED)
                            .color(Color32::WHITE);
                    }
                    ui.label(text);
                }
                ui.end_row();
            }
        });
}

fn symbolic_grid(
    ui: &mut egui::Ui,
    id: impl std::hash::Hash + std::fmt::Debug,
    cells: &[[String; 4]; 4],
    size: usize,
) {
    egui::Grid::new(("symbolic", id))
        .spacing([4.0, 2.0])
        .show(ui, |ui| {
            for row in cells.iter().take(size) {
                for cell in row.iter().take(size) {
                    ui.label(RichText::new(format!("{cell:>5}")).monospace().weak());
                }
                ui.end_row();
            }
        });
}

/// The "copy as" menu for one matrix.
pub fn copy_menu(ui: &mut egui::Ui, lang: Language, name: &str, value: &MatrixValue) {
    let Ok(matrix) = value else {
        return;
    };
    ui.menu_button(tr(lang, "copy_as"), |ui| {
        for format in Format::ALL {
            if ui.button(format.label()).clicked() {
                let text = export::matrix(
                    format,
                    &Named {
                        name,
                        matrix: *matrix,
                    },
                );
                ui.ctx().copy_text(text);
                ui.close();
            }
        }
    });
}

/// A whole matrix card.
pub fn matrix_card(
    ui: &mut egui::Ui,
    lang: Language,
    entry: &MatrixEntry,
    previous: Option<&Mat4>,
) {
    egui::Frame::group(ui.style()).show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(&entry.name).strong());
            ui.label(RichText::new(&entry.symbolic).monospace());
            // The export formats are 4×4 ones (mat4, glMultMatrixf, ...).
            if entry.size == 4 {
                copy_menu(ui, lang, &entry.symbolic, &entry.value);
            }
        });
        let body = |ui: &mut egui::Ui| {
            if let Some(cells) = &entry.symbolic_cells {
                symbolic_grid(ui, &entry.id, cells, entry.size);
                ui.label("=");
            }
            match &entry.value {
                Ok(m) => sized_number_grid(ui, &entry.id, m, previous, entry.size),
                Err(reason) => {
                    ui.vertical(|ui| {
                        ui.label(
                            RichText::new(tr(lang, "undefined"))
                                .strong()
                                .color(palette::WARNING),
                        );
                        ui.label(
                            RichText::new(crate::report::reason_text(lang, reason))
                                .color(palette::WARNING),
                        );
                    });
                }
            }
        };
        // Side by side when there is room for both grids, stacked otherwise.
        if ui.available_width() >= 430.0 || entry.symbolic_cells.is_none() {
            ui.horizontal(body);
        } else {
            ui.vertical(body);
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_are_short_and_never_nan() {
        assert_eq!(cell_text(1.0), "1");
        assert_eq!(cell_text(-0.5), "-0.5");
        assert_eq!(cell_text(1.0 / 3.0), "0.333");
        assert_eq!(cell_text(-0.00001), "0");
        assert_eq!(cell_text(f32::NAN), "—");
    }
}
