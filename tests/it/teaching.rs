//! What is taught must be exactly right: texts a student reads, checked against the facts.

use lousa::i18n::{tr, Language};
use lousa::lesson::prelude::*;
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
        let states: Vec<&str> = lesson.notable_states();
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

/// (lesson, language, a phrase that is no longer true, a phrase that must be there instead)
const OUTGROWN: [(&str, Language, &str, &str); 17] = [
    (
        "robot",
        Language::Pt,
        "(com o cotovelo para cima)",
        "cotovelo para baixo",
    ),
    ("robot", Language::En, "(elbow up)", "elbow down"),
    (
        "instances",
        Language::Pt,
        "Dá para ler a tabela de volta",
        "nem sempre é única",
    ),
    (
        "instances",
        Language::En,
        "The table can be read back from M",
        "not always unique",
    ),
    // GL_SPOT_CUTOFF = 180° is no spot at all: the exponent is ignored, as in OpenGL.
    (
        "shading",
        Language::Pt,
        "Só com expoente e = 0",
        "o expoente e é ignorado",
    ),
    (
        "shading",
        Language::En,
        "Only with exponent e = 0",
        "the exponent e is ignored",
    ),
    // Fixed-function OpenGL's highlight is Blinn–Phong's, not "the same model".
    (
        "shading",
        Language::Pt,
        "calcula esse mesmo modelo",
        "GL_LIGHT_MODEL_LOCAL_VIEWER",
    ),
    (
        "shading",
        Language::En,
        "computes this same model",
        "GL_LIGHT_MODEL_LOCAL_VIEWER",
    ),
    // The morph's flat point is (f−n)/(f−n+2), 0.78 only for n = 1, f = 8.
    (
        "ortho",
        Language::Pt,
        "perto de t ≈ 0,78 a cena",
        "t = (far−near)/(far−near+2)",
    ),
    (
        "ortho",
        Language::En,
        "near t ≈ 0.78 the scene",
        "t = (far−near)/(far−near+2)",
    ),
    // Stability is strict, and |λ| = 1 bounds the energy, it does not keep it.
    (
        "particles",
        Language::Pt,
        "|λ| = 1 guarda a energia",
        "k·h² < 4, isto é, h < 2/√k",
    ),
    (
        "particles",
        Language::En,
        "|λ| = 1 keeps the energy",
        "k·h² < 4, that is h < 2/√k",
    ),
    (
        "particles",
        Language::Pt,
        "estáveis enquanto k·h² ≤ 4",
        "autovalor duplo",
    ),
    (
        "particles",
        Language::En,
        "stable while k·h² ≤ 4",
        "double eigenvalue",
    ),
    // True only for |θ_y| < 90°.
    (
        "instances",
        Language::Pt,
        "θ_y longe de ±90°",
        "(180°, 0°, 180°)",
    ),
    (
        "instances",
        Language::En,
        "θ_y away from ±90°",
        "(180°, 0°, 180°)",
    ),
    // Blinn–Phong is what fixed GL computes, not only a student's slip.
    (
        "shading",
        Language::En,
        "That is the Blinn–Phong model",
        "it is what fixed-function OpenGL computes",
    ),
];

#[test]
fn texts_that_the_app_has_outgrown_are_gone() {
    let cases = OUTGROWN;
    for (id, lang, gone, there) in cases {
        let catalog = lesson(id).catalog();
        let all: String = catalog.texts(lang).map(|(_, text)| text).collect();
        assert!(
            !all.contains(gone),
            "{id} [{}] still says {gone:?}",
            lang.code()
        );
        assert!(
            all.contains(there),
            "{id} [{}] lacks {there:?}",
            lang.code()
        );
    }
}

#[test]
fn the_orthographic_lesson_explains_what_the_slides_and_the_morph_leave_out() {
    let catalog = lesson("ortho").catalog();
    for (lang, words) in [
        (
            Language::Pt,
            [
                "transformação projetiva",
                "z = −(near+far)/2",
                "(3·near+far)/(far−near)",
                "mão esquerda",
            ],
        ),
        (
            Language::En,
            [
                "projective transformation",
                "z = −(near+far)/2",
                "(3·near+far)/(far−near)",
                "left-handed",
            ],
        ),
    ] {
        let body = catalog.get(lang, "body");
        for word in words {
            assert!(body.contains(word), "[{}] lacks {word:?}", lang.code());
        }
        assert!(
            !body.contains("uma transformação afim leva o volume de visualização ao cubo")
                && !body.contains(
                    "an affine transformation takes the view volume to the canonical cube"
                ),
            "[{}] says an affine map takes every volume to the cube",
            lang.code()
        );
    }
    // In the middle of the morph, past the flat point, a notice says why the scene flipped.
    let mut ortho = lesson("ortho");
    ortho.load_state("m=0.8");
    let notices = ortho.report(Language::En).notices;
    assert!(
        notices.iter().any(|n| n.text.contains("0.78")),
        "{:?}",
        notices.iter().map(|n| &n.text).collect::<Vec<_>>()
    );
}

