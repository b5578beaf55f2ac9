//! The chunked step: [`LANES`] particles at a time in fixed-size `[f32; LANES]` arrays, so LLVM
//! vectorises the per-lane loops with plain SSE2.
//!
//! The field's on/off tests are hoisted into [`Terms`] and taken once per chunk, never per
//! particle. Each lane calls the very reference formulas of `field.rs` (`Attractor::acceleration`,
//! `swirl`, `Spring::acceleration`, `Ground::apply`) and the integrators repeat the operations of
//! `integrator::advance` in the same order, so a chunk computes bit for bit what the scalar
//! reference computes for each of its particles (tested in `cloud.rs`). Everything works in place:
//! the chunk's positions and velocities are borrowed straight from the cloud's arrays
//! ([`Motion`]), the integrators' intermediate states live in a [`Workspace`] made once per step
//! call, and no chunk-sized value is ever returned or moved.

use glam::Vec3;

use super::field::{swirl, Attractor, Field, Ground, Spring, Vortex, MAX_ATTRACTORS};
use super::integrator::Real;

/// Particles per chunk (64: long enough vector loops to hide the latency of sqrt and division,
/// small enough that a chunk and its scratch stay in L1).
pub const LANES: usize = 64;

/// One number per particle of a chunk.
pub type Lane = [f32; LANES];

/// A read-only vector per lane: its x, y and z lanes.
pub type View<'a> = [&'a Lane; 3];

/// A writable vector per lane.
pub type ViewMut<'a> = [&'a mut Lane; 3];

/// Reads a writable vector.
#[inline]
pub fn read<'a>(vector: &'a ViewMut<'_>) -> View<'a> {
    let [x, y, z] = vector;
    [&**x, &**y, &**z]
}

/// target ← target + source·s, lane by lane.
#[inline]
fn add_scaled(target: &mut ViewMut<'_>, source: View<'_>, s: f32) {
    for (target, source) in target.iter_mut().zip(source) {
        for (t, o) in target.iter_mut().zip(source) {
            *t += *o * s;
        }
    }
}

/// target ← target + source, lane by lane.
#[inline]
fn add(target: &mut ViewMut<'_>, source: View<'_>) {
    for (target, source) in target.iter_mut().zip(source) {
        for (t, o) in target.iter_mut().zip(source) {
            *t += *o;
        }
    }
}

/// target ← base + source·s, lane by lane.
#[inline]
fn set_sum_scaled(target: &mut ViewMut<'_>, base: View<'_>, source: View<'_>, s: f32) {
    for (target, (base, source)) in target.iter_mut().zip(base.into_iter().zip(source)) {
        for (t, (b, o)) in target.iter_mut().zip(base.iter().zip(source)) {
            *t = *b + *o * s;
        }
    }
}

/// target ← source.
#[inline]
fn copy(target: &mut ViewMut<'_>, source: View<'_>) {
    for (target, source) in target.iter_mut().zip(source) {
        **target = *source;
    }
}

/// out ← out + f(lane's vector at `at`), lane by lane.
#[inline]
fn accumulate(out: &mut Lanes3, f: impl Fn(Vec3) -> Vec3, at: View<'_>) {
    let [x, y, z] = at;
    for lane in 0..LANES {
        let a = f(Vec3::new(x[lane], y[lane], z[lane]));
        out.x[lane] += a.x;
        out.y[lane] += a.y;
        out.z[lane] += a.z;
    }
}

