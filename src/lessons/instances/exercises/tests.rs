//! The exercises' own tests (the audit of every exercise is `exercise::audit`).

use super::*;
use crate::exercise::testing;
use crate::i18n::Language;

/// The problem exercise `id` makes from `seed`, as the app shows it (in English).
fn problem(id: &str, seed: u32) -> Problem {
    testing::problem(&Instances::default(), id, seed, Language::En)
}

fn vector<'a>(problem: &'a Problem, name: &str) -> &'a [f64] {
    problem.given_vector(name).unwrap_or_default()
}

/// R_z·R_y·R_x written out by hand (rows), angles in degrees.
fn rotation_by_hand(deg: &[f64]) -> [[f64; 3]; 3] {
    let (x, y, z) = (
        deg[0].to_radians(),
        deg[1].to_radians(),
        deg[2].to_radians(),
    );
    let (cx, sx, cy, sy, cz, sz) = (x.cos(), x.sin(), y.cos(), y.sin(), z.cos(), z.sin());
    [
        [cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx],
        [sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx],
        [-sy, cy * sx, cy * cx],
    ]
}

#[test]
fn the_matrix_is_t_r_s_written_out() {
    for seed in [1, 2, 3, 40, 600] {
        let problem = problem("instances_matrix", seed);
        let (s, r, d) = (
            vector(&problem, "s"),
            vector(&problem, "θ (°)"),
            vector(&problem, "d"),
        );
        let rot = rotation_by_hand(r);
        // M = T·R·S: column j of R scaled by s_j, and d in column 4.
        let Answer::Matrix(rows) = problem.reference() else {
            panic!("not a matrix")
        };
        for i in 0..3 {
            for j in 0..3 {
                let want = rot[i][j] * s[j];
                assert!((rows[i][j] - want).abs() < 1e-5, "seed {seed}: {rows:?}");
            }
            assert!((rows[i][3] - d[i]).abs() < 1e-6);
        }
        assert_eq!(rows[3], vec![0.0, 0.0, 0.0, 1.0]);
    }
}

#[test]
fn the_corner_is_scaled_then_turned_then_moved() {
    for seed in [1, 7, 77, 777] {
        let problem = problem("instances_point", seed);
        let (s, r, d, q) = (
            vector(&problem, "s"),
            vector(&problem, "θ (°)"),
            vector(&problem, "d"),
            vector(&problem, "q"),
        );
        let rot = rotation_by_hand(r);
        let scaled = [q[0] * s[0], q[1] * s[1], q[2] * s[2]];
        let expected: Vec<f64> = (0..3)
            .map(|i| (0..3).map(|j| rot[i][j] * scaled[j]).sum::<f64>() + d[i])
            .collect();
        testing::assert_near(&testing::reference_point(&problem), &expected, 1e-5, seed);
    }
}

#[test]
fn the_chain_is_t_then_the_turns_z_y_x_then_s() {
    for seed in [1, 2, 99] {
        let problem = problem("instances_chain", seed);
        let Answer::Order(factors) = problem.reference() else {
            panic!("not an order")
        };
        let r = vector(&problem, "θ (°)");
        assert!(factors[0].starts_with("T("));
        assert_eq!(factors[1], format!("R_z({}°)", show(r[2])));
        assert_eq!(factors[2], format!("R_y({}°)", show(r[1])));
        assert_eq!(factors[3], format!("R_x({}°)", show(r[0])));
        assert!(factors[4].starts_with("S("));
    }
    // The order is the lesson's own: the product of the factors in it is M.
    let row = Instance {
        symbol: super::super::math::Symbol::Cone,
        scale: Vec3::new(2.0, 1.0, 0.5),
        rotation_deg: Vec3::new(30.0, 45.0, 60.0),
        translation: Vec3::new(1.0, 2.0, 3.0),
    };
    let product = Mat4::from_translation(row.translation)
        * Mat4::from_rotation_z(60f32.to_radians())
        * Mat4::from_rotation_y(45f32.to_radians())
        * Mat4::from_rotation_x(30f32.to_radians())
        * Mat4::from_scale(row.scale);
    assert!(product.abs_diff_eq(row.matrix(), 1e-5));
}

#[test]
fn the_car_rolls_r_times_theta_to_the_goal() {
    for seed in [1, 2, 3, 50] {
        let problem = problem("instances_roll", seed);
        let number = |name: &str| problem.given_number(name).unwrap_or(f64::NAN);
        let angle = testing::state_number(&problem.solution_state, "angle");
        // x = x0 + r·θ, θ in radians.
        let x = number("x0") + number("r") * angle * std::f64::consts::PI / 180.0;
        assert!((x - number("x")).abs() < 0.01, "seed {seed}: {x}");
    }
}

/// T·S·R computed by hand from the problem's givens (the answer with R and S swapped).
fn swapped_by_hand(problem: &Problem) -> [[f64; 4]; 4] {
    let (s, r, d) = (
        vector(problem, "s"),
        vector(problem, "θ (°)"),
        vector(problem, "d"),
    );
    let rot = rotation_by_hand(r);
    let mut m = [[0.0; 4]; 4];
    for (i, row) in m.iter_mut().enumerate().take(3) {
        for (j, cell) in row.iter_mut().enumerate().take(3) {
            *cell = s[i] * rot[i][j];
        }
        row[3] = d[i];
    }
    m[3][3] = 1.0;
    m
}

#[test]
fn swapping_r_and_s_is_wrong_in_every_seed() {
    // The order of R and S is what these exercises teach: a seed whose scale is equal in the
    // rotation's plane (or whose turn is 180°) would accept T·S·R.
    for seed in 1..=300 {
        let matrix = problem("instances_matrix", seed);
        let swapped = swapped_by_hand(&matrix);
        let answer = Answer::Matrix(swapped.iter().map(|r| r.to_vec()).collect());
        let verdict = crate::exercise::check(&matrix, &answer, Language::En);
        assert!(!verdict.correct, "seed {seed}: T·S·R is accepted");
        assert_eq!(verdict.mistake, Some("rs_swapped"), "seed {seed}");
        let point = problem("instances_point", seed);
        let q = vector(&point, "q");
        let m = swapped_by_hand(&point);
        let landed: Vec<f64> = (0..3)
            .map(|i| m[i][0] * q[0] + m[i][1] * q[1] + m[i][2] * q[2] + m[i][3])
            .collect();
        let verdict = crate::exercise::check(&point, &Answer::Point(landed), Language::En);
        assert!(!verdict.correct, "seed {seed}: T·S·R·q is accepted");
    }
}
