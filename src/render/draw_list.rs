//! What one view draws of a scene, worked out on the CPU: the frame uniform, the mesh
//! instances and their draws (opaque, receivers, shadows, translucent), the lines and points,
//! the particle cloud, and the pipelines all of it needs. Nothing here touches the GPU, so it
//! is tested without one; [`super::renderer`] uploads and records it.

use bytemuck::Zeroable;
use glam::{Mat3, Mat4, Vec4};

use super::raw::{GpuFrame, GpuLight, LineRaw, MeshInstanceRaw};
use super::shader::{LightingCode, Program};
use crate::scene::particles::ParticleDraw;
use crate::scene::{Layers, MeshKind, Rgba, Scene, ShadowPaint, View, MAX_LIGHTS};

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

/// Which pipeline a mesh draw uses.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum MeshPass {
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
pub const STENCIL_CLEAR: u32 = 0x80;
pub const STENCIL_RECEIVER_BIT: u32 = 0x80;
pub const STENCIL_PASS_BITS: u32 = 0x7f;

/// One pipeline of the scene shader: what it draws and how it blends, tests and marks.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum PipelineKind {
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

impl PipelineKind {
    /// The program it draws with. Shadows are unlit, but they use the meshes' program all
    /// the same: sharing it costs a software rasterizer less than compiling a second,
    /// smaller one.
    pub fn program(self) -> Program {
        match self {
            PipelineKind::MeshOpaque
            | PipelineKind::MeshReceiver
            | PipelineKind::MeshTranslucent
            | PipelineKind::Shadow { .. } => Program::Mesh,
            PipelineKind::DarkeningResolve => Program::Darkening,
            PipelineKind::Line { .. } => Program::Line,
            PipelineKind::Particles => Program::Particle,
        }
    }

    /// Whether it uses the mesh program, whose lighting code [`LightingCode`] chooses.
    pub fn is_lit(self) -> bool {
        self.program() == Program::Mesh
    }
}

/// A run of instances drawn with one mesh and one pass.
pub struct MeshDraw {
    pub mesh: MeshKind,
    pub pass: MeshPass,
    pub first_instance: u32,
    pub instance_count: u32,
}

/// Everything one view draws of a scene.
pub struct DrawList<'s> {
    pub frame_uniform: GpuFrame,
    /// Mesh instances in draw order, and the draws over them.
    pub instances: Vec<MeshInstanceRaw>,
    pub draws: Vec<MeshDraw>,
    /// Lines and points: the depth-tested ones first, those on top last.
    pub overlays: Vec<LineRaw>,
    pub overlay_ranges: OverlayRanges,
    /// The particle cloud the view shows, if any.
    pub particles: Option<&'s ParticleDraw>,
    /// The lighting code of the mesh pipelines (one for the whole scene, not per view, so
    /// every view shares its programs).
    pub lighting: LightingCode,
}

impl<'s> DrawList<'s> {
    /// What `frame` shows of `scene`.
    pub fn of(scene: &'s Scene, frame: &ViewFrame) -> Self {
        let (instances, draws) = mesh_draws(scene, frame);
        let (overlays, overlay_ranges) = overlays(scene, frame);
        Self {
            frame_uniform: frame_uniform(scene, frame, frame.size),
            instances,
            draws,
            overlays,
            overlay_ranges,
            particles: visible_particles(scene, frame),
            lighting: scene_lighting(scene),
        }
    }

    /// The pipelines the draws use (the particles' where `particles_drawn`).
    pub fn pipeline_kinds(&self, particles_drawn: bool) -> Vec<PipelineKind> {
        pipeline_kinds(&self.draws, &self.overlay_ranges, particles_drawn)
    }
}

/// One lighting code for the whole scene (not per view): every view then shares its
/// programs.
fn scene_lighting(scene: &Scene) -> LightingCode {
    LightingCode::of(
        scene.meshes.iter().map(|m| m.material.shading),
        &scene.lights,
    )
}

/// The pipelines a view's draws use.
fn pipeline_kinds(
    draws: &[MeshDraw],
    overlays: &OverlayRanges,
    particles: bool,
) -> Vec<PipelineKind> {
    let mut kinds: Vec<PipelineKind> = draws
        .iter()
        .map(|d| match d.pass {
            MeshPass::Opaque => PipelineKind::MeshOpaque,
            MeshPass::Receiver => PipelineKind::MeshReceiver,
            MeshPass::Translucent => PipelineKind::MeshTranslucent,
            MeshPass::Shadow {
                darkens,
                only_on_receivers,
                ..
            } => PipelineKind::Shadow {
                darkens,
                only_on_receivers,
            },
        })
        .collect();
    if draws
        .iter()
        .any(|d| matches!(d.pass, MeshPass::Shadow { darkens: true, .. }))
    {
        kinds.push(PipelineKind::DarkeningResolve);
    }
    for (kind, range) in [
        (
            PipelineKind::Line { on_top: false },
            overlays.depth_tested(),
        ),
        (PipelineKind::Line { on_top: true }, overlays.on_top()),
    ] {
        if !range.is_empty() {
            kinds.push(kind);
        }
    }
    if particles {
        kinds.push(PipelineKind::Particles);
    }
    kinds
}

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
        // The light count is written into the shader (`shader::LightSet`), not sent.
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
pub struct OverlayRanges {
    depth_tested: u32,
    all: u32,
}

impl OverlayRanges {
    pub fn depth_tested(&self) -> std::ops::Range<u32> {
        0..self.depth_tested
    }
    pub fn on_top(&self) -> std::ops::Range<u32> {
        self.depth_tested..self.all
    }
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

pub fn mesh_raw(world_from_object: Mat4, material: &crate::scene::Material) -> MeshInstanceRaw {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Camera, Material, OrbitCamera, ShadowDraw, LAYER_WORLD, WORLD_VIEW};
    use glam::Vec3;

