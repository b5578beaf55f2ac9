//! What the four views draw: every object lit with all the terms (the main view) and with
//! each term alone (one view each), the lights (a spot's cone, a directional light's
//! parallel rays), and the picked point with its vectors n, v, l and r.

use glam::Vec3;

use super::lights::{LightKind, LightSetting, HANDLE_LIGHT};
use super::picked::PointReport;
use super::state::{mode_key, Object};
use super::Shading;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Lesson, Picture};
use crate::scene::palette::BACKGROUND_DARK;
use crate::scene::{
    Camera, Layers, Material, MeshKind, Rgba, Scene, ShadingMode, View, WORLD_VIEW,
};

/// The four pictures: the sum, and each term alone.
pub const LAYER_SUM: Layers = 1;
const LAYER_AMBIENT: Layers = 2;
const LAYER_DIFFUSE: Layers = 4;
const LAYER_SPECULAR: Layers = 8;
const LAYER_ALL_TERMS: Layers = LAYER_SUM | LAYER_AMBIENT | LAYER_DIFFUSE | LAYER_SPECULAR;
/// Markers and vectors, in the main view only.
const LAYER_MARKS: Layers = 16;

const LIGHT_ON: Rgba = Rgba::rgb(1.0, 0.9, 0.35);
const LIGHT_OFF: Rgba = Rgba::rgb(0.45, 0.45, 0.45);
const NORMAL_COLOR: Rgba = Rgba::rgb(0.4, 0.7, 1.0);
const TO_EYE_COLOR: Rgba = Rgba::rgb(0.9, 0.9, 0.9);
const TO_LIGHT_COLOR: Rgba = Rgba::rgb(1.0, 0.85, 0.3);
const REFLECTED_COLOR: Rgba = Rgba::rgb(0.95, 0.4, 0.85);
/// The segments of a spot's rim.
const RIM_SEGMENTS: usize = 32;

impl Picture for Shading {
    fn scene(&self, lang: Language) -> Scene {
        let t = self.text(lang);
        let mut scene = Scene {
            lights: self.active_lights(),
            ambient: self.ambient,
            ..Scene::default()
        };
        for object in self.objects() {
            self.add_object(&mut scene, &object);
        }
        for (i, light) in self.lights.iter().enumerate() {
            add_light(&mut scene, t, i, light);
        }
        if let Some(at) = self.picked_point() {
            self.add_picked_point(&mut scene, &at);
        }
        scene
    }

    /// The main view (the sum, with the picked point's vectors) and one view per term.
    fn views(&self, lang: Language) -> Vec<View> {
        let t = self.text(lang);
        let camera = Camera::Orbit(self.camera);
        let view = |id, title, layers| View {
            id,
            title,
            camera,
            layers,
            background: BACKGROUND_DARK,
        };
        let mode = t.get(mode_key(self.mode)).to_owned();
        vec![
            view(
                WORLD_VIEW,
                t.fill("view_sum", &[("mode", mode)]),
                LAYER_SUM | LAYER_MARKS,
            ),
            view("ambient", t.get("view_ambient").to_owned(), LAYER_AMBIENT),
            view("diffuse", t.get("view_diffuse").to_owned(), LAYER_DIFFUSE),
            view(
                "specular",
                t.get("view_specular").to_owned(),
                LAYER_SPECULAR,
            ),
        ]
    }
}

impl Shading {
    /// An object four times: lit with every term, and with one term only (in the lesson's
    /// mode, or Phong while the mode is colour only).
    fn add_object(&self, scene: &mut Scene, object: &Object) {
        let m = if matches!(object.mesh, MeshKind::Sphere { .. }) {
            self.material()
        } else {
            self.object_material(object)
        };
        let terms_mode = if self.mode == ShadingMode::Unlit {
            ShadingMode::Phong
        } else {
            self.mode
        };
        let only = |ambient: bool, diffuse: bool, specular: bool| Material {
            ambient: if ambient { m.ambient } else { Vec3::ZERO },
            diffuse: if diffuse { m.diffuse } else { Vec3::ZERO },
            specular: if specular { m.specular } else { Vec3::ZERO },
            shading: terms_mode,
            ..m
        };
        for (material, layer) in [
            (m, LAYER_SUM),
            (only(true, false, false), LAYER_AMBIENT),
            (only(false, true, false), LAYER_DIFFUSE),
            (only(false, false, true), LAYER_SPECULAR),
        ] {
            scene.mesh(object.mesh, object.world_from_object, material, layer);
        }
    }

