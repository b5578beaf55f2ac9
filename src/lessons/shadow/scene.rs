//! What the three views draw: the floor, the light L and the objects; the shadows, soft (N
//! passes from samples over a disc) and hard (one pass), each the object drawn again with
//! S as its model matrix; the chain's half-applied steps; the ray from L through the
//! followed corner to its shadow q.

use std::hash::{Hash, Hasher};
use std::sync::Arc;

use glam::{Mat4, Vec3};

use super::math::{
    area_light_samples, clip_to_shadow_casting, dips_below_floor, factors, reaches_light,
    shadow_matrix, shadow_of, VertexShadow, ABOVE_LIGHT_MARGIN,
};
use super::state::{
    Solid, CAMERA_TARGET, CHAIN, CORNER_HANDLES, HANDLE_CUBE, HANDLE_LIGHT, HANDLE_SPHERE,
};
use super::Shadow;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Lesson, Picture};
use crate::numfmt::vec3;
use crate::report::partial_product;
use crate::scene::mesh::MeshData;
use crate::scene::palette::FOLLOWED;
use crate::scene::{
    darkening_per_pass, Camera, Layers, Light, Material, MeshKind, OrbitCamera, Rgba, Scene,
    ShadowDraw, ShadowPaint, View, LAYER_WORLD,
};

/// Shadows with N light samples (the world view at the last step, and the top view).
const LAYER_SOFT: Layers = 4;
/// Hard shadows (one sample), for the comparison view.
const LAYER_HARD: Layers = 8;
/// What the intermediate steps show (world view only).
const LAYER_STEPS: Layers = 16;
/// The ray from L through the followed vertex to its shadow.
const LAYER_RAY: Layers = 32;
/// Long labels, world view only.
const LAYER_TEXT: Layers = 64;
/// Short labels for the top view.
const LAYER_TOP_TEXT: Layers = 128;
/// The solid floor (replaced by a see-through one while the chain is half applied).
const LAYER_FLOOR: Layers = 256;

/// Darkness of a hard shadow (the opacity of its black).
pub const SHADOW_OPACITY: f32 = 0.55;
/// The shadow point q of the followed vertex (tests look for this colour).
pub const SHADOW_POINT_COLOR: Rgba = FOLLOWED;
const FLOOR_HALF: f32 = 7.0;
/// This lesson's light floor (lighter than `palette::FLOOR`, so the shadows read).
const FLOOR_COLOR: Rgba = Rgba::rgb(0.78, 0.78, 0.74);
const LIGHT_COLOR: Rgba = Rgba::rgb(1.0, 0.9, 0.35);
/// The objects, floor and light moved by the factors applied so far.
const GHOST_COLOR: Rgba = Rgba::rgb(1.0, 0.6, 0.15);
const VERTEX_COLOR: Rgba = Rgba::WHITE;

impl Picture for Shadow {
    fn scene(&self, lang: Language) -> Scene {
        let t = self.text(lang);
        let light = self.picture_light();
        let mut scene = Scene {
            lights: vec![Light::point(light, Vec3::splat(0.85))],
            ambient: Vec3::splat(0.3),
            ..Scene::default()
        };
        add_floor(&mut scene);
        add_light(&mut scene, light);
        self.add_objects(&mut scene);
        let above_floor = light.y > 0.0;
        if above_floor {
            if self.is_soft() {
                add_area_light_outline(&mut scene, light, self.area_radius);
            }
            self.add_shadows(&mut scene, light);
        }
        self.add_chain_step(&mut scene, t, light);
        self.add_tracked_vertex_and_ray(&mut scene, light, above_floor);
        scene
    }

