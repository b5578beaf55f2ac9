//! Shared pure math: homogeneous coordinates and the fixed factors every view uses.
//!
//! Conventions (shown in the app, too): column vectors, `M · p`; right-handed coordinates;
//! the lecture's OpenGL canonical cube `[-1, 1]³`.

use glam::{Mat4, Vec3, Vec4};

/// Below this |w| a homogeneous point is treated as a point at infinity.
pub const W_EPSILON: f32 = 1e-6;

/// Largest coordinate magnitude shown as a number; beyond it a value counts as "at infinity".
pub const DISPLAY_LIMIT: f32 = 1e6;

/// The perspective division `(x/w, y/w, z/w)`, or `None` when `w ≈ 0` (a point at infinity)
/// or the result is too large to show.
pub fn divide_by_w(h: Vec4) -> Option<Vec3> {
    if !h.is_finite() || h.w.abs() < W_EPSILON {
        return None;
    }
    let p = h.truncate() / h.w;
    (p.is_finite() && p.abs().max_element() <= DISPLAY_LIMIT).then_some(p)
}

/// Whether every entry is finite and small enough to display.
pub fn is_displayable(m: &Mat4) -> bool {
    m.to_cols_array()
        .iter()
        .all(|v| v.is_finite() && v.abs() <= DISPLAY_LIMIT)
}

/// `Z`: maps OpenGL clip space (z in [-w, w]) to wgpu clip space (z in [0, w]):
/// `z' = (z + w) / 2`. The renderer appends it to every projection, and the app shows it
/// as the last factor of every view chain.
pub fn wgpu_from_gl_clip() -> Mat4 {
    Mat4::from_cols(
        Vec4::new(1.0, 0.0, 0.0, 0.0),
        Vec4::new(0.0, 1.0, 0.0, 0.0),
        Vec4::new(0.0, 0.0, 0.5, 0.0),
        Vec4::new(0.0, 0.0, 0.5, 1.0),
    )
}

/// A matrix given row by row, as it is written on the blackboard.
/// The decimal a student typed for an f32, in f64: the shortest decimal that reads back as
/// the same f32 (49.99 for 49.990001678…). Math that subtracts close values (f − n) or sits
/// near a steep function computes from this, so every digit it prints is the typed value's;
/// for a value nobody typed it is as close as the f32 itself.
pub fn typed(value: f32) -> f64 {
    value.to_string().parse().unwrap_or(f64::from(value))
}

pub fn mat4_from_rows(rows: [[f32; 4]; 4]) -> Mat4 {
    Mat4::from_cols_array_2d(&rows).transpose()
}

/// The rows of a matrix, as it is written on the blackboard.
pub fn rows_of(m: &Mat4) -> [[f32; 4]; 4] {
    m.transpose().to_cols_array_2d()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_round_trip_and_match_glam_layout() {
        let rows = [
            [1.0, 2.0, 3.0, 4.0],
            [5.0, 6.0, 7.0, 8.0],
            [9.0, 10.0, 11.0, 12.0],
            [13.0, 14.0, 15.0, 16.0],
        ];
        let m = mat4_from_rows(rows);
        assert_eq!(m.row(0), Vec4::new(1.0, 2.0, 3.0, 4.0));
        assert_eq!(m.col(3), Vec4::new(4.0, 8.0, 12.0, 16.0));
        assert_eq!(rows_of(&m), rows);
    }

    #[test]
    fn depth_remap_maps_gl_cube_to_wgpu_range() {
        let z = wgpu_from_gl_clip();
        assert_eq!(
            z * Vec4::new(0.0, 0.0, -1.0, 1.0),
            Vec4::new(0.0, 0.0, 0.0, 1.0)
        );
        assert_eq!(
            z * Vec4::new(0.0, 0.0, 1.0, 1.0),
            Vec4::new(0.0, 0.0, 1.0, 1.0)
        );
        // Composed with glam's GL projection it equals glam's [0,1]-depth projection.
        let gl = Mat4::perspective_rh_gl(0.8, 1.5, 0.1, 50.0);
        let wgpu = Mat4::perspective_rh(0.8, 1.5, 0.1, 50.0);
        assert!((z * gl).abs_diff_eq(wgpu, 1e-5));
    }

    #[test]
    fn division_reports_points_at_infinity() {
        assert_eq!(
            divide_by_w(Vec4::new(2.0, 4.0, 6.0, 2.0)),
            Some(Vec3::new(1.0, 2.0, 3.0))
        );
        assert_eq!(divide_by_w(Vec4::new(2.0, 4.0, 6.0, 0.0)), None);
        assert_eq!(divide_by_w(Vec4::new(1e30, 0.0, 0.0, 1.0)), None);
        assert_eq!(divide_by_w(Vec4::new(f32::NAN, 0.0, 0.0, 1.0)), None);
    }
}
