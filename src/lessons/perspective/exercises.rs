//! The lesson's exercises: enter M(d), predict the image (M·p) ÷ w, place p so its image
//! lands on a spot, and say what the projection does to a point. Numbers come from the
//! seed, the answers from `math.rs`.

use glam::Vec3;

use super::math::{project, simple_perspective, Side};
use super::state::{CHAIN, D, P};
use super::Perspective;
use crate::exercise::draw::{show, show_vector, Draw};
use crate::exercise::{rows4, transposed, Answer, Expected, Given, Kind, Mistake, Problem, Spec};
use crate::i18n::Text;
use crate::lesson::State;
use crate::url_state::StateWriter;

pub(super) const SPECS: &[Spec] = &[
    Spec {
        id: "matrix_m",
        kind: Kind::Matrix,
        title: "exercise_matrix_m_title",
        make: matrix_m,
    },
    Spec {
        id: "image_point",
        kind: Kind::Point,
        title: "exercise_image_point_title",
        make: image_point,
    },
    Spec {
        id: "place_image",
        kind: Kind::Place,
        title: "exercise_place_image_title",
        make: place_image,
    },
    Spec {
        id: "which_case",
        kind: Kind::Choose,
        title: "exercise_which_case_title",
        make: which_case,
    },
];

/// The names of an image's components.
fn image_names() -> Vec<String> {
    ["x_p", "y_p", "z_p"].map(str::to_owned).to_vec()
}

/// A lesson link with d, p and the chain's step (the cube hidden, so p is followed).
fn link(d: f64, p: [f64; 3], step: usize) -> String {
    let mut w = StateWriter::new();
    D.write(&mut w, d as f32);
    P.write(&mut w, vec3(p));
    CHAIN.as_int().write(&mut w, step);
    w.boolean("obj", false);
    w.finish()
}

/// A number as a factor is written: negative ones in brackets, `(−2)`.
fn bracketed(v: f64) -> String {
    if v < 0.0 {
        format!("({})", show(v))
    } else {
        show(v)
    }
}

fn vec3(v: [f64; 3]) -> Vec3 {
    Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32)
}

fn f64s(v: Vec3) -> Vec<f64> {
    v.to_array().iter().map(|x| f64::from(*x)).collect()
}

/// Enter M(d).
fn matrix_m(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let (d, m) = (0..64)
        .find_map(|_| {
            let d = draw.pick(&[-0.5, -2.0, -2.5, -4.0, -5.0, 2.0]);
            simple_perspective(d as f32).ok().map(|m| (d, m))
        })
        .unwrap_or((-2.0, glam::Mat4::IDENTITY));
    let rows = rows4(&m);
    let inv = rows[3][2];
    let with_row_four = |value: f64| {
        let mut r = rows.clone();
        r[3][2] = value;
        Answer::Matrix(r)
    };
    let args = || [("d", show(d)), ("inv", show(inv))];
    crate::exercise::keep_distinct(Problem {
        prompt: t.fill("exercise_matrix_m_prompt", &args()),
        given: vec![("d".to_owned(), Given::Number(d))],
        expected: Expected::Matrix {
            rows: rows.clone(),
            tolerance: 1e-3,
            up_to_scale: true,
        },
        mistakes: vec![
            Mistake {
                id: "transposed",
                answer: Answer::Matrix(transposed(&rows)),
                feedback: t.get("exercise_matrix_m_transposed").to_owned(),
            },
            Mistake {
                id: "sign",
                answer: with_row_four(-inv),
                feedback: t.fill("exercise_matrix_m_sign", &args()),
            },
            Mistake {
                id: "d_not_reciprocal",
                answer: with_row_four(d),
                feedback: t.fill("exercise_matrix_m_d_not_reciprocal", &args()),
            },
        ],
        hints: vec![
            t.get("exercise_matrix_m_hint_1").to_owned(),
            t.get("exercise_matrix_m_hint_2").to_owned(),
            t.fill("exercise_matrix_m_hint_3", &args()),
        ],
        solution: vec![
            t.get("exercise_matrix_m_solution_1").to_owned(),
            t.fill("exercise_matrix_m_solution_2", &args()),
            t.get("exercise_matrix_m_solution_3").to_owned(),
        ],
        scene_state: link(d, [1.0, 0.5, -4.0], 0),
        solution_state: link(d, [1.0, 0.5, -4.0], 1),
    })
}