    /// The world view (soft shadows, the chain's progress), the hard shadows beside it, and
    /// the floor from above.
    fn views(&self, lang: Language) -> Vec<View> {
        let t = self.text(lang);
        // The world view shows the chain's progress: nothing, the half-applied steps, or the
        // shadows with the ray to q.
        let world_layers = LAYER_WORLD
            | LAYER_TEXT
            | match self.step {
                0 => LAYER_FLOOR,
                s if s == CHAIN.steps => LAYER_FLOOR | LAYER_SOFT | LAYER_RAY,
                _ => LAYER_STEPS,
            };
        // Half-way, the scene reaches down to y = −y_l: the camera looks at the middle.
        let light = self.picture_light();
        let world_camera = match self.step {
            1 | 2 if light.y > 0.0 => OrbitCamera {
                target: Vec3::new(0.0, (CAMERA_TARGET.y - light.y) * 0.5, 0.0),
                ..self.camera
            },
            _ => self.camera,
        };
        let world_title = if self.is_soft() {
            t.fill("view_world_soft", &[("n", self.samples.to_string())])
        } else {
            t.get("view_world").to_owned()
        };
        let top = Camera::ortho_looking_at(
            Vec3::new(0.0, 30.0, 0.0),
            Vec3::ZERO,
            Vec3::NEG_Z,
            FLOOR_HALF,
            60.0,
        );
        vec![
            View::world(world_title, world_camera, world_layers),
            View::new(
                "hard",
                t.get("view_hard").to_owned(),
                Camera::Orbit(self.camera),
                LAYER_WORLD | LAYER_FLOOR | LAYER_HARD,
            ),
            View::new(
                "top",
                t.get("view_top").to_owned(),
                top,
                LAYER_WORLD | LAYER_FLOOR | LAYER_SOFT | LAYER_RAY | LAYER_TOP_TEXT,
            ),
        ]
    }
}

impl Shadow {
    /// The cube and the sphere, with their handles and the cube's clickable corners.
    fn add_objects(&self, scene: &mut Scene) {
        for object in self.objects() {
            scene.mesh(
                object.mesh,
                object.world_from_object,
                Material::lit(object.color),
                LAYER_WORLD,
            );
        }
        scene.handle(HANDLE_CUBE, self.cube_center, None, LAYER_WORLD);
        scene.handle(HANDLE_SPHERE, self.sphere_center, None, LAYER_WORLD);
        for (i, corner) in self.cube_corners().into_iter().enumerate() {
            scene.handle(CORNER_HANDLES.handle(i), corner, None, LAYER_WORLD);
        }
    }

    /// Each object drawn again with a shadow matrix: soft, N passes from light positions
    /// over a disc, each darkening its share; hard, one pass from L.
    fn add_shadows(&self, scene: &mut Scene, light: Vec3) {
        let samples = area_light_samples(light, self.area_radius, self.samples);
        let darkening = darkening_per_pass(SHADOW_OPACITY, samples.len());
        let hard_darkening = darkening_per_pass(SHADOW_OPACITY, 1)[0];
        for object in self.objects() {
            let Some((mesh, world_from_object)) = shadow_caster(scene, &object, light.y) else {
                continue;
            };
            for (pass, sample) in samples.iter().enumerate() {
                if let Ok(shadow_from_world) = shadow_matrix(*sample) {
                    scene.shadows.push(ShadowDraw {
                        mesh,
                        world_from_object,
                        shadow_from_world,
                        paint: ShadowPaint::Darken(darkening[pass]),
                        pass: pass as u8,
                        layers: LAYER_SOFT,
                        only_on_receivers: true,
                    });
                }
            }
            if let Ok(shadow_from_world) = shadow_matrix(light) {
                scene.shadows.push(ShadowDraw {
                    mesh,
                    world_from_object,
                    shadow_from_world,
                    paint: ShadowPaint::Darken(hard_darkening),
                    pass: 0,
                    layers: LAYER_HARD,
                    only_on_receivers: true,
                });
            }
        }
    }

