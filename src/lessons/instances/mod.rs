//! Lesson 5 — instances and the symbol–instance table, and the car (docs/lessons.md §5),
//! id `instances`.
//!
//! Link keys: `part` (`table` or `car`); the table's rows `i1`…`i8`, each
//! `symbol,s_x,s_y,s_z,θ_x,θ_y,θ_z,d_x,d_y,d_z` (symbols `cube`, `cylinder`, `sphere`,
//! `cone`; angles in degrees); `sel` (the selected row); the car's `angle` (wheel angle,
//! degrees), `speed` (degrees per second), `play` (1/0), `r` (wheel radius), `model`
//! (`tree` or `flat`), `x0` (where the car starts), `dx` (how far the chassis alone was
//! dragged in the flat list); `yaw`, `pitch`, `dist`.

pub mod math;

use glam::{Mat4, Vec3};

use self::math::{
    decompose, rolled_distance, rotation, scale, translation, Instance, Symbol, SYMBOLS,
};
use crate::i18n::{Catalog, Language};
use crate::lesson::params::{OrbitParams, Scalar, Vector3, XYZ};
use crate::lesson::Lesson;
use crate::numfmt::{num, vec3};
use crate::report::{Fact, MatrixEntry, Notice, Report};
use crate::scene::hierarchy::Node;
use crate::scene::{
    Camera, Layers, Material, MeshKind, OrbitCamera, Rgba, Scene, View, LAYER_WORLD,
};
use crate::url_state::{format_number, Expected, StateReader, StateWriter, Warning};

const MAX_ROWS: usize = 8;
const SCALE: Vector3 = Vector3 {
    key: "s",
    names: XYZ,
    min: 0.05,
    max: 10.0,
    default: Vec3::ONE,
    step: 0.01,
    unit: "",
};
const ROTATION: Vector3 = Vector3 {
    key: "r",
    names: XYZ,
    min: -180.0,
    max: 180.0,
    default: Vec3::ZERO,
    step: 0.5,
    unit: "°",
};
const TRANSLATION: Vector3 = Vector3 {
    key: "t",
    names: XYZ,
    min: -10.0,
    max: 10.0,
    default: Vec3::ZERO,
    step: 0.01,
    unit: "",
};
const ANGLE: Scalar = Scalar {
    key: "angle",
    min: -36000.0,
    max: 36000.0,
    default: 0.0,
    step: 0.1,
    unit: "°",
};
const SPEED: Scalar = Scalar {
    key: "speed",
    min: -720.0,
    max: 720.0,
    default: 90.0,
    step: 1.0,
    unit: "°/s",
};
const RADIUS: Scalar = Scalar {
    key: "r",
    min: 0.2,
    max: 1.0,
    default: 0.45,
    step: 0.01,
    unit: "",
};
const START: Scalar = Scalar {
    key: "x0",
    min: -8.0,
    max: 8.0,
    default: -3.0,
    step: 0.01,
    unit: "",
};
const OFFSET: Scalar = Scalar {
    key: "dx",
    min: -8.0,
    max: 8.0,
    default: 0.0,
    step: 0.01,
    unit: "",
};

const CHASSIS_SIZE: Vec3 = Vec3::new(3.0, 0.7, 1.6);
const WHEEL_WIDTH: f32 = 0.3;
const WHEEL_OFFSETS: [(f32, f32); 4] = [(1.05, 0.95), (1.05, -0.95), (-1.05, 0.95), (-1.05, -0.95)];
/// How far the car may roll before it wraps round (the floor is 20 units wide).
const ROAD_HALF: f32 = 9.0;
const HANDLE_CHASSIS: u32 = 1;
const HANDLE_ROW: u32 = 100;
const LAYER_TEXT: Layers = 2;

const BACKGROUND: Rgba = Rgba::rgb(0.12, 0.14, 0.17);
const FLOOR_COLOR: Rgba = Rgba::rgb(0.35, 0.37, 0.4);
const ROW_COLORS: [Rgba; 4] = [
    Rgba::rgb(0.8, 0.6, 0.35),
    Rgba::rgb(0.45, 0.65, 0.9),
    Rgba::rgb(0.85, 0.4, 0.4),
    Rgba::rgb(0.5, 0.8, 0.5),
];
const SELECTED_COLOR: Rgba = Rgba::rgb(1.0, 0.85, 0.3);
const CHASSIS_COLOR: Rgba = Rgba::rgb(0.85, 0.3, 0.25);
const WHEEL_COLOR: Rgba = Rgba::rgb(0.2, 0.2, 0.22);
const SPOKE_COLOR: Rgba = Rgba::rgb(0.85, 0.85, 0.85);

/// Which half of the lesson is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    Table,
    Car,
}

/// How the car is described.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Model {
    /// A tree: the car node carries the chassis and the wheels.
    Tree,
    /// A flat list of draw calls, each with its own world matrix.
    Flat,
}

