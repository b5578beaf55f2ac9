//! What the four views draw: the world (centre, plane z = d, p, its projector and image,
//! the cube and its image drawn by the GPU with M as model matrix), the image plane, and the
//! top and side views with the similar triangles.

use glam::{Mat4, Vec3};

use super::math::{project, simple_perspective, Projection, Side};
use super::state::{CHAIN, CORNER_HANDLES, HANDLE_CUBE, HANDLE_P};
use super::Perspective;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Lesson, Picture};
use crate::numfmt::{num, vec3};
use crate::scene::palette::{FOLLOWED, HELPER, PLANE, TEXT};
use crate::scene::{
    Camera, Layers, Material, MeshKind, Rgba, Scene, ShadowDraw, ShadowPaint, View, LAYER_IMAGE,
    LAYER_WORLD,
};

/// Lesson-specific layers: labels that only the top or the side view shows.
const LAYER_TOP: Layers = 4;
const LAYER_SIDE: Layers = 8;
/// Long labels that only the world view has room for.
const LAYER_WORLD_TEXT: Layers = 16;
const LAYER_PLANAR: Layers = LAYER_WORLD | LAYER_TOP | LAYER_SIDE;

/// The point p (tests look for it).
pub const POINT_COLOR: Rgba = Rgba::rgb(1.0, 0.6, 0.1);
const PROJECTOR_COLOR: Rgba = Rgba::rgb(0.98, 0.85, 0.3);
const PLANE_EDGE: Rgba = Rgba::rgb(0.55, 0.78, 1.0);
const CUBE_COLOR: Rgba = Rgba::rgb(0.3, 0.75, 0.7);
/// The cube's image, drawn flat on the plane by M (tests look for it).
pub const CUBE_IMAGE_COLOR: Rgba = Rgba::rgb(0.22, 0.6, 0.56);
const CORNER_COLOR: Rgba = Rgba::rgb(0.1, 0.3, 0.28);

impl Picture for Perspective {
    fn scene(&self, lang: Language) -> Scene {
        let t = self.text(lang);
        let d = self.picture_d();
        // `d` here is always valid, so the projection exists.
        let projection = project(self.p, d).ok();
        let mut scene = Scene::default();
        add_centre_and_plane(&mut scene, t, d, self.plane_half(projection.as_ref()));
        self.add_point(&mut scene);
        if let Some(projection) = projection {
            self.add_projector(&mut scene, &projection);
            if let (2, Some(image)) = (self.step, projection.projected) {
                self.add_image_and_similar_triangles(&mut scene, image);
            }
        }
        if self.show_cube {
            self.add_cube_and_its_image(&mut scene, d);
        }
        let image_half = self.image_half(projection.as_ref(), d);
        self.add_image_plane_axes(&mut scene, t, d, image_half);
        scene
    }

