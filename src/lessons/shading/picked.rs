//! The picked surface point: its link key `pick`, the click that moves it, the cached search
//! for its triangle, and the CPU reference there — exactly what the shader computes, mode by
//! mode (tests compare rendered pixels with it).

use std::rc::Rc;

use glam::{Mat4, Vec3, Vec4};

use super::phong::{self, phong, Terms};
use super::pick::{self, Hit};
use super::state::{FLOOR_HALF, FLOOR_Y};
use super::Shading;
use crate::lesson::fields::TextValue;
use crate::lesson::State;
use crate::scene::mesh::MeshData;
use crate::scene::{Light, Material, MeshKind, ShadingMode};
use crate::url_state::{format_number, snap, Expected};

/// The picked surface point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Picked {
    /// On the sphere, by latitude and longitude in degrees.
    Sphere { lat_deg: f32, lon_deg: f32 },
    /// On the floor, by x and z.
    Floor { x: f32, z: f32 },
}

impl Picked {
    /// The sphere's point seen from its centre in `direction`.
    fn on_sphere(direction: Vec3) -> Self {
        let d = direction.normalize_or(Vec3::Y);
        Picked::Sphere {
            lat_deg: d.y.clamp(-1.0, 1.0).asin().to_degrees(),
            lon_deg: d.x.atan2(d.z).to_degrees(),
        }
    }
}

/// `pick=sphere,<lat>,<lon>` or `pick=floor,<x>,<z>`.
impl TextValue for Picked {
    fn parse(&mut self, text: &str) -> Result<(), Expected> {
        let parts: Vec<&str> = text.split(',').map(str::trim).collect();
        let numbers: Option<Vec<f32>> = parts
            .iter()
            .skip(1)
            .map(|p| p.parse::<f32>().ok().filter(|v| v.is_finite()))
            .collect();
        *self = match (parts.first().copied(), numbers.as_deref()) {
            (Some("sphere"), Some([lat, lon])) if lat.abs() <= 90.0 && lon.abs() <= 180.0 => {
                Picked::Sphere {
                    lat_deg: *lat,
                    lon_deg: *lon,
                }
            }
            (Some("floor"), Some([x, z])) if x.abs() <= FLOOR_HALF && z.abs() <= FLOOR_HALF => {
                Picked::Floor { x: *x, z: *z }
            }
            _ => return Err(Expected::OneOf(vec!["sphere,<lat>,<lon>", "floor,<x>,<z>"])),
        };
        Ok(())
    }

    fn format(&self) -> String {
        let (surface, a, b) = match *self {
            Picked::Sphere { lat_deg, lon_deg } => ("sphere", lat_deg, lon_deg),
            Picked::Floor { x, z } => ("floor", x, z),
        };
        format!("{surface},{},{}", format_number(a), format_number(b))
    }

    /// Within its surface's range, on a step of 0.1° (sphere) or 0.01 (floor).
    fn settle(&mut self) {
        *self = match *self {
            Picked::Sphere { lat_deg, lon_deg } => Picked::Sphere {
                lat_deg: snap(lat_deg.clamp(-90.0, 90.0), 0.1),
                lon_deg: snap(lon_deg.clamp(-180.0, 180.0), 0.1),
            },
            Picked::Floor { x, z } => Picked::Floor {
                x: snap(x.clamp(-FLOOR_HALF, FLOOR_HALF), 0.01),
                z: snap(z.clamp(-FLOOR_HALF, FLOOR_HALF), 0.01),
            },
        };
    }
}

/// One picked-point search: what was searched, and what was found.
pub(super) struct PickSearch {
    picked: Picked,
    mesh_kind: MeshKind,
    world_from_object: Mat4,
    found: Option<(Hit, Rc<MeshData>)>,
}

/// What the reference says about the picked point in the current mode.
pub struct PointReport {
    pub position: Vec3,
    /// The normal the mode lights with at the point (the interpolated one in colour-only
    /// and Gouraud modes, where the pixel itself is not lit with it).
    pub normal: Vec3,
    pub terms: Terms,
    /// The colour the GPU should write, in linear RGB.
    pub color: Vec3,
    /// The point is on the far side of a closed surface (the sphere): the camera cannot see
    /// it, and it is lit with its outward normal, which points away from the eye.
    pub faces_away: bool,
}

/// Whether a surface is closed (the sphere: only its outside can be seen, so a point facing
/// away from the eye is hidden) or open (the floor: both sides can be seen, and the side the
/// eye is on is lit, as the shader does).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Surface {
    Closed,
    Open,
}

