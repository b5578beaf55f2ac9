//! What a lesson asks the renderer to draw, as plain data (no wgpu here).
//!
//! A [`Scene`] holds meshes with model matrices and materials, planar shadow draws, lines,
//! points, labels, draggable handles and lights. Each item belongs to one or more *layers*;
//! each [`View`] shows the layers in its mask through its own camera.

pub mod camera;
pub mod clip;
pub mod color;
pub mod hierarchy;
pub mod mesh;
pub mod palette;
pub mod particles;

use glam::{Mat4, Vec3};

pub use camera::{Camera, OrbitCamera, View};
pub use color::Rgba;
pub use mesh::MeshKind;

/// A set of layers (bit mask).
pub type Layers = u32;
/// The 3D world, seen by most views.
pub const LAYER_WORLD: Layers = 1;
/// A second picture, e.g. the image on a projection plane.
pub const LAYER_IMAGE: Layers = 2;
/// Everything.
pub const LAYER_ALL: Layers = u32::MAX;

/// The id of the view every lesson has: the 3D world from an orbiting camera (a link's
/// `view=` and the `orbit_<view>` keys name it).
pub const WORLD_VIEW: &str = "world";

/// How a surface is lit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum ShadingMode {
    /// The material's diffuse colour, no lighting ("colour only").
    Unlit,
    /// One normal per triangle (from the surface itself), lit per fragment.
    Flat,
    /// Lit at the vertices, colours interpolated.
    Gouraud,
    /// Normals interpolated, lit per fragment.
    #[default]
    Phong,
}

impl ShadingMode {
    /// The number the shaders switch on.
    pub fn code(self) -> f32 {
        match self {
            ShadingMode::Unlit => 0.0,
            ShadingMode::Flat => 1.0,
            ShadingMode::Gouraud => 2.0,
            ShadingMode::Phong => 3.0,
        }
    }
}

/// Phong material coefficients per colour channel (linear RGB).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
    /// Shininess exponent α.
    pub shininess: f32,
    /// 1 = opaque; below 1 the surface is drawn blended, after the opaque ones.
    pub opacity: f32,
    pub shading: ShadingMode,
    /// Grid lines painted on the surface every `grid_spacing` units along world x and z
    /// (0 = none). Being part of the surface, they are shadowed with it.
    pub grid_spacing: f32,
}

impl Material {
    /// A plastic-like lit material of the given colour.
    pub fn lit(color: Rgba) -> Self {
        let c = color.linear_rgb();
        Self {
            ambient: c * 0.25,
            diffuse: c,
            specular: Vec3::splat(0.35),
            shininess: 32.0,
            opacity: color.a,
            shading: ShadingMode::Phong,
            grid_spacing: 0.0,
        }
    }

    /// A flat colour, no lighting.
    pub fn unlit(color: Rgba) -> Self {
        Self {
            ambient: Vec3::ZERO,
            diffuse: color.linear_rgb(),
            specular: Vec3::ZERO,
            shininess: 1.0,
            opacity: color.a,
            shading: ShadingMode::Unlit,
            grid_spacing: 0.0,
        }
    }

    pub fn with_opacity(mut self, opacity: f32) -> Self {
        self.opacity = opacity;
        self
    }

    pub fn is_translucent(&self) -> bool {
        self.opacity < 0.999
    }
}

/// One mesh drawn with a model matrix.
#[derive(Clone, Debug)]
pub struct MeshInstance {
    pub mesh: MeshKind,
    /// May be projective (e.g. a shadow or projection matrix); normals are then meaningless,
    /// so such instances should use an unlit material.
    pub world_from_object: Mat4,
    pub material: Material,
    pub layers: Layers,
    /// Planar shadows marked [`ShadowDraw::only_on_receivers`] fall only on such surfaces
    /// (e.g. the floor), so no shadow is drawn beyond the floor's edge.
    pub receives_shadows: bool,
}

/// A planar shadow: the mesh drawn again with `shadow_from_world · world_from_object`,
/// never painting a pixel twice within one `pass`.
///
/// Several [`ShadowPaint::Darken`] passes (e.g. from jittered light positions) add up to
/// the average of their hard shadows, which is how soft shadows are emulated without an
/// accumulation buffer.
#[derive(Clone, Debug)]
pub struct ShadowDraw {
    pub mesh: MeshKind,
    pub world_from_object: Mat4,
    pub shadow_from_world: Mat4,
    pub paint: ShadowPaint,
    /// Pass index 0..=[`MAX_SHADOW_PASS`]; pixels are darkened at most once per pass.
    pub pass: u8,
    pub layers: Layers,
    /// Draw only over surfaces that receive shadows (opaque meshes with `receives_shadows`).
    pub only_on_receivers: bool,
}

