//! Lesson prose with a tiny markup: `## ` headings, `- ` bullets, blank lines between
//! paragraphs, `*word*` in italics — and formulas typeset as they are written: `x_l`, `k_s`,
//! `M_orth` get their subscripts lowered, `(r·v)^α`, `4^level` their superscripts raised.

use egui::RichText;

/// One block of lesson text.
#[derive(Debug, PartialEq)]
pub enum Block<'a> {
    Heading(&'a str),
    Paragraph(String),
    Bullet(&'a str),
    /// A line that is only a matrix, `[[a, b], [c, d]]` (optionally `M = ` before it): set
    /// as a grid, row by row.
    Matrix {
        name: Option<&'a str>,
        rows: Vec<Vec<String>>,
    },
}

/// The rows of a matrix written `[[a, b], [c, d]]`, when `text` is exactly that (cells may
/// hold brackets of their own, as in `2n/(r−l)`).
fn matrix_rows(text: &str) -> Option<Vec<Vec<String>>> {
    let inner = text.trim().strip_prefix("[[")?.strip_suffix("]]")?;
    let rows: Vec<Vec<String>> = inner
        .split("], [")
        .map(|row| row.split(", ").map(|c| c.trim().to_owned()).collect())
        .collect();
    let width = rows.first()?.len();
    let well_formed = width > 1
        && rows.len() > 1
        && rows.iter().all(|r| r.len() == width)
        && rows
            .iter()
            .flatten()
            .all(|c| !c.is_empty() && !c.contains('['));
    well_formed.then_some(rows)
}

/// A bullet that is only a matrix, possibly named (`N = [[…]]`).
fn matrix_block(item: &str) -> Option<Block<'_>> {
    if let Some(rows) = matrix_rows(item) {
        return Some(Block::Matrix { name: None, rows });
    }
    let (name, literal) = item.split_once(" = ")?;
    let name = name.trim();
    if name.is_empty() || name.contains(' ') {
        return None;
    }
    matrix_rows(literal).map(|rows| Block::Matrix {
        name: Some(name),
        rows,
    })
}

/// Splits prose into blocks.
pub fn blocks(text: &str) -> Vec<Block<'_>> {
    let mut out = Vec::new();
    let mut paragraph: Vec<&str> = Vec::new();
    let flush = |paragraph: &mut Vec<&str>, out: &mut Vec<Block>| {
        if !paragraph.is_empty() {
            out.push(Block::Paragraph(paragraph.join(" ")));
            paragraph.clear();
        }
    };
    for line in text.lines().map(str::trim) {
        if line.is_empty() {
            flush(&mut paragraph, &mut out);
        } else if let Some(heading) = line.strip_prefix("## ") {
            flush(&mut paragraph, &mut out);
            out.push(Block::Heading(heading));
        } else if let Some(item) = line.strip_prefix("- ") {
            flush(&mut paragraph, &mut out);
            out.push(matrix_block(item).unwrap_or(Block::Bullet(item)));
        } else {
            paragraph.push(line);
        }
    }
    flush(&mut paragraph, &mut out);
    out
}

/// How a piece of a line is set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Position {
    Normal,
    /// Lowered and smaller: `l` in `x_l`.
    Subscript,
    /// Raised and smaller: `α` in `(r·v)^α`.
    Superscript,
}

/// A run of a line with one setting.
#[derive(Debug, PartialEq)]
pub struct Span {
    pub text: String,
    pub position: Position,
    pub italics: bool,
}

/// Whether `c` can carry a subscript as a one-letter symbol (`x`, `M`, `ω`, `∫`).
fn is_symbol(c: char) -> bool {
    c.is_alphabetic() || matches!(c, '∫' | 'Σ' | ')')
}

/// Whether `c` may be part of a sub- or superscript written without braces.
fn is_script(c: char) -> bool {
    c.is_alphanumeric()
}

