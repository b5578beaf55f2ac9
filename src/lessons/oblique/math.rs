//! Oblique projections and shear (docs/lessons.md §4).
//!
//! Shear in x: `H_x(θ) = [[1, cot θ, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]`
//! (x' = x + y cot θ). General shear in xy (z unchanged):
//! `H(θ, φ) = [[1, 0, −cot θ, 0], [0, 1, −cot φ, 0], [0, 0, 1, 0], [0, 0, 0, 1]]`.
//! Oblique projection = shear + orthographic projection: `P = M_orth · H(θ, φ)`, and in
//! general `P = M_orth · S · T · H(θ, φ)`.

use glam::{Mat4, Vec3};

use crate::math::mat4_from_rows;

/// |cot| above this is treated as undefined: it is infinite at 0° and 180°, and within about
/// 0.06° of them (|cot| > 1000) the projectors run so nearly along the plane that the image
/// lies beyond any view. The notice says so in these words.
pub const MAX_COT: f64 = 1000.0;

/// Why a shear does not exist.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Degenerate {
    ThetaFlat,
    PhiFlat,
}

/// cot of an angle in degrees, or `None` at and next to 0° and 180° (|cot| > [`MAX_COT`]).
/// Computed in f64 as tan(90° − θ), so that it is exactly 0 at 90° and keeps its digits near
/// 180° (cot 179.5° = −114.5887, which f32 sine and cosine miss in the fourth decimal).
pub fn cot_deg(angle_deg: f64) -> Option<f32> {
    let complement = 90.0 - angle_deg.rem_euclid(180.0);
    let cot = complement.to_radians().tan();
    (cot.is_finite() && cot.abs() <= MAX_COT).then_some(cot as f32)
}

