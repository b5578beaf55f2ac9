//! A printable problem sheet: one variant per seed and an answer key, in LaTeX or Markdown —
//! what a teacher hands out. Made from the same problems the app checks. The LaTeX compiles
//! with pdflatex (the test command compiles one sheet per lesson and language).

mod latex;

use std::fmt::Write;

use super::numbers::{show, show_vector};
use super::{answer_json, Answer, Expected, Given, Problem};
use crate::i18n::{prose, Language};
use latex::{math, plain};

/// The sheet's format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Latex,
    Markdown,
}

impl Format {
    /// By the output file's extension (`.tex`, else Markdown).
    pub fn for_path(path: &str) -> Self {
        if std::path::Path::new(path)
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("tex"))
        {
            Self::Latex
        } else {
            Self::Markdown
        }
    }
}

/// One variant on the sheet.
pub struct Entry {
    pub exercise_title: String,
    pub seed: u32,
    pub problem: Problem,
}

/// Prose of a problem as LaTeX (see [`latex::prose`]).
fn tex(text: &str) -> String {
    latex::prose(text)
}

/// A number in math mode, in the language's notation (`-0{,}5` in Portuguese).
fn tex_number(v: f64, lang: Language) -> String {
    math(&prose(lang, &show(v)))
}

fn tex_matrix(rows: &[Vec<f64>], lang: Language) -> String {
    let body: Vec<String> = rows
        .iter()
        .map(|r| {
            r.iter()
                .map(|v| tex_number(*v, lang))
                .collect::<Vec<_>>()
                .join(" & ")
        })
        .collect();
    format!(
        "$\\begin{{pmatrix}} {} \\end{{pmatrix}}$",
        body.join(" \\\\ ")
    )
}

fn given_text(given: &Given, format: Format, lang: Language) -> String {
    match (given, format) {
        (Given::Number(x), Format::Latex) => format!("${}$", tex_number(*x, lang)),
        (Given::Number(x), Format::Markdown) => prose(lang, &show(*x)),
        (Given::Vector(v), Format::Latex) => format!("${}$", math(&prose(lang, &show_vector(v)))),
        (Given::Vector(v), Format::Markdown) => prose(lang, &show_vector(v)),
        (Given::Matrix(m), Format::Latex) => tex_matrix(m, lang),
        (Given::Matrix(m), Format::Markdown) => markdown_matrix(m),
        (Given::Text(t), Format::Latex) => tex(t),
        (Given::Text(t), Format::Markdown) => t.clone(),
    }
}

fn markdown_matrix(rows: &[Vec<f64>]) -> String {
    let body: Vec<String> = rows
        .iter()
        .map(|r| r.iter().map(|v| show(*v)).collect::<Vec<_>>().join(", "))
        .collect();
    format!("[[{}]]", body.join("], ["))
}

/// The reference answer in the sheet's format.
fn answer_text(problem: &Problem, format: Format, lang: Language) -> String {
    match (&problem.expected, problem.reference(), format) {
        (_, Answer::Matrix(rows), Format::Latex) => tex_matrix(&rows, lang),
        (_, Answer::Matrix(rows), Format::Markdown) => markdown_matrix(&rows),
        (
            Expected::Choose {
                options, correct, ..
            },
            _,
            f,
        ) => {
            let option = options.get(*correct).cloned().unwrap_or_default();
            let label = char::from(b'a' + (*correct as u8).min(25));
            if f == Format::Latex {
                format!("({label}) {}", tex(&option))
            } else {
                format!("({label}) {option}")
            }
        }
        (Expected::Place { target, names, .. }, _, f) => {
            let text = format!(
                "({}) = {}",
                names.join(", "),
                prose(lang, &show_vector(target))
            );
            if f == Format::Latex {
                tex(&text)
            } else {
                text
            }
        }
        (_, Answer::Point(value), Format::Latex) => {
            format!("${}$", math(&prose(lang, &show_vector(&value))))
        }
        (_, Answer::Point(value), Format::Markdown) => prose(lang, &show_vector(&value)),
        (_, Answer::Order(factors), Format::Latex) => tex(&factors.join(" · ")),
        (_, Answer::Order(factors), Format::Markdown) => factors.join(" · "),
        (_, answer, Format::Latex) => plain(&answer_json(&answer).to_string()),
        (_, answer, Format::Markdown) => answer_json(&answer).to_string(),
    }
}

/// The options of a choice, or the factors to order, as the student gets them.
fn choices(problem: &Problem) -> Vec<String> {
    match &problem.expected {
        Expected::Choose { options, .. } => options
            .iter()
            .enumerate()
            .map(|(i, o)| format!("({}) {o}", char::from(b'a' + (i as u8).min(25))))
            .collect(),
        Expected::Order { shown, .. } => vec![shown.join("   ")],
        _ => Vec::new(),
    }
}

/// The whole sheet, its numbers in the notation of `lang`.
pub fn write(
    title: &str,
    key_title: &str,
    entries: &[Entry],
    format: Format,
    lang: Language,
) -> String {
    match format {
        Format::Latex => latex_sheet(title, key_title, entries, lang),
        Format::Markdown => markdown(title, key_title, entries, lang),
    }
}

