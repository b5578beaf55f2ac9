//! The lesson's parameters and its link (keys in README.md): the field's terms, the
//! emitter, the integrator and dt, the count and seed, and `steps` — how far the run has
//! gone, so that a link opens exactly the particles it was copied from.

use glam::Vec3;

use super::emitter::{Emitter, EmitterShape};
use super::field::{Attractor, Field, Ground, Spring, Vortex};
use super::integrator::Integrator;
use super::Particles;
use crate::lesson::params::{Int, OrbitParams, Scalar, Vector3, XYZ};
use crate::url_state::{StateReader, StateWriter, Warning};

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
    Scalar {
        key: "a1s",
        min: -200.0,
        max: 200.0,
        default: 20.0,
        step: 0.1,
        unit: "",
    },
    Scalar {
        key: "a2s",
        min: -200.0,
        max: 200.0,
        default: 10.0,
        step: 0.1,
        unit: "",
    },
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
pub(super) const VORTEX_STRENGTH: Scalar = Scalar {
    key: "vs",
    min: -50.0,
    max: 50.0,
    default: 4.0,
    step: 0.1,
    unit: "",
};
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
pub(super) const EMIT_SPREAD: Scalar = Scalar {
    key: "spread",
    min: 0.0,
    max: 180.0,
    default: 180.0,
    step: 0.1,
    unit: "°",
};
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
};

pub(super) const INTEGRATORS: [(&str, Integrator); 4] = [
    ("euler", Integrator::ExplicitEuler),
    ("symplectic", Integrator::SemiImplicitEuler),
    ("verlet", Integrator::VelocityVerlet),
    ("rk4", Integrator::Rk4),
];
const SHAPES: [(&str, EmitterShape); 3] = [
    ("point", EmitterShape::Point),
    ("box", EmitterShape::Box),
    ("sphere", EmitterShape::Sphere),
];
/// Which component the phase plot shows.
const AXES: [(&str, usize); 3] = [("x", 0), ("y", 1), ("z", 2)];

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

    fn read(r: &mut StateReader) -> Self {
        let d = Self::default();
        let optional = |r: &mut StateReader, key: &str, on: bool| r.boolean(key, on);
        let gravity_on = optional(r, "gravity", d.gravity.is_some());
        let g = GRAVITY.read(r);
        let attractors = ATTRACTORS.read(r);
        let attractor_positions = ATTRACTOR_POSITIONS.map(|p| p.read(r));
        let attractor_strengths = ATTRACTOR_STRENGTHS.map(|s| s.read(r));
        let attractor_softenings = ATTRACTOR_SOFTENINGS.map(|s| s.read(r));
        let vortex_on = optional(r, "vortex", d.vortex.is_some());
        let vortex = (
            VORTEX_CENTER.read(r),
            VORTEX_AXIS.read(r),
            VORTEX_STRENGTH.read(r),
        );
        let drag_on = optional(r, "drag", d.drag.is_some());
        let drag = DRAG.read(r);
        let spring_on = optional(r, "spring", d.spring.is_some());
        let spring = (STIFFNESS.read(r), ANCHOR.read(r));
        let ground_on = optional(r, "ground", d.ground.is_some());
        let restitution = RESTITUTION.read(r);
        Self {
            count: COUNT.read(r),
            seed: SEED.read(r),
            dt: DT.read(r),
            integrator: r.choice("int", &INTEGRATORS, d.integrator),
            compare: r.boolean("compare", false),
            gravity: gravity_on.then_some(g),
            attractors,
            attractor_positions,
            attractor_strengths,
            attractor_softenings,
            vortex: vortex_on.then_some(vortex),
            drag: drag_on.then_some(drag),
            spring: spring_on.then_some(spring),
            ground: ground_on.then_some(restitution),
            emitter_shape: r.choice("emit", &SHAPES, d.emitter_shape),
            emitter_center: EMIT_CENTER.read(r),
            emitter_size: EMIT_SIZE.read(r),
            emitter_direction: EMIT_DIRECTION.read(r),
            emitter_speed: EMIT_SPEED.read(r),
            emitter_spread: EMIT_SPREAD.read(r),
            lifetime: LIFETIME.read(r),
            arrows: r.boolean("arrows", true),
            slice: SLICE.read(r),
        }
    }

    /// Every key, in a fixed order; a term's values are written only while it is on.
    fn write(&self, w: &mut StateWriter) {
        COUNT.write(w, self.count);
        SEED.write(w, self.seed);
        DT.write(w, self.dt);
        w.option("int", &INTEGRATORS, &self.integrator);
        w.boolean("compare", self.compare);
        w.boolean("gravity", self.gravity.is_some());
        if let Some(g) = self.gravity {
            GRAVITY.write(w, g);
        }
        ATTRACTORS.write(w, self.attractors);
        for i in 0..self.attractors.min(2) {
            ATTRACTOR_POSITIONS[i].write(w, self.attractor_positions[i]);
            ATTRACTOR_STRENGTHS[i].write(w, self.attractor_strengths[i]);
            ATTRACTOR_SOFTENINGS[i].write(w, self.attractor_softenings[i]);
        }
        w.boolean("vortex", self.vortex.is_some());
        if let Some((center, axis, strength)) = self.vortex {
            VORTEX_CENTER.write(w, center);
            VORTEX_AXIS.write(w, axis);
            VORTEX_STRENGTH.write(w, strength);
        }
        w.boolean("drag", self.drag.is_some());
        if let Some(c) = self.drag {
            DRAG.write(w, c);
        }
        w.boolean("spring", self.spring.is_some());
        if let Some((k, anchor)) = self.spring {
            STIFFNESS.write(w, k);
            ANCHOR.write(w, anchor);
        }
        w.boolean("ground", self.ground.is_some());
        if let Some(e) = self.ground {
            RESTITUTION.write(w, e);
        }
        w.option("emit", &SHAPES, &self.emitter_shape);
        EMIT_CENTER.write(w, self.emitter_center);
        EMIT_SIZE.write(w, self.emitter_size);
        EMIT_DIRECTION.write(w, self.emitter_direction);
        EMIT_SPEED.write(w, self.emitter_speed);
        EMIT_SPREAD.write(w, self.emitter_spread);
        LIFETIME.write(w, self.lifetime);
        w.boolean("arrows", self.arrows);
        SLICE.write(w, self.slice);
    }

    /// Every value within its limits and on its step.
    pub fn settle(&mut self) {
        self.count = COUNT.settle(self.count);
        self.seed = SEED.settle(self.seed);
        self.dt = DT.settle(self.dt);
        self.gravity = self.gravity.map(|g| GRAVITY.settle(g));
        self.attractors = ATTRACTORS.settle(self.attractors);
        for i in 0..2 {
            self.attractor_positions[i] =
                ATTRACTOR_POSITIONS[i].settle(self.attractor_positions[i]);
            self.attractor_strengths[i] =
                ATTRACTOR_STRENGTHS[i].settle(self.attractor_strengths[i]);
            self.attractor_softenings[i] =
                ATTRACTOR_SOFTENINGS[i].settle(self.attractor_softenings[i]);
        }
        self.vortex = self.vortex.map(|(c, a, s)| {
            (
                VORTEX_CENTER.settle(c),
                VORTEX_AXIS.settle(a),
                VORTEX_STRENGTH.settle(s),
            )
        });
        self.drag = self.drag.map(|c| DRAG.settle(c));
        self.spring = self
            .spring
            .map(|(k, a)| (STIFFNESS.settle(k), ANCHOR.settle(a)));
        self.ground = self.ground.map(|e| RESTITUTION.settle(e));
        self.emitter_center = EMIT_CENTER.settle(self.emitter_center);
        self.emitter_size = EMIT_SIZE.settle(self.emitter_size);
        self.emitter_direction = EMIT_DIRECTION.settle(self.emitter_direction);
        self.emitter_speed = EMIT_SPEED.settle(self.emitter_speed);
        self.emitter_spread = EMIT_SPREAD.settle(self.emitter_spread);
        self.lifetime = LIFETIME.settle(self.lifetime);
        self.slice = SLICE.settle(self.slice);
    }
}