const PARTS: [(&str, Part); 2] = [("table", Part::Table), ("car", Part::Car)];
const MODELS: [(&str, Model); 2] = [("tree", Model::Tree), ("flat", Model::Flat)];

/// The main view's camera and its link keys `yaw`, `pitch`, `dist`.
const CAMERA: OrbitParams = OrbitParams {
    target: Vec3::new(0.0, 1.0, 0.0),
    yaw_deg: 30.0,
    pitch_deg: 25.0,
    distance: 13.0,
    min_distance: 1.0,
};

fn catalog() -> &'static Catalog {
    crate::bundled_catalog!("instances.toml")
}

fn row(symbol: Symbol, s: [f32; 3], r: [f32; 3], t: [f32; 3]) -> Instance {
    Instance {
        symbol,
        scale: Vec3::from(s),
        rotation_deg: Vec3::from(r),
        translation: Vec3::from(t),
    }
}

/// A small table with a vase: a top, four legs, a sphere.
fn default_rows() -> Vec<Instance> {
    vec![
        row(
            Symbol::Cube,
            [3.0, 0.2, 2.0],
            [0.0, 0.0, 0.0],
            [0.0, 1.6, 0.0],
        ),
        row(
            Symbol::Cylinder,
            [0.2, 1.5, 0.2],
            [0.0, 0.0, 0.0],
            [1.3, 0.75, 0.8],
        ),
        row(
            Symbol::Cylinder,
            [0.2, 1.5, 0.2],
            [0.0, 0.0, 0.0],
            [-1.3, 0.75, 0.8],
        ),
        row(
            Symbol::Cylinder,
            [0.2, 1.5, 0.2],
            [0.0, 0.0, 0.0],
            [1.3, 0.75, -0.8],
        ),
        row(
            Symbol::Cylinder,
            [0.2, 1.5, 0.2],
            [0.0, 0.0, 0.0],
            [-1.3, 0.75, -0.8],
        ),
        row(
            Symbol::Cone,
            [0.35, 0.8, 0.35],
            [0.0, 0.0, 0.0],
            [0.6, 1.7, 0.2],
        ),
        row(
            Symbol::Sphere,
            [0.3, 0.3, 0.3],
            [0.0, 0.0, 0.0],
            [-0.7, 2.0, -0.2],
        ),
    ]
}

fn mesh_of(symbol: Symbol) -> (MeshKind, Mat4) {
    match symbol {
        Symbol::Cube => (MeshKind::Cube, Mat4::IDENTITY),
        Symbol::Cylinder => (MeshKind::Cylinder { segments: 32 }, Mat4::IDENTITY),
        // The unit sphere has radius 1: half of it fits the unit cube like the others.
        Symbol::Sphere => (
            MeshKind::Sphere {
                level: 3,
                smooth: true,
            },
            Mat4::from_scale(Vec3::splat(0.5)),
        ),
        Symbol::Cone => (
            MeshKind::Cone,
            Mat4::from_translation(Vec3::new(0.0, -0.5, 0.0))
                * Mat4::from_scale(Vec3::new(0.5, 1.0, 0.5)),
        ),
    }
}

/// The lesson and its state.
pub struct Instances {
    part: Part,
    rows: Vec<Instance>,
    selected: usize,
    wheel_angle_deg: f32,
    speed_deg_s: f32,
    playing: bool,
    wheel_radius: f32,
    model: Model,
    start_x: f32,
    chassis_offset: f32,
    camera: OrbitCamera,
}

impl Default for Instances {
    fn default() -> Self {
        Self {
            part: Part::Table,
            rows: default_rows(),
            selected: 0,
            wheel_angle_deg: ANGLE.default,
            speed_deg_s: SPEED.default,
            playing: false,
            wheel_radius: RADIUS.default,
            model: Model::Tree,
            start_x: START.default,
            chassis_offset: OFFSET.default,
            camera: CAMERA.default_camera(),
        }
    }
}

/// The car's parts and where each is drawn.
pub struct CarPart {
    pub name: &'static str,
    pub mesh: MeshKind,
    pub world_from_shape: Mat4,
    pub color: Rgba,
}

impl Instances {
    fn settle(&mut self) {
        self.rows.truncate(MAX_ROWS);
        for row in &mut self.rows {
            row.scale = SCALE.settle(row.scale);
            row.rotation_deg = ROTATION.settle(row.rotation_deg);
            row.translation = TRANSLATION.settle(row.translation);
        }
        self.selected = self.selected.min(self.rows.len().saturating_sub(1));
        // Within the limits but not rounded to the slider's step: a slow car turns its
        // wheels by less than a step per frame (the link rounds when it is written).
        self.wheel_angle_deg = ANGLE.limit(self.wheel_angle_deg);
        self.speed_deg_s = SPEED.settle(self.speed_deg_s);
        self.wheel_radius = RADIUS.settle(self.wheel_radius);
        self.start_x = START.settle(self.start_x);
        self.chassis_offset = OFFSET.settle(self.chassis_offset);
        self.camera = CAMERA.settle(self.camera);
    }

