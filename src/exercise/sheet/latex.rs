//! The problems' text as LaTeX that pdflatex compiles: prose in text mode, and every formula
//! — a word with a digit, an operator, a Greek letter, a sub- or superscript — typeset as
//! mathematics (`θ_y` → `$\theta_{y}$`, `M·p` → `$M\cdot p$`, `x₀` → `$x_{0}$`). OpenGL calls
//! are set as code. Only ASCII and the Latin-1 letters of Portuguese reach the output.

use std::fmt::Write;

/// `text` as LaTeX: prose escaped, formulas in `$…$`, OpenGL calls in `\texttt`.
pub fn prose(text: &str) -> String {
    let words: Vec<&str> = text.split(' ').collect();
    let mut out = String::with_capacity(text.len() + text.len() / 2);
    let mut formula: Vec<&str> = Vec::new();
    let mut i = 0;
    while i < words.len() {
        let (lead, core, trail) = split_punctuation(words[i]);
        let spans = is_code(core)
            || (is_formula(core) && bracket_balance(core) > 0 && closes_soon(&words[i..]));
        if spans {
            // A call, or a formula with an open bracket (`max(r·v, 0)^α`), runs to its
            // closing bracket, over the spaces between its arguments.
            let start = i;
            i = span_end(&words, i);
            let whole = words[start..=i].join(" ");
            let (lead, core, trail) = split_punctuation(&whole);
            flush(&mut formula, &mut out);
            space_before(&mut out, start);
            out.push_str(&plain(lead));
            if is_code(core) {
                let _ = write!(out, "\\texttt{{{}}}", code(core));
            } else {
                let _ = write!(out, "${}$", math(core));
            }
            out.push_str(&plain(trail));
        } else if is_formula(core) || is_variable(&words, i) {
            if formula.is_empty() {
                space_before(&mut out, i);
                out.push_str(&plain(lead));
            } else if !lead.is_empty() {
                flush(&mut formula, &mut out);
                out.push(' ');
                out.push_str(&plain(lead));
            }
            formula.push(core);
            if !trail.is_empty() {
                flush(&mut formula, &mut out);
                out.push_str(&plain(trail));
            }
        } else {
            flush(&mut formula, &mut out);
            space_before(&mut out, i);
            out.push_str(&plain(words[i]));
        }
        i += 1;
    }
    flush(&mut formula, &mut out);
    out
}

/// Writes the formula gathered so far, if any, in `$…$`.
fn flush(formula: &mut Vec<&str>, out: &mut String) {
    if !formula.is_empty() {
        let _ = write!(out, "${}$", math(&formula.join(" ")));
        formula.clear();
    }
}

/// The last word of the bracket that `words[start]` opens.
fn span_end(words: &[&str], start: usize) -> usize {
    let mut depth = 0_i32;
    let mut i = start;
    loop {
        depth += bracket_balance(words[i]);
        if depth <= 0 || i + 1 == words.len() {
            return i;
        }
        i += 1;
    }
}

/// Whether `words[i]` is a one-letter variable: a letter beside an operator (`z = −0,5`),
/// not Portuguese's "e" and "a", which are words too.
fn is_variable(words: &[&str], i: usize) -> bool {
    let operator_at = |word: &str, end: bool| {
        let core = split_punctuation(word).1;
        let c = if end {
            core.chars().last()
        } else {
            core.chars().next()
        };
        c.is_some_and(|c| "=+−-·×÷<>≤≥≈≠/^_".contains(c))
    };
    let core = split_punctuation(words[i]).1.trim_start_matches('(');
    core.len() == 1
        && core.chars().all(|c| c.is_ascii_alphabetic())
        && ((i > 0 && operator_at(words[i - 1], true))
            || words.get(i + 1).is_some_and(|w| operator_at(w, false)))
}

