//! Rendering without a window (command line `render`, tests): any adapter, preferably a
//! software one, under WebGL2's limits.

use egui_wgpu::wgpu;

use super::readback::Picture;
use super::{gpu, RenderError, SceneRenderer, ViewFrame, ViewResources};
use crate::scene::{Scene, View};

/// A device and queue of our own.
pub struct HeadlessGpu {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub adapter_info: wgpu::AdapterInfo,
    renderer: SceneRenderer,
}

impl HeadlessGpu {
    /// Opens a device (backends from `WGPU_BACKEND`, default Vulkan then GL).
    pub fn new() -> Result<Self, RenderError> {
        let backends = wgpu::Backends::from_env().unwrap_or(
            wgpu::Backends::VULKAN
                | wgpu::Backends::GL
                | wgpu::Backends::METAL
                | wgpu::Backends::DX12,
        );
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
            backends,
            flags: wgpu::InstanceFlags::from_build_config().with_env(),
            backend_options: wgpu::BackendOptions::from_env_or_default(),
            memory_budget_thresholds: wgpu::MemoryBudgetThresholds::default(),
            display: None,
        });
        let adapters = pollster::block_on(instance.enumerate_adapters(backends));
        let adapter = gpu::pick_adapter(&adapters).ok_or(RenderError::NoAdapter)?;
        let adapter_info = adapter.get_info();
        let (device, queue) =
            pollster::block_on(adapter.request_device(&gpu::device_descriptor(&adapter)))?;
        let renderer = SceneRenderer::new(&device);
        Ok(Self {
            device,
            queue,
            adapter_info,
            renderer,
        })
    }

    /// Renders `frames` frames of one view and returns how long each took, from recording
    /// to the GPU finishing (no readback). The first frame (mesh uploads) is not counted.
    pub fn time_frames(
        &mut self,
        scene: &Scene,
        view: &View,
        size: [u32; 2],
        frames: usize,
    ) -> Result<Vec<std::time::Duration>, RenderError> {
        let size = super::clamp_size(&self.device, size);
        let frame = ViewFrame::new(view, size);
        let mut resources = ViewResources::new(&self.device, &self.renderer, size);
        let mut times = Vec::with_capacity(frames);
        for i in 0..=frames {
            let started = std::time::Instant::now();
            self.renderer.submit(
                &self.device,
                &self.queue,
                scene,
                &frame,
                &mut resources,
                "lousa bench",
            );
            self.device.poll(wgpu::PollType::Wait {
                submission_index: None,
                timeout: Some(std::time::Duration::from_mins(1)),
            })?;
            if i > 0 {
                times.push(started.elapsed());
            }
        }
        Ok(times)
    }

    /// Renders one view of a scene at `size` pixels and reads it back.
    pub fn render(
        &mut self,
        scene: &Scene,
        view: &View,
        size: [u32; 2],
    ) -> Result<Picture, RenderError> {
        self.renderer
            .render_offscreen(&self.device, &self.queue, scene, view, size)
            .wait(&self.device)
    }
}
