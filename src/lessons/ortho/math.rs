//! Projection normalization, orthographic (docs/lessons.md §3): `glOrtho(left, right, bottom, top,
//! near, far)` becomes `P = S · T`, which maps the view volume onto the canonical cube
//! `[−1, 1]³`, and `M_orth · S · T` then drops z.
//!
//! `T = T(−(l+r)/2, −(b+t)/2, (n+f)/2)`, `S = S(2/(r−l), 2/(t−b), 2/(n−f))`.
//!
//! Errata pinned here (and shown in the app): the slide writes `S(2/(left−right), …)` — it is
//! `2/(right−left)`; and the slide's final matrix has `+(far+near)/(far−near)` in row 3,
//! column 4 — `S · T` gives `(near+far)/(near−far) = −(far+near)/(far−near)`, as glOrtho is
//! documented and as `glam::Mat4::orthographic_rh_gl` computes.

use glam::{DMat4, DVec3, DVec4, Mat4, Vec3, Vec4};

use crate::math::{mat4_from_rows, typed};

/// Sizes below this count as zero (a flat view volume).
pub const MIN_EXTENT: f32 = 1e-3;

/// The arguments of `glOrtho` (near and far are distances along −z).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Volume {
    pub left: f32,
    pub right: f32,
    pub bottom: f32,
    pub top: f32,
    pub near: f32,
    pub far: f32,
}

/// Why the volume cannot be normalized.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Degenerate {
    LeftEqualsRight,
    BottomEqualsTop,
    NearEqualsFar,
}

impl Volume {
    pub fn check(&self) -> Result<(), Degenerate> {
        if (self.right - self.left).abs() < MIN_EXTENT {
            Err(Degenerate::LeftEqualsRight)
        } else if (self.top - self.bottom).abs() < MIN_EXTENT {
            Err(Degenerate::BottomEqualsTop)
        } else if (self.far - self.near).abs() < MIN_EXTENT {
            Err(Degenerate::NearEqualsFar)
        } else {
            Ok(())
        }
    }

    /// The volume of glOrtho's arguments in its order: left, right, bottom, top, near, far.
    pub fn from_array([left, right, bottom, top, near, far]: [f32; 6]) -> Self {
        Self {
            left,
            right,
            bottom,
            top,
            near,
            far,
        }
    }

    /// glOrtho's arguments in its order: left, right, bottom, top, near, far.
    pub fn to_array(&self) -> [f32; 6] {
        [
            self.left,
            self.right,
            self.bottom,
            self.top,
            self.near,
            self.far,
        ]
    }

    /// The volume's eight corners in eye coordinates (z from −near to −far).
    pub fn corners(&self) -> [Vec3; 8] {
        std::array::from_fn(|i| {
            Vec3::new(
                if i & 1 == 0 { self.left } else { self.right },
                if i & 2 == 0 { self.bottom } else { self.top },
                if i & 4 == 0 { -self.near } else { -self.far },
            )
        })
    }

    /// The smallest and largest corner (eye coordinates).
    pub fn bounds(&self) -> (Vec3, Vec3) {
        let c = self.corners();
        let min = c
            .iter()
            .copied()
            .fold(Vec3::splat(f32::INFINITY), Vec3::min);
        let max = c
            .iter()
            .copied()
            .fold(Vec3::splat(f32::NEG_INFINITY), Vec3::max);
        (min, max)
    }
}

impl Volume {
    /// glOrtho's arguments as typed, in f64 (see [`typed`]): the matrices are computed from
    /// these, so 2/(f − n) with n = 19.99, f = 20 is 200, not 199.995.
    fn typed(&self) -> [f64; 6] {
        self.to_array().map(typed)
    }
}

/// T in f64.
fn to_centre_exact(v: &Volume) -> DMat4 {
    let [l, r, b, t, n, f] = v.typed();
    DMat4::from_translation(DVec3::new(
        -f64::midpoint(l, r),
        -f64::midpoint(b, t),
        f64::midpoint(n, f),
    ))
}

