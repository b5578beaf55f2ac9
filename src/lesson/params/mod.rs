//! Parameters with a link key, limits, a step, a unit and a default — one description
//! shared by the link reader/writer, the settling and the on-screen control, so they never
//! disagree. A lesson hands each description with its value to a visitor in
//! `State::fields` (`D.visit(f, &mut self.d)`, the `visit` methods are in
//! `lesson::fields`).

use glam::Vec3;

use crate::i18n::{tr, Language, Text};
use crate::report::ChainEntry;
use crate::scene::OrbitCamera;

use crate::url_state::{decimals_for as decimals, format_number, snap, StateReader, StateWriter};

mod vector4;
pub use self::vector4::Vector4;

/// A number parameter.
#[derive(Clone, Copy, Debug)]
pub struct Scalar {
    pub key: &'static str,
    pub min: f32,
    pub max: f32,
    pub default: f32,
    /// Values are rounded to this step (so links stay short and exact).
    pub step: f32,
    /// Shown after the number (e.g. `°`, ` u`).
    pub unit: &'static str,
}

/// Says so in the link's warnings when a value read from a link was moved to a step.
fn note_rounding(reader: &mut StateReader, key: &str, read: &[f32], used: &[f32], step: f32) {
    if read != used {
        let text = |values: &[f32]| {
            values
                .iter()
                .map(|v| format_number(*v))
                .collect::<Vec<_>>()
                .join(",")
        };
        reader.rounded(key, text(read), text(used), step);
    }
}

impl Scalar {
    /// A unitless number moving in steps of 0.01 (a plane, a distance, a fraction).
    pub const fn hundredths(key: &'static str, min: f32, max: f32, default: f32) -> Self {
        Self::stepped(key, min, max, default, 0.01)
    }

    /// A unitless number moving in steps of `step`.
    pub const fn stepped(key: &'static str, min: f32, max: f32, default: f32, step: f32) -> Self {
        Self {
            key,
            min,
            max,
            default,
            step,
            unit: "",
        }
    }

    /// An angle in degrees moving in steps of `step`.
    pub const fn degrees(key: &'static str, min: f32, max: f32, default: f32, step: f32) -> Self {
        Self {
            unit: "°",
            ..Self::stepped(key, min, max, default, step)
        }
    }

    /// Writes the value as the link keeps it: on a step, so it reads back without rounding.
    pub fn write(&self, writer: &mut StateWriter, value: f32) {
        writer.scalar(self.key, self.settle(value));
    }

    /// The value in the link, falling back to `fallback` (the current value) when the key
    /// is absent or unusable; a value between steps is rounded and said to be.
    pub fn read_or(&self, reader: &mut StateReader, fallback: f32) -> f32 {
        self.read_at(reader, self.key, fallback)
    }

    /// [`Scalar::read_or`] under `key` (the parameter's key inside an item: `l2cut`).
    pub fn read_at(&self, reader: &mut StateReader, key: &str, fallback: f32) -> f32 {
        let read = reader.scalar(key, self.min..=self.max, fallback);
        let used = self.settle(read);
        if read != fallback {
            note_rounding(reader, key, &[read], &[used], self.step);
        }
        used
    }

    /// Clamped to the limits and rounded to the step; a non-finite value becomes the default.
    pub fn settle(&self, value: f32) -> f32 {
        snap(self.limit(value), self.step)
    }

    /// Clamped to the limits but not rounded (for values that move by less than a step, such
    /// as an animation's); a non-finite value becomes the default.
    pub fn limit(&self, value: f32) -> f32 {
        if value.is_finite() {
            value.clamp(self.min, self.max)
        } else {
            self.default
        }
    }

    /// A slider with a text field; returns whether the value changed.
    pub fn slider(&self, ui: &mut egui::Ui, label: &str, value: &mut f32) -> bool {
        let response = ui.add(
            egui::Slider::new(value, self.min..=self.max)
                .text(label)
                .suffix(self.unit)
                .step_by(f64::from(self.step))
                .max_decimals(decimals(self.step))
                .clamping(egui::SliderClamping::Always),
        );
        *value = self.settle(*value);
        response.changed()
    }
}

/// Component names of a point or direction.
pub const XYZ: [&str; 3] = ["x", "y", "z"];
/// Component names of a colour or colour coefficient.
pub const RGB: [&str; 3] = ["r", "g", "b"];

