// Lousa scene shaders: meshes (unlit / flat / Gouraud / Phong), thick lines and round points.
// Mesh colours arrive in linear RGB and are lit in linear RGB; every fragment is written
// sRGB-encoded, because the targets are non-sRGB (`Rgba8Unorm`), like egui's own. Line and
// point colours, never lit, arrive sRGB-encoded from the CPU.
// Stays inside WebGL2: uniforms and vertex buffers only.

// The lighting code a mesh pipeline carries, set per pipeline from the shading modes its scene
// uses (`render::pipelines::Shading`). Code behind a false one is compiled away, which matters
// on software rasterizers, where each shader's compile costs tens of milliseconds at start.
override FLAT: bool = true;
override GOURAUD: bool = true;
override PHONG: bool = true;

// A point's dark rim: 0.35 × its colour in linear RGB, ≈ 0.35^(1/2.4) on sRGB values.
const RIM_DARKENING: f32 = 0.646;

struct Light {
    // w = 1: point light at xyz; w = 0: directional light towards xyz.
    position: vec4<f32>,
    // rgb intensity, w unused.
    color: vec4<f32>,
    // 1 / (a + b d + c d²) in xyz; spot exponent in w.
    attenuation: vec4<f32>,
    // Spot direction in xyz, cos(cutoff) in w; w < -1.5 means "not a spot".
    spot: vec4<f32>,
}

struct Frame {
    // Z · clip_from_eye · eye_from_world: exactly what the lesson shows, with the depth remap.
    clip_from_world: mat4x4<f32>,
    // Eye position (w = 1) or direction towards the viewer (w = 0).
    eye: vec4<f32>,
    // Target size in pixels: width, height, 1/width, 1/height.
    viewport: vec4<f32>,
    // Ambient light rgb; number of lights in w.
    ambient: vec4<f32>,
    // Particles: diameter in pixels, 1 / full speed (x, y).
    particle_style: vec4<f32>,
    lights: array<Light, MAX_LIGHTS>,
}

@group(0) @binding(0) var<uniform> frame: Frame;

fn srgb_from_linear(c: vec3<f32>) -> vec3<f32> {
    let x = clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
    let low = x * 12.92;
    let high = 1.055 * pow(x, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(high, low, x <= vec3<f32>(0.0031308));
}

// The Phong model: ambient + Σ attenuation · spot · I · (kd (l·n) + ks (r·v)^α).
// The CPU reference in the shading lesson implements the same formula; the MIN_* guards
// and MAX_LIGHTS are put in front of this file from `scene::lighting`.
fn phong(position: vec3<f32>, normal: vec3<f32>, ka: vec3<f32>, kd: vec3<f32>, ks: vec3<f32>, shininess: f32) -> vec3<f32> {
    var color = ka * frame.ambient.rgb;
    var v = normalize(frame.eye.xyz);
    if (frame.eye.w > 0.5) {
        v = normalize(frame.eye.xyz - position);
    }
    let count = i32(frame.ambient.w);
    for (var i = 0; i < MAX_LIGHTS; i = i + 1) {
        if (i >= count) {
            break;
        }
        let light = frame.lights[i];
        var l = normalize(light.position.xyz);
        var factor = 1.0;
        if (light.position.w > 0.5) {
            let to_light = light.position.xyz - position;
            let dist = length(to_light);
            l = to_light / max(dist, MIN_DISTANCE);
            let a = light.attenuation;
            factor = 1.0 / max(a.x + a.y * dist + a.z * dist * dist, MIN_ATTENUATION);
        }
        if (light.spot.w > -1.5) {
            let cos_angle = dot(-l, normalize(light.spot.xyz));
            if (cos_angle < light.spot.w) {
                factor = 0.0;
            } else {
                factor = factor * pow(max(cos_angle, MIN_COSINE), light.attenuation.w);
            }
        }
        let l_dot_n = max(dot(l, normal), 0.0);
        var specular = 0.0;
        if (l_dot_n > 0.0) {
            let r = reflect(-l, normal);
            specular = pow(max(dot(r, v), MIN_COSINE), max(shininess, MIN_SHININESS));
        }
        color = color + factor * light.color.rgb * (kd * l_dot_n + ks * specular);
    }
    return color;
}

// The corner of a quad drawn as two triangles (0 1 2 / 2 1 3): vertex 0..6 -> (-1|1, -1|1).
// Arithmetic rather than a switch: less code for a software rasterizer's shader compiler.
fn quad_corner(vertex: u32) -> vec2<f32> {
    let right = vertex == 1u || vertex == 4u || vertex == 5u;
    let top = vertex == 2u || vertex == 3u || vertex == 5u;
    return vec2<f32>(select(-1.0, 1.0, right), select(-1.0, 1.0, top));
}

// ---------------------------------------------------------------------------------------
// Meshes

struct MeshIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) model_0: vec4<f32>,
    @location(3) model_1: vec4<f32>,
    @location(4) model_2: vec4<f32>,
    @location(5) model_3: vec4<f32>,
    @location(6) normal_0: vec3<f32>,
    @location(7) normal_1: vec3<f32>,
    @location(8) normal_2: vec3<f32>,
    // rgb + opacity
    @location(9) ambient: vec4<f32>,
    // rgb + shading mode (0 unlit, 1 flat, 2 Gouraud, 3 Phong)
    @location(10) diffuse: vec4<f32>,
    // rgb + shininess
    @location(11) specular: vec4<f32>,
    // grid spacing (0 = none), darkening of the grid lines
    @location(12) grid: vec4<f32>,
}

