//! The visitors: reading a link, writing it, settling, listing the keys, and setting one
//! chain's step or one view's camera.

use glam::{Vec3, Vec4};

use super::{Fields, Group, Items, Key, TextValue};
use crate::lesson::params::{
    Chain, Flag, Int, List, OrbitParams, Scalar, TextParam, Vector3, Vector4,
};
use crate::scene::OrbitCamera;
use crate::url_state::{Expected, StateReader, StateWriter};

/// The key of `key` inside the items being visited (`l2` + `p`).
fn full_key(prefix: &str, key: &str) -> String {
    format!("{prefix}{key}")
}

/// Reads a link: each parameter from its key, falling back to its current value.
pub(super) struct Reader {
    pub(super) link: StateReader,
    pub(super) prefix: String,
}

impl Reader {
    /// Says that every key of `inner` in the link needs what `group` names (the group is
    /// not read).
    fn needs(&mut self, group: &Group, inner: &mut dyn FnMut(&mut dyn Fields)) {
        let mut lister = Lister {
            prefix: self.prefix.clone(),
            ..Lister::default()
        };
        lister.needs.push(needs_of(&self.prefix, group));
        inner(&mut lister);
        for key in lister.keys {
            if self.link.unused(&key.key) {
                self.link.needs(&key.key, key.needs);
            }
        }
    }

    fn in_item(&mut self, prefix: String, visit: impl FnOnce(&mut Self)) {
        let outer = std::mem::replace(&mut self.prefix, prefix);
        visit(self);
        self.prefix = outer;
    }
}

fn needs_of(prefix: &str, group: &Group) -> Vec<String> {
    group
        .needs_values
        .iter()
        .map(|value| format!("{}={value}", full_key(prefix, group.needs_key)))
        .collect()
}

impl Fields for Reader {
    fn scalar(&mut self, param: &Scalar, value: &mut f32) {
        let key = full_key(&self.prefix, param.key);
        *value = param.read_at(&mut self.link, &key, *value);
    }

    fn vector(&mut self, param: &Vector3, value: &mut Vec3) {
        let key = full_key(&self.prefix, param.key);
        *value = param.read_at(&mut self.link, &key, *value);
    }

    fn vector4(&mut self, param: &Vector4, value: &mut Vec4) {
        let key = full_key(&self.prefix, param.key);
        *value = param.read_at(&mut self.link, &key, *value);
    }

    fn int(&mut self, param: &Int, value: &mut usize) {
        let key = full_key(&self.prefix, param.key);
        *value = param.read_at(&mut self.link, &key, *value);
    }

    fn flag(&mut self, param: &Flag, value: &mut bool) {
        let key = full_key(&self.prefix, param.key);
        *value = self.link.boolean(&key, *value);
    }

    fn choice(&mut self, key: &'static str, names: &[&'static str], index: &mut Option<usize>) {
        let key = full_key(&self.prefix, key);
        if let Some(found) = self.link.name(&key, names) {
            *index = Some(found);
        }
    }

    fn text(&mut self, param: &TextParam, value: &mut dyn TextValue) {
        let key = full_key(&self.prefix, param.key);
        if let Some(text) = self.link.raw(&key) {
            if let Err(expected) = value.parse(&text) {
                self.link.reject(&key, text, expected);
            }
        }
    }

    fn group(&mut self, group: &Group, inner: &mut dyn FnMut(&mut dyn Fields)) {
        if group.written || group.read_always {
            inner(self);
        } else {
            self.needs(group, inner);
        }
    }

    fn list(&mut self, list: &List, items: &mut dyn Items) {
        let head = |k: usize| full_key(&self.prefix, &format!("{}{k}", list.key));
        let heads: Vec<String> = (1..=list.max).map(head).collect();
        let listed = heads.iter().any(|h| self.link.has(h));
        if listed {
            items.clear();
        }
        for head in heads {
            if listed {
                self.link.ask(&head);
            }
            let value = self.link.peek(&head).map(str::to_owned);
            let is = |name: &str| {
                value
                    .as_deref()
                    .is_some_and(|v| v.trim().eq_ignore_ascii_case(name))
            };
            let known_kind = list.kinds.is_empty() || list.kinds.iter().any(|kind| is(kind));
            let here = listed && value.is_some() && !is(list.empty) && known_kind;
            if !here {
                if let (Some(text), true) = (value.clone(), listed) {
                    // `l1=none` is an empty list, said so on purpose; `l1=laser` is no
                    // kind of item.
                    self.link.raw(&head);
                    if !is(list.empty) {
                        let mut expected = list.kinds.to_vec();
                        expected.push(list.empty);
                        self.link.reject(&head, text, Expected::OneOf(expected));
                    }
                }
                // An item that is not there: its keys need its head.
                let group = Group::only_while(false, "", list.kinds);
                self.in_item(head, |reader| {
                    reader.needs(&group, &mut |f| items.default_fields(f));
                });
                continue;
            }
            items.push_default();
            let index = items.len() - 1;
            let before = self.link.warning_count();
            self.in_item(head.clone(), |reader| items.item_fields(index, reader));
            if self.link.warned_about(&head, before) {
                // An item whose head could not be read is left out (said so).
                items.pop();
            }
        }
    }

    fn as_dyn(&mut self) -> &mut dyn Fields {
        self
    }
}

