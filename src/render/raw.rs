//! What the GPU reads, byte for byte: the frame uniform and the instance and vertex records
//! (plain `Pod` structs), and the vertex buffer layouts the pipelines declare for them.

use bytemuck::{Pod, Zeroable};
use egui_wgpu::wgpu;

use crate::scene::MAX_LIGHTS;

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
pub struct GpuLight {
    pub position: [f32; 4],
    pub color: [f32; 4],
    pub attenuation: [f32; 4],
    pub spot: [f32; 4],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
pub struct GpuFrame {
    pub clip_from_world: [[f32; 4]; 4],
    pub eye: [f32; 4],
    pub viewport: [f32; 4],
    pub ambient: [f32; 4],
    /// Particles: diameter in pixels, 1 / full speed, unused, unused.
    pub particle_style: [f32; 4],
    pub lights: [GpuLight; MAX_LIGHTS],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
pub struct MeshInstanceRaw {
    pub model: [[f32; 4]; 4],
    pub normal: [[f32; 3]; 3],
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub grid: [f32; 4],
}

/// A line, or a round point (a line of length zero with a radius).
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
pub struct LineRaw {
    pub start: [f32; 3],
    pub end: [f32; 3],
    pub color: [f32; 4],
    /// Width in pixels, dash length in pixels, a point's radius in pixels (0: a line).
    pub style: [f32; 3],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
pub struct VertexRaw {
    pub position: [f32; 3],
    pub normal: [f32; 3],
}

const MESH_VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 2] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
const MESH_INSTANCE_ATTRIBUTES: [wgpu::VertexAttribute; 11] = wgpu::vertex_attr_array![
    2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4,
    6 => Float32x3, 7 => Float32x3, 8 => Float32x3,
    9 => Float32x4, 10 => Float32x4, 11 => Float32x4,
    12 => Float32x4
];
const LINE_ATTRIBUTES: [wgpu::VertexAttribute; 4] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4, 3 => Float32x3];

/// The mesh pipelines' vertex buffers: the mesh's vertices, then one instance per copy.
pub const MESH_BUFFERS: [Option<wgpu::VertexBufferLayout<'static>>; 2] = [
    Some(wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<VertexRaw>() as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &MESH_VERTEX_ATTRIBUTES,
    }),
    Some(wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<MeshInstanceRaw>() as u64,
        step_mode: wgpu::VertexStepMode::Instance,
        attributes: &MESH_INSTANCE_ATTRIBUTES,
    }),
];
/// The line-and-point pipeline's one instance buffer.
pub const LINE_BUFFERS: [Option<wgpu::VertexBufferLayout<'static>>; 1] =
    [Some(wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<LineRaw>() as u64,
        step_mode: wgpu::VertexStepMode::Instance,
        attributes: &LINE_ATTRIBUTES,
    })];

/// A particle cloud's columns (x, y, z, and the three of the velocity), one f32 buffer each.
pub const PARTICLE_COLUMNS: usize = 6;

const fn column(location: u32) -> [wgpu::VertexAttribute; 1] {
    [wgpu::VertexAttribute {
        format: wgpu::VertexFormat::Float32,
        offset: 0,
        shader_location: location,
    }]
}

const ATTRIBUTES: [[wgpu::VertexAttribute; 1]; PARTICLE_COLUMNS] = [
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
pub const PARTICLE_BUFFERS: [Option<wgpu::VertexBufferLayout<'static>>; PARTICLE_COLUMNS] = [
    Some(layout(0)),
    Some(layout(1)),
    Some(layout(2)),
    Some(layout(3)),
    Some(layout(4)),
    Some(layout(5)),
];
