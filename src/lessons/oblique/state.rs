//! The lesson's parameters, its link (keys in README.md), the fixed view volume and what
//! `settle` guarantees.

use glam::{Mat4, Vec3};

use super::math::shear;
use super::Oblique;
use crate::lesson::fields::{Fields, State};
use crate::lesson::params::{Chain, Corner, OrbitParams, Scalar};
use crate::lessons::ortho::math::Volume;
use crate::math::typed;
use crate::scene::{MeshKind, Rgba};

/// The shear angle θ of H(θ, φ) (x by z); 90° with φ = 90° is orthographic.
pub(super) const THETA: Scalar = Scalar::degrees("theta", 0.0, 180.0, 70.53, 0.01);
/// The shear angle φ of H(θ, φ) (y by z).
pub(super) const PHI: Scalar = Scalar::degrees("phi", 0.0, 180.0, 70.53, 0.01);
/// The straightening of the oblique view volume by H: 0 = as it is, 1 = the box.
pub(super) const MORPH: Scalar = Scalar::hundredths("m", 0.0, 1.0, 0.0);
/// The world view's camera and its link keys `yaw`, `pitch`, `dist`.
pub(super) const CAMERA: OrbitParams =
    OrbitParams::world(Vec3::new(0.0, 0.0, -4.0), 40.0, 20.0, 12.0);
/// `M_orth·S·T·H`: how many factors are applied, 0 … 4 (H first).
pub(super) const CHAIN: Chain = Chain::new("P_oblique", 4, 4);
/// The cube corner followed through the chain.
pub(super) const TRACK: Corner = Corner::tracked(7);
/// The view volume whose oblique version is shown (glOrtho arguments).
pub(super) const VIEW_VOLUME: Volume = Volume {
    left: -3.0,
    right: 3.0,
    bottom: -2.0,
    top: 2.0,
    near: 1.0,
    far: 7.0,
};

/// The objects' colours.
const OBJECT_COLORS: [Rgba; 2] = [Rgba::rgb(0.9, 0.5, 0.3), Rgba::rgb(0.35, 0.7, 0.9)];

/// The objects (mesh, world_from_object, colour), placed inside the oblique view volume for
/// the presets (orthographic, cavalier, cabinet): their images fall inside the window, whose
/// projectors lean towards +x and +y the farther a point is from the plane. The first, the
/// cube, carries the followed corner.
pub(super) fn objects() -> [(MeshKind, Mat4, Rgba); 2] {
    [
        (
            MeshKind::Cube,
            Mat4::from_translation(Vec3::new(-1.5, -1.2, -2.5))
                * Mat4::from_scale(Vec3::splat(1.4)),
            OBJECT_COLORS[0],
        ),
        (
            MeshKind::Cylinder { segments: 32 },
            Mat4::from_translation(Vec3::new(0.5, -1.1, -2.0))
                * Mat4::from_scale(Vec3::new(1.2, 1.6, 1.2)),
            OBJECT_COLORS[1],
        ),
    ]
}

impl State for Oblique {
    fn fields(&mut self, f: &mut dyn Fields) {
        THETA.visit(f, &mut self.theta_deg);
        PHI.visit(f, &mut self.phi_deg);
        CHAIN.visit(f, &mut self.step);
        MORPH.visit(f, &mut self.morph);
        TRACK.visit(f, &mut self.tracked);
        CAMERA.visit(f, &mut self.camera);
    }

    /// Every parameter within its limits and on its step; remembers the last angles with a
    /// defined shear.
    fn settle(&mut self) {
        crate::lesson::fields::settle_fields(self);
        if shear(self.theta(), self.phi()).is_ok() {
            self.last_valid = (self.theta_deg, self.phi_deg);
        }
    }
}

impl Oblique {
    /// θ as typed (see [`crate::math::typed`]): what the math takes.
    pub(super) fn theta(&self) -> f64 {
        typed(self.theta_deg)
    }

    /// φ as typed (see [`crate::math::typed`]).
    pub(super) fn phi(&self) -> f64 {
        typed(self.phi_deg)
    }

    /// The angles the picture is drawn with (the last valid ones while cot is undefined).
    pub(super) fn picture_angles(&self) -> (f64, f64) {
        if shear(self.theta(), self.phi()).is_ok() {
            (self.theta(), self.phi())
        } else {
            (typed(self.last_valid.0), typed(self.last_valid.1))
        }
    }

    /// The followed corner of the cube: its name in the chain and its position.
    pub(super) fn tracked_vertex(&self) -> (String, Vec3) {
        let i = usize::from(self.tracked) % 8;
        (
            format!("v{}", i + 1),
            crate::scene::mesh::cube_corners(objects()[0].1)[i],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_full_link_reads_back_as_written() {
        let link = "theta=54.74&phi=60&step=2&m=0.5&track=c3&yaw=10&pitch=20&dist=14";
        let mut lesson = Oblique::default();
        assert!(lesson.load_state(link).is_empty());
        assert_eq!(lesson.state_query(), link);
    }
}
