//! Lesson 2 — perspective shadows (docs/lessons.md §2), id `shadow`.
//!
//! The shadow of an object on the floor y = 0 cast by a point light L is the object drawn a
//! second time with `T(L) · M · T(−L)` as its model matrix. Link keys: `light` (x,y,z),
//! `step` (0 = nothing, 1 = T(−L), 2 = M·T(−L), 3 = the whole chain), `cube` (x,y,z),
//! `rot` (the cube's turn about y, degrees), `sphere` (x,y,z), `n` (light samples for the
//! soft shadow, 1 = hard), `r` (radius of the area light), `track` (the cube corner followed
//! through the chain, `c1`…`c8`), `yaw`, `pitch`, `dist` (camera).

pub mod math;

use std::hash::{Hash, Hasher};
use std::sync::Arc;

use glam::{Mat4, Vec2, Vec3};

use self::math::{
    area_light_samples, clip_to_shadow_casting, closed_form, dips_below_floor, factors,
    reaches_light, shadow_matrix, shadow_of, Degenerate, VertexShadow, ABOVE_LIGHT_MARGIN,
};
use crate::i18n::{Catalog, Language};
use crate::lesson::params::{OrbitParams, Scalar, Vector3, XYZ};
use crate::lesson::Lesson;
use crate::numfmt::{num, vec3};
use crate::report::{
    partial_product, vertex_stages, ChainEntry, Fact, MatrixEntry, Notice, Report, Severity,
};
use crate::scene::darkening_per_pass;
use crate::scene::mesh::MeshData;
use crate::scene::{
    Camera, Layers, Light, Material, MeshKind, OrbitCamera, Rgba, Scene, ShadowDraw, ShadowPaint,
    View, LAYER_WORLD,
};
use crate::url_state::{StateReader, StateWriter, Warning};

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

const LIGHT: Vector3 = Vector3 {
    key: "light",
    names: XYZ,
    min: -10.0,
    max: 10.0,
    default: Vec3::new(1.5, 5.0, 1.0),
    step: 0.01,
    unit: "",
};
const CUBE: Vector3 = Vector3 {
    key: "cube",
    names: XYZ,
    min: -6.0,
    max: 6.0,
    default: Vec3::new(0.0, 0.6, 0.0),
    step: 0.01,
    unit: "",
};
const ROT: Scalar = Scalar {
    key: "rot",
    min: -180.0,
    max: 180.0,
    default: 30.0,
    step: 0.5,
    unit: "°",
};
const SPHERE: Vector3 = Vector3 {
    key: "sphere",
    names: XYZ,
    min: -6.0,
    max: 6.0,
    default: Vec3::new(-1.8, 0.8, 1.4),
    step: 0.01,
    unit: "",
};
const RADIUS: Scalar = Scalar {
    key: "r",
    min: 0.0,
    max: 2.0,
    default: 0.35,
    step: 0.01,
    unit: "",
};
const MAX_SAMPLES: i32 = 64;
const DEFAULT_SAMPLES: i32 = 16;
const STEPS: usize = 3;
const CHAIN: &str = "S";
const CUBE_SIZE: f32 = 1.2;
const SPHERE_RADIUS: f32 = 0.8;
const SPHERE_MESH: MeshKind = MeshKind::Sphere {
    level: 4,
    smooth: true,
};
const FLOOR_HALF: f32 = 7.0;
/// Darkness of a hard shadow (the opacity of its black).
pub const SHADOW_OPACITY: f32 = 0.55;
const CAMERA_TARGET: Vec3 = Vec3::new(0.0, 1.0, 0.0);

const HANDLE_LIGHT: u32 = 0;
const HANDLE_CUBE: u32 = 1;
const HANDLE_SPHERE: u32 = 2;
const HANDLE_CORNER: u32 = 10;
const TRACK_OPTIONS: [(&str, u8); 8] = [
    ("c1", 0),
    ("c2", 1),
    ("c3", 2),
    ("c4", 3),
    ("c5", 4),
    ("c6", 5),
    ("c7", 6),
    ("c8", 7),
];
const DEFAULT_TRACK: u8 = 7;

