//! The lesson's exercises: enter glOrtho's P = S·T, predict a point's NDC, order
//! M_orth·S·T, and fit the view volume so that a corner of cube B lands on a corner of the
//! canonical cube. Numbers come from the seed, the answers from `math.rs`.

use glam::{Mat4, Vec3};

use super::math::{normalization, slide_normalization, slide_scale, to_centre, to_cube, Volume};
use super::scene::objects;
use super::Ortho;
use crate::exercise::numbers::{rows4, show, show_rows, show_vector, transposed};
use crate::exercise::seeded::Seeded;
use crate::exercise::{Answer, Expected, Given, Kind, Mistake, Problem, Spec, Texts};
use crate::lesson::State;
use crate::math::divide_by_w;

pub(super) const SPECS: &[Spec] = &[
    Spec::new("matrix_p", Kind::Matrix, matrix_p),
    Spec::new("ndc_point", Kind::Point, ndc_point),
    Spec::new("order_final", Kind::Order, order_final),
    Spec::new("fit_corner", Kind::Place, fit_corner),
];

fn ndc_names() -> Vec<String> {
    ["x_ndc", "y_ndc", "z_ndc"].map(str::to_owned).to_vec()
}

/// The lesson's link: the volume, the chain's step and (for the corner exercise) the
/// followed corner of cube B.
fn link(v: &Volume, step: usize, corner: Option<u8>) -> String {
    let mut lesson = Ortho {
        volume: *v,
        step,
        ..Ortho::default()
    };
    if let Some(corner) = corner {
        lesson.tracked = corner;
    }
    lesson.settle();
    lesson.state_query()
}

fn f64s(v: Vec3) -> Vec<f64> {
    v.as_dvec3().to_array().to_vec()
}

/// One of glOrtho's slips, said the same way in every exercise that names it
/// (`exercise_ortho_<id>`).
fn ortho_slip(t: &Texts, id: &'static str, answer: Answer) -> Mistake {
    Mistake::new(id, answer, t.lesson(&format!("exercise_ortho_{id}")))
}

/// glOrtho's call with the volume's numbers.
fn gl_ortho(v: &Volume) -> String {
    let args = [v.left, v.right, v.bottom, v.top, v.near, v.far].map(|x| show(f64::from(x)));
    format!("glOrtho({})", args.join(", "))
}

/// A view volume with short sides (1, 2, 4 or 8 long, so 2/side is short) that is not flat.
fn draw_volume(seeded: &mut Seeded) -> Volume {
    seeded
        .attempt(|seeded| {
            let (left, bottom, near) = (
                seeded.stepped(-4.0, 1.0, 0.5),
                seeded.stepped(-3.0, 1.0, 0.5),
                seeded.stepped(0.5, 4.0, 0.5),
            );
            let (width, height, depth) = (
                seeded.pick(&[1.0, 2.0, 4.0, 8.0]),
                seeded.pick(&[1.0, 2.0, 4.0]),
                seeded.pick(&[2.0, 4.0, 8.0]),
            );
            let v = Volume {
                left: left as f32,
                right: (left + width) as f32,
                bottom: bottom as f32,
                top: (bottom + height) as f32,
                near: near as f32,
                far: (near + depth) as f32,
            };
            normalization(&v).is_ok().then_some(v)
        })
        .unwrap_or(Volume {
            left: -2.0,
            right: 2.0,
            bottom: -1.0,
            top: 1.0,
            near: 1.0,
            far: 9.0,
        })
}

/// The numbers of T and S, for the texts.
fn factor_args(v: &Volume) -> Vec<(&'static str, String)> {
    let t = to_centre(v).w_axis;
    let s = to_cube(v).unwrap_or(Mat4::IDENTITY);
    let p = normalization(v).unwrap_or(Mat4::IDENTITY).w_axis;
    vec![
        ("call", gl_ortho(v)),
        ("tx", show(f64::from(t.x))),
        ("ty", show(f64::from(t.y))),
        ("tz", show(f64::from(t.z))),
        ("sx", show(f64::from(s.x_axis.x))),
        ("sy", show(f64::from(s.y_axis.y))),
        ("sz", show(f64::from(s.z_axis.z))),
        ("px", show(f64::from(p.x))),
        ("py", show(f64::from(p.y))),
        ("pz", show(f64::from(p.z))),
    ]
}

