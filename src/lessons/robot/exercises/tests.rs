//! The exercises' own tests (the audit of every exercise is `exercise::audit`).

use super::*;
use crate::exercise::testing;
use crate::i18n::Language;

/// The problem exercise `id` makes from `seed`, as the app shows it (in English).
fn problem(id: &str, seed: u32) -> Problem {
    testing::problem(&Robot::default(), id, seed, Language::En)
}

/// The tip by plane trigonometry, written out: reach r = −5 sin φ − 5 sin(φ + ψ),
/// height 2 + 5 cos φ + 5 cos(φ + ψ), turned by θ about y.
fn tip_by_hand(theta: f64, phi: f64, psi: f64) -> [f64; 3] {
    let (t, p, s) = (theta.to_radians(), phi.to_radians(), psi.to_radians());
    let r = -5.0 * p.sin() - 5.0 * (p + s).sin();
    [
        r * t.cos(),
        2.0 + 5.0 * p.cos() + 5.0 * (p + s).cos(),
        -r * t.sin(),
    ]
}

#[test]
fn the_tip_is_the_closed_form() {
    for seed in [1, 2, 77, 999] {
        let problem = problem("tip", seed);
        let Given::Number(theta) = problem.given[0].1 else {
            panic!("θ")
        };
        let Given::Number(phi) = problem.given[1].1 else {
            panic!("φ")
        };
        let Given::Number(psi) = problem.given[2].1 else {
            panic!("ψ")
        };
        let Expected::Point { value, .. } = &problem.expected else {
            panic!("a point")
        };
        let by_hand = tip_by_hand(theta, phi, psi);
        for (a, b) in value.iter().zip(by_hand) {
            assert!(
                (a - b).abs() < 1e-4,
                "seed {seed}: {value:?} vs {by_hand:?}"
            );
        }
    }
    // A fixed pose: θ = 90°, φ = −90°, ψ = 90°: the lower arm along +x, the upper arm up.
    let [x, y, z] = tip_by_hand(90.0, -90.0, 90.0);
    assert!(x.abs() < 1e-12 && (y - 7.0).abs() < 1e-12 && (z + 5.0).abs() < 1e-12);
}

#[test]
fn the_order_is_the_lessons_chain() {
    for seed in 1..=20 {
        let problem = problem("order", seed);
        let Expected::Order { factors, .. } = &problem.expected else {
            panic!("an order")
        };
        let upper = ["R_b", "T_lu", "R_lu", "T_uu", "R_uu"];
        assert_eq!(factors.as_slice(), &upper[..factors.len()]);
    }
}

#[test]
fn the_reach_target_is_the_tip_of_the_solution_and_the_start_is_far() {
    for seed in [1, 5, 123] {
        let problem = problem("reach", seed);
        let Expected::Place { target, .. } = &problem.expected else {
            panic!("a place")
        };
        let Some(start) = measure_tip(&problem.scene_state) else {
            panic!("defined")
        };
        assert!(start.iter().zip(target).any(|(a, b)| (a - b).abs() > 1.0));
        let Some(end) = measure_tip(&problem.solution_state) else {
            panic!("defined")
        };
        assert!(end.iter().zip(target).all(|(a, b)| (a - b).abs() < 1e-3));
    }
    // The default pose, written out: θ = 30°, φ = 35°, ψ = −80°.
    let Some(start) = measure_tip("") else {
        panic!("defined")
    };
    let by_hand = tip_by_hand(30.0, 35.0, -80.0);
    assert!(start.iter().zip(by_hand).all(|(a, b)| (a - b).abs() < 1e-4));
}

#[test]
fn m_lower_is_the_closed_form() {
    for seed in [3, 4, 500] {
        let problem = problem("lower", seed);
        let Given::Number(theta) = problem.given[0].1 else {
            panic!("θ")
        };
        let Given::Number(phi) = problem.given[1].1 else {
            panic!("φ")
        };
        let (ct, st) = (theta.to_radians().cos(), theta.to_radians().sin());
        let (cp, sp) = (phi.to_radians().cos(), phi.to_radians().sin());
        let by_hand = [
            [ct * cp, -ct * sp, st, 0.0],
            [sp, cp, 0.0, 2.0],
            [-st * cp, st * sp, ct, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let Expected::Matrix { rows, .. } = &problem.expected else {
            panic!("a matrix")
        };
        for (row, hand) in rows.iter().zip(by_hand) {
            testing::assert_near(row, &hand, 1e-5, seed);
        }
    }
}
