//! Lesson 7 — shading: light sources, materials and the Phong model (docs/lessons.md §7),
//! id `shading`.
//!
//! Link keys: `level` (sphere subdivision 0–7), `mode` (`color`, `flat`, `gouraud`,
//! `phong`), `mat` (a preset) or `ka`, `kd`, `ks` (r,g,b) and `alpha`; `amb` (ambient light
//! r,g,b); lights `l1`…`l4` = `point`, `dir` or `spot`, each with `l<i>p` (position),
//! `l<i>d` (direction: towards a directional light, or a spot's axis), `l<i>c` (colour),
//! `l<i>k` (attenuation a,b,c), `l<i>cut` (spot cutoff, degrees), `l<i>exp` (spot exponent),
//! `l<i>on` (1/0); `pick` (`sphere,lat,lon` or `floor,x,z`); `yaw`, `pitch`, `dist`.

pub mod phong;
pub mod pick;

use std::cell::RefCell;
use std::rc::Rc;

use glam::{Mat3, Mat4, Vec3, Vec4};

use self::phong::{encode, phong, Terms};
use crate::i18n::{Catalog, Language};
use crate::lesson::params::{OrbitParams, Scalar, Vector3, RGB, XYZ};
use crate::lesson::Lesson;
use crate::numfmt::{num, vec3};
use crate::report::{Fact, MatrixEntry, Notice, Report, Severity};
use crate::scene::mesh::{MeshData, MAX_SPHERE_LEVEL};
use crate::scene::{
    Camera, Layers, Light, Material, MeshKind, OrbitCamera, Rgba, Scene, ShadingMode, Spot, View,
    MAX_LIGHTS,
};
use crate::url_state::{Expected, StateReader, StateWriter, Warning};

/// The four pictures: the sum, and each term alone.
pub const LAYER_SUM: Layers = 1;
const LAYER_AMBIENT: Layers = 2;
const LAYER_DIFFUSE: Layers = 4;
const LAYER_SPECULAR: Layers = 8;
const LAYER_ALL_TERMS: Layers = LAYER_SUM | LAYER_AMBIENT | LAYER_DIFFUSE | LAYER_SPECULAR;
/// Markers and vectors, in the main view only.
const LAYER_MARKS: Layers = 16;

const KA: Vector3 = Vector3 {
    key: "ka",
    names: RGB,
    min: 0.0,
    max: 1.0,
    default: Vec3::new(0.1, 0.02, 0.02),
    step: 0.001,
    unit: "",
};
const KD: Vector3 = Vector3 {
    key: "kd",
    names: RGB,
    min: 0.0,
    max: 1.0,
    default: Vec3::new(0.8, 0.15, 0.15),
    step: 0.001,
    unit: "",
};
const KS: Vector3 = Vector3 {
    key: "ks",
    names: RGB,
    min: 0.0,
    max: 1.0,
    default: Vec3::new(0.6, 0.6, 0.6),
    step: 0.001,
    unit: "",
};
const ALPHA: Scalar = Scalar {
    key: "alpha",
    min: 0.0,
    max: 256.0,
    default: 32.0,
    step: 0.1,
    unit: "",
};
const AMBIENT: Vector3 = Vector3 {
    key: "amb",
    names: RGB,
    min: 0.0,
    max: 2.0,
    default: Vec3::splat(0.2),
    step: 0.01,
    unit: "",
};
const POSITION: Vector3 = Vector3 {
    key: "p",
    names: XYZ,
    min: -20.0,
    max: 20.0,
    default: Vec3::new(3.0, 3.5, 4.0),
    step: 0.01,
    unit: "",
};
const DIRECTION: Vector3 = Vector3 {
    key: "d",
    names: XYZ,
    min: -1.0,
    max: 1.0,
    default: Vec3::new(-0.6, 0.7, 0.4),
    step: 0.01,
    unit: "",
};
const COLOR: Vector3 = Vector3 {
    key: "c",
    names: RGB,
    min: 0.0,
    max: 2.0,
    default: Vec3::splat(0.9),
    step: 0.01,
    unit: "",
};
const ATTENUATION: Vector3 = Vector3 {
    key: "k",
    names: ["a", "b", "c"],
    min: 0.0,
    max: 2.0,
    default: Vec3::new(1.0, 0.0, 0.0),
    step: 0.001,
    unit: "",
};
const CUTOFF: Scalar = Scalar {
    key: "cut",
    min: 0.0,
    max: 180.0,
    default: 25.0,
    step: 0.1,
    unit: "°",
};
const EXPONENT: Scalar = Scalar {
    key: "exp",
    min: 0.0,
    max: 128.0,
    default: 8.0,
    step: 0.1,
    unit: "",
};
const DEFAULT_LEVEL: i32 = 4;

const SPHERE_RADIUS: f32 = 1.0;
const FLOOR_Y: f32 = -1.2;
const FLOOR_HALF: f32 = 6.0;
const FLOOR_DIVISIONS: u32 = 24;
const BACKGROUND: Rgba = Rgba::rgb(0.1, 0.11, 0.13);
const FLOOR_KD: Vec3 = Vec3::new(0.55, 0.55, 0.52);
const CYLINDER_KD: Vec3 = Vec3::new(0.25, 0.45, 0.75);

const HANDLE_LIGHT: u32 = 100;

/// How a light shines.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightKind {
    Point,
    Directional,
    Spot,
}

const KIND_OPTIONS: [(&str, LightKind); 3] = [
    ("point", LightKind::Point),
    ("dir", LightKind::Directional),
    ("spot", LightKind::Spot),
];

impl LightKind {
    fn name(self) -> &'static str {
        match self {
            LightKind::Point => "point",
            LightKind::Directional => "dir",
            LightKind::Spot => "spot",
        }
    }
}

/// One light as the student sets it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightSetting {
    pub kind: LightKind,
    pub on: bool,
    pub position: Vec3,
    /// Towards a directional light; along a spot's axis.
    pub direction: Vec3,
    pub color: Vec3,
    pub attenuation: Vec3,
    pub cutoff_deg: f32,
    pub exponent: f32,
}

impl LightSetting {
    pub fn new(kind: LightKind) -> Self {
        Self {
            kind,
            on: true,
            position: match kind {
                LightKind::Spot => Vec3::new(-1.5, 3.5, 1.5),
                _ => POSITION.default,
            },
            direction: match kind {
                LightKind::Spot => Vec3::new(0.35, -1.0, -0.35),
                _ => DIRECTION.default,
            },
            color: COLOR.default,
            attenuation: ATTENUATION.default,
            cutoff_deg: CUTOFF.default,
            exponent: EXPONENT.default,
        }
    }

