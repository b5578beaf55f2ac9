//! The WGSL of the scene's shader modules: one module per program and stage, each with exactly
//! one entry point and no override constants.
//!
//! That shape is what keeps a browser's start cheap. For each pipeline stage, wgpu's WebGL2
//! backend turns a module into GLSL; a module with several entry points, or with overrides,
//! is first cloned, cut down to the stage and validated again, and on this courseware's first
//! frame that repeated work was the largest part of the wasm the browser compiled twice (once
//! quickly, then optimised because it ran so much). A module of one entry point is written
//! out as it is.
//!
//! Each program's file (`wgsl/<program>.wgsl`) has a shared part, then `//// vertex` and
//! `//// fragment` sections; a module is the shared constants, the frame uniform, the helpers
//! its stage calls, the shared part and that stage's section.

use super::{LightSet, LightingCode, Program, Stage};

const FRAME: &str = include_str!("wgsl/frame.wgsl");
const COLOR: &str = include_str!("wgsl/color.wgsl");
const LIGHTING: &str = include_str!("wgsl/lighting.wgsl");
const UNLIT: &str = include_str!("wgsl/unlit.wgsl");
const QUAD: &str = include_str!("wgsl/quad.wgsl");

const VERTEX_MARK: &str = "//// vertex\n";
const FRAGMENT_MARK: &str = "//// fragment\n";

impl Program {
    /// Every program.
    #[cfg(test)]
    pub const ALL: [Program; 4] = [
        Program::Mesh,
        Program::Line,
        Program::Particle,
        Program::Darkening,
    ];

    fn file(self) -> &'static str {
        match self {
            Program::Mesh => include_str!("wgsl/mesh.wgsl"),
            Program::Line => include_str!("wgsl/line.wgsl"),
            Program::Particle => include_str!("wgsl/particle.wgsl"),
            Program::Darkening => include_str!("wgsl/darkening.wgsl"),
        }
    }

    /// The name of the entry point of its `stage`.
    pub fn entry_point(self, stage: Stage) -> &'static str {
        match (self, stage) {
            (Program::Mesh, Stage::Vertex) => "vs_mesh",
            (Program::Mesh, Stage::Fragment) => "fs_mesh",
            (Program::Line, Stage::Vertex) => "vs_line",
            (Program::Line, Stage::Fragment) => "fs_line",
            (Program::Particle, Stage::Vertex) => "vs_particle",
            (Program::Particle, Stage::Fragment) => "fs_particle",
            (Program::Darkening, Stage::Vertex) => "vs_fullscreen",
            (Program::Darkening, Stage::Fragment) => "fs_darkening_resolve",
        }
    }

    /// The helper files its `stage` calls into, with `shading` (already [`Self::shading_of`]
    /// the stage): the lighting model only where the shading lights something.
    fn helpers(self, stage: Stage, shading: LightingCode) -> &'static [&'static str] {
        match (self, stage) {
            // Gouraud lights the vertices; flat and Phong the fragments.
            (Program::Mesh, Stage::Vertex) if shading.gouraud => &[LIGHTING],
            (Program::Mesh, Stage::Vertex) => &[UNLIT],
            (Program::Mesh, Stage::Fragment) if shading.flat || shading.phong => &[COLOR, LIGHTING],
            (Program::Mesh, Stage::Fragment) => &[COLOR, UNLIT],
            (Program::Line | Program::Particle, Stage::Vertex) => &[QUAD],
            (Program::Particle, Stage::Fragment) => &[COLOR],
            _ => &[],
        }
    }

    /// The part of `shading` its `stage` depends on: the lighting code only concerns meshes,
    /// and their vertex stage only Gouraud.
    pub fn shading_of(self, stage: Stage, shading: LightingCode) -> LightingCode {
        match (self, stage) {
            // Gouraud's light is the vertex stage's.
            (Program::Mesh, Stage::Fragment) if !(shading.flat || shading.phong) => LightingCode {
                lights: LightSet::default(),
                ..shading
            },
            (Program::Mesh, Stage::Fragment) => shading,
            (Program::Mesh, Stage::Vertex) => LightingCode {
                gouraud: shading.gouraud,
                lights: if shading.gouraud {
                    shading.lights
                } else {
                    LightSet::default()
                },
                ..LightingCode::default()
            },
            _ => LightingCode::default(),
        }
    }
}

/// The WGSL of `program`'s `stage` module with the lighting code of `shading` (for meshes).
pub fn source(program: Program, stage: Stage, shading: LightingCode) -> String {
    let mut source = crate::scene::lighting::wgsl();
    if program == Program::Particle {
        source += &crate::scene::particles::wgsl();
    }
    if program == Program::Mesh {
        source += &shading.wgsl();
    }
    source += FRAME;
    let shading = program.shading_of(stage, shading);
    for helper in program.helpers(stage, shading) {
        if *helper == LIGHTING {
            source += &kept_parts(LIGHTING, |part| shading.lights.keeps(part));
        } else {
            source += helper;
        }
    }
    let (shared, vertex, fragment) = sections(program.file());
    source += shared;
    source += match stage {
        Stage::Vertex => vertex,
        Stage::Fragment => fragment,
    };
    source
}

