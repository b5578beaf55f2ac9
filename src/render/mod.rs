//! The one renderer that draws any [`Scene`] through any [`View`], offscreen.
//!
//! Lessons never reach this module: they hand over data, and this module turns it into
//! draw calls. Pictures are rendered into a [`ViewTarget`] (multisampled colour and
//! depth/stencil, resolved into a texture) which egui shows as an image (see [`callback`]) and the
//! [`readback`] module copies out for PNG export and tests.

pub mod callback;
pub mod compute;
mod glsl;
pub mod gpu;
#[cfg(not(target_arch = "wasm32"))]
pub mod headless;
mod particles;
mod pipelines;
pub mod readback;
mod sources;
pub mod target;
pub mod warm_up;

use std::collections::HashMap;

use bytemuck::{Pod, Zeroable};
use egui_wgpu::wgpu;
use glam::{Mat3, Mat4, Vec4};
use wgpu::util::DeviceExt;

use crate::scene::mesh::MeshData;
use crate::scene::{Layers, MeshKind, Rgba, Scene, ShadowPaint, View, MAX_LIGHTS};
use pipelines::{Kind, Shading};
pub use target::ViewTarget;

/// Everything about one view that the GPU needs besides the scene.
#[derive(Clone, Copy, Debug)]
pub struct ViewFrame {
    /// `Z · clip_from_eye · eye_from_world`, as uploaded.
    pub gpu_clip_from_world: Mat4,
    pub eye_in_world: Vec4,
    pub layers: Layers,
    pub background: Rgba,
    pub size: [u32; 2],
}

