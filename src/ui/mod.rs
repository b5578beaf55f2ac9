//! The widgets every lesson's panel is made of: matrices, chains, the vertex tracker and
//! the 3D views. They read a [`crate::report::Report`] and never compute matrices themselves.

pub mod chain;
pub mod fold;
pub mod glossary;
pub mod labels;
pub mod matrix_view;
pub mod prose;
pub mod theme;
pub mod tree;
pub mod vertex;
pub mod viewport;

/// The colours of the current look (see [`theme`]).
pub mod palette {
    pub use super::theme::Palette;

    /// The palette of the look applied to `ui`'s context.
    pub fn of(ui: &egui::Ui) -> &'static Palette {
        super::theme::current(ui.ctx()).palette()
    }
}

/// egui's bundled fonts, with Hack as a fallback for proportional text too, so that arrows
/// and symbols (◀ ▶ ▾ ‖ ⇤ →) render everywhere without fetching any font.
pub fn install_fonts(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::default();
    if let Some(family) = fonts.families.get_mut(&egui::FontFamily::Proportional) {
        if !family.iter().any(|f| f == "Hack") {
            family.push("Hack".to_owned());
        }
    }
    ctx.set_fonts(fonts);
}
