//! The controls: the joint angles, shape, frames, the slide's axes and the elbow side; the
//! camera; the relationship tree with the selected part's world matrix; the matrix-stack
//! traversal stepped one call at a time.

use super::math::{part_matrices, Elbow, Reach};
use super::state::{Shape, CAMERA, PARTS, PHI, PSI, THETA};
use super::state::{HANDLE_ELBOW, HANDLE_TIP};
use super::Robot;
use crate::i18n::{Language, Text};
use crate::lesson::State;
use crate::lesson::{Controls, Lesson};
use crate::report::MatrixEntry;
use crate::scene::hierarchy::{traversal, StackOp, StackState};
use crate::ui::tree::{tree_view, TreeNode};
use glam::Vec3;

impl Controls for Robot {
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = self.text(lang);
        self.joint_controls(ui, t);
        CAMERA.ui(ui, lang, &mut self.camera);
        ui.add_space(6.0);
        self.tree_controls(ui, lang, t);
        ui.add_space(6.0);
        self.stack_controls(ui, t);
        self.settle();
    }

    /// A handle was dragged: the tip solves the angles, the elbow sets θ and φ.
    fn drag_handle(&mut self, handle: u32, point_in_world: Vec3) {
        match handle {
            HANDLE_TIP if self.slide_axes => self.last_reach = Reach::SlideAxes,
            HANDLE_TIP => self.drag_tip(point_in_world),
            HANDLE_ELBOW => self.drag_elbow(point_in_world),
            _ => {}
        }
        self.settle();
    }
}

impl Robot {
    /// θ, φ, ψ (moving one forgets an unreached target), the shape, the frames, the slide's
    /// axes and the elbow side.
    fn joint_controls(&mut self, ui: &mut egui::Ui, t: Text) {
        let mut moved = false;
        moved |= THETA.slider(ui, t.get("param_theta"), &mut self.angles.theta_deg);
        moved |= PHI.slider(ui, t.get("param_phi"), &mut self.angles.phi_deg);
        moved |= PSI.slider(ui, t.get("param_psi"), &mut self.angles.psi_deg);
        if moved {
            self.last_reach = Reach::Exact;
        }
        ui.horizontal_wrapped(|ui| {
            ui.label(t.get("param_shape"));
            ui.selectable_value(&mut self.shape, Shape::Box, t.get("shape_box"));
            ui.selectable_value(&mut self.shape, Shape::Cylinder, t.get("shape_cylinder"));
        });
        ui.checkbox(&mut self.axes, t.get("param_axes"));
        ui.checkbox(&mut self.slide_axes, t.get("param_slide"));
        ui.horizontal_wrapped(|ui| {
            ui.label(t.get("param_elbow"));
            for (elbow, key) in [(Elbow::Up, "elbow_up"), (Elbow::Down, "elbow_down")] {
                if ui
                    .selectable_label(self.elbow == elbow, t.get(key))
                    .clicked()
                {
                    self.switch_elbow(elbow);
                }
            }
        });
    }

    /// The tree base → lower → upper: clicking a node selects it (again: deselects), and the
    /// selected part's world matrix is shown below.
    fn tree_controls(&mut self, ui: &mut egui::Ui, lang: Language, t: Text) {
        ui.label(egui::RichText::new(t.get("tree_title")).strong());
        let labels = [t.get("node_base"), t.get("node_lower"), t.get("node_upper")];
        let nodes = [
            TreeNode {
                label: labels[0],
                parent: None,
            },
            TreeNode {
                label: labels[1],
                parent: Some(0),
            },
            TreeNode {
                label: labels[2],
                parent: Some(1),
            },
        ];
        if let Some(i) = tree_view(ui, "robot_tree", &nodes, self.selected) {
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
    }

    /// The traversal's calls up to the step shown (that one highlighted), buttons to step
    /// it, and the stack and current matrix after it.
    fn stack_controls(&mut self, ui: &mut egui::Ui, t: Text) {
        ui.label(egui::RichText::new(t.get("stack_title")).strong());
        let states = traversal(&self.tree());
        let shown = self.trav.min(states.len());
        ui.horizontal(|ui| {
            if ui
                .add_enabled(shown > 0, egui::Button::new(t.get("trav_back")))
                .clicked()
            {
                self.trav = shown - 1;
            }
            if ui
                .add_enabled(
                    shown < states.len(),
                    egui::Button::new(t.get("trav_forward")),
                )
                .clicked()
            {
                self.trav = shown + 1;
            }
            if ui.button(t.get("trav_all")).clicked() {
                self.trav = states.len();
            }
            ui.label(egui::RichText::new(format!("{shown} / {}", states.len())).weak());
        });
        for (k, state) in states.iter().enumerate().take(shown.max(1)) {
            let mut rich = egui::RichText::new(stack_call(t, state)).monospace();
            if k + 1 == shown {
                rich = rich
                    .background_color(crate::ui::palette::of(ui).applied)
                    .color(crate::ui::palette::of(ui).applied_text);
            } else if shown == 0 {
                rich = rich.weak();
            }
            ui.label(rich);
        }
        if let Some(state) = shown.checked_sub(1).and_then(|k| states.get(k)) {
            let saved: Vec<&str> = state.saved.iter().map(|(n, _)| n.as_str()).collect();
            let saved = if saved.is_empty() {
                "—".to_owned()
            } else {
                saved.join("  |  ")
            };
            ui.label(t.fill(
                "stack_now",
                &[("saved", saved), ("current", state.current_name.clone())],
            ));
            crate::ui::matrix_view::number_grid(ui, "stack_current", &state.current, None, "M");
        }
    }
}

/// One traversal step as the code's call.
fn stack_call(t: Text, state: &StackState) -> String {
    match &state.op {
        StackOp::Push => "glPushMatrix()".to_owned(),
        StackOp::Pop => "glPopMatrix()".to_owned(),
        StackOp::Multiply { local_name, .. } => {
            format!("glMultMatrix({local_name})   M = {}", state.current_name)
        }
        StackOp::Draw { node } => t.fill("trav_draw", &[("part", node.clone())]),
    }
}
