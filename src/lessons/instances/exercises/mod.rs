//! The lesson's exercises (see [`crate::exercise`]): a row's instance matrix M = T·R·S,
//! where a symbol's vertex lands, the order of T·R_z·R_y·R_x·S, and rolling the car without
//! slipping to a given place, in the lesson itself.

use glam::{Mat4, Vec3};

use super::math::{rotation, scale, translation, Instance, SYMBOLS};
use super::state::{Model, Part};
use super::Instances;
use crate::exercise::numbers::{rows4, show, show_vector, transposed};
use crate::exercise::seeded::Seeded;
use crate::exercise::{Answer, Expected, Given, Kind, Problem, Spec, Texts, TYPED_BY_HAND};
use crate::lesson::State;

pub(super) const SPECS: &[Spec] = &[
    Spec::new("instances_matrix", Kind::Matrix, matrix),
    Spec::new("instances_point", Kind::Point, point),
    Spec::new("instances_chain", Kind::Order, chain),
    Spec::new("instances_roll", Kind::Place, roll),
];

/// How close the rolled car must come to its goal.
const PLACE_TOLERANCE: f64 = 0.01;
/// Angles a student turns by hand.
const ANGLES: [f64; 7] = [90.0, -90.0, 180.0, 30.0, 60.0, 45.0, -45.0];

fn vec3_f64(v: Vec3) -> Vec<f64> {
    v.as_dvec3().to_array().to_vec()
}

/// A table row from the seed: a non-uniform scale on a half-unit grid, a turn about one axis
/// by an angle from [`ANGLES`], a translation on a half-unit grid — drawn again until the
/// order of R and S shows (see [`order_shows`]).
fn draw_row(seeded: &mut Seeded) -> Instance {
    seeded
        .attempt(|seeded| Some(draw_any_row(seeded)).filter(order_shows))
        .unwrap_or(Instance {
            symbol: SYMBOLS[0].1,
            scale: Vec3::new(2.0, 1.0, 1.0),
            rotation_deg: Vec3::new(0.0, 0.0, 90.0),
            translation: Vec3::new(1.0, 0.0, 0.0),
        })
}

/// Whether T·S·R differs clearly from T·R·S: R·S = S·R when the scale is equal in the
/// rotation's plane or the turn is by 180°, and then the lesson's point — the order matters
/// with a non-uniform scale — would not show.
fn order_shows(row: &Instance) -> bool {
    let slip = slips(row);
    (row.matrix() - slip.rs_swapped)
        .to_cols_array()
        .iter()
        .any(|d| d.abs() > 0.2)
}

