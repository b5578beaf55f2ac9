//! The lesson's exercises (see [`crate::exercise`]): a row's instance matrix M = T·R·S,
//! where a symbol's vertex lands, the order of T·R_z·R_y·R_x·S, and rolling the car without
//! slipping to a given place, in the lesson itself.

use glam::{Mat4, Vec3};

use super::math::{rotation, scale, translation, Instance, SYMBOLS};
use super::Instances;
use crate::exercise::draw::{show, show_vector, Draw};
use crate::exercise::{rows4, transposed, Answer, Expected, Given, Kind, Mistake, Problem, Spec};
use crate::i18n::Text;
use crate::lesson::State;

pub(super) const SPECS: &[Spec] = &[
    Spec {
        id: "instances_matrix",
        kind: Kind::Matrix,
        title: "exercise_instances_matrix_title",
        make: matrix,
    },
    Spec {
        id: "instances_point",
        kind: Kind::Point,
        title: "exercise_instances_point_title",
        make: point,
    },
    Spec {
        id: "instances_chain",
        kind: Kind::Order,
        title: "exercise_instances_chain_title",
        make: chain,
    },
    Spec {
        id: "instances_roll",
        kind: Kind::Place,
        title: "exercise_instances_roll_title",
        make: roll,
    },
];

/// Cells and components typed by hand (cos 30° and the like to 3 decimals).
const TOLERANCE: f64 = 0.005;
/// How close the rolled car must come to its goal.
const PLACE_TOLERANCE: f64 = 0.01;
/// Angles a student turns by hand.
const ANGLES: [f64; 7] = [90.0, -90.0, 180.0, 30.0, 60.0, 45.0, -45.0];

fn vec3_f64(v: Vec3) -> Vec<f64> {
    vec![f64::from(v.x), f64::from(v.y), f64::from(v.z)]
}

/// A table row from the seed: a non-uniform scale on a half-unit grid, a turn about one axis
/// by an angle from [`ANGLES`], a translation on a half-unit grid.
fn draw_row(draw: &mut Draw) -> Instance {
    let symbol = draw.pick(&SYMBOLS).1;
    let mut s = Vec3::ONE;
    for _ in 0..64 {
        s = Vec3::new(
            draw.stepped(0.5, 3.0, 0.5) as f32,
            draw.stepped(0.5, 3.0, 0.5) as f32,
            draw.stepped(0.5, 3.0, 0.5) as f32,
        );
        // A uniform scale commutes with R: the order would not show.
        if s.x != s.y || s.y != s.z {
            break;
        }
    }
    let mut rotation_deg = Vec3::ZERO;
    rotation_deg[draw.int(0, 2) as usize] = draw.pick(&ANGLES) as f32;
    let translation = Vec3::new(
        draw.away_from_zero(-3.0, 3.0, 0.5, 0.5) as f32,
        draw.stepped(-3.0, 3.0, 0.5) as f32,
        draw.stepped(-3.0, 3.0, 0.5) as f32,
    );
    Instance {
        symbol,
        scale: s,
        rotation_deg,
        translation,
    }
}

/// The table link with this one row.
fn row_link(row: &Instance) -> String {
    let numbers: Vec<String> = [row.scale, row.rotation_deg, row.translation]
        .iter()
        .flat_map(|v| [v.x, v.y, v.z])
        .map(|x| format!("{x}"))
        .collect();
    format!(
        "part=table&i1={},{}&sel=1",
        row.symbol.name(),
        numbers.join(",")
    )
}

/// The symbol alone at the origin (the row before it is placed).
fn unplaced_link(row: &Instance) -> String {
    row_link(&Instance {
        scale: Vec3::ONE,
        rotation_deg: Vec3::ZERO,
        translation: Vec3::ZERO,
        ..*row
    })
}

fn row_args(t: Text, row: &Instance) -> Vec<(&'static str, String)> {
    let symbol = t.get(&format!("symbol_{}", row.symbol.name())).to_owned();
    vec![
        ("symbol", symbol),
        ("s", show_vector(&vec3_f64(row.scale))),
        ("r", show_vector(&vec3_f64(row.rotation_deg))),
        ("d", show_vector(&vec3_f64(row.translation))),
    ]
}

