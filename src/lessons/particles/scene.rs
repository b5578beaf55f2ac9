//! What the views draw: the ground, the particles (one instanced draw, coloured by speed),
//! the field as arrows on a horizontal slice, the terms' handles (attractors, the spring's
//! anchor, the vortex's centre and axis, the emitter), and the tracked particle with its
//! velocity. In comparison mode one view per integrator, each with its own particles.

use std::sync::Arc;

use glam::{Mat4, Vec3};

use super::emitter::EmitterShape;
use super::gpu_params::{params_bytes, ENTRY_POINT, STEP_WGSL, WORKGROUP_SIZE};
use super::report::integrator_key;
use super::run::Lane;
use super::Particles;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Lesson, Picture};
use crate::scene::particles::{GpuStep, ParticleDraw, ParticleStart};
use crate::scene::{palette, Camera, Layers, Material, MeshKind, Rgba, Scene, View, LAYER_WORLD};

pub(super) const HANDLE_ATTRACTOR: u32 = 1;
pub(super) const HANDLE_ANCHOR: u32 = 3;
pub(super) const HANDLE_VORTEX: u32 = 4;
pub(super) const HANDLE_EMITTER: u32 = 5;

/// The layer of comparison lane `i` (the world layer is the main cloud's).
fn lane_layer(i: usize) -> Layers {
    1 << (4 + i)
}

/// Every layer that shows the field and its handles.
fn field_layers(lanes: usize) -> Layers {
    (0..lanes).fold(LAYER_WORLD, |layers, i| layers | lane_layer(i))
}

/// Half the side of the floor and of the arrows' slice.
const FLOOR_HALF: f32 = 6.0;
/// Arrows per side of the slice.
const ARROWS_PER_SIDE: usize = 9;
const ATTRACT: Rgba = Rgba::rgb(1.0, 0.55, 0.2);
const REPEL: Rgba = Rgba::rgb(0.4, 0.75, 1.0);
const FIELD_ARROW: Rgba = Rgba::rgb(0.55, 0.85, 0.55);

impl Picture for Particles {
    fn scene(&self, lang: Language) -> Scene {
        let t = self.text(lang);
        let mut scene = Scene::default();
        let lanes = self.run.lanes.len();
        let layers = field_layers(lanes);
        self.add_ground(&mut scene, layers);
        self.add_particles(&mut scene);
        if self.config.arrows {
            self.add_field_arrows(&mut scene, layers);
        }
        self.add_terms(&mut scene, t, layers);
        self.add_emitter(&mut scene, layers);
        self.add_tracked(&mut scene, t);
        scene
    }

    fn views(&self, lang: Language) -> Vec<View> {
        let t = self.text(lang);
        let camera = Camera::Orbit(self.camera);
        let mut views = vec![View::world(t.get("view_world"), self.camera, LAYER_WORLD)];
        if self.run.lanes.is_empty() {
            return views;
        }
        const LANE_IDS: [&str; 4] = ["euler", "symplectic", "verlet", "rk4"];
        for (i, lane) in self.run.lanes.iter().enumerate() {
            views.push(View::new(
                LANE_IDS[i.min(3)],
                t.get(integrator_key(lane.integrator)),
                camera,
                lane_layer(i),
            ));
        }
        views
    }
}

impl Particles {
    /// The floor at y = 0: solid when the ground bounces, faint when particles pass it.
    fn add_ground(&self, scene: &mut Scene, layers: Layers) {
        let opacity = if self.config.ground.is_some() {
            1.0
        } else {
            0.25
        };
        scene.floor(FLOOR_HALF, palette::FLOOR.with_alpha(opacity), layers);
    }

    fn add_particles(&self, scene: &mut Scene) {
        let size_px = particle_size(self.config.count);
        let full_speed = self.full_speed();
        let gpu_step = self.run.gpu_start.as_ref().map(|start| GpuStep {
            run: self.run.id,
            steps: self.run.steps,
            start: Arc::clone(start) as Arc<dyn ParticleStart>,
            shader: STEP_WGSL,
            entry_point: ENTRY_POINT,
            workgroup_size: WORKGROUP_SIZE,
            params: params_bytes(
                &self.config.field(),
                Some(&self.config.emitter()),
                self.config.integrator,
                self.config.dt,
                self.config.seed_u32(),
                start.len() as u32,
            ),
        });
        scene.particles.push(ParticleDraw {
            columns: Arc::clone(&self.run.cloud)
                as Arc<dyn crate::scene::particles::ParticleColumns>,
            gpu_step,
            version: self.run.version,
            size_px,
            full_speed,
            layers: LAYER_WORLD,
        });
        for (i, Lane { cloud, version, .. }) in self.run.lanes.iter().enumerate() {
            scene.particles.push(ParticleDraw {
                columns: Arc::clone(cloud) as Arc<dyn crate::scene::particles::ParticleColumns>,
                gpu_step: None,
                version: *version,
                size_px: particle_size(cloud.len()),
                full_speed,
                layers: lane_layer(i),
            });
        }
    }

