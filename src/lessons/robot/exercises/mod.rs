//! The lesson's exercises: where the tip is for given joint angles (by the matrices), the
//! order of the factors of a part's matrix, turning the joints until the tip reaches a
//! target, and M_lower entered cell by cell. Every reference is the lesson's own math
//! (`math.rs`); the mistakes are the slips the lesson names (degrees read as radians, the
//! slide's axes, the factors reversed, ψ taken from the vertical).

use glam::Vec3;

use super::math::Elbow;
use super::math::{end_effector, part_matrices, Angles, BASE_HEIGHT, LOWER_LENGTH, UPPER_LENGTH};
use super::state::{FACTOR_IDS, THETA};
use super::Robot;
use crate::exercise::numbers::{rows4, show, show_vector, transposed};
use crate::exercise::seeded::Seeded;
use crate::exercise::{Answer, Expected, Given, Kind, Problem, Spec, Texts};
use crate::lesson::State;

pub(super) const SPECS: &[Spec] = &[
    Spec::new("tip", Kind::Point, tip),
    Spec::new("order", Kind::Order, order),
    Spec::new("reach", Kind::Place, reach),
    Spec::new("lower", Kind::Matrix, lower),
];

/// Angles whose sines and cosines a student knows by heart.
const THETAS: [f32; 14] = [
    0.0, 30.0, 45.0, 60.0, 90.0, 120.0, 150.0, 180.0, -30.0, -45.0, -60.0, -90.0, -120.0, -150.0,
];
const PHIS: [f32; 8] = [-90.0, -60.0, -45.0, -30.0, 30.0, 45.0, 60.0, 90.0];
const PSIS: [f32; 10] = [
    -120.0, -90.0, -60.0, -45.0, -30.0, 30.0, 45.0, 60.0, 90.0, 120.0,
];
/// How close a typed coordinate or cell must be (relative above 1).
const TOLERANCE: f64 = 0.01;
/// How close the tip must come to the target, per coordinate.
const REACH_TOLERANCE: f64 = 0.1;

fn angles(theta_deg: f32, phi_deg: f32, psi_deg: f32) -> Angles {
    Angles {
        theta_deg,
        phi_deg,
        psi_deg,
    }
}

fn vector(v: Vec3) -> Vec<f64> {
    v.as_dvec3().to_array().to_vec()
}

/// The lesson's link with these angles (what `change` sets besides them on the lesson).
fn pose_link(a: Angles, change: impl FnOnce(&mut Robot)) -> String {
    let mut robot = Robot {
        angles: a,
        ..Robot::default()
    };
    change(&mut robot);
    robot.settle();
    robot.state_query()
}

fn angle_givens(t: &Texts, a: Angles, with_psi: bool) -> Vec<(String, Given)> {
    let mut given = vec![
        (
            t.lesson("exercise_given_theta"),
            Given::Number(f64::from(a.theta_deg)),
        ),
        (
            t.lesson("exercise_given_phi"),
            Given::Number(f64::from(a.phi_deg)),
        ),
    ];
    if with_psi {
        given.push((
            t.lesson("exercise_given_psi"),
            Given::Number(f64::from(a.psi_deg)),
        ));
    }
    given.push(Given::number("h_base", f64::from(BASE_HEIGHT)));
    given.push(Given::number("h_lower", f64::from(LOWER_LENGTH)));
    if with_psi {
        given.push(Given::number("h_upper", f64::from(UPPER_LENGTH)));
    }
    given
}

