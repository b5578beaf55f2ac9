//! The force field: which terms are on, and the scalar reference formulas for one particle.
//!
//! Mass is one, so a force is an acceleration. The chunked kernel (`kernel.rs`) and the GPU
//! (`step.wgsl`) compute the same formulas with the same order of operations; the sum starts
//! from gravity (or zero) and adds the attractors, the vortex, drag and the spring in that order.

use glam::Vec3;

/// The most attractors a field uses; further entries of [`Field::attractors`] are ignored.
pub const MAX_ATTRACTORS: usize = 4;

/// Floor of the squared distance r² + ε² to an attractor, so that a particle sitting exactly on an
/// unsoftened attractor (0/0) gets a finite acceleration.
pub const MIN_DISTANCE_SQUARED: f32 = 1e-6;

/// A point mass with Plummer softening ε: a = s·(p − x) / (|p − x|² + ε²)^{3/2}, computed as
/// d = p − x, q = max(|d|² + ε², MIN_DISTANCE_SQUARED), a = (s / (q·sqrt(q)))·d.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attractor {
    /// Where it sits.
    pub position: Vec3,
    /// s: positive attracts, negative repels.
    pub strength: f32,
    /// ε, the Plummer softening length.
    pub softening: f32,
}

/// A swirl about an axis: a = s·(â × r) / (1 + |r_perp|²), r = x − c, r_perp the part of r across â.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vortex {
    /// A point on the axis.
    pub center: Vec3,
    /// The axis direction (normalised before use; zero falls back to +y).
    pub axis: Vec3,
    /// s: the swirl's strength; positive turns counter-clockwise about the axis.
    pub strength: f32,
}

/// A linear spring to a fixed anchor: a = −k·(x − anchor).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spring {
    /// The rest point.
    pub anchor: Vec3,
    /// k ≥ 0.
    pub stiffness: f32,
}

/// A floor at y = height, applied after each step (a constraint, not a force): a particle below it
/// is put back on it, and if it was moving down its vertical velocity becomes −e·vy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ground {
    /// The floor's y.
    pub height: f32,
    /// e in 0..=1: 1 bounces back fully, 0 stops.
    pub restitution: f32,
}

/// Whether a = A·(x, v) + b, which makes one step a fixed matrix (see `linear.rs`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Linearity {
    /// Only a spring and/or drag (or nothing): a = −k·(x − anchor) − c·v.
    Linear,
    /// As `Linear`, plus gravity's constant.
    Affine,
    /// Attractors, a vortex or the ground make the step nonlinear.
    NotLinear,
}

/// Which force terms are on, with their parameters. `Default` is a field with nothing on.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Field {
    /// Uniform acceleration g.
    pub gravity: Option<Vec3>,
    /// Up to [`MAX_ATTRACTORS`] point masses.
    pub attractors: Vec<Attractor>,
    /// A swirl (non-conservative).
    pub vortex: Option<Vortex>,
    /// Linear drag a = −c·v, c ≥ 0 (non-conservative).
    pub drag: Option<f32>,
    /// A spring to an anchor.
    pub spring: Option<Spring>,
    /// A bouncing floor.
    pub ground: Option<Ground>,
}

impl Attractor {
    /// r² + ε², never below [`MIN_DISTANCE_SQUARED`], with d = p − x.
    pub fn guarded_distance_squared(&self, dx: f32, dy: f32, dz: f32) -> f32 {
        (dx * dx + dy * dy + dz * dz + self.softening * self.softening).max(MIN_DISTANCE_SQUARED)
    }

    /// The acceleration this attractor gives a particle at `x`.
    pub fn acceleration(&self, x: Vec3) -> Vec3 {
        let dx = self.position.x - x.x;
        let dy = self.position.y - x.y;
        let dz = self.position.z - x.z;
        let distance_squared = self.guarded_distance_squared(dx, dy, dz);
        let factor = self.strength / (distance_squared * distance_squared.sqrt());
        Vec3::new(factor * dx, factor * dy, factor * dz)
    }

    /// U = −s / sqrt(r² + ε²) (with the same floor).
    pub fn potential(&self, x: Vec3) -> f32 {
        let d = self.position - x;
        -self.strength / self.guarded_distance_squared(d.x, d.y, d.z).sqrt()
    }
}

impl Vortex {
    /// The axis as used: normalised, +y if it has no direction.
    pub fn unit_axis(&self) -> Vec3 {
        self.axis.normalize_or(Vec3::Y)
    }

    /// The acceleration of the swirl at `x`.
    pub fn acceleration(&self, x: Vec3) -> Vec3 {
        swirl(self.center, self.unit_axis(), self.strength, x)
    }
}

