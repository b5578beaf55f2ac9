//! The lesson layout: the top bar and the look's controls, the lesson list, the notices, the
//! views beside the matrix panel (stacked on a narrow screen), the explanation below.

use super::{LousaApp, Presenter};
use crate::exercise::Kind;
use crate::i18n::{tr, warning_text, Language};
use crate::report::camera_entries;
use crate::report::Severity;
use crate::ui::theme::ThemeChoice;
use crate::ui::viewport::{view_widget, ViewEvent};
use crate::ui::{
    chain::chain_card, matrix_view::matrix_card, palette, prose, vertex::vertex_table,
};
use egui::RichText;
use std::sync::Arc;

/// Below this width (points) the layout stacks and the lesson list becomes a menu.
pub(super) const NARROW_WIDTH: f32 = 820.0;

impl LousaApp {
    pub(super) fn top_bar(&mut self, ui: &mut egui::Ui, narrow: bool) {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("Lousa").heading().strong());
            if narrow {
                let title = self.lesson().title(self.lang);
                ui.toggle_value(&mut self.menus.lessons, format!("{title} ▾"))
                    .on_hover_text(tr(self.lang, "lessons"));
            } else {
                ui.label(RichText::new(self.lesson().title(self.lang)).strong());
            }
            ui.separator();
            for lang in Language::ALL {
                let name = if narrow {
                    lang.code().to_uppercase()
                } else {
                    lang.native_name().to_owned()
                };
                let response = ui
                    .selectable_label(self.lang == lang, name)
                    .on_hover_text(lang.native_name());
                if response.clicked() {
                    self.set_language(lang);
                }
            }
            ui.separator();
            if ui
                .button(tr(self.lang, "copy_link"))
                .on_hover_text(tr(self.lang, "copy_link_hint"))
                .clicked()
            {
                let link = self.link_to_copy();
                ui.ctx().copy_text(link.clone());
                self.status = Some(format!("{} {link}", tr(self.lang, "link_copied")));
            }
            ui.toggle_value(&mut self.menus.glossary, tr(self.lang, "glossary"))
                .on_hover_text(tr(self.lang, "glossary_hint"));
            ui.toggle_value(&mut self.menus.progress, tr(self.lang, "progress"))
                .on_hover_text(tr(self.lang, "progress_hint"));
            ui.separator();
            self.look_controls(ui);
        });
    }

    /// Theme, text size and presenter mode.
    pub(super) fn look_controls(&mut self, ui: &mut egui::Ui) {
        let lang = self.lang;
        let (next, name) = match self.look.theme {
            ThemeChoice::Dark => (ThemeChoice::Light, tr(lang, "theme_light")),
            ThemeChoice::Light => (ThemeChoice::Dark, tr(lang, "theme_dark")),
        };
        if ui
            .button(name)
            .on_hover_text(tr(lang, "theme_hint"))
            .clicked()
        {
            self.set_theme(next);
        }
        let step = crate::ui::theme::TEXT_SCALE_STEP;
        if ui
            .button("A−")
            .on_hover_text(tr(lang, "text_smaller"))
            .clicked()
        {
            self.set_text_scale(self.look.text_scale - step);
        }
        if ui
            .button("A+")
            .on_hover_text(tr(lang, "text_bigger"))
            .clicked()
        {
            self.set_text_scale(self.look.text_scale + step);
        }
        if ui
            .button(tr(lang, "present"))
            .on_hover_text(tr(lang, "present_hint"))
            .clicked()
        {
            self.set_presenter(Some(Presenter::default()));
        }
    }

    pub(super) fn lesson_list(&mut self, ui: &mut egui::Ui) {
        ui.heading(tr(self.lang, "lessons"));
        let mut chosen = None;
        for (i, lesson) in self.lessons.iter().enumerate() {
            let response = ui.selectable_label(i == self.current, lesson.title(self.lang));
            let response = response.on_hover_text(lesson.catalog().get(self.lang, "summary"));
            if response.clicked() {
                chosen = Some(i);
            }
        }
        if let Some(i) = chosen {
            self.current = i;
            self.playback.playing = false;
            self.exercises.open = None;
            self.menus.lessons = false;
            self.link_warnings.clear();
        }
    }

    pub(super) fn notices(&mut self, ui: &mut egui::Ui, report: &crate::report::Report) {
        let mut dismiss = false;
        if !self.link_warnings.is_empty() {
            egui::Frame::group(ui.style()).show(ui, |ui| {
                ui.horizontal(|ui| {
                    ui.label(
                        RichText::new(tr(self.lang, "link_problems"))
                            .strong()
                            .color(palette::of(ui).warning),
                    );
                    dismiss = ui.small_button(tr(self.lang, "dismiss")).clicked();
                });
                for warning in &self.link_warnings {
                    ui.label(
                        RichText::new(warning_text(self.lang, warning))
                            .color(palette::of(ui).warning),
                    );
                }
            });
        }
        if dismiss {
            self.link_warnings.clear();
        }
        // The lesson's notices explain its state, which would give an exercise away.
        let notices = if self.answer_hidden() {
            &[][..]
        } else {
            &report.notices[..]
        };
        for notice in notices {
            let color = match notice.severity {
                Severity::Warning => palette::of(ui).warning,
                Severity::Info => palette::of(ui).info,
            };
            egui::Frame::group(ui.style()).show(ui, |ui| {
                ui.set_width(ui.available_width());
                crate::ui::prose::line(ui, &notice.text, color);
            });
        }
    }

    pub(super) fn views(
        &mut self,
        ui: &mut egui::Ui,
        scene: &Arc<crate::scene::Scene>,
        views: &[crate::scene::View],
    ) -> Vec<(usize, ViewEvent)> {
        let mut events = Vec::new();
        if self.pictures.is_none() {
            egui::Frame::group(ui.style()).show(ui, |ui| {
                ui.label(RichText::new(tr(self.lang, "no_gpu")).color(palette::of(ui).warning));
            });
            return events;
        }
        let width = ui.available_width().max(120.0);
        let mut show = |app: &mut Self, ui: &mut egui::Ui, index: usize, size: egui::Vec2| {
            let shown = app.view_at(ui, &views[index], scene, size);
            events.extend(shown.into_iter().map(|event| (index, event)));
        };
        if views.is_empty() {
            return events;
        }
        let main_height = (width * 0.62).clamp(200.0, 560.0);
        show(self, ui, 0, egui::vec2(width, main_height));
        let rest = views.len() - 1;
        if rest > 0 {
            let per_row = if width > 900.0 {
                rest.min(3)
            } else if width > 520.0 {
                rest.min(2)
            } else {
                1
            };
            let gap = ui.spacing().item_spacing.x;
            let w = ((width - gap * (per_row as f32 - 1.0)) / per_row as f32).floor();
            let height = if per_row == 1 { w * 0.7 } else { w * 0.85 };
            let size = egui::vec2(w, height.floor());
            for row in (1..views.len()).collect::<Vec<_>>().chunks(per_row) {
                ui.horizontal(|ui| {
                    for &i in row {
                        show(self, ui, i, size);
                    }
                });
            }
        }
        events
    }

    /// One of the lesson's views at `size`: its picture (keyed by lesson and view, stable
    /// across frames) and its input; the size is remembered for the camera's aspect.
    pub(super) fn view_at(
        &mut self,
        ui: &mut egui::Ui,
        view: &crate::scene::View,
        scene: &Arc<crate::scene::Scene>,
        size: egui::Vec2,
    ) -> Vec<ViewEvent> {
        let key = egui::Id::unique(("view", self.lesson().id(), view.id));
        self.view_sizes.insert(view.id, size);
        view_widget(
            ui,
            self.lang,
            key,
            view,
            scene,
            size,
            self.pictures.as_ref(),
        )
    }

    pub(super) fn matrix_panel(
        &mut self,
        ui: &mut egui::Ui,
        report: &crate::report::Report,
        views: &[crate::scene::View],
    ) {
        let lang = self.lang;
        // Sliders wide enough for their steps (egui's default is 100 points: a 0.01 step over
        // −10…10 was a fifth of a pixel).
        ui.spacing_mut().slider_width = (ui.available_width() * 0.45).clamp(140.0, 260.0);
        self.exercise_panel(ui);
        self.exercise_list(ui);
        if self.answer_hidden() {
            ui.label(
                RichText::new(tr(lang, "exercise_answer_hidden")).color(palette::of(ui).secondary),
            );
            if self
                .exercises
                .open
                .as_ref()
                .is_some_and(|e| e.spec.kind != Kind::Place)
            {
                return;
            }
        }
        ui.heading(tr(lang, "parameters"));
        self.lesson_mut().controls_ui(ui, lang);
        ui.add_space(6.0);
        if self.answer_hidden() {
            return;
        }
        let keyed = self.keyed_chain(report).map(|c| c.id);
        for chain in &report.chains {
            let response =
                ui.scope(|ui| chain_card(ui, lang, report, chain, self.playback.playing));
            let action = response.inner;
            if self.playback.reveal_chain && keyed.as_ref() == Some(&chain.id) {
                // Stepped from the keyboard: the card comes into view with what it draws.
                response.response.scroll_to_me(None);
                self.playback.reveal_chain = false;
            }
            self.apply_chain_action(&chain.id, action);
        }
        if !report.vertex.is_empty() {
            ui.add_space(6.0);
            ui.label(RichText::new(tr(lang, "tracked_vertex")).strong());
            let current = report.chains.first().map_or(0, |c| c.step);
            vertex_table(ui, lang, &report.vertex, current);
        }
        crate::ui::fold::unless_unseen_at_start(ui, |ui| {
            self.facts_and_matrices(ui, report, views);
        });
    }

    /// The matrix panel's second half: facts, every matrix, the cameras' matrices.
    pub(super) fn facts_and_matrices(
        &self,
        ui: &mut egui::Ui,
        report: &crate::report::Report,
        views: &[crate::scene::View],
    ) {
        let lang = self.lang;
        if !report.facts.is_empty() {
            ui.add_space(6.0);
            egui::Grid::new("facts")
                .spacing([10.0, 3.0])
                .show(ui, |ui| {
                    for fact in &report.facts {
                        ui.label(&fact.label);
                        ui.label(RichText::new(&fact.value).monospace());
                        ui.end_row();
                    }
                });
        }
        ui.add_space(6.0);
        ui.heading(tr(lang, "matrices"));
        for entry in &report.matrices {
            matrix_card(ui, lang, entry, None);
        }
        egui::CollapsingHeader::new(tr(lang, "cameras"))
            .id_salt("cameras")
            .default_open(false)
            .show(ui, |ui| {
                ui.label(RichText::new(tr(lang, "cameras_hint")).weak());
                for view in views {
                    let aspect = self.aspect_of(view.id);
                    ui.label(RichText::new(format!("{} — Z · P · V", view.title)).strong());
                    for entry in camera_entries(view, aspect, lang) {
                        matrix_card(ui, lang, &entry, None);
                    }
                }
            });
    }

    /// The usual screen: the views (and the explanation) beside the matrix panel, or all of
    /// it stacked on a narrow screen.
    pub(super) fn lesson_layout(&mut self, ui: &mut egui::Ui, frame: &eframe::Frame, narrow: bool) {
        let ctx = ui.ctx().clone();
        let lang = self.lang;
        let report = self.lesson().report(self.lang);
        let scene = Arc::new(self.scene());
        let views = self.lesson().views(self.lang);
        let mut events = Vec::new();
        egui::CentralPanel::default().show(ui, |ui| {
            if narrow {
                let output = egui::ScrollArea::vertical()
                    .id_salt("stacked")
                    .scroll_source(scroll_source(&ctx))
                    .show(ui, |ui| {
                        self.notices(ui, &report);
                        events = self.views(ui, &scene, &views);
                        crate::ui::fold::unless_unseen_at_start(ui, |ui| {
                            self.matrix_panel(ui, &report, &views);
                        });
                        self.code_section(ui, &report);
                        self.explanation(ui);
                    });
                more_below_hint(ui, lang, &output);
            } else {
                let total = ui.available_width();
                let left = (total * 0.57).floor();
                ui.horizontal_top(|ui| {
                    ui.vertical(|ui| {
                        ui.set_width(left);
                        let output = egui::ScrollArea::vertical()
                            .id_salt("views_column")
                            .scroll_source(scroll_source(&ctx))
                            .show(ui, |ui| {
                                self.notices(ui, &report);
                                events = self.views(ui, &scene, &views);
                                self.code_section(ui, &report);
                                self.explanation(ui);
                            });
                        more_below_hint(ui, lang, &output);
                    });
                    ui.separator();
                    ui.vertical(|ui| {
                        // Both ways: wide tables (the vertex tracker) scroll instead of being cut.
                        let output = egui::ScrollArea::both()
                            .id_salt("matrix_column")
                            .scroll_source(scroll_source(&ctx))
                            .show(ui, |ui| {
                                self.matrix_panel(ui, &report, &views);
                            });
                        more_below_hint(ui, lang, &output);
                    });
                });
            }
        });
        self.apply_view_events(&views, &scene, events, &ctx, frame);
    }

    /// A view's aspect ratio as last shown (4:3 before it was).
    pub(super) fn aspect_of(&self, view: &str) -> f32 {
        self.view_sizes
            .get(view)
            .map_or(4.0 / 3.0, |s| s.x / s.y.max(1.0))
    }

    /// The Code panel, left out of the first frame while it is below the fold.
    pub(super) fn code_section(&mut self, ui: &mut egui::Ui, report: &crate::report::Report) {
        crate::ui::fold::unless_unseen_at_start(ui, |ui| self.code_panel(ui, report));
    }

    pub(super) fn explanation(&self, ui: &mut egui::Ui) {
        crate::ui::fold::unless_unseen_at_start(ui, |ui| {
            egui::CollapsingHeader::new(tr(self.lang, "explanation"))
                .id_salt("explanation")
                .default_open(true)
                .show(ui, |ui| {
                    prose::show(ui, self.lesson().catalog().get(self.lang, "body"));
                });
        });
    }

    pub(super) fn apply_view_events(
        &mut self,
        views: &[crate::scene::View],
        scene: &Arc<crate::scene::Scene>,
        events: Vec<(usize, ViewEvent)>,
        ctx: &egui::Context,
        frame: &eframe::Frame,
    ) {
        for (index, event) in events {
            match event {
                ViewEvent::Orbit(camera) => self.lesson_mut().set_orbit(views[index].id, camera),
                ViewEvent::DragHandle {
                    handle,
                    point_in_world,
                } => self.lesson_mut().drag_handle(handle, point_in_world),
                ViewEvent::PickHandle(handle) => self.lesson_mut().pick_handle(handle),
                ViewEvent::Click { origin, direction } => {
                    self.lesson_mut().click(views[index].id, origin, direction);
                }
                ViewEvent::ExportPng(scale) => {
                    self.start_png(ctx, frame, scene, &views[index], scale);
                }
            }
        }
    }
}