/// The numbers of an image exercise: d, p, w = z/d and the image, drawn so that the image
/// has short coordinates and p is in front of the centre.
struct ImageNumbers {
    d: f64,
    p: [f64; 3],
    w: f64,
    image: Vec<f64>,
}

fn image_numbers(draw: &mut Draw) -> ImageNumbers {
    for _ in 0..64 {
        let d = draw.pick(&[-0.5, -1.5, -2.0, -3.0, -4.0]);
        let w = draw.pick(&[0.5, 2.0, 2.5, 4.0]);
        let (xp, yp) = (
            draw.away_from_zero(-3.0, 3.0, 0.5, 0.5),
            draw.stepped(-2.0, 2.0, 0.5),
        );
        let p = [xp * w, yp * w, d * w];
        if p.iter().any(|c| c.abs() > 10.0) {
            continue;
        }
        let Ok(projection) = project(vec3(p), d as f32) else {
            continue;
        };
        if let (Side::InFront, Some(image)) = (projection.side, projection.projected) {
            return ImageNumbers {
                d,
                p,
                w: f64::from(projection.q.w),
                image: f64s(image),
            };
        }
    }
    ImageNumbers {
        d: -2.0,
        p: [1.0, 0.5, -4.0],
        w: 2.0,
        image: vec![0.5, 0.25, -2.0],
    }
}

