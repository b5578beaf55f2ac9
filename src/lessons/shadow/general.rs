//! The general planar shadow (docs/lessons.md §2, "Any plane, any light"): the shadow on a
//! plane π: n·x + d = 0, π = (a, b, c, d), cast by a light L = (x, y, z, w) — a point
//! (w = 1) or the direction towards a light at infinity (w = 0) — is
//! `S_π = (π·L)·I − L·π^T`, up to the scale that the division by w removes. As a chain:
//! - a point light: `T(L) · M_π · T(−L)`, `M_π = [[I, 0], [−n^T/d′, 0]]` with `d′ = π·L`
//!   (the plane's d once the light is at the origin); on the floor π = (0, 1, 0, 0) it is
//!   the lesson's M, and the chain is `S_π / (π·L)`;
//! - a directional light: `T(p₀) · P_l · T(−p₀)`, p₀ = −d·n/|n|² the plane's point nearest
//!   the origin and `P_l = I − l·n^T/(n·l)` the parallel projection along l onto the plane
//!   moved through the origin.

use glam::{Mat4, Vec3, Vec4};

use super::math::{Degenerate, VertexShadow, ABOVE_LIGHT_MARGIN, BELOW_FLOOR_MARGIN};
use crate::math::divide_by_w;
use crate::scene::clip::HalfSpace;

/// The floor y = 0 as a plane (0, 1, 0, 0): the lecture's case.
pub const FLOOR: Vec4 = Vec4::new(0.0, 1.0, 0.0, 0.0);

/// A normal shorter than this is no plane; a direction shorter than this is none.
pub const LENGTH_EPSILON: f32 = 1e-3;

/// The chain's factor names, left to right as written: the lecture's, another plane's and a
/// directional light's.
const LECTURE_FACTORS: [&str; 3] = ["T(L)", "M", "T(−L)"];
const PLANE_FACTORS: [&str; 3] = ["T(L)", "M_π", "T(−L)"];
const SUN_FACTORS: [&str; 3] = ["T(p₀)", "P_l", "T(−p₀)"];

/// The light and the plane that receives its shadow: what the shadow matrix depends on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setup {
    /// π = (a, b, c, d): the plane a·x + b·y + c·z + d = 0, lit on the side n points to.
    pub plane: Vec4,
    /// L = (x, y, z, w): a point light (w = 1) or the direction towards the light (w = 0).
    pub light: Vec4,
}

impl Setup {
    /// A point light over the floor: the lecture's case.
    pub fn floor(light: Vec3) -> Self {
        Self {
            plane: FLOOR,
            light: light.extend(1.0),
        }
    }

    /// Whether this is the lecture's case (the floor y = 0 and a point light), which the
    /// lesson writes with y_l rather than π.
    pub fn is_lecture_case(&self) -> bool {
        self.plane == FLOOR && self.is_point()
    }

    /// The chain's factor names, left to right as written.
    pub fn factor_names(&self) -> [&'static str; 3] {
        if self.is_lecture_case() {
            LECTURE_FACTORS
        } else if self.is_point() {
            PLANE_FACTORS
        } else {
            SUN_FACTORS
        }
    }

    /// Whether the light is a point (w ≠ 0) rather than a direction.
    pub fn is_point(&self) -> bool {
        self.light.w != 0.0
    }

    /// The light as a point (for w ≠ 0) or as its direction (w = 0).
    pub fn light_xyz(&self) -> Vec3 {
        if self.is_point() {
            self.light.truncate() / self.light.w
        } else {
            self.light.truncate()
        }
    }

    /// The plane's normal n = (a, b, c).
    pub fn normal(&self) -> Vec3 {
        self.plane.truncate()
    }

    /// π·L: the light's (scaled) distance from the plane for a point light (d′, the plane's
    /// d after T(−L)), n·l for a direction. Positive: the light is on the side n points to.
    pub fn pi_dot_l(&self) -> f32 {
        self.plane.dot(self.homogeneous_light())
    }

    /// L with w = 1 for a point, 0 for a direction.
    fn homogeneous_light(&self) -> Vec4 {
        self.light_xyz()
            .extend(if self.is_point() { 1.0 } else { 0.0 })
    }

    /// Why there is no shadow matrix, if there is none.
    pub fn degenerate(&self) -> Option<Degenerate> {
        let n = self.normal().length();
        if !self.plane.is_finite() || !self.light.is_finite() || n < LENGTH_EPSILON {
            return Some(Degenerate::NoPlane);
        }
        if self.is_point() {
            (self.pi_dot_l().abs() / n < LENGTH_EPSILON).then_some(Degenerate::LightOnPlane)
        } else {
            let l = self.light_xyz().length();
            if l < LENGTH_EPSILON {
                Some(Degenerate::NoDirection)
            } else {
                (self.pi_dot_l().abs() / (n * l) < LENGTH_EPSILON)
                    .then_some(Degenerate::LightParallel)
            }
        }
    }

