//! Lesson 8 — EP #1, particles in a force field (docs/lessons.md §8), id `particles`.
//!
//! Particles of unit mass move under a field that is a sum of terms (gravity, point
//! attractors, a vortex, drag, a spring to an anchor; the ground bounces them), stepped by
//! one of four integrators. For a linear field one step is a 2×2 matrix on (x, v) per
//! axis, whose eigenvalues say whether the energy grows. The physics is the crate
//! `lousa-particles` (crates/particles: `field`, `integrator`, `cloud` and `kernel` — the
//! particles as columns and the vectorised step —, `emitter`, `random` — the hash both CPU
//! and GPU draw from —, `energy`, `trace` — one particle through an integrator's stages —,
//! `linear` — the step as a matrix —, `gpu_params` + `step.wgsl` — the same step as a
//! compute shader), re-exported here. The lesson's files: `run.rs` (the running
//! simulation), `state.rs` (link keys — listed in README.md), `presets.rs`, `report.rs`,
//! `scene.rs`, `ui.rs`, `bench.rs`, `exercises.rs`.

pub mod bench;
pub use lousa_particles::{
    cloud, emitter, energy, field, gpu_params, integrator, kernel, linear, random, trace,
};
mod code;
mod exercises;
mod presets;
mod report;
pub mod run;
mod scene;
pub mod state;
mod ui;

use self::run::Run;
use self::state::{Config, CAMERA};
use crate::lesson::State;
use crate::lesson::{About, Lesson};
use crate::scene::OrbitCamera;

/// The lesson and its state.
pub struct Particles {
    config: Config,
    /// The particle whose step is traced and whose phase is plotted.
    track: usize,
    /// The component (x, y, z) the phase plot shows.
    axis: usize,
    camera: OrbitCamera,
    run: Run,
    /// The `steps` of the link last read, taken once the run is emitted (see `loaded`).
    link_steps: usize,
}

impl Default for Particles {
    fn default() -> Self {
        Self::with_config(Config::default())
    }
}

impl Particles {
    /// Freshly emitted particles for `config`, paused, default camera.
    pub fn with_config(mut config: Config) -> Self {
        config.settle();
        Self {
            run: Run::new(&config),
            config,
            track: 0,
            axis: 0,
            camera: CAMERA.default_camera(),
            link_steps: 0,
        }
    }

    /// The parameters.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The running simulation.
    pub fn run(&self) -> &Run {
        &self.run
    }

    /// Takes the steps a link asked for (the app does it over frames; the command line and
    /// tests at once).
    pub fn finish_catching_up(&mut self) {
        while self.run.pending() > 0 {
            self.run.advance(&self.config, self.track, self.axis, 0.0);
        }
    }

    /// After a control moved: a change in the emission emits again, any other change goes
    /// on with the same particles.
    fn apply(&mut self, before: &Config) {
        self.settle();
        if self.config.emission() != before.emission() || self.config.compare != before.compare {
            let playing = self.run.playing;
            self.run = Run::new(&self.config);
            self.run.playing = playing;
        } else if self.config != *before {
            self.run.parameters_changed();
        }
    }
}

impl Lesson for Particles {
    fn about(&self) -> &'static About {
        &ABOUT
    }
}

/// The lesson's id, texts, exercises and the states its tests open.
const ABOUT: About = About {
    id: "particles",
    catalog: || crate::bundled_catalog!("particles.toml"),
    exercises: exercises::SPECS,
    notable_states: include_str!("notable_states.txt"),
};
