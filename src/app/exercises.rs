//! The shell's exercises: opening one (its scene in the lesson's views), its panel and the
//! list of a lesson's exercises, checking answers (typed, or the lesson's state for a placing
//! exercise), and the progress overview.

use super::LousaApp;
use crate::exercise::progress::{Progress, ProgressStore};
use crate::exercise::ui::Session;
use crate::exercise::{Answer, Spec};
use crate::i18n::tr;
use crate::ui::palette;
use egui::RichText;

impl LousaApp {
    /// Keeps the student's progress in `store` (the browser's localStorage, a file), and
    /// reads what it holds.
    pub fn with_progress_store(mut self, store: Box<dyn ProgressStore>) -> Self {
        self.exercises.progress = store
            .load()
            .map(|text| Progress::from_json(&text))
            .unwrap_or_default();
        self.exercises.store = store;
        self
    }

    /// What the student has tried and solved.
    pub fn progress(&self) -> &Progress {
        &self.exercises.progress
    }

    /// Opens an exercise of the current lesson: its scene in the lesson's views.
    pub fn open_exercise(&mut self, spec: Spec, seed: u32) {
        self.start_exercise(spec, seed, true);
    }

    /// Opens an exercise, with its scene in the lesson's views or (`scene` false) the
    /// lesson's state as it is.
    pub(super) fn start_exercise(&mut self, spec: Spec, seed: u32, scene: bool) {
        let lesson_id = self.lesson().id();
        let problem = spec.problem(seed, self.lesson().text(self.lang));
        if scene {
            let warnings = self.lesson_mut().load_state(&problem.scene_state);
            if !warnings.is_empty() {
                log::warn!("exercise {} scene: {warnings:?}", spec.id);
            }
        }
        self.playback.playing = false;
        self.exercises.open = Some(Session::new(lesson_id, spec, seed, problem, self.lang));
    }

    /// The open exercise's problem in the interface's language (made again only when the
    /// language changed since it was made).
    pub(super) fn refresh_problem(&mut self) {
        let lang = self.lang;
        let text = self.lesson().text(lang);
        if let Some(session) = self.exercises.open.as_mut().filter(|s| s.language != lang) {
            session.problem = session.spec.problem(session.seed, text);
            session.language = lang;
        }
    }

    /// Whether the lesson's numbers (matrices, chains, the tracked vertex, facts, notices) are held
    /// back because they would give away the open exercise's answer: until it is solved or
    /// its solution shown. The controls stay for a place exercise (they are what the
    /// student moves), and go for the others.
    pub fn answer_hidden(&self) -> bool {
        self.exercises
            .open
            .as_ref()
            .is_some_and(|e| !e.solution_shown && !e.verdict.as_ref().is_some_and(|v| v.correct))
    }

    /// What the views draw: the lesson's scene, with an open placing exercise's goal marked.
    pub fn scene(&self) -> crate::scene::Scene {
        let mut scene = self.lesson().scene(self.lang);
        self.mark_exercise_goal(&mut scene);
        scene
    }

    /// Marks a placing exercise's goal in every view (a point and the word "goal").
    pub(super) fn mark_exercise_goal(&self, scene: &mut crate::scene::Scene) {
        let Some(session) = &self.exercises.open else {
            return;
        };
        for at in crate::exercise::goal_marks(&session.problem) {
            scene
                .point(
                    at,
                    crate::scene::palette::GOAL,
                    16.0,
                    crate::scene::LAYER_ALL,
                )
                .on_top = true;
            scene.label(
                at + glam::Vec3::new(0.0, 0.25, 0.0),
                tr(self.lang, "exercise_goal_mark"),
                crate::scene::palette::GOAL,
                crate::scene::LAYER_ALL,
            );
        }
    }

    /// The open exercise.
    pub fn exercise(&self) -> Option<&Session> {
        self.exercises.open.as_ref()
    }

    /// Checks an answer to the open exercise given as JSON (the shape `lousa exercise
    /// --answer` takes) as if typed: the verdict is shown and the attempt recorded. For a
    /// host page or a test driving the app from outside.
    pub fn answer_json(&mut self, json: &str) -> Result<crate::exercise::Verdict, String> {
        let lang = self.lang;
        self.refresh_problem();
        let mut session = self.exercises.open.take().ok_or("no exercise is open")?;
        let problem = session.problem.clone();
        let parsed = serde_json::from_str(json)
            .map_err(|e| e.to_string())
            .and_then(|value| problem.parse_answer(&value));
        let result = parsed.map(|answer| {
            crate::exercise::ui::apply_check(&mut session, &problem, &answer, lang);
            session.verdict.clone()
        });
        let lesson = session.lesson;
        let id = session.spec.id;
        let seed = session.seed;
        self.exercises.open = Some(session);
        let verdict = result?.ok_or("no verdict")?;
        self.record_attempt(lesson, id, seed, verdict.correct);
        Ok(verdict)
    }

    /// An answer was checked: recorded, and saved on the device.
    pub(super) fn record_attempt(
        &mut self,
        lesson: &str,
        exercise: &str,
        seed: u32,
        correct: bool,
    ) {
        self.platform
            .exercise_checked(lesson, exercise, seed, correct);
        self.exercises.progress.record(lesson, exercise, correct);
        let text = self.exercises.progress.to_json();
        self.exercises.store.save(&text);
    }