/// A point, vector or colour parameter, written `x,y,z` in links.
#[derive(Clone, Copy, Debug)]
pub struct Vector3 {
    pub key: &'static str,
    /// What the three components are called on screen.
    pub names: [&'static str; 3],
    pub min: f32,
    pub max: f32,
    pub default: Vec3,
    pub step: f32,
    pub unit: &'static str,
}

impl Vector3 {
    /// Writes the value as the link keeps it: on a step, so it reads back without rounding.
    pub fn write(&self, writer: &mut StateWriter, value: Vec3) {
        writer.vec3(self.key, self.settle(value));
    }

    /// The value in the link, falling back to `fallback` (see [`Scalar::read_or`]).
    pub fn read_or(&self, reader: &mut StateReader, fallback: Vec3) -> Vec3 {
        self.read_at(reader, self.key, fallback)
    }

    /// [`Vector3::read_or`] under `key` (the parameter's key inside an item: `l2p`).
    pub fn read_at(&self, reader: &mut StateReader, key: &str, fallback: Vec3) -> Vec3 {
        let read = reader.vec3(key, self.min..=self.max, fallback);
        let used = self.settle(read);
        if read != fallback {
            note_rounding(reader, key, &read.to_array(), &used.to_array(), self.step);
        }
        used
    }

    pub fn settle(&self, value: Vec3) -> Vec3 {
        let component = |v: f32, default: f32| {
            if v.is_finite() {
                snap(v.clamp(self.min, self.max), self.step)
            } else {
                default
            }
        };
        Vec3::new(
            component(value.x, self.default.x),
            component(value.y, self.default.y),
            component(value.z, self.default.z),
        )
    }

    /// How far a drag value moves per point of drag: the whole range in 400 points (so a
    /// 30-point drag of a −10…10 coordinate moves 1.5, not 6), never less than one step.
    pub fn drag_speed(&self) -> f64 {
        f64::from(((self.max - self.min) / DRAG_POINTS_FOR_RANGE).max(self.step))
    }

    /// Three drag values (x, y, z) after a label; returns whether the value changed.
    pub fn drag(&self, ui: &mut egui::Ui, label: &str, value: &mut Vec3) -> bool {
        let mut changed = false;
        ui.horizontal(|ui| {
            let label_response = ui.label(label);
            let [a, b, c] = self.names;
            for (name, component) in [(a, &mut value.x), (b, &mut value.y), (c, &mut value.z)] {
                let response = ui
                    .add(
                        egui::DragValue::new(component)
                            .range(self.min..=self.max)
                            .speed(self.drag_speed())
                            .max_decimals(decimals(self.step))
                            .prefix(format!("{name} "))
                            .suffix(self.unit),
                    )
                    .labelled_by(label_response.id);
                changed |= response.changed();
            }
        });
        *value = self.settle(*value);
        changed
    }
}

/// Points of drag that take a drag value across its whole range.
pub const DRAG_POINTS_FOR_RANGE: f32 = 400.0;

/// A whole-number parameter (a count, a level, a row): read, written and shown as an
/// integer, with an integer slider — never a float slider with casts.
#[derive(Clone, Copy, Debug)]
pub struct Int {
    pub key: &'static str,
    pub min: usize,
    pub max: usize,
    pub default: usize,
}

impl Int {
    /// The value in the link, falling back to `fallback` (the current value).
    pub fn read_or(&self, reader: &mut StateReader, fallback: usize) -> usize {
        self.read_at(reader, self.key, fallback)
    }

    /// [`Int::read_or`] under `key`.
    pub fn read_at(&self, reader: &mut StateReader, key: &str, fallback: usize) -> usize {
        let as_i32 = |v: usize| i32::try_from(v).unwrap_or(i32::MAX);
        let read = reader.int(key, as_i32(self.min)..=as_i32(self.max), as_i32(fallback));
        self.settle(usize::try_from(read).unwrap_or(fallback))
    }

    pub fn write(&self, writer: &mut StateWriter, value: usize) {
        writer.int(
            self.key,
            i32::try_from(self.settle(value)).unwrap_or(i32::MAX),
        );
    }