impl ViewFrame {
    /// The frame for `view` rendered at `size` pixels.
    pub fn new(view: &View, size: [u32; 2]) -> Self {
        let size = [size[0].max(1), size[1].max(1)];
        let aspect = size[0] as f32 / size[1] as f32;
        Self {
            gpu_clip_from_world: view.camera.gpu_clip_from_world(aspect),
            eye_in_world: view.camera.eye_in_world(),
            layers: view.layers,
            background: view.background,
            size,
        }
    }
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct GpuLight {
    position: [f32; 4],
    color: [f32; 4],
    attenuation: [f32; 4],
    spot: [f32; 4],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct GpuFrame {
    clip_from_world: [[f32; 4]; 4],
    eye: [f32; 4],
    viewport: [f32; 4],
    ambient: [f32; 4],
    /// Particles: diameter in pixels, 1 / full speed, unused, unused.
    particle_style: [f32; 4],
    lights: [GpuLight; MAX_LIGHTS],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct MeshInstanceRaw {
    model: [[f32; 4]; 4],
    normal: [[f32; 3]; 3],
    ambient: [f32; 4],
    diffuse: [f32; 4],
    specular: [f32; 4],
    grid: [f32; 4],
}

/// A line, or a round point (a line of length zero with a radius).
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct LineRaw {
    start: [f32; 3],
    end: [f32; 3],
    color: [f32; 4],
    /// Width in pixels, dash length in pixels, a point's radius in pixels (0: a line).
    style: [f32; 3],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct VertexRaw {
    position: [f32; 3],
    normal: [f32; 3],
}

struct GpuMesh {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
}

/// A vertex buffer that grows (to the next power of two) when a frame needs more.
#[derive(Default)]
struct GrowingBuffer {
    buffer: Option<wgpu::Buffer>,
}

impl GrowingBuffer {
    fn upload(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, label: &str, bytes: &[u8]) {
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

/// Which pipeline a mesh draw uses.
#[derive(Clone, Copy, PartialEq, Eq)]
enum MeshPass {
    Opaque,
    /// Opaque, and marks its pixels as shadow receivers in the stencil.
    Receiver,
    Shadow {
        stencil_reference: u32,
        only_on_receivers: bool,
        /// [`crate::scene::ShadowPaint::Darken`]: subtracts from the alpha (see
        /// `darkening_resolve`) instead of blending a colour.
        darkens: bool,
    },
    Translucent,
}

// The stencil: bit 7 set = "not a shadow receiver" (the clear value), the low 7 bits hold
// the last shadow pass that darkened the pixel. A shadow of pass k (reference k + 1) draws
// where `k + 1 > stencil` — on receivers only (all 8 bits compared) or anywhere (7 bits) —
// and writes k + 1 into the low bits, so a pixel is darkened at most once per pass.
const STENCIL_CLEAR: u32 = 0x80;
const STENCIL_RECEIVER_BIT: u32 = 0x80;
const STENCIL_PASS_BITS: u32 = 0x7f;

/// What one view's pass draws: its resources, its mesh draws and the scene's shading.
#[derive(Clone, Copy)]
struct Drawing<'a> {
    resources: &'a ViewResources,
    draws: &'a [MeshDraw],
    shading: Shading,
}

struct MeshDraw {
    mesh: MeshKind,
    pass: MeshPass,
    first_instance: u32,
    instance_count: u32,
}

/// Pipelines and cached meshes, shared by all views.
pub struct SceneRenderer {
    frame_layout: wgpu::BindGroupLayout,
    pipelines: pipelines::Pipelines,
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
            pipelines: pipelines::Pipelines::new(&layout),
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
        let gpu_frame = frame_uniform(scene, frame, resources.target.size);
        queue.write_buffer(&resources.frame_uniform, 0, bytemuck::bytes_of(&gpu_frame));
        let (instances, draws) = mesh_draws(scene, frame);
        self.forget_stale_custom_meshes(scene);
        for draw in &draws {
            self.ensure_mesh(device, draw.mesh, scene);
        }
        resources.meshes.upload(
            device,
            queue,
            "lousa mesh instances",
            bytemuck::cast_slice(&instances),
        );
        let overlays = upload_overlays(device, queue, resources, scene, frame);
        let draw = visible_particles(scene, frame);
        let on_gpu = draw.and_then(|d| d.gpu_step.as_ref()).is_some_and(|step| {
            particles::GpuParticles::advance(&mut self.gpu_particles, device, queue, encoder, step)
        });
        resources
            .particles
            .upload(device, queue, draw.filter(|_| !on_gpu));
        let gpu_cloud = if on_gpu {
            self.gpu_particles.as_ref()
        } else {
            None
        };
        let particles_drawn = gpu_cloud.is_some() || resources.particles.is_loaded();
        let shading = scene_shading(scene);
        self.pipelines.prepare(
            device,
            shading,
            pipeline_kinds(&draws, &overlays, particles_drawn),
        );
        let mut pass = begin_view_pass(encoder, resources, frame);
        pass.set_bind_group(0, &resources.frame_bind_group, &[]);
        let drawing = Drawing {
            resources,
            draws: &draws,
            shading,
        };
        self.record(&mut pass, &drawing, &overlays, gpu_cloud);
    }

    /// Whether drawing `scene` through `frame` would make a pipeline not made yet (a view
    /// with particles always would: whether it draws them is known only once uploaded).
    pub fn would_make_pipelines(&self, scene: &Scene, frame: &ViewFrame) -> bool {
        let (shading, kinds) = pipelines_of(scene, frame);
        kinds
            .into_iter()
            .any(|kind| self.pipelines.get(kind, shading).is_none())
    }

    /// Lesson-made meshes change with the state: forget the ones this scene no longer has
    /// (once there are enough of them to matter).
    fn forget_stale_custom_meshes(&mut self, scene: &Scene) {
        let is_stale = |k: &MeshKind| matches!(k, MeshKind::Custom(key) if !scene.custom_meshes.contains_key(key));
        if self.meshes.keys().filter(|k| is_stale(k)).count() > 32 {
            self.meshes.retain(|k, _| !is_stale(k));
        }
    }

    /// The draws in order: opaque meshes, receivers, depth-tested lines and points,
    /// darkening shadows and their resolve, tinted shadows, translucent meshes, and the lines
    /// and points drawn on top.
    fn record(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        drawing: &Drawing,
        overlays: &OverlayRanges,
        gpu_cloud: Option<&particles::GpuParticles>,
    ) {
        let Drawing {
            resources, draws, ..
        } = *drawing;
        let use_pipeline = |pass: &mut wgpu::RenderPass<'_>, kind: Kind| match self
            .pipelines
            .get(kind, drawing.shading)
        {
            Some(pipeline) => {
                pass.set_pipeline(pipeline);
                true
            }
            None => false,
        };
        let draw_meshes =
            |pass: &mut wgpu::RenderPass<'_>, kind: Kind, which: &dyn Fn(MeshPass) -> bool| {
                if draws.iter().any(|d| which(d.pass)) && use_pipeline(pass, kind) {
                    self.draw_meshes(pass, drawing, which);
                }
            };
        // Lines and points, one buffer and one program.
        let draw_overlay =
            |pass: &mut wgpu::RenderPass<'_>, kind: Kind, range: std::ops::Range<u32>| {
                if !range.is_empty() && use_pipeline(pass, kind) {
                    draw_quads(pass, &resources.lines, LINE_STRIDE, range);
                }
            };
        draw_meshes(pass, Kind::MeshOpaque, &|p| p == MeshPass::Opaque);
        pass.set_stencil_reference(0);
        draw_meshes(pass, Kind::MeshReceiver, &|p| p == MeshPass::Receiver);
        draw_overlay(pass, Kind::Line { on_top: false }, overlays.depth_tested());
        // Made only for views that draw particles; `draw` skips an empty cloud.
        if use_pipeline(pass, Kind::Particles) {
            match gpu_cloud {
                Some(cloud) => cloud.draw(pass),
                None => resources.particles.draw(pass),
            }
        }
        // Each shadow draw picks its pipeline (paint, anywhere / on receivers) and stencil
        // reference. Darkening ones leave their sum in the alpha, resolved before the rest.
        let darkens = |p: MeshPass| matches!(p, MeshPass::Shadow { darkens: true, .. });
        if draws.iter().any(|d| darkens(d.pass)) {
            self.draw_meshes(pass, drawing, &darkens);
            if use_pipeline(pass, Kind::DarkeningResolve) {
                pass.draw(0..3, 0..1);
            }
        }
        self.draw_meshes(pass, drawing, &|p| {
            matches!(p, MeshPass::Shadow { darkens: false, .. })
        });
        draw_meshes(pass, Kind::MeshTranslucent, &|p| p == MeshPass::Translucent);
        draw_overlay(pass, Kind::Line { on_top: true }, overlays.on_top());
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
            shading,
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
                let Some(pipeline) = self.pipelines.get(
                    Kind::Shadow {
                        darkens,
                        only_on_receivers,
                    },
                    shading,
                ) else {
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
}

/// The shading and the pipelines drawing `scene` through `frame` would use (with particles
/// wherever the view has a cloud).
fn pipelines_of(scene: &Scene, frame: &ViewFrame) -> (Shading, Vec<Kind>) {
    let (_, draws) = mesh_draws(scene, frame);
    let (_, ranges) = overlays(scene, frame);
    let particles = visible_particles(scene, frame).is_some();
    (
        scene_shading(scene),
        pipeline_kinds(&draws, &ranges, particles),
    )
}

/// One shading for the whole scene (not per view): every view then shares its programs.
fn scene_shading(scene: &Scene) -> Shading {
    Shading::of(
        scene.meshes.iter().map(|m| m.material.shading),
        &scene.lights,
    )
}

/// The pipelines a view's draws use.
fn pipeline_kinds(draws: &[MeshDraw], overlays: &OverlayRanges, particles: bool) -> Vec<Kind> {
    let mut kinds: Vec<Kind> = draws
        .iter()
        .map(|d| match d.pass {
            MeshPass::Opaque => Kind::MeshOpaque,
            MeshPass::Receiver => Kind::MeshReceiver,
            MeshPass::Translucent => Kind::MeshTranslucent,
            MeshPass::Shadow {
                darkens,
                only_on_receivers,
                ..
            } => Kind::Shadow {
                darkens,
                only_on_receivers,
            },
        })
        .collect();
    if draws
        .iter()
        .any(|d| matches!(d.pass, MeshPass::Shadow { darkens: true, .. }))
    {
        kinds.push(Kind::DarkeningResolve);
    }
    for (kind, range) in [
        (Kind::Line { on_top: false }, overlays.depth_tested()),
        (Kind::Line { on_top: true }, overlays.on_top()),
    ] {
        if !range.is_empty() {
            kinds.push(kind);
        }
    }
    if particles {
        kinds.push(Kind::Particles);
    }
    kinds
}

const LINE_STRIDE: u64 = std::mem::size_of::<LineRaw>() as u64;

/// The frame uniform: the uploaded camera, the eye, the viewport and the lights.
fn frame_uniform(scene: &Scene, frame: &ViewFrame, [w, h]: [u32; 2]) -> GpuFrame {
    let mut lights = [GpuLight::zeroed(); MAX_LIGHTS];
    for (gpu, light) in lights.iter_mut().zip(&scene.lights) {
        *gpu = GpuLight {
            position: light.position.to_array(),
            color: light.color.extend(1.0).to_array(),
            attenuation: light
                .attenuation
                .extend(light.spot.map_or(0.0, |s| s.exponent))
                .to_array(),
            spot: light.spot.map_or([0.0, -1.0, 0.0, -2.0], |s| {
                s.direction.extend(s.cos_cutoff).to_array()
            }),
        };
    }
    GpuFrame {
        clip_from_world: frame.gpu_clip_from_world.to_cols_array_2d(),
        eye: frame.eye_in_world.to_array(),
        viewport: [w as f32, h as f32, 1.0 / w as f32, 1.0 / h as f32],
        // The light count is written into the shader (`pipelines::LightSet`), not sent.
        ambient: scene.ambient.extend(0.0).to_array(),
        particle_style: visible_particles(scene, frame).map_or([0.0; 4], |p| {
            let inverse_full_speed = if p.full_speed > 0.0 {
                1.0 / p.full_speed
            } else {
                0.0
            };
            [p.size_px, inverse_full_speed, 0.0, 0.0]
        }),
        lights,
    }
}

/// The particle cloud a view draws: the first one in its layers.
fn visible_particles<'s>(
    scene: &'s Scene,
    frame: &ViewFrame,
) -> Option<&'s crate::scene::particles::ParticleDraw> {
    scene
        .particles
        .iter()
        .find(|p| p.layers & frame.layers != 0)
}

/// Mesh instances and their draws: opaque (grouped by mesh), shadows (in pass order),
/// translucent (back to front).
fn mesh_draws(scene: &Scene, frame: &ViewFrame) -> (Vec<MeshInstanceRaw>, Vec<MeshDraw>) {
    let visible = |layers: Layers| layers & frame.layers != 0;
    let mut draws = MeshDraws::default();
    let mut opaque: Vec<_> = scene
        .meshes
        .iter()
        .filter(|m| visible(m.layers) && !m.material.is_translucent())
        .collect();
    opaque.sort_by_key(|m| (m.receives_shadows, m.mesh));
    for m in opaque {
        let pass = if m.receives_shadows {
            MeshPass::Receiver
        } else {
            MeshPass::Opaque
        };
        draws.push(m.mesh, pass, mesh_raw(m.world_from_object, &m.material));
    }
    shadow_draws(scene, frame, &mut draws);
    let mut translucent: Vec<_> = scene
        .meshes
        .iter()
        .filter(|m| visible(m.layers) && m.material.is_translucent())
        .map(|m| (depth_key(frame, m.world_from_object), m))
        .collect();
    translucent.sort_by(|a, b| b.0.total_cmp(&a.0));
    for (_, m) in translucent {
        draws.push(
            m.mesh,
            MeshPass::Translucent,
            mesh_raw(m.world_from_object, &m.material),
        );
    }
    (draws.instances, draws.draws)
}

/// Darkening shadows first (their resolve follows them), then tinted ones. Tinted ones take
/// stencil references above the darkening ones' (the stencil keeps the highest reference
/// drawn), so a darkening shadow never hides a tinted one.
fn shadow_draws(scene: &Scene, frame: &ViewFrame, draws: &mut MeshDraws) {
    let mut shadows: Vec<_> = scene
        .shadows
        .iter()
        .filter(|s| s.layers & frame.layers != 0)
        .collect();
    shadows.sort_by_key(|s| (matches!(s.paint, ShadowPaint::Tint(_)), s.pass));
    let reference_of = |pass: u8| u32::from(pass.min(crate::scene::MAX_SHADOW_PASS)) + 1;
    let darkening_references = shadows
        .iter()
        .filter(|s| matches!(s.paint, ShadowPaint::Darken(_)))
        .map(|s| reference_of(s.pass))
        .max()
        .unwrap_or(0);
    for s in shadows {
        let (material, darkens, stencil_reference) = match s.paint {
            ShadowPaint::Tint(color) => (
                crate::scene::Material::unlit(color),
                false,
                (darkening_references + reference_of(s.pass)).min(STENCIL_PASS_BITS),
            ),
            ShadowPaint::Darken(fraction) => (
                crate::scene::Material::unlit(Rgba::BLACK.with_alpha(fraction)),
                true,
                reference_of(s.pass),
            ),
        };
        draws.push(
            s.mesh,
            MeshPass::Shadow {
                stencil_reference,
                only_on_receivers: s.only_on_receivers,
                darkens,
            },
            mesh_raw(s.shadow_from_world * s.world_from_object, &material),
        );
    }
}

/// Instances in draw order, and the draws over them (consecutive opaque instances of one mesh
/// share a draw).
#[derive(Default)]
struct MeshDraws {
    instances: Vec<MeshInstanceRaw>,
    draws: Vec<MeshDraw>,
}

impl MeshDraws {
    fn push(&mut self, mesh: MeshKind, pass: MeshPass, raw: MeshInstanceRaw) {
        let index = self.instances.len() as u32;
        self.instances.push(raw);
        match self.draws.last_mut() {
            Some(last)
                if last.mesh == mesh
                    && last.pass == pass
                    && matches!(pass, MeshPass::Opaque | MeshPass::Receiver) =>
            {
                last.instance_count += 1;
            }
            _ => self.draws.push(MeshDraw {
                mesh,
                pass,
                first_instance: index,
                instance_count: 1,
            }),
        }
    }
}

/// How many lines and points are depth tested (the first ones) and how many in all.
struct OverlayRanges {
    depth_tested: u32,
    all: u32,
}

impl OverlayRanges {
    fn depth_tested(&self) -> std::ops::Range<u32> {
        0..self.depth_tested
    }
    fn on_top(&self) -> std::ops::Range<u32> {
        self.depth_tested..self.all
    }
}

/// Uploads the visible lines and points, depth-tested ones first, "on top" ones last.
fn upload_overlays(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    resources: &mut ViewResources,
    scene: &Scene,
    frame: &ViewFrame,
) -> OverlayRanges {
    let (lines, ranges) = overlays(scene, frame);
    resources.lines.upload(
        device,
        queue,
        "lousa line and point instances",
        bytemuck::cast_slice(&lines),
    );
    ranges
}

/// The visible lines and points, in one list drawn with one program: the depth-tested ones
/// first (lines, then points, as they are drawn), the "on top" ones last.
fn overlays(scene: &Scene, frame: &ViewFrame) -> (Vec<LineRaw>, OverlayRanges) {
    let visible = |layers: Layers| layers & frame.layers != 0;
    let mut marks: Vec<LineRaw> = Vec::new();
    let mut depth_tested = 0;
    for on_top in [false, true] {
        marks.extend(
            scene
                .lines
                .iter()
                .filter(|l| visible(l.layers) && l.on_top == on_top)
                .map(|l| LineRaw {
                    start: l.start.to_array(),
                    end: l.end.to_array(),
                    color: l.color.srgb_rgba(),
                    style: [l.width_px, l.dash_px, 0.0],
                }),
        );
        marks.extend(
            scene
                .points
                .iter()
                .filter(|p| visible(p.layers) && p.on_top == on_top)
                .map(|p| {
                    // The quad: the point's size and a pixel of margin on each side.
                    let radius = (0.5 * p.size_px).max(0.5);
                    LineRaw {
                        start: p.position.to_array(),
                        end: p.position.to_array(),
                        color: p.color.srgb_rgba(),
                        style: [2.0 * radius + 2.0, 0.0, radius],
                    }
                }),
        );
        if !on_top {
            depth_tested = marks.len() as u32;
        }
    }
    let ranges = OverlayRanges {
        depth_tested,
        all: marks.len() as u32,
    };
    (marks, ranges)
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

/// Distance used to sort translucent meshes (larger = farther = drawn first).
fn depth_key(frame: &ViewFrame, world_from_object: Mat4) -> f32 {
    let center = crate::math::divide_by_w(world_from_object * Vec4::W).unwrap_or_default();
    let clip = frame.gpu_clip_from_world * center.extend(1.0);
    if clip.w.abs() < 1e-9 {
        0.0
    } else {
        clip.z / clip.w
    }
}

fn mesh_raw(world_from_object: Mat4, material: &crate::scene::Material) -> MeshInstanceRaw {
    let linear = Mat3::from_mat4(world_from_object);
    let normal = if linear.determinant().abs() > 1e-12 {
        linear.inverse().transpose()
    } else {
        Mat3::IDENTITY
    };
    MeshInstanceRaw {
        model: world_from_object.to_cols_array_2d(),
        normal: normal.to_cols_array_2d(),
        ambient: material
            .ambient
            .extend(material.opacity.clamp(0.0, 1.0))
            .to_array(),
        diffuse: material.diffuse.extend(material.shading.code()).to_array(),
        specular: material.specular.extend(material.shininess).to_array(),
        grid: [material.grid_spacing.max(0.0), 0.45, 0.0, 0.0],
    }
}
