//! Instances (docs/lessons.md §5): a symbol drawn many times, each instance placed by
//! `M = T · R · S`, with `R = R_z(θ_z) · R_y(θ_y) · R_x(θ_x)` (x first, then y, then z, on
//! column vectors); and the car, whose wheels roll without slipping: distance = r · angle.

use glam::{EulerRot, Mat3, Mat4, Quat, Vec3};

/// One row of the symbol–instance table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Instance {
    pub symbol: Symbol,
    pub scale: Vec3,
    /// Degrees about x, y and z.
    pub rotation_deg: Vec3,
    pub translation: Vec3,
}

/// The shapes an instance can be.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Symbol {
    Cube,
    Cylinder,
    Sphere,
    Cone,
}

pub const SYMBOLS: [(&str, Symbol); 4] = [
    ("cube", Symbol::Cube),
    ("cylinder", Symbol::Cylinder),
    ("sphere", Symbol::Sphere),
    ("cone", Symbol::Cone),
];

impl Symbol {
    pub fn name(self) -> &'static str {
        SYMBOLS
            .iter()
            .find(|(_, s)| *s == self)
            .map_or("cube", |(n, _)| n)
    }
}

/// `S(s_x, s_y, s_z)`.
pub fn scale(s: Vec3) -> Mat4 {
    Mat4::from_scale(s)
}

/// `R = R_z · R_y · R_x` from degrees about x, y, z.
pub fn rotation(deg: Vec3) -> Mat4 {
    Mat4::from_euler(
        EulerRot::ZYX,
        deg.z.to_radians(),
        deg.y.to_radians(),
        deg.x.to_radians(),
    )
}

/// `T(d_x, d_y, d_z)`.
pub fn translation(d: Vec3) -> Mat4 {
    Mat4::from_translation(d)
}

impl Instance {
    /// `M = T · R · S`.
    pub fn matrix(&self) -> Mat4 {
        translation(self.translation) * rotation(self.rotation_deg) * scale(self.scale)
    }
}

/// Reads a `T · R · S` matrix back as scale, rotation (degrees about x, y, z) and translation.
/// Exact for positive scales and |θ_y| < 90°.
pub fn decompose(m: Mat4) -> (Vec3, Vec3, Vec3) {
    let (s, q, t): (Vec3, Quat, Vec3) = m.to_scale_rotation_translation();
    let (z, y, x) = q.to_euler(EulerRot::ZYX);
    (
        s,
        Vec3::new(x.to_degrees(), y.to_degrees(), z.to_degrees()),
        t,
    )
}

/// The normal matrix of `m`: (M⁻¹)^T of its linear part (no translation), which turns a
/// surface's normals so that they stay perpendicular to the transformed surface; `None`
/// when the linear part is singular.
pub fn normal_matrix(m: Mat4) -> Option<Mat4> {
    let linear = Mat3::from_mat4(m);
    let det = linear.determinant();
    (det.is_finite() && det.abs() > 1e-9).then(|| Mat4::from_mat3(linear.inverse().transpose()))
}

/// A piece of surface in the symbol's own frame, to follow a normal through M: through
/// [`PROBE_AT`], normal to [`PROBE_NORMAL`], spanned by [`PROBE_TANGENTS`] (on the unit
/// sphere's surface; slanted, so a non-uniform scale tilts it).
pub const PROBE_AT: Vec3 = Vec3::new(0.353_553_4, 0.353_553_4, 0.0);
/// The probe's normal, (1, 1, 0)/√2.
pub const PROBE_NORMAL: Vec3 = Vec3::new(
    std::f32::consts::FRAC_1_SQRT_2,
    std::f32::consts::FRAC_1_SQRT_2,
    0.0,
);
/// Two directions along the probe, (1, −1, 0)/√2 and z.
pub const PROBE_TANGENTS: [Vec3; 2] = [
    Vec3::new(
        std::f32::consts::FRAC_1_SQRT_2,
        -std::f32::consts::FRAC_1_SQRT_2,
        0.0,
    ),
    Vec3::Z,
];

/// The probe after M: where it is, its tangents, and its normal turned by M itself (the
/// mistake) and by the normal matrix (the right way), both of unit length.
#[derive(Clone, Copy, Debug)]
pub struct NormalProbe {
    pub at: Vec3,
    pub tangents: [Vec3; 2],
    pub by_m: Vec3,
    pub by_normal_matrix: Vec3,
}