    /// Within the limits.
    pub fn settle(&self, value: usize) -> usize {
        value.clamp(self.min, self.max)
    }

    /// An integer slider; returns whether the value changed.
    pub fn slider(&self, ui: &mut egui::Ui, label: &str, value: &mut usize) -> bool {
        let response = ui.add(
            egui::Slider::new(value, self.min..=self.max)
                .text(label)
                .integer()
                .clamping(egui::SliderClamping::Always),
        );
        *value = self.settle(*value);
        response.changed()
    }
}

/// A number that an animation moves by less than its step (the car's wheel angle): settled
/// within its limits but not rounded; the link still rounds it.
#[derive(Clone, Copy, Debug)]
pub struct Animated(pub Scalar);

/// A switch, written `1` or `0` in links (`true`/`false`, `on`/`off`, `yes`/`no` are read).
#[derive(Clone, Copy, Debug)]
pub struct Flag {
    pub key: &'static str,
    pub default: bool,
}

impl Flag {
    /// A switch under link key `key`.
    pub const fn new(key: &'static str, default: bool) -> Self {
        Self { key, default }
    }

    /// A checkbox; returns whether the value changed.
    pub fn checkbox(&self, ui: &mut egui::Ui, label: &str, value: &mut bool) -> bool {
        ui.checkbox(value, label).changed()
    }
}

/// One of a fixed set of named values (`mode=phong`, `int=rk4`).
#[derive(Clone, Copy, Debug)]
pub struct Choice<T: 'static> {
    pub key: &'static str,
    /// Each value with its name in links, in the order the controls offer them.
    pub options: &'static [(&'static str, T)],
    pub default: T,
}

impl<T: Copy + PartialEq> Choice<T> {
    /// Where `value` is among the options.
    pub fn index_of(&self, value: T) -> Option<usize> {
        self.options.iter().position(|(_, v)| *v == value)
    }

    /// The link name of `value`, if it has one.
    pub fn name_of(&self, value: T) -> Option<&'static str> {
        self.options
            .iter()
            .find(|(_, v)| *v == value)
            .map(|(name, _)| *name)
    }
}

/// A value with a shape of its own, written as one text (`pick=sphere,25,30`, a row of the
/// instance table): the value parses, formats and settles itself ([`TextValue`]).
#[derive(Clone, Copy, Debug)]
pub struct TextParam {
    pub key: &'static str,
}

/// A numbered list of items (`l1` … `l4`, `i1` … `i8`): item k's keys start with `key` and
/// k; its own key (the item's head, key `""` inside it) says whether item k is there. No
/// head in a link keeps the default list; `<key>1=<empty>` writes an empty one.
#[derive(Clone, Copy, Debug)]
pub struct List {
    pub key: &'static str,
    pub max: usize,
    /// The head's value of an empty list (`none`).
    pub empty: &'static str,
    /// The head's values that make an item (for a key whose item is missing: `l3p` needs
    /// `l3=point`); empty where the head is a [`TextParam`].
    pub kinds: &'static [&'static str],
}

/// A chain's step: how many of its factors are applied (0 = none; `steps` = all, including
/// the division where the chain has one). `id` names the chain for the stepper, `key` is the
/// link key, and the catalog has one caption per step, `step_0` … `step_<steps>`.
#[derive(Clone, Copy, Debug)]
pub struct Chain {
    pub id: &'static str,
    pub key: &'static str,
    pub steps: usize,
    pub default: usize,
}

impl Chain {
    /// Chain `id` of `steps` steps under the link key `step`, at `default` unless a link
    /// says otherwise.
    pub const fn new(id: &'static str, steps: usize, default: usize) -> Self {
        Self {
            id,
            key: "step",
            steps,
            default,
        }
    }

    /// At most `steps`.
    pub fn settle(&self, step: usize) -> usize {
        step.min(self.steps)
    }

    /// One caption per step, from the catalog's `step_0` … `step_<steps>`.
    pub fn captions(&self, text: Text) -> Vec<String> {
        (0..=self.steps)
            .map(|k| text.get(&format!("step_{k}")).to_owned())
            .collect()
    }

