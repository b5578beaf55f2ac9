//! The exercises' own tests (the audit of every exercise is `exercise::audit`).

use super::*;
use crate::i18n::Language;
use crate::lesson::prelude::*;

fn given(problem: &Problem, name: &str) -> f64 {
    problem
        .given
        .iter()
        .find_map(|(n, g)| match g {
            Given::Number(x) if n == name => Some(*x),
            _ => None,
        })
        .unwrap_or(f64::NAN)
}

/// The problem exercise `id` makes from `seed`, as the app shows it (in English).
fn problem(id: &str, seed: u32) -> Problem {
    let spec = crate::exercise::find(SPECS, id).expect("an exercise of the lesson");
    spec.problem(seed, Frustum::default().text(Language::En))
}

#[test]
fn the_matrix_is_the_manual_pages_glfrustum() {
    for seed in [1, 2, 3, 77, 500] {
        let problem = problem("frustum_matrix", seed);
        let (l, r, b, t, n, f) = (
            given(&problem, "l"),
            given(&problem, "r"),
            given(&problem, "b"),
            given(&problem, "t"),
            given(&problem, "n"),
            given(&problem, "f"),
        );
        let expected = [
            [2.0 * n / (r - l), 0.0, (r + l) / (r - l), 0.0],
            [0.0, 2.0 * n / (t - b), (t + b) / (t - b), 0.0],
            [0.0, 0.0, -(f + n) / (f - n), -2.0 * f * n / (f - n)],
            [0.0, 0.0, -1.0, 0.0],
        ];
        let Answer::Matrix(rows) = problem.reference() else {
            panic!("not a matrix")
        };
        for (row, want) in rows.iter().zip(expected) {
            for (got, want) in row.iter().zip(want) {
                assert!((got - want).abs() < 1e-5, "seed {seed}: {rows:?}");
            }
        }
        assert!(problem.mistakes.iter().any(|m| m.id == "sign"));
    }
}

#[test]
fn the_point_lands_where_the_division_by_minus_z_puts_it() {
    for seed in [1, 4, 9, 123, 999] {
        let problem = problem("frustum_ndc", seed);
        let (l, r, b, t, n, f) = (
            given(&problem, "l"),
            given(&problem, "r"),
            given(&problem, "b"),
            given(&problem, "t"),
            given(&problem, "n"),
            given(&problem, "f"),
        );
        let Some(Given::Vector(p)) = problem
            .given
            .iter()
            .find_map(|(name, g)| (name == "p").then_some(g))
        else {
            panic!("no p")
        };
        let (x, y, z) = (p[0], p[1], p[2]);
        // Written out: the projection on the near plane, then glOrtho of the box.
        let (xp, yp) = (-n * x / z, -n * y / z);
        let expected = [
            2.0 * (xp - l) / (r - l) - 1.0,
            2.0 * (yp - b) / (t - b) - 1.0,
            (f + n) / (f - n) + 2.0 * f * n / ((f - n) * z),
        ];
        let Answer::Point(got) = problem.reference() else {
            panic!("not a point")
        };
        for (g, e) in got.iter().zip(expected) {
            assert!((g - e).abs() < 1e-4, "seed {seed}: {got:?} vs {expected:?}");
        }
    }
}

#[test]
fn the_chain_is_s_then_t_then_n_with_the_boxs_numbers() {
    for seed in [1, 5, 42] {
        let problem = problem("frustum_chain", seed);
        let (l, r, b, t, n, f) = (
            given(&problem, "l"),
            given(&problem, "r"),
            given(&problem, "b"),
            given(&problem, "t"),
            given(&problem, "n"),
            given(&problem, "f"),
        );
        let expected = vec![
            format!(
                "S({}, {}, {})",
                show(2.0 / (r - l)),
                show(2.0 / (t - b)),
                show(2.0 / (n - f))
            ),
            format!(
                "T({}, {}, {})",
                show(-(l + r) / 2.0),
                show(-(b + t) / 2.0),
                show(f64::midpoint(n, f))
            ),
            format!("N({}, {})", show(n), show(f)),
        ];
        assert_eq!(problem.reference(), Answer::Order(expected), "seed {seed}");
    }
}

#[test]
fn the_placed_field_of_view_gives_the_asked_planes() {
    for seed in [1, 2, 3, 10, 300] {
        let problem = problem("frustum_fovy", seed);
        let Expected::Place { target, .. } = &problem.expected else {
            panic!("not a place exercise")
        };
        let read = |key: &str| {
            problem
                .solution_state
                .split('&')
                .find_map(|kv| kv.strip_prefix(&format!("{key}=")))
                .and_then(|v| v.parse::<f64>().ok())
                .unwrap_or(f64::NAN)
        };
        let top = read("n") * (read("fovy").to_radians() / 2.0).tan();
        let right = read("aspect") * top;
        assert!((top - target[0]).abs() < 0.01, "seed {seed}: {top}");
        assert!((right - target[1]).abs() < 0.01, "seed {seed}: {right}");
        assert!((target[0] - given(&problem, "t")).abs() < 1e-9);
    }
}
