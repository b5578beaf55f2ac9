//! What is taught must be exactly right: texts a student reads, checked against the facts.

use lousa::i18n::{tr, Language};
use lousa::lesson::Lesson;
use lousa::lessons::registry;

fn lesson(id: &str) -> Box<dyn Lesson> {
    registry()
        .into_iter()
        .find(|l| l.id() == id)
        .unwrap_or_else(|| panic!("no lesson `{id}` in the registry"))
}

#[test]
fn an_undefined_matrix_says_undefined_once() {
    // The card shows "undefined" as its heading; the reason below must not repeat it.
    for mut lesson in registry() {
        let states: Vec<&str> = lesson.notable_states().to_vec();
        for state in states {
            lesson.load_state(state);
            for lang in Language::ALL {
                let heading = tr(lang, "undefined").to_lowercase();
                for matrix in lesson.report(lang).matrices {
                    if let Err(reason) = &matrix.value {
                        let reason = lousa::report::reason_text(lang, reason).to_lowercase();
                        assert!(
                            !reason.starts_with(&heading),
                            "{}?{state}: {} says \"{reason}\"",
                            lesson.id(),
                            matrix.id
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn a_plane_through_the_centre_is_not_said_to_meet_every_projector_only_there() {
    // Projectors that lie in the plane are contained in it: the notices must say so.
    for (id, key, words) in [
        (
            "perspective",
            "notice_d_zero",
            ["contido no plano", "lying in the plane"],
        ),
        (
            "shadow",
            "notice_light_on_plane",
            ["contido no plano do chão", "lies wholly in the floor"],
        ),
    ] {
        let catalog = lesson(id).catalog();
        for (lang, phrase) in Language::ALL.into_iter().zip(words) {
            let text = catalog.get(lang, key);
            assert!(
                text.contains(phrase),
                "{id} {key} [{}]: {text}",
                lang.code()
            );
            for false_claim in [
                "todo projetor o encontra só",
                "every projector meets it only",
            ] {
                assert!(!text.contains(false_claim), "{id} {key}: {text}");
            }
        }
    }
}
