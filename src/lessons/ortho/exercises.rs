//! The lesson's exercises: enter glOrtho's P = S·T, predict a point's NDC, order
//! M_orth·S·T, and fit the view volume so that a corner of cube B lands on a corner of the
//! canonical cube. Numbers come from the seed, the answers from `math.rs`.

use glam::{Mat4, Vec3};

use super::math::{normalization, slide_normalization, slide_scale, to_centre, to_cube, Volume};
use super::scene::objects;
use super::state::{BOTTOM, CHAIN, FAR, LEFT, NEAR, RIGHT, TOP, TRACK};
use super::Ortho;
use crate::exercise::draw::{show, show_vector, Draw};
use crate::exercise::{rows4, transposed, Answer, Expected, Given, Kind, Mistake, Problem, Spec};
use crate::i18n::Text;
use crate::lesson::State;
use crate::math::divide_by_w;
use crate::url_state::StateWriter;

pub(super) const SPECS: &[Spec] = &[
    Spec {
        id: "matrix_p",
        kind: Kind::Matrix,
        title: "exercise_matrix_p_title",
        make: matrix_p,
    },
    Spec {
        id: "ndc_point",
        kind: Kind::Point,
        title: "exercise_ndc_point_title",
        make: ndc_point,
    },
    Spec {
        id: "order_final",
        kind: Kind::Order,
        title: "exercise_order_final_title",
        make: order_final,
    },
    Spec {
        id: "fit_corner",
        kind: Kind::Place,
        title: "exercise_fit_corner_title",
        make: fit_corner,
    },
];

fn ndc_names() -> Vec<String> {
    ["x_ndc", "y_ndc", "z_ndc"].map(str::to_owned).to_vec()
}

/// A lesson link: the volume, the chain's step and (for the corner exercise) the followed
/// corner of cube B.
fn link(v: &Volume, step: usize, corner: Option<u8>) -> String {
    let mut w = StateWriter::new();
    LEFT.write(&mut w, v.left);
    RIGHT.write(&mut w, v.right);
    BOTTOM.write(&mut w, v.bottom);
    TOP.write(&mut w, v.top);
    NEAR.write(&mut w, v.near);
    FAR.write(&mut w, v.far);
    CHAIN.as_int().write(&mut w, step);
    if let Some(corner) = corner {
        w.choice(TRACK.key, crate::lesson::params::corner_name(corner));
    }
    w.finish()
}

fn f64s(v: Vec3) -> Vec<f64> {
    v.to_array().iter().map(|x| f64::from(*x)).collect()
}

/// A matrix as rows in brackets, `[[1, 0, 0, 0], …]`.
fn show_rows(rows: &[Vec<f64>]) -> String {
    let rows: Vec<String> = rows
        .iter()
        .map(|r| show_vector(r).replace(['(', ')'], ""))
        .collect();
    format!("[[{}]]", rows.join("], ["))
}

/// glOrtho's call with the volume's numbers.
fn gl_ortho(v: &Volume) -> String {
    let args = [v.left, v.right, v.bottom, v.top, v.near, v.far].map(|x| show(f64::from(x)));
    format!("glOrtho({})", args.join(", "))
}