    /// The speed drawn red: the emitter's speed, or what a fall or a spring gives over the
    /// scene's size, whichever is larger (fixed for a configuration, so colours compare).
    pub(super) fn full_speed(&self) -> f32 {
        let field = self.config.field();
        let g = field
            .gravity
            .map_or(0.0, |g| (2.0 * g.length() * 4.0).sqrt());
        let spring = field
            .spring
            .map_or(0.0, |s| s.stiffness.max(0.0).sqrt() * 2.0);
        let attract = field
            .attractors
            .iter()
            .map(|a| (a.strength.abs() / 1.0).sqrt())
            .fold(0.0, f32::max);
        let vortex = field.vortex.map_or(0.0, |v| v.strength.abs());
        [
            self.config.emitter_speed * 1.5,
            g,
            spring,
            attract,
            vortex,
            1.0,
        ]
        .into_iter()
        .fold(0.0, f32::max)
    }

    /// The acceleration the field gives a particle at rest, on a grid of the slice y =
    /// `slice`, scaled so the longest arrow spans about one cell.
    fn add_field_arrows(&self, scene: &mut Scene, layers: Layers) {
        let field = self.config.field();
        let cell = 2.0 * FLOOR_HALF / ARROWS_PER_SIDE as f32;
        let points: Vec<Vec3> = (0..ARROWS_PER_SIDE)
            .flat_map(|i| {
                (0..ARROWS_PER_SIDE).map(move |j| {
                    let at = |k: usize| -FLOOR_HALF + cell * (k as f32 + 0.5);
                    Vec3::new(at(i), self.config.slice, at(j))
                })
            })
            .collect();
        let accelerations: Vec<Vec3> = points
            .iter()
            .map(|p| field.acceleration(*p, Vec3::ZERO))
            .collect();
        // A typical (median) length sets the scale, so one strong spot does not flatten the rest.
        let mut lengths: Vec<f32> = accelerations
            .iter()
            .map(|a| a.length())
            .filter(|l| l.is_finite() && *l > 1e-6)
            .collect();
        if lengths.is_empty() {
            return;
        }
        lengths.sort_by(f32::total_cmp);
        let typical = lengths[lengths.len() / 2];
        let scale = 0.6 * cell / typical;
        for (p, a) in points.iter().zip(&accelerations) {
            let arrow = *a * scale;
            let length = arrow.length();
            if !length.is_finite() || length < 1e-3 {
                continue;
            }
            let arrow = arrow * (0.95 * cell / length).min(1.0);
            scene.arrow(*p, *p + arrow, FIELD_ARROW, 1.5, 0.12, layers);
        }
    }

    /// Attractors (orange attract, blue repel), the anchor with the spring to the tracked
    /// particle, and the vortex's axis: each with a handle.
    fn add_terms(&self, scene: &mut Scene, t: Text, layers: Layers) {
        let field = self.config.field();
        for (i, a) in field.attractors.iter().enumerate() {
            let color = if a.strength >= 0.0 { ATTRACT } else { REPEL };
            let radius = 0.12 + 0.03 * a.strength.abs().sqrt().min(6.0);
            sphere(scene, a.position, radius, color, layers);
            scene.label(
                a.position + Vec3::new(0.0, radius + 0.25, 0.0),
                t.fill("label_attractor", &[("index", (i + 1).to_string())]),
                palette::TEXT,
                layers,
            );
            scene.handle(HANDLE_ATTRACTOR + i as u32, a.position, None, layers);
        }
        if let Some(spring) = field.spring {
            sphere(scene, spring.anchor, 0.1, palette::HELPER, layers);
            scene.label(
                spring.anchor + Vec3::new(0.0, 0.35, 0.0),
                t.get("label_anchor"),
                palette::TEXT,
                layers,
            );
            if let Some((x, _)) = self.run.particle(self.track) {
                scene
                    .line(spring.anchor, x, palette::HELPER, 1.0, LAYER_WORLD)
                    .dash_px = 4.0;
            }
            scene.handle(HANDLE_ANCHOR, spring.anchor, None, layers);
        }
        if let Some(vortex) = field.vortex {
            let half = vortex.axis * 3.0;
            scene.line(
                vortex.center - half,
                vortex.center + half,
                palette::VOLUME,
                2.0,
                layers,
            );
            scene.label(
                vortex.center + half * 1.05,
                t.get("label_vortex"),
                palette::TEXT,
                layers,
            );
            scene.handle(HANDLE_VORTEX, vortex.center, None, layers);
        }
    }

