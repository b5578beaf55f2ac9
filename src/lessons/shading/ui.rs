//! The controls: the shading mode, the sphere's level, the material, the lights and the
//! camera.

use super::materials::PRESETS;
use super::state::{mode_key, CAMERA, LEVEL, MODE};
use super::Shading;
use crate::i18n::Language;
use crate::lesson::State;
use crate::lesson::{Controls, Lesson};
use crate::scene::WORLD_VIEW;
use glam::Vec3;

impl Controls for Shading {
    /// The material presets.
    fn presets(&self, lang: Language) -> Vec<String> {
        let t = self.text(lang);
        PRESETS
            .iter()
            .map(|p| t.get(&p.text_key()).to_owned())
            .collect()
    }

    fn apply_preset(&mut self, index: usize) {
        if let Some(preset) = PRESETS.get(index) {
            self.use_preset(preset);
        }
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = self.text(lang);
        ui.horizontal_wrapped(|ui| {
            ui.label(t.get("param_mode"));
            for &(_, mode) in MODE.options {
                ui.selectable_value(&mut self.mode, mode, t.get(mode_key(mode)));
            }
        });
        LEVEL.slider(ui, t.get("param_level"), &mut self.level);
        ui.label(t.fill("triangles_now", &[("n", self.triangles().to_string())]));
        egui::CollapsingHeader::new(t.get("material"))
            .id_salt("shading_material")
            .default_open(true)
            .show(ui, |ui| self.material_controls(ui, t));
        egui::CollapsingHeader::new(t.get("lights"))
            .id_salt("shading_lights")
            .default_open(true)
            .show(ui, |ui| self.light_controls(ui, t));
        CAMERA.ui(ui, lang, &mut self.camera);
        self.settle();
    }

    fn drag_handle(&mut self, handle: u32, point_in_world: Vec3) {
        self.drag_light(handle, point_in_world);
        self.settle();
    }

    fn click(&mut self, view: &str, ray_origin: Vec3, ray_direction: Vec3) {
        if view == WORLD_VIEW {
            self.pick_on_ray(ray_origin, ray_direction);
        }
    }
}
