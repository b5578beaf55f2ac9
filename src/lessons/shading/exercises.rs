//! The lesson's exercises: the diffuse term a point light gives a floor point (with its
//! attenuation), the specular term for given l, n and v, which shading mode a described
//! picture shows, and moving a light until the diffuse term at the picked point reaches a
//! value. References are the lesson's own reference of the shader (`phong.rs`,
//! `picked.rs`); the mistakes are the slips the lesson names (l not normalised, the
//! slide's 1/d, the half vector instead of r, …).

use glam::Vec3;

use super::phong::{phong, reflect};
use super::state::mode_key;
use super::Shading;
use crate::exercise::draw::{show, show_vector, Draw};
use crate::exercise::{Answer, Expected, Given, Kind, Mistake, Problem, Spec};
use crate::i18n::Text;
use crate::lesson::State;
use crate::scene::{Light, Material, ShadingMode};

pub(super) const SPECS: &[Spec] = &[
    Spec {
        id: "diffuse",
        kind: Kind::Point,
        title: "exercise_diffuse_title",
        make: diffuse,
    },
    Spec {
        id: "specular",
        kind: Kind::Point,
        title: "exercise_specular_title",
        make: specular,
    },
    Spec {
        id: "mode",
        kind: Kind::Choose,
        title: "exercise_mode_title",
        make: mode,
    },
    Spec {
        id: "place_light",
        kind: Kind::Place,
        title: "exercise_place_title",
        make: place_light,
    },
];

/// How close a typed term must be (relative above 1): three decimals.
const TOLERANCE: f64 = 0.002;
/// The smallest term asked for, so that the tolerance stays a small fraction of it.
const MIN_TERM: f64 = 0.1;
/// How close the placed light must bring the diffuse term.
const PLACE_TOLERANCE: f64 = 0.01;
/// From a floor point to the light: vectors with whole lengths (3, 5 or 7), above the floor.
const OFFSETS: [[f64; 3]; 16] = [
    [3.0, 4.0, 0.0],
    [-3.0, 4.0, 0.0],
    [0.0, 4.0, 3.0],
    [0.0, 4.0, -3.0],
    [4.0, 3.0, 0.0],
    [-4.0, 3.0, 0.0],
    [0.0, 3.0, 4.0],
    [0.0, 3.0, -4.0],
    [2.0, 2.0, 1.0],
    [-1.0, 2.0, 2.0],
    [2.0, 1.0, -2.0],
    [-2.0, 1.0, 2.0],
    [2.0, 6.0, 3.0],
    [-3.0, 6.0, 2.0],
    [6.0, 2.0, -3.0],
    [-2.0, 3.0, -6.0],
];
/// Unit vectors above a horizontal surface with short components.
const UNITS: [[f64; 3]; 13] = [
    [0.6, 0.8, 0.0],
    [-0.6, 0.8, 0.0],
    [0.0, 0.8, 0.6],
    [0.0, 0.8, -0.6],
    [0.8, 0.6, 0.0],
    [-0.8, 0.6, 0.0],
    [0.0, 0.6, 0.8],
    [0.0, 0.6, -0.8],
    [0.48, 0.6, 0.64],
    [-0.48, 0.6, -0.64],
    [0.36, 0.48, 0.8],
    [-0.36, 0.48, -0.8],
    [0.0, 1.0, 0.0],
];
const MODES: [ShadingMode; 4] = [
    ShadingMode::Unlit,
    ShadingMode::Flat,
    ShadingMode::Gouraud,
    ShadingMode::Phong,
];

fn v3(v: [f64; 3]) -> Vec3 {
    Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32)
}

fn numbers(v: Vec3) -> Vec<f64> {
    v.to_array().into_iter().map(f64::from).collect()
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// A number as a link writes it (ASCII minus).
fn link_number(v: f64) -> String {
    show(v).replace('−', "-")
}

fn link_vector(v: [f64; 3]) -> String {
    v.map(link_number).join(",")
}

/// Whether two lists of numbers agree the way the checker compares them, with a margin.
fn near(a: &[f64], b: &[f64], tolerance: f64) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| (x - y).abs() <= 2.0 * tolerance * y.abs().max(1.0))
}