/// S in f64.
fn to_cube_exact(v: &Volume) -> Result<DMat4, Degenerate> {
    v.check()?;
    let [l, r, b, t, n, f] = v.typed();
    Ok(DMat4::from_scale(DVec3::new(
        2.0 / (r - l),
        2.0 / (t - b),
        2.0 / (n - f),
    )))
}

/// T: moves the volume's centre to the origin.
pub fn to_centre(v: &Volume) -> Mat4 {
    to_centre_exact(v).as_mat4()
}

/// S: scales the centred volume to sides of length 2.
pub fn to_cube(v: &Volume) -> Result<Mat4, Degenerate> {
    Ok(to_cube_exact(v)?.as_mat4())
}

/// P = S · T (multiplied in f64).
pub fn normalization(v: &Volume) -> Result<Mat4, Degenerate> {
    Ok((to_cube_exact(v)? * to_centre_exact(v)).as_mat4())
}

/// S · T in f64 (for the frustum's S · T · N).
pub(crate) fn normalization_exact(v: &Volume) -> Result<DMat4, Degenerate> {
    Ok(to_cube_exact(v)? * to_centre_exact(v))
}

/// M_orth = diag(1, 1, 0, 1): the projection onto z = 0.
pub fn m_orth() -> Mat4 {
    Mat4::from_diagonal(Vec4::new(1.0, 1.0, 0.0, 1.0))
}

/// The closed form of S · T, as written out on the slide (with the corrected sign).
pub fn normalization_closed_form(v: &Volume) -> Result<Mat4, Degenerate> {
    v.check()?;
    let [l, r, b, t, n, f] = v.typed();
    Ok(DMat4::from_cols(
        DVec4::new(2.0 / (r - l), 0.0, 0.0, 0.0),
        DVec4::new(0.0, 2.0 / (t - b), 0.0, 0.0),
        DVec4::new(0.0, 0.0, 2.0 / (n - f), 0.0),
        DVec4::new(
            -(r + l) / (r - l),
            -(t + b) / (t - b),
            (n + f) / (n - f),
            1.0,
        ),
    )
    .as_mat4())
}

/// The slide's S, with 2/(left − right) in x (an erratum: it mirrors x).
pub fn slide_scale(v: &Volume) -> Result<Mat4, Degenerate> {
    v.check()?;
    let [l, r, b, t, n, f] = v.typed();
    Ok(DMat4::from_scale(DVec3::new(2.0 / (l - r), 2.0 / (t - b), 2.0 / (n - f))).as_mat4())
}

/// The slide's printed S · T, with +(far + near)/(far − near) in row 3, column 4 (an erratum).
pub fn slide_normalization(v: &Volume) -> Result<Mat4, Degenerate> {
    let mut m = normalization_closed_form(v)?;
    let [.., n, f] = v.typed();
    m.w_axis.z = ((f + n) / (f - n)) as f32;
    Ok(m)
}

