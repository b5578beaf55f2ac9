//! The exercise panel: the prompt and the given numbers, the answer's widget for its kind
//! (a grid of cells, a point's components, factors to put in order, options to choose, or
//! the goal of placing things in the lesson's own views, checked live), the verdict with the
//! mistake named and the wrong cells marked, hints one at a time, and the worked solution.

use egui::RichText;

use super::check::{check, Verdict};
use super::numbers::show;
use super::{Answer, Expected, Given, Problem, Spec};
use crate::i18n::{prose, tr, Language};
use crate::ui::palette;

/// An open exercise and what the student has typed so far (kept when the answer is
/// rejected or cannot be read).
#[derive(Clone, Debug)]
pub struct Session {
    pub lesson: &'static str,
    pub spec: Spec,
    pub seed: u32,
    /// The problem, made once while the exercise is open (again when the language changes).
    pub problem: Problem,
    /// The language `problem`'s texts are in.
    pub language: Language,
    /// Matrix cells row by row, or a point's components, as typed.
    pub cells: Vec<String>,
    /// The factors in the order the student has put them.
    pub order: Vec<String>,
    pub choice: Option<usize>,
    pub verdict: Option<Verdict>,
    /// Why the typed answer could not be read.
    pub unreadable: Option<String>,
    pub hints_shown: usize,
    pub solution_shown: bool,
}

impl std::fmt::Debug for Spec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Spec")
            .field("id", &self.id)
            .finish_non_exhaustive()
    }
}

/// What the panel asks the app to do (each a separate request of this frame).
#[derive(Default)]
#[expect(
    clippy::struct_excessive_bools,
    reason = "independent buttons of one panel, read once by the app"
)]
pub struct Action {
    /// Check this answer (and record the attempt).
    pub check: Option<Answer>,
    /// Check the lesson's current state (a place exercise, live).
    pub check_state: bool,
    pub close: bool,
    /// Open the same exercise with another seed.
    pub another: bool,
    /// Put the lesson in the solution's state.
    pub show_solution: bool,
}

impl Session {
    /// A fresh session for `problem`.
    pub fn new(
        lesson: &'static str,
        spec: Spec,
        seed: u32,
        problem: Problem,
        language: Language,
    ) -> Self {
        let cells = match &problem.expected {
            Expected::Matrix { rows, .. } => vec![String::new(); rows.len() * rows.len()],
            Expected::Point { value, .. } => vec![String::new(); value.len()],
            _ => Vec::new(),
        };
        let order = match &problem.expected {
            Expected::Order { shown, .. } => shown.clone(),
            _ => Vec::new(),
        };
        Self {
            lesson,
            spec,
            seed,
            problem,
            language,
            cells,
            order,
            choice: None,
            verdict: None,
            unreadable: None,
            hints_shown: 0,
            solution_shown: false,
        }
    }

    /// The typed answer, or why it cannot be read (the typing is kept either way).
    pub fn answer(&self, problem: &Problem, lang: Language) -> Result<Answer, String> {
        match &problem.expected {
            Expected::Matrix { rows, .. } => {
                let n = rows.len();
                let mut out = vec![vec![0.0; n]; n];
                for (i, text) in self.cells.iter().enumerate() {
                    let (r, c) = (i / n.max(1), i % n.max(1));
                    let value = parse_number(text).ok_or_else(|| {
                        crate::i18n::shell().fill(
                            lang,
                            "exercise_bad_cell",
                            &[
                                ("cell", format!("({}, {})", r + 1, c + 1)),
                                ("text", text.clone()),
                            ],
                        )
                    })?;
                    if let Some(slot) = out.get_mut(r).and_then(|row| row.get_mut(c)) {
                        *slot = value;
                    }
                }
                Ok(Answer::Matrix(out))
            }
            Expected::Point { names, .. } => self
                .cells
                .iter()
                .zip(names)
                .map(|(text, name)| {
                    parse_number(text).ok_or_else(|| {
                        crate::i18n::shell().fill(
                            lang,
                            "exercise_bad_component",
                            &[("name", name.clone()), ("text", text.clone())],
                        )
                    })
                })
                .collect::<Result<Vec<f64>, String>>()
                .map(Answer::Point),
            Expected::Order { .. } => Ok(Answer::Order(self.order.clone())),
            Expected::Choose { .. } => self
                .choice
                .map(Answer::Choice)
                .ok_or_else(|| tr(lang, "exercise_choose_one").to_owned()),
            Expected::Place { .. } => Err(tr(lang, "exercise_place_live").to_owned()),
        }
    }
}

/// A number as a student types it: `-1.5`, `−1,5` (a decimal comma), `1/3`, `-2/4`.
pub fn parse_number(text: &str) -> Option<f64> {
    let clean = text.trim().replace('−', "-").replace(',', ".");
    if clean.is_empty() || clean.len() > 40 {
        return None;
    }
    let value = match clean.split_once('/') {
        Some((a, b)) => a.trim().parse::<f64>().ok()? / b.trim().parse::<f64>().ok()?,
        None => clean.parse::<f64>().ok()?,
    };
    (value.is_finite() && value.abs() < 1e12).then_some(value)
}

