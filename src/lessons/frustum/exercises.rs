//! The lesson's exercises (see [`crate::exercise`]): glFrustum's matrix P = S·T·N, where an
//! eye-space point lands after (P·p) ÷ w, the order of the factors of P, and gluPerspective's
//! fovy and aspect for a given symmetric frustum, placed in the lesson itself.

use glam::{Mat4, Vec3};

use super::math::{depth_ndc, factors, frustum_matrix, Frustum};
use super::state::Mode;
use super::PerspectiveNormalization;
use crate::exercise::draw::{show, show_vector, Draw};
use crate::exercise::{rows4, transposed, Answer, Expected, Given, Kind, Mistake, Problem, Spec};
use crate::i18n::Text;
use crate::lesson::State;

pub(super) const SPECS: &[Spec] = &[
    Spec {
        id: "frustum_matrix",
        kind: Kind::Matrix,
        title: "exercise_frustum_matrix_title",
        make: matrix,
    },
    Spec {
        id: "frustum_ndc",
        kind: Kind::Point,
        title: "exercise_frustum_ndc_title",
        make: ndc,
    },
    Spec {
        id: "frustum_chain",
        kind: Kind::Order,
        title: "exercise_frustum_chain_title",
        make: chain,
    },
    Spec {
        id: "frustum_fovy",
        kind: Kind::Place,
        title: "exercise_frustum_fovy_title",
        make: fovy,
    },
];

/// Cells and components typed by hand: every reference here is a short decimal.
const TOLERANCE: f64 = 0.005;
/// How close the placed frustum's top and right must come.
const PLACE_TOLERANCE: f64 = 0.01;

/// glFrustum's planes from the seed: the widths r − l, t − b and the depth f − n powers of
/// two, so every entry of P is a short decimal; redrawn while the lesson's math says the
/// frustum does not exist.
fn draw_frustum(draw: &mut Draw) -> Frustum {
    let mut planes = Frustum {
        left: -1.0,
        right: 1.0,
        bottom: -1.0,
        top: 1.0,
        near: 1.0,
        far: 3.0,
    };
    for _ in 0..64 {
        let width = draw.pick(&[1.0, 2.0, 4.0]);
        let height = draw.pick(&[1.0, 2.0, 4.0]);
        let left = draw.stepped(-width, 0.0, 0.5);
        let bottom = draw.stepped(-height, 0.0, 0.5);
        let near = draw.pick(&[0.5, 1.0, 2.0]);
        let far = near + draw.pick(&[1.0, 2.0, 4.0]);
        let candidate = Frustum {
            left: left as f32,
            right: (left + width) as f32,
            bottom: bottom as f32,
            top: (bottom + height) as f32,
            near: near as f32,
            far: far as f32,
        };
        if candidate.check().is_ok() {
            planes = candidate;
            break;
        }
    }
    planes
}

/// The planes as given numbers.
fn planes_given(f: &Frustum) -> Vec<(String, Given)> {
    [
        ("l", f.left),
        ("r", f.right),
        ("b", f.bottom),
        ("t", f.top),
        ("n", f.near),
        ("f", f.far),
    ]
    .into_iter()
    .map(|(name, v)| (name.to_owned(), Given::Number(f64::from(v))))
    .collect()
}

/// The planes as `fill` arguments.
fn planes_args(f: &Frustum) -> Vec<(&'static str, String)> {
    vec![
        ("l", show(f64::from(f.left))),
        ("r", show(f64::from(f.right))),
        ("b", show(f64::from(f.bottom))),
        ("t", show(f64::from(f.top))),
        ("n", show(f64::from(f.near))),
        ("f", show(f64::from(f.far))),
    ]
}

/// The lesson's link for these planes, the chain at `step`.
fn planes_link(f: &Frustum, step: usize) -> String {
    format!(
        "mode=frustum&l={}&r={}&b={}&t={}&n={}&f={}&step={step}",
        f.left, f.right, f.bottom, f.top, f.near, f.far
    )
}