fn latex_sheet(title: &str, key_title: &str, entries: &[Entry], lang: Language) -> String {
    let mut s = String::from(
        "\\documentclass[a4paper,11pt]{article}\n\\usepackage[utf8]{inputenc}\n\\usepackage[T1]{fontenc}\n\\usepackage{amsmath}\n\\usepackage[margin=2cm]{geometry}\n\\begin{document}\n",
    );
    let _ = writeln!(s, "\\section*{{{}}}\n\\begin{{enumerate}}", tex(title));
    for e in entries {
        let _ = writeln!(
            s,
            "\\item \\textbf{{{}}} (seed {})\\par\n{}",
            tex(&e.exercise_title),
            e.seed,
            tex(&e.problem.prompt)
        );
        if !e.problem.given.is_empty() {
            s.push_str("\\begin{itemize}\n");
            for (name, given) in &e.problem.given {
                let _ = writeln!(
                    s,
                    "\\item {} = {}",
                    latex::name(name),
                    given_text(given, Format::Latex, lang)
                );
            }
            s.push_str("\\end{itemize}\n");
        }
        let options = choices(&e.problem);
        if !options.is_empty() {
            s.push_str("\\begin{itemize}\n");
            for line in options {
                let _ = writeln!(s, "\\item[] {}", tex(&line));
            }
            s.push_str("\\end{itemize}\n");
        }
    }
    s.push_str("\\end{enumerate}\n\\newpage\n");
    let _ = writeln!(s, "\\section*{{{}}}\n\\begin{{enumerate}}", tex(key_title));
    for e in entries {
        let _ = writeln!(s, "\\item {}", answer_text(&e.problem, Format::Latex, lang));
    }
    s.push_str("\\end{enumerate}\n\\end{document}\n");
    s
}

fn markdown(title: &str, key_title: &str, entries: &[Entry], lang: Language) -> String {
    let mut s = format!("# {title}\n\n");
    for (i, e) in entries.iter().enumerate() {
        let _ = write!(
            s,
            "{}. **{}** (seed {})\n\n   {}\n\n",
            i + 1,
            e.exercise_title,
            e.seed,
            e.problem.prompt
        );
        for (name, given) in &e.problem.given {
            let _ = writeln!(
                s,
                "   - {name} = {}",
                given_text(given, Format::Markdown, lang)
            );
        }
        for line in choices(&e.problem) {
            let _ = writeln!(s, "   - {line}");
        }
        s.push('\n');
    }
    let _ = write!(s, "# {key_title}\n\n");
    for (i, e) in entries.iter().enumerate() {
        let _ = writeln!(
            s,
            "{}. {}",
            i + 1,
            answer_text(&e.problem, Format::Markdown, lang)
        );
    }
    s
}

/// Whether a LaTeX text is well formed as far as a sheet goes: braces balance (outside
/// `\{` and `\}`), every `\begin{x}` has its `\end{x}` in order, and it is a whole document.
pub fn latex_is_well_formed(text: &str) -> Result<(), String> {
    let mut depth = 0_i64;
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' => {
                chars.next();
            }
            '{' => depth += 1,
            '}' => {
                depth -= 1;
                if depth < 0 {
                    return Err("a } closes nothing".to_owned());
                }
            }
            _ => {}
        }
    }
    if depth != 0 {
        return Err(format!("{depth} braces left open"));
    }
    let mut stack: Vec<String> = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find(['\\']) {
        rest = &rest[i + 1..];
        for (word, opens) in [("begin{", true), ("end{", false)] {
            if let Some(after) = rest.strip_prefix(word) {
                let name = after.split('}').next().unwrap_or_default().to_owned();
                if opens {
                    stack.push(name);
                } else if stack.pop().as_deref() != Some(name.as_str()) {
                    return Err(format!("\\end{{{name}}} does not match its \\begin"));
                }
            }
        }
    }
    if !stack.is_empty() {
        return Err(format!("unclosed environments: {stack:?}"));
    }
    if !text.contains("\\documentclass") || !text.contains("\\end{document}") {
        return Err("not a whole document".to_owned());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_checker_of_well_formed_latex_finds_what_breaks_a_document() {
        let ok = "\\documentclass{article}\\begin{document}\\begin{enumerate}\\item \\{x\\}\\end{enumerate}\\end{document}";
        assert!(latex_is_well_formed(ok).is_ok());
        assert!(
            latex_is_well_formed("\\documentclass{article}\\begin{document}{\\end{document}")
                .is_err()
        );
        assert!(latex_is_well_formed(
            "\\documentclass{article}\\begin{document}\\begin{itemize}\\end{document}"
        )
        .is_err());
        assert!(latex_is_well_formed("\\begin{document}\\end{document}").is_err());
        assert_eq!(plain("a_b & 50% {x}"), "a\\_b \\& 50\\% \\{x\\}");
    }
}