/// The panel. `title` is the exercise's title in the lesson's language.
pub fn panel(
    ui: &mut egui::Ui,
    lang: Language,
    session: &mut Session,
    problem: &Problem,
    title: &str,
) -> Action {
    let mut action = Action::default();
    egui::Frame::group(ui.style()).show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(title).strong().size(16.0));
            ui.label(
                RichText::new(format!(
                    "{} · {} {}",
                    tr(lang, session.spec.kind.name_key()),
                    tr(lang, "exercise_seed"),
                    session.seed
                ))
                .color(palette::of(ui).secondary),
            );
        });
        crate::ui::prose::show(ui, &problem.prompt);
        given_grid(ui, lang, problem);
        ui.add_space(4.0);
        answer_widget(ui, lang, session, problem, &mut action);
        verdict_lines(ui, session);
        ui.add_space(4.0);
        ui.horizontal_wrapped(|ui| {
            if !matches!(problem.expected, Expected::Place { .. })
                && ui
                    .button(RichText::new(tr(lang, "exercise_check")).strong())
                    .clicked()
            {
                match session.answer(problem, lang) {
                    Ok(answer) => {
                        session.unreadable = None;
                        action.check = Some(answer);
                    }
                    Err(why) => session.unreadable = Some(why),
                }
            }
            let more_hints = session.hints_shown < problem.hints.len();
            if ui
                .add_enabled(more_hints, egui::Button::new(tr(lang, "exercise_hint")))
                .clicked()
            {
                session.hints_shown += 1;
            }
            if ui.button(tr(lang, "exercise_show_solution")).clicked() {
                session.solution_shown = true;
                action.show_solution = true;
            }
            if ui.button(tr(lang, "exercise_another")).clicked() {
                action.another = true;
            }
            if ui.button(tr(lang, "exercise_close")).clicked() {
                action.close = true;
            }
        });
        for (i, hint) in problem.hints.iter().take(session.hints_shown).enumerate() {
            ui.label(
                RichText::new(format!("{} {}: {hint}", tr(lang, "exercise_hint"), i + 1)).italics(),
            );
        }
        if session.solution_shown {
            ui.label(RichText::new(tr(lang, "exercise_solution")).strong());
            for (i, step) in problem.solution.iter().enumerate() {
                ui.label(format!("{}. {step}", i + 1));
            }
        }
    });
    action
}

/// The given values, numbers in the language's own notation (Portuguese: decimal comma).
fn given_grid(ui: &mut egui::Ui, lang: Language, problem: &Problem) {
    if problem.given.is_empty() {
        return;
    }
    egui::Grid::new("exercise_given")
        .spacing([10.0, 3.0])
        .show(ui, |ui| {
            for (name, given) in &problem.given {
                ui.label(name);
                match given {
                    Given::Number(x) => {
                        ui.label(RichText::new(prose(lang, &show(*x))).monospace());
                    }
                    Given::Vector(v) => {
                        let shown = prose(lang, &super::numbers::show_vector(v));
                        ui.label(RichText::new(shown).monospace());
                    }
                    Given::Text(t) => {
                        ui.label(t);
                    }
                    Given::Matrix(rows) => {
                        egui::Grid::new(("given_matrix", name)).show(ui, |ui| {
                            for row in rows {
                                for v in row {
                                    ui.label(RichText::new(format!("{:>7}", show(*v))).monospace());
                                }
                                ui.end_row();
                            }
                        });
                    }
                }
                ui.end_row();
            }
        });
}

