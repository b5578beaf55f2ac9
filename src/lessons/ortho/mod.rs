//! Lesson 3 — projection normalization, orthographic (docs/lessons.md §3), id `ortho`.
//!
//! Link keys: `l`, `r`, `b`, `t`, `n`, `f` (the glOrtho arguments), `step` (0 = nothing,
//! 1 = T, 2 = S·T, 3 = M_orth·S·T), `m` (the morph from the scene as it is to the scene under
//! the factors applied so far, 0…1), `anim` (1/0: morph back and forth), `track` (the corner
//! of cube B followed through the pipeline, `c1`…`c8`), `yaw`, `pitch`, `dist`.

pub mod math;

use std::hash::{Hash, Hasher};
use std::sync::Arc;

use glam::{Mat4, Vec3};

use self::math::{
    m_orth, morph, normalization, slide_normalization, slide_scale, to_centre, to_cube, viewport,
    Degenerate, Volume,
};
use crate::i18n::{Catalog, Language};
use crate::lesson::params::{OrbitParams, Scalar};
use crate::lesson::Lesson;
use crate::numfmt::vec3;
use crate::report::{
    partial_product, vertex_stages, ChainEntry, Fact, MatrixEntry, Notice, Report, Severity,
};
use crate::scene::clip::{box_half_spaces, clip_mesh};
use crate::scene::{Camera, Layers, Material, MeshKind, Rgba, Scene, View, LAYER_WORLD};
use crate::url_state::{StateReader, StateWriter, Warning};

const LEFT: Scalar = Scalar {
    key: "l",
    min: -10.0,
    max: 10.0,
    default: -2.0,
    step: 0.01,
    unit: "",
};
const RIGHT: Scalar = Scalar {
    key: "r",
    min: -10.0,
    max: 10.0,
    default: 2.0,
    step: 0.01,
    unit: "",
};
const BOTTOM: Scalar = Scalar {
    key: "b",
    min: -10.0,
    max: 10.0,
    default: -1.5,
    step: 0.01,
    unit: "",
};
const TOP: Scalar = Scalar {
    key: "t",
    min: -10.0,
    max: 10.0,
    default: 1.5,
    step: 0.01,
    unit: "",
};
const NEAR: Scalar = Scalar {
    key: "n",
    min: -10.0,
    max: 20.0,
    default: 1.0,
    step: 0.01,
    unit: "",
};
const FAR: Scalar = Scalar {
    key: "f",
    min: -10.0,
    max: 20.0,
    default: 8.0,
    step: 0.01,
    unit: "",
};
const MORPH: Scalar = Scalar {
    key: "m",
    min: 0.0,
    max: 1.0,
    default: 1.0,
    step: 0.01,
    unit: "",
};
const STEPS: usize = 3;
const CHAIN: &str = "P_final";
const FACTOR_IDS: [&str; 3] = ["M_orth", "S", "T"];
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
/// The window size used for the window coordinates of the followed vertex.
const WINDOW: (f32, f32) = (640.0, 480.0);

/// The camera of the world view.
const CAMERA: OrbitParams = OrbitParams {
    target: Vec3::new(0.0, 0.0, -4.0),
    yaw_deg: 50.0,
    pitch_deg: 22.0,
    distance: 11.0,
    min_distance: 1.0,
};

/// The morphing scene (world and top views).
const LAYER_MORPH: Layers = LAYER_WORLD;
/// The scene as glOrtho shows it (the window view).
const LAYER_WINDOW: Layers = 2;
const LAYER_TEXT: Layers = 4;

const BACKGROUND: Rgba = Rgba::rgb(0.12, 0.14, 0.17);
const VOLUME_COLOR: Rgba = Rgba::rgb(1.0, 0.85, 0.3);
const CUBE_OUTLINE: Rgba = Rgba::rgb(0.6, 0.62, 0.66);
const OBJECT_COLORS: [Rgba; 3] = [
    Rgba::rgb(0.35, 0.7, 0.9),
    Rgba::rgb(0.9, 0.45, 0.35),
    Rgba::rgb(0.5, 0.8, 0.45),
];
/// The followed vertex (tests look for this colour).
pub const TRACK_COLOR: Rgba = Rgba::rgb(0.95, 0.3, 0.85);

