//! Every registered lesson, opened with random values for its own link keys (in range, out
//! of range, degenerate, garbage): the state settles, and nothing it shows or draws is NaN or
//! infinite — numbers, texts, matrices, vertex stages, geometry and cameras.

use glam::{Mat4, Vec3, Vec4};
use lousa::fuzz::{keys_of, shows_non_finite};
use lousa::i18n::Language;
use lousa::lesson::prelude::*;
use lousa::lessons::registry;
use lousa::render::ViewFrame;
use proptest::prelude::*;

/// A random value for a link key: numbers near the interesting places (0, small, large,
/// negative), vectors of them, and a few words.
fn value() -> impl Strategy<Value = String> {
    let number = prop_oneof![
        Just(0.0f32),
        Just(-0.0f32),
        Just(1e-7f32),
        Just(180.0f32),
        -3.0f32..3.0,
        -200.0f32..200.0,
        -1e6f32..1e6,
    ];
    let text = |v: f32| format!("{v}");
    prop_oneof![
        number.clone().prop_map(text),
        (number.clone(), number.clone(), number).prop_map(|(a, b, c)| format!("{a},{b},{c}")),
        prop::sample::select(vec![
            "1",
            "0",
            "none",
            "dir",
            "spot",
            "point",
            "cube",
            "sphere,0,0",
            "floor,0,0",
            "nan",
            "inf",
            "",
            ",,",
            "cube,0,0,0,0,0,0,0,0,0",
        ])
        .prop_map(str::to_owned),
    ]
}

fn mat_is_finite(m: &Mat4) -> bool {
    m.to_cols_array().iter().all(|v| v.is_finite())
}

/// Everything the lesson shows and draws for its current state is finite.
fn assert_all_finite(lesson: &dyn Lesson, link: &str) {
    for lang in Language::ALL {
        let report = lesson.report(lang);
        for entry in &report.matrices {
            if let Ok(m) = &entry.value {
                assert!(mat_is_finite(m), "{link}: matrix {}", entry.id);
            }
        }
        for stage in &report.vertex {
            assert!(
                stage.homogeneous.is_none_or(|h: Vec4| h.is_finite()),
                "{link}: stage {}",
                stage.label
            );
            assert!(
                stage.divided.is_none_or(|d: Vec3| d.is_finite()),
                "{link}: stage {}",
                stage.label
            );
        }
        let texts = report
            .notices
            .iter()
            .map(|n| n.text.clone())
            .chain(
                report
                    .facts
                    .iter()
                    .flat_map(|f| [f.label.clone(), f.value.clone()]),
            )
            .chain(report.chains.iter().flat_map(|c| c.captions.clone()));
        for text in texts {
            assert!(!shows_non_finite(&text), "{link}: {text}");
        }
        let scene = lesson.scene(lang);
        for mesh in &scene.meshes {
            assert!(mat_is_finite(&mesh.world_from_object), "{link}: a mesh");
        }
        for shadow in &scene.shadows {
            assert!(mat_is_finite(&shadow.world_from_object), "{link}: a shadow");
            assert!(mat_is_finite(&shadow.shadow_from_world), "{link}: a shadow");
        }
        for line in &scene.lines {
            assert!(
                line.start.is_finite() && line.end.is_finite(),
                "{link}: a line"
            );
        }
        for point in &scene.points {
            assert!(point.position.is_finite(), "{link}: a point");
        }
        for label in &scene.labels {
            assert!(label.position.is_finite(), "{link}: label {}", label.text);
            assert!(!shows_non_finite(&label.text), "{link}: {}", label.text);
        }
        for handle in &scene.handles {
            assert!(handle.position.is_finite(), "{link}: handle {}", handle.id);
        }
        for light in &scene.lights {
            assert!(light.position.is_finite(), "{link}: a light");
        }
        for view in lesson.views(lang) {
            let frame = ViewFrame::new(&view, [640, 480]);
            assert!(
                mat_is_finite(&frame.gpu_clip_from_world),
                "{link}: view {}",
                view.id
            );
            assert!(frame.eye_in_world.is_finite(), "{link}: view {}", view.id);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn random_links_settle_and_show_nothing_infinite(
        picks in prop::collection::vec((any::<prop::sample::Index>(), value()), 1..6),
        which in any::<prop::sample::Index>(),
    ) {
        let mut lessons = registry();
        let lesson = which.get_mut(&mut lessons);
        let keys = keys_of(lesson.as_mut());
        let link: String = picks
            .iter()
            .map(|(key, value)| format!("{}={value}", key.get(&keys)))
            .collect::<Vec<_>>()
            .join("&");
        lesson.load_state(&link);
        assert_all_finite(lesson.as_ref(), &link);
        // What the lesson writes back reads back the same, without complaint.
        let settled = lesson.state_query();
        let mut again = registry();
        let reopened = which.get_mut(&mut again);
        let warnings = reopened.load_state(&settled);
        prop_assert!(warnings.is_empty(), "{}: {:?}", settled, warnings);
        prop_assert_eq!(reopened.state_query(), settled);
    }
}
