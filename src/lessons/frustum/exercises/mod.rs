//! The lesson's exercises (see [`crate::exercise`]): glFrustum's matrix P = S·T·N, where an
//! eye-space point lands after (P·p) ÷ w, the order of the factors of P, and gluPerspective's
//! fovy and aspect for a given symmetric frustum, placed in the lesson itself.

use glam::{Mat4, Vec3};

use super::math::{depth_ndc, factors, frustum_matrix, Planes};
use super::state::Mode;
use super::Frustum;
use crate::exercise::numbers::{named, rows4, show, show_vector, transposed};
use crate::exercise::seeded::Seeded;
use crate::exercise::{Answer, Expected, Given, Kind, Problem, Spec, Texts, TYPED_BY_HAND};
use crate::lesson::State;

pub(super) const SPECS: &[Spec] = &[
    Spec::new("frustum_matrix", Kind::Matrix, matrix),
    Spec::new("frustum_ndc", Kind::Point, ndc),
    Spec::new("frustum_chain", Kind::Order, chain),
    Spec::new("frustum_fovy", Kind::Place, fovy),
];

/// How close the placed frustum's top and right must come.
const PLACE_TOLERANCE: f64 = 0.01;

/// glFrustum's planes from the seed: the widths r − l, t − b and the depth f − n powers of
/// two, so every entry of P is a short decimal; redrawn while the lesson's math says the
/// frustum does not exist.
fn draw_frustum(seeded: &mut Seeded) -> Planes {
    let fallback = Planes {
        left: -1.0,
        right: 1.0,
        bottom: -1.0,
        top: 1.0,
        near: 1.0,
        far: 3.0,
    };
    seeded
        .attempt(|seeded| {
            let width = seeded.pick(&[1.0, 2.0, 4.0]);
            let height = seeded.pick(&[1.0, 2.0, 4.0]);
            let left = seeded.stepped(-width, 0.0, 0.5);
            let bottom = seeded.stepped(-height, 0.0, 0.5);
            let near = seeded.pick(&[0.5, 1.0, 2.0]);
            let far = near + seeded.pick(&[1.0, 2.0, 4.0]);
            let candidate = Planes {
                left: left as f32,
                right: (left + width) as f32,
                bottom: bottom as f32,
                top: (bottom + height) as f32,
                near: near as f32,
                far: far as f32,
            };
            candidate.check().is_ok().then_some(candidate)
        })
        .unwrap_or(fallback)
}

/// glFrustum's arguments by the names the texts give them.
const PLANE_NAMES: [&str; 6] = ["l", "r", "b", "t", "n", "f"];

/// The planes as given numbers.
fn planes_given(f: &Planes) -> Vec<(String, Given)> {
    Given::numbers(
        PLANE_NAMES,
        f.box_after_division().to_array().map(f64::from),
    )
}

/// The planes as placeholders.
fn planes_args(f: &Planes) -> Vec<(&'static str, String)> {
    named(
        PLANE_NAMES,
        f.box_after_division().to_array().map(f64::from),
    )
}

/// The lesson's link for these planes, the chain at `step`.
fn planes_link(f: &Planes, step: usize) -> String {
    link(Frustum {
        mode: Mode::Planes,
        planes: *f,
        step,
        ..Frustum::default()
    })
}

/// The lesson's link for gluPerspective's field of view, aspect, near and far.
fn perspective_link(fovy_deg: f64, aspect: f64, near: f64, far: f64) -> String {
    let mut lesson = Frustum {
        mode: Mode::FieldOfView,
        fovy_deg: fovy_deg as f32,
        aspect: aspect as f32,
        step: 4,
        ..Frustum::default()
    };
    (lesson.planes.near, lesson.planes.far) = (near as f32, far as f32);
    link(lesson)
}

fn link(mut lesson: Frustum) -> String {
    lesson.settle();
    lesson.state_query()
}

