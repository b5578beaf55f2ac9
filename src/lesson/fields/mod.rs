//! A lesson's parameters, listed once and walked by visitors.
//!
//! Each lesson lists its parameters in one function, [`State::fields`], handing every
//! description (`params`) with a `&mut` to where its value lives. Reading a link
//! ([`read_link`]), writing it ([`write_link`]), settling the state ([`settle_fields`]),
//! listing the keys ([`keys`]: README's tables, the fuzzer) and setting a chain's step or a
//! camera from the shell are visitors over that one list, so no parameter is written twice.

mod numbers;
mod visit;
mod visitors;

pub use self::numbers::{limits, set_number, Limits};

pub use self::visit::optional;
use self::visitors::{Lister, Reader, Setter, Settler, Writer};
use crate::lesson::params::{
    Chain, Flag, Int, List, OrbitParams, Scalar, TextParam, Vector3, Vector4,
};
use crate::scene::OrbitCamera;
use crate::url_state::{Expected, StateReader, StateWriter, Warning};
use glam::{Vec3, Vec4};

/// What a lesson's `fields` hands each parameter to.
pub trait Fields {
    fn scalar(&mut self, param: &Scalar, value: &mut f32);
    fn vector(&mut self, param: &Vector3, value: &mut Vec3);
    fn vector4(&mut self, param: &Vector4, value: &mut Vec4);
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

/// Back to the defaults (what a link without keys opens): any state with a `Default`.
pub trait Reset {
    /// Replaces the state with its default.
    fn reset(&mut self);
}

impl<T: Default> Reset for T {
    fn reset(&mut self) {
        *self = T::default();
    }
}

/// A lesson's state: its parameters, listed once, and what follows from them.
pub trait State: Reset {
    /// Every parameter, in the link's order: each description with its value.
    fn fields(&mut self, f: &mut dyn Fields);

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