/// `file` without the parts between `//// if NAME` and `//// end NAME` that `keep` refuses,
/// and without the marks.
fn kept_parts(file: &str, keep: impl Fn(&str) -> bool) -> String {
    let mut kept = String::with_capacity(file.len());
    let mut skipping: Option<&str> = None;
    for line in file.split_inclusive('\n') {
        let mark = line.trim();
        if let Some(name) = mark.strip_prefix("//// if ") {
            if skipping.is_none() && !keep(name) {
                skipping = Some(name);
            }
        } else if let Some(name) = mark.strip_prefix("//// end ") {
            if skipping == Some(name) {
                skipping = None;
            }
        } else if skipping.is_none() {
            kept += line;
        }
    }
    kept
}

/// A program file's shared part and its vertex and fragment sections (empty where a mark is
/// missing; the tests check that none is).
fn sections(file: &str) -> (&str, &str, &str) {
    let (shared, stages) = file.split_once(VERTEX_MARK).unwrap_or((file, ""));
    let (vertex, fragment) = stages.split_once(FRAGMENT_MARK).unwrap_or((stages, ""));
    (shared, vertex, fragment)
}

#[cfg(test)]
pub mod tests {
    use super::*;
    use egui_wgpu::wgpu::naga;

    fn every_light_set() -> impl Iterator<Item = LightSet> {
        (0..=crate::scene::MAX_LIGHTS as u8).flat_map(|count| {
            (0..4).map(move |bits| LightSet {
                count,
                positional: bits & 1 != 0,
                spot: bits & 2 != 0,
            })
        })
    }

    fn every_shading() -> impl Iterator<Item = LightingCode> {
        (0..8).flat_map(|bits| {
            every_light_set().map(move |lights| LightingCode {
                flat: bits & 1 != 0,
                gouraud: bits & 2 != 0,
                phong: bits & 4 != 0,
                lights,
            })
        })
    }

    fn one_light(positional: bool, spot: bool) -> LightSet {
        LightSet {
            count: 1,
            positional,
            spot,
        }
    }

    #[test]
    fn every_module_has_its_stage_s_entry_point_and_no_other() {
        for program in Program::ALL {
            for stage in [Stage::Vertex, Stage::Fragment] {
                let source = source(program, stage, LightingCode::default());
                let (mine, other) = match stage {
                    Stage::Vertex => ("@vertex", "@fragment"),
                    Stage::Fragment => ("@fragment", "@vertex"),
                };
                assert_eq!(source.matches(mine).count(), 1, "{program:?} {stage:?}");
                assert!(!source.contains(other), "{program:?} {stage:?}");
                assert!(!source.contains("override "), "{program:?} {stage:?}");
                let entry = format!("fn {}(", program.entry_point(stage));
                assert!(source.contains(&entry), "{program:?} {stage:?}");
                assert!(
                    !source.contains("////"),
                    "a mark left in {program:?} {stage:?}"
                );
            }
        }
    }

