//! The scene shader's render pipelines, grouped by what they draw: meshes, planar shadows,
//! and the line and point overlays.

use std::collections::HashMap;

use egui_wgpu::wgpu;

use super::draw_list::{PipelineKind, STENCIL_PASS_BITS, STENCIL_RECEIVER_BIT};
use super::gpu;
use super::raw::{LINE_BUFFERS, MESH_BUFFERS, PARTICLE_BUFFERS};
use super::shader::{sources, LightingCode, Program, Stage};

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
struct Recipe<'a> {
    label: &'a str,
    program: Program,
    buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
    blend: Option<wgpu::BlendState>,
    depth_write: bool,
    depth_compare: wgpu::CompareFunction,
    stencil: wgpu::StencilState,
    bias: wgpu::DepthBiasState,
}

impl<'a> Recipe<'a> {
    /// A mesh pipeline with the defaults: no blending, depth written and `Less`.
    fn mesh(label: &'a str) -> Self {
        Self {
            label,
            program: Program::Mesh,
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
        program: Program,
        buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
        on_top: bool,
    ) -> Self {
        Self {
            program,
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

/// Builds pipelines from one layout and a program's two shader modules.
struct Maker<'a> {
    device: &'a wgpu::Device,
    layout: &'a wgpu::PipelineLayout,
    vertex: &'a wgpu::ShaderModule,
    fragment: &'a wgpu::ShaderModule,
}

impl Maker<'_> {
    fn make(&self, spec: Recipe) -> wgpu::RenderPipeline {
        self.device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(spec.label),
                layout: Some(self.layout),
                vertex: wgpu::VertexState {
                    module: self.vertex,
                    entry_point: Some(spec.program.entry_point(Stage::Vertex)),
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
                    module: self.fragment,
                    entry_point: Some(spec.program.entry_point(Stage::Fragment)),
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

/// How the pipeline of `kind` is made.
fn recipe(kind: PipelineKind) -> Recipe<'static> {
    let tint = wgpu::BlendState::ALPHA_BLENDING;
    let receivers_only = |only: bool| if only { 0xff } else { STENCIL_PASS_BITS };
    match kind {
        PipelineKind::MeshOpaque => Recipe::mesh("lousa mesh opaque"),
        PipelineKind::MeshReceiver => Recipe {
            stencil: receiver_stencil(),
            ..Recipe::mesh("lousa mesh receiving shadows")
        },
        PipelineKind::MeshTranslucent => Recipe {
            blend: Some(wgpu::BlendState::ALPHA_BLENDING),
            depth_write: false,
            ..Recipe::mesh("lousa mesh translucent")
        },
        PipelineKind::Shadow {
            darkens,
            only_on_receivers,
        } => Recipe::shadow(
            match (darkens, only_on_receivers) {
                (false, false) => "lousa planar shadow",
                (false, true) => "lousa planar shadow on receivers",
                (true, false) => "lousa planar shadow darkening",
                (true, true) => "lousa planar shadow darkening receivers",
            },
            if darkens { DARKEN_BLEND } else { tint },
            receivers_only(only_on_receivers),
        ),
        PipelineKind::DarkeningResolve => Recipe {
            program: Program::Darkening,
            buffers: &[],
            blend: Some(RESOLVE_BLEND),
            depth_write: false,
            depth_compare: wgpu::CompareFunction::Always,
            ..Recipe::mesh("lousa darkening resolve")
        },
        PipelineKind::Line { on_top } => Recipe::overlay(
            "lousa lines and points",
            Program::Line,
            &LINE_BUFFERS,
            on_top,
        ),
        PipelineKind::Particles => Recipe {
            blend: None,
            ..Recipe::overlay(
                "lousa particles",
                Program::Particle,
                &PARTICLE_BUFFERS,
                false,
            )
        },
    }
}

/// The scene shader's pipelines, each made the first time a scene needs it: in the browser
/// every pipeline is a program to compile (and, without a GPU, machine code to generate),
/// and a lesson's first picture need not wait for the ones it does not use.
pub(super) struct Pipelines {
    made: HashMap<(PipelineKind, LightingCode), wgpu::RenderPipeline>,
    /// Each stage's module (from written GLSL or not), made the first time a pipeline needs it.
    modules: HashMap<(Program, Stage, LightingCode, bool), wgpu::ShaderModule>,
    layout: wgpu::PipelineLayout,
}

/// The key of a pipeline: the shading only tells mesh pipelines apart.
fn key(kind: PipelineKind, shading: LightingCode) -> (PipelineKind, LightingCode) {
    if kind.is_lit() {
        (kind, shading)
    } else {
        (kind, LightingCode::default())
    }
}

impl Pipelines {
    /// None made yet.
    pub fn new(layout: &wgpu::PipelineLayout) -> Self {
        Self {
            made: HashMap::new(),
            modules: HashMap::new(),
            layout: layout.clone(),
        }
    }

    /// Makes those of `kinds` with `shading` not made yet.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        shading: LightingCode,
        kinds: impl IntoIterator<Item = PipelineKind>,
    ) {
        for kind in kinds {
            let key = key(kind, shading);
            if self.made.contains_key(&key) {
                continue;
            }
            let spec = recipe(kind);
            let written = super::shader::glsl::written_program(device, spec.program, key.1);
            let [vertex, fragment] =
                [(0, Stage::Vertex), (1, Stage::Fragment)].map(|(i, stage)| {
                    self.module(device, spec.program, stage, key.1, written.map(|w| w[i]))
                });
            let maker = Maker {
                device,
                layout: &self.layout,
                vertex: &vertex,
                fragment: &fragment,
            };
            self.made.insert(key, maker.make(spec));
        }
    }

    /// The module of `program`'s `stage` with the part of `shading` it depends on: from its
    /// written GLSL `glsl` where given, else from WGSL.
    fn module(
        &mut self,
        device: &wgpu::Device,
        program: Program,
        stage: Stage,
        shading: LightingCode,
        glsl: Option<&'static str>,
    ) -> wgpu::ShaderModule {
        let shading = program.shading_of(stage, shading);
        self.modules
            .entry((program, stage, shading, glsl.is_some()))
            .or_insert_with(|| match glsl {
                Some(source) => super::shader::glsl::module(device, program, stage, source),
                None => device.create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some(program.entry_point(stage)),
                    source: wgpu::ShaderSource::Wgsl(
                        sources::source(program, stage, shading).into(),
                    ),
                }),
            })
            .clone()
    }

    /// The pipelines made so far, sorted by name (a mesh pipeline's name ends in its
    /// shading).
    pub fn made(&self) -> Vec<String> {
        let mut kinds: Vec<String> = self
            .made
            .keys()
            .map(|&(kind, shading)| {
                if kind.is_lit() {
                    format!("{kind:?} {shading:?}")
                } else {
                    format!("{kind:?}")
                }
            })
            .collect();
        kinds.sort();
        kinds
    }

    /// The pipeline of `kind` with `shading`, once [`Pipelines::prepare`] made it.
    pub fn get(&self, kind: PipelineKind, shading: LightingCode) -> Option<&wgpu::RenderPipeline> {
        self.made.get(&key(kind, shading))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The draw list names a pipeline's program without the GPU; the recipe that makes the
    /// pipeline must agree.
    #[test]
    fn every_pipeline_draws_with_the_program_its_kind_names() {
        for kind in [
            PipelineKind::MeshOpaque,
            PipelineKind::MeshReceiver,
            PipelineKind::MeshTranslucent,
            PipelineKind::Shadow {
                darkens: true,
                only_on_receivers: false,
            },
            PipelineKind::DarkeningResolve,
            PipelineKind::Line { on_top: true },
            PipelineKind::Particles,
        ] {
            assert_eq!(recipe(kind).program, kind.program(), "{kind:?}");
        }
    }
    use crate::scene::ShadingMode;

    #[test]
    fn a_scene_s_shading_carries_exactly_the_lighting_code_of_its_modes() {
        let sun = [crate::scene::Light::directional(
            glam::Vec3::Y,
            glam::Vec3::ONE,
        )];
        assert_eq!(LightingCode::of([], &sun), LightingCode::default());
        // Unlit meshes need no lights, whatever shines.
        assert_eq!(
            LightingCode::of([ShadingMode::Unlit], &sun),
            LightingCode::default()
        );
        let phong = LightingCode::of(
            [ShadingMode::Unlit, ShadingMode::Phong, ShadingMode::Phong],
            &sun,
        );
        assert_eq!(
            phong,
            LightingCode {
                flat: false,
                gouraud: false,
                phong: true,
                lights: crate::render::shader::LightSet::of(&sun),
            }
        );
        assert_eq!(
            LightingCode::of([ShadingMode::Flat, ShadingMode::Gouraud], &sun).wgsl(),
            "const FLAT: bool = true;\nconst GOURAUD: bool = true;\nconst PHONG: bool = false;\n\
             const LIGHT_COUNT: i32 = 1;\n"
        );
    }

    #[test]
    fn only_mesh_and_shadow_pipelines_take_the_scene_s_shading() {
        let phong = LightingCode::of([ShadingMode::Phong], &[]);
        let shadow = PipelineKind::Shadow {
            darkens: true,
            only_on_receivers: false,
        };
        assert_eq!(key(shadow, phong), (shadow, phong));
        let line = PipelineKind::Line { on_top: true };
        assert_eq!(key(line, phong), (line, LightingCode::default()));
        assert_eq!(
            key(PipelineKind::MeshOpaque, phong),
            (PipelineKind::MeshOpaque, phong)
        );
    }
}
