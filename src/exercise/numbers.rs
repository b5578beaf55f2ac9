//! Numbers as a problem shows them: short decimals with a true minus, vectors in brackets,
//! matrices as rows of f64 (mathematical order).

use glam::{DMat4, Mat4};

/// A number as a student writes it: up to four decimals, no trailing zeros.
pub fn show(v: f64) -> String {
    let s = format!("{:.4}", if v.abs() < 5e-5 { 0.0 } else { v });
    let s = s.trim_end_matches('0').trim_end_matches('.').to_owned();
    s.replace('-', "−")
}

/// Numbers as placeholders: each name with its value written by [`show`].
pub fn named<const N: usize>(
    names: [&'static str; N],
    values: [f64; N],
) -> Vec<(&'static str, String)> {
    names
        .into_iter()
        .zip(values)
        .map(|(name, value)| (name, show(value)))
        .collect()
}

/// A vector as `(x, y, z)`.
pub fn show_vector(v: &[f64]) -> String {
    format!(
        "({})",
        v.iter().map(|x| show(*x)).collect::<Vec<_>>().join(", ")
    )
}

/// A number as a factor is written: negative ones in brackets, `(−2)`.
pub fn bracketed(v: f64) -> String {
    if v < 0.0 {
        format!("({})", show(v))
    } else {
        show(v)
    }
}

/// The rows of a glam matrix, in f64 (mathematical order).
pub fn rows4(m: &Mat4) -> Vec<Vec<f64>> {
    rows_of(&m.as_dmat4())
}

/// The rows of an f64 matrix (mathematical order).
pub fn rows_of(m: &DMat4) -> Vec<Vec<f64>> {
    (0..4).map(|r| m.row(r).to_array().to_vec()).collect()
}

/// The rows of a matrix, transposed (the commonest slip).
pub fn transposed(rows: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let n = rows.len();
    (0..n)
        .map(|c| {
            (0..n)
                .map(|r| rows[r].get(c).copied().unwrap_or(0.0))
                .collect()
        })
        .collect()
}

/// A matrix as rows in brackets, `[[1, 0, 0, 0], …]`.
pub fn show_rows(rows: &[Vec<f64>]) -> String {
    let rows: Vec<String> = rows
        .iter()
        .map(|r| {
            format!(
                "[{}]",
                r.iter().map(|v| show(*v)).collect::<Vec<_>>().join(", ")
            )
        })
        .collect();
    format!("[{}]", rows.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_shown_short_with_a_true_minus() {
        assert_eq!(show(2.0), "2");
        assert_eq!(show(-0.25), "−0.25");
        assert_eq!(show(1.0 / 3.0), "0.3333");
        assert_eq!(show(-0.00001), "0");
        assert_eq!(show_vector(&[1.0, -2.5]), "(1, −2.5)");
        assert_eq!(bracketed(-2.0), "(−2)");
    }

    #[test]
    fn a_matrix_s_rows_are_read_in_mathematical_order() {
        let m = Mat4::from_translation(glam::Vec3::new(1.0, 2.0, 3.0));
        let rows = rows4(&m);
        assert_eq!(rows[0], vec![1.0, 0.0, 0.0, 1.0]);
        assert_eq!(transposed(&rows)[3], vec![1.0, 2.0, 3.0, 1.0]);
    }
}