/// s·(n × r) / (1 + |r_perp|²) with r = x − center, n a unit axis: shared by the reference and the
/// chunked kernel (which calls it with the axis normalised once).
pub fn swirl(center: Vec3, n: Vec3, strength: f32, x: Vec3) -> Vec3 {
    let rx = x.x - center.x;
    let ry = x.y - center.y;
    let rz = x.z - center.z;
    let along = rx * n.x + ry * n.y + rz * n.z;
    let px = rx - n.x * along;
    let py = ry - n.y * along;
    let pz = rz - n.z * along;
    let factor = strength / (1.0 + (px * px + py * py + pz * pz));
    Vec3::new(
        (n.y * rz - n.z * ry) * factor,
        (n.z * rx - n.x * rz) * factor,
        (n.x * ry - n.y * rx) * factor,
    )
}

impl Spring {
    /// a = k·(anchor − x), which is −k·(x − anchor) exactly.
    pub fn acceleration(&self, x: Vec3) -> Vec3 {
        Vec3::new(
            (self.anchor.x - x.x) * self.stiffness,
            (self.anchor.y - x.y) * self.stiffness,
            (self.anchor.z - x.z) * self.stiffness,
        )
    }

    /// U = ½·k·|x − anchor|².
    pub fn potential(&self, x: Vec3) -> f32 {
        0.5 * self.stiffness * (x - self.anchor).length_squared()
    }
}

impl Ground {
    /// The height and vertical velocity after the floor: below it, y = h and, if vy < 0,
    /// vy = −e·vy; otherwise unchanged.
    pub fn apply(&self, y: f32, vy: f32) -> (f32, f32) {
        if y < self.height {
            let vy = if vy < 0.0 {
                -(self.restitution * vy)
            } else {
                vy
            };
            (self.height, vy)
        } else {
            (y, vy)
        }
    }
}

impl Field {
    /// The attractors in use: the first [`MAX_ATTRACTORS`].
    pub fn active_attractors(&self) -> impl Iterator<Item = &Attractor> {
        self.attractors.iter().take(MAX_ATTRACTORS)
    }

    /// The acceleration of a particle at `x` moving with `v` (scalar reference).
    pub fn acceleration(&self, x: Vec3, v: Vec3) -> Vec3 {
        let mut a = self.gravity.unwrap_or(Vec3::ZERO);
        for attractor in self.active_attractors() {
            a += attractor.acceleration(x);
        }
        if let Some(vortex) = self.vortex {
            a += vortex.acceleration(x);
        }
        if let Some(c) = self.drag {
            a += v * -c;
        }
        if let Some(spring) = self.spring {
            a += spring.acceleration(x);
        }
        a
    }

    /// Potential energy per unit mass of the conservative terms: gravity (U = −g·x), the
    /// attractors and the spring. The vortex and drag have none; the ground is a constraint.
    pub fn potential(&self, x: Vec3) -> f32 {
        let mut u = 0.0;
        if let Some(g) = self.gravity {
            u -= g.dot(x);
        }
        for attractor in self.active_attractors() {
            u += attractor.potential(x);
        }
        if let Some(spring) = self.spring {
            u += spring.potential(x);
        }
        u
    }

    /// Whether some attractor has ε² below [`MIN_DISTANCE_SQUARED`], so that the floor, not the
    /// softening, keeps its acceleration finite near the centre.
    pub fn softening_guard_active(&self) -> bool {
        self.active_attractors()
            .any(|attractor| attractor.softening * attractor.softening < MIN_DISTANCE_SQUARED)
    }

    /// Whether the acceleration is linear (spring and/or drag), affine (plus gravity) or neither.
    pub fn linearity(&self) -> Linearity {
        if !self.attractors.is_empty() || self.vortex.is_some() || self.ground.is_some() {
            Linearity::NotLinear
        } else if self.gravity.is_some() {
            Linearity::Affine
        } else {
            Linearity::Linear
        }
    }

