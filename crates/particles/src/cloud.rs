//! The particles, as a structure of arrays, and their in-place step.
//!
//! `step` walks the cloud in chunks of `kernel::LANES` particles, borrowed straight from the
//! arrays (the last, partial chunk is copied into zero-padded lanes that are computed but never
//! stored), and runs all the requested steps on one chunk before the next: no allocation, no
//! per-particle dispatch, one monomorphised loop per integrator. Particles are independent, so the
//! result does not depend on how the chunks fall.

use glam::Vec3;

use super::emitter::{Emitter, DRAW_AGE};
use super::field::{Field, Ground};
use super::integrator::Integrator;
use super::kernel::{Lane, Motion, Terms, Workspace, LANES};
use super::random::uniform;

/// Particles as parallel arrays. Its length is the shortest of the arrays (they are normally
/// equal); an emitter with a positive lifetime makes old particles respawn.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Cloud {
    /// Positions, x.
    pub x: Vec<f32>,
    /// Positions, y.
    pub y: Vec<f32>,
    /// Positions, z.
    pub z: Vec<f32>,
    /// Velocities, x.
    pub vx: Vec<f32>,
    /// Velocities, y.
    pub vy: Vec<f32>,
    /// Velocities, z.
    pub vz: Vec<f32>,
    /// Time since birth (or since the last respawn).
    pub age: Vec<f32>,
    /// How many times each particle has respawned: the generation its next draw uses.
    pub generation: Vec<u32>,
    /// Where respawned particles come from (none: they live forever).
    pub emitter: Option<Emitter>,
    /// The seed of every draw.
    pub seed: u32,
}

impl Cloud {
    /// `count` particles from `emitter`, generation 0, with ages staggered over the lifetime
    /// (age = lifetime·u, 0 when the lifetime is 0) so that respawns spread out.
    pub fn emit(emitter: &Emitter, seed: u32, count: usize) -> Self {
        let mut cloud = Self {
            emitter: Some(*emitter),
            seed,
            ..Self::default()
        };
        cloud.reserve(count);
        for index in 0..count {
            let index = index as u32;
            let (x, v) = emitter.spawn(seed, index, 0);
            let age = if emitter.respawns() {
                emitter.lifetime * uniform(seed, index, 0, DRAW_AGE)
            } else {
                0.0
            };
            cloud.push(x, v, age, 0);
        }
        cloud
    }

    /// Particles at the given states, age 0, with no emitter.
    pub fn from_states(states: &[(Vec3, Vec3)]) -> Self {
        let mut cloud = Self::default();
        cloud.reserve(states.len());
        for &(x, v) in states {
            cloud.push(x, v, 0.0, 0);
        }
        cloud
    }

    fn reserve(&mut self, count: usize) {
        for array in [
            &mut self.x,
            &mut self.y,
            &mut self.z,
            &mut self.vx,
            &mut self.vy,
            &mut self.vz,
            &mut self.age,
        ] {
            array.reserve(count);
        }
        self.generation.reserve(count);
    }

    /// Appends one particle.
    pub fn push(&mut self, x: Vec3, v: Vec3, age: f32, generation: u32) {
        self.x.push(x.x);
        self.y.push(x.y);
        self.z.push(x.z);
        self.vx.push(v.x);
        self.vy.push(v.y);
        self.vz.push(v.z);
        self.age.push(age);
        self.generation.push(generation);
    }

    /// The number of particles: the shortest array's length.
    pub fn len(&self) -> usize {
        [
            &self.x, &self.y, &self.z, &self.vx, &self.vy, &self.vz, &self.age,
        ]
        .into_iter()
        .map(Vec::len)
        .fold(self.generation.len(), usize::min)
    }

    /// Whether there are no particles.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Position of particle `index` (none past the end).
    pub fn position(&self, index: usize) -> Option<Vec3> {
        Some(Vec3::new(
            *self.x.get(index)?,
            *self.y.get(index)?,
            *self.z.get(index)?,
        ))
    }