impl Particles {
    /// Resets to the defaults, then applies a link's query; the run is emitted again and
    /// brought to the link's `steps` (see [`Particles::tick`]).
    pub(super) fn read_link(&mut self, query: &str) -> Vec<Warning> {
        let mut r = StateReader::new(query);
        let mut config = Config::read(&mut r);
        config.settle();
        let steps = STEPS.read(&mut r);
        let track = TRACK.read(&mut r);
        let axis = r.choice("axis", &AXES, 0);
        let camera = CAMERA.read(&mut r);
        let warnings = r.finish();
        *self = Self::with_config(config);
        self.track = track;
        self.axis = axis;
        self.camera = camera;
        self.run.catch_up_to(steps as u64);
        self.settle();
        warnings
    }

    /// The whole state as a link query. `steps` is written while the run is paused and its
    /// history is the link's (emitted, then stepped under these very parameters); otherwise
    /// the link starts from the emission.
    pub(super) fn write_link(&self) -> String {
        let mut w = StateWriter::new();
        self.config.write(&mut w);
        let steps = if self.run.playing || !self.run.exact {
            0
        } else {
            self.run.target_steps()
        };
        STEPS.write(&mut w, usize::try_from(steps).unwrap_or(usize::MAX));
        TRACK.write(&mut w, self.track);
        w.option("axis", &AXES, &self.axis);
        CAMERA.write(&mut w, &self.camera);
        w.finish()
    }

    /// Parameters within their limits; the tracked particle exists (when any does).
    pub(super) fn settle(&mut self) {
        self.config.settle();
        self.track = TRACK
            .settle(self.track)
            .min(self.config.count.saturating_sub(1));
        self.axis = self.axis.min(2);
        self.camera = CAMERA.settle(self.camera);
    }
}