    /// The picked point and its vectors n, v and, for every active light, l and r (numbered
    /// as in the panel when there are several).
    fn add_picked_point(&self, scene: &mut Scene, at: &PointReport) {
        let p = at.position;
        scene.point(p, Rgba::WHITE, 10.0, LAYER_MARKS).on_top = true;
        let mut vector = |direction: Vec3, color: Rgba, name: &str| {
            let tip = p + direction * 1.1;
            scene.arrow(p, tip, color, 3.0, 0.14, LAYER_MARKS);
            scene.label(tip + direction * 0.12, name, color, LAYER_MARKS);
        };
        vector(at.normal, NORMAL_COLOR, "n");
        vector(at.terms.v, TO_EYE_COLOR, "v");
        let several = at.terms.lights.len() > 1;
        let numbers = self.numbered_active_lights();
        for (share, (n, _)) in at.terms.lights.iter().zip(numbers) {
            let n = if several {
                n.to_string()
            } else {
                String::new()
            };
            vector(share.l, TO_LIGHT_COLOR, &format!("l{n}"));
            vector(share.r, REFLECTED_COLOR, &format!("r{n}"));
        }
    }
}

/// Light `i` (0-based), on or off: a draggable point with its name (and a spot's cone), or a
/// directional light's parallel rays.
fn add_light(scene: &mut Scene, t: Text, i: usize, light: &LightSetting) {
    let color = if light.on { LIGHT_ON } else { LIGHT_OFF };
    let name = format!("{}{}", t.get(light.kind.text_key()), i + 1);
    match light.kind {
        LightKind::Point | LightKind::Spot => {
            scene
                .point(light.position, color, 16.0, LAYER_ALL_TERMS | LAYER_MARKS)
                .on_top = true;
            scene.handle(
                HANDLE_LIGHT + i as u32,
                light.position,
                None,
                LAYER_ALL_TERMS,
            );
            scene.label(
                light.position + Vec3::new(0.15, 0.15, 0.0),
                name,
                color,
                LAYER_SUM,
            );
            if let (LightKind::Spot, Some(axis)) = (light.kind, light.direction.try_normalize()) {
                add_spot_cone(scene, light, axis, color);
            }
        }
        LightKind::Directional => {
            if let Some(towards) = light.direction.try_normalize() {
                add_parallel_rays(scene, towards, name, color);
            }
        }
    }
}

/// A spot's axis, and its cone's rim one unit down the axis with four lines to it.
fn add_spot_cone(scene: &mut Scene, light: &LightSetting, axis: Vec3, color: Rgba) {
    scene.arrow(
        light.position,
        light.position + axis * 1.2,
        color,
        2.0,
        0.2,
        LAYER_SUM,
    );
    let radius = light.cutoff_deg.min(85.0).to_radians().tan();
    let (u, v) = axis.any_orthonormal_pair();
    let rim = |k: usize| {
        let a = k as f32 / RIM_SEGMENTS as f32 * std::f32::consts::TAU;
        light.position + axis + (u * a.cos() + v * a.sin()) * radius
    };
    for k in 0..RIM_SEGMENTS {
        scene.line(rim(k), rim(k + 1), color.with_alpha(0.6), 1.0, LAYER_SUM);
    }
    for k in [0, 8, 16, 24] {
        scene.line(
            light.position,
            rim(k),
            color.with_alpha(0.4),
            1.0,
            LAYER_SUM,
        );
    }
}

/// A directional light: parallel rays coming from far away along −`towards`, and its name.
fn add_parallel_rays(scene: &mut Scene, towards: Vec3, name: String, color: Rgba) {
    let (u, v) = towards.any_orthonormal_pair();
    for offset in [Vec3::ZERO, u * 0.6, -u * 0.6, v * 0.6] {
        let start = towards * 4.5 + offset;
        scene.arrow(start, start - towards * 1.4, color, 2.0, 0.22, LAYER_SUM);
    }
    scene.label(towards * 4.7, name, color, LAYER_SUM);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;
    use crate::lesson::prelude::*;

    #[test]
    fn the_picked_points_vectors_carry_the_panels_light_numbers() {
        let mut lesson = Shading::default();
        let link = "l1=point&l1on=0&l2=dir&l2d=-1,1,1&l3=point&l3p=0,4,3&pick=sphere,20,30";
        assert!(lesson.load_state(link).is_empty());
        let report = lesson.report(Language::En);
        let names: Vec<&str> = report.facts.iter().map(|f| f.label.as_str()).collect();
        assert!(
            names.contains(&"l2") && names.contains(&"r3·v"),
            "{names:?}"
        );
        assert!(!names.contains(&"l1"), "light 1 is off: {names:?}");
        let scene = lesson.scene(Language::En);
        let labels: Vec<&str> = scene.labels.iter().map(|l| l.text.as_str()).collect();
        for name in ["n", "v", "l2", "r2", "l3", "r3"] {
            assert!(labels.contains(&name), "no arrow {name}: {labels:?}");
        }
        assert!(!labels.contains(&"l1"));
    }
}