struct MeshOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world_position: vec3<f32>,
    @location(1) world_normal: vec3<f32>,
    @location(2) gouraud: vec3<f32>,
    @location(3) @interpolate(flat) ambient: vec4<f32>,
    @location(4) @interpolate(flat) diffuse: vec4<f32>,
    @location(5) @interpolate(flat) specular: vec4<f32>,
    @location(6) @interpolate(flat) grid: vec4<f32>,
}

@vertex
fn vs_mesh(in: MeshIn) -> MeshOut {
    let world_from_object = mat4x4<f32>(in.model_0, in.model_1, in.model_2, in.model_3);
    let normal_matrix = mat3x3<f32>(in.normal_0, in.normal_1, in.normal_2);
    // Keep the homogeneous result: a projective model matrix (shadow, projection) is
    // divided by the GPU, after clip_from_world, exactly as the chain says.
    let world = world_from_object * vec4<f32>(in.position, 1.0);
    var out: MeshOut;
    out.clip = frame.clip_from_world * world;
    out.world_position = world.xyz / select(world.w, 1e-6, abs(world.w) < 1e-6);
    out.world_normal = normal_matrix * in.normal;
    out.ambient = in.ambient;
    out.diffuse = in.diffuse;
    out.specular = in.specular;
    out.grid = in.grid;
    out.gouraud = vec3<f32>(0.0);
    if (GOURAUD && in.diffuse.w > 1.5 && in.diffuse.w < 2.5) {
        let n = normalize(out.world_normal);
        out.gouraud = phong(out.world_position, n, in.ambient.rgb, in.diffuse.rgb, in.specular.rgb, in.specular.w);
    }
    return out;
}

@fragment
fn fs_mesh(in: MeshOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    let mode = in.diffuse.w;
    var color = in.diffuse.rgb;
    let flat_mode = FLAT && mode > 0.5 && mode < 1.5;
    let phong_mode = PHONG && mode > 2.5;
    if (GOURAUD && mode > 1.5 && mode < 2.5) {
        color = in.gouraud;
    } else if (flat_mode || phong_mode) {
        var n = normalize(in.world_normal);
        if (!front) {
            n = -n;
        }
        if (flat_mode) {
            // Flat: the triangle's own normal, from screen-space derivatives, facing the eye.
            n = normalize(cross(dpdx(in.world_position), dpdy(in.world_position)));
            var to_eye = frame.eye.xyz;
            if (frame.eye.w > 0.5) {
                to_eye = frame.eye.xyz - in.world_position;
            }
            if (dot(n, to_eye) < 0.0) {
                n = -n;
            }
        }
        // One call site: the shader compiler inlines it once, not once per mode.
        color = phong(in.world_position, n, in.ambient.rgb, in.diffuse.rgb, in.specular.rgb, in.specular.w);
    }
    if (in.grid.x > 0.0) {
        // Anti-aliased lines every `grid.x` units along world x and z.
        let cell = in.world_position.xz / in.grid.x;
        let distance = abs(fract(cell - 0.5) - 0.5) / max(fwidth(cell), vec2<f32>(1e-6));
        let on_line = 1.0 - min(min(distance.x, distance.y), 1.0);
        color = color * (1.0 - in.grid.y * on_line);
    }
    return vec4<f32>(srgb_from_linear(color), in.ambient.a);
}

// ---------------------------------------------------------------------------------------
// Thick lines: one instanced quad per segment, extruded in screen space.

