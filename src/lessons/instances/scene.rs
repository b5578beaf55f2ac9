//! What the two views draw: the floor, and either the table's instances (each symbol's unit
//! shape placed by its row's M, the selected one with its own frame) or the car (its parts,
//! the handle to drag it, the distance rolled).

use glam::{Mat4, Vec3};

use super::math::{normal_probe, rotation, Instance, Symbol};
use super::state::{row_handle, Part, HANDLE_CHASSIS};
use super::Instances;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Lesson, Picture};
use crate::numfmt::num;
use crate::scene::palette::{BACKGROUND, FLOOR, TEXT, VOLUME};
use crate::scene::{Camera, Layers, Material, MeshKind, Rgba, Scene, View, LAYER_WORLD};

/// The text labels, world view only.
const LAYER_TEXT: Layers = 2;

/// The rows' colours, in turn; the selected row is drawn in `VOLUME`.
const ROW_COLORS: [Rgba; 4] = [
    Rgba::rgb(0.8, 0.6, 0.35),
    Rgba::rgb(0.45, 0.65, 0.9),
    Rgba::rgb(0.85, 0.4, 0.4),
    Rgba::rgb(0.5, 0.8, 0.5),
];
/// The probe's patch of surface, and its normal turned the wrong and the right way.
const PROBE_COLOR: Rgba = Rgba::rgb(0.95, 0.95, 0.95);
const WRONG_NORMAL: Rgba = Rgba::rgb(0.95, 0.35, 0.3);
const RIGHT_NORMAL: Rgba = Rgba::rgb(0.35, 0.85, 0.4);
/// The distance rolled, r·θ, measured along the road.
const ROLLED_COLOR: Rgba = Rgba::rgb(1.0, 0.85, 0.3);

/// A symbol's mesh and the matrix that fits it to the unit cube centred on the origin.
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

impl Picture for Instances {
    fn scene(&self, lang: Language) -> Scene {
        let t = self.text(lang);
        let mut scene = Scene::lit_from(Vec3::new(0.4, 1.0, 0.6));
        scene.floor(10.0, FLOOR, LAYER_WORLD);
        match self.part {
            Part::Table => {
                for (i, row) in self.rows.iter().enumerate() {
                    add_row(&mut scene, i, row, i == self.selected);
                }
                if let Some(row) = self.rows.get(self.selected).filter(|_| self.normals) {
                    add_normal_probe(&mut scene, t, row);
                }
            }
            Part::Car => {
                self.add_car(&mut scene, t);
                self.add_distance_rolled(&mut scene);
            }
        }
        scene
    }

    /// The world view to turn, and a side view (looking down −z) on the table or the car.
    fn views(&self, lang: Language) -> Vec<View> {
        let t = self.text(lang);
        let side_target = match self.part {
            Part::Table => Vec3::new(0.0, 1.0, 0.0),
            Part::Car => Vec3::new(self.car_x(), 1.0, 0.0),
        };
        vec![
            View::world(t.get("view_world"), self.camera, LAYER_WORLD | LAYER_TEXT),
            View {
                id: "side",
                title: t.get("view_side").to_owned(),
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
}

impl Instances {
    /// The car's parts, and the handle on the chassis to drag it.
    fn add_car(&self, scene: &mut Scene, t: Text) {
        for part in self.car_parts() {
            scene.mesh(
                part.mesh,
                part.world_from_shape,
                Material::lit(part.color),
                LAYER_WORLD,
            );
        }
        let handle_at = self.chassis_handle_at();
        scene.handle(HANDLE_CHASSIS, handle_at, Some(Vec3::Y), LAYER_WORLD);
        scene
            .point(handle_at, Rgba::WHITE, 11.0, LAYER_WORLD)
            .on_top = true;
        scene.label(
            handle_at + Vec3::new(0.0, 0.3, 0.0),
            t.get("label_drag_car"),
            TEXT,
            LAYER_TEXT,
        );
    }

    /// The distance rolled, as a measured arrow along the road.
    fn add_distance_rolled(&self, scene: &mut Scene) {
        let y = 0.02;
        let from = Vec3::new(self.start_x, y, 1.6);
        let to = Vec3::new(self.car_x(), y, 1.6);
        scene.arrow(from, to, ROLLED_COLOR, 2.0, 0.2, LAYER_WORLD);
        scene.label(
            (from + to) * 0.5 + Vec3::new(0.0, 0.1, 0.3),
            format!("r·θ = {}", num(self.distance(), 2)),
            ROLLED_COLOR,
            LAYER_TEXT,
        );
    }
}

/// Row `index`: its symbol placed by M, its handle and number, and (selected) its frame.
fn add_row(scene: &mut Scene, index: usize, row: &Instance, selected: bool) {
    let (mesh, unit) = mesh_of(row.symbol);
    let color = if selected {
        VOLUME
    } else {
        ROW_COLORS[index % ROW_COLORS.len()]
    };
    let mut material = Material::lit(color);
    if selected {
        material.ambient = color.linear_rgb() * 0.7;
    }
    let m = row.matrix();
    scene.mesh(mesh, m * unit, material, LAYER_WORLD);
    scene.handle(row_handle(index), row.translation, None, LAYER_WORLD);
    scene.label(
        row.translation + Vec3::new(0.0, 0.25, 0.0),
        format!("#{}", index + 1),
        TEXT,
        LAYER_TEXT,
    );
    if selected {
        add_instance_frame(scene, m, row);
    }
}

/// The probe's patch of surface after M, and its normal turned by M (red: it leans on the
/// surface when the scale is not uniform) and by (M⁻¹)^T (green: perpendicular).
fn add_normal_probe(scene: &mut Scene, t: Text, row: &Instance) {
    let Some(probe) = normal_probe(row.matrix()) else {
        return;
    };
    let [a, b] = probe.tangents.map(|v| v * 0.5);
    let corners = [
        probe.at - a - b,
        probe.at + a - b,
        probe.at + a + b,
        probe.at - a + b,
    ];
    for (i, from) in corners.iter().enumerate() {
        scene.line(*from, corners[(i + 1) % 4], PROBE_COLOR, 2.0, LAYER_WORLD);
    }
    for (direction, color, key) in [
        (probe.by_m, WRONG_NORMAL, "label_normal_by_m"),
        (
            probe.by_normal_matrix,
            RIGHT_NORMAL,
            "label_normal_by_normal_matrix",
        ),
    ] {
        let tip = probe.at + direction * 1.1;
        scene.arrow(probe.at, tip, color, 3.0, 0.16, LAYER_WORLD);
        scene.label(tip, t.get(key), color, LAYER_TEXT);
    }
}

/// The instance's own frame: its rotation applied to the axes, at M's origin.
fn add_instance_frame(scene: &mut Scene, m: Mat4, row: &Instance) {
    let origin = m.transform_point3(Vec3::ZERO);
    for (axis, color, name) in [
        (Vec3::X, Rgba::AXIS_X, "x"),
        (Vec3::Y, Rgba::AXIS_Y, "y"),
        (Vec3::Z, Rgba::AXIS_Z, "z"),
    ] {
        let tip = origin + rotation(row.rotation_deg).transform_vector3(axis) * 1.2;
        scene.arrow(origin, tip, color, 2.0, 0.18, LAYER_WORLD);
        // Named as well as coloured (colour is never the only cue).
        scene.label(tip, name, color, LAYER_TEXT);
    }
}
