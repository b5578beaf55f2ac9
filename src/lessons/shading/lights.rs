//! The lights: the ambient light, the list of up to four point, directional and spot lights,
//! their link keys (`amb`, `l<i>` and its suffixes), what the renderer receives and their
//! controls.

use glam::Vec3;

use super::Shading;
use crate::i18n::Text;
use crate::lesson::fields::{Fields, Group};
use crate::lesson::params::{Choice, Flag, List, Scalar, Vector3, RGB, XYZ};
use crate::scene::{Light, Spot, MAX_LIGHTS};

/// The ambient light I_a.
pub(super) const AMBIENT: Vector3 = Vector3 {
    key: "amb",
    names: RGB,
    min: 0.0,
    max: 2.0,
    default: Vec3::splat(0.2),
    step: 0.01,
    unit: "",
};
// A light's parameters; each key is a suffix of the light's own key (`l2p`, `l2cut`).
const POSITION: Vector3 = Vector3 {
    key: "p",
    names: XYZ,
    min: -20.0,
    max: 20.0,
    default: Vec3::new(3.0, 3.5, 4.0),
    step: 0.01,
    unit: "",
};
const DIRECTION: Vector3 = Vector3 {
    key: "d",
    names: XYZ,
    min: -1.0,
    max: 1.0,
    default: Vec3::new(-0.6, 0.7, 0.4),
    step: 0.01,
    unit: "",
};
const COLOR: Vector3 = Vector3 {
    key: "c",
    names: RGB,
    min: 0.0,
    max: 2.0,
    default: Vec3::splat(0.9),
    step: 0.01,
    unit: "",
};
const ATTENUATION: Vector3 = Vector3 {
    key: "k",
    names: ["a", "b", "c"],
    min: 0.0,
    max: 2.0,
    default: Vec3::new(1.0, 0.0, 0.0),
    step: 0.001,
    unit: "",
};
const CUTOFF: Scalar = Scalar::degrees("cut", 0.0, 180.0, 25.0, 0.1);

/// A spot's cutoff from which it has no cone: OpenGL's special GL_SPOT_CUTOFF of 180°, an
/// ordinary point light whose exponent is ignored (the slider's last step and above).
pub const NO_CONE_DEG: f32 = 179.95;
const EXPONENT: Scalar = Scalar::stepped("exp", 0.0, 128.0, 8.0, 0.1);

/// Light i (0-based) is dragged by handle `HANDLE_LIGHT + i`.
pub(super) const HANDLE_LIGHT: u32 = 100;

/// Whether a light shines (`l<i>on`).
const ON: Flag = Flag::new("on", true);
/// The lights, `l1` … `l4`, each its kind's name; `l1=none` is a scene whose lights were all
/// removed (no `l…` key at all means the default light).
const LIGHTS: List = List {
    key: "l",
    max: MAX_LIGHTS,
    empty: "none",
    kinds: &["point", "dir", "spot"],
};
/// A light's kind, under the light's own key (`l2=spot`).
const KIND: Choice<LightKind> = Choice {
    key: "",
    options: &KIND_OPTIONS,
    default: LightKind::Point,
};

/// How a light shines.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightKind {
    Point,
    Directional,
    Spot,
}

/// The link names of the kinds.
const KIND_OPTIONS: [(&str, LightKind); 3] = [
    ("point", LightKind::Point),
    ("dir", LightKind::Directional),
    ("spot", LightKind::Spot),
];

impl LightKind {
    /// The catalog key of the kind's name.
    pub(super) fn text_key(self) -> &'static str {
        match self {
            LightKind::Point => "kind_point",
            LightKind::Directional => "kind_directional",
            LightKind::Spot => "kind_spot",
        }
    }

    /// Whether it has a position (and so a distance attenuation).
    pub(super) fn is_positioned(self) -> bool {
        self != LightKind::Directional
    }

    /// Whether it has a direction (towards the light, or along a spot's axis).
    fn is_directed(self) -> bool {
        self != LightKind::Point
    }
}

/// One light as the student sets it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightSetting {
    pub kind: LightKind,
    pub on: bool,
    pub position: Vec3,
    /// Towards a directional light; along a spot's axis.
    pub direction: Vec3,
    pub color: Vec3,
    pub attenuation: Vec3,
    pub cutoff_deg: f32,
    pub exponent: f32,
}

/// Why a light does not shine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightProblem {
    ZeroDirection,
}

impl LightSetting {
    /// A point light with the default values (a light before the link is read into it).
    fn default_light() -> Self {
        Self::new(LightKind::Point)
    }

