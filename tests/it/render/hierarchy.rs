//! Hierarchies: the robot's end effector and arms, the instances and the car, drawn where
//! their matrices put them.

use glam::Vec3;
use lousa::i18n::Language;
use lousa::render::headless::HeadlessGpu;

use super::{assert_pixel, background, followed, gpu, lesson_at, pixel_of, SIZE};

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
        let lesson = lesson_at(&format!("#robot?{state}"));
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
                followed(),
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
        let lesson = lesson_at(&format!("#instances?{state}"));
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
        &background(),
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
