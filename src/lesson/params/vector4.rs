//! The four-number parameter: a plane `a,b,c,d` or a homogeneous point `x,y,z[,w]`.

use glam::Vec4;

use super::{note_rounding, DRAG_POINTS_FOR_RANGE};
use crate::url_state::{decimals_for as decimals, snap, StateReader, StateWriter};

/// Four numbers written `a,b,c,d` in links: a plane `n·x + d = 0`, or a homogeneous point
/// `x,y,z,w` whose fourth component the link may leave out (`implied_w`: a light's w = 1,
/// so `light=x,y,z` stays a point and `light=x,y,z,0` is a direction). Each component has
/// its own limits and step (w moves by 1 between 0 and 1).
#[derive(Clone, Copy, Debug)]
pub struct Vector4 {
    pub key: &'static str,
    pub names: [&'static str; 4],
    pub min: Vec4,
    pub max: Vec4,
    pub default: Vec4,
    pub step: Vec4,
    pub implied_w: Option<f32>,
}

impl Vector4 {
    /// Writes the value as the link keeps it: on a step, the fourth left out when implied.
    pub fn write(&self, writer: &mut StateWriter, value: Vec4) {
        writer.vec4(self.key, self.settle(value), self.implied_w);
    }

    /// The value in the link under `key`, falling back to `fallback` (see
    /// [`Scalar::read_or`]).
    pub fn read_at(&self, reader: &mut StateReader, key: &str, fallback: Vec4) -> Vec4 {
        let read = reader.vec4(key, (self.min, self.max), self.implied_w, fallback);
        let used = self.settle(read);
        if read != fallback {
            let step = self.step.min_element();
            note_rounding(reader, key, &read.to_array(), &used.to_array(), step);
        }
        used
    }

    /// Each component clamped to its limits and rounded to its step; a non-finite one
    /// becomes its default.
    pub fn settle(&self, value: Vec4) -> Vec4 {
        let mut out = [0.0; 4];
        for (i, slot) in out.iter_mut().enumerate() {
            *slot = if value[i].is_finite() {
                snap(value[i].clamp(self.min[i], self.max[i]), self.step[i])
            } else {
                self.default[i]
            };
        }
        Vec4::from_array(out)
    }

    /// The first `shown` components as drag values after a label (3 for a point whose w is
    /// chosen elsewhere, 4 for a plane); returns whether the value changed.
    pub fn drag(&self, ui: &mut egui::Ui, label: &str, value: &mut Vec4, shown: usize) -> bool {
        let mut changed = false;
        let mut parts = value.to_array();
        ui.horizontal_wrapped(|ui| {
            let label_response = ui.label(label);
            for (i, component) in parts.iter_mut().enumerate().take(shown) {
                let speed = f64::from(
                    ((self.max[i] - self.min[i]) / DRAG_POINTS_FOR_RANGE).max(self.step[i]),
                );
                let response = ui
                    .add(
                        egui::DragValue::new(component)
                            .range(self.min[i]..=self.max[i])
                            .speed(speed)
                            .max_decimals(decimals(self.step[i]))
                            .prefix(format!("{} ", self.names[i])),
                    )
                    .labelled_by(label_response.id);
                changed |= response.changed();
            }
        });
        *value = self.settle(Vec4::from_array(parts));
        changed
    }
}