const BACKGROUND: Rgba = Rgba::rgb(0.12, 0.15, 0.18);
const FLOOR_COLOR: Rgba = Rgba::rgb(0.78, 0.78, 0.74);
const CUBE_COLOR: Rgba = Rgba::rgb(0.3, 0.62, 0.85);
const SPHERE_COLOR: Rgba = Rgba::rgb(0.85, 0.42, 0.35);
const LIGHT_COLOR: Rgba = Rgba::rgb(1.0, 0.9, 0.35);
const GHOST_COLOR: Rgba = Rgba::rgb(1.0, 0.6, 0.15);
/// The shadow point q of the followed vertex (tests look for this colour).
pub const SHADOW_POINT_COLOR: Rgba = Rgba::rgb(0.95, 0.3, 0.85);
const VERTEX_COLOR: Rgba = Rgba::WHITE;

/// The main view's camera and its link keys `yaw`, `pitch`, `dist`.
const CAMERA: OrbitParams = OrbitParams {
    target: CAMERA_TARGET,
    yaw_deg: 35.0,
    pitch_deg: 28.0,
    distance: 15.0,
    min_distance: 1.0,
};

fn catalog() -> &'static Catalog {
    crate::bundled_catalog!("shadow.toml")
}

/// The lesson and its state.
pub struct Shadow {
    light: Vec3,
    step: usize,
    cube_center: Vec3,
    cube_turn_deg: f32,
    sphere_center: Vec3,
    samples: usize,
    area_radius: f32,
    tracked: u8,
    camera: OrbitCamera,
    /// The last light with a defined shadow matrix: the picture keeps it while y_l = 0.
    last_valid_light: Vec3,
}

impl Default for Shadow {
    fn default() -> Self {
        Self {
            light: LIGHT.default,
            step: STEPS,
            cube_center: CUBE.default,
            cube_turn_deg: ROT.default,
            sphere_center: SPHERE.default,
            samples: DEFAULT_SAMPLES as usize,
            area_radius: RADIUS.default,
            tracked: DEFAULT_TRACK,
            camera: CAMERA.default_camera(),
            last_valid_light: LIGHT.default,
        }
    }
}

/// One object of the scene.
struct Object {
    id: u64,
    mesh: MeshKind,
    world_from_object: Mat4,
    color: Rgba,
}

impl Shadow {
    fn settle(&mut self) {
        self.light = LIGHT.settle(self.light);
        self.cube_center = CUBE.settle(self.cube_center);
        self.cube_turn_deg = ROT.settle(self.cube_turn_deg);
        self.sphere_center = SPHERE.settle(self.sphere_center);
        self.area_radius = RADIUS.settle(self.area_radius);
        self.samples = self.samples.clamp(1, MAX_SAMPLES as usize);
        self.step = self.step.min(STEPS);
        self.tracked %= 8;
        self.camera = CAMERA.settle(self.camera);
        if shadow_matrix(self.light).is_ok() {
            self.last_valid_light = self.light;
        }
    }

    /// The light the picture is drawn with (the last valid one while y_l = 0).
    fn picture_light(&self) -> Vec3 {
        if shadow_matrix(self.light).is_ok() {
            self.light
        } else {
            self.last_valid_light
        }
    }

    fn world_from_cube(&self) -> Mat4 {
        Mat4::from_translation(self.cube_center)
            * Mat4::from_rotation_y(self.cube_turn_deg.to_radians())
            * Mat4::from_scale(Vec3::splat(CUBE_SIZE))
    }

    fn objects(&self) -> [Object; 2] {
        [
            Object {
                id: 1,
                mesh: MeshKind::Cube,
                world_from_object: self.world_from_cube(),
                color: CUBE_COLOR,
            },
            Object {
                id: 2,
                mesh: SPHERE_MESH,
                world_from_object: Mat4::from_translation(self.sphere_center)
                    * Mat4::from_scale(Vec3::splat(SPHERE_RADIUS)),
                color: SPHERE_COLOR,
            },
        ]
    }

    fn cube_corners(&self) -> [Vec3; 8] {
        crate::scene::mesh::cube_corners(self.world_from_cube())
    }

    fn tracked_vertex(&self) -> (String, Vec3) {
        let i = usize::from(self.tracked) % 8;
        (format!("v{}", i + 1), self.cube_corners()[i])
    }