/// Splits a line into runs: `*…*` in italics; `_` after a one-letter symbol lowers the word
/// that follows (`x_l`, `M_orth`; `GL_POSITION` and `rh_gl` stay as written, their base being
/// longer); `^` raises the word, the `(…)` group or the one character that follows.
pub fn spans(text: &str) -> Vec<Span> {
    let chars: Vec<char> = text.chars().collect();
    let mut spans: Vec<Span> = Vec::new();
    let mut italics = false;
    let push = |text: String, position: Position, italics: bool, spans: &mut Vec<Span>| {
        if text.is_empty() {
            return;
        }
        match spans.last_mut() {
            Some(last) if last.position == position && last.italics == italics => {
                last.text.push_str(&text);
            }
            _ => spans.push(Span {
                text,
                position,
                italics,
            }),
        }
    };
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let one_letter_base = i >= 1
            && is_symbol(chars[i - 1])
            && (i < 2 || !(chars[i - 2].is_alphanumeric() || chars[i - 2] == '_'));
        let script_end = |start: usize| {
            let mut end = start;
            while end < chars.len() && is_script(chars[end]) {
                end += 1;
            }
            end
        };
        match c {
            '*' => {
                italics = !italics;
                i += 1;
            }
            '_' if one_letter_base && chars.get(i + 1).copied().is_some_and(is_script) => {
                let end = script_end(i + 1);
                // `a_b_c` is an identifier, not a subscript.
                if chars.get(end) == Some(&'_') {
                    push("_".into(), Position::Normal, italics, &mut spans);
                    i += 1;
                } else {
                    let script: String = chars[i + 1..end].iter().collect();
                    push(script, Position::Subscript, italics, &mut spans);
                    i = end;
                }
            }
            '^' if i >= 1 && !chars[i - 1].is_whitespace() && i + 1 < chars.len() => {
                let start = i + 1;
                let end = if chars[start] == '(' {
                    chars[start..]
                        .iter()
                        .position(|&c| c == ')')
                        .map_or(start + 1, |p| start + p + 1)
                } else if is_script(chars[start]) {
                    script_end(start)
                } else {
                    start + 1
                };
                let script: String = chars[start..end].iter().collect();
                push(script, Position::Superscript, italics, &mut spans);
                i = end;
            }
            _ => {
                push(c.to_string(), Position::Normal, italics, &mut spans);
                i += 1;
            }
        }
    }
    spans
}

fn rich_line(ui: &mut egui::Ui, text: &str) -> egui::Response {
    let color = ui.visuals().text_color();
    line(ui, text, color)
}

/// One line of text in `color` with its formulas typeset (`(M⁻¹)^T`, `k_s`, `*word*`), as
/// the lesson text sets them: for notices and terms that name a formula.
pub fn line(ui: &mut egui::Ui, text: &str, color: egui::Color32) -> egui::Response {
    let mut job = egui::text::LayoutJob::default();
    let style = ui.style();
    let body = egui::TextStyle::Body.resolve(style);
    let small = egui::FontId::new(body.size * 0.72, body.family.clone());
    for span in spans(text) {
        let (font_id, valign) = match span.position {
            Position::Normal => (body.clone(), egui::Align::Center),
            Position::Subscript => (small.clone(), egui::Align::BOTTOM),
            Position::Superscript => (small.clone(), egui::Align::TOP),
        };
        let format = egui::TextFormat {
            font_id,
            color,
            italics: span.italics,
            valign,
            ..Default::default()
        };
        job.append(&span.text, 0.0, format);
    }
    job.wrap.max_width = ui.available_width();
    ui.label(job)
}

/// A fraction written `a/b` at the top level (outside brackets), as (sign, numerator,
/// denominator) with the brackets around either part dropped: `(r+l)/(r−l)` is
/// ("", "r+l", "r−l"), `−1/y_l` is ("−", "1", "y_l"). `None` for anything else.
pub fn fraction_parts(text: &str) -> Option<(&str, &str, &str)> {
    let (sign, body) = match text.strip_prefix('−') {
        Some(rest) => ("−", rest),
        None => ("", text),
    };
    let mut depth = 0i32;
    let mut slash = None;
    for (i, c) in body.char_indices() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            '/' if depth == 0 => {
                if slash.is_some() {
                    return None;
                }
                slash = Some(i);
            }
            _ => {}
        }
    }
    let slash = slash?;
    Some((
        sign,
        without_brackets(&body[..slash])?,
        without_brackets(&body[slash + 1..])?,
    ))
}

