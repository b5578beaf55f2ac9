//! Lesson 6 — the articulated robot arm (docs/lessons.md §6), id `robot`.
//!
//! Link keys: `theta`, `phi`, `psi` (joint angles, degrees), `shape` (`box` or `cyl`: the
//! parts' shape — the tree does not change), `axes` (1/0: each part's local frame), `sel`
//! (`base`, `lower`, `upper`: the highlighted node), `step` (0–5: factors of M_upper
//! applied), `trav` (steps of the stack traversal shown), `slide` (1/0: the slide's
//! rotation axes, to see why they are wrong), `yaw`, `pitch`, `dist`.

pub mod math;

use glam::{Mat4, Vec3};

use self::math::{
    end_effector, end_effector_by_formula, factors, inverse_kinematics, part_matrices, Angles,
    Elbow, Reach, BASE_HEIGHT, BASE_RADIUS, LOWER_LENGTH, LOWER_WIDTH, UPPER_LENGTH, UPPER_WIDTH,
};
use crate::i18n::{Catalog, Language};
use crate::lesson::params::{OrbitParams, Scalar};
use crate::lesson::Lesson;
use crate::numfmt::vec3;
use crate::report::{
    partial_product, vertex_stages, ChainEntry, Fact, MatrixEntry, Notice, Report,
};
use crate::scene::hierarchy::{traversal, Node, StackOp};
use crate::scene::{
    Camera, Layers, Material, MeshKind, OrbitCamera, Rgba, Scene, View, LAYER_WORLD,
};
use crate::url_state::{StateReader, StateWriter, Warning};

const THETA: Scalar = Scalar {
    key: "theta",
    min: -180.0,
    max: 180.0,
    default: 30.0,
    step: 0.1,
    unit: "°",
};
const PHI: Scalar = Scalar {
    key: "phi",
    min: -150.0,
    max: 150.0,
    default: 35.0,
    step: 0.1,
    unit: "°",
};
const PSI: Scalar = Scalar {
    key: "psi",
    min: -170.0,
    max: 170.0,
    default: -80.0,
    step: 0.1,
    unit: "°",
};
const CAMERA_TARGET: Vec3 = Vec3::new(0.0, 5.0, 0.0);
const CHAIN: &str = "M_upper";
const FACTOR_IDS: [&str; 5] = ["R_b", "T_lu", "R_lu", "T_uu", "R_uu"];
const PARTS: [&str; 3] = ["base", "lower", "upper"];
const HANDLE_ELBOW: u32 = 1;
const HANDLE_TIP: u32 = 2;
/// The text labels, world view only.
const LAYER_TEXT: Layers = 2;

const BACKGROUND: Rgba = Rgba::rgb(0.12, 0.14, 0.17);
const FLOOR_COLOR: Rgba = Rgba::rgb(0.35, 0.37, 0.4);
const PART_COLORS: [Rgba; 3] = [
    Rgba::rgb(0.55, 0.55, 0.6),
    Rgba::rgb(0.9, 0.55, 0.2),
    Rgba::rgb(0.3, 0.6, 0.9),
];
const GHOST_COLOR: Rgba = Rgba::rgb(1.0, 0.85, 0.3);
/// The end effector's marker (tests look for this colour).
pub const TIP_COLOR: Rgba = Rgba::rgb(0.95, 0.3, 0.85);

/// What the parts are made of.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    Box,
    Cylinder,
}

const SHAPES: [(&str, Shape); 2] = [("box", Shape::Box), ("cyl", Shape::Cylinder)];
const ELBOWS: [(&str, Elbow); 2] = [("up", Elbow::Up), ("down", Elbow::Down)];
const SELECTIONS: [(&str, Option<usize>); 4] = [
    ("none", None),
    ("base", Some(0)),
    ("lower", Some(1)),
    ("upper", Some(2)),
];

/// The main view's camera and its link keys `yaw`, `pitch`, `dist`.
const CAMERA: OrbitParams = OrbitParams {
    target: CAMERA_TARGET,
    yaw_deg: 40.0,
    pitch_deg: 18.0,
    distance: 21.0,
    min_distance: 1.0,
};

fn catalog() -> &'static Catalog {
    crate::bundled_catalog!("robot.toml")
}

