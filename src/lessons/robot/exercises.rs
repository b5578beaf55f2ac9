//! The lesson's exercises: where the tip is for given joint angles (by the matrices), the
//! order of the factors of a part's matrix, turning the joints until the tip reaches a
//! target, and M_lower entered cell by cell. Every reference is the lesson's own math
//! (`math.rs`); the mistakes are the slips the lesson names (degrees read as radians, the
//! slide's axes, the factors reversed, ψ taken from the vertical).

use glam::Vec3;

use super::math::{end_effector, part_matrices, Angles, BASE_HEIGHT, LOWER_LENGTH, UPPER_LENGTH};
use super::state::{FACTOR_IDS, THETA};
use super::Robot;
use crate::exercise::draw::{show, show_vector, Draw};
use crate::exercise::{rows4, transposed, Answer, Expected, Given, Kind, Mistake, Problem, Spec};
use crate::i18n::Text;
use crate::lesson::State;

pub(super) const SPECS: &[Spec] = &[
    Spec {
        id: "tip",
        kind: Kind::Point,
        title: "exercise_tip_title",
        make: tip,
    },
    Spec {
        id: "order",
        kind: Kind::Order,
        title: "exercise_order_title",
        make: order,
    },
    Spec {
        id: "reach",
        kind: Kind::Place,
        title: "exercise_reach_title",
        make: reach,
    },
    Spec {
        id: "lower",
        kind: Kind::Matrix,
        title: "exercise_lower_title",
        make: lower,
    },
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
    v.to_array().into_iter().map(f64::from).collect()
}

fn pose_link(a: Angles) -> String {
    format!(
        "theta={}&phi={}&psi={}",
        show_link(a.theta_deg),
        show_link(a.phi_deg),
        show_link(a.psi_deg)
    )
}

/// A number as a link writes it (ASCII minus).
fn show_link(v: f32) -> String {
    show(f64::from(v)).replace('−', "-")
}

/// Whether two lists of numbers agree the way the checker compares them, with a margin.
fn near(a: &[f64], b: &[f64], tolerance: f64) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| (x - y).abs() <= 2.0 * tolerance * y.abs().max(1.0))
}

