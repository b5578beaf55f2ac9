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

#[cfg(test)]
mod tests {
    use crate::i18n::{Catalog, Language};

    /// Every character of every text the app shows (the shell's, the glossary's and each
    /// lesson's, in both languages) is drawn by the bundled fonts, so none shows as a box.
    #[test]
    fn every_catalog_text_is_in_the_bundled_fonts() {
        let ctx = egui::Context::default();
        super::install_fonts(&ctx);
        // The fonts are made at the start of the first pass.
        ctx.run_ui(egui::RawInput::default(), |_| {})
            .textures_delta
            .clear();
        let mut catalogs: Vec<(&str, &Catalog)> = vec![
            ("shell", crate::i18n::shell()),
            ("glossary", super::glossary::catalog()),
        ];
        let lessons = crate::lessons::registry();
        for lesson in &lessons {
            catalogs.push((lesson.id(), lesson.catalog()));
        }
        let font = egui::FontId::proportional(12.0);
        let mut missing = Vec::new();
        for (name, catalog) in catalogs {
            for lang in [Language::Pt, Language::En] {
                for (key, text) in catalog.texts(lang) {
                    for c in text.chars().filter(|c| !c.is_whitespace()) {
                        if !ctx.fonts_mut(|f| f.has_glyph(&font, c)) {
                            missing.push(format!("{name}.{key} ({}): {c:?}", lang.code()));
                        }
                    }
                }
            }
        }
        assert!(missing.is_empty(), "no glyph for: {missing:#?}");
    }
}
