//! The scene shader's render pipelines, grouped by what they draw: meshes, planar shadows,
//! and the line and point overlays.

use egui_wgpu::wgpu;

use super::{
    gpu, LineRaw, MeshInstanceRaw, PointRaw, VertexRaw, STENCIL_PASS_BITS, STENCIL_RECEIVER_BIT,
};

const MESH_VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 2] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
const MESH_INSTANCE_ATTRIBUTES: [wgpu::VertexAttribute; 11] = wgpu::vertex_attr_array![
    2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4,
    6 => Float32x3, 7 => Float32x3, 8 => Float32x3,
    9 => Float32x4, 10 => Float32x4, 11 => Float32x4,
    12 => Float32x4
];
const LINE_ATTRIBUTES: [wgpu::VertexAttribute; 4] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4, 3 => Float32x2];
const POINT_ATTRIBUTES: [wgpu::VertexAttribute; 3] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x4, 2 => Float32];

const MESH_BUFFERS: [Option<wgpu::VertexBufferLayout<'static>>; 2] = [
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
const LINE_BUFFERS: [Option<wgpu::VertexBufferLayout<'static>>; 1] =
    [Some(wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<LineRaw>() as u64,
        step_mode: wgpu::VertexStepMode::Instance,
        attributes: &LINE_ATTRIBUTES,
    })];
const POINT_BUFFERS: [Option<wgpu::VertexBufferLayout<'static>>; 1] =
    [Some(wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<PointRaw>() as u64,
        step_mode: wgpu::VertexStepMode::Instance,
        attributes: &POINT_ATTRIBUTES,
    })];

/// Pulls shadows towards the eye so they never fight with their floor.
const SHADOW_BIAS: wgpu::DepthBiasState = wgpu::DepthBiasState {
    constant: -8,
    slope_scale: -2.0,
    clamp: 0.0,
};

/// Darkening: the colour stays, the alpha loses the shadow's fraction (dst − src).
const DARKEN_BLEND: wgpu::BlendState = wgpu::BlendState {
    color: wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::Zero,
        dst_factor: wgpu::BlendFactor::One,
        operation: wgpu::BlendOperation::Add,
    },
    alpha: wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::One,
        dst_factor: wgpu::BlendFactor::One,
        operation: wgpu::BlendOperation::ReverseSubtract,
    },
};

/// The darkening resolve: colour × destination alpha, alpha back to 1.
const RESOLVE_BLEND: wgpu::BlendState = wgpu::BlendState {
    color: wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::Zero,
        dst_factor: wgpu::BlendFactor::DstAlpha,
        operation: wgpu::BlendOperation::Add,
    },
    alpha: wgpu::BlendComponent::REPLACE,
};

/// Writes the reference through `write_mask` where `compare` (reference against the stencil
/// through `read_mask`) holds, on both faces.
fn stencil_replace(
    compare: wgpu::CompareFunction,
    read_mask: u32,
    write_mask: u32,
) -> wgpu::StencilState {
    let face = wgpu::StencilFaceState {
        compare,
        fail_op: wgpu::StencilOperation::Keep,
        depth_fail_op: wgpu::StencilOperation::Keep,
        pass_op: wgpu::StencilOperation::Replace,
    };
    wgpu::StencilState {
        front: face,
        back: face,
        read_mask,
        write_mask,
    }
}

/// A shadow pass draws where its reference is greater than the stencil and writes it.
fn shadow_stencil(read_mask: u32) -> wgpu::StencilState {
    stencil_replace(wgpu::CompareFunction::Greater, read_mask, STENCIL_PASS_BITS)
}

/// A shadow receiver writes reference 0 through the receiver bit: it clears "not a
/// receiver".
fn receiver_stencil() -> wgpu::StencilState {
    stencil_replace(wgpu::CompareFunction::Always, 0xff, STENCIL_RECEIVER_BIT)
}

/// What distinguishes one pipeline from another.
struct Spec<'a> {
    label: &'a str,
    vs: &'a str,
    fs: &'a str,
    buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
    blend: Option<wgpu::BlendState>,
    depth_write: bool,
    depth_compare: wgpu::CompareFunction,
    stencil: wgpu::StencilState,
    bias: wgpu::DepthBiasState,
}

