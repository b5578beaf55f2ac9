//! The long-lived GPU side of the renderer: pipelines, the meshes' buffers, each view's
//! target and buffers; and the drawing of a [`DrawList`] into them, phase by phase.

use std::collections::HashMap;

use egui_wgpu::wgpu;
use wgpu::util::DeviceExt;

use super::draw_list::{
    DrawList, MeshDraw, MeshPass, OverlayRanges, PipelineKind, ViewFrame, STENCIL_CLEAR,
};
use super::phases::{Phase, PHASES};
use super::pipelines::Pipelines;
use super::raw::{GpuFrame, LineRaw, MeshInstanceRaw, VertexRaw};
use super::readback::Readback;
use super::shader::LightingCode;
use super::target::ViewTarget;
use super::{gpu, particles};
use crate::scene::mesh::MeshData;
use crate::scene::{MeshKind, Scene, View};

struct GpuMesh {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
}

/// A vertex buffer that grows (to the next power of two) when a frame needs more.
#[derive(Default)]
pub(super) struct GrowingBuffer {
    pub(super) buffer: Option<wgpu::Buffer>,
}

impl GrowingBuffer {
    pub(super) fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        label: &str,
        bytes: &[u8],
    ) {
        if bytes.is_empty() {
            return;
        }
        let needed = bytes.len() as u64;
        if self.buffer.as_ref().is_none_or(|b| b.size() < needed) {
            self.buffer = Some(device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: needed.next_power_of_two().max(256),
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }));
        }
        if let Some(buffer) = &self.buffer {
            queue.write_buffer(buffer, 0, bytes);
        }
    }
}

/// Per-view GPU state: the picture and the buffers of the frame being drawn into it.
pub struct ViewResources {
    pub target: ViewTarget,
    frame_uniform: wgpu::Buffer,
    frame_bind_group: wgpu::BindGroup,
    meshes: GrowingBuffer,
    lines: GrowingBuffer,
    particles: particles::ParticleBuffers,
}

impl ViewResources {
    pub fn new(device: &wgpu::Device, renderer: &SceneRenderer, size: [u32; 2]) -> Self {
        let frame_uniform = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("lousa frame uniform"),
            size: std::mem::size_of::<GpuFrame>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let frame_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("lousa frame bind group"),
            layout: &renderer.frame_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: frame_uniform.as_entire_binding(),
            }],
        });
        Self {
            target: ViewTarget::new(device, clamp_size(device, size)),
            frame_uniform,
            frame_bind_group,
            meshes: GrowingBuffer::default(),
            lines: GrowingBuffer::default(),
            particles: particles::ParticleBuffers::default(),
        }
    }

    /// Recreates the picture when the view changed size.
    pub fn ensure_size(&mut self, device: &wgpu::Device, size: [u32; 2]) {
        let size = clamp_size(device, size);
        if self.target.size != size {
            self.target = ViewTarget::new(device, size);
        }
    }
}

/// A picture size within the limits: at least 1×1, at most [`gpu::MAX_PICTURE_SIDE`] and
/// the device's largest texture.
pub fn clamp_size(device: &wgpu::Device, size: [u32; 2]) -> [u32; 2] {
    let largest = gpu::MAX_PICTURE_SIDE.min(device.limits().max_texture_dimension_2d);
    size.map(|s| s.clamp(1, largest.max(1)))
}

/// Pipelines and cached meshes, shared by all views.
pub struct SceneRenderer {
    frame_layout: wgpu::BindGroupLayout,
    pipelines: Pipelines,
    meshes: HashMap<MeshKind, GpuMesh>,
    /// The particle cloud the GPU steps, when a scene asks for one.
    gpu_particles: Option<particles::GpuParticles>,
}

