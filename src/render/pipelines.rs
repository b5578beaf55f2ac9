//! The scene shader's render pipelines, grouped by what they draw: meshes, planar shadows,
//! and the line and point overlays.

use std::collections::HashMap;

use egui_wgpu::wgpu;

use super::sources::{self, Program, Stage};
use super::{gpu, LineRaw, MeshInstanceRaw, VertexRaw, STENCIL_PASS_BITS, STENCIL_RECEIVER_BIT};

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
    program: Program,
    buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
    blend: Option<wgpu::BlendState>,
    depth_write: bool,
    depth_compare: wgpu::CompareFunction,
    stencil: wgpu::StencilState,
    bias: wgpu::DepthBiasState,
}

/// The lighting code a mesh pipeline's shaders carry (the constants `FLAT`, `GOURAUD`, `PHONG`
/// in front of their source): the shading modes a scene's meshes use, and the lights the
/// lighting code is written for. Unlit needs no code; a mode or a kind of light left out
/// costs no shader compile time, which a software rasterizer pays at start.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, Default)]
pub(super) struct Shading {
    pub flat: bool,
    pub gouraud: bool,
    pub phong: bool,
    /// Empty unless a mode lights something.
    pub lights: LightSet,
}

/// The lights a lit shader is written for: as many as the frame uniform holds, and whether
/// any is positional (a point or a spot, `position.w > 0.5`, the shader's own test) or a
/// spot. The shader keeps every test it has at run time, so leaving out the code of a kind
/// no light is changes no pixel.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, Default)]
pub(super) struct LightSet {
    /// At most [`crate::scene::MAX_LIGHTS`], like the frame uniform's count.
    pub count: u8,
    pub positional: bool,
    pub spot: bool,
}

impl LightSet {
    /// The set of a scene's `lights` (those past the uniform's room are not drawn).
    pub fn of(lights: &[crate::scene::Light]) -> Self {
        let lights = &lights[..lights.len().min(crate::scene::MAX_LIGHTS)];
        Self {
            count: lights.len() as u8,
            positional: lights.iter().any(|l| l.position.w > 0.5),
            spot: lights.iter().any(|l| l.spot.is_some()),
        }
    }

    /// Whether the lighting code's part `name` (marked `//// if name`) is kept.
    pub fn keeps(self, name: &str) -> bool {
        match name {
            "ONE_LIGHT" => self.count == 1,
            "SEVERAL_LIGHTS" => self.count > 1,
            "POSITIONAL_LIGHTS" => self.positional,
            "SPOT_LIGHTS" => self.spot,
            _ => false,
        }
    }
}

impl Shading {
    /// The code for every mode in `modes`, lit by `lights`.
    pub fn of(
        modes: impl IntoIterator<Item = crate::scene::ShadingMode>,
        lights: &[crate::scene::Light],
    ) -> Self {
        use crate::scene::ShadingMode;
        let modes = modes.into_iter().fold(Self::default(), |s, mode| Self {
            flat: s.flat || mode == ShadingMode::Flat,
            gouraud: s.gouraud || mode == ShadingMode::Gouraud,
            phong: s.phong || mode == ShadingMode::Phong,
            lights: LightSet::default(),
        });
        Self {
            lights: if modes.lights_something() {
                LightSet::of(lights)
            } else {
                LightSet::default()
            },
            ..modes
        }
    }

    /// Whether any of its modes needs the lighting model.
    pub fn lights_something(self) -> bool {
        self.flat || self.gouraud || self.phong
    }

    /// Its WGSL declarations.
    pub fn wgsl(self) -> String {
        format!(
            "const FLAT: bool = {};\nconst GOURAUD: bool = {};\nconst PHONG: bool = {};\n\
             const LIGHT_COUNT: i32 = {};\n",
            self.flat, self.gouraud, self.phong, self.lights.count
        )
    }
}

impl<'a> Spec<'a> {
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
    fn make(&self, spec: Spec) -> wgpu::RenderPipeline {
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

/// One pipeline of the scene shader: what it draws and how it blends, tests and marks.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub(super) enum Kind {
    /// Opaque meshes.
    MeshOpaque,
    /// Opaque meshes that receive shadows: they mark their pixels in the stencil.
    MeshReceiver,
    /// Translucent meshes, blended, after everything opaque.
    MeshTranslucent,
    /// A planar shadow: tinted or darkening, anywhere or only on receivers.
    Shadow {
        darkens: bool,
        only_on_receivers: bool,
    },
    /// Scales the colour by the alpha darkening shadows left, and resets the alpha.
    DarkeningResolve,
    /// Thick lines and round points, depth tested or on top of everything.
    Line { on_top: bool },
    /// Particle clouds: opaque, depth tested, one quad per particle.
    Particles,
}

impl Kind {
    /// Whether it uses the mesh program, whose lighting code [`Shading`] chooses. Shadows are
    /// unlit, but they use it all the same: sharing the meshes' program costs a software
    /// rasterizer less than compiling a second, smaller one.
    fn is_lit(self) -> bool {
        self.program() == Program::Mesh
    }

