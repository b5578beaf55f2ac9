// Particles: one quad per particle from six f32 columns (x, y, z, vx, vy, vz), coloured by
// speed through SPEED_RAMP (put in front from `scene::particles`).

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

//// vertex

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

//// fragment

@fragment
fn fs_particle(in: ParticleOut) -> @location(0) vec4<f32> {
    if (dot(in.offset, in.offset) > 1.0) {
        discard;
    }
    return vec4<f32>(srgb_from_linear(in.color), 1.0);
}
