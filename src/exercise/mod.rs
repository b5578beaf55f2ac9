//! Exercises with automatic checking. Each lesson lists its exercises ([`Spec`]); a spec
//! turns a seed into a [`Problem`] — the numbers the student sees (kept away from the
//! degenerate cases), the reference answer computed by the lesson's own math, the named
//! mistakes a student makes (each with what to say), hints, the worked solution, and the
//! lesson state whose views show the exercise's scene. [`check`] compares an [`Answer`]
//! with it the way a teacher would.

#[cfg(test)]
mod audit;
pub mod check;
pub mod numbers;
pub mod progress;
pub mod seeded;
pub mod sheet;
#[cfg(test)]
pub(crate) mod testing;
pub mod texts;
pub mod ui;

use crate::i18n::Text;

pub use check::{check, Verdict};
pub use texts::Texts;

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

/// How close a number typed by hand must come (relative above 1) when the references are
/// short decimals, three places at most: what most exercises accept.
pub const TYPED_BY_HAND: f64 = 0.005;

/// One exercise of a lesson.
#[derive(Clone, Copy)]
pub struct Spec {
    /// Stable id (links `ex=<id>`, the command line); its texts are the catalog's
    /// `exercise_<id>_…` (see [`Texts`]).
    pub id: &'static str,
    pub kind: Kind,
    /// Makes the problem of a seed with the exercise's texts (see [`Spec::problem`]).
    make: fn(seed: u32, t: &mut Texts) -> Problem,
    /// Whether the lesson's warning about the solution's state is what the exercise is
    /// about (a point with no image, an unstable step); otherwise the audit requires the
    /// lesson to have no warning there.
    pub warning_is_the_point: bool,
}

impl Spec {
    pub const fn new(
        id: &'static str,
        kind: Kind,
        make: fn(seed: u32, t: &mut Texts) -> Problem,
    ) -> Self {
        Self {
            id,
            kind,
            make,
            warning_is_the_point: false,
        }
    }

    /// An exercise whose solution's state may carry the lesson's warning: the warning is
    /// what it teaches.
    pub const fn about_a_warning(self) -> Self {
        Self {
            warning_is_the_point: true,
            ..self
        }
    }

    /// The catalog key of the exercise's title.
    pub fn title_key(&self) -> String {
        Texts::title_key(self.id)
    }

    /// The problem of `seed`, in the language of `t` (the lesson's catalog): the maker's,
    /// with the named mistakes the checker cannot tell apart left out (see
    /// [`keep_distinct`]).
    pub fn problem(&self, seed: u32, t: Text) -> Problem {
        keep_distinct(self.made(seed, t), t.lang)
    }

    /// The problem as the maker made it, every named mistake still in (the audit compares
    /// it with [`Spec::problem`]'s to see that no concept mistake was lost).
    pub(crate) fn made(&self, seed: u32, t: Text) -> Problem {
        (self.make)(seed, &mut Texts::new(t, self.id))
    }
}

/// A value the student is given.
#[derive(Clone, Debug, PartialEq)]
pub enum Given {
    Number(f64),
    Vector(Vec<f64>),
    Matrix(Vec<Vec<f64>>),
    Text(String),
}

impl Given {
    /// A named number.
    pub fn number(name: impl Into<String>, value: f64) -> (String, Given) {
        (name.into(), Given::Number(value))
    }

    /// Numbers, each with its name.
    pub fn numbers<const N: usize>(names: [&str; N], values: [f64; N]) -> Vec<(String, Given)> {
        names
            .into_iter()
            .zip(values)
            .map(|(name, value)| Self::number(name, value))
            .collect()
    }

    /// A named vector.
    pub fn vector(name: impl Into<String>, value: &[f64]) -> (String, Given) {
        (name.into(), Given::Vector(value.to_vec()))
    }
}

/// What counts as right.
#[derive(Clone, Debug)]
pub enum Expected {
    /// Rows of a square matrix, each cell within `tolerance`; `up_to_scale` accepts any
    /// positive multiple (k·M with k > 0 maps every point to the same place after ÷ w and
    /// clips the same; k < 0 makes every w negative, so clipping removes everything).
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

impl Expected {
    /// Factors to put in the order they are written, shown to the student in a drawn order
    /// other than that one.
    pub fn order(factors: Vec<String>, seeded: &mut seeded::Seeded) -> Self {
        let shown = seeded.shuffled(&factors);
        Expected::Order { factors, shown }
    }

    /// A matrix whose cells must each come within `tolerance` (no multiple accepted).
    pub fn matrix(rows: Vec<Vec<f64>>, tolerance: f64) -> Self {
        Expected::Matrix {
            rows,
            tolerance,
            up_to_scale: false,
        }
    }