    /// How far the car has rolled: r · angle.
    pub fn distance(&self) -> f32 {
        rolled_distance(self.wheel_radius, self.wheel_angle_deg)
    }

    /// Where the car (its root node) is along x.
    pub fn car_x(&self) -> f32 {
        self.start_x + self.distance()
    }

    /// The car as a tree: car → chassis, four wheels.
    pub fn car_tree(&self) -> Node {
        let r = self.wheel_radius;
        let spin = Mat4::from_rotation_z(-self.wheel_angle_deg.to_radians());
        let mut car = Node::new(
            "car",
            "T(x_car)",
            translation(Vec3::new(self.car_x(), 0.0, 0.0)),
        );
        car.draws = false;
        car = car.with_child(Node::new(
            "chassis",
            "T_c",
            translation(Vec3::new(0.0, r + 0.45, 0.0)),
        ));
        for (i, (x, z)) in WHEEL_OFFSETS.iter().enumerate() {
            let name = ["wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"][i];
            car = car.with_child(Node::new(
                name,
                format!("T_w{}·R(θ)", i + 1),
                translation(Vec3::new(*x, r, *z)) * spin,
            ));
        }
        car
    }

    /// The parts with their world matrices, from the tree or from the flat list.
    pub fn car_parts(&self) -> Vec<CarPart> {
        let r = self.wheel_radius;
        let chassis_shape = scale(CHASSIS_SIZE);
        // A wheel: the unit cylinder turned to roll along x, and a spoke to see it turn.
        let wheel_shape = Mat4::from_rotation_x(std::f32::consts::FRAC_PI_2)
            * scale(Vec3::new(2.0 * r, WHEEL_WIDTH, 2.0 * r));
        let spoke_shape = scale(Vec3::new(2.0 * r * 0.92, 0.08, WHEEL_WIDTH + 0.04));
        let tree = self.car_tree();
        let world = |name: &str| tree.world_of(name).unwrap_or(Mat4::IDENTITY);
        let mut chassis = world("chassis");
        if self.model == Model::Flat {
            // The flat list: the chassis has its own world matrix, and dragging it moves only it.
            chassis = translation(Vec3::new(self.chassis_offset, 0.0, 0.0)) * chassis;
        }
        let mut parts = vec![CarPart {
            name: "chassis",
            mesh: MeshKind::Cube,
            world_from_shape: chassis * chassis_shape,
            color: CHASSIS_COLOR,
        }];
        for name in ["wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"] {
            let w = world(name);
            parts.push(CarPart {
                name,
                mesh: MeshKind::Cylinder { segments: 32 },
                world_from_shape: w * wheel_shape,
                color: WHEEL_COLOR,
            });
            parts.push(CarPart {
                name,
                mesh: MeshKind::Cube,
                world_from_shape: w * spoke_shape,
                color: SPOKE_COLOR,
            });
        }
        parts
    }

    fn text(&self, lang: Language, key: &'static str) -> &'static str {
        catalog().get(lang, key)
    }
}

/// `i1=none`: the link of an emptied table (no `i…` key at all means the default table).
const NO_ROW: &str = "none";

fn read_row(r: &mut StateReader, index: usize) -> Option<Instance> {
    let key = format!("i{index}");
    let text = r.raw(&key)?;
    if text.trim().eq_ignore_ascii_case(NO_ROW) {
        return None;
    }
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let symbol = parts
        .first()
        .and_then(|name| SYMBOLS.iter().find(|(n, _)| n.eq_ignore_ascii_case(name)))
        .map(|(_, s)| *s);
    let numbers: Option<Vec<f32>> = parts
        .iter()
        .skip(1)
        .map(|p| p.parse::<f32>().ok().filter(|v| v.is_finite()))
        .collect();
    match (symbol, numbers) {
        (Some(symbol), Some(n)) if n.len() == 9 => {
            let v = |i: usize| Vec3::new(n[i], n[i + 1], n[i + 2]);
            let (s, rot, t) = (v(0), v(3), v(6));
            let inside =
                |v: Vec3, p: &Vector3| v.min_element() >= p.min && v.max_element() <= p.max;
            if inside(s, &SCALE) && inside(rot, &ROTATION) && inside(t, &TRANSLATION) {
                Some(Instance {
                    symbol,
                    scale: s,
                    rotation_deg: rot,
                    translation: t,
                })
            } else {
                r.reject(
                    &key,
                    text,
                    Expected::OneOf(vec!["scale 0.05…10, angles −180…180, translation −10…10"]),
                );
                None
            }
        }
        _ => {
            r.reject(
                &key,
                text,
                Expected::OneOf(vec!["<cube|cylinder|sphere|cone>,s,s,s,θ,θ,θ,d,d,d"]),
            );
            None
        }
    }
}

fn write_row(w: &mut StateWriter, index: usize, row: &Instance) {
    let numbers: Vec<String> = [row.scale, row.rotation_deg, row.translation]
        .iter()
        .flat_map(|v| [v.x, v.y, v.z])
        .map(format_number)
        .collect();
    w.choice(
        &format!("i{index}"),
        &format!("{},{}", row.symbol.name(), numbers.join(",")),
    );
}

impl Lesson for Instances {
    fn id(&self) -> &'static str {
        "instances"
    }

