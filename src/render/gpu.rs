//! How Lousa asks wgpu for a device: WebGL2's limits everywhere, so that what passes
//! natively also fits the browser.

use egui_wgpu::wgpu;
use std::sync::Arc;

/// Format of every offscreen view picture (and of exported PNGs).
pub const PICTURE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// Depth and stencil (the stencil keeps planar shadows from darkening a pixel twice).
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24PlusStencil8;
/// Multisampling of the offscreen pictures.
pub const SAMPLE_COUNT: u32 = 4;
/// Largest picture side we render (within `max_texture_dimension_2d`).
pub const MAX_PICTURE_SIDE: u32 = 4096;

/// The limits Lousa runs under on every backend: WebGL2's, except that textures may be as
/// large as the adapter allows up to 8192 (4k screens; WebGL2 itself promises only 2048,
/// and pictures are clamped to what the device has, see `render::clamp_size`).
///
/// Where the adapter can compute, the limits the particles' compute step needs are asked
/// for too (eight storage buffers of up to 64 MiB, workgroups of 64); WebGL2 cannot, and
/// gets none of them.
pub fn required_limits(adapter_limits: &wgpu::Limits) -> wgpu::Limits {
    let webgl2 = wgpu::Limits::downlevel_webgl2_defaults();
    let limits = wgpu::Limits {
        max_texture_dimension_2d: adapter_limits
            .max_texture_dimension_2d
            .clamp(webgl2.max_texture_dimension_2d, 8192),
        ..webgl2
    };
    let can_compute = adapter_limits.max_storage_buffers_per_shader_stage >= 8
        && adapter_limits.max_compute_invocations_per_workgroup >= 64
        && adapter_limits.max_compute_workgroup_size_x >= 64
        && adapter_limits.max_compute_workgroups_per_dimension >= 1 << 14
        && adapter_limits.max_storage_buffer_binding_size >= 1 << 22;
    if !can_compute {
        return limits;
    }
    wgpu::Limits {
        max_storage_buffers_per_shader_stage: 8,
        max_storage_buffer_binding_size: adapter_limits
            .max_storage_buffer_binding_size
            .min(64 << 20),
        max_compute_invocations_per_workgroup: 64,
        max_compute_workgroup_size_x: 64,
        max_compute_workgroup_size_y: 1,
        max_compute_workgroup_size_z: 1,
        max_compute_workgroups_per_dimension: adapter_limits.max_compute_workgroups_per_dimension,
        ..limits
    }
}

/// The device request used by the app, the tests and the headless renderer.
pub fn device_descriptor(adapter: &wgpu::Adapter) -> wgpu::DeviceDescriptor<'static> {
    wgpu::DeviceDescriptor {
        label: Some("lousa device"),
        // In the browser: GLSL as it is, for the modules written ahead (`render::shader::glsl`).
        required_features: super::shader::glsl::features(adapter),
        required_limits: required_limits(&adapter.limits()),
        ..Default::default()
    }
}

/// eframe setup: default backends, WebGL2 limits, and (natively) a preference for software
/// adapters when `LOUSA_SOFTWARE_GPU` is set.
pub fn wgpu_setup() -> egui_wgpu::WgpuSetup {
    #[cfg(not(target_arch = "wasm32"))]
    if std::env::var_os("LOUSA_SOFTWARE_GPU").is_some() {
        return software_wgpu_setup();
    }
    let mut setup = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
    setup.device_descriptor = Arc::new(device_descriptor);
    egui_wgpu::WgpuSetup::CreateNew(setup)
}

/// The setup the UI tests use: WebGL2 limits and a software adapter when there is one.
#[cfg(not(target_arch = "wasm32"))]
pub fn software_wgpu_setup() -> egui_wgpu::WgpuSetup {
    let mut setup = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
    setup
        .instance_descriptor
        .backends
        .remove(wgpu::Backends::BROWSER_WEBGPU);
    setup.device_descriptor = Arc::new(device_descriptor);
    setup.native_adapter_selector = Some(Arc::new(|adapters, _surface| {
        pick_adapter(adapters)
            .ok_or_else(|| "no wgpu adapter found (install mesa-vulkan-drivers)".to_owned())
    }));
    egui_wgpu::WgpuSetup::CreateNew(setup)
}

/// Prefers a CPU (software) adapter, then a discrete GPU, then anything.
#[cfg(not(target_arch = "wasm32"))]
pub fn pick_adapter(adapters: &[wgpu::Adapter]) -> Option<wgpu::Adapter> {
    let mut adapters: Vec<&wgpu::Adapter> = adapters.iter().collect();
    adapters.sort_by_key(|a| match a.get_info().device_type {
        wgpu::DeviceType::Cpu => 0,
        wgpu::DeviceType::DiscreteGpu => 1,
        _ => 2,
    });
    adapters.first().map(|a| (*a).clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_ask_no_more_than_the_adapter_has() {
        let with_side = |side| wgpu::Limits {
            max_texture_dimension_2d: side,
            ..wgpu::Limits::default()
        };
        assert_eq!(
            required_limits(&with_side(4096)).max_texture_dimension_2d,
            4096
        );
        assert_eq!(
            required_limits(&with_side(16384)).max_texture_dimension_2d,
            8192
        );
        let webgl2 = wgpu::Limits::downlevel_webgl2_defaults();
        let limits = required_limits(&with_side(4096));
        assert_eq!(
            limits.max_uniform_buffer_binding_size,
            webgl2.max_uniform_buffer_binding_size
        );
        // An adapter that computes gets what the particles' step needs, and no more.
        assert_eq!(limits.max_storage_buffers_per_shader_stage, 8);
        assert_eq!(limits.max_compute_invocations_per_workgroup, 64);
        assert!(limits.check_limits(&wgpu::Limits::default()));
        // A WebGL2 adapter gets WebGL2's limits: no storage buffers, no compute.
        let on_webgl2 = required_limits(&webgl2);
        assert_eq!(on_webgl2.max_storage_buffers_per_shader_stage, 0);
        assert_eq!(on_webgl2.max_compute_workgroups_per_dimension, 0);
    }
}
