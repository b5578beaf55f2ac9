//! Exercises with automatic checking. Each lesson lists its exercises ([`Spec`]); a spec
//! turns a seed into a [`Problem`] — the numbers the student sees (kept away from the
//! degenerate cases), the reference answer computed by the lesson's own math, the named
//! mistakes a student makes (each with what to say), hints, the worked solution, and the
//! lesson state whose views show the exercise's scene. [`check`] compares an [`Answer`]
//! with it the way a teacher would.

pub mod check;
pub mod draw;
pub mod progress;
pub mod sheet;
pub mod ui;

use crate::i18n::Text;

pub use check::{check, Verdict};

/// What the student does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Types a matrix in a grid.
    Matrix,
    /// Types a point (or another vector).
    Point,
    /// Drags and turns the lesson's own controls until a goal holds.
    Place,
    /// Puts given factors in the right order.
    Order,
    /// Picks one of several options.
    Choose,
}

impl Kind {
    pub const ALL: [Self; 5] = [
        Self::Matrix,
        Self::Point,
        Self::Place,
        Self::Order,
        Self::Choose,
    ];

    /// The stable name used in JSON and on the command line.
    pub fn code(self) -> &'static str {
        match self {
            Self::Matrix => "matrix",
            Self::Point => "point",
            Self::Place => "place",
            Self::Order => "order",
            Self::Choose => "choose",
        }
    }

    /// Shell catalog key of the kind's name.
    pub fn name_key(self) -> &'static str {
        match self {
            Self::Matrix => "exercise_kind_matrix",
            Self::Point => "exercise_kind_point",
            Self::Place => "exercise_kind_place",
            Self::Order => "exercise_kind_order",
            Self::Choose => "exercise_kind_choose",
        }
    }
}

/// Seeds a problem may be made from (a link's `seed` outside is reported).
pub const SEEDS: std::ops::RangeInclusive<u32> = 1..=999_999;

/// One exercise of a lesson.
#[derive(Clone, Copy)]
pub struct Spec {
    /// Stable id (links `ex=<id>`, the command line).
    pub id: &'static str,
    pub kind: Kind,
    /// Key of the title in the lesson's catalog.
    pub title: &'static str,
    /// Makes the problem of a seed, in the language of `t` (the lesson's catalog).
    pub make: fn(seed: u32, t: Text) -> Problem,
}

/// A value the student is given.
#[derive(Clone, Debug, PartialEq)]
pub enum Given {
    Number(f64),
    Vector(Vec<f64>),
    Matrix(Vec<Vec<f64>>),
    Text(String),
}

/// What counts as right.
#[derive(Clone, Debug)]
pub enum Expected {
    /// Rows of a square matrix, each cell within `tolerance`; `up_to_scale` accepts any
    /// non-zero multiple (a homogeneous matrix and its multiples act alike).
    Matrix {
        rows: Vec<Vec<f64>>,
        tolerance: f64,
        up_to_scale: bool,
    },
    /// A vector with named components, each within `tolerance`.
    Point {
        value: Vec<f64>,
        names: Vec<String>,
        tolerance: f64,
    },
    /// The factors in the right order (left to right as written); `shown` is the order
    /// they are offered in.
    Order {
        factors: Vec<String>,
        shown: Vec<String>,
    },
    /// One right option; every option has its own explanation.
    Choose {
        options: Vec<String>,
        correct: usize,
        explanations: Vec<String>,
    },
    /// A goal on the lesson's state: `measure` reads the quantity from a link state (with
    /// the lesson's math), which must come within `tolerance` of `target`.
    Place {
        measure: fn(&str) -> Option<Vec<f64>>,
        target: Vec<f64>,
        names: Vec<String>,
        tolerance: f64,
        /// World points the views mark as the goal (the spot a shadow must fall on, the
        /// target of the tip), where the goal has a place.
        marks: Vec<[f64; 3]>,
    },
}

/// What the student answered.
#[derive(Clone, Debug, PartialEq)]
pub enum Answer {
    Matrix(Vec<Vec<f64>>),
    Point(Vec<f64>),
    Order(Vec<String>),
    Choice(usize),
    /// The lesson's state (its link query) after the student placed things.
    State(String),
}

