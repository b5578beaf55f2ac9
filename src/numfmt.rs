//! Numbers as the app shows them: fixed decimals, no `-0`, and never `NaN` or `inf`.

use glam::{Vec3, Vec4};

/// `v` with `decimals` digits; `−0.00` becomes `0.00`; a non-finite value shows as `—`.
pub fn num(v: f32, decimals: usize) -> String {
    if !v.is_finite() {
        return "—".to_owned();
    }
    let s = format!("{v:.decimals$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_owned()
    } else {
        s
    }
}

/// `(x, y, z)`.
pub fn vec3(v: Vec3, decimals: usize) -> String {
    format!(
        "({}, {}, {})",
        num(v.x, decimals),
        num(v.y, decimals),
        num(v.z, decimals)
    )
}

/// `(x, y, z, w)`.
pub fn vec4(v: Vec4, decimals: usize) -> String {
    format!(
        "({}, {}, {}, {})",
        num(v.x, decimals),
        num(v.y, decimals),
        num(v.z, decimals),
        num(v.w, decimals)
    )
}

/// Numbers in a Portuguese sentence: the decimal comma (`−2,5`), and lists of numbers
/// that have one separated by semicolons (`(−2,5; 2,5; −3,75)`). Code and link text keep
/// the point: a value with an OpenGL call (`glOrtho(…)`), `key=value` pairs or `&` is
/// returned as it is.
pub fn decimal_comma(text: &str) -> String {
    if looks_like_code(text) {
        return text.to_owned();
    }
    let chars: Vec<char> = text.chars().collect();
    let mut out: Vec<char> = Vec::with_capacity(chars.len());
    for (i, &c) in chars.iter().enumerate() {
        let digit_before = i > 0 && chars[i - 1].is_ascii_digit();
        let digit_after = chars.get(i + 1).is_some_and(char::is_ascii_digit);
        out.push(if c == '.' && digit_before && digit_after {
            ','
        } else {
            c
        });
    }
    semicolons_in_lists(&out)
}

/// `(a, b)` → `(a; b)` in every bracketed group that holds a decimal comma, so that the
/// comma inside a number is never read as the list's separator.
fn semicolons_in_lists(chars: &[char]) -> String {
    let mut out = String::with_capacity(chars.len() + 8);
    let mut open: Vec<usize> = Vec::new();
    let mut groups: Vec<(usize, usize)> = Vec::new();
    for (i, &c) in chars.iter().enumerate() {
        match c {
            '(' | '[' => open.push(i),
            ')' | ']' => {
                if let Some(start) = open.pop() {
                    groups.push((start, i));
                }
            }
            _ => {}
        }
    }
    let has_decimal_comma = |&(start, end): &(usize, usize)| {
        (start + 1..end).any(|i| {
            chars[i] == ','
                && chars[i - 1].is_ascii_digit()
                && chars.get(i + 1).is_some_and(char::is_ascii_digit)
        })
    };
    let marked: Vec<(usize, usize)> = groups.into_iter().filter(has_decimal_comma).collect();
    for (i, &c) in chars.iter().enumerate() {
        let separator = c == ','
            && chars.get(i + 1) == Some(&' ')
            && marked.iter().any(|&(start, end)| start < i && i < end);
        out.push(if separator { ';' } else { c });
    }
    out
}

/// Whether a text is code or a link rather than prose (see [`decimal_comma`]).
fn looks_like_code(text: &str) -> bool {
    let bytes = text.as_bytes();
    let gl_call = text.match_indices("gl").any(|(i, _)| {
        let before_ok = i == 0 || !bytes[i - 1].is_ascii_alphanumeric();
        let rest = &text[i + 2..];
        let rest = rest.strip_prefix('u').unwrap_or(rest);
        before_ok && rest.starts_with(|c: char| c.is_ascii_uppercase())
    });
    let key_value = bytes.windows(3).any(|w| {
        w[1] == b'='
            && w[0].is_ascii_alphanumeric()
            && (w[2].is_ascii_alphanumeric() || w[2] == b'-')
    });
    gl_call || key_value || text.contains('&')
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_negative_zero_and_no_nan() {
        assert_eq!(num(-0.0001, 2), "0.00");
        assert_eq!(num(-1.005, 1), "-1.0");
        assert_eq!(num(f32::NAN, 2), "—");
        assert_eq!(num(f32::INFINITY, 2), "—");
        assert_eq!(vec3(Vec3::new(1.0, -0.0, 2.5), 1), "(1.0, 0.0, 2.5)");
    }

    #[test]
    fn portuguese_prose_has_the_decimal_comma_and_code_keeps_the_point() {
        assert_eq!(decimal_comma("z = −0.5"), "z = −0,5");
        assert_eq!(decimal_comma("(−2.5, 2.5, −3.75)"), "(−2,5; 2,5; −3,75)");
        // A list without a decimal keeps its commas; text outside brackets keeps them too.
        assert_eq!(decimal_comma("(1, 0, 2)"), "(1, 0, 2)");
        assert_eq!(
            decimal_comma("right = 1.5, top = 2"),
            "right = 1,5, top = 2"
        );
        assert_eq!(decimal_comma("[(1, 0.5), (2, 3)]"), "[(1; 0,5); (2; 3)]");
        assert_eq!(
            decimal_comma("T(1.5, 0, 2)·R_z(30°)"),
            "T(1,5; 0; 2)·R_z(30°)"
        );
        for code in [
            "glOrtho(−2.5, 2.5, −1, 1, 0.5, 8)",
            "gluPerspective(45.5, 1.5, 0.1, 10)",
            "theta=0.5&phi=179.9",
            "d=-2.5",
        ] {
            assert_eq!(decimal_comma(code), code);
        }
        assert_eq!(decimal_comma("1.5. Then"), "1,5. Then");
    }
}