    /// The chain half applied (steps 1 and 2), in the world view: the floor and the light
    /// moved along, the followed vertex and the objects after the factors so far.
    fn add_chain_step(&self, scene: &mut Scene, t: Text, light: Vec3) {
        let (Ok(factor_values), 1..=2) = (factors(light), self.step) else {
            return;
        };
        let values: Vec<_> = factor_values.iter().map(|m| Ok(*m)).collect();
        let Ok(so_far) = partial_product(&values, self.step) else {
            return;
        };
        add_moved_floor_and_light(scene, t, light);
        self.add_moved_vertex(scene, so_far);
        self.add_moved_objects(scene, so_far, light);
    }

    /// The followed vertex after the factors applied so far.
    fn add_moved_vertex(&self, scene: &mut Scene, so_far: Mat4) {
        let (name, vertex) = self.tracked_vertex();
        let Some(moved) = crate::math::divide_by_w(so_far * vertex.extend(1.0)) else {
            return;
        };
        scene.point(moved, VERTEX_COLOR, 12.0, LAYER_STEPS).on_top = true;
        let applied = if self.step == 1 {
            "T(−L)"
        } else {
            "M·T(−L)"
        };
        scene.label(
            moved + Vec3::new(0.12, 0.12, 0.0),
            format!("{applied}·{name}"),
            VERTEX_COLOR,
            LAYER_STEPS,
        );
    }

    /// The objects after the factors applied so far: moved with T(−L) (a ghost), or
    /// flattened onto y = −y_l with M·T(−L) (a tinted shadow).
    fn add_moved_objects(&self, scene: &mut Scene, so_far: Mat4, light: Vec3) {
        for object in self.objects() {
            if self.step == 1 {
                let ghost = Material::lit(GHOST_COLOR).with_opacity(0.55);
                scene.mesh(
                    object.mesh,
                    so_far * object.world_from_object,
                    ghost,
                    LAYER_STEPS,
                );
            } else if let Some((mesh, world_from_object)) = shadow_caster(scene, &object, light.y) {
                scene.shadows.push(ShadowDraw {
                    mesh,
                    world_from_object,
                    shadow_from_world: so_far,
                    paint: ShadowPaint::Tint(GHOST_COLOR.with_alpha(0.8)),
                    pass: 0,
                    layers: LAYER_STEPS,
                    only_on_receivers: false,
                });
            }
        }
    }

    /// The followed vertex, and (with the light above the floor) the ray from L through it
    /// to its shadow q, or leaving upwards, dashed, when there is no shadow.
    fn add_tracked_vertex_and_ray(&self, scene: &mut Scene, light: Vec3, above_floor: bool) {
        let (name, vertex) = self.tracked_vertex();
        scene
            .point(vertex, VERTEX_COLOR, 12.0, LAYER_WORLD | LAYER_RAY)
            .on_top = true;
        scene.label(
            vertex + Vec3::new(0.12, 0.12, 0.0),
            name,
            VERTEX_COLOR,
            LAYER_WORLD | LAYER_RAY,
        );
        if !above_floor {
            return;
        }
        if let Ok(VertexShadow::OnFloor(q)) = shadow_of(light, vertex) {
            scene.line(light, q, LIGHT_COLOR, 2.0, LAYER_RAY);
            scene.point(q, SHADOW_POINT_COLOR, 13.0, LAYER_RAY).on_top = true;
            scene.label(
                q + Vec3::new(0.15, 0.0, 0.15),
                format!("q = {}", vec3(q, 2)),
                SHADOW_POINT_COLOR,
                LAYER_TEXT,
            );
        } else {
            let direction = (vertex - light).normalize_or(Vec3::Y);
            scene
                .line(light, light + direction * 4.0, LIGHT_COLOR, 1.5, LAYER_RAY)
                .dash_px = 6.0;
        }
    }
}

fn floor_from_plane() -> Mat4 {
    Mat4::from_scale(Vec3::new(2.0 * FLOOR_HALF, 1.0, 2.0 * FLOOR_HALF))
}

fn floor_material() -> Material {
    Material {
        specular: Vec3::splat(0.05),
        grid_spacing: 1.0,
        ..Material::lit(FLOOR_COLOR)
    }
}