/// Enter P = S·T·N for a drawn frustum.
fn matrix(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let f = draw_frustum(&mut draw);
    let p = frustum_matrix(&f).unwrap_or(Mat4::IDENTITY);
    let [s, translation, n] = factors(&f).unwrap_or([Mat4::IDENTITY; 3]);
    let rows = rows4(&p);
    let cell = |r: usize, c: usize| show(rows[r][c]);
    let args = planes_args(&f);
    let problem = Problem {
        prompt: t.fill("exercise_frustum_matrix_prompt", &args),
        given: planes_given(&f),
        expected: Expected::Matrix {
            rows: rows.clone(),
            tolerance: TOLERANCE,
            up_to_scale: false,
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_frustum_matrix_hint_1").to_owned(),
            t.get("exercise_frustum_matrix_hint_2").to_owned(),
            t.get("exercise_frustum_matrix_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill(
                "exercise_frustum_matrix_solution_1",
                &[
                    ("w", show(f64::from(f.right - f.left))),
                    ("h", show(f64::from(f.top - f.bottom))),
                    ("d", show(f64::from(f.far - f.near))),
                ],
            ),
            t.fill(
                "exercise_frustum_matrix_solution_2",
                &[("a", cell(0, 0)), ("c", cell(0, 2))],
            ),
            t.fill(
                "exercise_frustum_matrix_solution_3",
                &[("a", cell(1, 1)), ("c", cell(1, 2))],
            ),
            t.fill(
                "exercise_frustum_matrix_solution_4",
                &[("a", cell(2, 2)), ("c", cell(2, 3))],
            ),
        ],
        scene_state: planes_link(&f, 0),
        solution_state: planes_link(&f, 4),
    };
    let mut sign = rows.clone();
    sign[2][2] = -sign[2][2];
    let mut w_sign = rows.clone();
    w_sign[3][2] = -w_sign[3][2];
    let candidates = vec![
        Mistake::new(
            "transposed",
            Answer::Matrix(transposed(&rows)),
            t.get("exercise_frustum_matrix_transposed").to_owned(),
        ),
        Mistake::new(
            "sign",
            Answer::Matrix(sign),
            t.get("exercise_frustum_matrix_sign").to_owned(),
        ),
        Mistake::new(
            "w_sign",
            Answer::Matrix(w_sign),
            t.get("exercise_frustum_matrix_w_sign").to_owned(),
        ),
        Mistake::new(
            "order",
            Answer::Matrix(rows4(&(translation * s * n))),
            t.get("exercise_frustum_matrix_order").to_owned(),
        ),
        Mistake::new(
            "no_n",
            Answer::Matrix(rows4(&(s * translation))),
            t.get("exercise_frustum_matrix_no_n").to_owned(),
        ),
    ];
    crate::exercise::keep_distinct(Problem {
        mistakes: candidates,
        ..problem
    })
}

/// A point in front of the eye, and where P sends it: its NDC drawn on a half-unit grid (so
/// that p is short too), at the near plane, twice as deep, or at the far plane; redrawn while
/// w is not positive (a point at or behind the eye's plane).
fn draw_point(draw: &mut Draw, f: &Frustum, p: &Mat4) -> Vec3 {
    let mut point = Vec3::new(0.0, 0.0, -f.near);
    for _ in 0..64 {
        let x = draw.stepped(-1.5, 1.5, 0.5) as f32;
        let y = draw.stepped(-1.5, 1.5, 0.5) as f32;
        let depth = draw.pick(&[f.near, 2.0 * f.near, f.far]);
        let on_near = (
            f.left + (x + 1.0) * 0.5 * (f.right - f.left),
            f.bottom + (y + 1.0) * 0.5 * (f.top - f.bottom),
        );
        let candidate = Vec3::new(on_near.0, on_near.1, -f.near) * (depth / f.near);
        if (*p * candidate.extend(1.0)).w > 1e-3 {
            point = candidate;
            break;
        }
    }
    point
}

