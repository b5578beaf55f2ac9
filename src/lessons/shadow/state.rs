//! The lesson's parameters, its link (keys in README.md) and what `settle` guarantees.

use glam::{Mat4, Vec3, Vec4};

use super::general::{Setup, FLOOR};
use super::Shadow;
use crate::lesson::fields::{Fields, State};
use crate::lesson::params::{
    Chain, Corner, CornerHandles, Int, OrbitParams, Scalar, Vector3, Vector4, XYZ,
};
use crate::scene::{MeshKind, Rgba, WORLD_VIEW};

/// The light L = (x, y, z, w): a point (w = 1, the link's `light=x,y,z`) or the direction
/// towards a light at infinity (w = 0, `light=x,y,z,0`).
pub(super) const LIGHT: Vector4 = Vector4 {
    key: "light",
    names: ["x", "y", "z", "w"],
    min: Vec4::new(-10.0, -10.0, -10.0, 0.0),
    max: Vec4::new(10.0, 10.0, 10.0, 1.0),
    default: Vec4::new(1.5, 5.0, 1.0, 1.0),
    step: Vec4::new(0.01, 0.01, 0.01, 1.0),
    implied_w: Some(1.0),
};
/// The plane π = (a, b, c, d) that receives the shadow, a·x + b·y + c·z + d = 0 (the floor
/// y = 0 by default).
pub(super) const PLANE: Vector4 = Vector4 {
    key: "plane",
    names: ["a", "b", "c", "d"],
    min: Vec4::new(-1.0, -1.0, -1.0, -10.0),
    max: Vec4::new(1.0, 1.0, 1.0, 10.0),
    default: FLOOR,
    step: Vec4::splat(0.01),
    implied_w: None,
};
/// `T(L) · M · T(−L)`: 0 = nothing, 1 = T(−L), 2 = M·T(−L), 3 = the whole chain.
pub(super) const CHAIN: Chain = Chain::new("S", 3, 3);
/// The cube's centre.
pub(super) const CUBE: Vector3 = Vector3 {
    key: "cube",
    names: XYZ,
    min: -6.0,
    max: 6.0,
    default: Vec3::new(0.0, 0.6, 0.0),
    step: 0.01,
    unit: "",
};
/// The cube's turn about y.
pub(super) const ROT: Scalar = Scalar::degrees("rot", -180.0, 180.0, 30.0, 0.5);
/// The sphere's centre.
pub(super) const SPHERE: Vector3 = Vector3 {
    key: "sphere",
    names: XYZ,
    min: -6.0,
    max: 6.0,
    default: Vec3::new(-1.8, 0.8, 1.4),
    step: 0.01,
    unit: "",
};
/// Light samples for the soft shadow (1 = hard).
pub(super) const SAMPLES: Int = Int {
    key: "n",
    min: 1,
    max: 64,
    default: 16,
};
/// Radius of the area light.
pub(super) const RADIUS: Scalar = Scalar::hundredths("r", 0.0, 2.0, 0.35);
/// The cube corner followed through the chain (default c8).
pub(super) const TRACK: Corner = Corner::tracked(7);
pub(super) const CAMERA_TARGET: Vec3 = Vec3::new(0.0, 1.0, 0.0);
/// The main view's camera (also the hard view's) and its link keys `yaw`, `pitch`, `dist`.
pub(super) const CAMERA: OrbitParams = OrbitParams {
    target: CAMERA_TARGET,
    yaw_deg: 35.0,
    pitch_deg: 28.0,
    distance: 15.0,
    min_distance: 1.0,
    views: &[WORLD_VIEW, "hard"],
};

pub(super) const HANDLE_LIGHT: u32 = 0;
pub(super) const HANDLE_CUBE: u32 = 1;
pub(super) const HANDLE_SPHERE: u32 = 2;
pub(super) const CORNER_HANDLES: CornerHandles = CornerHandles { first: 10 };

const CUBE_SIZE: f32 = 1.2;
const SPHERE_RADIUS: f32 = 0.8;
const SPHERE_MESH: MeshKind = MeshKind::Sphere {
    level: 4,
    smooth: true,
};
const CUBE_COLOR: Rgba = Rgba::rgb(0.3, 0.62, 0.85);
const SPHERE_COLOR: Rgba = Rgba::rgb(0.85, 0.42, 0.35);

/// One solid of the scene: the cube or the sphere, which cast the shadows.
pub(super) struct Solid {
    /// Names the object in the cache key of its clipped shadow caster.
    pub id: u64,
    pub mesh: MeshKind,
    pub world_from_object: Mat4,
    pub color: Rgba,
}

impl State for Shadow {
    fn fields(&mut self, f: &mut dyn Fields) {
        LIGHT.visit(f, &mut self.light);
        PLANE.visit(f, &mut self.plane);
        CHAIN.visit(f, &mut self.step);
        CUBE.visit(f, &mut self.cube_center);
        ROT.visit(f, &mut self.cube_turn_deg);
        SPHERE.visit(f, &mut self.sphere_center);
        SAMPLES.visit(f, &mut self.samples);
        RADIUS.visit(f, &mut self.area_radius);
        TRACK.visit(f, &mut self.tracked);
        CAMERA.visit(f, &mut self.camera);
    }

