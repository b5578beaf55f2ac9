//! What the three views draw: the world (the objects and the oblique view volume morphing by
//! H into the box, the plane z = 0, the parallel projectors of the cube's corners, the
//! followed corner), route A (each point slid along the projectors onto z = 0) and route B
//! (the sheared scene seen orthographically), both showing the window on z = 0.

use glam::{Mat4, Vec3};

use super::math::{project_along, projector_direction, shear};
use super::state::{objects, VIEW_VOLUME};
use super::Oblique;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Lesson, Picture};
use crate::lessons::ortho::math::{m_orth, morph};
use crate::scene::mesh::cube_corners;
use crate::scene::palette::{FOLLOWED, HELPER, PLANE, VOLUME};
use crate::scene::{
    Camera, Layers, Material, MeshKind, Rgba, Scene, ShadowDraw, ShadowPaint, View, LAYER_WORLD,
};

/// The 3D scene (world view).
const LAYER_3D: Layers = LAYER_WORLD;
/// The image by projecting along the projectors (route A).
const LAYER_DIRECT: Layers = 2;
/// The scene for route B (sheared, then orthographic).
const LAYER_SHEARED: Layers = 4;
const LAYER_TEXT: Layers = 8;

/// How much more than the window the two image views show (so that what falls outside the
/// window, and is clipped by glOrtho, is seen too).
const IMAGE_VIEW_MARGIN: f32 = 1.5;

/// The matrices the picture is drawn with: the shear H, the projection along the projectors
/// (route A) and the world view's morph by H.
struct Drawn {
    h: Mat4,
    along: Mat4,
    transform: Mat4,
}

impl Picture for Oblique {
    fn scene(&self, lang: Language) -> Scene {
        let t = self.text(lang);
        let (theta, phi) = self.picture_angles();
        let h = shear(theta, phi).unwrap_or(Mat4::IDENTITY);
        let d = projector_direction(theta, phi).unwrap_or(Vec3::Z);
        let drawn = Drawn {
            h,
            along: project_along(d).unwrap_or(m_orth()),
            transform: morph(h, self.morph),
        };
        let mut scene = Scene::lit_from(Vec3::new(0.3, 0.8, 0.6));
        add_volume(&mut scene, t, &drawn);
        add_plane(&mut scene, t);
        add_objects(&mut scene, &drawn);
        add_window(&mut scene, t);
        add_projectors(&mut scene, &drawn);
        add_angles(&mut scene, d);
        self.add_followed_vertex(&mut scene, &drawn);
        scene
    }

    /// The world, and the two image views: the window (the volume's front, z = 0) and a
    /// margin around it, seen orthographically.
    fn views(&self, lang: Language) -> Vec<View> {
        let t = self.text(lang);
        let image = Camera::through(image_projection());
        vec![
            View::world(t.get("view_world"), self.camera, LAYER_3D | LAYER_TEXT),
            View::new("direct", t.get("view_direct"), image, LAYER_DIRECT),
            // The sheared scene (model H), seen orthographically: the same image as route A.
            View::new("sheared", t.get("view_sheared"), image, LAYER_SHEARED),
        ]
    }
}

impl Oblique {
    /// The followed corner in the world, its image along the projectors and its sheared
    /// version.
    fn add_followed_vertex(&self, scene: &mut Scene, drawn: &Drawn) {
        let (name, vertex) = self.tracked_vertex();
        let moved = drawn.transform.transform_point3(vertex);
        scene.point(moved, FOLLOWED, 12.0, LAYER_3D).on_top = true;
        scene.label(moved + Vec3::new(0.1, 0.1, 0.0), name, FOLLOWED, LAYER_TEXT);
        let image = drawn.along.transform_point3(vertex);
        scene
            .point(image, FOLLOWED, 12.0, LAYER_3D | LAYER_DIRECT)
            .on_top = true;
        scene
            .point(
                drawn.h.transform_point3(vertex),
                FOLLOWED,
                12.0,
                LAYER_SHEARED,
            )
            .on_top = true;
    }
}

/// The image views' projection: the window and a margin, deep enough to keep everything.
fn image_projection() -> Mat4 {
    let m = IMAGE_VIEW_MARGIN;
    Mat4::orthographic_rh_gl(
        VIEW_VOLUME.left * m,
        VIEW_VOLUME.right * m,
        VIEW_VOLUME.bottom * m,
        VIEW_VOLUME.top * m,
        -30.0,
        30.0,
    )
}

/// The oblique view volume (the box sheared back by H⁻¹), morphing by H into the box.
fn add_volume(scene: &mut Scene, t: Text, drawn: &Drawn) {
    let h_inverse = drawn.h.inverse();
    let corners = VIEW_VOLUME.corners().map(|c| {
        drawn
            .transform
            .transform_point3(h_inverse.transform_point3(c))
    });
    scene.box_edges(&corners, VOLUME, 2.0, LAYER_3D);
    scene.label(
        corners[7] + Vec3::new(0.1, 0.1, 0.0),
        t.get("label_volume"),
        VOLUME,
        LAYER_TEXT,
    );
}

/// The projection plane z = 0.
fn add_plane(scene: &mut Scene, t: Text) {
    let world_from_plane = Mat4::from_rotation_x(std::f32::consts::FRAC_PI_2)
        * Mat4::from_scale(Vec3::new(6.0, 1.0, 4.0));
    scene.mesh(
        MeshKind::Plane,
        world_from_plane,
        Material::unlit(PLANE.with_alpha(0.18)),
        LAYER_3D,
    );
    scene.label(
        Vec3::new(3.0, 2.0, 0.0),
        t.get("label_plane"),
        PLANE,
        LAYER_TEXT,
    );
}

