//! The controls: d, p, the cube, the camera and the presets.

use glam::Vec3;

use super::state::{CAMERA, D, O, P};
use super::state::{CORNER_HANDLES, HANDLE_CUBE, HANDLE_P};
use super::Perspective;
use crate::i18n::Language;
use crate::lesson::State;
use crate::lesson::{Controls, Lesson};

/// The presets: (catalog key, d, p).
const PRESETS: [(&str, f32, Vec3); 4] = [
    ("preset_lecture", -2.0, Vec3::new(1.0, 0.5, -4.0)),
    ("preset_far", -2.0, Vec3::new(3.0, 2.0, -9.0)),
    ("preset_infinity", -2.0, Vec3::new(1.5, 1.0, 0.0)),
    ("preset_behind", -2.0, Vec3::new(1.0, 0.8, 2.5)),
];

impl Controls for Perspective {
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = self.text(lang);
        D.slider(ui, t.get("param_d"), &mut self.d);
        P.drag(ui, t.get("param_p"), &mut self.p);
        ui.checkbox(&mut self.show_cube, t.get("param_obj"));
        if self.show_cube {
            O.drag(ui, t.get("param_o"), &mut self.cube_center);
        }
        CAMERA.ui(ui, lang, &mut self.camera);
        ui.horizontal_wrapped(|ui| {
            ui.label(t.get("presets"));
            for (index, (key, _, _)) in PRESETS.iter().enumerate() {
                if ui.button(t.get(key)).clicked() {
                    self.apply_preset(index);
                }
            }
        });
        self.settle();
    }

    fn presets(&self, lang: Language) -> Vec<String> {
        let t = self.text(lang);
        PRESETS
            .iter()
            .map(|(key, _, _)| t.get(key).to_owned())
            .collect()
    }

    fn apply_preset(&mut self, index: usize) {
        if let Some((_, d, p)) = PRESETS.get(index) {
            self.d = *d;
            self.p = *p;
            self.settle();
        }
    }

    fn drag_handle(&mut self, handle: u32, point_in_world: Vec3) {
        match handle {
            HANDLE_P => self.p = point_in_world,
            HANDLE_CUBE => self.cube_center = point_in_world,
            _ => {
                let corners = self.cube_corners();
                if let Some(offset) = CORNER_HANDLES.drag_offset(handle, point_in_world, &corners) {
                    self.cube_center += offset;
                }
            }
        }
        self.settle();
    }

    fn pick_handle(&mut self, handle: u32) {
        if handle == HANDLE_P {
            self.tracked = None;
        } else if let Some(corner) = CORNER_HANDLES.corner(handle) {
            self.tracked = Some(corner);
        }
        self.settle();
    }
}
