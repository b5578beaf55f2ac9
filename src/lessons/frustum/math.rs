//! Projection normalization, perspective (docs/lessons.md §3b): glFrustum(l, r, b, t, n, f)
//! takes its frustum to the canonical cube by a projective map, in two steps — the
//! perspective normalization N (the simple perspective's M with d = −n, depth kept), which
//! after the division by w turns the frustum into the box [l, r] × [b, t] × [−f, −n], and the
//! orthographic normalization S·T of that box. The product is glFrustum's matrix:
//! `[[2n/(r−l), 0, (r+l)/(r−l), 0], [0, 2n/(t−b), (t+b)/(t−b), 0],
//!   [0, 0, −(f+n)/(f−n), −2fn/(f−n)], [0, 0, −1, 0]]`.
//! gluPerspective(fovy, aspect, n, f) is glFrustum with t = n·tan(fovy/2), b = −t,
//! r = aspect·t, l = −r.

use glam::{DMat4, DVec4, Mat4, Vec3};

use crate::lessons::ortho::math::{
    normalization_exact, to_centre, to_cube, Degenerate as OrthoDegenerate, Volume,
};
use crate::math::typed;

/// glFrustum's arguments: the near rectangle [left, right] × [bottom, top] at distance near,
/// and the far plane at distance far (both along −z, in front of the eye).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Planes {
    pub left: f32,
    pub right: f32,
    pub bottom: f32,
    pub top: f32,
    pub near: f32,
    pub far: f32,
}

/// Why a frustum (or a perspective) does not exist.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Degenerate {
    /// near ≤ 0: the frustum's tip, the eye, is not behind the near plane.
    NearNotPositive,
    /// far ≤ 0.
    FarNotPositive,
    NearEqualsFar,
    LeftEqualsRight,
    BottomEqualsTop,
    /// fovy at or outside (0°, 180°).
    FovyOutOfRange,
    /// aspect ≤ 0.
    AspectNotPositive,
}

impl Planes {
    /// Whether glFrustum's matrix exists for these planes.
    pub fn check(&self) -> Result<(), Degenerate> {
        if self.near <= 0.0 {
            return Err(Degenerate::NearNotPositive);
        }
        if self.far <= 0.0 {
            return Err(Degenerate::FarNotPositive);
        }
        // The flat cases are the box's, which the orthographic normalization already names.
        self.box_after_division()
            .check()
            .map_err(|flat| match flat {
                OrthoDegenerate::LeftEqualsRight => Degenerate::LeftEqualsRight,
                OrthoDegenerate::BottomEqualsTop => Degenerate::BottomEqualsTop,
                OrthoDegenerate::NearEqualsFar => Degenerate::NearEqualsFar,
            })
    }

    /// The frustum whose box after the division by w is `b`: glFrustum takes the same six
    /// numbers as glOrtho.
    pub fn from_box(b: Volume) -> Self {
        Self {
            left: b.left,
            right: b.right,
            bottom: b.bottom,
            top: b.top,
            near: b.near,
            far: b.far,
        }
    }

    /// The eight corners, numbered like [`crate::scene::mesh::cube_corners`] (bit 0: left or
    /// right, bit 1: bottom or top, bit 2: near or far), so that corner i goes to the
    /// canonical cube's corner i.
    pub fn corners(&self) -> [Vec3; 8] {
        std::array::from_fn(|i| {
            let depth = if i & 4 == 0 { self.near } else { self.far };
            let scale = depth / self.near;
            let x = if i & 1 == 0 { self.left } else { self.right };
            let y = if i & 2 == 0 { self.bottom } else { self.top };
            Vec3::new(x * scale, y * scale, -depth)
        })
    }

    /// The box N turns the frustum into (after the division by w), as glOrtho's arguments.
    pub fn box_after_division(&self) -> Volume {
        Volume::from_array([
            self.left,
            self.right,
            self.bottom,
            self.top,
            self.near,
            self.far,
        ])
    }
}

