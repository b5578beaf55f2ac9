//! The lesson's exercises: enter S = T(L)·M·T(−L), predict the shadow q of corner v8, put
//! the light so that v8's shadow falls on a marked spot, and order the chain. Numbers come
//! from the seed, the answers from `math.rs`.

use glam::{DVec3, Mat4, Vec3};

use super::math::{
    factors, projection_from_light, shadow_homogeneous, shadow_matrix, VertexShadow,
};
use super::state::LIGHT;
use super::Shadow;
use crate::exercise::numbers::{rows4, show, show_rows, show_vector, transposed};
use crate::exercise::seeded::Seeded;
use crate::exercise::{Answer, Expected, Given, Kind, Problem, Spec, Texts};
use crate::lesson::State;

pub(super) const SPECS: &[Spec] = &[
    Spec::new("matrix_s", Kind::Matrix, matrix_s),
    Spec::new("shadow_point", Kind::Point, shadow_point),
    Spec::new("place_light", Kind::Place, place_light),
    Spec::new("order_s", Kind::Order, order_s),
];

/// The followed corner: v8 (index 7), the one at +x, +y, +z of the cube.
const V8: u8 = 7;

/// The lesson's link: the light, the chain's step, and (for the corner exercises) the
/// cube's centre, unturned, with v8 followed.
fn link(light: [f64; 3], step: usize, cube: Option<[f64; 3]>) -> String {
    let mut lesson = Shadow {
        light: vec3(light).extend(1.0),
        step,
        ..Shadow::default()
    };
    if let Some(centre) = cube {
        lesson.cube_center = vec3(centre);
        lesson.cube_turn_deg = 0.0;
        lesson.tracked = V8;
    }
    lesson.settle();
    lesson.state_query()
}

fn vec3(v: [f64; 3]) -> Vec3 {
    DVec3::from(v).as_vec3()
}

fn f64s(v: Vec3) -> Vec<f64> {
    v.as_dvec3().to_array().to_vec()
}

/// A light above the floor with short coordinates and a defined shadow matrix.
fn draw_light(seeded: &mut Seeded) -> [f64; 3] {
    seeded
        .attempt(|seeded| {
            let light = [
                seeded.stepped(-3.0, 3.0, 0.5),
                seeded.pick(&[2.0, 2.5, 4.0, 5.0]),
                seeded.stepped(-3.0, 3.0, 0.5),
            ];
            shadow_matrix(vec3(light)).is_ok().then_some(light)
        })
        .unwrap_or([1.5, 5.0, 1.0])
}

