//! The exercises' own tests (the audit of every exercise is `exercise::audit`).

use super::*;
use crate::exercise::testing;
use crate::i18n::Language;
use crate::lesson::prelude::*;

/// The problem exercise `id` makes from `seed`, as the app shows it (in English).
fn problem(id: &str, seed: u32) -> Problem {
    testing::problem(&Particles::default(), id, seed, Language::En)
}

fn number(given: &Given) -> f64 {
    let Given::Number(x) = given else {
        panic!("a number")
    };
    *x
}

#[test]
fn the_step_matrix_is_the_closed_form() {
    for seed in [1, 2, 3, 4, 5, 300] {
        let problem = problem("step_matrix", seed);
        let [k, c, h] = [0, 1, 2].map(|i| number(&problem.given[i].1));
        let by_hand = if problem.prompt.contains("Explicit") {
            [[1.0, h], [-k * h, 1.0 - c * h]]
        } else if problem.prompt.contains("Semi-implicit") {
            [[1.0 - k * h * h, h * (1.0 - c * h)], [-k * h, 1.0 - c * h]]
        } else {
            // Verlet, undamped: [[1 − kh²/2, h], [−kh(1 − kh²/4), 1 − kh²/2]].
            [
                [1.0 - k * h * h / 2.0, h],
                [-k * h * (1.0 - k * h * h / 4.0), 1.0 - k * h * h / 2.0],
            ]
        };
        let Expected::Matrix { rows, .. } = &problem.expected else {
            panic!("a matrix")
        };
        for (row, hand) in rows.iter().zip(by_hand) {
            for (a, b) in row.iter().zip(hand) {
                assert!(
                    (a - b).abs() < 1e-12,
                    "seed {seed}: {rows:?} vs {by_hand:?}"
                );
            }
        }
    }
}

#[test]
fn one_step_is_the_closed_form_and_the_lessons_particle() {
    for seed in [1, 2, 3, 4, 77, 800] {
        let problem = problem("one_step", seed);
        let [k, c, h, x0, v0] = [0, 1, 2, 3, 4].map(|i| number(&problem.given[i].1));
        let by_hand = if problem.prompt.contains("Explicit") {
            [x0 + h * v0, v0 + h * (-k * x0 - c * v0)]
        } else {
            let v1 = v0 + h * (-k * x0 - c * v0);
            [x0 + h * v1, v1]
        };
        let Expected::Point { value, .. } = &problem.expected else {
            panic!("a point")
        };
        assert!(
            value
                .iter()
                .zip(by_hand)
                .all(|(a, b)| (a - b).abs() < 1e-12),
            "seed {seed}: {value:?} vs {by_hand:?}"
        );
        // The lesson's own particle, one step on, is there too.
        let mut lesson = Particles::default();
        lesson.load_state(&problem.solution_state);
        lesson.finish_catching_up();
        let Some((x, v)) = lesson.run().particle(0) else {
            panic!("one particle")
        };
        assert!(
            (f64::from(x.x) - by_hand[0]).abs() < 1e-4,
            "seed {seed}: {x}"
        );
        assert!(
            (f64::from(v.x) - by_hand[1]).abs() < 1e-4,
            "seed {seed}: {v}"
        );
    }
}

#[test]
fn the_stable_dt_sits_below_the_closed_form_limit() {
    for seed in 1..=30 {
        let problem = problem("stable_dt", seed);
        let [k, c] = [0, 1].map(|i| number(&problem.given[i].1));
        let Given::Text(integrator) = &problem.given[2].1 else {
            panic!("a name")
        };
        // Undamped symplectic Euler and Verlet: 2/√k; RK4: 2√2/√k; damped Euler: c/k.
        let limit = match integrator.as_str() {
            "Explicit Euler" => c / k,
            "RK4" => 2.0 * 2f64.sqrt() / k.sqrt(),
            _ => 2.0 / k.sqrt(),
        };
        let (Some(start), Some(end)) = (
            measure_stable(&problem.scene_state),
            measure_stable(&problem.solution_state),
        ) else {
            panic!("defined")
        };
        assert!(start[0] == 0.0 && start[1] > 1.0, "seed {seed}: {start:?}");
        assert!(end[0] == 1.0, "seed {seed}: {end:?}");
        assert!(
            (end[1] * limit - limit * 0.97).abs() < 2e-3,
            "seed {seed}: {end:?}"
        );
    }
    // Not linear (the ground is on): A is not defined.
    assert!(measure_stable("ground=1").is_none());
}

