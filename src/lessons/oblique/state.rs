//! The lesson's parameters, its link (keys in README.md), the fixed view volume and what
//! `settle` guarantees.

use glam::Vec3;

use super::math::shear;
use super::scene::objects;
use super::Oblique;
use crate::lesson::params::{Chain, Corner, OrbitParams, Scalar};
use crate::lessons::ortho::math::Volume;
use crate::url_state::{StateReader, StateWriter, Warning};

/// The shear angle θ of H(θ, φ) (x by z); 90° with φ = 90° is orthographic.
pub(super) const THETA: Scalar = Scalar {
    key: "theta",
    min: 0.0,
    max: 180.0,
    default: 70.53,
    step: 0.01,
    unit: "°",
};
/// The shear angle φ of H(θ, φ) (y by z).
pub(super) const PHI: Scalar = Scalar {
    key: "phi",
    min: 0.0,
    max: 180.0,
    default: 70.53,
    step: 0.01,
    unit: "°",
};
/// The straightening of the oblique view volume by H: 0 = as it is, 1 = the box.
pub(super) const MORPH: Scalar = Scalar {
    key: "m",
    min: 0.0,
    max: 1.0,
    default: 0.0,
    step: 0.01,
    unit: "",
};
/// The world view's camera and its link keys `yaw`, `pitch`, `dist`.
pub(super) const CAMERA: OrbitParams = OrbitParams {
    target: Vec3::new(0.0, 0.0, -4.0),
    yaw_deg: 40.0,
    pitch_deg: 20.0,
    distance: 12.0,
    min_distance: 1.0,
};
/// `M_orth·S·T·H`: how many factors are applied, 0 … 4 (H first).
pub(super) const CHAIN: Chain = Chain {
    id: "P_oblique",
    key: "step",
    steps: 4,
    default: 4,
};
/// The cube corner followed through the chain.
pub(super) const TRACK: Corner = Corner {
    key: "track",
    default: 7,
};
/// The view volume whose oblique version is shown (glOrtho arguments).
pub(super) const VIEW_VOLUME: Volume = Volume {
    left: -3.0,
    right: 3.0,
    bottom: -2.0,
    top: 2.0,
    near: 1.0,
    far: 7.0,
};

impl Oblique {
    /// Resets to the defaults, then applies a link's query.
    pub(super) fn read_link(&mut self, query: &str) -> Vec<Warning> {
        *self = Self::default();
        let mut r = StateReader::new(query);
        self.theta_deg = THETA.read(&mut r);
        self.phi_deg = PHI.read(&mut r);
        self.step = CHAIN.read(&mut r);
        self.morph = MORPH.read(&mut r);
        self.tracked = TRACK.read(&mut r);
        self.camera = CAMERA.read(&mut r);
        self.settle();
        r.finish()
    }

    /// The whole state as a link query, every key in a fixed order.
    pub(super) fn write_link(&self) -> String {
        let mut w = StateWriter::new();
        THETA.write(&mut w, self.theta_deg);
        PHI.write(&mut w, self.phi_deg);
        CHAIN.write(&mut w, self.step);
        MORPH.write(&mut w, self.morph);
        TRACK.write(&mut w, self.tracked);
        CAMERA.write(&mut w, &self.camera);
        w.finish()
    }

    /// Every parameter within its limits and on its step; remembers the last angles with a
    /// defined shear.
    pub(super) fn settle(&mut self) {
        self.theta_deg = THETA.settle(self.theta_deg);
        self.phi_deg = PHI.settle(self.phi_deg);
        self.step = CHAIN.settle(self.step);
        self.morph = MORPH.settle(self.morph);
        self.tracked %= 8;
        self.camera = CAMERA.settle(self.camera);
        if shear(self.theta_deg, self.phi_deg).is_ok() {
            self.last_valid = (self.theta_deg, self.phi_deg);
        }
    }

    /// The angles the picture is drawn with (the last valid ones while cot is undefined).
    pub(super) fn picture_angles(&self) -> (f32, f32) {
        if shear(self.theta_deg, self.phi_deg).is_ok() {
            (self.theta_deg, self.phi_deg)
        } else {
            self.last_valid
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
    use crate::lesson::Lesson;

    #[test]
    fn a_full_link_reads_back_as_written() {
        let link = "theta=54.74&phi=60&step=2&m=0.5&track=c3&yaw=10&pitch=20&dist=14";
        let mut lesson = Oblique::default();
        assert!(lesson.load_state(link).is_empty());
        assert_eq!(lesson.state_query(), link);
    }
}