    /// The world view, the image plane as the eye sees it, and top and side views fitted
    /// around the centre, p, its image and the cube.
    fn views(&self, lang: Language) -> Vec<View> {
        let t = self.text(lang);
        let d = self.picture_d();
        let projection = project(self.p, d).ok();
        let mut lo = Vec3::new(-1.0, -1.0, d.min(0.0) - 0.5);
        let mut hi = Vec3::new(1.0, 1.0, d.max(0.0) + 0.5);
        let mut include = |v: Vec3| {
            if v.is_finite() && v.abs().max_element() < 50.0 {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        };
        include(self.p);
        if let Some(image) = projection.and_then(|p| p.projected) {
            include(image);
        }
        if self.show_cube {
            include(self.cube_center - Vec3::splat(0.8));
            include(self.cube_center + Vec3::splat(0.8));
        }
        let center = (lo + hi) * 0.5;
        let extent = (hi - lo) * 0.5;
        let top_half = extent.x.max(extent.z) * 1.2 + 0.3;
        let side_half = extent.y.max(extent.z) * 1.2 + 0.3;
        let image_half = self.image_half(projection.as_ref(), d);
        vec![
            View::world(
                t.get("view_world"),
                self.camera,
                LAYER_WORLD | LAYER_WORLD_TEXT,
            ),
            View::new(
                "image",
                t.get("view_image"),
                // From the centre of projection, looking down −z: screen x = x_p, y = y_p.
                Camera::ortho_looking_at(
                    Vec3::ZERO,
                    Vec3::NEG_Z,
                    Vec3::Y,
                    image_half,
                    d.abs() + 20.0,
                ),
                LAYER_IMAGE,
            ),
            View::new(
                "top",
                t.get("view_top"),
                Camera::ortho_looking_at(
                    Vec3::new(center.x, 60.0, center.z),
                    Vec3::new(center.x, 0.0, center.z),
                    Vec3::NEG_Z,
                    top_half,
                    200.0,
                ),
                LAYER_WORLD | LAYER_TOP,
            ),
            View::new(
                "side",
                t.get("view_side"),
                Camera::ortho_looking_at(
                    Vec3::new(60.0, center.y, center.z),
                    Vec3::new(0.0, center.y, center.z),
                    Vec3::Y,
                    side_half,
                    200.0,
                ),
                LAYER_WORLD | LAYER_SIDE,
            ),
        ]
    }
}

impl Perspective {
    /// The point p (draggable), labelled with q = M·p at step 1.
    fn add_point(&self, scene: &mut Scene) {
        let d = self.picture_d();
        scene.point(self.p, POINT_COLOR, 16.0, LAYER_PLANAR).on_top = true;
        scene.handle(HANDLE_P, self.p, None, LAYER_PLANAR);
        let p_text = if self.step == 1 {
            format!(
                "q = (x, y, z, z/d) = {}",
                crate::numfmt::vec4(self.p.extend(self.p.z / d), 2)
            )
        } else {
            format!("p = {}", vec3(self.p, 2))
        };
        scene.label(
            self.p + Vec3::new(0.2, 0.25, 0.0),
            p_text,
            POINT_COLOR,
            LAYER_WORLD_TEXT,
        );
        scene.label(
            self.p + Vec3::new(0.15, 0.15, -0.15),
            "p",
            POINT_COLOR,
            LAYER_TOP | LAYER_SIDE,
        );
    }

    /// The projector through the centre and p: dashed before M is applied, bold after.
    fn add_projector(&self, scene: &mut Scene, projection: &Projection) {
        let width = if self.step >= 1 { 3.0 } else { 1.5 };
        let dash = if self.step == 0 { 8.0 } else { 0.0 };
        let mut projector = |a: Vec3, b: Vec3| {
            scene
                .line(a, b, PROJECTOR_COLOR, width, LAYER_PLANAR)
                .dash_px = dash;
        };
        match (projection.side, projection.projected) {
            (Side::InFront, Some(image)) => {
                let far = if image.length() > self.p.length() {
                    image
                } else {
                    self.p
                };
                projector(Vec3::ZERO, far * 1.1);
            }
            (Side::Behind, Some(image)) => projector(self.p, image),
            _ => {
                // Parallel to the plane: the projector runs off to infinity.
                let direction = self.p.normalize_or(Vec3::X);
                projector(Vec3::ZERO, direction * 30.0);
            }
        }
    }