/// H_x(θ): the shear of x by y.
pub fn shear_x(theta_deg: f64) -> Result<Mat4, Degenerate> {
    let c = cot_deg(theta_deg).ok_or(Degenerate::ThetaFlat)?;
    Ok(mat4_from_rows([
        [1.0, c, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]))
}

/// H(θ, φ): the shear of x and y by z.
pub fn shear(theta_deg: f64, phi_deg: f64) -> Result<Mat4, Degenerate> {
    let ct = cot_deg(theta_deg).ok_or(Degenerate::ThetaFlat)?;
    let cp = cot_deg(phi_deg).ok_or(Degenerate::PhiFlat)?;
    Ok(mat4_from_rows([
        [1.0, 0.0, -ct, 0.0],
        [0.0, 1.0, -cp, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]))
}

/// The direction of projection (the projectors' direction) of H(θ, φ): `(cot θ, cot φ, 1)`.
pub fn projector_direction(theta_deg: f64, phi_deg: f64) -> Result<Vec3, Degenerate> {
    let ct = cot_deg(theta_deg).ok_or(Degenerate::ThetaFlat)?;
    let cp = cot_deg(phi_deg).ok_or(Degenerate::PhiFlat)?;
    Ok(Vec3::new(ct, cp, 1.0))
}

/// β, the angle between a projector of direction `d` and the plane z = 0, in degrees:
/// tan β = d_z / |(d_x, d_y)| (90° for the orthographic projection). Textbooks define
/// cavalier (β = 45°) and cabinet (β = arctan 2 ≈ 63.43°) by it.
pub fn projector_plane_angle_deg(d: Vec3) -> f32 {
    d.z.abs().atan2(d.truncate().length()).to_degrees()
}

/// Parallel projection onto z = 0 along `direction` (d_z ≠ 0), built from the direction alone:
/// `p − (p_z / d_z) · d`, with z set to 0. The equivalence the lecture states is that this is
/// `M_orth · H(θ, φ)`.
pub fn project_along(direction: Vec3) -> Option<Mat4> {
    if direction.z.abs() < 1e-6 {
        return None;
    }
    let (a, b) = (direction.x / direction.z, direction.y / direction.z);
    Some(mat4_from_rows([
        [1.0, 0.0, -a, 0.0],
        [0.0, 1.0, -b, 0.0],
        [0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]))
}

/// Angles (θ = φ) for the classic presets: receding lines at 45° drawn at `length` of their
/// true size (1 = cavalier, ½ = cabinet).
pub fn preset_angle_deg(length: f32) -> f32 {
    // |(cot θ, cot φ)| = length at 45°: cot θ = cot φ = length / √2.
    (std::f32::consts::SQRT_2 / length).atan().to_degrees()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lessons::ortho::math::{m_orth, normalization, Volume};
    use proptest::prelude::*;

    #[test]
    fn the_presets_are_the_textbooks_projector_angles() {
        // Cavalier: β = 45°; cabinet: tan β = 2. Written independently of the presets.
        for (length, beta) in [(1.0f32, 45.0f32), (0.5, 2.0f32.atan().to_degrees())] {
            let angle = preset_angle_deg(length);
            let d = projector_direction(f64::from(angle), f64::from(angle)).expect("defined");
            assert!(
                (projector_plane_angle_deg(d) - beta).abs() < 0.01,
                "{length}: β = {}",
                projector_plane_angle_deg(d)
            );
        }
        assert!((preset_angle_deg(1.0) - 54.7356).abs() < 1e-3);
        assert!((preset_angle_deg(0.5) - 70.5288).abs() < 1e-3);
        assert_eq!(
            projector_plane_angle_deg(projector_direction(90.0, 90.0).expect("defined")),
            90.0
        );
    }

    #[test]
    fn cot_is_exact_at_90_and_keeps_its_digits_near_180() {
        assert_eq!(cot_deg(90.0), Some(0.0));
        assert_eq!(shear(90.0, 90.0), Ok(Mat4::IDENTITY));
        // cot 179.5° = −cot 0.5° = −114.588 650 …, written independently: 1 / tan(0.5°).
        let expected = -1.0 / 0.5f64.to_radians().tan();
        let got = f64::from(cot_deg(179.5).expect("defined"));
        assert!((got - expected).abs() < 1e-4, "{got} vs {expected}");
        assert!((got - -114.5887).abs() < 1e-3, "{got}");
        // Undefined exactly where the words say: at 0° and 180°, and where |cot| > 1000.
        for angle in [0.0, 180.0, 0.05, 179.95] {
            assert_eq!(cot_deg(angle), None, "{angle}");
        }
        for angle in [0.06, 179.94, 1.0, 45.0, 135.0] {
            assert!(cot_deg(angle).is_some(), "{angle}");
        }
    }

    #[test]
    fn shear_x_moves_x_by_y_cot_theta() {
        let h = shear_x(45.0).expect("defined");
        assert!(
            (h.transform_point3(Vec3::new(1.0, 2.0, 3.0)) - Vec3::new(3.0, 2.0, 3.0)).length()
                < 1e-5
        );
        assert_eq!(shear_x(0.0), Err(Degenerate::ThetaFlat));
        assert_eq!(shear(90.0, 180.0), Err(Degenerate::PhiFlat));
        assert!(
            shear(90.0, 90.0).is_ok_and(|h| h.abs_diff_eq(Mat4::IDENTITY, 1e-6)),
            "θ = φ = 90° is orthographic"
        );
    }

    #[test]
    fn presets_have_the_classic_lengths() {
        for (length, name) in [(1.0, "cavalier"), (0.5, "cabinet")] {
            let a = preset_angle_deg(length);
            let d = projector_direction(f64::from(a), f64::from(a)).expect("defined");
            assert!((d.truncate().length() - length).abs() < 1e-5, "{name}");
        }
    }

    proptest! {
        #[test]
        fn both_routes_give_the_same_projection(theta in 5.0f64..175.0, phi in 5.0f64..175.0, x in -5.0f32..5.0, y in -5.0f32..5.0, z in -5.0f32..5.0) {
            let d = projector_direction(theta, phi).expect("defined");
            let along = project_along(d).expect("d_z = 1");
            let shear_then_ortho = m_orth() * shear(theta, phi).expect("defined");
            prop_assert!(along.abs_diff_eq(shear_then_ortho, 1e-5));
            // The image of p lies on the projector through p.
            let p = Vec3::new(x, y, z);
            let image = along.transform_point3(p);
            prop_assert!(image.z == 0.0);
            prop_assert!(((p - image).cross(d)).length() < 1e-3 * (1.0 + p.length() * d.length()));
            // The general case keeps the equivalence with a normalization after the shear.
            let v = Volume { left: -2.0, right: 3.0, bottom: -1.0, top: 2.0, near: 1.0, far: 9.0 };
            let general = m_orth() * normalization(&v).expect("defined") * shear(theta, phi).expect("defined");
            let q = general.transform_point3(p);
            let via_image = m_orth() * normalization(&v).expect("defined");
            let r = via_image.transform_point3(shear(theta, phi).expect("defined").transform_point3(p));
            prop_assert!((q - r).length() < 1e-4);
        }
    }
}
