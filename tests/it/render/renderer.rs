//! The renderer itself, on synthetic scenes: the shading modes against the Phong formula,
//! planar shadows (once per pass, adding up, no fighting, only on receivers), depth, lines,
//! points and translucency.

use glam::{Mat4, Vec3};
use lousa::scene::color::srgb_from_linear;
use lousa::scene::{
    Camera, Light, Material, MeshKind, Rgba, Scene, ShadingMode, ShadowDraw, ShadowPaint, View,
    LAYER_ALL,
};

use super::{assert_pixel, gpu, pixel_of, SIZE};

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

/// A grey floor under planar shadows of unit cubes: two overlapping darkening ones in pass 0
/// (x = ∓0.3), one more in pass 1 (x = 0.6), a tinted one alone (x = −2) and a tinted one
/// over a darkening one (x = 2). Returns the scene and the floor's colour.
fn floor_under_planar_shadows() -> (Scene, Rgba) {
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
    (scene, floor_color)
}

/// Looking straight down at the floor.
fn from_above() -> View {
    View {
        camera: Camera::ortho_looking_at(
            Vec3::new(0.0, 10.0, 0.0),
            Vec3::ZERO,
            Vec3::NEG_Z,
            3.0,
            50.0,
        ),
        ..front_view(3.0)
    }
}

#[test]
fn planar_shadows_darken_once_per_pass_add_up_and_do_not_fight_the_floor() {
    let mut gpu = gpu();
    let view = from_above();
    let (scene, floor_color) = floor_under_planar_shadows();
    let picture = gpu.render(&scene, &view, SIZE).expect("renders");
    let floor = floor_color.to_srgb_u8();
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
}