/// The mistakes whose numbers differ from the reference and from every mistake kept before.
fn distinct(
    reference: &[f64],
    tolerance: f64,
    candidates: Vec<(&'static str, Vec<f64>, String)>,
) -> Vec<(&'static str, Vec<f64>, String)> {
    let mut kept: Vec<(&'static str, Vec<f64>, String)> = Vec::new();
    for (id, numbers, feedback) in candidates {
        let finite = numbers.iter().all(|x| x.is_finite());
        if finite
            && !near(&numbers, reference, tolerance)
            && !kept.iter().any(|(_, k, _)| near(&numbers, k, tolerance))
        {
            kept.push((id, numbers, feedback));
        }
    }
    kept
}

fn angle_givens(t: Text, a: Angles, with_psi: bool) -> Vec<(String, Given)> {
    let mut given = vec![
        (
            t.get("exercise_given_theta").to_owned(),
            Given::Number(f64::from(a.theta_deg)),
        ),
        (
            t.get("exercise_given_phi").to_owned(),
            Given::Number(f64::from(a.phi_deg)),
        ),
    ];
    if with_psi {
        given.push((
            t.get("exercise_given_psi").to_owned(),
            Given::Number(f64::from(a.psi_deg)),
        ));
    }
    given.push(("h_base".to_owned(), Given::Number(f64::from(BASE_HEIGHT))));
    given.push(("h_lower".to_owned(), Given::Number(f64::from(LOWER_LENGTH))));
    if with_psi {
        given.push(("h_upper".to_owned(), Given::Number(f64::from(UPPER_LENGTH))));
    }
    given
}

/// Where the tip is for three angles: M_upper · (0, h_upper, 0, 1).
fn tip(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let pose = angles(draw.pick(&THETAS), draw.pick(&PHIS), draw.pick(&PSIS));
    let reference = vector(end_effector(pose, false));
    let radians = angles(
        pose.theta_deg.to_degrees(),
        pose.phi_deg.to_degrees(),
        pose.psi_deg.to_degrees(),
    );
    let mistakes = distinct(
        &reference,
        TOLERANCE,
        vec![
            (
                "degrees_as_radians",
                vector(end_effector(radians, false)),
                t.get("exercise_tip_degrees").to_owned(),
            ),
            (
                "slide_axes",
                vector(end_effector(pose, true)),
                t.get("exercise_tip_slide").to_owned(),
            ),
            (
                "psi_absolute",
                vector(end_effector(
                    angles(pose.theta_deg, pose.phi_deg, pose.psi_deg - pose.phi_deg),
                    false,
                )),
                t.get("exercise_tip_psi_absolute").to_owned(),
            ),
            (
                "sign",
                vector(end_effector(
                    angles(pose.theta_deg, -pose.phi_deg, -pose.psi_deg),
                    false,
                )),
                t.get("exercise_tip_sign").to_owned(),
            ),
        ],
    );
    let (p, s) = (
        f64::from(pose.phi_deg).to_radians(),
        f64::from(pose.psi_deg).to_radians(),
    );
    let reach = -f64::from(LOWER_LENGTH) * p.sin() - f64::from(UPPER_LENGTH) * (p + s).sin();
    let height = f64::from(BASE_HEIGHT)
        + f64::from(LOWER_LENGTH) * p.cos()
        + f64::from(UPPER_LENGTH) * (p + s).cos();
    let link = pose_link(pose);
    Problem {
        prompt: t.get("exercise_tip_prompt").to_owned(),
        given: angle_givens(t, pose, true),
        expected: Expected::Point {
            value: reference.clone(),
            names: ["x", "y", "z"].map(str::to_owned).to_vec(),
            tolerance: TOLERANCE,
        },
        mistakes: points(mistakes),
        hints: vec![
            t.get("exercise_tip_hint_1").to_owned(),
            t.get("exercise_tip_hint_2").to_owned(),
            t.get("exercise_tip_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill(
                "exercise_tip_solution_1",
                &[
                    ("phi", show(f64::from(pose.phi_deg))),
                    ("sum", show(f64::from(pose.phi_deg + pose.psi_deg))),
                ],
            ),
            t.fill(
                "exercise_tip_solution_2",
                &[("reach", show(reach)), ("height", show(height))],
            ),
            t.fill(
                "exercise_tip_solution_3",
                &[
                    ("theta", show(f64::from(pose.theta_deg))),
                    ("tip", show_vector(&reference)),
                ],
            ),
        ],
        scene_state: format!("{link}&step=0"),
        solution_state: format!("{link}&step=5"),
    }
}

fn points(mistakes: Vec<(&'static str, Vec<f64>, String)>) -> Vec<Mistake> {
    mistakes
        .into_iter()
        .map(|(id, numbers, feedback)| Mistake {
            id,
            answer: Answer::Point(numbers),
            feedback,
        })
        .collect()
}

/// The factors of M_upper (or of M_lower) in the order they are written.
fn order(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let upper = draw.int(0, 2) > 0;
    let count = if upper { 5 } else { 3 };
    let factors: Vec<String> = FACTOR_IDS[..count]
        .iter()
        .map(|f| (*f).to_owned())
        .collect();
    let shown: Vec<String> = draw
        .shuffle(count)
        .into_iter()
        .map(|i| factors[i].clone())
        .collect();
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
        .map(|(id, key)| ((*id).to_owned(), Given::Text(t.get(key).to_owned())))
        .collect();
    let (matrix, selected) = if upper {
        ("M_upper", "upper")
    } else {
        ("M_lower", "lower")
    };
    Problem {
        prompt: t.fill("exercise_order_prompt", &[("matrix", matrix.to_owned())]),
        given,
        expected: Expected::Order {
            factors: factors.clone(),
            shown,
        },
        mistakes: vec![
            Mistake {
                id: "order",
                answer: Answer::Order(reversed),
                feedback: t.get("exercise_order_reversed").to_owned(),
            },
            Mistake {
                id: "joint_swapped",
                answer: Answer::Order(swapped),
                feedback: t.get("exercise_order_joint_swapped").to_owned(),
            },
        ],
        hints: vec![
            t.get("exercise_order_hint_1").to_owned(),
            t.get("exercise_order_hint_2").to_owned(),
        ],
        solution: vec![
            t.get(if upper {
                "exercise_order_solution_upper"
            } else {
                "exercise_order_solution_lower"
            })
            .to_owned(),
            t.fill("exercise_order_solution_2", &[("chain", factors.join("·"))]),
        ],
        scene_state: format!("sel={selected}&step=0"),
        solution_state: format!("sel={selected}&step=5"),
    }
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
fn reach(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let start = angles(THETA.default, 35.0, -80.0);
    let from = vector(end_effector(start, false));
    let far = |pose: Angles| {
        let target = vector(end_effector(pose, false));
        target.iter().zip(&from).any(|(a, b)| (a - b).abs() > 1.0)
    };
    // A pose far from the start (almost every draw is; the fallback is one).
    let pose = (0..64)
        .map(|_| {
            angles(
                draw.stepped(-150.0, 150.0, 15.0) as f32,
                draw.away_from_zero(-90.0, 90.0, 15.0, 15.0) as f32,
                draw.away_from_zero(-150.0, 150.0, 15.0, 30.0) as f32,
            )
        })
        .find(|pose| far(*pose))
        .unwrap_or(angles(-90.0, -60.0, -60.0));
    // As it is written (four decimals), well within the tolerance.
    let target: Vec<f64> = vector(end_effector(pose, false))
        .into_iter()
        .map(|x| (x * 1e4).round() / 1e4)
        .collect();
    let elbow = if pose.psi_deg <= 0.0 { "up" } else { "down" };
    Problem {
        prompt: t.fill("exercise_reach_prompt", &[("target", show_vector(&target))]),
        given: vec![(
            t.get("exercise_given_target").to_owned(),
            Given::Vector(target.clone()),
        )],
        expected: Expected::Place {
            measure: measure_tip,
            target: target.clone(),
            names: ["x", "y", "z"].map(str::to_owned).to_vec(),
            tolerance: REACH_TOLERANCE,
            marks: vec![[target[0], target[1], target[2]]],
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_reach_hint_1").to_owned(),
            t.get("exercise_reach_hint_2").to_owned(),
            t.get("exercise_reach_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill(
                "exercise_reach_solution_1",
                &[("theta", show(f64::from(pose.theta_deg)))],
            ),
            t.fill(
                "exercise_reach_solution_2",
                &[
                    ("phi", show(f64::from(pose.phi_deg))),
                    ("psi", show(f64::from(pose.psi_deg))),
                ],
            ),
        ],
        scene_state: pose_link(start),
        solution_state: format!("{}&elbow={elbow}", pose_link(pose)),
    }
}

/// M_lower = R_b · T_lu · R_lu for two angles.
fn lower(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let pose = angles(draw.pick(&THETAS), draw.pick(&PHIS), -45.0);
    let lower_of = |a: Angles, slide: bool| rows4(&part_matrices(a, slide)[1]);
    let reference = lower_of(pose, false);
    let radians = angles(pose.theta_deg.to_degrees(), pose.phi_deg.to_degrees(), 0.0);
    let [base, ..] = part_matrices(pose, false);
    let t_lu = glam::Mat4::from_translation(Vec3::new(0.0, BASE_HEIGHT, 0.0));
    let r_lu = glam::Mat4::from_rotation_z(pose.phi_deg.to_radians());
    let flat = |rows: &[Vec<f64>]| rows.concat();
    let mistakes = distinct(
        &flat(&reference),
        TOLERANCE,
        vec![
            (
                "transposed",
                flat(&transposed(&reference)),
                t.get("exercise_lower_transposed").to_owned(),
            ),
            (
                "order",
                flat(&rows4(&(r_lu * t_lu * base))),
                t.get("exercise_lower_order").to_owned(),
            ),
            (
                "degrees_as_radians",
                flat(&lower_of(radians, false)),
                t.get("exercise_lower_degrees").to_owned(),
            ),
            (
                "slide_axes",
                flat(&lower_of(pose, true)),
                t.get("exercise_lower_slide").to_owned(),
            ),
        ],
    )
    .into_iter()
    .map(|(id, numbers, feedback)| Mistake {
        id,
        answer: Answer::Matrix(numbers.chunks(4).map(<[f64]>::to_vec).collect()),
        feedback,
    })
    .collect();
    let link = pose_link(pose);
    let (th, ph) = (
        f64::from(pose.theta_deg).to_radians(),
        f64::from(pose.phi_deg).to_radians(),
    );
    Problem {
        prompt: t.get("exercise_lower_prompt").to_owned(),
        given: angle_givens(t, pose, false),
        expected: Expected::Matrix {
            rows: reference,
            tolerance: TOLERANCE,
            up_to_scale: false,
        },
        mistakes,
        hints: vec![
            t.get("exercise_lower_hint_1").to_owned(),
            t.get("exercise_lower_hint_2").to_owned(),
            t.get("exercise_lower_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill(
                "exercise_lower_solution_1",
                &[
                    ("cos_theta", show(th.cos())),
                    ("sin_theta", show(th.sin())),
                    ("cos_phi", show(ph.cos())),
                    ("sin_phi", show(ph.sin())),
                ],
            ),
            t.get("exercise_lower_solution_2").to_owned(),
            t.get("exercise_lower_solution_3").to_owned(),
        ],
        scene_state: format!("{link}&sel=base"),
        solution_state: format!("{link}&sel=lower"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::audit;
    use crate::i18n::Language;

    fn text() -> Text {
        Text {
            catalog: super::super::catalog(),
            lang: Language::En,
        }
    }

    #[test]
    fn every_exercise_passes_the_audit() {
        for spec in SPECS {
            audit(spec, &mut super::super::Robot::default(), 1..=1000);
        }
    }

    /// The tip by plane trigonometry, written out: reach r = −5 sin φ − 5 sin(φ + ψ),
    /// height 2 + 5 cos φ + 5 cos(φ + ψ), turned by θ about y.
    fn tip_by_hand(theta: f64, phi: f64, psi: f64) -> [f64; 3] {
        let (t, p, s) = (theta.to_radians(), phi.to_radians(), psi.to_radians());
        let r = -5.0 * p.sin() - 5.0 * (p + s).sin();
        [
            r * t.cos(),
            2.0 + 5.0 * p.cos() + 5.0 * (p + s).cos(),
            -r * t.sin(),
        ]
    }

    #[test]
    fn the_tip_is_the_closed_form() {
        for seed in [1, 2, 77, 999] {
            let problem = tip(seed, text());
            let Given::Number(theta) = problem.given[0].1 else {
                panic!("θ")
            };
            let Given::Number(phi) = problem.given[1].1 else {
                panic!("φ")
            };
            let Given::Number(psi) = problem.given[2].1 else {
                panic!("ψ")
            };
            let Expected::Point { value, .. } = &problem.expected else {
                panic!("a point")
            };
            let by_hand = tip_by_hand(theta, phi, psi);
            for (a, b) in value.iter().zip(by_hand) {
                assert!(
                    (a - b).abs() < 1e-4,
                    "seed {seed}: {value:?} vs {by_hand:?}"
                );
            }
        }
        // A fixed pose: θ = 90°, φ = −90°, ψ = 90°: the lower arm along +x, the upper arm up.
        let [x, y, z] = tip_by_hand(90.0, -90.0, 90.0);
        assert!(x.abs() < 1e-12 && (y - 7.0).abs() < 1e-12 && (z + 5.0).abs() < 1e-12);
    }

    #[test]
    fn the_order_is_the_lessons_chain() {
        for seed in 1..=20 {
            let problem = order(seed, text());
            let Expected::Order { factors, .. } = &problem.expected else {
                panic!("an order")
            };
            let upper = ["R_b", "T_lu", "R_lu", "T_uu", "R_uu"];
            assert_eq!(factors.as_slice(), &upper[..factors.len()]);
        }
    }

    #[test]
    fn the_reach_target_is_the_tip_of_the_solution_and_the_start_is_far() {
        for seed in [1, 5, 123] {
            let problem = reach(seed, text());
            let Expected::Place { target, .. } = &problem.expected else {
                panic!("a place")
            };
            let Some(start) = measure_tip(&problem.scene_state) else {
                panic!("defined")
            };
            assert!(start.iter().zip(target).any(|(a, b)| (a - b).abs() > 1.0));
            let Some(end) = measure_tip(&problem.solution_state) else {
                panic!("defined")
            };
            assert!(end.iter().zip(target).all(|(a, b)| (a - b).abs() < 1e-3));
        }
        // The default pose, written out: θ = 30°, φ = 35°, ψ = −80°.
        let Some(start) = measure_tip("") else {
            panic!("defined")
        };
        let by_hand = tip_by_hand(30.0, 35.0, -80.0);
        assert!(start.iter().zip(by_hand).all(|(a, b)| (a - b).abs() < 1e-4));
    }

    #[test]
    fn m_lower_is_the_closed_form() {
        for seed in [3, 4, 500] {
            let problem = lower(seed, text());
            let Given::Number(theta) = problem.given[0].1 else {
                panic!("θ")
            };
            let Given::Number(phi) = problem.given[1].1 else {
                panic!("φ")
            };
            let (ct, st) = (theta.to_radians().cos(), theta.to_radians().sin());
            let (cp, sp) = (phi.to_radians().cos(), phi.to_radians().sin());
            let by_hand = [
                [ct * cp, -ct * sp, st, 0.0],
                [sp, cp, 0.0, 2.0],
                [-st * cp, st * sp, ct, 0.0],
                [0.0, 0.0, 0.0, 1.0],
            ];
            let Expected::Matrix { rows, .. } = &problem.expected else {
                panic!("a matrix")
            };
            for (row, hand) in rows.iter().zip(by_hand) {
                for (a, b) in row.iter().zip(hand) {
                    assert!((a - b).abs() < 1e-5, "seed {seed}: {rows:?}");
                }
            }
        }
    }
}