/// The window (viewport) transform of OpenGL for a `width × height` window: x, y from
/// [−1, 1] to pixels, z from [−1, 1] to the depth range [0, 1].
pub fn viewport(width: f32, height: f32) -> Mat4 {
    mat4_from_rows([
        [width / 2.0, 0.0, 0.0, width / 2.0],
        [0.0, height / 2.0, 0.0, height / 2.0],
        [0.0, 0.0, 0.5, 0.5],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// `(1 − t) · I + t · A`: the morph from the scene as it is to the scene under A. For an
/// affine A every in-between matrix is affine, so shapes stay flat-faced.
pub fn morph(a: Mat4, t: f32) -> Mat4 {
    let t = t.clamp(0.0, 1.0);
    Mat4::from_cols_array(&std::array::from_fn(|i| {
        let (x, y) = (Mat4::IDENTITY.to_cols_array()[i], a.to_cols_array()[i]);
        x + (y - x) * t
    }))
}

/// Where the morph `(1 − t) · I + t · A` flattens the scene: the t in (0, 1] at which its z
/// scale (1 − t) + t · A_zz passes through 0, when A mirrors z (A_zz < 0, as S does for
/// near < far: the canonical volume is left-handed).
pub fn morph_flat_at(a: Mat4) -> Option<f32> {
    let z_scale = a.z_axis.z;
    (z_scale < 0.0).then(|| 1.0 / (1.0 - z_scale))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn the_slides_sign_sends_near_and_far_out_of_the_cube() {
        let v = volume();
        let slide = slide_normalization(&v).expect("defined");
        let (n, f) = (v.near, v.far);
        let near = slide.transform_point3(Vec3::new(0.0, 0.0, -n)).z;
        let far = slide.transform_point3(Vec3::new(0.0, 0.0, -f)).z;
        assert!((near - (3.0 * n + f) / (f - n)).abs() < 1e-5, "{near}");
        assert!((far - (3.0 * f + n) / (f - n)).abs() < 1e-5, "{far}");
        assert!(near > 1.0 && far > 1.0);
        // The correct one: near to −1, far to +1.
        let p = normalization(&v).expect("defined");
        assert!((p.transform_point3(Vec3::new(0.0, 0.0, -n)).z + 1.0).abs() < 1e-5);
        assert!((p.transform_point3(Vec3::new(0.0, 0.0, -f)).z - 1.0).abs() < 1e-5);
    }

    #[test]
    fn the_morph_goes_flat_where_its_z_scale_passes_zero() {
        // The lesson's default volume: n = 1, f = 8, S_z = 2/(1 − 8) = −2/7; flat at
        // t = 1/(1 + 2/7) = 7/9 ≈ 0.78.
        let v = Volume {
            left: -2.0,
            right: 2.0,
            bottom: -1.5,
            top: 1.5,
            near: 1.0,
            far: 8.0,
        };
        let p = normalization(&v).expect("defined");
        let t = morph_flat_at(p).expect("S mirrors z");
        assert!((t - 7.0 / 9.0).abs() < 1e-5, "{t}");
        assert!(morph(p, t).determinant().abs() < 1e-5);
        assert!(morph(p, t - 0.1).determinant() > 0.0);
        assert!(morph(p, t + 0.1).determinant() < 0.0, "mirrored after");
        // T alone does not mirror anything.
        assert_eq!(morph_flat_at(to_centre(&v)), None);
    }

    fn volume() -> Volume {
        Volume {
            left: -2.0,
            right: 3.0,
            bottom: -1.0,
            top: 2.0,
            near: 1.0,
            far: 9.0,
        }
    }

    #[test]
    fn s_times_t_is_gl_ortho_and_its_closed_form() {
        let v = volume();
        let p = normalization(&v).expect("defined");
        let glam = Mat4::orthographic_rh_gl(v.left, v.right, v.bottom, v.top, v.near, v.far);
        assert!(p.abs_diff_eq(glam, 1e-6), "{p:?} vs {glam:?}");
        assert!(p.abs_diff_eq(normalization_closed_form(&v).expect("defined"), 1e-6));
        // Row 3, column 4 is (n + f)/(n − f) = −(f + n)/(f − n).
        assert!((p.w_axis.z - (-(v.far + v.near) / (v.far - v.near))).abs() < 1e-6);
    }

    #[test]
    fn the_slide_errata_are_wrong_and_the_correct_forms_are_pinned() {
        let v = volume();
        let correct = normalization(&v).expect("defined");
        let slide = slide_normalization(&v).expect("defined");
        assert!(
            (slide.w_axis.z + correct.w_axis.z).abs() < 1e-6,
            "the slide flips the sign"
        );
        // The slide's final matrix sends the near plane to +1.25 instead of −1.
        let near_point = Vec3::new(0.0, 0.0, -v.near);
        assert!((correct.transform_point3(near_point).z + 1.0).abs() < 1e-6);
        assert!((slide.transform_point3(near_point).z + 1.0).abs() > 0.5);
        // 2/(left − right) mirrors x: the left side would land on +1.
        let mirrored = slide_scale(&v).expect("defined") * to_centre(&v);
        assert!((mirrored.transform_point3(Vec3::new(v.left, 0.0, -v.near)).x - 1.0).abs() < 1e-6);
        assert!((correct.transform_point3(Vec3::new(v.left, 0.0, -v.near)).x + 1.0).abs() < 1e-6);
    }

    #[test]
    fn degenerate_volumes_are_reported() {
        let mut v = volume();
        v.right = v.left;
        assert_eq!(normalization(&v), Err(Degenerate::LeftEqualsRight));
        let mut v = volume();
        v.top = v.bottom;
        assert_eq!(normalization(&v), Err(Degenerate::BottomEqualsTop));
        let mut v = volume();
        v.far = v.near;
        assert_eq!(normalization(&v), Err(Degenerate::NearEqualsFar));
    }

    #[test]
    fn m_orth_drops_z_and_the_viewport_maps_the_cube_to_the_window() {
        assert_eq!(
            m_orth() * Vec4::new(1.0, 2.0, 3.0, 1.0),
            Vec4::new(1.0, 2.0, 0.0, 1.0)
        );
        let w = viewport(640.0, 480.0);
        assert_eq!(w.transform_point3(Vec3::new(-1.0, -1.0, -1.0)), Vec3::ZERO);
        assert_eq!(
            w.transform_point3(Vec3::new(1.0, 1.0, 1.0)),
            Vec3::new(640.0, 480.0, 1.0)
        );
        assert!(morph(Mat4::from_scale(Vec3::splat(3.0)), 0.5)
            .abs_diff_eq(Mat4::from_scale(Vec3::splat(2.0)), 1e-6));
    }

    #[test]
    fn typed_near_and_far_are_the_values_used_where_they_nearly_meet() {
        // n = 19.99 is stored as 19.9899998; f − n would be 0.0100002 and 2/(n − f) −199.995.
        let v = Volume {
            near: 19.99,
            far: 20.0,
            ..volume()
        };
        let p = normalization(&v).expect("defined");
        assert_eq!(p.z_axis.z, -200.0, "2/(n − f)");
        assert_eq!(p.w_axis.z, -3999.0, "(n + f)/(n − f)");
        assert_eq!(normalization_closed_form(&v).expect("defined"), p);
    }

    proptest! {
        #[test]
        fn every_volume_corner_lands_on_a_cube_corner(
            l in -5.0f32..5.0, w in 0.1f32..8.0, b in -5.0f32..5.0, h in 0.1f32..8.0, n in -2.0f32..5.0, d in 0.1f32..20.0,
        ) {
            let v = Volume { left: l, right: l + w, bottom: b, top: b + h, near: n, far: n + d };
            let p = normalization(&v).expect("defined");
            for (i, corner) in v.corners().iter().enumerate() {
                let c = p.transform_point3(*corner);
                let expected = Vec3::new(
                    if i & 1 == 0 { -1.0 } else { 1.0 },
                    if i & 2 == 0 { -1.0 } else { 1.0 },
                    if i & 4 == 0 { -1.0 } else { 1.0 },
                );
                prop_assert!((c - expected).abs().max_element() < 1e-3, "{c} vs {expected}");
            }
            // Depth order is kept: nearer points get smaller z (OpenGL's convention).
            let near = p.transform_point3(Vec3::new(l, b, -n - d * 0.25));
            let far = p.transform_point3(Vec3::new(l, b, -n - d * 0.75));
            prop_assert!(near.z < far.z);
        }
    }
}
