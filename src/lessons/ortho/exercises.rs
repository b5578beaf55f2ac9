//! The lesson's exercises.

pub(super) const SPECS: &[crate::exercise::Spec] = &[];