    /// (k, c) of a = −k·(x − anchor) − c·v + g when the field is linear or affine.
    pub fn linear_coefficients(&self) -> Option<(f32, f32)> {
        match self.linearity() {
            Linearity::NotLinear => None,
            Linearity::Linear | Linearity::Affine => Some((
                self.spring.map_or(0.0, |spring| spring.stiffness),
                self.drag.unwrap_or(0.0),
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Vec3, b: Vec3, tolerance: f32) -> bool {
        (a - b).abs().max_element() <= tolerance * (1.0 + b.abs().max_element())
    }

    #[test]
    fn nothing_on_gives_no_acceleration_and_no_potential() {
        let field = Field::default();
        assert_eq!(field.acceleration(Vec3::ONE, Vec3::ONE), Vec3::ZERO);
        assert_eq!(field.potential(Vec3::ONE), 0.0);
        assert_eq!(field.linearity(), Linearity::Linear);
    }

    #[test]
    fn attractor_matches_plummer_and_is_minus_the_gradient_of_its_potential() {
        let attractor = Attractor {
            position: Vec3::new(1.0, 2.0, -1.0),
            strength: 3.0,
            softening: 0.5,
        };
        let field = Field {
            attractors: vec![attractor],
            ..Field::default()
        };
        let x = Vec3::new(0.2, -0.4, 0.9);
        let d = attractor.position - x;
        let expected = d * 3.0 / (d.length_squared() + 0.25).powf(1.5);
        assert!(close(field.acceleration(x, Vec3::ZERO), expected, 1e-6));
        let step = 1e-3;
        let gradient = Vec3::new(
            field.potential(x + Vec3::X * step) - field.potential(x - Vec3::X * step),
            field.potential(x + Vec3::Y * step) - field.potential(x - Vec3::Y * step),
            field.potential(x + Vec3::Z * step) - field.potential(x - Vec3::Z * step),
        ) / (2.0 * step);
        assert!(close(-gradient, expected, 1e-2), "{gradient} vs {expected}");
    }

    #[test]
    fn negative_strength_repels() {
        let attractor = Attractor {
            position: Vec3::ZERO,
            strength: -1.0,
            softening: 0.1,
        };
        assert!(attractor.acceleration(Vec3::X).x > 0.0);
    }

    #[test]
    fn unsoftened_attractor_stays_finite_on_its_centre_and_sets_the_guard_flag() {
        let attractor = Attractor {
            position: Vec3::ONE,
            strength: 5.0,
            softening: 0.0,
        };
        let field = Field {
            attractors: vec![attractor],
            ..Field::default()
        };
        assert!(field.softening_guard_active());
        assert_eq!(field.acceleration(Vec3::ONE, Vec3::ZERO), Vec3::ZERO);
        let near = field.acceleration(Vec3::ONE + Vec3::X * 1e-4, Vec3::ZERO);
        assert!(near.is_finite());
        // Inside the floor the pull is s·r / MIN^{3/2}: 5·1e-4 / 1e-9.
        assert!((near.x + 5e5).abs() < 5e5 * 1e-3, "{near}");
        assert!(field.potential(Vec3::ONE).is_finite());
        let soft = Field {
            attractors: vec![Attractor {
                softening: 0.01,
                ..attractor
            }],
            ..Field::default()
        };
        assert!(!soft.softening_guard_active());
    }

    #[test]
    fn only_the_first_four_attractors_count() {
        let one = Attractor {
            position: Vec3::X,
            strength: 1.0,
            softening: 0.1,
        };
        let four = Field {
            attractors: vec![one; 4],
            ..Field::default()
        };
        let six = Field {
            attractors: vec![one; 6],
            ..Field::default()
        };
        assert_eq!(
            four.acceleration(Vec3::ZERO, Vec3::ZERO),
            six.acceleration(Vec3::ZERO, Vec3::ZERO)
        );
    }

    #[test]
    fn vortex_turns_about_its_axis_and_fades_with_distance() {
        let vortex = Vortex {
            center: Vec3::ZERO,
            axis: Vec3::Y * 3.0,
            strength: 2.0,
        };
        // r = (1, 5, 0): along the axis 5, across 1; y × x = −z.
        let a = vortex.acceleration(Vec3::new(1.0, 5.0, 0.0));
        assert!(close(a, Vec3::new(0.0, 0.0, -2.0 / 2.0), 1e-6), "{a}");
        let far = vortex.acceleration(Vec3::new(3.0, 0.0, 0.0));
        assert!(
            close(far, Vec3::new(0.0, 0.0, -2.0 * 3.0 / 10.0), 1e-6),
            "{far}"
        );
        let degenerate = Vortex {
            axis: Vec3::ZERO,
            ..vortex
        };
        assert_eq!(degenerate.unit_axis(), Vec3::Y);
    }

    #[test]
    fn drag_spring_and_gravity_follow_their_formulas() {
        let field = Field {
            gravity: Some(Vec3::new(0.0, -9.8, 0.0)),
            drag: Some(0.5),
            spring: Some(Spring {
                anchor: Vec3::new(1.0, 0.0, 0.0),
                stiffness: 4.0,
            }),
            ..Field::default()
        };
        let x = Vec3::new(2.0, 1.0, 0.0);
        let v = Vec3::new(0.0, 2.0, -4.0);
        let expected = Vec3::new(0.0, -9.8, 0.0) - 0.5 * v - 4.0 * (x - Vec3::X);
        assert!(close(field.acceleration(x, v), expected, 1e-6));
        let expected_potential = 9.8 * 1.0 + 0.5 * 4.0 * 2.0;
        assert!((field.potential(x) - expected_potential).abs() < 1e-5);
        assert_eq!(field.linearity(), Linearity::Affine);
        assert_eq!(field.linear_coefficients(), Some((4.0, 0.5)));
    }

    #[test]
    fn ground_puts_particles_back_and_reflects_downward_speed() {
        let ground = Ground {
            height: 1.0,
            restitution: 0.5,
        };
        assert_eq!(ground.apply(0.5, -2.0), (1.0, 1.0));
        assert_eq!(ground.apply(0.5, 3.0), (1.0, 3.0));
        assert_eq!(ground.apply(1.5, -2.0), (1.5, -2.0));
        let field = Field {
            ground: Some(ground),
            ..Field::default()
        };
        assert_eq!(field.linearity(), Linearity::NotLinear);
        assert_eq!(field.linear_coefficients(), None);
    }
}
