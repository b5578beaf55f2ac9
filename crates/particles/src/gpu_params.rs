//! The uniform block of `step.wgsl`, packed by hand with WGSL's uniform layout rules.
//!
//! Rules used: scalars align to 4 bytes; a vec3<f32> aligns to 16 and takes 12, so the scalar
//! after it fills the fourth slot; a struct aligns to 16 and its size rounds up to 16; an array of
//! structs strides by the struct's size. The layout (288 bytes):
//!
//! | offset | members |
//! | --- | --- |
//! | 0 | count u32, integrator u32, dt f32, seed u32 |
//! | 16 | gravity vec3, gravity_on u32 |
//! | 32 | spring_anchor vec3, spring_stiffness f32 |
//! | 48 | vortex_center vec3, vortex_strength f32 |
//! | 64 | vortex_axis vec3 (unit), vortex_on u32 |
//! | 80 | spring_on u32, drag_on u32, drag f32, attractor_count u32 |
//! | 96 | ground_on u32, ground_height f32, ground_restitution f32, emitter_shape u32 |
//! | 112 | emitter_center vec3, emitter_size f32 |
//! | 128 | emitter_direction vec3 (unit), emitter_speed f32 |
//! | 144 | emitter_cone_cos f32, emitter_lifetime f32, 8 bytes padding |
//! | 160 | attractors: 4 × (position vec3, strength f32, softening f32, 12 bytes padding) |
//!
//! Bindings of group 0: 0 the uniform; 1..=6 x, y, z, vx, vy, vz; 7 age (all array<f32>);
//! 8 generation (array<u32>).

use glam::Vec3;

use super::emitter::{Emitter, EmitterShape};
use super::field::{Field, MAX_ATTRACTORS};
use super::integrator::Integrator;

/// The compute shader that steps particles on the GPU.
pub const STEP_WGSL: &str = include_str!("step.wgsl");

/// Its entry point.
pub const ENTRY_POINT: &str = "step_particles";

/// Invocations per workgroup: dispatch ceil(count / 64) workgroups.
pub const WORKGROUP_SIZE: u32 = 64;

/// Size in bytes of the `Params` uniform.
pub const PARAMS_SIZE: usize = 288;

/// The integrator's number in `Params.integrator`.
pub const fn integrator_code(integrator: Integrator) -> u32 {
    match integrator {
        Integrator::ExplicitEuler => 0,
        Integrator::SemiImplicitEuler => 1,
        Integrator::VelocityVerlet => 2,
        Integrator::Rk4 => 3,
    }
}

/// The shape's number in `Params.emitter_shape`.
pub const fn emitter_shape_code(shape: EmitterShape) -> u32 {
    match shape {
        EmitterShape::Point => 0,
        EmitterShape::Box => 1,
        EmitterShape::Sphere => 2,
    }
}

/// Little-endian bytes laid out by WGSL's uniform rules.
#[derive(Default)]
struct Writer {
    bytes: Vec<u8>,
}

impl Writer {
    fn align(&mut self, alignment: usize) {
        while !self.bytes.len().is_multiple_of(alignment) {
            self.bytes.push(0);
        }
    }

    fn u32(&mut self, value: u32) {
        self.align(4);
        self.bytes.extend_from_slice(&value.to_le_bytes());
    }

    fn f32(&mut self, value: f32) {
        self.u32(value.to_bits());
    }

    fn flag(&mut self, on: bool) {
        self.u32(u32::from(on));
    }

    fn vec3(&mut self, value: Vec3) {
        self.align(16);
        for component in value.to_array() {
            self.f32(component);
        }
    }
}