    /// What the renderer and the reference use, or why this light cannot shine.
    pub fn to_light(&self) -> Result<Light, LightProblem> {
        let direction = self.direction.try_normalize();
        match self.kind {
            LightKind::Point => Ok(Light {
                attenuation: self.attenuation,
                ..Light::point(self.position, self.color)
            }),
            LightKind::Directional => {
                let towards = direction.ok_or(LightProblem::ZeroDirection)?;
                Ok(Light::directional(towards, self.color))
            }
            LightKind::Spot => {
                let axis = direction.ok_or(LightProblem::ZeroDirection)?;
                Ok(Light {
                    attenuation: self.attenuation,
                    spot: Some(Spot {
                        direction: axis,
                        cos_cutoff: self.cutoff_deg.to_radians().cos(),
                        exponent: self.exponent,
                    }),
                    ..Light::point(self.position, self.color)
                })
            }
        }
    }
}

/// Why a light does not shine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightProblem {
    ZeroDirection,
}

/// A named material (classic values from the OpenGL material tables, and three of ours).
pub struct Preset {
    pub name: &'static str,
    pub ka: Vec3,
    pub kd: Vec3,
    pub ks: Vec3,
    pub alpha: f32,
}

pub const PRESETS: [Preset; 9] = [
    Preset {
        name: "plastic",
        ka: Vec3::new(0.1, 0.02, 0.02),
        kd: Vec3::new(0.8, 0.15, 0.15),
        ks: Vec3::new(0.6, 0.6, 0.6),
        alpha: 32.0,
    },
    Preset {
        name: "matte",
        ka: Vec3::new(0.08, 0.1, 0.15),
        kd: Vec3::new(0.35, 0.45, 0.8),
        ks: Vec3::new(0.0, 0.0, 0.0),
        alpha: 1.0,
    },
    Preset {
        name: "metal",
        ka: Vec3::new(0.15, 0.15, 0.15),
        kd: Vec3::new(0.3, 0.3, 0.32),
        ks: Vec3::new(0.85, 0.85, 0.9),
        alpha: 96.0,
    },
    Preset {
        name: "brass",
        ka: Vec3::new(0.329412, 0.223529, 0.027451),
        kd: Vec3::new(0.780392, 0.568627, 0.113725),
        ks: Vec3::new(0.992157, 0.941176, 0.807843),
        alpha: 27.8974,
    },
    Preset {
        name: "chrome",
        ka: Vec3::new(0.25, 0.25, 0.25),
        kd: Vec3::new(0.4, 0.4, 0.4),
        ks: Vec3::new(0.774597, 0.774597, 0.774597),
        alpha: 76.8,
    },
    Preset {
        name: "gold",
        ka: Vec3::new(0.24725, 0.1995, 0.0745),
        kd: Vec3::new(0.75164, 0.60648, 0.22648),
        ks: Vec3::new(0.628281, 0.555802, 0.366065),
        alpha: 51.2,
    },
    Preset {
        name: "jade",
        ka: Vec3::new(0.135, 0.2225, 0.1575),
        kd: Vec3::new(0.54, 0.89, 0.63),
        ks: Vec3::new(0.316228, 0.316228, 0.316228),
        alpha: 12.8,
    },
    Preset {
        name: "ruby",
        ka: Vec3::new(0.1745, 0.01175, 0.01175),
        kd: Vec3::new(0.61424, 0.04136, 0.04136),
        ks: Vec3::new(0.727811, 0.626959, 0.626959),
        alpha: 76.8,
    },
    Preset {
        name: "pearl",
        ka: Vec3::new(0.25, 0.20725, 0.20725),
        kd: Vec3::new(1.0, 0.829, 0.829),
        ks: Vec3::new(0.296648, 0.296648, 0.296648),
        alpha: 11.264,
    },
];

const MODE_OPTIONS: [(&str, ShadingMode); 4] = [
    ("color", ShadingMode::Unlit),
    ("flat", ShadingMode::Flat),
    ("gouraud", ShadingMode::Gouraud),
    ("phong", ShadingMode::Phong),
];

/// The picked surface point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Picked {
    /// On the sphere, by latitude and longitude in degrees.
    Sphere { lat_deg: f32, lon_deg: f32 },
    /// On the floor, by x and z.
    Floor { x: f32, z: f32 },
}

/// The main view's camera and its link keys `yaw`, `pitch`, `dist`.
const CAMERA: OrbitParams = OrbitParams {
    target: Vec3::ZERO,
    yaw_deg: 25.0,
    pitch_deg: 18.0,
    distance: 7.5,
    min_distance: 0.3,
};

fn catalog() -> &'static Catalog {
    crate::bundled_catalog!("shading.toml")
}

/// The lesson and its state.
pub struct Shading {
    level: u32,
    mode: ShadingMode,
    ka: Vec3,
    kd: Vec3,
    ks: Vec3,
    alpha: f32,
    ambient: Vec3,
    lights: Vec<LightSetting>,
    picked: Picked,
    camera: OrbitCamera,
    /// The last picked-point search, reused while the pick and its mesh stay the same
    /// (the report and the scene both ask every frame; a level-7 sphere has 65 536 triangles).
    pick_cache: RefCell<Option<PickSearch>>,
    /// The last click landed on the cylinder (which cannot be picked); not in the link.
    clicked_cylinder: bool,
}

/// One picked-point search: what was searched, and what was found.
struct PickSearch {
    picked: Picked,
    mesh_kind: MeshKind,
    world_from_object: Mat4,
    found: Option<(pick::Hit, Rc<MeshData>)>,
}

impl Default for Shading {
    fn default() -> Self {
        let plastic = &PRESETS[0];
        Self {
            level: DEFAULT_LEVEL as u32,
            mode: ShadingMode::Phong,
            ka: plastic.ka,
            kd: plastic.kd,
            ks: plastic.ks,
            alpha: plastic.alpha,
            ambient: AMBIENT.default,
            lights: vec![LightSetting::new(LightKind::Point)],
            picked: Picked::Sphere {
                lat_deg: 25.0,
                lon_deg: 30.0,
            },
            camera: CAMERA.default_camera(),
            pick_cache: RefCell::new(None),
            clicked_cylinder: false,
        }
    }
}

/// One of the scene's objects, with its mesh in world space (for picking and the reference).
pub struct Object {
    pub mesh: MeshKind,
    pub world_from_object: Mat4,
    pub diffuse: Vec3,
}

