//! The lesson's parameters and its link (keys in README.md): the field's terms, the
//! emitter, the integrator and dt, the count and seed, and `steps` — how far the run has
//! gone, so that a link opens exactly the particles it was copied from.

use glam::Vec3;

use super::emitter::{Emitter, EmitterShape};
use super::field::{Attractor, Field, Ground, Spring, Vortex};
use super::integrator::Integrator;
use super::Particles;
use crate::lesson::fields::{optional, Fields, Group, State};
use crate::lesson::params::{Choice, Flag, Int, OrbitParams, Scalar, Vector3, XYZ};

/// Particle count: 0 (said so) to a million, on a logarithmic slider.
pub(super) const COUNT: Int = Int {
    key: "n",
    min: 0,
    max: 1_000_000,
    default: 2000,
};
pub(super) const SEED: Int = Int {
    key: "seed",
    min: 0,
    max: 999_999_999,
    default: 1,
};
/// Steps taken since the particles were emitted (written while paused, see `write_link`).
pub(super) const STEPS: Int = Int {
    key: "steps",
    min: 0,
    max: 1_000_000,
    default: 0,
};
/// The tracked particle's index (kept below the count by `settle`).
pub(super) const TRACK: Int = Int {
    key: "track",
    min: 0,
    max: 999_999,
    default: 0,
};
pub(super) const DT: Scalar = Scalar {
    key: "dt",
    min: 0.0,
    max: 0.5,
    default: 0.01,
    step: 0.001,
    unit: " s",
};
const POSITION: Vector3 = Vector3 {
    key: "",
    names: XYZ,
    min: -10.0,
    max: 10.0,
    default: Vec3::ZERO,
    step: 0.01,
    unit: "",
};
pub(super) const GRAVITY: Vector3 = Vector3 {
    key: "g",
    min: -30.0,
    max: 30.0,
    default: Vec3::new(0.0, -9.81, 0.0),
    ..POSITION
};
/// How many point attractors (or repellers) are on.
pub(super) const ATTRACTORS: Int = Int {
    key: "att",
    min: 0,
    max: 2,
    default: 0,
};
pub(super) const ATTRACTOR_POSITIONS: [Vector3; 2] = [
    Vector3 {
        key: "a1",
        default: Vec3::new(0.0, 2.0, 0.0),
        ..POSITION
    },
    Vector3 {
        key: "a2",
        default: Vec3::new(3.0, 2.0, 0.0),
        ..POSITION
    },
];
pub(super) const ATTRACTOR_STRENGTHS: [Scalar; 2] = [
    Scalar::stepped("a1s", -200.0, 200.0, 20.0, 0.1),
    Scalar::stepped("a2s", -200.0, 200.0, 10.0, 0.1),
];
pub(super) const ATTRACTOR_SOFTENINGS: [Scalar; 2] = [
    Scalar::hundredths("a1e", 0.0, 5.0, 0.1),
    Scalar::hundredths("a2e", 0.0, 5.0, 0.1),
];
pub(super) const VORTEX_CENTER: Vector3 = Vector3 {
    key: "vc",
    ..POSITION
};
pub(super) const VORTEX_AXIS: Vector3 = Vector3 {
    key: "va",
    min: -1.0,
    max: 1.0,
    default: Vec3::Y,
    ..POSITION
};
pub(super) const VORTEX_STRENGTH: Scalar = Scalar::stepped("vs", -50.0, 50.0, 4.0, 0.1);
pub(super) const DRAG: Scalar = Scalar::hundredths("c", 0.0, 10.0, 0.2);
pub(super) const STIFFNESS: Scalar = Scalar::hundredths("k", 0.0, 400.0, 4.0);
pub(super) const ANCHOR: Vector3 = Vector3 {
    key: "anchor",
    default: Vec3::new(0.0, 2.0, 0.0),
    ..POSITION
};
pub(super) const RESTITUTION: Scalar = Scalar::hundredths("e", 0.0, 1.0, 0.7);
pub(super) const EMIT_CENTER: Vector3 = Vector3 {
    key: "ec",
    default: Vec3::new(0.0, 2.0, 0.0),
    ..POSITION
};
pub(super) const EMIT_SIZE: Scalar = Scalar::hundredths("es", 0.0, 10.0, 1.5);
pub(super) const EMIT_DIRECTION: Vector3 = Vector3 {
    key: "edir",
    min: -1.0,
    max: 1.0,
    default: Vec3::Y,
    ..POSITION
};
pub(super) const EMIT_SPEED: Scalar = Scalar::hundredths("speed", 0.0, 50.0, 1.0);
pub(super) const EMIT_SPREAD: Scalar = Scalar::degrees("spread", 0.0, 180.0, 180.0, 0.1);
pub(super) const LIFETIME: Scalar = Scalar {
    key: "life",
    min: 0.0,
    max: 60.0,
    default: 0.0,
    step: 0.01,
    unit: " s",
};
/// Height of the horizontal slice the field's arrows are drawn on.
pub(super) const SLICE: Scalar = Scalar::hundredths("slice", -10.0, 10.0, 2.0);
/// The world view's camera and its link keys `yaw`, `pitch`, `dist`.
pub(super) const CAMERA: OrbitParams = OrbitParams {
    target: Vec3::new(0.0, 2.0, 0.0),
    yaw_deg: 30.0,
    pitch_deg: 22.0,
    distance: 16.0,
    min_distance: 1.0,
    views: &[],
};