impl<'a> Spec<'a> {
    /// A mesh pipeline with the defaults: no blending, depth written and `Less`.
    fn mesh(label: &'a str) -> Self {
        Self {
            label,
            vs: "vs_mesh",
            fs: "fs_mesh",
            buffers: &MESH_BUFFERS,
            blend: None,
            depth_write: true,
            depth_compare: wgpu::CompareFunction::Less,
            stencil: wgpu::StencilState::default(),
            bias: wgpu::DepthBiasState::default(),
        }
    }

    /// A planar-shadow pipeline: blended, not written to depth, pulled towards the eye.
    fn shadow(label: &'a str, blend: wgpu::BlendState, read_mask: u32) -> Self {
        Self {
            blend: Some(blend),
            depth_write: false,
            depth_compare: wgpu::CompareFunction::LessEqual,
            stencil: shadow_stencil(read_mask),
            bias: SHADOW_BIAS,
            ..Self::mesh(label)
        }
    }

    /// A line or point pipeline, depth tested or drawn on top of everything.
    fn overlay(
        label: &'a str,
        shader: (&'a str, &'a str),
        buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
        on_top: bool,
    ) -> Self {
        Self {
            vs: shader.0,
            fs: shader.1,
            buffers,
            blend: Some(wgpu::BlendState::ALPHA_BLENDING),
            depth_write: !on_top,
            depth_compare: if on_top {
                wgpu::CompareFunction::Always
            } else {
                wgpu::CompareFunction::LessEqual
            },
            ..Self::mesh(label)
        }
    }
}

/// Builds pipelines from one shader and layout.
struct Maker<'a> {
    device: &'a wgpu::Device,
    layout: &'a wgpu::PipelineLayout,
    shader: &'a wgpu::ShaderModule,
}

impl Maker<'_> {
    fn make(&self, spec: Spec) -> wgpu::RenderPipeline {
        self.device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(spec.label),
                layout: Some(self.layout),
                vertex: wgpu::VertexState {
                    module: self.shader,
                    entry_point: Some(spec.vs),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    buffers: spec.buffers,
                },
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::TriangleList,
                    cull_mode: None,
                    ..Default::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: gpu::DEPTH_FORMAT,
                    depth_write_enabled: Some(spec.depth_write),
                    depth_compare: Some(spec.depth_compare),
                    stencil: spec.stencil,
                    bias: spec.bias,
                }),
                multisample: wgpu::MultisampleState {
                    count: gpu::SAMPLE_COUNT,
                    ..Default::default()
                },
                fragment: Some(wgpu::FragmentState {
                    module: self.shader,
                    entry_point: Some(spec.fs),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: gpu::PICTURE_FORMAT,
                        blend: spec.blend,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
    }
}

/// Meshes: opaque, opaque shadow receivers (they mark the stencil), translucent.
pub(super) struct MeshPipelines {
    pub opaque: wgpu::RenderPipeline,
    pub receiver: wgpu::RenderPipeline,
    pub translucent: wgpu::RenderPipeline,
}

/// Planar shadows: tinted or darkening, anywhere or only on receivers, and the resolve that
/// scales the colour by the alpha darkening shadows left (and resets the alpha).
pub(super) struct ShadowPipelines {
    pub tint_anywhere: wgpu::RenderPipeline,
    pub tint_on_receivers: wgpu::RenderPipeline,
    pub darken_anywhere: wgpu::RenderPipeline,
    pub darken_on_receivers: wgpu::RenderPipeline,
    pub darkening_resolve: wgpu::RenderPipeline,
}

impl ShadowPipelines {
    /// The pipeline of one shadow draw.
    pub fn for_draw(&self, darkens: bool, only_on_receivers: bool) -> &wgpu::RenderPipeline {
        match (darkens, only_on_receivers) {
            (false, true) => &self.tint_on_receivers,
            (false, false) => &self.tint_anywhere,
            (true, true) => &self.darken_on_receivers,
            (true, false) => &self.darken_anywhere,
        }
    }
}

/// Thick lines and round points, depth tested or on top.
pub(super) struct OverlayPipelines {
    pub line_depth: wgpu::RenderPipeline,
    pub line_on_top: wgpu::RenderPipeline,
    pub point_depth: wgpu::RenderPipeline,
    pub point_on_top: wgpu::RenderPipeline,
}

