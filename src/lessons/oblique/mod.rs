//! Lesson 4 — oblique projections and shear (docs/lessons.md §4), id `oblique`.
//!
//! Link keys: `theta`, `phi` (the shear angles, degrees; 90, 90 is orthographic), `step`
//! (factors of P = M_orth·S·T·H applied: 0…4), `m` (morph of the oblique view volume into
//! the box by H, 0…1), `track` (cube corner followed, `c1`…`c8`), `yaw`, `pitch`, `dist`.

pub mod math;

use glam::{Mat4, Vec3};

use self::math::{
    preset_angle_deg, project_along, projector_direction, shear, shear_x, Degenerate,
};
use crate::i18n::{Catalog, Language};
use crate::lesson::params::{OrbitParams, Scalar};
use crate::lesson::Lesson;
use crate::lessons::ortho::math::{m_orth, morph, to_centre, to_cube, Volume};
use crate::numfmt::{num, vec3};
use crate::report::{
    partial_product, vertex_stages, ChainEntry, Fact, MatrixEntry, Notice, Report, Severity,
};
use crate::scene::{
    Camera, Layers, Material, MeshKind, Rgba, Scene, ShadowDraw, ShadowPaint, View, LAYER_WORLD,
};
use crate::url_state::{StateReader, StateWriter, Warning};

const THETA: Scalar = Scalar {
    key: "theta",
    min: 0.0,
    max: 180.0,
    default: 70.53,
    step: 0.01,
    unit: "°",
};
const PHI: Scalar = Scalar {
    key: "phi",
    min: 0.0,
    max: 180.0,
    default: 70.53,
    step: 0.01,
    unit: "°",
};
const MORPH: Scalar = Scalar {
    key: "m",
    min: 0.0,
    max: 1.0,
    default: 0.0,
    step: 0.01,
    unit: "",
};
const CAMERA: OrbitParams = OrbitParams {
    target: Vec3::new(0.0, 0.0, -4.0),
    yaw_deg: 40.0,
    pitch_deg: 20.0,
    distance: 12.0,
    min_distance: 1.0,
};
const STEPS: usize = 4;
const CHAIN: &str = "P_oblique";
const FACTOR_IDS: [&str; 4] = ["M_orth", "S", "T", "H"];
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
/// The view volume whose oblique version is shown (glOrtho arguments).
const VOLUME: Volume = Volume {
    left: -3.0,
    right: 3.0,
    bottom: -2.0,
    top: 2.0,
    near: 1.0,
    far: 7.0,
};

/// The 3D scene (world view).
const LAYER_3D: Layers = LAYER_WORLD;
/// The image by projecting along the projectors (route A).
const LAYER_DIRECT: Layers = 2;
/// The scene for route B (sheared, then orthographic).
const LAYER_SHEARED: Layers = 4;
const LAYER_TEXT: Layers = 8;

const BACKGROUND: Rgba = Rgba::rgb(0.12, 0.14, 0.17);
const VOLUME_COLOR: Rgba = Rgba::rgb(1.0, 0.85, 0.3);
const PROJECTOR_COLOR: Rgba = Rgba::rgb(0.7, 0.72, 0.76);
const PLANE_COLOR: Rgba = Rgba::rgb(0.45, 0.7, 1.0);
const OBJECT_COLORS: [Rgba; 2] = [Rgba::rgb(0.9, 0.5, 0.3), Rgba::rgb(0.35, 0.7, 0.9)];
/// The followed vertex (tests look for this colour).
pub const TRACK_COLOR: Rgba = Rgba::rgb(0.95, 0.3, 0.85);

fn catalog() -> &'static Catalog {
    crate::bundled_catalog!("oblique.toml")
}

