//! A lesson's parameters, listed once and walked by visitors.
//!
//! Each lesson lists its parameters in one function, [`State::fields`], handing every
//! description (`params`) with a `&mut` to where its value lives. Reading a link
//! ([`read_link`]), writing it ([`write_link`]), settling the state ([`settle_fields`]),
//! listing the keys ([`keys`]: README's tables, the fuzzer) and setting a chain's step or a
//! camera from the shell are visitors over that one list, so no parameter is written twice.

use glam::Vec3;

use crate::lesson::params::{Chain, Flag, Int, List, OrbitParams, Scalar, TextParam, Vector3};
use crate::scene::OrbitCamera;
use crate::url_state::{Expected, StateReader, StateWriter, Warning};

/// What a lesson's `fields` hands each parameter to.
pub trait Fields {
    fn scalar(&mut self, param: &Scalar, value: &mut f32);
    fn vector(&mut self, param: &Vector3, value: &mut Vec3);
    fn int(&mut self, param: &Int, value: &mut usize);
    fn flag(&mut self, param: &Flag, value: &mut bool);
    /// One of `names` (`index`: which; `None` is a value with no name, not written).
    fn choice(&mut self, key: &'static str, names: &[&'static str], index: &mut Option<usize>);
    fn text(&mut self, param: &TextParam, value: &mut dyn TextValue);
    /// Parameters that belong in the link only sometimes (see [`Group`]).
    fn group(&mut self, group: &Group, inner: &mut dyn FnMut(&mut dyn Fields));
    fn list(&mut self, list: &List, items: &mut dyn Items);

    /// A number an animation moves by less than its step: by default a plain scalar.
    fn animated(&mut self, param: &Scalar, value: &mut f32) {
        self.scalar(param, value);
    }

    /// A chain's step: by default a whole number.
    fn chain(&mut self, param: &Chain, step: &mut usize) {
        self.int(&param.as_int(), step);
    }

    /// An orbit camera: by default its yaw, pitch and distance.
    fn orbit(&mut self, param: &OrbitParams, camera: &mut OrbitCamera) {
        param.visit_parts(self.as_dyn(), camera);
    }

    /// This visitor as a trait object (for the provided methods).
    fn as_dyn(&mut self) -> &mut dyn Fields;
}

/// When a group of parameters is in the link.
#[derive(Clone, Copy, Debug)]
pub struct Group {
    /// Written now (the term is on, the light's kind has a position, the mode uses them).
    pub written: bool,
    /// Read even when not written: a value kept while its switch is off, or coefficients
    /// that refine a preset. Otherwise a key of the group in a link that does not write it
    /// is said to need what would (`l1cut` needs `l1=spot`).
    pub read_always: bool,
    /// What makes the group written: `key=value` for each of `values` (`key` relative to
    /// the item it is in; `""` is the item's own key).
    pub needs_key: &'static str,
    pub needs_values: &'static [&'static str],
}

impl Group {
    /// Written while `written`, read whatever the link says.
    pub const fn read_always(written: bool) -> Self {
        Self {
            written,
            read_always: true,
            needs_key: "",
            needs_values: &[],
        }
    }

    /// Written and read only while `written`; a key of the group otherwise needs
    /// `needs_key` to be one of `needs_values`.
    pub const fn only_while(
        written: bool,
        needs_key: &'static str,
        needs_values: &'static [&'static str],
    ) -> Self {
        Self {
            written,
            read_always: false,
            needs_key,
            needs_values,
        }
    }
}

/// A value that parses, formats and settles itself (see [`TextParam`]).
pub trait TextValue {
    /// Reads the link's text; on an error the value stays and the error says what a good
    /// text looks like.
    fn parse(&mut self, text: &str) -> Result<(), Expected>;
    /// The text a link holds.
    fn format(&self) -> String;
    /// Within its limits and on its steps.
    fn settle(&mut self);
}

/// The items of a [`List`], as visitors see them.
pub trait Items {
    fn len(&self) -> usize;
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    fn clear(&mut self);
    fn truncate(&mut self, len: usize);
    /// Adds a default item at the end.
    fn push_default(&mut self);
    /// Removes the last item.
    fn pop(&mut self);
    /// Item `index`'s parameters.
    fn item_fields(&mut self, index: usize, f: &mut dyn Fields);
    /// A default item's parameters (to know its keys).
    fn default_fields(&self, f: &mut dyn Fields);
}

/// A `Vec` of items with a default and a `fields` function (see [`List::visit`]).
pub struct ListOf<'a, T> {
    pub items: &'a mut Vec<T>,
    pub new: fn() -> T,
    pub fields: fn(&mut T, &mut dyn Fields),
}