    /// The open exercise's panel (at the top of the matrix column) and what it asks for.
    pub(super) fn exercise_panel(&mut self, ui: &mut egui::Ui) {
        let lang = self.lang;
        self.refresh_problem();
        let Some(mut session) = self.exercises.open.take() else {
            return;
        };
        let text = self.lesson().text(lang);
        let problem = session.problem.clone();
        let title = text.get(&session.spec.title_key()).to_owned();
        let action = crate::exercise::ui::panel(ui, lang, &mut session, &problem, &title);
        if let Some(answer) = action.check {
            let correct = crate::exercise::ui::apply_check(&mut session, &problem, &answer, lang);
            self.record_attempt(session.lesson, session.spec.id, session.seed, correct);
        }
        if action.check_state {
            let answer = Answer::State(self.lesson_mut().state_query());
            let was_right = session.verdict.as_ref().is_some_and(|v| v.correct);
            let correct = crate::exercise::ui::apply_check(&mut session, &problem, &answer, lang);
            // Reaching the goal counts once, and not after the solution was shown.
            if correct && !was_right && !session.solution_shown {
                self.record_attempt(session.lesson, session.spec.id, session.seed, true);
            }
        }
        if action.show_solution {
            let _ = self.lesson_mut().load_state(&problem.solution_state);
        }
        if action.close {
            return;
        }
        if action.another {
            let next = if session.seed >= *crate::exercise::SEEDS.end() {
                *crate::exercise::SEEDS.start()
            } else {
                session.seed + 1
            };
            self.open_exercise(session.spec, next);
            return;
        }
        self.exercises.open = Some(session);
    }

    /// The lesson's exercises with the student's record of each, when none is open.
    pub(super) fn exercise_list(&mut self, ui: &mut egui::Ui) {
        let specs = self.lesson().exercises();
        if specs.is_empty() || self.exercises.open.is_some() {
            return;
        }
        let lang = self.lang;
        let lesson_id = self.lesson().id();
        let text = self.lesson().text(lang);
        let (solved, _) = self.exercises.progress.lesson_summary(lesson_id);
        let heading = format!(
            "{} — {}",
            tr(lang, "exercises"),
            crate::i18n::shell().fill(
                lang,
                "exercises_summary",
                &[
                    ("solved", solved.to_string()),
                    ("count", specs.len().to_string())
                ],
            )
        );
        let mut chosen = None;
        egui::CollapsingHeader::new(RichText::new(heading).strong())
            .id_salt("exercises")
            .default_open(false)
            .show(ui, |ui| {
                for spec in specs {
                    let record = self.exercises.progress.get(lesson_id, spec.id);
                    ui.horizontal_wrapped(|ui| {
                        if ui.button(text.get(&spec.title_key())).clicked() {
                            chosen = Some(*spec);
                        }
                        ui.label(
                            RichText::new(tr(lang, spec.kind.name_key()))
                                .color(palette::of(ui).secondary),
                        );
                        if record.solved {
                            ui.label(
                                RichText::new(tr(lang, "exercise_solved_mark"))
                                    .color(palette::of(ui).right),
                            );
                        } else if record.tried > 0 {
                            ui.label(crate::i18n::shell().fill(
                                lang,
                                "exercise_tried_mark",
                                &[("tried", record.tried.to_string())],
                            ));
                        }
                    });
                }
            });
        if let Some(spec) = chosen {
            // A new variant each time: the seed follows the attempts so far.
            let record = self.exercises.progress.get(lesson_id, spec.id);
            self.open_exercise(spec, 1 + record.tried % *crate::exercise::SEEDS.end());
        }
    }

    /// Every lesson's solved and tried exercises, and a way to erase them.
    pub(super) fn progress_window(&mut self, ctx: &egui::Context) {
        let lang = self.lang;
        let mut open = self.menus.progress;
        let mut reset = false;
        egui::Window::new(tr(lang, "progress"))
            .open(&mut open)
            .collapsible(false)
            .default_width(380.0)
            .show(ctx, |ui| {
                ui.label(
                    RichText::new(tr(lang, "progress_title")).color(palette::of(ui).secondary),
                );
                egui::Grid::new("progress_grid")
                    .striped(true)
                    .show(ui, |ui| {
                        for lesson in &self.lessons {
                            let count = lesson.exercises().len();
                            if count == 0 {
                                continue;
                            }
                            let (solved, tried) =
                                self.exercises.progress.lesson_summary(lesson.id());
                            ui.label(lesson.title(lang));
                            ui.label(crate::i18n::shell().fill(
                                lang,
                                "progress_lesson",
                                &[
                                    ("solved", solved.to_string()),
                                    ("count", count.to_string()),
                                    ("tried", tried.to_string()),
                                ],
                            ));
                            ui.end_row();
                        }
                    });
                if ui.button(tr(lang, "progress_reset")).clicked() {
                    reset = true;
                }
            });
        self.menus.progress = open;
        if reset {
            self.exercises.progress = Progress::default();
            let text = self.exercises.progress.to_json();
            self.exercises.store.save(&text);
        }
    }
}
