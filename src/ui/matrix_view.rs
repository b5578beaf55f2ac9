//! A 4×4 matrix: name, symbolic form, numbers (changed cells highlighted), or the reason it
//! is undefined; plus a menu to copy it in every export format.

use egui::RichText;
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
    label: &str,
) {
    sized_number_grid(ui, id, value, previous, 4, label);
}

/// [`number_grid`] of the top-left `size`×`size` block.
fn sized_number_grid(
    ui: &mut egui::Ui,
    id: impl std::hash::Hash + std::fmt::Debug,
    value: &Mat4,
    previous: Option<&Mat4>,
    size: usize,
    label: &str,
) {
    let rows = rows_of(value);
    let previous = previous.map(rows_of);
    let texts: Vec<Vec<String>> = rows
        .iter()
        .take(size)
        .map(|row| row.iter().take(size).map(|v| cell_text(*v)).collect())
        .collect();
    let changed =
        |r: usize, c: usize| previous.is_some_and(|p| (p[r][c] - rows[r][c]).abs() > 1e-6);
    let style = CellStyle::of(ui, &texts);
    table(ui, ("numbers", &id), label, |ui| {
        for (r, row) in texts.iter().enumerate() {
            for (c, text) in row.iter().enumerate() {
                let mut rich = RichText::new(text).monospace();
                if changed(r, c) {
                    // Colour and a shape: the changed cell is also underlined.
                    rich = rich
                        .background_color(palette::of(ui).changed)
                        .color(palette::of(ui).changed_text)
                        .underline();
                }
                style.cell(ui, rich);
            }
            ui.end_row();
        }
    });
}

/// Cells of one width (the widest entry plus room for a sign), right-aligned, with a gap
/// wider than a character between columns: `-0.354` never runs into its neighbour.
struct CellStyle {
    width: f32,
    height: f32,
}

impl CellStyle {
    fn of(ui: &egui::Ui, texts: &[Vec<String>]) -> Self {
        let widest = texts
            .iter()
            .flatten()
            .map(|t| t.chars().count())
            .max()
            .unwrap_or(1)
            .max(2);
        let font = egui::TextStyle::Monospace.resolve(ui.style());
        let char_width = ui.ctx().fonts_mut(|f| f.glyph_width(&font, '0'));
        let height = ui.ctx().fonts_mut(|f| f.row_height(&font));
        Self {
            // One character more than the widest entry: room for a minus sign.
            width: (widest as f32 + 1.0) * char_width,
            height,
        }
    }

    /// One cell, right-aligned in its column (in the accessibility tree, a label of the
    /// table: the page's mirror makes it a cell).
    fn cell(&self, ui: &mut egui::Ui, text: RichText) {
        ui.allocate_ui_with_layout(
            egui::vec2(self.width, self.height),
            egui::Layout::right_to_left(egui::Align::Center),
            |ui| {
                ui.set_min_size(egui::vec2(self.width, self.height));
                ui.add(egui::Label::new(text).wrap_mode(egui::TextWrapMode::Extend))
            },
        );
    }
}

/// A grid whose node in the accessibility tree is a table (its cells are its children).
fn table(
    ui: &mut egui::Ui,
    id: impl std::hash::Hash + std::fmt::Debug,
    label: &str,
    add: impl FnOnce(&mut egui::Ui),
) {
    let id = egui::Id::unique(id);
    ui.scope_builder(egui::UiBuilder::new().id_salt(id), |ui| {
        ui.ctx().accesskit_node_builder(ui.unique_id(), |node| {
            node.set_role(egui::accesskit::Role::Table);
            node.set_label(label);
        });
        egui::Grid::new(id).spacing([10.0, 2.0]).show(ui, add);
    });
}

fn symbolic_grid(
    ui: &mut egui::Ui,
    id: impl std::hash::Hash + std::fmt::Debug,
    cells: &[[String; 4]; 4],
    size: usize,
    label: &str,
) {
    let texts: Vec<Vec<String>> = cells
        .iter()
        .take(size)
        .map(|row| row.iter().take(size).cloned().collect())
        .collect();
    let style = CellStyle::of(ui, &texts);
    table(ui, ("symbolic", &id), label, |ui| {
        for row in &texts {
            for cell in row {
                let text = RichText::new(cell)
                    .monospace()
                    .color(palette::of(ui).secondary);
                style.cell(ui, text);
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
                symbolic_grid(
                    ui,
                    &entry.id,
                    cells,
                    entry.size,
                    &format!("{} ({})", entry.symbolic, tr(lang, "symbolic")),
                );
                ui.label("=");
            }
            match &entry.value {
                Ok(m) => sized_number_grid(ui, &entry.id, m, previous, entry.size, &entry.symbolic),
                Err(reason) => {
                    ui.vertical(|ui| {
                        ui.label(
                            RichText::new(tr(lang, "undefined"))
                                .strong()
                                .color(palette::of(ui).warning),
                        );
                        ui.label(
                            RichText::new(crate::report::reason_text(lang, reason))
                                .color(palette::of(ui).warning),
                        );
                    });
                }
            }
        };
        // Side by side when there is room for both grids, stacked otherwise.
        let factor = crate::ui::theme::current(ui.ctx()).text_factor();
        if ui.available_width() >= 430.0 * factor || entry.symbolic_cells.is_none() {
            ui.horizontal(body);
        } else {
            ui.vertical(body);
        }
    });
}

/// A matrix card with its name and numbers only (presenter mode, where the symbolic grid
/// beside them would not fit at twice the text size).
pub fn matrix_card_numbers(ui: &mut egui::Ui, lang: Language, entry: &MatrixEntry) {
    egui::Frame::group(ui.style()).show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(&entry.name).strong());
            ui.label(RichText::new(&entry.symbolic).monospace());
        });
        match &entry.value {
            Ok(m) => sized_number_grid(ui, &entry.id, m, None, entry.size, &entry.symbolic),
            Err(reason) => {
                ui.label(
                    RichText::new(crate::report::reason_text(lang, reason))
                        .color(palette::of(ui).warning),
                );
            }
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
