//! Rendering on a software adapter (lavapipe or llvmpipe), checked by pixel probes where
//! the math says things must land, and by colours computed on the CPU.

use glam::{Mat4, Vec3};
use lousa::i18n::Language;
use lousa::lesson::{open_link, Lesson};
use lousa::lessons::perspective::math::project;
use lousa::lessons::registry;
use lousa::render::headless::HeadlessGpu;
use lousa::render::readback::Picture;
use lousa::scene::camera::ndc_from_world;
use lousa::scene::color::srgb_from_linear;
use lousa::scene::{
    Camera, Light, Material, MeshKind, Rgba, Scene, ShadingMode, ShadowDraw, ShadowPaint, View,
    LAYER_ALL,
};

const SIZE: [u32; 2] = [400, 300];

fn gpu() -> HeadlessGpu {
    HeadlessGpu::new()
        .expect("a wgpu adapter: install mesa-vulkan-drivers (lavapipe) for a software one")
}

fn srgb_bytes(c: Rgba) -> [u8; 3] {
    c.to_srgb_u8()
}

/// Where a world point lands in a picture of `size` rendered through `view`.
fn pixel_of(view: &View, size: [u32; 2], point: Vec3) -> (u32, u32) {
    let aspect = size[0] as f32 / size[1] as f32;
    let ndc =
        ndc_from_world(view.camera.clip_from_world(aspect), point).expect("in front of the camera");
    let x = (ndc.x * 0.5 + 0.5) * size[0] as f32;
    let y = (0.5 - ndc.y * 0.5) * size[1] as f32;
    (x as u32, y as u32)
}

fn assert_pixel(
    picture: &Picture,
    (x, y): (u32, u32),
    expected: [u8; 3],
    tolerance: u8,
    what: &str,
) {
    let p = picture
        .pixel(x, y)
        .unwrap_or_else(|| panic!("{what}: ({x}, {y}) is outside the picture"));
    let ok = (0..3).all(|i| p[i].abs_diff(expected[i]) <= tolerance);
    assert!(
        ok,
        "{what}: pixel ({x}, {y}) is {:?}, expected {expected:?} ± {tolerance}",
        &p[..3]
    );
}

fn count_color(picture: &Picture, color: [u8; 3], tolerance: u8) -> usize {
    picture
        .rgba
        .chunks(4)
        .filter(|p| (0..3).all(|i| p[i].abs_diff(color[i]) <= tolerance))
        .count()
}

fn perspective(state: &str) -> Box<dyn Lesson> {
    let mut lessons = registry();
    let (index, warnings) = open_link(&mut lessons, &format!("#perspective?{state}"));
    assert!(warnings.is_empty(), "{warnings:?}");
    lessons.swap_remove(index)
}

fn render_view(gpu: &mut HeadlessGpu, lesson: &dyn Lesson, view_id: &str) -> (Picture, View) {
    let views = lesson.views(Language::Pt);
    let view = views
        .into_iter()
        .find(|v| v.id == view_id)
        .expect("view exists");
    let picture = gpu
        .render(&lesson.scene(Language::Pt), &view, SIZE)
        .expect("renders");
    (picture, view)
}

const IMAGE: [u8; 3] = [242, 77, 217];
const POINT: [u8; 3] = [255, 153, 26];

#[test]
fn projected_point_lands_where_the_closed_form_says() {
    let mut gpu = gpu();
    for state in [
        "d=-2&p=1,0.5,-4",
        "d=-3&p=-2,1,-6",
        "d=-1.5&p=0.8,-0.6,-2.5&obj=0",
    ] {
        let lesson = perspective(state);
        let mut reader = lousa::url_state::StateReader::new(state);
        let d = reader.scalar("d", -10.0..=10.0, 0.0);
        let p = reader.vec3("p", -10.0..=10.0, Vec3::ZERO);
        let image = project(p, d).expect("defined").projected.expect("finite");
        // x_p = x/(z/d), y_p = y/(z/d): the image view's screen axes are x_p and y_p.
        assert!((image.x - p.x / (p.z / d)).abs() < 1e-5);
        for view_id in ["image", "world", "top", "side"] {
            let (picture, view) = render_view(&mut gpu, lesson.as_ref(), view_id);
            assert_pixel(
                &picture,
                pixel_of(&view, SIZE, image),
                IMAGE,
                12,
                &format!("{state}: p' in {view_id}"),
            );
        }
        let (top, view) = render_view(&mut gpu, lesson.as_ref(), "top");
        assert_pixel(
            &top,
            pixel_of(&view, SIZE, p),
            POINT,
            12,
            &format!("{state}: p in the top view"),
        );
    }
}