/// Writes the link: every parameter, on its step.
pub(super) struct Writer {
    pub(super) link: StateWriter,
    pub(super) prefix: String,
}

impl Fields for Writer {
    fn scalar(&mut self, param: &Scalar, value: &mut f32) {
        self.link
            .scalar(&full_key(&self.prefix, param.key), param.settle(*value));
    }

    fn vector(&mut self, param: &Vector3, value: &mut Vec3) {
        self.link
            .vec3(&full_key(&self.prefix, param.key), param.settle(*value));
    }

    fn vector4(&mut self, param: &Vector4, value: &mut Vec4) {
        self.link.vec4(
            &full_key(&self.prefix, param.key),
            param.settle(*value),
            param.implied_w,
        );
    }

    fn int(&mut self, param: &Int, value: &mut usize) {
        let value = i32::try_from(param.settle(*value)).unwrap_or(i32::MAX);
        self.link.int(&full_key(&self.prefix, param.key), value);
    }

    fn flag(&mut self, param: &Flag, value: &mut bool) {
        self.link
            .boolean(&full_key(&self.prefix, param.key), *value);
    }

    fn choice(&mut self, key: &'static str, names: &[&'static str], index: &mut Option<usize>) {
        if let Some(name) = index.and_then(|i| names.get(i)) {
            self.link.choice(&full_key(&self.prefix, key), name);
        }
    }

    fn text(&mut self, param: &TextParam, value: &mut dyn TextValue) {
        self.link
            .choice(&full_key(&self.prefix, param.key), &value.format());
    }

    fn group(&mut self, group: &Group, inner: &mut dyn FnMut(&mut dyn Fields)) {
        if group.written {
            inner(self);
        }
    }

    fn list(&mut self, list: &List, items: &mut dyn Items) {
        let outer = self.prefix.clone();
        for index in 0..items.len().min(list.max) {
            self.prefix = full_key(&outer, &format!("{}{}", list.key, index + 1));
            items.item_fields(index, self);
        }
        self.prefix = outer;
        if items.is_empty() {
            self.link.choice(
                &full_key(&self.prefix, &format!("{}1", list.key)),
                list.empty,
            );
        }
    }

    fn as_dyn(&mut self) -> &mut dyn Fields {
        self
    }
}

/// Brings every parameter within its limits and onto its step.
pub(super) struct Settler;

impl Fields for Settler {
    fn scalar(&mut self, param: &Scalar, value: &mut f32) {
        *value = param.settle(*value);
    }

    fn animated(&mut self, param: &Scalar, value: &mut f32) {
        *value = param.limit(*value);
    }

    fn vector(&mut self, param: &Vector3, value: &mut Vec3) {
        *value = param.settle(*value);
    }

    fn vector4(&mut self, param: &Vector4, value: &mut Vec4) {
        *value = param.settle(*value);
    }

    fn int(&mut self, param: &Int, value: &mut usize) {
        *value = param.settle(*value);
    }

    fn flag(&mut self, _param: &Flag, _value: &mut bool) {}