/// The three components of a vector for each particle of a chunk, owned.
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

    /// Read-only view.
    #[inline]
    pub fn view(&self) -> View<'_> {
        [&self.x, &self.y, &self.z]
    }

    /// Writable view.
    #[inline]
    pub fn view_mut(&mut self) -> ViewMut<'_> {
        [&mut self.x, &mut self.y, &mut self.z]
    }

    /// The vector of lane `lane` (zero past the end).
    pub fn get(&self, lane: usize) -> Vec3 {
        match (self.x.get(lane), self.y.get(lane), self.z.get(lane)) {
            (Some(&x), Some(&y), Some(&z)) => Vec3::new(x, y, z),
            _ => Vec3::ZERO,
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
    pub fn acceleration(&self, position: View<'_>, velocity: View<'_>, a: &mut Lanes3) {
        let g = self.gravity.unwrap_or(Vec3::ZERO);
        a.x = [g.x; LANES];
        a.y = [g.y; LANES];
        a.z = [g.z; LANES];
        for attractor in self.attractors.iter().take(self.attractor_count) {
            accumulate(a, |x| attractor.acceleration(x), position);
        }
        if let Some(vortex) = self.vortex {
            accumulate(
                a,
                |x| swirl(vortex.center, vortex.axis, vortex.strength, x),
                position,
            );
        }
        if let Some(c) = self.drag {
            accumulate(a, |v| v * -c, velocity);
        }
        if let Some(spring) = self.spring {
            accumulate(a, |x| spring.acceleration(x), position);
        }
    }
}

/// A chunk's positions and velocities, borrowed from the cloud's arrays.
pub struct Motion<'a> {
    /// x, y, z lanes.
    pub position: ViewMut<'a>,
    /// vx, vy, vz lanes.
    pub velocity: ViewMut<'a>,
}

impl Motion<'_> {
    /// The floor, lane by lane.
    #[inline]
    pub fn apply_ground(&mut self, ground: &Ground) {
        for (y, vy) in self.position[1].iter_mut().zip(self.velocity[1].iter_mut()) {
            (*y, *vy) = ground.apply(*y, *vy);
        }
    }

    /// Sets lane `lane` (ignored past the end).
    pub fn set(&mut self, lane: usize, x: Vec3, v: Vec3) {
        for (component, value) in self
            .position
            .iter_mut()
            .chain(self.velocity.iter_mut())
            .zip([x.x, x.y, x.z, v.x, v.y, v.z])
        {
            if let Some(slot) = component.get_mut(lane) {
                *slot = value;
            }
        }
    }
}

/// The integrators' intermediate states for one chunk, made once per step call.
#[derive(Clone, Debug, PartialEq)]
pub struct Workspace {
    /// a(x, v) of Euler, a0 of Verlet, each k of RK4.
    acceleration: Lanes3,
    /// a1 (then a0 + a1) of Verlet, the velocity slope sum of RK4.
    second: Lanes3,
    /// RK4's trial positions x2, x3, x4.
    trial_position: Lanes3,
    /// Verlet's predicted v*, RK4's trial velocities v2, v3, v4.
    trial_velocity: Lanes3,
    /// RK4's position slope sum.
    slope_position: Lanes3,
}

impl Workspace {
    /// All zero.
    pub const ZERO: Self = Self {
        acceleration: Lanes3::ZERO,
        second: Lanes3::ZERO,
        trial_position: Lanes3::ZERO,
        trial_velocity: Lanes3::ZERO,
        slope_position: Lanes3::ZERO,
    };

    /// a = a(x, v); x' = x + v·h; v' = v + a·h.
    #[inline]
    pub fn explicit_euler(&mut self, motion: &mut Motion<'_>, terms: &Terms, h: f32) {
        let a = &mut self.acceleration;
        terms.acceleration(read(&motion.position), read(&motion.velocity), a);
        add_scaled(&mut motion.position, read(&motion.velocity), h);
        add_scaled(&mut motion.velocity, a.view(), h);
    }

    /// v' = v + a(x, v)·h; x' = x + v'·h.
    #[inline]
    pub fn semi_implicit_euler(&mut self, motion: &mut Motion<'_>, terms: &Terms, h: f32) {
        let a = &mut self.acceleration;
        terms.acceleration(read(&motion.position), read(&motion.velocity), a);
        add_scaled(&mut motion.velocity, a.view(), h);
        add_scaled(&mut motion.position, read(&motion.velocity), h);
    }