    fn frame() -> ViewFrame {
        let camera = Camera::Orbit(OrbitCamera::new(Vec3::ZERO, 30.0, 20.0, 10.0));
        ViewFrame::new(
            &View::new(WORLD_VIEW, "World", camera, LAYER_WORLD),
            [64, 48],
        )
    }

    fn shadow(paint: ShadowPaint, pass: u8) -> ShadowDraw {
        ShadowDraw {
            mesh: MeshKind::Cube,
            world_from_object: Mat4::IDENTITY,
            shadow_from_world: Mat4::IDENTITY,
            paint,
            pass,
            layers: LAYER_WORLD,
            only_on_receivers: true,
        }
    }

    #[test]
    fn opaque_meshes_share_draws_and_translucent_ones_come_last_back_to_front() {
        let mut scene = Scene::default();
        let red = Material::lit(Rgba::rgb(1.0, 0.0, 0.0));
        let glass = Material {
            opacity: 0.5,
            ..red
        };
        let at = |z: f32| Mat4::from_translation(Vec3::new(0.0, 0.0, z));
        scene.mesh(MeshKind::Cube, at(0.0), red, LAYER_WORLD);
        scene.mesh(MeshKind::Cube, at(1.0), red, LAYER_WORLD);
        scene.mesh(MeshKind::Cube, at(2.0), glass, LAYER_WORLD);
        scene.mesh(MeshKind::Cube, at(-2.0), glass, LAYER_WORLD);
        scene
            .floor(4.0, Rgba::rgb(0.5, 0.5, 0.5), LAYER_WORLD)
            .receives_shadows = true;
        // Not in the view's layers: not drawn.
        scene.mesh(MeshKind::Cube, at(5.0), red, 1 << 7);
        let list = DrawList::of(&scene, &frame());
        let passes: Vec<(MeshPass, u32)> = list
            .draws
            .iter()
            .map(|d| (d.pass, d.instance_count))
            .collect();
        assert_eq!(
            passes,
            vec![
                (MeshPass::Opaque, 2),
                (MeshPass::Receiver, 1),
                (MeshPass::Translucent, 1),
                (MeshPass::Translucent, 1),
            ]
        );
        assert_eq!(list.instances.len(), 5);
        let depth = |draw: &MeshDraw| {
            let model = list.instances[draw.first_instance as usize].model;
            depth_key(&frame(), Mat4::from_cols_array_2d(&model))
        };
        assert!(
            depth(&list.draws[2]) > depth(&list.draws[3]),
            "the farther one first"
        );
    }

    #[test]
    fn darkening_shadows_come_first_and_tinted_ones_take_higher_stencil_references() {
        let mut scene = Scene::default();
        scene
            .shadows
            .push(shadow(ShadowPaint::Tint(Rgba::BLACK), 0));
        scene.shadows.push(shadow(ShadowPaint::Darken(0.2), 1));
        scene.shadows.push(shadow(ShadowPaint::Darken(0.2), 0));
        let list = DrawList::of(&scene, &frame());
        let shadows: Vec<(bool, u32)> = list
            .draws
            .iter()
            .filter_map(|d| match d.pass {
                MeshPass::Shadow {
                    darkens,
                    stencil_reference,
                    ..
                } => Some((darkens, stencil_reference)),
                _ => None,
            })
            .collect();
        assert_eq!(shadows, vec![(true, 1), (true, 2), (false, 3)]);
        let kinds = list.pipeline_kinds(false);
        assert!(kinds.contains(&PipelineKind::DarkeningResolve));
        assert!(!kinds.contains(&PipelineKind::Particles));
    }

    #[test]
    fn lines_and_points_are_one_list_depth_tested_first_and_points_have_a_radius() {
        let mut scene = Scene::default();
        scene
            .line(Vec3::ZERO, Vec3::X, Rgba::BLACK, 2.0, LAYER_WORLD)
            .on_top = true;
        scene.point(Vec3::Y, Rgba::BLACK, 8.0, LAYER_WORLD);
        scene.line(Vec3::ZERO, Vec3::Z, Rgba::BLACK, 3.0, LAYER_WORLD);
        let list = DrawList::of(&scene, &frame());
        assert_eq!(list.overlay_ranges.depth_tested(), 0..2);
        assert_eq!(list.overlay_ranges.on_top(), 2..3);
        let point = list.overlays[1];
        assert_eq!(
            (point.start, point.end),
            (Vec3::Y.to_array(), Vec3::Y.to_array())
        );
        assert_eq!(
            point.style[2], 4.0,
            "a point is a segment of length zero with a radius"
        );
        assert_eq!(list.overlays[2].style[0], 2.0, "the line on top, last");
        let kinds = list.pipeline_kinds(false);
        assert!(kinds.contains(&PipelineKind::Line { on_top: false }));
        assert!(kinds.contains(&PipelineKind::Line { on_top: true }));
    }

    #[test]
    fn the_frame_uniform_holds_the_camera_the_viewport_and_the_lights() {
        let scene = Scene::default();
        let frame = frame();
        let list = DrawList::of(&scene, &frame);
        assert_eq!(
            list.frame_uniform.clip_from_world,
            frame.gpu_clip_from_world.to_cols_array_2d()
        );
        assert_eq!(
            list.frame_uniform.viewport,
            [64.0, 48.0, 1.0 / 64.0, 1.0 / 48.0]
        );
        assert_eq!(
            list.frame_uniform.lights[0].color[..3],
            scene.lights[0].color.to_array()
        );
        assert_eq!(
            list.frame_uniform.lights[1].color, [0.0; 4],
            "unused lights are zero"
        );
    }
}
