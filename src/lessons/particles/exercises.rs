//! The lesson's exercises: the step matrix A of an integrator for a spring with drag, one
//! step of (x, v) by hand, the largest stable dt (a goal on the lesson's own dt), and which
//! integrator keeps the energy of an undamped spring bounded, grows or drains it. The
//! references are the lesson's own math (`linear.rs`, `integrator.rs`); the mistakes are
//! the other integrator's update order, the matrix transposed and the spring's sign.

use super::integrator::{advance, Integrator};
use super::linear::{spectral_radius, stability_limit, step_matrix};
use super::report::integrator_key;
use super::Particles;
use crate::exercise::draw::{show, show_vector, Draw};
use crate::exercise::{transposed, Answer, Expected, Given, Kind, Mistake, Problem, Spec};
use crate::i18n::Text;
use crate::lesson::State;

pub(super) const SPECS: &[Spec] = &[
    Spec {
        id: "step_matrix",
        kind: Kind::Matrix,
        title: "exercise_matrix_title",
        make: matrix,
    },
    Spec {
        id: "one_step",
        kind: Kind::Point,
        title: "exercise_step_title",
        make: one_step,
    },
    Spec {
        id: "stable_dt",
        kind: Kind::Place,
        title: "exercise_stable_title",
        make: stable_dt,
    },
    Spec {
        id: "energy",
        kind: Kind::Choose,
        title: "exercise_energy_title",
        make: energy,
    },
];

/// How close a typed number must be (relative above 1).
const TOLERANCE: f64 = 0.005;
/// The band of the stable-dt goal: dt within 10 % below the largest stable step.
const STABLE_TOLERANCE: f64 = 0.05;
/// Spectral radii up to one plus this count as bounded (as the lesson's report says).
const BOUNDED_SLACK: f64 = 1e-9;

/// A number as a link writes it (ASCII minus).
fn link_number(v: f64) -> String {
    show(v).replace('−', "-")
}

/// The link of a spring (anchor at the origin) with drag `c` (off when 0), step `h` and
/// an integrator.
fn field_link(k: f64, c: f64, h: f64, integrator: Integrator) -> String {
    let drag = if c > 0.0 {
        format!("drag=1&c={}", link_number(c))
    } else {
        "drag=0".to_owned()
    };
    format!(
        "spring=1&k={}&anchor=0,0,0&{drag}&dt={}&int={}",
        link_number(k),
        link_number(h),
        integrator.code()
    )
}

fn name(t: Text, integrator: Integrator) -> String {
    t.get(integrator_key(integrator)).to_owned()
}

/// Whether two lists of numbers agree the way the checker compares them, with a margin.
fn near(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| (x - y).abs() <= 2.0 * TOLERANCE * y.abs().max(1.0))
}