/// A part of a fraction, trimmed, without the brackets that wrap all of it; `None` if empty.
fn without_brackets(part: &str) -> Option<&str> {
    let part = part.trim();
    if part.is_empty() {
        return None;
    }
    match part.strip_prefix('(').and_then(|p| p.strip_suffix(')')) {
        Some(inner) if !inner.contains(['(', ')']) => Some(inner),
        _ => Some(part),
    }
}

/// A matrix cell: a fraction stacked (numerator over a rule over denominator), anything else
/// on one line.
fn cell(ui: &mut egui::Ui, text: &str) {
    let Some((sign, numerator, denominator)) = fraction_parts(text) else {
        rich_line(ui, text);
        return;
    };
    ui.horizontal(|ui| {
        ui.spacing_mut().item_spacing.x = 1.0;
        if !sign.is_empty() {
            rich_line(ui, sign);
        }
        let stacked = ui.vertical_centered(|ui| {
            ui.spacing_mut().item_spacing.y = 1.0;
            let top = rich_line(ui, numerator).rect;
            ui.add_space(2.0);
            let bottom = rich_line(ui, denominator).rect;
            (top, bottom)
        });
        // The rule spans the wider of the two parts, between them.
        let (top, bottom) = stacked.inner;
        let (left, right) = (
            top.left().min(bottom.left()),
            top.right().max(bottom.right()),
        );
        let y = (top.bottom() + bottom.top()) * 0.5;
        ui.painter().line_segment(
            [egui::pos2(left - 1.0, y), egui::pos2(right + 1.0, y)],
            egui::Stroke::new(1.0, ui.visuals().text_color()),
        );
    });
}

/// A matrix from the prose as a grid between brackets, each cell typeset like the text.
fn matrix(ui: &mut egui::Ui, name: Option<&str>, rows: &[Vec<String>]) {
    ui.horizontal(|ui| {
        if let Some(name) = name {
            rich_line(ui, &format!("{name} ="));
        }
        let grid = ui.scope(|ui| {
            egui::Frame::new()
                .inner_margin(egui::Margin::symmetric(6, 2))
                .show(ui, |ui| {
                    egui::Grid::new(ui.next_auto_id())
                        .spacing([14.0, 2.0])
                        .show(ui, |ui| {
                            for row in rows {
                                for text in row {
                                    ui.scope(|ui| {
                                        ui.set_min_width(18.0);
                                        cell(ui, text);
                                    });
                                }
                                ui.end_row();
                            }
                        });
                })
                .response
        });
        // Brackets: a vertical stroke with short arms on each side.
        let rect = grid.inner.rect;
        let stroke = egui::Stroke::new(1.2, ui.visuals().text_color());
        let painter = ui.painter();
        for (x, arm) in [(rect.left(), 4.0), (rect.right(), -4.0)] {
            painter.line_segment(
                [egui::pos2(x, rect.top()), egui::pos2(x, rect.bottom())],
                stroke,
            );
            for y in [rect.top(), rect.bottom()] {
                painter.line_segment([egui::pos2(x, y), egui::pos2(x + arm, y)], stroke);
            }
        }
    });
}

