//! The one audit of every exercise: each lesson of the registry, each of its exercises,
//! seeds 1 … 1000, both languages (egui's one snapshot loop over all demos is the model).

use super::{check, Answer, Expected, Given, Problem, Spec};
use crate::i18n::{Language, Text};
use crate::lesson::prelude::*;
use crate::lessons::registry;

/// The seeds every exercise is audited over.
const SEEDS: std::ops::RangeInclusive<u32> = 1..=1000;

#[test]
fn every_exercise_of_every_lesson_passes_the_audit() {
    // A thread per exercise (each with its own lesson: lessons stay on their thread).
    std::thread::scope(|threads| {
        for (index, lesson) in registry().iter().enumerate() {
            let count = lesson.exercises().len();
            assert!(count >= 4, "{} has fewer than four exercises", lesson.id());
            for exercise in 0..count {
                threads.spawn(move || {
                    let mut lessons = registry();
                    let lesson = lessons[index].as_mut();
                    let spec = lesson.exercises()[exercise];
                    audit(&spec, lesson, SEEDS);
                });
            }
        }
    });
}

/// Named mistakes that seeds 1 … 200 keep less often than nine times in ten today, with
/// how often (of 200) they are kept: the generators draw cases where the mistake and the
/// right answer coincide. The audit holds them to these counts, no lower.
const RARELY_KEPT: [(&str, &str, usize); 15] = [
    ("frustum_ndc", "linear_depth", 45),
    ("frustum_ndc", "no_divide", 159),
    ("frustum_fovy", "aspect_inverted", 166),
    ("oblique_shear", "swapped", 142),
    ("oblique_image", "swapped", 142),
    ("oblique_picture", "beta", 35),
    ("oblique_picture", "swapped", 165),
    ("oblique_shear_x", "tan_for_cot", 123),
    ("instances_matrix", "rs_swapped", 152),
    ("instances_point", "rs_swapped", 152),
    ("diffuse", "no_attenuation", 138),
    ("specular", "half_vector", 162),
    ("specular", "l_for_r", 138),
    ("specular", "no_power", 158),
    ("specular", "sign", 73),
];

/// A named mistake is worth naming only if the problems keep it: each one an exercise
/// offers is kept (told apart from the right answer and the other mistakes) in at least nine
/// seeds of ten, or as often as [`RARELY_KEPT`] says.
#[test]
fn the_named_mistakes_are_kept_for_almost_every_seed() {
    for lesson in registry() {
        for spec in lesson.exercises() {
            let mut kept = std::collections::BTreeMap::new();
            let seeds = 1..=200;
            for seed in seeds.clone() {
                let text = lesson.text(Language::En);
                let problem = spec.problem(seed, text);
                // Kept: named on its own, or said together with a slip that gives the same
                // answer.
                for mistake in spec.made(seed, text).mistakes {
                    if problem
                        .mistakes
                        .iter()
                        .any(|m| m.id == mistake.id || m.feedback.contains(&mistake.feedback))
                    {
                        *kept.entry(mistake.id).or_insert(0) += 1;
                    }
                }
            }
            for (id, count) in &kept {
                let least = RARELY_KEPT
                    .iter()
                    .find(|(exercise, mistake, _)| *exercise == spec.id && mistake == id)
                    .map_or(180, |(_, _, least)| *least);
                assert!(
                    *count >= least,
                    "{}/{} drops {id} too often: {kept:?}",
                    lesson.id(),
                    spec.id
                );
            }
        }
    }
}