struct LineIn {
    @builtin(vertex_index) corner: u32,
    @location(0) start: vec3<f32>,
    @location(1) end: vec3<f32>,
    @location(2) color: vec4<f32>,
    // width px, dash px
    @location(3) style: vec2<f32>,
}

struct LineOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
    @location(1) along_px: f32,
    @location(2) dash_px: f32,
}

@vertex
fn vs_line(in: LineIn) -> LineOut {
    var a = frame.clip_from_world * vec4<f32>(in.start, 1.0);
    var b = frame.clip_from_world * vec4<f32>(in.end, 1.0);
    var out: LineOut;
    out.color = in.color;
    out.dash_px = in.style.y;
    let eps = 1e-4;
    if (a.w < eps && b.w < eps) {
        // Entirely behind the eye: a degenerate triangle outside the clip volume.
        out.clip = vec4<f32>(2.0, 2.0, 2.0, 1.0);
        out.along_px = 0.0;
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
    // Extend the ends by half a width so that joints look closed.
    let offset_px = side * s * half_width + dir * (t * 2.0 - 1.0) * half_width;
    let offset_ndc = offset_px / half_size;
    out.clip = base + vec4<f32>(offset_ndc * base.w, 0.0, 0.0);
    out.along_px = t * length_px;
    return out;
}

@fragment
fn fs_line(in: LineOut) -> @location(0) vec4<f32> {
    if (in.dash_px > 0.5) {
        let phase = fract(in.along_px / (2.0 * in.dash_px));
        if (phase > 0.5) {
            discard;
        }
    }
    // Line and point colours arrive sRGB-encoded already (flat colours, no lighting).
    return in.color;
}

// ---------------------------------------------------------------------------------------
// Round points (markers) with a dark rim, one instanced quad each.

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

// ---------------------------------------------------------------------------------------
// Particles: one quad per particle from six f32 columns (x, y, z, vx, vy, vz), coloured by
// speed through SPEED_RAMP (put in front of this file from `scene::particles`).

struct ParticleIn {
    @builtin(vertex_index) corner: u32,
    @location(0) x: f32,
    @location(1) y: f32,
    @location(2) z: f32,
    @location(3) vx: f32,
    @location(4) vy: f32,
    @location(5) vz: f32,
}

struct ParticleOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec3<f32>,
    @location(1) offset: vec2<f32>,
}

fn speed_ramp(t: f32) -> vec3<f32> {
    let scaled = clamp(t, 0.0, 1.0) * 3.0;
    let i = min(u32(floor(scaled)), 2u);
    let f = scaled - f32(i);
    return mix(SPEED_RAMP[i], SPEED_RAMP[i + 1u], f);
}

@vertex
fn vs_particle(in: ParticleIn) -> ParticleOut {
    var out: ParticleOut;
    let speed = length(vec3<f32>(in.vx, in.vy, in.vz));
    out.color = speed_ramp(speed * frame.particle_style.y);
    let corner = quad_corner(in.corner);
    out.offset = corner;
    let c = frame.clip_from_world * vec4<f32>(in.x, in.y, in.z, 1.0);
    if (c.w < 1e-4) {
        out.clip = vec4<f32>(2.0, 2.0, 2.0, 1.0);
        return out;
    }
    let radius_px = 0.5 * max(frame.particle_style.x, 1.0);
    out.clip = c + vec4<f32>(corner * radius_px / (0.5 * frame.viewport.xy) * c.w, 0.0, 0.0);
    return out;
}

@fragment
fn fs_particle(in: ParticleOut) -> @location(0) vec4<f32> {
    if (dot(in.offset, in.offset) > 1.0) {
        discard;
    }
    return vec4<f32>(srgb_from_linear(in.color), 1.0);
}

// ---- Darkening resolve: multiplies every pixel by the light its alpha has kept ----
// Darkening shadows subtract their fraction from the alpha (which is 1 everywhere before
// them); one triangle over the whole view then scales the colour by that alpha (the blend
// does it: colour × destination alpha) and writes the alpha back to 1.

@vertex
fn vs_fullscreen(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    let x = select(-1.0, 3.0, index == 1u);
    let y = select(-1.0, 3.0, index == 2u);
    return vec4<f32>(x, y, 0.0, 1.0);
}

@fragment
fn fs_darkening_resolve() -> @location(0) vec4<f32> {
    return vec4<f32>(0.0, 0.0, 0.0, 1.0);
}