/// [`NormalProbe`] for the instance matrix `m` (`None` when M is singular).
pub fn normal_probe(m: Mat4) -> Option<NormalProbe> {
    let n = normal_matrix(m)?;
    Some(NormalProbe {
        at: m.transform_point3(PROBE_AT),
        tangents: PROBE_TANGENTS.map(|t| m.transform_vector3(t)),
        by_m: m.transform_vector3(PROBE_NORMAL).normalize_or_zero(),
        by_normal_matrix: n.transform_vector3(PROBE_NORMAL).normalize_or_zero(),
    })
}

/// The angle in degrees between a direction and a surface with these tangents (90° when
/// the direction is the surface's normal).
pub fn angle_to_surface_deg(direction: Vec3, tangents: [Vec3; 2]) -> f32 {
    let normal = tangents[0].cross(tangents[1]).normalize_or_zero();
    let sine = direction.normalize_or_zero().dot(normal).abs().min(1.0);
    sine.asin().to_degrees()
}

/// Rolling without slipping: the distance covered by a wheel of radius `r` turned by
/// `angle_deg`.
pub fn rolled_distance(radius: f32, angle_deg: f32) -> f32 {
    radius * angle_deg.to_radians()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn the_table_cannot_always_be_read_back_from_m() {
        let row = |scale: Vec3, rotation_deg: Vec3| Instance {
            symbol: Symbol::Cube,
            scale,
            rotation_deg,
            translation: Vec3::new(1.0, 2.0, 3.0),
        };
        let same = |a: Instance, b: Instance| a.matrix().abs_diff_eq(b.matrix(), 1e-5);
        // −1 on two axes is a half turn about the third.
        assert!(same(
            row(Vec3::new(-1.0, -1.0, 1.0), Vec3::ZERO),
            row(Vec3::ONE, Vec3::new(0.0, 0.0, 180.0))
        ));
        // Gimbal lock: at θ_y = +90° only θ_x − θ_z counts, at −90° only θ_x + θ_z.
        assert!(same(
            row(Vec3::ONE, Vec3::new(30.0, 90.0, 0.0)),
            row(Vec3::ONE, Vec3::new(0.0, 90.0, -30.0))
        ));
        assert!(same(
            row(Vec3::ONE, Vec3::new(30.0, -90.0, 0.0)),
            row(Vec3::ONE, Vec3::new(0.0, -90.0, 30.0))
        ));
        // Away from both, two different rows never give the same M.
        assert!(!same(
            row(Vec3::ONE, Vec3::new(30.0, 45.0, 0.0)),
            row(Vec3::ONE, Vec3::new(0.0, 45.0, -30.0))
        ));
    }

    #[test]
    fn trs_applies_scale_first() {
        let i = Instance {
            symbol: Symbol::Cube,
            scale: Vec3::new(2.0, 1.0, 1.0),
            rotation_deg: Vec3::new(0.0, 0.0, 90.0),
            translation: Vec3::new(0.0, 0.0, 5.0),
        };
        // (1, 0, 0) → scaled to (2, 0, 0) → turned to (0, 2, 0) → moved to (0, 2, 5).
        assert!((i.matrix().transform_point3(Vec3::X) - Vec3::new(0.0, 2.0, 5.0)).length() < 1e-5);
    }

    #[test]
    fn rotation_order_is_x_then_y_then_z() {
        let r = rotation(Vec3::new(30.0, 40.0, 50.0));
        let by_hand = Mat4::from_rotation_z(50f32.to_radians())
            * Mat4::from_rotation_y(40f32.to_radians())
            * Mat4::from_rotation_x(30f32.to_radians());
        assert!(r.abs_diff_eq(by_hand, 1e-6));
    }

    #[test]
    fn rolling_one_turn_covers_the_circumference() {
        assert!((rolled_distance(0.5, 360.0) - std::f32::consts::PI).abs() < 1e-6);
        assert_eq!(rolled_distance(0.5, 0.0), 0.0);
        assert!(rolled_distance(0.5, -90.0) < 0.0);
    }

    proptest! {
        #[test]
        fn instance_matrices_decompose_back_to_the_table(
            sx in 0.1f32..5.0, sy in 0.1f32..5.0, sz in 0.1f32..5.0,
            rx in -179.0f32..179.0, ry in -85.0f32..85.0, rz in -179.0f32..179.0,
            tx in -10.0f32..10.0, ty in -10.0f32..10.0, tz in -10.0f32..10.0,
        ) {
            let row = Instance { symbol: Symbol::Cone, scale: Vec3::new(sx, sy, sz), rotation_deg: Vec3::new(rx, ry, rz), translation: Vec3::new(tx, ty, tz) };
            let (s, r, t) = decompose(row.matrix());
            prop_assert!((s - row.scale).abs().max_element() < 1e-3, "{s} vs {}", row.scale);
            prop_assert!((t - row.translation).abs().max_element() < 1e-4);
            prop_assert!((r - row.rotation_deg).abs().max_element() < 0.05, "{r} vs {}", row.rotation_deg);
        }
    }

    #[test]
    fn a_half_turn_about_y_comes_back_as_two_half_turns() {
        // The text's claim: the decomposition gives the row back only for |θ_y| < 90°.
        // R_y(180°), an angle the exercises draw, comes back as (180°, 0°, 180°).
        let m = Instance {
            symbol: Symbol::Cube,
            scale: Vec3::ONE,
            rotation_deg: Vec3::new(0.0, 180.0, 0.0),
            translation: Vec3::ZERO,
        }
        .matrix();
        let (_, back, _) = decompose(m);
        assert!(
            (back.x.abs() - 180.0).abs() < 1e-3
                && back.y.abs() < 1e-3
                && (back.z.abs() - 180.0).abs() < 1e-3,
            "{back}"
        );
        let (_, inside, _) = decompose(rotation(Vec3::new(30.0, 60.0, -45.0)));
        assert!(
            inside.abs_diff_eq(Vec3::new(30.0, 60.0, -45.0), 1e-3),
            "{inside}"
        );
    }

    #[test]
    fn the_normal_matrix_keeps_the_normal_perpendicular_and_m_does_not() {
        // s = (2, 1, 1): M·n = (2, 1, 0)/√2 leans on the stretched surface, whose tangent
        // M·t = (2, −1, 0)/√2 it meets at (4 − 1)/… ≠ 0; (M⁻¹)^T·n = (½, 1, 0)/√2 meets it at 0.
        let row = |scale: Vec3, rotation_deg: Vec3| Instance {
            symbol: Symbol::Sphere,
            scale,
            rotation_deg,
            translation: Vec3::new(1.0, 2.0, 3.0),
        };
        let probe =
            normal_probe(row(Vec3::new(2.0, 1.0, 1.0), Vec3::ZERO).matrix()).expect("invertible");
        let along = probe.tangents[0];
        assert!(probe.by_normal_matrix.dot(along).abs() < 1e-6);
        assert!(probe.by_m.dot(along).abs() > 0.3);
        assert!((angle_to_surface_deg(probe.by_normal_matrix, probe.tangents) - 90.0).abs() < 1e-3);
        let by_m = angle_to_surface_deg(probe.by_m, probe.tangents);
        // cos of the angle between (2, 1, 0) and the true normal (1, 2, 0): 4/5.
        assert!(
            (by_m - 0.8_f32.acos().to_degrees().mul_add(-1.0, 90.0)).abs() < 1e-3,
            "{by_m}"
        );
        // A uniform scale or a rotation alone: M turns normals right too.
        for m in [
            row(Vec3::splat(2.0), Vec3::new(10.0, 20.0, 30.0)).matrix(),
            row(Vec3::ONE, Vec3::new(-40.0, 5.0, 60.0)).matrix(),
        ] {
            let probe = normal_probe(m).expect("invertible");
            assert!(probe.by_m.abs_diff_eq(probe.by_normal_matrix, 1e-5));
        }
    }

    proptest! {
        #[test]
        fn the_normal_matrix_is_perpendicular_to_every_transformed_tangent(
            s in prop::array::uniform3(0.05f32..10.0),
            r in prop::array::uniform3(-180.0f32..180.0),
        ) {
            let m = Instance {
                symbol: Symbol::Cube,
                scale: Vec3::from(s),
                rotation_deg: Vec3::from(r),
                translation: Vec3::ZERO,
            }
            .matrix();
            let probe = normal_probe(m).expect("scales are at least 0.05");
            for t in probe.tangents {
                prop_assert!(probe.by_normal_matrix.dot(t.normalize()).abs() < 1e-3);
            }
        }
    }
}
