//! Perspective shadows (docs/lessons.md §2): the shadow of p cast by a point light L on the
//! plane y = 0 is `q = T(L) · M · T(−L) · p`, followed by the division by w, with
//! `M = [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,−1/y_l,0,0]]`.
//!
//! Closed form: `q_x = x_l − (p_x − x_l)/((p_y − y_l)/y_l)`, `q_y = 0`,
//! `q_z = z_l − (p_z − z_l)/((p_y − y_l)/y_l)`.

use glam::{Mat4, Vec3, Vec4};

use crate::math::mat4_from_rows;

/// |y_l| below this counts as a light on the plane.
pub const LIGHT_HEIGHT_EPSILON: f32 = 1e-3;

/// Geometry this close below the light's height (or above it) casts no shadow that can be
/// drawn: its shadow is at (or beyond) infinity.
pub const ABOVE_LIGHT_MARGIN: f32 = 1e-3;

/// Why there is no shadow matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Degenerate {
    /// y_l = 0 (π·L = 0): the light lies in the receiving plane; M needs −1/y_l (−n/d′).
    LightOnPlane,
    /// A directional light along the plane (n·l = 0): its rays never reach it.
    LightParallel,
    /// A plane with n = (a, b, c) = 0 (general case).
    NoPlane,
    /// A directional light (w = 0) with no direction: (x, y, z) = 0.
    NoDirection,
}

/// `T(v)`.
pub fn translation(v: Vec3) -> Mat4 {
    Mat4::from_translation(v)
}

/// M: the perspective projection from the origin onto the plane y = −y_l.
pub fn projection_from_light(y_l: f32) -> Result<Mat4, Degenerate> {
    if !y_l.is_finite() || y_l.abs() < LIGHT_HEIGHT_EPSILON {
        return Err(Degenerate::LightOnPlane);
    }
    Ok(mat4_from_rows([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, -1.0 / y_l, 0.0, 0.0],
    ]))
}

/// The three factors, left to right as written: `[T(L), M, T(−L)]`.
pub fn factors(light: Vec3) -> Result<[Mat4; 3], Degenerate> {
    Ok([
        translation(light),
        projection_from_light(light.y)?,
        translation(-light),
    ])
}

/// The shadow matrix `T(L) · M · T(−L)`.
pub fn shadow_matrix(light: Vec3) -> Result<Mat4, Degenerate> {
    let [t_l, m, t_minus_l] = factors(light)?;
    Ok(t_l * m * t_minus_l)
}

/// Where a point's shadow is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum VertexShadow {
    /// A point of the floor y = 0.
    OnFloor(Vec3),
    /// The point is at or above the light's height: its "shadow" by the raw matrix lies on
    /// the far side of the light (an anti-shadow) or at infinity; there is no real shadow.
    NoneAboveLight,
}

/// The homogeneous `S · p` (before the division).
pub fn shadow_homogeneous(light: Vec3, p: Vec3) -> Result<Vec4, Degenerate> {
    Ok(shadow_matrix(light)? * p.extend(1.0))
}

/// The closed form from the lecture, computed independently of the matrices.
pub fn closed_form(light: Vec3, p: Vec3) -> Option<Vec3> {
    if light.y.abs() < LIGHT_HEIGHT_EPSILON || p.y >= light.y - ABOVE_LIGHT_MARGIN {
        return None;
    }
    let k = (p.y - light.y) / light.y;
    let q = Vec3::new(
        light.x - (p.x - light.x) / k,
        0.0,
        light.z - (p.z - light.z) / k,
    );
    q.is_finite().then_some(q)
}

/// How far under the floor a vertex must be to count as below it (rounding noise aside).
pub const BELOW_FLOOR_MARGIN: f32 = 1e-4;

/// Two directions spanning the plane perpendicular to `axis` (x and z about +y).
pub fn disc_axes(axis: Vec3) -> (Vec3, Vec3) {
    let axis = axis.normalize_or(Vec3::Y);
    if axis == Vec3::Y {
        (Vec3::X, Vec3::Z)
    } else {
        axis.any_orthonormal_pair()
    }
}

