//! Comparing an answer with a problem's reference the way a teacher would: cell by cell
//! within a tolerance (a homogeneous matrix also up to a scale, where the exercise allows
//! it), a named mistake recognised by the wrong answer it gives, and otherwise what is off.

use super::numbers::{show, show_vector};
use super::{Answer, Expected, Problem};
use crate::i18n::{tr, Language};

/// The outcome of checking an answer.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    pub correct: bool,
    /// The recognised mistake's id.
    pub mistake: Option<&'static str>,
    pub feedback: String,
    /// The matrix cells (row, column) that are wrong.
    pub wrong_cells: Vec<(usize, usize)>,
}

impl Verdict {
    fn right(feedback: String) -> Self {
        Self {
            correct: true,
            mistake: None,
            feedback,
            wrong_cells: Vec::new(),
        }
    }

    fn wrong(feedback: String) -> Self {
        Self {
            correct: false,
            mistake: None,
            feedback,
            wrong_cells: Vec::new(),
        }
    }
}

fn fill(lang: Language, key: &'static str, args: &[(&str, String)]) -> String {
    crate::i18n::Text {
        catalog: crate::i18n::shell(),
        lang,
    }
    .fill(key, args)
}

/// Whether two numbers agree within `tolerance` (absolute, or relative for large ones).
fn close(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance * b.abs().max(1.0)
}

/// Whether two answers agree within `tolerance` (the same shape, every number close).
fn same(a: &Answer, b: &Answer, tolerance: f64) -> bool {
    match (a, b) {
        (Answer::Matrix(x), Answer::Matrix(y)) => {
            x.len() == y.len()
                && x.iter().zip(y).all(|(r, s)| {
                    r.len() == s.len() && r.iter().zip(s).all(|(u, v)| close(*u, *v, tolerance))
                })
        }
        (Answer::Point(x), Answer::Point(y)) => {
            x.len() == y.len() && x.iter().zip(y).all(|(u, v)| close(*u, *v, tolerance))
        }
        (Answer::Order(x), Answer::Order(y)) => x == y,
        (Answer::Choice(x), Answer::Choice(y)) => x == y,
        (Answer::State(x), Answer::State(y)) => x == y,
        _ => false,
    }
}

/// Checks `answer` against `problem`.
pub fn check(problem: &Problem, answer: &Answer, lang: Language) -> Verdict {
    let tolerance = match &problem.expected {
        Expected::Matrix { tolerance, .. }
        | Expected::Point { tolerance, .. }
        | Expected::Place { tolerance, .. } => *tolerance,
        Expected::Order { .. } | Expected::Choose { .. } => 0.0,
    };
    if let Some(shape) = wrong_shape(problem, answer, lang) {
        return shape;
    }
    if let Some(verdict) = right_answer(problem, answer, tolerance, lang) {
        return verdict;
    }
    // A place exercise's mistake is a state: it is recognised by what it measures (the
    // camera or another control may differ), not by its text.
    let matches = |m: &&super::Mistake| match (&problem.expected, answer, &m.answer) {
        (Expected::Place { measure, .. }, Answer::State(given), Answer::State(wrong)) => {
            match (measure(given), measure(wrong)) {
                (Some(a), Some(b)) => same(&Answer::Point(a), &Answer::Point(b), tolerance),
                _ => given == wrong,
            }
        }
        _ => same(answer, &m.answer, tolerance),
    };
    if let Some(mistake) = problem.mistakes.iter().find(matches) {
        return Verdict {
            correct: false,
            mistake: Some(mistake.id),
            feedback: mistake.feedback.clone(),
            wrong_cells: wrong_cells(problem, answer, tolerance),
        };
    }
    what_is_off(problem, answer, tolerance, lang)
}

