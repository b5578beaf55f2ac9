//! The lesson's own parameters (the sphere's level, the shading mode, the camera), its link
//! (keys in README.md; the lights', materials' and picked point's parts are read by their
//! files), what `settle` guarantees, and the three objects of the scene.

use glam::{Mat4, Vec3, Vec4};

use super::Shading;
use crate::lesson::params::{Int, OrbitParams};
use crate::scene::mesh::MAX_SPHERE_LEVEL;
use crate::scene::{Camera, MeshKind, ShadingMode};
use crate::url_state::{StateReader, StateWriter, Warning};

/// The sphere's subdivision level: 4 · 4^level triangles.
pub(super) const LEVEL: Int = Int {
    key: "level",
    min: 0,
    max: MAX_SPHERE_LEVEL as usize,
    default: 4,
};
pub(super) const MODE_OPTIONS: [(&str, ShadingMode); 4] = [
    ("color", ShadingMode::Unlit),
    ("flat", ShadingMode::Flat),
    ("gouraud", ShadingMode::Gouraud),
    ("phong", ShadingMode::Phong),
];
/// The views' camera and its link keys `yaw`, `pitch`, `dist`.
pub(super) const CAMERA: OrbitParams = OrbitParams {
    target: Vec3::ZERO,
    yaw_deg: 25.0,
    pitch_deg: 18.0,
    distance: 7.5,
    min_distance: 0.3,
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

impl Shading {
    /// Resets to the defaults, then applies a link's query.
    pub(super) fn read_link(&mut self, query: &str) -> Vec<Warning> {
        *self = Self::default();
        let mut r = StateReader::new(query);
        self.level = LEVEL.read(&mut r);
        self.mode = r.choice("mode", &MODE_OPTIONS, ShadingMode::Phong);
        self.read_material(&mut r);
        self.read_lights(&mut r);
        self.picked = self.picked.read(&mut r);
        self.camera = CAMERA.read(&mut r);
        self.settle();
        r.finish()
    }

    /// The whole state as a link query, every key in a fixed order.
    pub(super) fn write_link(&self) -> String {
        let mut w = StateWriter::new();
        LEVEL.write(&mut w, self.level);
        w.option("mode", &MODE_OPTIONS, &self.mode);
        self.write_material(&mut w);
        self.write_lights(&mut w);
        self.picked.write(&mut w);
        CAMERA.write(&mut w, &self.camera);
        w.finish()
    }

    /// Every parameter within its limits and on its step, at most four lights, the picked
    /// point on its surface's range.
    pub(super) fn settle(&mut self) {
        self.level = LEVEL.settle(self.level);
        self.settle_material();
        self.settle_lights();
        self.picked = self.picked.settle();
        self.camera = CAMERA.settle(self.camera);
    }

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
    use crate::lesson::Lesson;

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
