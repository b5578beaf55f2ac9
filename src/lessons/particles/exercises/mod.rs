//! The lesson's exercises: the step matrix A of an integrator for a spring with drag, one
//! step of (x, v) by hand, the largest stable dt (a goal on the lesson's own dt), and which
//! integrator keeps the energy of an undamped spring bounded, grows or drains it. The
//! references are the lesson's own math (`linear.rs`, `integrator.rs`); the mistakes are
//! the other integrator's update order, the matrix transposed and the spring's sign.

use super::emitter::EmitterShape;
use super::integrator::{advance, Integrator};
use super::linear::{is_stable, spectral_radius, stability_limit, step_matrix};
use super::report::integrator_key;
use super::state::Config;
use super::Particles;
use crate::exercise::numbers::{show, show_vector, transposed};
use crate::exercise::seeded::Seeded;
use crate::exercise::{
    Answer, Expected, Given, Kind, Mistake, Problem, Spec, Texts, TYPED_BY_HAND,
};
use crate::lesson::State;

pub(super) const SPECS: &[Spec] = &[
    Spec::new("step_matrix", Kind::Matrix, matrix).about_a_warning(),
    Spec::new("one_step", Kind::Point, one_step).about_a_warning(),
    Spec::new("stable_dt", Kind::Place, stable_dt),
    Spec::new("energy", Kind::Choose, energy).about_a_warning(),
];

/// The band of the stable-dt goal: dt within 10 % below the largest stable step.
const STABLE_TOLERANCE: f64 = 0.05;
/// Spectral radii up to one plus this count as bounded (as the lesson's report says).
const BOUNDED_SLACK: f64 = 1e-9;

/// The lesson's config for a spring (anchor at the origin) with drag `c` (off when 0), step
/// `h` and an integrator.
fn spring(k: f64, c: f64, h: f64, integrator: Integrator) -> Config {
    Config {
        spring: Some((k as f32, glam::Vec3::ZERO)),
        drag: (c > 0.0).then_some(c as f32),
        dt: h as f32,
        integrator,
        ..Config::default()
    }
}

/// The lesson's link with `config`, `steps` taken (see `Particles::loaded`).
fn link(config: Config, steps: usize) -> String {
    let mut lesson = Particles::with_config(config);
    lesson.run.catch_up_to(steps as u64);
    lesson.settle();
    lesson.state_query()
}

fn name(t: &Texts, integrator: Integrator) -> String {
    t.lesson(integrator_key(integrator))
}

fn rows(m: [[f64; 2]; 2]) -> Vec<Vec<f64>> {
    m.iter().map(|r| r.to_vec()).collect()
}