/// Each object morphing in the world, its image along the projectors (route A, drawn by the
/// GPU with the projection as a flat "shadow") and its sheared version (route B).
fn add_objects(scene: &mut Scene, drawn: &Drawn) {
    for (mesh, world_from_object, color) in objects() {
        scene.mesh(
            mesh,
            drawn.transform * world_from_object,
            Material::lit(color),
            LAYER_3D,
        );
        // Route A: each point slides along the projectors onto z = 0.
        scene.shadows.push(ShadowDraw {
            mesh,
            world_from_object,
            shadow_from_world: drawn.along,
            paint: ShadowPaint::Tint(color),
            pass: 0,
            layers: LAYER_DIRECT | LAYER_3D,
            only_on_receivers: false,
        });
        // Route B: the sheared object, seen orthographically.
        scene.mesh(
            mesh,
            drawn.h * world_from_object,
            Material::lit(color),
            LAYER_SHEARED,
        );
    }
}

/// The window on the plane z = 0, in both image views: what falls outside is clipped.
fn add_window(scene: &mut Scene, t: Text) {
    let v = VIEW_VOLUME;
    let window = [
        Vec3::new(v.left, v.bottom, 0.0),
        Vec3::new(v.right, v.bottom, 0.0),
        Vec3::new(v.right, v.top, 0.0),
        Vec3::new(v.left, v.top, 0.0),
    ];
    for k in 0..4 {
        scene
            .line(
                window[k],
                window[(k + 1) % 4],
                VOLUME,
                2.0,
                LAYER_DIRECT | LAYER_SHEARED,
            )
            .on_top = true;
    }
    scene.label(
        window[3] + Vec3::new(0.1, 0.15, 0.0),
        t.get("label_window"),
        VOLUME,
        LAYER_DIRECT | LAYER_SHEARED,
    );
}

/// How long the drawn projector direction and its shadows on the xz and yz planes are.
const ANGLE_LINE: f32 = 1.6;
/// The radius of the angle arcs.
const ANGLE_ARC: f32 = 0.7;
/// Where on the plane z = 0 the angles are drawn: in the window's lower right, clear of the
/// objects (which lie behind its left half).
const ANGLE_ORIGIN: Vec3 = Vec3::new(2.0, -1.4, 0.0);

/// The angles that define the projectors, at [`ANGLE_ORIGIN`]: θ between the x axis and the
/// projector seen from above (in the xz plane), φ between the y axis and the projector seen
/// from the side (in the yz plane), and β between the projector and the plane z = 0 (the
/// angle textbooks quote: 45° for cavalier, 63.4° for cabinet).
fn add_angles(scene: &mut Scene, d: Vec3) {
    let u = d.normalize_or(Vec3::Z);
    let in_xz = Vec3::new(u.x, 0.0, u.z).normalize_or(Vec3::Z);
    let in_yz = Vec3::new(0.0, u.y, u.z).normalize_or(Vec3::Z);
    let on_plane = Vec3::new(u.x, u.y, 0.0);
    let o = ANGLE_ORIGIN;
    scene.line(o, o + u * ANGLE_LINE, VOLUME, 2.5, LAYER_3D);
    for (shadow, color) in [(in_xz, Rgba::AXIS_X), (in_yz, Rgba::AXIS_Y)] {
        scene
            .line(o, o + shadow * ANGLE_LINE, color, 1.5, LAYER_3D)
            .dash_px = 5.0;
    }
    let theta = in_xz.z.atan2(in_xz.x);
    let phi = in_yz.z.atan2(in_yz.y);
    add_arc(scene, Vec3::X, Vec3::Z, theta, Rgba::AXIS_X, "θ");
    add_arc(scene, Vec3::Y, Vec3::Z, phi, Rgba::AXIS_Y, "φ");
    // β: from the projector's foot on the plane up to the projector (90° when it is
    // perpendicular, the orthographic case).
    let foot = on_plane.normalize_or(Vec3::X);
    let beta = u.z.clamp(-1.0, 1.0).asin();
    add_arc(scene, foot, Vec3::Z, beta, VOLUME, "β");
}

/// An arc of `angle` radians at [`ANGLE_ORIGIN`], from `from` towards `towards` (unit and
/// perpendicular), with its name at the middle.
fn add_arc(scene: &mut Scene, from: Vec3, towards: Vec3, angle: f32, color: Rgba, name: &str) {
    const SEGMENTS: usize = 16;
    let at = |a: f32| ANGLE_ORIGIN + (from * a.cos() + towards * a.sin()) * ANGLE_ARC;
    for k in 0..SEGMENTS {
        let (a, b) = (
            angle * k as f32 / SEGMENTS as f32,
            angle * (k + 1) as f32 / SEGMENTS as f32,
        );
        scene.line(at(a), at(b), color, 1.5, LAYER_3D);
    }
    let middle = at(angle * 0.5);
    scene.label(
        ANGLE_ORIGIN + (middle - ANGLE_ORIGIN) * 1.25,
        name,
        color,
        LAYER_3D,
    );
}

/// The projectors of the cube's corners (parallel, along d), down to z = 0.
fn add_projectors(scene: &mut Scene, drawn: &Drawn) {
    for corner in cube_corners(objects()[0].1) {
        let image = drawn.along.transform_point3(corner);
        scene
            .line(
                drawn.transform.transform_point3(corner),
                image,
                HELPER.with_alpha(0.7),
                1.0,
                LAYER_3D,
            )
            .dash_px = 4.0;
    }
}