/// Where the tip is for three angles: M_upper · (0, h_upper, 0, 1).
fn tip(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let pose = angles(seeded.pick(&THETAS), seeded.pick(&PHIS), seeded.pick(&PSIS));
    let reference = vector(end_effector(pose, false));
    let radians = angles(
        pose.theta_deg.to_degrees(),
        pose.phi_deg.to_degrees(),
        pose.psi_deg.to_degrees(),
    );
    let at = |a: Angles, slide: bool| Answer::Point(vector(end_effector(a, slide)));
    let (p, s) = (
        f64::from(pose.phi_deg).to_radians(),
        f64::from(pose.psi_deg).to_radians(),
    );
    let reach = -f64::from(LOWER_LENGTH) * p.sin() - f64::from(UPPER_LENGTH) * (p + s).sin();
    let height = f64::from(BASE_HEIGHT)
        + f64::from(LOWER_LENGTH) * p.cos()
        + f64::from(UPPER_LENGTH) * (p + s).cos();
    Problem {
        mistakes: vec![
            t.mistake("degrees_as_radians", at(radians, false)),
            t.concept("slide_axes", at(pose, true)),
            t.mistake(
                "psi_absolute",
                at(
                    angles(pose.theta_deg, pose.phi_deg, pose.psi_deg - pose.phi_deg),
                    false,
                ),
            ),
            t.mistake(
                "sign",
                at(angles(pose.theta_deg, -pose.phi_deg, -pose.psi_deg), false),
            ),
        ],
        solution: vec![
            t.part_with(
                "solution_1",
                &[
                    ("phi", show(f64::from(pose.phi_deg))),
                    ("sum", show(f64::from(pose.phi_deg + pose.psi_deg))),
                ],
            ),
            t.part_with(
                "solution_2",
                &[("reach", show(reach)), ("height", show(height))],
            ),
            t.part_with(
                "solution_3",
                &[
                    ("theta", show(f64::from(pose.theta_deg))),
                    ("tip", show_vector(&reference)),
                ],
            ),
        ],
        scene_state: pose_link(pose, |r| r.step = 0),
        solution_state: pose_link(pose, |r| r.step = 5),
        ..t.problem(
            angle_givens(t, pose, true),
            Expected::point(reference.clone(), &["x", "y", "z"], TOLERANCE),
        )
    }
}

/// The factors of M_upper (or of M_lower) in the order they are written.
fn order(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let upper = seeded.int(0, 2) > 0;
    let count = if upper { 5 } else { 3 };
    let factors: Vec<String> = FACTOR_IDS[..count]
        .iter()
        .map(|f| (*f).to_owned())
        .collect();
    let expected = Expected::order(factors.clone(), &mut seeded);
    let reversed: Vec<String> = factors.iter().rev().cloned().collect();
    // Each joint's rotation written before the climb to it: R_b·R_lu·T_lu(·R_uu·T_uu).
    let mut swapped = factors.clone();
    for pair in swapped[1..].chunks_mut(2) {
        pair.reverse();
    }
    let descriptions = [
        "factor_base",
        "factor_to_shoulder",
        "factor_lower",
        "factor_to_elbow",
        "factor_upper",
    ];
    let given = FACTOR_IDS[..count]
        .iter()
        .zip(descriptions)
        .map(|(id, key)| ((*id).to_owned(), Given::Text(t.lesson(key))))
        .collect();
    let (matrix, selected) = if upper {
        ("M_upper", 2)
    } else {
        ("M_lower", 1)
    };
    t.set("matrix", matrix);
    let chain = factors.join("·");
    Problem {
        mistakes: vec![
            t.concept("order", Answer::Order(reversed)),
            t.mistake("joint_swapped", Answer::Order(swapped)),
        ],
        solution: vec![
            t.part(if upper {
                "solution_upper"
            } else {
                "solution_lower"
            }),
            t.part_with("solution_2", &[("chain", chain)]),
        ],
        scene_state: selection_link(selected, 0),
        solution_state: selection_link(selected, 5),
        ..t.problem(given, expected)
    }
}

/// The lesson's link with part `selected` highlighted and the chain at `step`.
fn selection_link(selected: usize, step: usize) -> String {
    let mut robot = Robot {
        selected: Some(selected),
        step,
        ..Robot::default()
    };
    robot.settle();
    robot.state_query()
}

/// The tip the lesson's state puts in the world (the slide's axes included).
#[expect(
    clippy::unnecessary_wraps,
    reason = "the signature of a place goal; every pose has a tip"
)]
fn measure_tip(state: &str) -> Option<Vec<f64>> {
    let mut robot = Robot::default();
    robot.load_state(state);
    Some(vector(end_effector(robot.angles, robot.slide_axes)))
}