impl Shading {
    fn settle(&mut self) {
        self.level = self.level.min(MAX_SPHERE_LEVEL);
        self.ka = KA.settle(self.ka);
        self.kd = KD.settle(self.kd);
        self.ks = KS.settle(self.ks);
        self.alpha = ALPHA.settle(self.alpha);
        self.ambient = AMBIENT.settle(self.ambient);
        self.lights.truncate(MAX_LIGHTS);
        for light in &mut self.lights {
            light.position = POSITION.settle(light.position);
            light.direction = DIRECTION.settle(light.direction);
            light.color = COLOR.settle(light.color);
            light.attenuation = ATTENUATION.settle(light.attenuation);
            light.cutoff_deg = CUTOFF.settle(light.cutoff_deg);
            light.exponent = EXPONENT.settle(light.exponent);
        }
        self.picked = match self.picked {
            Picked::Sphere { lat_deg, lon_deg } => Picked::Sphere {
                lat_deg: crate::url_state::snap(lat_deg.clamp(-90.0, 90.0), 0.1),
                lon_deg: crate::url_state::snap(lon_deg.clamp(-180.0, 180.0), 0.1),
            },
            Picked::Floor { x, z } => Picked::Floor {
                x: crate::url_state::snap(x.clamp(-FLOOR_HALF, FLOOR_HALF), 0.01),
                z: crate::url_state::snap(z.clamp(-FLOOR_HALF, FLOOR_HALF), 0.01),
            },
        };
        self.camera = CAMERA.settle(self.camera);
    }

    /// The material of the sphere (and the main colour of the lesson).
    pub fn material(&self) -> Material {
        Material {
            ambient: self.ka,
            diffuse: self.kd,
            specular: self.ks,
            shininess: self.alpha,
            opacity: 1.0,
            shading: self.mode,
            grid_spacing: 0.0,
        }
    }

    /// The lights that shine (on, and well defined), as the renderer receives them.
    pub fn active_lights(&self) -> Vec<Light> {
        self.numbered_active_lights()
            .into_iter()
            .map(|(_, light)| light)
            .collect()
    }

    /// [`Self::active_lights`] with each one's number in the lights panel (1-based).
    fn numbered_active_lights(&self) -> Vec<(usize, Light)> {
        self.lights
            .iter()
            .enumerate()
            .filter(|(_, l)| l.on)
            .filter_map(|(i, l)| Some((i + 1, l.to_light().ok()?)))
            .collect()
    }

    /// The sphere, the floor and the cylinder.
    pub fn objects(&self) -> [Object; 3] {
        [
            Object {
                mesh: MeshKind::Sphere {
                    level: self.level,
                    smooth: true,
                },
                world_from_object: Mat4::from_scale(Vec3::splat(SPHERE_RADIUS)),
                diffuse: self.kd,
            },
            Object {
                mesh: MeshKind::Grid {
                    divisions: FLOOR_DIVISIONS,
                },
                world_from_object: Mat4::from_translation(Vec3::new(0.0, FLOOR_Y, 0.0))
                    * Mat4::from_scale(Vec3::new(2.0 * FLOOR_HALF, 1.0, 2.0 * FLOOR_HALF)),
                diffuse: FLOOR_KD,
            },
            Object {
                mesh: MeshKind::Cylinder { segments: 40 },
                world_from_object: Mat4::from_translation(Vec3::new(2.6, FLOOR_Y + 1.0, -0.8))
                    * Mat4::from_scale(Vec3::new(1.2, 2.0, 1.2)),
                diffuse: CYLINDER_KD,
            },
        ]
    }

    /// The floor's and the cylinder's material: their own colour, a little gloss, the
    /// lesson's shading mode.
    fn object_material(&self, object: &Object) -> Material {
        Material {
            ambient: object.diffuse * 0.2,
            diffuse: object.diffuse,
            specular: Vec3::splat(0.2),
            shininess: 16.0,
            ..self.material()
        }
    }

    /// The eye for lighting, as the main view uses it.
    fn eye(&self) -> Vec4 {
        Camera::Orbit(self.camera).eye_in_world()
    }

    /// The picked point: its triangle on the mesh it lies on, and that mesh.
    fn picked_hit(&self) -> Option<(pick::Hit, Rc<MeshData>, Mat4, Material)> {
        let objects = self.objects();
        let (object, origin, direction) = match self.picked {
            Picked::Sphere { lat_deg, lon_deg } => {
                let (lat, lon) = (lat_deg.to_radians(), lon_deg.to_radians());
                let direction = Vec3::new(lat.cos() * lon.sin(), lat.sin(), lat.cos() * lon.cos());
                (&objects[0], Vec3::ZERO, direction)
            }
            Picked::Floor { x, z } => (&objects[1], Vec3::new(x, FLOOR_Y + 5.0, z), Vec3::NEG_Y),
        };
        let mut cache = self.pick_cache.borrow_mut();
        let fresh = cache.as_ref().is_some_and(|c| {
            c.picked == self.picked
                && c.mesh_kind == object.mesh
                && c.world_from_object == object.world_from_object
        });
        if !fresh {
            let mesh = Rc::new(object.mesh.build());
            let found = pick::ray_mesh(&mesh, object.world_from_object, origin, direction)
                .map(|hit| (hit, mesh));
            *cache = Some(PickSearch {
                picked: self.picked,
                mesh_kind: object.mesh,
                world_from_object: object.world_from_object,
                found,
            });
        }
        let (hit, mesh) = cache.as_ref()?.found.clone()?;
        let material = if matches!(self.picked, Picked::Sphere { .. }) {
            self.material()
        } else {
            self.object_material(object)
        };
        Some((hit, mesh, object.world_from_object, material))
    }