/// The mistakes (as points) whose numbers differ from the reference and from every mistake
/// kept before.
fn distinct(reference: &[f64], candidates: Vec<(&'static str, Vec<f64>, String)>) -> Vec<Mistake> {
    let mut kept: Vec<Mistake> = Vec::new();
    for (id, numbers, feedback) in candidates {
        let earlier =
            |m: &Mistake| matches!(&m.answer, Answer::Point(k) if near(&numbers, k, TOLERANCE));
        if numbers.iter().all(|x| x.is_finite())
            && !near(&numbers, reference, TOLERANCE)
            && !kept.iter().any(earlier)
        {
            kept.push(Mistake {
                id,
                answer: Answer::Point(numbers),
                feedback,
            });
        }
    }
    kept
}

/// The lesson in a state (the exercises' own states read without warnings; a test checks).
fn lesson_at(state: &str) -> Shading {
    let mut lesson = Shading::default();
    lesson.load_state(state);
    lesson
}

/// Away from the sphere (at the origin, radius 1) and the cylinder (around x = 2.6,
/// z = −0.8, up to y = 0.8), so the light is drawn in the open.
fn in_the_open(p: [f64; 3]) -> bool {
    let from_sphere = dot(p, p).sqrt();
    let from_cylinder = (p[0] - 2.6).hypot(p[2] + 0.8);
    from_sphere > 1.6 && (from_cylinder > 1.8 || p[1] > 1.3)
}

/// The floor's height and diffuse colour, from the lesson's own objects.
fn floor() -> (f64, Vec3) {
    let floor = &Shading::default().objects()[1];
    (
        tidy(f64::from(floor.world_from_object.w_axis.y)),
        floor.diffuse,
    )
}

/// A number read from f32 constants, as it is written (four decimals).
fn tidy(x: f64) -> f64 {
    (x * 1e4).round() / 1e4
}

/// A colour's channels, as they are written.
fn tidy_colour(c: Vec3) -> Vec<f64> {
    numbers(c).into_iter().map(tidy).collect()
}

/// The numbers of a point light's diffuse term: f, l·n, d, and (P − p)_y (l·n before
/// normalising).
#[derive(Clone, Copy)]
struct Lambert {
    factor: f64,
    cosine: f64,
    distance: f64,
    rise: f64,
}

/// The diffuse term's mistakes, each computed with `by_formula(f, l·n)`.
fn diffuse_mistakes(
    t: Text,
    reference: &[f64],
    by_formula: impl Fn(f64, f64) -> Vec<f64>,
    n: Lambert,
) -> Vec<Mistake> {
    distinct(
        reference,
        vec![
            (
                "no_normalize",
                by_formula(n.factor, n.rise),
                t.get("exercise_diffuse_no_normalize").to_owned(),
            ),
            (
                "no_attenuation",
                by_formula(1.0, n.cosine),
                t.get("exercise_diffuse_no_attenuation").to_owned(),
            ),
            (
                "one_over_d",
                by_formula(1.0 / n.distance, n.cosine),
                t.get("exercise_diffuse_one_over_d").to_owned(),
            ),
            (
                "one_over_d_squared",
                by_formula(1.0 / (n.distance * n.distance), n.cosine),
                t.get("exercise_diffuse_one_over_d_squared").to_owned(),
            ),
            (
                "sign",
                vec![0.0; 3],
                t.get("exercise_diffuse_sign").to_owned(),
            ),
        ],
    )
}

/// A floor point, the offset to the light and its scale, the light's intensity and b: a
/// light in the open that lights the point well above the tolerance.
fn draw_point_light(
    draw: &mut Draw,
    floor_y: f64,
    kd: Vec3,
) -> ([f64; 3], [f64; 3], f64, f64, f64) {
    (0..64)
        .map(|_| {
            let point = [
                draw.stepped(-3.0, 2.5, 0.5) + 0.25,
                floor_y,
                draw.stepped(-3.0, 2.5, 0.5) + 0.25,
            ];
            let (offset, scale) = (draw.pick(&OFFSETS), draw.pick(&[0.5, 1.0]));
            let (intensity, b) = (
                draw.stepped(0.5, 1.5, 0.25),
                draw.pick(&[0.0, 0.1, 0.2, 0.5]),
            );
            (point, offset, scale, intensity, b)
        })
        .find(|(p, w, s, i, b)| {
            let length = dot(*w, *w).sqrt();
            let lit = i * w[1] / length / (1.0 + b * s * length);
            in_the_open([p[0] + s * w[0], p[1] + s * w[1], p[2] + s * w[2]])
                && lit * f64::from(kd.min_element()) >= MIN_TERM
        })
        .unwrap_or(([1.25, floor_y, 1.25], OFFSETS[0], 1.0, 1.0, 0.0))
}

/// The diffuse term a point light gives a floor point.
fn diffuse(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let (floor_y, kd) = floor();
    let (point, offset, scale, intensity, b) = draw_point_light(&mut draw, floor_y, kd);
    let light = [0, 1, 2].map(|i| tidy(point[i] + scale * offset[i]));
    let lights = format!(
        "l1=point&l1p={}&l1c={i},{i},{i}&l1k=1,{},0",
        link_vector(light),
        link_number(b),
        i = link_number(intensity),
    );
    let pick = format!(
        "pick=floor,{},{}",
        link_number(point[0]),
        link_number(point[2])
    );
    let solution_state = format!("{lights}&{pick}");
    // The numbers as a student works them out (the fallback, never needed on the floor).
    let distance = scale * dot(offset, offset).sqrt();
    let cosine = scale * offset[1] / distance;
    let factor = 1.0 / (1.0 + b * distance);
    let by_formula = |f: f64, lambert: f64| numbers(kd * (f * intensity * lambert) as f32);
    let reference = lesson_at(&solution_state).picked_point().map_or_else(
        || by_formula(factor, cosine),
        |at| numbers(at.terms.diffuse),
    );
    let mistakes = diffuse_mistakes(
        t,
        &reference,
        by_formula,
        Lambert {
            factor,
            cosine,
            distance,
            rise: scale * offset[1],
        },
    );
    let l = offset.map(|w| scale * w / distance);
    Problem {
        prompt: t.get("exercise_diffuse_prompt").to_owned(),
        given: vec![
            (
                t.get("exercise_given_point").to_owned(),
                Given::Vector(point.to_vec()),
            ),
            ("n".to_owned(), Given::Vector(vec![0.0, 1.0, 0.0])),
            (
                t.get("exercise_given_light_position").to_owned(),
                Given::Vector(light.to_vec()),
            ),
            ("I".to_owned(), Given::Vector(vec![intensity; 3])),
            ("k_d".to_owned(), Given::Vector(tidy_colour(kd))),
            ("(a, b, c)".to_owned(), Given::Vector(vec![1.0, b, 0.0])),
        ],
        expected: Expected::Point {
            value: reference.clone(),
            names: ["r", "g", "b"].map(str::to_owned).to_vec(),
            tolerance: TOLERANCE,
        },
        mistakes,
        hints: vec![
            t.get("exercise_diffuse_hint_1").to_owned(),
            t.get("exercise_diffuse_hint_2").to_owned(),
            t.get("exercise_diffuse_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill(
                "exercise_diffuse_solution_1",
                &[
                    ("to_light", show_vector(&offset.map(|w| scale * w))),
                    ("d", show(distance)),
                    ("l", show_vector(&l)),
                ],
            ),
            t.fill(
                "exercise_diffuse_solution_2",
                &[("cos", show(cosine)), ("f", show(factor))],
            ),
            t.fill(
                "exercise_diffuse_solution_3",
                &[("value", show_vector(&reference))],
            ),
        ],
        // The light is there, the picked point is still the sphere's.
        scene_state: format!("{lights}&pick=sphere,25,30"),
        solution_state,
    }
}

/// The specular term's mistakes, each computed with `term(cosine, power)` from n·h, r·v
/// and l·v.
fn specular_mistakes(
    t: Text,
    reference: &[f64],
    term: impl Fn(f64, f64) -> Vec<f64>,
    [n_dot_h, r_dot_v, l_dot_v]: [f64; 3],
    alpha: f64,
) -> Vec<Mistake> {
    distinct(
        reference,
        vec![
            (
                "half_vector",
                term(n_dot_h, alpha),
                t.get("exercise_specular_half_vector").to_owned(),
            ),
            (
                "no_power",
                term(r_dot_v, 1.0),
                t.get("exercise_specular_no_power").to_owned(),
            ),
            (
                "l_for_r",
                term(l_dot_v, alpha),
                t.get("exercise_specular_l_for_r").to_owned(),
            ),
            (
                "sign",
                vec![0.0],
                t.get("exercise_specular_sign").to_owned(),
            ),
        ],
    )
}

/// l, v, k_s, I and α of a highlight well above the tolerance (n = (0, 1, 0)).
fn draw_highlight(draw: &mut Draw) -> ([f64; 3], [f64; 3], f64, f64, f64) {
    let mirror = |l: [f64; 3]| [-l[0], l[1], -l[2]];
    (0..256)
        .map(|_| {
            (
                draw.pick(&UNITS),
                draw.pick(&UNITS),
                draw.pick(&[0.5, 0.6, 0.8, 1.0]),
                draw.pick(&[0.5, 0.8, 1.0, 1.2, 1.5]),
                draw.pick(&[2.0, 3.0, 4.0, 5.0, 8.0, 10.0, 16.0]),
            )
        })
        .find(|(l, v, ks, i, alpha)| {
            let r_dot_v = dot(mirror(*l), *v);
            l != v && r_dot_v > 0.0 && ks * i * r_dot_v.powf(*alpha) >= MIN_TERM
        })
        .unwrap_or((UNITS[0], UNITS[2], 1.0, 1.0, 2.0))
}

/// The specular term for given unit l, n and v.
fn specular(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let n = [0.0, 1.0, 0.0];
    let (l, v, ks, intensity, alpha) = draw_highlight(&mut draw);
    let material = Material {
        ambient: Vec3::ZERO,
        diffuse: Vec3::ZERO,
        specular: Vec3::splat(ks as f32),
        shininess: alpha as f32,
        opacity: 1.0,
        shading: ShadingMode::Phong,
        grid_spacing: 0.0,
    };
    let terms = phong(
        v3(n),
        v3(n),
        v3(v).extend(0.0),
        &material,
        &[Light::directional(v3(l), Vec3::splat(intensity as f32))],
        Vec3::ZERO,
    );
    let reference = vec![f64::from(terms.specular.x)];
    let r = reflect(-v3(l), v3(n));
    let r_dot_v = f64::from(r.dot(v3(v)));
    let term = |cosine: f64, power: f64| vec![ks * intensity * cosine.max(0.0).powf(power)];
    let half = {
        let sum = [l[0] + v[0], l[1] + v[1], l[2] + v[2]];
        let length = dot(sum, sum).sqrt();
        sum.map(|x| x / length)
    };
    let mistakes = specular_mistakes(
        t,
        &reference,
        term,
        [dot(n, half), r_dot_v, dot(l, v)],
        alpha,
    );
    // The lesson's camera looks from about v (at the view's distance the eye is near, so
    // the lesson's own v differs a little from the exercise's).
    let yaw = v[0].atan2(v[2]).to_degrees();
    let pitch = v[1].asin().to_degrees().min(89.0);
    let state = format!(
        "ks={k},{k},{k}&alpha={}&l1=dir&l1d={}&l1c={i},{i},{i}&yaw={:.1}&pitch={:.1}",
        link_number(alpha),
        link_vector(l),
        yaw,
        pitch,
        k = link_number(ks),
        i = link_number(intensity),
    );
    Problem {
        prompt: t.get("exercise_specular_prompt").to_owned(),
        given: vec![
            ("n".to_owned(), Given::Vector(n.to_vec())),
            ("l".to_owned(), Given::Vector(l.to_vec())),
            ("v".to_owned(), Given::Vector(v.to_vec())),
            ("k_s".to_owned(), Given::Number(ks)),
            ("I".to_owned(), Given::Number(intensity)),
            ("α".to_owned(), Given::Number(alpha)),
        ],
        expected: Expected::Point {
            value: reference.clone(),
            names: vec![t.get("exercise_specular_name").to_owned()],
            tolerance: TOLERANCE,
        },
        mistakes,
        hints: vec![
            t.get("exercise_specular_hint_1").to_owned(),
            t.get("exercise_specular_hint_2").to_owned(),
            t.get("exercise_specular_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill(
                "exercise_specular_solution_1",
                &[
                    ("l_dot_n", show(dot(l, n))),
                    ("r", show_vector(&numbers(r))),
                ],
            ),
            t.fill(
                "exercise_specular_solution_2",
                &[("r_dot_v", show(r_dot_v)), ("alpha", show(alpha))],
            ),
            t.fill(
                "exercise_specular_solution_3",
                &[("value", show(reference[0]))],
            ),
        ],
        scene_state: format!("{state}&pick=sphere,25,30"),
        solution_state: format!("{state}&pick=sphere,90,0"),
    }
}

/// The catalog keys of a mode's description and of why an option is or is not it.
fn mode_texts(mode: ShadingMode) -> (&'static str, &'static str) {
    match mode {
        ShadingMode::Unlit => ("exercise_mode_picture_color", "exercise_mode_why_color"),
        ShadingMode::Flat => ("exercise_mode_picture_flat", "exercise_mode_why_flat"),
        ShadingMode::Gouraud => ("exercise_mode_picture_gouraud", "exercise_mode_why_gouraud"),
        ShadingMode::Phong => ("exercise_mode_picture_phong", "exercise_mode_why_phong"),
    }
}

fn mode_code(mode: ShadingMode) -> &'static str {
    match mode {
        ShadingMode::Unlit => "color",
        ShadingMode::Flat => "flat",
        ShadingMode::Gouraud => "gouraud",
        ShadingMode::Phong => "phong",
    }
}

