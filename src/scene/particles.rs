//! Many particles (up to millions), drawn in one instanced draw as small round markers
//! coloured by speed. The renderer reads the columns as they are (structure of arrays): no
//! copy into an interleaved layout, and no upload while they do not change.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use super::Layers;

/// Particle positions and velocities as columns of equal length.
pub trait ParticleColumns: std::fmt::Debug + Send + Sync {
    /// x, y, z, vx, vy, vz: one value per particle in each.
    fn columns(&self) -> [&[f32]; 6];

    /// How many particles there are (the shortest column).
    fn count(&self) -> usize {
        self.columns().iter().map(|c| c.len()).min().unwrap_or(0)
    }
}

/// A cloud of particles to draw.
#[derive(Clone, Debug)]
pub struct ParticleDraw {
    /// What is drawn — unless `gpu_step` is set, when these are only the first particles
    /// (the ones the lesson follows on the CPU) and the GPU's own copy of all of them is drawn.
    pub columns: Arc<dyn ParticleColumns>,
    /// Step the whole cloud on the GPU with a compute shader (see [`GpuStep`]).
    pub gpu_step: Option<GpuStep>,
    /// Changes whenever the columns do, and is never reused (see [`next_version`]): the
    /// renderer uploads a cloud again only when it has a version it has not uploaded.
    pub version: u64,
    /// Diameter of a particle on screen, in pixels.
    pub size_px: f32,
    /// The speed drawn in the hottest colour; slower particles are cooler (blue → red).
    pub full_speed: f32,
    pub layers: Layers,
}

/// The particles at their emission, as the compute shader takes them: x, y, z, vx, vy, vz
/// and age, then each particle's generation (how often it respawned).
pub trait ParticleStart: std::fmt::Debug + Send + Sync {
    fn floats(&self) -> [&[f32]; 7];
    fn generation(&self) -> &[u32];
}

/// A cloud the GPU steps: the renderer copies `start` into storage buffers when it first
/// sees `run` (or when it must go back), runs `shader` until the copy has taken `steps`
/// steps, and draws from the buffers the shader wrote — no trip through the CPU.
#[derive(Clone, Debug)]
pub struct GpuStep {
    /// Names one emission: a new number starts again from `start`.
    pub run: u64,
    /// Steps the cloud should have taken since its emission.
    pub steps: u64,
    pub start: Arc<dyn ParticleStart>,
    pub shader: &'static str,
    pub entry_point: &'static str,
    pub workgroup_size: u32,
    /// The shader's uniform for the coming steps.
    pub params: Vec<u8>,
}

/// Whether the renderer can step particles with compute shaders (set by the app once it has
/// its device; false on WebGL2, in tests without a GPU, and until then).
///
/// Kept per thread: the app sets it on the thread that runs its frames (and makes its lessons
/// there), so tests running side by side, each with its own app or device, never see each
/// other's setting.
pub fn gpu_compute_available() -> bool {
    GPU_COMPUTE.with(std::cell::Cell::get)
}

/// Says whether the device can run compute shaders (see [`gpu_compute_available`]).
pub fn set_gpu_compute_available(available: bool) {
    GPU_COMPUTE.with(|flag| flag.set(available));
}

thread_local! {
    static GPU_COMPUTE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// A version number no cloud has had before in this process.
pub fn next_version() -> u64 {
    static NEXT: AtomicU64 = AtomicU64::new(1);
    NEXT.fetch_add(1, Ordering::Relaxed)
}

/// The colour a particle of `speed` gets, as the shader computes it (linear RGB): blue at
/// rest, through cyan and yellow, to red at `full_speed` and beyond.
pub fn speed_color(speed: f32, full_speed: f32) -> [f32; 3] {
    let t = if full_speed > 0.0 && speed.is_finite() {
        (speed / full_speed).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ramp(t)
}

/// The ramp's stops (linear RGB), evenly spaced over 0..=1; the shader has the same table.
pub const SPEED_RAMP: [[f32; 3]; 4] = [
    [0.05, 0.20, 0.90],
    [0.05, 0.75, 0.80],
    [0.95, 0.85, 0.10],
    [0.90, 0.10, 0.05],
];

fn ramp(t: f32) -> [f32; 3] {
    let scaled = t * (SPEED_RAMP.len() - 1) as f32;
    let i = (scaled.floor() as usize).min(SPEED_RAMP.len() - 2);
    let f = scaled - i as f32;
    let (a, b) = (SPEED_RAMP[i], SPEED_RAMP[i + 1]);
    [0, 1, 2].map(|k| a[k] + (b[k] - a[k]) * f)
}

/// The ramp as WGSL constants, put in front of the scene shader.
pub fn wgsl() -> String {
    let stops: Vec<String> = SPEED_RAMP
        .iter()
        .map(|[r, g, b]| format!("vec3<f32>({r:?}, {g:?}, {b:?})"))
        .collect();
    format!(
        "const SPEED_RAMP = array<vec3<f32>, {}>({});\n",
        SPEED_RAMP.len(),
        stops.join(", ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_thread_s_compute_setting_is_not_seen_by_the_threads_beside_it() {
        set_gpu_compute_available(true);
        let elsewhere = std::thread::spawn(gpu_compute_available)
            .join()
            .expect("the other thread ends");
        assert!(gpu_compute_available(), "this thread keeps its setting");
        assert!(
            !elsewhere,
            "another thread (another test's app) sees its own"
        );
        set_gpu_compute_available(false);
    }

    #[test]
    fn the_ramp_runs_from_blue_to_red_and_never_leaves_it() {
        let close = |a: [f32; 3], b: [f32; 3]| (0..3).all(|k| (a[k] - b[k]).abs() < 1e-6);
        assert!(close(speed_color(0.0, 2.0), SPEED_RAMP[0]));
        assert!(close(speed_color(2.0, 2.0), SPEED_RAMP[3]));
        assert!(close(speed_color(9.0, 2.0), SPEED_RAMP[3]));
        assert!(close(speed_color(f32::NAN, 2.0), SPEED_RAMP[0]));
        assert!(close(speed_color(1.0, 0.0), SPEED_RAMP[0]));
        let middle = speed_color(1.0, 2.0);
        for k in 0..3 {
            let expected = 0.5 * (SPEED_RAMP[1][k] + SPEED_RAMP[2][k]);
            assert!((middle[k] - expected).abs() < 1e-6);
        }
    }

    #[test]
    fn versions_are_never_reused() {
        let a = next_version();
        let b = next_version();
        assert!(b > a);
    }
}
