//! A listing: lines of code whose numbers know where they come from.
//!
//! A number in a listing is either a lesson parameter ([`Bound`]: its link key and, for a
//! vector, which component) — the panel lets the student drag or type it, and the lesson
//! reads it back through its one parameter list — or a value computed from them (a matrix
//! entry), shown as it is. A line may name the chain factor it applies (the panel
//! highlights it with the chain's step) and the slide's version of itself where the slide
//! has a slip.

use glam::Mat4;

/// Where a number in the code comes from: a parameter's link key and, for a vector, the
/// component (0 = x).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Bound {
    pub key: String,
    pub component: Option<usize>,
}

/// A number written into the code.
#[derive(Clone, Debug, PartialEq)]
pub struct Number {
    pub value: f64,
    /// Digits after the point (a float literal always has a point: `2.0`).
    pub decimals: usize,
    /// The parameter it is, when it is one.
    pub bound: Option<Bound>,
}

impl Number {
    /// The literal as the code writes it: a point, never a comma; `-0` as `0`.
    pub fn literal(&self) -> String {
        literal(self.value, self.decimals)
    }
}

/// `value` with `decimals` digits after the point and at least one (`2.0`, `-0.25`), the
/// trailing zeros past the first cut (`0.500` → `0.5`).
pub fn literal(value: f64, decimals: usize) -> String {
    if !value.is_finite() {
        return "0.0".to_owned();
    }
    let text = format!("{:.*}", decimals.max(1), value);
    let text = if text.contains('.') {
        let trimmed = text.trim_end_matches('0');
        if trimmed.ends_with('.') {
            format!("{trimmed}0")
        } else {
            trimmed.to_owned()
        }
    } else {
        text
    };
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0.0".to_owned()
    } else {
        text
    }
}

/// A piece of a line.
#[derive(Clone, Debug, PartialEq)]
pub enum Piece {
    Code(String),
    Number(Number),
    /// A comment to the end of the line, in the lesson's language (`// …` is added).
    Comment(String),
}

/// One line of code.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Line {
    pub indent: usize,
    pub pieces: Vec<Piece>,
    /// The chain factor this line applies (its id in the chain, `S`, `T`, `N`).
    pub factor: Option<String>,
    /// The slide's version of this line where it differs, and the name of the slip.
    pub slide: Option<(String, String)>,
}

impl Line {
    /// The line as text (four spaces an indent level), its comment after `//`.
    pub fn text(&self) -> String {
        let mut text = "    ".repeat(self.indent);
        text += &self.code_text();
        if let Some(comment) = self.comment() {
            if !text.trim().is_empty() {
                text += "  ";
            }
            text += "// ";
            text += comment;
        }
        text
    }

    /// The code without its comment.
    pub fn code_text(&self) -> String {
        self.pieces
            .iter()
            .map(|piece| match piece {
                Piece::Code(code) => code.clone(),
                Piece::Number(number) => number.literal(),
                Piece::Comment(_) => String::new(),
            })
            .collect()
    }

    /// The line's comment, if it has one.
    pub fn comment(&self) -> Option<&str> {
        self.pieces.iter().find_map(|piece| match piece {
            Piece::Comment(comment) => Some(comment.as_str()),
            _ => None,
        })
    }

    /// The numbers on the line, in order.
    pub fn numbers(&self) -> impl Iterator<Item = &Number> {
        self.pieces.iter().filter_map(|piece| match piece {
            Piece::Number(number) => Some(number),
            _ => None,
        })
    }
}

/// Lines of code, in a language the flavour names.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Listing {
    pub lines: Vec<Line>,
    /// Values the standalone page defines before the code runs, as JavaScript constants
    /// (`PARTICLES`: the particles' starting states); the panel does not show them.
    pub data: Vec<(String, String)>,
}

impl Listing {
    /// The whole listing as text, one line a line (what the copy button copies).
    pub fn text(&self) -> String {
        let mut text: String = self.lines.iter().map(|line| line.text() + "\n").collect();
        if text.ends_with("\n\n") {
            text.pop();
        }
        text
    }

