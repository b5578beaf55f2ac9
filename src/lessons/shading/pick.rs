//! Finding the triangle under a surface point, for the picked point's vectors and for the
//! CPU reference: ray–triangle intersection (Möller–Trumbore) and barycentric interpolation.

use glam::{Mat4, Vec3};

use crate::scene::mesh::MeshData;

/// Where a ray meets a mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Distance along the (unit) ray.
    pub t: f32,
    /// The world-space point.
    pub position: Vec3,
    /// Index of the first of the triangle's three entries in `indices`.
    pub first_index: usize,
    /// Barycentric weights of the triangle's vertices.
    pub weights: Vec3,
}

/// The nearest hit of the ray `origin + t·direction` (t > 0) with a mesh placed by an affine
/// `world_from_object`.
pub fn ray_mesh(
    mesh: &MeshData,
    world_from_object: Mat4,
    origin: Vec3,
    direction: Vec3,
) -> Option<Hit> {
    let direction = direction.try_normalize()?;
    let world = |i: u32| world_from_object.transform_point3(Vec3::from(mesh.positions[i as usize]));
    let mut best: Option<Hit> = None;
    for (k, triangle) in mesh.indices.chunks(3).enumerate() {
        let [a, b, c] = [world(triangle[0]), world(triangle[1]), world(triangle[2])];
        let (e1, e2) = (b - a, c - a);
        let p = direction.cross(e2);
        let det = e1.dot(p);
        if det.abs() < 1e-12 {
            continue;
        }
        let s = origin - a;
        let u = s.dot(p) / det;
        let q = s.cross(e1);
        let v = direction.dot(q) / det;
        let t = e2.dot(q) / det;
        let eps = -1e-6;
        if u < eps || v < eps || u + v > 1.0 - eps || t <= 1e-6 {
            continue;
        }
        if best.is_none_or(|h| t < h.t) {
            best = Some(Hit {
                t,
                position: origin + direction * t,
                first_index: 3 * k,
                weights: Vec3::new(1.0 - u - v, u, v),
            });
        }
    }
    best
}

/// The three world-space vertices of the hit triangle, with their world normals.
pub fn triangle(mesh: &MeshData, world_from_object: Mat4, hit: &Hit) -> [(Vec3, Vec3); 3] {
    let normal_matrix = glam::Mat3::from_mat4(world_from_object)
        .inverse()
        .transpose();
    std::array::from_fn(|k| {
        let i = mesh.indices[hit.first_index + k] as usize;
        (
            world_from_object.transform_point3(Vec3::from(mesh.positions[i])),
            normal_matrix * Vec3::from(mesh.normals[i]),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::MeshKind;

    #[test]
    fn a_ray_from_the_centre_hits_the_sphere_at_radius_one() {
        let mesh = MeshKind::Sphere {
            level: 3,
            smooth: true,
        }
        .build();
        let direction = Vec3::new(0.3, 0.5, -0.8).normalize();
        let hit = ray_mesh(&mesh, Mat4::IDENTITY, Vec3::ZERO, direction).expect("hits");
        assert!(hit.t > 0.95 && hit.t <= 1.0 + 1e-5, "{}", hit.t);
        assert!((hit.weights.element_sum() - 1.0).abs() < 1e-5);
        let [a, b, c] = triangle(&mesh, Mat4::IDENTITY, &hit);
        let rebuilt = a.0 * hit.weights.x + b.0 * hit.weights.y + c.0 * hit.weights.z;
        assert!((rebuilt - hit.position).length() < 1e-5);
        assert!(ray_mesh(&mesh, Mat4::IDENTITY, Vec3::new(5.0, 0.0, 0.0), Vec3::X).is_none());
    }

    #[test]
    fn the_nearest_hit_wins_on_a_moved_mesh() {
        let mesh = MeshKind::Cube.build();
        let world = Mat4::from_translation(Vec3::new(0.0, 0.0, -5.0));
        let hit = ray_mesh(&mesh, world, Vec3::ZERO, Vec3::NEG_Z).expect("hits");
        assert!((hit.t - 4.5).abs() < 1e-5);
    }
}
