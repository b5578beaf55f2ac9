//! The lesson's parameters, its link (keys in README.md), what `settle` guarantees, the
//! morph's animation and the matrix the morphing scene is drawn with.

use glam::{Mat4, Vec3};

use super::math::{m_orth, morph, to_centre, to_cube, Volume};
use super::scene::objects;
use super::Ortho;
use crate::lesson::fields::{Fields, State};
use crate::lesson::params::{Chain, Corner, Flag, OrbitParams, Scalar};
use crate::report::{partial_product, MatrixValue};

pub(super) const LEFT: Scalar = Scalar::hundredths("l", -10.0, 10.0, -2.0);
pub(super) const RIGHT: Scalar = Scalar::hundredths("r", -10.0, 10.0, 2.0);
pub(super) const BOTTOM: Scalar = Scalar::hundredths("b", -10.0, 10.0, -1.5);
pub(super) const TOP: Scalar = Scalar::hundredths("t", -10.0, 10.0, 1.5);
pub(super) const NEAR: Scalar = Scalar::hundredths("n", -10.0, 20.0, 1.0);
pub(super) const FAR: Scalar = Scalar::hundredths("f", -10.0, 20.0, 8.0);
/// The morph from the scene as it is (0) to the scene under the factors applied so far (1).
pub(super) const MORPH: Scalar = Scalar::hundredths("m", 0.0, 1.0, 1.0);
/// `M_orth·S·T`: 0 = the vertex in eye coordinates, 1 = T, 2 = S·T, 3 = M_orth·S·T.
pub(super) const CHAIN: Chain = Chain::new("P_final", 3, 2);
/// The morph moves back and forth by itself.
pub(super) const ANIMATE: Flag = Flag::new("anim", false);
/// The corner of cube B followed through the pipeline.
pub(super) const TRACK: Corner = Corner::tracked(7);
/// The camera of the world view and its link keys `yaw`, `pitch`, `dist`.
pub(super) const CAMERA: OrbitParams =
    OrbitParams::world(Vec3::new(0.0, 0.0, -4.0), 50.0, 22.0, 11.0);

/// The factors M_orth, S, T of a volume (S is `undefined` while the volume is flat).
pub(super) fn factor_values(volume: &Volume, undefined: &str) -> [MatrixValue; 3] {
    [
        Ok(m_orth()),
        to_cube(volume).map_err(|_| undefined.to_owned()),
        Ok(to_centre(volume)),
    ]
}

impl State for Ortho {
    fn fields(&mut self, f: &mut dyn Fields) {
        LEFT.visit(f, &mut self.volume.left);
        RIGHT.visit(f, &mut self.volume.right);
        BOTTOM.visit(f, &mut self.volume.bottom);
        TOP.visit(f, &mut self.volume.top);
        NEAR.visit(f, &mut self.volume.near);
        FAR.visit(f, &mut self.volume.far);
        CHAIN.visit(f, &mut self.step);
        MORPH.visit(f, &mut self.morph);
        ANIMATE.visit(f, &mut self.animating);
        TRACK.visit(f, &mut self.tracked);
        CAMERA.visit(f, &mut self.camera);
    }

    /// Every parameter within its limits and on its step; remembers the last volume that is
    /// not flat.
    fn settle(&mut self) {
        crate::lesson::fields::settle_fields(self);
        if self.volume.check().is_ok() {
            self.last_valid = self.volume;
        }
    }
}

impl Ortho {
    /// The volume the picture is drawn with (the last valid one while it is flat).
    pub(super) fn picture_volume(&self) -> Volume {
        if self.volume.check().is_ok() {
            self.volume
        } else {
            self.last_valid
        }
    }

    /// The followed corner of cube B: its name in the chain and its position.
    pub(super) fn tracked_vertex(&self) -> (String, Vec3) {
        let i = usize::from(self.tracked) % 8;
        (
            format!("v{}", i + 1),
            crate::scene::mesh::cube_corners(objects()[1].world_from_object)[i],
        )
    }

    /// The matrix the world view applies to the scene: the factors applied so far, morphed in.
    pub(super) fn scene_transform(&self, volume: &Volume) -> Mat4 {
        let values = factor_values(volume, "");
        let applied = partial_product(&values, self.step).unwrap_or(Mat4::IDENTITY);
        morph(applied, self.morph)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_full_link_reads_back_as_written() {
        let link =
            "l=-3&r=1&b=-1&t=2&n=0.5&f=12&step=3&m=0.4&anim=0&track=c2&yaw=10&pitch=20&dist=14";
        let mut lesson = Ortho::default();
        assert!(lesson.load_state(link).is_empty());
        assert_eq!(lesson.state_query(), link);
    }

    #[test]
    fn the_morph_ends_with_the_volume_on_the_canonical_cube() {
        let mut lesson = Ortho::default();
        lesson.load_state("step=2&m=1");
        let transform = lesson.scene_transform(&lesson.volume);
        for corner in lesson.volume.corners() {
            let c = transform.transform_point3(corner);
            assert!((c.abs() - Vec3::ONE).abs().max_element() < 1e-4, "{c}");
        }
        lesson.load_state("step=2&m=0");
        assert_eq!(lesson.scene_transform(&lesson.volume), Mat4::IDENTITY);
    }
}
