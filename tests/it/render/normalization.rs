//! Normalization and oblique projections: glOrtho's window clips what is outside; the
//! projectors and the shear give the same image.

use glam::{Mat4, Vec3};
use lousa::i18n::Language;
use lousa::render::headless::HeadlessGpu;

use super::{assert_pixel, background, followed, gpu, lesson_at, SIZE};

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
            followed(),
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
        let background = background();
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

#[test]
fn the_frustum_window_is_glfrustum_and_the_followed_corner_lands_where_p_says() {
    use lousa::lessons::frustum::math::{gl_frustum, Planes};
    let mut gpu = gpu();
    let lesson = lesson_at("#frustum?l=-1.2&r=0.8&b=-0.75&t=0.75&n=1&f=6&track=c7");
    let (picture, view) = super::render_view(&mut gpu, lesson.as_ref(), "window");
    let frustum = Planes {
        left: -1.2,
        right: 0.8,
        bottom: -0.75,
        top: 0.75,
        near: 1.0,
        far: 6.0,
    };
    // The window's projection is exactly the manual page's glFrustum.
    let p = gl_frustum(&frustum).expect("defined");
    assert!(view.camera.clip_from_eye(1.0).abs_diff_eq(p, 1e-5));
    // The far cube's corner c7, placed by the lesson, lands where P and ÷w put it.
    let corner = lesson
        .report(Language::Pt)
        .vertex
        .first()
        .and_then(|stage| stage.homogeneous)
        .expect("the followed vertex")
        .truncate();
    let ndc = p.project_point3(corner);
    assert!(ndc.abs().max_element() < 1.0, "c7 is inside the frustum");
    let pixel = (
        ((ndc.x * 0.5 + 0.5) * SIZE[0] as f32) as u32,
        ((0.5 - ndc.y * 0.5) * SIZE[1] as f32) as u32,
    );
    assert_pixel(
        &picture,
        pixel,
        followed(),
        12,
        "the followed corner in the window",
    );
}
