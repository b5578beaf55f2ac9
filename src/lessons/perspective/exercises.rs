//! The lesson's exercises: enter M(d), predict the image (M·p) ÷ w, place p so its image
//! lands on a spot, and say what the projection does to a point. Numbers come from the
//! seed, the answers from `math.rs`.

use glam::{DVec3, Vec3};

use super::math::{project, simple_perspective, Side};
use super::Perspective;
use crate::exercise::numbers::{bracketed, rows4, show, show_vector, transposed};
use crate::exercise::seeded::Seeded;
use crate::exercise::{Answer, Expected, Given, Kind, Problem, Spec, Texts};
use crate::lesson::State;

pub(super) const SPECS: &[Spec] = &[
    Spec::new("matrix_m", Kind::Matrix, matrix_m),
    Spec::new("image_point", Kind::Point, image_point),
    Spec::new("place_image", Kind::Place, place_image),
    Spec::new("which_case", Kind::Choose, which_case).about_a_warning(),
];

/// The names of an image's components.
fn image_names() -> Vec<String> {
    ["x_p", "y_p", "z_p"].map(str::to_owned).to_vec()
}

/// The lesson's link with d, p and the chain's step (the cube hidden, so p is followed).
fn link(d: f64, p: [f64; 3], step: usize) -> String {
    let mut lesson = Perspective {
        d: d as f32,
        p: DVec3::from(p).as_vec3(),
        step,
        show_cube: false,
        ..Perspective::default()
    };
    lesson.settle();
    lesson.state_query()
}

fn f64s(v: Vec3) -> Vec<f64> {
    v.as_dvec3().to_array().to_vec()
}

