//! The controls: glOrtho's six arguments, the morph and its animation, the camera.

use super::state::{BOTTOM, CAMERA, FAR, LEFT, MORPH, NEAR, RIGHT, TOP};
use super::Ortho;
use crate::i18n::Language;
use crate::lesson::State;
use crate::lesson::{Controls, Lesson};

impl Controls for Ortho {
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = self.text(lang);
        ui.label(egui::RichText::new("glOrtho(left, right, bottom, top, near, far)").monospace());
        LEFT.slider(ui, "left", &mut self.volume.left);
        RIGHT.slider(ui, "right", &mut self.volume.right);
        BOTTOM.slider(ui, "bottom", &mut self.volume.bottom);
        TOP.slider(ui, "top", &mut self.volume.top);
        NEAR.slider(ui, "near", &mut self.volume.near);
        FAR.slider(ui, "far", &mut self.volume.far);
        ui.horizontal(|ui| {
            MORPH.slider(ui, t.get("param_morph"), &mut self.morph);
            let label = if self.animating {
                t.get("pause")
            } else {
                t.get("play")
            };
            if ui.button(label).clicked() {
                self.animating = !self.animating;
            }
        });
        CAMERA.ui(ui, lang, &mut self.camera);
        self.settle();
    }

    /// Moves the morph back and forth while animating; returns whether it is animating.
    fn tick(&mut self, dt: f32) -> bool {
        if !self.animating {
            return false;
        }
        self.morph += self.animation_direction * dt.clamp(0.0, 0.1) * 0.5;
        if self.morph >= 1.0 || self.morph <= 0.0 {
            self.animation_direction = -self.animation_direction;
            self.morph = self.morph.clamp(0.0, 1.0);
        }
        true
    }
}