    /// Velocity of particle `index` (none past the end).
    pub fn velocity(&self, index: usize) -> Option<Vec3> {
        Some(Vec3::new(
            *self.vx.get(index)?,
            *self.vy.get(index)?,
            *self.vz.get(index)?,
        ))
    }

    /// Sets the state of particle `index`; false (and nothing changed) past the end.
    pub fn set(&mut self, index: usize, x: Vec3, v: Vec3) -> bool {
        if index >= self.len() {
            return false;
        }
        for (array, value) in [
            (&mut self.x, x.x),
            (&mut self.y, x.y),
            (&mut self.z, x.z),
            (&mut self.vx, v.x),
            (&mut self.vy, v.y),
            (&mut self.vz, v.z),
        ] {
            if let Some(slot) = array.get_mut(index) {
                *slot = value;
            }
        }
        true
    }

    /// Advances every particle `steps` times by `dt` in `field` with `integrator`: the motion,
    /// then the ground, then age += dt and, with a respawning emitter, a respawn of each particle
    /// whose age reached the lifetime (generation + 1, a fresh spawn, age 0). A zero, infinite or
    /// NaN `dt` is a pause and changes nothing.
    pub fn step(&mut self, field: &Field, integrator: Integrator, dt: f32, steps: u32) {
        if steps == 0 || dt == 0.0 || !dt.is_finite() {
            return;
        }
        let run = Run {
            terms: Terms::new(field),
            dt,
            steps,
            ground: field.ground,
            respawn: self.emitter.filter(Emitter::respawns),
            seed: self.seed,
        };
        // One monomorphised loop per integrator: the match is taken once per call.
        match integrator {
            Integrator::ExplicitEuler => self.run(&run, Workspace::explicit_euler),
            Integrator::SemiImplicitEuler => self.run(&run, Workspace::semi_implicit_euler),
            Integrator::VelocityVerlet => self.run(&run, Workspace::velocity_verlet),
            Integrator::Rk4 => self.run(&run, Workspace::rk4),
        }
    }