/// A mistake a student makes, recognised by the wrong answer it leads to.
#[derive(Clone, Debug)]
pub struct Mistake {
    /// Stable id (`transposed`, `sign`, `order`, `no_divide`, `degrees_as_radians`, …).
    pub id: &'static str,
    pub answer: Answer,
    /// What to tell the student, in the lesson's words.
    pub feedback: String,
}

impl Mistake {
    pub fn new(id: &'static str, answer: Answer, feedback: String) -> Self {
        Self {
            id,
            answer,
            feedback,
        }
    }
}

/// A problem made from a seed.
#[derive(Clone, Debug)]
pub struct Problem {
    pub prompt: String,
    /// The numbers the student sees, by name.
    pub given: Vec<(String, Given)>,
    pub expected: Expected,
    pub mistakes: Vec<Mistake>,
    /// Hints, from the general to the particular.
    pub hints: Vec<String>,
    /// The worked solution, step by step.
    pub solution: Vec<String>,
    /// The lesson state whose views show the exercise (the answer not drawn).
    pub scene_state: String,
    /// The lesson state that shows the answer in the lesson.
    pub solution_state: String,
}

impl Problem {
    /// The reference answer, as an [`Answer`] (for a place exercise: the solution's state).
    pub fn reference(&self) -> Answer {
        match &self.expected {
            Expected::Matrix { rows, .. } => Answer::Matrix(rows.clone()),
            Expected::Point { value, .. } => Answer::Point(value.clone()),
            Expected::Order { factors, .. } => Answer::Order(factors.clone()),
            Expected::Choose { correct, .. } => Answer::Choice(*correct),
            Expected::Place { .. } => Answer::State(self.solution_state.clone()),
        }
    }

    /// The reference answer as JSON (matrices as rows, points as arrays).
    pub fn reference_json(&self) -> serde_json::Value {
        answer_json(&self.reference())
    }

    /// Reads an answer from JSON of the shape the reference has: rows, an array, a list of
    /// factor names, an option's index, or `{"state": "…"}`.
    pub fn parse_answer(&self, json: &serde_json::Value) -> Result<Answer, String> {
        use serde_json::Value;
        let numbers = |v: &Value| -> Result<Vec<f64>, String> {
            v.as_array()
                .ok_or("expected an array of numbers")?
                .iter()
                .map(|x| {
                    x.as_f64()
                        .filter(|x| x.is_finite())
                        .ok_or_else(|| format!("{x} is not a number"))
                })
                .collect()
        };
        match &self.expected {
            Expected::Matrix { .. } => {
                let rows = json.as_array().ok_or("expected the matrix as rows")?;
                Ok(Answer::Matrix(
                    rows.iter().map(numbers).collect::<Result<_, _>>()?,
                ))
            }
            Expected::Point { .. } => Ok(Answer::Point(numbers(json)?)),
            Expected::Order { .. } => Ok(Answer::Order(
                json.as_array()
                    .ok_or("expected the factors' names in order")?
                    .iter()
                    .map(|f| {
                        f.as_str()
                            .map(str::to_owned)
                            .ok_or("a factor is not a name")
                    })
                    .collect::<Result<_, _>>()?,
            )),
            Expected::Choose { .. } => json
                .as_u64()
                .and_then(|i| usize::try_from(i).ok())
                .map(Answer::Choice)
                .ok_or_else(|| "expected the chosen option's number".to_owned()),
            Expected::Place { .. } => json
                .get("state")
                .and_then(Value::as_str)
                .map(|s| Answer::State(s.to_owned()))
                .ok_or_else(|| "expected {\"state\": \"<link state>\"}".to_owned()),
        }
    }
}

/// An answer as JSON.
pub fn answer_json(answer: &Answer) -> serde_json::Value {
    use serde_json::json;
    match answer {
        Answer::Matrix(rows) => json!(rows),
        Answer::Point(v) => json!(v),
        Answer::Order(f) => json!(f),
        Answer::Choice(i) => json!(i),
        Answer::State(s) => json!({ "state": s }),
    }
}