/// The scene's and the solution's states open without a link warning, and (unless the
/// warning is what the exercise teaches) the worked solution's state is one the lesson has
/// no warning about (a negative near, an eye behind
/// the plane, a light on the floor): a solution the lesson itself contradicts would teach the
/// wrong thing.
fn states_open_without_warnings(
    lesson: &mut dyn Lesson,
    problem: &Problem,
    warning_is_the_point: bool,
    at: &str,
) {
    for state in [&problem.scene_state, &problem.solution_state] {
        let warnings = lesson.load_state(state);
        assert!(warnings.is_empty(), "{at}: {state}: {warnings:?}");
    }
    if warning_is_the_point {
        return;
    }
    let warned: Vec<String> = lesson
        .report(Language::Pt)
        .notices
        .into_iter()
        .filter(|n| n.severity == crate::report::Severity::Warning)
        .map(|n| n.text)
        .collect();
    assert!(
        warned.is_empty(),
        "{at}: the solution's state {} warns: {warned:?}",
        problem.solution_state
    );
}

/// What one exercise of `lesson` must satisfy, for each seed in `seeds` and both
/// languages: the problem is of the exercise's kind, has a prompt and finite numbers, and no
/// text shows a catalog key or an unfilled `{placeholder}`; its reference answer is
/// accepted and −1 × a matrix reference is not (every w negative: clipped away); each
/// concept mistake the maker names is kept (told apart from the reference); each named
/// mistake differs from the reference and is recognised as itself;
/// answers nudged away from the reference (and from every mistake) are rejected; the
/// scene's and the solution's states open in the lesson without a warning, and the lesson
/// has no warning about the solution's state. It panics with the seed and what failed.
fn audit(spec: &Spec, lesson: &mut dyn Lesson, seeds: std::ops::RangeInclusive<u32>) {
    let catalog = lesson.catalog();
    for seed in seeds {
        for lang in Language::ALL {
            let problem = spec.problem(seed, Text { catalog, lang });
            let made = spec.made(seed, Text { catalog, lang });
            let at = format!("{}/{} seed {seed} ({})", lesson.id(), spec.id, lang.code());
            assert_eq!(
                problem.expected.kind(),
                spec.kind,
                "{at}: the problem is not of the exercise's kind"
            );
            for text in shown_texts(&problem) {
                assert!(
                    !text.contains('{') && !text.contains('}'),
                    "{at}: a placeholder is left: {text}"
                );
            }
            if lang == Language::Pt {
                states_open_without_warnings(lesson, &problem, spec.warning_is_the_point, &at);
            }
            assert!(!problem.prompt.trim().is_empty(), "{at}: no prompt");
            assert!(
                !crate::i18n::looks_like_a_key(&problem.prompt),
                "{at}: the prompt is a catalog key: {}",
                problem.prompt
            );
            for text in problem.hints.iter().chain(&problem.solution) {
                assert!(
                    !crate::i18n::looks_like_a_key(text),
                    "{at}: a key shown: {text}"
                );
            }
            for mistake in &problem.mistakes {
                assert!(
                    !crate::i18n::looks_like_a_key(&mistake.feedback),
                    "{at}: a key shown: {}",
                    mistake.feedback
                );
            }
            for concept in made.mistakes.iter().filter(|m| m.concept) {
                assert!(
                    problem.mistakes.iter().any(|m| m.id == concept.id),
                    "{at}: the concept mistake {} gives (nearly) the right answer, or \
                     another concept's: the problem does not show what it teaches",
                    concept.id
                );
            }
            assert_finite(&problem, &at);
            let reference = problem.reference();
            let verdict = check(&problem, &reference, lang);
            assert!(
                verdict.correct,
                "{at}: the reference is rejected: {verdict:?}"
            );
            for mistake in &problem.mistakes {
                let verdict = check(&problem, &mistake.answer, lang);
                assert!(
                    !verdict.correct,
                    "{at}: mistake {} gives the right answer",
                    mistake.id
                );
                assert_eq!(
                    verdict.mistake,
                    Some(mistake.id),
                    "{at}: mistake {} not recognised: {verdict:?}",
                    mistake.id
                );
            }
            if let Expected::Matrix { rows, .. } = &problem.expected {
                let negated = rows
                    .iter()
                    .map(|r| r.iter().map(|v| -v).collect())
                    .collect();
                let verdict = check(&problem, &Answer::Matrix(negated), lang);
                assert!(
                    !verdict.correct,
                    "{at}: −1 × the reference is accepted: {verdict:?}"
                );
            }
            if let Some(wrong) = nudged(&problem, seed) {
                let verdict = check(&problem, &wrong, lang);
                assert!(
                    !verdict.correct,
                    "{at}: a wrong answer {wrong:?} is accepted"
                );
            }
        }
    }
}