/// An answer of the wrong kind or size (a 3×3 where a 4×4 is expected, two numbers for a
/// point): said so, nothing else checked.
fn wrong_shape(problem: &Problem, answer: &Answer, lang: Language) -> Option<Verdict> {
    match (&problem.expected, answer) {
        (Expected::Matrix { rows, .. }, Answer::Matrix(given)) => {
            let n = rows.len();
            let square = given.len() == n && given.iter().all(|r| r.len() == n);
            (!square).then(|| {
                Verdict::wrong(fill(
                    lang,
                    "exercise_wrong_size",
                    &[("size", format!("{n}×{n}"))],
                ))
            })
        }
        (Expected::Point { value, .. }, Answer::Point(given)) => {
            (given.len() != value.len()).then(|| {
                Verdict::wrong(fill(
                    lang,
                    "exercise_wrong_count",
                    &[("count", value.len().to_string())],
                ))
            })
        }
        (Expected::Order { factors, .. }, Answer::Order(given)) => {
            let mut a = factors.clone();
            let mut b = given.clone();
            a.sort();
            b.sort();
            (a != b).then(|| Verdict::wrong(tr(lang, "exercise_order_incomplete").to_owned()))
        }
        (Expected::Choose { options, .. }, Answer::Choice(i)) => (*i >= options.len())
            .then(|| Verdict::wrong(tr(lang, "exercise_choose_one").to_owned())),
        (Expected::Place { .. }, Answer::State(_)) => None,
        _ => Some(Verdict::wrong(tr(lang, "exercise_wrong_kind").to_owned())),
    }
}

/// The verdict when the answer is right (for a matrix, also a positive multiple of the
/// reference when the exercise accepts one; a negative multiple is told why it is not).
fn right_answer(
    problem: &Problem,
    answer: &Answer,
    tolerance: f64,
    lang: Language,
) -> Option<Verdict> {
    match (&problem.expected, answer) {
        (
            Expected::Place {
                measure,
                target,
                tolerance,
                ..
            },
            Answer::State(state),
        ) => {
            let got = measure(state)?;
            (got.len() == target.len()
                && got
                    .iter()
                    .zip(target)
                    .all(|(g, t)| (g - t).abs() <= *tolerance))
            .then(|| Verdict::right(tr(lang, "exercise_right_place").to_owned()))
        }
        (
            Expected::Matrix {
                rows, up_to_scale, ..
            },
            Answer::Matrix(given),
        ) => {
            if same(answer, &problem.reference(), tolerance) {
                return Some(Verdict::right(tr(lang, "exercise_right").to_owned()));
            }
            let scale = (*up_to_scale)
                .then(|| scale_between(rows, given))
                .flatten()?;
            let scaled: Vec<Vec<f64>> = rows
                .iter()
                .map(|r| r.iter().map(|v| v * scale).collect())
                .collect();
            if !same(answer, &Answer::Matrix(scaled), tolerance) {
                return None;
            }
            // k·M with k < 0 gives every point a negative w: the clip test −w ≤ x ≤ w then
            // holds for no point, and the GPU draws nothing (the classic planar-shadow bug).
            let (key, correct) = if scale > 0.0 {
                ("exercise_right_up_to_scale", true)
            } else {
                ("exercise_negative_multiple", false)
            };
            let feedback = fill(lang, key, &[("s", show(scale))]);
            Some(if correct {
                Verdict::right(feedback)
            } else {
                Verdict {
                    wrong_cells: wrong_cells(problem, answer, tolerance),
                    ..Verdict::wrong(feedback)
                }
            })
        }
        _ => same(answer, &problem.reference(), tolerance)
            .then(|| Verdict::right(tr(lang, "exercise_right").to_owned())),
    }
}

/// The factor s with given ≈ s · reference, read from the reference's largest cell.
fn scale_between(reference: &[Vec<f64>], given: &[Vec<f64>]) -> Option<f64> {
    let (mut best, mut at) = (0.0_f64, (0, 0));
    for (r, row) in reference.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            if v.abs() > best {
                best = v.abs();
                at = (r, c);
            }
        }
    }
    let s = given.get(at.0)?.get(at.1)? / reference[at.0][at.1];
    (s.is_finite() && s.abs() > 1e-9).then_some(s)
}

fn wrong_cells(problem: &Problem, answer: &Answer, tolerance: f64) -> Vec<(usize, usize)> {
    let (Expected::Matrix { rows, .. }, Answer::Matrix(given)) = (&problem.expected, answer) else {
        return Vec::new();
    };
    let mut cells = Vec::new();
    for (r, row) in rows.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            let g = given.get(r).and_then(|row| row.get(c)).copied();
            if g.is_none_or(|g| !close(g, *v, tolerance)) {
                cells.push((r, c));
            }
        }
    }
    cells
}