/// Whether the bracket the first word opens closes within a few words (a formula's
/// arguments, not a parenthesis of prose).
fn closes_soon(words: &[&str]) -> bool {
    let mut depth = 0;
    for word in words.iter().take(8) {
        let core = split_punctuation(word).1;
        if !is_formula(core) && core.chars().count() > 1 {
            return false;
        }
        depth += bracket_balance(word);
        if depth <= 0 {
            return true;
        }
    }
    false
}

/// A given's name: a symbol (`k`, `x₀`, `θ (°)`, `h = dt`) as mathematics, a longer name
/// (`integrador`) as prose.
pub fn name(text: &str) -> String {
    let short = text.chars().count() <= 3 && text.chars().all(char::is_alphanumeric);
    if short || is_formula(text) {
        format!("${}$", math(text))
    } else {
        prose(text)
    }
}

/// Opening minus closing round brackets in a word.
fn bracket_balance(word: &str) -> i32 {
    word.chars()
        .map(|c| match c {
            '(' => 1,
            ')' => -1,
            _ => 0,
        })
        .sum()
}

fn space_before(out: &mut String, index: usize) {
    if index > 0 {
        out.push(' ');
    }
}

/// A word's leading quotes and its trailing prose punctuation (`,` `.` `;` `:` `?` `!` and
/// quotes), apart from its core; a formula keeps its brackets.
fn split_punctuation(word: &str) -> (&str, &str, &str) {
    let core_start = word
        .char_indices()
        .find(|(_, c)| !matches!(c, '"' | '“' | '«'))
        .map_or(word.len(), |(i, _)| i);
    let rest = &word[core_start..];
    let mut end = rest.len();
    for (i, c) in rest.char_indices().rev() {
        let closing_bracket_of_prose = c == ')' && !rest[..i].contains('(');
        if matches!(c, ',' | '.' | ';' | ':' | '?' | '!' | '"' | '”' | '»')
            || closing_bracket_of_prose
        {
            end = i;
        } else {
            break;
        }
    }
    (&word[..core_start], &rest[..end], &rest[end..])
}

/// Whether a word is an OpenGL call or a link (set as code).
fn is_code(word: &str) -> bool {
    let gl = word.starts_with("gl") && word[2..].starts_with(|c: char| c.is_ascii_uppercase());
    let glu = word.starts_with("glu") && word[3..].starts_with(|c: char| c.is_ascii_uppercase());
    gl || glu || word.contains('&') || word.contains("GL_")
}

/// Whether a word is (part of) a formula.
fn is_formula(word: &str) -> bool {
    word.chars().any(|c| {
        c.is_ascii_digit()
            || matches!(
                c,
                '=' | '+' | '<' | '>' | '_' | '^' | '/' | '|' | '*' | '−' | '·' | '×' | '÷'
            )
            || greek(c).is_some()
            || symbol(c).is_some()
            || script(c).is_some()
    })
}

/// Prose in text mode: LaTeX's specials escaped, dashes and ellipses as LaTeX writes them;
/// a stray symbol (an arrow in a button's name) in math mode.
pub fn plain(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '\\' => out.push_str("\\textbackslash{}"),
            '{' | '}' | '$' | '&' | '#' | '_' | '%' => {
                out.push('\\');
                out.push(c);
            }
            '^' => out.push_str("\\^{}"),
            '~' => out.push_str("\\~{}"),
            '–' => out.push_str("--"),
            '—' => out.push_str("---"),
            '…' => out.push_str("\\ldots{}"),
            '“' | '”' | '«' | '»' => out.push('"'),
            c if c.is_ascii() || latin_letter(c) => out.push(c),
            c => {
                out.push('$');
                out.push_str(&math(&c.to_string()));
                out.push('$');
            }
        }
    }
    out
}

/// Code in `\texttt`: specials escaped, the true minus as a hyphen.
fn code(text: &str) -> String {
    text.chars()
        .map(|c| match c {
            '−' => "-".to_owned(),
            '\\' => "\\textbackslash{}".to_owned(),
            '{' | '}' | '$' | '&' | '#' | '_' | '%' => format!("\\{c}"),
            '^' => "\\^{}".to_owned(),
            '~' => "\\~{}".to_owned(),
            c if c.is_ascii() || latin_letter(c) => c.to_string(),
            c => format!("${}$", math(&c.to_string())),
        })
        .collect()
}