impl SceneRenderer {
    pub fn new(device: &wgpu::Device) -> Self {
        let frame_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("lousa frame layout"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: wgpu::BufferSize::new(std::mem::size_of::<GpuFrame>() as u64),
                },
                count: None,
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("lousa scene layout"),
            bind_group_layouts: &[Some(&frame_layout)],
            immediate_size: 0,
        });

        Self {
            pipelines: Pipelines::new(&layout),
            frame_layout,
            meshes: HashMap::new(),
            gpu_particles: None,
        }
    }

    /// The pipelines made so far (each is made the first time a scene needs it), by name:
    /// what a start-up compiles.
    pub fn pipelines_made(&self) -> Vec<String> {
        self.pipelines.made()
    }

    fn ensure_mesh(&mut self, device: &wgpu::Device, kind: MeshKind, scene: &Scene) {
        if self.meshes.contains_key(&kind) {
            return;
        }
        let data: MeshData = match kind {
            MeshKind::Custom(key) => match scene.custom_meshes.get(&key) {
                Some(data) => (**data).clone(),
                None => return,
            },
            _ => kind.build(),
        };
        if data.indices.is_empty() {
            return;
        }
        let vertices: Vec<VertexRaw> = data
            .positions
            .iter()
            .zip(&data.normals)
            .map(|(p, n)| VertexRaw {
                position: *p,
                normal: *n,
            })
            .collect();
        let mesh = GpuMesh {
            vertices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("lousa mesh vertices"),
                contents: bytemuck::cast_slice(&vertices),
                usage: wgpu::BufferUsages::VERTEX,
            }),
            indices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("lousa mesh indices"),
                contents: bytemuck::cast_slice(&data.indices),
                usage: wgpu::BufferUsages::INDEX,
            }),
            index_count: data.indices.len() as u32,
        };
        self.meshes.insert(kind, mesh);
    }

    /// Records the drawing of `scene` through `frame` into `resources.target`.
    pub fn render(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut ViewResources,
        scene: &Scene,
        frame: &ViewFrame,
    ) {
        resources.ensure_size(device, frame.size);
        let frame = ViewFrame {
            size: resources.target.size,
            ..*frame
        };
        let list = DrawList::of(scene, &frame);
        queue.write_buffer(
            &resources.frame_uniform,
            0,
            bytemuck::bytes_of(&list.frame_uniform),
        );
        self.forget_stale_custom_meshes(scene);
        for draw in &list.draws {
            self.ensure_mesh(device, draw.mesh, scene);
        }
        resources.meshes.upload(
            device,
            queue,
            "lousa mesh instances",
            bytemuck::cast_slice(&list.instances),
        );
        resources.lines.upload(
            device,
            queue,
            "lousa line and point instances",
            bytemuck::cast_slice(&list.overlays),
        );
        let on_gpu = list
            .particles
            .and_then(|d| d.gpu_step.as_ref())
            .is_some_and(|step| {
                particles::GpuParticles::advance(
                    &mut self.gpu_particles,
                    device,
                    queue,
                    encoder,
                    step,
                )
            });
        resources
            .particles
            .upload(device, queue, list.particles.filter(|_| !on_gpu));
        let gpu_cloud = if on_gpu {
            self.gpu_particles.as_ref()
        } else {
            None
        };
        let particles_drawn = gpu_cloud.is_some() || resources.particles.is_loaded();
        self.pipelines
            .prepare(device, list.lighting, list.pipeline_kinds(particles_drawn));
        let mut pass = begin_view_pass(encoder, resources, &frame);
        pass.set_bind_group(0, &resources.frame_bind_group, &[]);
        let drawing = Drawing {
            resources,
            draws: &list.draws,
            lighting: list.lighting,
        };
        for phase in PHASES {
            self.record(&mut pass, phase, &drawing, &list.overlay_ranges, gpu_cloud);
        }
    }

    /// Draws `scene` through `view` at `size` pixels into a picture of its own, submits it,
    /// and starts reading it back: the command line's and tests' pictures, and PNG export.
    pub fn render_offscreen(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &Scene,
        view: &View,
        size: [u32; 2],
    ) -> Readback {
        let frame = ViewFrame::new(view, clamp_size(device, size));
        let mut resources = ViewResources::new(device, self, frame.size);
        self.submit(
            device,
            queue,
            scene,
            &frame,
            &mut resources,
            "lousa offscreen",
        );
        Readback::start(
            device,
            queue,
            &resources.target.resolved,
            resources.target.size,
        )
    }

    /// Records the drawing of `scene` through `frame` into `resources` and submits it.
    pub fn submit(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &Scene,
        frame: &ViewFrame,
        resources: &mut ViewResources,
        label: &str,
    ) {
        let mut encoder =
            device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some(label) });
        self.render(device, queue, &mut encoder, resources, scene, frame);
        queue.submit([encoder.finish()]);
    }

    /// Whether drawing `scene` through `frame` would make a pipeline not made yet (a view
    /// with particles always would: whether it draws them is known only once uploaded).
    pub fn would_make_pipelines(&self, scene: &Scene, frame: &ViewFrame) -> bool {
        let list = DrawList::of(scene, frame);
        list.pipeline_kinds(list.particles.is_some())
            .into_iter()
            .any(|kind| self.pipelines.get(kind, list.lighting).is_none())
    }

    /// The draws of one phase (see [`PHASES`] for the order and why).
    fn record(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        phase: Phase,
        drawing: &Drawing,
        overlays: &OverlayRanges,
        gpu_cloud: Option<&particles::GpuParticles>,
    ) {
        let Drawing {
            resources, draws, ..
        } = *drawing;
        let use_pipeline = |pass: &mut wgpu::RenderPass<'_>, kind: PipelineKind| match self
            .pipelines
            .get(kind, drawing.lighting)
        {
            Some(pipeline) => {
                pass.set_pipeline(pipeline);
                true
            }
            None => false,
        };
        let draw_meshes = |pass: &mut wgpu::RenderPass<'_>,
                           kind: PipelineKind,
                           which: &dyn Fn(MeshPass) -> bool| {
            if draws.iter().any(|d| which(d.pass)) && use_pipeline(pass, kind) {
                self.draw_meshes(pass, drawing, which);
            }
        };
        // Lines and points, one buffer and one program.
        let draw_overlay =
            |pass: &mut wgpu::RenderPass<'_>, kind: PipelineKind, range: std::ops::Range<u32>| {
                if !range.is_empty() && use_pipeline(pass, kind) {
                    draw_quads(pass, &resources.lines, LINE_STRIDE, range);
                }
            };
        match phase {
            Phase::Opaque => {
                draw_meshes(pass, PipelineKind::MeshOpaque, &|p| p == MeshPass::Opaque);
            }
            Phase::Receivers => {
                pass.set_stencil_reference(0);
                draw_meshes(pass, PipelineKind::MeshReceiver, &|p| {
                    p == MeshPass::Receiver
                });
            }
            Phase::DepthTestedOverlays => draw_overlay(
                pass,
                PipelineKind::Line { on_top: false },
                overlays.depth_tested(),
            ),
            // Made only for views that draw particles; `draw` skips an empty cloud.
            Phase::Particles => {
                if use_pipeline(pass, PipelineKind::Particles) {
                    match gpu_cloud {
                        Some(cloud) => cloud.draw(pass),
                        None => resources.particles.draw(pass),
                    }
                }
            }
            // Each shadow draw picks its pipeline (paint, anywhere / on receivers) and stencil
            // reference. Darkening ones leave their sum in the alpha, resolved before the rest.
            Phase::DarkeningShadows => {
                let darkens = |p: MeshPass| matches!(p, MeshPass::Shadow { darkens: true, .. });
                if draws.iter().any(|d| darkens(d.pass)) {
                    self.draw_meshes(pass, drawing, &darkens);
                    if use_pipeline(pass, PipelineKind::DarkeningResolve) {
                        pass.draw(0..3, 0..1);
                    }
                }
            }
            Phase::TintedShadows => self.draw_meshes(pass, drawing, &|p| {
                matches!(p, MeshPass::Shadow { darkens: false, .. })
            }),
            Phase::Translucent => {
                draw_meshes(pass, PipelineKind::MeshTranslucent, &|p| {
                    p == MeshPass::Translucent
                });
            }
            Phase::OnTopOverlays => {
                draw_overlay(pass, PipelineKind::Line { on_top: true }, overlays.on_top());
            }
        }
    }

    /// The mesh draws of one kind of pass; shadow draws set their own pipeline and stencil
    /// reference.
    fn draw_meshes(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        drawing: &Drawing,
        which: &dyn Fn(MeshPass) -> bool,
    ) {
        let Drawing {
            resources,
            draws,
            lighting,
        } = *drawing;
        let Some(instance_buffer) = &resources.meshes.buffer else {
            return;
        };
        let instance_stride = std::mem::size_of::<MeshInstanceRaw>() as u64;
        for draw in draws.iter().filter(|d| which(d.pass)) {
            let Some(mesh) = self.meshes.get(&draw.mesh) else {
                continue;
            };
            if let MeshPass::Shadow {
                stencil_reference,
                only_on_receivers,
                darkens,
            } = draw.pass
            {
                let kind = PipelineKind::Shadow {
                    darkens,
                    only_on_receivers,
                };
                let Some(pipeline) = self.pipelines.get(kind, lighting) else {
                    continue;
                };
                pass.set_pipeline(pipeline);
                pass.set_stencil_reference(stencil_reference);
            }
            // Offsetting the binding (not `first_instance`) keeps WebGL2 happy.
            let start = u64::from(draw.first_instance) * instance_stride;
            let end = start + u64::from(draw.instance_count) * instance_stride;
            pass.set_vertex_buffer(0, mesh.vertices.slice(..));
            pass.set_vertex_buffer(1, instance_buffer.slice(start..end));
            pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..mesh.index_count, 0, 0..draw.instance_count);
        }
    }

    /// Lesson-made meshes change with the state: forget the ones this scene no longer has
    /// (once there are enough of them to matter).
    fn forget_stale_custom_meshes(&mut self, scene: &Scene) {
        let is_stale = |k: &MeshKind| matches!(k, MeshKind::Custom(key) if !scene.custom_meshes.contains_key(key));
        if self.meshes.keys().filter(|k| is_stale(k)).count() > 32 {
            self.meshes.retain(|k, _| !is_stale(k));
        }
    }
}

