//! What the three views draw: the world (the eye, the frustum and the objects morphing under
//! the factors applied so far — the GPU's division by w draws the projective map — the
//! canonical cube, the followed corner), the window through exactly P (the GPU clips in
//! homogeneous coordinates), and a side view of the morph.

use glam::{Mat4, Vec3};

use super::math::{frustum_matrix, Planes};
use super::Frustum;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Lesson, Picture};
use crate::scene::mesh::cube_corners;
use crate::scene::palette::{FOLLOWED, TEXT, VOLUME};
use crate::scene::{Camera, Layers, Material, MeshKind, Rgba, Scene, View, LAYER_WORLD};

/// The morphing scene (world and side views).
const LAYER_MORPH: Layers = LAYER_WORLD;
/// The scene as glFrustum shows it (the window view).
const LAYER_WINDOW: Layers = 2;
const LAYER_TEXT: Layers = 4;

const EDGE_COLOR: Rgba = Rgba::rgb(0.1, 0.12, 0.14);

/// One solid of the scene, in eye coordinates (the eye is the origin, looking down −z).
pub(super) struct Solid {
    mesh: MeshKind,
    pub(super) world_from_object: Mat4,
    color: Rgba,
}

/// A near cube, a far cube (whose corner is followed) and a sphere, inside the default
/// frustum.
pub(super) fn objects() -> [Solid; 3] {
    [
        Solid {
            mesh: MeshKind::Cube,
            world_from_object: Mat4::from_translation(Vec3::new(-0.7, -0.3, -2.2))
                * Mat4::from_rotation_y(0.5)
                * Mat4::from_scale(Vec3::splat(0.8)),
            color: Rgba::rgb(0.35, 0.7, 0.9),
        },
        Solid {
            mesh: MeshKind::Cube,
            world_from_object: Mat4::from_translation(Vec3::new(0.4, 0.3, -4.4))
                * Mat4::from_rotation_y(-0.4)
                * Mat4::from_scale(Vec3::splat(1.2)),
            color: Rgba::rgb(0.9, 0.45, 0.35),
        },
        Solid {
            mesh: MeshKind::Sphere {
                level: 3,
                smooth: true,
            },
            world_from_object: Mat4::from_translation(Vec3::new(-1.6, 0.6, -5.0))
                * Mat4::from_scale(Vec3::splat(0.9)),
            color: Rgba::rgb(0.5, 0.8, 0.45),
        },
    ]
}

/// A point through a projective map, divided by w (the map keeps w > 0 inside the frustum).
fn through(m: Mat4, p: Vec3) -> Vec3 {
    let q = m * p.extend(1.0);
    if q.w.abs() > 1e-6 {
        q.truncate() / q.w
    } else {
        q.truncate()
    }
}

impl Picture for Frustum {
    fn scene(&self, lang: Language) -> Scene {
        let t = self.text(lang);
        let frustum = self.picture_frustum();
        let transform = self.scene_transform(&frustum);
        let mut scene = Scene::default();
        add_eye(&mut scene, t);
        self.add_frustum_and_cube(&mut scene, t, &frustum, transform);
        add_objects(&mut scene, transform);
        self.add_followed_vertex(&mut scene, transform);
        scene
    }

    /// The morphing world, the window through exactly P, and the side view.
    fn views(&self, lang: Language) -> Vec<View> {
        let t = self.text(lang);
        let frustum = self.picture_frustum();
        let p = frustum_matrix(&frustum).unwrap_or(Mat4::IDENTITY);
        vec![
            View::world(t.get("view_world"), self.camera, LAYER_MORPH | LAYER_TEXT),
            View::new(
                "window",
                t.get("view_window"),
                Camera::through(p),
                LAYER_WINDOW,
            ),
            View::new(
                "side",
                t.get("view_side"),
                side_camera(&frustum),
                LAYER_MORPH,
            ),
        ]
    }
}

