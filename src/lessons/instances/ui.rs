//! The controls: which half is shown; the table's rows (symbol, S, R, T; select, move, remove,
//! add); the car's model, driving, speed, angle and radius with its tree or flat call list;
//! the camera.

use super::car::node_key;
use super::car::ROAD_HALF;
use super::math::rolled_distance;
use super::math::{Symbol, SYMBOLS};
use super::state::{
    row, Model, Part, ANGLE, CAMERA, MAX_ROWS, RADIUS, ROTATION, SCALE, SPEED, START, TRANSLATION,
};
use super::state::{row_of_handle, HANDLE_CHASSIS};
use super::Instances;
use crate::i18n::{Language, Text};
use crate::lesson::State;
use crate::lesson::{Controls, Lesson};
use crate::ui::tree::{tree_view, TreeNode};
use glam::Vec3;

/// What a row's buttons ask for.
enum RowAction {
    Up,
    Down,
    Remove,
}

/// The catalog key of a symbol's name.
fn symbol_key(symbol: Symbol) -> &'static str {
    match symbol {
        Symbol::Cube => "symbol_cube",
        Symbol::Cylinder => "symbol_cylinder",
        Symbol::Sphere => "symbol_sphere",
        Symbol::Cone => "symbol_cone",
    }
}

impl Controls for Instances {
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = self.text(lang);
        ui.horizontal(|ui| {
            ui.selectable_value(&mut self.part, Part::Table, t.get("part_table"));
            ui.selectable_value(&mut self.part, Part::Car, t.get("part_car"));
        });
        match self.part {
            Part::Table => self.table_controls(ui, t),
            Part::Car => self.car_controls(ui, t),
        }
        CAMERA.ui(ui, lang, &mut self.camera);
        self.settle();
    }

    /// A handle was dragged: the chassis moves the car (see `drag_chassis`), a
    /// row's moves that instance and selects it.
    fn drag_handle(&mut self, handle: u32, point_in_world: Vec3) {
        if handle == HANDLE_CHASSIS {
            self.drag_chassis(point_in_world.x);
        } else if let Some(i) = row_of_handle(handle) {
            if let Some(row) = self.rows.get_mut(i) {
                row.translation = point_in_world;
                self.selected = i;
            }
        }
        self.settle();
    }

    /// A row's handle was clicked: that row is selected.
    fn pick_handle(&mut self, handle: u32) {
        if let Some(i) = row_of_handle(handle) {
            self.selected = i;
        }
        self.settle();
    }

    /// Time passed while the car drives: the wheels turn by speed · dt, and past the end of
    /// the road the car starts again from the other side. Returns whether it is driving.
    fn tick(&mut self, dt: f32) -> bool {
        if self.part != Part::Car || !self.playing {
            return false;
        }
        let dt = dt.clamp(0.0, 0.1);
        self.wheel_angle_deg += self.speed_deg_s * dt;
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

impl Instances {
    /// The table: one framed row each (the selected one tinted), then the button to add one.
    fn table_controls(&mut self, ui: &mut egui::Ui, t: Text) {
        ui.label(egui::RichText::new(t.get("table_title")).strong());
        ui.label(egui::RichText::new(t.get("rotation_order")).weak());
        ui.checkbox(&mut self.normals, t.get("param_normals"))
            .on_hover_text(t.get("param_normals_hint"));
        let mut action = None;
        for i in 0..self.rows.len() {
            let fill = if i == self.selected {
                egui::Color32::from_rgb(60, 55, 30)
            } else {
                egui::Color32::TRANSPARENT
            };
            egui::Frame::group(ui.style()).fill(fill).show(ui, |ui| {
                if let Some(asked) = self.row_controls(ui, t, i) {
                    action = Some((i, asked));
                }
            });
        }
        match action {
            Some((i, RowAction::Remove)) => {
                self.rows.remove(i);
            }
            Some((i, RowAction::Up)) if i > 0 => {
                self.rows.swap(i, i - 1);
                self.selected = i - 1;
            }
            Some((i, RowAction::Down)) if i + 1 < self.rows.len() => {
                self.rows.swap(i, i + 1);
                self.selected = i + 1;
            }
            _ => {}
        }
        ui.add_enabled_ui(self.rows.len() < MAX_ROWS, |ui| {
            if ui.button(t.get("row_add")).clicked() {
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

    /// Row `i`: its number (click to select), symbol and buttons, then S, R and T (editing
    /// one selects the row). Returns what the buttons asked for.
    fn row_controls(&mut self, ui: &mut egui::Ui, t: Text, i: usize) -> Option<RowAction> {
        let mut action = None;
        ui.horizontal(|ui| {
            if ui
                .selectable_label(i == self.selected, format!("#{}", i + 1))
                .clicked()
            {
                self.selected = i;
            }
            let row = &mut self.rows[i];
            egui::ComboBox::new(("symbol", i), t.get("symbol"))
                .selected_text(t.get(symbol_key(row.symbol)))
                .show_ui(ui, |ui| {
                    for (_, symbol) in SYMBOLS {
                        ui.selectable_value(&mut row.symbol, symbol, t.get(symbol_key(symbol)));
                    }
                });
            for (text, key, asked) in [
                ("↑", "row_up", RowAction::Up),
                ("↓", "row_down", RowAction::Down),
                ("×", "row_remove", RowAction::Remove),
            ] {
                if ui.small_button(text).on_hover_text(t.get(key)).clicked() {
                    action = Some(asked);
                }
            }
        });
        let row = &mut self.rows[i];
        let mut changed = SCALE.drag(ui, "S", &mut row.scale);
        changed |= ROTATION.drag(ui, "R", &mut row.rotation_deg);
        changed |= TRANSLATION.drag(ui, "T", &mut row.translation);
        if changed {
            self.selected = i;
        }
        action
    }

    /// The car: tree or flat list, play and reset, speed, angle and radius, then the model
    /// itself.
    fn car_controls(&mut self, ui: &mut egui::Ui, t: Text) {
        ui.horizontal_wrapped(|ui| {
            ui.label(t.get("param_model"));
            ui.selectable_value(&mut self.model, Model::Tree, t.get("model_tree"));
            ui.selectable_value(&mut self.model, Model::Flat, t.get("model_flat"));
        });
        ui.horizontal(|ui| {
            let label = if self.playing {
                t.get("pause")
            } else {
                t.get("play")
            };
            if ui.button(label).clicked() {
                self.playing = !self.playing;
            }
            if ui.button(t.get("reset")).clicked() {
                self.wheel_angle_deg = 0.0;
                self.chassis_offset = 0.0;
                self.start_x = START.default;
            }
        });
        SPEED.slider(ui, t.get("param_speed"), &mut self.speed_deg_s);
        ANGLE
            .0
            .slider(ui, t.get("param_angle"), &mut self.wheel_angle_deg);
        RADIUS.slider(ui, t.get("param_radius"), &mut self.wheel_radius);
        ui.add_space(6.0);
        match self.model {
            Model::Flat => flat_list(ui, t),
            Model::Tree => car_tree(ui, t),
        }
    }
}

/// The flat list: one draw call per part, each with its own world matrix, and why that
/// breaks when one is moved.
fn flat_list(ui: &mut egui::Ui, t: Text) {
    ui.label(egui::RichText::new(t.get("flat_title")).strong());
    for part in ["chassis", "wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"] {
        let call = t.fill("flat_call", &[("part", t.get(node_key(part)).to_owned())]);
        ui.label(egui::RichText::new(call).monospace());
    }
    ui.label(egui::RichText::new(t.get("flat_why")).weak());
}

/// The tree: the car node with the chassis and the four wheels under it.
fn car_tree(ui: &mut egui::Ui, t: Text) {
    ui.label(egui::RichText::new(t.get("tree_title")).strong());
    let labels = [
        "node_car",
        "node_chassis",
        "node_wheel_fl",
        "node_wheel_fr",
        "node_wheel_rl",
        "node_wheel_rr",
    ]
    .map(|key| t.get(key));
    let nodes: Vec<TreeNode> = labels
        .iter()
        .enumerate()
        .map(|(i, label)| TreeNode {
            label,
            parent: (i > 0).then_some(0),
        })
        .collect();
    let _ = tree_view(ui, "car_tree", &nodes, None);
    ui.label(egui::RichText::new(t.get("tree_why")).weak());
}
