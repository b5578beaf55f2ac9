//! The exercises' own tests (the audit of every exercise is `exercise::audit`).

use super::place_light::measure_diffuse;
use super::*;
use crate::exercise::testing;
use crate::i18n::Language;
use crate::lesson::prelude::*;

/// The problem exercise `id` makes from `seed`, as the app shows it (in English).
fn problem(id: &str, seed: u32) -> Problem {
    testing::problem(&Shading::default(), id, seed, Language::En)
}

fn vector(given: &Given) -> Vec<f64> {
    let Given::Vector(v) = given else {
        panic!("a vector")
    };
    v.clone()
}

#[test]
fn the_diffuse_term_is_the_closed_form() {
    for seed in [1, 2, 3, 400] {
        let problem = problem("diffuse", seed);
        let [p, _, light, i, kd, k] = [0, 1, 2, 3, 4, 5].map(|j| vector(&problem.given[j].1));
        // l = (P − p)/|P − p|, n = (0, 1, 0): l·n = (P_y − p_y)/d.
        let to: Vec<f64> = light.iter().zip(&p).map(|(a, b)| a - b).collect();
        let d = (to[0] * to[0] + to[1] * to[1] + to[2] * to[2]).sqrt();
        let f = 1.0 / (k[0] + k[1] * d + k[2] * d * d);
        let Expected::Point { value, .. } = &problem.expected else {
            panic!("a point")
        };
        for c in 0..3 {
            let by_hand = f * i[c] * kd[c] * (to[1] / d).max(0.0);
            assert!((value[c] - by_hand).abs() < 1e-4, "seed {seed}: {value:?}");
        }
    }
    // A fixed case: the light 3 across and 4 up, d = 5, l·n = 0.8; b = 0.2 gives f = 1/2.
    let (d, b): (f64, f64) = (5.0, 0.2);
    assert!((0.8 * 0.55 / (1.0 + b * d) - 0.22).abs() < 1e-12);
}

#[test]
fn the_specular_term_is_the_closed_form() {
    for seed in [1, 9, 31, 600] {
        let problem = problem("specular", seed);
        let (l, v) = (vector(&problem.given[1].1), vector(&problem.given[2].1));
        let [Given::Number(ks), Given::Number(i), Given::Number(alpha)] =
            [3, 4, 5].map(|j| problem.given[j].1.clone())
        else {
            panic!("numbers")
        };
        // n = (0, 1, 0): r = 2(l·n)n − l = (−l_x, l_y, −l_z).
        let r_dot_v = -l[0] * v[0] + l[1] * v[1] - l[2] * v[2];
        let by_hand = ks * i * r_dot_v.max(0.0).powf(alpha);
        let Expected::Point { value, .. } = &problem.expected else {
            panic!("a point")
        };
        assert!(
            (value[0] - by_hand).abs() < 1e-4,
            "seed {seed}: {value:?} vs {by_hand}"
        );
    }
}

#[test]
fn the_mode_answer_is_the_mode_described() {
    for seed in 1..=30 {
        let problem = problem("mode", seed);
        let Expected::Choose {
            options, correct, ..
        } = &problem.expected
        else {
            panic!("a choice")
        };
        let answer = lesson_at(&problem.solution_state).mode;
        let name = Shading::default()
            .text(Language::En)
            .get(mode_key(answer))
            .to_owned();
        assert_eq!(options[*correct], name);
        assert_ne!(lesson_at(&problem.scene_state).mode, answer);
    }
}

#[test]
fn the_placed_light_reaches_the_goal_by_the_cosine() {
    for seed in [1, 2, 50] {
        let problem = problem("place_light", seed);
        let Expected::Place { target, .. } = &problem.expected else {
            panic!("a place")
        };
        let (Some(start), Some(end)) = (
            measure_diffuse(&problem.scene_state),
            measure_diffuse(&problem.solution_state),
        ) else {
            panic!("defined")
        };
        assert!((start[0] - target[0]).abs() > 0.05);
        assert!((end[0] - target[0]).abs() < 0.005);
    }
    // Written out: light 2.4 across and 3.2 up from the point, l·n = 3.2/4 = 0.8, I = 1:
    // diffuse red = 0.55 · 0.8 = 0.44.
    let Some(red) =
        measure_diffuse("l1=point&l1p=2.65,2,0.25&l1c=1,1,1&l1k=1,0,0&pick=floor,0.25,0.25")
    else {
        panic!("defined")
    };
    assert!((red[0] - 0.44).abs() < 1e-4, "{red:?}");
}

#[test]
fn a_specular_of_zero_is_told_the_sign_slip_that_gives_it() {
    // r = l − 2(l·n)n (the sign slip) gives −r·v < 0, cut to 0. When l·v ≤ 0 the "l for r"
    // slip gives 0 too; the student must still hear about the sign.
    let sign = Shading::default()
        .text(Language::En)
        .get("exercise_specular_sign")
        .to_owned();
    for seed in 1..=200 {
        let problem = problem("specular", seed);
        let verdict = crate::exercise::check(&problem, &Answer::Point(vec![0.0]), Language::En);
        assert!(!verdict.correct, "seed {seed}");
        assert!(
            verdict.feedback.contains(&sign),
            "seed {seed}: {}",
            verdict.feedback
        );
    }
}