fn catalog() -> &'static Catalog {
    crate::bundled_catalog!("ortho.toml")
}

/// The lesson and its state.
pub struct Ortho {
    volume: Volume,
    step: usize,
    morph: f32,
    animating: bool,
    /// Direction of the animation: +1 towards the normalized scene, −1 back.
    animation_direction: f32,
    tracked: u8,
    camera: crate::scene::OrbitCamera,
    last_valid: Volume,
}

impl Default for Ortho {
    fn default() -> Self {
        let volume = Volume {
            left: LEFT.default,
            right: RIGHT.default,
            bottom: BOTTOM.default,
            top: TOP.default,
            near: NEAR.default,
            far: FAR.default,
        };
        Self {
            volume,
            step: 2,
            morph: MORPH.default,
            animating: false,
            animation_direction: 1.0,
            tracked: 7,
            camera: CAMERA.default_camera(),
            last_valid: volume,
        }
    }
}

/// One object of the scene (in eye coordinates: the eye is the world's origin, looking down −z).
struct Object {
    id: u64,
    mesh: MeshKind,
    world_from_object: Mat4,
    color: Rgba,
}

fn objects() -> [Object; 3] {
    [
        Object {
            id: 1,
            mesh: MeshKind::Cube,
            world_from_object: Mat4::from_translation(Vec3::new(-0.8, -0.3, -3.0))
                * Mat4::from_rotation_y(0.5),
            color: OBJECT_COLORS[0],
        },
        Object {
            id: 2,
            mesh: MeshKind::Cube,
            world_from_object: Mat4::from_translation(Vec3::new(1.6, 0.5, -6.0))
                * Mat4::from_rotation_y(-0.4)
                * Mat4::from_scale(Vec3::splat(1.6)),
            color: OBJECT_COLORS[1],
        },
        Object {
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

impl Ortho {
    fn settle(&mut self) {
        self.volume = Volume {
            left: LEFT.settle(self.volume.left),
            right: RIGHT.settle(self.volume.right),
            bottom: BOTTOM.settle(self.volume.bottom),
            top: TOP.settle(self.volume.top),
            near: NEAR.settle(self.volume.near),
            far: FAR.settle(self.volume.far),
        };
        self.step = self.step.min(STEPS);
        self.morph = MORPH.settle(self.morph);
        self.tracked %= 8;
        self.camera = CAMERA.settle(self.camera);
        if self.volume.check().is_ok() {
            self.last_valid = self.volume;
        }
    }

    /// The volume the picture is drawn with (the last valid one while it is flat).
    fn picture_volume(&self) -> Volume {
        if self.volume.check().is_ok() {
            self.volume
        } else {
            self.last_valid
        }
    }

    /// The factors M_orth, S, T of a volume (S may be undefined).
    fn factor_values(volume: &Volume, undefined: &str) -> [Result<Mat4, String>; 3] {
        [
            Ok(m_orth()),
            to_cube(volume).map_err(|_| undefined.to_owned()),
            Ok(to_centre(volume)),
        ]
    }

    fn tracked_vertex(&self) -> (String, Vec3) {
        let i = usize::from(self.tracked) % 8;
        (
            format!("v{}", i + 1),
            crate::scene::mesh::cube_corners(objects()[1].world_from_object)[i],
        )
    }

    /// The matrix the world view applies to the scene: the factors applied so far, morphed in.
    fn scene_transform(&self, volume: &Volume) -> Mat4 {
        let values: Vec<_> = Self::factor_values(volume, "").into_iter().collect();
        let applied = partial_product(&values, self.step).unwrap_or(Mat4::IDENTITY);
        morph(applied, self.morph)
    }

    fn text(&self, lang: Language, key: &'static str) -> &'static str {
        catalog().get(lang, key)
    }
}

fn degenerate_key(d: Degenerate) -> &'static str {
    match d {
        Degenerate::LeftEqualsRight => "notice_left_right",
        Degenerate::BottomEqualsTop => "notice_bottom_top",
        Degenerate::NearEqualsFar => "notice_near_far",
    }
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

impl Lesson for Ortho {
    fn id(&self) -> &'static str {
        "ortho"
    }

    fn catalog(&self) -> &'static Catalog {
        catalog()
    }

    fn load_state(&mut self, query: &str) -> Vec<Warning> {
        *self = Self::default();
        let mut r = StateReader::new(query);
        self.volume = Volume {
            left: LEFT.read(&mut r),
            right: RIGHT.read(&mut r),
            bottom: BOTTOM.read(&mut r),
            top: TOP.read(&mut r),
            near: NEAR.read(&mut r),
            far: FAR.read(&mut r),
        };
        self.step = r.int("step", 0..=STEPS as i32, 2) as usize;
        self.morph = MORPH.read(&mut r);
        self.animating = r.boolean("anim", false);
        self.tracked = r.choice("track", &TRACK_OPTIONS, 7);
        self.camera = CAMERA.read(&mut r);
        self.settle();
        r.finish()
    }

    fn state_query(&self) -> String {
        let mut w = StateWriter::new();
        LEFT.write(&mut w, self.volume.left);
        RIGHT.write(&mut w, self.volume.right);
        BOTTOM.write(&mut w, self.volume.bottom);
        TOP.write(&mut w, self.volume.top);
        NEAR.write(&mut w, self.volume.near);
        FAR.write(&mut w, self.volume.far);
        w.int("step", self.step as i32);
        MORPH.write(&mut w, self.morph);
        w.boolean("anim", self.animating);
        w.choice("track", TRACK_OPTIONS[usize::from(self.tracked) % 8].0);
        CAMERA.write(&mut w, &self.camera);
        w.finish()
    }

    fn report(&self, lang: Language) -> Report {
        let t = |key| self.text(lang, key);
        let undefined = t("undefined_flat");
        let v = &self.volume;
        let [m_orth_value, s_value, t_value] = Self::factor_values(v, undefined);
        let matrices = vec![
            MatrixEntry::new("M_orth", t("matrix_m_orth"), "M_orth", m_orth_value.clone())
                .with_cells([
                    ["1", "0", "0", "0"],
                    ["0", "1", "0", "0"],
                    ["0", "0", "0", "0"],
                    ["0", "0", "0", "1"],
                ]),
            MatrixEntry::new(
                "S",
                t("matrix_s"),
                "S(2/(r−l), 2/(t−b), 2/(n−f))",
                s_value.clone(),
            )
            .with_cells([
                ["2/(r−l)", "0", "0", "0"],
                ["0", "2/(t−b)", "0", "0"],
                ["0", "0", "2/(n−f)", "0"],
                ["0", "0", "0", "1"],
            ]),
            MatrixEntry::new(
                "T",
                t("matrix_t"),
                "T(−(l+r)/2, −(b+t)/2, (n+f)/2)",
                t_value.clone(),
            )
            .with_cells([
                ["1", "0", "0", "−(l+r)/2"],
                ["0", "1", "0", "−(b+t)/2"],
                ["0", "0", "1", "(n+f)/2"],
                ["0", "0", "0", "1"],
            ]),
            MatrixEntry::new(
                "P",
                t("matrix_p"),
                "P = S·T",
                normalization(v).map_err(|_| undefined.to_owned()),
            )
            .with_cells([
                ["2/(r−l)", "0", "0", "−(r+l)/(r−l)"],
                ["0", "2/(t−b)", "0", "−(t+b)/(t−b)"],
                ["0", "0", "2/(n−f)", "(n+f)/(n−f)"],
                ["0", "0", "0", "1"],
            ]),
            MatrixEntry::new(
                "glOrtho",
                t("matrix_glam"),
                "glam::Mat4::orthographic_rh_gl(l, r, b, t, n, f)",
                v.check()
                    .map(|()| {
                        Mat4::orthographic_rh_gl(v.left, v.right, v.bottom, v.top, v.near, v.far)
                    })
                    .map_err(|_| undefined.to_owned()),
            ),
            MatrixEntry::new(
                "S_slide",
                t("matrix_slide_s"),
                "S(2/(l−r), 2/(t−b), 2/(n−f))",
                slide_scale(v).map_err(|_| undefined.to_owned()),
            ),
            MatrixEntry::new(
                "P_slide",
                t("matrix_slide_p"),
                "… +(f+n)/(f−n) …",
                slide_normalization(v).map_err(|_| undefined.to_owned()),
            )
            .with_cells([
                ["2/(r−l)", "0", "0", "−(r+l)/(r−l)"],
                ["0", "2/(t−b)", "0", "−(t+b)/(t−b)"],
                ["0", "0", "2/(n−f)", "+(f+n)/(f−n)"],
                ["0", "0", "0", "1"],
            ]),
            MatrixEntry::new(
                "W",
                t("matrix_viewport"),
                "viewport(640, 480)",
                Ok(viewport(WINDOW.0, WINDOW.1)),
            ),
        ];
        let (name, vertex) = self.tracked_vertex();
        let chain = ChainEntry {
            id: CHAIN.to_owned(),
            name: t("chain_name").to_owned(),
            factors: FACTOR_IDS.iter().map(|s| (*s).to_owned()).collect(),
            divide: false,
            step: self.step,
            vertex_name: name.clone(),
            captions: ["step_0", "step_1", "step_2", "step_3"]
                .iter()
                .map(|k| t(k).to_owned())
                .collect(),
        };
        let stages = vertex_stages(
            &chain,
            &[m_orth_value, s_value, t_value],
            vertex.extend(1.0),
            "",
        );
        let mut facts = Vec::new();
        let mut notices = vec![Notice::info(t("notice_errata"))];
        match v.check() {
            Err(d) => notices.push(Notice::warning(t(degenerate_key(d)))),
            Ok(()) => {
                if let Ok(p) = normalization(v) {
                    // The view pipeline of the followed vertex.
                    let object = crate::scene::mesh::cube_corners(Mat4::IDENTITY)
                        [usize::from(self.tracked) % 8];
                    let clip = p * vertex.extend(1.0);
                    let ndc = clip.truncate() / clip.w;
                    let window = viewport(WINDOW.0, WINDOW.1).transform_point3(ndc);
                    facts = vec![
                        Fact::new(t("stage_object"), vec3(object, 3)),
                        Fact::new(t("stage_world"), vec3(vertex, 3)),
                        Fact::new(t("stage_eye"), vec3(vertex, 3)),
                        Fact::new(t("stage_clip"), crate::numfmt::vec4(clip, 3)),
                        Fact::new(t("stage_ndc"), vec3(ndc, 3)),
                        Fact::new(t("stage_window"), vec3(window, 1)),
                    ];
                    let inside = ndc.abs().max_element() <= 1.0;
                    notices.push(Notice {
                        severity: Severity::Info,
                        text: catalog().fill(
                            lang,
                            if inside {
                                "notice_inside"
                            } else {
                                "notice_outside"
                            },
                            &[("v", name)],
                        ),
                    });
                }
                if v.near < 0.0 {
                    notices.push(Notice::info(t("notice_near_negative")));
                }
                if v.far < v.near {
                    notices.push(Notice::info(t("notice_far_before_near")));
                }
            }
        }
        Report {
            matrices,
            chains: vec![chain],
            vertex: stages,
            facts,
            notices,
        }
    }

    fn scene(&self, lang: Language) -> Scene {
        let t = |key| self.text(lang, key);
        let volume = self.picture_volume();
        let transform = self.scene_transform(&volume);
        let mut scene = Scene {
            lights: vec![crate::scene::Light::directional(
                Vec3::new(0.3, 0.8, 0.6),
                Vec3::splat(0.9),
            )],
            ambient: Vec3::splat(0.3),
            ..Scene::default()
        };
        // The eye at the origin, looking down −z.
        scene.point(Vec3::ZERO, Rgba::WHITE, 12.0, LAYER_MORPH);
        scene.label(
            Vec3::new(0.2, -0.3, 0.0),
            t("label_eye"),
            Rgba::WHITE,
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
        // The view volume, moving with the scene; the canonical cube where it ends up.
        let corners = volume.corners().map(|c| transform.transform_point3(c));
        let edges = crate::scene::mesh::CUBE_EDGES;
        for (a, b) in edges {
            scene.line(corners[a], corners[b], VOLUME_COLOR, 2.5, LAYER_MORPH);
        }
        scene.label(
            corners[7] + Vec3::new(0.1, 0.1, 0.0),
            t("label_volume"),
            VOLUME_COLOR,
            LAYER_TEXT,
        );
        if self.step >= 2 {
            let cube = crate::scene::mesh::cube_corners(Mat4::from_scale(Vec3::splat(2.0)));
            for (a, b) in edges {
                scene
                    .line(cube[a], cube[b], CUBE_OUTLINE, 1.5, LAYER_MORPH)
                    .dash_px = 6.0;
            }
        }
        // The objects: the part inside the volume solid, the rest see-through (clipped away).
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
                let mut hasher = std::collections::hash_map::DefaultHasher::new();
                object.id.hash(&mut hasher);
                for v in [min, max] {
                    for c in v.to_array() {
                        c.to_bits().hash(&mut hasher);
                    }
                }
                let kind = scene.custom_mesh(hasher.finish(), Arc::new(inside));
                scene.mesh(kind, transform, Material::lit(object.color), LAYER_MORPH);
            }
            // As glOrtho shows it: the GPU clips against the cube by itself.
            scene.mesh(
                object.mesh,
                object.world_from_object,
                Material::lit(object.color),
                LAYER_WINDOW,
            );
        }
        // The followed vertex.
        let (name, vertex) = self.tracked_vertex();
        let moved = transform.transform_point3(vertex);
        scene
            .point(moved, TRACK_COLOR, 13.0, LAYER_MORPH | LAYER_WINDOW)
            .on_top = true;
        scene.label(
            moved + Vec3::new(0.1, 0.1, 0.0),
            name,
            TRACK_COLOR,
            LAYER_TEXT,
        );
        scene
    }

    fn views(&self, lang: Language) -> Vec<View> {
        let t = |key| self.text(lang, key).to_owned();
        let volume = self.picture_volume();
        let p = normalization(&volume).unwrap_or(Mat4::IDENTITY);
        vec![
            View {
                id: "world",
                title: t("view_world"),
                camera: Camera::Orbit(self.camera),
                layers: LAYER_MORPH | LAYER_TEXT,
                background: BACKGROUND,
            },
            View {
                id: "window",
                title: t("view_window"),
                // Exactly P = S·T as the projection: what glOrtho puts in the window.
                camera: Camera::Projection {
                    eye_from_world: Mat4::IDENTITY,
                    clip_from_eye: p,
                },
                layers: LAYER_WINDOW,
                background: BACKGROUND,
            },
            View {
                id: "top",
                title: t("view_top"),
                camera: top_camera(&volume),
                layers: LAYER_MORPH,
                background: BACKGROUND,
            },
        ]
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = |key| catalog().get(lang, key);
        ui.label(egui::RichText::new("glOrtho(left, right, bottom, top, near, far)").monospace());
        LEFT.slider(ui, "left", &mut self.volume.left);
        RIGHT.slider(ui, "right", &mut self.volume.right);
        BOTTOM.slider(ui, "bottom", &mut self.volume.bottom);
        TOP.slider(ui, "top", &mut self.volume.top);
        NEAR.slider(ui, "near", &mut self.volume.near);
        FAR.slider(ui, "far", &mut self.volume.far);
        ui.horizontal(|ui| {
            MORPH.slider(ui, t("param_morph"), &mut self.morph);
            let label = if self.animating {
                t("pause")
            } else {
                t("play")
            };
            if ui.button(label).clicked() {
                self.animating = !self.animating;
            }
        });
        CAMERA.ui(ui, lang, &mut self.camera);
        self.settle();
    }

    fn set_orbit(&mut self, view: &str, camera: crate::scene::OrbitCamera) {
        if view == "world" {
            self.camera = camera;
            self.settle();
        }
    }

    fn set_step(&mut self, chain: &str, step: usize) {
        if chain == CHAIN {
            self.step = step.min(STEPS);
        }
    }

    fn tick(&mut self, dt: f32) -> bool {
        if !self.animating {
            return false;
        }
        self.morph += self.animation_direction * dt.clamp(0.0, 0.1) * 0.5;
        if self.morph >= 1.0 || self.morph <= 0.0 {
            self.animation_direction = -self.animation_direction;
            self.morph = self.morph.clamp(0.0, 1.0);
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_round_trips_through_the_link() {
        let link =
            "l=-3&r=1&b=-1&t=2&n=0.5&f=12&step=3&m=0.4&anim=0&track=c2&yaw=10&pitch=20&dist=14";
        let mut lesson = Ortho::default();
        assert!(lesson.load_state(link).is_empty());
        assert_eq!(lesson.state_query(), link);
    }

    #[test]
    fn the_window_view_projects_with_the_p_the_panel_shows() {
        let lesson = Ortho::default();
        let report = lesson.report(Language::Pt);
        let p = report
            .matrix("P")
            .and_then(|m| m.value.clone().ok())
            .expect("defined");
        let views = lesson.views(Language::Pt);
        let window = views
            .iter()
            .find(|v| v.id == "window")
            .expect("window view");
        assert_eq!(window.camera.clip_from_eye(1.0), p);
        // glam's glOrtho agrees with S·T (the corrected slide).
        assert_eq!(
            report
                .matrix("glOrtho")
                .and_then(|m| m.value.clone().ok())
                .map(|g| g.abs_diff_eq(p, 1e-6)),
            Some(true)
        );
    }

    #[test]
    fn flat_volumes_explain_and_keep_the_last_picture() {
        for state in ["l=1&r=1", "b=0.5&t=0.5", "n=3&f=3"] {
            let mut lesson = Ortho::default();
            lesson.load_state(state);
            let report = lesson.report(Language::En);
            assert!(
                report
                    .notices
                    .iter()
                    .any(|n| n.severity == Severity::Warning),
                "{state}"
            );
            assert!(report.matrix("S").is_some_and(|m| m.value.is_err()));
            assert_eq!(lesson.picture_volume(), Ortho::default().volume);
            assert!(lesson
                .scene(Language::En)
                .meshes
                .iter()
                .all(|m| m.world_from_object.is_finite()));
        }
    }

    #[test]
    fn the_morph_ends_with_the_volume_on_the_canonical_cube() {
        let mut lesson = Ortho::default();
        lesson.load_state("step=2&m=1");
        let transform = lesson.scene_transform(&lesson.volume);
        for corner in lesson.volume.corners() {
            let c = transform.transform_point3(corner);
            assert!((c.abs() - Vec3::ONE).abs().max_element() < 1e-4, "{c}");
        }
        lesson.load_state("step=2&m=0");
        assert_eq!(lesson.scene_transform(&lesson.volume), Mat4::IDENTITY);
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