fn row_given(row: &Instance) -> Vec<(String, Given)> {
    vec![
        ("s".to_owned(), Given::Vector(vec3_f64(row.scale))),
        (
            "θ (°)".to_owned(),
            Given::Vector(vec3_f64(row.rotation_deg)),
        ),
        ("d".to_owned(), Given::Vector(vec3_f64(row.translation))),
    ]
}

/// The slips' matrices of a row: S·R·T, T·S·R, T(−d)·R·S, and R with the angle's number
/// taken as radians.
struct Slips {
    order: Mat4,
    rs_swapped: Mat4,
    inverse_translation: Mat4,
    degrees_as_radians: Mat4,
}

fn slips(row: &Instance) -> Slips {
    let (t, r, s) = (
        translation(row.translation),
        rotation(row.rotation_deg),
        scale(row.scale),
    );
    Slips {
        order: s * r * t,
        rs_swapped: t * s * r,
        inverse_translation: translation(-row.translation) * r * s,
        degrees_as_radians: t * rotation(row.rotation_deg * (180.0 / std::f32::consts::PI)) * s,
    }
}

/// Enter a row's M = T·R·S.
fn matrix(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let row = draw_row(&mut draw);
    let rows = rows4(&row.matrix());
    let r = rows4(&rotation(row.rotation_deg));
    let mut args = row_args(t, &row);
    args.push(("rs", show_vector(&r[0][..3])));
    args.push(("rs2", show_vector(&r[1][..3])));
    args.push(("rs3", show_vector(&r[2][..3])));
    args.push(("m1", show_vector(&rows[0])));
    args.push(("m2", show_vector(&rows[1])));
    args.push(("m3", show_vector(&rows[2])));
    let problem = Problem {
        prompt: t.fill("exercise_instances_matrix_prompt", &args),
        given: row_given(&row),
        expected: Expected::Matrix {
            rows: rows.clone(),
            tolerance: TOLERANCE,
            up_to_scale: false,
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_instances_matrix_hint_1").to_owned(),
            t.get("exercise_instances_matrix_hint_2").to_owned(),
            t.get("exercise_instances_matrix_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill("exercise_instances_matrix_solution_1", &args),
            t.fill("exercise_instances_matrix_solution_2", &args),
            t.fill("exercise_instances_matrix_solution_3", &args),
        ],
        scene_state: unplaced_link(&row),
        solution_state: row_link(&row),
    };
    let slip = slips(&row);
    let candidates = vec![
        Mistake::new(
            "transposed",
            Answer::Matrix(transposed(&rows)),
            t.get("exercise_instances_matrix_transposed").to_owned(),
        ),
        Mistake::new(
            "order",
            Answer::Matrix(rows4(&slip.order)),
            t.get("exercise_instances_matrix_order").to_owned(),
        ),
        Mistake::new(
            "rs_swapped",
            Answer::Matrix(rows4(&slip.rs_swapped)),
            t.get("exercise_instances_matrix_rs_swapped").to_owned(),
        ),
        Mistake::new(
            "inverse_translation",
            Answer::Matrix(rows4(&slip.inverse_translation)),
            t.get("exercise_instances_matrix_inverse_translation")
                .to_owned(),
        ),
        Mistake::new(
            "degrees_as_radians",
            Answer::Matrix(rows4(&slip.degrees_as_radians)),
            t.get("exercise_instances_matrix_degrees_as_radians")
                .to_owned(),
        ),
    ];
    crate::exercise::keep_distinct(Problem {
        mistakes: candidates,
        ..problem
    })
}

/// Where a corner of the symbol's unit box lands: M·q.
fn point(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let row = draw_row(&mut draw);
    let q = Vec3::new(
        draw.pick(&[-0.5, 0.5]),
        draw.pick(&[-0.5, 0.5]),
        draw.pick(&[-0.5, 0.5]),
    );
    let m = row.matrix();
    let scaled = scale(row.scale).transform_point3(q);
    let turned = (rotation(row.rotation_deg) * scale(row.scale)).transform_point3(q);
    let landed = m.transform_point3(q);
    let mut args = row_args(t, &row);
    args.extend([
        ("q", show_vector(&vec3_f64(q))),
        ("scaled", show_vector(&vec3_f64(scaled))),
        ("turned", show_vector(&vec3_f64(turned))),
        ("landed", show_vector(&vec3_f64(landed))),
    ]);
    let mut given = row_given(&row);
    given.push(("q".to_owned(), Given::Vector(vec3_f64(q))));
    let problem = Problem {
        prompt: t.fill("exercise_instances_point_prompt", &args),
        given,
        expected: Expected::Point {
            value: vec3_f64(landed),
            names: vec!["x".into(), "y".into(), "z".into()],
            tolerance: TOLERANCE,
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_instances_point_hint_1").to_owned(),
            t.get("exercise_instances_point_hint_2").to_owned(),
            t.get("exercise_instances_point_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill("exercise_instances_point_solution_1", &args),
            t.fill("exercise_instances_point_solution_2", &args),
            t.fill("exercise_instances_point_solution_3", &args),
        ],
        scene_state: unplaced_link(&row),
        solution_state: row_link(&row),
    };
    let slip = slips(&row);
    let at = |m: Mat4| Answer::Point(vec3_f64(m.transform_point3(q)));
    let candidates = vec![
        Mistake::new(
            "order",
            at(slip.order),
            t.get("exercise_instances_point_order").to_owned(),
        ),
        Mistake::new(
            "rs_swapped",
            at(slip.rs_swapped),
            t.get("exercise_instances_point_rs_swapped").to_owned(),
        ),
        Mistake::new(
            "inverse_translation",
            at(slip.inverse_translation),
            t.get("exercise_instances_point_inverse_translation")
                .to_owned(),
        ),
        Mistake::new(
            "no_scale",
            at(translation(row.translation) * rotation(row.rotation_deg)),
            t.get("exercise_instances_point_no_scale").to_owned(),
        ),
    ];
    crate::exercise::keep_distinct(Problem {
        mistakes: candidates,
        ..problem
    })
}

/// Put T, R_z, R_y, R_x and S in the order of M = T·R_z·R_y·R_x·S.
fn chain(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let mut row = draw_row(&mut draw);
    // All three turns, so that their order shows.
    let picks = draw.shuffle(ANGLES.len());
    row.rotation_deg = Vec3::new(
        ANGLES[picks[0]] as f32,
        ANGLES[picks[1]] as f32,
        ANGLES[picks[2]] as f32,
    );
    let v = |v: Vec3| show_vector(&vec3_f64(v));
    let r = row.rotation_deg;
    let names = [
        ("T", format!("T{}", v(row.translation))),
        ("Rz", format!("R_z({}°)", show(f64::from(r.z)))),
        ("Ry", format!("R_y({}°)", show(f64::from(r.y)))),
        ("Rx", format!("R_x({}°)", show(f64::from(r.x)))),
        ("S", format!("S{}", v(row.scale))),
    ];
    let factors: Vec<String> = names.iter().map(|(_, n)| n.clone()).collect();
    let shown = draw
        .shuffle(factors.len())
        .into_iter()
        .map(|i| factors[i].clone())
        .collect();
    let mut args: Vec<(&str, String)> = names.to_vec();
    args.extend(row_args(t, &row));
    let problem = Problem {
        prompt: t.fill("exercise_instances_chain_prompt", &args),
        given: row_given(&row),
        expected: Expected::Order {
            factors: factors.clone(),
            shown,
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_instances_chain_hint_1").to_owned(),
            t.get("exercise_instances_chain_hint_2").to_owned(),
            t.get("exercise_instances_chain_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill("exercise_instances_chain_solution_1", &args),
            t.fill("exercise_instances_chain_solution_2", &args),
            t.fill("exercise_instances_chain_solution_3", &args),
        ],
        scene_state: unplaced_link(&row),
        solution_state: row_link(&row),
    };
    let pick = |order: [usize; 5]| order.iter().map(|&i| factors[i].clone()).collect();
    let candidates = vec![
        Mistake::new(
            "order",
            Answer::Order(pick([4, 3, 2, 1, 0])),
            t.get("exercise_instances_chain_order").to_owned(),
        ),
        Mistake::new(
            "rotation_order",
            Answer::Order(pick([0, 3, 2, 1, 4])),
            t.get("exercise_instances_chain_rotation_order").to_owned(),
        ),
        Mistake::new(
            "scale_last",
            Answer::Order(pick([4, 0, 1, 2, 3])),
            t.get("exercise_instances_chain_scale_last").to_owned(),
        ),
    ];
    crate::exercise::keep_distinct(Problem {
        mistakes: candidates,
        ..problem
    })
}

/// Where the car is in a state (x of its root node), by the lesson's rolling.
fn car_position(state: &str) -> Option<Vec<f64>> {
    let mut lesson = Instances::default();
    lesson.load_state(state);
    let x = lesson.car_x();
    x.is_finite().then(|| vec![f64::from(x)])
}

/// A state as the lesson writes it back (so that a slip is recognised in the live state).
fn canonical(state: &str) -> String {
    let mut lesson = Instances::default();
    lesson.load_state(state);
    lesson.state_query()
}

/// Turn the wheels so that the car rolls to a drawn place.
fn roll(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let radius: f64 = draw.pick(&[0.25, 0.4, 0.5, 0.75, 1.0]);
    let start = draw.stepped(-6.0, -2.0, 0.5);
    let distance = draw.stepped(1.0, 8.0, 0.5);
    let goal = start + distance;
    let radians = distance / radius;
    let tenths = |deg: f64| (deg * 10.0).round() / 10.0;
    let degrees = tenths(radians.to_degrees());
    let link =
        |angle: f64| format!("part=car&angle={angle}&play=0&r={radius}&model=tree&x0={start}");
    let args = [
        ("x0", show(start)),
        ("r", show(radius)),
        ("x", show(goal)),
        ("distance", show(distance)),
        ("rad", show(radians)),
        ("deg", show(degrees)),
    ];
    let problem = Problem {
        prompt: t.fill("exercise_instances_roll_prompt", &args),
        given: vec![
            ("x0".to_owned(), Given::Number(start)),
            ("r".to_owned(), Given::Number(radius)),
            ("x".to_owned(), Given::Number(goal)),
        ],
        expected: Expected::Place {
            measure: car_position,
            target: vec![goal],
            names: vec!["x".into()],
            tolerance: PLACE_TOLERANCE,
            marks: Vec::new(),
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_instances_roll_hint_1").to_owned(),
            t.fill("exercise_instances_roll_hint_2", &args),
            t.get("exercise_instances_roll_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill("exercise_instances_roll_solution_1", &args),
            t.fill("exercise_instances_roll_solution_2", &args),
        ],
        scene_state: link(0.0),
        solution_state: link(degrees),
    };
    let candidates = vec![
        Mistake::new(
            "degrees_as_radians",
            Answer::State(canonical(&link(tenths(radians)))),
            t.fill("exercise_instances_roll_degrees_as_radians", &args),
        ),
        Mistake::new(
            "diameter",
            Answer::State(canonical(&link(tenths((radians / 2.0).to_degrees())))),
            t.get("exercise_instances_roll_diameter").to_owned(),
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

    fn vector(problem: &Problem, name: &str) -> Vec<f64> {
        problem
            .given
            .iter()
            .find_map(|(n, g)| match g {
                Given::Vector(v) if n == name => Some(v.clone()),
                _ => None,
            })
            .unwrap_or_default()
    }

    /// R_z·R_y·R_x written out by hand (rows), angles in degrees.
    fn rotation_by_hand(deg: &[f64]) -> [[f64; 3]; 3] {
        let (x, y, z) = (
            deg[0].to_radians(),
            deg[1].to_radians(),
            deg[2].to_radians(),
        );
        let (cx, sx, cy, sy, cz, sz) = (x.cos(), x.sin(), y.cos(), y.sin(), z.cos(), z.sin());
        [
            [cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx],
            [sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx],
            [-sy, cy * sx, cy * cx],
        ]
    }

    #[test]
    fn every_exercise_passes_the_audit() {
        for spec in SPECS {
            crate::exercise::audit(spec, &mut super::super::Instances::default(), 1..=1000);
        }
    }

    #[test]
    fn the_matrix_is_t_r_s_written_out() {
        for seed in [1, 2, 3, 40, 600] {
            let problem = matrix(seed, text());
            let (s, r, d) = (
                vector(&problem, "s"),
                vector(&problem, "θ (°)"),
                vector(&problem, "d"),
            );
            let rot = rotation_by_hand(&r);
            // M = T·R·S: column j of R scaled by s_j, and d in column 4.
            let Answer::Matrix(rows) = problem.reference() else {
                panic!("not a matrix")
            };
            for i in 0..3 {
                for j in 0..3 {
                    let want = rot[i][j] * s[j];
                    assert!((rows[i][j] - want).abs() < 1e-5, "seed {seed}: {rows:?}");
                }
                assert!((rows[i][3] - d[i]).abs() < 1e-6);
            }
            assert_eq!(rows[3], vec![0.0, 0.0, 0.0, 1.0]);
        }
    }

    #[test]
    fn the_corner_is_scaled_then_turned_then_moved() {
        for seed in [1, 7, 77, 777] {
            let problem = point(seed, text());
            let (s, r, d, q) = (
                vector(&problem, "s"),
                vector(&problem, "θ (°)"),
                vector(&problem, "d"),
                vector(&problem, "q"),
            );
            let rot = rotation_by_hand(&r);
            let scaled = [q[0] * s[0], q[1] * s[1], q[2] * s[2]];
            let expected: Vec<f64> = (0..3)
                .map(|i| (0..3).map(|j| rot[i][j] * scaled[j]).sum::<f64>() + d[i])
                .collect();
            let Answer::Point(got) = problem.reference() else {
                panic!("not a point")
            };
            for (g, e) in got.iter().zip(&expected) {
                assert!((g - e).abs() < 1e-5, "seed {seed}: {got:?} vs {expected:?}");
            }
        }
    }

    #[test]
    fn the_chain_is_t_then_the_turns_z_y_x_then_s() {
        for seed in [1, 2, 99] {
            let problem = chain(seed, text());
            let Answer::Order(factors) = problem.reference() else {
                panic!("not an order")
            };
            let r = vector(&problem, "θ (°)");
            assert!(factors[0].starts_with("T("));
            assert_eq!(factors[1], format!("R_z({}°)", show(r[2])));
            assert_eq!(factors[2], format!("R_y({}°)", show(r[1])));
            assert_eq!(factors[3], format!("R_x({}°)", show(r[0])));
            assert!(factors[4].starts_with("S("));
        }
        // The order is the lesson's own: the product of the factors in it is M.
        let row = Instance {
            symbol: super::super::math::Symbol::Cone,
            scale: Vec3::new(2.0, 1.0, 0.5),
            rotation_deg: Vec3::new(30.0, 45.0, 60.0),
            translation: Vec3::new(1.0, 2.0, 3.0),
        };
        let product = Mat4::from_translation(row.translation)
            * Mat4::from_rotation_z(60f32.to_radians())
            * Mat4::from_rotation_y(45f32.to_radians())
            * Mat4::from_rotation_x(30f32.to_radians())
            * Mat4::from_scale(row.scale);
        assert!(product.abs_diff_eq(row.matrix(), 1e-5));
    }

    #[test]
    fn the_car_rolls_r_times_theta_to_the_goal() {
        for seed in [1, 2, 3, 50] {
            let problem = roll(seed, text());
            let number = |name: &str| {
                problem
                    .given
                    .iter()
                    .find_map(|(n, g)| match g {
                        Given::Number(x) if n == name => Some(*x),
                        _ => None,
                    })
                    .unwrap_or(f64::NAN)
            };
            let angle = problem
                .solution_state
                .split('&')
                .find_map(|kv| kv.strip_prefix("angle="))
                .and_then(|v| v.parse::<f64>().ok())
                .unwrap_or(f64::NAN);
            // x = x0 + r·θ, θ in radians.
            let x = number("x0") + number("r") * angle * std::f64::consts::PI / 180.0;
            assert!((x - number("x")).abs() < 0.01, "seed {seed}: {x}");
        }
    }
}
