//! The lesson's exercises (see [`crate::exercise`]): the shear H(θ, φ), a point's oblique
//! image M_orth·H·p, the cavalier or cabinet picture placed with θ and φ, what H_x(θ) does
//! (against the slide's "scale"), and the order of P = M_orth·S·T·H.

use glam::{Mat4, Vec3};

use super::math::{cot_deg, projector_direction, shear, shear_x};
use super::state::VIEW_VOLUME;
use super::Oblique;
use crate::exercise::draw::{show, show_vector, Draw};
use crate::exercise::{rows4, transposed, Answer, Expected, Given, Kind, Mistake, Problem, Spec};
use crate::i18n::Text;
use crate::lesson::State;
use crate::lessons::ortho::math::{m_orth, to_centre, to_cube};

pub(super) const SPECS: &[Spec] = &[
    Spec {
        id: "oblique_shear",
        kind: Kind::Matrix,
        title: "exercise_oblique_shear_title",
        make: shear_matrix,
    },
    Spec {
        id: "oblique_image",
        kind: Kind::Point,
        title: "exercise_oblique_image_title",
        make: image,
    },
    Spec {
        id: "oblique_picture",
        kind: Kind::Place,
        title: "exercise_oblique_picture_title",
        make: picture,
    },
    Spec {
        id: "oblique_shear_x",
        kind: Kind::Choose,
        title: "exercise_oblique_shear_x_title",
        make: shear_x_choice,
    },
    Spec {
        id: "oblique_chain",
        kind: Kind::Order,
        title: "exercise_oblique_chain_title",
        make: chain,
    },
];

/// Cells and components typed by hand (the angles' cotangents are short to 4 decimals).
const TOLERANCE: f64 = 0.005;
/// How close the placed projector direction must come.
const PLACE_TOLERANCE: f64 = 0.01;
/// Angles (degrees, on the slider's 0.01° grid) whose cotangents are short: 2, 1, ½, 0, −½,
/// −1, −2.
const ANGLES: [f64; 7] = [26.57, 45.0, 63.43, 90.0, 116.57, 135.0, 153.43];

/// cot of an angle in degrees by the lesson's own function (0 where it is undefined, which
/// the drawn angles never are).
fn cot(angle_deg: f64) -> f64 {
    cot_deg(angle_deg as f32).map_or(0.0, f64::from)
}

/// θ and φ from the seed, not both 90° (H would be the identity); redrawn while the
/// lesson's shear is undefined.
fn draw_angles(draw: &mut Draw) -> (f64, f64) {
    for _ in 0..64 {
        let (theta, phi) = (draw.pick(&ANGLES), draw.pick(&ANGLES));
        if (theta, phi) != (90.0, 90.0) && shear(theta as f32, phi as f32).is_ok() {
            return (theta, phi);
        }
    }
    (45.0, 63.43)
}

fn angles_link(theta: f64, phi: f64, step: usize, morph: f64) -> String {
    format!("theta={theta}&phi={phi}&step={step}&m={morph}")
}

fn angle_args(theta: f64, phi: f64) -> Vec<(&'static str, String)> {
    vec![
        ("theta", show(theta)),
        ("phi", show(phi)),
        ("ct", show(cot(theta))),
        ("cp", show(cot(phi))),
        ("mct", show(-cot(theta))),
        ("mcp", show(-cot(phi))),
    ]
}

fn angles_given(theta: f64, phi: f64) -> Vec<(String, Given)> {
    vec![
        ("θ (°)".to_owned(), Given::Number(theta)),
        ("φ (°)".to_owned(), Given::Number(phi)),
    ]
}

fn rows_of_shear(theta: f64, phi: f64) -> Option<Vec<Vec<f64>>> {
    shear(theta as f32, phi as f32).ok().map(|h| rows4(&h))
}