/// Predict where p lands in NDC.
fn ndc(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let f = draw_frustum(&mut draw);
    let p = frustum_matrix(&f).unwrap_or(Mat4::IDENTITY);
    let point = draw_point(&mut draw, &f, &p);
    let clip = p * point.extend(1.0);
    let landed = clip.truncate() / clip.w;
    let as_f64 = |v: Vec3| vec![f64::from(v.x), f64::from(v.y), f64::from(v.z)];
    let value = as_f64(landed);
    let mut args = planes_args(&f);
    args.push(("p", show_vector(&as_f64(point))));
    let numbers = [
        ("clip", show_vector(&as_f64(clip.truncate()))),
        ("w", show(f64::from(clip.w))),
        ("z", show(f64::from(point.z))),
        ("ndc", show_vector(&value)),
        ("depth", show(f64::from(depth_ndc(point.z, f.near, f.far)))),
    ];
    let mut given = planes_given(&f);
    given.push(("p".to_owned(), Given::Vector(as_f64(point))));
    let problem = Problem {
        prompt: t.fill("exercise_frustum_ndc_prompt", &args),
        given,
        expected: Expected::Point {
            value: value.clone(),
            names: vec!["x_ndc".into(), "y_ndc".into(), "z_ndc".into()],
            tolerance: TOLERANCE,
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_frustum_ndc_hint_1").to_owned(),
            t.get("exercise_frustum_ndc_hint_2").to_owned(),
            t.get("exercise_frustum_ndc_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill("exercise_frustum_ndc_solution_1", &numbers),
            t.fill("exercise_frustum_ndc_solution_2", &numbers),
            t.fill("exercise_frustum_ndc_solution_3", &numbers),
        ],
        scene_state: planes_link(&f, 0),
        solution_state: planes_link(&f, 4),
    };
    // The straight line from (−n, −1) to (−f, 1): what z_ndc would be if depth were linear.
    let depth = f64::from(-point.z);
    let (near, far) = (f64::from(f.near), f64::from(f.far));
    let linear = 2.0 * (depth - near) / (far - near) - 1.0;
    let candidates = vec![
        Mistake::new(
            "no_divide",
            Answer::Point(as_f64(clip.truncate())),
            t.fill("exercise_frustum_ndc_no_divide", &numbers),
        ),
        Mistake::new(
            "sign",
            Answer::Point(value.iter().map(|v| -v).collect()),
            t.fill("exercise_frustum_ndc_sign", &numbers),
        ),
        Mistake::new(
            "linear_depth",
            Answer::Point(vec![value[0], value[1], linear]),
            t.get("exercise_frustum_ndc_linear_depth").to_owned(),
        ),
    ];
    crate::exercise::keep_distinct(Problem {
        mistakes: candidates,
        ..problem
    })
}

/// Put S, T and N in the order of P = S·T·N.
fn chain(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let f = draw_frustum(&mut draw);
    let [s, translation, n] = factors(&f).unwrap_or([Mat4::IDENTITY; 3]);
    let d = |v: f32| show(f64::from(v));
    let s_name = format!("S({}, {}, {})", d(s.x_axis.x), d(s.y_axis.y), d(s.z_axis.z));
    let t_name = format!(
        "T({}, {}, {})",
        d(translation.w_axis.x),
        d(translation.w_axis.y),
        d(translation.w_axis.z)
    );
    let n_name = format!("N({}, {})", d(n.x_axis.x), d(f.far));
    let factors = vec![s_name.clone(), t_name.clone(), n_name.clone()];
    let shown = draw
        .shuffle(3)
        .into_iter()
        .map(|i| factors[i].clone())
        .collect();
    let names = [
        ("S", s_name.clone()),
        ("T", t_name.clone()),
        ("N", n_name.clone()),
    ];
    let problem = Problem {
        prompt: t.fill("exercise_frustum_chain_prompt", &planes_args(&f)),
        given: planes_given(&f),
        expected: Expected::Order {
            factors: factors.clone(),
            shown,
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_frustum_chain_hint_1").to_owned(),
            t.get("exercise_frustum_chain_hint_2").to_owned(),
            t.get("exercise_frustum_chain_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill("exercise_frustum_chain_solution_1", &names),
            t.fill("exercise_frustum_chain_solution_2", &names),
            t.fill("exercise_frustum_chain_solution_3", &names),
        ],
        scene_state: planes_link(&f, 0),
        solution_state: planes_link(&f, 4),
    };
    let candidates = vec![
        Mistake::new(
            "order",
            Answer::Order(vec![n_name.clone(), t_name.clone(), s_name.clone()]),
            t.get("exercise_frustum_chain_order").to_owned(),
        ),
        Mistake::new(
            "scale_first",
            Answer::Order(vec![t_name, s_name, n_name]),
            t.get("exercise_frustum_chain_scale_first").to_owned(),
        ),
    ];
    crate::exercise::keep_distinct(Problem {
        mistakes: candidates,
        ..problem
    })
}

/// The top and right of the frustum gluPerspective gives in the state's field of view
/// (undefined in the planes mode, or where the lesson says there is no frustum).
fn perspective_planes(state: &str) -> Option<Vec<f64>> {
    let mut lesson = PerspectiveNormalization::default();
    lesson.load_state(state);
    if lesson.mode != Mode::FieldOfView {
        return None;
    }
    let f = lesson.frustum().ok()?;
    Some(vec![f64::from(f.top), f64::from(f.right)])
}

/// A state as the lesson writes it back (so that a slip is recognised in the live state).
fn canonical(state: &str) -> String {
    let mut lesson = PerspectiveNormalization::default();
    lesson.load_state(state);
    lesson.state_query()
}

/// Set fovy and aspect so that gluPerspective gives a drawn symmetric frustum.
fn fovy(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let near = draw.pick(&[0.5, 1.0, 2.0]);
    let far = near + draw.pick(&[4.0, 8.0]);
    let ratio: f64 = draw.pick(&[0.5, 1.0, 1.5, 2.0]);
    let aspect = draw.pick(&[0.75, 1.0, 1.25, 1.5, 2.0]);
    let (top, right) = (ratio * near, aspect * ratio * near);
    let tenths = |deg: f64| (deg * 10.0).round() / 10.0;
    let fovy_deg = tenths(2.0 * ratio.atan().to_degrees());
    let link = |fovy: f64, aspect: f64| {
        format!("mode=perspective&fovy={fovy}&aspect={aspect}&n={near}&f={far}&step=4")
    };
    let args = [
        ("n", show(near)),
        ("f", show(far)),
        ("t", show(top)),
        ("r", show(right)),
        ("ratio", show(ratio)),
        ("fovy", show(fovy_deg)),
        ("aspect", show(aspect)),
    ];
    let problem = Problem {
        prompt: t.fill("exercise_frustum_fovy_prompt", &args),
        given: vec![
            ("n".to_owned(), Given::Number(near)),
            ("f".to_owned(), Given::Number(far)),
            ("t".to_owned(), Given::Number(top)),
            ("r".to_owned(), Given::Number(right)),
        ],
        expected: Expected::Place {
            measure: perspective_planes,
            target: vec![top, right],
            names: vec!["t".into(), "r".into()],
            tolerance: PLACE_TOLERANCE,
            marks: Vec::new(),
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_frustum_fovy_hint_1").to_owned(),
            t.get("exercise_frustum_fovy_hint_2").to_owned(),
            t.fill("exercise_frustum_fovy_hint_3", &args),
        ],
        solution: vec![
            t.fill("exercise_frustum_fovy_solution_1", &args),
            t.fill("exercise_frustum_fovy_solution_2", &args),
        ],
        scene_state: link(60.0, 1.33),
        solution_state: link(fovy_deg, aspect),
    };
    let candidates = vec![
        Mistake::new(
            "half_angle",
            Answer::State(canonical(&link(tenths(ratio.atan().to_degrees()), aspect))),
            t.get("exercise_frustum_fovy_half_angle").to_owned(),
        ),
        Mistake::new(
            "aspect_inverted",
            Answer::State(canonical(&link(fovy_deg, (100.0 / aspect).round() / 100.0))),
            t.get("exercise_frustum_fovy_aspect_inverted").to_owned(),
        ),
    ];
    crate::exercise::keep_distinct(Problem {
        mistakes: candidates,
        ..problem
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;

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

    fn text() -> Text {
        Text {
            catalog: super::super::catalog(),
            lang: Language::En,
        }
    }

    #[test]
    fn every_exercise_passes_the_audit() {
        for spec in SPECS {
            crate::exercise::audit(
                spec,
                &mut super::super::PerspectiveNormalization::default(),
                1..=1000,
            );
        }
    }

    #[test]
    fn the_matrix_is_the_manual_pages_glfrustum() {
        for seed in [1, 2, 3, 77, 500] {
            let problem = matrix(seed, text());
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
            let problem = ndc(seed, text());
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
            let problem = chain(seed, text());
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
            let problem = fovy(seed, text());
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
}
