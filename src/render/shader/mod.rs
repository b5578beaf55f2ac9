//! The scene's shaders: the keys that name a module (the program, its stage and, for meshes,
//! the shading — modes and lights — written into it), the WGSL of each module
//! ([`sources`], from the files in `wgsl/`), and the WebGL2 GLSL of the first pictures'
//! modules written ahead ([`glsl`], the files in `glsl/`).

pub mod glsl;
pub mod sources;

/// What a pipeline draws, as far as its shaders go.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Program {
    /// Meshes and their planar shadows.
    Mesh,
    /// Lines and round points.
    Line,
    Particle,
    /// The darkening shadows' resolve over the whole view.
    Darkening,
}

/// A pipeline stage with a shader.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Stage {
    Vertex,
    Fragment,
}

/// The lighting code a mesh pipeline's shaders carry (the constants `FLAT`, `GOURAUD`, `PHONG`
/// in front of their source): the shading modes a scene's meshes use, and the lights the
/// lighting code is written for. Unlit needs no code; a mode or a kind of light left out
/// costs no shader compile time, which a software rasterizer pays at start.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, Default)]
pub struct LightingCode {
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
pub struct LightSet {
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

impl LightingCode {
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