    pub fn new(kind: LightKind) -> Self {
        Self {
            kind,
            on: true,
            position: match kind {
                LightKind::Spot => Vec3::new(-1.5, 3.5, 1.5),
                _ => POSITION.default,
            },
            direction: match kind {
                LightKind::Spot => Vec3::new(0.35, -1.0, -0.35),
                _ => DIRECTION.default,
            },
            color: COLOR.default,
            attenuation: ATTENUATION.default,
            cutoff_deg: CUTOFF.default,
            exponent: EXPONENT.default,
        }
    }

    /// The light's parameters, under its own key: its kind, then only the keys that kind
    /// has (a key of another kind needs that kind: `l1cut` needs `l1=spot`).
    fn fields(&mut self, f: &mut dyn Fields) {
        let mut kind = self.kind;
        KIND.visit(f, &mut kind);
        if kind != self.kind {
            *self = Self::new(kind);
        }
        let (positioned, directed) = (kind.is_positioned(), kind.is_directed());
        let spot = kind == LightKind::Spot;
        f.group(
            &Group::only_while(positioned, "", &["point", "spot"]),
            &mut |f| POSITION.visit(f, &mut self.position),
        );
        f.group(
            &Group::only_while(directed, "", &["dir", "spot"]),
            &mut |f| DIRECTION.visit(f, &mut self.direction),
        );
        COLOR.visit(f, &mut self.color);
        f.group(
            &Group::only_while(positioned, "", &["point", "spot"]),
            &mut |f| ATTENUATION.visit(f, &mut self.attenuation),
        );
        f.group(&Group::only_while(spot, "", &["spot"]), &mut |f| {
            CUTOFF.visit(f, &mut self.cutoff_deg);
            EXPONENT.visit(f, &mut self.exponent);
        });
        ON.visit(f, &mut self.on);
    }

    /// What the renderer and the reference use, or why this light cannot shine.
    pub fn to_light(&self) -> Result<Light, LightProblem> {
        let direction = self.direction.try_normalize();
        match self.kind {
            LightKind::Point => Ok(Light {
                attenuation: self.attenuation,
                ..Light::point(self.position, self.color)
            }),
            LightKind::Directional => {
                let towards = direction.ok_or(LightProblem::ZeroDirection)?;
                Ok(Light::directional(towards, self.color))
            }
            LightKind::Spot => {
                let axis = direction.ok_or(LightProblem::ZeroDirection)?;
                if self.cutoff_deg >= NO_CONE_DEG {
                    return Ok(Light {
                        attenuation: self.attenuation,
                        ..Light::point(self.position, self.color)
                    });
                }
                Ok(Light {
                    attenuation: self.attenuation,
                    spot: Some(Spot {
                        direction: axis,
                        cos_cutoff: self.cutoff_deg.to_radians().cos(),
                        exponent: self.exponent,
                    }),
                    ..Light::point(self.position, self.color)
                })
            }
        }
    }

    /// One light's controls, headed by its name and number (1-based); returns whether
    /// "remove" was clicked.
    fn controls(&mut self, ui: &mut egui::Ui, t: Text, number: usize) -> bool {
        let mut remove = false;
        ui.horizontal(|ui| {
            let name = format!("{} {number}", t.get(self.kind.text_key()));
            ui.label(egui::RichText::new(name).strong());
            ui.checkbox(&mut self.on, t.get("light_on"));
            remove = ui.button(t.get("light_remove")).clicked();
        });
        if self.kind.is_positioned() {
            POSITION.drag(ui, t.get("param_position"), &mut self.position);
        }
        if self.kind.is_directed() {
            let label = if self.kind == LightKind::Spot {
                t.get("param_axis")
            } else {
                t.get("param_towards")
            };
            DIRECTION.drag(ui, label, &mut self.direction);
        }
        COLOR.drag(ui, t.get("param_color"), &mut self.color);
        if self.kind.is_positioned() {
            ATTENUATION.drag(ui, t.get("param_attenuation"), &mut self.attenuation);
        }
        if self.kind == LightKind::Spot {
            CUTOFF.slider(ui, t.get("param_cutoff"), &mut self.cutoff_deg);
            EXPONENT.slider(ui, t.get("param_exponent"), &mut self.exponent);
        }
        remove
    }
}

impl Shading {
    /// The lights that shine (on, and well defined), as the renderer receives them.
    pub fn active_lights(&self) -> Vec<Light> {
        self.numbered_active_lights()
            .into_iter()
            .map(|(_, light)| light)
            .collect()
    }

    /// [`Self::active_lights`] with each one's number in the lights panel (1-based).
    pub(super) fn numbered_active_lights(&self) -> Vec<(usize, Light)> {
        self.lights
            .iter()
            .enumerate()
            .filter(|(_, l)| l.on)
            .filter_map(|(i, l)| Some((i + 1, l.to_light().ok()?)))
            .collect()
    }