#[test]
fn the_energy_answer_has_the_closed_form_radius() {
    for seed in 1..=40 {
        let problem = problem("energy", seed);
        let (k, h) = (number(&problem.given[0].1), number(&problem.given[2].1));
        let Expected::Choose {
            options, correct, ..
        } = &problem.expected
        else {
            panic!("a choice")
        };
        // |λ| by hand: explicit Euler √(1 + kh²) > 1; symplectic Euler and Verlet 1;
        // RK4 √(1 − y⁶/72 + y⁸/576) < 1 with y = h√k.
        let y2 = k * h * h;
        let by_hand = |name: &str| match name {
            "Explicit Euler" => (1.0 + y2).sqrt(),
            "RK4" => (1.0 - y2.powi(3) / 72.0 + y2.powi(4) / 576.0).sqrt(),
            _ => 1.0,
        };
        let questions = [
            Question::Grows,
            Question::Drains,
            Question::BoundedFirstOrder,
            Question::BoundedSecondOrder,
        ];
        let Some(question) = questions.into_iter().find(|q| {
            let t = crate::exercise::Texts::new(Particles::default().text(Language::En), "energy");
            problem.prompt.contains(&t.part(q.part()))
        }) else {
            panic!("seed {seed}: no question in {}", problem.prompt)
        };
        let fitting: Vec<&String> = options
            .iter()
            .filter(|name| {
                let rho: f64 = by_hand(name);
                match question {
                    Question::Grows => rho > 1.0,
                    Question::Drains => rho < 1.0,
                    Question::BoundedFirstOrder => {
                        rho == 1.0 && name.as_str() == "Semi-implicit Euler"
                    }
                    Question::BoundedSecondOrder => rho == 1.0 && name.as_str() == "Verlet",
                }
            })
            .collect();
        assert_eq!(
            fitting,
            vec![&options[*correct]],
            "seed {seed}: {}",
            problem.prompt
        );
    }
}

#[test]
fn verlet_taken_for_euler_is_told_the_differences_that_are_there() {
    // Explicit Euler and Verlet move x with the same velocity: what tells them apart is the
    // ½h²a₀ term and the averaged accelerations, not "which velocity goes into the new x".
    let mut verlet_seeds = 0;
    for seed in 1..=60 {
        let problem = problem("step_matrix", seed);
        if !problem.prompt.contains("Verlet") {
            continue;
        }
        verlet_seeds += 1;
        let Some(other) = problem.mistakes.iter().find(|m| m.id == "other_integrator") else {
            continue;
        };
        assert!(
            other.feedback.contains("h²/2") && other.feedback.contains("(a₀ + a₁)/2"),
            "seed {seed}: {}",
            other.feedback
        );
        assert!(!other.feedback.contains("which velocity"), "seed {seed}");
    }
    assert!(verlet_seeds > 5);
}

#[test]
fn the_stable_dt_goal_is_not_met_at_the_limit_itself() {
    // k·h² = 4 with semi-implicit Euler: ρ(A) = 1, but the double eigenvalue −1 is defective
    // and the amplitude grows linearly; the goal must not count it as stable.
    // (k = 16, dt = 0.5: both exact in binary, so the state is exactly at the limit.)
    let state = link(spring(16.0, 0.0, 0.5, Integrator::SemiImplicitEuler), 0);
    let measured = measure_stable(&state).expect("a linear field");
    assert!((measured[1] - 1.0).abs() < 1e-6, "{measured:?}");
    assert_eq!(measured[0], 0.0, "{state}: k·h² = 4 counted as stable");
    let below = link(spring(16.0, 0.0, 0.49, Integrator::SemiImplicitEuler), 0);
    assert_eq!(measure_stable(&below).map(|m| m[0]), Some(1.0));
}