    fn text(&self, lang: Language, key: &'static str) -> &'static str {
        catalog().get(lang, key)
    }
}

/// What the reference says about the picked point in the current mode.
pub struct PointReport {
    pub position: Vec3,
    /// The normal the mode lights with at the point (the interpolated one in colour-only
    /// and Gouraud modes, where the pixel itself is not lit with it).
    pub normal: Vec3,
    pub terms: Terms,
    /// The colour the GPU should write, in linear RGB.
    pub color: Vec3,
}

/// The CPU reference at a hit: exactly what the shader computes there, mode by mode.
pub fn reference_at(
    hit: &pick::Hit,
    mesh: &MeshData,
    world_from_object: Mat4,
    material: &Material,
    lights: &[Light],
    ambient: Vec3,
    eye: Vec4,
) -> PointReport {
    let corners = pick::triangle(mesh, world_from_object, hit);
    let w = hit.weights;
    let smooth_normal =
        (corners[0].1 * w.x + corners[1].1 * w.y + corners[2].1 * w.z).normalize_or(Vec3::Y);
    let face = (corners[1].0 - corners[0].0)
        .cross(corners[2].0 - corners[0].0)
        .normalize_or(Vec3::Y);
    let towards_eye = phong::to_eye(eye, hit.position);
    match material.shading {
        ShadingMode::Unlit => {
            let terms = phong(hit.position, smooth_normal, eye, material, lights, ambient);
            PointReport {
                position: hit.position,
                normal: smooth_normal,
                terms,
                color: material.diffuse,
            }
        }
        ShadingMode::Flat => {
            let normal = if face.dot(towards_eye) < 0.0 {
                -face
            } else {
                face
            };
            let terms = phong(hit.position, normal, eye, material, lights, ambient);
            PointReport {
                position: hit.position,
                normal,
                color: terms.sum(),
                terms,
            }
        }
        ShadingMode::Gouraud => {
            // Lit at the vertices with their normals, then interpolated.
            let at = |k: usize| {
                phong(
                    corners[k].0,
                    corners[k].1.normalize_or(Vec3::Y),
                    eye,
                    material,
                    lights,
                    ambient,
                )
                .sum()
            };
            let color = at(0) * w.x + at(1) * w.y + at(2) * w.z;
            let terms = phong(hit.position, smooth_normal, eye, material, lights, ambient);
            PointReport {
                position: hit.position,
                normal: smooth_normal,
                terms,
                color,
            }
        }
        ShadingMode::Phong => {
            // Two-sided: a face seen from behind is lit with the flipped normal.
            let normal = if face.dot(towards_eye) < 0.0 {
                -smooth_normal
            } else {
                smooth_normal
            };
            let terms = phong(hit.position, normal, eye, material, lights, ambient);
            PointReport {
                position: hit.position,
                normal,
                color: terms.sum(),
                terms,
            }
        }
    }
}

fn preset_named(name: &str) -> Option<&'static Preset> {
    PRESETS.iter().find(|p| p.name == name)
}

impl Preset {
    /// The coefficients as the lesson keeps them (rounded to the parameters' steps).
    fn settled(&self) -> (Vec3, Vec3, Vec3, f32) {
        (
            KA.settle(self.ka),
            KD.settle(self.kd),
            KS.settle(self.ks),
            ALPHA.settle(self.alpha),
        )
    }
}

/// `l1=none`: the link of a scene whose lights were all removed (no `l…` key at all means
/// the default light).
const NO_LIGHT: &str = "none";

fn read_light(r: &mut StateReader, index: usize) -> Option<LightSetting> {
    let prefix = format!("l{index}");
    let kind_text = r.raw(&prefix)?;
    if kind_text.trim().eq_ignore_ascii_case(NO_LIGHT) {
        return None;
    }
    let Some(kind) = KIND_OPTIONS
        .iter()
        .find(|(n, _)| n.eq_ignore_ascii_case(kind_text.trim()))
        .map(|(_, k)| *k)
    else {
        r.reject(
            &prefix,
            kind_text,
            Expected::OneOf(
                KIND_OPTIONS
                    .iter()
                    .map(|(n, _)| *n)
                    .chain([NO_LIGHT])
                    .collect(),
            ),
        );
        return None;
    };
    let mut light = LightSetting::new(kind);
    let key = |suffix: &str| format!("{prefix}{suffix}");
    light.on = r.boolean(&key("on"), true);
    light.color = r.vec3(&key("c"), COLOR.min..=COLOR.max, light.color);
    if kind != LightKind::Directional {
        light.position = r.vec3(&key("p"), POSITION.min..=POSITION.max, light.position);
        light.attenuation = r.vec3(
            &key("k"),
            ATTENUATION.min..=ATTENUATION.max,
            light.attenuation,
        );
    }
    if kind != LightKind::Point {
        light.direction = r.vec3(&key("d"), DIRECTION.min..=DIRECTION.max, light.direction);
    }
    if kind == LightKind::Spot {
        light.cutoff_deg = r.scalar(&key("cut"), CUTOFF.min..=CUTOFF.max, light.cutoff_deg);
        light.exponent = r.scalar(&key("exp"), EXPONENT.min..=EXPONENT.max, light.exponent);
    }
    Some(light)
}

fn write_light(w: &mut StateWriter, index: usize, light: &LightSetting) {
    let prefix = format!("l{index}");
    let key = |suffix: &str| format!("{prefix}{suffix}");
    w.choice(&prefix, light.kind.name());
    if light.kind != LightKind::Directional {
        w.vec3(&key("p"), light.position);
    }
    if light.kind != LightKind::Point {
        w.vec3(&key("d"), light.direction);
    }
    w.vec3(&key("c"), light.color);
    if light.kind != LightKind::Directional {
        w.vec3(&key("k"), light.attenuation);
    }
    if light.kind == LightKind::Spot {
        w.scalar(&key("cut"), light.cutoff_deg);
        w.scalar(&key("exp"), light.exponent);
    }
    w.boolean(&key("on"), light.on);
}