/// The floor y = 0 with its grid; it receives the shadows.
fn add_floor(scene: &mut Scene) {
    scene
        .mesh(
            MeshKind::Grid { divisions: 28 },
            floor_from_plane(),
            floor_material(),
            LAYER_FLOOR,
        )
        .receives_shadows = true;
}

/// The light L with its handle, its labels and its foot on the floor (to read its height).
fn add_light(scene: &mut Scene, light: Vec3) {
    scene.point(light, LIGHT_COLOR, 18.0, LAYER_WORLD).on_top = true;
    scene.handle(HANDLE_LIGHT, light, None, LAYER_WORLD);
    scene.label(
        light + Vec3::new(0.25, 0.25, 0.0),
        format!("L = {}", vec3(light, 2)),
        LIGHT_COLOR,
        LAYER_TEXT,
    );
    scene.label(
        light + Vec3::new(0.2, 0.0, 0.2),
        "L",
        LIGHT_COLOR,
        LAYER_TOP_TEXT,
    );
    scene
        .line(
            light,
            Vec3::new(light.x, 0.0, light.z),
            LIGHT_COLOR.with_alpha(0.6),
            1.0,
            LAYER_WORLD,
        )
        .dash_px = 4.0;
}

/// The disc the soft shadow's light samples lie on.
fn add_area_light_outline(scene: &mut Scene, light: Vec3, radius: f32) {
    let n = 48;
    for k in 0..n {
        let a = |k: usize| k as f32 / n as f32 * std::f32::consts::TAU;
        let p = |k| light + Vec3::new(a(k).cos(), 0.0, a(k).sin()) * radius;
        scene.line(
            p(k),
            p(k + 1),
            LIGHT_COLOR.with_alpha(0.7),
            1.5,
            LAYER_WORLD,
        );
    }
}

/// Steps 1 and 2: the floor see-through (so that what moved below it stays visible), the
/// floor and the light moved along (the floor becomes the plane y = −y_l, L the origin).
fn add_moved_floor_and_light(scene: &mut Scene, t: Text, light: Vec3) {
    let glass = Material {
        opacity: 0.3,
        ..floor_material()
    };
    scene.mesh(
        MeshKind::Grid { divisions: 28 },
        floor_from_plane(),
        glass,
        LAYER_STEPS,
    );
    let moved_floor = Mat4::from_translation(-light) * floor_from_plane();
    scene.mesh(
        MeshKind::Plane,
        moved_floor,
        Material::unlit(GHOST_COLOR.with_alpha(0.18)),
        LAYER_STEPS,
    );
    scene
        .point(Vec3::ZERO, LIGHT_COLOR, 14.0, LAYER_STEPS)
        .on_top = true;
    scene.label(
        Vec3::new(0.2, -0.3, 0.0),
        t.get("label_light_at_origin"),
        LIGHT_COLOR,
        LAYER_STEPS,
    );
    scene
        .line(light, Vec3::ZERO, LIGHT_COLOR, 1.5, LAYER_STEPS)
        .dash_px = 6.0;
}