    /// The emitter's shape (a point, a box or a sphere's three circles) and its direction.
    fn add_emitter(&self, scene: &mut Scene, layers: Layers) {
        let emitter = self.config.emitter();
        let color = palette::PLANE.with_alpha(0.8);
        match emitter.shape {
            EmitterShape::Point => {
                scene.point(emitter.center, color, 8.0, layers);
            }
            EmitterShape::Box => {
                let corners = crate::scene::mesh::cube_corners(
                    Mat4::from_translation(emitter.center)
                        * Mat4::from_scale(Vec3::splat(2.0 * emitter.size.max(0.01))),
                );
                scene.box_edges(&corners, color, 1.0, layers);
            }
            EmitterShape::Sphere => {
                for (u, v) in [(Vec3::X, Vec3::Y), (Vec3::Y, Vec3::Z), (Vec3::Z, Vec3::X)] {
                    circle(scene, emitter.center, u, v, emitter.size, color, layers);
                }
            }
        }
        if emitter.speed > 0.0 {
            scene.arrow(
                emitter.center,
                emitter.center + emitter.direction * 1.0,
                color,
                2.0,
                0.2,
                layers,
            );
        }
        scene.handle(HANDLE_EMITTER, emitter.center, None, layers);
    }

    /// The tracked particle, its velocity, and its label.
    fn add_tracked(&self, scene: &mut Scene, t: Text) {
        let Some((x, v)) = self.run.particle(self.track) else {
            return;
        };
        scene.point(x, palette::FOLLOWED, 10.0, LAYER_WORLD).on_top = true;
        let speed = v.length();
        if speed.is_finite() && speed > 1e-6 {
            let length = (speed / self.full_speed().max(1e-6)).min(1.0) * 1.5;
            scene.arrow(
                x,
                x + v / speed * length,
                palette::FOLLOWED,
                2.0,
                0.15,
                LAYER_WORLD,
            );
        }
        scene.label(
            x + Vec3::new(0.0, 0.3, 0.0),
            t.fill("label_tracked", &[("index", self.track.to_string())]),
            palette::FOLLOWED,
            LAYER_WORLD,
        );
    }
}

impl crate::scene::particles::ParticleColumns for super::cloud::Cloud {
    fn columns(&self) -> [&[f32]; 6] {
        [&self.x, &self.y, &self.z, &self.vx, &self.vy, &self.vz]
    }
}

impl ParticleStart for super::cloud::Cloud {
    fn floats(&self) -> [&[f32]; 7] {
        [
            &self.x, &self.y, &self.z, &self.vx, &self.vy, &self.vz, &self.age,
        ]
    }

    fn generation(&self) -> &[u32] {
        &self.generation
    }
}

/// A particle's diameter in pixels: larger when there are few.
fn particle_size(count: usize) -> f32 {
    match count {
        0..=1000 => 6.0,
        1001..=20_000 => 4.0,
        20_001..=200_000 => 2.5,
        _ => 1.5,
    }
}

fn sphere(scene: &mut Scene, center: Vec3, radius: f32, color: Rgba, layers: Layers) {
    scene.mesh(
        MeshKind::Sphere {
            level: 2,
            smooth: true,
        },
        Mat4::from_translation(center) * Mat4::from_scale(Vec3::splat(radius)),
        Material::lit(color),
        layers,
    );
}

fn circle(
    scene: &mut Scene,
    center: Vec3,
    u: Vec3,
    v: Vec3,
    radius: f32,
    color: Rgba,
    layers: Layers,
) {
    const SEGMENTS: usize = 48;
    let at = |k: usize| {
        let a = k as f32 / SEGMENTS as f32 * std::f32::consts::TAU;
        center + (u * a.cos() + v * a.sin()) * radius
    };
    for k in 0..SEGMENTS {
        scene.line(at(k), at(k + 1), color, 1.0, layers);
    }
}