/// Which shading mode a described picture of a coarse sphere shows.
fn mode(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let answer = draw.pick(&MODES);
    let level = draw.int(1, 2);
    let shown: Vec<ShadingMode> = draw
        .shuffle(MODES.len())
        .into_iter()
        .map(|i| MODES[i])
        .collect();
    let correct = shown.iter().position(|m| *m == answer).unwrap_or(0);
    let other = if answer == ShadingMode::Unlit {
        ShadingMode::Phong
    } else {
        ShadingMode::Unlit
    };
    Problem {
        prompt: t.fill(
            "exercise_mode_prompt",
            &[
                ("level", level.to_string()),
                ("picture", t.get(mode_texts(answer).0).to_owned()),
            ],
        ),
        given: Vec::new(),
        expected: Expected::Choose {
            options: shown
                .iter()
                .map(|m| t.get(mode_key(*m)).to_owned())
                .collect(),
            correct,
            explanations: shown
                .iter()
                .map(|m| t.get(mode_texts(*m).1).to_owned())
                .collect(),
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_mode_hint_1").to_owned(),
            t.get("exercise_mode_hint_2").to_owned(),
        ],
        solution: vec![
            t.get(mode_texts(answer).1).to_owned(),
            t.get("exercise_mode_solution").to_owned(),
        ],
        scene_state: format!("level={level}&mode={}", mode_code(other)),
        solution_state: format!("level={level}&mode={}", mode_code(answer)),
    }
}