/// Predict p' = (M·p) ÷ w.
fn image_point(seed: u32, t: Text) -> Problem {
    let ImageNumbers { d, p, w, image } = image_numbers(&mut Draw::new(seed));
    let [x, y, z] = p;
    let args = || {
        [
            ("d", show(d)),
            ("p", show_vector(&p)),
            ("x", show(x)),
            ("y", show(y)),
            ("z", show(z)),
            ("z_over_d", format!("{}/{}", bracketed(z), bracketed(d))),
            ("w", show(w)),
            ("image", show_vector(&image)),
        ]
    };
    crate::exercise::keep_distinct(Problem {
        prompt: t.fill("exercise_image_point_prompt", &args()),
        given: vec![
            ("d".to_owned(), Given::Number(d)),
            ("p".to_owned(), Given::Vector(p.to_vec())),
        ],
        expected: Expected::Point {
            value: image.clone(),
            names: image_names(),
            tolerance: 1e-3,
        },
        mistakes: vec![
            Mistake {
                id: "no_divide",
                answer: Answer::Point(p.to_vec()),
                feedback: t.fill("exercise_image_point_no_divide", &args()),
            },
            Mistake {
                id: "slide_brackets",
                answer: Answer::Point(vec![x / (z * d), y / (z * d), d]),
                feedback: t.get("exercise_image_point_slide_brackets").to_owned(),
            },
            Mistake {
                id: "w_is_z",
                answer: Answer::Point(vec![x / z, y / z, 1.0]),
                feedback: t.fill("exercise_image_point_w_is_z", &args()),
            },
        ],
        hints: vec![
            t.get("exercise_image_point_hint_1").to_owned(),
            t.fill("exercise_image_point_hint_2", &args()),
            t.get("exercise_image_point_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill("exercise_image_point_solution_1", &args()),
            t.fill("exercise_image_point_solution_2", &args()),
            t.fill("exercise_image_point_solution_3", &args()),
        ],
        scene_state: link(d, p, 0),
        solution_state: link(d, p, 2),
    })
}

/// The image (x_p, y_p, z_p) of p in a link state, when p is in front of the centre.
fn measure_image(state: &str) -> Option<Vec<f64>> {
    let mut lesson = Perspective::default();
    lesson.load_state(state);
    let projection = project(lesson.p, lesson.d).ok()?;
    match (projection.side, projection.projected) {
        (Side::InFront, Some(image)) => Some(f64s(image)),
        _ => None,
    }
}

const PLACE_TOLERANCE: f64 = 0.05;

/// Move p so that its image lands on a spot of the plane.
fn place_image(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let mut numbers = None;
    for _ in 0..64 {
        let d = draw.pick(&[-1.0, -1.5, -2.0, -3.0, -4.0]);
        let spot = [
            draw.stepped(-2.0, 2.0, 0.5),
            draw.stepped(-1.5, 1.5, 0.5),
            d,
        ];
        let start = [
            draw.stepped(-3.0, 3.0, 0.5),
            draw.stepped(-2.0, 2.0, 0.5),
            draw.stepped(-8.0, -3.0, 0.5),
        ];
        let scene = link(d, start, 2);
        let Some(at_start) = measure_image(&scene) else {
            continue;
        };
        let far_enough = at_start
            .iter()
            .zip(&spot)
            .any(|(a, b)| (a - b).abs() > 4.0 * PLACE_TOLERANCE);
        if far_enough {
            numbers = Some((d, spot, scene));
            break;
        }
    }
    let (d, spot, scene_state) =
        numbers.unwrap_or((-2.0, [1.0, 1.0, -2.0], link(-2.0, [1.0, 0.5, -4.0], 2)));
    let solution = spot.map(|c| 2.0 * c);
    let args = || {
        [
            ("d", show(d)),
            ("spot", show_vector(&spot)),
            ("p", show_vector(&solution)),
            ("tolerance", show(PLACE_TOLERANCE)),
        ]
    };
    Problem {
        prompt: t.fill("exercise_place_image_prompt", &args()),
        given: vec![
            ("d".to_owned(), Given::Number(d)),
            ("(x_p, y_p, z_p)".to_owned(), Given::Vector(spot.to_vec())),
        ],
        expected: Expected::Place {
            measure: measure_image,
            target: spot.to_vec(),
            names: image_names(),
            tolerance: PLACE_TOLERANCE,
            marks: vec![[spot[0], spot[1], spot[2]]],
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_place_image_hint_1").to_owned(),
            t.get("exercise_place_image_hint_2").to_owned(),
            t.fill("exercise_place_image_hint_3", &args()),
        ],
        solution: vec![
            t.get("exercise_place_image_solution_1").to_owned(),
            t.fill("exercise_place_image_solution_2", &args()),
            t.get("exercise_place_image_solution_3").to_owned(),
        ],
        scene_state,
        solution_state: link(d, solution, 2),
    }
}

/// The four things (M·p) ÷ w can do to a point, in the order the options are offered.
const CASES: [&str; 4] = ["in_front", "at_infinity", "behind", "no_matrix"];

/// What happens to p: which option the lesson's math picks.
fn case_of(d: f64, p: [f64; 3]) -> usize {
    match project(vec3(p), d as f32) {
        Err(_) => 3,
        Ok(projection) => match projection.side {
            Side::InFront => 0,
            Side::AtInfinity => 1,
            Side::Behind => 2,
        },
    }
}

/// Say what the projection does to p: a real image, one at infinity, an inverted point
/// behind the centre, or no matrix at all.
fn which_case(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let wanted = draw.int(0, 3);
    let d: f64 = match wanted {
        3 => 0.0,
        _ => draw.pick(&[-1.0, -2.0, -3.0, -4.0, 2.0, 3.0]),
    };
    let z_side = match wanted {
        0 => d.signum(),
        1 => 0.0,
        2 => -d.signum(),
        _ => draw.pick(&[-1.0, 1.0]),
    };
    let p = [
        draw.away_from_zero(-3.0, 3.0, 0.5, 0.5),
        draw.stepped(-2.0, 2.0, 0.5),
        z_side * draw.stepped(1.0, 8.0, 1.0),
    ];
    let correct = case_of(d, p);
    let w = if d == 0.0 { 0.0 } else { p[2] / d };
    let fact = match correct {
        0 => t.fill("exercise_which_case_fact_in_front", &[("w", show(w))]),
        1 => t.get("exercise_which_case_fact_at_infinity").to_owned(),
        2 => t.fill("exercise_which_case_fact_behind", &[("w", show(w))]),
        _ => t.get("exercise_which_case_fact_no_matrix").to_owned(),
    };
    let options = CASES
        .iter()
        .map(|case| {
            t.get(&format!("exercise_which_case_option_{case}"))
                .to_owned()
        })
        .collect();
    let explanations = CASES
        .iter()
        .map(|case| {
            format!(
                "{} {fact}",
                t.get(&format!("exercise_which_case_explain_{case}"))
            )
        })
        .collect();
    let args = || [("d", show(d)), ("p", show_vector(&p)), ("w", show(w))];
    Problem {
        prompt: t.fill("exercise_which_case_prompt", &args()),
        given: vec![
            ("d".to_owned(), Given::Number(d)),
            ("p".to_owned(), Given::Vector(p.to_vec())),
        ],
        expected: Expected::Choose {
            options,
            correct,
            explanations,
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_which_case_hint_1").to_owned(),
            t.get("exercise_which_case_hint_2").to_owned(),
        ],
        solution: vec![
            if correct == 3 {
                t.get("exercise_which_case_solution_no_matrix").to_owned()
            } else {
                t.fill("exercise_which_case_solution_w", &args())
            },
            fact,
        ],
        scene_state: link(d, p, 0),
        solution_state: link(d, p, 2),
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

    #[test]
    fn every_exercise_passes_the_audit() {
        for spec in SPECS {
            crate::exercise::audit(spec, &mut super::super::Perspective::default(), 1..=1000);
        }
    }

    #[test]
    fn the_lesson_lists_its_exercises() {
        assert_eq!(Perspective::default().exercises().len(), SPECS.len());
    }

    #[test]
    fn matrix_m_is_the_identity_with_one_over_d_in_row_four() {
        for seed in [1, 2, 3, 50] {
            let problem = matrix_m(seed, text(Language::En));
            let Some(Given::Number(d)) = problem.given.first().map(|g| g.1.clone()) else {
                panic!("no d");
            };
            let Expected::Matrix { rows, .. } = problem.expected else {
                panic!("not a matrix");
            };
            let expected = [
                [1.0, 0.0, 0.0, 0.0],
                [0.0, 1.0, 0.0, 0.0],
                [0.0, 0.0, 1.0, 0.0],
                [0.0, 0.0, 1.0 / d, 0.0],
            ];
            for (row, want) in rows.iter().zip(expected) {
                for (a, b) in row.iter().zip(want) {
                    assert!((a - b).abs() < 1e-6, "seed {seed}: {rows:?}");
                }
            }
            assert!(problem.mistakes.iter().any(|m| m.id == "transposed"));
        }
    }

    #[test]
    fn the_image_is_d_times_x_over_z() {
        for seed in [1, 7, 99, 500] {
            let problem = image_point(seed, text(Language::Pt));
            let (Some(Given::Number(d)), Some(Given::Vector(p))) = (
                problem.given.first().map(|g| g.1.clone()),
                problem.given.get(1).map(|g| g.1.clone()),
            ) else {
                panic!("no d and p");
            };
            let Expected::Point { value, .. } = problem.expected else {
                panic!("not a point");
            };
            let want = [d * p[0] / p[2], d * p[1] / p[2], d];
            for (a, b) in value.iter().zip(want) {
                assert!((a - b).abs() < 1e-5, "seed {seed}: {value:?} vs {want:?}");
            }
        }
    }

    #[test]
    fn the_placed_image_is_measured_on_the_plane() {
        let at = measure_image("d=-2&p=3,-1,-6").unwrap();
        assert!((at[0] - 1.0).abs() < 1e-6 && (at[1] + 1.0 / 3.0).abs() < 1e-6);
        assert!((at[2] + 2.0).abs() < 1e-6);
        assert_eq!(measure_image("d=-2&p=3,-1,0"), None);
        assert_eq!(measure_image("d=-2&p=3,-1,4"), None);
        assert_eq!(measure_image("d=0&p=3,-1,-4"), None);
        for seed in [1, 2, 3] {
            let problem = place_image(seed, text(Language::En));
            let Expected::Place { target, .. } = &problem.expected else {
                panic!("not a place exercise");
            };
            // The solution's p is on the projector through the spot: p = 2·(x_p, y_p, d).
            let got = measure_image(&problem.solution_state).unwrap();
            for (a, b) in got.iter().zip(target) {
                assert!((a - b).abs() < 1e-4, "seed {seed}");
            }
        }
    }

    #[test]
    fn the_case_follows_the_sign_of_z_over_d() {
        assert_eq!(case_of(-2.0, [1.0, 1.0, -4.0]), 0);
        assert_eq!(case_of(2.0, [1.0, 1.0, 4.0]), 0);
        assert_eq!(case_of(-2.0, [1.0, 1.0, 0.0]), 1);
        assert_eq!(case_of(-2.0, [1.0, 1.0, 3.0]), 2);
        assert_eq!(case_of(0.0, [1.0, 1.0, -3.0]), 3);
        let mut seen = [false; 4];
        for seed in 1..=40 {
            let problem = which_case(seed, text(Language::En));
            let Expected::Choose { correct, .. } = problem.expected else {
                panic!("not a choice");
            };
            seen[correct] = true;
        }
        assert_eq!(seen, [true; 4], "every case comes up");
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