    /// Whether any part of any object is at or above the light, and whether any part is
    /// under the floor (no shadow on the floor for those parts).
    fn objects_reach_light_or_floor(&self, light: Vec3) -> (bool, bool) {
        let (mut reach, mut below) = (false, false);
        for object in self.objects() {
            let mesh = object.mesh.build().transformed(object.world_from_object);
            let points = || mesh.positions.iter().map(|p| Vec3::from(*p));
            reach |= reaches_light(light.y, points());
            below |= dips_below_floor(points());
        }
        (reach, below)
    }

    /// The geometry whose shadow is drawn, with the model matrix to draw it with: the object
    /// itself, or (when it reaches the light's height) only its part below the light, in
    /// world coordinates.
    fn shadow_caster(
        &self,
        scene: &mut Scene,
        object: &Object,
        light_y: f32,
    ) -> Option<(MeshKind, Mat4)> {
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

    fn text(&self, lang: Language, key: &'static str) -> &'static str {
        catalog().get(lang, key)
    }
}

fn translation_cells(sign: &str) -> [[String; 4]; 4] {
    let t = |axis: &str| format!("{sign}{axis}_l");
    [
        ["1".into(), "0".into(), "0".into(), t("x")],
        ["0".into(), "1".into(), "0".into(), t("y")],
        ["0".into(), "0".into(), "1".into(), t("z")],
        ["0".into(), "0".into(), "0".into(), "1".into()],
    ]
}

impl Lesson for Shadow {
    fn id(&self) -> &'static str {
        "shadow"
    }

    fn catalog(&self) -> &'static Catalog {
        catalog()
    }

    fn load_state(&mut self, query: &str) -> Vec<Warning> {
        *self = Self::default();
        let mut r = StateReader::new(query);
        self.light = LIGHT.read(&mut r);
        self.step = r.int("step", 0..=STEPS as i32, STEPS as i32) as usize;
        self.cube_center = CUBE.read(&mut r);
        self.cube_turn_deg = ROT.read(&mut r);
        self.sphere_center = SPHERE.read(&mut r);
        self.samples = r.int("n", 1..=MAX_SAMPLES, DEFAULT_SAMPLES) as usize;
        self.area_radius = RADIUS.read(&mut r);
        self.tracked = r.choice("track", &TRACK_OPTIONS, DEFAULT_TRACK);
        self.camera = CAMERA.read(&mut r);
        self.settle();
        r.finish()
    }

    fn state_query(&self) -> String {
        let mut w = StateWriter::new();
        LIGHT.write(&mut w, self.light);
        w.int("step", self.step as i32);
        CUBE.write(&mut w, self.cube_center);
        ROT.write(&mut w, self.cube_turn_deg);
        SPHERE.write(&mut w, self.sphere_center);
        w.int("n", self.samples as i32);
        RADIUS.write(&mut w, self.area_radius);
        w.choice("track", TRACK_OPTIONS[usize::from(self.tracked) % 8].0);
        CAMERA.write(&mut w, &self.camera);
        w.finish()
    }