    /// Every number of the listing bound to the parameter `key`.
    pub fn bound<'a>(&'a self, key: &'a str) -> impl Iterator<Item = &'a Number> + 'a {
        self.lines
            .iter()
            .flat_map(Line::numbers)
            .filter(move |n| n.bound.as_ref().is_some_and(|b| b.key == key))
    }
}

/// Writes a listing line by line.
#[derive(Default)]
pub struct Writer {
    listing: Listing,
    indent: usize,
    factor: Option<String>,
}

impl Writer {
    /// The listing written so far.
    pub fn finish(self) -> Listing {
        self.listing
    }

    /// A line of code pieces (see [`code`], [`num`], [`param`]).
    pub fn line(&mut self, pieces: Vec<Piece>) -> &mut Line {
        self.listing.lines.push(Line {
            indent: self.indent,
            pieces,
            factor: self.factor.clone(),
            slide: None,
        });
        let last = self.listing.lines.len() - 1;
        &mut self.listing.lines[last]
    }

    /// A line of plain code.
    pub fn code(&mut self, text: impl Into<String>) -> &mut Line {
        self.line(vec![Piece::Code(text.into())])
    }

    /// A line of code with a comment after it.
    pub fn commented(&mut self, pieces: Vec<Piece>, comment: impl Into<String>) -> &mut Line {
        let mut pieces = pieces;
        let comment = comment.into();
        if !comment.is_empty() {
            pieces.push(Piece::Comment(comment));
        }
        self.line(pieces)
    }

    /// A comment on a line of its own.
    pub fn comment(&mut self, text: impl Into<String>) {
        let text = text.into();
        for part in text.lines() {
            self.line(vec![Piece::Comment(part.to_owned())]);
        }
    }

    /// An empty line.
    pub fn blank(&mut self) {
        self.line(Vec::new());
    }

    /// Lines of source text as they are (four spaces an indent level), where a line
    /// `// @key` is a comment and a trailing `  // @key` comments the code before it, each
    /// comment the text `comment` gives for its key (a catalog's, in the lesson's language).
    pub fn source(&mut self, text: &str, comment: impl Fn(&str) -> String) {
        let outer = self.indent;
        for line in text.lines() {
            let trimmed = line.trim_start();
            self.indent = outer + (line.len() - trimmed.len()) / 4;
            if let Some(key) = trimmed.strip_prefix("// @") {
                self.comment(comment(key.trim()));
            } else if let Some((code, key)) = trimmed.split_once("  // @") {
                self.commented(vec![Piece::Code(code.to_owned())], comment(key.trim()));
            } else if trimmed.is_empty() {
                self.blank();
            } else {
                self.code(trimmed);
            }
        }
        self.indent = outer;
    }

    /// Lines written inside `inner` are indented one level more.
    pub fn indented(&mut self, inner: impl FnOnce(&mut Self)) {
        self.indent += 1;
        inner(self);
        self.indent -= 1;
    }

    /// Lines written inside `inner` apply the chain factor `id`.
    pub fn applying(&mut self, id: &str, inner: impl FnOnce(&mut Self)) {
        let outer = self.factor.replace(id.to_owned());
        inner(self);
        self.factor = outer;
    }
}

/// Code text.
pub fn code(text: impl Into<String>) -> Piece {
    Piece::Code(text.into())
}

/// A computed number with `decimals` digits.
pub fn num(value: impl Into<f64>, decimals: usize) -> Piece {
    Piece::Number(Number {
        value: value.into(),
        decimals,
        bound: None,
    })
}

/// A parameter's value: `key` in the link (and `component` of a vector).
pub fn param(value: impl Into<f64>, decimals: usize, key: &str, component: Option<usize>) -> Piece {
    Piece::Number(Number {
        value: value.into(),
        decimals,
        bound: Some(Bound {
            key: key.to_owned(),
            component,
        }),
    })
}

