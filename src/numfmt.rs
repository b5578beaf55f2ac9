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
}