    /// The ambient light and every light (`l1=none` when there are none).
    pub(super) fn light_fields(&mut self, f: &mut dyn Fields) {
        AMBIENT.visit(f, &mut self.ambient);
        LIGHTS.visit(
            f,
            &mut self.lights,
            LightSetting::default_light,
            LightSetting::fields,
        );
    }

    /// A light's handle was dragged: it moves there (the caller settles).
    pub(super) fn drag_light(&mut self, handle: u32, point_in_world: Vec3) {
        if let Some(light) = handle
            .checked_sub(HANDLE_LIGHT)
            .and_then(|i| self.lights.get_mut(i as usize))
        {
            light.position = point_in_world;
        }
    }

    /// The ambient light, each light's controls, and a menu to add one (while there is room).
    pub(super) fn light_controls(&mut self, ui: &mut egui::Ui, t: Text) {
        AMBIENT.drag(ui, t.get("param_ambient"), &mut self.ambient);
        let mut remove = None;
        for (i, light) in self.lights.iter_mut().enumerate() {
            ui.separator();
            if light.controls(ui, t, i + 1) {
                remove = Some(i);
            }
        }
        if let Some(i) = remove {
            self.lights.remove(i);
        }
        ui.separator();
        ui.add_enabled_ui(self.lights.len() < MAX_LIGHTS, |ui| {
            ui.menu_button(t.get("add_light"), |ui| {
                for (_, kind) in KIND_OPTIONS {
                    if ui.button(t.get(kind.text_key())).clicked() {
                        self.lights.push(LightSetting::new(kind));
                        ui.close();
                    }
                }
            });
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::prelude::*;

    #[test]
    fn a_lights_key_without_a_light_of_its_kind_says_which_kind_it_needs() {
        use crate::url_state::Warning;
        let needs = |link: &str| {
            let mut lesson = Shading::default();
            lesson
                .load_state(link)
                .into_iter()
                .map(|w| match w {
                    Warning::Needs { key, needs } => (key, needs.join("|")),
                    other => panic!("{link}: {other:?}"),
                })
                .collect::<Vec<_>>()
        };
        let pair = |k: &str, n: &str| (k.to_owned(), n.to_owned());
        assert_eq!(
            needs("l1p=0,0,5&l1k=1,0,0&l1c=1,1,1"),
            // In the order of the light's keys in a link.
            vec![
                pair("l1p", "l1=point|l1=spot"),
                pair("l1c", "l1=point|l1=dir|l1=spot"),
                pair("l1k", "l1=point|l1=spot"),
            ]
        );
        assert_eq!(
            needs("l1=dir&l1cut=30&l2=point&l2d=0,-1,0"),
            vec![pair("l1cut", "l1=spot"), pair("l2d", "l2=dir|l2=spot")]
        );
        assert!(needs("l1=point&l1p=0,0,5&l1k=1,0,0&l1c=1,1,1").is_empty());
        let text = crate::i18n::warning_text(
            crate::i18n::Language::En,
            &Warning::Needs {
                key: "l1p".into(),
                needs: vec!["l1=point".into(), "l1=spot".into()],
            },
        );
        assert!(text.contains("\"l1=point\" or \"l1=spot\""), "{text}");
    }

    #[test]
    fn no_light_key_is_the_default_light_and_no_lights_is_l1_none() {
        let mut lesson = Shading::default();
        lesson.load_state("level=1");
        assert_eq!(lesson.lights.len(), 1);
        lesson.lights.clear();
        let link = lesson.state_query();
        assert!(link.contains("l1=none"), "{link}");
        let mut reopened = Shading::default();
        assert!(reopened.load_state(&link).is_empty());
        assert!(reopened.lights.is_empty());
        assert_eq!(reopened.state_query(), link);
    }

    #[test]
    fn a_cutoff_of_180_degrees_is_a_point_light_whose_exponent_is_ignored() {
        // GL_SPOT_CUTOFF = 180° is OpenGL's "no spot": the exponent must not darken anything,
        // in any direction from the axis, behind the light included.
        let spot = |cutoff_deg: f32, exponent: f32| {
            LightSetting {
                position: Vec3::new(0.0, 3.0, 0.0),
                direction: Vec3::NEG_Y,
                cutoff_deg,
                exponent,
                ..LightSetting::new(LightKind::Spot)
            }
            .to_light()
            .expect("a light")
        };
        let point = LightSetting {
            position: Vec3::new(0.0, 3.0, 0.0),
            ..LightSetting::new(LightKind::Point)
        }
        .to_light()
        .expect("a light");
        let no_cone = spot(180.0, 40.0);
        assert!(no_cone.spot.is_none(), "{no_cone:?}");
        assert_eq!(no_cone.position, point.position);
        assert_eq!(no_cone.attenuation, point.attenuation);
        // Just under 180° it is still a (very wide) spot.
        assert!(spot(179.0, 40.0).spot.is_some());
    }
}