    /// p' after the division, and the similar triangles: x against z and x_p against d in
    /// the top view, y and y_p in the side view.
    fn add_image_and_similar_triangles(&self, scene: &mut Scene, image: Vec3) {
        scene
            .point(image, FOLLOWED, 16.0, LAYER_PLANAR | LAYER_IMAGE)
            .on_top = true;
        scene.label(
            image + Vec3::new(0.2, -0.35, 0.0),
            format!("p' = {}", vec3(image, 2)),
            FOLLOWED,
            LAYER_WORLD_TEXT | LAYER_IMAGE,
        );
        scene.label(
            image + Vec3::new(0.15, 0.15, 0.15),
            "p'",
            FOLLOWED,
            LAYER_TOP | LAYER_SIDE,
        );
        let p = self.p;
        let mut helper = |from: Vec3, to: Vec3, layers| {
            scene.line(from, to, HELPER, 1.5, layers).dash_px = 4.0;
        };
        helper(p, Vec3::new(0.0, p.y, p.z), LAYER_TOP);
        helper(image, Vec3::new(0.0, image.y, image.z), LAYER_TOP);
        helper(p, Vec3::new(p.x, 0.0, p.z), LAYER_SIDE);
        helper(image, Vec3::new(image.x, 0.0, image.z), LAYER_SIDE);
        let labels = [
            (Vec3::new(p.x * 0.5, p.y, p.z + 0.3), "x", HELPER, LAYER_TOP),
            (
                Vec3::new(image.x * 0.5, image.y, image.z + 0.3),
                "x_p",
                FOLLOWED,
                LAYER_TOP,
            ),
            (
                Vec3::new(p.x, p.y * 0.5, p.z + 0.3),
                "y",
                HELPER,
                LAYER_SIDE,
            ),
            (
                Vec3::new(image.x, image.y * 0.5, image.z + 0.3),
                "y_p",
                FOLLOWED,
                LAYER_SIDE,
            ),
        ];
        for (at, text, color, layers) in labels {
            scene.label(at, text, color, layers);
        }
    }

    /// The cube with its clickable corners and, after the division, its image: the cube
    /// drawn again with M as its model matrix, flat on the plane.
    fn add_cube_and_its_image(&self, scene: &mut Scene, d: f32) {
        let world_from_cube = self.world_from_cube();
        scene.mesh(
            MeshKind::Cube,
            world_from_cube,
            Material::lit(CUBE_COLOR),
            LAYER_PLANAR,
        );
        scene.handle(HANDLE_CUBE, self.cube_center, None, LAYER_PLANAR);
        for (i, corner) in self.cube_corners().into_iter().enumerate() {
            let tracked = self.tracked == Some(i as u8);
            let size = if tracked { 14.0 } else { 7.0 };
            let color = if tracked { Rgba::WHITE } else { CORNER_COLOR };
            scene.point(corner, color, size, LAYER_PLANAR).on_top = tracked;
            scene.handle(CORNER_HANDLES.handle(i), corner, None, LAYER_PLANAR);
            if tracked {
                self.add_tracked_corner(scene, i, corner, d);
            }
        }
        if let (2, Ok(m)) = (self.step, simple_perspective(d)) {
            if self.cube_projects(d) {
                scene.shadows.push(ShadowDraw {
                    mesh: MeshKind::Cube,
                    world_from_object: world_from_cube,
                    shadow_from_world: m,
                    paint: ShadowPaint::Tint(CUBE_IMAGE_COLOR.with_alpha(0.85)),
                    pass: 0,
                    layers: LAYER_WORLD | LAYER_IMAGE,
                    only_on_receivers: false,
                });
            }
        }
    }

    /// The followed corner's name and, after the division, its image and its projector.
    fn add_tracked_corner(&self, scene: &mut Scene, index: usize, corner: Vec3, d: f32) {
        scene.label(
            corner + Vec3::new(0.12, 0.12, 0.0),
            format!("v{}", index + 1),
            Rgba::WHITE,
            LAYER_PLANAR,
        );
        let image = project(corner, d).ok().and_then(|p| p.projected);
        if let (2, Some(image), true) = (self.step, image, self.cube_projects(d)) {
            scene
                .point(image, Rgba::WHITE, 12.0, LAYER_PLANAR | LAYER_IMAGE)
                .on_top = true;
            scene
                .line(
                    corner,
                    image,
                    Rgba::WHITE.with_alpha(0.6),
                    1.5,
                    LAYER_PLANAR,
                )
                .dash_px = 5.0;
        }
    }