impl Shading {
    /// The picked point: its triangle on the mesh it lies on, that mesh, where the mesh is
    /// and its material.
    fn picked_hit(&self) -> Option<(Hit, Rc<MeshData>, Mat4, Material, Surface)> {
        let objects = self.objects();
        let (object, origin, direction) = match self.picked {
            Picked::Sphere { lat_deg, lon_deg } => {
                let (lat, lon) = (lat_deg.to_radians(), lon_deg.to_radians());
                let direction = Vec3::new(lat.cos() * lon.sin(), lat.sin(), lat.cos() * lon.cos());
                (&objects[0], Vec3::ZERO, direction)
            }
            Picked::Floor { x, z } => (&objects[1], Vec3::new(x, FLOOR_Y + 5.0, z), Vec3::NEG_Y),
        };
        let mut cache = self.pick_cache.borrow_mut();
        let fresh = cache.as_ref().is_some_and(|c| {
            c.picked == self.picked
                && c.mesh_kind == object.mesh
                && c.world_from_object == object.world_from_object
        });
        if !fresh {
            let mesh = Rc::new(object.mesh.build());
            let found = pick::ray_mesh(&mesh, object.world_from_object, origin, direction)
                .map(|hit| (hit, mesh));
            *cache = Some(PickSearch {
                picked: self.picked,
                mesh_kind: object.mesh,
                world_from_object: object.world_from_object,
                found,
            });
        }
        let (hit, mesh) = cache.as_ref()?.found.clone()?;
        let (material, surface) = if matches!(self.picked, Picked::Sphere { .. }) {
            (self.material(), Surface::Closed)
        } else {
            (self.object_material(object), Surface::Open)
        };
        Some((hit, mesh, object.world_from_object, material, surface))
    }

    /// The reference at the picked point, lit by the active lights; `None` when the pick
    /// misses its surface.
    pub(super) fn picked_point(&self) -> Option<PointReport> {
        let (hit, mesh, world_from_object, material, surface) = self.picked_hit()?;
        Some(reference_at(
            &hit,
            &mesh,
            world_from_object,
            &material,
            surface,
            &self.active_lights(),
            self.ambient,
            self.eye(),
        ))
    }

    /// A click on the world view: the nearest of the sphere and the floor under the ray is
    /// picked, unless the cylinder (which cannot be picked) is in front of it.
    pub(super) fn pick_on_ray(&mut self, origin: Vec3, direction: Vec3) {
        let [sphere, floor, cylinder] = self
            .objects()
            .map(|o| pick::ray_mesh(&o.mesh.build(), o.world_from_object, origin, direction));
        // The cylinder hides what is behind it, and is not pickable itself.
        let nearest_other = [sphere, floor]
            .iter()
            .flatten()
            .map(|h| h.t)
            .reduce(f32::min);
        self.clicked_cylinder = cylinder.is_some_and(|c| nearest_other.is_none_or(|t| c.t < t));
        if self.clicked_cylinder {
            return;
        }
        match (sphere, floor) {
            (Some(s), f) if f.is_none_or(|f| s.t <= f.t) => {
                self.picked = Picked::on_sphere(s.position);
            }
            (_, Some(f)) => {
                self.picked = Picked::Floor {
                    x: f.position.x,
                    z: f.position.z,
                }
            }
            _ => {}
        }
        self.settle();
    }
}

/// The CPU reference at a hit: exactly what the shader computes there, mode by mode. On an
/// open surface seen from behind the shader lights the side the eye sees (the normal
/// flipped); a point on the far side of a closed surface is hidden, and is lit with its
/// outward normal (its terms are what the light does there).
#[expect(
    clippy::too_many_arguments,
    reason = "the inputs of the shader's formula, each named as in the shader"
)]
pub fn reference_at(
    hit: &Hit,
    mesh: &MeshData,
    world_from_object: Mat4,
    material: &Material,
    surface: Surface,
    lights: &[Light],
    ambient: Vec3,
    eye: Vec4,
) -> PointReport {
    let corners = pick::triangle(mesh, world_from_object, hit);
    let w = hit.weights;
    let smooth_normal =
        (corners[0].1 * w.x + corners[1].1 * w.y + corners[2].1 * w.z).normalize_or(Vec3::Y);
    let face = (corners[1].0 - corners[0].0)
        .cross(corners[2].0 - corners[0].0)
        .normalize_or(Vec3::Y);
    let seen_from_behind = face.dot(phong::to_eye(eye, hit.position)) < 0.0;
    let faces_away = seen_from_behind && surface == Surface::Closed;
    // Two-sided: an open surface seen from behind is lit with the flipped normal.
    let flipped = |n: Vec3| {
        if seen_from_behind && !faces_away {
            -n
        } else {
            n
        }
    };
    let lit =
        |position: Vec3, normal: Vec3| phong(position, normal, eye, material, lights, ambient);
    let (normal, color) = match material.shading {
        ShadingMode::Unlit => (smooth_normal, Some(material.diffuse)),
        ShadingMode::Flat => (flipped(face), None),
        ShadingMode::Gouraud => {
            // Lit at the vertices with their normals, then interpolated.
            let at = |k: usize| lit(corners[k].0, corners[k].1.normalize_or(Vec3::Y)).sum();
            (smooth_normal, Some(at(0) * w.x + at(1) * w.y + at(2) * w.z))
        }
        ShadingMode::Phong => (flipped(smooth_normal), None),
    };
    let terms = lit(hit.position, normal);
    PointReport {
        position: hit.position,
        normal,
        // Lit at the pixel (flat, Phong): the terms' sum.
        color: color.unwrap_or_else(|| terms.sum()),
        terms,
        faces_away,
    }
}

