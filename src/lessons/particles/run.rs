//! The running simulation: the particles, how many steps they have taken, their energy and
//! the tracked particle's phase over time, the last state checked good (to go back to when
//! a run explodes), and, in comparison mode, the same first particles under all four
//! integrators.

use std::sync::Arc;

use glam::Vec3;

use super::cloud::Cloud;
use super::energy::{check, mean_energy, Health};
use super::field::Field;
use super::integrator::Integrator;
use super::state::Config;

/// Particles whose energy is averaged for the plot (the first ones).
pub const ENERGY_SAMPLE: usize = 2000;
/// Particles per integrator in comparison mode (the first ones of the cloud).
pub const COMPARE_COUNT: usize = 400;
/// Above this many particles the GPU steps the cloud, where it can compute; the CPU then
/// follows the first ones (for the energy, the tracked particle and the checks).
pub const GPU_FROM: usize = 20_000;
/// Samples a history keeps before it halves its resolution.
const HISTORY_POINTS: usize = 2048;
/// Steps between the saved good states a run that explodes goes back to.
const SNAPSHOT_EVERY: u64 = 32;
/// At most this many particle-steps per frame (the rest of a catch-up waits for the next).
const WORK_PER_FRAME: u64 = 6_000_000;
/// At most this many steps per frame while playing (slow motion beyond it).
const STEPS_PER_FRAME: u64 = 8;
/// A mean energy this many times the starting one (or 1, if larger) counts as a runaway.
const RUNAWAY_ENERGY_FACTOR: f64 = 1e6;

/// Samples over time, thinned to at most [`HISTORY_POINTS`] by keeping every other one
/// (and then recording half as often) whenever it fills up.
#[derive(Clone, Debug, Default)]
pub struct History {
    pub points: Vec<[f64; 2]>,
    every: u64,
}

impl History {
    fn record(&mut self, step: u64, point: [f64; 2]) {
        let every = self.every.max(1);
        if !step.is_multiple_of(every) {
            return;
        }
        if point.iter().all(|v| v.is_finite()) {
            self.points.push(point);
        }
        if self.points.len() >= HISTORY_POINTS {
            let kept: Vec<[f64; 2]> = self.points.iter().step_by(2).copied().collect();
            self.points = kept;
            self.every = every * 2;
        }
    }
}

/// Why a run stopped by itself.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stop {
    /// A position or velocity became infinite or NaN at this step.
    NonFinite { step: u64 },
    /// A particle flew beyond the runaway limit, or the energy grew beyond bounds.
    Runaway { step: u64 },
}

/// One integrator's particles in comparison mode.
#[derive(Clone, Debug)]
pub struct Lane {
    pub integrator: Integrator,
    pub cloud: Arc<Cloud>,
    pub version: u64,
    pub energy: History,
    pub stop: Option<Stop>,
}

/// The simulation and what was recorded of it.
#[derive(Clone, Debug)]
pub struct Run {
    /// The particles the CPU steps: all of them, or the first [`GPU_FROM`] when the GPU
    /// steps the cloud.
    pub cloud: Arc<Cloud>,
    /// The whole cloud at its emission, when the GPU steps it.
    pub gpu_start: Option<Arc<Cloud>>,
    /// Names this emission (the GPU's copy starts again when it changes).
    pub id: u64,
    /// Steps taken since the emission.
    pub steps: u64,
    /// Steps still to take to reach a link's `steps`.
    pending: u64,
    pub playing: bool,
    /// Whether these particles are what the link gives: emitted, then stepped under the
    /// current parameters all along (moving a term during a run breaks it).
    pub exact: bool,
    /// Changes with every change of the particles (see `scene::particles::next_version`).
    pub version: u64,
    pub energy: History,
    /// The tracked particle's (coordinate, velocity) along the chosen axis.
    pub phase: History,
    pub first_energy: Option<f64>,
    pub stop: Option<Stop>,
    /// The last state checked good and its step.
    good: (Arc<Cloud>, u64),
    /// Real time not yet turned into steps while playing.
    unspent_time: f32,
    pub lanes: Vec<Lane>,
}