/// gluPerspective's frustum: top = near · tan(fovy/2), bottom = −top, right = aspect · top,
/// left = −right.
pub fn from_perspective(
    fovy_deg: f32,
    aspect: f32,
    near: f32,
    far: f32,
) -> Result<Planes, Degenerate> {
    if !(fovy_deg > 0.0 && fovy_deg < 180.0) {
        return Err(Degenerate::FovyOutOfRange);
    }
    if aspect <= 0.0 {
        return Err(Degenerate::AspectNotPositive);
    }
    let top = near * (f64::from(fovy_deg).to_radians() * 0.5).tan() as f32;
    let right = aspect * top;
    let frustum = Planes {
        left: -right,
        right,
        bottom: -top,
        top,
        near,
        far,
    };
    frustum.check().map(|()| frustum)
}

/// The perspective normalization N = [[n, 0, 0, 0], [0, n, 0, 0], [0, 0, n+f, nf],
/// [0, 0, −1, 0]]: n · M(d = −n) with row 3 keeping depth. After ÷w (w = −z), x and y are the
/// point's projection on the near plane, and z = −(n+f) − nf/z runs from −n (near) to −f
/// (far) in the same order: the frustum becomes a box.
pub fn perspective_normalization(near: f32, far: f32) -> Mat4 {
    perspective_normalization_exact(near, far).as_mat4()
}

/// N in f64, from near and far as typed (see [`typed`]).
fn perspective_normalization_exact(near: f32, far: f32) -> DMat4 {
    let (n, f) = (typed(near), typed(far));
    DMat4::from_cols(
        DVec4::new(n, 0.0, 0.0, 0.0),
        DVec4::new(0.0, n, 0.0, 0.0),
        DVec4::new(0.0, 0.0, n + f, -1.0),
        DVec4::new(0.0, 0.0, n * f, 0.0),
    )
}

/// The factors S, T, N of P = S · T · N, left to right as written.
pub fn factors(f: &Planes) -> Result<[Mat4; 3], Degenerate> {
    f.check()?;
    let box_volume = f.box_after_division();
    let s = to_cube(&box_volume).map_err(|_| Degenerate::NearEqualsFar)?;
    Ok([
        s,
        to_centre(&box_volume),
        perspective_normalization(f.near, f.far),
    ])
}

/// P = S · T · N (multiplied in f64, from the planes as typed: with n = 49.99, f = 50 its
/// −2fn/(f − n) is −499 900, not the −499 985 of f32's 49.9900017).
pub fn frustum_matrix(f: &Planes) -> Result<Mat4, Degenerate> {
    f.check()?;
    let st = normalization_exact(&f.box_after_division()).map_err(|_| Degenerate::NearEqualsFar)?;
    Ok((st * perspective_normalization_exact(f.near, f.far)).as_mat4())
}

/// glFrustum's matrix as its manual page writes it, for comparison.
pub fn gl_frustum(f: &Planes) -> Result<Mat4, Degenerate> {
    f.check()?;
    let [l, r, b, t, n, fa] = [f.left, f.right, f.bottom, f.top, f.near, f.far].map(typed);
    Ok(DMat4::from_cols(
        DVec4::new(2.0 * n / (r - l), 0.0, 0.0, 0.0),
        DVec4::new(0.0, 2.0 * n / (t - b), 0.0, 0.0),
        DVec4::new(
            (r + l) / (r - l),
            (t + b) / (t - b),
            -(fa + n) / (fa - n),
            -1.0,
        ),
        DVec4::new(0.0, 0.0, -2.0 * fa * n / (fa - n), 0.0),
    )
    .as_mat4())
}

/// The depth a point at eye depth `z_eye` (< 0) gets in the canonical cube:
/// z_ndc = (f+n)/(f−n) + 2fn/((f−n)·z_eye) — −1 at the near plane, +1 at the far one, and
/// most of the range spent close to the near plane.
pub fn depth_ndc(z_eye: f32, near: f32, far: f32) -> f32 {
    let (z, n, f) = (f64::from(z_eye), typed(near), typed(far));
    ((f + n) / (f - n) + 2.0 * f * n / ((f - n) * z)) as f32
}

