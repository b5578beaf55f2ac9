//! The controls: the light and its presets, the soft shadow's samples and radius, the
//! objects and the camera.

use glam::Vec3;

use super::state::{CAMERA, CUBE, LIGHT, RADIUS, ROT, SAMPLES, SPHERE};
use super::state::{CORNER_HANDLES, HANDLE_CUBE, HANDLE_LIGHT, HANDLE_SPHERE};
use super::Shadow;
use crate::i18n::Language;
use crate::lesson::State;
use crate::lesson::{Controls, Lesson};

/// The presets: (catalog key, light).
const PRESETS: [(&str, Vec3); 4] = [
    ("preset_high", Vec3::new(1.5, 5.0, 1.0)),
    ("preset_low", Vec3::new(3.0, 1.8, 0.5)),
    ("preset_below_top", Vec3::new(2.5, 1.0, 0.0)),
    ("preset_on_floor", Vec3::new(2.0, 0.0, 1.0)),
];

impl Controls for Shadow {
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = self.text(lang);
        LIGHT.drag(ui, t.get("param_light"), &mut self.light);
        ui.horizontal_wrapped(|ui| {
            ui.label(t.get("presets"));
            for (index, (key, _)) in PRESETS.iter().enumerate() {
                if ui.button(t.get(key)).clicked() {
                    self.apply_preset(index);
                }
            }
        });
        SAMPLES.slider(ui, t.get("param_samples"), &mut self.samples);
        RADIUS.slider(ui, t.get("param_radius"), &mut self.area_radius);
        egui::CollapsingHeader::new(t.get("objects"))
            .id_salt("shadow_objects")
            .show(ui, |ui| {
                CUBE.drag(ui, t.get("param_cube"), &mut self.cube_center);
                ROT.slider(ui, t.get("param_rot"), &mut self.cube_turn_deg);
                SPHERE.drag(ui, t.get("param_sphere"), &mut self.sphere_center);
            });
        CAMERA.ui(ui, lang, &mut self.camera);
        self.settle();
    }

    fn presets(&self, lang: Language) -> Vec<String> {
        let t = self.text(lang);
        PRESETS
            .iter()
            .map(|(key, _)| t.get(key).to_owned())
            .collect()
    }

    fn apply_preset(&mut self, index: usize) {
        if let Some((_, light)) = PRESETS.get(index) {
            self.light = *light;
            self.settle();
        }
    }

    fn drag_handle(&mut self, handle: u32, point_in_world: Vec3) {
        match handle {
            HANDLE_LIGHT => self.light = point_in_world,
            HANDLE_CUBE => self.cube_center = point_in_world,
            HANDLE_SPHERE => self.sphere_center = point_in_world,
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
        if let Some(corner) = CORNER_HANDLES.corner(handle) {
            self.tracked = corner;
        }
        self.settle();
    }
}
