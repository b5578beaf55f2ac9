//! The lesson's exercises: enter S = T(L)·M·T(−L), predict the shadow q of corner v8, put
//! the light so that v8's shadow falls on a marked spot, and order the chain. Numbers come
//! from the seed, the answers from `math.rs`.

use glam::{Mat4, Vec3};

use super::math::{
    factors, projection_from_light, shadow_homogeneous, shadow_matrix, shadow_of, VertexShadow,
};
use super::state::{CHAIN, CUBE, LIGHT, ROT, TRACK};
use super::Shadow;
use crate::exercise::draw::{show, show_vector, Draw};
use crate::exercise::{rows4, transposed, Answer, Expected, Given, Kind, Mistake, Problem, Spec};
use crate::i18n::Text;
use crate::lesson::State;
use crate::url_state::StateWriter;

pub(super) const SPECS: &[Spec] = &[
    Spec {
        id: "matrix_s",
        kind: Kind::Matrix,
        title: "exercise_matrix_s_title",
        make: matrix_s,
    },
    Spec {
        id: "shadow_point",
        kind: Kind::Point,
        title: "exercise_shadow_point_title",
        make: shadow_point,
    },
    Spec {
        id: "place_light",
        kind: Kind::Place,
        title: "exercise_place_light_title",
        make: place_light,
    },
    Spec {
        id: "order_s",
        kind: Kind::Order,
        title: "exercise_order_s_title",
        make: order_s,
    },
];

/// The followed corner: v8 (index 7), the one at +x, +y, +z of the cube.
const V8: u8 = 7;

/// A lesson link: the light, the chain's step, and (for the corner exercises) the cube's
/// centre, unturned, with v8 followed.
fn link(light: [f64; 3], step: usize, cube: Option<[f64; 3]>) -> String {
    let mut w = StateWriter::new();
    LIGHT.write(&mut w, vec3(light));
    CHAIN.as_int().write(&mut w, step);
    if let Some(centre) = cube {
        CUBE.write(&mut w, vec3(centre));
        ROT.write(&mut w, 0.0);
        w.choice(TRACK.key, crate::lesson::params::corner_name(V8));
    }
    w.finish()
}

fn vec3(v: [f64; 3]) -> Vec3 {
    Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32)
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

/// A light above the floor with short coordinates and a defined shadow matrix.
fn draw_light(draw: &mut Draw) -> [f64; 3] {
    for _ in 0..64 {
        let light = [
            draw.stepped(-3.0, 3.0, 0.5),
            draw.pick(&[2.0, 2.5, 4.0, 5.0]),
            draw.stepped(-3.0, 3.0, 0.5),
        ];
        if shadow_matrix(vec3(light)).is_ok() {
            return light;
        }
    }
    [1.5, 5.0, 1.0]
}

