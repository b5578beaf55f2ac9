//! The lights: the ambient light, the list of up to four point, directional and spot lights,
//! their link keys (`amb`, `l<i>` and its suffixes), what the renderer receives and their
//! controls.

use glam::Vec3;

use super::Shading;
use crate::i18n::Text;
use crate::lesson::params::{Scalar, Vector3, RGB, XYZ};
use crate::scene::{Light, Spot, MAX_LIGHTS};
use crate::url_state::{Expected, StateReader, StateWriter};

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
const CUTOFF: Scalar = Scalar {
    key: "cut",
    min: 0.0,
    max: 180.0,
    default: 25.0,
    step: 0.1,
    unit: "°",
};
const EXPONENT: Scalar = Scalar {
    key: "exp",
    min: 0.0,
    max: 128.0,
    default: 8.0,
    step: 0.1,
    unit: "",
};

/// Light i (0-based) is dragged by handle `HANDLE_LIGHT + i`.
pub(super) const HANDLE_LIGHT: u32 = 100;

/// `l1=none`: the link of a scene whose lights were all removed (no `l…` key at all means
/// the default light).
const NO_LIGHT: &str = "none";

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

    /// Every parameter within its limits and on its step.
    fn settle(&mut self) {
        self.position = POSITION.settle(self.position);
        self.direction = DIRECTION.settle(self.direction);
        self.color = COLOR.settle(self.color);
        self.attenuation = ATTENUATION.settle(self.attenuation);
        self.cutoff_deg = CUTOFF.settle(self.cutoff_deg);
        self.exponent = EXPONENT.settle(self.exponent);
    }

    /// Light `index` (1-based) from the link: `None` when it is absent, `none` or of an
    /// unknown kind (that one is a warning).
    fn read(r: &mut StateReader, index: usize) -> Option<Self> {
        let prefix = format!("l{index}");
        let kind_text = r.raw(&prefix)?;
        if kind_text.trim().eq_ignore_ascii_case(NO_LIGHT) {
            return None;
        }
        let Some(kind) = KIND_OPTIONS
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(kind_text.trim()))
            .map(|(_, k)| *k)
        else {
            r.reject(
                &prefix,
                kind_text,
                Expected::OneOf(
                    KIND_OPTIONS
                        .iter()
                        .map(|(n, _)| *n)
                        .chain([NO_LIGHT])
                        .collect(),
                ),
            );
            return None;
        };
        let mut light = Self::new(kind);
        let key = |param: &str| format!("{prefix}{param}");
        light.on = r.boolean(&key("on"), true);
        let mut vec3 =
            |param: Vector3, value: Vec3| r.vec3(&key(param.key), param.min..=param.max, value);
        light.color = vec3(COLOR, light.color);
        if kind.is_positioned() {
            light.position = vec3(POSITION, light.position);
            light.attenuation = vec3(ATTENUATION, light.attenuation);
        }
        if kind.is_directed() {
            light.direction = vec3(DIRECTION, light.direction);
        }
        if kind == LightKind::Spot {
            let mut scalar =
                |param: Scalar, value: f32| r.scalar(&key(param.key), param.min..=param.max, value);
            light.cutoff_deg = scalar(CUTOFF, light.cutoff_deg);
            light.exponent = scalar(EXPONENT, light.exponent);
        }
        Some(light)
    }

    /// Writes light `index` (1-based): its kind, then only the keys that kind has.
    fn write(&self, w: &mut StateWriter, index: usize) {
        let prefix = format!("l{index}");
        let key = |param: &str| format!("{prefix}{param}");
        w.option(&prefix, &KIND_OPTIONS, &self.kind);
        if self.kind.is_positioned() {
            w.vec3(&key(POSITION.key), self.position);
        }
        if self.kind.is_directed() {
            w.vec3(&key(DIRECTION.key), self.direction);
        }
        w.vec3(&key(COLOR.key), self.color);
        if self.kind.is_positioned() {
            w.vec3(&key(ATTENUATION.key), self.attenuation);
        }
        if self.kind == LightKind::Spot {
            w.scalar(&key(CUTOFF.key), self.cutoff_deg);
            w.scalar(&key(EXPONENT.key), self.exponent);
        }
        w.boolean(&key("on"), self.on);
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

/// A light's keys that no light of the link used (`l1p=…` without `l1=point`, or `l1cut=…`
/// for a point light): each is said to need a light of a kind that has it.
fn report_keys_without_their_light(r: &mut StateReader) {
    let any_kind = [LightKind::Point, LightKind::Directional, LightKind::Spot];
    let positioned = [LightKind::Point, LightKind::Spot];
    let directed = [LightKind::Directional, LightKind::Spot];
    let spot = [LightKind::Spot];
    let params: [(&str, &[LightKind]); 7] = [
        ("on", &any_kind),
        (COLOR.key, &any_kind),
        (POSITION.key, &positioned),
        (ATTENUATION.key, &positioned),
        (DIRECTION.key, &directed),
        (CUTOFF.key, &spot),
        (EXPONENT.key, &spot),
    ];
    for index in 1..=MAX_LIGHTS {
        for (param, kinds) in params {
            let key = format!("l{index}{param}");
            if r.unused(&key) {
                let needs = KIND_OPTIONS
                    .iter()
                    .filter(|(_, kind)| kinds.contains(kind))
                    .map(|(name, _)| format!("l{index}={name}"))
                    .collect();
                r.needs(&key, needs);
            }
        }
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

    /// The ambient light and the lights from the link. No light key: the default light; any
    /// light key: exactly the lights it lists.
    pub(super) fn read_lights(&mut self, r: &mut StateReader) {
        self.ambient = AMBIENT.read(r);
        if (1..=MAX_LIGHTS).any(|i| r.has(&format!("l{i}"))) {
            self.lights = (1..=MAX_LIGHTS)
                .filter_map(|i| LightSetting::read(r, i))
                .collect();
        }
        report_keys_without_their_light(r);
    }

    /// The ambient light and every light, or `l1=none` when there are none.
    pub(super) fn write_lights(&self, w: &mut StateWriter) {
        AMBIENT.write(w, self.ambient);
        for (i, light) in self.lights.iter().enumerate() {
            light.write(w, i + 1);
        }
        if self.lights.is_empty() {
            w.choice("l1", NO_LIGHT);
        }
    }

    /// At most four lights, each within its limits.
    pub(super) fn settle_lights(&mut self) {
        self.ambient = AMBIENT.settle(self.ambient);
        self.lights.truncate(MAX_LIGHTS);
        for light in &mut self.lights {
            light.settle();
        }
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
    use crate::lesson::Lesson;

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
            vec![
                pair("l1c", "l1=point|l1=dir|l1=spot"),
                pair("l1p", "l1=point|l1=spot"),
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
}
