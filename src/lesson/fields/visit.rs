//! The `visit` of each kind of parameter: the one call a lesson's `fields` makes per
//! parameter (`D.visit(f, &mut self.d)`).

use super::{Fields, Group, ListOf, TextValue};
use crate::lesson::params::{
    Animated, Chain, Choice, Corner, Flag, Int, List, OrbitParams, Scalar, TextParam, Vector3,
    Vector4, CORNERS,
};
use crate::scene::OrbitCamera;
use glam::{Vec3, Vec4};

impl Scalar {
    /// Hands the value to a visitor (see [`Fields`]).
    pub fn visit(&self, f: &mut dyn Fields, value: &mut f32) {
        f.scalar(self, value);
    }
}

impl Vector3 {
    /// Hands the value to a visitor (see [`Fields`]).
    pub fn visit(&self, f: &mut dyn Fields, value: &mut Vec3) {
        f.vector(self, value);
    }
}

impl Vector4 {
    /// Hands the value to a visitor (see [`Fields`]).
    pub fn visit(&self, f: &mut dyn Fields, value: &mut Vec4) {
        f.vector4(self, value);
    }
}

impl Int {
    /// Hands the value to a visitor (see [`Fields`]).
    pub fn visit(&self, f: &mut dyn Fields, value: &mut usize) {
        f.int(self, value);
    }
}

impl Animated {
    /// Hands the value to a visitor (see [`Fields`]).
    pub fn visit(&self, f: &mut dyn Fields, value: &mut f32) {
        f.animated(&self.0, value);
    }
}

impl Flag {
    /// Hands the value to a visitor (see [`Fields`]).
    pub fn visit(&self, f: &mut dyn Fields, value: &mut bool) {
        f.flag(self, value);
    }
}

impl TextParam {
    /// Hands the value to a visitor (see [`Fields`]).
    pub fn visit(&self, f: &mut dyn Fields, value: &mut dyn TextValue) {
        f.text(self, value);
    }
}

impl Chain {
    /// Hands the step to a visitor (see [`Fields`]).
    pub fn visit(&self, f: &mut dyn Fields, step: &mut usize) {
        f.chain(self, step);
    }
}

impl Corner {
    /// Hands the corner to a visitor (see [`Fields`]); a corner past the eighth wraps.
    pub fn visit(&self, f: &mut dyn Fields, corner: &mut u8) {
        *corner %= 8;
        Choice {
            key: self.key,
            options: &CORNERS,
            default: self.default,
        }
        .visit(f, corner);
    }
}

impl OrbitParams {
    /// Hands the camera to a visitor (see [`Fields`]).
    pub fn visit(&self, f: &mut dyn Fields, camera: &mut OrbitCamera) {
        f.orbit(self, camera);
    }
}

impl<T: Copy + PartialEq> Choice<T> {
    /// Hands the value to a visitor (see [`Fields`]); a value with no name is not written.
    pub fn visit(&self, f: &mut dyn Fields, value: &mut T) {
        let names: Vec<&'static str> = self.options.iter().map(|(name, _)| *name).collect();
        let mut index = self.index_of(*value);
        f.choice(self.key, &names, &mut index);
        if let Some((_, chosen)) = index.and_then(|i| self.options.get(i)) {
            *value = *chosen;
        }
    }
}

impl List {
    /// Hands the items to a visitor (see [`Fields`]): `fields` lists one item's parameters,
    /// `new` makes a default one.
    pub fn visit<T>(
        &self,
        f: &mut dyn Fields,
        items: &mut Vec<T>,
        new: fn() -> T,
        fields: fn(&mut T, &mut dyn Fields),
    ) {
        f.list(self, &mut ListOf { items, new, fields });
    }
}

impl OrbitParams {
    /// The yaw, pitch and distance as the link keys them, with the camera's values (the
    /// camera is made again from them, looking at the target).
    pub fn visit_parts(&self, f: &mut dyn Fields, camera: &mut OrbitCamera) {
        self.yaw().visit(f, &mut camera.yaw_deg);
        self.pitch().visit(f, &mut camera.pitch_deg);
        self.dist().visit(f, &mut camera.distance);
        *camera = OrbitCamera::new(
            self.target,
            camera.yaw_deg,
            camera.pitch_deg,
            camera.distance,
        );
    }
}
/// Parameters that are in the link only while `on` (a term of the field that is switched
/// on): the switch, then the value kept while off, which the link still reads.
pub fn optional<T>(
    f: &mut dyn Fields,
    switch: &Flag,
    value: &mut Option<T>,
    off: T,
    inner: impl Fn(&mut dyn Fields, &mut T),
) {
    let mut on = value.is_some();
    switch.visit(f, &mut on);
    let mut kept = value.take().unwrap_or(off);
    f.group(&Group::read_always(on), &mut |f| inner(f, &mut kept));
    *value = on.then_some(kept);
}
