//! The chunked step: [`LANES`] particles at a time in fixed-size `[f32; LANES]` arrays, so LLVM
//! vectorises the per-lane loops with plain SSE2.
//!
//! The field's on/off tests are hoisted into [`Terms`] and taken once per chunk, never per
//! particle. Each lane calls the very reference formulas of `field.rs` (`Attractor::acceleration`,
//! `swirl`, `Spring::acceleration`, `Ground::apply`) and the integrators repeat the operations of
//! `integrator::advance` in the same order, so a chunk computes bit for bit what the scalar
//! reference computes for each of its particles (tested in `cloud.rs`). Everything works in place
//! in a [`Workspace`] made once per step call: no chunk-sized value is ever returned or moved.

use glam::Vec3;

use super::field::{Attractor, Field, Ground, Spring, Vortex, MAX_ATTRACTORS};
use super::integrator::{Integrator, Real};

/// Particles per chunk (64: long enough vector loops to hide sqrt and division latency, small
/// enough that a chunk and its scratch stay in L1).
pub const LANES: usize = 128;

/// One number per particle of a chunk.
pub type Lane = [f32; LANES];

/// The three components of a vector for each particle of a chunk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lanes3 {
    /// x components.
    pub x: Lane,
    /// y components.
    pub y: Lane,
    /// z components.
    pub z: Lane,
}

impl Lanes3 {
    /// All zero.
    pub const ZERO: Self = Self {
        x: [0.0; LANES],
        y: [0.0; LANES],
        z: [0.0; LANES],
    };

    /// The vector of lane `lane` (zero past the end).
    pub fn get(&self, lane: usize) -> Vec3 {
        match (self.x.get(lane), self.y.get(lane), self.z.get(lane)) {
            (Some(&x), Some(&y), Some(&z)) => Vec3::new(x, y, z),
            _ => Vec3::ZERO,
        }
    }

    /// Sets lane `lane` (ignored past the end).
    pub fn set(&mut self, lane: usize, value: Vec3) {
        if let (Some(x), Some(y), Some(z)) = (
            self.x.get_mut(lane),
            self.y.get_mut(lane),
            self.z.get_mut(lane),
        ) {
            (*x, *y, *z) = (value.x, value.y, value.z);
        }
    }

    /// Adds `f(lane's vector)` to every lane.
    #[inline]
    fn accumulate(&mut self, f: impl Fn(Vec3) -> Vec3, at: &Self) {
        for lane in 0..LANES {
            let a = f(Vec3::new(at.x[lane], at.y[lane], at.z[lane]));
            self.x[lane] += a.x;
            self.y[lane] += a.y;
            self.z[lane] += a.z;
        }
    }

    /// self ← self + other·s, lane by lane.
    #[inline]
    fn add_scaled(&mut self, other: &Self, s: f32) {
        for (target, source) in [
            (&mut self.x, &other.x),
            (&mut self.y, &other.y),
            (&mut self.z, &other.z),
        ] {
            for (t, o) in target.iter_mut().zip(source) {
                *t += *o * s;
            }
        }
    }

    /// self ← self + other, lane by lane.
    #[inline]
    fn add(&mut self, other: &Self) {
        for (target, source) in [
            (&mut self.x, &other.x),
            (&mut self.y, &other.y),
            (&mut self.z, &other.z),
        ] {
            for (t, o) in target.iter_mut().zip(source) {
                *t += *o;
            }
        }
    }

    /// self ← base + other·s, lane by lane.
    #[inline]
    fn set_sum_scaled(&mut self, base: &Self, other: &Self, s: f32) {
        for (target, (b, source)) in [
            (&mut self.x, (&base.x, &other.x)),
            (&mut self.y, (&base.y, &other.y)),
            (&mut self.z, (&base.z, &other.z)),
        ] {
            for (t, (b, o)) in target.iter_mut().zip(b.iter().zip(source)) {
                *t = *b + *o * s;
            }
        }
    }
}

/// The field with its on/off decisions made once per step call: `Copy`, no allocation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Terms {
    gravity: Option<Vec3>,
    attractors: [Attractor; MAX_ATTRACTORS],
    attractor_count: usize,
    /// The vortex with its axis already normalised.
    vortex: Option<Vortex>,
    drag: Option<f32>,
    spring: Option<Spring>,
}