#[test]
fn before_the_division_there_is_no_image_point() {
    let mut gpu = gpu();
    for step in [0, 1] {
        let lesson = perspective(&format!("step={step}"));
        let (picture, _) = render_view(&mut gpu, lesson.as_ref(), "image");
        assert!(
            count_color(&picture, IMAGE, 12) < 5,
            "step {step}: p' drawn too early"
        );
        let (world, _) = render_view(&mut gpu, lesson.as_ref(), "world");
        assert!(
            count_color(&world, POINT, 12) > 50,
            "step {step}: p not drawn"
        );
    }
    let lesson = perspective("step=2");
    let (picture, _) = render_view(&mut gpu, lesson.as_ref(), "image");
    assert!(count_color(&picture, IMAGE, 12) > 100);
}

#[test]
fn the_cube_image_is_m_applied_on_the_gpu() {
    let mut gpu = gpu();
    let lesson = perspective("d=-2&o=-1.2,-0.6,-5");
    let (picture, view) = render_view(&mut gpu, lesson.as_ref(), "image");
    // The cube's centre projects to (x/(z/d), y/(z/d)).
    let center = Vec3::new(-1.2, -0.6, -5.0);
    let image = project(center, -2.0)
        .expect("defined")
        .projected
        .expect("finite");
    // Drawn at 85 % opacity over the background, blended in sRGB space.
    let c = [0.22f32, 0.6, 0.56];
    let bg = [0.12f32, 0.15, 0.18];
    let expected = [0, 1, 2].map(|i| ((0.85 * c[i] + 0.15 * bg[i]) * 255.0).round() as u8);
    assert_pixel(
        &picture,
        pixel_of(&view, SIZE, image),
        expected,
        4,
        "cube image centre",
    );
}

// ---------------------------------------------------------------------------------------
// The renderer itself, on synthetic scenes.

fn front_view(half_height: f32) -> View {
    View {
        id: "front",
        title: String::new(),
        camera: Camera::ortho_looking_at(
            Vec3::new(0.0, 0.0, 10.0),
            Vec3::ZERO,
            Vec3::Y,
            half_height,
            50.0,
        ),
        layers: LAYER_ALL,
        background: Rgba::rgb(0.0, 0.0, 0.0),
    }
}

fn srgb_of_linear(c: Vec3) -> [u8; 3] {
    [c.x, c.y, c.z].map(|v| (srgb_from_linear(v) * 255.0).round() as u8)
}

#[test]
fn sphere_centre_matches_the_phong_formula_in_every_mode() {
    let mut gpu = gpu();
    let view = front_view(1.5);
    let ka = Vec3::new(0.3, 0.2, 0.1);
    let kd = Vec3::new(0.5, 0.25, 0.1);
    let ks = Vec3::splat(0.3);
    let ambient = Vec3::splat(0.2);
    let light = Vec3::splat(0.8);
    let phong = |n: Vec3| {
        // Light and eye both along +z: l·n = n.z and r·v = 2 n.z² − 1.
        let l_dot_n = n.z.max(0.0);
        let r_dot_v = (2.0 * n.z * n.z - 1.0).max(1e-6);
        ka * ambient + light * (kd * l_dot_n + ks * r_dot_v.powf(20.0))
    };
    let sphere = MeshKind::Sphere {
        level: 5,
        smooth: true,
    };
    for (shading, tolerance) in [
        (ShadingMode::Phong, 2),
        (ShadingMode::Gouraud, 3),
        (ShadingMode::Flat, 2),
        (ShadingMode::Unlit, 1),
    ] {
        let mut scene = Scene {
            lights: vec![Light::directional(Vec3::Z, light)],
            ambient,
            ..Scene::default()
        };
        let material = Material {
            ambient: ka,
            diffuse: kd,
            specular: ks,
            shininess: 20.0,
            opacity: 1.0,
            shading,
            grid_spacing: 0.0,
        };
        scene.mesh(sphere, Mat4::IDENTITY, material, LAYER_ALL);
        let picture = gpu.render(&scene, &view, SIZE).expect("renders");
        let (probe, expected) = match shading {
            ShadingMode::Unlit => (Vec3::Z, kd),
            // Flat: at the centroid of a front triangle, lit with that triangle's own normal.
            ShadingMode::Flat => {
                let mesh = sphere.build();
                let (centroid, normal) = mesh
                    .indices
                    .chunks(3)
                    .map(|t| {
                        let [a, b, c] =
                            [0, 1, 2].map(|k| Vec3::from(mesh.positions[t[k] as usize]));
                        ((a + b + c) / 3.0, (b - a).cross(c - a).normalize())
                    })
                    .filter(|(centroid, _)| centroid.z > 0.0)
                    .min_by(|a, b| {
                        let target = glam::Vec2::new(0.3, 0.2);
                        (a.0.truncate() - target)
                            .length()
                            .total_cmp(&(b.0.truncate() - target).length())
                    })
                    .expect("front triangles");
                (centroid, phong(normal))
            }
            // Phong and Gouraud: at the centre n = l = v = +z.
            _ => (Vec3::Z, phong(Vec3::Z)),
        };
        assert_pixel(
            &picture,
            pixel_of(&view, SIZE, probe),
            srgb_of_linear(expected),
            tolerance,
            &format!("{shading:?}"),
        );
        // Outside the sphere: the background.
        assert_pixel(&picture, (5, 5), [0, 0, 0], 0, "background");
    }
}