/// Enter P = S·T·N for a drawn frustum.
fn matrix(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let f = draw_frustum(&mut seeded);
    let p = frustum_matrix(&f).unwrap_or(Mat4::IDENTITY);
    let [s, translation, n] = factors(&f).unwrap_or([Mat4::IDENTITY; 3]);
    let rows = rows4(&p);
    let cell = |r: usize, c: usize| show(rows[r][c]);
    t.set_all(planes_args(&f));
    let mut sign = rows.clone();
    sign[2][2] = -sign[2][2];
    let mut w_sign = rows.clone();
    w_sign[3][2] = -w_sign[3][2];
    let cells =
        |a: (usize, usize), c: (usize, usize)| [("a", cell(a.0, a.1)), ("c", cell(c.0, c.1))];
    Problem {
        mistakes: vec![
            t.mistake("transposed", Answer::Matrix(transposed(&rows))),
            t.concept("sign", Answer::Matrix(sign)),
            t.mistake("w_sign", Answer::Matrix(w_sign)),
            t.mistake("order", Answer::Matrix(rows4(&(translation * s * n)))),
            t.mistake("no_n", Answer::Matrix(rows4(&(s * translation)))),
        ],
        solution: vec![
            t.part_with(
                "solution_1",
                &[
                    ("w", show(f64::from(f.right - f.left))),
                    ("h", show(f64::from(f.top - f.bottom))),
                    ("d", show(f64::from(f.far - f.near))),
                ],
            ),
            t.part_with("solution_2", &cells((0, 0), (0, 2))),
            t.part_with("solution_3", &cells((1, 1), (1, 2))),
            t.part_with("solution_4", &cells((2, 2), (2, 3))),
        ],
        scene_state: planes_link(&f, 0),
        solution_state: planes_link(&f, 4),
        ..t.problem(
            planes_given(&f),
            Expected::matrix(rows.clone(), TYPED_BY_HAND),
        )
    }
}

/// A point inside the frustum, and where P sends it: its x and y in NDC drawn on a half-unit
/// grid in [−1, 1] (so that p is short too), its depth twice or three times near or halfway
/// to far, short of far; redrawn while w is not positive (a point at or behind the eye's
/// plane).
fn draw_point(seeded: &mut Seeded, f: &Planes, p: &Mat4) -> Vec3 {
    seeded
        .attempt(|seeded| {
            // Inside the frustum (what survives clipping lands in [−1, 1]³), strictly
            // between near and far, where z_ndc is not the straight line's.
            let x = seeded.stepped(-1.0, 1.0, 0.5) as f32;
            let y = seeded.stepped(-1.0, 1.0, 0.5) as f32;
            let (n, f_) = (f.near, f.far);
            let depth = seeded.pick(&[
                2.0 * n,
                3.0 * n,
                0.5 * (n + f_),
                0.25 * (3.0 * n + f_),
                0.25 * (n + 3.0 * f_),
            ]);
            if depth >= f.far {
                return None;
            }
            let on_near = (
                f.left + (x + 1.0) * 0.5 * (f.right - f.left),
                f.bottom + (y + 1.0) * 0.5 * (f.top - f.bottom),
            );
            let candidate = Vec3::new(on_near.0, on_near.1, -f.near) * (depth / f.near);
            let clip = *p * candidate.extend(1.0);
            // Forgetting ÷ w must give another answer (not so at w = 1, nor at the centre
            // of the depth range on the axis).
            let apart = (clip.truncate() - clip.truncate() / clip.w)
                .abs()
                .max_element()
                > 0.05;
            (clip.w > 1e-3 && apart).then_some(candidate)
        })
        .unwrap_or(Vec3::new(0.0, 0.0, -0.25 * (3.0 * f.near + f.far)))
}

