//! The controls: the shading mode, the sphere's level, the material, the lights and the
//! camera.

use super::state::{mode_key, CAMERA, LEVEL, MODE_OPTIONS};
use super::Shading;
use crate::i18n::Language;
use crate::lesson::Lesson;

impl Shading {
    pub(super) fn controls(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = self.text(lang);
        ui.horizontal_wrapped(|ui| {
            ui.label(t.get("param_mode"));
            for (_, mode) in MODE_OPTIONS {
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
}