    fn choice(&mut self, _key: &'static str, _names: &[&'static str], _index: &mut Option<usize>) {}

    fn text(&mut self, _param: &TextParam, value: &mut dyn TextValue) {
        value.settle();
    }

    fn group(&mut self, _group: &Group, inner: &mut dyn FnMut(&mut dyn Fields)) {
        inner(self);
    }

    fn list(&mut self, list: &List, items: &mut dyn Items) {
        items.truncate(list.max);
        for index in 0..items.len() {
            items.item_fields(index, self);
        }
    }

    fn orbit(&mut self, param: &OrbitParams, camera: &mut OrbitCamera) {
        *camera = param.settle(*camera);
    }

    fn as_dyn(&mut self) -> &mut dyn Fields {
        self
    }
}

/// Lists the keys: every group, and a default item for every place of every list.
#[derive(Default)]
pub(super) struct Lister {
    pub(super) keys: Vec<Key>,
    prefix: String,
    /// What the groups around the current parameter need (the innermost last).
    needs: Vec<Vec<String>>,
}

impl Lister {
    fn add(&mut self, key: &str) {
        let key = full_key(&self.prefix, key);
        if self.keys.iter().any(|k| k.key == key) {
            return;
        }
        let needs = self
            .needs
            .iter()
            .rev()
            .find(|n| !n.is_empty())
            .cloned()
            .unwrap_or_default();
        self.keys.push(Key { key, needs });
    }
}

impl Fields for Lister {
    fn scalar(&mut self, param: &Scalar, _value: &mut f32) {
        self.add(param.key);
    }

    fn vector(&mut self, param: &Vector3, _value: &mut Vec3) {
        self.add(param.key);
    }

    fn vector4(&mut self, param: &Vector4, _value: &mut Vec4) {
        self.add(param.key);
    }

    fn int(&mut self, param: &Int, _value: &mut usize) {
        self.add(param.key);
    }

    fn flag(&mut self, param: &Flag, _value: &mut bool) {
        self.add(param.key);
    }

    fn choice(&mut self, key: &'static str, _names: &[&'static str], _index: &mut Option<usize>) {
        self.add(key);
    }

    fn text(&mut self, param: &TextParam, _value: &mut dyn TextValue) {
        self.add(param.key);
    }

    fn group(&mut self, group: &Group, inner: &mut dyn FnMut(&mut dyn Fields)) {
        self.needs.push(needs_of(&self.prefix, group));
        inner(self);
        self.needs.pop();
    }

    fn list(&mut self, list: &List, items: &mut dyn Items) {
        let outer = self.prefix.clone();
        for k in 1..=list.max {
            self.prefix = full_key(&outer, &format!("{}{k}", list.key));
            let group = Group::only_while(false, "", list.kinds);
            self.needs.push(needs_of(&self.prefix, &group));
            items.default_fields(self);
            self.needs.pop();
        }
        self.prefix = outer;
    }

    fn as_dyn(&mut self) -> &mut dyn Fields {
        self
    }
}

/// Sets one chain's step or one view's camera, leaving the rest alone.
pub(super) struct Setter<'a> {
    pub(super) chain: Option<(&'a str, usize)>,
    pub(super) orbit: Option<(&'a str, OrbitCamera)>,
}

impl Fields for Setter<'_> {
    fn scalar(&mut self, _param: &Scalar, _value: &mut f32) {}
    fn vector(&mut self, _param: &Vector3, _value: &mut Vec3) {}
    fn vector4(&mut self, _param: &Vector4, _value: &mut Vec4) {}
    fn int(&mut self, _param: &Int, _value: &mut usize) {}
    fn flag(&mut self, _param: &Flag, _value: &mut bool) {}
    fn choice(&mut self, _key: &'static str, _names: &[&'static str], _index: &mut Option<usize>) {}
    fn text(&mut self, _param: &TextParam, _value: &mut dyn TextValue) {}
    fn group(&mut self, _group: &Group, _inner: &mut dyn FnMut(&mut dyn Fields)) {}
    fn list(&mut self, _list: &List, _items: &mut dyn Items) {}

    fn chain(&mut self, param: &Chain, step: &mut usize) {
        if let Some((id, value)) = self.chain {
            if id == param.id {
                *step = param.settle(value);
            }
        }
    }

    fn orbit(&mut self, param: &OrbitParams, camera: &mut OrbitCamera) {
        if let Some((view, value)) = self.orbit {
            if param.turns_with(view) {
                *camera = param.settle(value);
                // One camera per view: the first that turns with it.
                self.orbit = None;
            }
        }
    }

    fn as_dyn(&mut self) -> &mut dyn Fields {
        self
    }
}