impl Run {
    /// The particles `config` emits, not stepped yet.
    pub fn new(config: &Config) -> Self {
        let emitter = config.emitter();
        let on_gpu = config.count > GPU_FROM
            && !config.compare
            && crate::scene::particles::gpu_compute_available();
        let gpu_start =
            on_gpu.then(|| Arc::new(Cloud::emit(&emitter, config.seed_u32(), config.count)));
        let followed = if on_gpu { GPU_FROM } else { config.count };
        let cloud = Arc::new(Cloud::emit(&emitter, config.seed_u32(), followed));
        let lanes = if config.compare {
            let first = Arc::new(Cloud::emit(
                &emitter,
                config.seed_u32(),
                config.count.min(COMPARE_COUNT),
            ));
            Integrator::ALL
                .iter()
                .map(|&integrator| Lane {
                    integrator,
                    cloud: Arc::clone(&first),
                    version: crate::scene::particles::next_version(),
                    energy: History::default(),
                    stop: None,
                })
                .collect()
        } else {
            Vec::new()
        };
        let mut run = Self {
            good: (Arc::clone(&cloud), 0),
            cloud,
            gpu_start,
            id: crate::scene::particles::next_version(),
            steps: 0,
            pending: 0,
            playing: false,
            exact: true,
            version: crate::scene::particles::next_version(),
            energy: History::default(),
            phase: History::default(),
            first_energy: None,
            stop: None,
            unspent_time: 0.0,
            lanes,
        };
        let _ = run.record(config, &config.field(), 0, 0);
        run
    }

    /// Asks for `steps` steps in all from the emission (taken by [`Run::advance`]).
    pub fn catch_up_to(&mut self, steps: u64) {
        self.pending = steps.saturating_sub(self.steps);
    }

    /// The step count the run is at or on its way to.
    pub fn target_steps(&self) -> u64 {
        self.steps + self.pending
    }

    /// Steps still to take before the run shows the link's state.
    pub fn pending(&self) -> u64 {
        self.pending
    }

    /// Takes the steps due: a link's catch-up first, then, while playing, as many steps as
    /// the real time `elapsed` covers (at most [`STEPS_PER_FRAME`]). Returns whether there
    /// is more to do (so the app keeps drawing).
    pub fn advance(&mut self, config: &Config, track: usize, axis: usize, elapsed: f32) -> bool {
        let budget = (WORK_PER_FRAME / (self.cloud.len().max(1) as u64)).max(1);
        if self.pending > 0 {
            let steps = self.pending.min(budget);
            self.pending -= steps;
            self.step(config, track, axis, steps);
            return true;
        }
        if !self.playing {
            return false;
        }
        if config.dt <= 0.0 {
            // Nothing moves, so nothing is drawn again until a control changes.
            self.unspent_time = 0.0;
            return false;
        }
        self.unspent_time += elapsed.clamp(0.0, 0.25);
        let due = (self.unspent_time / config.dt).floor() as u64;
        let steps = due.clamp(1, STEPS_PER_FRAME).min(budget);
        self.unspent_time = (self.unspent_time - steps as f32 * config.dt).max(0.0);
        self.step(config, track, axis, steps);
        self.playing
    }

    /// Takes `steps` steps now (the "one step" button takes one), checking the particles
    /// afterwards: a run that exploded goes back to its last good state and stops.
    pub fn step(&mut self, config: &Config, track: usize, axis: usize, steps: u64) {
        if self.stop.is_some() || steps == 0 {
            return;
        }
        let field = config.field();
        for _ in 0..steps {
            if self.steps - self.good.1 >= SNAPSHOT_EVERY {
                self.good = (Arc::clone(&self.cloud), self.steps);
            }
            Arc::make_mut(&mut self.cloud).step(&field, config.integrator, config.dt, 1);
            self.steps += 1;
            let energy = self.record(config, &field, track, axis);
            if let Some(stop) = self.health(energy) {
                self.stop = Some(stop);
                self.cloud = Arc::clone(&self.good.0);
                self.steps = self.good.1;
                self.pending = 0;
                self.playing = false;
                break;
            }
        }
        for lane in &mut self.lanes {
            step_lane(lane, &field, config.dt, steps);
        }
        self.version = crate::scene::particles::next_version();
    }