/// Predict where p lands in NDC.
fn ndc(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let f = draw_frustum(&mut seeded);
    let p = frustum_matrix(&f).unwrap_or(Mat4::IDENTITY);
    let point = draw_point(&mut seeded, &f, &p);
    let clip = p * point.extend(1.0);
    let landed = clip.truncate() / clip.w;
    let as_f64 = |v: Vec3| vec![f64::from(v.x), f64::from(v.y), f64::from(v.z)];
    let value = as_f64(landed);
    t.set_all(planes_args(&f));
    t.set_all([
        ("p", show_vector(&as_f64(point))),
        ("clip", show_vector(&as_f64(clip.truncate()))),
        ("w", show(f64::from(clip.w))),
        ("z", show(f64::from(point.z))),
        ("ndc", show_vector(&value)),
        ("depth", show(f64::from(depth_ndc(point.z, f.near, f.far)))),
    ]);
    let mut given = planes_given(&f);
    given.push(("p".to_owned(), Given::Vector(as_f64(point))));
    // The straight line from (−n, −1) to (−f, 1): what z_ndc would be if depth were linear.
    let depth = f64::from(-point.z);
    let (near, far) = (f64::from(f.near), f64::from(f.far));
    let linear = 2.0 * (depth - near) / (far - near) - 1.0;
    Problem {
        mistakes: vec![
            t.concept("no_divide", Answer::Point(as_f64(clip.truncate()))),
            t.mistake("sign", Answer::Point(value.iter().map(|v| -v).collect())),
            t.mistake(
                "linear_depth",
                Answer::Point(vec![value[0], value[1], linear]),
            ),
        ],
        scene_state: planes_link(&f, 0),
        solution_state: planes_link(&f, 4),
        ..t.problem(
            given,
            Expected::point(value.clone(), &["x_ndc", "y_ndc", "z_ndc"], TYPED_BY_HAND),
        )
    }
}

/// Put S, T and N in the order of P = S·T·N.
fn chain(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let f = draw_frustum(&mut seeded);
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
    let expected = Expected::order(factors.clone(), &mut seeded);
    let prompt = {
        let mut planes = t.clone();
        planes.set_all(planes_args(&f));
        planes.part("prompt")
    };
    t.set_all([
        ("S", s_name.clone()),
        ("T", t_name.clone()),
        ("N", n_name.clone()),
    ]);
    Problem {
        prompt,
        mistakes: vec![
            t.mistake(
                "order",
                Answer::Order(vec![n_name.clone(), t_name.clone(), s_name.clone()]),
            ),
            t.concept("scale_first", Answer::Order(vec![t_name, s_name, n_name])),
        ],
        scene_state: planes_link(&f, 0),
        solution_state: planes_link(&f, 4),
        ..t.problem(planes_given(&f), expected)
    }
}

/// The top and right of the frustum gluPerspective gives in the state's field of view
/// (undefined in the planes mode, or where the lesson says there is no frustum).
fn perspective_planes(state: &str) -> Option<Vec<f64>> {
    let mut lesson = Frustum::default();
    lesson.load_state(state);
    if lesson.mode != Mode::FieldOfView {
        return None;
    }
    let f = lesson.frustum().ok()?;
    Some(vec![f64::from(f.top), f64::from(f.right)])
}

/// Set fovy and aspect so that gluPerspective gives a drawn symmetric frustum.
fn fovy(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let near = seeded.pick(&[0.5, 1.0, 2.0]);
    let far = near + seeded.pick(&[4.0, 8.0]);
    let ratio: f64 = seeded.pick(&[0.5, 1.0, 1.5, 2.0]);
    let aspect = seeded.pick(&[0.75, 1.0, 1.25, 1.5, 2.0]);
    let (top, right) = (ratio * near, aspect * ratio * near);
    let tenths = |deg: f64| (deg * 10.0).round() / 10.0;
    let fovy_deg = tenths(2.0 * ratio.atan().to_degrees());
    let link = |fovy: f64, aspect: f64| perspective_link(fovy, aspect, near, far);
    t.set_all([
        ("n", show(near)),
        ("f", show(far)),
        ("t", show(top)),
        ("r", show(right)),
        ("ratio", show(ratio)),
        ("fovy", show(fovy_deg)),
        ("aspect", show(aspect)),
    ]);
    Problem {
        mistakes: vec![
            t.mistake(
                "half_angle",
                Answer::State(link(tenths(ratio.atan().to_degrees()), aspect)),
            ),
            t.mistake(
                "aspect_inverted",
                Answer::State(link(fovy_deg, (100.0 / aspect).round() / 100.0)),
            ),
        ],
        scene_state: link(60.0, 1.33),
        solution_state: link(fovy_deg, aspect),
        ..t.problem(
            vec![
                Given::number("n", near),
                Given::number("f", far),
                Given::number("t", top),
                Given::number("r", right),
            ],
            Expected::Place {
                measure: perspective_planes,
                target: vec![top, right],
                names: vec!["t".into(), "r".into()],
                tolerance: PLACE_TOLERANCE,
                marks: Vec::new(),
            },
        )
    }
}

#[cfg(test)]
mod tests;
