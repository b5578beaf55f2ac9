//! The shadow lesson: hard shadows where the closed form puts them, a penumbra for soft ones,
//! no anti-shadow.

use glam::Vec3;
use lousa::i18n::Language;
use lousa::lesson::prelude::*;
use lousa::render::headless::HeadlessGpu;
use lousa::render::readback::Picture;
use lousa::scene::View;

use super::{assert_pixel, followed, gpu, lesson_at, pixel_of, SIZE};

/// The top view of the floor with and without the shadows, for darkening ratios.
fn floor_with_and_without_shadows(
    gpu: &mut HeadlessGpu,
    lesson: &dyn Lesson,
) -> (Picture, Picture, View) {
    let view = lesson
        .views(Language::Pt)
        .into_iter()
        .find(|v| v.id == "top")
        .expect("top view");
    let mut scene = lesson.scene(Language::Pt);
    let with = gpu.render(&scene, &view, SIZE).expect("renders");
    scene.shadows.clear();
    let without = gpu.render(&scene, &view, SIZE).expect("renders");
    (with, without, view)
}

/// How much darker a floor point is with the shadows than without (1 = not at all).
fn darkening(with: &Picture, without: &Picture, (x, y): (u32, u32)) -> f32 {
    let a = with.pixel(x, y).expect("inside");
    let b = without.pixel(x, y).expect("inside");
    let sum = |p: [u8; 4]| f32::from(p[0]) + f32::from(p[1]) + f32::from(p[2]);
    sum(a) / sum(b).max(1.0)
}

fn floor_pixel(view: &View, xz: glam::Vec2) -> (u32, u32) {
    pixel_of(view, SIZE, Vec3::new(xz.x, 0.0, xz.y))
}

/// Convex hull of a few points (gift wrapping), counter-clockwise.
fn convex_hull(points: &[glam::Vec2]) -> Vec<glam::Vec2> {
    let Some(start) = points.iter().copied().min_by(|a, b| a.x.total_cmp(&b.x)) else {
        return Vec::new();
    };
    let mut hull = vec![start];
    loop {
        let current = hull[hull.len() - 1];
        let mut next = points[0];
        for &p in points {
            let turn = (next - current).perp_dot(p - current);
            if next == current
                || turn < 0.0
                || (turn == 0.0 && (p - current).length() > (next - current).length())
            {
                next = p;
            }
        }
        if next == start || hull.len() > points.len() {
            break;
        }
        hull.push(next);
    }
    hull
}

#[test]
fn the_hard_shadow_lands_where_the_closed_form_says() {
    use lousa::lessons::shadow::{cube_shadow_points, shadow_point_of};
    let mut gpu = gpu();
    let state = "light=4,3,1&n=1&sphere=-5,0.8,-5&rot=20&track=c8";
    let lesson = lesson_at(&format!("#shadow?{state}"));
    let (with, without, view) = floor_with_and_without_shadows(&mut gpu, lesson.as_ref());
    let (corners, center) = cube_shadow_points(state);
    assert_eq!(corners.len(), 8, "every corner is below the light");
    let hull = convex_hull(&corners);
    let centroid = hull.iter().copied().sum::<glam::Vec2>() / hull.len() as f32;
    let cube = glam::Vec2::new(0.0, 0.0);
    let mut probed = 0;
    for vertex in &hull {
        // Only where the cube itself does not hide the floor from above.
        if (*vertex - cube).length() < 1.3 {
            continue;
        }
        let inside = vertex.lerp(centroid, 0.2);
        let outside = centroid + (*vertex - centroid) * 1.3;
        let d_in = darkening(&with, &without, floor_pixel(&view, inside));
        let d_out = darkening(&with, &without, floor_pixel(&view, outside));
        assert!(
            (d_in - 0.45).abs() < 0.04,
            "inside the shadow near {vertex}: {d_in}"
        );
        assert!(
            (d_out - 1.0).abs() < 0.02,
            "outside the shadow near {vertex}: {d_out}"
        );
        probed += 1;
    }
    assert!(probed >= 2, "too few visible shadow corners ({probed})");
    // The followed vertex's shadow point q is marked where the closed form puts it.
    let q = shadow_point_of(state).expect("below the light");
    assert_pixel(&with, pixel_of(&view, SIZE, q), followed(), 12, "q marker");
    assert!((center - centroid).length() < 2.0);
}