/// Highest shadow pass index (the stencil keeps 7 bits for it; darkening and tinted
/// shadows in one view share them, so together they should stay below it).
pub const MAX_SHADOW_PASS: u8 = 126;

/// How a planar shadow paints the pixels it covers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShadowPaint {
    /// Blended over what is there in this colour (a flattened, coloured copy of the mesh).
    Tint(Rgba),
    /// Takes away this fraction (0..=1) of the brightness of what is there. The fractions
    /// of different passes add up, they do not multiply: a pixel covered by k passes of
    /// fraction f keeps 1 − k·f of its colour, the average of the passes' hard shadows
    /// (what an accumulation buffer gives). The picture keeps the sum in steps of
    /// 1/[`DARKENING_STEPS`]; [`darkening_per_pass`] splits a total into such steps.
    Darken(f32),
}

/// The precision of the darkening a pixel accumulates (it lives in the picture's 8-bit alpha).
pub const DARKENING_STEPS: u32 = 255;

/// Splits `total` darkening into `passes` fractions that are whole steps of
/// 1/[`DARKENING_STEPS`] (so no rounding builds up pass after pass) and add up to `total`
/// rounded to a step; the fractions differ from `total / passes` by less than one step.
pub fn darkening_per_pass(total: f32, passes: usize) -> Vec<f32> {
    let passes = passes.max(1);
    let steps = (total.clamp(0.0, 1.0) * DARKENING_STEPS as f32).round() as usize;
    (0..passes)
        .map(|i| {
            let taken = (i + 1) * steps / passes - i * steps / passes;
            taken as f32 / DARKENING_STEPS as f32
        })
        .collect()
}

/// A line segment with a width in pixels.
#[derive(Clone, Copy, Debug)]
pub struct Line {
    pub start: Vec3,
    pub end: Vec3,
    pub color: Rgba,
    pub width_px: f32,
    /// Dash length in pixels; 0 = solid.
    pub dash_px: f32,
    /// Drawn on top of everything (no depth test).
    pub on_top: bool,
    pub layers: Layers,
}

/// A round marker with a size in pixels.
#[derive(Clone, Copy, Debug)]
pub struct Point {
    pub position: Vec3,
    pub color: Rgba,
    pub size_px: f32,
    pub on_top: bool,
    pub layers: Layers,
}

/// Text placed at a 3D position (drawn by the UI on top of the view).
#[derive(Clone, Debug)]
pub struct Label {
    pub position: Vec3,
    pub text: String,
    pub color: Rgba,
    pub layers: Layers,
}

/// A point the student can drag in the 3D view.
#[derive(Clone, Copy, Debug)]
pub struct Handle {
    /// Lesson-defined id, passed back in [`crate::lesson::Lesson::drag_handle`].
    pub id: u32,
    pub position: Vec3,
    /// Normal of the plane the handle moves in; `None` = parallel to the screen.
    pub plane_normal: Option<Vec3>,
    pub layers: Layers,
}

/// A light source (positions and directions in world space).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// `w = 1`: a point (or spot) light at `xyz`; `w = 0`: a directional light *towards* `xyz`.
    pub position: glam::Vec4,
    /// Linear RGB intensity.
    pub color: Vec3,
    /// Distance attenuation `1 / (a + b·d + c·d²)`.
    pub attenuation: Vec3,
    /// Spot: direction the cone points to, cosine of the cutoff angle, and exponent.
    pub spot: Option<Spot>,
}

/// The cone of a spot light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spot {
    pub direction: Vec3,
    pub cos_cutoff: f32,
    pub exponent: f32,
}

impl Light {
    /// A white point light without attenuation.
    pub fn point(position: Vec3, color: Vec3) -> Self {
        Self {
            position: position.extend(1.0),
            color,
            attenuation: Vec3::new(1.0, 0.0, 0.0),
            spot: None,
        }
    }

    /// A directional light shining from `towards` (world direction to the light).
    pub fn directional(towards: Vec3, color: Vec3) -> Self {
        Self {
            position: towards.normalize_or(Vec3::Y).extend(0.0),
            color,
            attenuation: Vec3::new(1.0, 0.0, 0.0),
            spot: None,
        }
    }
}

/// The renderer supports this many lights at once (WebGL2 uniform budget).
pub const MAX_LIGHTS: usize = 4;