impl Terms {
    /// The terms of `field` (its first [`MAX_ATTRACTORS`] attractors).
    pub fn new(field: &Field) -> Self {
        let none = Attractor {
            position: Vec3::ZERO,
            strength: 0.0,
            softening: 0.0,
        };
        let mut attractors = [none; MAX_ATTRACTORS];
        let mut attractor_count = 0;
        for (slot, attractor) in attractors.iter_mut().zip(field.active_attractors()) {
            *slot = *attractor;
            attractor_count += 1;
        }
        Self {
            gravity: field.gravity,
            attractors,
            attractor_count,
            vortex: field.vortex.map(|vortex| Vortex {
                axis: vortex.unit_axis(),
                ..vortex
            }),
            drag: field.drag,
            spring: field.spring,
        }
    }

    /// The acceleration of every lane, term by term in the reference order (gravity or zero,
    /// then attractors, vortex, drag, spring).
    #[inline]
    pub fn acceleration(&self, position: &Lanes3, velocity: &Lanes3, a: &mut Lanes3) {
        let g = self.gravity.unwrap_or(Vec3::ZERO);
        a.x = [g.x; LANES];
        a.y = [g.y; LANES];
        a.z = [g.z; LANES];
        for attractor in self.attractors.iter().take(self.attractor_count) {
            a.accumulate(|x| attractor.acceleration(x), position);
        }
        if let Some(vortex) = self.vortex {
            a.accumulate(
                |x| super::field::swirl(vortex.center, vortex.axis, vortex.strength, x),
                position,
            );
        }
        if let Some(c) = self.drag {
            a.accumulate(|v| v * -c, velocity);
        }
        if let Some(spring) = self.spring {
            a.accumulate(|x| spring.acceleration(x), position);
        }
    }
}

/// Positions and velocities of one chunk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion {
    /// x, y, z per lane.
    pub position: Lanes3,
    /// vx, vy, vz per lane.
    pub velocity: Lanes3,
}

impl Motion {
    /// The floor, lane by lane.
    #[inline]
    pub fn apply_ground(&mut self, ground: &Ground) {
        for (y, vy) in self.position.y.iter_mut().zip(self.velocity.y.iter_mut()) {
            (*y, *vy) = ground.apply(*y, *vy);
        }
    }
}

/// A chunk's motion and the scratch lanes of the integrators, made once per step call.
#[derive(Clone, Debug, PartialEq)]
pub struct Workspace {
    /// The chunk being advanced.
    pub motion: Motion,
    acceleration: Lanes3,
    second: Lanes3,
    trial_position: Lanes3,
    trial_velocity: Lanes3,
    slope_position: Lanes3,
}

impl Workspace {
    /// All zero.
    pub const ZERO: Self = Self {
        motion: Motion {
            position: Lanes3::ZERO,
            velocity: Lanes3::ZERO,
        },
        acceleration: Lanes3::ZERO,
        second: Lanes3::ZERO,
        trial_position: Lanes3::ZERO,
        trial_velocity: Lanes3::ZERO,
        slope_position: Lanes3::ZERO,
    };

    /// One step of `integrator` for every lane of `motion` (without the ground).
    #[inline]
    pub fn advance(&mut self, terms: &Terms, integrator: Integrator, h: f32) {
        match integrator {
            Integrator::ExplicitEuler => self.explicit_euler(terms, h),
            Integrator::SemiImplicitEuler => self.semi_implicit_euler(terms, h),
            Integrator::VelocityVerlet => self.velocity_verlet(terms, h),
            Integrator::Rk4 => self.rk4(terms, h),
        }
    }

    /// a = a(x, v); x' = x + v·h; v' = v + a·h.
    #[inline]
    pub fn explicit_euler(&mut self, terms: &Terms, h: f32) {
        let Self {
            motion,
            acceleration,
            ..
        } = self;
        terms.acceleration(&motion.position, &motion.velocity, acceleration);
        motion.position.add_scaled(&motion.velocity, h);
        motion.velocity.add_scaled(acceleration, h);
    }

    /// v' = v + a(x, v)·h; x' = x + v'·h.
    #[inline]
    pub fn semi_implicit_euler(&mut self, terms: &Terms, h: f32) {
        let Self {
            motion,
            acceleration,
            ..
        } = self;
        terms.acceleration(&motion.position, &motion.velocity, acceleration);
        motion.velocity.add_scaled(acceleration, h);
        motion.position.add_scaled(&motion.velocity, h);
    }

