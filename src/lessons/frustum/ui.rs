//! The controls: the planes or the field of view, near and far, the morph, the camera, the
//! presets, and the plot of z_ndc against z_eye.

use egui::{Color32, Pos2, Sense, Stroke, Vec2};

use super::math::depth_ndc;
use super::state::{Mode, ASPECT, BOTTOM, CAMERA, FAR, FOVY, LEFT, MODE, MORPH, NEAR, RIGHT, TOP};
use super::Frustum;
use crate::i18n::{Language, Text};
use crate::lesson::State;
use crate::lesson::{Controls, Lesson};

/// Presets: (catalog key, link query).
const PRESETS: [(&str, &str); 3] = [
    (
        "preset_asymmetric",
        "mode=frustum&l=-1.2&r=0.8&b=-0.75&t=0.75&n=1&f=6",
    ),
    (
        "preset_symmetric",
        "mode=perspective&fovy=60&aspect=1.33&n=1&f=6",
    ),
    (
        "preset_near_small",
        "mode=perspective&fovy=60&aspect=1.33&n=0.05&f=50",
    ),
];

impl Controls for Frustum {
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = self.text(lang);
        ui.horizontal_wrapped(|ui| {
            ui.label(t.get("param_mode"));
            for &(name, mode) in MODE.options {
                ui.radio_value(&mut self.mode, mode, t.get(&format!("mode_{name}")));
            }
        });
        if self.mode == Mode::Planes {
            LEFT.slider(ui, "left", &mut self.planes.left);
            RIGHT.slider(ui, "right", &mut self.planes.right);
            BOTTOM.slider(ui, "bottom", &mut self.planes.bottom);
            TOP.slider(ui, "top", &mut self.planes.top);
        } else {
            FOVY.slider(ui, "fovy", &mut self.fovy_deg);
            ASPECT.slider(ui, "aspect", &mut self.aspect);
        }
        NEAR.slider(ui, "near", &mut self.planes.near);
        FAR.slider(ui, "far", &mut self.planes.far);
        MORPH.slider(ui, t.get("param_morph"), &mut self.morph);
        CAMERA.ui(ui, lang, &mut self.camera);
        ui.horizontal_wrapped(|ui| {
            ui.label(t.get("presets"));
            for (index, (key, _)) in PRESETS.iter().enumerate() {
                if ui.button(t.get(key)).clicked() {
                    self.apply_preset(index);
                }
            }
        });
        self.settle();
        self.depth_plot(ui, t);
    }

    fn presets(&self, lang: Language) -> Vec<String> {
        let t = self.text(lang);
        PRESETS
            .iter()
            .map(|(key, _)| t.get(key).to_owned())
            .collect()
    }

    /// A preset's planes, keeping the camera.
    fn apply_preset(&mut self, index: usize) {
        if let Some((_, link)) = PRESETS.get(index) {
            let camera = self.camera;
            self.load_state(link);
            self.camera = camera;
            self.settle();
        }
    }
}

impl Frustum {
    /// z_ndc against z_eye from near to far: most of [−1, 1] is spent close to the near
    /// plane, and the followed corner's depth is marked.
    fn depth_plot(&self, ui: &mut egui::Ui, t: Text) {
        let f = self.picture_frustum();
        ui.label(egui::RichText::new(t.get("plot_title")).strong());
        let width = ui.available_width().clamp(160.0, 420.0);
        let (rect, response) = ui.allocate_exact_size(Vec2::new(width, 150.0), Sense::hover());
        let plot = rect.shrink2(Vec2::new(34.0, 16.0));
        let painter = ui.painter_at(rect);
        let visuals = ui.visuals();
        let axis = Stroke::new(1.0, visuals.weak_text_color());
        painter.rect_stroke(plot, 0.0, axis, egui::StrokeKind::Inside);
        // x: z_eye from −far (left) to −near (right); y: z_ndc from −1 (bottom) to 1 (top).
        let to_screen = |z_eye: f32, z_ndc: f32| {
            let u = (z_eye + f.far) / (f.far - f.near).max(1e-6);
            let v = (z_ndc.clamp(-1.0, 1.0) + 1.0) * 0.5;
            Pos2::new(
                plot.left() + u * plot.width(),
                plot.bottom() - v * plot.height(),
            )
        };
        let points: Vec<Pos2> = (0..=96)
            .map(|k| {
                let z = -f.far + (f.far - f.near) * k as f32 / 96.0;
                to_screen(z, depth_ndc(z, f.near, f.far))
            })
            .collect();
        painter.add(egui::Shape::line(
            points,
            Stroke::new(2.0, Color32::from_rgb(240, 200, 80)),
        ));
        let (_, vertex) = self.tracked_vertex();
        if vertex.z <= -f.near && vertex.z >= -f.far {
            let at = to_screen(vertex.z, depth_ndc(vertex.z, f.near, f.far));
            let [r, g, b] = crate::scene::palette::FOLLOWED.to_srgb_u8();
            painter.circle_filled(at, 4.5, Color32::from_rgb(r, g, b));
        }
        let font = egui::FontId::proportional(11.0);
        let text = visuals.text_color();
        let label = |pos: Pos2, align, s: String| {
            painter.text(pos, align, s, font.clone(), text);
        };
        label(
            plot.left_bottom() + Vec2::new(0.0, 2.0),
            egui::Align2::LEFT_TOP,
            format!("−f = {}", crate::numfmt::num(-f.far, 2)),
        );
        label(
            plot.right_bottom() + Vec2::new(0.0, 2.0),
            egui::Align2::RIGHT_TOP,
            format!("−n = {}", crate::numfmt::num(-f.near, 2)),
        );
        label(
            plot.left_top() - Vec2::new(4.0, 0.0),
            egui::Align2::RIGHT_CENTER,
            "1".into(),
        );
        label(
            plot.left_bottom() - Vec2::new(4.0, 0.0),
            egui::Align2::RIGHT_CENTER,
            "−1".into(),
        );
        label(
            Pos2::new(plot.center().x, rect.top()),
            egui::Align2::CENTER_TOP,
            t.get("plot_axes").to_owned(),
        );
        response.on_hover_text(t.get("plot_hint"));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_opens_without_a_warning() {
        for (_, link) in PRESETS {
            let mut lesson = Frustum::default();
            assert!(lesson.load_state(link).is_empty(), "{link}");
        }
    }
}