    fn catalog(&self) -> &'static Catalog {
        catalog()
    }

    fn load_state(&mut self, query: &str) -> Vec<Warning> {
        *self = Self::default();
        let mut r = StateReader::new(query);
        self.part = r.choice("part", &PARTS, Part::Table);
        // No row key: the default table; any row key: exactly the rows the link lists.
        if (1..=MAX_ROWS).any(|i| r.has(&format!("i{i}"))) {
            self.rows = (1..=MAX_ROWS).filter_map(|i| read_row(&mut r, i)).collect();
        }
        self.selected = (r.int("sel", 1..=MAX_ROWS as i32, 1) - 1) as usize;
        self.wheel_angle_deg = ANGLE.read(&mut r);
        self.speed_deg_s = SPEED.read(&mut r);
        self.playing = r.boolean("play", false);
        self.wheel_radius = RADIUS.read(&mut r);
        self.model = r.choice("model", &MODELS, Model::Tree);
        self.start_x = START.read(&mut r);
        self.chassis_offset = OFFSET.read(&mut r);
        self.camera = CAMERA.read(&mut r);
        self.settle();
        r.finish()
    }

    fn state_query(&self) -> String {
        let mut w = StateWriter::new();
        w.option("part", &PARTS, &self.part);
        for (i, row) in self.rows.iter().enumerate() {
            write_row(&mut w, i + 1, row);
        }
        if self.rows.is_empty() {
            w.choice("i1", NO_ROW);
        }
        w.int("sel", self.selected as i32 + 1);
        ANGLE.write(&mut w, self.wheel_angle_deg);
        SPEED.write(&mut w, self.speed_deg_s);
        w.boolean("play", self.playing);
        RADIUS.write(&mut w, self.wheel_radius);
        w.option("model", &MODELS, &self.model);
        START.write(&mut w, self.start_x);
        OFFSET.write(&mut w, self.chassis_offset);
        CAMERA.write(&mut w, &self.camera);
        w.finish()
    }

    fn report(&self, lang: Language) -> Report {
        let t = |key| self.text(lang, key);
        let mut report = Report::default();
        match self.part {
            Part::Table => {
                if let Some(row) = self.rows.get(self.selected) {
                    let n = self.selected + 1;
                    report.matrices = vec![
                        MatrixEntry::new(
                            "T",
                            t("matrix_t"),
                            "T(d_x, d_y, d_z)",
                            Ok(translation(row.translation)),
                        ),
                        MatrixEntry::new(
                            "R",
                            t("matrix_r"),
                            "R_z(θ_z)·R_y(θ_y)·R_x(θ_x)",
                            Ok(rotation(row.rotation_deg)),
                        ),
                        MatrixEntry::new(
                            "S",
                            t("matrix_s"),
                            "S(s_x, s_y, s_z)",
                            Ok(scale(row.scale)),
                        ),
                        MatrixEntry::new(
                            "M",
                            catalog().fill(lang, "matrix_m", &[("n", n.to_string())]),
                            "M = T·R·S",
                            Ok(row.matrix()),
                        ),
                    ];
                    let (s, r, d) = decompose(row.matrix());
                    report.facts = vec![
                        Fact {
                            label: t("fact_decomposed_s").to_owned(),
                            value: vec3(s, 3),
                        },
                        Fact {
                            label: t("fact_decomposed_r").to_owned(),
                            value: vec3(r, 2),
                        },
                        Fact {
                            label: t("fact_decomposed_t").to_owned(),
                            value: vec3(d, 3),
                        },
                    ];
                }
                // Every other row's instance matrix too, in table order.
                for (i, row) in self.rows.iter().enumerate() {
                    if i != self.selected {
                        let n = i + 1;
                        report.matrices.push(MatrixEntry::new(
                            format!("M{n}"),
                            catalog().fill(lang, "matrix_m", &[("n", n.to_string())]),
                            "M = T·R·S",
                            Ok(row.matrix()),
                        ));
                    }
                }
                if self.rows.is_empty() {
                    report.notices.push(Notice::info(t("notice_empty")));
                }
            }
            Part::Car => {
                let tree = self.car_tree();
                for (_, node, world) in tree.flatten() {
                    report.matrices.push(MatrixEntry::new(
                        node.name.clone(),
                        catalog().fill(
                            lang,
                            "matrix_node",
                            &[("node", t(node_key(&node.name)).to_owned())],
                        ),
                        node.local_name.clone(),
                        Ok(world),
                    ));
                }
                let angle_rad = self.wheel_angle_deg.to_radians();
                report.facts = vec![
                    Fact {
                        label: t("fact_angle").to_owned(),
                        value: format!(
                            "{}° = {} rad",
                            num(self.wheel_angle_deg, 1),
                            num(angle_rad, 3)
                        ),
                    },
                    Fact {
                        label: t("fact_distance").to_owned(),
                        value: format!(
                            "r·θ = {} × {} = {}",
                            num(self.wheel_radius, 2),
                            num(angle_rad, 3),
                            num(self.distance(), 3)
                        ),
                    },
                    Fact {
                        label: t("fact_car_x").to_owned(),
                        value: num(self.car_x(), 3),
                    },
                ];
                if self.model == Model::Flat {
                    report.notices.push(Notice::info(t("notice_flat")));
                    if self.chassis_offset.abs() > 0.01 {
                        report
                            .notices
                            .push(Notice::warning(t("notice_flat_broken")));
                    }
                }
            }
        }
        report
    }

    fn scene(&self, lang: Language) -> Scene {
        let t = |key| self.text(lang, key);
        let mut scene = Scene {
            lights: vec![crate::scene::Light::directional(
                Vec3::new(0.4, 1.0, 0.6),
                Vec3::splat(0.9),
            )],
            ambient: Vec3::splat(0.3),
            ..Scene::default()
        };
        scene.floor(10.0, FLOOR_COLOR, LAYER_WORLD);
        match self.part {
            Part::Table => {
                for (i, row) in self.rows.iter().enumerate() {
                    let (mesh, unit) = mesh_of(row.symbol);
                    let selected = i == self.selected;
                    let color = if selected {
                        SELECTED_COLOR
                    } else {
                        ROW_COLORS[i % ROW_COLORS.len()]
                    };
                    let mut material = Material::lit(color);
                    if selected {
                        material.ambient = color.linear_rgb() * 0.7;
                    }
                    let m = row.matrix();
                    scene.mesh(mesh, m * unit, material, LAYER_WORLD);
                    scene.handle(HANDLE_ROW + i as u32, row.translation, None, LAYER_WORLD);
                    scene.label(
                        row.translation + Vec3::new(0.0, 0.25, 0.0),
                        format!("#{}", i + 1),
                        TEXT_WHITE,
                        LAYER_TEXT,
                    );
                    if selected {
                        // The instance's own frame: M applied to the axes.
                        let origin = m.transform_point3(Vec3::ZERO);
                        for (axis, c) in [
                            (Vec3::X, Rgba::AXIS_X),
                            (Vec3::Y, Rgba::AXIS_Y),
                            (Vec3::Z, Rgba::AXIS_Z),
                        ] {
                            let tip =
                                origin + rotation(row.rotation_deg).transform_vector3(axis) * 1.2;
                            scene.arrow(origin, tip, c, 2.0, 0.18, LAYER_WORLD);
                        }
                    }
                }
            }
            Part::Car => {
                for part in self.car_parts() {
                    scene.mesh(
                        part.mesh,
                        part.world_from_shape,
                        Material::lit(part.color),
                        LAYER_WORLD,
                    );
                }
                let tree = self.car_tree();
                let chassis = tree.world_of("chassis").unwrap_or(Mat4::IDENTITY);
                let offset = if self.model == Model::Flat {
                    self.chassis_offset
                } else {
                    0.0
                };
                let handle_at = chassis.transform_point3(Vec3::ZERO) + Vec3::new(offset, 0.45, 0.0);
                scene.handle(HANDLE_CHASSIS, handle_at, Some(Vec3::Y), LAYER_WORLD);
                scene
                    .point(handle_at, Rgba::WHITE, 11.0, LAYER_WORLD)
                    .on_top = true;
                scene.label(
                    handle_at + Vec3::new(0.0, 0.3, 0.0),
                    t("label_drag_car"),
                    TEXT_WHITE,
                    LAYER_TEXT,
                );
                // The distance rolled, as a measured arrow along the road.
                let y = 0.02;
                let from = Vec3::new(self.start_x, y, 1.6);
                let to = Vec3::new(self.car_x(), y, 1.6);
                scene.arrow(from, to, SELECTED_COLOR, 2.0, 0.2, LAYER_WORLD);
                scene.label(
                    (from + to) * 0.5 + Vec3::new(0.0, 0.1, 0.3),
                    format!("r·θ = {}", num(self.distance(), 2)),
                    SELECTED_COLOR,
                    LAYER_TEXT,
                );
            }
        }
        scene
    }

    fn views(&self, lang: Language) -> Vec<View> {
        let t = |key| self.text(lang, key).to_owned();
        let side_target = match self.part {
            Part::Table => Vec3::new(0.0, 1.0, 0.0),
            Part::Car => Vec3::new(self.car_x(), 1.0, 0.0),
        };
        vec![
            View {
                id: "world",
                title: t("view_world"),
                camera: Camera::Orbit(self.camera),
                layers: LAYER_WORLD | LAYER_TEXT,
                background: BACKGROUND,
            },
            View {
                id: "side",
                title: t("view_side"),
                camera: Camera::ortho_looking_at(
                    side_target + Vec3::new(0.0, 0.0, 30.0),
                    side_target,
                    Vec3::Y,
                    3.0,
                    60.0,
                ),
                layers: LAYER_WORLD,
                background: BACKGROUND,
            },
        ]
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = |key| catalog().get(lang, key);
        ui.horizontal(|ui| {
            ui.selectable_value(&mut self.part, Part::Table, t("part_table"));
            ui.selectable_value(&mut self.part, Part::Car, t("part_car"));
        });
        match self.part {
            Part::Table => self.table_ui(ui, lang),
            Part::Car => self.car_ui(ui, lang),
        }
        CAMERA.ui(ui, lang, &mut self.camera);
        self.settle();
    }

    fn drag_handle(&mut self, handle: u32, point_in_world: Vec3) {
        match handle {
            HANDLE_CHASSIS => match self.model {
                // The tree: the car node moves, and everything on it.
                Model::Tree => self.start_x = point_in_world.x - self.distance(),
                // The flat list: only the chassis' own entry changes.
                Model::Flat => self.chassis_offset = point_in_world.x - self.car_x(),
            },
            h if (HANDLE_ROW..HANDLE_ROW + MAX_ROWS as u32).contains(&h) => {
                let i = (h - HANDLE_ROW) as usize;
                if let Some(row) = self.rows.get_mut(i) {
                    row.translation = point_in_world;
                    self.selected = i;
                }
            }
            _ => {}
        }
        self.settle();
    }

    fn pick_handle(&mut self, handle: u32) {
        if (HANDLE_ROW..HANDLE_ROW + MAX_ROWS as u32).contains(&handle) {
            self.selected = (handle - HANDLE_ROW) as usize;
        }
        self.settle();
    }

    fn set_orbit(&mut self, view: &str, camera: OrbitCamera) {
        if view == "world" {
            self.camera = camera;
            self.settle();
        }
    }

    fn tick(&mut self, dt: f32) -> bool {
        if self.part != Part::Car || !self.playing {
            return false;
        }
        let dt = dt.clamp(0.0, 0.1);
        self.wheel_angle_deg += self.speed_deg_s * dt;
        // Past the end of the road the car starts again from the other side.
        if self.car_x().abs() > ROAD_HALF {
            let circumference_deg = 360.0;
            let span = 2.0 * ROAD_HALF;
            let turns = span / rolled_distance(self.wheel_radius, circumference_deg);
            self.wheel_angle_deg -= self.car_x().signum() * turns * circumference_deg;
        }
        self.settle();
        true
    }
}

