// The corner of a quad drawn as two triangles (0 1 2 / 2 1 3): vertex 0..6 -> (-1|1, -1|1).
// Arithmetic rather than a switch: less code for a software rasterizer's shader compiler.
fn quad_corner(vertex: u32) -> vec2<f32> {
    let right = vertex == 1u || vertex == 4u || vertex == 5u;
    let top = vertex == 2u || vertex == 3u || vertex == 5u;
    return vec2<f32>(select(-1.0, 1.0, right), select(-1.0, 1.0, top));
}
