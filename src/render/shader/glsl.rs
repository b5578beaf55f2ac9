//! The WebGL2 GLSL of the shader modules every lesson's first picture needs, written ahead of
//! time by naga and handed to the browser as it is.
//!
//! On WebGL2, wgpu turns each WGSL module into GLSL at run time: naga parses, validates and
//! writes it, in the page's main thread, on the way to the first frame (and the first calls of
//! that code run before the browser has optimised it). Here the GLSL of the modules a lesson
//! draws its first picture with is kept in `glsl/`, and those modules are made with wgpu's
//! GLSL passthrough instead: the browser compiles the text directly. Every other module (a
//! light or a shading mode the student switches on later) still goes through naga.
//!
//! A test writes each file again with naga, with the options wgpu's WebGL2 backend uses, and
//! fails when a file differs (`LOUSA_WRITE_GLSL=1 cargo test --lib render::tests` rewrites
//! them), or when a lesson's first picture needs a module that has no file.

use egui_wgpu::wgpu;

use super::{LightingCode, Program, Stage};

/// The names of the written modules.
#[cfg(test)]
pub(crate) fn written_names() -> impl Iterator<Item = &'static str> {
    WRITTEN.iter().map(|(name, _)| *name)
}

/// The written modules, by [`name`].
const WRITTEN: &[(&str, &str)] = &[
    ("vs_mesh-unlit", include_str!("glsl/vs_mesh-unlit.glsl")),
    (
        "fs_mesh-phong-1light",
        include_str!("glsl/fs_mesh-phong-1light.glsl"),
    ),
    (
        "fs_mesh-phong-1light-positional",
        include_str!("glsl/fs_mesh-phong-1light-positional.glsl"),
    ),
    ("vs_line", include_str!("glsl/vs_line.glsl")),
    ("fs_line", include_str!("glsl/fs_line.glsl")),
    ("vs_particle", include_str!("glsl/vs_particle.glsl")),
    ("fs_particle", include_str!("glsl/fs_particle.glsl")),
    ("vs_fullscreen", include_str!("glsl/vs_fullscreen.glsl")),
    (
        "fs_darkening_resolve",
        include_str!("glsl/fs_darkening_resolve.glsl"),
    ),
];

/// The name of `program`'s `stage` module with `shading` (already cut down to the part the
/// stage depends on): its entry point, and for meshes the shading modes and lights.
pub fn name(program: Program, stage: Stage, shading: LightingCode) -> String {
    let mut name = program.entry_point(stage).to_owned();
    if program == Program::Mesh {
        let modes = [
            (shading.flat, "flat"),
            (shading.gouraud, "gouraud"),
            (shading.phong, "phong"),
        ];
        let mut lit = false;
        for (_, mode) in modes.iter().filter(|(on, _)| *on) {
            name += "-";
            name += mode;
            lit = true;
        }
        if !lit {
            name += "-unlit";
        }
        let lights = shading.lights;
        if lights.count > 0 {
            name += "-";
            name += &lights.count.to_string();
            name += if lights.count > 1 { "lights" } else { "light" };
        }
        if lights.positional {
            name += "-positional";
        }
        if lights.spot {
            name += "-spot";
        }
    }
    name
}

/// The written GLSL of a module, if it is one of those.
pub(crate) fn written(name: &str) -> Option<&'static str> {
    WRITTEN
        .iter()
        .find(|(written, _)| *written == name)
        .map(|(_, source)| *source)
}

/// The written GLSL of `program`'s two stages with `shading`, where the device takes GLSL as
/// it is (WebGL2) and both stages are written; `None` otherwise, and the pipeline is made
/// from WGSL. Both or neither: wgpu cannot match a GLSL stage's outputs with a WGSL stage's
/// inputs.
pub fn written_program(
    device: &wgpu::Device,
    program: Program,
    shading: LightingCode,
) -> Option<[&'static str; 2]> {
    // Only a WebGL2 device has the passthrough: [`features`] asks for it nowhere else (every
    // device is requested through `gpu::device_descriptor`).
    if !device
        .features()
        .contains(wgpu::Features::PASSTHROUGH_SHADERS)
    {
        return None;
    }
    let stage = |stage| written(&name(program, stage, program.shading_of(stage, shading)));
    Some([stage(Stage::Vertex)?, stage(Stage::Fragment)?])
}

