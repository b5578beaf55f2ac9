//! Where particles are born: a deterministic emitter drawn from the PCG hash.
//!
//! Each spawn of particle `index` in its `generation` uses six numbered draws of
//! `random::uniform(seed, index, generation, draw)`, the same ones `step.wgsl` uses.

use std::f32::consts::TAU;

use glam::Vec3;

use super::random::uniform;

/// Draws 0, 1, 2: the position inside the shape.
pub const DRAW_POSITION: [u32; 3] = [0, 1, 2];
/// Draws 3, 4: the direction inside the cone (cos θ, then the turn φ).
pub const DRAW_DIRECTION: [u32; 2] = [3, 4];
/// Draw 5: the starting age that staggers the first respawns.
pub const DRAW_AGE: u32 = 5;

/// The cube root's exponent, the f32 nearest 1/3 (written as the same literal in `step.wgsl`).
pub const ONE_THIRD: f32 = 0.333_333_34;

/// The region particles are born in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EmitterShape {
    /// All at the centre.
    Point,
    /// Uniform in the cube of half-side `size`.
    Box,
    /// Uniform in the volume of the ball of radius `size`.
    Sphere,
}

impl EmitterShape {
    /// Every shape, in the order the lesson lists them.
    pub const ALL: [Self; 3] = [Self::Point, Self::Box, Self::Sphere];

    /// The stable link key.
    pub const fn code(self) -> &'static str {
        match self {
            Self::Point => "point",
            Self::Box => "box",
            Self::Sphere => "sphere",
        }
    }

    /// The shape with this link key.
    pub fn from_code(code: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|shape| shape.code() == code)
    }
}

/// A source of particles: a shape, and a cone of launch directions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Emitter {
    /// The region.
    pub shape: EmitterShape,
    /// Its centre.
    pub center: Vec3,
    /// Half-side of the box or radius of the ball.
    pub size: f32,
    /// The cone's axis (normalised before use; zero falls back to +y).
    pub direction: Vec3,
    /// Launch speed.
    pub speed: f32,
    /// The cone's half-angle in degrees, 0..=180 (180 is every direction).
    pub spread_degrees: f32,
    /// How long a particle lives before it respawns; 0 is forever.
    pub lifetime: f32,
}

impl Default for Emitter {
    fn default() -> Self {
        Self {
            shape: EmitterShape::Point,
            center: Vec3::ZERO,
            size: 0.5,
            direction: Vec3::Y,
            speed: 1.0,
            spread_degrees: 20.0,
            lifetime: 0.0,
        }
    }
}

impl Emitter {
    /// The cone's axis as used: normalised, +y if it has no direction.
    pub fn unit_direction(&self) -> Vec3 {
        self.direction.normalize_or(Vec3::Y)
    }

    /// cos of the cone's half-angle, the spread clamped to 0..=180° (0° if not finite).
    pub fn cone_cos(&self) -> f32 {
        let spread = if self.spread_degrees.is_finite() {
            self.spread_degrees.clamp(0.0, 180.0)
        } else {
            0.0
        };
        spread.to_radians().cos()
    }

    /// Whether particles respawn (a positive, finite lifetime).
    pub fn respawns(&self) -> bool {
        self.lifetime > 0.0 && self.lifetime.is_finite()
    }

    /// Position and velocity of particle `index` in its `generation`: deterministic for the seed.
    pub fn spawn(&self, seed: u32, index: u32, generation: u32) -> (Vec3, Vec3) {
        let draw = |number| uniform(seed, index, generation, number);
        let [p0, p1, p2] = DRAW_POSITION.map(draw);
        let offset = match self.shape {
            EmitterShape::Point => Vec3::ZERO,
            EmitterShape::Box => {
                Vec3::new(p0 * 2.0 - 1.0, p1 * 2.0 - 1.0, p2 * 2.0 - 1.0) * self.size
            }
            EmitterShape::Sphere => in_ball(p0, p1, p2) * self.size,
        };
        let [d0, d1] = DRAW_DIRECTION.map(draw);
        let direction = in_cone(self.unit_direction(), self.cone_cos(), d0, d1);
        (self.center + offset, direction * self.speed)
    }
}

/// A point uniform in the unit ball's volume from three uniforms: cos of the polar angle
/// z = 1 − 2·u0, the turn φ = 2π·u1, and the radius (1 − u2)^{1/3} (never the cube root of 0).
pub fn in_ball(u0: f32, u1: f32, u2: f32) -> Vec3 {
    let z = 1.0 - 2.0 * u0;
    let across = (1.0 - z * z).max(0.0).sqrt();
    let (sin, cos) = (TAU * u1).sin_cos();
    let radius = (1.0 - u2).powf(ONE_THIRD);
    Vec3::new(across * cos * radius, across * sin * radius, z * radius)
}