    fn defined(&self) -> Result<(), Degenerate> {
        self.degenerate().map_or(Ok(()), Err)
    }

    /// The light shines on the side of the plane that n points to (π·L > 0).
    pub fn lights_front(&self) -> bool {
        self.pi_dot_l() > 0.0
    }

    /// The plane's point nearest the origin, p₀ = −d·n/|n|².
    pub fn plane_point(&self) -> Vec3 {
        let n = self.normal();
        -self.plane.w * n / n.length_squared().max(f32::MIN_POSITIVE)
    }

    /// Signed distance from the plane (positive on the side n points to).
    pub fn signed_distance(&self, p: Vec3) -> f32 {
        self.plane.dot(p.extend(1.0)) / self.normal().length().max(f32::MIN_POSITIVE)
    }

    /// The middle factor: M_π (point light) or P_l (directional light).
    pub fn projection(&self) -> Result<Mat4, Degenerate> {
        self.defined()?;
        let n = self.normal();
        if self.is_point() {
            // −n/d′ in row 4; `+ 0.0` turns −0 into 0 (the floor's cells print as 0).
            let row = -n / self.pi_dot_l() + Vec3::ZERO;
            Ok(Mat4::from_cols(
                Vec4::new(1.0, 0.0, 0.0, row.x),
                Vec4::new(0.0, 1.0, 0.0, row.y),
                Vec4::new(0.0, 0.0, 1.0, row.z),
                Vec4::ZERO,
            ))
        } else {
            let l = self.light_xyz();
            let k = n / n.dot(l);
            Ok(Mat4::from_cols(
                (Vec3::X - l * k.x).extend(0.0),
                (Vec3::Y - l * k.y).extend(0.0),
                (Vec3::Z - l * k.z).extend(0.0),
                Vec4::W,
            ))
        }
    }

    /// What the chain moves to the origin first: the light (point) or the plane's point p₀.
    pub fn pivot(&self) -> Vec3 {
        if self.is_point() {
            self.light_xyz()
        } else {
            self.plane_point()
        }
    }

    /// The three factors, left to right as written: `[T(L), M_π, T(−L)]` or
    /// `[T(p₀), P_l, T(−p₀)]`.
    pub fn factors(&self) -> Result<[Mat4; 3], Degenerate> {
        let pivot = self.pivot();
        Ok([
            Mat4::from_translation(pivot),
            self.projection()?,
            Mat4::from_translation(-pivot),
        ])
    }

    /// The chain's product S.
    pub fn matrix(&self) -> Result<Mat4, Degenerate> {
        let [back, projection, to_origin] = self.factors()?;
        Ok(back * projection * to_origin)
    }

    /// The closed form `S_π = (π·L)·I − L·π^T` (no chain): the chain's S times π·L.
    pub fn closed_form_matrix(&self) -> Result<Mat4, Degenerate> {
        self.defined()?;
        let l = self.homogeneous_light();
        let pi = self.plane;
        let outer = Mat4::from_cols(l * pi.x, l * pi.y, l * pi.z, l * pi.w);
        Ok(Mat4::from_diagonal(Vec4::splat(self.pi_dot_l())) - outer)
    }

    /// Whether `p` is as far from the plane as a point light, or farther: the ray from the
    /// light through it never reaches the plane beyond it (a directional light has no such
    /// points).
    pub fn beyond_light(&self, p: Vec3) -> bool {
        self.is_point()
            && self.signed_distance(p)
                >= self.signed_distance(self.light_xyz()) - ABOVE_LIGHT_MARGIN
    }

    /// Whether `p` is behind the plane (the plane hides it from the light).
    pub fn behind_plane(&self, p: Vec3) -> bool {
        self.signed_distance(p) < -BELOW_FLOOR_MARGIN
    }

    /// The homogeneous `S · p` (before the division).
    pub fn homogeneous_shadow(&self, p: Vec3) -> Result<Vec4, Degenerate> {
        Ok(self.matrix()? * p.extend(1.0))
    }

    /// The shadow of `p` by the matrix route.
    pub fn shadow_of(&self, p: Vec3) -> Result<VertexShadow, Degenerate> {
        let q = self.homogeneous_shadow(p)?;
        if self.beyond_light(p) {
            return Ok(VertexShadow::NoneAboveLight);
        }
        Ok(divide_by_w(q).map_or(VertexShadow::NoneAboveLight, VertexShadow::OnFloor))
    }