/// The lesson and its state.
pub struct Robot {
    angles: Angles,
    shape: Shape,
    axes: bool,
    selected: Option<usize>,
    step: usize,
    /// How many traversal steps are shown (all by default).
    trav: usize,
    slide_axes: bool,
    /// Which of the two solutions dragging the tip picks (and switching re-solves).
    elbow: Elbow,
    camera: OrbitCamera,
    /// Whether the last dragged target was out of reach (not part of the link).
    last_reach: Reach,
}

impl Default for Robot {
    fn default() -> Self {
        Self {
            angles: Angles {
                theta_deg: THETA.default,
                phi_deg: PHI.default,
                psi_deg: PSI.default,
            },
            shape: Shape::Box,
            axes: true,
            selected: Some(2),
            step: FACTOR_IDS.len(),
            trav: usize::MAX,
            slide_axes: false,
            elbow: Elbow::Up,
            camera: CAMERA.default_camera(),
            last_reach: Reach::Exact,
        }
    }
}

/// How far from a dragged target the tip may stop and still count as on it.
const TIP_TOLERANCE: f32 = 0.01;

/// `T(0, h/2, 0) · S(w, h, w)`: a unit shape standing on its frame's origin.
fn standing(width: f32, height: f32) -> Mat4 {
    Mat4::from_translation(Vec3::new(0.0, height * 0.5, 0.0))
        * Mat4::from_scale(Vec3::new(width, height, width))
}

impl Robot {
    fn settle(&mut self) {
        self.angles = Angles {
            theta_deg: THETA.settle(self.angles.theta_deg),
            phi_deg: PHI.settle(self.angles.phi_deg),
            psi_deg: PSI.settle(self.angles.psi_deg),
        };
        self.step = self.step.min(FACTOR_IDS.len());
        self.trav = self.trav.min(traversal(&self.tree()).len());
        self.camera = CAMERA.settle(self.camera);
        if !self.slide_axes && self.last_reach == Reach::SlideAxes {
            self.last_reach = Reach::Exact;
        }
    }

    /// Chooses the other inverse-kinematics solution: the tip stays where it is and the
    /// elbow moves to the other side (nothing to solve with the slide's axes).
    fn switch_elbow(&mut self, elbow: Elbow) {
        if self.elbow == elbow {
            return;
        }
        self.elbow = elbow;
        if !self.slide_axes {
            let tip = end_effector(self.angles, false);
            self.drag_handle(HANDLE_TIP, tip);
        }
    }

    /// The relationship tree: base → lower arm → upper arm, local matrices from the factors.
    pub fn tree(&self) -> Node {
        let [r_b, t_lu, r_lu, t_uu, r_uu] = factors(self.angles, self.slide_axes);
        Node::new("base", "R_b", r_b).with_child(
            Node::new("lower", "T_lu·R_lu", t_lu * r_lu).with_child(Node::new(
                "upper",
                "T_uu·R_uu",
                t_uu * r_uu,
            )),
        )
    }

    /// Each part's shape in its own frame.
    fn part_shape(&self, part: usize) -> (MeshKind, Mat4) {
        let (width, height) = match part {
            0 => (2.0 * BASE_RADIUS, BASE_HEIGHT),
            1 => (LOWER_WIDTH, LOWER_LENGTH),
            _ => (UPPER_WIDTH, UPPER_LENGTH),
        };
        let mesh = match self.shape {
            Shape::Box => MeshKind::Cube,
            // The unit cylinder has radius 0.5, like the unit cube's half side.
            Shape::Cylinder => MeshKind::Cylinder { segments: 32 },
        };
        (mesh, standing(width, height))
    }

    fn text(&self, lang: Language, key: &'static str) -> &'static str {
        catalog().get(lang, key)
    }
}

fn rotation_cells(axis: char, angle: &str) -> [[String; 4]; 4] {
    let (c, s, ms) = (
        format!("cos {angle}"),
        format!("sin {angle}"),
        format!("−sin {angle}"),
    );
    let z = || "0".to_owned();
    let o = || "1".to_owned();
    match axis {
        'y' => [
            [c.clone(), z(), s, z()],
            [z(), o(), z(), z()],
            [ms, z(), c, z()],
            [z(), z(), z(), o()],
        ],
        _ => [
            [c.clone(), ms, z(), z()],
            [s, c, z(), z()],
            [z(), z(), o(), z()],
            [z(), z(), z(), o()],
        ],
    }
}

fn translation_y_cells(name: &str) -> [[String; 4]; 4] {
    let cell = |r: usize, c: usize| {
        if r == c {
            "1".to_owned()
        } else if r == 1 && c == 3 {
            name.to_owned()
        } else {
            "0".to_owned()
        }
    };
    std::array::from_fn(|r| std::array::from_fn(|c| cell(r, c)))
}

impl Lesson for Robot {
    fn id(&self) -> &'static str {
        "robot"
    }