/// The red channel of the diffuse term at the lesson's picked point (`None` where the pick
/// misses its surface).
fn measure_diffuse(state: &str) -> Option<Vec<f64>> {
    let at = lesson_at(state).picked_point()?;
    Some(vec![f64::from(at.terms.diffuse.x)])
}

/// Move the point light until the diffuse term at a picked floor point reaches a value.
fn place_light(seed: u32, t: Text) -> Problem {
    let mut draw = Draw::new(seed);
    let (floor_y, kd) = floor();
    let cosine: f64 = draw.pick(&[0.5, 0.6, 0.8, 1.0]);
    let intensity = draw.pick(&[0.8, 1.0, 1.2]);
    let sine = (1.0 - cosine * cosine).sqrt();
    let light_at = |p: [f64; 3], side: [f64; 2], up: f64, across: f64| {
        [p[0] + across * side[0], p[1] + up, p[2] + across * side[1]]
            .map(|x| (x * 100.0).round() / 100.0)
    };
    let sides = [[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]];
    let (point, side) = (0..64)
        .map(|_| {
            let point = [
                draw.stepped(-3.5, 3.0, 0.5) + 0.25,
                floor_y,
                draw.stepped(-3.5, 3.0, 0.5) + 0.25,
            ];
            (point, draw.pick(&sides))
        })
        .find(|(p, side)| {
            in_the_open(light_at(*p, *side, 4.0 * cosine, 4.0 * sine))
                && in_the_open(light_at(*p, [-side[0], -side[1]], 0.5, 3.5))
        })
        .unwrap_or(([-2.25, floor_y, 2.25], sides[0]));
    let goal = light_at(point, side, 4.0 * cosine, 4.0 * sine);
    let start = light_at(point, [-side[0], -side[1]], 0.5, 3.5);
    let target = tidy(f64::from(kd.x) * intensity * cosine);
    let rest = format!(
        "l1c={i},{i},{i}&l1k=1,0,0&pick=floor,{},{}",
        link_number(point[0]),
        link_number(point[2]),
        i = link_number(intensity),
    );
    Problem {
        prompt: t.fill(
            "exercise_place_prompt",
            &[("target", show(target)), ("point", show_vector(&point))],
        ),
        given: vec![
            (
                t.get("exercise_given_point").to_owned(),
                Given::Vector(point.to_vec()),
            ),
            ("k_d".to_owned(), Given::Vector(tidy_colour(kd))),
            ("I".to_owned(), Given::Vector(vec![intensity; 3])),
            (
                t.get("exercise_given_goal").to_owned(),
                Given::Number(target),
            ),
        ],
        expected: Expected::Place {
            measure: measure_diffuse,
            target: vec![target],
            names: vec![t.get("exercise_place_name").to_owned()],
            tolerance: PLACE_TOLERANCE,
            marks: Vec::new(),
        },
        mistakes: Vec::new(),
        hints: vec![
            t.get("exercise_place_hint_1").to_owned(),
            t.fill(
                "exercise_place_hint_2",
                &[
                    ("cos", show(cosine)),
                    ("kd", show(tidy(f64::from(kd.x)))),
                    ("i", show(intensity)),
                ],
            ),
            t.get("exercise_place_hint_3").to_owned(),
        ],
        solution: vec![
            t.fill(
                "exercise_place_solution_1",
                &[
                    ("cos", show(cosine)),
                    ("angle", show(cosine.acos().to_degrees())),
                ],
            ),
            t.fill(
                "exercise_place_solution_2",
                &[("light", show_vector(&goal))],
            ),
        ],
        scene_state: format!("l1=point&l1p={}&{rest}", link_vector(start)),
        solution_state: format!("l1=point&l1p={}&{rest}", link_vector(goal)),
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
            audit(spec, &mut super::super::Shading::default(), 1..=1000);
        }
    }

    fn vector(given: &Given) -> Vec<f64> {
        let Given::Vector(v) = given else {
            panic!("a vector")
        };
        v.clone()
    }

    #[test]
    fn the_diffuse_term_is_the_closed_form() {
        for seed in [1, 2, 3, 400] {
            let problem = diffuse(seed, text());
            let [p, _, light, i, kd, k] = [0, 1, 2, 3, 4, 5].map(|j| vector(&problem.given[j].1));
            // l = (P − p)/|P − p|, n = (0, 1, 0): l·n = (P_y − p_y)/d.
            let to: Vec<f64> = light.iter().zip(&p).map(|(a, b)| a - b).collect();
            let d = (to[0] * to[0] + to[1] * to[1] + to[2] * to[2]).sqrt();
            let f = 1.0 / (k[0] + k[1] * d + k[2] * d * d);
            let Expected::Point { value, .. } = &problem.expected else {
                panic!("a point")
            };
            for c in 0..3 {
                let by_hand = f * i[c] * kd[c] * (to[1] / d).max(0.0);
                assert!((value[c] - by_hand).abs() < 1e-4, "seed {seed}: {value:?}");
            }
        }
        // A fixed case: the light 3 across and 4 up, d = 5, l·n = 0.8; b = 0.2 gives f = 1/2.
        let (d, b): (f64, f64) = (5.0, 0.2);
        assert!((0.8 * 0.55 / (1.0 + b * d) - 0.22).abs() < 1e-12);
    }

    #[test]
    fn the_specular_term_is_the_closed_form() {
        for seed in [1, 9, 31, 600] {
            let problem = specular(seed, text());
            let (l, v) = (vector(&problem.given[1].1), vector(&problem.given[2].1));
            let [Given::Number(ks), Given::Number(i), Given::Number(alpha)] =
                [3, 4, 5].map(|j| problem.given[j].1.clone())
            else {
                panic!("numbers")
            };
            // n = (0, 1, 0): r = 2(l·n)n − l = (−l_x, l_y, −l_z).
            let r_dot_v = -l[0] * v[0] + l[1] * v[1] - l[2] * v[2];
            let by_hand = ks * i * r_dot_v.max(0.0).powf(alpha);
            let Expected::Point { value, .. } = &problem.expected else {
                panic!("a point")
            };
            assert!(
                (value[0] - by_hand).abs() < 1e-4,
                "seed {seed}: {value:?} vs {by_hand}"
            );
        }
    }

    #[test]
    fn the_mode_answer_is_the_mode_described() {
        for seed in 1..=30 {
            let problem = mode(seed, text());
            let Expected::Choose {
                options, correct, ..
            } = &problem.expected
            else {
                panic!("a choice")
            };
            let answer = problem
                .solution_state
                .rsplit('=')
                .next()
                .unwrap_or_default();
            let name = text().get(match answer {
                "color" => "mode_color",
                "flat" => "mode_flat",
                "gouraud" => "mode_gouraud",
                _ => "mode_phong",
            });
            assert_eq!(options[*correct], name);
            assert!(!problem.scene_state.ends_with(answer));
        }
    }

    #[test]
    fn the_placed_light_reaches_the_goal_by_the_cosine() {
        for seed in [1, 2, 50] {
            let problem = place_light(seed, text());
            let Expected::Place { target, .. } = &problem.expected else {
                panic!("a place")
            };
            let (Some(start), Some(end)) = (
                measure_diffuse(&problem.scene_state),
                measure_diffuse(&problem.solution_state),
            ) else {
                panic!("defined")
            };
            assert!((start[0] - target[0]).abs() > 0.05);
            assert!((end[0] - target[0]).abs() < 0.005);
        }
        // Written out: light 2.4 across and 3.2 up from the point, l·n = 3.2/4 = 0.8, I = 1:
        // diffuse red = 0.55 · 0.8 = 0.44.
        let Some(red) =
            measure_diffuse("l1=point&l1p=2.65,2,0.25&l1c=1,1,1&l1k=1,0,0&pick=floor,0.25,0.25")
        else {
            panic!("defined")
        };
        assert!((red[0] - 0.44).abs() < 1e-4, "{red:?}");
    }
}