/// The objects, placed inside the oblique view volume for the presets (orthographic,
/// cavalier, cabinet): their images fall inside the window, whose projectors lean towards
/// +x and +y the farther a point is from the plane.
fn objects() -> [(MeshKind, Mat4, Rgba); 2] {
    [
        (
            MeshKind::Cube,
            Mat4::from_translation(Vec3::new(-1.5, -1.2, -2.5))
                * Mat4::from_scale(Vec3::splat(1.4)),
            OBJECT_COLORS[0],
        ),
        (
            MeshKind::Cylinder { segments: 32 },
            Mat4::from_translation(Vec3::new(0.5, -1.1, -2.0))
                * Mat4::from_scale(Vec3::new(1.2, 1.6, 1.2)),
            OBJECT_COLORS[1],
        ),
    ]
}

/// How much more than the window the two image views show (so that what falls outside the
/// window, and is clipped by glOrtho, is seen too).
const IMAGE_VIEW_MARGIN: f32 = 1.5;

/// The lesson and its state.
pub struct Oblique {
    theta_deg: f32,
    phi_deg: f32,
    step: usize,
    morph: f32,
    tracked: u8,
    camera: crate::scene::OrbitCamera,
    last_valid: (f32, f32),
}

impl Default for Oblique {
    fn default() -> Self {
        Self {
            theta_deg: THETA.default,
            phi_deg: PHI.default,
            step: STEPS,
            morph: MORPH.default,
            tracked: 7,
            camera: CAMERA.default_camera(),
            last_valid: (THETA.default, PHI.default),
        }
    }
}

impl Oblique {
    fn settle(&mut self) {
        self.theta_deg = THETA.settle(self.theta_deg);
        self.phi_deg = PHI.settle(self.phi_deg);
        self.step = self.step.min(STEPS);
        self.morph = MORPH.settle(self.morph);
        self.tracked %= 8;
        self.camera = CAMERA.settle(self.camera);
        if shear(self.theta_deg, self.phi_deg).is_ok() {
            self.last_valid = (self.theta_deg, self.phi_deg);
        }
    }

    /// The angles the picture is drawn with (the last valid ones while cot is undefined).
    fn picture_angles(&self) -> (f32, f32) {
        if shear(self.theta_deg, self.phi_deg).is_ok() {
            (self.theta_deg, self.phi_deg)
        } else {
            self.last_valid
        }
    }

    fn tracked_vertex(&self) -> (String, Vec3) {
        let i = usize::from(self.tracked) % 8;
        (
            format!("v{}", i + 1),
            crate::scene::mesh::cube_corners(objects()[0].1)[i],
        )
    }

    /// The orthographic camera of the two comparison views, deep enough to keep everything.
    /// The image views' camera: the window (the volume's front, z = 0) and a margin around it.
    fn image_projection() -> Mat4 {
        let m = IMAGE_VIEW_MARGIN;
        Mat4::orthographic_rh_gl(
            VOLUME.left * m,
            VOLUME.right * m,
            VOLUME.bottom * m,
            VOLUME.top * m,
            -30.0,
            30.0,
        )
    }

    fn text(&self, lang: Language, key: &'static str) -> &'static str {
        catalog().get(lang, key)
    }
}

impl Lesson for Oblique {
    fn id(&self) -> &'static str {
        "oblique"
    }

