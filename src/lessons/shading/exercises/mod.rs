//! The lesson's exercises: the diffuse term a point light gives a floor point (with its
//! attenuation), the specular term for given l, n and v, which shading mode a described
//! picture shows, and moving a light until the diffuse term at the picked point reaches a
//! value. References are the lesson's own reference of the shader (`phong.rs`,
//! `picked.rs`); the mistakes are the slips the lesson names (l not normalised, the
//! slide's 1/d, the half vector instead of r, …).

use glam::{DVec3, Vec3};

use super::lights::{LightKind, LightSetting};
use super::phong::{phong, reflect};
use super::picked::Picked;
use super::state::mode_key;
use super::Shading;
use crate::exercise::numbers::{show, show_vector};
use crate::exercise::seeded::Seeded;
use crate::exercise::{Answer, Expected, Given, Kind, Problem, Spec, Texts};
use crate::lesson::State;
use crate::scene::{Light, Material, ShadingMode};

mod place_light;

pub(super) const SPECS: &[Spec] = &[
    Spec::new("diffuse", Kind::Point, diffuse),
    Spec::new("specular", Kind::Point, specular),
    Spec::new("mode", Kind::Choose, mode),
    Spec::new("place_light", Kind::Place, place_light::place_light),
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
    DVec3::from(v).as_vec3()
}

fn numbers(v: Vec3) -> Vec<f64> {
    v.as_dvec3().to_array().to_vec()
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    DVec3::from(a).dot(DVec3::from(b))
}

/// The lesson in a state (the exercises' own states read without warnings; a test checks).
fn lesson_at(state: &str) -> Shading {
    let mut lesson = Shading::default();
    lesson.load_state(state);
    lesson
}

/// The lesson's link with one light, the point picked at `picked` and what `change` sets.
fn link(light: LightSetting, picked: Picked, change: impl FnOnce(&mut Shading)) -> String {
    let mut lesson = Shading {
        lights: vec![light],
        picked,
        ..Shading::default()
    };
    change(&mut lesson);
    lesson.settle();
    lesson.state_query()
}

/// A point light at `position` of intensity `intensity` (white) with attenuation (1, b, 0).
fn point_light(position: [f64; 3], intensity: f64, b: f64) -> LightSetting {
    LightSetting {
        position: v3(position),
        color: Vec3::splat(intensity as f32),
        attenuation: Vec3::new(1.0, b as f32, 0.0),
        ..LightSetting::new(LightKind::Point)
    }
}

/// The point picked on the floor at (x, z).
fn on_floor(point: [f64; 3]) -> Picked {
    Picked::Floor {
        x: point[0] as f32,
        z: point[2] as f32,
    }
}