/// What one view's pass draws: its resources, its mesh draws and the scene's shading.
#[derive(Clone, Copy)]
struct Drawing<'a> {
    resources: &'a ViewResources,
    draws: &'a [MeshDraw],
    lighting: LightingCode,
}

/// The view's pass: clears to the background (given sRGB-encoded, as the picture stores
/// it), depth to 1 and the stencil to "not a receiver"; multisampled, resolved.
fn begin_view_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    resources: &ViewResources,
    frame: &ViewFrame,
) -> wgpu::RenderPass<'e> {
    let bg = frame.background;
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("lousa view"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: &resources.target.msaa_view,
            depth_slice: None,
            resolve_target: Some(&resources.target.resolved_view),
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color {
                    r: f64::from(bg.r),
                    g: f64::from(bg.g),
                    b: f64::from(bg.b),
                    a: 1.0,
                }),
                store: wgpu::StoreOp::Discard,
            },
        })],
        depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
            view: &resources.target.depth_view,
            depth_ops: Some(wgpu::Operations {
                load: wgpu::LoadOp::Clear(1.0),
                store: wgpu::StoreOp::Discard,
            }),
            stencil_ops: Some(wgpu::Operations {
                load: wgpu::LoadOp::Clear(STENCIL_CLEAR),
                store: wgpu::StoreOp::Discard,
            }),
        }),
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}

const LINE_STRIDE: u64 = std::mem::size_of::<LineRaw>() as u64;

/// Instanced quads (a line or a point each) over `range` of `buffer`.
fn draw_quads(
    pass: &mut wgpu::RenderPass<'_>,
    buffer: &GrowingBuffer,
    stride: u64,
    range: std::ops::Range<u32>,
) {
    if let (Some(buffer), false) = (&buffer.buffer, range.is_empty()) {
        let start = u64::from(range.start) * stride;
        let end = u64::from(range.end) * stride;
        pass.set_vertex_buffer(0, buffer.slice(start..end));
        pass.draw(0..6, 0..range.len() as u32);
    }
}
