//! The lesson's own parameters (the sphere's level, the shading mode, the camera), its link
//! (keys in README.md; the lights', materials' and picked point's parts are read by their
//! files), what `settle` guarantees, and the three objects of the scene.

use glam::{Mat4, Vec3, Vec4};

use super::Shading;
use crate::lesson::fields::{Fields, State};
use crate::lesson::params::{Choice, Int, OrbitParams, TextParam};
use crate::scene::mesh::MAX_SPHERE_LEVEL;
use crate::scene::{Camera, MeshKind, ShadingMode};

/// The sphere's subdivision level: 4 · 4^level triangles.
pub(super) const LEVEL: Int = Int {
    key: "level",
    min: 0,
    max: MAX_SPHERE_LEVEL as usize,
    default: 4,
};
/// How the surfaces are lit.
pub(super) const MODE: Choice<ShadingMode> = Choice {
    key: "mode",
    options: &[
        ("color", ShadingMode::Unlit),
        ("flat", ShadingMode::Flat),
        ("gouraud", ShadingMode::Gouraud),
        ("phong", ShadingMode::Phong),
    ],
    default: ShadingMode::Phong,
};
/// The inspected point (`sphere,<lat>,<lon>` or `floor,<x>,<z>`).
const PICK: TextParam = TextParam { key: "pick" };
/// The views' camera and its link keys `yaw`, `pitch`, `dist`.
pub(super) const CAMERA: OrbitParams = OrbitParams {
    target: Vec3::ZERO,
    yaw_deg: 25.0,
    pitch_deg: 18.0,
    distance: 7.5,
    min_distance: 0.3,
    views: &[],
};

pub(super) const SPHERE_RADIUS: f32 = 1.0;
pub(super) const FLOOR_Y: f32 = -1.2;
pub(super) const FLOOR_HALF: f32 = 6.0;
const FLOOR_DIVISIONS: u32 = 24;
const FLOOR_KD: Vec3 = Vec3::new(0.55, 0.55, 0.52);
const CYLINDER_KD: Vec3 = Vec3::new(0.25, 0.45, 0.75);

/// The catalog key of a mode's name.
pub(super) fn mode_key(mode: ShadingMode) -> &'static str {
    match mode {
        ShadingMode::Unlit => "mode_color",
        ShadingMode::Flat => "mode_flat",
        ShadingMode::Gouraud => "mode_gouraud",
        ShadingMode::Phong => "mode_phong",
    }
}

/// One of the scene's objects, with its mesh in world space (for picking and the reference).
pub struct Object {
    pub mesh: MeshKind,
    pub world_from_object: Mat4,
    pub diffuse: Vec3,
}

impl State for Shading {
    /// The sphere's level, the mode, the material, the lights, the picked point and the
    /// camera (the material's and the lights' parts are listed by their files).
    fn fields(&mut self, f: &mut dyn Fields) {
        LEVEL.visit(f, &mut self.level);
        MODE.visit(f, &mut self.mode);
        self.material_fields(f);
        self.light_fields(f);
        PICK.visit(f, &mut self.picked);
        CAMERA.visit(f, &mut self.camera);
    }
}

impl Shading {
    /// The sphere's level as the mesh takes it.
    fn sphere_level(&self) -> u32 {
        u32::try_from(self.level).unwrap_or(MAX_SPHERE_LEVEL)
    }

    /// The sphere's triangles: 4 · 4^level.
    pub(super) fn triangles(&self) -> usize {
        4 * 4usize.pow(self.sphere_level())
    }

    /// The sphere, the floor and the cylinder.
    pub fn objects(&self) -> [Object; 3] {
        [
            Object {
                mesh: MeshKind::Sphere {
                    level: self.sphere_level(),
                    smooth: true,
                },
                world_from_object: Mat4::from_scale(Vec3::splat(SPHERE_RADIUS)),
                diffuse: self.kd,
            },
            Object {
                mesh: MeshKind::Grid {
                    divisions: FLOOR_DIVISIONS,
                },
                world_from_object: Mat4::from_translation(Vec3::new(0.0, FLOOR_Y, 0.0))
                    * Mat4::from_scale(Vec3::new(2.0 * FLOOR_HALF, 1.0, 2.0 * FLOOR_HALF)),
                diffuse: FLOOR_KD,
            },
            Object {
                mesh: MeshKind::Cylinder { segments: 40 },
                world_from_object: Mat4::from_translation(Vec3::new(2.6, FLOOR_Y + 1.0, -0.8))
                    * Mat4::from_scale(Vec3::new(1.2, 2.0, 1.2)),
                diffuse: CYLINDER_KD,
            },
        ]
    }

    /// The eye for lighting, as the views use it.
    pub(super) fn eye(&self) -> Vec4 {
        Camera::Orbit(self.camera).eye_in_world()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_full_link_reads_back_as_written() {
        let links = [
            "level=5&mode=gouraud&mat=brass&amb=0.2,0.2,0.2&l1=point&l1p=3,3.5,4&l1c=0.9,0.9,0.9&l1k=1,0,0&l1on=1&pick=sphere,25,30&yaw=25&pitch=18&dist=7.5",
            "level=2&mode=flat&ka=0.1,0.2,0.3&kd=0.5,0.5,0.5&ks=0,0,0&alpha=8&amb=0.1,0.1,0.1&l1=dir&l1d=-0.6,0.7,0.4&l1c=1,1,1&l1on=0&l2=spot&l2p=-1.5,3.5,1.5&l2d=0.35,-1,-0.35&l2c=0.9,0.9,0.9&l2k=1,0,0&l2cut=25&l2exp=8&l2on=1&pick=floor,1.5,-2&yaw=0&pitch=10&dist=4",
        ];
        for link in links {
            let mut lesson = Shading::default();
            let warnings = lesson.load_state(link);
            assert!(warnings.is_empty(), "{warnings:?}");
            assert_eq!(lesson.state_query(), link);
        }
    }

    #[test]
    fn bad_values_are_reported_one_by_one() {
        let mut lesson = Shading::default();
        let warnings =
            lesson.load_state("mode=wireframe&mat=cheese&l1=laser&pick=moon,1,2&level=9");
        assert_eq!(warnings.len(), 5, "{warnings:?}");
        assert_eq!(lesson.mode, ShadingMode::Phong);
        assert_eq!(lesson.level, LEVEL.default);
    }
}
