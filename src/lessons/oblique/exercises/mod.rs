//! The lesson's exercises (see [`crate::exercise`]): the shear H(θ, φ), a point's oblique
//! image M_orth·H·p, the cavalier or cabinet picture placed with θ and φ, what H_x(θ) does
//! (against the slide's "scale"), and the order of P = M_orth·S·T·H.

use glam::{Mat4, Vec3};

use super::math::{cot_deg, projector_direction, shear, shear_x};
use super::state::VIEW_VOLUME;
use super::Oblique;
use crate::exercise::numbers::{named, rows4, show, show_vector, transposed};
use crate::exercise::seeded::Seeded;
use crate::exercise::{
    Answer, Expected, Given, Kind, Mistake, Problem, Spec, Texts, TYPED_BY_HAND,
};
use crate::lesson::State;
use crate::lessons::ortho::math::{m_orth, to_centre, to_cube};

pub(super) const SPECS: &[Spec] = &[
    Spec::new("oblique_shear", Kind::Matrix, shear_matrix),
    Spec::new("oblique_image", Kind::Point, image),
    Spec::new("oblique_picture", Kind::Place, picture),
    Spec::new("oblique_shear_x", Kind::Choose, shear_x_choice),
    Spec::new("oblique_chain", Kind::Order, chain),
];

/// How close the placed projector direction must come.
const PLACE_TOLERANCE: f64 = 0.01;
/// Angles (degrees, on the slider's 0.01° grid) whose cotangents are short: 2, 1, ½, 0, −½,
/// −1, −2.
const ANGLES: [f64; 7] = [26.57, 45.0, 63.43, 90.0, 116.57, 135.0, 153.43];

/// cot of an angle in degrees by the lesson's own function (0 where it is undefined, which
/// the drawn angles never are).
fn cot(angle_deg: f64) -> f64 {
    cot_deg(angle_deg).map_or(0.0, f64::from)
}

/// θ and φ from the seed, not both 90° (H would be the identity); redrawn while the
/// lesson's shear is undefined.
fn draw_angles(seeded: &mut Seeded) -> (f64, f64) {
    seeded
        .attempt(|seeded| {
            let (theta, phi) = (seeded.pick(&ANGLES), seeded.pick(&ANGLES));
            ((theta, phi) != (90.0, 90.0) && shear(theta, phi).is_ok()).then_some((theta, phi))
        })
        .unwrap_or((45.0, 63.43))
}

/// The lesson's link with these angles, the chain's step and the straightening.
fn angles_link(theta: f64, phi: f64, step: usize, morph: f64) -> String {
    let mut lesson = Oblique {
        theta_deg: theta as f32,
        phi_deg: phi as f32,
        step,
        morph: morph as f32,
        ..Oblique::default()
    };
    lesson.settle();
    lesson.state_query()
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
    vec![Given::number("θ (°)", theta), Given::number("φ (°)", phi)]
}

fn rows_of_shear(theta: f64, phi: f64) -> Option<Vec<Vec<f64>>> {
    shear(theta, phi).ok().map(|h| rows4(&h))
}

/// Enter H(θ, φ).
fn shear_matrix(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let (theta, phi) = draw_angles(&mut seeded);
    let rows = rows_of_shear(theta, phi).unwrap_or_else(|| rows4(&Mat4::IDENTITY));
    t.set_all(angle_args(theta, phi));
    let mut sign = rows.clone();
    sign[0][2] = -sign[0][2];
    sign[1][2] = -sign[1][2];
    let mut candidates = vec![
        t.concept("sign", Answer::Matrix(sign)),
        t.mistake("transposed", Answer::Matrix(transposed(&rows))),
    ];
    if let Some(swapped) = rows_of_shear(phi, theta) {
        candidates.push(t.mistake("swapped", Answer::Matrix(swapped)));
    }
    // The angle's number taken as radians: cot of θ rad.
    if let Some(radians) = rows_of_shear(theta.to_degrees(), phi.to_degrees()) {
        candidates.push(t.mistake("degrees_as_radians", Answer::Matrix(radians)));
    }
    Problem {
        mistakes: candidates,
        scene_state: angles_link(theta, phi, 0, 0.0),
        solution_state: angles_link(theta, phi, 1, 1.0),
        ..t.problem(
            angles_given(theta, phi),
            Expected::matrix(rows.clone(), TYPED_BY_HAND),
        )
    }
}