pub(super) const INTEGRATORS: [(&str, Integrator); 4] = [
    ("euler", Integrator::ExplicitEuler),
    ("symplectic", Integrator::SemiImplicitEuler),
    ("verlet", Integrator::VelocityVerlet),
    ("rk4", Integrator::Rk4),
];
/// The integrator.
pub(super) const INTEGRATOR: Choice<Integrator> = Choice {
    key: "int",
    options: &INTEGRATORS,
    default: Integrator::SemiImplicitEuler,
};
/// The first particles under all four integrators side by side.
const COMPARE: Flag = Flag::new("compare", false);
/// The terms' switches (their values stay in the link's reading while off).
const GRAVITY_ON: Flag = Flag::new("gravity", false);
const VORTEX_ON: Flag = Flag::new("vortex", false);
const DRAG_ON: Flag = Flag::new("drag", false);
const SPRING_ON: Flag = Flag::new("spring", true);
const GROUND_ON: Flag = Flag::new("ground", false);
/// The emitter's shape.
const EMITTER: Choice<EmitterShape> = Choice {
    key: "emit",
    options: &[
        ("point", EmitterShape::Point),
        ("box", EmitterShape::Box),
        ("sphere", EmitterShape::Sphere),
    ],
    default: EmitterShape::Sphere,
};
/// The field's arrows on the slice.
const ARROWS: Flag = Flag::new("arrows", true);
/// Which component the phase plot shows.
const AXIS: Choice<usize> = Choice {
    key: "axis",
    options: &[("x", 0), ("y", 1), ("z", 2)],
    default: 0,
};

/// Everything the link holds about the field, the emitter and the integration (the run
/// itself — the particles — is built from it).
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    pub count: usize,
    pub seed: usize,
    pub dt: f32,
    pub integrator: Integrator,
    /// All four integrators side by side on the same first particles.
    pub compare: bool,
    pub gravity: Option<Vec3>,
    pub attractors: usize,
    pub attractor_positions: [Vec3; 2],
    pub attractor_strengths: [f32; 2],
    pub attractor_softenings: [f32; 2],
    pub vortex: Option<(Vec3, Vec3, f32)>,
    pub drag: Option<f32>,
    pub spring: Option<(f32, Vec3)>,
    pub ground: Option<f32>,
    pub emitter_shape: EmitterShape,
    pub emitter_center: Vec3,
    pub emitter_size: f32,
    pub emitter_direction: Vec3,
    pub emitter_speed: f32,
    pub emitter_spread: f32,
    pub lifetime: f32,
    pub arrows: bool,
    pub slice: f32,
}

impl Default for Config {
    /// The spring ("mola"): a linear field, so the step's matrix is defined.
    fn default() -> Self {
        Self {
            count: COUNT.default,
            seed: SEED.default,
            dt: DT.default,
            integrator: Integrator::SemiImplicitEuler,
            compare: false,
            gravity: None,
            attractors: ATTRACTORS.default,
            attractor_positions: ATTRACTOR_POSITIONS.map(|p| p.default),
            attractor_strengths: ATTRACTOR_STRENGTHS.map(|s| s.default),
            attractor_softenings: ATTRACTOR_SOFTENINGS.map(|s| s.default),
            vortex: None,
            drag: None,
            spring: Some((STIFFNESS.default, ANCHOR.default)),
            ground: None,
            emitter_shape: EmitterShape::Sphere,
            emitter_center: EMIT_CENTER.default,
            emitter_size: EMIT_SIZE.default,
            emitter_direction: EMIT_DIRECTION.default,
            emitter_speed: EMIT_SPEED.default,
            emitter_spread: EMIT_SPREAD.default,
            lifetime: LIFETIME.default,
            arrows: true,
            slice: SLICE.default,
        }
    }
}

impl Config {
    /// The force field these parameters describe (a zero vortex axis points along y).
    pub fn field(&self) -> Field {
        let attractors = (0..self.attractors.min(2))
            .map(|i| Attractor {
                position: self.attractor_positions[i],
                strength: self.attractor_strengths[i],
                softening: self.attractor_softenings[i],
            })
            .collect();
        Field {
            gravity: self.gravity,
            attractors,
            vortex: self.vortex.map(|(center, axis, strength)| Vortex {
                center,
                axis: axis.try_normalize().unwrap_or(Vec3::Y),
                strength,
            }),
            drag: self.drag,
            spring: self
                .spring
                .map(|(stiffness, anchor)| Spring { anchor, stiffness }),
            ground: self.ground.map(|restitution| Ground {
                height: 0.0,
                restitution,
            }),
        }
    }

