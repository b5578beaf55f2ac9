//! Simple perspective projection (docs/lessons.md §1): centre of projection at the origin,
//! projection plane z = d.
//!
//! `M = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1/d,0]]`, `q = M·p = (x, y, z, z/d)`, and the
//! perspective division gives `(x/(z/d), y/(z/d), d)`.

use glam::{Mat4, Vec2, Vec3, Vec4};

use crate::math::{divide_by_w, mat4_from_rows};

/// |d| below this counts as d = 0 (the plane through the centre of projection).
pub const D_EPSILON: f32 = 1e-3;

/// Why the projection is undefined.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Degenerate {
    /// d = 0: the plane passes through the centre; `1/d` does not exist.
    PlaneThroughCentre,
}

/// The matrix of the simple perspective projection onto z = d.
pub fn simple_perspective(d: f32) -> Result<Mat4, Degenerate> {
    if !d.is_finite() || d.abs() < D_EPSILON {
        return Err(Degenerate::PlaneThroughCentre);
    }
    Ok(mat4_from_rows([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0 / d, 0.0],
    ]))
}

/// Where a point is relative to the centre of projection and the plane.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// On the plane's side of the centre (w = z/d > 0): a real image.
    InFront,
    /// On the other side (w < 0): the formula gives an inverted point a camera cannot see.
    Behind,
    /// In the plane z = 0 through the centre (w = 0): the projector never meets the plane.
    AtInfinity,
}

/// The point p through the projection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    /// `q = M·p` in homogeneous coordinates.
    pub q: Vec4,
    /// `q / w`, when it exists.
    pub projected: Option<Vec3>,
    pub side: Side,
}

/// Projects `p` onto z = d with the matrix route: `M·p`, then the division.
pub fn project(p: Vec3, d: f32) -> Result<Projection, Degenerate> {
    let m = simple_perspective(d)?;
    let q = m * p.extend(1.0);
    let projected = divide_by_w(q);
    let side = match projected {
        None => Side::AtInfinity,
        Some(_) if q.w < 0.0 => Side::Behind,
        Some(_) => Side::InFront,
    };
    Ok(Projection { q, projected, side })
}

/// The closed form from the top and side views: `x_p = x/(z/d)`, `y_p = y/(z/d)`.
/// `None` when `d ≈ 0` or `z/d ≈ 0`.
pub fn closed_form(p: Vec3, d: f32) -> Option<Vec2> {
    if d.abs() < D_EPSILON {
        return None;
    }
    let ratio = p.z / d;
    if ratio.abs() < crate::math::W_EPSILON {
        return None;
    }
    let xy = Vec2::new(p.x / ratio, p.y / ratio);
    (xy.is_finite() && xy.abs().max_element() <= crate::math::DISPLAY_LIMIT).then_some(xy)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn matrix_has_one_over_d_in_row_four_column_three() {
        let m = simple_perspective(-2.0).expect("defined");
        assert_eq!(m.row(3), Vec4::new(0.0, 0.0, -0.5, 0.0));
        assert_eq!(m.row(0), Vec4::X);
        assert_eq!(m.row(2), Vec4::Z);
    }

    #[test]
    fn lecture_example_projects_onto_the_plane() {
        // p = (1, 0.5, -4), d = -2: z/d = 2, so the image is half as far out.
        let proj = project(Vec3::new(1.0, 0.5, -4.0), -2.0).expect("defined");
        assert_eq!(proj.q, Vec4::new(1.0, 0.5, -4.0, 2.0));
        assert_eq!(proj.projected, Some(Vec3::new(0.5, 0.25, -2.0)));
        assert_eq!(proj.side, Side::InFront);
    }

    #[test]
    fn degenerate_inputs_are_reported_not_nan() {
        assert_eq!(simple_perspective(0.0), Err(Degenerate::PlaneThroughCentre));
        assert_eq!(
            simple_perspective(-0.0004),
            Err(Degenerate::PlaneThroughCentre)
        );
        assert_eq!(
            simple_perspective(f32::NAN),
            Err(Degenerate::PlaneThroughCentre)
        );
        let at_infinity = project(Vec3::new(1.0, 2.0, 0.0), -2.0).expect("M defined");
        assert_eq!(at_infinity.side, Side::AtInfinity);
        assert_eq!(at_infinity.projected, None);
        assert_eq!(at_infinity.q.w, 0.0);
        assert_eq!(closed_form(Vec3::new(1.0, 2.0, 0.0), -2.0), None);
        let behind = project(Vec3::new(1.0, 2.0, 3.0), -2.0).expect("M defined");
        assert_eq!(behind.side, Side::Behind);
        // Behind the centre the image is inverted: x_p has the opposite sign of x.
        assert!(behind.projected.is_some_and(|p| p.x < 0.0 && p.y < 0.0));
    }

    proptest! {
        #[test]
        fn matrix_route_equals_closed_form(
            x in -10.0f32..10.0, y in -10.0f32..10.0, z in -10.0f32..10.0,
            d in prop_oneof![-10.0f32..-0.01, 0.01f32..10.0],
        ) {
            let p = Vec3::new(x, y, z);
            let proj = project(p, d).expect("d is away from 0");
            prop_assert!(proj.q.is_finite());
            prop_assert_eq!(proj.q.truncate(), p);
            prop_assert!((proj.q.w - z / d).abs() <= 1e-6 * (1.0 + (z / d).abs()));
            match (proj.projected, closed_form(p, d)) {
                (Some(projected), Some(xy)) => {
                    let scale = 1.0 + xy.abs().max_element();
                    prop_assert!((projected.x - xy.x).abs() <= 1e-4 * scale);
                    prop_assert!((projected.y - xy.y).abs() <= 1e-4 * scale);
                    // The image lies on the plane z = d.
                    prop_assert!((projected.z - d).abs() <= 1e-4 * (1.0 + d.abs()));
                    // ... and on the projector through the centre: p' = p / w.
                    prop_assert!((projected * proj.q.w - p).length() <= 1e-3 * (1.0 + p.length()));
                }
                (None, None) => prop_assert_eq!(proj.side, Side::AtInfinity),
                (a, b) => prop_assert!(false, "routes disagree: {:?} vs {:?}", a, b),
            }
        }

        #[test]
        fn any_d_and_point_give_finite_numbers_or_a_reason(
            x in -10.0f32..10.0, z in -10.0f32..10.0, d in -10.0f32..10.0,
        ) {
            match project(Vec3::new(x, 0.5, z), d) {
                Ok(proj) => {
                    prop_assert!(proj.q.is_finite());
                    if let Some(p) = proj.projected { prop_assert!(p.is_finite()); }
                }
                Err(reason) => prop_assert_eq!(reason, Degenerate::PlaneThroughCentre),
            }
        }
    }
}