/// The picked point's hit and reference colour, for tests that probe pixels.
pub fn picked_reference(state: &str) -> Option<(Vec3, Vec3)> {
    let mut lesson = Shading::default();
    lesson.load_state(state);
    let at = lesson.picked_point()?;
    Some((at.position, at.color))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;
    use crate::lesson::prelude::*;
    use crate::scene::WORLD_VIEW;

    #[test]
    fn a_point_on_the_far_side_of_the_sphere_is_lit_with_its_outward_normal() {
        // The back of the sphere (longitude 180°, facing −z) and its left side (−90°), with
        // a point light straight in front at (0, 0, 5): l points towards +z, the outward
        // normal away from it, so l·n = −1 and there is neither diffuse nor specular light.
        let lights = "l1=point&l1p=0,0,5";
        let material = "ka=0.1,0.2,0.3&kd=0.6,0.5,0.4&ks=0.8,0.7,0.9&amb=0.2,0.3,0.4&alpha=32";
        for (pick, outward) in [
            ("pick=sphere,0,180", Vec3::NEG_Z),
            ("pick=sphere,-90,0", Vec3::NEG_Y),
        ] {
            let mut lesson = Shading::default();
            let warnings = lesson.load_state(&format!("{material}&{pick}&{lights}"));
            assert!(warnings.is_empty(), "{warnings:?}");
            let at = lesson.picked_point().expect("the pick hits the sphere");
            assert!(
                (at.normal - outward).length() < 0.05,
                "{pick}: n = {}",
                at.normal
            );
            if pick.ends_with("180") {
                assert!((at.terms.lights[0].l_dot_n + 1.0).abs() < 0.01, "{pick}");
                assert_eq!(at.terms.diffuse, Vec3::ZERO, "{pick}");
                assert_eq!(at.terms.specular, Vec3::ZERO, "{pick}");
            }
        }
    }

    #[test]
    fn the_cylinder_hides_what_is_behind_it_from_a_click() {
        let mut lesson = Shading::default();
        let before = lesson.picked;
        let cylinder = lesson.objects()[2]
            .world_from_object
            .transform_point3(Vec3::ZERO);
        // From above and in front, down through the cylinder's centre: the floor is behind
        // it, and without the cylinder the click would pick the floor there.
        let origin = cylinder + Vec3::new(0.0, 6.0, 6.0);
        let direction = (cylinder - origin).normalize();
        let floor = &lesson.objects()[1];
        let behind = pick::ray_mesh(
            &floor.mesh.build(),
            floor.world_from_object,
            origin,
            direction,
        );
        assert!(
            behind.is_some(),
            "the ray must reach the floor behind the cylinder"
        );
        lesson.click(WORLD_VIEW, origin, direction);
        assert_eq!(lesson.picked, before, "picked through the cylinder");
        let text = lesson
            .text(Language::En)
            .get("notice_cylinder_not_pickable")
            .to_owned();
        let notices = lesson.report(Language::En).notices;
        assert!(notices.iter().any(|n| n.text == text));
        // A click on the sphere picks it and clears the notice.
        lesson.click(WORLD_VIEW, Vec3::new(0.0, 0.0, 8.0), Vec3::NEG_Z);
        assert!(matches!(lesson.picked, Picked::Sphere { .. }));
        assert!(!lesson
            .report(Language::En)
            .notices
            .iter()
            .any(|n| n.text == text));
    }

    #[test]
    fn adding_a_directional_light_changes_the_picked_colour() {
        let (_, before) = picked_reference("").expect("picked");
        let (_, after) = picked_reference("l1=point&l2=dir&l2d=-1,0.3,1").expect("picked");
        assert!(after.element_sum() > before.element_sum());
    }
}