fn answer_widget(
    ui: &mut egui::Ui,
    lang: Language,
    session: &mut Session,
    problem: &Problem,
    action: &mut Action,
) {
    let wrong = session
        .verdict
        .as_ref()
        .map(|v| v.wrong_cells.clone())
        .unwrap_or_default();
    match &problem.expected {
        Expected::Matrix { rows, .. } => {
            let n = rows.len().max(1);
            egui::Grid::new("exercise_cells")
                .spacing([4.0, 4.0])
                .show(ui, |ui| {
                    for (i, cell) in session.cells.iter_mut().enumerate() {
                        let (r, c) = (i / n, i % n);
                        let marked = wrong.contains(&(r, c));
                        let mut edit = egui::TextEdit::singleline(cell)
                            .desired_width(58.0)
                            .hint_text("0");
                        if marked {
                            edit = edit.background_color(palette::of(ui).wrong_cell);
                        }
                        let response = ui.add(edit);
                        let label = crate::i18n::shell().fill(
                            lang,
                            "exercise_cell",
                            &[
                                ("row", (r + 1).to_string()),
                                ("column", (c + 1).to_string()),
                            ],
                        );
                        response.widget_info(|| {
                            egui::WidgetInfo::labeled(egui::Role::TextInput, true, &label)
                        });
                        if marked {
                            ui.label(RichText::new("×").color(palette::of(ui).warning));
                        }
                        if c + 1 == n {
                            ui.end_row();
                        }
                    }
                });
        }
        Expected::Point { names, .. } => {
            ui.horizontal_wrapped(|ui| {
                for (cell, name) in session.cells.iter_mut().zip(names) {
                    let label = format!("{name} =");
                    ui.label(&label);
                    let response = ui.add(
                        egui::TextEdit::singleline(cell)
                            .desired_width(70.0)
                            .hint_text("0"),
                    );
                    response.widget_info(|| {
                        egui::WidgetInfo::labeled(egui::Role::TextInput, true, &label)
                    });
                }
            });
        }
        Expected::Order { .. } => order_widget(ui, lang, session),
        Expected::Choose { options, .. } => {
            for (i, option) in options.iter().enumerate() {
                let label = format!("({}) {option}", char::from(b'a' + (i as u8).min(25)));
                if ui.radio(session.choice == Some(i), label).clicked() {
                    session.choice = Some(i);
                }
            }
        }
        Expected::Place { names, target, .. } => {
            ui.label(
                RichText::new(crate::i18n::shell().fill(
                    lang,
                    "exercise_place_goal",
                    &[
                        ("names", format!("({})", names.join(", "))),
                        ("target", super::numbers::show_vector(target)),
                    ],
                ))
                .strong(),
            );
            ui.label(
                RichText::new(tr(lang, "exercise_place_live")).color(palette::of(ui).secondary),
            );
            action.check_state = true;
        }
    }
    if let Some(why) = &session.unreadable {
        ui.label(RichText::new(why).color(palette::of(ui).warning));
    }
}

/// The factors as buttons: ◀ / ▶ move one left or right.
fn order_widget(ui: &mut egui::Ui, lang: Language, session: &mut Session) {
    ui.label(RichText::new(tr(lang, "exercise_order_hint")).color(palette::of(ui).secondary));
    let mut swap = None;
    ui.horizontal_wrapped(|ui| {
        let n = session.order.len();
        for (i, factor) in session.order.iter().enumerate() {
            egui::Frame::group(ui.style()).show(ui, |ui| {
                ui.horizontal(|ui| {
                    let left = crate::i18n::shell().fill(
                        lang,
                        "exercise_move_left",
                        &[("factor", factor.clone())],
                    );
                    let right = crate::i18n::shell().fill(
                        lang,
                        "exercise_move_right",
                        &[("factor", factor.clone())],
                    );
                    let button = |ui: &mut egui::Ui, text: &str, enabled: bool, name: &str| {
                        let response = ui.add_enabled(enabled, egui::Button::new(text).small());
                        response.widget_info(|| {
                            egui::WidgetInfo::labeled(egui::Role::Button, enabled, name)
                        });
                        response.on_hover_text(name).clicked()
                    };
                    if button(ui, "◀", i > 0, &left) {
                        swap = Some((i - 1, i));
                    }
                    ui.label(RichText::new(factor).monospace().strong());
                    if button(ui, "▶", i + 1 < n, &right) {
                        swap = Some((i, i + 1));
                    }
                });
            });
        }
    });
    if let Some((a, b)) = swap {
        session.order.swap(a, b);
        session.verdict = None;
    }
}

fn verdict_lines(ui: &mut egui::Ui, session: &Session) {
    let Some(verdict) = &session.verdict else {
        return;
    };
    let (mark, color) = if verdict.correct {
        ("√", palette::of(ui).right)
    } else {
        ("×", palette::of(ui).warning)
    };
    ui.label(
        RichText::new(format!("{mark} {}", verdict.feedback))
            .color(color)
            .strong(),
    );
}

/// Checks `answer`, keeps the verdict in the session, and says whether it was right.
pub fn apply_check(
    session: &mut Session,
    problem: &Problem,
    answer: &Answer,
    lang: Language,
) -> bool {
    let verdict = check(problem, answer, lang);
    let correct = verdict.correct;
    session.verdict = Some(verdict);
    correct
}

#[cfg(test)]
mod tests {
    use super::parse_number;

    #[test]
    fn numbers_are_read_as_students_write_them() {
        assert_eq!(parse_number("-1.5"), Some(-1.5));
        assert_eq!(parse_number(" −1,5 "), Some(-1.5));
        assert_eq!(parse_number("1/4"), Some(0.25));
        assert_eq!(parse_number("-2/4"), Some(-0.5));
        assert_eq!(parse_number(""), None);
        assert_eq!(parse_number("abc"), None);
        assert_eq!(parse_number("1/0"), None);
        assert_eq!(parse_number("1e300"), None);
        assert_eq!(parse_number("NaN"), None);
    }
}