impl Lesson for Shading {
    fn id(&self) -> &'static str {
        "shading"
    }

    fn catalog(&self) -> &'static Catalog {
        catalog()
    }

    fn load_state(&mut self, query: &str) -> Vec<Warning> {
        *self = Self::default();
        let mut r = StateReader::new(query);
        self.level = r.int("level", 0..=MAX_SPHERE_LEVEL as i32, DEFAULT_LEVEL) as u32;
        self.mode = r.choice("mode", &MODE_OPTIONS, ShadingMode::Phong);
        if let Some(name) = r.raw("mat") {
            match preset_named(name.trim()) {
                Some(p) => (self.ka, self.kd, self.ks, self.alpha) = (p.ka, p.kd, p.ks, p.alpha),
                None => r.reject(
                    "mat",
                    name,
                    Expected::OneOf(PRESETS.iter().map(|p| p.name).collect()),
                ),
            }
        }
        self.ka = KA.read_or(&mut r, self.ka);
        self.kd = KD.read_or(&mut r, self.kd);
        self.ks = KS.read_or(&mut r, self.ks);
        self.alpha = ALPHA.read_or(&mut r, self.alpha);
        self.ambient = AMBIENT.read(&mut r);
        // No light key: the default light; any light key: exactly the lights it lists.
        if (1..=MAX_LIGHTS).any(|i| r.has(&format!("l{i}"))) {
            self.lights = (1..=MAX_LIGHTS)
                .filter_map(|i| read_light(&mut r, i))
                .collect();
        }
        if let Some(text) = r.raw("pick") {
            let parts: Vec<&str> = text.split(',').map(str::trim).collect();
            let numbers: Option<Vec<f32>> = parts
                .iter()
                .skip(1)
                .map(|p| p.parse::<f32>().ok().filter(|v| v.is_finite()))
                .collect();
            match (parts.first().copied(), numbers.as_deref()) {
                (Some("sphere"), Some([lat, lon])) if lat.abs() <= 90.0 && lon.abs() <= 180.0 => {
                    self.picked = Picked::Sphere {
                        lat_deg: *lat,
                        lon_deg: *lon,
                    };
                }
                (Some("floor"), Some([x, z])) if x.abs() <= FLOOR_HALF && z.abs() <= FLOOR_HALF => {
                    self.picked = Picked::Floor { x: *x, z: *z };
                }
                _ => r.reject(
                    "pick",
                    text,
                    Expected::OneOf(vec!["sphere,<lat>,<lon>", "floor,<x>,<z>"]),
                ),
            }
        }
        self.camera = CAMERA.read(&mut r);
        self.settle();
        r.finish()
    }

    fn state_query(&self) -> String {
        let mut w = StateWriter::new();
        w.int("level", self.level as i32);
        w.option("mode", &MODE_OPTIONS, &self.mode);
        match PRESETS
            .iter()
            .find(|p| p.settled() == (self.ka, self.kd, self.ks, self.alpha))
        {
            Some(preset) => {
                w.choice("mat", preset.name);
            }
            None => {
                KA.write(&mut w, self.ka);
                KD.write(&mut w, self.kd);
                KS.write(&mut w, self.ks);
                ALPHA.write(&mut w, self.alpha);
            }
        }
        AMBIENT.write(&mut w, self.ambient);
        for (i, light) in self.lights.iter().enumerate() {
            write_light(&mut w, i + 1, light);
        }
        if self.lights.is_empty() {
            w.choice("l1", NO_LIGHT);
        }
        match self.picked {
            Picked::Sphere { lat_deg, lon_deg } => w.choice(
                "pick",
                &format!(
                    "sphere,{},{}",
                    crate::url_state::format_number(lat_deg),
                    crate::url_state::format_number(lon_deg)
                ),
            ),
            Picked::Floor { x, z } => w.choice(
                "pick",
                &format!(
                    "floor,{},{}",
                    crate::url_state::format_number(x),
                    crate::url_state::format_number(z)
                ),
            ),
        };
        CAMERA.write(&mut w, &self.camera);
        w.finish()
    }

    fn report(&self, lang: Language) -> Report {
        let t = |key| self.text(lang, key);
        let fill = |key, args: &[(&str, String)]| catalog().fill(lang, key, args);
        let mut notices = Vec::new();
        let info = |text: String| Notice {
            severity: Severity::Info,
            text,
        };
        let warn = |text: String| Notice {
            severity: Severity::Warning,
            text,
        };
        for (i, light) in self.lights.iter().enumerate() {
            let n = (i + 1).to_string();
            if light.to_light().is_err() {
                notices.push(warn(fill("notice_zero_direction", &[("n", n.clone())])));
            }
            if light.kind == LightKind::Spot && light.on {
                if light.cutoff_deg < 0.05 {
                    notices.push(warn(fill("notice_cutoff_zero", &[("n", n.clone())])));
                } else if light.cutoff_deg >= 179.95 {
                    notices.push(info(fill("notice_cutoff_full", &[("n", n.clone())])));
                }
            }
            if light.on
                && light.kind != LightKind::Directional
                && light.position.length() < SPHERE_RADIUS
            {
                notices.push(warn(fill("notice_light_inside", &[("n", n)])));
            }
        }
        if self.active_lights().is_empty() {
            notices.push(warn(t("notice_all_off").to_owned()));
        }
        if self.alpha < 0.05 {
            notices.push(info(t("notice_alpha_zero").to_owned()));
        }
        if self.camera.eye_position().length() < SPHERE_RADIUS {
            notices.push(warn(t("notice_inside_sphere").to_owned()));
        }
        if self.mode == ShadingMode::Unlit {
            notices.push(info(t("notice_color_only").to_owned()));
        }
        if self.clicked_cylinder {
            notices.push(info(t("notice_cylinder_not_pickable").to_owned()));
        }

        let mut facts = vec![Fact::new(
            t("fact_triangles"),
            format!("{} (4 · 4^{})", 4usize * 4usize.pow(self.level), self.level),
        )];
        if let Some((hit, mesh, world_from_object, material)) = self.picked_hit() {
            let lights = self.active_lights();
            let at = reference_at(
                &hit,
                &mesh,
                world_from_object,
                &material,
                &lights,
                self.ambient,
                self.eye(),
            );
            facts.push(Fact::new(t("fact_point"), vec3(at.position, 3)));
            facts.push(Fact::new("n", vec3(at.normal, 3)));
            facts.push(Fact::new("v", vec3(at.terms.v, 3)));
            let numbers = self.numbered_active_lights();
            for (share, (n, _)) in at.terms.lights.iter().zip(numbers) {
                facts.push(Fact::new(format!("l{n}"), vec3(share.l, 3)));
                facts.push(Fact::new(format!("r{n}"), vec3(share.r, 3)));
                facts.push(Fact::new(format!("l{n}·n"), num(share.l_dot_n, 3)));
                facts.push(Fact::new(format!("r{n}·v"), num(share.r_dot_v, 3)));
                facts.push(Fact::new(format!("cos^α φ ({n})"), num(share.cos_alpha, 4)));
                facts.push(Fact::new(
                    fill("fact_factor", &[("n", n.to_string())]),
                    num(share.factor, 3),
                ));
            }
            facts.push(Fact::new(t("term_ambient"), vec3(at.terms.ambient, 3)));
            facts.push(Fact::new(t("term_diffuse"), vec3(at.terms.diffuse, 3)));
            facts.push(Fact::new(t("term_specular"), vec3(at.terms.specular, 3)));
            let [r, g, b] = encode(at.color);
            facts.push(Fact::new(
                fill("fact_color", &[("mode", t(mode_key(self.mode)).to_owned())]),
                format!("{} → #{r:02x}{g:02x}{b:02x}", vec3(at.color, 3)),
            ));
            if self.mode == ShadingMode::Gouraud {
                facts.push(Fact::new(t("fact_gouraud_note"), t("fact_gouraud_why")));
            }
        }

        // The cylinder is scaled unevenly: its normals need (M⁻¹)ᵀ, not M.
        let cylinder = &self.objects()[2];
        let normal_matrix = Mat3::from_mat4(cylinder.world_from_object)
            .inverse()
            .transpose();
        let matrices = vec![
            MatrixEntry::new(
                "M_cyl",
                t("matrix_cylinder"),
                "T · S(1.2, 2, 1.2)",
                Ok(cylinder.world_from_object),
            ),
            MatrixEntry::new(
                "N_cyl",
                t("matrix_normals"),
                "(M⁻¹)^T = transpose(inverse(M))",
                Ok(Mat4::from_mat3(normal_matrix)),
            ),
        ];
        Report {
            matrices,
            chains: Vec::new(),
            vertex: Vec::new(),
            facts,
            notices,
        }
    }

    fn scene(&self, lang: Language) -> Scene {
        let t = |key| self.text(lang, key);
        let lights = self.active_lights();
        let mut scene = Scene {
            lights: lights.clone(),
            ambient: self.ambient,
            ..Scene::default()
        };
        // Each object four times: lit with every term, and with one term only.
        let terms_mode = if self.mode == ShadingMode::Unlit {
            ShadingMode::Phong
        } else {
            self.mode
        };
        for object in self.objects() {
            let m = if matches!(object.mesh, MeshKind::Sphere { .. }) {
                self.material()
            } else {
                self.object_material(&object)
            };
            let only = |ambient: bool, diffuse: bool, specular: bool| Material {
                ambient: if ambient { m.ambient } else { Vec3::ZERO },
                diffuse: if diffuse { m.diffuse } else { Vec3::ZERO },
                specular: if specular { m.specular } else { Vec3::ZERO },
                shading: terms_mode,
                ..m
            };
            scene.mesh(object.mesh, object.world_from_object, m, LAYER_SUM);
            scene.mesh(
                object.mesh,
                object.world_from_object,
                only(true, false, false),
                LAYER_AMBIENT,
            );
            scene.mesh(
                object.mesh,
                object.world_from_object,
                only(false, true, false),
                LAYER_DIFFUSE,
            );
            scene.mesh(
                object.mesh,
                object.world_from_object,
                only(false, false, true),
                LAYER_SPECULAR,
            );
        }
        // The lights.
        for (i, light) in self.lights.iter().enumerate() {
            let color = if light.on {
                Rgba::rgb(1.0, 0.9, 0.35)
            } else {
                Rgba::rgb(0.45, 0.45, 0.45)
            };
            let name = format!("{}{}", t(kind_key(light.kind)), i + 1);
            match light.kind {
                LightKind::Point | LightKind::Spot => {
                    scene
                        .point(light.position, color, 16.0, LAYER_ALL_TERMS | LAYER_MARKS)
                        .on_top = true;
                    scene.handle(
                        HANDLE_LIGHT + i as u32,
                        light.position,
                        None,
                        LAYER_ALL_TERMS,
                    );
                    scene.label(
                        light.position + Vec3::new(0.15, 0.15, 0.0),
                        name,
                        color,
                        LAYER_SUM,
                    );
                    if let (LightKind::Spot, Some(axis)) =
                        (light.kind, light.direction.try_normalize())
                    {
                        scene.arrow(
                            light.position,
                            light.position + axis * 1.2,
                            color,
                            2.0,
                            0.2,
                            LAYER_SUM,
                        );
                        // The cone's rim one unit down the axis.
                        let radius = light.cutoff_deg.min(85.0).to_radians().tan();
                        let (u, v) = axis.any_orthonormal_pair();
                        let rim = |k: usize| {
                            let a = k as f32 / 32.0 * std::f32::consts::TAU;
                            light.position + axis + (u * a.cos() + v * a.sin()) * radius
                        };
                        for k in 0..32 {
                            scene.line(rim(k), rim(k + 1), color.with_alpha(0.6), 1.0, LAYER_SUM);
                        }
                        for k in [0, 8, 16, 24] {
                            scene.line(
                                light.position,
                                rim(k),
                                color.with_alpha(0.4),
                                1.0,
                                LAYER_SUM,
                            );
                        }
                    }
                }
                LightKind::Directional => {
                    if let Some(towards) = light.direction.try_normalize() {
                        // Parallel rays coming from far away along −direction.
                        let (u, v) = towards.any_orthonormal_pair();
                        for offset in [Vec3::ZERO, u * 0.6, -u * 0.6, v * 0.6] {
                            let start = towards * 4.5 + offset;
                            scene.arrow(start, start - towards * 1.4, color, 2.0, 0.22, LAYER_SUM);
                        }
                        scene.label(towards * 4.7, name, color, LAYER_SUM);
                    }
                }
            }
        }
        // The picked point and its four vectors.
        if let Some((hit, mesh, world_from_object, material)) = self.picked_hit() {
            let at = reference_at(
                &hit,
                &mesh,
                world_from_object,
                &material,
                &lights,
                self.ambient,
                self.eye(),
            );
            let p = at.position;
            scene.point(p, Rgba::WHITE, 10.0, LAYER_MARKS).on_top = true;
            let mut vector = |direction: Vec3, color: Rgba, name: &str| {
                let tip = p + direction * 1.1;
                scene.arrow(p, tip, color, 3.0, 0.14, LAYER_MARKS);
                scene.label(tip + direction * 0.12, name, color, LAYER_MARKS);
            };
            vector(at.normal, Rgba::rgb(0.4, 0.7, 1.0), "n");
            vector(at.terms.v, Rgba::rgb(0.9, 0.9, 0.9), "v");
            // l and r for every light, numbered as in the panel when there are several.
            let several = at.terms.lights.len() > 1;
            let numbers = self.numbered_active_lights();
            for (share, (n, _)) in at.terms.lights.iter().zip(numbers) {
                let n = if several {
                    n.to_string()
                } else {
                    String::new()
                };
                vector(share.l, Rgba::rgb(1.0, 0.85, 0.3), &format!("l{n}"));
                vector(share.r, Rgba::rgb(0.95, 0.4, 0.85), &format!("r{n}"));
            }
        }
        scene
    }

    fn views(&self, lang: Language) -> Vec<View> {
        let t = |key| self.text(lang, key).to_owned();
        let camera = Camera::Orbit(self.camera);
        let view = |id, title, layers| View {
            id,
            title,
            camera,
            layers,
            background: BACKGROUND,
        };
        vec![
            view(
                "world",
                catalog().fill(lang, "view_sum", &[("mode", t(mode_key(self.mode)))]),
                LAYER_SUM | LAYER_MARKS,
            ),
            view("ambient", t("view_ambient"), LAYER_AMBIENT),
            view("diffuse", t("view_diffuse"), LAYER_DIFFUSE),
            view("specular", t("view_specular"), LAYER_SPECULAR),
        ]
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = |key| catalog().get(lang, key);
        ui.horizontal_wrapped(|ui| {
            ui.label(t("param_mode"));
            for (_, mode) in MODE_OPTIONS {
                ui.selectable_value(&mut self.mode, mode, t(mode_key(mode)));
            }
        });
        let mut level = self.level as f32;
        let level_param = Scalar {
            key: "level",
            min: 0.0,
            max: MAX_SPHERE_LEVEL as f32,
            default: DEFAULT_LEVEL as f32,
            step: 1.0,
            unit: "",
        };
        if level_param.slider(ui, t("param_level"), &mut level) {
            self.level = level as u32;
        }
        ui.label(catalog().fill(
            lang,
            "triangles_now",
            &[("n", (4usize * 4usize.pow(self.level)).to_string())],
        ));
        egui::CollapsingHeader::new(t("material"))
            .id_salt("shading_material")
            .default_open(true)
            .show(ui, |ui| {
                ui.horizontal_wrapped(|ui| {
                    for preset in &PRESETS {
                        if ui.button(t(preset_key(preset.name))).clicked() {
                            (self.ka, self.kd, self.ks, self.alpha) =
                                (preset.ka, preset.kd, preset.ks, preset.alpha);
                        }
                    }
                });
                KA.drag(ui, "k_a", &mut self.ka);
                KD.drag(ui, "k_d", &mut self.kd);
                KS.drag(ui, "k_s", &mut self.ks);
                ALPHA.slider(ui, t("param_alpha"), &mut self.alpha);
            });
        egui::CollapsingHeader::new(t("lights"))
            .id_salt("shading_lights")
            .default_open(true)
            .show(ui, |ui| {
                AMBIENT.drag(ui, t("param_ambient"), &mut self.ambient);
                let mut remove = None;
                for (i, light) in self.lights.iter_mut().enumerate() {
                    ui.separator();
                    ui.horizontal(|ui| {
                        ui.label(
                            egui::RichText::new(format!("{} {}", t(kind_key(light.kind)), i + 1))
                                .strong(),
                        );
                        ui.checkbox(&mut light.on, t("light_on"));
                        if ui.button(t("light_remove")).clicked() {
                            remove = Some(i);
                        }
                    });
                    if light.kind != LightKind::Directional {
                        POSITION.drag(ui, t("param_position"), &mut light.position);
                    }
                    if light.kind != LightKind::Point {
                        let label = if light.kind == LightKind::Spot {
                            t("param_axis")
                        } else {
                            t("param_towards")
                        };
                        DIRECTION.drag(ui, label, &mut light.direction);
                    }
                    COLOR.drag(ui, t("param_color"), &mut light.color);
                    if light.kind != LightKind::Directional {
                        ATTENUATION.drag(ui, t("param_attenuation"), &mut light.attenuation);
                    }
                    if light.kind == LightKind::Spot {
                        CUTOFF.slider(ui, t("param_cutoff"), &mut light.cutoff_deg);
                        EXPONENT.slider(ui, t("param_exponent"), &mut light.exponent);
                    }
                }
                if let Some(i) = remove {
                    self.lights.remove(i);
                }
                ui.separator();
                ui.add_enabled_ui(self.lights.len() < MAX_LIGHTS, |ui| {
                    ui.menu_button(t("add_light"), |ui| {
                        for (_, kind) in KIND_OPTIONS {
                            if ui.button(t(kind_key(kind))).clicked() {
                                self.lights.push(LightSetting::new(kind));
                                ui.close();
                            }
                        }
                    });
                });
            });
        CAMERA.ui(ui, lang, &mut self.camera);
        self.settle();
    }

    fn drag_handle(&mut self, handle: u32, point_in_world: Vec3) {
        if let Some(light) = handle
            .checked_sub(HANDLE_LIGHT)
            .and_then(|i| self.lights.get_mut(i as usize))
        {
            light.position = point_in_world;
        }
        self.settle();
    }

    fn click(&mut self, view: &str, origin: Vec3, direction: Vec3) {
        if view != "world" {
            return;
        }
        let objects = self.objects();
        let sphere = pick::ray_mesh(
            &objects[0].mesh.build(),
            objects[0].world_from_object,
            origin,
            direction,
        );
        let floor = pick::ray_mesh(
            &objects[1].mesh.build(),
            objects[1].world_from_object,
            origin,
            direction,
        );
        let cylinder = pick::ray_mesh(
            &objects[2].mesh.build(),
            objects[2].world_from_object,
            origin,
            direction,
        );
        // The cylinder hides what is behind it, and is not pickable itself.
        let nearest_other = [sphere, floor]
            .iter()
            .flatten()
            .map(|h| h.t)
            .reduce(f32::min);
        self.clicked_cylinder = cylinder.is_some_and(|c| nearest_other.is_none_or(|t| c.t < t));
        if self.clicked_cylinder {
            return;
        }
        match (sphere, floor) {
            (Some(s), f) if f.is_none_or(|f| s.t <= f.t) => {
                let d = s.position.normalize_or(Vec3::Y);
                self.picked = Picked::Sphere {
                    lat_deg: d.y.clamp(-1.0, 1.0).asin().to_degrees(),
                    lon_deg: d.x.atan2(d.z).to_degrees(),
                };
            }
            (_, Some(f)) => {
                self.picked = Picked::Floor {
                    x: f.position.x,
                    z: f.position.z,
                }
            }
            _ => {}
        }
        self.settle();
    }

    fn set_orbit(&mut self, _view: &str, camera: OrbitCamera) {
        self.camera = camera;
        self.settle();
    }
}