    fn report(&self, lang: Language) -> Report {
        let t = |key| self.text(lang, key);
        let undefined = |_: Degenerate| t("undefined_light_on_plane").to_owned();
        let light = self.light;
        // The translations always exist; only M can be undefined (y_l = 0).
        let m_value = math::projection_from_light(light.y).map_err(undefined);
        let t_minus_l = MatrixEntry::new(
            "T(−L)",
            t("matrix_to_origin"),
            "T(−x_l, −y_l, −z_l)",
            Ok(math::translation(-light)),
        );
        let t_minus_l = MatrixEntry {
            symbolic_cells: Some(translation_cells("−")),
            ..t_minus_l
        };
        let m = MatrixEntry::new("M", t("matrix_projection"), "M(y_l)", m_value.clone())
            .with_cells([
                ["1", "0", "0", "0"],
                ["0", "1", "0", "0"],
                ["0", "0", "1", "0"],
                ["0", "−1/y_l", "0", "0"],
            ]);
        let t_l = MatrixEntry::new(
            "T(L)",
            t("matrix_back"),
            "T(x_l, y_l, z_l)",
            Ok(math::translation(light)),
        );
        let t_l = MatrixEntry {
            symbolic_cells: Some(translation_cells("")),
            ..t_l
        };
        let product = MatrixEntry::new(
            "S",
            t("matrix_shadow"),
            "S = T(L)·M·T(−L)",
            shadow_matrix(light).map_err(undefined),
        )
        .with_cells([
            ["1", "−x_l/y_l", "0", "0"],
            ["0", "0", "0", "0"],
            ["0", "−z_l/y_l", "1", "0"],
            ["0", "−1/y_l", "0", "1"],
        ]);
        let (vertex_name, vertex) = self.tracked_vertex();
        let chain = ChainEntry {
            id: CHAIN.to_owned(),
            name: t("chain_name").to_owned(),
            factors: vec!["T(L)".to_owned(), "M".to_owned(), "T(−L)".to_owned()],
            divide: false,
            step: self.step,
            vertex_name: vertex_name.clone(),
            captions: vec![
                t("step_0").into(),
                t("step_1").into(),
                t("step_2").into(),
                t("step_3").into(),
            ],
        };
        let chain_factors = [
            Ok(math::translation(light)),
            m_value,
            Ok(math::translation(-light)),
        ];
        let mut stages = vertex_stages(
            &chain,
            &chain_factors,
            vertex.extend(1.0),
            t("no_shadow_short"),
        );
        // A vertex at or above the light (or a light under the floor) has no shadow: after
        // the projection the tracker shows the homogeneous result (w says why) but no point.
        let no_real_shadow =
            light.y < 0.0 || matches!(shadow_of(light, vertex), Ok(VertexShadow::NoneAboveLight));
        if no_real_shadow {
            for stage in stages.iter_mut().skip(2) {
                if stage.divided.take().is_some() {
                    stage.note = Some(t("not_a_shadow_short").to_owned());
                }
            }
        }

        let mut notices = Vec::new();
        let mut facts = Vec::new();
        let warn = |text: String| Notice {
            severity: Severity::Warning,
            text,
        };
        match shadow_of(light, vertex) {
            Err(Degenerate::LightOnPlane) => notices.push(warn(catalog().fill(
                lang,
                "notice_light_on_plane",
                &[("light", vec3(self.last_valid_light, 2))],
            ))),
            Ok(_) if light.y < 0.0 => notices.push(warn(t("notice_light_below").to_owned())),
            Ok(shadow) => {
                let by_chain = match shadow {
                    VertexShadow::OnFloor(q) => {
                        format!("({}, {}, {})", num(q.x, 3), num(q.y, 3), num(q.z, 3))
                    }
                    VertexShadow::NoneAboveLight => t("no_shadow_short").to_owned(),
                };
                let by_formula = closed_form(light, vertex).map_or_else(
                    || t("no_shadow_short").to_owned(),
                    |q| format!("({}, {}, {})", num(q.x, 3), num(q.y, 3), num(q.z, 3)),
                );
                facts.push(Fact {
                    label: catalog().fill(lang, "fact_chain", &[("v", vertex_name.clone())]),
                    value: by_chain,
                });
                facts.push(Fact {
                    label: catalog().fill(lang, "fact_closed_form", &[("v", vertex_name.clone())]),
                    value: by_formula,
                });
                if shadow == VertexShadow::NoneAboveLight {
                    notices.push(warn(catalog().fill(
                        lang,
                        "notice_vertex_above",
                        &[("v", vertex_name.clone())],
                    )));
                }
                let (reach_light, below_floor) = self.objects_reach_light_or_floor(light);
                if reach_light {
                    notices.push(Notice::info(t("notice_clipped")));
                }
                if below_floor {
                    notices.push(Notice::info(t("notice_below_floor")));
                }
            }
        }
        if self.samples > 1 && self.area_radius > 0.0 {
            notices.push(Notice::info(catalog().fill(
                lang,
                "notice_soft",
                &[
                    ("n", self.samples.to_string()),
                    ("alpha", num(SHADOW_OPACITY / self.samples as f32, 3)),
                ],
            )));
        }
        Report {
            matrices: vec![t_minus_l, m, t_l, product],
            chains: vec![chain],
            vertex: stages,
            facts,
            notices,
        }
    }