/// Enter H(θ, φ).
fn shear_matrix(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let (theta, phi) = draw_angles(&mut draw);
    let rows = rows_of_shear(theta, phi).unwrap_or_else(|| rows4(&Mat4::IDENTITY));
    let args = angle_args(theta, phi);
    let problem = Problem {
        prompt: t.fill("exercise_oblique_shear_prompt", &args),
        given: angles_given(theta, phi),
        expected: Expected::Matrix {
            rows: rows.clone(),
            tolerance: TOLERANCE,
            up_to_scale: false,
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_oblique_shear_hint_1").to_owned(),
            t.get("exercise_oblique_shear_hint_2").to_owned(),
            t.get("exercise_oblique_shear_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill("exercise_oblique_shear_solution_1", &args),
            t.fill("exercise_oblique_shear_solution_2", &args),
        ],
        scene_state: angles_link(theta, phi, 0, 0.0),
        solution_state: angles_link(theta, phi, 1, 1.0),
    };
    let mut sign = rows.clone();
    sign[0][2] = -sign[0][2];
    sign[1][2] = -sign[1][2];
    let mut candidates = vec![
        Mistake::new(
            "sign",
            Answer::Matrix(sign),
            t.get("exercise_oblique_shear_sign").to_owned(),
        ),
        Mistake::new(
            "transposed",
            Answer::Matrix(transposed(&rows)),
            t.get("exercise_oblique_shear_transposed").to_owned(),
        ),
    ];
    if let Some(swapped) = rows_of_shear(phi, theta) {
        candidates.push(Mistake::new(
            "swapped",
            Answer::Matrix(swapped),
            t.get("exercise_oblique_shear_swapped").to_owned(),
        ));
    }
    // The angle's number taken as radians: cot of θ rad.
    if let Some(radians) = rows_of_shear(theta.to_degrees(), phi.to_degrees()) {
        candidates.push(Mistake::new(
            "degrees_as_radians",
            Answer::Matrix(radians),
            t.fill("exercise_oblique_shear_degrees_as_radians", &args),
        ));
    }
    crate::exercise::keep_distinct(Problem {
        mistakes: candidates,
        ..problem
    })
}

/// The oblique image M_orth·H(θ, φ)·p, by the lesson's matrices.
fn oblique_image(theta: f64, phi: f64, p: Vec3) -> Option<Vec<f64>> {
    let h = shear(theta as f32, phi as f32).ok()?;
    let q = (m_orth() * h).transform_point3(p);
    Some(vec![f64::from(q.x), f64::from(q.y), f64::from(q.z)])
}

/// Predict the oblique image of a point.
fn image(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let (theta, phi) = draw_angles(&mut draw);
    let x = draw.stepped(-2.0, 2.0, 0.5);
    let y = draw.stepped(-2.0, 2.0, 0.5);
    let z = draw.away_from_zero(-3.0, 1.0, 0.5, 0.5);
    let p = Vec3::new(x as f32, y as f32, z as f32);
    let value = oblique_image(theta, phi, p).unwrap_or_else(|| vec![x, y, 0.0]);
    let mut args = angle_args(theta, phi);
    args.extend([
        ("p", show_vector(&[x, y, z])),
        ("x", show(x)),
        ("y", show(y)),
        ("z", show(z)),
        ("image", show_vector(&value)),
        ("xh", show(value[0])),
        ("yh", show(value[1])),
    ]);
    let mut given = angles_given(theta, phi);
    given.push(("p".to_owned(), Given::Vector(vec![x, y, z])));
    let problem = Problem {
        prompt: t.fill("exercise_oblique_image_prompt", &args),
        given,
        expected: Expected::Point {
            value: value.clone(),
            names: vec!["x′".into(), "y′".into(), "z′".into()],
            tolerance: TOLERANCE,
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_oblique_image_hint_1").to_owned(),
            t.get("exercise_oblique_image_hint_2").to_owned(),
            t.fill("exercise_oblique_image_hint_3", &args),
        ],
        solution: vec![
            t.fill("exercise_oblique_image_solution_1", &args),
            t.fill("exercise_oblique_image_solution_2", &args),
        ],
        scene_state: angles_link(theta, phi, 0, 0.0),
        solution_state: angles_link(theta, phi, 4, 0.0),
    };
    let mut candidates = vec![
        Mistake::new(
            "sign",
            Answer::Point(vec![x + z * cot(theta), y + z * cot(phi), 0.0]),
            t.get("exercise_oblique_image_sign").to_owned(),
        ),
        Mistake::new(
            "kept_z",
            Answer::Point(vec![value[0], value[1], z]),
            t.get("exercise_oblique_image_kept_z").to_owned(),
        ),
        Mistake::new(
            "orthographic",
            Answer::Point(vec![x, y, 0.0]),
            t.get("exercise_oblique_image_orthographic").to_owned(),
        ),
    ];
    if let Some(swapped) = oblique_image(phi, theta, p) {
        candidates.push(Mistake::new(
            "swapped",
            Answer::Point(swapped),
            t.get("exercise_oblique_image_swapped").to_owned(),
        ));
    }
    crate::exercise::keep_distinct(Problem {
        mistakes: candidates,
        ..problem
    })
}

/// The projector direction's (d_x, d_y) = (cot θ, cot φ) in a state: how a unit edge along
/// −z is drawn (undefined where the lesson's cotangent is).
fn drawn_edge(state: &str) -> Option<Vec<f64>> {
    let mut lesson = Oblique::default();
    lesson.load_state(state);
    let d = projector_direction(lesson.theta_deg, lesson.phi_deg).ok()?;
    Some(vec![f64::from(d.x), f64::from(d.y)])
}

/// A state as the lesson writes it back (so that a slip is recognised in the live state).
fn canonical(state: &str) -> String {
    let mut lesson = Oblique::default();
    lesson.load_state(state);
    lesson.state_query()
}

/// The angle (degrees, on the slider's grid) whose cotangent is `c`: 90° − arctan c.
fn angle_of_cot(c: f64) -> f64 {
    ((90.0 - c.atan().to_degrees()) * 100.0).round() / 100.0
}

/// Set θ and φ for a cavalier or cabinet picture at a drawn angle.
fn picture(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let length = draw.pick(&[0.5, 1.0]);
    let alpha: f64 = draw.pick(&[30.0, 45.0, 60.0, 120.0, 135.0, 150.0]);
    let (ct, cp) = (
        length * alpha.to_radians().cos(),
        length * alpha.to_radians().sin(),
    );
    let (theta, phi) = (angle_of_cot(ct), angle_of_cot(cp));
    let kind = if length < 1.0 {
        t.get("exercise_oblique_picture_cabinet")
    } else {
        t.get("exercise_oblique_picture_cavalier")
    };
    let args = [
        ("kind", kind.to_owned()),
        ("alpha", show(alpha)),
        ("length", show(length)),
        ("ct", show(ct)),
        ("cp", show(cp)),
        ("theta", show(theta)),
        ("phi", show(phi)),
    ];
    let link = |theta: f64, phi: f64| format!("theta={theta}&phi={phi}&step=4&m=0");
    let problem = Problem {
        prompt: t.fill("exercise_oblique_picture_prompt", &args),
        given: vec![
            ("α (°)".to_owned(), Given::Number(alpha)),
            ("L".to_owned(), Given::Number(length)),
        ],
        expected: Expected::Place {
            measure: drawn_edge,
            target: vec![ct, cp],
            names: vec!["d_x".into(), "d_y".into()],
            tolerance: PLACE_TOLERANCE,
            marks: Vec::new(),
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_oblique_picture_hint_1").to_owned(),
            t.get("exercise_oblique_picture_hint_2").to_owned(),
            t.get("exercise_oblique_picture_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill("exercise_oblique_picture_solution_1", &args),
            t.fill("exercise_oblique_picture_solution_2", &args),
        ],
        scene_state: link(90.0, 90.0),
        solution_state: link(theta, phi),
    };
    let mut candidates = vec![Mistake::new(
        "swapped",
        Answer::State(canonical(&link(phi, theta))),
        t.get("exercise_oblique_picture_swapped").to_owned(),
    )];
    if alpha == 45.0 {
        // The textbooks' β, the projector's angle to the plane: tan β = 1/L.
        let beta = ((1.0 / length).atan().to_degrees() * 100.0).round() / 100.0;
        candidates.push(Mistake::new(
            "beta",
            Answer::State(canonical(&link(beta, beta))),
            t.get("exercise_oblique_picture_beta").to_owned(),
        ));
    }
    crate::exercise::keep_distinct(Problem {
        mistakes: candidates,
        ..problem
    })
}

/// What H_x(θ) does to (x, y, 0): the options, each (key of its explanation, mistake id,
/// the point it claims).
fn shear_x_choice(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let mut theta = 45.0;
    for _ in 0..64 {
        theta = draw.pick(&ANGLES);
        // At 90° the shear does nothing and the options would coincide.
        if theta != 90.0 && shear_x(theta as f32).is_ok() {
            break;
        }
    }
    let x = draw.away_from_zero(-2.0, 2.0, 0.5, 0.5);
    let y = draw.away_from_zero(-2.0, 2.0, 0.5, 0.5);
    let hx = shear_x(theta as f32).unwrap_or(Mat4::IDENTITY);
    let q = hx.transform_point3(Vec3::new(x as f32, y as f32, 0.0));
    let right = [f64::from(q.x), f64::from(q.y)];
    let c = cot(theta);
    let tan = theta.to_radians().tan();
    let candidates: [(&str, &'static str, [f64; 2]); 5] = [
        ("exercise_oblique_shear_x_right", "", right),
        ("exercise_oblique_shear_x_scale", "scale", [x * c, y]),
        ("exercise_oblique_shear_x_sign", "sign", [x - y * c, y]),
        (
            "exercise_oblique_shear_x_axis",
            "other_axis",
            [x, y + x * c],
        ),
        (
            "exercise_oblique_shear_x_tan",
            "tan_for_cot",
            [x + y * tan, y],
        ),
    ];
    // Options that would read the same as an earlier one are left out.
    let mut options: Vec<(&str, &'static str, [f64; 2])> = Vec::new();
    for candidate in candidates {
        let shown = show_vector(&candidate.2);
        if options.iter().all(|o| show_vector(&o.2) != shown) {
            options.push(candidate);
        }
    }
    let order = draw.shuffle(options.len());
    let options: Vec<_> = order.iter().filter_map(|&i| options.get(i)).collect();
    let correct = options.iter().position(|o| o.1.is_empty()).unwrap_or(0);
    let args = [
        ("theta", show(theta)),
        ("x", show(x)),
        ("y", show(y)),
        ("c", show(c)),
        ("xp", show(right[0])),
    ];
    let problem = Problem {
        prompt: t.fill("exercise_oblique_shear_x_prompt", &args),
        given: vec![
            ("θ (°)".to_owned(), Given::Number(theta)),
            ("p".to_owned(), Given::Vector(vec![x, y, 0.0])),
        ],
        expected: Expected::Choose {
            options: options
                .iter()
                .map(|o| format!("(x′, y′) = {}", show_vector(&o.2)))
                .collect(),
            correct,
            explanations: options.iter().map(|o| t.fill(o.0, &args)).collect(),
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_oblique_shear_x_hint_1").to_owned(),
            t.get("exercise_oblique_shear_x_hint_2").to_owned(),
            t.fill("exercise_oblique_shear_x_hint_3", &args),
        ],
        solution: vec![
            t.fill("exercise_oblique_shear_x_solution_1", &args),
            t.fill("exercise_oblique_shear_x_solution_2", &args),
        ],
        scene_state: angles_link(theta, 90.0, 0, 0.0),
        solution_state: angles_link(theta, 90.0, 1, 1.0),
    };
    let named = options
        .iter()
        .enumerate()
        .filter(|(_, o)| !o.1.is_empty())
        .map(|(i, o)| Mistake::new(o.1, Answer::Choice(i), t.fill(o.0, &args)))
        .collect();
    crate::exercise::keep_distinct(Problem {
        mistakes: named,
        ..problem
    })
}

/// Put M_orth, S, T and H in the order of P = M_orth·S·T·H.
fn chain(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let (theta, phi) = draw_angles(&mut draw);
    let s = to_cube(&VIEW_VOLUME).unwrap_or(Mat4::IDENTITY);
    let translation = to_centre(&VIEW_VOLUME);
    let d = |v: f32| show(f64::from(v));
    let names = [
        ("M", "M_orth".to_owned()),
        (
            "S",
            format!("S({}, {}, {})", d(s.x_axis.x), d(s.y_axis.y), d(s.z_axis.z)),
        ),
        (
            "T",
            format!(
                "T({}, {}, {})",
                d(translation.w_axis.x),
                d(translation.w_axis.y),
                d(translation.w_axis.z)
            ),
        ),
        ("H", format!("H({}°, {}°)", show(theta), show(phi))),
    ];
    let factors: Vec<String> = names.iter().map(|(_, n)| n.clone()).collect();
    let shown = draw
        .shuffle(factors.len())
        .into_iter()
        .map(|i| factors[i].clone())
        .collect();
    let v = VIEW_VOLUME;
    let mut args: Vec<(&str, String)> = names.to_vec();
    args.extend([
        ("l", show(f64::from(v.left))),
        ("r", show(f64::from(v.right))),
        ("b", show(f64::from(v.bottom))),
        ("t", show(f64::from(v.top))),
        ("n", show(f64::from(v.near))),
        ("f", show(f64::from(v.far))),
        ("theta", show(theta)),
        ("phi", show(phi)),
    ]);
    let problem = Problem {
        prompt: t.fill("exercise_oblique_chain_prompt", &args),
        given: angles_given(theta, phi),
        expected: Expected::Order {
            factors: factors.clone(),
            shown,
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_oblique_chain_hint_1").to_owned(),
            t.get("exercise_oblique_chain_hint_2").to_owned(),
            t.get("exercise_oblique_chain_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill("exercise_oblique_chain_solution_1", &args),
            t.fill("exercise_oblique_chain_solution_2", &args),
            t.fill("exercise_oblique_chain_solution_3", &args),
        ],
        scene_state: angles_link(theta, phi, 0, 0.0),
        solution_state: angles_link(theta, phi, 4, 0.0),
    };
    let pick = |order: [usize; 4]| order.iter().map(|&i| factors[i].clone()).collect();
    let candidates = vec![
        Mistake::new(
            "order",
            Answer::Order(pick([3, 2, 1, 0])),
            t.get("exercise_oblique_chain_order").to_owned(),
        ),
        Mistake::new(
            "project_first",
            Answer::Order(pick([1, 2, 3, 0])),
            t.get("exercise_oblique_chain_project_first").to_owned(),
        ),
        Mistake::new(
            "shear_last",
            Answer::Order(pick([0, 3, 1, 2])),
            t.get("exercise_oblique_chain_shear_last").to_owned(),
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

    fn text() -> Text {
        Text {
            catalog: super::super::catalog(),
            lang: Language::En,
        }
    }

    fn number(problem: &Problem, name: &str) -> f64 {
        problem
            .given
            .iter()
            .find_map(|(n, g)| match g {
                Given::Number(x) if n == name => Some(*x),
                _ => None,
            })
            .unwrap_or(f64::NAN)
    }

    /// cot written out independently: cos/sin in f64.
    fn cot_by_hand(deg: f64) -> f64 {
        deg.to_radians().cos() / deg.to_radians().sin()
    }

    #[test]
    fn every_exercise_passes_the_audit() {
        for spec in SPECS {
            crate::exercise::audit(spec, &mut super::super::Oblique::default(), 1..=1000);
        }
    }

    #[test]
    fn the_shear_has_minus_cot_in_column_3() {
        for seed in [1, 2, 3, 50, 700] {
            let problem = shear_matrix(seed, text());
            let (theta, phi) = (number(&problem, "θ (°)"), number(&problem, "φ (°)"));
            let expected = [
                [1.0, 0.0, -cot_by_hand(theta), 0.0],
                [0.0, 1.0, -cot_by_hand(phi), 0.0],
                [0.0, 0.0, 1.0, 0.0],
                [0.0, 0.0, 0.0, 1.0],
            ];
            let Answer::Matrix(rows) = problem.reference() else {
                panic!("not a matrix")
            };
            for (row, want) in rows.iter().zip(expected) {
                for (got, want) in row.iter().zip(want) {
                    assert!((got - want).abs() < 1e-4, "seed {seed}: {rows:?}");
                }
            }
        }
    }

    #[test]
    fn the_image_slides_by_minus_z_cot_and_drops_z() {
        for seed in [1, 8, 64, 512] {
            let problem = image(seed, text());
            let (theta, phi) = (number(&problem, "θ (°)"), number(&problem, "φ (°)"));
            let Some(Given::Vector(p)) = problem
                .given
                .iter()
                .find_map(|(n, g)| (n == "p").then_some(g))
            else {
                panic!("no p")
            };
            let expected = [
                p[0] - p[2] * cot_by_hand(theta),
                p[1] - p[2] * cot_by_hand(phi),
                0.0,
            ];
            let Answer::Point(got) = problem.reference() else {
                panic!("not a point")
            };
            for (g, e) in got.iter().zip(expected) {
                assert!((g - e).abs() < 1e-3, "seed {seed}: {got:?} vs {expected:?}");
            }
        }
    }

    #[test]
    fn the_cabinet_at_45_degrees_is_the_lessons_preset() {
        // Cabinet at 45°: θ = φ = 90° − arctan(0.5·cos 45°) ≈ 70.53°, the lesson's preset.
        let target = 0.5 * std::f64::consts::FRAC_1_SQRT_2;
        let placed = drawn_edge("theta=70.53&phi=70.53");
        let Some(placed) = placed else {
            panic!("undefined")
        };
        assert!(
            placed.iter().all(|d| (d - target).abs() < 1e-3),
            "{placed:?}"
        );
        for seed in 1..=40 {
            let problem = picture(seed, text());
            let Expected::Place { target, .. } = &problem.expected else {
                panic!("not a place exercise")
            };
            let (alpha, length) = (number(&problem, "α (°)"), number(&problem, "L"));
            assert!((target[0] - length * alpha.to_radians().cos()).abs() < 1e-9);
            assert!((target[1].hypot(target[0]) - length).abs() < 1e-9);
        }
    }

    #[test]
    fn the_right_option_is_x_plus_y_cot_theta() {
        for seed in [1, 3, 30, 300] {
            let problem = shear_x_choice(seed, text());
            let theta = number(&problem, "θ (°)");
            let Some(Given::Vector(p)) = problem
                .given
                .iter()
                .find_map(|(n, g)| (n == "p").then_some(g))
            else {
                panic!("no p")
            };
            let Expected::Choose {
                options, correct, ..
            } = &problem.expected
            else {
                panic!("not a choice")
            };
            let expected = format!(
                "(x′, y′) = {}",
                show_vector(&[p[0] + p[1] * cot_by_hand(theta), p[1]])
            );
            assert_eq!(options[*correct], expected, "seed {seed}");
            assert!(problem.mistakes.iter().any(|m| m.id == "scale"));
        }
    }

    #[test]
    fn the_chain_is_m_orth_s_t_h() {
        let problem = chain(1, text());
        let Answer::Order(factors) = problem.reference() else {
            panic!("not an order")
        };
        // glOrtho(−3, 3, −2, 2, 1, 7): S(2/6, 2/4, 2/(1−7)), T(0, 0, (1+7)/2).
        assert_eq!(factors[0], "M_orth");
        assert_eq!(factors[1], "S(0.3333, 0.5, −0.3333)");
        assert_eq!(factors[2], "T(0, 0, 4)");
        assert!(factors[3].starts_with("H("));
    }
}