#[cfg(test)]
mod tests {
    use super::super::{keys, State};
    use super::*;
    use crate::lessons::frustum::Frustum;
    use crate::lessons::shading::Shading;
    use crate::scene::WORLD_VIEW;
    use crate::url_state::Warning;

    #[test]
    fn a_group_is_written_only_while_it_applies_and_its_keys_need_what_writes_them() {
        let mut frustum = Frustum::default();
        let link = frustum.state_query();
        assert!(
            link.starts_with("mode=frustum&l=") && !link.contains("fovy"),
            "{link}"
        );
        let warnings = frustum.load_state("mode=frustum&fovy=50");
        assert_eq!(
            warnings,
            vec![Warning::Needs {
                key: "fovy".into(),
                needs: vec!["mode=perspective".into()]
            }]
        );
        assert!(frustum.load_state("mode=perspective&fovy=50").is_empty());
        let link = frustum.state_query();
        assert!(link.contains("fovy=50") && !link.contains("&l="), "{link}");
    }

    #[test]
    fn a_list_holds_exactly_the_items_a_link_names_and_an_empty_one_round_trips() {
        let mut shading = Shading::default();
        // No light key: the default light; any light key: exactly the lights named.
        let default = shading.state_query();
        assert!(default.contains("l1=point") && !default.contains("l2="));
        assert!(shading.load_state("l2=spot&l3=dir").is_empty());
        let link = shading.state_query();
        assert!(
            link.contains("l1=spot&l1p=-1.5,3.5,1.5") && link.contains("l2=dir"),
            "the items are numbered again from 1: {link}"
        );
        assert!(!link.contains("l3="), "{link}");
        assert!(shading.load_state("l1=none").is_empty());
        let empty = shading.state_query();
        assert!(empty.contains("l1=none"), "{empty}");
        let mut again = Shading::default();
        assert!(again.load_state(&empty).is_empty());
        assert_eq!(again.state_query(), empty);
        // A head that names no kind leaves its item out, and says so.
        let warnings = shading.load_state("l1=laser&l1p=1,2,3");
        assert!(
            matches!(&warnings[..], [Warning::Malformed { key, .. }, Warning::Needs { .. }] if key == "l1"),
            "{warnings:?}"
        );
    }

    #[test]
    fn the_key_list_names_every_group_and_every_place_of_every_list() {
        let names: Vec<String> = keys(&mut Shading::default())
            .into_iter()
            .map(|k| k.key)
            .collect();
        for key in [
            "level", "mat", "ka", "alpha", "l1", "l4", "l4cut", "l2d", "pick", "dist",
        ] {
            assert!(
                names.iter().any(|k| k == key),
                "{key} missing from {names:?}"
            );
        }
        let cut = keys(&mut Shading::default())
            .into_iter()
            .find(|k| k.key == "l3cut")
            .map(|k| k.needs);
        assert_eq!(cut, Some(vec!["l3=spot".to_owned()]));
        let frustum_keys: Vec<String> = keys(&mut Frustum::default())
            .into_iter()
            .map(|k| k.key)
            .collect();
        assert!(
            frustum_keys.contains(&"fovy".to_owned()) && frustum_keys.contains(&"l".to_owned())
        );
    }

    #[test]
    fn a_chain_s_step_and_a_view_s_camera_are_set_within_their_limits() {
        let mut lesson = crate::lessons::perspective::Perspective::default();
        lesson.set_step("Mp", 9);
        assert!(lesson.state_query().contains("step=2&"));
        lesson.set_step("Mp", 1);
        assert!(lesson.state_query().contains("step=1&"));
        lesson.set_step("other", 0);
        assert!(lesson.state_query().contains("step=1&"));
        let turned = OrbitCamera::new(glam::Vec3::ZERO, 12.0, 500.0, 3.0);
        lesson.set_orbit("top", turned);
        assert!(lesson.state_query().ends_with("yaw=55&pitch=20&dist=10"));
        lesson.set_orbit(WORLD_VIEW, turned);
        let link = lesson.state_query();
        assert!(link.ends_with("yaw=12&pitch=89&dist=3"), "{link}");
    }
}