/// A given value as JSON.
pub fn given_json(given: &Given) -> serde_json::Value {
    use serde_json::json;
    match given {
        Given::Number(x) => json!(x),
        Given::Vector(v) => json!(v),
        Given::Matrix(m) => json!(m),
        Given::Text(s) => json!(s),
    }
}

/// Keeps the mistakes the checker tells apart: when two slips give the same answer for a
/// seed (or one gives the right answer), only the first is named.
pub fn keep_distinct(mut problem: Problem) -> Problem {
    let mistakes = std::mem::take(&mut problem.mistakes);
    for mistake in mistakes {
        let (id, answer) = (mistake.id, mistake.answer.clone());
        problem.mistakes.push(mistake);
        let verdict = check(&problem, &answer, crate::i18n::Language::En);
        if verdict.correct || verdict.mistake != Some(id) {
            problem.mistakes.pop();
        }
    }
    problem
}

/// The world points a placing exercise's goal is marked at (none for other kinds).
pub fn goal_marks(problem: &Problem) -> Vec<glam::Vec3> {
    match &problem.expected {
        Expected::Place { marks, .. } => marks
            .iter()
            .map(|m| glam::Vec3::new(m[0] as f32, m[1] as f32, m[2] as f32))
            .filter(|m| m.is_finite())
            .collect(),
        _ => Vec::new(),
    }
}

/// Finds a lesson's exercise by id.
pub fn find(specs: &[Spec], id: &str) -> Option<Spec> {
    specs.iter().find(|s| s.id == id).copied()
}

/// The rows of a glam matrix, in f64 (mathematical order).
pub fn rows4(m: &glam::Mat4) -> Vec<Vec<f64>> {
    crate::math::rows_of(m)
        .iter()
        .map(|row| row.iter().map(|v| f64::from(*v)).collect())
        .collect()
}

/// The rows of a matrix, transposed (the commonest slip).
pub fn transposed(rows: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let n = rows.len();
    (0..n)
        .map(|c| {
            (0..n)
                .map(|r| rows[r].get(c).copied().unwrap_or(0.0))
                .collect()
        })
        .collect()
}

/// What every exercise of `lesson` must satisfy, for each seed in `seeds` and both
/// languages: the problem has a prompt and finite numbers, and no text shows a catalog key or
/// an unfilled `{placeholder}`; its reference answer is accepted; each named mistake differs
/// from the reference and is recognised as itself; answers nudged away from the reference
/// (and from every mistake) are rejected; the scene's and the solution's states open in the
/// lesson without a warning (every 20th seed). Lessons' tests call it over 1,000 seeds; it
/// panics with the seed and what failed.
pub fn audit(
    spec: &Spec,
    lesson: &mut dyn crate::lesson::Lesson,
    seeds: std::ops::RangeInclusive<u32>,
) {
    use crate::i18n::Language;
    let catalog = lesson.catalog();
    for seed in seeds {
        for lang in Language::ALL {
            let problem = (spec.make)(seed, Text { catalog, lang });
            let at = format!("{} seed {seed} ({})", spec.id, lang.code());
            for text in shown_texts(&problem) {
                assert!(
                    !text.contains('{') && !text.contains('}'),
                    "{at}: a placeholder is left: {text}"
                );
            }
            if seed % 20 == 1 && lang == Language::Pt {
                for state in [&problem.scene_state, &problem.solution_state] {
                    let warnings = lesson.load_state(state);
                    assert!(warnings.is_empty(), "{at}: {state}: {warnings:?}");
                }
            }
            assert!(!problem.prompt.trim().is_empty(), "{at}: no prompt");
            assert!(
                !crate::i18n::looks_like_a_key(&problem.prompt),
                "{at}: the prompt is a catalog key: {}",
                problem.prompt
            );
            for text in problem.hints.iter().chain(&problem.solution) {
                assert!(
                    !crate::i18n::looks_like_a_key(text),
                    "{at}: a key shown: {text}"
                );
            }
            for mistake in &problem.mistakes {
                assert!(
                    !crate::i18n::looks_like_a_key(&mistake.feedback),
                    "{at}: a key shown: {}",
                    mistake.feedback
                );
            }
            assert_finite(&problem, &at);
            let reference = problem.reference();
            let verdict = check(&problem, &reference, lang);
            assert!(
                verdict.correct,
                "{at}: the reference is rejected: {verdict:?}"
            );
            for mistake in &problem.mistakes {
                let verdict = check(&problem, &mistake.answer, lang);
                assert!(
                    !verdict.correct,
                    "{at}: mistake {} gives the right answer",
                    mistake.id
                );
                assert_eq!(
                    verdict.mistake,
                    Some(mistake.id),
                    "{at}: mistake {} not recognised: {verdict:?}",
                    mistake.id
                );
            }
            if let Some(wrong) = nudged(&problem, seed) {
                let verdict = check(&problem, &wrong, lang);
                assert!(
                    !verdict.correct,
                    "{at}: a wrong answer {wrong:?} is accepted"
                );
            }
        }
    }
}

