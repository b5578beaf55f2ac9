//! What the three views draw: the floor, the light L and the objects; the shadows, soft (N
//! passes from samples over a disc) and hard (one pass), each the object drawn again with
//! S as its model matrix; the chain's half-applied steps; the ray from L through the
//! followed corner to its shadow q.

use std::hash::{Hash, Hasher};
use std::sync::Arc;

use glam::{Mat4, Vec3};

use super::general::Setup;
use super::look::{
    FLOOR_HALF, GHOST_COLOR, LAYER_FLOOR, LAYER_HARD, LAYER_RAY, LAYER_SOFT, LAYER_STEPS,
    LAYER_TEXT, LAYER_TOP_TEXT, LIGHT_COLOR, SHADOW_OPACITY, SHADOW_POINT_COLOR, SUN_DISTANCE,
    VERTEX_COLOR,
};
use super::math::{disc_samples, VertexShadow, ABOVE_LIGHT_MARGIN};
use super::receiver::{
    add_area_light_outline, add_light, add_moved_plane_and_light, add_receiver, light_marker,
    plane_center,
};
use super::state::{Solid, CAMERA_TARGET, CHAIN, CORNER_HANDLES, HANDLE_CUBE, HANDLE_SPHERE};
use super::Shadow;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Lesson, Picture};
use crate::numfmt::vec3;
use crate::report::partial_product;
use crate::scene::mesh::MeshData;
use crate::scene::{
    darkening_per_pass, Camera, Light, Material, MeshKind, OrbitCamera, Scene, ShadowDraw,
    ShadowPaint, View, LAYER_WORLD,
};

impl Picture for Shadow {
    fn scene(&self, lang: Language) -> Scene {
        let t = self.text(lang);
        let setup = self.picture_setup();
        let light = if setup.is_point() {
            Light::point(setup.light_xyz(), Vec3::splat(0.85))
        } else {
            Light::directional(setup.light_xyz(), Vec3::splat(0.85))
        };
        let mut scene = Scene {
            lights: vec![light],
            ambient: Vec3::splat(0.3),
            ..Scene::default()
        };
        add_receiver(&mut scene, &setup);
        add_light(&mut scene, &setup);
        self.add_objects(&mut scene);
        let lit = setup.lights_front();
        if lit {
            if self.is_soft() {
                add_area_light_outline(&mut scene, &setup, self.area_radius);
            }
            self.add_shadows(&mut scene, &setup);
        }
        self.add_chain_step(&mut scene, t, &setup);
        self.add_tracked_vertex_and_ray(&mut scene, &setup, lit);
        scene
    }

    /// The world view (soft shadows, the chain's progress), the hard shadows beside it, and
    /// the floor from above (another plane face on).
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
        // Half-way, the scene reaches down to y = −y_l (the plane moved by −L or −p₀): the
        // camera looks at the middle.
        let setup = self.picture_setup();
        let half_way = matches!(self.step, 1 | 2) && setup.lights_front();
        let world_camera = match (half_way, setup.is_lecture_case()) {
            (true, true) => OrbitCamera {
                target: Vec3::new(0.0, (CAMERA_TARGET.y - setup.light_xyz().y) * 0.5, 0.0),
                ..self.camera
            },
            (true, false) => OrbitCamera {
                target: CAMERA_TARGET - setup.pivot() * 0.5,
                ..self.camera
            },
            _ => self.camera,
        };
        let world_title = if self.is_soft() {
            t.fill("view_world_soft", &[("n", self.samples.to_string())])
        } else {
            t.get("view_world").to_owned()
        };
        let center = plane_center(&setup);
        let normal = setup.normal().normalize_or(Vec3::Y);
        let up = if normal.y.abs() > 0.5 {
            Vec3::NEG_Z
        } else {
            Vec3::Y
        };
        let top = Camera::ortho_looking_at(center + normal * 30.0, center, up, FLOOR_HALF, 60.0);
        let top_title = if setup.plane == super::general::FLOOR {
            t.get("view_top")
        } else {
            t.get("view_top_plane")
        };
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
                top_title.to_owned(),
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

    /// The lights of the soft shadow: positions over a disc around a point light (facing
    /// the plane), or directions towards a disc around the sun.
    fn light_samples(&self, setup: &Setup) -> Vec<Setup> {
        if setup.is_point() {
            disc_samples(
                setup.light_xyz(),
                setup.normal(),
                self.area_radius,
                self.samples,
            )
            .into_iter()
            .map(|p| Setup {
                light: p.extend(1.0),
                ..*setup
            })
            .collect()
        } else {
            let center = plane_center(setup);
            disc_samples(
                light_marker(setup),
                setup.light_xyz(),
                self.area_radius,
                self.samples,
            )
            .into_iter()
            .map(|p| Setup {
                light: (p - center).extend(0.0),
                ..*setup
            })
            .collect()
        }
    }