    /// The program it draws with.
    pub fn program(self) -> Program {
        self.spec().program
    }

    /// How the pipeline is made.
    fn spec(self) -> Spec<'static> {
        let tint = wgpu::BlendState::ALPHA_BLENDING;
        let receivers_only = |only: bool| if only { 0xff } else { STENCIL_PASS_BITS };
        match self {
            Kind::MeshOpaque => Spec::mesh("lousa mesh opaque"),
            Kind::MeshReceiver => Spec {
                stencil: receiver_stencil(),
                ..Spec::mesh("lousa mesh receiving shadows")
            },
            Kind::MeshTranslucent => Spec {
                blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                depth_write: false,
                ..Spec::mesh("lousa mesh translucent")
            },
            Kind::Shadow {
                darkens,
                only_on_receivers,
            } => Spec::shadow(
                match (darkens, only_on_receivers) {
                    (false, false) => "lousa planar shadow",
                    (false, true) => "lousa planar shadow on receivers",
                    (true, false) => "lousa planar shadow darkening",
                    (true, true) => "lousa planar shadow darkening receivers",
                },
                if darkens { DARKEN_BLEND } else { tint },
                receivers_only(only_on_receivers),
            ),
            Kind::DarkeningResolve => Spec {
                program: Program::Darkening,
                buffers: &[],
                blend: Some(RESOLVE_BLEND),
                depth_write: false,
                depth_compare: wgpu::CompareFunction::Always,
                ..Spec::mesh("lousa darkening resolve")
            },
            Kind::Line { on_top } => Spec::overlay(
                "lousa lines and points",
                Program::Line,
                &LINE_BUFFERS,
                on_top,
            ),
            Kind::Particles => Spec {
                blend: None,
                ..Spec::overlay(
                    "lousa particles",
                    Program::Particle,
                    &super::particles::BUFFERS,
                    false,
                )
            },
        }
    }
}

/// The scene shader's pipelines, each made the first time a scene needs it: in the browser
/// every pipeline is a program to compile (and, without a GPU, machine code to generate),
/// and a lesson's first picture need not wait for the ones it does not use.
pub(super) struct Pipelines {
    made: HashMap<(Kind, Shading), wgpu::RenderPipeline>,
    /// Each stage's module (from written GLSL or not), made the first time a pipeline needs it.
    modules: HashMap<(Program, Stage, Shading, bool), wgpu::ShaderModule>,
    layout: wgpu::PipelineLayout,
}

/// The key of a pipeline: the shading only tells mesh pipelines apart.
fn key(kind: Kind, shading: Shading) -> (Kind, Shading) {
    if kind.is_lit() {
        (kind, shading)
    } else {
        (kind, Shading::default())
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
        shading: Shading,
        kinds: impl IntoIterator<Item = Kind>,
    ) {
        for kind in kinds {
            let key = key(kind, shading);
            if self.made.contains_key(&key) {
                continue;
            }
            let spec = kind.spec();
            let written = super::glsl::written_program(device, spec.program, key.1);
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
        shading: Shading,
        glsl: Option<&'static str>,
    ) -> wgpu::ShaderModule {
        let shading = program.shading_of(stage, shading);
        self.modules
            .entry((program, stage, shading, glsl.is_some()))
            .or_insert_with(|| match glsl {
                Some(source) => super::glsl::module(device, program, stage, source),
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
    pub fn get(&self, kind: Kind, shading: Shading) -> Option<&wgpu::RenderPipeline> {
        self.made.get(&key(kind, shading))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::ShadingMode;

    #[test]
    fn a_scene_s_shading_carries_exactly_the_lighting_code_of_its_modes() {
        let sun = [crate::scene::Light::directional(
            glam::Vec3::Y,
            glam::Vec3::ONE,
        )];
        assert_eq!(Shading::of([], &sun), Shading::default());
        // Unlit meshes need no lights, whatever shines.
        assert_eq!(Shading::of([ShadingMode::Unlit], &sun), Shading::default());
        let phong = Shading::of(
            [ShadingMode::Unlit, ShadingMode::Phong, ShadingMode::Phong],
            &sun,
        );
        assert_eq!(
            phong,
            Shading {
                flat: false,
                gouraud: false,
                phong: true,
                lights: LightSet::of(&sun),
            }
        );
        assert_eq!(
            Shading::of([ShadingMode::Flat, ShadingMode::Gouraud], &sun).wgsl(),
            "const FLAT: bool = true;\nconst GOURAUD: bool = true;\nconst PHONG: bool = false;\n\
             const LIGHT_COUNT: i32 = 1;\n"
        );
    }

    #[test]
    fn only_mesh_and_shadow_pipelines_take_the_scene_s_shading() {
        let phong = Shading::of([ShadingMode::Phong], &[]);
        let shadow = Kind::Shadow {
            darkens: true,
            only_on_receivers: false,
        };
        assert_eq!(key(shadow, phong), (shadow, phong));
        let line = Kind::Line { on_top: true };
        assert_eq!(key(line, phong), (line, Shading::default()));
        assert_eq!(key(Kind::MeshOpaque, phong), (Kind::MeshOpaque, phong));
    }
}