const TEXT_WHITE: Rgba = Rgba::rgb(0.92, 0.93, 0.95);

fn node_key(name: &str) -> &'static str {
    match name {
        "car" => "node_car",
        "chassis" => "node_chassis",
        "wheel_fl" => "node_wheel_fl",
        "wheel_fr" => "node_wheel_fr",
        "wheel_rl" => "node_wheel_rl",
        _ => "node_wheel_rr",
    }
}

impl Instances {
    fn table_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = |key| catalog().get(lang, key);
        ui.label(egui::RichText::new(t("table_title")).strong());
        ui.label(egui::RichText::new(t("rotation_order")).weak());
        let mut action: Option<(usize, i32)> = None;
        for i in 0..self.rows.len() {
            let selected = i == self.selected;
            let frame = egui::Frame::group(ui.style()).fill(if selected {
                egui::Color32::from_rgb(60, 55, 30)
            } else {
                egui::Color32::TRANSPARENT
            });
            frame.show(ui, |ui| {
                ui.horizontal(|ui| {
                    if ui
                        .selectable_label(selected, format!("#{}", i + 1))
                        .clicked()
                    {
                        self.selected = i;
                    }
                    let row = &mut self.rows[i];
                    egui::ComboBox::new(("symbol", i), t("symbol"))
                        .selected_text(t(symbol_key(row.symbol)))
                        .show_ui(ui, |ui| {
                            for (_, symbol) in SYMBOLS {
                                ui.selectable_value(&mut row.symbol, symbol, t(symbol_key(symbol)));
                            }
                        });
                    if ui.small_button("↑").on_hover_text(t("row_up")).clicked() {
                        action = Some((i, -1));
                    }
                    if ui.small_button("↓").on_hover_text(t("row_down")).clicked() {
                        action = Some((i, 1));
                    }
                    if ui
                        .small_button("×")
                        .on_hover_text(t("row_remove"))
                        .clicked()
                    {
                        action = Some((i, 0));
                    }
                });
                let row = &mut self.rows[i];
                let mut changed = SCALE.drag(ui, "S", &mut row.scale);
                changed |= ROTATION.drag(ui, "R", &mut row.rotation_deg);
                changed |= TRANSLATION.drag(ui, "T", &mut row.translation);
                if changed {
                    self.selected = i;
                }
            });
        }
        match action {
            Some((i, 0)) => {
                self.rows.remove(i);
            }
            Some((i, -1)) if i > 0 => {
                self.rows.swap(i, i - 1);
                self.selected = i - 1;
            }
            Some((i, 1)) if i + 1 < self.rows.len() => {
                self.rows.swap(i, i + 1);
                self.selected = i + 1;
            }
            _ => {}
        }
        ui.add_enabled_ui(self.rows.len() < MAX_ROWS, |ui| {
            if ui.button(t("row_add")).clicked() {
                self.rows.push(row(
                    Symbol::Cube,
                    [1.0, 1.0, 1.0],
                    [0.0, 0.0, 0.0],
                    [0.0, 0.5, 2.5],
                ));
                self.selected = self.rows.len() - 1;
            }
        });
    }

    fn car_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = |key| catalog().get(lang, key);
        ui.horizontal_wrapped(|ui| {
            ui.label(t("param_model"));
            ui.selectable_value(&mut self.model, Model::Tree, t("model_tree"));
            ui.selectable_value(&mut self.model, Model::Flat, t("model_flat"));
        });
        ui.horizontal(|ui| {
            let label = if self.playing { t("pause") } else { t("play") };
            if ui.button(label).clicked() {
                self.playing = !self.playing;
            }
            if ui.button(t("reset")).clicked() {
                self.wheel_angle_deg = 0.0;
                self.chassis_offset = 0.0;
                self.start_x = START.default;
            }
        });
        SPEED.slider(ui, t("param_speed"), &mut self.speed_deg_s);
        ANGLE.slider(ui, t("param_angle"), &mut self.wheel_angle_deg);
        RADIUS.slider(ui, t("param_radius"), &mut self.wheel_radius);
        ui.add_space(6.0);
        match self.model {
            Model::Flat => {
                ui.label(egui::RichText::new(t("flat_title")).strong());
                for part in ["chassis", "wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"] {
                    ui.label(
                        egui::RichText::new(catalog().fill(
                            lang,
                            "flat_call",
                            &[("part", t(node_key(part)).to_owned())],
                        ))
                        .monospace(),
                    );
                }
                ui.label(egui::RichText::new(t("flat_why")).weak());
            }
            Model::Tree => {
                ui.label(egui::RichText::new(t("tree_title")).strong());
                let labels = [
                    "node_car",
                    "node_chassis",
                    "node_wheel_fl",
                    "node_wheel_fr",
                    "node_wheel_rl",
                    "node_wheel_rr",
                ]
                .map(t);
                let nodes: Vec<crate::ui::tree::TreeNode> = labels
                    .iter()
                    .enumerate()
                    .map(|(i, label)| crate::ui::tree::TreeNode {
                        label,
                        parent: (i > 0).then_some(0),
                    })
                    .collect();
                let _ = crate::ui::tree::tree_view(ui, "car_tree", &nodes, None);
                ui.label(egui::RichText::new(t("tree_why")).weak());
            }
        }
    }
}