fn mode_key(mode: ShadingMode) -> &'static str {
    match mode {
        ShadingMode::Unlit => "mode_color",
        ShadingMode::Flat => "mode_flat",
        ShadingMode::Gouraud => "mode_gouraud",
        ShadingMode::Phong => "mode_phong",
    }
}

fn kind_key(kind: LightKind) -> &'static str {
    match kind {
        LightKind::Point => "kind_point",
        LightKind::Directional => "kind_directional",
        LightKind::Spot => "kind_spot",
    }
}

fn preset_key(name: &str) -> &'static str {
    match name {
        "plastic" => "preset_plastic",
        "matte" => "preset_matte",
        "metal" => "preset_metal",
        "brass" => "preset_brass",
        "chrome" => "preset_chrome",
        "gold" => "preset_gold",
        "jade" => "preset_jade",
        "ruby" => "preset_ruby",
        _ => "preset_pearl",
    }
}

/// The picked point's hit and reference colour, for tests that probe pixels.
pub fn picked_reference(state: &str) -> Option<(Vec3, Vec3)> {
    let mut lesson = Shading::default();
    lesson.load_state(state);
    let (hit, mesh, world_from_object, material) = lesson.picked_hit()?;
    let at = reference_at(
        &hit,
        &mesh,
        world_from_object,
        &material,
        &lesson.active_lights(),
        lesson.ambient,
        lesson.eye(),
    );
    Some((at.position, at.color))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_round_trips_with_lights_materials_and_picks() {
        let links = [
            "level=5&mode=gouraud&mat=brass&amb=0.2,0.2,0.2&l1=point&l1p=3,3.5,4&l1c=0.9,0.9,0.9&l1k=1,0,0&l1on=1&pick=sphere,25,30&yaw=25&pitch=18&dist=7.5",
            "level=2&mode=flat&ka=0.1,0.2,0.3&kd=0.5,0.5,0.5&ks=0,0,0&alpha=8&amb=0.1,0.1,0.1&l1=dir&l1d=-0.6,0.7,0.4&l1c=1,1,1&l1on=0&l2=spot&l2p=-1.5,3.5,1.5&l2d=0.35,-1,-0.35&l2c=0.9,0.9,0.9&l2k=1,0,0&l2cut=25&l2exp=8&l2on=1&pick=floor,1.5,-2&yaw=0&pitch=10&dist=4",
        ];
        for link in links {
            let mut lesson = Shading::default();
            let warnings = lesson.load_state(link);
            assert!(warnings.is_empty(), "{warnings:?}");
            assert_eq!(lesson.state_query(), link);
        }
        // No light keys: the default light; every light removed: `l1=none`.
        let mut lesson = Shading::default();
        lesson.load_state("level=1");
        assert_eq!(lesson.lights.len(), 1);
        lesson.lights.clear();
        let link = lesson.state_query();
        assert!(link.contains("l1=none"), "{link}");
        let mut reopened = Shading::default();
        assert!(reopened.load_state(&link).is_empty());
        assert!(reopened.lights.is_empty());
        assert_eq!(reopened.state_query(), link);
    }

    #[test]
    fn the_picked_points_vectors_carry_the_panels_light_numbers() {
        let mut lesson = Shading::default();
        let link = "l1=point&l1on=0&l2=dir&l2d=-1,1,1&l3=point&l3p=0,4,3&pick=sphere,20,30";
        assert!(lesson.load_state(link).is_empty());
        let report = lesson.report(Language::En);
        let names: Vec<&str> = report.facts.iter().map(|f| f.label.as_str()).collect();
        assert!(
            names.contains(&"l2") && names.contains(&"r3·v"),
            "{names:?}"
        );
        assert!(!names.contains(&"l1"), "light 1 is off: {names:?}");
        let scene = lesson.scene(Language::En);
        let labels: Vec<&str> = scene.labels.iter().map(|l| l.text.as_str()).collect();
        for name in ["n", "v", "l2", "r2", "l3", "r3"] {
            assert!(labels.contains(&name), "no arrow {name}: {labels:?}");
        }
        assert!(!labels.contains(&"l1"));
    }

    #[test]
    fn the_cylinder_hides_what_is_behind_it_from_a_click() {
        let mut lesson = Shading::default();
        let before = lesson.picked;
        let cylinder = lesson.objects()[2]
            .world_from_object
            .transform_point3(Vec3::ZERO);
        // From above and in front, down through the cylinder's centre: the floor is behind
        // it, and without the cylinder the click would pick the floor there.
        let origin = cylinder + Vec3::new(0.0, 6.0, 6.0);
        let direction = (cylinder - origin).normalize();
        let floor = &lesson.objects()[1];
        let behind = pick::ray_mesh(
            &floor.mesh.build(),
            floor.world_from_object,
            origin,
            direction,
        );
        assert!(
            behind.is_some(),
            "the ray must reach the floor behind the cylinder"
        );
        lesson.click("world", origin, direction);
        assert_eq!(lesson.picked, before, "picked through the cylinder");
        let text = catalog().get(Language::En, "notice_cylinder_not_pickable");
        let notices = lesson.report(Language::En).notices;
        assert!(notices.iter().any(|n| n.text == text));
        // A click on the sphere picks it and clears the notice.
        lesson.click("world", Vec3::new(0.0, 0.0, 8.0), Vec3::NEG_Z);
        assert!(matches!(lesson.picked, Picked::Sphere { .. }));
        assert!(!lesson
            .report(Language::En)
            .notices
            .iter()
            .any(|n| n.text == text));
    }

    #[test]
    fn bad_values_are_reported_one_by_one() {
        let mut lesson = Shading::default();
        let warnings =
            lesson.load_state("mode=wireframe&mat=cheese&l1=laser&pick=moon,1,2&level=9");
        assert_eq!(warnings.len(), 5, "{warnings:?}");
        assert_eq!(lesson.mode, ShadingMode::Phong);
    }

    #[test]
    fn degenerate_lights_and_materials_explain_themselves() {
        // Each case and the notice that must explain it.
        let cases = [
            ("l1=dir&l1d=0,0,0", "notice_zero_direction"),
            ("l1=spot&l1d=0,0,0", "notice_zero_direction"),
            ("l1=spot&l1cut=0", "notice_cutoff_zero"),
            ("l1=spot&l1cut=180", "notice_cutoff_full"),
            ("alpha=0", "notice_alpha_zero"),
            ("l1=point&l1p=0.2,0,0", "notice_light_inside"),
            ("l1=point&l1on=0", "notice_all_off"),
            ("dist=0.5", "notice_inside_sphere"),
        ];
        for (case, key) in cases {
            let mut lesson = Shading::default();
            assert!(lesson.load_state(case).is_empty(), "{case}");
            for lang in Language::ALL {
                let report = lesson.report(lang);
                // The text up to its first placeholder (e.g. the light's number).
                let expected = catalog()
                    .get(lang, key)
                    .split('{')
                    .next()
                    .unwrap_or_default();
                assert!(
                    report.notices.iter().any(|n| n.text.starts_with(expected)),
                    "{case}: no {key} in {:?}",
                    report.notices
                );
                for text in report
                    .notices
                    .iter()
                    .map(|n| &n.text)
                    .chain(report.facts.iter().map(|f| &f.value))
                {
                    let words: Vec<&str> = text.split(|c: char| !c.is_alphanumeric()).collect();
                    assert!(
                        !words.contains(&"NaN") && !words.contains(&"inf"),
                        "{case}: {text}"
                    );
                    assert!(
                        !crate::i18n::looks_like_a_key(text),
                        "{case}: missing text {text}"
                    );
                }
            }
            let scene = lesson.scene(Language::Pt);
            for light in &scene.lights {
                assert!(light.position.is_finite());
                assert!(light.spot.is_none_or(|s| s.direction.is_finite()));
            }
        }
    }

    #[test]
    fn adding_a_directional_light_changes_the_picked_colour() {
        let (_, before) = picked_reference("").expect("picked");
        let (_, after) = picked_reference("l1=point&l2=dir&l2d=-1,0.3,1").expect("picked");
        assert!(after.element_sum() > before.element_sum());
    }

    #[test]
    fn every_text_exists_in_both_languages() {
        assert!(
            catalog().mismatched_keys().is_empty(),
            "{:?}",
            catalog().mismatched_keys()
        );
        for key in [
            "mode_color",
            "mode_flat",
            "mode_gouraud",
            "mode_phong",
            "kind_point",
            "kind_directional",
            "kind_spot",
        ] {
            assert!(catalog().contains(key), "{key}");
        }
        for preset in &PRESETS {
            assert!(
                catalog().contains(preset_key(preset.name)),
                "{}",
                preset.name
            );
        }
    }
}