    /// Each object drawn again with a shadow matrix: soft, N passes from light positions
    /// over a disc, each darkening its share; hard, one pass from L.
    fn add_shadows(&self, scene: &mut Scene, setup: &Setup) {
        let samples = self.light_samples(setup);
        let darkening = darkening_per_pass(SHADOW_OPACITY, samples.len());
        let hard_darkening = darkening_per_pass(SHADOW_OPACITY, 1)[0];
        for object in self.objects() {
            let Some((mesh, world_from_object)) = shadow_caster(scene, &object, setup) else {
                continue;
            };
            for (pass, sample) in samples.iter().enumerate() {
                if let Ok(shadow_from_world) = sample.matrix() {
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
            if let Ok(shadow_from_world) = setup.matrix() {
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

    /// The chain half applied (steps 1 and 2), in the world view: the plane and the light
    /// moved along, the followed vertex and the objects after the factors so far.
    fn add_chain_step(&self, scene: &mut Scene, t: Text, setup: &Setup) {
        let (Ok(factor_values), 1..=2) = (setup.factors(), self.step) else {
            return;
        };
        let values: Vec<_> = factor_values.iter().map(|m| Ok(*m)).collect();
        let Ok(so_far) = partial_product(&values, self.step) else {
            return;
        };
        add_moved_plane_and_light(scene, t, setup);
        self.add_moved_vertex(scene, setup, so_far);
        self.add_moved_objects(scene, setup, so_far);
    }

    /// The followed vertex after the factors applied so far.
    fn add_moved_vertex(&self, scene: &mut Scene, setup: &Setup, so_far: Mat4) {
        let (name, vertex) = self.tracked_vertex();
        let Some(moved) = crate::math::divide_by_w(so_far * vertex.extend(1.0)) else {
            return;
        };
        scene.point(moved, VERTEX_COLOR, 12.0, LAYER_STEPS).on_top = true;
        let [_, projection, to_origin] = setup.factor_names();
        let applied = if self.step == 1 {
            to_origin.to_owned()
        } else {
            format!("{projection}·{to_origin}")
        };
        scene.label(
            moved + Vec3::new(0.12, 0.12, 0.0),
            format!("{applied}·{name}"),
            VERTEX_COLOR,
            LAYER_STEPS,
        );
    }

    /// The objects after the factors applied so far: moved with T(−L) (a ghost), or
    /// flattened onto the moved plane with M·T(−L) (a tinted shadow).
    fn add_moved_objects(&self, scene: &mut Scene, setup: &Setup, so_far: Mat4) {
        for object in self.objects() {
            if self.step == 1 {
                let ghost = Material::lit(GHOST_COLOR).with_opacity(0.55);
                scene.mesh(
                    object.mesh,
                    so_far * object.world_from_object,
                    ghost,
                    LAYER_STEPS,
                );
            } else if let Some((mesh, world_from_object)) = shadow_caster(scene, &object, setup) {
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

    /// The followed vertex, and (with the light in front of the plane) the ray from L
    /// through it to its shadow q, or leaving the plane, dashed, when there is no shadow.
    fn add_tracked_vertex_and_ray(&self, scene: &mut Scene, setup: &Setup, lit: bool) {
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
        if !lit {
            return;
        }
        let source = if setup.is_point() {
            setup.light_xyz()
        } else {
            // A sun's ray through the vertex, from as far out as the sun's marker.
            vertex + setup.light_xyz().normalize_or(Vec3::Y) * SUN_DISTANCE * 0.5
        };
        if let Ok(VertexShadow::OnFloor(q)) = setup.shadow_of(vertex) {
            scene.line(source, q, LIGHT_COLOR, 2.0, LAYER_RAY);
            scene.point(q, SHADOW_POINT_COLOR, 13.0, LAYER_RAY).on_top = true;
            scene.label(
                q + Vec3::new(0.15, 0.0, 0.15),
                format!("q = {}", vec3(q, 2)),
                SHADOW_POINT_COLOR,
                LAYER_TEXT,
            );
        } else {
            let direction = (vertex - source).normalize_or(Vec3::Y);
            scene
                .line(
                    source,
                    source + direction * 4.0,
                    LIGHT_COLOR,
                    1.5,
                    LAYER_RAY,
                )
                .dash_px = 6.0;
        }
    }
}

/// The geometry whose shadow is drawn, with the model matrix to draw it with: the object
/// itself, or (when it reaches the light's distance from the plane or dips behind the
/// plane) only its part between the plane and the light, in world coordinates.
fn shadow_caster(scene: &mut Scene, object: &Solid, setup: &Setup) -> Option<(MeshKind, Mat4)> {
    let world = object.mesh.build().transformed(object.world_from_object);
    let points = || world.positions.iter().map(|p| Vec3::from(*p));
    if !points().any(|p| setup.beyond_light(p) || setup.behind_plane(p)) {
        return Some((object.mesh, object.world_from_object));
    }
    let spaces = setup.casting_half_spaces(2.0 * ABOVE_LIGHT_MARGIN);
    let part: MeshData = crate::scene::clip::clip_mesh(&world, &spaces);
    if part.indices.is_empty() {
        return None;
    }
    let mut hasher = std::collections::hash_map::DefaultHasher::new();
    object.id.hash(&mut hasher);
    let numbers = object.world_from_object.to_cols_array();
    let setup_numbers = [setup.plane.to_array(), setup.light.to_array()].concat();
    for v in numbers.iter().chain(&setup_numbers) {
        v.to_bits().hash(&mut hasher);
    }
    let kind = scene.custom_mesh(hasher.finish(), Arc::new(part));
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
        assert_eq!(
            on_plane.picture_setup().light,
            super::super::state::LIGHT.default
        );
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

    #[test]
    fn another_plane_and_a_sun_draw_the_product_shown_on_a_grid_in_that_plane() {
        for state in [
            "light=4,2,0.5,0&plane=1,0,0,3.5&n=1",
            "light=4,2,0.5&plane=1,0,0,3.5&n=1",
            "light=1.5,5,1&plane=0,1,-0.3,1&n=1",
        ] {
            let mut lesson = Shadow::default();
            assert!(lesson.load_state(state).is_empty(), "{state}");
            let report = lesson.report(Language::En);
            let s = report.defined_matrix("S").expect("defined");
            let closed = report.defined_matrix("S_π").expect("defined");
            let setup = lesson.setup();
            assert!(
                (closed * (1.0 / setup.pi_dot_l())).abs_diff_eq(s, 1e-5),
                "{state}"
            );
            let factors = report.chain_factors(&report.chains[0]);
            assert_eq!(partial_product(&factors, 3), Ok(s), "{state}");
            let scene = lesson.scene(Language::En);
            let hard: Vec<_> = scene
                .shadows
                .iter()
                .filter(|d| d.layers == LAYER_HARD)
                .collect();
            assert!(!hard.is_empty(), "{state}");
            assert!(hard.iter().all(|d| d.shadow_from_world == s), "{state}");
            // The receiving grid's corners lie in π.
            let grid = super::super::receiver::receiver_from_grid(&setup);
            for corner in [Vec3::new(0.5, 0.0, 0.5), Vec3::new(-0.5, 0.0, 0.3)] {
                let p = grid.transform_point3(corner);
                assert!(setup.signed_distance(p).abs() < 1e-4, "{state}: {p}");
            }
            // The chain's q and the ray's q agree.
            let facts: Vec<_> = report.facts.iter().map(|f| f.value.clone()).collect();
            assert_eq!(facts.len(), 3, "{state}: {facts:?}");
            assert_eq!(facts[1], facts[2], "{state}");
        }
    }

    #[test]
    fn a_sun_s_soft_shadow_takes_its_directions_from_a_disc_around_the_sun() {
        let mut lesson = Shadow::default();
        assert!(lesson.load_state("light=1,2,0,0&n=8&r=0.5").is_empty());
        let setup = lesson.setup();
        let samples = lesson.light_samples(&setup);
        assert_eq!(samples.len(), 8);
        let sun = light_marker(&setup);
        for sample in samples {
            assert!(!sample.is_point());
            let towards = plane_center(&setup) + sample.light_xyz();
            assert!((towards - sun).length() <= 0.5 + 1e-4);
            assert!(
                sample
                    .light_xyz()
                    .normalize()
                    .dot(setup.light_xyz().normalize())
                    > 0.99
            );
        }
    }

    #[test]
    fn general_degenerate_setups_explain_and_keep_the_last_picture() {
        for (state, key) in [
            ("light=0,1,1,0&plane=1,0,0,3.5", "notice_light_parallel"),
            ("light=0,0,0,0", "notice_no_direction"),
            ("plane=0,0,0,1", "notice_no_plane"),
            ("light=-3.5,2,0&plane=1,0,0,3.5", "notice_light_in_plane"),
            ("light=1.5,5,1&plane=0,-1,0,0", "notice_light_behind"),
        ] {
            let mut lesson = Shadow::default();
            assert!(lesson.load_state(state).is_empty(), "{state}");
            for lang in Language::ALL {
                let report = lesson.report(lang);
                let t = lesson.text(lang);
                let expected = t.get(key).split('{').next().unwrap_or_default().to_owned();
                assert!(
                    report.notices.iter().any(|n| n.text.starts_with(&expected)),
                    "{state}: {:?}",
                    report.notices
                );
                let scene = lesson.scene(lang);
                assert!(scene
                    .shadows
                    .iter()
                    .all(|s| s.shadow_from_world.is_finite()));
            }
        }
        // Behind the plane nothing is drawn; a degenerate one keeps the last valid picture.
        let mut behind = Shadow::default();
        behind.load_state("light=1.5,5,1&plane=0,-1,0,0");
        assert!(behind.scene(Language::Pt).shadows.is_empty());
        let mut parallel = Shadow::default();
        parallel.load_state("light=0,1,1,0&plane=1,0,0,3.5");
        assert!(parallel.picture_setup().degenerate().is_none());
    }
}