/// `n` points over a disc of `radius` around `center`, perpendicular to `axis` (a
/// golden-angle spiral, deterministic); about +y the disc's axes are x and z.
pub fn disc_samples(center: Vec3, axis: Vec3, radius: f32, n: usize) -> Vec<Vec3> {
    let n = n.max(1);
    if n == 1 || radius <= 0.0 {
        return vec![center; n];
    }
    let (u, v) = disc_axes(axis);
    let golden = std::f32::consts::PI * (3.0 - 5f32.sqrt());
    (0..n)
        .map(|i| {
            let r = radius * ((i as f32 + 0.5) / n as f32).sqrt();
            let angle = i as f32 * golden;
            center + u * (r * angle.cos()) + v * (r * angle.sin())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::general::Setup;
    use super::*;
    use crate::math::divide_by_w;
    use crate::scene::clip::clip_mesh;
    use crate::scene::mesh::MeshData;
    use proptest::prelude::*;

    /// The shadow of `p` on the floor by the matrix route (the lesson's general setup on the
    /// lecture's floor).
    fn shadow_of(light: Vec3, p: Vec3) -> Result<VertexShadow, Degenerate> {
        Setup::floor(light).shadow_of(p)
    }

    /// The part of a world-space mesh between the floor and the height `max_y`.
    fn clip_to_shadow_casting(mesh: &MeshData, max_y: f32) -> MeshData {
        let light = Setup::floor(Vec3::new(0.0, max_y, 0.0));
        clip_mesh(mesh, &light.casting_half_spaces(0.0))
    }

    /// Whether any point is under the floor.
    fn dips_below_floor(points: impl IntoIterator<Item = Vec3>) -> bool {
        let floor = Setup::floor(Vec3::Y);
        points.into_iter().any(|p| floor.behind_plane(p))
    }

    #[test]
    fn m_has_minus_one_over_y_l_in_row_four_column_two() {
        let m = projection_from_light(4.0).expect("defined");
        assert_eq!(m.row(3), Vec4::new(0.0, -0.25, 0.0, 0.0));
        assert_eq!(projection_from_light(0.0), Err(Degenerate::LightOnPlane));
        assert_eq!(
            shadow_matrix(Vec3::new(1.0, 0.0, 1.0)),
            Err(Degenerate::LightOnPlane)
        );
    }

    #[test]
    fn the_product_has_the_closed_symbolic_form() {
        // S = [[1, −x_l/y_l, 0, 0], [0, 0, 0, 0], [0, −z_l/y_l, 1, 0], [0, −1/y_l, 0, 1]].
        let (x, y, z) = (2.0, 4.0, -1.0);
        let s = shadow_matrix(Vec3::new(x, y, z)).expect("defined");
        let expected = mat4_from_rows([
            [1.0, -x / y, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0],
            [0.0, -z / y, 1.0, 0.0],
            [0.0, -1.0 / y, 0.0, 1.0],
        ]);
        assert!(s.abs_diff_eq(expected, 1e-6), "{s:?}");
    }

    #[test]
    fn points_at_or_above_the_light_have_no_shadow() {
        let light = Vec3::new(0.0, 3.0, 0.0);
        assert_eq!(
            shadow_of(light, Vec3::new(1.0, 3.0, 0.0)),
            Ok(VertexShadow::NoneAboveLight)
        );
        assert_eq!(
            shadow_of(light, Vec3::new(1.0, 5.0, 0.0)),
            Ok(VertexShadow::NoneAboveLight)
        );
        assert_eq!(closed_form(light, Vec3::new(1.0, 5.0, 0.0)), None);
        // The raw matrix would put that point's "shadow" on the far side: an anti-shadow.
        let q = shadow_homogeneous(light, Vec3::new(1.0, 5.0, 0.0)).expect("defined");
        assert!(q.w < 0.0);
        assert!(divide_by_w(q).is_some_and(|a| a.x < 0.0));
    }

    #[test]
    fn clipping_keeps_only_the_part_between_the_floor_and_the_light() {
        let cube = crate::scene::MeshKind::Cube.build();
        let world = MeshData {
            positions: cube
                .positions
                .iter()
                .map(|p| [p[0], p[1] + 1.0, p[2]])
                .collect(),
            ..cube
        };
        // The cube spans 0.5 ≤ y ≤ 1.5.
        let clipped = clip_to_shadow_casting(&world, 1.2);
        assert!(clipped.triangle_count() > 0);
        assert!(clipped.positions.iter().all(|p| p[1] <= 1.2 + 1e-6));
        assert!(clipped.positions.iter().any(|p| (p[1] - 1.2).abs() < 1e-6));
        assert_eq!(clip_to_shadow_casting(&world, 0.4).triangle_count(), 0);
        assert_eq!(
            clip_to_shadow_casting(&world, 9.0).triangle_count(),
            world.triangle_count()
        );
        // Sunk to −0.5 ≤ y ≤ 0.5: only the part above the floor is kept.
        let sunk = MeshData {
            positions: world
                .positions
                .iter()
                .map(|p| [p[0], p[1] - 1.0, p[2]])
                .collect(),
            ..world.clone()
        };
        assert!(dips_below_floor(
            sunk.positions.iter().map(|p| Vec3::from(*p))
        ));
        assert!(!dips_below_floor(
            world.positions.iter().map(|p| Vec3::from(*p))
        ));
        let above = clip_to_shadow_casting(&sunk, 9.0);
        assert!(above.triangle_count() > 0);
        assert!(above
            .positions
            .iter()
            .all(|p| p[1] >= -1e-6 && p[1] <= 0.5 + 1e-6));
    }

    #[test]
    fn area_samples_stay_on_the_disc() {
        let light = Vec3::new(1.0, 5.0, 2.0);
        let samples = disc_samples(light, Vec3::Y, 0.5, 16);
        assert_eq!(samples.len(), 16);
        for s in &samples {
            assert_eq!(s.y, light.y);
            assert!((*s - light).length() <= 0.5 + 1e-5);
        }
        assert_eq!(disc_samples(light, Vec3::Y, 0.5, 1), vec![light]);
    }

    proptest! {
        #[test]
        fn shadows_lie_on_the_floor_on_the_ray_and_match_the_closed_form(
            lx in -5.0f32..5.0, ly in 0.5f32..10.0, lz in -5.0f32..5.0,
            px in -5.0f32..5.0, fy in 0.0f32..0.95, pz in -5.0f32..5.0,
        ) {
            let light = Vec3::new(lx, ly, lz);
            let p = Vec3::new(px, fy * ly, pz);
            let Ok(VertexShadow::OnFloor(q)) = shadow_of(light, p) else {
                return Err(TestCaseError::fail("a point below the light has a shadow"));
            };
            let scale = 1.0 + q.abs().max_element();
            prop_assert!(q.y.abs() <= 1e-4 * scale, "not on the floor: {q}");
            // Collinear with L and p: (p − L) × (q − L) = 0.
            let cross = (p - light).cross(q - light);
            prop_assert!(cross.length() <= 1e-3 * scale * (1.0 + (p - light).length()), "not on the ray: {cross}");
            let closed = closed_form(light, p).expect("below the light");
            prop_assert!((q - closed).length() <= 1e-3 * scale, "{q} vs {closed}");
            // The product equals the factors applied one by one.
            let [t_l, m, t_minus_l] = factors(light).expect("defined");
            let step_by_step = t_l * (m * (t_minus_l * p.extend(1.0)));
            let product = shadow_matrix(light).expect("defined") * p.extend(1.0);
            prop_assert!((step_by_step - product).length() <= 1e-3 * (1.0 + product.length()));
        }

        #[test]
        fn degenerate_lights_are_reported_not_nan(lx in -5.0f32..5.0, lz in -5.0f32..5.0, tiny in -0.0009f32..0.0009) {
            prop_assert_eq!(shadow_matrix(Vec3::new(lx, tiny, lz)), Err(Degenerate::LightOnPlane));
            prop_assert_eq!(closed_form(Vec3::new(lx, tiny, lz), Vec3::ONE), None);
        }
    }
}
