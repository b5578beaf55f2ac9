//! The exercises' own tests (the audit of every exercise is `exercise::audit`).

use super::*;
use crate::exercise::testing;
use crate::i18n::Language;

/// The problem exercise `id` makes from `seed`, as the app shows it (in English).
fn problem(id: &str, seed: u32) -> Problem {
    testing::problem(&Frustum::default(), id, seed, Language::En)
}

/// The planes l, r, b, t, n, f the problem gives.
fn planes(problem: &Problem) -> [f64; 6] {
    ["l", "r", "b", "t", "n", "f"].map(|name| problem.given_number(name).unwrap_or(f64::NAN))
}

#[test]
fn the_matrix_is_the_manual_pages_glfrustum() {
    for seed in [1, 2, 3, 77, 500] {
        let problem = problem("frustum_matrix", seed);
        let [l, r, b, t, n, f] = planes(&problem);
        let expected = [
            [2.0 * n / (r - l), 0.0, (r + l) / (r - l), 0.0],
            [0.0, 2.0 * n / (t - b), (t + b) / (t - b), 0.0],
            [0.0, 0.0, -(f + n) / (f - n), -2.0 * f * n / (f - n)],
            [0.0, 0.0, -1.0, 0.0],
        ];
        testing::assert_rows_near(&testing::reference_rows(&problem), expected, 1e-5, seed);
        assert!(problem.mistakes.iter().any(|m| m.id == "sign"));
    }
}

#[test]
fn the_point_lands_where_the_division_by_minus_z_puts_it() {
    for seed in [1, 4, 9, 123, 999] {
        let problem = problem("frustum_ndc", seed);
        let [l, r, b, t, n, f] = planes(&problem);
        let p = problem.given_vector("p").expect("p");
        let (x, y, z) = (p[0], p[1], p[2]);
        // Written out: the projection on the near plane, then glOrtho of the box.
        let (xp, yp) = (-n * x / z, -n * y / z);
        let expected = [
            2.0 * (xp - l) / (r - l) - 1.0,
            2.0 * (yp - b) / (t - b) - 1.0,
            (f + n) / (f - n) + 2.0 * f * n / ((f - n) * z),
        ];
        testing::assert_near(&testing::reference_point(&problem), &expected, 1e-4, seed);
    }
}

#[test]
fn the_chain_is_s_then_t_then_n_with_the_boxs_numbers() {
    for seed in [1, 5, 42] {
        let problem = problem("frustum_chain", seed);
        let [l, r, b, t, n, f] = planes(&problem);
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
        let read = |key: &str| testing::state_number(&problem.solution_state, key);
        let top = read("n") * (read("fovy").to_radians() / 2.0).tan();
        let right = read("aspect") * top;
        assert!((top - target[0]).abs() < 0.01, "seed {seed}: {top}");
        assert!((right - target[1]).abs() < 0.01, "seed {seed}: {right}");
        assert!((target[0] - problem.given_number("t").unwrap_or(f64::NAN)).abs() < 1e-9);
    }
}

#[test]
fn the_ndc_point_is_inside_the_frustum_as_the_hint_says() {
    // Hint 2 says the three coordinates of a point inside the frustum are in [−1, 1]: the
    // point drawn must be one of those (and not on the near or far plane, where the depth's
    // straight line and its hyperbola agree).
    for seed in 1..=1000 {
        let problem = problem("frustum_ndc", seed);
        let ndc = testing::reference_point(&problem);
        assert!(
            ndc.iter().all(|c| c.abs() <= 1.0 + 1e-9),
            "seed {seed}: {ndc:?} is clipped away"
        );
        assert!(
            ndc[2].abs() < 1.0 - 1e-6,
            "seed {seed}: {ndc:?} on near or far"
        );
    }
}
