//! The controls: θ, φ, the presets, the morph and the camera.

use super::math::preset_angle_deg;
use super::state::{CAMERA, MORPH, PHI, THETA};
use super::Oblique;
use crate::i18n::Language;
use crate::lesson::State;
use crate::lesson::{Controls, Lesson};

impl Controls for Oblique {
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = self.text(lang);
        THETA.slider(ui, "θ", &mut self.theta_deg);
        PHI.slider(ui, "φ", &mut self.phi_deg);
        ui.horizontal_wrapped(|ui| {
            ui.label(t.get("presets"));
            let cavalier = preset_angle_deg(1.0);
            let cabinet = preset_angle_deg(0.5);
            for (key, angle) in [
                ("preset_orthographic", 90.0),
                ("preset_cavalier", cavalier),
                ("preset_cabinet", cabinet),
            ] {
                if ui.button(t.get(key)).clicked() {
                    self.theta_deg = angle;
                    self.phi_deg = angle;
                }
            }
        });
        MORPH.slider(ui, t.get("param_morph"), &mut self.morph);
        CAMERA.ui(ui, lang, &mut self.camera);
        self.settle();
    }
}