impl Frustum {
    /// The frustum's edges where the morph has taken them, and (once S is applied) the
    /// canonical cube where they end up.
    fn add_frustum_and_cube(&self, scene: &mut Scene, t: Text, f: &Planes, transform: Mat4) {
        let corners = f.corners().map(|c| through(transform, c));
        scene.box_edges(&corners, VOLUME, 2.5, LAYER_MORPH);
        scene.label(
            corners[7] + Vec3::new(0.1, 0.1, 0.0),
            t.get("label_frustum"),
            VOLUME,
            LAYER_TEXT,
        );
        if self.step >= 3 {
            scene.canonical_cube(LAYER_MORPH);
        }
    }

    /// The followed corner, where the morph has taken it, with its name.
    fn add_followed_vertex(&self, scene: &mut Scene, transform: Mat4) {
        let (name, vertex) = self.tracked_vertex();
        let moved = through(transform, vertex);
        scene.point(moved, FOLLOWED, 13.0, LAYER_MORPH).on_top = true;
        scene.point(vertex, FOLLOWED, 13.0, LAYER_WINDOW).on_top = true;
        scene.label(moved + Vec3::new(0.1, 0.1, 0.0), name, FOLLOWED, LAYER_TEXT);
    }
}

/// The eye at the origin, looking down −z.
fn add_eye(scene: &mut Scene, t: Text) {
    scene.point(Vec3::ZERO, Rgba::WHITE, 12.0, LAYER_MORPH);
    scene.label(
        Vec3::new(0.2, -0.3, 0.0),
        t.get("label_eye"),
        TEXT,
        LAYER_TEXT,
    );
}

/// The objects: morphing (the GPU divides by the w the projective map gives), with their
/// edges; and as glFrustum shows them.
fn add_objects(scene: &mut Scene, transform: Mat4) {
    for object in objects() {
        scene.mesh(
            object.mesh,
            transform * object.world_from_object,
            Material::unlit(object.color),
            LAYER_MORPH,
        );
        if object.mesh == MeshKind::Cube {
            let corners = cube_corners(object.world_from_object).map(|c| through(transform, c));
            scene.box_edges(&corners, EDGE_COLOR, 1.5, LAYER_MORPH);
        }
        scene.mesh(
            object.mesh,
            object.world_from_object,
            Material::lit(object.color),
            LAYER_WINDOW,
        );
    }
}

/// The side view (−z across to the left, y up), fitted to the eye, the frustum and the cube.
fn side_camera(f: &Planes) -> Camera {
    let scale = f.far / f.near;
    let y0 = (f.bottom * scale).min(f.bottom).min(-1.0);
    let y1 = (f.top * scale).max(f.top).max(1.0);
    let (z0, z1) = ((-f.far).min(-1.0), 1.0);
    let center = Vec3::new(0.0, (y0 + y1) * 0.5, (z0 + z1) * 0.5);
    let half = ((y1 - y0) * 0.5).max((z1 - z0) * 0.5 / 1.3) * 1.1 + 0.3;
    Camera::ortho_looking_at(
        center + Vec3::X * 40.0,
        center,
        Vec3::Y,
        half.min(60.0),
        120.0,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;
    use crate::lesson::prelude::*;

    #[test]
    fn the_window_projects_with_the_p_shown_and_the_morph_ends_on_the_cube() {
        let lesson = Frustum::default();
        let report = lesson.report(Language::Pt);
        let p = report.defined_matrix("P").expect("defined");
        let views = lesson.views(Language::Pt);
        let window = views.iter().find(|v| v.id == "window").expect("window");
        assert_eq!(window.camera.clip_from_eye(1.0), p);
        // With every factor applied and the morph at 1, the frustum's corners are drawn on
        // the canonical cube's.
        let mut at_clip = Frustum::default();
        at_clip.load_state("step=3&m=1");
        let frustum = at_clip.picture_frustum();
        let transform = at_clip.scene_transform(&frustum);
        let cube = cube_corners(Mat4::from_scale(Vec3::splat(2.0)));
        for (corner, expected) in frustum.corners().into_iter().zip(cube) {
            assert!(through(transform, corner).abs_diff_eq(expected, 1e-4));
        }
    }
}