/// The oblique image M_orth·H(θ, φ)·p, by the lesson's matrices.
fn oblique_image(theta: f64, phi: f64, p: Vec3) -> Option<Vec<f64>> {
    let h = shear(theta, phi).ok()?;
    let q = (m_orth() * h).transform_point3(p);
    Some(vec![f64::from(q.x), f64::from(q.y), f64::from(q.z)])
}

/// Predict the oblique image of a point.
fn image(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let (theta, phi) = draw_angles(&mut seeded);
    let x = seeded.stepped(-2.0, 2.0, 0.5);
    let y = seeded.stepped(-2.0, 2.0, 0.5);
    let z = seeded.away_from_zero(-3.0, 1.0, 0.5, 0.5);
    let p = Vec3::new(x as f32, y as f32, z as f32);
    let value = oblique_image(theta, phi, p).unwrap_or_else(|| vec![x, y, 0.0]);
    t.set_all(angle_args(theta, phi));
    t.set_all([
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
    let mut candidates = vec![
        t.mistake(
            "sign",
            Answer::Point(vec![x + z * cot(theta), y + z * cot(phi), 0.0]),
        ),
        t.concept("kept_z", Answer::Point(vec![value[0], value[1], z])),
        t.mistake("orthographic", Answer::Point(vec![x, y, 0.0])),
    ];
    if let Some(swapped) = oblique_image(phi, theta, p) {
        candidates.push(t.mistake("swapped", Answer::Point(swapped)));
    }
    Problem {
        mistakes: candidates,
        scene_state: angles_link(theta, phi, 0, 0.0),
        solution_state: angles_link(theta, phi, 4, 0.0),
        ..t.problem(
            given,
            Expected::point(value.clone(), &["x′", "y′", "z′"], TYPED_BY_HAND),
        )
    }
}

/// The projector direction's (d_x, d_y) = (cot θ, cot φ) in a state: how a unit edge along
/// −z is drawn (undefined where the lesson's cotangent is).
fn drawn_edge(state: &str) -> Option<Vec<f64>> {
    let mut lesson = Oblique::default();
    lesson.load_state(state);
    let d = projector_direction(lesson.theta(), lesson.phi()).ok()?;
    Some(vec![f64::from(d.x), f64::from(d.y)])
}

/// The angle (degrees, on the slider's grid) whose cotangent is `c`: 90° − arctan c.
fn angle_of_cot(c: f64) -> f64 {
    ((90.0 - c.atan().to_degrees()) * 100.0).round() / 100.0
}

/// Set θ and φ for a cavalier or cabinet picture at a drawn angle.
fn picture(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let length = seeded.pick(&[0.5, 1.0]);
    let alpha: f64 = seeded.pick(&[30.0, 45.0, 60.0, 120.0, 135.0, 150.0]);
    let (ct, cp) = (
        length * alpha.to_radians().cos(),
        length * alpha.to_radians().sin(),
    );
    let (theta, phi) = (angle_of_cot(ct), angle_of_cot(cp));
    let kind = if length < 1.0 {
        t.part("cabinet")
    } else {
        t.part("cavalier")
    };
    t.set_all([
        ("kind", kind),
        ("alpha", show(alpha)),
        ("length", show(length)),
        ("ct", show(ct)),
        ("cp", show(cp)),
        ("theta", show(theta)),
        ("phi", show(phi)),
    ]);
    let link = |theta: f64, phi: f64| angles_link(theta, phi, 4, 0.0);
    let mut candidates = vec![t.mistake("swapped", Answer::State(link(phi, theta)))];
    if alpha == 45.0 {
        // The textbooks' β, the projector's angle to the plane: tan β = 1/L.
        let beta = ((1.0 / length).atan().to_degrees() * 100.0).round() / 100.0;
        candidates.push(t.mistake("beta", Answer::State(link(beta, beta))));
    }
    Problem {
        mistakes: candidates,
        scene_state: link(90.0, 90.0),
        solution_state: link(theta, phi),
        ..t.problem(
            vec![Given::number("α (°)", alpha), Given::number("L", length)],
            Expected::Place {
                measure: drawn_edge,
                target: vec![ct, cp],
                names: vec!["d_x".into(), "d_y".into()],
                tolerance: PLACE_TOLERANCE,
                marks: Vec::new(),
            },
        )
    }
}

/// What H_x(θ) does to (x, y, 0): the options, each (the part of its explanation, mistake
/// id, the point it claims).
fn shear_x_choice(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    // At 90° the shear does nothing and the options would coincide.
    let theta = seeded
        .attempt(|seeded| {
            let theta = seeded.pick(&ANGLES);
            (theta != 90.0 && shear_x(theta).is_ok()).then_some(theta)
        })
        .unwrap_or(45.0);
    let x = seeded.away_from_zero(-2.0, 2.0, 0.5, 0.5);
    let y = seeded.away_from_zero(-2.0, 2.0, 0.5, 0.5);
    let hx = shear_x(theta).unwrap_or(Mat4::IDENTITY);
    let q = hx.transform_point3(Vec3::new(x as f32, y as f32, 0.0));
    let right = [f64::from(q.x), f64::from(q.y)];
    let c = cot(theta);
    let tan = theta.to_radians().tan();
    let candidates: [(&str, &'static str, [f64; 2]); 5] = [
        ("right", "", right),
        ("scale", "scale", [x * c, y]),
        ("sign", "sign", [x - y * c, y]),
        ("axis", "other_axis", [x, y + x * c]),
        ("tan", "tan_for_cot", [x + y * tan, y]),
    ];
    // Options that would read the same as an earlier one are left out.
    let mut options: Vec<(&str, &'static str, [f64; 2])> = Vec::new();
    for candidate in candidates {
        let shown = show_vector(&candidate.2);
        if options.iter().all(|o| show_vector(&o.2) != shown) {
            options.push(candidate);
        }
    }
    let order = seeded.shuffle(options.len());
    let options: Vec<_> = order.iter().filter_map(|&i| options.get(i)).collect();
    let correct = options.iter().position(|o| o.1.is_empty()).unwrap_or(0);
    t.set_all([
        ("theta", show(theta)),
        ("x", show(x)),
        ("y", show(y)),
        ("c", show(c)),
        ("xp", show(right[0])),
    ]);
    let named = options
        .iter()
        .enumerate()
        .filter(|(_, o)| !o.1.is_empty())
        .map(|(i, o)| Mistake::new(o.1, Answer::Choice(i), t.part(o.0)))
        .collect();
    Problem {
        mistakes: named,
        scene_state: angles_link(theta, 90.0, 0, 0.0),
        solution_state: angles_link(theta, 90.0, 1, 1.0),
        ..t.problem(
            vec![
                Given::number("θ (°)", theta),
                ("p".to_owned(), Given::Vector(vec![x, y, 0.0])),
            ],
            Expected::Choose {
                options: options
                    .iter()
                    .map(|o| format!("(x′, y′) = {}", show_vector(&o.2)))
                    .collect(),
                correct,
                explanations: options.iter().map(|o| t.part(o.0)).collect(),
            },
        )
    }
}

/// Put M_orth, S, T and H in the order of P = M_orth·S·T·H.
fn chain(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let (theta, phi) = draw_angles(&mut seeded);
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
    let expected = Expected::order(factors.clone(), &mut seeded);
    let v = VIEW_VOLUME;
    t.set_all(names.clone());
    let names = ["l", "r", "b", "t", "n", "f"];
    t.set_all(named(names, v.to_array().map(f64::from)));
    t.set_all([("theta", show(theta)), ("phi", show(phi))]);
    let pick = |order: [usize; 4]| order.iter().map(|&i| factors[i].clone()).collect();
    let candidates = vec![
        t.concept("order", Answer::Order(pick([3, 2, 1, 0]))),
        t.mistake("project_first", Answer::Order(pick([1, 2, 3, 0]))),
        t.mistake("shear_last", Answer::Order(pick([0, 3, 1, 2]))),
    ];
    Problem {
        mistakes: candidates,
        scene_state: angles_link(theta, phi, 0, 0.0),
        solution_state: angles_link(theta, phi, 4, 0.0),
        ..t.problem(angles_given(theta, phi), expected)
    }
}

#[cfg(test)]
mod tests;