    /// The report's entry for this chain at `step`: `factors` are the matrix ids, left to
    /// right as written, applied to the vertex `vertex_name`.
    pub fn entry(
        &self,
        text: Text,
        step: usize,
        factors: &[&str],
        vertex_name: impl Into<String>,
    ) -> ChainEntry {
        ChainEntry {
            id: self.id.to_owned(),
            name: text.get("chain_name").to_owned(),
            factors: factors.iter().map(|f| (*f).to_owned()).collect(),
            divide: self.steps > factors.len(),
            step: self.settle(step),
            vertex_name: vertex_name.into(),
            captions: self.captions(text),
        }
    }

    /// The step as a whole-number parameter (how links read and write it).
    pub fn as_int(&self) -> Int {
        Int {
            key: self.key,
            min: 0,
            max: self.steps,
            default: self.default,
        }
    }
}

/// Link names of a box's eight corners (`c1` … `c8`, numbered as
/// [`crate::scene::mesh::cube_corners`] orders them), for the `track` key.
pub const CORNERS: [(&str, u8); 8] = [
    ("c1", 0),
    ("c2", 1),
    ("c3", 2),
    ("c4", 3),
    ("c5", 4),
    ("c6", 5),
    ("c7", 6),
    ("c8", 7),
];

/// The link name of corner `index` (0-based; wraps at 8).
pub fn corner_name(index: u8) -> &'static str {
    CORNERS[usize::from(index) % CORNERS.len()].0
}

/// The followed cube corner under link key `track`: `c1` … `c8`.
#[derive(Clone, Copy, Debug)]
pub struct Corner {
    pub key: &'static str,
    /// 0-based.
    pub default: u8,
}

impl Corner {
    /// The followed corner under the link key `track`, `default` (0-based) unless a link
    /// says otherwise.
    pub const fn tracked(default: u8) -> Self {
        Self {
            key: "track",
            default,
        }
    }
}

/// The clickable, draggable corners of a box: corner i (0-based, in
/// [`crate::scene::mesh::cube_corners`] order) has handle `first + i`.
#[derive(Clone, Copy, Debug)]
pub struct CornerHandles {
    pub first: u32,
}

impl CornerHandles {
    /// The handle of corner `index`.
    pub fn handle(self, index: usize) -> u32 {
        self.first + (index % 8) as u32
    }

    /// Which corner `handle` is, if it is one of these.
    pub fn corner(self, handle: u32) -> Option<u8> {
        handle
            .checked_sub(self.first)
            .filter(|i| *i < 8)
            .map(|i| i as u8)
    }

    /// Dragging a corner moves the whole box: the offset that takes the dragged corner
    /// (of `corners`) to `point`, or `None` when `handle` is not a corner.
    pub fn drag_offset(self, handle: u32, point: Vec3, corners: &[Vec3; 8]) -> Option<Vec3> {
        self.corner(handle).map(|i| point - corners[usize::from(i)])
    }
}

/// An orbit camera's link keys (`yaw`, `pitch`, `dist`), limits, defaults and controls.
#[derive(Clone, Copy, Debug)]
pub struct OrbitParams {
    pub target: Vec3,
    pub yaw_deg: f32,
    pub pitch_deg: f32,
    pub distance: f32,
    pub min_distance: f32,
    /// The views the student turns with this camera (none listed: every view).
    pub views: &'static [&'static str],
}

impl OrbitParams {
    /// The world view's camera ([`WORLD_VIEW`](crate::scene::WORLD_VIEW)) around `target`,
    /// at least one unit away from it.
    pub const fn world(target: Vec3, yaw_deg: f32, pitch_deg: f32, distance: f32) -> Self {
        Self {
            target,
            yaw_deg,
            pitch_deg,
            distance,
            min_distance: 1.0,
            views: &[crate::scene::WORLD_VIEW],
        }
    }

    /// Whether turning `view` turns this camera.
    pub fn turns_with(&self, view: &str) -> bool {
        self.views.is_empty() || self.views.contains(&view)
    }

    /// The yaw as a parameter (`yaw`, degrees).
    pub fn yaw(&self) -> Scalar {
        Scalar {
            key: "yaw",
            min: -180.0,
            max: 180.0,
            default: self.yaw_deg,
            step: 0.1,
            unit: "°",
        }
    }