/// Every pipeline the scene shader needs. The shadows' and the particles' are made the
/// first time a scene has shadows or particles: in the browser each pipeline is a program
/// to compile, and the first lesson's first picture need not wait for six it does not use.
pub(super) struct Pipelines {
    pub mesh: MeshPipelines,
    pub overlay: OverlayPipelines,
    /// Made on first use (see [`Pipelines::prepare`]).
    pub shadow: Option<ShadowPipelines>,
    /// Particle clouds: opaque, depth tested, one quad per particle. Made on first use.
    pub particles: Option<wgpu::RenderPipeline>,
    layout: wgpu::PipelineLayout,
    shader: wgpu::ShaderModule,
}

impl Pipelines {
    pub fn new(
        device: &wgpu::Device,
        layout: &wgpu::PipelineLayout,
        shader: &wgpu::ShaderModule,
    ) -> Self {
        let maker = Maker {
            device,
            layout,
            shader,
        };
        Self {
            mesh: mesh_pipelines(&maker),
            overlay: overlay_pipelines(&maker),
            shadow: None,
            particles: None,
            layout: layout.clone(),
            shader: shader.clone(),
        }
    }

    /// Makes the pipelines a scene with (or without) shadows and particles needs.
    pub fn prepare(&mut self, device: &wgpu::Device, shadows: bool, particles: bool) {
        let maker = Maker {
            device,
            layout: &self.layout,
            shader: &self.shader,
        };
        if shadows && self.shadow.is_none() {
            self.shadow = Some(shadow_pipelines(&maker));
        }
        if particles && self.particles.is_none() {
            self.particles = Some(particle_pipeline(&maker));
        }
    }
}

fn mesh_pipelines(maker: &Maker) -> MeshPipelines {
    MeshPipelines {
        opaque: maker.make(Spec::mesh("lousa mesh opaque")),
        receiver: maker.make(Spec {
            stencil: receiver_stencil(),
            ..Spec::mesh("lousa mesh receiving shadows")
        }),
        translucent: maker.make(Spec {
            blend: Some(wgpu::BlendState::ALPHA_BLENDING),
            depth_write: false,
            ..Spec::mesh("lousa mesh translucent")
        }),
    }
}

fn shadow_pipelines(maker: &Maker) -> ShadowPipelines {
    let tint = wgpu::BlendState::ALPHA_BLENDING;
    ShadowPipelines {
        tint_anywhere: maker.make(Spec::shadow("lousa planar shadow", tint, STENCIL_PASS_BITS)),
        tint_on_receivers: maker.make(Spec::shadow("lousa planar shadow on receivers", tint, 0xff)),
        darken_anywhere: maker.make(Spec::shadow(
            "lousa planar shadow darkening",
            DARKEN_BLEND,
            STENCIL_PASS_BITS,
        )),
        darken_on_receivers: maker.make(Spec::shadow(
            "lousa planar shadow darkening receivers",
            DARKEN_BLEND,
            0xff,
        )),
        darkening_resolve: maker.make(Spec {
            vs: "vs_fullscreen",
            fs: "fs_darkening_resolve",
            buffers: &[],
            blend: Some(RESOLVE_BLEND),
            depth_write: false,
            depth_compare: wgpu::CompareFunction::Always,
            ..Spec::mesh("lousa darkening resolve")
        }),
    }
}

fn overlay_pipelines(maker: &Maker) -> OverlayPipelines {
    let line = ("vs_line", "fs_line");
    let point = ("vs_point", "fs_point");
    OverlayPipelines {
        line_depth: maker.make(Spec::overlay("lousa lines", line, &LINE_BUFFERS, false)),
        line_on_top: maker.make(Spec::overlay(
            "lousa lines on top",
            line,
            &LINE_BUFFERS,
            true,
        )),
        point_depth: maker.make(Spec::overlay("lousa points", point, &POINT_BUFFERS, false)),
        point_on_top: maker.make(Spec::overlay(
            "lousa points on top",
            point,
            &POINT_BUFFERS,
            true,
        )),
    }
}

fn particle_pipeline(maker: &Maker) -> wgpu::RenderPipeline {
    maker.make(Spec {
        blend: None,
        ..Spec::overlay(
            "lousa particles",
            ("vs_particle", "fs_particle"),
            &super::particles::BUFFERS,
            false,
        )
    })
}