    fn scene(&self, lang: Language) -> Scene {
        let t = |key| self.text(lang, key);
        let light = self.picture_light();
        let mut scene = Scene {
            lights: vec![Light::point(light, Vec3::splat(0.85))],
            ambient: Vec3::splat(0.3),
            ..Scene::default()
        };

        // The floor (it receives shadows) and its grid, the light and the objects.
        let floor_from_plane = Mat4::from_scale(Vec3::new(2.0 * FLOOR_HALF, 1.0, 2.0 * FLOOR_HALF));
        let floor = Material {
            specular: Vec3::splat(0.05),
            grid_spacing: 1.0,
            ..Material::lit(FLOOR_COLOR)
        };
        scene
            .mesh(
                MeshKind::Grid { divisions: 28 },
                floor_from_plane,
                floor,
                LAYER_FLOOR,
            )
            .receives_shadows = true;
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
        // The light's foot on the floor, to read its height.
        scene
            .line(
                light,
                Vec3::new(light.x, 0.0, light.z),
                LIGHT_COLOR.with_alpha(0.6),
                1.0,
                LAYER_WORLD,
            )
            .dash_px = 4.0;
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
            scene.handle(HANDLE_CORNER + i as u32, corner, None, LAYER_WORLD);
        }

        let above_floor = light.y > 0.0;
        // Soft shadows: N passes from light positions over a disc; the hard one: N = 1.
        if above_floor {
            let samples = area_light_samples(light, self.area_radius, self.samples);
            if self.samples > 1 && self.area_radius > 0.0 {
                let n = 48;
                for k in 0..n {
                    let a = |k: usize| k as f32 / n as f32 * std::f32::consts::TAU;
                    let p = |k| light + Vec3::new(a(k).cos(), 0.0, a(k).sin()) * self.area_radius;
                    scene.line(
                        p(k),
                        p(k + 1),
                        LIGHT_COLOR.with_alpha(0.7),
                        1.5,
                        LAYER_WORLD,
                    );
                }
            }
            let darkening = darkening_per_pass(SHADOW_OPACITY, samples.len());
            let hard_darkening = darkening_per_pass(SHADOW_OPACITY, 1)[0];
            for object in self.objects() {
                let Some((mesh, world_from_object)) =
                    self.shadow_caster(&mut scene, &object, light.y)
                else {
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

        // The intermediate steps of the chain, in the world view.
        if let (Ok(factor_values), 1..=2) = (factors(light), self.step) {
            let values: Vec<_> = factor_values.iter().map(|m| Ok(*m)).collect();
            if let Ok(so_far) = partial_product(&values, self.step) {
                // The floor, see-through so that what moved below it stays visible.
                let glass = Material {
                    opacity: 0.3,
                    ..floor
                };
                scene.mesh(
                    MeshKind::Grid { divisions: 28 },
                    floor_from_plane,
                    glass,
                    LAYER_STEPS,
                );
                // The floor and the light moved along: the floor becomes the plane y = −y_l.
                let moved_floor = Mat4::from_translation(-light) * floor_from_plane;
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
                    t("label_light_at_origin"),
                    LIGHT_COLOR,
                    LAYER_STEPS,
                );
                scene
                    .line(light, Vec3::ZERO, LIGHT_COLOR, 1.5, LAYER_STEPS)
                    .dash_px = 6.0;
                // The followed vertex after the factors applied so far.
                let (name, vertex) = self.tracked_vertex();
                let moved = so_far * vertex.extend(1.0);
                if let Some(moved) = crate::math::divide_by_w(moved) {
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
                for object in self.objects() {
                    if self.step == 1 {
                        let ghost = Material::lit(GHOST_COLOR).with_opacity(0.55);
                        scene.mesh(
                            object.mesh,
                            so_far * object.world_from_object,
                            ghost,
                            LAYER_STEPS,
                        );
                    } else if let Some((mesh, world_from_object)) =
                        self.shadow_caster(&mut scene, &object, light.y)
                    {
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
        }

        // The followed vertex, and the ray from L through it to its shadow q.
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
        if above_floor {
            match shadow_of(light, vertex) {
                Ok(VertexShadow::OnFloor(q)) => {
                    scene.line(light, q, LIGHT_COLOR, 2.0, LAYER_RAY);
                    scene.point(q, SHADOW_POINT_COLOR, 13.0, LAYER_RAY).on_top = true;
                    scene.label(
                        q + Vec3::new(0.15, 0.0, 0.15),
                        format!("q = {}", vec3(q, 2)),
                        SHADOW_POINT_COLOR,
                        LAYER_TEXT,
                    );
                }
                _ => {
                    // No shadow: show the ray leaving upwards, dashed.
                    let direction = (vertex - light).normalize_or(Vec3::Y);
                    scene
                        .line(light, light + direction * 4.0, LIGHT_COLOR, 1.5, LAYER_RAY)
                        .dash_px = 6.0;
                }
            }
        }
        scene
    }

    fn views(&self, lang: Language) -> Vec<View> {
        let t = |key| self.text(lang, key).to_owned();
        // The world view shows the chain's progress: nothing, the half-applied steps, or the
        // shadows with the ray to q.
        let world_layers = LAYER_WORLD
            | LAYER_TEXT
            | match self.step {
                0 => LAYER_FLOOR,
                STEPS => LAYER_FLOOR | LAYER_SOFT | LAYER_RAY,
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
        let soft_title = if self.samples > 1 && self.area_radius > 0.0 {
            catalog().fill(lang, "view_world_soft", &[("n", self.samples.to_string())])
        } else {
            t("view_world")
        };
        let view = |id, title, camera, layers| View {
            id,
            title,
            camera,
            layers,
            background: BACKGROUND,
        };
        vec![
            view(
                "world",
                soft_title,
                Camera::Orbit(world_camera),
                world_layers,
            ),
            view(
                "hard",
                t("view_hard"),
                Camera::Orbit(self.camera),
                LAYER_WORLD | LAYER_FLOOR | LAYER_HARD,
            ),
            view(
                "top",
                t("view_top"),
                Camera::ortho_looking_at(
                    Vec3::new(0.0, 30.0, 0.0),
                    Vec3::ZERO,
                    Vec3::NEG_Z,
                    FLOOR_HALF,
                    60.0,
                ),
                LAYER_WORLD | LAYER_FLOOR | LAYER_SOFT | LAYER_RAY | LAYER_TOP_TEXT,
            ),
        ]
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = |key| catalog().get(lang, key);
        LIGHT.drag(ui, t("param_light"), &mut self.light);
        ui.horizontal_wrapped(|ui| {
            ui.label(t("presets"));
            let presets: [(&str, Vec3); 4] = [
                ("preset_high", Vec3::new(1.5, 5.0, 1.0)),
                ("preset_low", Vec3::new(3.0, 1.8, 0.5)),
                ("preset_below_top", Vec3::new(2.5, 1.0, 0.0)),
                ("preset_on_floor", Vec3::new(2.0, 0.0, 1.0)),
            ];
            for (key, light) in presets {
                if ui.button(t(key)).clicked() {
                    self.light = light;
                }
            }
        });
        let mut samples = self.samples as f32;
        let n = Scalar {
            key: "n",
            min: 1.0,
            max: MAX_SAMPLES as f32,
            default: DEFAULT_SAMPLES as f32,
            step: 1.0,
            unit: "",
        };
        if n.slider(ui, t("param_samples"), &mut samples) {
            self.samples = samples as usize;
        }
        RADIUS.slider(ui, t("param_radius"), &mut self.area_radius);
        egui::CollapsingHeader::new(t("objects"))
            .id_salt("shadow_objects")
            .show(ui, |ui| {
                CUBE.drag(ui, t("param_cube"), &mut self.cube_center);
                ROT.slider(ui, t("param_rot"), &mut self.cube_turn_deg);
                SPHERE.drag(ui, t("param_sphere"), &mut self.sphere_center);
            });
        CAMERA.ui(ui, lang, &mut self.camera);
        self.settle();
    }

    fn drag_handle(&mut self, handle: u32, point_in_world: Vec3) {
        match handle {
            HANDLE_LIGHT => self.light = point_in_world,
            HANDLE_CUBE => self.cube_center = point_in_world,
            HANDLE_SPHERE => self.sphere_center = point_in_world,
            corner if (HANDLE_CORNER..HANDLE_CORNER + 8).contains(&corner) => {
                let i = (corner - HANDLE_CORNER) as usize;
                self.cube_center += point_in_world - self.cube_corners()[i];
            }
            _ => {}
        }
        self.settle();
    }

    fn pick_handle(&mut self, handle: u32) {
        if (HANDLE_CORNER..HANDLE_CORNER + 8).contains(&handle) {
            self.tracked = (handle - HANDLE_CORNER) as u8;
        }
    }

    fn set_orbit(&mut self, view: &str, camera: OrbitCamera) {
        if view == "world" || view == "hard" {
            self.camera = camera;
            self.settle();
        }
    }

    fn set_step(&mut self, chain: &str, step: usize) {
        if chain == CHAIN {
            self.step = step.min(STEPS);
        }
    }
}

/// The shadow point of the default state's followed vertex (for tests).
pub fn shadow_point_of(state: &str) -> Option<Vec3> {
    let mut lesson = Shadow::default();
    lesson.load_state(state);
    let (_, vertex) = lesson.tracked_vertex();
    match shadow_of(lesson.light, vertex) {
        Ok(VertexShadow::OnFloor(q)) => Some(q),
        _ => None,
    }
}

/// The shadows of the cube's corners and centre for a state (for tests probing pixels).
pub fn cube_shadow_points(state: &str) -> (Vec<Vec2>, Vec2) {
    let mut lesson = Shadow::default();
    lesson.load_state(state);
    let light = lesson.light;
    let project = |p: Vec3| match shadow_of(light, p) {
        Ok(VertexShadow::OnFloor(q)) => Some(Vec2::new(q.x, q.z)),
        _ => None,
    };
    let corners = lesson
        .cube_corners()
        .into_iter()
        .filter_map(project)
        .collect();
    let center = project(lesson.cube_center).unwrap_or(Vec2::ZERO);
    (corners, center)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_round_trips_through_the_link() {
        let link = "light=2,4.5,-1&step=2&cube=0.5,0.6,0&rot=45&sphere=-2,1,2&n=8&r=0.5&track=c3&yaw=10&pitch=30&dist=12";
        let mut lesson = Shadow::default();
        assert!(lesson.load_state(link).is_empty());
        assert_eq!(lesson.state_query(), link);
    }

    #[test]
    fn the_shadow_drawn_is_the_product_shown() {
        let mut lesson = Shadow::default();
        lesson.load_state("n=1");
        let report = lesson.report(Language::En);
        let s = report
            .matrix("S")
            .and_then(|m| m.value.clone().ok())
            .expect("defined");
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
    fn degenerate_lights_explain_and_keep_the_last_picture() {
        for state in ["light=1,0,1", "light=1,-2,1", "light=2,1,0"] {
            let mut lesson = Shadow::default();
            lesson.load_state(state);
            for lang in Language::ALL {
                let report = lesson.report(lang);
                assert!(!report.notices.is_empty(), "{state}: no notice");
                for text in report.notices.iter().map(|n| &n.text) {
                    assert!(
                        !text.contains('{') && !crate::i18n::looks_like_a_key(text),
                        "{state}: {text}"
                    );
                }
                let scene = lesson.scene(lang);
                assert!(scene
                    .shadows
                    .iter()
                    .all(|s| s.shadow_from_world.is_finite()));
            }
        }
        let mut on_plane = Shadow::default();
        on_plane.load_state("light=1,0,1");
        assert_eq!(on_plane.picture_light(), LIGHT.default);
        assert!(on_plane
            .report(Language::Pt)
            .matrix("M")
            .is_some_and(|m| m.value.is_err()));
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
        let below = catalog().get(Language::En, "notice_below_floor");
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
    fn the_tracker_shows_no_point_for_a_vertex_without_a_shadow() {
        for link in ["light=2,1,0&cube=0,0.6,0&track=c8", "light=2,-1,0"] {
            let mut lesson = Shadow::default();
            assert!(lesson.load_state(link).is_empty(), "{link}");
            let report = lesson.report(Language::En);
            let note = catalog().get(Language::En, "not_a_shadow_short");
            for stage in &report.vertex[2..] {
                assert_eq!(stage.divided, None, "{link}: {}", stage.label);
                assert_eq!(stage.note.as_deref(), Some(note), "{link}");
            }
            assert!(report.vertex[1].divided.is_some());
        }
        // Below the light the last stage is the shadow point.
        let lesson = Shadow::default();
        let report = lesson.report(Language::En);
        assert!(report.vertex.last().is_some_and(|s| s.divided.is_some()));
    }

    #[test]
    fn every_text_exists_in_both_languages() {
        assert!(
            catalog().mismatched_keys().is_empty(),
            "{:?}",
            catalog().mismatched_keys()
        );
    }
}