#[test]
fn planar_shadows_darken_once_per_pass_add_up_and_do_not_fight_the_floor() {
    let mut gpu = gpu();
    let view = View {
        camera: Camera::ortho_looking_at(
            Vec3::new(0.0, 10.0, 0.0),
            Vec3::ZERO,
            Vec3::NEG_Z,
            3.0,
            50.0,
        ),
        ..front_view(3.0)
    };
    let floor_color = Rgba::rgb(0.8, 0.8, 0.8);
    let flatten = Mat4::from_scale(Vec3::new(1.0, 0.0, 1.0));
    let shadow = |x: f32, pass: u8, paint: ShadowPaint| ShadowDraw {
        mesh: MeshKind::Cube,
        world_from_object: Mat4::from_translation(Vec3::new(x, 1.0, 0.0)),
        shadow_from_world: flatten,
        paint,
        pass,
        layers: LAYER_ALL,
        only_on_receivers: false,
    };
    let mut scene = Scene::default();
    scene.mesh(
        MeshKind::Plane,
        Mat4::from_scale(Vec3::splat(6.0)),
        Material::unlit(floor_color),
        LAYER_ALL,
    );
    // Two overlapping darkening shadows in pass 0, one more in pass 1 over the right one,
    // and a tinted one (plain blending) on its own.
    let darken = ShadowPaint::Darken(0.25);
    scene.shadows.push(shadow(-0.3, 0, darken));
    scene.shadows.push(shadow(0.3, 0, darken));
    scene.shadows.push(shadow(0.6, 1, darken));
    scene.shadows.push(shadow(
        -2.0,
        0,
        ShadowPaint::Tint(Rgba::BLACK.with_alpha(0.5)),
    ));
    // A tinted shadow over a darkening one of the same pass: both apply.
    scene.shadows.push(shadow(2.0, 0, darken));
    scene.shadows.push(shadow(
        2.0,
        0,
        ShadowPaint::Tint(Rgba::BLACK.with_alpha(0.5)),
    ));
    let picture = gpu.render(&scene, &view, SIZE).expect("renders");
    let floor = srgb_bytes(floor_color);
    let scaled = |k: f32| floor.map(|c| (f32::from(c) * k).round() as u8);
    let once = scaled(0.75);
    // Passes add up (1 − 0.25 − 0.25), they do not multiply (0.75² = 0.5625).
    let twice = scaled(0.5);
    let at = |x: f32, z: f32| pixel_of(&view, SIZE, Vec3::new(x, 0.0, z));
    assert_pixel(
        &picture,
        at(1.3, 0.0),
        floor,
        1,
        "floor outside the shadows",
    );
    assert_pixel(&picture, at(-2.0, 0.0), scaled(0.5), 2, "tinted shadow");
    assert_pixel(
        &picture,
        at(2.0, 0.0),
        scaled(0.75 * 0.5),
        2,
        "a tinted shadow over a darkening one",
    );
    assert_pixel(&picture, at(-0.6, 0.0), once, 2, "one shadow");
    assert_pixel(
        &picture,
        at(0.0, 0.0),
        once,
        2,
        "two overlapping shadows of one pass",
    );
    assert_pixel(&picture, at(0.5, 0.0), twice, 2, "shadows of two passes");
    // No z-fighting: every pixel of the single shadow is the same colour.
    let mut rows_checked = 0;
    for z in [-0.4f32, -0.2, 0.0, 0.2, 0.4] {
        for x in [-0.7f32, -0.55] {
            assert_pixel(&picture, at(x, z), once, 2, "shadow interior");
            rows_checked += 1;
        }
    }
    assert_eq!(rows_checked, 10);
    // Seen at a low angle through a perspective camera (where the floor's depth changes
    // fast across the picture and fighting would show as speckles), every pixel of the
    // single shadow's interior is still darkened exactly once.
    let low = View {
        camera: Camera::Orbit(lousa::scene::OrbitCamera {
            target: Vec3::new(-0.6, 0.0, 0.0),
            yaw_deg: 20.0,
            pitch_deg: 12.0,
            distance: 9.0,
            fov_y_deg: 45.0,
        }),
        ..front_view(3.0)
    };
    let picture = gpu.render(&scene, &low, SIZE).expect("renders");
    let mut probed = 0;
    for z in [-0.35f32, -0.2, -0.05, 0.1, 0.25, 0.35] {
        for x in [-0.75f32, -0.68, -0.62, -0.55] {
            let at = pixel_of(&low, SIZE, Vec3::new(x, 0.0, z));
            assert_pixel(&picture, at, once, 2, "shadow interior at a low angle");
            probed += 1;
        }
    }
    assert_eq!(probed, 24);
    assert_pixel(
        &picture,
        pixel_of(&low, SIZE, Vec3::new(-0.6, 0.0, 1.5)),
        floor,
        1,
        "floor beside the shadow at a low angle",
    );
}