/// Letters pdflatex takes as they are (UTF-8 input, T1 fonts): Portuguese's accented ones.
fn latin_letter(c: char) -> bool {
    (matches!(c, 'À'..='ÿ') && c != '×' && c != '÷') || c == 'ª' || c == 'º'
}

/// A formula in math mode: words of several letters upright, sub- and superscripts grouped.
pub fn math(formula: &str) -> String {
    let chars: Vec<char> = formula.chars().collect();
    let mut out = String::with_capacity(formula.len() * 2);
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_ascii_alphabetic() {
            let start = i;
            while i < chars.len() && chars[i].is_ascii_alphabetic() {
                i += 1;
            }
            out.push_str(&word(&chars[start..i].iter().collect::<String>()));
            continue;
        }
        if c == '_' || c == '^' {
            i += 1;
            out.push(c);
            out.push('{');
            out.push_str(&math(&script_atom(&chars, &mut i)));
            out.push('}');
            continue;
        }
        if let Some((kind, _)) = script(c) {
            // A run of Unicode sub- or superscripts (⁻¹) as one group.
            let mut group = String::new();
            while let Some((k, s)) = chars.get(i).and_then(|c| script(*c)) {
                if k != kind {
                    break;
                }
                group.push_str(s);
                i += 1;
            }
            let _ = write!(out, "{kind}{{{group}}}");
            continue;
        }
        out.push_str(&math_char(
            c,
            chars.get(i.wrapping_sub(1)),
            chars.get(i + 1),
        ));
        i += 1;
    }
    out
}

/// What follows `_` or `^`: a bracketed group, or a run of letters and digits (one Greek
/// letter counts as one).
fn script_atom(chars: &[char], i: &mut usize) -> String {
    let start = *i;
    if chars.get(*i) == Some(&'(') {
        let mut depth = 0;
        while *i < chars.len() {
            match chars[*i] {
                '(' => depth += 1,
                ')' => depth -= 1,
                _ => {}
            }
            *i += 1;
            if depth == 0 {
                break;
            }
        }
    } else {
        while *i < chars.len() && (chars[*i].is_alphanumeric() || chars[*i] == '−') {
            *i += 1;
        }
    }
    chars[start..*i].iter().collect()
}

/// A run of ASCII letters in math mode: one letter is a variable; a known function is its
/// operator; a longer word is set upright.
fn word(w: &str) -> String {
    match w {
        "cos" | "sin" | "tan" | "cot" | "max" | "min" | "exp" | "log" | "det" => format!("\\{w} "),
        _ if w.len() == 1 => w.to_owned(),
        _ => format!("\\mathrm{{{w}}}"),
    }
}

fn math_char(c: char, before: Option<&char>, after: Option<&char>) -> String {
    let digit = |c: Option<&char>| c.is_some_and(char::is_ascii_digit);
    if let Some(name) = greek(c) {
        return format!("\\{name} ");
    }
    if let Some(latex) = symbol(c) {
        return latex.to_owned();
    }
    match c {
        ',' if digit(before) && digit(after) => "{,}".to_owned(),
        '\\' => "\\backslash ".to_owned(),
        '{' | '}' | '$' | '&' | '#' | '%' => format!("\\{c}"),
        '~' => "\\sim ".to_owned(),
        '"' => "\\mbox{\"}".to_owned(),
        c if c.is_ascii() => c.to_string(),
        c if latin_letter(c) => format!("\\mbox{{{c}}}"),
        _ => "\\diamond ".to_owned(),
    }
}

