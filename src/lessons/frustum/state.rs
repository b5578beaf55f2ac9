//! The lesson's parameters, its link (keys in README.md) and what `settle` guarantees.

use glam::{Mat4, Vec3};

use super::math::{factors, from_perspective, Degenerate, Planes};
use super::scene::objects;
use super::Frustum;
use crate::lesson::fields::Group;
use crate::lesson::fields::{Fields, State};
use crate::lesson::params::{Chain, Choice, Corner, OrbitParams, Scalar};
use crate::lessons::ortho::math::morph;
use crate::report::{partial_product, MatrixValue};

/// glFrustum's planes; the default frustum is asymmetric (left ≠ −right).
pub(super) const LEFT: Scalar = Scalar::hundredths("l", -10.0, 10.0, -1.2);
pub(super) const RIGHT: Scalar = Scalar::hundredths("r", -10.0, 10.0, 0.8);
pub(super) const BOTTOM: Scalar = Scalar::hundredths("b", -10.0, 10.0, -0.75);
pub(super) const TOP: Scalar = Scalar::hundredths("t", -10.0, 10.0, 0.75);
pub(super) const NEAR: Scalar = Scalar::hundredths("n", -5.0, 50.0, 1.0);
pub(super) const FAR: Scalar = Scalar::hundredths("f", -5.0, 100.0, 6.0);
/// gluPerspective's field of view (degrees) and aspect ratio.
pub(super) const FOVY: Scalar = Scalar::degrees("fovy", 0.0, 180.0, 60.0, 0.1);
pub(super) const ASPECT: Scalar = Scalar::hundredths("aspect", 0.0, 4.0, 1.33);
/// The morph from the scene as it is (0) to the scene under the factors applied so far (1).
pub(super) const MORPH: Scalar = Scalar::hundredths("m", 0.0, 1.0, 1.0);
/// `S·T·N` then ÷w: 0 = eye coordinates, 1 = N, 2 = T·N, 3 = S·T·N (clip), 4 = ÷w (NDC).
pub(super) const CHAIN: Chain = Chain::new("P", 4, 4);
/// The followed corner of the far cube.
pub(super) const TRACK: Corner = Corner::tracked(6);
/// The camera of the world view and its link keys `yaw`, `pitch`, `dist`.
pub(super) const CAMERA: OrbitParams =
    OrbitParams::world(Vec3::new(0.0, 0.0, -3.0), 60.0, 20.0, 12.0);

/// How the frustum is given: by its six planes (glFrustum) or by a field of view
/// (gluPerspective).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Planes,
    FieldOfView,
}

/// How the frustum is given, `mode=frustum|perspective`.
pub(super) const MODE: Choice<Mode> = Choice {
    key: "mode",
    options: &[
        ("frustum", Mode::Planes),
        ("perspective", Mode::FieldOfView),
    ],
    default: Mode::Planes,
};

impl State for Frustum {
    /// The planes or the field of view, whichever gives the frustum, then near and far.
    fn fields(&mut self, f: &mut dyn Fields) {
        MODE.visit(f, &mut self.mode);
        let planes = self.mode == Mode::Planes;
        f.group(
            &Group::only_while(planes, MODE.key, &["frustum"]),
            &mut |f| {
                LEFT.visit(f, &mut self.planes.left);
                RIGHT.visit(f, &mut self.planes.right);
                BOTTOM.visit(f, &mut self.planes.bottom);
                TOP.visit(f, &mut self.planes.top);
            },
        );
        f.group(
            &Group::only_while(!planes, MODE.key, &["perspective"]),
            &mut |f| {
                FOVY.visit(f, &mut self.fovy_deg);
                ASPECT.visit(f, &mut self.aspect);
            },
        );
        NEAR.visit(f, &mut self.planes.near);
        FAR.visit(f, &mut self.planes.far);
        CHAIN.visit(f, &mut self.step);
        MORPH.visit(f, &mut self.morph);
        TRACK.visit(f, &mut self.tracked);
        CAMERA.visit(f, &mut self.camera);
    }

    /// Every parameter within its limits and on its step; remembers the last frustum that
    /// exists.
    fn settle(&mut self) {
        crate::lesson::fields::settle_fields(self);
        if let Ok(frustum) = self.frustum() {
            self.last_valid = frustum;
        }
    }
}

impl Frustum {
    /// The frustum the state describes, or why there is none.
    pub(super) fn frustum(&self) -> Result<Planes, Degenerate> {
        match self.mode {
            Mode::Planes => self.planes.check().map(|()| self.planes),
            Mode::FieldOfView => from_perspective(
                self.fovy_deg,
                self.aspect,
                self.planes.near,
                self.planes.far,
            ),
        }
    }

    /// The frustum the picture is drawn with (the last valid one while there is none).
    pub(super) fn picture_frustum(&self) -> Planes {
        self.frustum().unwrap_or(self.last_valid)
    }

    /// The followed corner of the far cube: its name in the chain and its position.
    pub(super) fn tracked_vertex(&self) -> (String, Vec3) {
        let i = usize::from(self.tracked) % 8;
        (
            format!("v{}", i + 1),
            crate::scene::mesh::cube_corners(objects()[1].world_from_object)[i],
        )
    }

    /// The matrix the world view applies to the scene: the factors applied so far, morphed
    /// in. It is projective, and every in-between matrix keeps w > 0 inside the frustum
    /// (w = 1 − t − t·z with z < 0), so the GPU's division by w draws what it does.
    pub(super) fn scene_transform(&self, frustum: &Planes) -> Mat4 {
        let values = factor_values(frustum, "");
        let applied = partial_product(&values, self.step).unwrap_or(Mat4::IDENTITY);
        morph(applied, self.morph)
    }
}

/// The factors S, T, N of a frustum (each `undefined` while there is no frustum).
pub(super) fn factor_values(frustum: &Planes, undefined: &str) -> [MatrixValue; 3] {
    match factors(frustum) {
        Ok(f) => f.map(Ok),
        Err(_) => std::array::from_fn(|_| Err(undefined.to_owned())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_full_link_reads_back_as_written() {
        for link in [
            "mode=frustum&l=-1&r=0.5&b=-0.6&t=0.7&n=0.8&f=9&step=2&m=0.5&track=c3&yaw=10&pitch=20&dist=14",
            "mode=perspective&fovy=45&aspect=1.5&n=0.5&f=20&step=4&m=1&track=c7&yaw=60&pitch=20&dist=12",
        ] {
            let mut lesson = Frustum::default();
            assert!(lesson.load_state(link).is_empty(), "{link}");
            assert_eq!(lesson.state_query(), link);
        }
    }

    #[test]
    fn the_field_of_view_gives_the_planes() {
        let mut lesson = Frustum::default();
        lesson.load_state("mode=perspective&fovy=90&aspect=2&n=1&f=10");
        let f = lesson.frustum().expect("defined");
        assert!((f.top - 1.0).abs() < 1e-5 && (f.right - 2.0).abs() < 1e-5);
        assert!((f.left + 2.0).abs() < 1e-5 && (f.bottom + 1.0).abs() < 1e-5);
    }
}