/// The module of `program`'s `stage` made from its written GLSL `source` (from
/// [`written_program`]).
pub fn module(
    device: &wgpu::Device,
    program: Program,
    stage: Stage,
    source: &'static str,
) -> wgpu::ShaderModule {
    let entry_point = wgpu::PassthroughShaderEntryPoint {
        name: program.entry_point(stage).into(),
        workgroup_size: (0, 0, 0),
    };
    // SAFETY: the text is what naga writes for WebGL2 from this module's validated WGSL,
    // with wgpu's own options for the scene's pipeline layout (one uniform block, at slot 0
    // as every block is by default); a test keeps the files equal to naga's output.
    unsafe {
        device.create_shader_module_passthrough(wgpu::ShaderModuleDescriptorPassthrough {
            label: Some(program.entry_point(stage)),
            entry_points: std::borrow::Cow::Owned(vec![entry_point]),
            glsl: Some(source.into()),
            ..Default::default()
        })
    }
}

/// The features to ask a device for so that [`module`] can be used: the passthrough, where
/// the adapter is WebGL2's (natively, the GL backend speaks desktop GLSL, the others none).
pub fn features(adapter: &wgpu::Adapter) -> wgpu::Features {
    if cfg!(target_arch = "wasm32") && adapter.get_info().backend == wgpu::Backend::Gl {
        adapter.features() & wgpu::Features::PASSTHROUGH_SHADERS
    } else {
        wgpu::Features::empty()
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use egui_wgpu::wgpu::naga;

    /// What wgpu's WebGL2 backend writes for the module (its options: GLSL ES 3.00 for
    /// WebGL, clip space adjusted, point size forced, the scene layout's uniform at slot 0).
    pub(crate) fn naga_glsl(program: Program, stage: Stage, shading: LightingCode) -> String {
        use naga::back::glsl;
        let wgsl = crate::render::shader::sources::source(program, stage, shading);
        let (module, info) = crate::render::shader::sources::tests::validated(&wgsl)
            .unwrap_or_else(|e| panic!("{program:?} {stage:?}: {e}"));
        let options = glsl::Options {
            version: glsl::Version::Embedded {
                version: 300,
                is_webgl: true,
            },
            writer_flags: glsl::WriterFlags::ADJUST_COORDINATE_SPACE
                | glsl::WriterFlags::FORCE_POINT_SIZE,
            binding_map: [(
                naga::ResourceBinding {
                    group: 0,
                    binding: 0,
                },
                0,
            )]
            .into_iter()
            .collect(),
            zero_initialize_workgroup_memory: true,
        };
        let pipeline_options = glsl::PipelineOptions {
            shader_stage: match stage {
                Stage::Vertex => naga::ShaderStage::Vertex,
                Stage::Fragment => naga::ShaderStage::Fragment,
            },
            entry_point: program.entry_point(stage).to_owned(),
            multiview: None,
        };
        let mut out = String::new();
        glsl::Writer::new(
            &mut out,
            &module,
            &info,
            &options,
            &pipeline_options,
            // wgpu's for GLSL ES: every check unchecked (naga's default).
            naga::proc::BoundsCheckPolicies::default(),
        )
        .and_then(|mut writer| writer.write())
        .unwrap_or_else(|e| panic!("{program:?} {stage:?}: {e}"));
        out
    }

    #[test]
    fn a_module_s_name_says_its_shading_and_lights() {
        use super::super::LightSet;
        let phong = LightingCode {
            phong: true,
            lights: LightSet {
                count: 1,
                positional: false,
                spot: false,
            },
            ..LightingCode::default()
        };
        assert_eq!(
            name(Program::Mesh, Stage::Fragment, phong),
            "fs_mesh-phong-1light"
        );
        let many = LightingCode {
            flat: true,
            lights: LightSet {
                count: 3,
                positional: true,
                spot: true,
            },
            ..phong
        };
        assert_eq!(
            name(Program::Mesh, Stage::Fragment, many),
            "fs_mesh-flat-phong-3lights-positional-spot"
        );
        assert_eq!(
            name(Program::Mesh, Stage::Vertex, LightingCode::default()),
            "vs_mesh-unlit"
        );
        assert_eq!(name(Program::Line, Stage::Vertex, phong), "vs_line");
    }
}