    /// `source` parsed and validated by naga (as wgpu does), or the error.
    pub(in crate::render) fn validated(
        source: &str,
    ) -> Result<(naga::Module, naga::valid::ModuleInfo), String> {
        let module = naga::front::wgsl::parse_str(source).map_err(|e| e.emit_to_string(source))?;
        let info = naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::empty(),
        )
        .validate(&module)
        .map_err(|e| format!("{e:?}"))?;
        Ok((module, info))
    }

    #[test]
    fn every_module_parses_and_validates() {
        for program in Program::ALL {
            for stage in [Stage::Vertex, Stage::Fragment] {
                for shading in every_shading() {
                    let source = source(program, stage, shading);
                    let validated = validated(&source).map(|_| ());
                    assert_eq!(validated, Ok(()), "{program:?} {stage:?} {shading:?}");
                }
            }
        }
    }

    #[test]
    fn a_stage_that_lights_nothing_carries_no_lighting_model() {
        let phong = LightingCode {
            phong: true,
            lights: one_light(false, false),
            ..LightingCode::default()
        };
        let model = "fn light_term(";
        assert!(!source(Program::Mesh, Stage::Vertex, phong).contains(model));
        assert!(source(Program::Mesh, Stage::Fragment, phong).contains(model));
        let gouraud = LightingCode {
            gouraud: true,
            lights: one_light(false, false),
            ..LightingCode::default()
        };
        assert!(source(Program::Mesh, Stage::Vertex, gouraud).contains(model));
        assert!(!source(Program::Mesh, Stage::Fragment, gouraud).contains(model));
        assert!(!source(Program::Mesh, Stage::Fragment, LightingCode::default()).contains(model));
        assert!(!source(Program::Mesh, Stage::Fragment, phong).contains("struct MeshIn"));
    }

    #[test]
    fn the_lighting_code_is_written_for_the_scene_s_lights() {
        let lit = |lights| {
            source(
                Program::Mesh,
                Stage::Fragment,
                LightingCode {
                    phong: true,
                    lights,
                    ..LightingCode::default()
                },
            )
        };
        let attenuation = "let a = light.attenuation;";
        let cone = "let cos_angle =";
        let the_loop = "for (var i = 0; i < LIGHT_COUNT;";
        let the_first = "light_term(frame.lights[0],";
        // One directional light: straight-line code, no attenuation, no cone.
        let directional = lit(one_light(false, false));
        assert!(directional.contains(the_first));
        for absent in [attenuation, cone, the_loop] {
            assert!(!directional.contains(absent), "{absent}");
        }
        assert!(directional.contains("const LIGHT_COUNT: i32 = 1;"));
        let spot = lit(one_light(true, true));
        assert!(spot.contains(attenuation) && spot.contains(cone));
        let several = lit(LightSet {
            count: 3,
            positional: true,
            spot: false,
        });
        assert!(several.contains(the_loop) && several.contains(attenuation));
        assert!(!several.contains(the_first) && !several.contains(cone));
        assert!(several.contains("const LIGHT_COUNT: i32 = 3;"));
        // No light: the ambient term alone.
        let dark = lit(LightSet::default());
        assert!(!dark.contains(the_first) && !dark.contains(the_loop));
    }

    #[test]
    fn a_scene_s_light_set_names_every_kind_of_light_it_has() {
        use crate::scene::{Light, Spot};
        use glam::Vec3;
        let sun = Light::directional(Vec3::Y, Vec3::ONE);
        let bulb = Light::point(Vec3::Y, Vec3::ONE);
        let mut spot = Light::point(Vec3::Y, Vec3::ONE);
        spot.spot = Some(Spot {
            direction: -Vec3::Y,
            cos_cutoff: 0.9,
            exponent: 2.0,
        });
        assert_eq!(LightSet::of(&[]), LightSet::default());
        assert_eq!(LightSet::of(&[sun]), one_light(false, false));
        assert_eq!(
            LightSet::of(&[sun, bulb]),
            LightSet {
                count: 2,
                positional: true,
                spot: false
            }
        );
        assert_eq!(LightSet::of(&[spot]), one_light(true, true));
        // Lights past the uniform's room are not drawn, and do not count.
        let many = vec![sun; crate::scene::MAX_LIGHTS + 2];
        let mut with_spot_beyond = many;
        with_spot_beyond.push(spot);
        assert_eq!(
            LightSet::of(&with_spot_beyond),
            LightSet {
                count: crate::scene::MAX_LIGHTS as u8,
                positional: false,
                spot: false
            }
        );
    }

    #[test]
    fn parts_are_kept_or_left_out_with_their_marks() {
        let file = "a\n//// if X\nx\n//// end X\n  //// if Y\ny\n  //// end Y\nb\n";
        assert_eq!(kept_parts(file, |_| true), "a\nx\ny\nb\n");
        assert_eq!(kept_parts(file, |name| name == "Y"), "a\ny\nb\n");
        assert_eq!(kept_parts(file, |_| false), "a\nb\n");
    }

    #[test]
    fn only_mesh_modules_depend_on_the_shading() {
        let lights = one_light(true, false);
        let gouraud = LightingCode {
            gouraud: true,
            phong: true,
            flat: false,
            lights,
        };
        assert_eq!(Program::Mesh.shading_of(Stage::Fragment, gouraud), gouraud);
        assert_eq!(
            Program::Mesh.shading_of(Stage::Vertex, gouraud),
            LightingCode {
                gouraud: true,
                lights,
                ..LightingCode::default()
            }
        );
        // A Gouraud-only fragment stage lights nothing: no light set tells it apart.
        let gouraud_only = LightingCode {
            phong: false,
            ..gouraud
        };
        assert_eq!(
            Program::Mesh
                .shading_of(Stage::Fragment, gouraud_only)
                .lights,
            LightSet::default()
        );
        assert_eq!(
            Program::Mesh.shading_of(
                Stage::Vertex,
                LightingCode {
                    gouraud: false,
                    ..gouraud
                }
            ),
            LightingCode::default()
        );
        assert_eq!(
            Program::Line.shading_of(Stage::Fragment, gouraud),
            LightingCode::default()
        );
    }

    #[test]
    fn the_phong_model_uses_the_shared_lighting_guards() {
        let source = source(Program::Mesh, Stage::Fragment, LightingCode::default());
        assert!(source.starts_with(&crate::scene::lighting::wgsl()));
        for name in [
            "MIN_DISTANCE",
            "MIN_ATTENUATION",
            "MIN_COSINE",
            "MIN_SHININESS",
        ] {
            assert!(
                source.contains(&format!("const {name}")),
                "{name} not declared"
            );
            assert!(
                LIGHTING.contains(name),
                "{name} not used by the lighting model"
            );
        }
        assert!(
            !LIGHTING.contains("1e-"),
            "a literal guard is back in the lighting model"
        );
        assert!(FRAME.contains("array<Light, MAX_LIGHTS>"));
        assert!(!FRAME.contains("array<Light, 4>"));
    }
}