/// The guards of the lighting formula: one definition for the shader (the renderer puts
/// [`lighting::wgsl`] in front of its source) and for the CPU reference of the shading lesson.
pub mod lighting {
    /// Smallest distance to a point light that l is divided by.
    pub const MIN_DISTANCE: f32 = 1e-6;
    /// Smallest value of the attenuation a + b·d + c·d².
    pub const MIN_ATTENUATION: f32 = 1e-6;
    /// Smallest cosine raised to a power (spot exponent, shininess).
    pub const MIN_COSINE: f32 = 1e-6;
    /// Smallest shininess α.
    pub const MIN_SHININESS: f32 = 1e-3;

    /// These constants (and [`super::MAX_LIGHTS`]) as WGSL declarations.
    pub fn wgsl() -> String {
        format!(
            "const MIN_DISTANCE: f32 = {MIN_DISTANCE:e};\n\
             const MIN_ATTENUATION: f32 = {MIN_ATTENUATION:e};\n\
             const MIN_COSINE: f32 = {MIN_COSINE:e};\n\
             const MIN_SHININESS: f32 = {MIN_SHININESS:e};\n\
             const MAX_LIGHTS: i32 = {};\n",
            super::MAX_LIGHTS
        )
    }
}

/// Everything a lesson draws.
#[derive(Clone, Debug)]
pub struct Scene {
    pub meshes: Vec<MeshInstance>,
    pub shadows: Vec<ShadowDraw>,
    pub lines: Vec<Line>,
    pub points: Vec<Point>,
    pub labels: Vec<Label>,
    pub handles: Vec<Handle>,
    /// At most [`MAX_LIGHTS`]; extra lights are ignored by the renderer.
    pub lights: Vec<Light>,
    /// Ambient light intensity (linear RGB).
    pub ambient: Vec3,
    /// Geometry for [`MeshKind::Custom`] keys.
    pub custom_meshes: std::collections::HashMap<u64, std::sync::Arc<mesh::MeshData>>,
    /// Particle clouds; a view draws the first one in its layers.
    pub particles: Vec<particles::ParticleDraw>,
}

impl Default for Scene {
    fn default() -> Self {
        Self {
            meshes: Vec::new(),
            shadows: Vec::new(),
            lines: Vec::new(),
            points: Vec::new(),
            labels: Vec::new(),
            handles: Vec::new(),
            lights: vec![Light::directional(
                Vec3::new(0.4, 0.9, 0.6),
                Vec3::splat(0.9),
            )],
            ambient: Vec3::splat(0.35),
            custom_meshes: std::collections::HashMap::new(),
            particles: Vec::new(),
        }
    }
}

impl Scene {
    /// An empty scene lit by one white directional light from `towards_light` (intensity
    /// 0.9) and an ambient of 0.3: how the lessons that light their solids plainly do it.
    pub fn lit_from(towards_light: Vec3) -> Self {
        Self {
            lights: vec![Light::directional(towards_light, Vec3::splat(0.9))],
            ambient: Vec3::splat(0.3),
            ..Self::default()
        }
    }

    pub fn mesh(
        &mut self,
        mesh: MeshKind,
        world_from_object: Mat4,
        material: Material,
        layers: Layers,
    ) -> &mut MeshInstance {
        self.meshes.push(MeshInstance {
            mesh,
            world_from_object,
            material,
            layers,
            receives_shadows: false,
        });
        let last = self.meshes.len() - 1;
        &mut self.meshes[last]
    }

    /// A floor on y = 0 from −half to half in x and z, with grid lines every unit.
    pub fn floor(&mut self, half: f32, color: Rgba, layers: Layers) -> &mut MeshInstance {
        let material = Material {
            specular: Vec3::splat(0.05),
            grid_spacing: 1.0,
            ..Material::lit(color)
        };
        let divisions = (2.0 * half).round().clamp(1.0, 256.0) as u32;
        let world_from_plane = Mat4::from_scale(Vec3::new(2.0 * half, 1.0, 2.0 * half));
        self.mesh(
            MeshKind::Grid { divisions },
            world_from_plane,
            material,
            layers,
        )
    }

    /// Registers lesson-made geometry under `key`; draw it with [`MeshKind::Custom`].
    pub fn custom_mesh(&mut self, key: u64, data: std::sync::Arc<mesh::MeshData>) -> MeshKind {
        self.custom_meshes.insert(key, data);
        MeshKind::Custom(key)
    }

    pub fn line(
        &mut self,
        start: Vec3,
        end: Vec3,
        color: Rgba,
        width_px: f32,
        layers: Layers,
    ) -> &mut Line {
        self.lines.push(Line {
            start,
            end,
            color,
            width_px,
            dash_px: 0.0,
            on_top: false,
            layers,
        });
        let last = self.lines.len() - 1;
        &mut self.lines[last]
    }

