//! Moving a light until the diffuse term at a picked floor point reaches a value (a goal
//! on the lesson's own state).

use super::{
    floor, in_the_open, lesson_at, link, on_floor, point_light, tidy, tidy_colour, PLACE_TOLERANCE,
};
use crate::exercise::numbers::{show, show_vector};
use crate::exercise::seeded::Seeded;
use crate::exercise::{Expected, Given, Problem, Texts};

/// The red channel of the diffuse term at the lesson's picked point (`None` where the pick
/// misses its surface).
pub(super) fn measure_diffuse(state: &str) -> Option<Vec<f64>> {
    let at = lesson_at(state).picked_point()?;
    Some(vec![f64::from(at.terms.diffuse.x)])
}

/// Move the point light until the diffuse term at a picked floor point reaches a value.
pub(super) fn place_light(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let (floor_y, kd) = floor();
    let cosine: f64 = seeded.pick(&[0.5, 0.6, 0.8, 1.0]);
    let intensity = seeded.pick(&[0.8, 1.0, 1.2]);
    let sine = (1.0 - cosine * cosine).sqrt();
    let light_at = |p: [f64; 3], side: [f64; 2], up: f64, across: f64| {
        [p[0] + across * side[0], p[1] + up, p[2] + across * side[1]]
            .map(|x| (x * 100.0).round() / 100.0)
    };
    let sides = [[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]];
    let (point, side) = seeded
        .attempt(|seeded| {
            let point = [
                seeded.stepped(-3.5, 3.0, 0.5) + 0.25,
                floor_y,
                seeded.stepped(-3.5, 3.0, 0.5) + 0.25,
            ];
            let side = seeded.pick(&sides);
            (in_the_open(light_at(point, side, 4.0 * cosine, 4.0 * sine))
                && in_the_open(light_at(point, [-side[0], -side[1]], 0.5, 3.5)))
            .then_some((point, side))
        })
        .unwrap_or(([-2.25, floor_y, 2.25], sides[0]));
    let goal = light_at(point, side, 4.0 * cosine, 4.0 * sine);
    let start = light_at(point, [-side[0], -side[1]], 0.5, 3.5);
    let target = tidy(f64::from(kd.x) * intensity * cosine);
    t.set_all([
        ("target", show(target)),
        ("point", show_vector(&point)),
        ("cos", show(cosine)),
        ("kd", show(tidy(f64::from(kd.x)))),
        ("i", show(intensity)),
        ("angle", show(cosine.acos().to_degrees())),
        ("light", show_vector(&goal)),
    ]);
    Problem {
        scene_state: link(point_light(start, intensity, 0.0), on_floor(point), |_| {}),
        solution_state: link(point_light(goal, intensity, 0.0), on_floor(point), |_| {}),
        ..t.problem(
            vec![
                (
                    t.lesson("exercise_given_point"),
                    Given::Vector(point.to_vec()),
                ),
                ("k_d".to_owned(), Given::Vector(tidy_colour(kd))),
                ("I".to_owned(), Given::Vector(vec![intensity; 3])),
                (t.lesson("exercise_given_goal"), Given::Number(target)),
            ],
            Expected::Place {
                measure: measure_diffuse,
                target: vec![target],
                names: vec![t.part("name")],
                tolerance: PLACE_TOLERANCE,
                marks: Vec::new(),
            },
        )
    }
}