fn draw_any_row(seeded: &mut Seeded) -> Instance {
    let symbol = seeded.pick(&SYMBOLS).1;
    let s = Vec3::new(
        seeded.stepped(0.5, 3.0, 0.5) as f32,
        seeded.stepped(0.5, 3.0, 0.5) as f32,
        seeded.stepped(0.5, 3.0, 0.5) as f32,
    );
    let mut rotation_deg = Vec3::ZERO;
    rotation_deg[seeded.int(0, 2) as usize] = seeded.pick(&ANGLES) as f32;
    let translation = Vec3::new(
        seeded.away_from_zero(-3.0, 3.0, 0.5, 0.5) as f32,
        seeded.stepped(-3.0, 3.0, 0.5) as f32,
        seeded.stepped(-3.0, 3.0, 0.5) as f32,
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
    link(Instances {
        part: Part::Table,
        rows: vec![*row],
        selected: 0,
        ..Instances::default()
    })
}

fn link(mut lesson: Instances) -> String {
    lesson.settle();
    lesson.state_query()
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

fn row_args(t: &Texts, row: &Instance) -> Vec<(&'static str, String)> {
    let symbol = t.lesson(&format!("symbol_{}", row.symbol.name()));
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
fn matrix(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let row = draw_row(&mut seeded);
    let rows = rows4(&row.matrix());
    let r = rows4(&rotation(row.rotation_deg));
    let args = row_args(t, &row);
    t.set_all(args);
    t.set("rs", show_vector(&r[0][..3]));
    t.set("rs2", show_vector(&r[1][..3]));
    t.set("rs3", show_vector(&r[2][..3]));
    t.set("m1", show_vector(&rows[0]));
    t.set("m2", show_vector(&rows[1]));
    t.set("m3", show_vector(&rows[2]));
    let slip = slips(&row);
    let candidates = vec![
        t.mistake("transposed", Answer::Matrix(transposed(&rows))),
        t.mistake("order", Answer::Matrix(rows4(&slip.order))),
        t.concept("rs_swapped", Answer::Matrix(rows4(&slip.rs_swapped))),
        t.mistake(
            "inverse_translation",
            Answer::Matrix(rows4(&slip.inverse_translation)),
        ),
        t.mistake(
            "degrees_as_radians",
            Answer::Matrix(rows4(&slip.degrees_as_radians)),
        ),
    ];
    Problem {
        mistakes: candidates,
        scene_state: unplaced_link(&row),
        solution_state: row_link(&row),
        ..t.problem(
            row_given(&row),
            Expected::matrix(rows.clone(), TYPED_BY_HAND),
        )
    }
}

/// Where a corner of the symbol's unit box lands: M·q.
fn point(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let row = draw_row(&mut seeded);
    // A corner where T·S·R and T·R·S land apart (one always does: the two matrices differ,
    // and the corners span the box).
    let corner = |seeded: &mut Seeded| {
        Vec3::new(
            seeded.pick(&[-0.5, 0.5]),
            seeded.pick(&[-0.5, 0.5]),
            seeded.pick(&[-0.5, 0.5]),
        )
    };
    let apart = |q: &Vec3| {
        let swapped = slips(&row).rs_swapped.transform_point3(*q);
        (row.matrix().transform_point3(*q) - swapped)
            .abs()
            .max_element()
            > 0.1
    };
    let q = seeded
        .attempt(|seeded| Some(corner(seeded)).filter(apart))
        .unwrap_or(Vec3::splat(0.5));
    let m = row.matrix();
    let scaled = scale(row.scale).transform_point3(q);
    let turned = (rotation(row.rotation_deg) * scale(row.scale)).transform_point3(q);
    let landed = m.transform_point3(q);
    let args = row_args(t, &row);
    t.set_all(args);
    t.set_all([
        ("q", show_vector(&vec3_f64(q))),
        ("scaled", show_vector(&vec3_f64(scaled))),
        ("turned", show_vector(&vec3_f64(turned))),
        ("landed", show_vector(&vec3_f64(landed))),
    ]);
    let mut given = row_given(&row);
    given.push(("q".to_owned(), Given::Vector(vec3_f64(q))));
    let slip = slips(&row);
    let at = |m: Mat4| Answer::Point(vec3_f64(m.transform_point3(q)));
    let candidates = vec![
        t.mistake("order", at(slip.order)),
        t.concept("rs_swapped", at(slip.rs_swapped)),
        t.mistake("inverse_translation", at(slip.inverse_translation)),
        t.mistake(
            "no_scale",
            at(translation(row.translation) * rotation(row.rotation_deg)),
        ),
    ];
    Problem {
        mistakes: candidates,
        scene_state: unplaced_link(&row),
        solution_state: row_link(&row),
        ..t.problem(
            given,
            Expected::point(vec3_f64(landed), &["x", "y", "z"], TYPED_BY_HAND),
        )
    }
}

/// Put T, R_z, R_y, R_x and S in the order of M = T·R_z·R_y·R_x·S.
fn chain(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let mut row = draw_row(&mut seeded);
    // All three turns, so that their order shows.
    let picks = seeded.shuffle(ANGLES.len());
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
    let expected = Expected::order(factors.clone(), &mut seeded);
    t.set_all(names.clone());
    let args = row_args(t, &row);
    t.set_all(args);
    let pick = |order: [usize; 5]| order.iter().map(|&i| factors[i].clone()).collect();
    let candidates = vec![
        t.concept("order", Answer::Order(pick([4, 3, 2, 1, 0]))),
        t.mistake("rotation_order", Answer::Order(pick([0, 3, 2, 1, 4]))),
        t.mistake("scale_last", Answer::Order(pick([4, 0, 1, 2, 3]))),
    ];
    Problem {
        mistakes: candidates,
        scene_state: unplaced_link(&row),
        solution_state: row_link(&row),
        ..t.problem(row_given(&row), expected)
    }
}

/// Where the car is in a state (x of its root node), by the lesson's rolling.
fn car_position(state: &str) -> Option<Vec<f64>> {
    let mut lesson = Instances::default();
    lesson.load_state(state);
    let x = lesson.car_x();
    x.is_finite().then(|| vec![f64::from(x)])
}

/// Turn the wheels so that the car rolls to a drawn place.
fn roll(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let radius: f64 = seeded.pick(&[0.25, 0.4, 0.5, 0.75, 1.0]);
    let start = seeded.stepped(-6.0, -2.0, 0.5);
    let distance = seeded.stepped(1.0, 8.0, 0.5);
    let goal = start + distance;
    let radians = distance / radius;
    let tenths = |deg: f64| (deg * 10.0).round() / 10.0;
    let degrees = tenths(radians.to_degrees());
    let link = |angle: f64| {
        link(Instances {
            part: Part::Car,
            wheel_angle_deg: angle as f32,
            playing: false,
            wheel_radius: radius as f32,
            model: Model::Tree,
            start_x: start as f32,
            ..Instances::default()
        })
    };
    t.set_all([
        ("x0", show(start)),
        ("r", show(radius)),
        ("x", show(goal)),
        ("distance", show(distance)),
        ("rad", show(radians)),
        ("deg", show(degrees)),
    ]);
    let candidates = vec![
        t.concept("degrees_as_radians", Answer::State(link(tenths(radians)))),
        t.mistake(
            "diameter",
            Answer::State(link(tenths((radians / 2.0).to_degrees()))),
        ),
    ];
    Problem {
        mistakes: candidates,
        scene_state: link(0.0),
        solution_state: link(degrees),
        ..t.problem(
            vec![
                Given::number("x0", start),
                Given::number("r", radius),
                Given::number("x", goal),
            ],
            Expected::Place {
                measure: car_position,
                target: vec![goal],
                names: vec!["x".into()],
                tolerance: PLACE_TOLERANCE,
                marks: Vec::new(),
            },
        )
    }
}

#[cfg(test)]
mod tests;