/// S with 2/(far − near) in z: the scale that forgets the mirror in z.
fn unmirrored_scale(v: &Volume) -> Mat4 {
    Mat4::from_scale(Vec3::new(
        2.0 / (v.right - v.left),
        2.0 / (v.top - v.bottom),
        2.0 / (v.far - v.near),
    ))
}

/// The slips of glOrtho's matrix: each a wrong P.
fn wrong_ps(v: &Volume) -> [(&'static str, Mat4); 4] {
    let t = to_centre(v);
    let s = to_cube(v).unwrap_or(Mat4::IDENTITY);
    [
        ("sign", slide_normalization(v).unwrap_or(Mat4::IDENTITY)),
        ("slide_scale", slide_scale(v).unwrap_or(Mat4::IDENTITY) * t),
        ("z_not_mirrored", unmirrored_scale(v) * t),
        ("order", t * s),
    ]
}

/// Enter P = S·T.
fn matrix_p(seed: u32, t: &mut Texts) -> Problem {
    let v = draw_volume(&mut Seeded::new(seed));
    let p = normalization(&v).unwrap_or(Mat4::IDENTITY);
    let rows = rows4(&p);
    t.set_all(factor_args(&v));
    t.set("p", show_rows(&rows));
    let mut mistakes = vec![t.concept("transposed", Answer::Matrix(transposed(&rows)))];
    mistakes.extend(
        wrong_ps(&v)
            .into_iter()
            .map(|(id, m)| ortho_slip(t, id, Answer::Matrix(rows4(&m)))),
    );
    Problem {
        mistakes,
        scene_state: link(&v, 0, None),
        solution_state: link(&v, 2, None),
        ..t.problem(
            volume_given(&v),
            Expected::Matrix {
                rows,
                tolerance: 1e-3,
                up_to_scale: false,
            },
        )
    }
}

fn volume_given(v: &Volume) -> Vec<(String, Given)> {
    let names = ["left", "right", "bottom", "top", "near", "far"];
    Given::numbers(names, v.to_array().map(f64::from))
}

/// Where a point (eye coordinates) lands under `m` and the division by w.
fn through(m: Mat4, p: Vec3) -> Vec<f64> {
    divide_by_w(m * p.extend(1.0)).map_or_else(Vec::new, f64s)
}

/// Predict a point's normalized device coordinates.
fn ndc_point(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let v = draw_volume(&mut seeded);
    let ndc_drawn = [
        seeded.away_from_zero(-1.0, 1.0, 0.25, 0.25),
        seeded.stepped(-1.0, 1.0, 0.25),
        seeded.away_from_zero(-1.0, 1.0, 0.25, 0.25),
    ];
    let along = |k: f64, low: f32, high: f32| {
        f64::from(low) + f64::midpoint(k, 1.0) * f64::from(high - low)
    };
    let p = [
        along(ndc_drawn[0], v.left, v.right),
        along(ndc_drawn[1], v.bottom, v.top),
        -along(ndc_drawn[2], v.near, v.far),
    ];
    let point = Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32);
    let p_matrix = normalization(&v).unwrap_or(Mat4::IDENTITY);
    let ndc = through(p_matrix, point);
    let centred = f64s(to_centre(&v).transform_point3(point));
    t.set_all(factor_args(&v));
    t.set_all([
        ("point", show_vector(&p)),
        ("centred", show_vector(&centred)),
        ("ndc", show_vector(&ndc)),
    ]);
    let mistakes = wrong_ps(&v)
        .into_iter()
        .map(|(id, m)| ortho_slip(t, id, Answer::Point(through(m, point))))
        .collect();
    Problem {
        mistakes,
        scene_state: link(&v, 0, None),
        solution_state: link(&v, 2, None),
        ..t.problem(
            {
                let mut given = volume_given(&v);
                given.push(Given::vector("p", &p));
                given
            },
            Expected::Point {
                value: ndc,
                names: ndc_names(),
                tolerance: 1e-3,
            },
        )
    }
}

/// The factors of P_final, left to right as written.
const FINAL_FACTORS: [&str; 3] = ["M_orth", "S", "T"];

