//! Particles: each is drawn where its position says, in the colour its speed gives (the
//! shader's ramp equals the CPU's), and the tracked one in the followed colour.

use lousa::i18n::Language;
use lousa::lesson::prelude::*;
use lousa::lessons::particles::Particles;
use lousa::scene::color::srgb_from_linear;
use lousa::scene::particles::speed_color;

use super::{assert_pixel, followed, gpu, pixel_of, SIZE};

fn particles_at(state: &str) -> Particles {
    let mut lesson = Particles::default();
    let warnings = lesson.load_state(state);
    assert!(warnings.is_empty(), "{state}: {warnings:?}");
    lesson.finish_catching_up();
    lesson
}

fn srgb(linear: [f32; 3]) -> [u8; 3] {
    linear.map(|c| (srgb_from_linear(c) * 255.0).round() as u8)
}

#[test]
fn every_particle_is_drawn_where_it_is_in_the_colour_of_its_speed() {
    let mut gpu = gpu();
    for state in [
        // At rest: all in the ramp's first colour.
        "n=6&emit=box&ec=0,3,0&es=2&speed=0&spring=0&arrows=0&seed=3",
        // Falling for 0.3 s: faster, warmer.
        "n=6&emit=box&ec=0,3,0&es=2&speed=0&spring=0&gravity=1&arrows=0&seed=3&steps=30",
    ] {
        let lesson = particles_at(state);
        let view = lesson
            .views(Language::Pt)
            .into_iter()
            .next()
            .expect("a view");
        let picture = gpu
            .render(&lesson.scene(Language::Pt), &view, SIZE)
            .expect("renders");
        let run = lesson.run();
        let full_speed = lesson
            .scene(Language::Pt)
            .particles
            .first()
            .map(|p| p.full_speed)
            .expect("a cloud");
        for i in 0..run.cloud.len() {
            let x = run.cloud.position(i).expect("a particle");
            let v = run.cloud.velocity(i).expect("a particle");
            let expected = if i == 0 {
                followed()
            } else {
                srgb(speed_color(v.length(), full_speed))
            };
            assert_pixel(
                &picture,
                pixel_of(&view, SIZE, x),
                expected,
                10,
                &format!("{state}: particle {i} at {x}"),
            );
        }
    }
}

/// Steps `state`'s particles `steps` times on the GPU (the compute shader) and on the CPU,
/// and returns the largest difference of a position or velocity component, relative to the
/// larger of 1 and the component's size.
fn gpu_against_cpu(gpu: &lousa::render::headless::HeadlessGpu, state: &str, steps: u32) -> f32 {
    use lousa::lessons::particles::cloud::Cloud;
    use lousa::lessons::particles::gpu_params::{
        params_bytes, ENTRY_POINT, STEP_WGSL, WORKGROUP_SIZE,
    };
    use lousa::render::compute::{ColumnCompute, Columns};
    let lesson = particles_at(state);
    let config = lesson.config();
    let field = config.field();
    let emitter = config.emitter();
    let mut cpu = Cloud::emit(&emitter, config.seed_u32(), config.count);
    let params = params_bytes(
        &field,
        Some(&emitter),
        config.integrator,
        config.dt,
        config.seed_u32(),
        cpu.len() as u32,
    );
    let compute = ColumnCompute::new(
        &gpu.device,
        STEP_WGSL,
        ENTRY_POINT,
        WORKGROUP_SIZE,
        &params,
        &Columns {
            floats: [&cpu.x, &cpu.y, &cpu.z, &cpu.vx, &cpu.vy, &cpu.vz, &cpu.age],
            generation: &cpu.generation,
        },
    )
    .expect("the adapter computes");
    let mut encoder = gpu
        .device
        .create_command_encoder(&egui_wgpu::wgpu::CommandEncoderDescriptor::default());
    compute.record(&mut encoder, steps);
    gpu.queue.submit([encoder.finish()]);
    let columns = compute
        .read_back(&gpu.device, &gpu.queue)
        .expect("reads back");
    cpu.step(&field, config.integrator, config.dt, steps);
    let expected = [&cpu.x, &cpu.y, &cpu.z, &cpu.vx, &cpu.vy, &cpu.vz];
    let mut worst = 0.0_f32;
    for (gpu_column, cpu_column) in columns.iter().zip(expected) {
        assert_eq!(gpu_column.len(), cpu_column.len());
        for (g, c) in gpu_column.iter().zip(cpu_column.iter()) {
            assert!(g.is_finite(), "{state}: the GPU gave {g}");
            worst = worst.max((g - c).abs() / c.abs().max(1.0));
        }
    }
    worst
}