#[test]
fn the_soft_shadow_has_a_penumbra_and_the_hard_one_has_none() {
    let mut gpu = gpu();
    let mut intermediate = Vec::new();
    let mut umbra = Vec::new();
    for n in [1, 32] {
        let state = format!("light=3.5,3,0.5&n={n}&r=1.2&sphere=-5,0.8,-5&rot=0");
        let lesson = lesson_at(&format!("#shadow?{state}"));
        let (with, without, view) = floor_with_and_without_shadows(&mut gpu, lesson.as_ref());
        // Walk along −x, away from the light, across the far edge of the cube's shadow.
        let (x0, y) = floor_pixel(&view, glam::Vec2::new(-1.0, 0.0));
        let (x1, _) = floor_pixel(&view, glam::Vec2::new(-5.0, 0.0));
        let ratios: Vec<f32> = (x1..x0)
            .map(|x| darkening(&with, &without, (x, y)))
            .collect();
        assert!(
            ratios.iter().any(|r| (r - 0.45).abs() < 0.05),
            "n = {n}: no umbra on the path"
        );
        assert!(
            ratios.iter().any(|r| (r - 1.0).abs() < 0.02),
            "n = {n}: no lit floor on the path"
        );
        intermediate.push(ratios.iter().filter(|r| **r > 0.5 && **r < 0.95).count());
        umbra.push(ratios.iter().copied().fold(f32::INFINITY, f32::min));
    }
    // The passes' darkening adds up to exactly the hard shadow's where all of them overlap.
    assert!(
        (umbra[0] - umbra[1]).abs() < 0.01,
        "umbra {} (soft) vs {} (hard)",
        umbra[1],
        umbra[0]
    );
    assert!(
        intermediate[0] <= 2,
        "the hard shadow has a soft edge ({} pixels)",
        intermediate[0]
    );
    assert!(
        intermediate[1] >= 6,
        "the soft shadow has no penumbra ({} pixels)",
        intermediate[1]
    );
}

#[test]
fn no_anti_shadow_for_parts_above_the_light() {
    let mut gpu = gpu();
    // The cube's top (1.2) is above the light (1.0): only its lower part casts a shadow.
    let lesson = lesson_at("#shadow?light=2.5,1,0&n=1&sphere=-5,0.8,-5&rot=0");
    let (with, without, view) = floor_with_and_without_shadows(&mut gpu, lesson.as_ref());
    for x in [3.2f32, 4.0, 5.0, 6.0] {
        let d = darkening(&with, &without, floor_pixel(&view, glam::Vec2::new(x, 0.0)));
        assert!((d - 1.0).abs() < 0.02, "anti-shadow at x = {x}: {d}");
    }
    for x in [-1.5f32, -3.0, -5.0] {
        let d = darkening(&with, &without, floor_pixel(&view, glam::Vec2::new(x, 0.0)));
        assert!(
            (d - 0.45).abs() < 0.04,
            "no shadow behind the cube at x = {x}: {d}"
        );
    }
}

#[test]
fn a_directional_light_s_shadow_on_a_wall_lands_where_its_rays_meet_the_wall() {
    use lousa::lessons::shadow::shadow_point_of;
    let mut gpu = gpu();
    // The sun towards (4, 2, 0.5) over the wall x = −3.5, seen face on from +x.
    let state = "light=4,2,0.5,0&plane=1,0,0,3.5&n=1&sphere=5,0.8,5&rot=0&track=c1";
    let lesson = lesson_at(&format!("#shadow?{state}"));
    let (with, without, view) = floor_with_and_without_shadows(&mut gpu, lesson.as_ref());
    // Parallel rays: q = p − l·(p_x + 3.5)/l_x. The cube's centre (0, 0.6, 0) falls at
    // (−3.5, −1.15, −0.4375), well inside its shadow and below the cube as seen from +x.
    let along = |p: Vec3| p - Vec3::new(4.0, 2.0, 0.5) * ((p.x + 3.5) / 4.0);
    let inside = along(Vec3::new(0.0, 0.6, 0.0));
    let d_in = darkening(&with, &without, pixel_of(&view, SIZE, inside));
    assert!((d_in - 0.45).abs() < 0.04, "inside the shadow: {d_in}");
    let lit = Vec3::new(-3.5, 4.5, -4.5);
    let d_out = darkening(&with, &without, pixel_of(&view, SIZE, lit));
    assert!((d_out - 1.0).abs() < 0.02, "lit wall: {d_out}");
    // The followed corner's shadow point is marked where the rays put it.
    let q = shadow_point_of(state).expect("a shadow on the wall");
    assert!((q.x + 3.5).abs() < 1e-4, "{q}");
    assert_pixel(&with, pixel_of(&view, SIZE, q), followed(), 12, "q marker");
}
