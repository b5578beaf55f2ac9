//! The Code panel: the lesson's listing in the chosen flavour, its numbers dragged or typed
//! back into the lesson through its parameter list, the current chain factor's lines
//! highlighted, the slide's version beside a corrected line, a copy button, and the
//! standalone page to download.

use egui::{RichText, Ui};

use super::LousaApp;
use crate::code::{Flavor, Line, Listing, Number, Piece};
use crate::i18n::tr;
use crate::scene::WORLD_VIEW;
use crate::ui::palette;

/// A number the student changed in the code: its key, component and new value.
struct Edit {
    key: String,
    component: Option<usize>,
    value: f64,
}

impl LousaApp {
    /// The Code panel (closed until opened; `code=` in the link opens it).
    pub(super) fn code_panel(&mut self, ui: &mut Ui, report: &crate::report::Report) {
        let lang = self.lang;
        let response = egui::CollapsingHeader::new(tr(lang, "code_panel"))
            .id_salt("code_panel")
            .open(Some(self.code.is_some()))
            .show(ui, |ui| {
                let flavor = self.code.unwrap_or(Flavor::Gl);
                let listing = self.lesson().code(flavor, lang, self.aspect_of(WORLD_VIEW));
                self.code_toolbar(ui, flavor, &listing);
                let mut hint = tr(lang, "code_hint").to_owned();
                if !report.chains.is_empty() {
                    hint = format!("{hint} {}", tr(lang, "code_hint_chain"));
                }
                ui.label(RichText::new(hint).color(palette::of(ui).secondary));
                let factor = current_factor(report);
                if let Some(edit) = show_listing(ui, &listing, factor.as_deref(), lang) {
                    let warnings = crate::lesson::fields::set_number(
                        self.lesson_mut(),
                        &edit.key,
                        edit.component,
                        edit.value,
                    );
                    self.link_warnings = warnings;
                }
            });
        if response.header_response.clicked() {
            self.code = match self.code {
                Some(_) => None,
                None => Some(Flavor::Gl),
            };
        }
    }

    /// The flavour switch, the copy button and the page download.
    fn code_toolbar(&mut self, ui: &mut Ui, flavor: Flavor, listing: &Listing) {
        let lang = self.lang;
        ui.horizontal_wrapped(|ui| {
            for choice in Flavor::ALL {
                if ui
                    .selectable_label(flavor == choice, choice.label())
                    .clicked()
                {
                    self.code = Some(choice);
                }
            }
            ui.separator();
            if ui.button(tr(lang, "code_copy")).clicked() {
                ui.ctx().copy_text(listing.text());
                self.status = Some(format!("{} — {}", tr(lang, "code_copied"), flavor.label()));
            }
            if ui.button(tr(lang, "code_download_page")).clicked() {
                self.download_page();
            }
        });
    }

    /// Writes the standalone page of the current state (see [`crate::code::page`]).
    fn download_page(&mut self) {
        let lang = self.lang;
        let aspect = self.aspect_of(WORLD_VIEW);
        let page = crate::code::page::lesson_page(self.lesson(), lang, aspect);
        let file_name = format!("lousa-{}.html", self.lesson().id());
        self.status = Some(
            match crate::platform::save_file(&file_name, page.as_bytes()) {
                Ok(place) => tr(lang, "code_page_saved").replace("{file}", &place),
                Err(e) => e,
            },
        );
    }
}

/// The factor the chain's current step applied last (`S` of S·T·N at step 3), if any.
fn current_factor(report: &crate::report::Report) -> Option<String> {
    let chain = report.chains.first()?;
    let len = chain.factors.len();
    (1..=len)
        .contains(&chain.step)
        .then(|| chain.factors[len - chain.step].clone())
}

