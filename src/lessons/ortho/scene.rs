//! What the three views draw: the world (the eye, the view volume and the objects morphing
//! under the factors applied so far, solid inside the volume and see-through outside, the
//! canonical cube, the followed corner), the window as glOrtho shows it (P = S·T as the
//! projection; the GPU clips), and a top view fitted to the morph.

use std::hash::{Hash, Hasher};
use std::sync::Arc;

use glam::{Mat4, Vec3};

use super::math::{normalization, Volume};
use super::Ortho;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Lesson, Picture};
use crate::scene::clip::{box_half_spaces, clip_mesh};
use crate::scene::palette::{FOLLOWED, TEXT, VOLUME};
use crate::scene::{Camera, Layers, Material, MeshKind, Rgba, Scene, View, LAYER_WORLD};

/// The morphing scene (world and top views).
const LAYER_MORPH: Layers = LAYER_WORLD;
/// The scene as glOrtho shows it (the window view).
const LAYER_WINDOW: Layers = 2;
const LAYER_TEXT: Layers = 4;

const OBJECT_COLORS: [Rgba; 3] = [
    Rgba::rgb(0.35, 0.7, 0.9),
    Rgba::rgb(0.9, 0.45, 0.35),
    Rgba::rgb(0.5, 0.8, 0.45),
];

/// One solid of the scene (in eye coordinates: the eye is the world's origin, looking down −z).
pub(super) struct Solid {
    id: u64,
    mesh: MeshKind,
    pub(super) world_from_object: Mat4,
    color: Rgba,
}

/// Cube A, cube B (whose corner is followed) and a sphere, at different depths.
pub(super) fn objects() -> [Solid; 3] {
    [
        Solid {
            id: 1,
            mesh: MeshKind::Cube,
            world_from_object: Mat4::from_translation(Vec3::new(-0.8, -0.3, -3.0))
                * Mat4::from_rotation_y(0.5),
            color: OBJECT_COLORS[0],
        },
        Solid {
            id: 2,
            mesh: MeshKind::Cube,
            world_from_object: Mat4::from_translation(Vec3::new(1.6, 0.5, -6.0))
                * Mat4::from_rotation_y(-0.4)
                * Mat4::from_scale(Vec3::splat(1.6)),
            color: OBJECT_COLORS[1],
        },
        Solid {
            id: 3,
            mesh: MeshKind::Sphere {
                level: 3,
                smooth: true,
            },
            world_from_object: Mat4::from_translation(Vec3::new(0.2, 0.3, -8.6))
                * Mat4::from_scale(Vec3::splat(0.8)),
            color: OBJECT_COLORS[2],
        },
    ]
}

impl Picture for Ortho {
    fn scene(&self, lang: Language) -> Scene {
        let t = self.text(lang);
        let volume = self.picture_volume();
        let transform = self.scene_transform(&volume);
        let mut scene = Scene::lit_from(Vec3::new(0.3, 0.8, 0.6));
        add_eye(&mut scene, t);
        self.add_volume_and_cube(&mut scene, t, &volume, transform);
        add_objects(&mut scene, &volume, transform);
        self.add_followed_vertex(&mut scene, transform);
        scene
    }

    /// The morphing world, the window through exactly P = S·T, and the top view.
    fn views(&self, lang: Language) -> Vec<View> {
        let t = self.text(lang);
        let volume = self.picture_volume();
        let p = normalization(&volume).unwrap_or(Mat4::IDENTITY);
        vec![
            View::world(t.get("view_world"), self.camera, LAYER_MORPH | LAYER_TEXT),
            View::new(
                "window",
                t.get("view_window"),
                // Exactly P = S·T as the projection: what glOrtho puts in the window.
                Camera::through(p),
                LAYER_WINDOW,
            ),
            View::new("top", t.get("view_top"), top_camera(&volume), LAYER_MORPH),
        ]
    }
}