#[test]
fn the_gpu_step_gives_the_cpu_step_s_trajectories() {
    let gpu = gpu();
    assert!(
        lousa::render::compute::supported(&gpu.device),
        "{} cannot compute (lavapipe can: install mesa-vulkan-drivers)",
        gpu.adapter_info.name
    );
    // Every term, every integrator, respawning particles; 200 steps. The tolerance is f32
    // round-off accumulated over the steps (the GPU may fuse multiply-adds the CPU does not).
    let fields = [
        "spring=1&k=4&drag=1&c=0.3&gravity=1&n=3000",
        "spring=0&att=2&a1e=0.5&a2e=0.5&vortex=1&vs=2&drag=1&c=0.1&n=3000",
        "spring=0&gravity=1&ground=1&e=0.6&emit=point&ec=0,0.05,0&speed=6&spread=20&life=0.7&n=3000",
    ];
    for field in fields {
        for integrator in ["euler", "symplectic", "verlet", "rk4"] {
            let state = format!("{field}&int={integrator}");
            let worst = gpu_against_cpu(&gpu, &state, 200);
            assert!(
                worst < 1e-3,
                "{state}: GPU and CPU differ by {worst} (relative)"
            );
        }
    }
}

/// Share of pixels whose colour differs by more than `tolerance` in a channel.
fn differing_fraction(
    a: &lousa::render::readback::Picture,
    b: &lousa::render::readback::Picture,
    tolerance: u8,
) -> f32 {
    let differing = a
        .rgba
        .chunks(4)
        .zip(b.rgba.chunks(4))
        .filter(|(p, q)| (0..3).any(|i| p[i].abs_diff(q[i]) > tolerance))
        .count();
    differing as f32 / (a.rgba.len() / 4) as f32
}

#[test]
fn a_cloud_stepped_on_the_gpu_is_drawn_from_the_gpu_s_buffers_where_the_cpu_would_put_it() {
    use lousa::scene::particles::set_gpu_compute_available;
    let mut gpu = gpu();
    let state = "n=30000&emit=box&ec=0,3,0&es=2&speed=2&spring=0&gravity=1&ground=1&arrows=0";
    let render = |gpu: &mut lousa::render::headless::HeadlessGpu, on_gpu: bool, steps: u32| {
        set_gpu_compute_available(on_gpu);
        let lesson = particles_at(&format!("{state}&steps={steps}"));
        set_gpu_compute_available(false);
        let scene = lesson.scene(Language::Pt);
        assert_eq!(
            scene.particles[0].gpu_step.is_some(),
            on_gpu,
            "the GPU steps the cloud exactly when it can"
        );
        let view = lesson
            .views(Language::Pt)
            .into_iter()
            .next()
            .expect("a view");
        gpu.render(&scene, &view, SIZE).expect("renders")
    };
    let start = render(&mut gpu, false, 0);
    let on_cpu = render(&mut gpu, false, 60);
    let on_gpu = render(&mut gpu, true, 60);
    assert!(
        differing_fraction(&start, &on_cpu, 8) > 0.02,
        "60 steps do not change the picture"
    );
    let difference = differing_fraction(&on_cpu, &on_gpu, 8);
    assert!(
        difference < 0.002,
        "the GPU-stepped cloud looks different from the CPU-stepped one: {difference}"
    );
}