/// The listing, one row a line; returns a number the student changed.
fn show_listing(
    ui: &mut Ui,
    listing: &Listing,
    factor: Option<&str>,
    lang: crate::i18n::Language,
) -> Option<Edit> {
    let colors = palette::of(ui);
    let mut edit = None;
    egui::Frame::NONE
        .fill(colors.extreme)
        .inner_margin(6.0)
        .corner_radius(4.0)
        .show(ui, |ui| {
            egui::ScrollArea::horizontal()
                .id_salt("code_lines")
                .show(ui, |ui| {
                    ui.spacing_mut().item_spacing = egui::vec2(0.0, 1.0);
                    for (i, line) in listing.lines.iter().enumerate() {
                        ui.push_id(i, |ui| {
                            if let Some((slide, erratum)) = &line.slide {
                                slide_row(ui, line.indent, slide, erratum, lang);
                            }
                            let on = factor.is_some() && line.factor.as_deref() == factor;
                            if let Some(e) = line_row(ui, line, on, lang) {
                                edit = Some(e);
                            }
                        });
                    }
                });
        });
    edit
}

/// The slide's version of a line, struck through, with the slip's name.
fn slide_row(ui: &mut Ui, indent: usize, slide: &str, erratum: &str, lang: crate::i18n::Language) {
    let colors = palette::of(ui);
    ui.horizontal(|ui| {
        ui.label(RichText::new("    ".repeat(indent)).monospace());
        ui.label(
            RichText::new(slide)
                .monospace()
                .strikethrough()
                .color(colors.warning),
        );
        ui.label(
            RichText::new(format!("  ← {} ({erratum})", tr(lang, "code_slide")))
                .monospace()
                .color(colors.warning),
        );
    });
}

/// One line: code and comments as text, bound numbers as drag values.
fn line_row(
    ui: &mut Ui,
    line: &Line,
    highlighted: bool,
    lang: crate::i18n::Language,
) -> Option<Edit> {
    let colors = palette::of(ui);
    let mut edit = None;
    let fill = if highlighted {
        colors.applied
    } else {
        egui::Color32::TRANSPARENT
    };
    egui::Frame::NONE.fill(fill).show(ui, |ui| {
        ui.horizontal(|ui| {
            let text_color = if highlighted {
                colors.applied_text
            } else {
                colors.text
            };
            let mut code = "    ".repeat(line.indent);
            for (j, piece) in line.pieces.iter().enumerate() {
                match piece {
                    Piece::Code(text) => code += text,
                    Piece::Number(number) if number.bound.is_none() => code += &number.literal(),
                    Piece::Number(number) => {
                        flush(ui, &mut code, text_color);
                        if let Some(e) = ui.push_id(j, |ui| number_widget(ui, number, lang)).inner {
                            edit = Some(e);
                        }
                    }
                    Piece::Comment(comment) => {
                        flush(ui, &mut code, text_color);
                        let gap = if line.pieces.len() > 1 { "  " } else { "" };
                        ui.label(
                            RichText::new(format!("{gap}// {comment}"))
                                .monospace()
                                .color(colors.secondary),
                        );
                    }
                }
            }
            flush(ui, &mut code, text_color);
            if line.pieces.is_empty() {
                ui.label(RichText::new(" ").monospace());
            }
        });
    });
    edit
}

fn flush(ui: &mut Ui, code: &mut String, color: egui::Color32) {
    if !code.is_empty() {
        ui.label(RichText::new(std::mem::take(code)).monospace().color(color));
    }
}

/// A bound number: drag it or click and type; its step is its last digit.
fn number_widget(ui: &mut Ui, number: &Number, lang: crate::i18n::Language) -> Option<Edit> {
    let bound = number.bound.as_ref()?;
    let mut value = number.value;
    let step = 10f64.powi(-(number.decimals as i32));
    let response = ui.add(
        egui::DragValue::new(&mut value)
            .speed(step)
            .fixed_decimals(number.decimals)
            .custom_formatter(|v, _| crate::code::listing::literal(v, number.decimals)),
    );
    let name = format!(
        "{}{}",
        bound.key,
        bound
            .component
            .map(|c| format!("[{c}]"))
            .unwrap_or_default()
    );
    // Screen readers and tests find the number by its parameter: `d · Code`.
    ui.ctx().accesskit_node_builder(response.id, |node| {
        node.set_label(format!("{name} · {}", tr(lang, "code_panel")));
    });
    let response = response.on_hover_text(name);
    (response.changed() && value != number.value).then(|| Edit {
        key: bound.key.clone(),
        component: bound.component,
        value,
    })
}