/// Shows prose.
pub fn show(ui: &mut egui::Ui, text: &str) {
    for block in blocks(text) {
        match block {
            Block::Heading(h) => {
                ui.add_space(6.0);
                ui.label(RichText::new(h).heading().size(17.0));
            }
            Block::Paragraph(p) => {
                rich_line(ui, &p);
            }
            Block::Bullet(item) => {
                ui.horizontal_wrapped(|ui| {
                    ui.label("•");
                    rich_line(ui, item);
                });
            }
            Block::Matrix { name, rows } => matrix(ui, name, &rows),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set(text: &str) -> Vec<(String, Position)> {
        spans(text)
            .into_iter()
            .map(|s| (s.text, s.position))
            .collect()
    }

    #[test]
    fn subscripts_and_superscripts_are_set_where_formulas_have_them() {
        use Position::{Normal, Subscript, Superscript};
        let n = |t: &str| (t.to_owned(), Normal);
        let sub = |t: &str| (t.to_owned(), Subscript);
        let sup = |t: &str| (t.to_owned(), Superscript);
        assert_eq!(
            set("x_p = x/(z/d)"),
            vec![n("x"), sub("p"), n(" = x/(z/d)")]
        );
        assert_eq!(
            set("k_s · I · max(r·v, 0)^α"),
            vec![n("k"), sub("s"), n(" · I · max(r·v, 0)"), sup("α")]
        );
        assert_eq!(set("M_orth·S·T"), vec![n("M"), sub("orth"), n("·S·T")]);
        assert_eq!(
            set("−p_x/p_y/y_l"),
            vec![n("−p"), sub("x"), n("/p"), sub("y"), n("/y"), sub("l")]
        );
        assert_eq!(
            set("(cos θ)^e and 4^level"),
            vec![n("(cos θ)"), sup("e"), n(" and 4"), sup("level")]
        );
        assert_eq!(
            set("L_o(x, ω_o)"),
            vec![n("L"), sub("o"), n("(x, ω"), sub("o"), n(")")]
        );
        // Identifiers keep their underscores.
        for code in [
            "glLightfv(GL_LIGHT0, GL_POSITION, pos)",
            "orthographic_rh_gl",
            "a_b_c",
        ] {
            assert_eq!(set(code), vec![n(code)], "{code}");
        }
        // Italics around a subscript.
        let s = spans("*x_l* is");
        assert!(s[0].italics && s[1].italics && s[1].position == Subscript && !s[2].italics);
    }

    #[test]
    fn fractions_are_found_at_the_top_level() {
        assert_eq!(fraction_parts("2n/(r−l)"), Some(("", "2n", "r−l")));
        assert_eq!(fraction_parts("(r+l)/(r−l)"), Some(("", "r+l", "r−l")));
        assert_eq!(fraction_parts("−1/y_l"), Some(("−", "1", "y_l")));
        assert_eq!(fraction_parts("−2fn/(f−n)"), Some(("−", "2fn", "f−n")));
        assert_eq!(fraction_parts("−(f+n)/(f−n)"), Some(("−", "f+n", "f−n")));
        for not_one in ["1", "n+f", "x/(z/d)/2", "/d", "d/", "cot θ"] {
            assert_eq!(fraction_parts(not_one), None, "{not_one}");
        }
        // A bracket inside a part keeps the part whole.
        assert_eq!(fraction_parts("x/(z/d)"), Some(("", "x", "z/d")));
    }

    #[test]
    fn a_bullet_that_is_a_matrix_becomes_a_grid() {
        let text = "- [[2n/(r−l), 0], [0, −1]]\n- N = [[n, 0], [0, n]]\n- x = [a, b] is not";
        let b = blocks(text);
        let cells = |rows: &[&[&str]]| -> Vec<Vec<String>> {
            rows.iter()
                .map(|r| r.iter().map(|c| (*c).to_owned()).collect())
                .collect()
        };
        assert_eq!(
            b,
            vec![
                Block::Matrix {
                    name: None,
                    rows: cells(&[&["2n/(r−l)", "0"], &["0", "−1"]]),
                },
                Block::Matrix {
                    name: Some("N"),
                    rows: cells(&[&["n", "0"], &["0", "n"]]),
                },
                Block::Bullet("x = [a, b] is not"),
            ]
        );
    }

    #[test]
    fn markup_splits_into_blocks() {
        let b = blocks("## Title\nfirst line\nsecond\n\n- item\nafter");
        assert_eq!(
            b,
            vec![
                Block::Heading("Title"),
                Block::Paragraph("first line second".into()),
                Block::Bullet("item"),
                Block::Paragraph("after".into()),
            ]
        );
    }
}
