//! The one renderer that draws any [`Scene`](crate::scene::Scene) through any
//! [`View`](crate::scene::View), offscreen.
//!
//! Lessons never reach this module: they hand over data, and this module turns it into
//! draw calls. The work is split by lifetime: [`draw_list`] is what one view draws of a
//! scene, worked out on the CPU (tested without a GPU); [`renderer`] holds what lives long
//! (pipelines, meshes' buffers, each view's target) and records a draw list into a view's
//! pass, walking the [`phases`] in order; [`raw`] is the bytes the GPU reads and their
//! layouts; [`shader`] the shader modules. Pictures are rendered into a [`ViewTarget`]
//! (multisampled colour and depth/stencil, resolved into a texture) which egui shows as an
//! image (see [`callback`]) and the [`readback`] module copies out for PNG export and tests.

pub mod callback;
pub mod compute;
pub mod draw_list;
pub mod error;
pub mod gpu;
#[cfg(not(target_arch = "wasm32"))]
pub mod headless;
mod particles;
pub mod phases;
mod pipelines;
pub mod raw;
pub mod readback;
pub mod renderer;
pub mod shader;
pub mod target;
pub mod warm_up;

pub use draw_list::ViewFrame;
pub use error::RenderError;
pub use renderer::{clamp_size, SceneRenderer, ViewResources};
pub use target::ViewTarget;

#[cfg(test)]
mod tests {
    use std::collections::BTreeSet;

    use super::draw_list::DrawList;
    use super::shader::{glsl, LightingCode, Program, Stage};
    use super::ViewFrame;

    /// Every module the first picture of each lesson (its default state, every view) draws
    /// with, as (name, program, stage, shading).
    fn first_pictures_modules() -> Vec<(String, Program, Stage, LightingCode)> {
        let mut modules = Vec::new();
        let mut seen = BTreeSet::new();
        for lesson in crate::lessons::registry() {
            for lang in [crate::i18n::Language::Pt, crate::i18n::Language::En] {
                let scene = lesson.scene(lang);
                for view in lesson.views(lang) {
                    let frame = ViewFrame::new(&view, [64, 64]);
                    let list = DrawList::of(&scene, &frame);
                    let (shading, kinds) =
                        (list.lighting, list.pipeline_kinds(list.particles.is_some()));
                    for kind in kinds {
                        let program = kind.program();
                        for stage in [Stage::Vertex, Stage::Fragment] {
                            let shading = program.shading_of(stage, shading);
                            let name = glsl::name(program, stage, shading);
                            if seen.insert(name.clone()) {
                                modules.push((name, program, stage, shading));
                            }
                        }
                    }
                }
            }
        }
        modules
    }

    #[test]
    fn every_first_picture_s_module_is_written_as_naga_writes_it() {
        let rewrite = std::env::var_os("LOUSA_WRITE_GLSL").is_some();
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/render/shader/glsl");
        let needed = first_pictures_modules();
        for (name, program, stage, shading) in &needed {
            let text = glsl::tests::naga_glsl(*program, *stage, *shading);
            if rewrite {
                std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
                std::fs::write(dir.join(format!("{name}.glsl")), &text)
                    .unwrap_or_else(|e| panic!("{e}"));
                continue;
            }
            let written = glsl::written(name)
                .unwrap_or_else(|| panic!("{name} is drawn in a first picture but not in WRITTEN"));
            assert!(
                written == text,
                "src/render/shader/glsl/{name}.glsl is not what naga writes now \
                 (LOUSA_WRITE_GLSL=1 cargo test --lib render::tests rewrites it)"
            );
        }
        let needed: BTreeSet<&str> = needed.iter().map(|(name, ..)| name.as_str()).collect();
        let kept: BTreeSet<&str> = glsl::written_names().collect();
        assert_eq!(
            kept, needed,
            "WRITTEN holds exactly the first pictures' modules"
        );
    }
}
