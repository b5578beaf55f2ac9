//! The controls: the light (a point or a direction) and its presets, the receiving plane
//! and its presets, the soft shadow's samples and radius, the objects and the camera.

use glam::{Vec3, Vec4};

use super::general::FLOOR;
use super::receiver::plane_center;
use super::state::{CAMERA, CUBE, LIGHT, PLANE, RADIUS, ROT, SAMPLES, SPHERE};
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

/// The planes offered: (catalog key, π = (a, b, c, d), a light that casts onto it where
/// the current one would miss it).
const PLANES: [(&str, Vec4, Option<Vec3>); 3] = [
    ("plane_floor", FLOOR, None),
    // x = −3.5, lit from +x: a light at the objects' height throws them onto it.
    (
        "plane_wall",
        Vec4::new(1.0, 0.0, 0.0, 3.5),
        Some(Vec3::new(4.0, 2.0, 0.5)),
    ),
    // y = 0.3·z − 1, under the objects.
    ("plane_ramp", Vec4::new(0.0, 1.0, -0.3, 1.0), None),
];

impl Controls for Shadow {
    fn controls_ui(&mut self, ui: &mut egui::Ui, lang: Language) {
        let t = self.text(lang);
        ui.horizontal_wrapped(|ui| {
            ui.label(t.get("param_light_kind"));
            ui.radio_value(&mut self.light.w, 1.0, t.get("light_point"));
            ui.radio_value(&mut self.light.w, 0.0, t.get("light_direction"));
        });
        LIGHT.drag(ui, t.get("param_light"), &mut self.light, 3);
        ui.horizontal_wrapped(|ui| {
            ui.label(t.get("presets"));
            for (index, (key, _)) in PRESETS.iter().enumerate() {
                if ui.button(t.get(key)).clicked() {
                    self.apply_preset(index);
                }
            }
        });
        PLANE.drag(ui, t.get("param_plane"), &mut self.plane, 4);
        ui.horizontal_wrapped(|ui| {
            ui.label(t.get("planes"));
            for (key, plane, light) in PLANES {
                if ui.button(t.get(key)).clicked() {
                    self.plane = plane;
                    if let Some(light) = light {
                        self.light = light.extend(self.light.w);
                    }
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
            self.light = light.extend(self.light.w);
            self.settle();
        }
    }

    fn drag_handle(&mut self, handle: u32, point_in_world: Vec3) {
        match handle {
            // A point light goes where it is dragged; a sun's direction points from the
            // plane's centre to where its marker is dragged.
            HANDLE_LIGHT if self.setup().is_point() => {
                self.light = point_in_world.extend(self.light.w);
            }
            HANDLE_LIGHT => {
                let towards = point_in_world - plane_center(&self.picture_setup());
                self.light = towards.extend(0.0);
            }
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