/// Every text a problem shows: prompt, hints, solution, feedback, options, explanations.
fn shown_texts(problem: &Problem) -> Vec<String> {
    let mut texts = vec![problem.prompt.clone()];
    texts.extend(problem.hints.iter().cloned());
    texts.extend(problem.solution.iter().cloned());
    texts.extend(problem.mistakes.iter().map(|m| m.feedback.clone()));
    if let Expected::Choose {
        options,
        explanations,
        ..
    } = &problem.expected
    {
        texts.extend(options.iter().chain(explanations).cloned());
    }
    texts
}

fn assert_finite(problem: &Problem, at: &str) {
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite() && x.abs() < 1e6);
    for (name, given) in &problem.given {
        let ok = match given {
            Given::Number(x) => finite(&[*x]),
            Given::Vector(v) => finite(v),
            Given::Matrix(m) => m.iter().all(|r| finite(r)),
            Given::Text(t) => !t.is_empty(),
        };
        assert!(ok, "{at}: given {name} is degenerate: {given:?}");
    }
    match &problem.expected {
        Expected::Matrix { rows, .. } => {
            assert!(
                rows.iter().all(|r| finite(r) && r.len() == rows.len()),
                "{at}: {rows:?}"
            );
        }
        Expected::Point { value, names, .. } => {
            assert!(
                finite(value) && value.len() == names.len(),
                "{at}: {value:?}"
            );
        }
        Expected::Order { factors, shown } => {
            let (mut a, mut b) = (factors.clone(), shown.clone());
            a.sort();
            b.sort();
            assert_eq!(a, b, "{at}: the shown factors are not the factors");
            assert_ne!(
                factors, shown,
                "{at}: the factors are shown already in order"
            );
        }
        Expected::Choose {
            options,
            correct,
            explanations,
        } => {
            assert!(*correct < options.len(), "{at}: no right option");
            assert_eq!(
                options.len(),
                explanations.len(),
                "{at}: an option without explanation"
            );
        }
        Expected::Place {
            measure, target, ..
        } => {
            assert!(finite(target), "{at}: {target:?}");
            assert!(
                measure(&problem.scene_state).is_some(),
                "{at}: the exercise's own scene is degenerate"
            );
        }
    }
}

/// A wrong answer near the reference (for a place exercise: the scene's own start, which
/// must not already satisfy the goal).
fn nudged(problem: &Problem, seed: u32) -> Option<Answer> {
    let bump = 0.37 + f64::from(seed % 7) * 0.11;
    match &problem.expected {
        Expected::Matrix { rows, .. } => {
            let mut rows = rows.clone();
            let n = rows.len();
            let (r, c) = ((seed as usize) % n, (seed as usize / n) % n);
            rows[r][c] += bump;
            Some(Answer::Matrix(rows))
        }
        Expected::Point { value, .. } => {
            let mut value = value.clone();
            let i = seed as usize % value.len().max(1);
            if let Some(v) = value.get_mut(i) {
                *v += bump;
            }
            Some(Answer::Point(value))
        }
        Expected::Order { factors, .. } => {
            let mut wrong = factors.clone();
            wrong.rotate_left(1);
            (wrong != *factors).then_some(Answer::Order(wrong))
        }
        Expected::Choose {
            options, correct, ..
        } => Some(Answer::Choice((correct + 1) % options.len().max(1))),
        Expected::Place { .. } => Some(Answer::State(problem.scene_state.clone())),
    }
}
