//! One number of the state changed by its link key: what the Code panel does when a student
//! drags or types a number in the code (see [`crate::code`]).
//!
//! A visitor over the one list finds the parameter by its key, clamps the number to the
//! parameter's own limits and sets it; then the state's link is read back, as any link is,
//! so everything that follows from the parameters follows. No parameter is written twice.

use glam::{Vec3, Vec4};

use super::{Fields, Group, Items, State, TextValue};
use crate::lesson::params::{Flag, Int, List, Scalar, TextParam, Vector3, Vector4};
use crate::url_state::{pairs, Warning};

/// A number's limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    pub min: f64,
    pub max: f64,
}

/// Finds one key's component: its limits, and sets it when asked.
struct Finder<'a> {
    key: &'a str,
    component: usize,
    prefix: String,
    found: Option<Limits>,
    /// The value to set, taken when the key is found.
    set: Option<f64>,
    /// The key is a text parameter's (a table row): no limits, set through the link.
    text: bool,
}

impl Finder<'_> {
    fn is_key(&self, key: &str) -> bool {
        self.found.is_none() && format!("{}{key}", self.prefix) == self.key
    }

    /// At the key: its limits, and `value` (the component) set within them.
    fn at(&mut self, key: &str, limits: Option<Limits>, value: &mut f32) {
        if !self.is_key(key) {
            return;
        }
        self.found = limits;
        if let (Some(l), Some(v)) = (limits, self.set.take()) {
            *value = v.clamp(l.min, l.max) as f32;
        }
    }
}

fn limits_of(min: f32, max: f32) -> Limits {
    Limits {
        min: min.into(),
        max: max.into(),
    }
}

impl Fields for Finder<'_> {
    fn scalar(&mut self, param: &Scalar, value: &mut f32) {
        self.at(param.key, Some(limits_of(param.min, param.max)), value);
    }

    fn vector(&mut self, param: &Vector3, value: &mut Vec3) {
        if let Some(c) = value.as_mut().get_mut(self.component) {
            let limits = limits_of(param.min, param.max);
            self.at(param.key, Some(limits), c);
        }
    }

    fn vector4(&mut self, param: &Vector4, value: &mut Vec4) {
        let i = self.component;
        if let Some(c) = value.as_mut().get_mut(i) {
            let limits = limits_of(param.min[i], param.max[i]);
            self.at(param.key, Some(limits), c);
        }
    }

    fn int(&mut self, param: &Int, value: &mut usize) {
        if !self.is_key(param.key) {
            return;
        }
        let limits = Limits {
            min: param.min as f64,
            max: param.max as f64,
        };
        self.found = Some(limits);
        if let Some(v) = self.set.take() {
            *value = v.round().clamp(limits.min, limits.max) as usize;
        }
    }

    fn flag(&mut self, _param: &Flag, _value: &mut bool) {}
    fn choice(&mut self, _key: &'static str, _names: &[&'static str], _index: &mut Option<usize>) {}

    fn text(&mut self, param: &TextParam, _value: &mut dyn TextValue) {
        if self.is_key(param.key) {
            self.text = true;
        }
    }

    fn group(&mut self, _group: &Group, inner: &mut dyn FnMut(&mut dyn Fields)) {
        inner(self);
    }

    fn list(&mut self, list: &List, items: &mut dyn Items) {
        let outer = self.prefix.clone();
        for index in 0..items.len() {
            self.prefix = format!("{outer}{}{}", list.key, index + 1);
            items.item_fields(index, self);
        }
        self.prefix = outer;
    }

    fn as_dyn(&mut self) -> &mut dyn Fields {
        self
    }
}

fn finder(key: &str, component: Option<usize>, set: Option<f64>) -> Finder<'_> {
    Finder {
        key,
        component: component.unwrap_or(0),
        prefix: String::new(),
        found: None,
        set,
        text: false,
    }
}

/// The limits of `key`'s `component` (0 for a scalar) as its parameter describes them;
/// `None` for a key no number parameter has (a table row's text, say).
pub fn limits(
    target: &mut (impl State + ?Sized),
    key: &str,
    component: Option<usize>,
) -> Option<Limits> {
    let mut finder = finder(key, component, None);
    target.fields(&mut finder);
    finder.found
}

/// Sets `key`'s `component` (the whole value when `None`) to `value`, within the
/// parameter's limits, and reads the state's link back as a link is read (so everything
/// that follows from the parameters follows). A table row's entry (a comma list of a text
/// parameter) is changed in the link itself. A key the state does not have, or a value
/// that is not a number, changes nothing and is said so.
pub fn set_number(
    target: &mut (impl State + ?Sized),
    key: &str,
    component: Option<usize>,
    value: f64,
) -> Vec<Warning> {
    let unknown = || {
        vec![Warning::UnknownKey {
            key: key.to_owned(),
            suggestion: None,
        }]
    };
    if !value.is_finite() {
        return unknown();
    }
    let mut finder = finder(key, component, Some(value));
    target.fields(&mut finder);
    let query = target.state_query();
    if finder.found.is_some() {
        return target.load_state(&query);
    }
    if !finder.text {
        return unknown();
    }
    let pieces: Vec<String> = pairs(&query)
        .into_iter()
        .map(|piece| {
            if piece.key != key {
                return piece.raw;
            }
            let text = crate::code::listing::literal(value, 6);
            let value = match component {
                None => text,
                Some(c) => {
                    let mut entries: Vec<String> =
                        piece.value.split(',').map(str::to_owned).collect();
                    if let Some(entry) = entries.get_mut(c) {
                        *entry = text;
                    }
                    entries.join(",")
                }
            };
            format!("{key}={value}")
        })
        .collect();
    target.load_state(&pieces.join("&"))
}