/// Which of the clipping inequalities −w ≤ x, y, z ≤ w a clip-space point meets: for x, y
/// and z, (−w ≤ c, c ≤ w).
pub fn clip_tests(clip: glam::Vec4) -> [(bool, bool); 3] {
    [clip.x, clip.y, clip.z].map(|c| (-clip.w <= c, c <= clip.w))
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec4;
    use proptest::prelude::*;

    fn asymmetric() -> Planes {
        Planes {
            left: -1.2,
            right: 0.8,
            bottom: -0.5,
            top: 0.9,
            near: 1.0,
            far: 6.0,
        }
    }

    #[test]
    fn typed_near_and_far_are_the_values_used_where_they_nearly_meet() {
        // n = 49.99 is stored as 49.9900017: f − n would be 0.0099983, and −2fn/(f − n)
        // −499 985 instead of −2·50·49.99/0.01 = −499 900.
        let planes = Planes {
            near: 49.99,
            far: 50.0,
            ..asymmetric()
        };
        let p = frustum_matrix(&planes).expect("defined");
        assert_eq!(p.w_axis.z, -499_900.0, "−2fn/(f − n)");
        assert_eq!(p.z_axis.z, -9999.0, "−(f + n)/(f − n)");
        assert_eq!(gl_frustum(&planes).expect("defined"), p);
        assert_eq!(depth_ndc(-50.0, 49.99, 50.0), 1.0);
    }

    #[test]
    fn the_product_is_the_manual_pages_glfrustum_for_an_asymmetric_frustum() {
        let f = asymmetric();
        let p = frustum_matrix(&f).expect("defined");
        // Written out independently from glFrustum's manual page.
        let (l, r, b, t, n, fa) = (-1.2f32, 0.8f32, -0.5f32, 0.9f32, 1.0f32, 6.0f32);
        let expected = Mat4::from_cols(
            Vec4::new(2.0 * n / (r - l), 0.0, 0.0, 0.0),
            Vec4::new(0.0, 2.0 * n / (t - b), 0.0, 0.0),
            Vec4::new(
                (r + l) / (r - l),
                (t + b) / (t - b),
                -(fa + n) / (fa - n),
                -1.0,
            ),
            Vec4::new(0.0, 0.0, -2.0 * fa * n / (fa - n), 0.0),
        );
        assert!(p.abs_diff_eq(expected, 1e-5), "{p}\n{expected}");
        assert!(p.abs_diff_eq(gl_frustum(&f).expect("defined"), 1e-5));
        // glam's own glFrustum-style matrix agrees.
        let glam = Mat4::frustum_rh_gl(l, r, b, t, n, fa);
        assert!(p.abs_diff_eq(glam, 1e-5), "{p}\n{glam}");
    }

    #[test]
    fn the_eight_corners_reach_the_cubes() {
        let f = asymmetric();
        let p = frustum_matrix(&f).expect("defined");
        let cube = crate::scene::mesh::cube_corners(Mat4::from_scale(Vec3::splat(2.0)));
        for (corner, expected) in f.corners().into_iter().zip(cube) {
            let ndc = p.project_point3(corner);
            assert!(
                ndc.abs_diff_eq(expected, 1e-5),
                "{corner} → {ndc}, not {expected}"
            );
        }
    }

    #[test]
    fn n_turns_the_frustum_into_a_box_and_keeps_the_depth_order() {
        let f = asymmetric();
        let n = perspective_normalization(f.near, f.far);
        let boxed = f.box_after_division();
        for (i, corner) in f.corners().into_iter().enumerate() {
            let q = n.project_point3(corner);
            let x = if i & 1 == 0 { boxed.left } else { boxed.right };
            let y = if i & 2 == 0 { boxed.bottom } else { boxed.top };
            let z = if i & 4 == 0 { -boxed.near } else { -boxed.far };
            assert!(q.abs_diff_eq(Vec3::new(x, y, z), 1e-5), "{i}: {q}");
        }
        // Farther stays farther.
        let depth = |z: f32| n.project_point3(Vec3::new(0.1, 0.1, z)).z;
        assert!(depth(-2.0) > depth(-3.0) && depth(-3.0) > depth(-5.0));
    }

    #[test]
    fn glu_perspective_is_glfrustum_with_the_symmetric_planes() {
        let (fovy, aspect, n, f) = (60.0f32, 1.5f32, 0.5f32, 20.0f32);
        let frustum = from_perspective(fovy, aspect, n, f).expect("defined");
        let top = n * (30.0f32).to_radians().tan();
        assert!((frustum.top - top).abs() < 1e-6 && (frustum.bottom + top).abs() < 1e-6);
        assert!((frustum.right - aspect * top).abs() < 1e-6);
        let p = frustum_matrix(&frustum).expect("defined");
        let glu = Mat4::perspective_rh_gl(fovy.to_radians(), aspect, n, f);
        assert!(p.abs_diff_eq(glu, 1e-5), "{p}\n{glu}");
    }

    #[test]
    fn degenerate_planes_are_named() {
        let f = asymmetric();
        let with = |g: &dyn Fn(&mut Planes)| {
            let mut x = f;
            g(&mut x);
            frustum_matrix(&x)
        };
        assert_eq!(
            with(&|x| x.right = x.left),
            Err(Degenerate::LeftEqualsRight)
        );
        assert_eq!(
            with(&|x| x.top = x.bottom),
            Err(Degenerate::BottomEqualsTop)
        );
        assert_eq!(with(&|x| x.far = x.near), Err(Degenerate::NearEqualsFar));
        assert_eq!(with(&|x| x.near = 0.0), Err(Degenerate::NearNotPositive));
        assert_eq!(with(&|x| x.near = -1.0), Err(Degenerate::NearNotPositive));
        assert_eq!(with(&|x| x.far = -2.0), Err(Degenerate::FarNotPositive));
        for fovy in [0.0, 180.0, -10.0, 200.0] {
            assert_eq!(
                from_perspective(fovy, 1.0, 1.0, 5.0),
                Err(Degenerate::FovyOutOfRange)
            );
        }
        assert_eq!(
            from_perspective(60.0, 0.0, 1.0, 5.0),
            Err(Degenerate::AspectNotPositive)
        );
    }

    #[test]
    fn depth_is_spent_near_the_near_plane() {
        let (n, f) = (0.1, 100.0);
        assert!((depth_ndc(-n, n, f) + 1.0).abs() < 1e-4);
        assert!((depth_ndc(-f, n, f) - 1.0).abs() < 1e-4);
        // Halfway in depth is already 99.8 % of the way in z_ndc.
        assert!(depth_ndc(-50.0, n, f) > 0.99);
        // As near → 0 the whole range collapses onto the far value.
        assert!(depth_ndc(-1.0, 1e-4, f) > 0.999);
    }

    proptest! {
        #[test]
        fn inside_the_frustum_means_inside_the_cube(
            x in -1.0f32..1.0, y in -1.0f32..1.0, s in 0.0f32..1.0,
            l in -3.0f32..-0.2, r in 0.2f32..3.0, b in -3.0f32..-0.2, t in 0.2f32..3.0,
            n in 0.1f32..2.0, depth in 0.5f32..10.0,
        ) {
            let f = Planes { left: l, right: r, bottom: b, top: t, near: n, far: n + depth };
            let p = frustum_matrix(&f).expect("defined");
            // A point of the frustum: on the near rectangle at (x, y) in [−1, 1], pushed to
            // depth between near and far.
            let d = n + s * depth;
            let on_near = Vec3::new(
                l + (x + 1.0) * 0.5 * (r - l),
                b + (y + 1.0) * 0.5 * (t - b),
                -n,
            );
            let point = on_near * (d / n);
            let clip = p * point.extend(1.0);
            for (low, high) in clip_tests(clip) {
                prop_assert!(low && high, "{clip}");
            }
            prop_assert!((clip.w - d).abs() < 1e-3 * d.max(1.0));
            prop_assert!(p.abs_diff_eq(gl_frustum(&f).expect("defined"), 1e-4));
        }
    }
}