/// The picked point a fresh lesson starts with (on the sphere).
fn default_pick() -> Picked {
    Shading::default().picked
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

/// A floor point, the offset to the light and its scale, the light's intensity and b: a
/// light in the open that lights the point well above the tolerance.
fn draw_point_light(
    seeded: &mut Seeded,
    floor_y: f64,
    kd: Vec3,
) -> ([f64; 3], [f64; 3], f64, f64, f64) {
    seeded
        .attempt(|seeded| {
            let point = [
                seeded.stepped(-3.0, 2.5, 0.5) + 0.25,
                floor_y,
                seeded.stepped(-3.0, 2.5, 0.5) + 0.25,
            ];
            let (w, s) = (seeded.pick(&OFFSETS), seeded.pick(&[0.5, 1.0]));
            let (i, b) = (
                seeded.stepped(0.5, 1.5, 0.25),
                seeded.pick(&[0.0, 0.1, 0.2, 0.5]),
            );
            let length = dot(w, w).sqrt();
            let lit = i * w[1] / length / (1.0 + b * s * length);
            let open = in_the_open([
                point[0] + s * w[0],
                point[1] + s * w[1],
                point[2] + s * w[2],
            ]);
            (open && lit * f64::from(kd.min_element()) >= MIN_TERM).then_some((point, w, s, i, b))
        })
        .unwrap_or(([1.25, floor_y, 1.25], OFFSETS[0], 1.0, 1.0, 0.0))
}

/// The diffuse term a point light gives a floor point.
fn diffuse(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let (floor_y, kd) = floor();
    let (point, offset, scale, intensity, b) = draw_point_light(&mut seeded, floor_y, kd);
    let light = [0, 1, 2].map(|i| tidy(point[i] + scale * offset[i]));
    let solution_state = link(point_light(light, intensity, b), on_floor(point), |_| {});
    // The numbers as a student works them out (the fallback, never needed on the floor).
    let distance = scale * dot(offset, offset).sqrt();
    let cosine = scale * offset[1] / distance;
    let factor = 1.0 / (1.0 + b * distance);
    let by_formula =
        |f: f64, lambert: f64| Answer::Point(numbers(kd * (f * intensity * lambert) as f32));
    let reference = match lesson_at(&solution_state).picked_point() {
        Some(at) => numbers(at.terms.diffuse),
        None => numbers(kd * (factor * intensity * cosine) as f32),
    };
    let l = offset.map(|w| scale * w / distance);
    Problem {
        mistakes: vec![
            t.concept("no_normalize", by_formula(factor, scale * offset[1])),
            t.mistake("no_attenuation", by_formula(1.0, cosine)),
            t.mistake("one_over_d", by_formula(1.0 / distance, cosine)),
            t.mistake(
                "one_over_d_squared",
                by_formula(1.0 / (distance * distance), cosine),
            ),
            t.mistake("sign", Answer::Point(vec![0.0; 3])),
        ],
        solution: vec![
            t.part_with(
                "solution_1",
                &[
                    ("to_light", show_vector(&offset.map(|w| scale * w))),
                    ("d", show(distance)),
                    ("l", show_vector(&l)),
                ],
            ),
            t.part_with("solution_2", &[("cos", show(cosine)), ("f", show(factor))]),
            t.part_with("solution_3", &[("value", show_vector(&reference))]),
        ],
        // The light is there, the picked point is still the sphere's.
        scene_state: link(point_light(light, intensity, b), default_pick(), |_| {}),
        solution_state,
        ..t.problem(
            vec![
                (
                    t.lesson("exercise_given_point"),
                    Given::Vector(point.to_vec()),
                ),
                ("n".to_owned(), Given::Vector(vec![0.0, 1.0, 0.0])),
                (
                    t.lesson("exercise_given_light_position"),
                    Given::Vector(light.to_vec()),
                ),
                ("I".to_owned(), Given::Vector(vec![intensity; 3])),
                ("k_d".to_owned(), Given::Vector(tidy_colour(kd))),
                ("(a, b, c)".to_owned(), Given::Vector(vec![1.0, b, 0.0])),
            ],
            Expected::point(reference.clone(), &["r", "g", "b"], TOLERANCE),
        )
    }
}

/// l, v, k_s, I and α of a highlight well above the tolerance (n = (0, 1, 0)).
fn draw_highlight(seeded: &mut Seeded) -> ([f64; 3], [f64; 3], f64, f64, f64) {
    let mirror = |l: [f64; 3]| [-l[0], l[1], -l[2]];
    (0..256)
        .map(|_| {
            (
                seeded.pick(&UNITS),
                seeded.pick(&UNITS),
                seeded.pick(&[0.5, 0.6, 0.8, 1.0]),
                seeded.pick(&[0.5, 0.8, 1.0, 1.2, 1.5]),
                seeded.pick(&[2.0, 3.0, 4.0, 5.0, 8.0, 10.0, 16.0]),
            )
        })
        .find(|(l, v, ks, i, alpha)| {
            let r_dot_v = dot(mirror(*l), *v);
            l != v && r_dot_v > 0.0 && ks * i * r_dot_v.powf(*alpha) >= MIN_TERM
        })
        .unwrap_or((UNITS[0], UNITS[2], 1.0, 1.0, 2.0))
}

/// The specular term for given unit l, n and v.
fn specular(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let n = [0.0, 1.0, 0.0];
    let (l, v, ks, intensity, alpha) = draw_highlight(&mut seeded);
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
    let term =
        |cosine: f64, power: f64| Answer::Point(vec![ks * intensity * cosine.max(0.0).powf(power)]);
    let sum = DVec3::from(l) + DVec3::from(v);
    let half = (sum / sum.length()).to_array();
    // The lesson's camera looks from about v (at the view's distance the eye is near, so
    // the lesson's own v differs a little from the exercise's).
    let tenths = |x: f64| ((x * 10.0).round() / 10.0) as f32;
    let (yaw, pitch) = (
        tenths(v[0].atan2(v[2]).to_degrees()),
        tenths(v[1].asin().to_degrees().min(89.0)),
    );
    let light = LightSetting {
        direction: v3(l),
        color: Vec3::splat(intensity as f32),
        ..LightSetting::new(LightKind::Directional)
    };
    let scene = |picked: Picked| {
        link(light, picked, |lesson| {
            lesson.ks = Vec3::splat(ks as f32);
            lesson.alpha = alpha as f32;
            (lesson.camera.yaw_deg, lesson.camera.pitch_deg) = (yaw, pitch);
        })
    };
    Problem {
        mistakes: vec![
            // An answer of 0 is most likely the sign slip (−r·v < 0 is cut to 0), so it
            // speaks first; l·v ≤ 0 gives 0 too in many seeds, and then both are said.
            t.concept("sign", Answer::Point(vec![0.0])),
            t.mistake("half_vector", term(dot(n, half), alpha)),
            t.mistake("no_power", term(r_dot_v, 1.0)),
            t.mistake("l_for_r", term(dot(l, v), alpha)),
        ],
        solution: vec![
            t.part_with(
                "solution_1",
                &[
                    ("l_dot_n", show(dot(l, n))),
                    ("r", show_vector(&numbers(r))),
                ],
            ),
            t.part_with(
                "solution_2",
                &[("r_dot_v", show(r_dot_v)), ("alpha", show(alpha))],
            ),
            t.part_with("solution_3", &[("value", show(reference[0]))]),
        ],
        scene_state: scene(default_pick()),
        solution_state: scene(Picked::Sphere {
            lat_deg: 90.0,
            lon_deg: 0.0,
        }),
        ..t.problem(
            vec![
                Given::vector("n", &n),
                Given::vector("l", &l),
                Given::vector("v", &v),
                Given::number("k_s", ks),
                Given::number("I", intensity),
                Given::number("α", alpha),
            ],
            Expected::Point {
                value: reference.clone(),
                names: vec![t.part("name")],
                tolerance: TOLERANCE,
            },
        )
    }
}

/// The parts of a mode's description and of why an option is or is not it.
fn mode_parts(mode: ShadingMode) -> (&'static str, &'static str) {
    match mode {
        ShadingMode::Unlit => ("picture_color", "why_color"),
        ShadingMode::Flat => ("picture_flat", "why_flat"),
        ShadingMode::Gouraud => ("picture_gouraud", "why_gouraud"),
        ShadingMode::Phong => ("picture_phong", "why_phong"),
    }
}

/// Which shading mode a described picture of a coarse sphere shows.
fn mode(seed: u32, t: &mut Texts) -> Problem {
    let mut seeded = Seeded::new(seed);
    let answer = seeded.pick(&MODES);
    let level = seeded.int(1, 2);
    let shown: Vec<ShadingMode> = seeded.shuffled(&MODES);
    let correct = shown.iter().position(|m| *m == answer).unwrap_or(0);
    let other = if answer == ShadingMode::Unlit {
        ShadingMode::Phong
    } else {
        ShadingMode::Unlit
    };
    let picture = t.part(mode_parts(answer).0);
    t.set_all([("level", level.to_string()), ("picture", picture)]);
    let scene = |mode: ShadingMode| {
        let mut lesson = Shading {
            level: usize::try_from(level).unwrap_or(1),
            mode,
            ..Shading::default()
        };
        lesson.settle();
        lesson.state_query()
    };
    Problem {
        solution: vec![t.part(mode_parts(answer).1), t.part("solution")],
        scene_state: scene(other),
        solution_state: scene(answer),
        ..t.problem(
            Vec::new(),
            Expected::Choose {
                options: shown.iter().map(|m| t.lesson(mode_key(*m))).collect(),
                correct,
                explanations: shown.iter().map(|m| t.part(mode_parts(*m).1)).collect(),
            },
        )
    }
}

#[cfg(test)]
mod tests;