/// A view volume with short sides (1, 2, 4 or 8 long, so 2/side is short) that is not flat.
fn draw_volume(draw: &mut Draw) -> Volume {
    for _ in 0..64 {
        let (left, bottom, near) = (
            draw.stepped(-4.0, 1.0, 0.5),
            draw.stepped(-3.0, 1.0, 0.5),
            draw.stepped(0.5, 4.0, 0.5),
        );
        let (width, height, depth) = (
            draw.pick(&[1.0, 2.0, 4.0, 8.0]),
            draw.pick(&[1.0, 2.0, 4.0]),
            draw.pick(&[2.0, 4.0, 8.0]),
        );
        let v = Volume {
            left: left as f32,
            right: (left + width) as f32,
            bottom: bottom as f32,
            top: (bottom + height) as f32,
            near: near as f32,
            far: (near + depth) as f32,
        };
        if normalization(&v).is_ok() {
            return v;
        }
    }
    Volume {
        left: -2.0,
        right: 2.0,
        bottom: -1.0,
        top: 1.0,
        near: 1.0,
        far: 9.0,
    }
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
fn matrix_p(seed: u32, t: Text) -> Problem {
    let v = draw_volume(&mut Draw::new(seed));
    let p = normalization(&v).unwrap_or(Mat4::IDENTITY);
    let rows = rows4(&p);
    let mut args = factor_args(&v);
    args.push(("p", show_rows(&rows)));
    let mut mistakes = vec![Mistake {
        id: "transposed",
        answer: Answer::Matrix(transposed(&rows)),
        feedback: t.get("exercise_matrix_p_transposed").to_owned(),
    }];
    mistakes.extend(wrong_ps(&v).into_iter().map(|(id, m)| Mistake {
        id,
        answer: Answer::Matrix(rows4(&m)),
        feedback: t.fill(&format!("exercise_ortho_{id}"), &args),
    }));
    crate::exercise::keep_distinct(Problem {
        prompt: t.fill("exercise_matrix_p_prompt", &args),
        given: volume_given(&v),
        expected: Expected::Matrix {
            rows,
            tolerance: 1e-3,
            up_to_scale: false,
        },
        mistakes,
        hints: vec![
            t.get("exercise_matrix_p_hint_1").to_owned(),
            t.fill("exercise_matrix_p_hint_2", &args),
            t.get("exercise_matrix_p_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill("exercise_matrix_p_solution_1", &args),
            t.fill("exercise_matrix_p_solution_2", &args),
            t.fill("exercise_matrix_p_solution_3", &args),
        ],
        scene_state: link(&v, 0, None),
        solution_state: link(&v, 2, None),
    })
}

fn volume_given(v: &Volume) -> Vec<(String, Given)> {
    [
        ("left", v.left),
        ("right", v.right),
        ("bottom", v.bottom),
        ("top", v.top),
        ("near", v.near),
        ("far", v.far),
    ]
    .into_iter()
    .map(|(name, x)| (name.to_owned(), Given::Number(f64::from(x))))
    .collect()
}

/// Where a point (eye coordinates) lands under `m` and the division by w.
fn through(m: Mat4, p: Vec3) -> Vec<f64> {
    divide_by_w(m * p.extend(1.0)).map_or_else(Vec::new, f64s)
}

/// Predict a point's normalized device coordinates.
fn ndc_point(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let v = draw_volume(&mut draw);
    let ndc_drawn = [
        draw.away_from_zero(-1.0, 1.0, 0.25, 0.25),
        draw.stepped(-1.0, 1.0, 0.25),
        draw.away_from_zero(-1.0, 1.0, 0.25, 0.25),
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
    let mut args = factor_args(&v);
    args.extend([
        ("point", show_vector(&p)),
        ("centred", show_vector(&centred)),
        ("ndc", show_vector(&ndc)),
    ]);
    let mistakes = wrong_ps(&v)
        .into_iter()
        .map(|(id, m)| Mistake {
            id,
            answer: Answer::Point(through(m, point)),
            feedback: t.fill(&format!("exercise_ortho_{id}"), &args),
        })
        .collect();
    crate::exercise::keep_distinct(Problem {
        prompt: t.fill("exercise_ndc_point_prompt", &args),
        given: {
            let mut given = volume_given(&v);
            given.push(("p".to_owned(), Given::Vector(p.to_vec())));
            given
        },
        expected: Expected::Point {
            value: ndc,
            names: ndc_names(),
            tolerance: 1e-3,
        },
        mistakes,
        hints: vec![
            t.get("exercise_ndc_point_hint_1").to_owned(),
            t.fill("exercise_ndc_point_hint_2", &args),
            t.fill("exercise_ndc_point_hint_3", &args),
        ],
        solution: vec![
            t.fill("exercise_ndc_point_solution_1", &args),
            t.fill("exercise_ndc_point_solution_2", &args),
            t.get("exercise_ndc_point_solution_3").to_owned(),
        ],
        scene_state: link(&v, 0, None),
        solution_state: link(&v, 2, None),
    })
}

/// The factors of P_final, left to right as written.
const FINAL_FACTORS: [&str; 3] = ["M_orth", "S", "T"];

/// Order M_orth·S·T.
fn order_final(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let v = draw_volume(&mut draw);
    let shown = draw
        .shuffle(FINAL_FACTORS.len())
        .into_iter()
        .map(|i| FINAL_FACTORS[i].to_owned())
        .collect();
    let names = |order: [&str; 3]| Answer::Order(order.map(str::to_owned).to_vec());
    let args = factor_args(&v);
    let mistake = |id, order, key| Mistake {
        id,
        answer: names(order),
        feedback: t.get(key).to_owned(),
    };
    Problem {
        prompt: t.fill("exercise_order_final_prompt", &args),
        given: volume_given(&v),
        expected: Expected::Order {
            factors: FINAL_FACTORS.map(str::to_owned).to_vec(),
            shown,
        },
        mistakes: vec![
            mistake("order", ["T", "S", "M_orth"], "exercise_order_final_order"),
            mistake(
                "project_first",
                ["S", "T", "M_orth"],
                "exercise_order_final_project_first",
            ),
            mistake(
                "scale_first",
                ["M_orth", "T", "S"],
                "exercise_order_final_scale_first",
            ),
        ],
        hints: vec![
            t.get("exercise_order_final_hint_1").to_owned(),
            t.get("exercise_order_final_hint_2").to_owned(),
        ],
        solution: vec![
            t.fill("exercise_order_final_solution_1", &args),
            t.fill("exercise_order_final_solution_2", &args),
            t.get("exercise_order_final_solution_3").to_owned(),
        ],
        scene_state: link(&v, 0, None),
        solution_state: link(&v, 3, None),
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
fn fit_corner(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let index = draw.int(0, 7);
    let corner = u8::try_from(index).unwrap_or(7);
    let (measure, position) = MEASURES[usize::from(corner) % 8];
    let target = [
        draw.pick(&[-1.0, 1.0]),
        draw.pick(&[-1.0, 1.0]),
        draw.pick(&[-1.0, 1.0]),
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
    let (near, far) = if target[2] < 0.0 {
        (near_or_far, near_or_far + 6.0)
    } else {
        (near_or_far - 6.0, near_or_far)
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
    let args = [
        ("v", format!("v{}", corner + 1)),
        ("position", show_vector(&f64s(v))),
        ("target", show_vector(&target)),
        ("tolerance", show(PLACE_TOLERANCE)),
        ("planes", equations.join(", ")),
        ("call", gl_ortho(&solution)),
    ];
    Problem {
        prompt: t.fill("exercise_fit_corner_prompt", &args),
        given: vec![
            (format!("v{}", corner + 1), Given::Vector(f64s(v))),
            ("NDC".to_owned(), Given::Vector(target.to_vec())),
        ],
        expected: Expected::Place {
            measure,
            target: target.to_vec(),
            names: ndc_names(),
            tolerance: PLACE_TOLERANCE,
            marks: Vec::new(),
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_fit_corner_hint_1").to_owned(),
            t.get("exercise_fit_corner_hint_2").to_owned(),
            t.fill("exercise_fit_corner_hint_3", &args),
        ],
        solution: vec![
            t.fill("exercise_fit_corner_solution_1", &args),
            t.fill("exercise_fit_corner_solution_2", &args),
        ],
        scene_state: link(&Ortho::default().volume, 2, Some(corner)),
        solution_state: link(&solution, 2, Some(corner)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;
    use crate::lesson::prelude::*;

    fn text(lang: Language) -> Text {
        Text {
            catalog: super::super::catalog(),
            lang,
        }
    }

    fn volume_of(problem: &Problem) -> [f64; 6] {
        let mut v = [0.0; 6];
        for (slot, (_, given)) in v.iter_mut().zip(&problem.given) {
            let Given::Number(x) = given else {
                panic!("the volume is given first");
            };
            *slot = *x;
        }
        v
    }

    #[test]
    fn every_exercise_passes_the_audit() {
        for spec in SPECS {
            crate::exercise::audit(spec, &mut super::super::Ortho::default(), 1..=1000);
        }
    }

    #[test]
    fn the_lesson_lists_its_exercises() {
        assert_eq!(Ortho::default().exercises().len(), SPECS.len());
    }

    #[test]
    fn p_is_gl_ortho_as_documented() {
        for seed in [1, 2, 3, 321] {
            let problem = matrix_p(seed, text(Language::En));
            let [l, r, b, t, n, f] = volume_of(&problem);
            let want = [
                [2.0 / (r - l), 0.0, 0.0, -(r + l) / (r - l)],
                [0.0, 2.0 / (t - b), 0.0, -(t + b) / (t - b)],
                [0.0, 0.0, -2.0 / (f - n), -(f + n) / (f - n)],
                [0.0, 0.0, 0.0, 1.0],
            ];
            let Expected::Matrix { rows, .. } = &problem.expected else {
                panic!("not a matrix");
            };
            for (row, want) in rows.iter().zip(want) {
                for (a, b) in row.iter().zip(want) {
                    assert!((a - b).abs() < 1e-5, "seed {seed}: {rows:?}");
                }
            }
        }
    }

    #[test]
    fn the_ndc_are_the_point_mapped_linearly_onto_the_cube() {
        for seed in [1, 8, 64, 512] {
            let problem = ndc_point(seed, text(Language::Pt));
            let [l, r, b, t, n, f] = volume_of(&problem);
            let Some((_, Given::Vector(p))) = problem.given.get(6) else {
                panic!("no point");
            };
            let Expected::Point { value, .. } = &problem.expected else {
                panic!("not a point");
            };
            // x from [l, r] to [−1, 1]; z from [−n, −f] to [−1, 1].
            let want = [
                2.0 * (p[0] - l) / (r - l) - 1.0,
                2.0 * (p[1] - b) / (t - b) - 1.0,
                2.0 * (-p[2] - n) / (f - n) - 1.0,
            ];
            for (a, b) in value.iter().zip(want) {
                assert!((a - b).abs() < 1e-5, "seed {seed}: {value:?} vs {want:?}");
            }
        }
    }

    #[test]
    fn the_final_chain_is_m_orth_s_t() {
        assert_eq!(
            order_final(9, text(Language::En)).reference(),
            Answer::Order(vec!["M_orth".into(), "S".into(), "T".into()])
        );
    }

    #[test]
    fn the_fitted_volume_puts_the_corner_on_the_cube_corner() {
        // Cube B's corner v8 under the box whose right, top and far planes pass through it.
        let v8 = corner_of_b::<7>();
        let state = format!(
            "l={}&r={}&b={}&t={}&n=1&f={}",
            v8.x - 2.0,
            v8.x,
            v8.y - 2.0,
            v8.y,
            -v8.z
        );
        let ndc = measure_corner::<7>(&state).unwrap();
        for (a, b) in ndc.iter().zip([1.0, 1.0, 1.0]) {
            assert!((a - b).abs() < 0.01, "{ndc:?}");
        }
        assert_eq!(measure_corner::<7>("l=1&r=1"), None);
        for seed in [1, 2, 3, 4] {
            let problem = fit_corner(seed, text(Language::En));
            let Expected::Place {
                measure, target, ..
            } = &problem.expected
            else {
                panic!("not a place exercise");
            };
            let got = measure(&problem.solution_state).unwrap();
            for (a, b) in got.iter().zip(target) {
                assert!((a - b).abs() < 0.01, "seed {seed}: {got:?} vs {target:?}");
            }
        }
    }

    #[test]
    fn the_named_mistakes_are_kept_for_almost_every_seed() {
        for spec in SPECS {
            let mut counts = std::collections::BTreeMap::new();
            let mut offered = std::collections::BTreeSet::new();
            for seed in 1..=200 {
                let problem = (spec.make)(seed, text(Language::En));
                for mistake in &problem.mistakes {
                    offered.insert(mistake.id);
                    *counts.entry(mistake.id).or_insert(0) += 1;
                }
            }
            for id in offered {
                assert!(
                    counts[id] >= 180,
                    "{} drops {id} too often: {counts:?}",
                    spec.id
                );
            }
        }
    }
}
