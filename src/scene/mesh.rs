//! The meshes every lesson can draw, generated on the CPU (and tested here).
//!
//! All meshes are centred in object space: cube and plane of side 1, sphere of radius 1,
//! cylinder of radius 0.5 and height 1 along y, cone with a unit base on y = 0 and its tip
//! at y = 1.

use glam::Vec3;

/// Which mesh to draw. Meshes are generated once per kind and cached by the renderer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MeshKind {
    /// Unit cube `[-0.5, 0.5]³`, one normal per face.
    Cube,
    /// Unit square in the xz plane, normal +y.
    Plane,
    /// The unit square split into `divisions × divisions` cells (for per-vertex lighting).
    Grid { divisions: u32 },
    /// Radius 0.5, height 1 along y, with caps.
    Cylinder { segments: u32 },
    /// Unit base on y = 0, tip at (0, 1, 0).
    Cone,
    /// Unit sphere by recursive subdivision of a tetrahedron (`4 · 4^level` triangles).
    Sphere { level: u32, smooth: bool },
    /// Geometry made by a lesson, found in [`crate::scene::Scene::custom_meshes`] by key
    /// (e.g. the part of an object below a light). Equal keys must mean equal data.
    Custom(u64),
}

/// Highest sphere subdivision level (4 · 4⁷ = 65 536 triangles).
pub const MAX_SPHERE_LEVEL: u32 = 7;

/// The eight corners of the unit cube placed by `world_from_cube` (corner i has x, y, z
/// from bits 0, 1, 2 of i: 0 = −0.5, 1 = +0.5).
pub fn cube_corners(world_from_cube: glam::Mat4) -> [Vec3; 8] {
    std::array::from_fn(|i| {
        let half = |bit: usize| if i & (1 << bit) == 0 { -0.5 } else { 0.5 };
        world_from_cube.transform_point3(Vec3::new(half(0), half(1), half(2)))
    })
}

/// The twelve edges of a box whose corners are numbered as in [`cube_corners`] (bits 0, 1,
/// 2 of the index = x, y, z): corner pairs that differ in one bit.
pub const CUBE_EDGES: [(usize, usize); 12] = [
    (0, 1),
    (2, 3),
    (4, 5),
    (6, 7),
    (0, 2),
    (1, 3),
    (4, 6),
    (5, 7),
    (0, 4),
    (1, 5),
    (2, 6),
    (3, 7),
];

/// Triangle mesh data: positions, normals and triangle indices.
#[derive(Clone, Debug, Default)]
pub struct MeshData {
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    pub indices: Vec<u32>,
}

impl MeshData {
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// The same mesh with every vertex moved by `world_from_object` (an affine matrix).
    pub fn transformed(&self, world_from_object: glam::Mat4) -> MeshData {
        let normal_matrix = glam::Mat3::from_mat4(world_from_object)
            .inverse()
            .transpose();
        MeshData {
            positions: self
                .positions
                .iter()
                .map(|p| {
                    world_from_object
                        .transform_point3(Vec3::from(*p))
                        .to_array()
                })
                .collect(),
            normals: self
                .normals
                .iter()
                .map(|n| {
                    (normal_matrix * Vec3::from(*n))
                        .normalize_or_zero()
                        .to_array()
                })
                .collect(),
            indices: self.indices.clone(),
        }
    }

    fn push_vertex(&mut self, position: Vec3, normal: Vec3) -> u32 {
        self.positions.push(position.to_array());
        self.normals.push(normal.to_array());
        (self.positions.len() - 1) as u32
    }

    /// A triangle with its own face normal (flat shading).
    fn push_flat_triangle(&mut self, a: Vec3, b: Vec3, c: Vec3) {
        let normal = (b - a).cross(c - a).normalize_or_zero();
        for p in [a, b, c] {
            let i = self.push_vertex(p, normal);
            self.indices.push(i);
        }
    }