#[test]
fn a_planar_shadow_is_darkened_once_also_at_a_low_angle() {
    let mut gpu = gpu();
    let (scene, floor_color) = floor_under_planar_shadows();
    let floor = floor_color.to_srgb_u8();
    let once = floor.map(|c| (f32::from(c) * 0.75).round() as u8);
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

/// Two cubes (the far one drawn first), a thick line, a point and a half-transparent plane.
fn cubes_a_line_a_point_and_a_plane() -> Scene {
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
    scene
}

#[test]
fn depth_lines_points_and_translucency() {
    let mut gpu = gpu();
    let view = front_view(2.0);
    let picture = gpu
        .render(&cubes_a_line_a_point_and_a_plane(), &view, SIZE)
        .expect("renders");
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

#[test]
fn lines_and_points_on_top_are_drawn_over_everything_in_the_volume() {
    let mut gpu = gpu();
    let view = front_view(2.0);
    let mut scene = cubes_a_line_a_point_and_a_plane();
    // Behind the near cube (z = 0.5 … 1.5): a depth-tested line is hidden by it, lines and
    // points "on top" are drawn over it and over the translucent plane.
    let cyan = Rgba::rgb(0.0, 1.0, 1.0);
    let magenta = Rgba::rgb(1.0, 0.0, 1.0);
    let (left, right) = (Vec3::new(-0.3, 0.25, 0.0), Vec3::new(0.3, 0.25, 0.0));
    scene.line(left, right, Rgba::rgb(1.0, 1.0, 0.0), 6.0, LAYER_ALL);
    let below = Vec3::new(0.0, -0.5, 0.0);
    scene
        .line(left + below, right + below, cyan, 6.0, LAYER_ALL)
        .on_top = true;
    scene
        .point(Vec3::new(1.5, -1.5, 0.0), magenta, 12.0, LAYER_ALL)
        .on_top = true;
    // "On top" does not take a point out of the view volume: one beyond the far plane (the
    // eye is at z = 10, 50 deep) is clipped like anything else there.
    scene
        .point(Vec3::new(-0.8, 0.8, -45.0), magenta, 12.0, LAYER_ALL)
        .on_top = true;
    let picture = gpu.render(&scene, &view, SIZE).expect("renders");
    let at = |x: f32, y: f32| pixel_of(&view, SIZE, Vec3::new(x, y, 0.0));
    assert_pixel(
        &picture,
        at(0.0, 0.25),
        [255, 0, 0],
        1,
        "depth-tested line hidden",
    );
    assert_pixel(
        &picture,
        at(0.0, -0.25),
        [0, 255, 255],
        1,
        "line on top of the cube",
    );
    assert_pixel(
        &picture,
        at(1.5, -1.5),
        [255, 0, 255],
        1,
        "point on top of the plane",
    );
    assert_pixel(
        &picture,
        at(1.5, -1.1),
        [128, 128, 128],
        2,
        "the plane beside it",
    );
    assert_pixel(
        &picture,
        at(-0.8, 0.8),
        [0, 0, 255],
        1,
        "a point on top beyond far",
    );
}

#[test]
fn shadows_marked_for_receivers_fall_only_on_receivers() {
    let mut gpu = gpu();
    let view = from_above();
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
    let floor = grey.to_srgb_u8();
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

/// The start-up's warm-up (a tiny picture of the first lesson through each of its views that
/// needs a pipeline the ones before did not) makes exactly the pipelines its real pictures use: a real-size picture of every view
/// afterwards makes none, and none is made that the lesson does not draw with.
#[test]
fn the_warm_up_makes_the_pipelines_a_lesson_draws_with_and_no_others() {
    use lousa::render::{warm_up, SceneRenderer, ViewFrame, ViewResources};
    let gpu = gpu();
    let mut made = std::collections::HashMap::new();
    let mut pictured = std::collections::HashMap::new();
    for lesson in lousa::lessons::registry() {
        let scene = lesson.scene(lousa::i18n::Language::Pt);
        let views = lesson.views(lousa::i18n::Language::Pt);
        let mut renderer = SceneRenderer::new(&gpu.device);
        assert!(
            renderer.pipelines_made().is_empty(),
            "made before any picture"
        );
        let mut encoder = gpu
            .device
            .create_command_encoder(&egui_wgpu::wgpu::CommandEncoderDescriptor::default());
        let pictures = warm_up::record(
            &gpu.device,
            &gpu.queue,
            &mut encoder,
            &mut renderer,
            &scene,
            &views,
        );
        gpu.queue.submit([encoder.finish()]);
        assert!(!pictures.is_empty() && pictures.len() <= views.len());
        pictured.insert(lesson.id(), (pictures.len(), views.len()));
        let warmed = renderer.pipelines_made();
        for view in &views {
            let mut resources = ViewResources::new(&gpu.device, &renderer, SIZE);
            let mut encoder = gpu
                .device
                .create_command_encoder(&egui_wgpu::wgpu::CommandEncoderDescriptor::default());
            let frame = ViewFrame::new(view, SIZE);
            renderer.render(
                &gpu.device,
                &gpu.queue,
                &mut encoder,
                &mut resources,
                &scene,
                &frame,
            );
            gpu.queue.submit([encoder.finish()]);
        }
        assert_eq!(renderer.pipelines_made(), warmed, "{}", lesson.id());
        made.insert(lesson.id(), warmed);
    }
    let has = |lesson: &str, kind: &str| {
        made[lesson]
            .iter()
            .any(|k| k == kind || k.starts_with(&format!("{kind} ")))
    };
    // Perspective draws no shadow receivers, no darkening shadows and no particles.
    for kind in ["MeshReceiver", "DarkeningResolve", "Particles"] {
        assert!(!has("perspective", kind), "perspective made {kind}");
    }
    assert!(has("perspective", "MeshOpaque") && has("perspective", "MeshTranslucent"));
    // Its meshes are lit per fragment or not at all: no flat or Gouraud code is compiled,
    // and its shadow shares the meshes' shader. Its one light is directional: the lighting
    // code has no loop, attenuation or cone.
    let phong_only = "LightingCode { flat: false, gouraud: false, phong: true, \
                      lights: LightSet { count: 1, positional: false, spot: false } }";
    assert!(
        made["perspective"]
            .iter()
            .filter(|k| k.starts_with("Mesh") || k.starts_with("Shadow"))
            .all(|k| k.ends_with(phong_only)),
        "{:?}",
        made["perspective"]
    );
    assert!(has(
        "perspective",
        "Shadow { darkens: false, only_on_receivers: false }"
    ));
    assert!(has("particles", "Particles"));
    // A view that draws with no pipeline the views before it did is not warmed up.
    let (warmed, views) = pictured["perspective"];
    assert!(
        warmed < views,
        "perspective warmed up {warmed} of {views} views"
    );
}