/// Enter S = T(L)·M·T(−L).
fn matrix_s(seed: u32, t: Text) -> Problem {
    let light = draw_light(&mut Draw::new(seed));
    let l = vec3(light);
    let [t_l, m, t_minus_l] = factors(l).unwrap_or([Mat4::IDENTITY; 3]);
    let s = t_l * m * t_minus_l;
    let rows = rows4(&s);
    let flipped = projection_from_light(-l.y).unwrap_or(Mat4::IDENTITY);
    let args = || {
        [
            ("light", show_vector(&light)),
            ("y", show(light[1])),
            ("inv", show(-1.0 / light[1])),
            ("m_t", show_rows(&rows4(&(m * t_minus_l)))),
            ("s", show_rows(&rows)),
        ]
    };
    let mistake = |id, product: Mat4, key| Mistake {
        id,
        answer: Answer::Matrix(rows4(&product)),
        feedback: t.fill(key, &args()),
    };
    crate::exercise::keep_distinct(Problem {
        prompt: t.fill("exercise_matrix_s_prompt", &args()),
        given: vec![("L".to_owned(), Given::Vector(light.to_vec()))],
        expected: Expected::Matrix {
            rows: rows.clone(),
            tolerance: 1e-3,
            up_to_scale: true,
        },
        mistakes: vec![
            Mistake {
                id: "transposed",
                answer: Answer::Matrix(transposed(&rows)),
                feedback: t.get("exercise_matrix_s_transposed").to_owned(),
            },
            mistake("order", t_minus_l * m * t_l, "exercise_matrix_s_order"),
            mistake("sign", t_l * flipped * t_minus_l, "exercise_matrix_s_sign"),
            mistake(
                "inverse_translation",
                t_l * m * t_l,
                "exercise_matrix_s_inverse_translation",
            ),
            mistake("no_translation", m, "exercise_matrix_s_no_translation"),
        ],
        hints: vec![
            t.get("exercise_matrix_s_hint_1").to_owned(),
            t.fill("exercise_matrix_s_hint_2", &args()),
            t.get("exercise_matrix_s_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill("exercise_matrix_s_solution_1", &args()),
            t.fill("exercise_matrix_s_solution_2", &args()),
            t.fill("exercise_matrix_s_solution_3", &args()),
        ],
        scene_state: link(light, 0, None),
        solution_state: link(light, 3, None),
    })
}

/// The cube's centre that puts its corner v8 at `v8` (the cube unturned).
fn cube_centre_for(v8: [f64; 3]) -> [f64; 3] {
    let mut lesson = Shadow::default();
    lesson.load_state("cube=0,0,0&rot=0");
    let offset = lesson.cube_corners()[usize::from(V8)];
    let round = |v: f64| (v * 100.0).round() / 100.0;
    [
        round(v8[0] - f64::from(offset.x)),
        round(v8[1] - f64::from(offset.y)),
        round(v8[2] - f64::from(offset.z)),
    ]
}

/// Corner v8 of the cube in a link state, and its shadow when it has one.
fn v8_and_shadow(state: &str) -> (Vec3, Option<Vec3>) {
    let mut lesson = Shadow::default();
    lesson.load_state(state);
    let v8 = lesson.cube_corners()[usize::from(V8)];
    match shadow_of(lesson.light, v8) {
        Ok(VertexShadow::OnFloor(q)) if lesson.light.y > 0.0 => (v8, Some(q)),
        _ => (v8, None),
    }
}

/// Heights of the light and of v8 whose ratio y_l/(y_l − p_y) is short (2, 3, 4, 1.5, 5).
const HEIGHTS: [(f64, f64); 10] = [
    (4.0, 2.0),
    (4.0, 3.0),
    (3.0, 1.5),
    (3.0, 2.0),
    (6.0, 3.0),
    (6.0, 4.0),
    (6.0, 2.0),
    (2.0, 1.5),
    (5.0, 2.5),
    (5.0, 4.0),
];

/// Predict the shadow q of corner v8.
fn shadow_point(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let mut numbers = None;
    for _ in 0..64 {
        let (y_l, p_y) = draw.pick(&HEIGHTS);
        let light = [
            draw.stepped(-2.5, 2.5, 0.5),
            y_l,
            draw.stepped(-2.5, 2.5, 0.5),
        ];
        let v8 = [
            draw.stepped(-2.0, 2.0, 0.5),
            p_y,
            draw.stepped(-2.0, 2.0, 0.5),
        ];
        if v8[0] == light[0] && v8[2] == light[2] {
            continue;
        }
        let cube = cube_centre_for(v8);
        if let (_, Some(q)) = v8_and_shadow(&link(light, 0, Some(cube))) {
            if q.abs().max_element() <= 8.0 {
                numbers = Some((light, v8, cube, q));
                break;
            }
        }
    }
    let (light, v8, cube, q) = numbers.unwrap_or((
        [0.0, 4.0, 0.0],
        [1.0, 2.0, 1.0],
        [0.4, 1.4, 0.4],
        Vec3::new(2.0, 0.0, 2.0),
    ));
    let q = f64s(q);
    let l = vec3(light);
    let rel: Vec<f64> = v8.iter().zip(light).map(|(p, l)| p - l).collect();
    let y_l = light[1];
    let w = -rel[1] / y_l;
    let divided: Vec<f64> = rel.iter().map(|c| c / w).collect();
    let no_divide = shadow_homogeneous(l, vec3(v8))
        .map(|h| f64s(h.truncate()))
        .unwrap_or_default();
    let slide = vec![
        light[0] - rel[0] / (rel[1] * y_l),
        0.0,
        light[2] - rel[2] / (rel[1] * y_l),
    ];
    let not_back: Vec<f64> = q.iter().zip(light).map(|(q, l)| q - l).collect();
    let args = || {
        [
            ("light", show_vector(&light)),
            ("v8", show_vector(&v8)),
            ("rel", show_vector(&rel)),
            ("rel_y", show(rel[1])),
            ("y", show(y_l)),
            ("w", show(w)),
            ("divided", show_vector(&divided)),
            ("q", show_vector(&q)),
        ]
    };
    crate::exercise::keep_distinct(Problem {
        prompt: t.fill("exercise_shadow_point_prompt", &args()),
        given: vec![
            ("L".to_owned(), Given::Vector(light.to_vec())),
            ("v8".to_owned(), Given::Vector(v8.to_vec())),
        ],
        expected: Expected::Point {
            value: q.clone(),
            names: ["q_x", "q_y", "q_z"].map(str::to_owned).to_vec(),
            tolerance: 1e-3,
        },
        mistakes: vec![
            Mistake {
                id: "no_divide",
                answer: Answer::Point(no_divide),
                feedback: t.fill("exercise_shadow_point_no_divide", &args()),
            },
            Mistake {
                id: "slide_brackets",
                answer: Answer::Point(slide),
                feedback: t.get("exercise_shadow_point_slide_brackets").to_owned(),
            },
            Mistake {
                id: "no_move_back",
                answer: Answer::Point(not_back),
                feedback: t.fill("exercise_shadow_point_no_move_back", &args()),
            },
        ],
        hints: vec![
            t.get("exercise_shadow_point_hint_1").to_owned(),
            t.fill("exercise_shadow_point_hint_2", &args()),
            t.get("exercise_shadow_point_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill("exercise_shadow_point_solution_1", &args()),
            t.fill("exercise_shadow_point_solution_2", &args()),
            t.fill("exercise_shadow_point_solution_3", &args()),
            t.fill("exercise_shadow_point_solution_4", &args()),
        ],
        scene_state: link(light, 0, Some(cube)),
        solution_state: link(light, 3, Some(cube)),
    })
}

/// Where v8's shadow falls on the floor, (q_x, q_z), in a link state.
fn measure_v8_shadow(state: &str) -> Option<Vec<f64>> {
    let (_, q) = v8_and_shadow(state);
    q.map(|q| vec![f64::from(q.x), f64::from(q.z)])
}

const PLACE_TOLERANCE: f64 = 0.1;

/// Put the light so that v8's shadow falls on a marked spot of the floor.
fn place_light(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let start = LIGHT.default.to_array().map(f64::from);
    let mut numbers = None;
    for _ in 0..64 {
        let v8 = [
            draw.stepped(-1.5, 1.5, 0.5),
            draw.pick(&[1.5, 2.0, 2.5, 3.0]),
            draw.stepped(-1.5, 1.5, 0.5),
        ];
        let spot = [draw.stepped(-3.0, 3.0, 0.5), draw.stepped(-3.0, 3.0, 0.5)];
        let cube = cube_centre_for(v8);
        let Some(at_start) = measure_v8_shadow(&link(start, 3, Some(cube))) else {
            continue;
        };
        let far_enough = at_start
            .iter()
            .zip(&spot)
            .any(|(a, b)| (a - b).abs() > 4.0 * PLACE_TOLERANCE);
        if far_enough {
            numbers = Some((v8, spot, cube));
            break;
        }
    }
    let (v8, spot, cube) = numbers.unwrap_or(([1.0, 2.0, 1.0], [3.0, 3.0], [0.4, 1.4, 0.4]));
    // The light twice as high as v8, on the line from the spot through v8: L = 2·v8 − q.
    let solution = [2.0 * v8[0] - spot[0], 2.0 * v8[1], 2.0 * v8[2] - spot[1]];
    let args = || {
        [
            ("v8", show_vector(&v8)),
            ("spot", show_vector(&[spot[0], 0.0, spot[1]])),
            ("light", show_vector(&solution)),
            ("tolerance", show(PLACE_TOLERANCE)),
        ]
    };
    Problem {
        prompt: t.fill("exercise_place_light_prompt", &args()),
        given: vec![
            ("v8".to_owned(), Given::Vector(v8.to_vec())),
            ("(q_x, q_z)".to_owned(), Given::Vector(spot.to_vec())),
        ],
        expected: Expected::Place {
            measure: measure_v8_shadow,
            target: spot.to_vec(),
            names: ["q_x", "q_z"].map(str::to_owned).to_vec(),
            tolerance: PLACE_TOLERANCE,
            marks: vec![[spot[0], 0.0, spot[1]]],
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_place_light_hint_1").to_owned(),
            t.get("exercise_place_light_hint_2").to_owned(),
            t.fill("exercise_place_light_hint_3", &args()),
        ],
        solution: vec![
            t.get("exercise_place_light_solution_1").to_owned(),
            t.fill("exercise_place_light_solution_2", &args()),
            t.get("exercise_place_light_solution_3").to_owned(),
        ],
        scene_state: link(start, 3, Some(cube)),
        solution_state: link(solution, 3, Some(cube)),
    }
}

/// The chain's factors, left to right as written.
const CHAIN_FACTORS: [&str; 3] = ["T(L)", "M", "T(−L)"];

/// Order the factors of S.
fn order_s(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let light = draw_light(&mut draw);
    let shown = draw
        .shuffle(CHAIN_FACTORS.len())
        .into_iter()
        .map(|i| CHAIN_FACTORS[i].to_owned())
        .collect();
    let names = |order: [&str; 3]| Answer::Order(order.map(str::to_owned).to_vec());
    let args = || [("light", show_vector(&light))];
    Problem {
        prompt: t.fill("exercise_order_s_prompt", &args()),
        given: vec![("L".to_owned(), Given::Vector(light.to_vec()))],
        expected: Expected::Order {
            factors: CHAIN_FACTORS.map(str::to_owned).to_vec(),
            shown,
        },
        mistakes: vec![
            Mistake {
                id: "order",
                answer: names(["T(−L)", "M", "T(L)"]),
                feedback: t.get("exercise_order_s_order").to_owned(),
            },
            Mistake {
                id: "project_first",
                answer: names(["T(L)", "T(−L)", "M"]),
                feedback: t.get("exercise_order_s_project_first").to_owned(),
            },
        ],
        hints: vec![
            t.get("exercise_order_s_hint_1").to_owned(),
            t.get("exercise_order_s_hint_2").to_owned(),
        ],
        solution: vec![
            t.get("exercise_order_s_solution_1").to_owned(),
            t.get("exercise_order_s_solution_2").to_owned(),
            t.get("exercise_order_s_solution_3").to_owned(),
        ],
        scene_state: link(light, 0, None),
        solution_state: link(light, 3, None),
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

    fn given_vector(problem: &Problem, i: usize) -> Vec<f64> {
        let Some((_, Given::Vector(v))) = problem.given.get(i) else {
            panic!("no vector given at {i}");
        };
        v.clone()
    }

    #[test]
    fn every_exercise_passes_the_audit() {
        for spec in SPECS {
            crate::exercise::audit(spec, &mut super::super::Shadow::default(), 1..=1000);
        }
    }

    #[test]
    fn the_lesson_lists_its_exercises() {
        assert_eq!(Shadow::default().exercises().len(), SPECS.len());
    }

    #[test]
    fn s_has_the_closed_symbolic_form() {
        for seed in [1, 2, 3, 77] {
            let problem = matrix_s(seed, text(Language::En));
            let l = given_vector(&problem, 0);
            let (x, y, z) = (l[0], l[1], l[2]);
            let want = [
                [1.0, -x / y, 0.0, 0.0],
                [0.0, 0.0, 0.0, 0.0],
                [0.0, -z / y, 1.0, 0.0],
                [0.0, -1.0 / y, 0.0, 1.0],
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
    fn the_shadow_is_on_the_line_from_the_light_through_v8() {
        for seed in [1, 5, 40, 900] {
            let problem = shadow_point(seed, text(Language::Pt));
            let (l, p) = (given_vector(&problem, 0), given_vector(&problem, 1));
            let Expected::Point { value, .. } = &problem.expected else {
                panic!("not a point");
            };
            // q = L + (p − L)·y_l/(y_l − p_y).
            let r = l[1] / (l[1] - p[1]);
            let want = [l[0] + r * (p[0] - l[0]), 0.0, l[2] + r * (p[2] - l[2])];
            for (a, b) in value.iter().zip(want) {
                assert!((a - b).abs() < 1e-4, "seed {seed}: {value:?} vs {want:?}");
            }
        }
    }

    #[test]
    fn the_light_of_the_solution_casts_v8_on_the_spot() {
        assert_eq!(measure_v8_shadow("light=1,0,1"), None);
        assert_eq!(measure_v8_shadow("light=1,-3,1"), None);
        // v8 at (1, 2, 1) (centre 0.4, 1.4, 0.4); the light at (0, 4, 0): q = 2·v8 − L.
        let q = measure_v8_shadow("light=0,4,0&cube=0.4,1.4,0.4&rot=0").unwrap();
        assert!(
            (q[0] - 2.0).abs() < 1e-4 && (q[1] - 2.0).abs() < 1e-4,
            "{q:?}"
        );
        for seed in [1, 2, 3] {
            let problem = place_light(seed, text(Language::En));
            let Expected::Place { target, .. } = &problem.expected else {
                panic!("not a place exercise");
            };
            let got = measure_v8_shadow(&problem.solution_state).unwrap();
            for (a, b) in got.iter().zip(target) {
                assert!((a - b).abs() < 1e-3, "seed {seed}: {got:?} vs {target:?}");
            }
        }
    }

    #[test]
    fn the_chain_is_written_t_l_m_t_minus_l() {
        let problem = order_s(4, text(Language::En));
        assert_eq!(
            problem.reference(),
            Answer::Order(vec!["T(L)".into(), "M".into(), "T(−L)".into()])
        );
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
