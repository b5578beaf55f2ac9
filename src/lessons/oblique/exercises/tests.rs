//! The exercises' own tests (the audit of every exercise is `exercise::audit`).

use super::*;
use crate::exercise::testing;
use crate::i18n::Language;

/// The problem exercise `id` makes from `seed`, as the app shows it (in English).
fn problem(id: &str, seed: u32) -> Problem {
    testing::problem(&Oblique::default(), id, seed, Language::En)
}

fn number(problem: &Problem, name: &str) -> f64 {
    problem.given_number(name).unwrap_or(f64::NAN)
}

/// cot written out independently: cos/sin in f64.
fn cot_by_hand(deg: f64) -> f64 {
    deg.to_radians().cos() / deg.to_radians().sin()
}

#[test]
fn the_shear_has_minus_cot_in_column_3() {
    for seed in [1, 2, 3, 50, 700] {
        let problem = problem("oblique_shear", seed);
        let (theta, phi) = (number(&problem, "θ (°)"), number(&problem, "φ (°)"));
        let expected = [
            [1.0, 0.0, -cot_by_hand(theta), 0.0],
            [0.0, 1.0, -cot_by_hand(phi), 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        testing::assert_rows_near(&testing::reference_rows(&problem), expected, 1e-4, seed);
    }
}

#[test]
fn the_image_slides_by_minus_z_cot_and_drops_z() {
    for seed in [1, 8, 64, 512] {
        let problem = problem("oblique_image", seed);
        let (theta, phi) = (number(&problem, "θ (°)"), number(&problem, "φ (°)"));
        let p = problem.given_vector("p").expect("p");
        let expected = [
            p[0] - p[2] * cot_by_hand(theta),
            p[1] - p[2] * cot_by_hand(phi),
            0.0,
        ];
        testing::assert_near(&testing::reference_point(&problem), &expected, 1e-3, seed);
    }
}

#[test]
fn the_cabinet_at_45_degrees_is_the_lessons_preset() {
    // Cabinet at 45°: θ = φ = 90° − arctan(0.5·cos 45°) ≈ 70.53°, the lesson's preset.
    let target = 0.5 * std::f64::consts::FRAC_1_SQRT_2;
    let placed = drawn_edge("theta=70.53&phi=70.53");
    let Some(placed) = placed else {
        panic!("undefined")
    };
    assert!(
        placed.iter().all(|d| (d - target).abs() < 1e-3),
        "{placed:?}"
    );
    for seed in 1..=40 {
        let problem = problem("oblique_picture", seed);
        let Expected::Place { target, .. } = &problem.expected else {
            panic!("not a place exercise")
        };
        let (alpha, length) = (number(&problem, "α (°)"), number(&problem, "L"));
        assert!((target[0] - length * alpha.to_radians().cos()).abs() < 1e-9);
        assert!((target[1].hypot(target[0]) - length).abs() < 1e-9);
    }
}

#[test]
fn the_right_option_is_x_plus_y_cot_theta() {
    for seed in [1, 3, 30, 300] {
        let problem = problem("oblique_shear_x", seed);
        let theta = number(&problem, "θ (°)");
        let p = problem.given_vector("p").expect("p");
        let Expected::Choose {
            options, correct, ..
        } = &problem.expected
        else {
            panic!("not a choice")
        };
        let expected = format!(
            "(x′, y′) = {}",
            show_vector(&[p[0] + p[1] * cot_by_hand(theta), p[1]])
        );
        assert_eq!(options[*correct], expected, "seed {seed}");
        assert!(problem.mistakes.iter().any(|m| m.id == "scale"));
    }
}

#[test]
fn the_chain_is_m_orth_s_t_h() {
    let problem = problem("oblique_chain", 1);
    let Answer::Order(factors) = problem.reference() else {
        panic!("not an order")
    };
    // glOrtho(−3, 3, −2, 2, 1, 7): S(2/6, 2/4, 2/(1−7)), T(0, 0, (1+7)/2).
    assert_eq!(factors[0], "M_orth");
    assert_eq!(factors[1], "S(0.3333, 0.5, −0.3333)");
    assert_eq!(factors[2], "T(0, 0, 4)");
    assert!(factors[3].starts_with("H("));
}