    /// Where the ray from the light through `p` meets the plane, computed without any
    /// matrix: `q = L + t·(p − L)` with `t = −(n·L + d)/(n·(p − L))` for a point light,
    /// `q = p − l·(n·p + d)/(n·l)` for a direction.
    pub fn ray_meets_plane(&self, p: Vec3) -> Option<Vec3> {
        if self.degenerate().is_some() || self.beyond_light(p) {
            return None;
        }
        let (n, d) = (self.normal(), self.plane.w);
        let q = if self.is_point() {
            let light = self.light_xyz();
            let t = -(n.dot(light) + d) / n.dot(p - light);
            light + t * (p - light)
        } else {
            let l = self.light_xyz();
            p - l * (n.dot(p) + d) / n.dot(l)
        };
        q.is_finite().then_some(q)
    }

    /// The half-spaces holding what casts a shadow on the plane: in front of it, and (for a
    /// point light) nearer to it than the light by `margin`.
    pub fn casting_half_spaces(&self, margin: f32) -> Vec<HalfSpace> {
        let length = self.normal().length().max(f32::MIN_POSITIVE);
        let (unit, offset) = (self.normal() / length, self.plane.w / length);
        let mut spaces = vec![HalfSpace::new(-unit, offset)];
        if self.is_point() {
            let height = self.signed_distance(self.light_xyz());
            spaces.insert(0, HalfSpace::new(unit, height - margin - offset));
        }
        spaces
    }

    /// A rotation that takes +y to the plane's normal (the floor's grid laid on the plane).
    pub fn plane_rotation(&self) -> glam::Quat {
        glam::Quat::from_rotation_arc(Vec3::Y, self.normal().normalize_or(Vec3::Y))
    }

    /// The point of the plane nearest `p`.
    pub fn foot_of(&self, p: Vec3) -> Vec3 {
        p - self.normal().normalize_or(Vec3::Y) * self.signed_distance(p)
    }
}

#[cfg(test)]
mod tests {
    use super::super::math::{closed_form, factors, shadow_matrix};
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn the_floor_with_a_point_light_is_the_lecture_s_chain_exactly() {
        for light in [Vec3::new(1.5, 5.0, 1.0), Vec3::new(-2.0, 0.7, 3.25)] {
            let setup = Setup::floor(light);
            assert!(setup.is_lecture_case());
            assert_eq!(setup.factors(), factors(light));
            assert_eq!(setup.matrix(), shadow_matrix(light));
            // (π·L)·I − L·π^T is y_l times the chain's S.
            let closed = setup.closed_form_matrix().expect("defined");
            let chain = shadow_matrix(light).expect("defined");
            assert!((closed * (1.0 / light.y)).abs_diff_eq(chain, 1e-6));
        }
    }