    /// a0 = a(x, v); x' = x + v·h + a0·(½·h·h); v* = v + a0·h; v' = v + (a0 + a(x', v*))·(½·h).
    #[inline]
    pub fn velocity_verlet(&mut self, terms: &Terms, h: f32) {
        let Self {
            motion,
            acceleration: a0,
            second: a1,
            trial_velocity: predicted,
            ..
        } = self;
        terms.acceleration(&motion.position, &motion.velocity, a0);
        motion.position.add_scaled(&motion.velocity, h);
        motion.position.add_scaled(a0, 0.5 * h * h);
        predicted.set_sum_scaled(&motion.velocity, a0, h);
        terms.acceleration(&motion.position, predicted, a1);
        // a1 ← a0 + a1 (the sum in that order), then v' = v + (a0 + a1)·(½·h).
        for (sum, first) in [(&mut a1.x, &a0.x), (&mut a1.y, &a0.y), (&mut a1.z, &a0.z)] {
            for (s, f) in sum.iter_mut().zip(first) {
                *s = *f + *s;
            }
        }
        motion.velocity.add_scaled(a1, 0.5 * h);
    }

    /// Classical RK4 on (x, v), as in `integrator::advance`: the slopes are summed as they come,
    /// ((v + v2·2) + v3·2) + v4 and ((k1 + k2·2) + k3·2) + k4.
    #[inline]
    pub fn rk4(&mut self, terms: &Terms, h: f32) {
        let Self {
            motion,
            acceleration: k,
            second: slope_velocity,
            trial_position: x,
            trial_velocity: v,
            slope_position,
        } = self;
        let half = 0.5 * h;
        terms.acceleration(&motion.position, &motion.velocity, k);
        *slope_position = motion.velocity;
        *slope_velocity = *k;
        x.set_sum_scaled(&motion.position, &motion.velocity, half);
        v.set_sum_scaled(&motion.velocity, k, half);
        terms.acceleration(x, v, k);
        slope_position.add_scaled(v, 2.0);
        slope_velocity.add_scaled(k, 2.0);
        x.set_sum_scaled(&motion.position, v, half);
        v.set_sum_scaled(&motion.velocity, k, half);
        terms.acceleration(x, v, k);
        slope_position.add_scaled(v, 2.0);
        slope_velocity.add_scaled(k, 2.0);
        x.set_sum_scaled(&motion.position, v, h);
        v.set_sum_scaled(&motion.velocity, k, h);
        terms.acceleration(x, v, k);
        slope_position.add(v);
        slope_velocity.add(k);
        let weight = h * <f32 as Real>::SIXTH;
        motion.position.add_scaled(slope_position, weight);
        motion.velocity.add_scaled(slope_velocity, weight);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample_field() -> Field {
        Field {
            gravity: Some(Vec3::new(0.0, -9.8, 0.0)),
            attractors: vec![
                Attractor {
                    position: Vec3::new(1.0, 0.0, 0.0),
                    strength: 2.0,
                    softening: 0.2,
                },
                Attractor {
                    position: Vec3::new(-1.0, 0.5, 0.0),
                    strength: -1.0,
                    softening: 0.0,
                },
            ],
            vortex: Some(Vortex {
                center: Vec3::ZERO,
                axis: Vec3::new(0.0, 2.0, 1.0),
                strength: 1.5,
            }),
            drag: Some(0.3),
            spring: Some(Spring {
                anchor: Vec3::new(0.0, 1.0, 0.0),
                stiffness: 3.0,
            }),
            ground: Some(Ground {
                height: -0.5,
                restitution: 0.7,
            }),
        }
    }

    fn sample_lanes(offset: f32) -> Lanes3 {
        Lanes3 {
            x: std::array::from_fn(|i| (i as f32 * 0.37 + offset).sin()),
            y: std::array::from_fn(|i| (i as f32 * 0.53 - offset).cos()),
            z: std::array::from_fn(|i| (i as f32 * 0.11 + 2.0 * offset).sin() - 0.2),
        }
    }

    #[test]
    fn lane_acceleration_is_the_reference_acceleration_bit_for_bit() {
        let field = sample_field();
        let terms = Terms::new(&field);
        let (position, velocity) = (sample_lanes(0.1), sample_lanes(0.7));
        let mut a = Lanes3::ZERO;
        terms.acceleration(&position, &velocity, &mut a);
        for lane in 0..LANES {
            let expected = field.acceleration(position.get(lane), velocity.get(lane));
            assert_eq!(
                a.get(lane).to_array().map(f32::to_bits),
                expected.to_array().map(f32::to_bits)
            );
        }
    }

    #[test]
    fn lane_getters_ignore_lanes_past_the_end() {
        let mut lanes = Lanes3::ZERO;
        lanes.set(LANES, Vec3::ONE);
        assert_eq!(lanes, Lanes3::ZERO);
        assert_eq!(lanes.get(LANES + 3), Vec3::ZERO);
    }
}