/// The `Params` uniform for one dispatch of one step: terms that are off are written as zeros
/// with their flag 0; no emitter (or one that never respawns) is written with lifetime 0; a dt
/// that is not finite is written as 0 (a pause, as on the CPU).
pub fn params_bytes(
    field: &Field,
    emitter: Option<&Emitter>,
    integrator: Integrator,
    dt: f32,
    seed: u32,
    count: u32,
) -> Vec<u8> {
    let mut out = Writer {
        bytes: Vec::with_capacity(PARAMS_SIZE),
    };
    out.u32(count);
    out.u32(integrator_code(integrator));
    out.f32(if dt.is_finite() { dt } else { 0.0 });
    out.u32(seed);

    out.vec3(field.gravity.unwrap_or(Vec3::ZERO));
    out.flag(field.gravity.is_some());
    let spring = field.spring;
    out.vec3(spring.map_or(Vec3::ZERO, |spring| spring.anchor));
    out.f32(spring.map_or(0.0, |spring| spring.stiffness));
    let vortex = field.vortex;
    out.vec3(vortex.map_or(Vec3::ZERO, |vortex| vortex.center));
    out.f32(vortex.map_or(0.0, |vortex| vortex.strength));
    out.vec3(vortex.map_or(Vec3::Y, |vortex| vortex.unit_axis()));
    out.flag(vortex.is_some());

    out.flag(spring.is_some());
    out.flag(field.drag.is_some());
    out.f32(field.drag.unwrap_or(0.0));
    out.u32(field.active_attractors().count() as u32);
    out.flag(field.ground.is_some());
    out.f32(field.ground.map_or(0.0, |ground| ground.height));
    out.f32(field.ground.map_or(0.0, |ground| ground.restitution));

    let emitter = emitter.copied().unwrap_or(Emitter {
        lifetime: 0.0,
        ..Emitter::default()
    });
    out.u32(emitter_shape_code(emitter.shape));
    out.vec3(emitter.center);
    out.f32(emitter.size);
    out.vec3(emitter.unit_direction());
    out.f32(emitter.speed);
    out.f32(emitter.cone_cos());
    out.f32(if emitter.respawns() {
        emitter.lifetime
    } else {
        0.0
    });

    let mut attractors = field.active_attractors();
    for _ in 0..MAX_ATTRACTORS {
        out.align(16);
        let attractor = attractors.next();
        out.vec3(attractor.map_or(Vec3::ZERO, |attractor| attractor.position));
        out.f32(attractor.map_or(0.0, |attractor| attractor.strength));
        out.f32(attractor.map_or(0.0, |attractor| attractor.softening));
        out.align(16);
    }
    out.align(16);
    out.bytes
}

#[cfg(test)]
mod tests {
    use naga::proc::Layouter;
    use naga::valid::{Capabilities, ValidationFlags, Validator};

    use super::super::field::{Attractor, Ground, Spring, Vortex};
    use super::*;

    fn module() -> naga::Module {
        match naga::front::wgsl::parse_str(STEP_WGSL) {
            Ok(module) => module,
            Err(error) => panic!("{}", error.emit_to_string(STEP_WGSL)),
        }
    }

    fn busy_field() -> Field {
        Field {
            gravity: Some(Vec3::new(0.5, -9.5, 0.25)),
            attractors: vec![
                Attractor {
                    position: Vec3::new(1.0, 2.0, 3.0),
                    strength: 4.0,
                    softening: 0.5,
                },
                Attractor {
                    position: Vec3::new(-1.0, -2.0, -3.0),
                    strength: -4.0,
                    softening: 0.0,
                },
            ],
            vortex: Some(Vortex {
                center: Vec3::new(7.0, 8.0, 9.0),
                axis: Vec3::new(0.0, 0.0, 2.0),
                strength: 1.25,
            }),
            drag: Some(0.125),
            spring: Some(Spring {
                anchor: Vec3::new(4.0, 5.0, 6.0),
                stiffness: 3.5,
            }),
            ground: Some(Ground {
                height: -2.0,
                restitution: 0.75,
            }),
        }
    }

    fn emitter() -> Emitter {
        Emitter {
            shape: EmitterShape::Sphere,
            center: Vec3::new(10.0, 11.0, 12.0),
            size: 1.5,
            direction: Vec3::new(3.0, 0.0, 4.0),
            speed: 2.5,
            spread_degrees: 60.0,
            lifetime: 3.0,
        }
    }

    #[test]
    fn shader_parses_and_validates() {
        let module = module();
        let validated =
            Validator::new(ValidationFlags::all(), Capabilities::default()).validate(&module);
        if let Err(error) = validated {
            panic!("{}", error.emit_to_string(STEP_WGSL));
        }
        assert!(module.entry_points.iter().any(
            |entry| entry.name == ENTRY_POINT && entry.workgroup_size == [WORKGROUP_SIZE, 1, 1]
        ));
        assert_eq!(module.global_variables.len(), 9);
    }