/// A for an integrator, k, c and dt.
fn matrix(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let integrator = seeded.pick(&[
        Integrator::ExplicitEuler,
        Integrator::SemiImplicitEuler,
        Integrator::VelocityVerlet,
    ]);
    let k = seeded.pick(&[1.0, 2.0, 4.0, 5.0, 10.0, 16.0, 25.0]);
    let h = seeded.pick(&[0.05, 0.1, 0.2, 0.25, 0.5]);
    // Verlet's entries with drag are long; it is asked without.
    let c = if integrator == Integrator::VelocityVerlet {
        0.0
    } else {
        seeded.pick(&[0.0, 0.5, 1.0, 2.0])
    };
    let reference = rows(step_matrix(integrator, k, c, h));
    let other = if integrator == Integrator::ExplicitEuler {
        Integrator::SemiImplicitEuler
    } else {
        Integrator::ExplicitEuler
    };
    let (formula, hint) = match integrator {
        Integrator::ExplicitEuler => ("formula_euler", "hint_euler"),
        Integrator::SemiImplicitEuler => ("formula_symplectic", "hint_symplectic"),
        _ => ("formula_verlet", "hint_verlet"),
    };
    let rows_text = format!(
        "[{}, {}]",
        show_vector(&reference[0]),
        show_vector(&reference[1])
    );
    let (integrator_name, other_name) = (name(t, integrator), name(t, other));
    t.set_all([
        ("integrator", integrator_name),
        ("other", other_name),
        ("k", show(k)),
        ("c", show(c)),
        ("h", show(h)),
        ("rows", rows_text),
    ]);
    Problem {
        mistakes: vec![
            t.mistake("transposed", Answer::Matrix(transposed(&reference))),
            // Euler and its semi-implicit twin differ in which velocity moves x; Verlet
            // differs from Euler in the ½h²a₀ term and the averaged accelerations.
            Mistake::new(
                "other_integrator",
                Answer::Matrix(rows(step_matrix(other, k, c, h))),
                t.part(if integrator == Integrator::VelocityVerlet {
                    "other_integrator_verlet"
                } else {
                    "other_integrator"
                }),
            ),
            t.mistake(
                "sign",
                Answer::Matrix(rows(step_matrix(integrator, -k, c, h))),
            ),
        ],
        hints: vec![t.part("hint_1"), t.part(hint)],
        solution: vec![t.part(formula), t.part("solution")],
        // With dt = 0 the lesson's A is the identity: the field is there, the answer not.
        scene_state: link(spring(k, c, 0.0, integrator), 0),
        solution_state: link(spring(k, c, h, integrator), 0),
        ..t.problem(
            vec![
                Given::number("k", k),
                Given::number("c", c),
                Given::number("h = dt", h),
            ],
            Expected::matrix(reference.clone(), TYPED_BY_HAND),
        )
    }
}

