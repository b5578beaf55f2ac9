//! The four integrators and their reference step for one particle.
//!
//! [`advance`] is written once, generic over the number type, so the same formulas run in f32
//! (the reference that `Cloud::step` must equal bit for bit) and in f64 (the tests that measure
//! convergence orders, where f32 round-off would hide RK4's fourth order).

use std::ops::{Add, Mul};

use glam::Vec3;

use super::field::Field;

/// A method that advances (x, v) by one step h.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Integrator {
    /// x ← x + h·v, v ← v + h·a(x, v): first order, gains energy on an orbit.
    ExplicitEuler,
    /// v ← v + h·a(x, v), x ← x + h·v: first order, symplectic (bounded energy error).
    SemiImplicitEuler,
    /// Velocity Verlet with a velocity predictor for velocity-dependent forces: second order.
    VelocityVerlet,
    /// Classical fourth-order Runge–Kutta on (x, v).
    Rk4,
}

impl Integrator {
    /// Every integrator, in the order the lesson lists them.
    pub const ALL: [Self; 4] = [
        Self::ExplicitEuler,
        Self::SemiImplicitEuler,
        Self::VelocityVerlet,
        Self::Rk4,
    ];

    /// The stable link key.
    pub const fn code(self) -> &'static str {
        match self {
            Self::ExplicitEuler => "euler",
            Self::SemiImplicitEuler => "symplectic",
            Self::VelocityVerlet => "verlet",
            Self::Rk4 => "rk4",
        }
    }

    /// The integrator with this link key.
    pub fn from_code(code: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|integrator| integrator.code() == code)
    }

    /// Global order of accuracy: halving h divides the error by 2^order.
    pub const fn order(self) -> u32 {
        match self {
            Self::ExplicitEuler | Self::SemiImplicitEuler => 1,
            Self::VelocityVerlet => 2,
            Self::Rk4 => 4,
        }
    }

    /// How many times one step evaluates the acceleration.
    pub const fn evaluations(self) -> u32 {
        match self {
            Self::ExplicitEuler | Self::SemiImplicitEuler => 1,
            Self::VelocityVerlet => 2,
            Self::Rk4 => 4,
        }
    }
}

/// A number type the integrators run in, with the constants they use.
pub trait Real: Copy + Add<Output = Self> + Mul<Output = Self> {
    /// 1/2.
    const HALF: Self;
    /// 2.
    const TWO: Self;
    /// 1/6 (RK4's weight), rounded to this type.
    const SIXTH: Self;
}

impl Real for f32 {
    const HALF: Self = 0.5;
    const TWO: Self = 2.0;
    const SIXTH: Self = 1.0 / 6.0;
}

impl Real for f64 {
    const HALF: Self = 0.5;
    const TWO: Self = 2.0;
    const SIXTH: Self = 1.0 / 6.0;
}

/// One step of `integrator` from (x, v) with step h and acceleration a(x, v), without the ground.
///
/// The order of operations here is the contract that `kernel.rs` and `step.wgsl` follow:
/// - explicit Euler: a = a(x, v); x' = x + v·h; v' = v + a·h
/// - semi-implicit Euler: v' = v + a(x, v)·h; x' = x + v'·h
/// - velocity Verlet: a0 = a(x, v); x' = x + v·h + a0·(½·h·h); v* = v + a0·h; a1 = a(x', v*);
///   v' = v + (a0 + a1)·(½·h)
/// - RK4: with g = ½·h, x2 = x + v·g, v2 = v + a(x, v)·g, x3 = x + v2·g, v3 = v + a(x2, v2)·g,
///   x4 = x + v3·h, v4 = v + a(x3, v3)·h; x' = x + (v + v2·2 + v3·2 + v4)·(h·⅙),
///   v' = v + (k1 + k2·2 + k3·2 + k4)·(h·⅙) with k1..k4 the four accelerations.
#[inline]
pub fn advance<S, V>(
    integrator: Integrator,
    h: S,
    x: V,
    v: V,
    acceleration: impl Fn(V, V) -> V,
) -> (V, V)
where
    S: Real,
    V: Copy + Add<Output = V> + Mul<S, Output = V>,
{
    match integrator {
        Integrator::ExplicitEuler => {
            let a = acceleration(x, v);
            (x + v * h, v + a * h)
        }
        Integrator::SemiImplicitEuler => {
            let v1 = v + acceleration(x, v) * h;
            (x + v1 * h, v1)
        }
        Integrator::VelocityVerlet => {
            let a0 = acceleration(x, v);
            let x1 = x + v * h + a0 * (S::HALF * h * h);
            let predicted = v + a0 * h;
            let a1 = acceleration(x1, predicted);
            (x1, v + (a0 + a1) * (S::HALF * h))
        }
        Integrator::Rk4 => {
            let half = S::HALF * h;
            let k1 = acceleration(x, v);
            let (x2, v2) = (x + v * half, v + k1 * half);
            let k2 = acceleration(x2, v2);
            let (x3, v3) = (x + v2 * half, v + k2 * half);
            let k3 = acceleration(x3, v3);
            let (x4, v4) = (x + v3 * h, v + k3 * h);
            let k4 = acceleration(x4, v4);
            let weight = h * S::SIXTH;
            (
                x + (v + v2 * S::TWO + v3 * S::TWO + v4) * weight,
                v + (k1 + k2 * S::TWO + k3 * S::TWO + k4) * weight,
            )
        }
    }
}