/// Order M_orth·S·T.
fn order_final(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let v = draw_volume(&mut seeded);
    let expected = Expected::order(FINAL_FACTORS.map(str::to_owned).to_vec(), &mut seeded);
    let names = |order: [&str; 3]| Answer::Order(order.map(str::to_owned).to_vec());
    t.set_all(factor_args(&v));
    let mistake = |id, order| t.mistake(id, names(order));
    Problem {
        mistakes: vec![
            t.concept("order", names(["T", "S", "M_orth"])),
            mistake("project_first", ["S", "T", "M_orth"]),
            mistake("scale_first", ["M_orth", "T", "S"]),
        ],
        scene_state: link(&v, 0, None),
        solution_state: link(&v, 3, None),
        ..t.problem(volume_given(&v), expected)
    }
}

/// Corner `K` of cube B (eye coordinates).
fn corner_of_b<const K: usize>() -> Vec3 {
    crate::scene::mesh::cube_corners(objects()[1].world_from_object)[K % 8]
}

/// The NDC of corner `K` of cube B under a link state's volume (none while it is flat).
fn measure_corner<const K: usize>(state: &str) -> Option<Vec<f64>> {
    let mut lesson = Ortho::default();
    lesson.load_state(state);
    let p = normalization(&lesson.volume).ok()?;
    let ndc = through(p, corner_of_b::<K>());
    (!ndc.is_empty()).then_some(ndc)
}

type Measure = fn(&str) -> Option<Vec<f64>>;

const MEASURES: [(Measure, fn() -> Vec3); 8] = [
    (measure_corner::<0>, corner_of_b::<0>),
    (measure_corner::<1>, corner_of_b::<1>),
    (measure_corner::<2>, corner_of_b::<2>),
    (measure_corner::<3>, corner_of_b::<3>),
    (measure_corner::<4>, corner_of_b::<4>),
    (measure_corner::<5>, corner_of_b::<5>),
    (measure_corner::<6>, corner_of_b::<6>),
    (measure_corner::<7>, corner_of_b::<7>),
];

const PLACE_TOLERANCE: f64 = 0.02;

/// Fit the view volume so that a corner of cube B lands on a corner of the canonical cube.
fn fit_corner(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let index = seeded.int(0, 7);
    let corner = u8::try_from(index).unwrap_or(7);
    let (measure, position) = MEASURES[usize::from(corner) % 8];
    let target = [
        seeded.pick(&[-1.0, 1.0]),
        seeded.pick(&[-1.0, 1.0]),
        seeded.pick(&[-1.0, 1.0]),
    ];
    let v = position();
    let round = |x: f32| (x * 100.0).round() / 100.0;
    let (x, y, near_or_far) = (round(v.x), round(v.y), round(-v.z));
    let (left, right) = if target[0] > 0.0 {
        (x - 4.0, x)
    } else {
        (x, x + 4.0)
    };
    let (bottom, top) = if target[1] > 0.0 {
        (y - 3.0, y)
    } else {
        (y, y + 3.0)
    };
    // Near stays in front of the eye (near > 0): a volume reaching behind the viewer would
    // raise the lesson's own notice about it.
    let (near, far) = if target[2] < 0.0 {
        (near_or_far, near_or_far + 6.0)
    } else {
        (
            (near_or_far - 6.0).max(round(near_or_far * 0.25)),
            near_or_far,
        )
    };
    let solution = Volume {
        left,
        right,
        bottom,
        top,
        near,
        far,
    };
    let plane = |key: &str, value: f32| format!("{key} = {}", show(f64::from(value)));
    let equations = [
        if target[0] > 0.0 {
            plane("right", x)
        } else {
            plane("left", x)
        },
        if target[1] > 0.0 {
            plane("top", y)
        } else {
            plane("bottom", y)
        },
        if target[2] < 0.0 {
            plane("near", near_or_far)
        } else {
            plane("far", near_or_far)
        },
    ];
    t.set_all([
        ("v", format!("v{}", corner + 1)),
        ("position", show_vector(&f64s(v))),
        ("target", show_vector(&target)),
        ("tolerance", show(PLACE_TOLERANCE)),
        ("planes", equations.join(", ")),
        ("call", gl_ortho(&solution)),
    ]);
    Problem {
        scene_state: link(&Ortho::default().volume, 2, Some(corner)),
        solution_state: link(&solution, 2, Some(corner)),
        ..t.problem(
            vec![
                (format!("v{}", corner + 1), Given::Vector(f64s(v))),
                Given::vector("NDC", &target),
            ],
            Expected::Place {
                measure,
                target: target.to_vec(),
                names: ndc_names(),
                tolerance: PLACE_TOLERANCE,
                marks: Vec::new(),
            },
        )
    }
}

#[cfg(test)]
mod tests;