/// No named mistake: which cells are wrong, how far the point is, which factor is out of
/// place, why the option is wrong, or how far the goal still is.
fn what_is_off(problem: &Problem, answer: &Answer, tolerance: f64, lang: Language) -> Verdict {
    match (&problem.expected, answer) {
        (Expected::Matrix { .. }, _) => {
            let cells = wrong_cells(problem, answer, tolerance);
            let named: Vec<String> = cells
                .iter()
                .map(|(r, c)| format!("({}, {})", r + 1, c + 1))
                .collect();
            Verdict {
                wrong_cells: cells,
                ..Verdict::wrong(fill(
                    lang,
                    "exercise_wrong_cells",
                    &[("cells", named.join(", "))],
                ))
            }
        }
        (Expected::Point { value, names, .. }, Answer::Point(given)) => {
            let off: Vec<f64> = given.iter().zip(value).map(|(g, v)| g - v).collect();
            Verdict::wrong(fill(
                lang,
                "exercise_off_by",
                &[
                    ("names", format!("({})", names.join(", "))),
                    ("delta", show_vector(&off)),
                ],
            ))
        }
        (Expected::Order { factors, .. }, Answer::Order(given)) => {
            let first_wrong = factors
                .iter()
                .zip(given)
                .position(|(a, b)| a != b)
                .unwrap_or(0);
            Verdict::wrong(fill(
                lang,
                "exercise_order_wrong",
                &[
                    ("position", (first_wrong + 1).to_string()),
                    ("given", given.get(first_wrong).cloned().unwrap_or_default()),
                ],
            ))
        }
        (Expected::Choose { explanations, .. }, Answer::Choice(i)) => Verdict::wrong(
            explanations
                .get(*i)
                .cloned()
                .unwrap_or_else(|| tr(lang, "exercise_choose_one").to_owned()),
        ),
        (
            Expected::Place {
                measure,
                target,
                names,
                ..
            },
            Answer::State(state),
        ) => match measure(state) {
            Some(got) => {
                let off: Vec<f64> = got.iter().zip(target).map(|(g, t)| g - t).collect();
                Verdict::wrong(fill(
                    lang,
                    "exercise_place_off",
                    &[
                        ("names", format!("({})", names.join(", "))),
                        ("delta", show_vector(&off)),
                    ],
                ))
            }
            None => Verdict::wrong(tr(lang, "exercise_place_undefined").to_owned()),
        },
        _ => Verdict::wrong(tr(lang, "exercise_wrong_kind").to_owned()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::{Mistake, Problem};

    fn problem(expected: Expected, mistakes: Vec<Mistake>) -> Problem {
        Problem {
            prompt: "p".to_owned(),
            given: Vec::new(),
            expected,
            mistakes,
            hints: Vec::new(),
            solution: Vec::new(),
            scene_state: String::new(),
            solution_state: String::new(),
        }
    }

    fn shear() -> Vec<Vec<f64>> {
        vec![vec![1.0, 2.0], vec![0.0, 1.0]]
    }

    #[test]
    fn a_matrix_is_checked_cell_by_cell_and_its_mistakes_are_named() {
        let transposed = vec![vec![1.0, 0.0], vec![2.0, 1.0]];
        let p = problem(
            Expected::Matrix {
                rows: shear(),
                tolerance: 1e-3,
                up_to_scale: false,
            },
            vec![Mistake::new(
                "transposed",
                Answer::Matrix(transposed.clone()),
                "swapped rows and columns".to_owned(),
            )],
        );
        let lang = Language::En;
        assert!(check(&p, &Answer::Matrix(shear()), lang).correct);
        // Within the tolerance.
        let close = vec![vec![1.0004, 2.0], vec![0.0, 0.9996]];
        assert!(check(&p, &Answer::Matrix(close), lang).correct);
        let named = check(&p, &Answer::Matrix(transposed), lang);
        assert_eq!(named.mistake, Some("transposed"));
        assert_eq!(named.wrong_cells, vec![(0, 1), (1, 0)]);
        let off = check(
            &p,
            &Answer::Matrix(vec![vec![1.0, 2.0], vec![0.5, 1.0]]),
            lang,
        );
        assert!(!off.correct && off.mistake.is_none());
        assert_eq!(off.wrong_cells, vec![(1, 0)]);
        assert!(off.feedback.contains("(2, 1)"), "{}", off.feedback);
        // A 3×3 where a 2×2 is asked: said so.
        let size = check(&p, &Answer::Matrix(vec![vec![0.0; 3]; 3]), lang);
        assert!(
            !size.correct && size.feedback.contains("2×2"),
            "{}",
            size.feedback
        );
        // A multiple is not accepted unless the exercise allows it.
        let double = vec![vec![2.0, 4.0], vec![0.0, 2.0]];
        assert!(!check(&p, &Answer::Matrix(double.clone()), lang).correct);
        let homogeneous = problem(
            Expected::Matrix {
                rows: shear(),
                tolerance: 1e-3,
                up_to_scale: true,
            },
            Vec::new(),
        );
        let verdict = check(&homogeneous, &Answer::Matrix(double), lang);
        assert!(
            verdict.correct && verdict.feedback.contains('2'),
            "{verdict:?}"
        );
        let zero = vec![vec![0.0; 2]; 2];
        assert!(!check(&homogeneous, &Answer::Matrix(zero), lang).correct);
    }

    #[test]
    fn a_negative_multiple_is_refused_and_told_why() {
        let homogeneous = problem(
            Expected::Matrix {
                rows: shear(),
                tolerance: 1e-3,
                up_to_scale: true,
            },
            Vec::new(),
        );
        let negated = vec![vec![-1.0, -2.0], vec![0.0, -1.0]];
        for lang in Language::ALL {
            let verdict = check(&homogeneous, &Answer::Matrix(negated.clone()), lang);
            assert!(!verdict.correct, "{verdict:?}");
            assert!(verdict.feedback.contains("−1"), "{}", verdict.feedback);
            assert!(verdict.feedback.contains('w'), "{}", verdict.feedback);
        }
        let half_negated = vec![vec![-0.5, -1.0], vec![0.0, -0.5]];
        assert!(!check(&homogeneous, &Answer::Matrix(half_negated), Language::En).correct);
    }

    #[test]
    fn a_point_off_says_by_how_much_and_orders_and_choices_explain_themselves() {
        let lang = Language::En;
        let p = problem(
            Expected::Point {
                value: vec![1.0, -2.0, 0.5],
                names: vec!["x".into(), "y".into(), "z".into()],
                tolerance: 1e-2,
            },
            Vec::new(),
        );
        let off = check(&p, &Answer::Point(vec![1.0, -1.5, 0.5]), lang);
        assert!(!off.correct);
        assert!(off.feedback.contains("(0, 0.5, 0)"), "{}", off.feedback);
        assert!(!check(&p, &Answer::Point(vec![1.0, -2.0]), lang).correct);
        let order = problem(
            Expected::Order {
                factors: vec!["T(L)".into(), "M".into(), "T(−L)".into()],
                shown: vec!["M".into(), "T(−L)".into(), "T(L)".into()],
            },
            vec![Mistake::new(
                "order",
                Answer::Order(vec!["T(−L)".into(), "M".into(), "T(L)".into()]),
                "reversed".into(),
            )],
        );
        let right = Answer::Order(vec!["T(L)".into(), "M".into(), "T(−L)".into()]);
        assert!(check(&order, &right, lang).correct);
        let reversed = Answer::Order(vec!["T(−L)".into(), "M".into(), "T(L)".into()]);
        assert_eq!(check(&order, &reversed, lang).mistake, Some("order"));
        let missing = Answer::Order(vec!["M".into(), "M".into(), "T(L)".into()]);
        assert!(!check(&order, &missing, lang).correct);
        let choose = problem(
            Expected::Choose {
                options: vec!["a".into(), "b".into()],
                correct: 1,
                explanations: vec!["a is the slide's slip".into(), "right".into()],
            },
            Vec::new(),
        );
        assert!(check(&choose, &Answer::Choice(1), lang).correct);
        assert_eq!(
            check(&choose, &Answer::Choice(0), lang).feedback,
            "a is the slide's slip"
        );
        assert!(!check(&choose, &Answer::Choice(7), lang).correct);
        assert!(!check(&choose, &Answer::Point(vec![1.0]), lang).correct);
    }

    #[test]
    fn a_place_goal_is_measured_on_the_state() {
        fn measure(state: &str) -> Option<Vec<f64>> {
            state
                .strip_prefix("x=")?
                .parse::<f64>()
                .ok()
                .map(|x| vec![x])
        }
        let p = problem(
            Expected::Place {
                measure,
                target: vec![2.0],
                names: vec!["x".into()],
                tolerance: 0.05,
                marks: Vec::new(),
            },
            Vec::new(),
        );
        let lang = Language::En;
        assert!(check(&p, &Answer::State("x=2.03".into()), lang).correct);
        let far = check(&p, &Answer::State("x=1.5".into()), lang);
        assert!(
            !far.correct && far.feedback.contains("0.5"),
            "{}",
            far.feedback
        );
        assert!(!check(&p, &Answer::State("nonsense".into()), lang).correct);
    }
}