impl<T> Items for ListOf<'_, T> {
    fn len(&self) -> usize {
        self.items.len()
    }

    fn clear(&mut self) {
        self.items.clear();
    }

    fn truncate(&mut self, len: usize) {
        self.items.truncate(len);
    }

    fn push_default(&mut self) {
        self.items.push((self.new)());
    }

    fn pop(&mut self) {
        self.items.pop();
    }

    fn item_fields(&mut self, index: usize, f: &mut dyn Fields) {
        if let Some(item) = self.items.get_mut(index) {
            (self.fields)(item, f);
        }
    }

    fn default_fields(&self, f: &mut dyn Fields) {
        (self.fields)(&mut (self.new)(), f);
    }
}

/// A lesson's state: its parameters, listed once, and what follows from them.
pub trait State {
    /// Every parameter, in the link's order: each description with its value.
    fn fields(&mut self, f: &mut dyn Fields);

    /// Back to the defaults (what a link without keys opens).
    fn reset(&mut self);

    /// Every parameter within its limits and on its step (so the link reads back exactly),
    /// and what follows from them up to date (the last valid picture); nothing NaN. Every
    /// path that changes the state ends here.
    fn settle(&mut self) {
        settle_fields(self);
    }

    /// After a link was read: by default, [`State::settle`].
    fn loaded(&mut self) {
        self.settle();
    }

    /// Resets to the defaults, then applies a link's query. Unusable values are reported
    /// and keep their defaults; the rest still applies.
    fn load_state(&mut self, query: &str) -> Vec<Warning> {
        self.reset();
        let warnings = read_link(self, query);
        self.loaded();
        warnings
    }

    /// The full state as a normalized link query (every key, fixed order).
    fn state_query(&mut self) -> String {
        write_link(self)
    }

    /// A chain was stepped (0 = nothing applied): kept within the chain.
    fn set_step(&mut self, chain: &str, step: usize) {
        set_chain_step(self, chain, step);
    }

    /// An orbit view was turned or zoomed: kept within its camera's limits.
    fn set_orbit(&mut self, view: &str, camera: OrbitCamera) {
        set_view_camera(self, view, camera);
    }
}

/// The key of `key` inside the items being visited (`l2` + `p`).
fn full_key(prefix: &str, key: &str) -> String {
    format!("{prefix}{key}")
}

/// Reads a link's query into the parameters; unusable values keep the current ones and
/// are reported (with every key nobody asked for).
pub fn read_link(target: &mut (impl State + ?Sized), query: &str) -> Vec<Warning> {
    let mut reader = Reader {
        link: StateReader::new(query),
        prefix: String::new(),
    };
    target.fields(&mut reader);
    reader.link.finish()
}

/// The whole state as a link query, every key in the fixed order of the list.
pub fn write_link(target: &mut (impl State + ?Sized)) -> String {
    let mut writer = Writer {
        link: StateWriter::new(),
        prefix: String::new(),
    };
    target.fields(&mut writer);
    writer.link.finish()
}

/// Every parameter within its limits and on its step.
pub fn settle_fields(target: &mut (impl State + ?Sized)) {
    target.fields(&mut Settler);
}

/// One key a lesson's link may hold.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Key {
    pub key: String,
    /// What must be in the link for this key to mean something (`l1=spot`), empty when
    /// nothing.
    pub needs: Vec<String>,
}

/// Every key the parameters may write, in the list's order (every group, every item of
/// every list).
pub fn keys(target: &mut (impl State + ?Sized)) -> Vec<Key> {
    let mut lister = Lister::default();
    target.fields(&mut lister);
    lister.keys
}

/// Sets the step of the chain `id` (within the chain).
pub fn set_chain_step(target: &mut (impl State + ?Sized), id: &str, step: usize) {
    target.fields(&mut Setter {
        chain: Some((id, step)),
        orbit: None,
    });
}

/// Sets the camera that turns with `view` (within its limits).
pub fn set_view_camera(target: &mut (impl State + ?Sized), view: &str, camera: OrbitCamera) {
    target.fields(&mut Setter {
        chain: None,
        orbit: Some((view, camera)),
    });
}

/// Reads a link: each parameter from its key, falling back to its current value.
struct Reader {
    link: StateReader,
    prefix: String,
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
struct Writer {
    link: StateWriter,
    prefix: String,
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
struct Settler;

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
struct Lister {
    keys: Vec<Key>,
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
struct Setter<'a> {
    chain: Option<(&'a str, usize)>,
    orbit: Option<(&'a str, OrbitCamera)>,
}

impl Fields for Setter<'_> {
    fn scalar(&mut self, _param: &Scalar, _value: &mut f32) {}
    fn vector(&mut self, _param: &Vector3, _value: &mut Vec3) {}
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
    use super::*;
    use crate::lessons::frustum::PerspectiveNormalization;
    use crate::lessons::shading::Shading;

    #[test]
    fn a_group_is_written_only_while_it_applies_and_its_keys_need_what_writes_them() {
        let mut frustum = PerspectiveNormalization::default();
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
        let frustum_keys: Vec<String> = keys(&mut PerspectiveNormalization::default())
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
        lesson.set_orbit("world", turned);
        let link = lesson.state_query();
        assert!(link.ends_with("yaw=12&pitch=89&dist=3"), "{link}");
    }
}