    #[test]
    fn a_wall_and_a_sun_have_their_closed_forms() {
        // The wall x = −3 (π = (1, 0, 0, 3)) lit by the sun towards (1, 1, 0): a point p
        // slides along −l until x = −3, so q = p − (p_x + 3)·(1, 1, 0).
        let sun = Setup {
            plane: Vec4::new(1.0, 0.0, 0.0, 3.0),
            light: Vec4::new(1.0, 1.0, 0.0, 0.0),
        };
        let p = Vec3::new(1.0, 2.0, 0.5);
        let q = sun.ray_meets_plane(p).expect("defined");
        assert!(q.abs_diff_eq(Vec3::new(-3.0, -2.0, 0.5), 1e-6), "{q}");
        let Ok(VertexShadow::OnFloor(by_chain)) = sun.shadow_of(p) else {
            panic!("no shadow");
        };
        assert!(by_chain.abs_diff_eq(q, 1e-5), "{by_chain}");
        // A directional light's S is affine: its last row stays (0, 0, 0, 1).
        let s = sun.matrix().expect("defined");
        assert_eq!(s.row(3), Vec4::W);
        // The closed form by hand: (π·L)·I − L·π^T with π·L = 1.
        let expected = crate::math::mat4_from_rows([
            [0.0, 0.0, 0.0, -3.0],
            [-1.0, 1.0, 0.0, -3.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        assert_eq!(sun.closed_form_matrix(), Ok(expected));
    }

    #[test]
    fn degenerate_setups_are_named() {
        let point = |plane: Vec4, light: Vec3| Setup {
            plane,
            light: light.extend(1.0),
        };
        let sun = |plane: Vec4, l: Vec3| Setup {
            plane,
            light: l.extend(0.0),
        };
        let wall = Vec4::new(1.0, 0.0, 0.0, 3.0);
        assert_eq!(
            point(Vec4::new(0.0, 0.0, 0.0, 1.0), Vec3::ONE).degenerate(),
            Some(Degenerate::NoPlane)
        );
        assert_eq!(
            point(wall, Vec3::new(-3.0, 2.0, 1.0)).degenerate(),
            Some(Degenerate::LightOnPlane)
        );
        assert_eq!(
            sun(wall, Vec3::new(0.0, 1.0, 1.0)).degenerate(),
            Some(Degenerate::LightParallel)
        );
        assert_eq!(
            sun(wall, Vec3::ZERO).degenerate(),
            Some(Degenerate::NoDirection)
        );
        assert!(sun(wall, Vec3::new(0.0, 1.0, 1.0)).matrix().is_err());
        // Behind the plane: π·L < 0.
        assert!(!point(wall, Vec3::new(-5.0, 2.0, 0.0)).lights_front());
        assert!(point(wall, Vec3::new(5.0, 2.0, 0.0)).lights_front());
    }

    #[test]
    fn the_casting_half_spaces_lie_between_the_plane_and_the_light() {
        let setup = Setup {
            plane: Vec4::new(0.0, 0.0, 2.0, -4.0), // z = 2
            light: Vec4::new(0.0, 0.0, 7.0, 1.0),
        };
        let spaces = setup.casting_half_spaces(0.0);
        let inside = |p: Vec3| spaces.iter().all(|h| h.normal.dot(p) <= h.offset + 1e-6);
        assert!(inside(Vec3::new(3.0, 1.0, 4.0)));
        assert!(!inside(Vec3::new(0.0, 0.0, 1.0)), "behind the plane");
        assert!(!inside(Vec3::new(0.0, 0.0, 7.5)), "beyond the light");
    }

    proptest! {
        #[test]
        fn the_chain_the_closed_form_and_the_ray_agree_for_any_plane_and_light(
            a in -1.0f32..1.0, b in -1.0f32..1.0, c in -1.0f32..1.0, d in -3.0f32..3.0,
            lx in -5.0f32..5.0, ly in -5.0f32..5.0, lz in -5.0f32..5.0, direction: bool,
            px in -3.0f32..3.0, py in -3.0f32..3.0, pz in -3.0f32..3.0, scale in 0.2f32..5.0,
        ) {
            let setup = Setup {
                plane: Vec4::new(a, b, c, d),
                light: Vec4::new(lx, ly, lz, if direction { 0.0 } else { 1.0 }),
            };
            prop_assume!(setup.normal().length() > 0.3);
            let n = setup.normal().length();
            let l = setup.light_xyz().length().max(1.0);
            prop_assume!(setup.pi_dot_l().abs() / (n * l) > 0.1);
            let p = Vec3::new(px, py, pz);
            let Some(q) = setup.ray_meets_plane(p) else {
                prop_assume!(false);
                return Ok(());
            };
            prop_assume!(q.length() < 100.0);
            let tolerance = 1e-3 * (1.0 + q.length());
            // On the plane, and on the line through p along the light's ray.
            prop_assert!(setup.signed_distance(q).abs() <= tolerance, "not on π: {q}");
            let along = if setup.is_point() { p - setup.light_xyz() } else { setup.light_xyz() };
            prop_assert!((q - p).cross(along).length() <= tolerance * (1.0 + along.length()));
            // The chain's S and (π·L)·I − L·π^T give that point after ÷w.
            let Ok(VertexShadow::OnFloor(by_chain)) = setup.shadow_of(p) else {
                return Err(TestCaseError::fail("the chain gives no shadow"));
            };
            prop_assert!((by_chain - q).length() <= tolerance, "{by_chain} vs {q}");
            let closed = setup.closed_form_matrix().expect("defined") * p.extend(1.0);
            let by_closed = divide_by_w(closed).expect("finite");
            prop_assert!((by_closed - q).length() <= tolerance, "{by_closed} vs {q}");
            // Scaling π changes nothing; S is S_π / (π·L).
            let scaled = Setup { plane: setup.plane * scale, ..setup };
            let (s, s_scaled) = (setup.matrix().expect("defined"), scaled.matrix().expect("defined"));
            prop_assert!(s.abs_diff_eq(s_scaled, 1e-3 * (1.0 + s.abs().to_cols_array().iter().fold(0.0f32, |m, v| m.max(*v)))));
            let ratio = setup.closed_form_matrix().expect("defined") * (1.0 / setup.pi_dot_l());
            prop_assert!(ratio.abs_diff_eq(s, 1e-3 * (1.0 + ratio.abs().to_cols_array().iter().fold(0.0f32, |m, v| m.max(*v)))));
        }

        #[test]
        fn on_the_floor_the_ray_is_the_lecture_s_closed_form(
            lx in -5.0f32..5.0, ly in 0.5f32..10.0, lz in -5.0f32..5.0,
            px in -5.0f32..5.0, fy in 0.0f32..0.95, pz in -5.0f32..5.0,
        ) {
            let light = Vec3::new(lx, ly, lz);
            let p = Vec3::new(px, fy * ly, pz);
            let general = Setup::floor(light).ray_meets_plane(p).expect("below the light");
            let lecture = closed_form(light, p).expect("below the light");
            prop_assert!((general - lecture).length() <= 1e-3 * (1.0 + lecture.length()));
        }
    }
}