    /// A quad `a b c d` (counter-clockwise seen from the front), one normal.
    fn push_quad(&mut self, a: Vec3, b: Vec3, c: Vec3, d: Vec3, normal: Vec3) {
        let i = self.push_vertex(a, normal);
        self.push_vertex(b, normal);
        self.push_vertex(c, normal);
        self.push_vertex(d, normal);
        self.indices
            .extend_from_slice(&[i, i + 1, i + 2, i, i + 2, i + 3]);
    }
}

impl MeshKind {
    /// Generates the mesh. Parameters are clamped to sensible limits.
    pub fn build(self) -> MeshData {
        match self {
            MeshKind::Cube => cube(),
            MeshKind::Plane => grid(1),
            MeshKind::Grid { divisions } => grid(divisions.clamp(1, 256)),
            MeshKind::Cylinder { segments } => cylinder(segments.clamp(3, 256)),
            MeshKind::Cone => cone(24),
            MeshKind::Sphere { level, smooth } => sphere(level.min(MAX_SPHERE_LEVEL), smooth),
            // Custom geometry comes with the scene, not from here.
            MeshKind::Custom(_) => MeshData::default(),
        }
    }
}

fn cube() -> MeshData {
    let mut mesh = MeshData::default();
    for axis in 0..3 {
        for sign in [-1.0f32, 1.0] {
            let mut n = Vec3::ZERO;
            n[axis] = sign;
            // Any u ⊥ n with v = n × u gives u × v = n (counter-clockwise from outside).
            let u = n.any_orthonormal_vector();
            let v = n.cross(u);
            let c = n * 0.5;
            let (hu, hv) = (u * 0.5, v * 0.5);
            mesh.push_quad(c - hu - hv, c + hu - hv, c + hu + hv, c - hu + hv, n);
        }
    }
    mesh
}

fn grid(divisions: u32) -> MeshData {
    let mut mesh = MeshData::default();
    let n = divisions;
    for j in 0..=n {
        for i in 0..=n {
            let x = i as f32 / n as f32 - 0.5;
            let z = j as f32 / n as f32 - 0.5;
            mesh.push_vertex(Vec3::new(x, 0.0, z), Vec3::Y);
        }
    }
    let row = n + 1;
    for j in 0..n {
        for i in 0..n {
            let a = j * row + i;
            let (b, c, d) = (a + 1, a + row + 1, a + row);
            // Counter-clockwise seen from +y.
            mesh.indices.extend_from_slice(&[a, d, c, a, c, b]);
        }
    }
    mesh
}

/// The k-th of `segments` unit directions around +y, counter-clockwise seen from above.
fn ring_direction(k: u32, segments: u32) -> Vec3 {
    let t = k as f32 / segments as f32 * std::f32::consts::TAU;
    Vec3::new(t.cos(), 0.0, -t.sin())
}

fn cylinder(segments: u32) -> MeshData {
    let mut mesh = MeshData::default();
    let ring = |k: u32| ring_direction(k, segments);
    for k in 0..segments {
        let (d0, d1) = (ring(k), ring(k + 1));
        let (b0, b1) = (d0 * 0.5 - Vec3::Y * 0.5, d1 * 0.5 - Vec3::Y * 0.5);
        let (t0, t1) = (b0 + Vec3::Y, b1 + Vec3::Y);
        // Side with smooth normals.
        let i = mesh.push_vertex(b0, d0);
        mesh.push_vertex(b1, d1);
        mesh.push_vertex(t1, d1);
        mesh.push_vertex(t0, d0);
        mesh.indices
            .extend_from_slice(&[i, i + 1, i + 2, i, i + 2, i + 3]);
        // Caps.
        mesh.push_flat_triangle(Vec3::Y * 0.5, t0, t1);
        mesh.push_flat_triangle(-Vec3::Y * 0.5, b1, b0);
    }
    mesh
}

fn cone(segments: u32) -> MeshData {
    let mut mesh = MeshData::default();
    let ring = |k: u32| ring_direction(k, segments);
    for k in 0..segments {
        let (a, b) = (ring(k), ring(k + 1));
        mesh.push_flat_triangle(a, b, Vec3::Y);
        mesh.push_flat_triangle(Vec3::ZERO, b, a);
    }
    mesh
}