/// Every text a problem shows: prompt, hints, solution, feedback, options, explanations.
fn shown_texts(problem: &Problem) -> Vec<String> {
    let mut texts = vec![problem.prompt.clone()];
    texts.extend(problem.hints.iter().cloned());
    texts.extend(problem.solution.iter().cloned());
    texts.extend(problem.mistakes.iter().map(|m| m.feedback.clone()));
    if let Expected::Choose {
        options,
        explanations,
        ..
    } = &problem.expected
    {
        texts.extend(options.iter().chain(explanations).cloned());
    }
    texts
}

fn assert_finite(problem: &Problem, at: &str) {
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite() && x.abs() < 1e6);
    for (name, given) in &problem.given {
        let ok = match given {
            Given::Number(x) => finite(&[*x]),
            Given::Vector(v) => finite(v),
            Given::Matrix(m) => m.iter().all(|r| finite(r)),
            Given::Text(t) => !t.is_empty(),
        };
        assert!(ok, "{at}: given {name} is degenerate: {given:?}");
    }
    match &problem.expected {
        Expected::Matrix { rows, .. } => {
            assert!(
                rows.iter().all(|r| finite(r) && r.len() == rows.len()),
                "{at}: {rows:?}"
            );
        }
        Expected::Point { value, names, .. } => {
            assert!(
                finite(value) && value.len() == names.len(),
                "{at}: {value:?}"
            );
        }
        Expected::Order { factors, shown } => {
            let (mut a, mut b) = (factors.clone(), shown.clone());
            a.sort();
            b.sort();
            assert_eq!(a, b, "{at}: the shown factors are not the factors");
            assert_ne!(
                factors, shown,
                "{at}: the factors are shown already in order"
            );
        }
        Expected::Choose {
            options,
            correct,
            explanations,
        } => {
            assert!(*correct < options.len(), "{at}: no right option");
            assert_eq!(
                options.len(),
                explanations.len(),
                "{at}: an option without explanation"
            );
        }
        Expected::Place {
            measure, target, ..
        } => {
            assert!(finite(target), "{at}: {target:?}");
            assert!(
                measure(&problem.scene_state).is_some(),
                "{at}: the exercise's own scene is degenerate"
            );
        }
    }
}

/// A wrong answer near the reference (for a place exercise: the scene's own start, which
/// must not already satisfy the goal).
fn nudged(problem: &Problem, seed: u32) -> Option<Answer> {
    let bump = 0.37 + f64::from(seed % 7) * 0.11;
    match &problem.expected {
        Expected::Matrix { rows, .. } => {
            let mut rows = rows.clone();
            let n = rows.len();
            let (r, c) = ((seed as usize) % n, (seed as usize / n) % n);
            rows[r][c] += bump;
            Some(Answer::Matrix(rows))
        }
        Expected::Point { value, .. } => {
            let mut value = value.clone();
            let i = seed as usize % value.len().max(1);
            if let Some(v) = value.get_mut(i) {
                *v += bump;
            }
            Some(Answer::Point(value))
        }
        Expected::Order { factors, .. } => {
            let mut wrong = factors.clone();
            wrong.rotate_left(1);
            (wrong != *factors).then_some(Answer::Order(wrong))
        }
        Expected::Choose {
            options, correct, ..
        } => Some(Answer::Choice((correct + 1) % options.len().max(1))),
        Expected::Place { .. } => Some(Answer::State(problem.scene_state.clone())),
    }
}
