//! The materials: the sphere's coefficients k_a, k_d, k_s and shininess α, the named presets,
//! their link keys (`mat`, or `ka`, `kd`, `ks`, `alpha`) and controls, and the floor's and
//! cylinder's own material.

use glam::Vec3;

use super::state::Object;
use super::Shading;
use crate::i18n::Text;
use crate::lesson::fields::{Fields, Group};
use crate::lesson::params::{Scalar, Vector3, RGB};
use crate::scene::Material;

/// The link key of a material preset (`mat=brass`).
const MATERIAL_KEY: &str = "mat";
const KA: Vector3 = Vector3 {
    key: "ka",
    names: RGB,
    min: 0.0,
    max: 1.0,
    default: Vec3::new(0.1, 0.02, 0.02),
    step: 0.001,
    unit: "",
};
const KD: Vector3 = Vector3 {
    key: "kd",
    names: RGB,
    min: 0.0,
    max: 1.0,
    default: Vec3::new(0.8, 0.15, 0.15),
    step: 0.001,
    unit: "",
};
const KS: Vector3 = Vector3 {
    key: "ks",
    names: RGB,
    min: 0.0,
    max: 1.0,
    default: Vec3::new(0.6, 0.6, 0.6),
    step: 0.001,
    unit: "",
};
const ALPHA: Scalar = Scalar::stepped("alpha", 0.0, 256.0, 32.0, 0.1);

/// A named material (classic values from the OpenGL material tables, and three of ours).
pub struct Preset {
    pub name: &'static str,
    pub ka: Vec3,
    pub kd: Vec3,
    pub ks: Vec3,
    pub alpha: f32,
}

pub const PRESETS: [Preset; 9] = [
    Preset {
        name: "plastic",
        ka: Vec3::new(0.1, 0.02, 0.02),
        kd: Vec3::new(0.8, 0.15, 0.15),
        ks: Vec3::new(0.6, 0.6, 0.6),
        alpha: 32.0,
    },
    Preset {
        name: "matte",
        ka: Vec3::new(0.08, 0.1, 0.15),
        kd: Vec3::new(0.35, 0.45, 0.8),
        ks: Vec3::new(0.0, 0.0, 0.0),
        alpha: 1.0,
    },
    Preset {
        name: "metal",
        ka: Vec3::new(0.15, 0.15, 0.15),
        kd: Vec3::new(0.3, 0.3, 0.32),
        ks: Vec3::new(0.85, 0.85, 0.9),
        alpha: 96.0,
    },
    Preset {
        name: "brass",
        ka: Vec3::new(0.329_412, 0.223_529, 0.027_451),
        kd: Vec3::new(0.780_392, 0.568_627, 0.113_725),
        ks: Vec3::new(0.992_157, 0.941_176, 0.807_843),
        alpha: 27.8974,
    },
    Preset {
        name: "chrome",
        ka: Vec3::new(0.25, 0.25, 0.25),
        kd: Vec3::new(0.4, 0.4, 0.4),
        ks: Vec3::new(0.774_597, 0.774_597, 0.774_597),
        alpha: 76.8,
    },
    Preset {
        name: "gold",
        ka: Vec3::new(0.24725, 0.1995, 0.0745),
        kd: Vec3::new(0.75164, 0.60648, 0.22648),
        ks: Vec3::new(0.628_281, 0.555_802, 0.366_065),
        alpha: 51.2,
    },
    Preset {
        name: "jade",
        ka: Vec3::new(0.135, 0.2225, 0.1575),
        kd: Vec3::new(0.54, 0.89, 0.63),
        ks: Vec3::new(0.316_228, 0.316_228, 0.316_228),
        alpha: 12.8,
    },
    Preset {
        name: "ruby",
        ka: Vec3::new(0.1745, 0.01175, 0.01175),
        kd: Vec3::new(0.61424, 0.04136, 0.04136),
        ks: Vec3::new(0.727_811, 0.626_959, 0.626_959),
        alpha: 76.8,
    },
    Preset {
        name: "pearl",
        ka: Vec3::new(0.25, 0.20725, 0.20725),
        kd: Vec3::new(1.0, 0.829, 0.829),
        ks: Vec3::new(0.296_648, 0.296_648, 0.296_648),
        alpha: 11.264,
    },
];

