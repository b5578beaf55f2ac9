//! The vertex tracker: a picked vertex after every step, before and after ÷w.

use egui::{RichText, TextStyle};

use super::palette;
use crate::i18n::{tr, Language};
use crate::numfmt;
use crate::report::VertexStage;

/// Space between the table's columns.
const COLUMN_GAP: f32 = 10.0;

/// One stage as the table shows it.
struct Row<'a> {
    label: &'a str,
    /// `(x, y, z, w)`, or `None` where undefined.
    homogeneous: Option<String>,
    /// After ÷w: the coordinates, or why there are none.
    divided: Divided<'a>,
}

enum Divided<'a> {
    Value(String),
    Note(&'a str),
    Missing,
}

/// The table of stages. The row of the current step is highlighted; at a chain's final
/// `÷w` step (`current == stages.len()`), the last row's divided value is highlighted too.
///
/// The homogeneous and the divided coordinates sit side by side where the panel has the room,
/// and one under the other where it has not (a narrow window), so that neither runs off its
/// edge.
pub fn vertex_table(ui: &mut egui::Ui, lang: Language, stages: &[VertexStage], current: usize) {
    let divided_step = current >= stages.len();
    let current = current.min(stages.len().saturating_sub(1));
    let rows: Vec<Row<'_>> = stages
        .iter()
        .map(|stage| Row {
            label: &stage.label,
            homogeneous: stage.homogeneous.map(|h| numfmt::vec4(h, 2)),
            divided: match (stage.divided, &stage.note) {
                (Some(d), _) => Divided::Value(numfmt::vec3(d, 2)),
                (None, Some(note)) => Divided::Note(note),
                (None, None) => Divided::Missing,
            },
        })
        .collect();
    let stacked = ui.available_width() < side_by_side_width(ui, lang, &rows);
    let palette = palette::of(ui);
    egui::Grid::new("vertex_stages")
        .striped(true)
        .spacing([COLUMN_GAP, 3.0])
        .show(ui, |ui| {
            // Coordinates never wrap: a cell stacks them instead.
            ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Extend);
            ui.label(RichText::new(tr(lang, "stage")).strong());
            let homogeneous = RichText::new(tr(lang, "homogeneous")).strong();
            let after = RichText::new(tr(lang, "after_division")).strong();
            pair(ui, stacked, homogeneous, after);
            ui.end_row();
            for (i, row) in rows.iter().enumerate() {
                let mut label = RichText::new(row.label).monospace();
                if i == current {
                    label = label
                        .background_color(palette.applied)
                        .color(palette.applied_text);
                }
                ui.label(label);
                let homogeneous = match &row.homogeneous {
                    Some(h) => RichText::new(h).monospace(),
                    None => RichText::new("—").weak(),
                };
                let divided = match &row.divided {
                    Divided::Value(d) if divided_step && i == current => RichText::new(d)
                        .monospace()
                        .background_color(palette.applied)
                        .color(palette.applied_text),
                    Divided::Value(d) => RichText::new(d).monospace(),
                    Divided::Note(note) => RichText::new(*note).color(palette.warning),
                    Divided::Missing => RichText::new("—").weak(),
                };
                pair(ui, stacked, homogeneous, divided);
                ui.end_row();
            }
        });
}

/// The homogeneous and the divided column of a row: two cells, or one under the other in
/// one cell when `stacked`.
fn pair(ui: &mut egui::Ui, stacked: bool, homogeneous: RichText, divided: RichText) {
    if stacked {
        ui.vertical(|ui| {
            ui.label(homogeneous);
            ui.label(divided);
        });
    } else {
        ui.label(homogeneous);
        ui.label(divided);
    }
}

/// The width the three columns take side by side: the widest text of each, and the gaps.
fn side_by_side_width(ui: &egui::Ui, lang: Language, rows: &[Row<'_>]) -> f32 {
    let width = |text: &str, style: TextStyle| {
        ui.painter()
            .layout_no_wrap(
                text.to_owned(),
                style.resolve(ui.style()),
                egui::Color32::PLACEHOLDER,
            )
            .size()
            .x
    };
    let widest = |header: &str, cells: &mut dyn Iterator<Item = (&str, TextStyle)>| {
        cells.fold(width(header, TextStyle::Body), |w, (text, style)| {
            w.max(width(text, style))
        })
    };
    let stage = widest(
        tr(lang, "stage"),
        &mut rows.iter().map(|r| (r.label, TextStyle::Monospace)),
    );
    let homogeneous = widest(
        tr(lang, "homogeneous"),
        &mut rows
            .iter()
            .filter_map(|r| Some((r.homogeneous.as_deref()?, TextStyle::Monospace))),
    );
    let divided = widest(
        tr(lang, "after_division"),
        &mut rows.iter().filter_map(|r| match &r.divided {
            Divided::Value(d) => Some((d.as_str(), TextStyle::Monospace)),
            Divided::Note(note) => Some((*note, TextStyle::Body)),
            Divided::Missing => None,
        }),
    );
    stage + homogeneous + divided + 2.0 * COLUMN_GAP
}
