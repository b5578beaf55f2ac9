//! What the lessons' exercise tests share: the problem a lesson's exercise makes, and a
//! matrix compared cell by cell with one written out by hand.

use super::{Answer, Expected, Problem};
use crate::i18n::Language;
use crate::lesson::Lesson;

/// The problem exercise `id` of `lesson` makes from `seed`, as the app shows it in `lang`.
///
/// # Panics
/// When the lesson has no exercise `id` (a test's mistake).
pub fn problem(lesson: &dyn Lesson, id: &str, seed: u32, lang: Language) -> Problem {
    super::find(lesson.exercises(), id)
        .expect("an exercise of the lesson")
        .problem(seed, lesson.text(lang))
}

/// The number a link query gives `key` (`NaN` when it gives none).
pub fn state_number(query: &str, key: &str) -> f64 {
    query
        .split('&')
        .find_map(|pair| pair.strip_prefix(key)?.strip_prefix('='))
        .and_then(|value| value.parse().ok())
        .unwrap_or(f64::NAN)
}

/// The reference answer's rows, which must be a matrix.
///
/// # Panics
/// When the reference is not a matrix.
pub fn reference_rows(problem: &Problem) -> Vec<Vec<f64>> {
    match problem.reference() {
        Answer::Matrix(rows) => rows,
        other => panic!("not a matrix: {other:?}"),
    }
}

/// The reference answer's components, which must be a point.
///
/// # Panics
/// When the reference is not a point.
pub fn reference_point(problem: &Problem) -> Vec<f64> {
    match problem.reference() {
        Answer::Point(components) => components,
        other => panic!("not a point: {other:?}"),
    }
}

/// Asserts that `got` has as many components as `want`, each within `tolerance`.
///
/// # Panics
/// When one is farther, naming `context` (the seed) and both.
pub fn assert_near(got: &[f64], want: &[f64], tolerance: f64, context: impl std::fmt::Display) {
    assert_eq!(got.len(), want.len(), "{context}: {got:?} vs {want:?}");
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() < tolerance, "{context}: {got:?} vs {want:?}");
    }
}

/// Asserts that the solution's state, measured as the student's would be, lands within
/// `tolerance` of the target.
///
/// # Panics
/// When the problem is not a place exercise, its solution cannot be measured, or misses.
pub fn assert_solution_on_target(
    problem: &Problem,
    tolerance: f64,
    context: impl std::fmt::Display,
) {
    let Expected::Place {
        measure, target, ..
    } = &problem.expected
    else {
        panic!("{context}: not a place exercise");
    };
    let Some(got) = measure(&problem.solution_state) else {
        panic!(
            "{context}: the solution {} cannot be measured",
            problem.solution_state
        );
    };
    assert_near(&got, target, tolerance, context);
}

/// Asserts that `rows` has the shape of `want` and every cell within `tolerance` of it.
///
/// # Panics
/// When a cell is farther, naming `context` (the seed) and both matrices.
pub fn assert_rows_near<const N: usize, const M: usize>(
    rows: &[Vec<f64>],
    want: [[f64; M]; N],
    tolerance: f64,
    context: impl std::fmt::Display,
) {
    assert_eq!(rows.len(), N, "{context}: {rows:?}");
    for (row, want_row) in rows.iter().zip(want) {
        assert_eq!(row.len(), M, "{context}: {rows:?}");
        for (got, want_cell) in row.iter().zip(want_row) {
            assert!(
                (got - want_cell).abs() < tolerance,
                "{context}: {rows:?}, expected {want:?}"
            );
        }
    }
}