    pub fn point(
        &mut self,
        position: Vec3,
        color: Rgba,
        size_px: f32,
        layers: Layers,
    ) -> &mut Point {
        self.points.push(Point {
            position,
            color,
            size_px,
            on_top: false,
            layers,
        });
        let last = self.points.len() - 1;
        &mut self.points[last]
    }

    pub fn label(&mut self, position: Vec3, text: impl Into<String>, color: Rgba, layers: Layers) {
        self.labels.push(Label {
            position,
            text: text.into(),
            color,
            layers,
        });
    }

    /// An arrow: a line plus a cone for its head (head length `head` in world units).
    pub fn arrow(
        &mut self,
        from: Vec3,
        to: Vec3,
        color: Rgba,
        width_px: f32,
        head: f32,
        layers: Layers,
    ) {
        let along = to - from;
        let length = along.length();
        if !length.is_finite() || length < 1e-6 {
            return;
        }
        let direction = along / length;
        let head = head.min(length * 0.5);
        let base = to - direction * head;
        self.line(from, base, color, width_px, layers);
        let rotation = glam::Quat::from_rotation_arc(Vec3::Y, direction);
        let world_from_cone = Mat4::from_scale_rotation_translation(
            Vec3::new(head * 0.4, head, head * 0.4),
            rotation,
            base,
        );
        self.mesh(
            MeshKind::Cone,
            world_from_cone,
            Material::unlit(color),
            layers,
        );
    }

    /// The twelve edges of a box whose corners are numbered as [`mesh::cube_corners`] numbers
    /// them (a view volume, a frustum, a cube).
    pub fn box_edges(&mut self, corners: &[Vec3; 8], color: Rgba, width_px: f32, layers: Layers) {
        for (a, b) in mesh::CUBE_EDGES {
            self.line(corners[a], corners[b], color, width_px, layers);
        }
    }

    /// The canonical view volume [−1, 1]³, dashed: where normalization takes a view volume.
    pub fn canonical_cube(&mut self, layers: Layers) {
        let cube = mesh::cube_corners(Mat4::from_scale(Vec3::splat(2.0)));
        for (a, b) in mesh::CUBE_EDGES {
            self.line(cube[a], cube[b], palette::CANONICAL_CUBE, 1.5, layers)
                .dash_px = 6.0;
        }
    }

    /// The three coordinate axes from the origin (x red, y green, z blue), with labels.
    pub fn axes(&mut self, length: f32, layers: Layers) {
        let axes = [
            (Vec3::X, Rgba::AXIS_X, "x"),
            (Vec3::Y, Rgba::AXIS_Y, "y"),
            (Vec3::Z, Rgba::AXIS_Z, "z"),
        ];
        for (direction, color, name) in axes {
            self.arrow(
                Vec3::ZERO,
                direction * length,
                color,
                2.0,
                length * 0.08,
                layers,
            );
            self.label(direction * length * 1.08, name, color, layers);
        }
    }

    /// A square grid of lines in a plane through `center`, spanned by `u` and `v`.
    pub fn grid_lines(
        &mut self,
        center: Vec3,
        u: Vec3,
        v: Vec3,
        half_cells: i32,
        color: Rgba,
        layers: Layers,
    ) {
        let n = half_cells as f32;
        for i in -half_cells..=half_cells {
            let t = i as f32;
            self.line(
                center + u * t - v * n,
                center + u * t + v * n,
                color,
                1.0,
                layers,
            );
            self.line(
                center + v * t - u * n,
                center + v * t + u * n,
                color,
                1.0,
                layers,
            );
        }
    }

    pub fn handle(&mut self, id: u32, position: Vec3, plane_normal: Option<Vec3>, layers: Layers) {
        self.handles.push(Handle {
            id,
            position,
            plane_normal,
            layers,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn darkening_per_pass_adds_up_in_whole_steps() {
        for (total, passes) in [(0.55, 1), (0.55, 16), (0.55, 64), (0.3, 7), (1.0, 3)] {
            let fractions = darkening_per_pass(total, passes);
            assert_eq!(fractions.len(), passes);
            let steps: Vec<f32> = fractions
                .iter()
                .map(|f| f * DARKENING_STEPS as f32)
                .collect();
            assert!(steps.iter().all(|s| (s - s.round()).abs() < 1e-3));
            let sum: f32 = fractions.iter().sum();
            assert!((sum - total).abs() <= 0.5 / DARKENING_STEPS as f32 + 1e-5);
            let even = total / passes as f32;
            assert!(fractions
                .iter()
                .all(|f| (f - even).abs() < 1.0 / DARKENING_STEPS as f32));
        }
        assert_eq!(darkening_per_pass(0.5, 0).len(), 1);
        assert!(darkening_per_pass(f32::NAN, 4)
            .iter()
            .all(|f| f.is_finite()));
    }
}
