//! The exercises' own tests (the audit of every exercise is `exercise::audit`).

use super::*;
use crate::exercise::testing;
use crate::i18n::Language;

/// The problem exercise `id` makes from `seed`, as the app shows it.
fn problem(id: &str, seed: u32, lang: Language) -> Problem {
    testing::problem(&Ortho::default(), id, seed, lang)
}

fn volume_of(problem: &Problem) -> [f64; 6] {
    let mut v = [0.0; 6];
    for (slot, (_, given)) in v.iter_mut().zip(&problem.given) {
        let Given::Number(x) = given else {
            panic!("the volume is given first");
        };
        *slot = *x;
    }
    v
}

#[test]
fn p_is_gl_ortho_as_documented() {
    for seed in [1, 2, 3, 321] {
        let problem = problem("matrix_p", seed, Language::En);
        let [l, r, b, t, n, f] = volume_of(&problem);
        let want = [
            [2.0 / (r - l), 0.0, 0.0, -(r + l) / (r - l)],
            [0.0, 2.0 / (t - b), 0.0, -(t + b) / (t - b)],
            [0.0, 0.0, -2.0 / (f - n), -(f + n) / (f - n)],
            [0.0, 0.0, 0.0, 1.0],
        ];
        testing::assert_rows_near(&testing::reference_rows(&problem), want, 1e-5, seed);
    }
}

#[test]
fn the_ndc_are_the_point_mapped_linearly_onto_the_cube() {
    for seed in [1, 8, 64, 512] {
        let problem = problem("ndc_point", seed, Language::Pt);
        let [l, r, b, t, n, f] = volume_of(&problem);
        let Some((_, Given::Vector(p))) = problem.given.get(6) else {
            panic!("no point");
        };
        let Expected::Point { value, .. } = &problem.expected else {
            panic!("not a point");
        };
        // x from [l, r] to [−1, 1]; z from [−n, −f] to [−1, 1].
        let want = [
            2.0 * (p[0] - l) / (r - l) - 1.0,
            2.0 * (p[1] - b) / (t - b) - 1.0,
            2.0 * (-p[2] - n) / (f - n) - 1.0,
        ];
        testing::assert_near(value, &want, 1e-5, seed);
    }
}

#[test]
fn the_final_chain_is_m_orth_s_t() {
    assert_eq!(
        problem("order_final", 9, Language::En).reference(),
        Answer::Order(vec!["M_orth".into(), "S".into(), "T".into()])
    );
}

#[test]
fn the_fitted_volume_puts_the_corner_on_the_cube_corner() {
    // Cube B's corner v8 under the box whose right, top and far planes pass through it.
    let v8 = corner_of_b::<7>();
    let state = format!(
        "l={}&r={}&b={}&t={}&n=1&f={}",
        v8.x - 2.0,
        v8.x,
        v8.y - 2.0,
        v8.y,
        -v8.z
    );
    let ndc = measure_corner::<7>(&state).unwrap();
    for (a, b) in ndc.iter().zip([1.0, 1.0, 1.0]) {
        assert!((a - b).abs() < 0.01, "{ndc:?}");
    }
    assert_eq!(measure_corner::<7>("l=1&r=1"), None);
    for seed in [1, 2, 3, 4] {
        let problem = problem("fit_corner", seed, Language::En);
        let Expected::Place {
            measure, target, ..
        } = &problem.expected
        else {
            panic!("not a place exercise");
        };
        let got = measure(&problem.solution_state).unwrap();
        testing::assert_near(&got, target, 0.01, seed);
    }
}

#[test]
fn the_fitted_volume_keeps_near_in_front_of_the_eye() {
    // A worked solution with near < 0 would raise the lesson's own notice about a volume
    // that reaches behind the viewer.
    for seed in 1..=1000 {
        let problem = problem("fit_corner", seed, Language::En);
        let near = testing::state_number(&problem.solution_state, "n");
        let far = testing::state_number(&problem.solution_state, "f");
        assert!(
            near > 0.0 && near < far,
            "seed {seed}: {}",
            problem.solution_state
        );
    }
}