    /// Whether the particles are still sound (checked on the sample every step — `energy`,
    /// its mean energy just recorded — and on all of them every [`SNAPSHOT_EVERY`] steps).
    fn health(&self, energy: f64) -> Option<Stop> {
        let step = self.steps;
        let recorded = self.energy.points.last().map(|p| p[1]);
        if let (Some(now), Some(first)) = (recorded, self.first_energy) {
            if now.abs() > RUNAWAY_ENERGY_FACTOR * first.abs().max(1.0) {
                return Some(Stop::Runaway { step });
            }
        }
        let sample_is_bad = !energy.is_finite();
        if sample_is_bad || step.is_multiple_of(SNAPSHOT_EVERY) {
            return match check(&self.cloud) {
                Health::Ok => sample_is_bad.then_some(Stop::NonFinite { step }),
                Health::NonFinite { .. } => Some(Stop::NonFinite { step }),
                Health::Runaway { .. } => Some(Stop::Runaway { step }),
            };
        }
        None
    }

    /// Records the sample's mean energy and the tracked particle's phase; returns the energy.
    fn record(&mut self, config: &Config, field: &Field, track: usize, axis: usize) -> f64 {
        let t = self.steps as f64 * f64::from(config.dt);
        let energy = mean_energy(&self.cloud, field, ENERGY_SAMPLE).total;
        if self.first_energy.is_none() && energy.is_finite() && !self.cloud.is_empty() {
            self.first_energy = Some(energy);
        }
        self.energy.record(self.steps, [t, energy]);
        if let (Some(x), Some(v)) = (self.cloud.position(track), self.cloud.velocity(track)) {
            let axis = axis.min(2);
            self.phase
                .record(self.steps, [f64::from(x[axis]), f64::from(v[axis])]);
        }
        energy
    }

    /// Stops playing; the particles stay.
    pub fn pause(&mut self) {
        self.playing = false;
        self.unspent_time = 0.0;
    }

    /// The parameters changed during the run (not the emission): the particles go on
    /// under the new ones, so they are no longer what the link gives.
    pub fn parameters_changed(&mut self) {
        if self.steps > 0 || self.pending > 0 {
            self.exact = false;
        }
        self.stop = None;
    }

    /// The tracked particle's position and velocity.
    pub fn particle(&self, index: usize) -> Option<(Vec3, Vec3)> {
        Some((self.cloud.position(index)?, self.cloud.velocity(index)?))
    }

    /// The relative change of the mean energy since the start, when both are defined.
    pub fn energy_drift(&self) -> Option<f64> {
        let first = self.first_energy?;
        let now = self.energy.points.last()?[1];
        (first.abs() > 1e-9).then(|| (now - first) / first.abs())
    }
}

fn step_lane(lane: &mut Lane, field: &Field, dt: f32, steps: u64) {
    if lane.stop.is_some() {
        return;
    }
    let first_step = lane.energy.points.len() as u64;
    for k in 0..steps {
        Arc::make_mut(&mut lane.cloud).step(field, lane.integrator, dt, 1);
        let energy = mean_energy(&lane.cloud, field, COMPARE_COUNT).total;
        let step = first_step + k;
        if !energy.is_finite() || check(&lane.cloud) != Health::Ok {
            lane.stop = Some(Stop::NonFinite { step });
            break;
        }
        lane.energy
            .record(step, [step as f64 * f64::from(dt), energy]);
    }
    lane.version = crate::scene::particles::next_version();
}