fn symbol_key(symbol: Symbol) -> &'static str {
    match symbol {
        Symbol::Cube => "symbol_cube",
        Symbol::Cylinder => "symbol_cylinder",
        Symbol::Sphere => "symbol_sphere",
        Symbol::Cone => "symbol_cone",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_round_trips_rows_and_car() {
        let link = "part=car&i1=cube,3,0.2,2,0,15,0,0,1.6,0&i2=cone,0.35,0.8,0.35,10,0,-20,0.6,1.7,0.2&sel=2&angle=720&speed=120&play=0&r=0.5&model=flat&x0=-2&dx=1.5&yaw=10&pitch=20&dist=15";
        let mut lesson = Instances::default();
        assert!(lesson.load_state(link).is_empty());
        assert_eq!(lesson.state_query(), link);
    }

    #[test]
    fn every_rows_instance_matrix_is_in_the_panel() {
        let mut lesson = Instances::default();
        assert!(lesson
            .load_state("i1=cube,3,0.2,2,0,15,0,0,1.6,0&i2=cone,0.35,0.8,0.35,10,0,-20,0.6,1.7,0.2&i3=sphere,1,1,1,0,0,0,-2,0.5,1&sel=2")
            .is_empty());
        let report = lesson.report(Language::En);
        let m = |id: &str| {
            report
                .matrices
                .iter()
                .find(|e| e.id == id)
                .and_then(|e| e.value.clone().ok())
        };
        // The selected row's as "M" (with its T, R, S), the others as M1, M3.
        assert_eq!(m("M"), Some(lesson.rows[1].matrix()));
        assert_eq!(m("M1"), Some(lesson.rows[0].matrix()));
        assert_eq!(m("M3"), Some(lesson.rows[2].matrix()));
        assert_eq!(m("M2"), None);
        assert_eq!(report.matrices.len(), 4 + 2);
    }

    #[test]
    fn an_emptied_table_round_trips_as_i1_none() {
        let mut lesson = Instances::default();
        lesson.rows.clear();
        lesson.settle();
        let link = lesson.state_query();
        assert!(link.contains("i1=none"), "{link}");
        let mut reopened = Instances::default();
        assert!(reopened.load_state(&link).is_empty());
        assert!(reopened.rows.is_empty());
        assert_eq!(reopened.state_query(), link);
    }

    #[test]
    fn bad_rows_are_reported_and_skipped() {
        let mut lesson = Instances::default();
        let warnings = lesson.load_state("i1=cube,1,1,1,0,0,0,0,0,0&i2=teapot,1,1,1,0,0,0,0,0,0&i3=cube,1,2&i4=cube,0,1,1,0,0,0,0,0,0");
        assert_eq!(warnings.len(), 3, "{warnings:?}");
        assert_eq!(lesson.rows.len(), 1);
    }

    #[test]
    fn the_car_rolls_without_slipping_and_the_tree_carries_the_wheels() {
        let mut car = Instances::default();
        car.load_state("part=car&angle=360&r=0.5&x0=0");
        assert!((car.car_x() - std::f32::consts::PI).abs() < 1e-4);
        let tree = car.car_tree();
        let chassis = tree.world_of("chassis").expect("chassis");
        let wheel = tree.world_of("wheel_fl").expect("wheel");
        // The wheel's hub keeps its place relative to the chassis whatever the angle.
        let offset = wheel.transform_point3(Vec3::ZERO) - chassis.transform_point3(Vec3::ZERO);
        car.wheel_angle_deg = 1234.0;
        let tree = car.car_tree();
        let offset_later = tree
            .world_of("wheel_fl")
            .expect("wheel")
            .transform_point3(Vec3::ZERO)
            - tree
                .world_of("chassis")
                .expect("chassis")
                .transform_point3(Vec3::ZERO);
        assert!((offset - offset_later).length() < 1e-4);
    }

    #[test]
    fn dragging_the_car_moves_everything_in_the_tree_and_only_the_chassis_in_the_flat_list() {
        for (model, wheels_follow) in [("tree", true), ("flat", false)] {
            let mut car = Instances::default();
            car.load_state(&format!("part=car&model={model}"));
            let wheel_before = car.car_parts()[1]
                .world_from_shape
                .transform_point3(Vec3::ZERO);
            let chassis_before = car.car_parts()[0]
                .world_from_shape
                .transform_point3(Vec3::ZERO);
            car.drag_handle(HANDLE_CHASSIS, Vec3::new(chassis_before.x + 2.0, 1.0, 0.0));
            let wheel_after = car.car_parts()[1]
                .world_from_shape
                .transform_point3(Vec3::ZERO);
            let chassis_after = car.car_parts()[0]
                .world_from_shape
                .transform_point3(Vec3::ZERO);
            assert!(
                (chassis_after.x - chassis_before.x - 2.0).abs() < 1e-3,
                "{model}"
            );
            assert_eq!(
                (wheel_after - wheel_before).length() > 1.0,
                wheels_follow,
                "{model}"
            );
        }
    }

    #[test]
    fn playing_advances_the_car_by_r_times_the_angle() {
        let mut car = Instances::default();
        car.load_state("part=car&play=1&speed=90&angle=0&x0=0&r=0.5");
        assert!(car.tick(1.0 / 60.0));
        let angle = car.wheel_angle_deg;
        assert!(angle > 0.0);
        assert!((car.car_x() - 0.5 * angle.to_radians()).abs() < 1e-4);
        car.load_state("part=table&play=1");
        assert!(!car.tick(0.1));
        // Slowly (1°/s, far below the slider's 0.1° step per frame) it still rolls, and
        // as much as it should.
        car.load_state("part=car&play=1&speed=1&angle=0&x0=0&r=0.5");
        for _ in 0..120 {
            assert!(car.tick(1.0 / 60.0));
            car.settle();
        }
        assert!(
            (car.wheel_angle_deg - 2.0).abs() < 1e-3,
            "{}",
            car.wheel_angle_deg
        );
        assert!(
            car.state_query().contains("angle=2&"),
            "{}",
            car.state_query()
        );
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