#[test]
fn depth_lines_points_and_translucency() {
    let mut gpu = gpu();
    let view = front_view(2.0);
    let red = Rgba::rgb(1.0, 0.0, 0.0);
    let blue = Rgba::rgb(0.0, 0.0, 1.0);
    let green = Rgba::rgb(0.0, 1.0, 0.0);
    let mut scene = Scene::default();
    // The far cube is drawn first; depth keeps the near one in front.
    scene.mesh(
        MeshKind::Cube,
        Mat4::from_translation(Vec3::new(0.0, 0.0, -3.0)) * Mat4::from_scale(Vec3::splat(2.0)),
        Material::unlit(blue),
        LAYER_ALL,
    );
    scene.mesh(
        MeshKind::Cube,
        Mat4::from_translation(Vec3::new(0.0, 0.0, 1.0)),
        Material::unlit(red),
        LAYER_ALL,
    );
    scene.line(
        Vec3::new(-3.0, 1.5, 0.0),
        Vec3::new(3.0, 1.5, 0.0),
        green,
        6.0,
        LAYER_ALL,
    );
    scene.point(Vec3::new(-1.5, -1.5, 0.0), Rgba::WHITE, 20.0, LAYER_ALL);
    let translucent = Mat4::from_translation(Vec3::new(1.5, -1.5, 2.0))
        * Mat4::from_rotation_x(std::f32::consts::FRAC_PI_2);
    scene.mesh(
        MeshKind::Plane,
        translucent,
        Material::unlit(Rgba::WHITE.with_alpha(0.5)),
        LAYER_ALL,
    );
    let picture = gpu.render(&scene, &view, SIZE).expect("renders");
    let at = |x: f32, y: f32| pixel_of(&view, SIZE, Vec3::new(x, y, 0.0));
    assert_pixel(&picture, at(0.0, 0.0), [255, 0, 0], 1, "near cube in front");
    assert_pixel(&picture, at(0.8, 0.0), [0, 0, 255], 1, "far cube around it");
    assert_pixel(&picture, at(2.5, 1.5), [0, 255, 0], 1, "thick line");
    assert_pixel(&picture, at(-1.5, -1.5), [255, 255, 255], 1, "point marker");
    assert_pixel(
        &picture,
        at(1.5, -1.5),
        [128, 128, 128],
        2,
        "half-transparent white over black",
    );
}