    /// Every parameter within its limits and on its step; remembers the last light and
    /// plane with a defined shadow matrix.
    fn settle(&mut self) {
        crate::lesson::fields::settle_fields(self);
        if self.setup().degenerate().is_none() {
            self.last_valid = self.setup();
        }
    }
}

impl Shadow {
    /// The light and the plane as the link gives them.
    pub(super) fn setup(&self) -> Setup {
        Setup {
            plane: self.plane,
            light: self.light,
        }
    }

    /// The light and plane the picture is drawn with: the last valid ones while the shadow
    /// matrix is undefined (y_l = 0, a light along the plane, no plane).
    pub(super) fn picture_setup(&self) -> Setup {
        if self.setup().degenerate().is_none() {
            self.setup()
        } else {
            self.last_valid
        }
    }

    /// Whether the soft shadow differs from the hard one (more than one sample over a disc).
    pub(super) fn is_soft(&self) -> bool {
        self.samples > 1 && self.area_radius > 0.0
    }

    pub(super) fn world_from_cube(&self) -> Mat4 {
        Mat4::from_translation(self.cube_center)
            * Mat4::from_rotation_y(self.cube_turn_deg.to_radians())
            * Mat4::from_scale(Vec3::splat(CUBE_SIZE))
    }

    /// The cube and the sphere.
    pub(super) fn objects(&self) -> [Solid; 2] {
        [
            Solid {
                id: 1,
                mesh: MeshKind::Cube,
                world_from_object: self.world_from_cube(),
                color: CUBE_COLOR,
            },
            Solid {
                id: 2,
                mesh: SPHERE_MESH,
                world_from_object: Mat4::from_translation(self.sphere_center)
                    * Mat4::from_scale(Vec3::splat(SPHERE_RADIUS)),
                color: SPHERE_COLOR,
            },
        ]
    }

    /// The cube's eight corners in world space.
    pub(super) fn cube_corners(&self) -> [Vec3; 8] {
        crate::scene::mesh::cube_corners(self.world_from_cube())
    }

    /// The followed corner: its name in the chain and its position.
    pub(super) fn tracked_vertex(&self) -> (String, Vec3) {
        let i = usize::from(self.tracked) % 8;
        (format!("v{}", i + 1), self.cube_corners()[i])
    }

    /// Whether any part of any object is as far from the plane as a point light or farther,
    /// and whether any part is behind the plane (no shadow on the plane for those parts).
    pub(super) fn objects_reach_light_or_plane(&self, setup: &Setup) -> (bool, bool) {
        let (mut reach, mut behind) = (false, false);
        for object in self.objects() {
            let mesh = object.mesh.build().transformed(object.world_from_object);
            for p in mesh.positions.iter().map(|p| Vec3::from(*p)) {
                reach |= setup.beyond_light(p);
                behind |= setup.behind_plane(p);
            }
        }
        (reach, behind)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_full_link_reads_back_as_written() {
        let link = "light=2,4.5,-1&plane=0,1,0,0&step=2&cube=0.5,0.6,0&rot=45&sphere=-2,1,2&n=8&r=0.5&track=c3&yaw=10&pitch=30&dist=12";
        let mut lesson = Shadow::default();
        assert!(lesson.load_state(link).is_empty());
        assert_eq!(lesson.state_query(), link);
    }

    #[test]
    fn a_directional_light_and_a_plane_read_back_and_old_links_keep_their_meaning() {
        let link = "light=1,2,0.5,0&plane=1,0,0,3&step=3";
        let mut lesson = Shadow::default();
        assert!(lesson.load_state(link).is_empty());
        assert_eq!(lesson.light, Vec4::new(1.0, 2.0, 0.5, 0.0));
        assert_eq!(lesson.plane, Vec4::new(1.0, 0.0, 0.0, 3.0));
        assert!(
            lesson.state_query().starts_with(link),
            "{}",
            lesson.state_query()
        );
        // A link without the new keys is the lecture's floor with a point light.
        assert!(lesson.load_state("light=2,4,1").is_empty());
        assert!(lesson.setup().is_lecture_case());
        assert!(lesson
            .state_query()
            .starts_with("light=2,4,1&plane=0,1,0,0&"));
        // `light=x,y,z,1` is the same point; anything else for w is said.
        assert!(lesson.load_state("light=2,4,1,1").is_empty());
        assert!(lesson.setup().is_point());
        for bad in [
            "light=2,4,1,0,0",
            "light=2,4",
            "plane=0,1,0",
            "light=2,4,1,3",
        ] {
            assert!(!lesson.load_state(bad).is_empty(), "{bad}");
            assert!(lesson.setup().is_lecture_case(), "{bad}: the default stays");
        }
    }
}