impl Preset {
    /// The catalog key of the preset's name (`preset_brass`).
    pub(super) fn text_key(&self) -> String {
        format!("preset_{}", self.name)
    }

    /// The coefficients as the lesson keeps them (rounded to the parameters' steps).
    fn settled(&self) -> (Vec3, Vec3, Vec3, f32) {
        (
            KA.settle(self.ka),
            KD.settle(self.kd),
            KS.settle(self.ks),
            ALPHA.settle(self.alpha),
        )
    }
}

impl Shading {
    /// The material of the sphere (and the main colour of the lesson).
    pub fn material(&self) -> Material {
        Material {
            ambient: self.ka,
            diffuse: self.kd,
            specular: self.ks,
            shininess: self.alpha,
            opacity: 1.0,
            shading: self.mode,
            grid_spacing: 0.0,
        }
    }

    /// The floor's and the cylinder's material: their own colour, a little gloss, the
    /// lesson's shading mode.
    pub(super) fn object_material(&self, object: &Object) -> Material {
        Material {
            ambient: object.diffuse * 0.2,
            diffuse: object.diffuse,
            specular: Vec3::splat(0.2),
            shininess: 16.0,
            ..self.material()
        }
    }

    /// The preset's coefficients, as the lesson keeps them.
    pub(super) fn use_preset(&mut self, preset: &Preset) {
        (self.ka, self.kd, self.ks, self.alpha) = preset.settled();
    }

    /// A preset `mat` when the coefficients are a preset's, else the four coefficients; a
    /// link may give both (each coefficient over the preset).
    pub(super) fn material_fields(&mut self, f: &mut dyn Fields) {
        let coefficients = (self.ka, self.kd, self.ks, self.alpha);
        let names: Vec<&'static str> = PRESETS.iter().map(|p| p.name).collect();
        let mut preset = PRESETS.iter().position(|p| p.settled() == coefficients);
        f.choice(MATERIAL_KEY, &names, &mut preset);
        if let Some(named) = preset.and_then(|i| PRESETS.get(i)) {
            self.use_preset(named);
        }
        f.group(&Group::read_always(preset.is_none()), &mut |f| {
            KA.visit(f, &mut self.ka);
            KD.visit(f, &mut self.kd);
            KS.visit(f, &mut self.ks);
            ALPHA.visit(f, &mut self.alpha);
        });
    }

    /// The presets' buttons, the coefficients and the shininess.
    pub(super) fn material_controls(&mut self, ui: &mut egui::Ui, t: Text) {
        ui.horizontal_wrapped(|ui| {
            for preset in &PRESETS {
                if ui.button(t.get(&preset.text_key())).clicked() {
                    self.use_preset(preset);
                }
            }
        });
        KA.drag(ui, "k_a", &mut self.ka);
        KD.drag(ui, "k_d", &mut self.kd);
        KS.drag(ui, "k_s", &mut self.ks);
        ALPHA.slider(ui, t.get("param_alpha"), &mut self.alpha);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::{looks_like_a_key, Language};
    use crate::lesson::prelude::*;

    /// The presets' names are only shown on buttons, which the notable states do not see.
    #[test]
    fn every_preset_is_named_in_both_languages() {
        let lesson = Shading::default();
        for preset in &PRESETS {
            let key = preset.text_key();
            assert!(lesson.catalog().contains(&key), "{}", preset.name);
            for lang in Language::ALL {
                assert!(!looks_like_a_key(lesson.text(lang).get(&key)), "{key}");
            }
        }
    }

    #[test]
    fn a_preset_is_written_by_name_and_a_changed_one_by_coefficients() {
        let mut lesson = Shading::default();
        assert!(lesson.load_state("mat=brass").is_empty());
        assert!(lesson.state_query().contains("mat=brass"));
        lesson.alpha = 30.0;
        let link = lesson.state_query();
        assert!(
            !link.contains("mat=") && link.contains("alpha=30"),
            "{link}"
        );
    }
}