    /// The emitter (a zero direction points up).
    pub fn emitter(&self) -> Emitter {
        Emitter {
            shape: self.emitter_shape,
            center: self.emitter_center,
            size: self.emitter_size,
            direction: self.emitter_direction.try_normalize().unwrap_or(Vec3::Y),
            speed: self.emitter_speed,
            spread_degrees: self.emitter_spread,
            lifetime: self.lifetime,
        }
    }

    /// The seed as the hash takes it.
    pub fn seed_u32(&self) -> u32 {
        u32::try_from(self.seed).unwrap_or(u32::MAX)
    }

    /// What the emitted particles depend on: changing any of it emits them again.
    pub fn emission(&self) -> (usize, usize, Emitter) {
        (self.count, self.seed, self.emitter())
    }
}

impl State for Config {
    /// Every key, in a fixed order; a term's values are written only while it is on.
    fn fields(&mut self, f: &mut dyn Fields) {
        COUNT.visit(f, &mut self.count);
        SEED.visit(f, &mut self.seed);
        DT.visit(f, &mut self.dt);
        INTEGRATOR.visit(f, &mut self.integrator);
        COMPARE.visit(f, &mut self.compare);
        optional(
            f,
            &GRAVITY_ON,
            &mut self.gravity,
            GRAVITY.default,
            |f, g| {
                GRAVITY.visit(f, g);
            },
        );
        ATTRACTORS.visit(f, &mut self.attractors);
        for i in 0..2 {
            let on = i < self.attractors.min(2);
            f.group(&Group::read_always(on), &mut |f| {
                ATTRACTOR_POSITIONS[i].visit(f, &mut self.attractor_positions[i]);
                ATTRACTOR_STRENGTHS[i].visit(f, &mut self.attractor_strengths[i]);
                ATTRACTOR_SOFTENINGS[i].visit(f, &mut self.attractor_softenings[i]);
            });
        }
        let vortex = (
            VORTEX_CENTER.default,
            VORTEX_AXIS.default,
            VORTEX_STRENGTH.default,
        );
        optional(
            f,
            &VORTEX_ON,
            &mut self.vortex,
            vortex,
            |f, (center, axis, strength)| {
                VORTEX_CENTER.visit(f, center);
                VORTEX_AXIS.visit(f, axis);
                VORTEX_STRENGTH.visit(f, strength);
            },
        );
        optional(f, &DRAG_ON, &mut self.drag, DRAG.default, |f, c| {
            DRAG.visit(f, c);
        });
        let spring = (STIFFNESS.default, ANCHOR.default);
        optional(f, &SPRING_ON, &mut self.spring, spring, |f, (k, anchor)| {
            STIFFNESS.visit(f, k);
            ANCHOR.visit(f, anchor);
        });
        optional(
            f,
            &GROUND_ON,
            &mut self.ground,
            RESTITUTION.default,
            |f, e| {
                RESTITUTION.visit(f, e);
            },
        );
        EMITTER.visit(f, &mut self.emitter_shape);
        EMIT_CENTER.visit(f, &mut self.emitter_center);
        EMIT_SIZE.visit(f, &mut self.emitter_size);
        EMIT_DIRECTION.visit(f, &mut self.emitter_direction);
        EMIT_SPEED.visit(f, &mut self.emitter_speed);
        EMIT_SPREAD.visit(f, &mut self.emitter_spread);
        LIFETIME.visit(f, &mut self.lifetime);
        ARROWS.visit(f, &mut self.arrows);
        SLICE.visit(f, &mut self.slice);
    }
}

impl State for Particles {
    /// The field, the emitter and the integration, then `steps` — written while the run is
    /// paused and its history is the link's (emitted, then stepped under these very
    /// parameters); otherwise the link starts from the emission.
    fn fields(&mut self, f: &mut dyn Fields) {
        self.config.fields(f);
        let mut steps = if self.run.playing || !self.run.exact {
            0
        } else {
            usize::try_from(self.run.target_steps()).unwrap_or(usize::MAX)
        };
        STEPS.visit(f, &mut steps);
        self.link_steps = steps;
        TRACK.visit(f, &mut self.track);
        AXIS.visit(f, &mut self.axis);
        CAMERA.visit(f, &mut self.camera);
    }

    /// Parameters within their limits; the tracked particle exists (when any does).
    fn settle(&mut self) {
        crate::lesson::fields::settle_fields(self);
        self.track = self.track.min(self.config.count.saturating_sub(1));
        self.axis = self.axis.min(2);
    }

    /// The run is emitted again and brought to the link's `steps` (see
    /// [`Particles::tick`]).
    fn loaded(&mut self) {
        let (steps, track, axis, camera) = (self.link_steps, self.track, self.axis, self.camera);
        *self = Self::with_config(self.config.clone());
        (self.track, self.axis, self.camera) = (track, axis, camera);
        self.run.catch_up_to(steps as u64);
        self.settle();
    }
}

impl Particles {}