// ---------------------------------------------------------------------------------------
// The shadow lesson.

fn shadow_lesson(state: &str) -> Box<dyn Lesson> {
    let mut lessons = registry();
    let (index, warnings) = open_link(&mut lessons, &format!("#shadow?{state}"));
    assert!(warnings.is_empty(), "{warnings:?}");
    lessons.swap_remove(index)
}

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
    let lesson = shadow_lesson(state);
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
    assert_pixel(
        &with,
        pixel_of(&view, SIZE, q),
        [242, 77, 217],
        12,
        "q marker",
    );
    assert!((center - centroid).length() < 2.0);
}

#[test]
fn the_soft_shadow_has_a_penumbra_and_the_hard_one_has_none() {
    let mut gpu = gpu();
    let mut intermediate = Vec::new();
    let mut umbra = Vec::new();
    for n in [1, 32] {
        let state = format!("light=3.5,3,0.5&n={n}&r=1.2&sphere=-5,0.8,-5&rot=0");
        let lesson = shadow_lesson(&state);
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
    let lesson = shadow_lesson("light=2.5,1,0&n=1&sphere=-5,0.8,-5&rot=0");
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
fn shadows_marked_for_receivers_fall_only_on_receivers() {
    let mut gpu = gpu();
    let view = View {
        camera: Camera::ortho_looking_at(
            Vec3::new(0.0, 10.0, 0.0),
            Vec3::ZERO,
            Vec3::NEG_Z,
            3.0,
            50.0,
        ),
        ..front_view(3.0)
    };
    let grey = Rgba::rgb(0.8, 0.8, 0.8);
    let half = |x: f32| {
        Mat4::from_translation(Vec3::new(x, 0.0, 0.0)) * Mat4::from_scale(Vec3::new(3.0, 1.0, 4.0))
    };
    let mut scene = Scene::default();
    scene
        .mesh(
            MeshKind::Plane,
            half(-1.5),
            Material::unlit(grey),
            LAYER_ALL,
        )
        .receives_shadows = true;
    scene.mesh(MeshKind::Plane, half(1.5), Material::unlit(grey), LAYER_ALL);
    scene.shadows.push(ShadowDraw {
        mesh: MeshKind::Cube,
        world_from_object: Mat4::from_translation(Vec3::new(0.0, 1.0, 0.0))
            * Mat4::from_scale(Vec3::splat(2.0)),
        shadow_from_world: Mat4::from_scale(Vec3::new(1.0, 0.0, 1.0)),
        paint: ShadowPaint::Darken(0.5),
        pass: 0,
        layers: LAYER_ALL,
        only_on_receivers: true,
    });
    let picture = gpu.render(&scene, &view, SIZE).expect("renders");
    let at = |x: f32| pixel_of(&view, SIZE, Vec3::new(x, 0.0, 0.0));
    let floor = srgb_bytes(grey);
    assert_pixel(
        &picture,
        at(-0.5),
        floor.map(|c| (f32::from(c) * 0.5).round() as u8),
        2,
        "on the receiver",
    );
    assert_pixel(&picture, at(0.5), floor, 1, "on the other surface");
    assert_pixel(&picture, at(2.8), floor, 1, "outside the shadow");
}

// ---------------------------------------------------------------------------------------
// The shading lesson: rendered pixels against the CPU reference of the same formula.

fn shading_lesson(state: &str) -> Box<dyn Lesson> {
    let mut lessons = registry();
    let (index, warnings) = open_link(&mut lessons, &format!("#shading?{state}"));
    assert!(warnings.is_empty(), "{state}: {warnings:?}");
    lessons.swap_remove(index)
}

fn lat_lon(direction: Vec3) -> (f32, f32) {
    let d = direction.normalize();
    (d.y.asin().to_degrees(), d.x.atan2(d.z).to_degrees())
}

#[test]
fn shaded_pixels_match_the_cpu_reference_in_gouraud_and_phong() {
    use lousa::lessons::shading::{phong::encode, picked_reference, LAYER_SUM};
    let mut gpu = gpu();
    let size = [480, 360];
    // Default camera: yaw 25°, pitch 18°; default light at (3, 3.5, 4).
    let eye = Vec3::new(
        18f32.to_radians().cos() * 25f32.to_radians().sin(),
        18f32.to_radians().sin(),
        18f32.to_radians().cos() * 25f32.to_radians().cos(),
    );
    let light = Vec3::new(3.0, 3.5, 4.0).normalize();
    let highlight = (light + eye).normalize();
    let across = (eye - eye.dot(light) * light).normalize();
    let terminator = 0.15 * light + (1.0f32 - 0.15 * 0.15).sqrt() * across;
    let toward_eye = glam::Vec2::new(25f32.to_radians().sin(), 25f32.to_radians().cos());
    let spot = "l1=spot&l1p=0,3,0&l1d=0,-1,0&l1cut=20&l1exp=0&l1k=1,0,0";
    let sphere_pick = |d: Vec3| {
        let (lat, lon) = lat_lon(d);
        format!("pick=sphere,{lat:.1},{lon:.1}")
    };
    let floor_pick = |r: f32| format!("pick=floor,{:.2},{:.2}", toward_eye.x * r, toward_eye.y * r);
    let probes = [
        ("centre", sphere_pick(eye), String::new()),
        ("highlight", sphere_pick(highlight), String::new()),
        ("terminator", sphere_pick(terminator), String::new()),
        ("inside the spot", floor_pick(1.3), spot.to_owned()),
        ("outside the spot", floor_pick(1.8), spot.to_owned()),
    ];
    for mode in ["gouraud", "phong"] {
        for (what, pick, lights) in &probes {
            let state = format!(
                "mode={mode}&{pick}{}{lights}",
                if lights.is_empty() { "" } else { "&" }
            );
            let lesson = shading_lesson(&state);
            let mut view = lesson
                .views(Language::Pt)
                .into_iter()
                .next()
                .expect("a view");
            view.layers = LAYER_SUM; // without the picked point's marker and vectors
            let picture = gpu
                .render(&lesson.scene(Language::Pt), &view, size)
                .expect("renders");
            let (position, color) = picked_reference(&state).expect("the pick hits a surface");
            let aspect = size[0] as f32 / size[1] as f32;
            let ndc =
                ndc_from_world(view.camera.clip_from_world(aspect), position).expect("visible");
            let pixel = (
                ((ndc.x * 0.5 + 0.5) * size[0] as f32) as u32,
                ((0.5 - ndc.y * 0.5) * size[1] as f32) as u32,
            );
            let expected = encode(color);
            let got = picture.pixel(pixel.0, pixel.1).expect("inside");
            let off = (0..3)
                .map(|i| got[i].abs_diff(expected[i]))
                .max()
                .unwrap_or(0);
            assert!(
                off <= 4,
                "{mode}, {what}: pixel {pixel:?} is {:?}, the reference says {expected:?}",
                &got[..3]
            );
        }
    }
}

#[test]
fn a_directional_light_brightens_the_dark_side() {
    let mut gpu = gpu();
    let size = [320, 240];
    let dark_side = "pick=sphere,0,-60";
    let before = shading_lesson(dark_side);
    let after = shading_lesson(&format!("{dark_side}&l1=point&l2=dir&l2d=-1,0.2,0.3"));
    let render = |gpu: &mut HeadlessGpu, lesson: &dyn Lesson| {
        let view = lesson
            .views(Language::Pt)
            .into_iter()
            .next()
            .expect("a view");
        gpu.render(&lesson.scene(Language::Pt), &view, size)
            .expect("renders")
    };
    let a = render(&mut gpu, before.as_ref());
    let b = render(&mut gpu, after.as_ref());
    let brightness = |p: &Picture| {
        p.rgba
            .chunks(4)
            .map(|c| u64::from(c[0]) + u64::from(c[1]) + u64::from(c[2]))
            .sum::<u64>()
    };
    assert!(
        brightness(&b) > brightness(&a) + 100_000,
        "{} vs {}",
        brightness(&b),
        brightness(&a)
    );
}

// ---------------------------------------------------------------------------------------
// Hierarchies: the robot's end effector and the instances.

#[test]
fn the_robot_end_effector_is_drawn_where_the_math_says() {
    use lousa::lessons::robot::math::{end_effector, Angles};
    let mut gpu = gpu();
    for (theta, phi, psi) in [
        (30.0, 35.0, -80.0),
        (-60.0, 60.0, -30.0),
        (120.0, -40.0, 90.0),
    ] {
        let state = format!("theta={theta}&phi={phi}&psi={psi}");
        let mut lessons = registry();
        let (index, warnings) = open_link(&mut lessons, &format!("#robot?{state}"));
        assert!(warnings.is_empty());
        let lesson = &lessons[index];
        let tip = end_effector(
            Angles {
                theta_deg: theta,
                phi_deg: phi,
                psi_deg: psi,
            },
            false,
        );
        for view in lesson.views(Language::Pt) {
            let picture = gpu
                .render(&lesson.scene(Language::Pt), &view, SIZE)
                .expect("renders");
            assert_pixel(
                &picture,
                pixel_of(&view, SIZE, tip),
                [242, 77, 217],
                12,
                &format!("{state}: tip in {}", view.id),
            );
            // The arms themselves are drawn by their own matrices: the middle of each arm
            // (a point of its frame) shows that arm's colour — orange, then blue.
            let [_, lower, upper] = lousa::lessons::robot::math::part_matrices(
                Angles {
                    theta_deg: theta,
                    phi_deg: phi,
                    psi_deg: psi,
                },
                false,
            );
            use lousa::lessons::robot::math::{LOWER_LENGTH, UPPER_LENGTH};
            for (name, frame, length, orange) in [
                ("lower arm", lower, LOWER_LENGTH, true),
                ("upper arm", upper, UPPER_LENGTH, false),
            ] {
                let middle = frame.transform_point3(Vec3::new(0.0, length * 0.5, 0.0));
                let (x, y) = pixel_of(&view, SIZE, middle);
                let p = picture.pixel(x, y).expect("inside the picture");
                let (r, b) = (i32::from(p[0]), i32::from(p[2]));
                let hue_ok = if orange { r > b + 60 } else { b > r + 60 };
                assert!(
                    hue_ok,
                    "{state}: the {name}'s middle in {} is {:?}",
                    view.id,
                    &p[..3]
                );
            }
        }
    }
}

#[test]
fn instances_and_the_car_are_drawn_where_their_matrices_put_them() {
    let mut gpu = gpu();
    let render_side = |gpu: &mut HeadlessGpu, state: &str| {
        let mut lessons = registry();
        let (index, warnings) = open_link(&mut lessons, &format!("#instances?{state}"));
        assert!(warnings.is_empty(), "{warnings:?}");
        let lesson = &lessons[index];
        let view = lesson
            .views(Language::Pt)
            .into_iter()
            .find(|v| v.id == "side")
            .expect("side view");
        (
            gpu.render(&lesson.scene(Language::Pt), &view, SIZE)
                .expect("renders"),
            view,
        )
    };
    // One red-ish cube instance, selected (drawn yellow), at (1, 1, 0) with scale 1.
    let (picture, view) = render_side(
        &mut gpu,
        "i1=cube,1,1,1,0,0,0,1,1,0&i2=sphere,1,1,1,0,0,0,-1.5,1,0&sel=1",
    );
    // Off the centre, where the instance's own axes are drawn.
    let (x, y) = pixel_of(&view, SIZE, Vec3::new(1.3, 0.7, 0.0));
    let yellow = picture.pixel(x, y).expect("inside");
    assert!(
        yellow[0] > 150 && yellow[1] > 110 && yellow[2] < 90,
        "selected instance not highlighted: {yellow:?}"
    );
    let (x, y) = pixel_of(&view, SIZE, Vec3::new(-1.5, 1.0, 0.0));
    let other = picture.pixel(x, y).expect("inside");
    // Row 2's colour is a blue.
    assert!(
        other[2] > other[0] + 40,
        "second instance not drawn where its matrix puts it: {other:?}"
    );
    let (x, y) = pixel_of(&view, SIZE, Vec3::new(0.0, 2.5, 0.0));
    assert_eq!(
        &picture.pixel(x, y).expect("inside")[..3],
        &[31, 36, 43],
        "nothing above the instances"
    );
    // The car after two turns of wheels of radius 0.5 from x0 = −3: at −3 + 2π.
    let (car, view) = render_side(&mut gpu, "part=car&angle=720&r=0.5&x0=-3");
    let x_car = -3.0 + 0.5 * 4.0 * std::f32::consts::PI;
    let (px, py) = pixel_of(&view, SIZE, Vec3::new(x_car, 0.95, 0.9));
    let chassis = car.pixel(px, py).expect("inside");
    assert!(
        chassis[0] > 120 && chassis[1] < 90,
        "the chassis is not at r·θ: {chassis:?}"
    );
}

// ---------------------------------------------------------------------------------------
// Normalization and oblique projections.

fn lesson_at(link: &str) -> Box<dyn Lesson> {
    let mut lessons = registry();
    let (index, warnings) = open_link(&mut lessons, link);
    assert!(warnings.is_empty(), "{link}: {warnings:?}");
    lessons.swap_remove(index)
}

#[test]
fn the_window_view_is_glortho_and_clips_what_is_outside() {
    use lousa::lessons::ortho::math::{normalization, Volume};
    let mut gpu = gpu();
    let lesson = lesson_at("#ortho?l=-2&r=2&b=-1.5&t=1.5&n=1&f=8&track=c8");
    let view = lesson
        .views(Language::Pt)
        .into_iter()
        .find(|v| v.id == "window")
        .expect("window view");
    let picture = gpu
        .render(&lesson.scene(Language::Pt), &view, SIZE)
        .expect("renders");
    let v = Volume {
        left: -2.0,
        right: 2.0,
        bottom: -1.5,
        top: 1.5,
        near: 1.0,
        far: 8.0,
    };
    let p = normalization(&v).expect("defined");
    // Cube B's corner c8 through P = S·T lands at (x_ndc, y_ndc): the marker is there.
    let world_from_b = Mat4::from_translation(Vec3::new(1.6, 0.5, -6.0))
        * Mat4::from_rotation_y(-0.4)
        * Mat4::from_scale(Vec3::splat(1.6));
    let corner = world_from_b.transform_point3(Vec3::splat(0.5));
    let ndc = p.transform_point3(corner);
    let pixel = (
        ((ndc.x * 0.5 + 0.5) * SIZE[0] as f32) as u32,
        ((0.5 - ndc.y * 0.5) * SIZE[1] as f32) as u32,
    );
    if ndc.abs().max_element() <= 1.0 {
        assert_pixel(
            &picture,
            pixel,
            [242, 77, 217],
            12,
            "the followed corner in the window",
        );
    }
    // Cube A's centre is inside the volume and drawn; beyond the right edge of the volume the
    // part of cube B outside x = right is not (it would be off the picture anyway).
    let a = p.transform_point3(Vec3::new(-0.8, -0.3, -3.0));
    let pa = (
        ((a.x * 0.5 + 0.5) * SIZE[0] as f32) as u32,
        ((0.5 - a.y * 0.5) * SIZE[1] as f32) as u32,
    );
    let at_a = picture.pixel(pa.0, pa.1).expect("inside");
    assert!(
        at_a[2] > at_a[0],
        "cube A (blue) not at its normalized place: {at_a:?}"
    );
}

#[test]
fn oblique_projection_by_projectors_and_by_shear_give_the_same_image() {
    let mut gpu = gpu();
    for angles in [
        "theta=54.74&phi=54.74",
        "theta=70.53&phi=70.53",
        "theta=60&phi=120",
        "theta=90&phi=90",
    ] {
        let lesson = lesson_at(&format!("#oblique?{angles}"));
        let scene = lesson.scene(Language::Pt);
        let views = lesson.views(Language::Pt);
        let render = |gpu: &mut HeadlessGpu, id: &str| {
            let view = views.iter().find(|v| v.id == id).expect("view");
            gpu.render(&scene, view, SIZE).expect("renders")
        };
        let direct = render(&mut gpu, "direct");
        let sheared = render(&mut gpu, "sheared");
        let background = [31u8, 36, 43];
        let covered = |p: &[u8]| (0..3).any(|i| p[i].abs_diff(background[i]) > 6);
        let (mut both, mut differ) = (0usize, 0usize);
        for (a, b) in direct.rgba.chunks(4).zip(sheared.rgba.chunks(4)) {
            match (covered(a), covered(b)) {
                (true, true) => both += 1,
                (false, false) => {}
                _ => differ += 1,
            }
        }
        assert!(both > 5_000, "{angles}: nothing drawn ({both})");
        // Only anti-aliased silhouette edges may differ.
        assert!(
            differ * 50 < both,
            "{angles}: the two routes differ in {differ} of {both} pixels"
        );
    }
}
