// Thick lines and round points (markers with a dark rim): one instanced quad each, extruded
// in screen space. A point is a segment of length zero whose quad is its size plus a pixel on
// each side. Their colours, never lit, arrive sRGB-encoded from the CPU. One program for both:
// a browser without a GPU compiles each program at start.

// A point's dark rim: 0.35 × its colour in linear RGB, ≈ 0.35^(1/2.4) on sRGB values.
const RIM_DARKENING: f32 = 0.646;

struct LineIn {
    @builtin(vertex_index) corner: u32,
    @location(0) start: vec3<f32>,
    @location(1) end: vec3<f32>,
    @location(2) color: vec4<f32>,
    // width px, dash px, point radius px (0: a line)
    @location(3) style: vec3<f32>,
}

struct LineOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
    @location(1) along_px: f32,
    @location(2) @interpolate(flat) dash_px: f32,
    // A point's: the offset from its centre in pixels, and its radius (0 for a line).
    @location(3) offset_px: vec2<f32>,
    @location(4) @interpolate(flat) radius_px: f32,
}

//// vertex

@vertex
fn vs_line(in: LineIn) -> LineOut {
    var a = frame.clip_from_world * vec4<f32>(in.start, 1.0);
    var b = frame.clip_from_world * vec4<f32>(in.end, 1.0);
    var out: LineOut;
    out.color = in.color;
    out.dash_px = in.style.y;
    out.radius_px = in.style.z;
    let eps = 1e-4;
    if (a.w < eps && b.w < eps) {
        // Entirely behind the eye: a degenerate triangle outside the clip volume.
        out.clip = vec4<f32>(2.0, 2.0, 2.0, 1.0);
        out.along_px = 0.0;
        out.offset_px = vec2<f32>(0.0);
        return out;
    }
    // Clip against w = eps so that the screen-space direction is meaningful.
    if (a.w < eps) {
        a = mix(a, b, (eps - a.w) / (b.w - a.w));
    }
    if (b.w < eps) {
        b = mix(b, a, (eps - b.w) / (a.w - b.w));
    }
    let half_size = 0.5 * frame.viewport.xy;
    let sa = a.xy / a.w * half_size;
    let sb = b.xy / b.w * half_size;
    let delta = sb - sa;
    let length_px = length(delta);
    var dir = vec2<f32>(1.0, 0.0);
    if (length_px > 1e-4) {
        dir = delta / length_px;
    }
    let side = vec2<f32>(-dir.y, dir.x);
    // (t, s) in {0, 1} x {-1, 1}: which end, which side.
    let corner = quad_corner(in.corner);
    let t = 0.5 * (corner.x + 1.0);
    let s = corner.y;
    let half_width = 0.5 * max(in.style.x, 1.0);
    var base = a;
    if (t > 0.5) {
        base = b;
    }
    // Extend the ends by half a width so that joints look closed (and a point is a square).
    let offset_px = side * s * half_width + dir * (t * 2.0 - 1.0) * half_width;
    let offset_ndc = offset_px / half_size;
    out.clip = base + vec4<f32>(offset_ndc * base.w, 0.0, 0.0);
    out.along_px = t * length_px;
    out.offset_px = offset_px;
    return out;
}

//// fragment

@fragment
fn fs_line(in: LineOut) -> @location(0) vec4<f32> {
    var color = in.color.rgb;
    if (in.radius_px > 0.0) {
        // A point: a disc with a dark rim.
        let r = length(in.offset_px);
        if (r > in.radius_px) {
            discard;
        }
        if (r > in.radius_px - 1.5) {
            color = color * RIM_DARKENING;
        }
    } else if (in.dash_px > 0.5) {
        let phase = fract(in.along_px / (2.0 * in.dash_px));
        if (phase > 0.5) {
            discard;
        }
    }
    return vec4<f32>(color, in.color.a);
}
