//! Uploading and drawing a [`ParticleDraw`]: its six columns go to six vertex buffers read
//! per instance (one quad per particle), so the layout the simulation keeps is the one the
//! GPU reads. A cloud is uploaded again only when its version changes.

use egui_wgpu::wgpu;

use super::GrowingBuffer;
use crate::scene::particles::ParticleDraw;

/// The columns: x, y, z, vx, vy, vz.
const COLUMNS: usize = 6;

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

const fn column(location: u32) -> [wgpu::VertexAttribute; 1] {
    [wgpu::VertexAttribute {
        format: wgpu::VertexFormat::Float32,
        offset: 0,
        shader_location: location,
    }]
}

const ATTRIBUTES: [[wgpu::VertexAttribute; 1]; COLUMNS] = [
    column(0),
    column(1),
    column(2),
    column(3),
    column(4),
    column(5),
];

const fn layout(index: usize) -> wgpu::VertexBufferLayout<'static> {
    wgpu::VertexBufferLayout {
        array_stride: 4,
        step_mode: wgpu::VertexStepMode::Instance,
        attributes: &ATTRIBUTES[index],
    }
}

/// The particle pipeline's vertex buffers: one f32 column each.
pub(super) const BUFFERS: [Option<wgpu::VertexBufferLayout<'static>>; COLUMNS] = [
    Some(layout(0)),
    Some(layout(1)),
    Some(layout(2)),
    Some(layout(3)),
    Some(layout(4)),
    Some(layout(5)),
];