/// Turn the joints (or drag the tip) until the tip is on a target.
fn reach(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let start = angles(THETA.default, 35.0, -80.0);
    let from = vector(end_effector(start, false));
    let far = |pose: Angles| {
        let target = vector(end_effector(pose, false));
        target.iter().zip(&from).any(|(a, b)| (a - b).abs() > 1.0)
    };
    // A pose far from the start (almost every seeded is; the fallback is one).
    let pose = seeded
        .attempt(|seeded| {
            let pose = angles(
                seeded.stepped(-150.0, 150.0, 15.0) as f32,
                seeded.away_from_zero(-90.0, 90.0, 15.0, 15.0) as f32,
                seeded.away_from_zero(-150.0, 150.0, 15.0, 30.0) as f32,
            );
            far(pose).then_some(pose)
        })
        .unwrap_or(angles(-90.0, -60.0, -60.0));
    // As it is written (four decimals), well within the tolerance.
    let target: Vec<f64> = vector(end_effector(pose, false))
        .into_iter()
        .map(|x| (x * 1e4).round() / 1e4)
        .collect();
    let elbow = if pose.psi_deg <= 0.0 {
        Elbow::Up
    } else {
        Elbow::Down
    };
    t.set("target", show_vector(&target));
    Problem {
        solution: vec![
            t.part_with("solution_1", &[("theta", show(f64::from(pose.theta_deg)))]),
            t.part_with(
                "solution_2",
                &[
                    ("phi", show(f64::from(pose.phi_deg))),
                    ("psi", show(f64::from(pose.psi_deg))),
                ],
            ),
        ],
        scene_state: pose_link(start, |_| {}),
        solution_state: pose_link(pose, |r| r.elbow = elbow),
        ..t.problem(
            vec![(
                t.lesson("exercise_given_target"),
                Given::Vector(target.clone()),
            )],
            Expected::Place {
                measure: measure_tip,
                target: target.clone(),
                names: ["x", "y", "z"].map(str::to_owned).to_vec(),
                tolerance: REACH_TOLERANCE,
                marks: vec![[target[0], target[1], target[2]]],
            },
        )
    }
}

/// M_lower = R_b · T_lu · R_lu for two angles.
fn lower(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let pose = angles(seeded.pick(&THETAS), seeded.pick(&PHIS), -45.0);
    let lower_of = |a: Angles, slide: bool| rows4(&part_matrices(a, slide)[1]);
    let reference = lower_of(pose, false);
    let radians = angles(pose.theta_deg.to_degrees(), pose.phi_deg.to_degrees(), 0.0);
    let [base, ..] = part_matrices(pose, false);
    let t_lu = glam::Mat4::from_translation(Vec3::new(0.0, BASE_HEIGHT, 0.0));
    let r_lu = glam::Mat4::from_rotation_z(pose.phi_deg.to_radians());
    let (th, ph) = (
        f64::from(pose.theta_deg).to_radians(),
        f64::from(pose.phi_deg).to_radians(),
    );
    Problem {
        mistakes: vec![
            t.mistake("transposed", Answer::Matrix(transposed(&reference))),
            t.mistake("order", Answer::Matrix(rows4(&(r_lu * t_lu * base)))),
            t.mistake(
                "degrees_as_radians",
                Answer::Matrix(lower_of(radians, false)),
            ),
            t.concept("slide_axes", Answer::Matrix(lower_of(pose, true))),
        ],
        solution: vec![
            t.part_with(
                "solution_1",
                &[
                    ("cos_theta", show(th.cos())),
                    ("sin_theta", show(th.sin())),
                    ("cos_phi", show(ph.cos())),
                    ("sin_phi", show(ph.sin())),
                ],
            ),
            t.part("solution_2"),
            t.part("solution_3"),
        ],
        scene_state: pose_link(pose, |r| r.selected = Some(0)),
        solution_state: pose_link(pose, |r| r.selected = Some(1)),
        ..t.problem(
            angle_givens(t, pose, false),
            Expected::matrix(reference.clone(), TOLERANCE),
        )
    }
}

#[cfg(test)]
mod tests;