/// Recursive subdivision of a regular tetrahedron, each new vertex pushed onto the sphere.
fn sphere(level: u32, smooth: bool) -> MeshData {
    let s = 1.0 / 3.0f32.sqrt();
    let v = [
        Vec3::new(s, s, s),
        Vec3::new(-s, -s, s),
        Vec3::new(-s, s, -s),
        Vec3::new(s, -s, -s),
    ];
    let mut triangles = vec![
        [v[0], v[1], v[3]],
        [v[0], v[2], v[1]],
        [v[0], v[3], v[2]],
        [v[1], v[2], v[3]],
    ];
    for _ in 0..level {
        let mut next = Vec::with_capacity(triangles.len() * 4);
        for [a, b, c] in triangles {
            let ab = ((a + b) * 0.5).normalize();
            let bc = ((b + c) * 0.5).normalize();
            let ca = ((c + a) * 0.5).normalize();
            next.extend_from_slice(&[[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
        }
        triangles = next;
    }
    let mut mesh = MeshData::default();
    for [a, b, c] in triangles {
        if smooth {
            for p in [a, b, c] {
                let i = mesh.push_vertex(p, p);
                mesh.indices.push(i);
            }
        } else {
            mesh.push_flat_triangle(a, b, c);
        }
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cube_edges_join_corners_one_unit_apart() {
        let corners = cube_corners(glam::Mat4::IDENTITY);
        for (a, b) in CUBE_EDGES {
            assert!(
                ((corners[a] - corners[b]).length() - 1.0).abs() < 1e-6,
                "{a}-{b}"
            );
        }
        let mut unique = CUBE_EDGES.to_vec();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), 12);
    }

    fn assert_outward_and_unit(mesh: &MeshData, center: Vec3) {
        for tri in mesh.indices.chunks(3) {
            let [a, b, c] = [0, 1, 2].map(|k| Vec3::from(mesh.positions[tri[k] as usize]));
            let face = (b - a).cross(c - a);
            let centroid = (a + b + c) / 3.0;
            assert!(
                face.dot(centroid - center) > 0.0,
                "triangle faces inward: {a} {b} {c}"
            );
            for &i in tri {
                let n = Vec3::from(mesh.normals[i as usize]);
                assert!((n.length() - 1.0).abs() < 1e-4);
            }
        }
    }

    #[test]
    fn sphere_triangle_counts_follow_four_to_the_level() {
        for level in 0..=MAX_SPHERE_LEVEL {
            let mesh = MeshKind::Sphere {
                level,
                smooth: true,
            }
            .build();
            assert_eq!(mesh.triangle_count(), 4 * 4usize.pow(level));
        }
    }

    #[test]
    fn sphere_vertices_lie_on_the_unit_sphere_and_face_outward() {
        for smooth in [true, false] {
            let mesh = MeshKind::Sphere { level: 3, smooth }.build();
            for p in &mesh.positions {
                assert!((Vec3::from(*p).length() - 1.0).abs() < 1e-5);
            }
            assert_outward_and_unit(&mesh, Vec3::ZERO);
        }
    }

    #[test]
    fn closed_meshes_face_outward() {
        assert_outward_and_unit(&MeshKind::Cube.build(), Vec3::ZERO);
        assert_outward_and_unit(&MeshKind::Cylinder { segments: 12 }.build(), Vec3::ZERO);
        assert_outward_and_unit(&MeshKind::Cone.build(), Vec3::new(0.0, 0.3, 0.0));
        let cube = MeshKind::Cube.build();
        assert_eq!(cube.triangle_count(), 12);
        for p in &cube.positions {
            assert!(Vec3::from(*p).abs().max_element() == 0.5);
        }
    }

    #[test]
    fn grid_faces_up() {
        let mesh = MeshKind::Grid { divisions: 4 }.build();
        assert_eq!(mesh.triangle_count(), 32);
        for tri in mesh.indices.chunks(3) {
            let [a, b, c] = [0, 1, 2].map(|k| Vec3::from(mesh.positions[tri[k] as usize]));
            assert!((b - a).cross(c - a).y > 0.0);
        }
    }
}