    /// The image plane as the eye sees it: axes x_p, y_p (and, before the division, a
    /// caption saying the image appears after it).
    fn add_image_plane_axes(&self, scene: &mut Scene, t: Text, d: f32, half: f32) {
        if self.step < CHAIN.steps {
            let at = Vec3::new(-half * 0.9, -half * 0.8, d);
            scene.label(at, t.get("image_after_division"), TEXT, LAYER_IMAGE);
        }
        scene.line(
            Vec3::new(-half * 2.0, 0.0, d),
            Vec3::new(half * 2.0, 0.0, d),
            Rgba::AXIS_X,
            1.5,
            LAYER_IMAGE,
        );
        scene.line(
            Vec3::new(0.0, -half * 2.0, d),
            Vec3::new(0.0, half * 2.0, d),
            Rgba::AXIS_Y,
            1.5,
            LAYER_IMAGE,
        );
        scene.label(
            Vec3::new(half * 0.85, 0.08 * half, d),
            "x_p",
            Rgba::AXIS_X,
            LAYER_IMAGE,
        );
        scene.label(
            Vec3::new(0.04 * half, half * 0.85, d),
            "y_p",
            Rgba::AXIS_Y,
            LAYER_IMAGE,
        );
    }
}

/// Axes, the centre of projection C and the plane z = d with its edges and labels.
fn add_centre_and_plane(scene: &mut Scene, t: Text, d: f32, half: f32) {
    scene.axes(1.5, LAYER_WORLD);
    scene.point(Vec3::ZERO, Rgba::WHITE, 12.0, LAYER_PLANAR);
    scene.label(
        Vec3::new(0.15, -0.35, 0.0),
        t.get("label_centre"),
        TEXT,
        LAYER_WORLD_TEXT,
    );
    scene.label(
        Vec3::new(0.15, -0.15, 0.15),
        "C",
        TEXT,
        LAYER_TOP | LAYER_SIDE,
    );
    let world_from_plane = Mat4::from_translation(Vec3::new(0.0, 0.0, d))
        * Mat4::from_rotation_x(std::f32::consts::FRAC_PI_2)
        * Mat4::from_scale(Vec3::new(2.0 * half, 1.0, 2.0 * half));
    scene.mesh(
        MeshKind::Plane,
        world_from_plane,
        Material::unlit(PLANE.with_alpha(0.22)),
        LAYER_WORLD,
    );
    let corners = [(-half, -half), (half, -half), (half, half), (-half, half)]
        .map(|(x, y)| Vec3::new(x, y, d));
    for i in 0..4 {
        scene.line(
            corners[i],
            corners[(i + 1) % 4],
            PLANE_EDGE,
            2.0,
            LAYER_PLANAR,
        );
    }
    scene.label(
        Vec3::new(half, half, d),
        t.get("label_plane"),
        PLANE_EDGE,
        LAYER_WORLD_TEXT,
    );
    scene.label(
        Vec3::new(half * 0.6, half * 0.6, d - 0.1),
        format!("d = {}", num(d, 2)),
        PLANE_EDGE,
        LAYER_TOP | LAYER_SIDE,
    );
    // The z axis in the top and side views (the optical axis).
    scene
        .line(
            Vec3::new(0.0, 0.0, 2.0),
            Vec3::new(0.0, 0.0, -12.0),
            Rgba::AXIS_Z,
            1.5,
            LAYER_TOP | LAYER_SIDE,
        )
        .dash_px = 6.0;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;
    use crate::lesson::prelude::*;

    #[test]
    fn the_image_drawn_is_m_applied_to_the_cube() {
        let lesson = Perspective::default();
        let scene = lesson.scene(Language::Pt);
        let shadow = scene
            .shadows
            .first()
            .expect("the cube's image is drawn at step 2");
        assert_eq!(Ok(shadow.shadow_from_world), simple_perspective(lesson.d));
        let report = lesson.report(Language::Pt);
        assert_eq!(report.matrices[0].value, Ok(shadow.shadow_from_world));
    }
}