/// Enter M(d).
fn matrix_m(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let (d, m) = seeded
        .attempt(|seeded| {
            // d < 0: the eye looks down −z, so the scene's point (z = −4) is in front of it.
            let d = seeded.pick(&[-0.5, -2.0, -2.5, -4.0, -5.0, -8.0]);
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
    t.set_all([("d", show(d)), ("inv", show(inv))]);
    Problem {
        mistakes: vec![
            t.mistake("transposed", Answer::Matrix(transposed(&rows))),
            t.mistake("sign", with_row_four(-inv)),
            t.concept("d_not_reciprocal", with_row_four(d)),
        ],
        scene_state: link(d, [1.0, 0.5, -4.0], 0),
        solution_state: link(d, [1.0, 0.5, -4.0], 1),
        ..t.problem(
            vec![Given::number("d", d)],
            Expected::Matrix {
                rows: rows.clone(),
                tolerance: 1e-3,
                up_to_scale: true,
            },
        )
    }
}

/// The numbers of an image exercise: d, p, w = z/d and the image, drawn so that the image
/// has short coordinates and p is in front of the centre.
struct ImageNumbers {
    d: f64,
    p: [f64; 3],
    w: f64,
    image: Vec<f64>,
}

fn image_numbers(seeded: &mut Seeded) -> ImageNumbers {
    seeded
        .attempt(|seeded| {
            let d = seeded.pick(&[-0.5, -1.5, -2.0, -3.0, -4.0]);
            let w = seeded.pick(&[0.5, 2.0, 2.5, 4.0]);
            let (xp, yp) = (
                seeded.away_from_zero(-3.0, 3.0, 0.5, 0.5),
                seeded.stepped(-2.0, 2.0, 0.5),
            );
            let p = [xp * w, yp * w, d * w];
            if p.iter().any(|c| c.abs() > 10.0) {
                return None;
            }
            let projection = project(DVec3::from(p).as_vec3(), d as f32).ok()?;
            match (projection.side, projection.projected) {
                (Side::InFront, Some(image)) => Some(ImageNumbers {
                    d,
                    p,
                    w: f64::from(projection.q.w),
                    image: f64s(image),
                }),
                _ => None,
            }
        })
        .unwrap_or(ImageNumbers {
            d: -2.0,
            p: [1.0, 0.5, -4.0],
            w: 2.0,
            image: vec![0.5, 0.25, -2.0],
        })
}

/// Predict p' = (M·p) ÷ w.
fn image_point(seed: u32, t: &mut Texts) -> Problem {
    let ImageNumbers { d, p, w, image } = image_numbers(&mut Seeded::new(seed));
    let [x, y, z] = p;
    t.set_all([
        ("d", show(d)),
        ("p", show_vector(&p)),
        ("x", show(x)),
        ("y", show(y)),
        ("z", show(z)),
        ("z_over_d", format!("{}/{}", bracketed(z), bracketed(d))),
        ("w", show(w)),
        ("image", show_vector(&image)),
    ]);
    Problem {
        mistakes: vec![
            t.concept("no_divide", Answer::Point(p.to_vec())),
            t.mistake(
                "slide_brackets",
                Answer::Point(vec![x / (z * d), y / (z * d), d]),
            ),
            t.mistake("w_is_z", Answer::Point(vec![x / z, y / z, 1.0])),
        ],
        scene_state: link(d, p, 0),
        solution_state: link(d, p, 2),
        ..t.problem(
            vec![Given::number("d", d), Given::vector("p", &p)],
            Expected::Point {
                value: image.clone(),
                names: image_names(),
                tolerance: 1e-3,
            },
        )
    }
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
fn place_image(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let numbers = seeded.attempt(|seeded| {
        let d = seeded.pick(&[-1.0, -1.5, -2.0, -3.0, -4.0]);
        let spot = [
            seeded.stepped(-2.0, 2.0, 0.5),
            seeded.stepped(-1.5, 1.5, 0.5),
            d,
        ];
        let start = [
            seeded.stepped(-3.0, 3.0, 0.5),
            seeded.stepped(-2.0, 2.0, 0.5),
            seeded.stepped(-8.0, -3.0, 0.5),
        ];
        let scene = link(d, start, 2);
        let at_start = measure_image(&scene)?;
        let far_enough = at_start
            .iter()
            .zip(&spot)
            .any(|(a, b)| (a - b).abs() > 4.0 * PLACE_TOLERANCE);
        far_enough.then_some((d, spot, scene))
    });
    let (d, spot, scene_state) =
        numbers.unwrap_or_else(|| (-2.0, [1.0, 1.0, -2.0], link(-2.0, [1.0, 0.5, -4.0], 2)));
    let solution = spot.map(|c| 2.0 * c);
    t.set_all([
        ("d", show(d)),
        ("spot", show_vector(&spot)),
        ("p", show_vector(&solution)),
        ("tolerance", show(PLACE_TOLERANCE)),
    ]);
    Problem {
        scene_state,
        solution_state: link(d, solution, 2),
        ..t.problem(
            vec![
                Given::number("d", d),
                Given::vector("(x_p, y_p, z_p)", &spot),
            ],
            Expected::Place {
                measure: measure_image,
                target: spot.to_vec(),
                names: image_names(),
                tolerance: PLACE_TOLERANCE,
                marks: vec![[spot[0], spot[1], spot[2]]],
            },
        )
    }
}

/// The four things (M·p) ÷ w can do to a point, in the order the options are offered.
const CASES: [&str; 4] = ["in_front", "at_infinity", "behind", "no_matrix"];

/// What happens to p: which option the lesson's math picks.
fn case_of(d: f64, p: [f64; 3]) -> usize {
    match project(DVec3::from(p).as_vec3(), d as f32) {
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
fn which_case(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let wanted = seeded.int(0, 3);
    let d: f64 = match wanted {
        3 => 0.0,
        // d < 0, as in the lecture: the plane in front of an eye that looks down −z.
        _ => seeded.pick(&[-1.0, -2.0, -3.0, -4.0]),
    };
    let z_side = match wanted {
        0 => d.signum(),
        1 => 0.0,
        2 => -d.signum(),
        _ => seeded.pick(&[-1.0, 1.0]),
    };
    let p = [
        seeded.away_from_zero(-3.0, 3.0, 0.5, 0.5),
        seeded.stepped(-2.0, 2.0, 0.5),
        z_side * seeded.stepped(1.0, 8.0, 1.0),
    ];
    let correct = case_of(d, p);
    let w = if d == 0.0 { 0.0 } else { p[2] / d };
    t.set_all([("d", show(d)), ("p", show_vector(&p)), ("w", show(w))]);
    let fact = t.part(&format!("fact_{}", CASES[correct]));
    let options = CASES
        .iter()
        .map(|case| t.part(&format!("option_{case}")))
        .collect();
    let explanations = CASES
        .iter()
        .map(|case| format!("{} {fact}", t.part(&format!("explain_{case}"))))
        .collect();
    Problem {
        solution: vec![
            if correct == 3 {
                t.part("solution_no_matrix")
            } else {
                t.part("solution_w")
            },
            fact,
        ],
        scene_state: link(d, p, 0),
        solution_state: link(d, p, 2),
        ..t.problem(
            vec![Given::number("d", d), Given::vector("p", &p)],
            Expected::Choose {
                options,
                correct,
                explanations,
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::testing;
    use crate::i18n::Language;

    /// The problem exercise `id` makes from `seed`, as the app shows it.
    fn problem(id: &str, seed: u32, lang: Language) -> Problem {
        testing::problem(&Perspective::default(), id, seed, lang)
    }

    #[test]
    fn matrix_m_is_the_identity_with_one_over_d_in_row_four() {
        for seed in [1, 2, 3, 50] {
            let problem = problem("matrix_m", seed, Language::En);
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
                testing::assert_near(row, &want, 1e-6, seed);
            }
            assert!(problem.mistakes.iter().any(|m| m.id == "transposed"));
        }
    }

    #[test]
    fn the_image_is_d_times_x_over_z() {
        for seed in [1, 7, 99, 500] {
            let problem = problem("image_point", seed, Language::Pt);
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
            testing::assert_near(&value, &want, 1e-5, seed);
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
            let problem = problem("place_image", seed, Language::En);
            // The solution's p is on the projector through the spot: p = 2·(x_p, y_p, d).
            testing::assert_solution_on_target(&problem, 1e-4, seed);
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
            let problem = problem("which_case", seed, Language::En);
            let Expected::Choose { correct, .. } = problem.expected else {
                panic!("not a choice");
            };
            seen[correct] = true;
        }
        assert_eq!(seen, [true; 4], "every case comes up");
    }

    #[test]
    fn which_case_looks_down_minus_z_as_the_lecture_does() {
        // With d > 0 the options contradict the lesson's own notice (the eye looks down −z,
        // the plane is in front of it): the exercise draws d ≤ 0 only.
        for seed in 1..=1000 {
            let problem = problem("which_case", seed, Language::En);
            let d = problem.given_number("d").unwrap_or(f64::NAN);
            assert!(d <= 0.0, "seed {seed}: d = {d}");
        }
    }
}