/// The geometry whose shadow is drawn, with the model matrix to draw it with: the object
/// itself, or (when it reaches the light's height or dips under the floor) only its part
/// between the floor and the light, in world coordinates.
fn shadow_caster(scene: &mut Scene, object: &Solid, light_y: f32) -> Option<(MeshKind, Mat4)> {
    let world = object.mesh.build().transformed(object.world_from_object);
    let points = || world.positions.iter().map(|p| Vec3::from(*p));
    if !reaches_light(light_y, points()) && !dips_below_floor(points()) {
        return Some((object.mesh, object.world_from_object));
    }
    let below: MeshData = clip_to_shadow_casting(&world, light_y - 2.0 * ABOVE_LIGHT_MARGIN);
    if below.indices.is_empty() {
        return None;
    }
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    object.id.hash(&mut hasher);
    for v in object
        .world_from_object
        .to_cols_array()
        .iter()
        .chain(&[light_y])
    {
        v.to_bits().hash(&mut hasher);
    }
    let kind = scene.custom_mesh(hasher.finish(), Arc::new(below));
    Some((kind, Mat4::IDENTITY))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;
    use crate::lesson::prelude::*;
    use crate::report::Severity;

    #[test]
    fn the_shadow_drawn_is_the_product_shown() {
        let mut lesson = Shadow::default();
        lesson.load_state("n=1");
        let report = lesson.report(Language::En);
        let s = report.defined_matrix("S").expect("defined");
        let scene = lesson.scene(Language::En);
        let hard: Vec<_> = scene
            .shadows
            .iter()
            .filter(|d| d.layers == LAYER_HARD)
            .collect();
        assert_eq!(hard.len(), 2);
        assert!(hard.iter().all(|d| d.shadow_from_world == s));
        let factors = report.chain_factors(&report.chains[0]);
        assert_eq!(partial_product(&factors, 3), Ok(s));
    }

    #[test]
    fn degenerate_lights_keep_the_last_picture() {
        for state in ["light=1,0,1", "light=1,-2,1", "light=2,1,0"] {
            let mut lesson = Shadow::default();
            lesson.load_state(state);
            for lang in Language::ALL {
                let scene = lesson.scene(lang);
                assert!(scene
                    .shadows
                    .iter()
                    .all(|s| s.shadow_from_world.is_finite()));
            }
        }
        let mut on_plane = Shadow::default();
        on_plane.load_state("light=1,0,1");
        assert_eq!(on_plane.picture_light(), super::super::state::LIGHT.default);
        let mut below = Shadow::default();
        below.load_state("light=1,-2,1");
        assert!(
            below.scene(Language::Pt).shadows.is_empty(),
            "no shadow from below the floor"
        );
    }

    #[test]
    fn parts_above_the_light_are_cut_from_the_shadow() {
        let mut lesson = Shadow::default();
        lesson.load_state("light=2.5,1,0&n=1");
        let scene = lesson.scene(Language::Pt);
        // The cube (top at 1.2) reaches the light (y = 1): its shadow uses the clipped part.
        let custom: Vec<_> = scene
            .shadows
            .iter()
            .filter_map(|s| match s.mesh {
                MeshKind::Custom(key) => scene.custom_meshes.get(&key),
                _ => None,
            })
            .collect();
        assert!(!custom.is_empty());
        for mesh in custom {
            assert!(mesh.positions.iter().all(|p| p[1] < 1.0));
        }
        assert!(lesson
            .report(Language::Pt)
            .notices
            .iter()
            .any(|n| n.severity == Severity::Info));
    }

    #[test]
    fn parts_under_the_floor_cast_no_shadow_on_it() {
        let mut lesson = Shadow::default();
        assert!(lesson
            .load_state("light=2,5,1&n=1&cube=0,-0.2,0&sphere=-2,-3,2")
            .is_empty());
        let scene = lesson.scene(Language::En);
        // The cube (−0.8 ≤ y ≤ 0.4) casts from its part above the floor only (in the soft
        // and the hard view); the sphere, wholly under the floor, casts nothing.
        let casters: Vec<_> = scene
            .shadows
            .iter()
            .filter(|s| s.only_on_receivers)
            .collect();
        assert!(!casters.is_empty());
        for caster in casters {
            let MeshKind::Custom(key) = caster.mesh else {
                panic!("a shadow not cut at the floor: {:?}", caster.mesh);
            };
            let part = &scene.custom_meshes[&key];
            assert!(part.triangle_count() > 0);
            assert!(part
                .positions
                .iter()
                .all(|p| p[1] >= -1e-5 && p[1] <= 0.4 + 1e-5));
        }
        let below = lesson.text(Language::En).get("notice_below_floor");
        assert!(lesson
            .report(Language::En)
            .notices
            .iter()
            .any(|n| n.text == below));
        // Standing on the floor (the default) needs no cut and no notice.
        let lesson = Shadow::default();
        assert!(!lesson
            .report(Language::En)
            .notices
            .iter()
            .any(|n| n.text == below));
    }
}