/// The operators and signs of the texts, in math mode.
fn symbol(c: char) -> Option<&'static str> {
    Some(match c {
        '−' => "-",
        '·' => "\\cdot ",
        '×' => "\\times ",
        '÷' => "\\div ",
        '±' => "\\pm ",
        '≤' => "\\le ",
        '≥' => "\\ge ",
        '≈' => "\\approx ",
        '≠' => "\\neq ",
        '→' => "\\to ",
        '←' => "\\leftarrow ",
        '⇤' => "\\mid\\!\\leftarrow ",
        '∈' => "\\in ",
        '√' => "\\surd ",
        '∫' => "\\int ",
        '°' => "^{\\circ}",
        '′' => "'",
        '‖' => "\\| ",
        '…' => "\\ldots ",
        '½' => "\\tfrac{1}{2}",
        '▶' => "\\triangleright ",
        '◀' => "\\triangleleft ",
        '▼' | '▾' => "\\bigtriangledown ",
        '–' => "\\mbox{--}",
        '—' => "\\mbox{---}",
        _ => return None,
    })
}

/// Unicode sub- and superscripts: (`_` or `^`, what they write).
fn script(c: char) -> Option<(char, &'static str)> {
    const SUB: [&str; 10] = ["0", "1", "2", "3", "4", "5", "6", "7", "8", "9"];
    Some(match c {
        '₀'..='₉' => ('_', SUB[(c as u32 - '₀' as u32) as usize]),
        '⁰' => ('^', "0"),
        '¹' => ('^', "1"),
        '²' => ('^', "2"),
        '³' => ('^', "3"),
        '⁴'..='⁹' => ('^', SUB[(c as u32 - '⁰' as u32) as usize]),
        '⁻' => ('^', "-"),
        'ⁿ' => ('^', "n"),
        _ => return None,
    })
}

/// The LaTeX name of a Greek letter.
fn greek(c: char) -> Option<&'static str> {
    Some(match c {
        'α' => "alpha",
        'β' => "beta",
        'γ' => "gamma",
        'δ' => "delta",
        'ε' => "varepsilon",
        'θ' => "theta",
        'κ' => "kappa",
        'λ' => "lambda",
        'μ' => "mu",
        'π' => "pi",
        'ρ' => "rho",
        'σ' => "sigma",
        'τ' => "tau",
        'φ' => "varphi",
        'ψ' => "psi",
        'ω' => "omega",
        'Δ' => "Delta",
        'Ω' => "Omega",
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formulas_are_typeset_as_mathematics() {
        assert_eq!(prose("at z = −0,5."), "at $z = -0{,}5$.");
        assert_eq!(prose("the angle θ_y"), "the angle $\\theta _{y}$");
        assert_eq!(prose("M·p"), "$M\\cdot p$");
        assert_eq!(prose("from x₀"), "from $x_{0}$");
        assert_eq!(prose("(M⁻¹)^T"), "$(M^{-1})^{T}$");
        assert_eq!(prose("50% of a_b"), "$50\\%$ of $a_{b}$");
        assert_eq!(
            prose("call glOrtho(−2.5, 2.5, −1, 1, 1, 8)."),
            "call \\texttt{glOrtho(-2.5, 2.5, -1, 1, 1, 8)}."
        );
        assert_eq!(prose("a “quote”"), "a \"quote\"");
        assert_eq!(prose("k_s · I_s"), "$k_{s} \\cdot  I_{s}$");
        assert_eq!(
            prose("O termo max(r·v, 0)^α."),
            "O termo $\\max (r\\cdot v, 0)^{\\alpha }$."
        );
    }

    #[test]
    fn every_character_of_every_catalog_comes_out_as_ascii_or_a_portuguese_letter() {
        let mut catalogs: Vec<&crate::i18n::Catalog> = crate::lessons::registry()
            .iter()
            .map(|lesson| lesson.catalog())
            .collect();
        catalogs.push(crate::i18n::shell());
        for catalog in catalogs {
            for lang in crate::i18n::Language::ALL {
                for (key, text) in catalog.texts(lang) {
                    let latex = prose(text);
                    assert!(
                        latex.chars().all(|c| c.is_ascii() || latin_letter(c)),
                        "{key}: {latex}"
                    );
                    assert!(!latex.contains("\\diamond"), "{key}: {text} → {latex}");
                }
            }
        }
    }
}