    /// A vector whose components, named `names`, must each come within `tolerance`.
    pub fn point(value: Vec<f64>, names: &[&str], tolerance: f64) -> Self {
        Expected::Point {
            value,
            names: names.iter().map(|n| (*n).to_owned()).collect(),
            tolerance,
        }
    }

    /// The kind of exercise this answer belongs to.
    pub fn kind(&self) -> Kind {
        match self {
            Expected::Matrix { .. } => Kind::Matrix,
            Expected::Point { .. } => Kind::Point,
            Expected::Order { .. } => Kind::Order,
            Expected::Choose { .. } => Kind::Choose,
            Expected::Place { .. } => Kind::Place,
        }
    }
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
    /// Whether this mistake is the exercise's concept (what the problem exists to tell
    /// apart from the right answer), not an incidental slip.
    pub concept: bool,
}

impl Mistake {
    pub fn new(id: &'static str, answer: Answer, feedback: String) -> Self {
        Self {
            id,
            answer,
            feedback,
            concept: false,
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
    /// The given number `name`, if the problem gives one by that name.
    pub fn given_number(&self, name: &str) -> Option<f64> {
        self.given.iter().find_map(|(n, g)| match g {
            Given::Number(x) if n == name => Some(*x),
            _ => None,
        })
    }

    /// The given vector `name`, if the problem gives one by that name.
    pub fn given_vector(&self, name: &str) -> Option<&[f64]> {
        self.given.iter().find_map(|(n, g)| match g {
            Given::Vector(v) if n == name => Some(v.as_slice()),
            _ => None,
        })
    }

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

/// The one rule of which named mistakes a problem keeps: a mistake is named only if the
/// checker tells its answer apart — not accepted, and recognised as that mistake rather than
/// an earlier one — and, for numbers, with a margin: no nearer than twice the tolerance to
/// the reference (a student whose answer is only imprecise is not told a story about a
/// slip). The exercise's concept mistakes come first. When two slips give the same answer
/// (within the margin), the first is named and says both: the student hears each way to it.
pub fn keep_distinct(mut problem: Problem, lang: crate::i18n::Language) -> Problem {
    let mut mistakes = std::mem::take(&mut problem.mistakes);
    mistakes.sort_by_key(|m| !m.concept);
    let reference = problem.reference();
    for mistake in mistakes {
        if within_margin(&problem.expected, &mistake.answer, &reference) {
            continue;
        }
        let mut same_as = problem
            .mistakes
            .iter()
            .position(|m| within_margin(&problem.expected, &mistake.answer, &m.answer));
        if same_as.is_none() {
            let (id, answer) = (mistake.id, mistake.answer.clone());
            let feedback = mistake.feedback.clone();
            problem.mistakes.push(mistake);
            let verdict = check(&problem, &answer, lang);
            if verdict.correct || verdict.mistake != Some(id) {
                problem.mistakes.pop();
                same_as = (!verdict.correct)
                    .then(|| {
                        problem
                            .mistakes
                            .iter()
                            .position(|m| Some(m.id) == verdict.mistake)
                    })
                    .flatten();
            }
            if let Some(earlier) = same_as.and_then(|i| problem.mistakes.get_mut(i)) {
                earlier.feedback = two_slips(lang, &earlier.feedback, &feedback);
            }
            continue;
        }
        if let Some(earlier) = same_as.and_then(|i| problem.mistakes.get_mut(i)) {
            earlier.feedback = two_slips(lang, &earlier.feedback, &mistake.feedback);
        }
    }
    problem
}

/// What a student hears when two slips lead to the same answer: both.
fn two_slips(lang: crate::i18n::Language, first: &str, second: &str) -> String {
    crate::i18n::shell().fill(
        lang,
        "exercise_two_slips",
        &[("first", first.to_owned()), ("second", second.to_owned())],
    )
}

/// Whether two number answers are within twice the tolerance of each other (relative above
/// 1, as the checker compares), or not numbers at all.
fn within_margin(expected: &Expected, a: &Answer, b: &Answer) -> bool {
    let tolerance = match expected {
        Expected::Matrix { tolerance, .. } | Expected::Point { tolerance, .. } => *tolerance,
        _ => return false,
    };
    let numbers = |answer: &Answer| match answer {
        Answer::Matrix(rows) => Some(rows.concat()),
        Answer::Point(v) => Some(v.clone()),
        _ => None,
    };
    let (Some(a), Some(b)) = (numbers(a), numbers(b)) else {
        return false;
    };
    a.len() == b.len()
        && a.iter()
            .zip(&b)
            .all(|(x, y)| (x - y).abs() <= 2.0 * tolerance * y.abs().max(1.0))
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
