//! The controls: d, p, the cube, the camera and the presets.

use glam::Vec3;

use super::state::{CAMERA, D, O, P};
use super::Perspective;
use crate::i18n::Language;
use crate::lesson::Lesson;

/// The presets: (catalog key, d, p).
const PRESETS: [(&str, f32, Vec3); 4] = [
    ("preset_lecture", -2.0, Vec3::new(1.0, 0.5, -4.0)),
    ("preset_far", -2.0, Vec3::new(3.0, 2.0, -9.0)),
    ("preset_infinity", -2.0, Vec3::new(1.5, 1.0, 0.0)),
    ("preset_behind", -2.0, Vec3::new(1.0, 0.8, 2.5)),
];

impl Perspective {
    pub(super) fn controls(&mut self, ui: &mut egui::Ui, lang: Language) {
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
                    self.use_preset(index);
                }
            }
        });
        self.settle();
    }

    pub(super) fn preset_names(&self, lang: Language) -> Vec<String> {
        let t = self.text(lang);
        PRESETS
            .iter()
            .map(|(key, _, _)| t.get(key).to_owned())
            .collect()
    }

    pub(super) fn use_preset(&mut self, index: usize) {
        if let Some((_, d, p)) = PRESETS.get(index) {
            self.d = *d;
            self.p = *p;
            self.settle();
        }
    }
}