    fn catalog(&self) -> &'static Catalog {
        catalog()
    }

    fn load_state(&mut self, query: &str) -> Vec<Warning> {
        *self = Self::default();
        let mut r = StateReader::new(query);
        self.theta_deg = THETA.read(&mut r);
        self.phi_deg = PHI.read(&mut r);
        self.step = r.int("step", 0..=STEPS as i32, STEPS as i32) as usize;
        self.morph = MORPH.read(&mut r);
        self.tracked = r.choice("track", &TRACK_OPTIONS, 7);
        self.camera = CAMERA.read(&mut r);
        self.settle();
        r.finish()
    }

    fn state_query(&self) -> String {
        let mut w = StateWriter::new();
        THETA.write(&mut w, self.theta_deg);
        PHI.write(&mut w, self.phi_deg);
        w.int("step", self.step as i32);
        MORPH.write(&mut w, self.morph);
        w.choice("track", TRACK_OPTIONS[usize::from(self.tracked) % 8].0);
        CAMERA.write(&mut w, &self.camera);
        w.finish()
    }

    fn report(&self, lang: Language) -> Report {
        let t = |key| self.text(lang, key);
        let undefined = |d: Degenerate| match d {
            Degenerate::ThetaFlat => t("undefined_theta").to_owned(),
            Degenerate::PhiFlat => t("undefined_phi").to_owned(),
        };
        let h = shear(self.theta_deg, self.phi_deg).map_err(undefined);
        let s = to_cube(&VOLUME).map_err(|_| String::new());
        let values = [Ok(m_orth()), s.clone(), Ok(to_centre(&VOLUME)), h.clone()];
        let p = partial_product(&values, 4);
        let along = projector_direction(self.theta_deg, self.phi_deg)
            .map_err(undefined)
            .and_then(|d| project_along(d).ok_or_else(String::new));
        let matrices = vec![
            MatrixEntry::new(
                "H_x",
                t("matrix_shear_x"),
                "H_x(θ)",
                shear_x(self.theta_deg).map_err(undefined),
            )
            .with_cells([
                ["1", "cot θ", "0", "0"],
                ["0", "1", "0", "0"],
                ["0", "0", "1", "0"],
                ["0", "0", "0", "1"],
            ]),
            MatrixEntry::new("H", t("matrix_shear"), "H(θ, φ)", h.clone()).with_cells([
                ["1", "0", "−cot θ", "0"],
                ["0", "1", "−cot φ", "0"],
                ["0", "0", "1", "0"],
                ["0", "0", "0", "1"],
            ]),
            MatrixEntry::new("M_orth", t("matrix_m_orth"), "M_orth", Ok(m_orth())),
            MatrixEntry::new("S", t("matrix_s"), "S(2/(r−l), 2/(t−b), 2/(n−f))", s),
            MatrixEntry::new(
                "T",
                t("matrix_t"),
                "T(−(l+r)/2, −(b+t)/2, (n+f)/2)",
                Ok(to_centre(&VOLUME)),
            ),
            MatrixEntry::new(
                "M_orth·H",
                t("matrix_route_b"),
                "M_orth · H(θ, φ)",
                h.clone().map(|h| m_orth() * h),
            ),
            MatrixEntry::new("Q_d", t("matrix_route_a"), "p − (p_z/d_z)·d", along),
            MatrixEntry::new("P", t("matrix_general"), "M_orth·S·T·H(θ, φ)", p),
        ];
        let (name, vertex) = self.tracked_vertex();
        let chain = ChainEntry {
            id: CHAIN.to_owned(),
            name: t("chain_name").to_owned(),
            factors: FACTOR_IDS.iter().map(|s| (*s).to_owned()).collect(),
            divide: false,
            step: self.step,
            vertex_name: name,
            captions: ["step_0", "step_1", "step_2", "step_3", "step_4"]
                .iter()
                .map(|k| t(k).to_owned())
                .collect(),
        };
        let stages = vertex_stages(&chain, &values, vertex.extend(1.0), "");
        let mut facts = Vec::new();
        let mut notices = Vec::new();
        match projector_direction(self.theta_deg, self.phi_deg) {
            Ok(d) => {
                facts.push(Fact::new(t("fact_direction"), vec3(d, 3)));
                facts.push(Fact::new(t("fact_receding"), num(d.truncate().length(), 3)));
                facts.push(Fact::new(
                    "cot θ, cot φ",
                    format!("{}, {}", num(d.x, 3), num(d.y, 3)),
                ));
            }
            Err(d) => notices.push(Notice {
                severity: Severity::Warning,
                text: catalog().fill(
                    lang,
                    "notice_flat",
                    &[(
                        "angle",
                        (if d == Degenerate::ThetaFlat {
                            "θ"
                        } else {
                            "φ"
                        })
                        .to_owned(),
                    )],
                ),
            }),
        }
        if (self.theta_deg - 90.0).abs() < 0.01 && (self.phi_deg - 90.0).abs() < 0.01 {
            notices.push(Notice::info(t("notice_orthographic")));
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
        let (theta, phi) = self.picture_angles();
        let h = shear(theta, phi).unwrap_or(Mat4::IDENTITY);
        let d = projector_direction(theta, phi).unwrap_or(Vec3::Z);
        let along = project_along(d).unwrap_or(m_orth());
        let mut scene = Scene {
            lights: vec![crate::scene::Light::directional(
                Vec3::new(0.3, 0.8, 0.6),
                Vec3::splat(0.9),
            )],
            ambient: Vec3::splat(0.3),
            ..Scene::default()
        };
        // World: the objects and the oblique view volume, morphing by H into the box.
        let transform = morph(h, self.morph);
        let volume_corners = VOLUME
            .corners()
            .map(|c| transform.transform_point3(h.inverse().transform_point3(c)));
        let edges = crate::scene::mesh::CUBE_EDGES;
        for (a, b) in edges {
            scene.line(
                volume_corners[a],
                volume_corners[b],
                VOLUME_COLOR,
                2.0,
                LAYER_3D,
            );
        }
        scene.label(
            volume_corners[7] + Vec3::new(0.1, 0.1, 0.0),
            t("label_volume"),
            VOLUME_COLOR,
            LAYER_TEXT,
        );
        let plane = Mat4::from_rotation_x(std::f32::consts::FRAC_PI_2)
            * Mat4::from_scale(Vec3::new(6.0, 1.0, 4.0));
        scene.mesh(
            MeshKind::Plane,
            plane,
            Material::unlit(PLANE_COLOR.with_alpha(0.18)),
            LAYER_3D,
        );
        scene.label(
            Vec3::new(3.0, 2.0, 0.0),
            t("label_plane"),
            PLANE_COLOR,
            LAYER_TEXT,
        );
        for (mesh, world_from_object, color) in objects() {
            scene.mesh(
                mesh,
                transform * world_from_object,
                Material::lit(color),
                LAYER_3D,
            );
            // Route A: each point slides along the projectors onto z = 0.
            scene.shadows.push(ShadowDraw {
                mesh,
                world_from_object,
                shadow_from_world: along,
                paint: ShadowPaint::Tint(color),
                pass: 0,
                layers: LAYER_DIRECT | LAYER_3D,
                only_on_receivers: false,
            });
            // Route B: the sheared object, seen orthographically.
            scene.mesh(
                mesh,
                h * world_from_object,
                Material::lit(color),
                LAYER_SHEARED,
            );
        }
        // The window on the plane z = 0, in both image views: what falls outside is clipped.
        let window = [
            Vec3::new(VOLUME.left, VOLUME.bottom, 0.0),
            Vec3::new(VOLUME.right, VOLUME.bottom, 0.0),
            Vec3::new(VOLUME.right, VOLUME.top, 0.0),
            Vec3::new(VOLUME.left, VOLUME.top, 0.0),
        ];
        for k in 0..4 {
            scene
                .line(
                    window[k],
                    window[(k + 1) % 4],
                    VOLUME_COLOR,
                    2.0,
                    LAYER_DIRECT | LAYER_SHEARED,
                )
                .on_top = true;
        }
        scene.label(
            window[3] + Vec3::new(0.1, 0.15, 0.0),
            t("label_window"),
            VOLUME_COLOR,
            LAYER_DIRECT | LAYER_SHEARED,
        );
        // The projectors of the cube's corners (parallel, along d), down to z = 0.
        for corner in crate::scene::mesh::cube_corners(objects()[0].1) {
            let image = along.transform_point3(corner);
            scene
                .line(
                    transform.transform_point3(corner),
                    image,
                    PROJECTOR_COLOR.with_alpha(0.7),
                    1.0,
                    LAYER_3D,
                )
                .dash_px = 4.0;
        }
        let (name, vertex) = self.tracked_vertex();
        let image = along.transform_point3(vertex);
        scene
            .point(
                transform.transform_point3(vertex),
                TRACK_COLOR,
                12.0,
                LAYER_3D,
            )
            .on_top = true;
        scene.label(
            transform.transform_point3(vertex) + Vec3::new(0.1, 0.1, 0.0),
            name,
            TRACK_COLOR,
            LAYER_TEXT,
        );
        scene
            .point(image, TRACK_COLOR, 12.0, LAYER_3D | LAYER_DIRECT)
            .on_top = true;
        scene
            .point(h.transform_point3(vertex), TRACK_COLOR, 12.0, LAYER_SHEARED)
            .on_top = true;
        scene
    }

    fn views(&self, lang: Language) -> Vec<View> {
        let t = |key| self.text(lang, key).to_owned();
        let image = Self::image_projection();
        vec![
            View {
                id: "world",
                title: t("view_world"),
                camera: Camera::Orbit(self.camera),
                layers: LAYER_3D | LAYER_TEXT,
                background: BACKGROUND,
            },
            View {
                id: "direct",
                title: t("view_direct"),
                camera: Camera::Projection {
                    eye_from_world: Mat4::IDENTITY,
                    clip_from_eye: image,
                },
                layers: LAYER_DIRECT,
                background: BACKGROUND,
            },
            View {
                id: "sheared",
                title: t("view_sheared"),
                // The sheared scene (model H), seen orthographically: the same image as route A.
                camera: Camera::Projection {
                    eye_from_world: Mat4::IDENTITY,
                    clip_from_eye: image,
                },
                layers: LAYER_SHEARED,
                background: BACKGROUND,
            },
        ]
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = |key| catalog().get(lang, key);
        THETA.slider(ui, "θ", &mut self.theta_deg);
        PHI.slider(ui, "φ", &mut self.phi_deg);
        ui.horizontal_wrapped(|ui| {
            ui.label(t("presets"));
            let cavalier = preset_angle_deg(1.0);
            let cabinet = preset_angle_deg(0.5);
            for (key, angle) in [
                ("preset_orthographic", 90.0),
                ("preset_cavalier", cavalier),
                ("preset_cabinet", cabinet),
            ] {
                if ui.button(t(key)).clicked() {
                    self.theta_deg = angle;
                    self.phi_deg = angle;
                }
            }
        });
        MORPH.slider(ui, t("param_morph"), &mut self.morph);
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
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_round_trips_through_the_link() {
        let link = "theta=54.74&phi=60&step=2&m=0.5&track=c3&yaw=10&pitch=20&dist=14";
        let mut lesson = Oblique::default();
        assert!(lesson.load_state(link).is_empty());
        assert_eq!(lesson.state_query(), link);
    }

    #[test]
    fn flat_angles_explain_and_keep_the_last_picture() {
        for state in ["theta=0", "phi=180", "theta=180&phi=0"] {
            let mut lesson = Oblique::default();
            lesson.load_state(state);
            let report = lesson.report(Language::En);
            assert!(
                report
                    .notices
                    .iter()
                    .any(|n| n.severity == Severity::Warning),
                "{state}"
            );
            assert!(report.matrix("H").is_some_and(|m| m.value.is_err()));
            assert_eq!(lesson.picture_angles(), (THETA.default, PHI.default));
            assert!(lesson
                .scene(Language::En)
                .meshes
                .iter()
                .all(|m| m.world_from_object.is_finite()));
        }
    }

    #[test]
    fn route_a_and_route_b_are_the_same_matrix_in_the_panel() {
        let lesson = Oblique::default();
        let report = lesson.report(Language::Pt);
        let a = report
            .matrix("Q_d")
            .and_then(|m| m.value.clone().ok())
            .expect("defined");
        let b = report
            .matrix("M_orth·H")
            .and_then(|m| m.value.clone().ok())
            .expect("defined");
        assert!(a.abs_diff_eq(b, 1e-5));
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
