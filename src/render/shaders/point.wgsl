// Round points (markers) with a dark rim, one instanced quad each. Their colours, never lit,
// arrive sRGB-encoded from the CPU.

// The dark rim: 0.35 × the colour in linear RGB, ≈ 0.35^(1/2.4) on sRGB values.
const RIM_DARKENING: f32 = 0.646;

struct PointIn {
    @builtin(vertex_index) corner: u32,
    @location(0) center: vec3<f32>,
    @location(1) color: vec4<f32>,
    @location(2) size_px: f32,
}

struct PointOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
    @location(1) offset_px: vec2<f32>,
    @location(2) radius_px: f32,
}

//// vertex

@vertex
fn vs_point(in: PointIn) -> PointOut {
    let c = frame.clip_from_world * vec4<f32>(in.center, 1.0);
    var out: PointOut;
    out.color = in.color;
    out.radius_px = 0.5 * in.size_px;
    let corner = quad_corner(in.corner);
    let offset_px = corner * (out.radius_px + 1.0);
    out.offset_px = offset_px;
    if (c.w < 1e-4) {
        out.clip = vec4<f32>(2.0, 2.0, 2.0, 1.0);
        return out;
    }
    let half_size = 0.5 * frame.viewport.xy;
    out.clip = c + vec4<f32>(offset_px / half_size * c.w, 0.0, 0.0);
    return out;
}

//// fragment

@fragment
fn fs_point(in: PointOut) -> @location(0) vec4<f32> {
    let r = length(in.offset_px);
    if (r > in.radius_px) {
        discard;
    }
    var color = in.color.rgb;
    if (r > in.radius_px - 1.5) {
        color = color * RIM_DARKENING;
    }
    return vec4<f32>(color, in.color.a);
}
