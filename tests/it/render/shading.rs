//! The shading lesson: rendered pixels against the CPU reference of the same formula.

use glam::Vec3;
use lousa::i18n::Language;
use lousa::lesson::prelude::*;
use lousa::render::headless::HeadlessGpu;
use lousa::render::readback::Picture;
use lousa::scene::camera::ndc_from_world;

use super::{gpu, lesson_at};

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
            let lesson = lesson_at(&format!("#shading?{state}"));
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
    let before = lesson_at(&format!("#shading?{dark_side}"));
    let after = lesson_at(&format!(
        "#shading?{dark_side}&l1=point&l2=dir&l2d=-1,0.2,0.3"
    ));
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