/// Enter S = T(L)·M·T(−L).
fn matrix_s(seed: u32, t: &mut Texts) -> Problem {
    let light = draw_light(&mut Seeded::new(seed));
    let l = vec3(light);
    let [t_l, m, t_minus_l] = factors(l).unwrap_or([Mat4::IDENTITY; 3]);
    let s = t_l * m * t_minus_l;
    let rows = rows4(&s);
    let flipped = projection_from_light(-l.y).unwrap_or(Mat4::IDENTITY);
    t.set_all([
        ("light", show_vector(&light)),
        ("y", show(light[1])),
        ("inv", show(-1.0 / light[1])),
        ("m_t", show_rows(&rows4(&(m * t_minus_l)))),
        ("s", show_rows(&rows)),
    ]);
    let mistake = |id, product: Mat4| t.mistake(id, Answer::Matrix(rows4(&product)));
    Problem {
        mistakes: vec![
            t.mistake("transposed", Answer::Matrix(transposed(&rows))),
            t.concept("order", Answer::Matrix(rows4(&(t_minus_l * m * t_l)))),
            mistake("sign", t_l * flipped * t_minus_l),
            mistake("inverse_translation", t_l * m * t_l),
            mistake("no_translation", m),
        ],
        scene_state: link(light, 0, None),
        solution_state: link(light, 3, None),
        ..t.problem(
            vec![Given::vector("L", &light)],
            Expected::Matrix {
                rows: rows.clone(),
                tolerance: 1e-3,
                up_to_scale: true,
            },
        )
    }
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
    // The exercises are about the floor and a point light: a moved plane measures nothing.
    let setup = lesson.setup();
    match setup.shadow_of(v8) {
        Ok(VertexShadow::OnFloor(q)) if setup.is_lecture_case() && setup.lights_front() => {
            (v8, Some(q))
        }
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
fn shadow_point(seed: u32, t: &mut Texts) -> Problem {
    let numbers = Seeded::new(seed).attempt(|seeded| {
        let (y_l, p_y) = seeded.pick(&HEIGHTS);
        let light = [
            seeded.stepped(-2.5, 2.5, 0.5),
            y_l,
            seeded.stepped(-2.5, 2.5, 0.5),
        ];
        let v8 = [
            seeded.stepped(-2.0, 2.0, 0.5),
            p_y,
            seeded.stepped(-2.0, 2.0, 0.5),
        ];
        if v8[0] == light[0] && v8[2] == light[2] {
            return None;
        }
        let cube = cube_centre_for(v8);
        let (_, q) = v8_and_shadow(&link(light, 0, Some(cube)));
        // A shadow at the origin is its own S·p before the division (w·0 = 0): forgetting
        // ÷ w would give the right answer.
        q.filter(|q| q.abs().max_element() <= 8.0 && q.x.abs() + q.z.abs() > 0.25)
            .map(|q| (light, v8, cube, q))
    });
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
    t.set_all([
        ("light", show_vector(&light)),
        ("v8", show_vector(&v8)),
        ("rel", show_vector(&rel)),
        ("rel_y", show(rel[1])),
        ("y", show(y_l)),
        ("w", show(w)),
        ("divided", show_vector(&divided)),
        ("q", show_vector(&q)),
    ]);
    Problem {
        mistakes: vec![
            t.concept("no_divide", Answer::Point(no_divide)),
            t.mistake("slide_brackets", Answer::Point(slide)),
            t.mistake("no_move_back", Answer::Point(not_back)),
        ],
        scene_state: link(light, 0, Some(cube)),
        solution_state: link(light, 3, Some(cube)),
        ..t.problem(
            vec![Given::vector("L", &light), Given::vector("v8", &v8)],
            Expected::point(q.clone(), &["q_x", "q_y", "q_z"], 1e-3),
        )
    }
}

/// Where v8's shadow falls on the floor, (q_x, q_z), in a link state.
fn measure_v8_shadow(state: &str) -> Option<Vec<f64>> {
    let (_, q) = v8_and_shadow(state);
    q.map(|q| vec![f64::from(q.x), f64::from(q.z)])
}

const PLACE_TOLERANCE: f64 = 0.1;

/// Put the light so that v8's shadow falls on a marked spot of the floor.
fn place_light(seed: u32, t: &mut Texts) -> Problem {
    let start = LIGHT.default.truncate().as_dvec3().to_array();
    let numbers = Seeded::new(seed).attempt(|seeded| {
        let v8 = [
            seeded.stepped(-1.5, 1.5, 0.5),
            seeded.pick(&[1.5, 2.0, 2.5, 3.0]),
            seeded.stepped(-1.5, 1.5, 0.5),
        ];
        let spot = [
            seeded.stepped(-3.0, 3.0, 0.5),
            seeded.stepped(-3.0, 3.0, 0.5),
        ];
        let cube = cube_centre_for(v8);
        let at_start = measure_v8_shadow(&link(start, 3, Some(cube)))?;
        let far_enough = at_start
            .iter()
            .zip(&spot)
            .any(|(a, b)| (a - b).abs() > 4.0 * PLACE_TOLERANCE);
        far_enough.then_some((v8, spot, cube))
    });
    let (v8, spot, cube) = numbers.unwrap_or(([1.0, 2.0, 1.0], [3.0, 3.0], [0.4, 1.4, 0.4]));
    // The light twice as high as v8, on the line from the spot through v8: L = 2·v8 − q.
    let solution = [2.0 * v8[0] - spot[0], 2.0 * v8[1], 2.0 * v8[2] - spot[1]];
    t.set_all([
        ("v8", show_vector(&v8)),
        ("spot", show_vector(&[spot[0], 0.0, spot[1]])),
        ("light", show_vector(&solution)),
        ("tolerance", show(PLACE_TOLERANCE)),
    ]);
    Problem {
        scene_state: link(start, 3, Some(cube)),
        solution_state: link(solution, 3, Some(cube)),
        ..t.problem(
            vec![Given::vector("v8", &v8), Given::vector("(q_x, q_z)", &spot)],
            Expected::Place {
                measure: measure_v8_shadow,
                target: spot.to_vec(),
                names: ["q_x", "q_z"].map(str::to_owned).to_vec(),
                tolerance: PLACE_TOLERANCE,
                marks: vec![[spot[0], 0.0, spot[1]]],
            },
        )
    }
}

/// The chain's factors, left to right as written.
const CHAIN_FACTORS: [&str; 3] = ["T(L)", "M", "T(−L)"];

/// Order the factors of S.
fn order_s(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let light = draw_light(&mut seeded);
    let expected = Expected::order(CHAIN_FACTORS.map(str::to_owned).to_vec(), &mut seeded);
    let names = |order: [&str; 3]| Answer::Order(order.map(str::to_owned).to_vec());
    t.set_all([("light", show_vector(&light))]);
    Problem {
        mistakes: vec![
            t.concept("order", names(["T(−L)", "M", "T(L)"])),
            t.mistake("project_first", names(["T(L)", "T(−L)", "M"])),
        ],
        scene_state: link(light, 0, None),
        solution_state: link(light, 3, None),
        ..t.problem(vec![Given::vector("L", &light)], expected)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::testing;
    use crate::i18n::Language;

    /// The problem exercise `id` makes from `seed`, as the app shows it.
    fn problem(id: &str, seed: u32, lang: Language) -> Problem {
        testing::problem(&Shadow::default(), id, seed, lang)
    }

    fn given_vector(problem: &Problem, i: usize) -> Vec<f64> {
        let Some((_, Given::Vector(v))) = problem.given.get(i) else {
            panic!("no vector given at {i}");
        };
        v.clone()
    }

    #[test]
    fn s_has_the_closed_symbolic_form() {
        for seed in [1, 2, 3, 77] {
            let problem = problem("matrix_s", seed, Language::En);
            let l = given_vector(&problem, 0);
            let (x, y, z) = (l[0], l[1], l[2]);
            let want = [
                [1.0, -x / y, 0.0, 0.0],
                [0.0, 0.0, 0.0, 0.0],
                [0.0, -z / y, 1.0, 0.0],
                [0.0, -1.0 / y, 0.0, 1.0],
            ];
            testing::assert_rows_near(&testing::reference_rows(&problem), want, 1e-5, seed);
        }
    }

    #[test]
    fn the_shadow_is_on_the_line_from_the_light_through_v8() {
        for seed in [1, 5, 40, 900] {
            let problem = problem("shadow_point", seed, Language::Pt);
            let (l, p) = (given_vector(&problem, 0), given_vector(&problem, 1));
            let Expected::Point { value, .. } = &problem.expected else {
                panic!("not a point");
            };
            // q = L + (p − L)·y_l/(y_l − p_y).
            let r = l[1] / (l[1] - p[1]);
            let want = [l[0] + r * (p[0] - l[0]), 0.0, l[2] + r * (p[2] - l[2])];
            testing::assert_near(value, &want, 1e-4, seed);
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
            let problem = problem("place_light", seed, Language::En);
            testing::assert_solution_on_target(&problem, 1e-3, seed);
        }
    }

    #[test]
    fn the_chain_is_written_t_l_m_t_minus_l() {
        let problem = problem("order_s", 4, Language::En);
        assert_eq!(
            problem.reference(),
            Answer::Order(vec!["T(L)".into(), "M".into(), "T(−L)".into()])
        );
    }
}
