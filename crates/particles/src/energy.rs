//! Energy bookkeeping and the runaway check of a cloud.

use super::cloud::Cloud;
use super::field::Field;

/// |x| or |v| beyond this is a runaway: the step has blown up even if the numbers are finite.
pub const RUNAWAY_LIMIT: f32 = 1e6;

/// Mean energy per particle (unit mass), summed in f64.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Energy {
    /// ½|v|².
    pub kinetic: f64,
    /// The field's potential (conservative terms only).
    pub potential: f64,
    /// kinetic + potential.
    pub total: f64,
}

/// Whether the cloud is still a sane simulation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Health {
    /// Every particle finite and within [`RUNAWAY_LIMIT`].
    Ok,
    /// This particle (the first bad one) has a NaN or infinite coordinate.
    NonFinite {
        /// Its index.
        index: usize,
    },
    /// This particle (the first bad one) is finite but beyond [`RUNAWAY_LIMIT`].
    Runaway {
        /// Its index.
        index: usize,
    },
}

/// The mean energy of the first min(len, `sample`) particles; all zero when that is none.
pub fn mean_energy(cloud: &Cloud, field: &Field, sample: usize) -> Energy {
    let count = cloud.len().min(sample);
    if count == 0 {
        return Energy::default();
    }
    let (mut kinetic, mut potential) = (0.0_f64, 0.0_f64);
    for index in 0..count {
        if let (Some(x), Some(v)) = (cloud.position(index), cloud.velocity(index)) {
            kinetic += 0.5 * v.as_dvec3().length_squared();
            potential += f64::from(field.potential(x));
        }
    }
    let count = count as f64;
    let (kinetic, potential) = (kinetic / count, potential / count);
    Energy {
        kinetic,
        potential,
        total: kinetic + potential,
    }
}

/// The first particle that is not finite or has run away, if any.
pub fn check(cloud: &Cloud) -> Health {
    let limit_squared = RUNAWAY_LIMIT * RUNAWAY_LIMIT;
    for index in 0..cloud.len() {
        let (Some(x), Some(v)) = (cloud.position(index), cloud.velocity(index)) else {
            break;
        };
        if !(x.is_finite() && v.is_finite()) {
            return Health::NonFinite { index };
        }
        if x.length_squared() > limit_squared || v.length_squared() > limit_squared {
            return Health::Runaway { index };
        }
    }
    Health::Ok
}

#[cfg(test)]
mod tests {
    use glam::Vec3;

    use super::super::field::Spring;
    use super::super::integrator::Integrator;
    use super::*;

    fn spring(stiffness: f32) -> Field {
        Field {
            spring: Some(Spring {
                anchor: Vec3::ZERO,
                stiffness,
            }),
            ..Field::default()
        }
    }

    #[test]
    fn mean_energy_of_known_states() {
        let cloud = Cloud::from_states(&[
            (Vec3::X, Vec3::ZERO),
            (Vec3::ZERO, Vec3::Y * 2.0),
            (Vec3::X * 9.0, Vec3::ZERO),
        ]);
        let energy = mean_energy(&cloud, &spring(4.0), 2);
        assert_eq!(
            energy,
            Energy {
                kinetic: 1.0,
                potential: 1.0,
                total: 2.0
            }
        );
        assert_eq!(mean_energy(&cloud, &spring(4.0), 0), Energy::default());
        assert_eq!(
            mean_energy(&Cloud::default(), &spring(4.0), 10),
            Energy::default()
        );
    }

    #[test]
    fn symplectic_energy_stays_bounded_while_explicit_euler_gains_the_predicted_factor() {
        // x'' = −4x, h = 0.01, 10⁵ steps. Explicit Euler multiplies the energy by exactly
        // 1 + k·h² each step, so ln(E_N / E_0) = N·ln(1 + k·h²) ≈ 40 (a factor ≈ 2.3·10¹⁷).
        let field = spring(4.0);
        let (h, steps) = (0.01_f32, 100_000_u32);
        let start = Cloud::from_states(&[(Vec3::X, Vec3::ZERO)]);
        let initial = mean_energy(&start, &field, 1).total;

        let mut euler = start.clone();
        euler.step(&field, Integrator::ExplicitEuler, h, steps);
        let growth = (mean_energy(&euler, &field, 1).total / initial).ln();
        let predicted = f64::from(steps) * (1.0 + 4.0 * f64::from(h) * f64::from(h)).ln();
        assert!(
            (growth / predicted - 1.0).abs() < 0.01,
            "growth {growth} vs {predicted}"
        );

        let mut symplectic = start;
        let mut worst = 0.0_f64;
        for _ in 0..steps {
            symplectic.step(&field, Integrator::SemiImplicitEuler, h, 1);
            let drift = (mean_energy(&symplectic, &field, 1).total / initial - 1.0).abs();
            worst = worst.max(drift);
        }
        // The energy error oscillates with relative amplitude about ω·h = 0.02, and never grows.
        assert!(worst < 0.03, "worst drift {worst}");
    }

    #[test]
    fn huge_step_on_a_stiff_spring_is_caught() {
        let mut cloud = Cloud::from_states(&[(Vec3::X, Vec3::ZERO); 3]);
        assert_eq!(check(&cloud), Health::Ok);
        cloud.step(&spring(1e4), Integrator::ExplicitEuler, 1.0, 4);
        assert!(
            matches!(check(&cloud), Health::Runaway { index: 0 }),
            "{:?}",
            check(&cloud)
        );
        cloud.step(&spring(1e4), Integrator::ExplicitEuler, 1.0, 40);
        assert!(
            matches!(check(&cloud), Health::NonFinite { index: 0 }),
            "{:?}",
            check(&cloud)
        );
    }

    #[test]
    fn check_names_the_first_bad_particle() {
        let mut cloud = Cloud::from_states(&[(Vec3::ZERO, Vec3::ZERO); 4]);
        cloud.vx[2] = f32::NAN;
        cloud.x[1] = 2e6;
        assert_eq!(check(&cloud), Health::Runaway { index: 1 });
        cloud.x[1] = 0.0;
        assert_eq!(check(&cloud), Health::NonFinite { index: 2 });
    }
}