/// The mistakes whose numbers differ from the reference and from every mistake kept
/// before; `answer` wraps the numbers.
fn distinct(
    reference: &[f64],
    candidates: Vec<(&'static str, Vec<f64>, String)>,
    answer: impl Fn(Vec<f64>) -> Answer,
) -> Vec<Mistake> {
    let mut kept: Vec<(Vec<f64>, Mistake)> = Vec::new();
    for (id, numbers, feedback) in candidates {
        if numbers.iter().all(|x| x.is_finite())
            && !near(&numbers, reference)
            && !kept.iter().any(|(k, _)| near(&numbers, k))
        {
            let mistake = Mistake {
                id,
                answer: answer(numbers.clone()),
                feedback,
            };
            kept.push((numbers, mistake));
        }
    }
    kept.into_iter().map(|(_, m)| m).collect()
}

fn rows(m: [[f64; 2]; 2]) -> Vec<Vec<f64>> {
    m.iter().map(|r| r.to_vec()).collect()
}

/// A for an integrator, k, c and dt.
fn matrix(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let integrator = draw.pick(&[
        Integrator::ExplicitEuler,
        Integrator::SemiImplicitEuler,
        Integrator::VelocityVerlet,
    ]);
    let k = draw.pick(&[1.0, 2.0, 4.0, 5.0, 10.0, 16.0, 25.0]);
    let h = draw.pick(&[0.05, 0.1, 0.2, 0.25, 0.5]);
    // Verlet's entries with drag are long; it is asked without.
    let c = if integrator == Integrator::VelocityVerlet {
        0.0
    } else {
        draw.pick(&[0.0, 0.5, 1.0, 2.0])
    };
    let reference = rows(step_matrix(integrator, k, c, h));
    let other = if integrator == Integrator::ExplicitEuler {
        Integrator::SemiImplicitEuler
    } else {
        Integrator::ExplicitEuler
    };
    let mistakes = distinct(
        &reference.concat(),
        vec![
            (
                "transposed",
                transposed(&reference).concat(),
                t.get("exercise_matrix_transposed").to_owned(),
            ),
            (
                "other_integrator",
                rows(step_matrix(other, k, c, h)).concat(),
                t.fill("exercise_matrix_other", &[("other", name(t, other))]),
            ),
            (
                "sign",
                rows(step_matrix(integrator, -k, c, h)).concat(),
                t.get("exercise_matrix_sign").to_owned(),
            ),
        ],
        |numbers| Answer::Matrix(numbers.chunks(2).map(<[f64]>::to_vec).collect()),
    );
    let formula = match integrator {
        Integrator::ExplicitEuler => "exercise_matrix_formula_euler",
        Integrator::SemiImplicitEuler => "exercise_matrix_formula_symplectic",
        _ => "exercise_matrix_formula_verlet",
    };
    Problem {
        prompt: t.fill(
            "exercise_matrix_prompt",
            &[("integrator", name(t, integrator))],
        ),
        given: vec![
            ("k".to_owned(), Given::Number(k)),
            ("c".to_owned(), Given::Number(c)),
            ("h = dt".to_owned(), Given::Number(h)),
        ],
        expected: Expected::Matrix {
            rows: reference.clone(),
            tolerance: TOLERANCE,
            up_to_scale: false,
        },
        mistakes,
        hints: vec![
            t.get("exercise_matrix_hint_1").to_owned(),
            t.get(match integrator {
                Integrator::ExplicitEuler => "exercise_matrix_hint_euler",
                Integrator::SemiImplicitEuler => "exercise_matrix_hint_symplectic",
                _ => "exercise_matrix_hint_verlet",
            })
            .to_owned(),
        ],
        solution: vec![
            t.get(formula).to_owned(),
            t.fill(
                "exercise_matrix_solution",
                &[
                    ("k", show(k)),
                    ("c", show(c)),
                    ("h", show(h)),
                    (
                        "rows",
                        format!(
                            "[{}, {}]",
                            show_vector(&reference[0]),
                            show_vector(&reference[1])
                        ),
                    ),
                ],
            ),
        ],
        // With dt = 0 the lesson's A is the identity: the field is there, the answer not.
        scene_state: field_link(k, c, 0.0, integrator),
        solution_state: field_link(k, c, h, integrator),
    }
}

/// One step of (x, v) under a = −k·x − c·v.
fn one_step(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let integrator = draw.pick(&[Integrator::ExplicitEuler, Integrator::SemiImplicitEuler]);
    let k = draw.pick(&[1.0, 2.0, 4.0, 10.0]);
    let c = draw.pick(&[0.0, 0.0, 0.5, 1.0]);
    let h = draw.pick(&[0.1, 0.2, 0.25, 0.5]);
    let x0 = draw.away_from_zero(-2.0, 2.0, 0.5, 0.5);
    let v0 = draw.stepped(-2.0, 2.0, 0.5);
    let step = |integrator: Integrator, k: f64, h: f64| {
        let (x, v) = advance(integrator, h, x0, v0, |x: f64, v: f64| -k * x - c * v);
        vec![x, v]
    };
    let reference = step(integrator, k, h);
    let other = if integrator == Integrator::ExplicitEuler {
        Integrator::SemiImplicitEuler
    } else {
        Integrator::ExplicitEuler
    };
    let mistakes = distinct(
        &reference,
        vec![
            (
                "order",
                step(other, k, h),
                t.fill("exercise_step_order", &[("other", name(t, other))]),
            ),
            (
                "sign",
                step(integrator, -k, h),
                t.get("exercise_step_sign").to_owned(),
            ),
            (
                "no_h",
                step(integrator, k, 1.0),
                t.get("exercise_step_no_h").to_owned(),
            ),
        ],
        Answer::Point,
    );
    let a0 = -k * x0 - c * v0;
    let (emit_direction, speed) = if v0 < 0.0 { ("-1", -v0) } else { ("1", v0) };
    let emitter = format!(
        "n=1&emit=point&ec={},0,0&edir={emit_direction},0,0&speed={}&spread=0",
        link_number(x0),
        link_number(speed)
    );
    let state = format!("{}&{emitter}", field_link(k, c, h, integrator));
    let order_key = if integrator == Integrator::ExplicitEuler {
        "exercise_step_solution_euler"
    } else {
        "exercise_step_solution_symplectic"
    };
    Problem {
        prompt: t.fill(
            "exercise_step_prompt",
            &[("integrator", name(t, integrator))],
        ),
        given: vec![
            ("k".to_owned(), Given::Number(k)),
            ("c".to_owned(), Given::Number(c)),
            ("h = dt".to_owned(), Given::Number(h)),
            ("x₀".to_owned(), Given::Number(x0)),
            ("v₀".to_owned(), Given::Number(v0)),
        ],
        expected: Expected::Point {
            value: reference.clone(),
            names: vec!["x".to_owned(), "v".to_owned()],
            tolerance: TOLERANCE,
        },
        mistakes,
        hints: vec![
            t.get("exercise_step_hint_1").to_owned(),
            t.get(if integrator == Integrator::ExplicitEuler {
                "exercise_step_hint_euler"
            } else {
                "exercise_step_hint_symplectic"
            })
            .to_owned(),
        ],
        solution: vec![
            t.fill("exercise_step_solution_1", &[("a", show(a0))]),
            t.fill(
                order_key,
                &[("x", show(reference[0])), ("v", show(reference[1]))],
            ),
        ],
        scene_state: format!("{state}&steps=0"),
        solution_state: format!("{state}&steps=1"),
    }
}

fn integrator_index(integrator: Integrator) -> f64 {
    Integrator::ALL
        .iter()
        .position(|i| *i == integrator)
        .map_or(-1.0, |i| i as f64)
}

/// The stable-dt goal read from the lesson's state: [1 when ρ(A) ≤ 1 else 0, dt over the
/// largest stable dt, k, c, the integrator's index in `Integrator::ALL`] (the last three
/// hold the question to its spring and integrator). `None` where A is not defined (the
/// field is not linear) or no largest stable dt exists (never, or always stable).
fn measure_stable(state: &str) -> Option<Vec<f64>> {
    let mut lesson = Particles::default();
    lesson.load_state(state);
    let config = lesson.config();
    let (k, c) = config.field().linear_coefficients()?;
    let (k, c) = (f64::from(k), f64::from(c));
    let limit = stability_limit(config.integrator, k, c).filter(|h| h.is_finite())?;
    let dt = f64::from(config.dt);
    let rho = spectral_radius(&step_matrix(config.integrator, k, c, dt));
    let stable = if rho <= 1.0 + BOUNDED_SLACK { 1.0 } else { 0.0 };
    Some(vec![
        stable,
        dt / limit,
        k,
        c,
        integrator_index(config.integrator),
    ])
}

/// The largest stable dt for a spring (and, for explicit Euler, drag).
fn stable_dt(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let (integrator, k, c) = draw.pick(&[
        (Integrator::SemiImplicitEuler, 25.0, 0.0),
        (Integrator::SemiImplicitEuler, 36.0, 0.0),
        (Integrator::SemiImplicitEuler, 100.0, 0.0),
        (Integrator::SemiImplicitEuler, 400.0, 0.0),
        (Integrator::VelocityVerlet, 64.0, 0.0),
        (Integrator::VelocityVerlet, 225.0, 0.0),
        (Integrator::Rk4, 100.0, 0.0),
        (Integrator::Rk4, 200.0, 0.0),
        (Integrator::ExplicitEuler, 4.0, 1.0),
        (Integrator::ExplicitEuler, 10.0, 2.0),
        (Integrator::ExplicitEuler, 20.0, 2.0),
        (Integrator::ExplicitEuler, 5.0, 2.0),
    ]);
    let limit = stability_limit(integrator, k, c)
        .filter(|h| h.is_finite())
        .unwrap_or(0.1);
    let start = (1.5 * limit * 1000.0).round().min(500.0) / 1000.0;
    let solution = (0.97 * limit * 1000.0).floor() / 1000.0;
    let formula = match integrator {
        Integrator::ExplicitEuler => "exercise_stable_formula_euler",
        Integrator::Rk4 => "exercise_stable_formula_rk4",
        _ => "exercise_stable_formula_symplectic",
    };
    Problem {
        prompt: t.fill(
            "exercise_stable_prompt",
            &[
                ("integrator", name(t, integrator)),
                ("k", show(k)),
                ("c", show(c)),
            ],
        ),
        given: vec![
            ("k".to_owned(), Given::Number(k)),
            ("c".to_owned(), Given::Number(c)),
            (
                t.get("exercise_given_integrator").to_owned(),
                Given::Text(name(t, integrator)),
            ),
        ],
        expected: Expected::Place {
            measure: measure_stable,
            target: vec![1.0, 0.95, k, c, integrator_index(integrator)],
            names: vec![
                "ρ(A) ≤ 1".to_owned(),
                "dt/dt_max".to_owned(),
                "k".to_owned(),
                "c".to_owned(),
                t.get("exercise_given_integrator").to_owned(),
            ],
            tolerance: STABLE_TOLERANCE,
            marks: Vec::new(),
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_stable_hint_1").to_owned(),
            t.get(formula).to_owned(),
            t.get("exercise_stable_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill("exercise_stable_solution_1", &[("limit", show(limit))]),
            t.fill("exercise_stable_solution_2", &[("dt", show(solution))]),
        ],
        scene_state: field_link(k, c, start, integrator),
        solution_state: field_link(k, c, solution, integrator),
    }
}

/// A spectral radius with enough decimals to see how far from 1 it is.
fn long(rho: f64) -> String {
    let text = format!("{rho:.10}");
    text.trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// What the question asks of the integrator.
#[derive(Clone, Copy, PartialEq)]
enum Question {
    Grows,
    Drains,
    BoundedFirstOrder,
    BoundedSecondOrder,
}

impl Question {
    fn key(self) -> &'static str {
        match self {
            Self::Grows => "exercise_energy_grows",
            Self::Drains => "exercise_energy_drains",
            Self::BoundedFirstOrder => "exercise_energy_bounded_first",
            Self::BoundedSecondOrder => "exercise_energy_bounded_second",
        }
    }

    /// Whether an integrator whose A has spectral radius `rho` answers it.
    fn fits(self, integrator: Integrator, rho: f64) -> bool {
        let bounded = (rho - 1.0).abs() <= 1e-13;
        match self {
            Self::Grows => rho > 1.0 + BOUNDED_SLACK,
            Self::Drains => rho < 1.0 - 1e-13,
            Self::BoundedFirstOrder => bounded && integrator.order() == 1,
            Self::BoundedSecondOrder => bounded && integrator.order() == 2,
        }
    }
}

fn why_key(integrator: Integrator) -> &'static str {
    match integrator {
        Integrator::ExplicitEuler => "exercise_energy_why_euler",
        Integrator::SemiImplicitEuler => "exercise_energy_why_symplectic",
        Integrator::VelocityVerlet => "exercise_energy_why_verlet",
        Integrator::Rk4 => "exercise_energy_why_rk4",
    }
}

/// Which integrator grows, drains or keeps the energy of an undamped spring.
fn energy(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let question = draw.pick(&[
        Question::Grows,
        Question::Drains,
        Question::BoundedFirstOrder,
        Question::BoundedSecondOrder,
    ]);
    let k = draw.pick(&[1.0, 4.0, 9.0, 16.0, 25.0]);
    let h = draw.pick(&[0.05, 0.1, 0.2]);
    let shown: Vec<Integrator> = draw
        .shuffle(Integrator::ALL.len())
        .into_iter()
        .map(|i| Integrator::ALL[i])
        .collect();
    let rho = |integrator: Integrator| spectral_radius(&step_matrix(integrator, k, 0.0, h));
    let correct = shown
        .iter()
        .position(|i| question.fits(*i, rho(*i)))
        .unwrap_or(0);
    let answer = shown
        .get(correct)
        .copied()
        .unwrap_or(Integrator::ExplicitEuler);
    let explain =
        |integrator: Integrator| t.fill(why_key(integrator), &[("rho", long(rho(integrator)))]);
    let scene = format!(
        "{}&compare=0",
        field_link(k, 0.0, h, Integrator::SemiImplicitEuler)
    );
    Problem {
        prompt: t.fill(
            "exercise_energy_prompt",
            &[
                ("k", show(k)),
                ("h", show(h)),
                ("question", t.get(question.key()).to_owned()),
            ],
        ),
        given: vec![
            ("k".to_owned(), Given::Number(k)),
            ("c".to_owned(), Given::Number(0.0)),
            ("h = dt".to_owned(), Given::Number(h)),
        ],
        expected: Expected::Choose {
            options: shown.iter().map(|i| name(t, *i)).collect(),
            correct,
            explanations: shown.iter().map(|i| explain(*i)).collect(),
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_energy_hint_1").to_owned(),
            t.get("exercise_energy_hint_2").to_owned(),
        ],
        solution: vec![
            explain(answer),
            t.get("exercise_energy_solution").to_owned(),
        ],
        scene_state: scene,
        solution_state: format!("{}&compare=1&steps=600", field_link(k, 0.0, h, answer)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::audit;
    use crate::i18n::Language;

    fn text() -> Text {
        Text {
            catalog: super::super::catalog(),
            lang: Language::En,
        }
    }

    fn number(given: &Given) -> f64 {
        let Given::Number(x) = given else {
            panic!("a number")
        };
        *x
    }

    #[test]
    fn every_exercise_passes_the_audit() {
        for spec in SPECS {
            audit(spec, &mut super::super::Particles::default(), 1..=1000);
        }
    }

    #[test]
    fn the_step_matrix_is_the_closed_form() {
        for seed in [1, 2, 3, 4, 5, 300] {
            let problem = matrix(seed, text());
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
            let problem = one_step(seed, text());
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
            let problem = stable_dt(seed, text());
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
            let problem = energy(seed, text());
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
            let Some(question) = questions
                .into_iter()
                .find(|q| problem.prompt.contains(text().get(q.key())))
            else {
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
}
