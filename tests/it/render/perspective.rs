//! The perspective lesson: p′ lands where x/(z/d), y/(z/d) say, in every view.

use glam::Vec3;
use lousa::lessons::perspective::math::project;
use lousa::lessons::perspective::{CUBE_IMAGE_COLOR, POINT_COLOR};
use lousa::scene::palette;

use super::{assert_pixel, count_color, followed, gpu, lesson_at, pixel_of, render_view, SIZE};

#[test]
fn projected_point_lands_where_the_closed_form_says() {
    let (image_color, point_color) = (followed(), POINT_COLOR.to_srgb_u8());
    let mut gpu = gpu();
    for state in [
        "d=-2&p=1,0.5,-4",
        "d=-3&p=-2,1,-6",
        "d=-1.5&p=0.8,-0.6,-2.5&obj=0",
    ] {
        let lesson = lesson_at(&format!("#perspective?{state}"));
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
                image_color,
                12,
                &format!("{state}: p' in {view_id}"),
            );
        }
        let (top, view) = render_view(&mut gpu, lesson.as_ref(), "top");
        assert_pixel(
            &top,
            pixel_of(&view, SIZE, p),
            point_color,
            12,
            &format!("{state}: p in the top view"),
        );
    }
}

#[test]
fn before_the_division_there_is_no_image_point() {
    let (image_color, point_color) = (followed(), POINT_COLOR.to_srgb_u8());
    let mut gpu = gpu();
    for step in [0, 1] {
        let lesson = lesson_at(&format!("#perspective?step={step}"));
        let (picture, _) = render_view(&mut gpu, lesson.as_ref(), "image");
        assert!(
            count_color(&picture, image_color, 12) < 5,
            "step {step}: p' drawn too early"
        );
        let (world, _) = render_view(&mut gpu, lesson.as_ref(), "world");
        assert!(
            count_color(&world, point_color, 12) > 50,
            "step {step}: p not drawn"
        );
    }
    let lesson = lesson_at("#perspective?step=2");
    let (picture, _) = render_view(&mut gpu, lesson.as_ref(), "image");
    assert!(count_color(&picture, image_color, 12) > 100);
}

#[test]
fn the_cube_image_is_m_applied_on_the_gpu() {
    let mut gpu = gpu();
    let lesson = lesson_at("#perspective?d=-2&o=-1.2,-0.6,-5");
    let (picture, view) = render_view(&mut gpu, lesson.as_ref(), "image");
    // The cube's centre projects to (x/(z/d), y/(z/d)).
    let center = Vec3::new(-1.2, -0.6, -5.0);
    let image = project(center, -2.0)
        .expect("defined")
        .projected
        .expect("finite");
    // Drawn at 85 % opacity over the background, blended in sRGB space.
    let c = CUBE_IMAGE_COLOR;
    let bg = palette::BACKGROUND;
    let blend = |a: f32, b: f32| ((0.85 * a + 0.15 * b) * 255.0).round() as u8;
    let expected = [blend(c.r, bg.r), blend(c.g, bg.g), blend(c.b, bg.b)];
    assert_pixel(
        &picture,
        pixel_of(&view, SIZE, image),
        expected,
        4,
        "cube image centre",
    );
}
