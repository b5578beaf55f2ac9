//! The lessons, one folder each, and the one list of them: adding a lesson is its folder,
//! its `lessons/<id>.toml` and one line in [`registry`].

pub mod frustum;
pub mod instances;
pub mod oblique;
pub mod ortho;
pub mod particles;
pub mod perspective;
pub mod robot;
pub mod shading;
pub mod shadow;

use crate::lesson::Lesson;

/// Every lesson, in course order. Each call gives fresh lessons in their default state.
pub fn registry() -> Vec<Box<dyn Lesson>> {
    vec![
        Box::new(perspective::Perspective::default()),
        Box::new(shadow::Shadow::default()),
        Box::new(ortho::Ortho::default()),
        Box::new(frustum::Frustum::default()),
        Box::new(oblique::Oblique::default()),
        Box::new(instances::Instances::default()),
        Box::new(robot::Robot::default()),
        Box::new(shading::Shading::default()),
        Box::new(particles::Particles::default()),
    ]
}

#[cfg(test)]
mod tests {
    use super::registry;
    use crate::i18n::{looks_like_a_key, Language};
    use crate::lesson::prelude::*;

    /// A lesson that says it has its own animation is one whose `toggle_play` starts one
    /// (the presenter's legend offers the space key on the first's word).
    #[test]
    fn a_lesson_s_own_animation_is_what_toggle_play_starts() {
        for mut lesson in registry() {
            let has = lesson.has_own_animation();
            assert_eq!(lesson.toggle_play(), has, "{}", lesson.id());
        }
    }

    /// Every text a lesson shows in its current state: notices, chains, facts, matrix names,
    /// view titles and the labels drawn in the views.
    fn shown_texts(lesson: &dyn Lesson, lang: Language) -> Vec<String> {
        let report = lesson.report(lang);
        let mut texts: Vec<String> = report.notices.iter().map(|n| n.text.clone()).collect();
        for chain in &report.chains {
            texts.push(chain.name.clone());
            texts.extend(chain.captions.iter().cloned());
        }
        for fact in &report.facts {
            texts.push(fact.label.clone());
            texts.push(fact.value.clone());
        }
        for matrix in &report.matrices {
            texts.push(matrix.name.clone());
            if let Err(reason) = &matrix.value {
                texts.push(reason.clone());
            }
        }
        texts.extend(lesson.views(lang).into_iter().map(|v| v.title));
        texts.extend(lesson.scene(lang).labels.into_iter().map(|l| l.text));
        texts
    }

    #[test]
    fn every_catalog_has_the_same_keys_in_both_languages() {
        for lesson in registry() {
            let missing = lesson.catalog().mismatched_keys();
            assert!(missing.is_empty(), "{}: {missing:?}", lesson.id());
        }
    }

    #[test]
    fn every_text_shown_in_a_notable_state_exists_and_is_finite() {
        for mut lesson in registry() {
            for state in std::iter::once("").chain(lesson.notable_states()) {
                let warnings = lesson.load_state(state);
                assert!(warnings.is_empty(), "{}?{state}: {warnings:?}", lesson.id());
                for lang in Language::ALL {
                    for text in shown_texts(lesson.as_ref(), lang) {
                        let id = lesson.id();
                        assert!(
                            !text.contains('{') && !looks_like_a_key(&text),
                            "{id}?{state}: {text}"
                        );
                        assert!(
                            text.split(|c: char| !c.is_alphanumeric())
                                .all(|w| w != "NaN" && w != "inf"),
                            "{id}?{state}: {text}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn every_notable_state_reads_back_from_its_own_link() {
        for mut lesson in registry() {
            for state in std::iter::once("").chain(lesson.notable_states()) {
                lesson.load_state(state);
                let query = lesson.state_query();
                let mut again = registry()
                    .into_iter()
                    .find(|l| l.id() == lesson.id())
                    .expect("the registry has the lesson");
                let warnings = again.load_state(&query);
                assert!(warnings.is_empty(), "{}?{query}: {warnings:?}", lesson.id());
                assert_eq!(again.state_query(), query, "{}", lesson.id());
            }
        }
    }

    #[test]
    fn ids_are_unique_and_titled_in_both_languages() {
        let lessons = registry();
        for (i, lesson) in lessons.iter().enumerate() {
            assert!(lessons[..i].iter().all(|l| l.id() != lesson.id()));
            for lang in Language::ALL {
                assert!(!looks_like_a_key(&lesson.title(lang)), "{}", lesson.id());
            }
        }
    }
}