    fn catalog(&self) -> &'static Catalog {
        catalog()
    }

    fn load_state(&mut self, query: &str) -> Vec<Warning> {
        *self = Self::default();
        let mut r = StateReader::new(query);
        self.angles = Angles {
            theta_deg: THETA.read(&mut r),
            phi_deg: PHI.read(&mut r),
            psi_deg: PSI.read(&mut r),
        };
        self.shape = r.choice("shape", &SHAPES, Shape::Box);
        self.axes = r.boolean("axes", true);
        self.selected = r.choice("sel", &SELECTIONS, Some(2));
        self.step = r.int("step", 0..=FACTOR_IDS.len() as i32, FACTOR_IDS.len() as i32) as usize;
        self.trav = r.int("trav", 0..=99, 99) as usize;
        self.slide_axes = r.boolean("slide", false);
        self.elbow = r.choice("elbow", &ELBOWS, Elbow::Up);
        self.camera = CAMERA.read(&mut r);
        self.settle();
        r.finish()
    }

    fn state_query(&self) -> String {
        let mut w = StateWriter::new();
        THETA.write(&mut w, self.angles.theta_deg);
        PHI.write(&mut w, self.angles.phi_deg);
        PSI.write(&mut w, self.angles.psi_deg);
        w.option("shape", &SHAPES, &self.shape);
        w.boolean("axes", self.axes);
        w.option("sel", &SELECTIONS, &self.selected);
        w.int("step", self.step as i32);
        w.int("trav", self.trav as i32);
        w.boolean("slide", self.slide_axes);
        w.option("elbow", &ELBOWS, &self.elbow);
        CAMERA.write(&mut w, &self.camera);
        w.finish()
    }

    fn report(&self, lang: Language) -> Report {
        let t = |key| self.text(lang, key);
        let values = factors(self.angles, self.slide_axes);
        let arm_axis = if self.slide_axes { 'y' } else { 'z' };
        let cells = [
            rotation_cells('y', "θ"),
            translation_y_cells("h_base"),
            rotation_cells(arm_axis, "φ"),
            translation_y_cells("h_lower"),
            rotation_cells(arm_axis, "ψ"),
        ];
        let names = [
            t("factor_base"),
            t("factor_to_shoulder"),
            t("factor_lower"),
            t("factor_to_elbow"),
            t("factor_upper"),
        ];
        let symbolic = [
            "R_y(θ)",
            "T(0, h_base, 0)",
            if self.slide_axes {
                "R_y(φ)"
            } else {
                "R_z(φ)"
            },
            "T(0, h_lower, 0)",
            if self.slide_axes {
                "R_y(ψ)"
            } else {
                "R_z(ψ)"
            },
        ];
        let mut matrices: Vec<MatrixEntry> = (0..5)
            .map(|i| MatrixEntry {
                symbolic_cells: Some(cells[i].clone()),
                ..MatrixEntry::new(FACTOR_IDS[i], names[i], symbolic[i], Ok(values[i]))
            })
            .collect();
        let [m_base, m_lower, m_upper] = part_matrices(self.angles, self.slide_axes);
        matrices.push(MatrixEntry::new(
            "M_base",
            t("matrix_base"),
            "R_b",
            Ok(m_base),
        ));
        matrices.push(MatrixEntry::new(
            "M_lower",
            t("matrix_lower"),
            "R_b·T_lu·R_lu",
            Ok(m_lower),
        ));
        matrices.push(MatrixEntry::new(
            "M_upper",
            t("matrix_upper"),
            "R_b·T_lu·R_lu·T_uu·R_uu",
            Ok(m_upper),
        ));
        let chain = ChainEntry {
            id: CHAIN.to_owned(),
            name: t("chain_name").to_owned(),
            factors: FACTOR_IDS.iter().map(|s| (*s).to_owned()).collect(),
            divide: false,
            step: self.step,
            vertex_name: t("tip_name").to_owned(),
            captions: (0..=5)
                .map(|k| {
                    t(["step_0", "step_1", "step_2", "step_3", "step_4", "step_5"][k]).to_owned()
                })
                .collect(),
        };
        let factor_values: Vec<_> = values.iter().map(|m| Ok(*m)).collect();
        let tip = glam::Vec4::new(0.0, UPPER_LENGTH, 0.0, 1.0);
        let stages = vertex_stages(&chain, &factor_values, tip, "");
        let by_matrices = end_effector(self.angles, self.slide_axes);
        let mut facts = vec![Fact {
            label: t("fact_tip_matrices").to_owned(),
            value: vec3(by_matrices, 3),
        }];
        if !self.slide_axes {
            facts.push(Fact {
                label: t("fact_tip_formula").to_owned(),
                value: vec3(end_effector_by_formula(self.angles), 3),
            });
        }
        let mut notices = vec![Notice::info(t("notice_erratum"))];
        if self.slide_axes {
            notices.push(Notice::warning(t("notice_slide_axes")));
        }
        match self.last_reach {
            Reach::Exact => {}
            Reach::TooFar => notices.push(Notice::warning(t("notice_too_far"))),
            Reach::TooClose => notices.push(Notice::warning(t("notice_too_close"))),
            Reach::BeyondJointLimits => notices.push(Notice::warning(t("notice_joint_limits"))),
            Reach::SlideAxes => notices.push(Notice::warning(t("notice_slide_drag"))),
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
        let mut scene = Scene {
            lights: vec![crate::scene::Light::directional(
                Vec3::new(0.5, 1.0, 0.7),
                Vec3::splat(0.9),
            )],
            ambient: Vec3::splat(0.3),
            ..Scene::default()
        };
        scene.floor(10.0, FLOOR_COLOR, LAYER_WORLD);
        // The parts, drawn with the matrices of the tree. Parts the traversal has not drawn yet
        // are faint.
        let drawn: Vec<String> = traversal(&self.tree())
            .into_iter()
            .take(self.trav)
            .filter_map(|s| match s.op {
                StackOp::Draw { node } => Some(node),
                _ => None,
            })
            .collect();
        let worlds = part_matrices(self.angles, self.slide_axes);
        for (i, world_from_part) in worlds.iter().enumerate() {
            let (mesh, part_from_shape) = self.part_shape(i);
            let mut color = PART_COLORS[i];
            if self.selected == Some(i) {
                color = Rgba::rgb(
                    (color.r * 1.25).min(1.0),
                    (color.g * 1.25).min(1.0),
                    (color.b * 1.25).min(1.0),
                );
            }
            let mut material = Material::lit(color);
            if self.selected == Some(i) {
                material.ambient = color.linear_rgb() * 0.9;
            }
            if !drawn.iter().any(|d| d == PARTS[i]) {
                material = material.with_opacity(0.2);
            }
            scene.mesh(
                mesh,
                *world_from_part * part_from_shape,
                material,
                LAYER_WORLD,
            );
            if self.axes || self.selected == Some(i) {
                let origin = world_from_part.transform_point3(Vec3::ZERO);
                for (axis, color) in [
                    (Vec3::X, Rgba::AXIS_X),
                    (Vec3::Y, Rgba::AXIS_Y),
                    (Vec3::Z, Rgba::AXIS_Z),
                ] {
                    let tip = world_from_part.transform_point3(axis * 1.5);
                    scene.arrow(origin, tip, color, 2.0, 0.25, LAYER_WORLD);
                }
            }
        }
        // The chain in progress: the upper arm under the factors applied so far.
        if self.step < FACTOR_IDS.len() {
            let values: Vec<_> = factors(self.angles, self.slide_axes)
                .iter()
                .map(|m| Ok(*m))
                .collect();
            if let Ok(so_far) = partial_product(&values, self.step) {
                let (mesh, part_from_shape) = self.part_shape(2);
                scene.mesh(
                    mesh,
                    so_far * part_from_shape,
                    Material::lit(GHOST_COLOR).with_opacity(0.55),
                    LAYER_WORLD,
                );
                let tip = so_far.transform_point3(Vec3::new(0.0, UPPER_LENGTH, 0.0));
                scene.point(tip, GHOST_COLOR, 12.0, LAYER_WORLD).on_top = true;
            }
        }
        // Joints, the end effector, and the handles to drag them.
        let elbow_at = worlds[1].transform_point3(Vec3::new(0.0, LOWER_LENGTH, 0.0));
        let tip = end_effector(self.angles, self.slide_axes);
        scene.point(elbow_at, Rgba::WHITE, 12.0, LAYER_WORLD).on_top = true;
        scene.point(tip, TIP_COLOR, 16.0, LAYER_WORLD).on_top = true;
        scene.handle(HANDLE_ELBOW, elbow_at, None, LAYER_WORLD);
        scene.handle(HANDLE_TIP, tip, None, LAYER_WORLD);
        scene.label(
            tip + Vec3::new(0.3, 0.3, 0.0),
            format!("{} = {}", t("tip_name"), vec3(tip, 2)),
            TIP_COLOR,
            LAYER_TEXT,
        );
        scene.label(
            Vec3::new(BASE_RADIUS + 0.2, BASE_HEIGHT * 0.5, 0.0),
            "θ",
            PART_COLORS[0],
            LAYER_TEXT,
        );
        scene.label(
            worlds[1].transform_point3(Vec3::new(0.4, 0.2, 0.0)),
            "φ",
            PART_COLORS[1],
            LAYER_TEXT,
        );
        scene.label(
            worlds[2].transform_point3(Vec3::new(0.4, 0.2, 0.0)),
            "ψ",
            PART_COLORS[2],
            LAYER_TEXT,
        );
        scene
    }

    fn views(&self, lang: Language) -> Vec<View> {
        let t = |key| self.text(lang, key).to_owned();
        vec![
            View {
                id: "world",
                title: t("view_world"),
                camera: Camera::Orbit(self.camera),
                layers: LAYER_WORLD | LAYER_TEXT,
                background: BACKGROUND,
            },
            View {
                id: "front",
                title: t("view_front"),
                camera: Camera::ortho_looking_at(
                    Vec3::new(0.0, 6.0, 40.0),
                    Vec3::new(0.0, 6.0, 0.0),
                    Vec3::Y,
                    8.0,
                    80.0,
                ),
                layers: LAYER_WORLD,
                background: BACKGROUND,
            },
        ]
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = |key| catalog().get(lang, key);
        let mut moved = false;
        moved |= THETA.slider(ui, t("param_theta"), &mut self.angles.theta_deg);
        moved |= PHI.slider(ui, t("param_phi"), &mut self.angles.phi_deg);
        moved |= PSI.slider(ui, t("param_psi"), &mut self.angles.psi_deg);
        if moved {
            self.last_reach = Reach::Exact;
        }
        ui.horizontal_wrapped(|ui| {
            ui.label(t("param_shape"));
            ui.selectable_value(&mut self.shape, Shape::Box, t("shape_box"));
            ui.selectable_value(&mut self.shape, Shape::Cylinder, t("shape_cylinder"));
        });
        ui.checkbox(&mut self.axes, t("param_axes"));
        ui.checkbox(&mut self.slide_axes, t("param_slide"));
        ui.horizontal_wrapped(|ui| {
            ui.label(t("param_elbow"));
            for (elbow, key) in [(Elbow::Up, "elbow_up"), (Elbow::Down, "elbow_down")] {
                if ui.selectable_label(self.elbow == elbow, t(key)).clicked() {
                    self.switch_elbow(elbow);
                }
            }
        });
        CAMERA.ui(ui, lang, &mut self.camera);

        ui.add_space(6.0);
        ui.label(egui::RichText::new(t("tree_title")).strong());
        let labels = [t("node_base"), t("node_lower"), t("node_upper")];
        let nodes = [
            crate::ui::tree::TreeNode {
                label: labels[0],
                parent: None,
            },
            crate::ui::tree::TreeNode {
                label: labels[1],
                parent: Some(0),
            },
            crate::ui::tree::TreeNode {
                label: labels[2],
                parent: Some(1),
            },
        ];
        if let Some(i) = crate::ui::tree::tree_view(ui, "robot_tree", &nodes, self.selected) {
            self.selected = if self.selected == Some(i) {
                None
            } else {
                Some(i)
            };
        }
        if let Some(i) = self.selected {
            let worlds = part_matrices(self.angles, self.slide_axes);
            let names = [
                "M_base = R_b",
                "M_lower = R_b·T_lu·R_lu",
                "M_upper = R_b·T_lu·R_lu·T_uu·R_uu",
            ];
            let entry = MatrixEntry::new(PARTS[i], labels[i], names[i], Ok(worlds[i]));
            crate::ui::matrix_view::matrix_card(ui, lang, &entry, None);
        }

        ui.add_space(6.0);
        ui.label(egui::RichText::new(t("stack_title")).strong());
        {
            let states = traversal(&self.tree());
            let shown = self.trav.min(states.len());
            ui.horizontal(|ui| {
                if ui
                    .add_enabled(shown > 0, egui::Button::new(t("trav_back")))
                    .clicked()
                {
                    self.trav = shown - 1;
                }
                if ui
                    .add_enabled(shown < states.len(), egui::Button::new(t("trav_forward")))
                    .clicked()
                {
                    self.trav = shown + 1;
                }
                if ui.button(t("trav_all")).clicked() {
                    self.trav = states.len();
                }
                ui.label(egui::RichText::new(format!("{shown} / {}", states.len())).weak());
            });
            for (k, state) in states.iter().enumerate().take(shown.max(1)) {
                let text = match &state.op {
                    StackOp::Push => "glPushMatrix()".to_owned(),
                    StackOp::Pop => "glPopMatrix()".to_owned(),
                    StackOp::Multiply { local_name, .. } => {
                        format!("glMultMatrix({local_name})   M = {}", state.current_name)
                    }
                    StackOp::Draw { node } => {
                        catalog().fill(lang, "trav_draw", &[("part", node.clone())])
                    }
                };
                let mut rich = egui::RichText::new(text).monospace();
                if k + 1 == shown {
                    rich = rich
                        .background_color(crate::ui::palette::APPLIED)
                        .color(egui::Color32::WHITE);
                } else if shown == 0 {
                    rich = rich.weak();
                }
                ui.label(rich);
            }
            if let Some(state) = shown.checked_sub(1).and_then(|k| states.get(k)) {
                let saved: Vec<&str> = state.saved.iter().map(|(n, _)| n.as_str()).collect();
                ui.label(catalog().fill(
                    lang,
                    "stack_now",
                    &[
                        (
                            "saved",
                            if saved.is_empty() {
                                "—".to_owned()
                            } else {
                                saved.join("  |  ")
                            },
                        ),
                        ("current", state.current_name.clone()),
                    ],
                ));
                crate::ui::matrix_view::number_grid(ui, "stack_current", &state.current, None);
            }
        }
        self.settle();
    }

    fn drag_handle(&mut self, handle: u32, point_in_world: Vec3) {
        match handle {
            HANDLE_TIP if self.slide_axes => self.last_reach = Reach::SlideAxes,
            HANDLE_TIP => {
                let (angles, reach) = inverse_kinematics(point_in_world, self.angles, self.elbow);
                self.angles = angles;
                self.settle();
                let missed = (end_effector(self.angles, false) - point_in_world).length();
                self.last_reach = if reach == Reach::Exact && missed > TIP_TOLERANCE {
                    Reach::BeyondJointLimits
                } else {
                    reach
                };
            }
            HANDLE_ELBOW => {
                // The elbow moves on a sphere around the shoulder: set θ and φ, keep ψ.
                let shoulder = Vec3::new(0.0, BASE_HEIGHT, 0.0);
                let d = point_in_world - shoulder;
                let horizontal = Vec3::new(d.x, 0.0, d.z).length();
                if horizontal > 1e-3 {
                    self.angles.theta_deg = (-d.z).atan2(d.x).to_degrees();
                }
                self.angles.phi_deg = -(horizontal.atan2(d.y)).to_degrees();
                self.last_reach = Reach::Exact;
            }
            _ => {}
        }
        self.settle();
    }

    fn set_orbit(&mut self, view: &str, camera: OrbitCamera) {
        if view == "world" {
            self.camera = camera;
            self.settle();
        }
    }

    fn set_step(&mut self, chain: &str, step: usize) {
        if chain == CHAIN {
            self.step = step.min(FACTOR_IDS.len());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::Severity;

    #[test]
    fn state_round_trips_through_the_link() {
        let link = "theta=-20&phi=45&psi=-90&shape=cyl&axes=0&sel=lower&step=3&trav=4&slide=0&elbow=down&yaw=10&pitch=20&dist=30";
        let mut robot = Robot::default();
        assert!(robot.load_state(link).is_empty());
        assert_eq!(robot.state_query(), link);
    }

    #[test]
    fn the_tree_and_the_formulas_give_the_same_matrices() {
        let robot = Robot::default();
        let tree = robot.tree();
        let [base, lower, upper] = part_matrices(robot.angles, false);
        for (name, m) in [("base", base), ("lower", lower), ("upper", upper)] {
            assert!(
                tree.world_of(name).is_some_and(|w| w.abs_diff_eq(m, 1e-5)),
                "{name}"
            );
        }
        let report = robot.report(Language::Pt);
        let factors = report.chain_factors(&report.chains[0]);
        assert!(partial_product(&factors, 5).is_ok_and(|p| p.abs_diff_eq(upper, 1e-5)));
        // The tracked tip after all factors is the end effector.
        let tip = report
            .vertex
            .last()
            .and_then(|s| s.divided)
            .expect("defined");
        assert!((tip - end_effector(robot.angles, false)).length() < 1e-4);
    }

    #[test]
    fn dragging_the_tip_solves_the_angles_and_reports_unreachable_targets() {
        let mut robot = Robot::default();
        let target = Vec3::new(4.0, 6.0, -3.0);
        robot.drag_handle(HANDLE_TIP, target);
        assert!((end_effector(robot.angles, false) - target).length() < 0.05);
        robot.drag_handle(HANDLE_TIP, Vec3::new(30.0, 2.0, 0.0));
        assert!(robot
            .report(Language::En)
            .notices
            .iter()
            .any(|n| n.severity == Severity::Warning));
    }

    #[test]
    fn a_target_beyond_the_joint_limits_or_with_the_slides_axes_is_reported() {
        let warned = |robot: &Robot, key: &str| {
            let text = catalog().get(Language::En, key);
            robot
                .report(Language::En)
                .notices
                .iter()
                .any(|n| n.text == text)
        };
        // Next to the shoulder the elbow would fold to ψ ≈ −179°; ψ stops at −170°.
        let mut robot = Robot::default();
        let shoulder = Vec3::new(0.0, BASE_HEIGHT, 0.0);
        robot.drag_handle(HANDLE_TIP, shoulder + Vec3::new(0.1, 0.0, 0.0));
        assert_eq!(robot.last_reach, Reach::BeyondJointLimits);
        assert!(robot.angles.psi_deg >= -170.0);
        assert!(warned(&robot, "notice_joint_limits"));
        // A reachable one clears it.
        robot.drag_handle(HANDLE_TIP, Vec3::new(4.0, 6.0, -3.0));
        assert_eq!(robot.last_reach, Reach::Exact);
        assert!(!warned(&robot, "notice_joint_limits"));
        // The slide's axes: nothing is solved, and the lesson says why.
        robot.slide_axes = true;
        let before = robot.angles;
        robot.drag_handle(HANDLE_TIP, Vec3::new(2.0, 3.0, 1.0));
        assert_eq!(robot.angles, before);
        assert!(warned(&robot, "notice_slide_drag"));
        // Back to the correct axes, the advice to do so goes away.
        robot.slide_axes = false;
        robot.settle();
        assert!(!warned(&robot, "notice_slide_drag"));
    }

    #[test]
    fn switching_the_elbow_keeps_the_tip_and_mirrors_the_arm() {
        let mut robot = Robot::default();
        robot.drag_handle(HANDLE_TIP, Vec3::new(5.0, 5.0, 2.0));
        let tip = end_effector(robot.angles, false);
        let up = robot.angles;
        assert!(up.psi_deg < 0.0);
        robot.switch_elbow(Elbow::Down);
        assert!(robot.state_query().contains("elbow=down"));
        assert!(robot.angles.psi_deg > 0.0, "{:?}", robot.angles);
        assert!((robot.angles.psi_deg + up.psi_deg).abs() < 0.05);
        assert!((end_effector(robot.angles, false) - tip).length() < 0.05);
        // Dragging now solves on the chosen side.
        robot.drag_handle(HANDLE_TIP, Vec3::new(4.0, 6.0, -3.0));
        assert!(robot.angles.psi_deg > 0.0);
        assert!((end_effector(robot.angles, false) - Vec3::new(4.0, 6.0, -3.0)).length() < 0.05);
    }

    #[test]
    fn shapes_change_without_changing_the_tree() {
        let mut robot = Robot::default();
        let before: Vec<Mat4> = robot.tree().flatten().iter().map(|(_, _, m)| *m).collect();
        robot.shape = Shape::Cylinder;
        let after: Vec<Mat4> = robot.tree().flatten().iter().map(|(_, _, m)| *m).collect();
        assert_eq!(before, after);
        assert!(matches!(robot.part_shape(1).0, MeshKind::Cylinder { .. }));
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
