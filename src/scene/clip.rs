//! Cutting triangle meshes by planes (Sutherland–Hodgman, one plane at a time): the part of an
//! object below a light (shadows), or inside a view volume (clipping).

use glam::Vec3;

use super::mesh::MeshData;

/// The half-space `normal · p <= offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfSpace {
    pub normal: Vec3,
    pub offset: f32,
}

impl HalfSpace {
    pub fn new(normal: Vec3, offset: f32) -> Self {
        Self { normal, offset }
    }

    fn distance(&self, p: Vec3) -> f32 {
        self.normal.dot(p) - self.offset
    }
}

/// The six half-spaces of an axis-aligned box.
pub fn box_half_spaces(min: Vec3, max: Vec3) -> [HalfSpace; 6] {
    [
        HalfSpace::new(Vec3::X, max.x),
        HalfSpace::new(Vec3::NEG_X, -min.x),
        HalfSpace::new(Vec3::Y, max.y),
        HalfSpace::new(Vec3::NEG_Y, -min.y),
        HalfSpace::new(Vec3::Z, max.z),
        HalfSpace::new(Vec3::NEG_Z, -min.z),
    ]
}

type Vertex = (Vec3, Vec3);

fn clip_polygon(vertices: &[Vertex], plane: HalfSpace) -> Vec<Vertex> {
    let mut out = Vec::with_capacity(vertices.len() + 2);
    for (i, current) in vertices.iter().enumerate() {
        let next = &vertices[(i + 1) % vertices.len()];
        let (dc, dn) = (plane.distance(current.0), plane.distance(next.0));
        if dc <= 0.0 {
            out.push(*current);
        }
        if (dc <= 0.0) != (dn <= 0.0) {
            let t = dc / (dc - dn);
            out.push((
                current.0.lerp(next.0, t),
                current.1.lerp(next.1, t).normalize_or_zero(),
            ));
        }
    }
    out
}

/// The part of a mesh inside every half-space (normals interpolated along cut edges).
pub fn clip_mesh(mesh: &MeshData, half_spaces: &[HalfSpace]) -> MeshData {
    let mut out = MeshData::default();
    for triangle in mesh.indices.chunks(3) {
        let mut polygon: Vec<Vertex> = triangle
            .iter()
            .map(|&i| {
                (
                    Vec3::from(mesh.positions[i as usize]),
                    Vec3::from(mesh.normals[i as usize]),
                )
            })
            .collect();
        for plane in half_spaces {
            if polygon.len() < 3 {
                break;
            }
            polygon = clip_polygon(&polygon, *plane);
        }
        for k in 1..polygon.len().saturating_sub(1) {
            for (p, n) in [polygon[0], polygon[k], polygon[k + 1]] {
                out.positions.push(p.to_array());
                out.normals.push(n.to_array());
                out.indices.push(out.indices.len() as u32);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::MeshKind;

    #[test]
    fn a_box_keeps_what_is_inside_it() {
        let cube = MeshKind::Cube.build();
        let inside = clip_mesh(&cube, &box_half_spaces(Vec3::splat(-1.0), Vec3::splat(1.0)));
        assert_eq!(inside.triangle_count(), cube.triangle_count());
        let half = clip_mesh(
            &cube,
            &box_half_spaces(Vec3::new(0.0, -1.0, -1.0), Vec3::splat(1.0)),
        );
        assert!(half.positions.iter().all(|p| p[0] >= -1e-6));
        assert!(half.positions.iter().any(|p| p[0].abs() < 1e-6));
        let none = clip_mesh(&cube, &box_half_spaces(Vec3::splat(2.0), Vec3::splat(3.0)));
        assert_eq!(none.triangle_count(), 0);
    }
}