/// A unit direction uniform in the cone of axis `n` (unit) whose half-angle has cosine `cos_max`:
/// cos θ = 1 − u0·(1 − cos_max), φ = 2π·u1, about the basis of Duff et al. 2017 ("Building an
/// Orthonormal Basis, Revisited").
pub fn in_cone(n: Vec3, cos_max: f32, u0: f32, u1: f32) -> Vec3 {
    let cos_theta = 1.0 - u0 * (1.0 - cos_max);
    let sin_theta = (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
    let (sin, cos) = (TAU * u1).sin_cos();
    let (tangent, bitangent) = orthonormal_basis(n);
    tangent * (sin_theta * cos) + bitangent * (sin_theta * sin) + n * cos_theta
}

/// Two unit vectors that complete the unit `n` to a right-handed orthonormal basis
/// (Duff, Burgess, Christensen, Hery, Kensler, Liani, Villemin 2017).
pub fn orthonormal_basis(n: Vec3) -> (Vec3, Vec3) {
    let sign = if n.z >= 0.0 { 1.0 } else { -1.0 };
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    (
        Vec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x),
        Vec3::new(b, sign + n.y * n.y * a, -n.y),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_third_is_the_nearest_f32() {
        assert_eq!(ONE_THIRD, 1.0 / 3.0);
    }

    #[test]
    fn codes_round_trip() {
        for shape in EmitterShape::ALL {
            assert_eq!(EmitterShape::from_code(shape.code()), Some(shape));
        }
        assert_eq!(EmitterShape::from_code("torus"), None);
    }

    #[test]
    fn spawns_are_deterministic_and_inside_their_shape() {
        for shape in EmitterShape::ALL {
            let emitter = Emitter {
                shape,
                center: Vec3::new(1.0, 2.0, 3.0),
                size: 0.5,
                ..Emitter::default()
            };
            for index in 0..2000 {
                let (x, v) = emitter.spawn(42, index, 3);
                assert_eq!((x, v), emitter.spawn(42, index, 3));
                let offset = x - emitter.center;
                match shape {
                    EmitterShape::Point => assert_eq!(offset, Vec3::ZERO),
                    EmitterShape::Box => assert!(offset.abs().max_element() <= 0.5),
                    EmitterShape::Sphere => assert!(offset.length() <= 0.5 * (1.0 + 1e-6)),
                }
                assert!((v.length() - 1.0).abs() < 1e-5);
            }
            assert_ne!(emitter.spawn(42, 7, 3).1, emitter.spawn(42, 7, 4).1);
        }
    }

    #[test]
    fn ball_fills_its_volume_uniformly() {
        // Uniform in volume: a fraction 1/8 inside half the radius.
        let count = 40_000;
        let inside = (0..count)
            .filter(|&index| {
                let p = in_ball(
                    uniform(1, index, 0, 0),
                    uniform(1, index, 0, 1),
                    uniform(1, index, 0, 2),
                );
                p.length() < 0.5
            })
            .count();
        let fraction = inside as f64 / f64::from(count);
        assert!((fraction - 0.125).abs() < 0.01, "{fraction}");
    }

    #[test]
    fn directions_stay_in_the_cone_and_fill_it() {
        for axis in [
            Vec3::Y,
            Vec3::new(1.0, -2.0, 0.5).normalize(),
            Vec3::NEG_Z,
            Vec3::Z,
        ] {
            let (t, b) = orthonormal_basis(axis);
            assert!(t.dot(b).abs() < 1e-6 && t.dot(axis).abs() < 1e-6 && b.dot(axis).abs() < 1e-6);
            assert!(
                (t.cross(b) - axis).length() < 1e-5,
                "right-handed for {axis}"
            );
            let cos_max = 30.0_f32.to_radians().cos();
            let mut mean = Vec3::ZERO;
            for index in 0..4000 {
                let d = in_cone(
                    axis,
                    cos_max,
                    uniform(3, index, 0, 3),
                    uniform(3, index, 0, 4),
                );
                assert!((d.length() - 1.0).abs() < 1e-5);
                assert!(d.dot(axis) >= cos_max - 1e-5);
                mean += d;
            }
            // The mean direction of a uniform cone is its axis, at length (1 + cos α)/2.
            let mean = mean / 4000.0;
            assert!(
                (mean - axis * (1.0 + cos_max) / 2.0).length() < 0.01,
                "{mean}"
            );
        }
    }

    #[test]
    fn degenerate_inputs_fall_back() {
        let emitter = Emitter {
            direction: Vec3::ZERO,
            spread_degrees: f32::NAN,
            ..Emitter::default()
        };
        assert_eq!(emitter.unit_direction(), Vec3::Y);
        assert_eq!(emitter.cone_cos(), 1.0);
        let (_, v) = emitter.spawn(0, 0, 0);
        assert!((v - Vec3::Y).length() < 1e-6);
        assert!(!Emitter {
            lifetime: f32::INFINITY,
            ..emitter
        }
        .respawns());
    }
}
