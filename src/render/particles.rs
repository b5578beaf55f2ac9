//! Uploading and drawing a [`ParticleDraw`]: its six columns go to six vertex buffers read
//! per instance (one quad per particle), so the layout the simulation keeps is the one the
//! GPU reads. A cloud is uploaded again only when its version changes.

use egui_wgpu::wgpu;

use super::compute::{ColumnCompute, Columns};
use super::renderer::GrowingBuffer;
use crate::scene::particles::{GpuStep, ParticleDraw};

use super::raw::PARTICLE_COLUMNS as COLUMNS;

/// One view's copy of the cloud it shows.
#[derive(Default)]
pub(super) struct ParticleBuffers {
    columns: [GrowingBuffer; COLUMNS],
    version: u64,
    count: u32,
}

impl ParticleBuffers {
    /// Uploads `draw` unless this version is already there; `None` draws nothing.
    pub fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        draw: Option<&ParticleDraw>,
    ) {
        let Some(draw) = draw else {
            self.count = 0;
            return;
        };
        if draw.version == self.version && self.count > 0 {
            return;
        }
        let count = draw.columns.count();
        for (buffer, column) in self.columns.iter_mut().zip(draw.columns.columns()) {
            buffer.upload(
                device,
                queue,
                "lousa particle column",
                bytemuck::cast_slice(&column[..count]),
            );
        }
        self.version = draw.version;
        self.count = u32::try_from(count).unwrap_or(u32::MAX);
    }

    /// Whether there are particles to draw.
    pub fn is_loaded(&self) -> bool {
        self.count > 0
    }

    /// One instanced draw of every particle (the particle pipeline must be set).
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        if self.count == 0 {
            return;
        }
        let bytes = u64::from(self.count) * 4;
        for (slot, buffer) in self.columns.iter().enumerate() {
            let Some(buffer) = &buffer.buffer else {
                return;
            };
            pass.set_vertex_buffer(slot as u32, buffer.slice(..bytes));
        }
        pass.draw(0..6, 0..self.count);
    }
}

/// The cloud the GPU steps: the compute shader's buffers and how far they have gone.
pub(super) struct GpuParticles {
    run: u64,
    steps: u64,
    params: Vec<u8>,
    compute: ColumnCompute,
}

impl GpuParticles {
    /// Brings `slot` to `step` (creating it from the start, or starting again when the run
    /// changed or must go back) and records the steps still due. Returns whether the GPU's
    /// cloud can be drawn (false when the device cannot compute).
    pub fn advance(
        slot: &mut Option<Self>,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        step: &GpuStep,
    ) -> bool {
        let reusable = slot
            .as_ref()
            .is_some_and(|s| s.run == step.run && s.steps <= step.steps);
        if !reusable {
            let floats = step.start.floats();
            let columns = Columns {
                floats,
                generation: step.start.generation(),
            };
            match ColumnCompute::new(
                device,
                step.shader,
                step.entry_point,
                step.workgroup_size,
                &step.params,
                &columns,
            ) {
                Ok(compute) => {
                    *slot = Some(Self {
                        run: step.run,
                        steps: 0,
                        params: step.params.clone(),
                        compute,
                    });
                }
                Err(e) => {
                    log::warn!("particles stay on the CPU: {e}");
                    *slot = None;
                    return false;
                }
            }
        }
        let Some(cloud) = slot.as_mut() else {
            return false;
        };
        if cloud.params != step.params {
            cloud.compute.set_params(queue, &step.params);
            cloud.params.clone_from(&step.params);
        }
        let due = step.steps - cloud.steps;
        cloud
            .compute
            .record(encoder, u32::try_from(due).unwrap_or(u32::MAX));
        cloud.steps = step.steps;
        true
    }

    /// One instanced draw from the compute shader's buffers.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        let count = self.compute.count();
        if count == 0 {
            return;
        }
        let bytes = u64::from(count) * 4;
        for (slot, buffer) in self.compute.buffers().iter().take(COLUMNS).enumerate() {
            pass.set_vertex_buffer(slot as u32, buffer.slice(..bytes));
        }
        pass.draw(0..6, 0..count);
    }
}