/// One step of (x, v) under a = −k·x − c·v.
fn one_step(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let integrator = seeded.pick(&[Integrator::ExplicitEuler, Integrator::SemiImplicitEuler]);
    let k = seeded.pick(&[1.0, 2.0, 4.0, 10.0]);
    let c = seeded.pick(&[0.0, 0.0, 0.5, 1.0]);
    let h = seeded.pick(&[0.1, 0.2, 0.25, 0.5]);
    let x0 = seeded.away_from_zero(-2.0, 2.0, 0.5, 0.5);
    let v0 = seeded.stepped(-2.0, 2.0, 0.5);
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
    let a0 = -k * x0 - c * v0;
    // One particle at x₀ moving at v₀ along x.
    let config = Config {
        count: 1,
        emitter_shape: EmitterShape::Point,
        emitter_center: glam::Vec3::new(x0 as f32, 0.0, 0.0),
        emitter_direction: glam::Vec3::new(if v0 < 0.0 { -1.0 } else { 1.0 }, 0.0, 0.0),
        emitter_speed: v0.abs() as f32,
        emitter_spread: 0.0,
        ..spring(k, c, h, integrator)
    };
    let (order, hint) = if integrator == Integrator::ExplicitEuler {
        ("solution_euler", "hint_euler")
    } else {
        ("solution_symplectic", "hint_symplectic")
    };
    let (integrator_name, other_name) = (name(t, integrator), name(t, other));
    t.set_all([("integrator", integrator_name), ("other", other_name)]);
    Problem {
        mistakes: vec![
            t.mistake("order", Answer::Point(step(other, k, h))),
            t.mistake("sign", Answer::Point(step(integrator, -k, h))),
            t.mistake("no_h", Answer::Point(step(integrator, k, 1.0))),
        ],
        hints: vec![t.part("hint_1"), t.part(hint)],
        solution: vec![
            t.part_with("solution_1", &[("a", show(a0))]),
            t.part_with(
                order,
                &[("x", show(reference[0])), ("v", show(reference[1]))],
            ),
        ],
        scene_state: link(config.clone(), 0),
        solution_state: link(config, 1),
        ..t.problem(
            vec![
                Given::number("k", k),
                Given::number("c", c),
                Given::number("h = dt", h),
                Given::number("x₀", x0),
                Given::number("v₀", v0),
            ],
            Expected::point(reference.clone(), &["x", "v"], TYPED_BY_HAND),
        )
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
    let stable = if is_stable(&step_matrix(config.integrator, k, c, dt)) {
        1.0
    } else {
        0.0
    };
    Some(vec![
        stable,
        dt / limit,
        k,
        c,
        integrator_index(config.integrator),
    ])
}

/// The largest stable dt for a spring (and, for explicit Euler, drag).
fn stable_dt(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let (integrator, k, c) = seeded.pick(&[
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
        Integrator::ExplicitEuler => "formula_euler",
        Integrator::Rk4 => "formula_rk4",
        _ => "formula_symplectic",
    };
    let integrator_name = name(t, integrator);
    t.set_all([
        ("integrator", integrator_name.clone()),
        ("k", show(k)),
        ("c", show(c)),
        ("limit", show(limit)),
        ("dt", show(solution)),
    ]);
    Problem {
        hints: vec![t.part("hint_1"), t.part(formula), t.part("hint_3")],
        scene_state: link(spring(k, c, start, integrator), 0),
        solution_state: link(spring(k, c, solution, integrator), 0),
        ..t.problem(
            vec![
                Given::number("k", k),
                Given::number("c", c),
                (
                    t.lesson("exercise_given_integrator"),
                    Given::Text(integrator_name),
                ),
            ],
            Expected::Place {
                measure: measure_stable,
                target: vec![1.0, 0.95, k, c, integrator_index(integrator)],
                names: vec![
                    "ρ(A) ≤ 1".to_owned(),
                    "dt/dt_max".to_owned(),
                    "k".to_owned(),
                    "c".to_owned(),
                    t.lesson("exercise_given_integrator"),
                ],
                tolerance: STABLE_TOLERANCE,
                marks: Vec::new(),
            },
        )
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
    fn part(self) -> &'static str {
        match self {
            Self::Grows => "grows",
            Self::Drains => "drains",
            Self::BoundedFirstOrder => "bounded_first",
            Self::BoundedSecondOrder => "bounded_second",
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

fn why_part(integrator: Integrator) -> &'static str {
    match integrator {
        Integrator::ExplicitEuler => "why_euler",
        Integrator::SemiImplicitEuler => "why_symplectic",
        Integrator::VelocityVerlet => "why_verlet",
        Integrator::Rk4 => "why_rk4",
    }
}

/// Which integrator grows, drains or keeps the energy of an undamped spring.
fn energy(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let question = seeded.pick(&[
        Question::Grows,
        Question::Drains,
        Question::BoundedFirstOrder,
        Question::BoundedSecondOrder,
    ]);
    let k = seeded.pick(&[1.0, 4.0, 9.0, 16.0, 25.0]);
    let h = seeded.pick(&[0.05, 0.1, 0.2]);
    let shown = seeded.shuffled(&Integrator::ALL);
    let rho = |integrator: Integrator| spectral_radius(&step_matrix(integrator, k, 0.0, h));
    let correct = shown
        .iter()
        .position(|i| question.fits(*i, rho(*i)))
        .unwrap_or(0);
    let answer = shown
        .get(correct)
        .copied()
        .unwrap_or(Integrator::ExplicitEuler);
    let asked = t.part(question.part());
    t.set_all([("k", show(k)), ("h", show(h)), ("question", asked)]);
    let explain = |integrator: Integrator| {
        t.part_with(why_part(integrator), &[("rho", long(rho(integrator)))])
    };
    let compare = |integrator: Integrator, compare: bool| Config {
        compare,
        ..spring(k, 0.0, h, integrator)
    };
    Problem {
        solution: vec![explain(answer), t.part("solution")],
        scene_state: link(compare(Integrator::SemiImplicitEuler, false), 0),
        solution_state: link(compare(answer, true), 600),
        ..t.problem(
            vec![
                Given::number("k", k),
                Given::number("c", 0.0),
                Given::number("h = dt", h),
            ],
            Expected::Choose {
                options: shown.iter().map(|i| name(t, *i)).collect(),
                correct,
                explanations: shown.iter().map(|i| explain(*i)).collect(),
            },
        )
    }
}

#[cfg(test)]
mod tests;
