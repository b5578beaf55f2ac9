//! The lesson's parameters, its link (keys in README.md) and what `settle` guarantees.

use glam::{Mat4, Vec3};

use super::math::{project, simple_perspective, Projection};
use super::Perspective;
use crate::lesson::fields::{Fields, State};
use crate::lesson::params::{
    Chain, Choice, CornerHandles, Flag, OrbitParams, Scalar, Vector3, XYZ,
};

pub(super) const D: Scalar = Scalar::hundredths("d", -10.0, 10.0, -2.0);
pub(super) const P: Vector3 = Vector3 {
    key: "p",
    names: XYZ,
    min: -10.0,
    max: 10.0,
    default: Vec3::new(1.0, 0.5, -4.0),
    step: 0.01,
    unit: "",
};
/// The cube's centre.
pub(super) const O: Vector3 = Vector3 {
    key: "o",
    names: XYZ,
    min: -10.0,
    max: 10.0,
    default: Vec3::new(-1.2, -0.6, -5.0),
    step: 0.01,
    unit: "",
};
/// `(M · p) ÷ w`: 0 = p, 1 = M·p, 2 = after the division.
pub(super) const CHAIN: Chain = Chain::new("Mp", 2, 2);
/// Whether the cube and its image are shown.
pub(super) const OBJ: Flag = Flag::new("obj", true);
/// The vertex followed through the chain: `p`, or a cube corner `c1` … `c8`.
pub(super) const TRACK: Choice<Option<u8>> = Choice {
    key: "track",
    options: &[
        ("p", None),
        ("c1", Some(0)),
        ("c2", Some(1)),
        ("c3", Some(2)),
        ("c4", Some(3)),
        ("c5", Some(4)),
        ("c6", Some(5)),
        ("c7", Some(6)),
        ("c8", Some(7)),
    ],
    default: None,
};
/// The main view's camera and its link keys `yaw`, `pitch`, `dist`.
pub(super) const CAMERA: OrbitParams =
    OrbitParams::world(Vec3::new(0.0, 0.0, -2.0), 55.0, 20.0, 10.0);

pub(super) const HANDLE_P: u32 = 0;
pub(super) const HANDLE_CUBE: u32 = 1;
pub(super) const CORNER_HANDLES: CornerHandles = CornerHandles { first: 10 };

/// Cube corners closer than this to the centre plane (in w = z/d) are not projected.
const MIN_CUBE_W: f32 = 0.1;
const CUBE_SIZE: f32 = 1.0;

impl State for Perspective {
    fn fields(&mut self, f: &mut dyn Fields) {
        D.visit(f, &mut self.d);
        P.visit(f, &mut self.p);
        CHAIN.visit(f, &mut self.step);
        OBJ.visit(f, &mut self.show_cube);
        O.visit(f, &mut self.cube_center);
        TRACK.visit(f, &mut self.tracked);
        CAMERA.visit(f, &mut self.camera);
    }

    /// Every parameter within its limits and on its step; remembers the last valid d; no
    /// corner is followed while the cube is hidden.
    fn settle(&mut self) {
        crate::lesson::fields::settle_fields(self);
        if simple_perspective(self.d).is_ok() {
            self.last_valid_d = self.d;
        }
        if !self.show_cube {
            self.tracked = None;
        }
    }
}

impl Perspective {
    /// The followed vertex: its name in the chain and its position.
    pub(super) fn tracked_vertex(&self) -> (String, Vec3) {
        match self.tracked {
            Some(i) if self.show_cube => (
                format!("v{}", i + 1),
                self.cube_corners()[usize::from(i) % 8],
            ),
            _ => ("p".to_owned(), self.p),
        }
    }

    /// The d the picture is drawn with (the last valid one while d = 0).
    pub(super) fn picture_d(&self) -> f32 {
        if simple_perspective(self.d).is_ok() {
            self.d
        } else {
            self.last_valid_d
        }
    }

    pub(super) fn world_from_cube(&self) -> Mat4 {
        Mat4::from_translation(self.cube_center)
            * Mat4::from_rotation_y(30f32.to_radians())
            * Mat4::from_scale(Vec3::splat(CUBE_SIZE))
    }

    /// The cube's eight corners in world space.
    pub(super) fn cube_corners(&self) -> [Vec3; 8] {
        crate::scene::mesh::cube_corners(self.world_from_cube())
    }

    /// Whether every cube corner is clearly in front of the centre (so its image is finite).
    pub(super) fn cube_projects(&self, d: f32) -> bool {
        self.cube_corners()
            .iter()
            .all(|corner| corner.z / d > MIN_CUBE_W)
    }

    /// Half the side of the drawn plane: large enough for p, its image and the cube.
    pub(super) fn plane_half(&self, projection: Option<&Projection>) -> f32 {
        let mut extent = self.p.x.abs().max(self.p.y.abs()).max(2.0);
        if let Some(image) = projection.and_then(|p| p.projected) {
            extent = extent.max(image.x.abs()).max(image.y.abs());
        }
        (extent * 1.25).min(15.0)
    }

    /// Half height of the image view: room for p' and the cube's image.
    pub(super) fn image_half(&self, projection: Option<&Projection>, d: f32) -> f32 {
        let mut extent: f32 = 1.5;
        if let Some(image) = projection.and_then(|p| p.projected) {
            if image.abs().max_element() < 40.0 {
                extent = extent.max(image.x.abs()).max(image.y.abs());
            }
        }
        if self.show_cube && self.cube_projects(d) {
            for corner in self.cube_corners() {
                if let Some(image) = project(corner, d).ok().and_then(|p| p.projected) {
                    extent = extent.max(image.x.abs()).max(image.y.abs());
                }
            }
        }
        (extent * 1.3).min(40.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lesson::prelude::*;

    #[test]
    fn a_full_link_reads_back_as_written() {
        let mut lesson = Perspective::default();
        let link = "d=-3.5&p=2,-1,-6&step=1&obj=1&o=1,1,-3&track=c3&yaw=10&pitch=-5&dist=20";
        let warnings = lesson.load_state(link);
        assert!(warnings.is_empty(), "{warnings:?}");
        assert_eq!(lesson.state_query(), link);
    }

    #[test]
    fn bad_values_fall_back_one_by_one() {
        let mut lesson = Perspective::default();
        let warnings = lesson.load_state("d=banana&p=1,2,3&step=7&pitch=400");
        assert_eq!(warnings.len(), 3, "{warnings:?}");
        assert_eq!(lesson.d, D.default);
        assert_eq!(lesson.p, Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(lesson.step, CHAIN.steps);
    }

    #[test]
    fn a_picked_corner_is_written_to_the_link() {
        let mut lesson = Perspective::default();
        lesson.pick_handle(CORNER_HANDLES.handle(2));
        assert!(lesson.state_query().contains("track=c3"));
        lesson.pick_handle(HANDLE_P);
        assert!(lesson.state_query().contains("track=p"));
    }
}