    /// The pitch as a parameter (`pitch`, degrees).
    pub fn pitch(&self) -> Scalar {
        let max = OrbitCamera::MAX_PITCH_DEG;
        Scalar {
            key: "pitch",
            min: -max,
            max,
            default: self.pitch_deg,
            step: 0.1,
            unit: "°",
        }
    }

    /// The distance as a parameter (`dist`).
    pub fn dist(&self) -> Scalar {
        Scalar {
            key: "dist",
            min: self.min_distance,
            max: OrbitCamera::MAX_DISTANCE,
            default: self.distance,
            step: 0.01,
            unit: "",
        }
    }

    /// The camera in its default pose.
    pub fn default_camera(&self) -> OrbitCamera {
        OrbitCamera::new(self.target, self.yaw_deg, self.pitch_deg, self.distance)
    }

    /// Within the limits and rounded, looking at the lesson's target.
    pub fn settle(&self, camera: OrbitCamera) -> OrbitCamera {
        OrbitCamera::new(
            self.target,
            self.yaw().settle(camera.yaw_deg),
            self.pitch().settle(camera.pitch_deg),
            self.dist().settle(camera.distance),
        )
    }

    /// Sliders for the camera, folded away, with a reset button.
    pub fn ui(&self, ui: &mut egui::Ui, lang: Language, camera: &mut OrbitCamera) {
        egui::CollapsingHeader::new(tr(lang, "camera"))
            .id_salt("lesson_camera")
            .show(ui, |ui| {
                self.yaw()
                    .slider(ui, tr(lang, "param_yaw"), &mut camera.yaw_deg);
                self.pitch()
                    .slider(ui, tr(lang, "param_pitch"), &mut camera.pitch_deg);
                self.dist()
                    .slider(ui, tr(lang, "param_dist"), &mut camera.distance);
                if ui.button(tr(lang, "camera_reset")).clicked() {
                    *camera = self.default_camera();
                }
            });
        *camera = self.settle(*camera);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const D: Scalar = Scalar::hundredths("d", -10.0, 10.0, -2.0);

    #[test]
    fn a_drag_value_crosses_its_range_in_400_points() {
        let p = Vector3 {
            key: "p",
            names: ["x", "y", "z"],
            min: -10.0,
            max: 10.0,
            default: Vec3::ZERO,
            step: 0.01,
            unit: "",
        };
        // The issue's case: a 30-point drag of a −10…10 coordinate.
        assert!(
            (p.drag_speed() * 30.0 - 1.5).abs() < 1e-6,
            "{}",
            p.drag_speed()
        );
        let coarse = Vector3 { step: 1.0, ..p };
        assert!(
            (coarse.drag_speed() - 1.0).abs() < 1e-9,
            "never below one step"
        );
    }

    #[test]
    fn settle_clamps_rounds_and_rejects_nan() {
        assert_eq!(D.settle(12.0), 10.0);
        assert_eq!(D.settle(-1.23456), -1.23);
        assert_eq!(D.settle(f32::NAN), -2.0);
        let mut r = StateReader::new("d=2.71828");
        assert_eq!(D.read_or(&mut r, D.default), 2.72);
    }

    #[test]
    fn a_value_between_steps_is_rounded_and_said_to_be() {
        let mut r = StateReader::new("d=-2.345");
        assert_eq!(D.read_or(&mut r, D.default), -2.35);
        assert_eq!(
            r.finish(),
            vec![crate::url_state::Warning::Rounded {
                key: "d".into(),
                value: "-2.345".into(),
                used: "-2.35".into(),
                step: 0.01,
            }]
        );
        // On a step (however written), or absent: nothing to say.
        for link in ["d=-2.35", "d=-2.350", "d=3", ""] {
            let mut r = StateReader::new(link);
            D.read_or(&mut r, D.default);
            assert!(r.finish().is_empty(), "{link}");
        }
        const P: Vector3 = Vector3 {
            key: "p",
            names: XYZ,
            min: -10.0,
            max: 10.0,
            default: Vec3::ZERO,
            step: 0.1,
            unit: "",
        };
        let mut r = StateReader::new("p=1,0.25,-3");
        assert_eq!(P.read_or(&mut r, P.default), Vec3::new(1.0, 0.3, -3.0));
        assert!(matches!(
            r.finish().as_slice(),
            [crate::url_state::Warning::Rounded { used, .. }] if used == "1,0.3,-3"
        ));
    }
}