/// The reference step of one particle in `field`: [`advance`] in f32, then the ground. This is
/// exactly what `Cloud::step` does to each particle (apart from ageing and respawning).
pub fn step_reference(
    field: &Field,
    integrator: Integrator,
    dt: f32,
    x: Vec3,
    v: Vec3,
) -> (Vec3, Vec3) {
    let (mut x, mut v) = advance(integrator, dt, x, v, |x, v| field.acceleration(x, v));
    if let Some(ground) = field.ground {
        (x.y, v.y) = ground.apply(x.y, v.y);
    }
    (x, v)
}

#[cfg(test)]
mod tests {
    use glam::DVec3;

    use super::super::field::Spring;
    use super::*;

    #[test]
    fn codes_round_trip_and_unknown_codes_are_none() {
        for integrator in Integrator::ALL {
            assert_eq!(Integrator::from_code(integrator.code()), Some(integrator));
        }
        assert_eq!(Integrator::from_code("leapfrog"), None);
    }

    #[test]
    fn sixth_is_the_nearest_f32_and_the_literal_in_the_shader() {
        assert_eq!(<f32 as Real>::SIXTH, 0.166_666_67);
        assert_eq!(<f32 as Real>::SIXTH.to_bits(), 0x3E2A_AAAB);
    }

    /// |x(t) − cos 2t| at t = 2 for x'' = −4x, x(0) = 1, v(0) = 0, in f64.
    fn harmonic_error(integrator: Integrator, steps: u32) -> f64 {
        let h = 2.0 / f64::from(steps);
        let (mut x, mut v) = (DVec3::X, DVec3::ZERO);
        for _ in 0..steps {
            (x, v) = advance(integrator, h, x, v, |x, _| x * -4.0);
        }
        (x.x - 4.0_f64.cos()).abs()
    }

    #[test]
    fn halving_the_step_divides_the_error_by_two_to_the_order() {
        // Explicit and semi-implicit Euler are both first order (ratio 2), Verlet second (4),
        // RK4 fourth (16); measured between 400 and 800 steps to t = 2.
        let bands = [
            (Integrator::ExplicitEuler, 1.8, 2.2),
            (Integrator::SemiImplicitEuler, 1.8, 2.2),
            (Integrator::VelocityVerlet, 3.6, 4.4),
            (Integrator::Rk4, 13.0, 19.0),
        ];
        for (integrator, low, high) in bands {
            let ratio = harmonic_error(integrator, 400) / harmonic_error(integrator, 800);
            assert!(
                (low..=high).contains(&ratio),
                "{integrator:?}: ratio {ratio}"
            );
            assert!(
                (ratio.log2().round() as u32) == integrator.order(),
                "{integrator:?}"
            );
        }
    }

    #[test]
    fn the_f32_reference_converges_too_where_round_off_allows() {
        let field = Field {
            spring: Some(Spring {
                anchor: Vec3::ZERO,
                stiffness: 4.0,
            }),
            ..Field::default()
        };
        let error = |integrator, steps: u32| {
            let h = 2.0 / steps as f32;
            let (mut x, mut v) = (Vec3::X, Vec3::ZERO);
            for _ in 0..steps {
                (x, v) = step_reference(&field, integrator, h, x, v);
            }
            f64::from((x.x - 4.0_f32.cos()).abs())
        };
        let ratio = error(Integrator::VelocityVerlet, 200) / error(Integrator::VelocityVerlet, 400);
        assert!((3.6..=4.4).contains(&ratio), "ratio {ratio}");
        assert!(error(Integrator::Rk4, 200) < 1e-5);
    }

    #[test]
    fn zero_step_changes_nothing() {
        let field = Field {
            spring: Some(Spring {
                anchor: Vec3::ZERO,
                stiffness: 4.0,
            }),
            drag: Some(0.3),
            ..Field::default()
        };
        let (x, v) = (Vec3::new(1.0, -2.0, 3.0), Vec3::new(0.5, 0.25, -1.0));
        for integrator in Integrator::ALL {
            assert_eq!(
                step_reference(&field, integrator, 0.0, x, v),
                (x, v),
                "{integrator:?}"
            );
        }
    }
}