/// How the page scrolls: by dragging on a touch screen (egui's default), except while two
/// fingers turn a view.
pub(super) fn scroll_source(ctx: &egui::Context) -> egui::scroll_area::ScrollSource {
    let two_fingers = ctx.input(|i| i.multi_touch().is_some_and(|t| t.num_touches >= 2));
    egui::scroll_area::ScrollSource {
        drag: if two_fingers {
            egui::scroll_area::DragScroll::Never
        } else if crate::ui::viewport::coarse_pointer(ctx) {
            // A phone: the very first swipe scrolls (egui learns of the touch screen only
            // from the first touch, one frame too late for that swipe).
            egui::scroll_area::DragScroll::Always
        } else {
            egui::scroll_area::DragScroll::OnTouch
        },
        ..Default::default()
    }
}

/// A "more below" chip at the foot of a scroll area whose content goes on past its bottom
/// (a view cut by the window edge otherwise looks like the whole picture).
pub(super) fn more_below_hint<R>(
    ui: &egui::Ui,
    lang: crate::i18n::Language,
    output: &egui::scroll_area::ScrollAreaOutput<R>,
) {
    let hidden_below =
        output.content_size.y - (output.state.clamped_offset().y + output.inner_rect.height());
    if hidden_below <= 8.0 {
        return;
    }
    let palette = palette::of(ui);
    let rect = output.inner_rect;
    let font = egui::TextStyle::Small.resolve(ui.style());
    let painter = ui.painter_at(rect);
    // The last lines fade into the panel, so that the chip reads as "more below" rather than
    // as something laid over the text.
    const FADE: f32 = 32.0;
    let fade = egui::Rect::from_min_max(
        egui::pos2(rect.left(), rect.bottom() - FADE),
        rect.right_bottom(),
    );
    let mut mesh = egui::Mesh::default();
    let background = ui.visuals().panel_fill;
    for (corner, color) in [
        (fade.left_top(), egui::Color32::TRANSPARENT),
        (fade.right_top(), egui::Color32::TRANSPARENT),
        (fade.left_bottom(), background),
        (fade.right_bottom(), background),
    ] {
        mesh.colored_vertex(corner, color);
    }
    mesh.add_triangle(0, 1, 2);
    mesh.add_triangle(2, 1, 3);
    painter.add(mesh);
    let galley = painter.layout_no_wrap(tr(lang, "more_below").to_owned(), font, palette.chip_text);
    let at = egui::pos2(
        rect.center().x - galley.size().x / 2.0,
        rect.bottom() - galley.size().y - 8.0,
    );
    let chip = egui::Rect::from_min_size(at, galley.size()).expand2(egui::vec2(8.0, 3.0));
    painter.rect_filled(chip, 8.0, palette.chip.gamma_multiply(0.85));
    painter.galley(at, galley, palette.chip_text);
}