#[test]
fn every_slip_of_the_slides_is_named_under_one_heading() {
    // (lesson, what the slide says, as quoted in the erratum) — in both languages, under
    // "Errata do slide" / "Slide errata".
    let slips = [
        ("perspective", ["x/z/d", "x/z/d"]),
        ("shadow", ["−p_x/p_y/y_l", "−p_x/p_y/y_l"]),
        (
            "oblique",
            ["escala x proporcional a y", "scale x in proportion to y"],
        ),
        (
            "shading",
            ["coeficiente de absorção", "absorption coefficient"],
        ),
        (
            "shading",
            [
                "inversamente proporcional à distância",
                "inversely proportional to the distance",
            ],
        ),
        ("shading", ["seis variáveis", "six variables"]),
        ("ortho", ["2/(left−right)", "2/(left−right)"]),
    ];
    for (id, quoted) in slips {
        let catalog = lesson(id).catalog();
        for (lang, (quote, heading)) in Language::ALL.into_iter().zip(
            quoted
                .into_iter()
                .zip(["## Errata do slide", "## Slide errata"]),
        ) {
            let body = catalog.get(lang, "body");
            let Some((_, errata)) = body.split_once(heading) else {
                panic!("{id} [{}] has no {heading:?}", lang.code());
            };
            assert!(
                errata.contains(quote),
                "{id} [{}]: {quote:?} not named",
                lang.code()
            );
        }
    }
}

#[test]
fn the_portuguese_uses_the_fields_own_terms() {
    // Colloquial or borrowed forms a lecturer asked to replace, in every Portuguese text.
    let avoided = [
        "Quando a conta quebra",
        "o certo é",
        "está ao contrário",
        "somam-se",
        "\"brigar\"",
        "o stencil",
        "trava do cardã",
        "deslize tem o sinal trocado",
        "o deslize por unidade",
        "a origem da reta",
        "projeção ortográfica",
        "matriz normal ",
        " o app ",
        "O app ",
    ];
    let mut catalogs: Vec<&lousa::i18n::Catalog> = registry().iter().map(|l| l.catalog()).collect();
    catalogs.push(lousa::i18n::shell());
    for catalog in catalogs {
        for (key, text) in catalog.texts(Language::Pt) {
            for phrase in avoided {
                assert!(!text.contains(phrase), "{key}: {phrase:?} in {text:?}");
            }
        }
    }
    // And the field's terms are there.
    for (id, terms) in [
        (
            "perspective",
            &["Casos degenerados", "encurtamento perspectivo (o escorço)"][..],
        ),
        (
            "shadow",
            &[
                "buffer de estêncil",
                "z-fighting",
                "deslocamento de profundidade",
            ][..],
        ),
        ("oblique", &["arestas fugantes", "Cabinet"][..]),
        (
            "shading",
            &[
                "sombreamento de Gouraud",
                "expoente de brilho",
                "interreflexões",
            ][..],
        ),
        (
            "ortho",
            &[
                "volume de visualização canônico",
                "coordenadas normalizadas de dispositivo",
            ][..],
        ),
        ("robot", &["efetuador final"][..]),
        ("shading", &["Sombreamento (a aula diz tonalização)"][..]),
    ] {
        let body = lesson(id).catalog().get(Language::Pt, "body");
        for term in terms {
            assert!(body.contains(term), "{id}: {term:?}");
        }
    }
}

#[test]
fn the_phong_text_has_the_clamps_the_renderer_has_and_the_calls_the_lecture_asks_about() {
    let catalog = lesson("shading").catalog();
    for (lang, words) in [
        (
            Language::Pt,
            &[
                "max(l·n, 0)",
                "max(r·v, 0)^α",
                "vale 0 quando l·n ≤ 0",
                "renormalizada",
                "L_o(x, ω_o) = L_e(x, ω_o) + ∫_Ω",
                "glLightfv(GL_LIGHT0, GL_POSITION, pos)",
                "glEnable(GL_LIGHTING)",
                "w = 0",
                "(−ω′·n)",
                "não tem solução analítica",
                "traçado de raios",
                "k_d · I_d · max(l·n, 0)",
                "θ é o ângulo entre −l",
                "não tem sombreamento de Phong por pixel",
            ][..],
        ),
        (
            Language::En,
            &[
                "max(l·n, 0)",
                "max(r·v, 0)^α",
                "it is 0 where l·n ≤ 0",
                "renormalized",
                "L_o(x, ω_o) = L_e(x, ω_o) + ∫_Ω",
                "glLightfv(GL_LIGHT0, GL_POSITION, pos)",
                "glEnable(GL_LIGHTING)",
                "w = 0",
                "(−ω′·n)",
                "no analytic solution",
                "ray tracing",
                "k_d · I_d · max(l·n, 0)",
                "θ is the angle between −l",
                "no per-pixel Phong shading",
            ][..],
        ),
    ] {
        let body = catalog.get(lang, "body");
        for word in words {
            assert!(body.contains(word), "[{}] lacks {word:?}", lang.code());
        }
    }
}