/// `pieces` with `, ` between two of them unless they already hold it (a vector's numbers
/// come with their commas): the arguments of a call, the entries of an array.
pub fn separated(pieces: impl IntoIterator<Item = Piece>) -> Vec<Piece> {
    let is_separator = |piece: &Piece| matches!(piece, Piece::Code(text) if text.trim() == ",");
    let mut out = Vec::new();
    let mut previous_is_separator = true;
    for piece in pieces {
        let separator = is_separator(&piece);
        if !previous_is_separator && !separator {
            out.push(code(", "));
        }
        previous_is_separator = separator;
        out.push(piece);
    }
    out
}

/// A call `name(a, b, …);` of pieces (see [`separated`]).
pub fn call(name: &str, args: Vec<Piece>) -> Vec<Piece> {
    let mut pieces = vec![code(format!("{name}("))];
    pieces.extend(separated(args));
    pieces.push(code(");"));
    pieces
}

/// The 16 entries of `m` in column-major order (`m[column][row]`: what glMultMatrixf,
/// glLoadMatrixf and uniformMatrix4fv with `transpose = false` read).
pub fn column_major(m: &Mat4) -> [f32; 16] {
    m.to_cols_array()
}

/// The entries of `m` in column-major order as number pieces, one column a group, for a
/// C or JavaScript array literal: `a, b, c, d,   e, …`.
pub fn matrix_literal(m: &Mat4, decimals: usize) -> Vec<Vec<Piece>> {
    column_major(m)
        .chunks(4)
        .enumerate()
        .map(|(column, entries)| {
            let mut pieces = Vec::new();
            for (i, v) in entries.iter().enumerate() {
                pieces.push(num(*v, decimals));
                if column < 3 || i < 3 {
                    pieces.push(code(","));
                    if i < 3 {
                        pieces.push(code(" "));
                    }
                }
            }
            pieces
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_have_a_point_and_no_negative_zero() {
        assert_eq!(literal(2.0, 2), "2.0");
        assert_eq!(literal(-0.25, 3), "-0.25");
        assert_eq!(literal(-0.0001, 2), "0.0");
        assert_eq!(literal(1.0 / 3.0, 4), "0.3333");
        assert_eq!(literal(f64::NAN, 2), "0.0");
        assert_eq!(literal(12.5, 0), "12.5");
    }

    #[test]
    fn a_matrix_is_written_column_by_column() {
        let m = Mat4::from_cols_array(&[
            1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0,
        ]);
        let mut w = Writer::default();
        for column in matrix_literal(&m, 2) {
            w.line(column);
        }
        let text = w.finish().text();
        assert_eq!(
            text,
            "1.0, 2.0, 3.0, 4.0,\n5.0, 6.0, 7.0, 8.0,\n9.0, 10.0, 11.0, 12.0,\n13.0, 14.0, 15.0, 16.0\n"
        );
        // Row 0 of the matrix is 1, 5, 9, 13: the first entry of each column.
        assert_eq!(m.row(0).to_array(), [1.0, 5.0, 9.0, 13.0]);
    }

    #[test]
    fn comments_follow_code_and_factors_mark_lines() {
        let mut w = Writer::default();
        w.applying("T", |w| {
            w.commented(
                call(
                    "glTranslatef",
                    vec![num(1.0, 1), num(0.0, 1), param(-2.5, 2, "z", None)],
                ),
                "T",
            );
        });
        w.line(call(
            "f",
            vec![num(1.0, 1), code(", "), num(2.0, 1), code("GL_X")],
        ));
        w.comment("two\nlines");
        let listing = w.finish();
        assert_eq!(
            listing.lines[0].text(),
            "glTranslatef(1.0, 0.0, -2.5);  // T"
        );
        assert_eq!(listing.lines[0].factor.as_deref(), Some("T"));
        assert_eq!(listing.lines[1].text(), "f(1.0, 2.0, GL_X);");
        assert_eq!(listing.lines[2].text(), "// two");
        assert_eq!(listing.bound("z").count(), 1);
    }
}