    /// a0 = a(x, v); x' = x + v·h + a0·(½·h·h); v* = v + a0·h; v' = v + (a0 + a(x', v*))·(½·h).
    #[inline]
    pub fn velocity_verlet(&mut self, motion: &mut Motion<'_>, terms: &Terms, h: f32) {
        let Self {
            acceleration: a0,
            second: a1,
            trial_velocity: predicted,
            ..
        } = self;
        terms.acceleration(read(&motion.position), read(&motion.velocity), a0);
        add_scaled(&mut motion.position, read(&motion.velocity), h);
        add_scaled(&mut motion.position, a0.view(), 0.5 * h * h);
        set_sum_scaled(
            &mut predicted.view_mut(),
            read(&motion.velocity),
            a0.view(),
            h,
        );
        terms.acceleration(read(&motion.position), predicted.view(), a1);
        // a1 ← a1 + a0 (IEEE addition commutes exactly, so this is the reference's a0 + a1).
        add(&mut a1.view_mut(), a0.view());
        add_scaled(&mut motion.velocity, a1.view(), 0.5 * h);
    }

    /// Classical RK4 on (x, v), as in `integrator::advance`: the slopes are summed as they come,
    /// ((v + v2·2) + v3·2) + v4 and ((k1 + k2·2) + k3·2) + k4.
    #[inline]
    pub fn rk4(&mut self, motion: &mut Motion<'_>, terms: &Terms, h: f32) {
        let Self {
            acceleration: k,
            second: slope_velocity,
            trial_position: x,
            trial_velocity: v,
            slope_position,
        } = self;
        let (position, velocity) = (read(&motion.position), read(&motion.velocity));
        let half = 0.5 * h;
        terms.acceleration(position, velocity, k);
        copy(&mut slope_position.view_mut(), velocity);
        *slope_velocity = *k;
        set_sum_scaled(&mut x.view_mut(), position, velocity, half);
        set_sum_scaled(&mut v.view_mut(), velocity, k.view(), half);
        terms.acceleration(x.view(), v.view(), k);
        add_scaled(&mut slope_position.view_mut(), v.view(), 2.0);
        add_scaled(&mut slope_velocity.view_mut(), k.view(), 2.0);
        set_sum_scaled(&mut x.view_mut(), position, v.view(), half);
        set_sum_scaled(&mut v.view_mut(), velocity, k.view(), half);
        terms.acceleration(x.view(), v.view(), k);
        add_scaled(&mut slope_position.view_mut(), v.view(), 2.0);
        add_scaled(&mut slope_velocity.view_mut(), k.view(), 2.0);
        set_sum_scaled(&mut x.view_mut(), position, v.view(), h);
        set_sum_scaled(&mut v.view_mut(), velocity, k.view(), h);
        terms.acceleration(x.view(), v.view(), k);
        add(&mut slope_position.view_mut(), v.view());
        add(&mut slope_velocity.view_mut(), k.view());
        let weight = h * <f32 as Real>::SIXTH;
        add_scaled(&mut motion.position, slope_position.view(), weight);
        add_scaled(&mut motion.velocity, slope_velocity.view(), weight);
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
        terms.acceleration(position.view(), velocity.view(), &mut a);
        for lane in 0..LANES {
            let expected = field.acceleration(position.get(lane), velocity.get(lane));
            assert_eq!(
                a.get(lane).to_array().map(f32::to_bits),
                expected.to_array().map(f32::to_bits)
            );
        }
    }

    #[test]
    fn lane_access_ignores_lanes_past_the_end() {
        let (mut position, mut velocity) = (Lanes3::ZERO, Lanes3::ZERO);
        let mut motion = Motion {
            position: position.view_mut(),
            velocity: velocity.view_mut(),
        };
        motion.set(LANES, Vec3::ONE, Vec3::ONE);
        motion.set(1, Vec3::ONE, Vec3::X);
        assert_eq!((position.get(1), velocity.get(1)), (Vec3::ONE, Vec3::X));
        assert_eq!(position.get(LANES + 3), Vec3::ZERO);
        assert_eq!(position.get(0), Vec3::ZERO);
    }
}
