//! The receiving plane and the light as the views draw them: the floor (or the plane π) with
//! its grid, the light's marker (a point light, or the sun of a directional one) with its
//! labels, the soft shadow's disc, and the plane and light moved by the chain's first steps.

use glam::{Mat4, Vec3};

use super::general::Setup;
use super::look::{
    light_coordinates, FLOOR_COLOR, FLOOR_HALF, GHOST_COLOR, LAYER_FLOOR, LAYER_STEPS, LAYER_TEXT,
    LAYER_TOP_TEXT, LIGHT_COLOR, SUN_DISTANCE,
};
use super::math::disc_axes;
use super::state::{CAMERA_TARGET, HANDLE_LIGHT};
use crate::i18n::Text;

use crate::scene::{Material, MeshKind, Scene, LAYER_WORLD};

/// Where the receiving plane is drawn: its point nearest the camera's target.
pub(super) fn plane_center(setup: &Setup) -> Vec3 {
    setup.foot_of(CAMERA_TARGET)
}

/// Where the light's marker is: the point light itself, or the sun, `SUN_DISTANCE` from
/// the plane's centre towards the light.
pub(super) fn light_marker(setup: &Setup) -> Vec3 {
    if setup.is_point() {
        setup.light_xyz()
    } else {
        plane_center(setup) + setup.light_xyz().normalize_or(Vec3::Y) * SUN_DISTANCE
    }
}

/// The receiving plane's grid: the floor y = 0 (or the plane π) as a square around its
/// centre.
pub(super) fn receiver_from_grid(setup: &Setup) -> Mat4 {
    Mat4::from_rotation_translation(setup.plane_rotation(), plane_center(setup))
        * Mat4::from_scale(Vec3::new(2.0 * FLOOR_HALF, 1.0, 2.0 * FLOOR_HALF))
}

pub(super) fn floor_material() -> Material {
    Material {
        specular: Vec3::splat(0.05),
        grid_spacing: 1.0,
        ..Material::lit(FLOOR_COLOR)
    }
}

/// The floor y = 0 (or the plane π) with its grid; it receives the shadows.
pub(super) fn add_receiver(scene: &mut Scene, setup: &Setup) {
    scene
        .mesh(
            MeshKind::Grid { divisions: 28 },
            receiver_from_grid(setup),
            floor_material(),
            LAYER_FLOOR,
        )
        .receives_shadows = true;
}

/// The light L with its handle, its labels and its foot on the plane (to read its
/// height); a directional light as a sun with a ray towards the plane.
pub(super) fn add_light(scene: &mut Scene, setup: &Setup) {
    let marker = light_marker(setup);
    scene.point(marker, LIGHT_COLOR, 18.0, LAYER_WORLD).on_top = true;
    scene.handle(HANDLE_LIGHT, marker, None, LAYER_WORLD);
    scene.label(
        marker + Vec3::new(0.25, 0.25, 0.0),
        format!("L = {}", light_coordinates(setup)),
        LIGHT_COLOR,
        LAYER_TEXT,
    );
    scene.label(
        marker + Vec3::new(0.2, 0.0, 0.2),
        "L",
        LIGHT_COLOR,
        LAYER_TOP_TEXT,
    );
    let foot = if setup.is_point() {
        setup.foot_of(setup.light_xyz())
    } else {
        plane_center(setup)
    };
    scene
        .line(marker, foot, LIGHT_COLOR.with_alpha(0.6), 1.0, LAYER_WORLD)
        .dash_px = 4.0;
}

/// The disc the soft shadow's light samples lie on (facing the plane, or the sun's).
pub(super) fn add_area_light_outline(scene: &mut Scene, setup: &Setup, radius: f32) {
    let axis = if setup.is_point() {
        setup.normal()
    } else {
        setup.light_xyz()
    };
    let n = 48;
    let (u, v) = disc_axes(axis);
    let center = light_marker(setup);
    for k in 0..n {
        let a = |k: usize| k as f32 / n as f32 * std::f32::consts::TAU;
        let p = |k| center + (u * a(k).cos() + v * a(k).sin()) * radius;
        scene.line(
            p(k),
            p(k + 1),
            LIGHT_COLOR.with_alpha(0.7),
            1.5,
            LAYER_WORLD,
        );
    }
}

/// Steps 1 and 2: the plane see-through (so that what moved behind it stays visible), the
/// plane and the light moved along (the floor becomes the plane y = −y_l, L the origin; a
/// sun's plane goes through the origin).
pub(super) fn add_moved_plane_and_light(scene: &mut Scene, t: Text, setup: &Setup) {
    let glass = Material {
        opacity: 0.3,
        ..floor_material()
    };
    scene.mesh(
        MeshKind::Grid { divisions: 28 },
        receiver_from_grid(setup),
        glass,
        LAYER_STEPS,
    );
    let pivot = setup.pivot();
    let moved = Mat4::from_translation(-pivot) * receiver_from_grid(setup);
    scene.mesh(
        MeshKind::Plane,
        moved,
        Material::unlit(GHOST_COLOR.with_alpha(0.18)),
        LAYER_STEPS,
    );
    let (color, label) = if setup.is_point() {
        (LIGHT_COLOR, "label_light_at_origin")
    } else {
        (GHOST_COLOR, "label_plane_at_origin")
    };
    scene.point(Vec3::ZERO, color, 14.0, LAYER_STEPS).on_top = true;
    scene.label(Vec3::new(0.2, -0.3, 0.0), t.get(label), color, LAYER_STEPS);
    scene
        .line(pivot, Vec3::ZERO, color, 1.5, LAYER_STEPS)
        .dash_px = 6.0;
}