    fn run(&mut self, run: &Run, advance: impl Fn(&mut Workspace, &mut Motion<'_>, &Terms, f32)) {
        let len = self.len();
        let mut work = Workspace::ZERO;
        let Self {
            x,
            y,
            z,
            vx,
            vy,
            vz,
            age,
            generation,
            ..
        } = self;
        let (x, x_tail) = x[..len].as_chunks_mut::<LANES>();
        let (y, y_tail) = y[..len].as_chunks_mut::<LANES>();
        let (z, z_tail) = z[..len].as_chunks_mut::<LANES>();
        let (vx, vx_tail) = vx[..len].as_chunks_mut::<LANES>();
        let (vy, vy_tail) = vy[..len].as_chunks_mut::<LANES>();
        let (vz, vz_tail) = vz[..len].as_chunks_mut::<LANES>();
        let (age, age_tail) = age[..len].as_chunks_mut::<LANES>();
        let (generation, generation_tail) = generation[..len].as_chunks_mut::<LANES>();
        let full = x
            .iter_mut()
            .zip(y)
            .zip(z)
            .zip(vx)
            .zip(vy)
            .zip(vz)
            .zip(age)
            .zip(generation);
        for (index, (((((((x, y), z), vx), vy), vz), age), generation)) in full.enumerate() {
            let slots = Slots {
                x,
                y,
                z,
                vx,
                vy,
                vz,
                age,
                generation,
            };
            run.chunk(&mut work, slots, index * LANES, LANES, &advance);
        }
        // The tail, padded with zeros that are computed but never stored.
        let count = x_tail.len();
        if count > 0 {
            let mut padded = Padded::ZERO;
            padded.load(
                [x_tail, y_tail, z_tail, vx_tail, vy_tail, vz_tail, age_tail],
                generation_tail,
            );
            run.chunk(&mut work, padded.slots(), len - count, count, &advance);
            padded.store(
                [x_tail, y_tail, z_tail, vx_tail, vy_tail, vz_tail, age_tail],
                generation_tail,
            );
        }
    }
}

/// What one `step` call does to each chunk.
struct Run {
    terms: Terms,
    dt: f32,
    steps: u32,
    ground: Option<Ground>,
    respawn: Option<Emitter>,
    seed: u32,
}

impl Run {
    /// All the steps for one chunk whose first particle is `start` and whose first `count` lanes
    /// are particles, worked in place in the cloud's arrays.
    #[inline]
    fn chunk(
        &self,
        work: &mut Workspace,
        slots: Slots<'_>,
        start: usize,
        count: usize,
        advance: &impl Fn(&mut Workspace, &mut Motion<'_>, &Terms, f32),
    ) {
        let Slots {
            x,
            y,
            z,
            vx,
            vy,
            vz,
            age,
            generation,
        } = slots;
        let mut motion = Motion {
            position: [x, y, z],
            velocity: [vx, vy, vz],
        };
        for _ in 0..self.steps {
            advance(work, &mut motion, &self.terms, self.dt);
            if let Some(ground) = &self.ground {
                motion.apply_ground(ground);
            }
            for age in age.iter_mut() {
                *age += self.dt;
            }
            if let Some(emitter) = &self.respawn {
                self.respawn(emitter, &mut motion, age, generation, start, count);
            }
        }
    }

    fn respawn(
        &self,
        emitter: &Emitter,
        motion: &mut Motion<'_>,
        ages: &mut Lane,
        generations: &mut [u32; LANES],
        start: usize,
        count: usize,
    ) {
        let lanes = ages.iter_mut().zip(generations.iter_mut()).take(count);
        for (lane, (age, generation)) in lanes.enumerate() {
            if *age >= emitter.lifetime {
                *generation = generation.wrapping_add(1);
                let (x, v) = emitter.spawn(self.seed, (start + lane) as u32, *generation);
                motion.set(lane, x, v);
                *age = 0.0;
            }
        }
    }
}

/// The cloud's arrays for one chunk.
struct Slots<'a> {
    x: &'a mut Lane,
    y: &'a mut Lane,
    z: &'a mut Lane,
    vx: &'a mut Lane,
    vy: &'a mut Lane,
    vz: &'a mut Lane,
    age: &'a mut Lane,
    generation: &'a mut [u32; LANES],
}

/// A chunk-sized copy of the last, partial chunk.
struct Padded {
    floats: [Lane; 7],
    generation: [u32; LANES],
}

impl Padded {
    const ZERO: Self = Self {
        floats: [[0.0; LANES]; 7],
        generation: [0; LANES],
    };

    fn load(&mut self, tails: [&[f32]; 7], generation: &[u32]) {
        for (lane, tail) in self.floats.iter_mut().zip(tails) {
            for (slot, value) in lane.iter_mut().zip(tail) {
                *slot = *value;
            }
        }
        for (slot, value) in self.generation.iter_mut().zip(generation) {
            *slot = *value;
        }
    }

    fn store(&self, tails: [&mut [f32]; 7], generation: &mut [u32]) {
        for (lane, tail) in self.floats.iter().zip(tails) {
            for (slot, value) in tail.iter_mut().zip(lane) {
                *slot = *value;
            }
        }
        for (slot, value) in generation.iter_mut().zip(&self.generation) {
            *slot = *value;
        }
    }