    /// Every member of the WGSL `Params` holds, at naga's offset, the value the field says.
    #[test]
    fn packed_bytes_follow_the_shaders_layout() {
        let module = module();
        let mut layouter = Layouter::default();
        assert!(layouter.update(module.to_ctx()).is_ok());
        let Some((handle, ty)) = module
            .types
            .iter()
            .find(|(_, ty)| ty.name.as_deref() == Some("Params"))
        else {
            panic!("no Params struct");
        };
        let bytes = params_bytes(
            &busy_field(),
            Some(&emitter()),
            Integrator::VelocityVerlet,
            0.02,
            99,
            1000,
        );
        assert_eq!(layouter[handle].size as usize, bytes.len());
        assert_eq!(bytes.len(), PARAMS_SIZE);

        let word = |offset: u32| -> u32 {
            let offset = offset as usize;
            match bytes.get(offset..offset + 4).map(<[u8; 4]>::try_from) {
                Some(Ok(word)) => u32::from_le_bytes(word),
                _ => panic!("offset {offset} out of range"),
            }
        };
        let float = |offset| f32::from_bits(word(offset));
        let vec3 = |offset| Vec3::new(float(offset), float(offset + 4), float(offset + 8));
        let naga::TypeInner::Struct { members, .. } = &ty.inner else {
            panic!("Params is not a struct")
        };
        let unit_axis = Vec3::Z;
        let unit_direction = Vec3::new(0.6, 0.0, 0.8);
        for member in members {
            let at = member.offset;
            let name = member.name.as_deref().unwrap_or("");
            let ok = match name {
                "count" => word(at) == 1000,
                "integrator" => word(at) == integrator_code(Integrator::VelocityVerlet),
                "dt" => float(at) == 0.02,
                "seed" => word(at) == 99,
                "gravity" => vec3(at) == Vec3::new(0.5, -9.5, 0.25),
                "gravity_on" | "vortex_on" | "spring_on" | "drag_on" | "ground_on" => word(at) == 1,
                "spring_anchor" => vec3(at) == Vec3::new(4.0, 5.0, 6.0),
                "spring_stiffness" => float(at) == 3.5,
                "vortex_center" => vec3(at) == Vec3::new(7.0, 8.0, 9.0),
                "vortex_strength" => float(at) == 1.25,
                "vortex_axis" => vec3(at) == unit_axis,
                "drag" => float(at) == 0.125,
                "attractor_count" => word(at) == busy_field().attractors.len() as u32,
                "ground_height" => float(at) == -2.0,
                "ground_restitution" => float(at) == 0.75,
                "emitter_shape" => word(at) == emitter_shape_code(EmitterShape::Sphere),
                "emitter_center" => vec3(at) == Vec3::new(10.0, 11.0, 12.0),
                "emitter_size" => float(at) == 1.5,
                "emitter_direction" => (vec3(at) - unit_direction).length() < 1e-6,
                "emitter_speed" => float(at) == 2.5,
                "emitter_cone_cos" => float(at) == emitter().cone_cos(),
                "emitter_lifetime" => float(at) == 3.0,
                "attractors" => {
                    let stride = 32;
                    vec3(at) == Vec3::new(1.0, 2.0, 3.0)
                        && float(at + 12) == 4.0
                        && float(at + 16) == 0.5
                        && vec3(at + stride) == Vec3::new(-1.0, -2.0, -3.0)
                        && float(at + stride + 12) == -4.0
                        && (at + 2 * stride..at + 4 * stride)
                            .step_by(4)
                            .all(|offset| word(offset) == 0)
                }
                other => panic!("member {other} is not packed"),
            };
            assert!(ok, "member {name} at offset {at}");
        }
        assert_eq!(members.len(), 27);
    }

    #[test]
    fn empty_field_and_no_emitter_pack_to_flags_off() {
        let bytes = params_bytes(&Field::default(), None, Integrator::Rk4, f32::NAN, 1, 5);
        assert_eq!(bytes.len(), PARAMS_SIZE);
        let word = |offset: usize| {
            bytes.get(offset..offset + 4).map(|b| {
                b.iter()
                    .rev()
                    .fold(0_u32, |w, &byte| (w << 8) | u32::from(byte))
            })
        };
        assert_eq!(word(4), Some(3), "rk4");
        assert_eq!(word(8), Some(0), "a NaN dt is a pause");
        for flag in [28, 76, 80, 84, 92, 96] {
            assert_eq!(word(flag), Some(0), "flag at {flag}");
        }
        assert_eq!(word(148), Some(0), "no respawn");
    }

    #[test]
    fn shader_repeats_the_cpu_constants() {
        for literal in [
            "5.9604645e-8",
            "0.16666667",
            "0.33333334",
            "6.2831855",
            "1e-6",
            "747796405u",
            "2891336453u",
            "277803737u",
        ] {
            assert!(STEP_WGSL.contains(literal), "{literal}");
        }
        assert_eq!(std::f32::consts::TAU, 6.283_185_5);
        assert_eq!(super::super::random::UNIT_SCALE, 5.960_464_5e-8);
        assert_eq!(super::super::field::MIN_DISTANCE_SQUARED, 1e-6);
    }
}