impl Ortho {
    /// The view volume, moving with the scene, and (from S on) the canonical cube where it
    /// ends up.
    fn add_volume_and_cube(&self, scene: &mut Scene, t: Text, volume: &Volume, transform: Mat4) {
        let corners = volume.corners().map(|c| transform.transform_point3(c));
        scene.box_edges(&corners, VOLUME, 2.5, LAYER_MORPH);
        scene.label(
            corners[7] + Vec3::new(0.1, 0.1, 0.0),
            t.get("label_volume"),
            VOLUME,
            LAYER_TEXT,
        );
        if self.step >= 2 {
            scene.canonical_cube(LAYER_MORPH);
        }
    }

    /// The followed corner, where the morph has taken it, with its name.
    fn add_followed_vertex(&self, scene: &mut Scene, transform: Mat4) {
        let (name, vertex) = self.tracked_vertex();
        let moved = transform.transform_point3(vertex);
        scene
            .point(moved, FOLLOWED, 13.0, LAYER_MORPH | LAYER_WINDOW)
            .on_top = true;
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
    scene.arrow(
        Vec3::ZERO,
        Vec3::new(0.0, 0.0, -1.2),
        Rgba::WHITE,
        2.0,
        0.2,
        LAYER_MORPH,
    );
}

/// The objects, morphing: the part inside the volume solid, the rest see-through (clipped
/// away); and as glOrtho shows them, where the GPU clips against the cube by itself.
fn add_objects(scene: &mut Scene, volume: &Volume, transform: Mat4) {
    let (min, max) = volume.bounds();
    let inside_volume = box_half_spaces(min, max);
    for object in objects() {
        scene.mesh(
            object.mesh,
            transform * object.world_from_object,
            Material::lit(object.color).with_opacity(0.25),
            LAYER_MORPH,
        );
        let world = object.mesh.build().transformed(object.world_from_object);
        let inside = clip_mesh(&world, &inside_volume);
        if !inside.indices.is_empty() {
            let kind = scene.custom_mesh(clipped_mesh_key(object.id, min, max), Arc::new(inside));
            scene.mesh(kind, transform, Material::lit(object.color), LAYER_MORPH);
        }
        scene.mesh(
            object.mesh,
            object.world_from_object,
            Material::lit(object.color),
            LAYER_WINDOW,
        );
    }
}

/// The cache key of an object clipped to the box `min`…`max`.
fn clipped_mesh_key(id: u64, min: Vec3, max: Vec3) -> u64 {
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    id.hash(&mut hasher);
    for v in [min, max] {
        for c in v.to_array() {
            c.to_bits().hash(&mut hasher);
        }
    }
    hasher.finish()
}

/// The top view (x across, −z up the screen), fitted to what the morph passes through: the
/// view volume, the canonical cube it becomes, and the eye at the origin.
fn top_camera(volume: &Volume) -> Camera {
    let (x0, x1) = (volume.left.min(-1.0), volume.right.max(1.0));
    let (z0, z1) = ((-volume.far).min(-1.0), (-volume.near).max(1.0).max(0.0));
    let center = Vec3::new((x0 + x1) * 0.5, 0.0, (z0 + z1) * 0.5);
    // Views are about 4:3; leave a margin for the labels.
    let half = ((z1 - z0) * 0.5).max((x1 - x0) * 0.5 / 1.3) * 1.15 + 0.3;
    Camera::ortho_looking_at(center + Vec3::Y * 30.0, center, Vec3::NEG_Z, half, 60.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;
    use crate::lesson::prelude::*;

    #[test]
    fn the_window_view_projects_with_the_p_the_panel_shows() {
        let lesson = Ortho::default();
        let report = lesson.report(Language::Pt);
        let p = report.defined_matrix("P").expect("defined");
        let views = lesson.views(Language::Pt);
        let window = views
            .iter()
            .find(|v| v.id == "window")
            .expect("window view");
        assert_eq!(window.camera.clip_from_eye(1.0), p);
        // glam's glOrtho agrees with S·T (the corrected slide).
        assert_eq!(
            report
                .defined_matrix("glOrtho")
                .map(|g| g.abs_diff_eq(p, 1e-6)),
            Some(true)
        );
    }
}