    fn slots(&mut self) -> Slots<'_> {
        let [x, y, z, vx, vy, vz, age] = &mut self.floats;
        Slots {
            x,
            y,
            z,
            vx,
            vy,
            vz,
            age,
            generation: &mut self.generation,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::emitter::EmitterShape;
    use super::super::field::{Attractor, Spring, Vortex};
    use super::super::integrator::step_reference;
    use super::*;

    fn busy_field() -> Field {
        Field {
            gravity: Some(Vec3::new(0.0, -9.8, 0.0)),
            attractors: vec![
                Attractor {
                    position: Vec3::new(1.0, 0.5, 0.0),
                    strength: 3.0,
                    softening: 0.1,
                },
                Attractor {
                    position: Vec3::new(-1.0, 0.0, 0.5),
                    strength: -1.0,
                    softening: 0.0,
                },
            ],
            vortex: Some(Vortex {
                center: Vec3::ZERO,
                axis: Vec3::Y,
                strength: 2.0,
            }),
            drag: Some(0.2),
            spring: Some(Spring {
                anchor: Vec3::Y,
                stiffness: 1.5,
            }),
            ground: Some(Ground {
                height: -1.0,
                restitution: 0.6,
            }),
        }
    }

    fn fountain(lifetime: f32) -> Emitter {
        Emitter {
            shape: EmitterShape::Sphere,
            center: Vec3::new(0.0, 0.5, 0.0),
            size: 0.8,
            direction: Vec3::Y,
            speed: 3.0,
            spread_degrees: 40.0,
            lifetime,
        }
    }

    fn bits(cloud: &Cloud, index: usize) -> Option<[u32; 8]> {
        let (x, v) = (cloud.position(index)?, cloud.velocity(index)?);
        Some([
            x.x.to_bits(),
            x.y.to_bits(),
            x.z.to_bits(),
            v.x.to_bits(),
            v.y.to_bits(),
            v.z.to_bits(),
            cloud.age.get(index)?.to_bits(),
            *cloud.generation.get(index)?,
        ])
    }

    #[test]
    fn chunked_step_equals_the_scalar_reference_bit_for_bit() {
        let field = busy_field();
        for integrator in Integrator::ALL {
            // 150 particles: two full chunks and a padded tail; no emitter, so no respawn.
            const { assert!(150 > 2 * LANES && 150 % LANES != 0) };
            let emitted = Cloud::emit(&fountain(0.0), 9, 150);
            let states: Vec<(Vec3, Vec3)> = (0..emitted.len())
                .filter_map(|i| Some((emitted.position(i)?, emitted.velocity(i)?)))
                .collect();
            let mut cloud = Cloud::from_states(&states);
            cloud.step(&field, integrator, 0.01, 5);
            for (index, &(mut x, mut v)) in states.iter().enumerate() {
                for _ in 0..5 {
                    (x, v) = step_reference(&field, integrator, 0.01, x, v);
                }
                assert_eq!(
                    cloud.position(index),
                    Some(x),
                    "{integrator:?} particle {index}"
                );
                assert_eq!(
                    cloud.velocity(index),
                    Some(v),
                    "{integrator:?} particle {index}"
                );
            }
        }
    }

    #[test]
    fn the_same_seed_gives_the_same_particles_however_the_chunks_fall() {
        // Particles 960..1000 sit in a padded tail of 40 or 43 lanes, or in a full chunk.
        let field = busy_field();
        for integrator in Integrator::ALL {
            let mut small = Cloud::emit(&fountain(0.3), 1234, 1000);
            for _ in 0..50 {
                small.step(&field, integrator, 0.01, 1);
            }
            assert!(
                small.generation.iter().any(|&generation| generation > 0),
                "respawns happened"
            );
            for count in [1003, 1030] {
                let mut large = Cloud::emit(&fountain(0.3), 1234, count);
                large.step(&field, integrator, 0.01, 50);
                for index in 0..small.len() {
                    assert_eq!(
                        bits(&small, index),
                        bits(&large, index),
                        "{integrator:?} {count}: {index}"
                    );
                }
            }
        }
    }

    #[test]
    fn emitted_ages_are_staggered_over_the_lifetime() {
        let cloud = Cloud::emit(&fountain(2.0), 5, 500);
        assert!(cloud.age.iter().all(|&age| (0.0..2.0).contains(&age)));
        let mean = cloud.age.iter().map(|&age| f64::from(age)).sum::<f64>() / 500.0;
        assert!((mean - 1.0).abs() < 0.1, "{mean}");
        assert!(Cloud::emit(&fountain(0.0), 5, 10)
            .age
            .iter()
            .all(|&age| age == 0.0));
    }

    #[test]
    fn respawned_particles_take_the_next_generation_of_draws() {
        let emitter = fountain(0.1);
        let mut cloud = Cloud::emit(&emitter, 77, 3);
        cloud.age.fill(0.0);
        cloud.step(&Field::default(), Integrator::SemiImplicitEuler, 0.06, 2);
        assert_eq!(cloud.generation, vec![1, 1, 1]);
        assert!(cloud.age.iter().all(|&age| age == 0.0));
        for index in 0..3 {
            let (x, v) = emitter.spawn(77, index as u32, 1);
            assert_eq!(
                (cloud.position(index), cloud.velocity(index)),
                (Some(x), Some(v))
            );
        }
    }

    #[test]
    fn ground_bounce_keeps_every_particle_at_or_above_the_floor() {
        let field = Field {
            gravity: Some(Vec3::new(0.0, -9.8, 0.0)),
            ground: Some(Ground {
                height: 0.25,
                restitution: 0.8,
            }),
            ..Field::default()
        };
        let mut cloud = Cloud::emit(&fountain(0.0), 3, 300);
        for integrator in Integrator::ALL {
            for _ in 0..400 {
                cloud.step(&field, integrator, 0.01, 1);
                assert!(cloud.y.iter().all(|&y| y >= 0.25));
            }
        }
        // Restitution below one: the bounces have died down and nothing flew off.
        assert!(cloud.vy.iter().all(|&vy| vy.abs() < 10.0));
    }

    #[test]
    fn unsoftened_attractor_keeps_particles_finite_even_on_its_centre() {
        let field = Field {
            attractors: vec![Attractor {
                position: Vec3::ZERO,
                strength: 1.0,
                softening: 0.0,
            }],
            ..Field::default()
        };
        let mut states = vec![(Vec3::ZERO, Vec3::ZERO), (Vec3::X * 1e-4, Vec3::ZERO)];
        states.extend((0..30).map(|i| (Vec3::new(0.1 * i as f32 - 1.5, 0.01, 0.0), Vec3::ZERO)));
        for integrator in Integrator::ALL {
            let mut cloud = Cloud::from_states(&states);
            cloud.step(&field, integrator, 0.01, 200);
            for index in 0..cloud.len() {
                let finite = cloud.position(index).is_some_and(Vec3::is_finite)
                    && cloud.velocity(index).is_some_and(Vec3::is_finite);
                assert!(finite, "{integrator:?} particle {index}");
            }
        }
    }

    #[test]
    fn zero_or_bad_steps_change_nothing() {
        let field = busy_field();
        let start = Cloud::emit(&fountain(0.5), 8, 20);
        for dt in [0.0, f32::NAN, f32::INFINITY] {
            let mut cloud = start.clone();
            cloud.step(&field, Integrator::Rk4, dt, 10);
            assert_eq!(cloud, start);
        }
        let mut cloud = start.clone();
        cloud.step(&field, Integrator::Rk4, 0.01, 0);
        assert_eq!(cloud, start);
    }

    #[test]
    fn length_is_the_shortest_array_and_access_past_it_is_refused() {
        let mut cloud = Cloud::from_states(&[(Vec3::ONE, Vec3::ZERO); 5]);
        cloud.vz.pop();
        assert_eq!(cloud.len(), 4);
        assert!(!cloud.set(4, Vec3::ZERO, Vec3::ZERO));
        assert!(cloud.set(3, Vec3::ZERO, Vec3::X));
        assert_eq!(cloud.velocity(3), Some(Vec3::X));
        assert_eq!(cloud.position(7), None);
        cloud.step(
            &Field {
                gravity: Some(Vec3::NEG_Y),
                ..Field::default()
            },
            Integrator::ExplicitEuler,
            0.1,
            3,
        );
        assert_eq!(
            cloud.y.get(4),
            Some(&1.0),
            "the particle past the length is left alone"
        );
        assert!(Cloud::default().is_empty());
    }
}
