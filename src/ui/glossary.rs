//! The course's terms in Portuguese and English, side by side (`lessons/glossary.toml`).

use crate::i18n::{Catalog, Language};

/// The glossary: one key per term (`term_<id>`), the term in each language.
pub fn catalog() -> &'static Catalog {
    crate::bundled_catalog!("glossary.toml")
}

/// Every term as (Portuguese, English), in the order of the student's language.
pub fn pairs(lang: Language) -> Vec<(&'static str, &'static str)> {
    let glossary = catalog();
    let mut pairs: Vec<(&str, &str)> = glossary
        .texts(Language::Pt)
        .map(|(key, pt)| (pt, glossary.get(Language::En, key)))
        .collect();
    let sort_key = |(pt, en): &(&str, &str)| match lang {
        Language::Pt => pt.to_lowercase(),
        Language::En => en.to_lowercase(),
    };
    pairs.sort_by_key(sort_key);
    pairs
}

/// The glossary as a two-column table, the student's language first.
pub fn show(ui: &mut egui::Ui, lang: Language) {
    egui::ScrollArea::vertical()
        .id_salt("glossary")
        .max_height(ui.ctx().content_rect().height() * 0.7)
        .show(ui, |ui| {
            egui::Grid::new("glossary_grid")
                .striped(true)
                .num_columns(2)
                .show(ui, |ui| {
                    let (first, second) = match lang {
                        Language::Pt => ("Português", "English"),
                        Language::En => ("English", "Português"),
                    };
                    ui.strong(first);
                    ui.strong(second);
                    ui.end_row();
                    for (pt, en) in pairs(lang) {
                        let (a, b) = match lang {
                            Language::Pt => (pt, en),
                            Language::En => (en, pt),
                        };
                        // Terms may name a formula: `(M⁻¹)^T`.
                        let color = ui.visuals().text_color();
                        super::prose::line(ui, a, color);
                        super::prose::line(ui, b, color);
                        ui.end_row();
                    }
                });
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_term_has_both_languages_and_the_repository_page_lists_the_same() {
        assert!(catalog().mismatched_keys().is_empty());
        let page = include_str!("../../docs/glossary.md");
        let rows: Vec<(String, String)> = page
            .lines()
            .filter(|l| l.starts_with("| ") && !l.starts_with("| Português"))
            .filter_map(|l| {
                let cells: Vec<&str> = l.trim_matches('|').split(" | ").map(str::trim).collect();
                (cells.len() == 2).then(|| (cells[0].to_owned(), cells[1].to_owned()))
            })
            .collect();
        let mut expected: Vec<(String, String)> = pairs(Language::Pt)
            .into_iter()
            .map(|(pt, en)| (pt.to_owned(), en.to_owned()))
            .collect();
        let mut got = rows;
        expected.sort();
        got.sort();
        assert_eq!(
            got, expected,
            "docs/glossary.md and lessons/glossary.toml differ"
        );
        assert!(expected.len() > 60);
    }
}
