//! An exercise's texts, under the one key convention of the catalogs: exercise `<id>` has
//! `exercise_<id>_title`, `_prompt`, `_hint_1` … `_hint_n`, `_solution_1` … `_solution_n`
//! and one key per named mistake, `exercise_<id>_<mistake id>`. The numbers of a problem
//! fill their `{placeholders}`.

use super::{Answer, Expected, Given, Mistake, Problem};
use crate::i18n::Text;

/// The texts of one exercise in one language, with the placeholders its problem fills.
#[derive(Clone)]
pub struct Texts {
    text: Text,
    id: &'static str,
    args: Vec<(&'static str, String)>,
}

impl Texts {
    /// Exercise `id`'s texts in the language of `text` (the lesson's catalog).
    pub fn new(text: Text, id: &'static str) -> Self {
        Self {
            text,
            id,
            args: Vec::new(),
        }
    }

    /// The catalog key of the exercise's title.
    pub fn title_key(id: &str) -> String {
        format!("exercise_{id}_title")
    }

    /// Fills `{name}` with `value` in every text from now on.
    pub fn set(&mut self, name: &'static str, value: impl Into<String>) {
        let value = value.into();
        match self.args.iter_mut().find(|(n, _)| *n == name) {
            Some((_, old)) => *old = value,
            None => self.args.push((name, value)),
        }
    }

    /// [`Texts::set`] for several placeholders.
    pub fn set_all(&mut self, args: impl IntoIterator<Item = (&'static str, String)>) {
        for (name, value) in args {
            self.set(name, value);
        }
    }

    /// Part `part` of the exercise's texts: `exercise_<id>_<part>`, filled.
    pub fn part(&self, part: &str) -> String {
        self.lesson(&format!("exercise_{}_{part}", self.id))
    }

    /// [`Texts::part`] with placeholders of its own besides the shared ones (two steps of a
    /// solution naming different cells `{a}`).
    pub fn part_with(&self, part: &str, own: &[(&str, String)]) -> String {
        let key = format!("exercise_{}_{part}", self.id);
        let mut args: Vec<(&str, String)> = own.to_vec();
        args.extend(self.args.iter().map(|(n, v)| (*n, v.clone())));
        self.text.fill(&key, &args)
    }

    /// A text of the lesson outside the exercise's own keys (a given's name shared by the
    /// lesson's exercises), filled.
    pub fn lesson(&self, key: &str) -> String {
        self.text.fill(key, &self.args)
    }

    /// A problem asking for `expected` from `given`, with the exercise's prompt, hints and
    /// worked solution: every `hint_<n>` and `solution_<n>` the catalog has, from 1 on, filled.
    /// The maker adds the mistakes and the states the views show.
    pub fn problem(&self, given: Vec<(String, Given)>, expected: Expected) -> Problem {
        Problem {
            prompt: self.part("prompt"),
            given,
            expected,
            mistakes: Vec::new(),
            hints: self.numbered("hint"),
            solution: self.numbered("solution"),
            scene_state: String::new(),
            solution_state: String::new(),
        }
    }

    /// `<part>_1`, `<part>_2` … as far as the catalog goes (twelve at most).
    fn numbered(&self, part: &str) -> Vec<String> {
        (1..=12)
            .map(|k| format!("{part}_{k}"))
            .take_while(|numbered| {
                self.text
                    .catalog
                    .contains(&format!("exercise_{}_{numbered}", self.id))
            })
            .map(|numbered| self.part(&numbered))
            .collect()
    }

    /// A named mistake, said with its own text (`exercise_<id>_<mistake id>`).
    pub fn mistake(&self, id: &'static str, answer: Answer) -> Mistake {
        Mistake::new(id, answer, self.part(id))
    }

    /// A mistake that is the exercise's concept: the problem exists to tell it from the
    /// right answer (the audit keeps it told apart in every seed).
    pub fn concept(&self, id: &'static str, answer: Answer) -> Mistake {
        Mistake {
            concept: true,
            ..self.mistake(id, answer)
        }
    }

    /// The lesson's texts in this language, without the placeholders.
    pub fn text(&self) -> Text {
        self.text
    }
}
