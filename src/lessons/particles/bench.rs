//! Timing the CPU step: nanoseconds per particle-step for one configuration, what
//! `lousa bench particles --json` prints and `cargo xtask bench` collects.

use super::cloud::Cloud;
use super::state::Config;

/// One measurement.
#[derive(Clone, Debug, serde::Serialize)]
pub struct StepTiming {
    pub integrator: &'static str,
    pub particles: usize,
    pub steps: u32,
    pub ns_per_particle_step: f64,
}

/// Emits the configuration's particles, takes a few steps to warm up, then times `steps`
/// steps on this thread, one step per call as the app takes them (every step streams the
/// whole cloud through memory); the best of three rounds, so a busy machine counts less.
pub fn time_steps(config: &Config, steps: u32) -> StepTiming {
    let field = config.field();
    let mut cloud = Cloud::emit(&config.emitter(), config.seed_u32(), config.count);
    cloud.step(&field, config.integrator, config.dt, 2);
    let steps = steps.max(1);
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let started = web_time_now();
        for _ in 0..steps {
            cloud.step(&field, config.integrator, config.dt, 1);
        }
        let elapsed = web_time_now() - started;
        best = best.min(elapsed);
    }
    std::hint::black_box(&cloud);
    let particle_steps = (config.count.max(1) as f64) * f64::from(steps);
    StepTiming {
        integrator: config.integrator.code(),
        particles: config.count,
        steps,
        ns_per_particle_step: best * 1e9 / particle_steps,
    }
}

/// Seconds from a monotonic clock (`performance.now()` in the browser).
#[cfg(not(target_arch = "wasm32"))]
fn web_time_now() -> f64 {
    use std::sync::OnceLock;
    static START: OnceLock<std::time::Instant> = OnceLock::new();
    START
        .get_or_init(std::time::Instant::now)
        .elapsed()
        .as_secs_f64()
}

#[cfg(target_arch = "wasm32")]
fn web_time_now() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now() / 1000.0)
}
