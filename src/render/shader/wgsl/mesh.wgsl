// Meshes: unlit, flat, Gouraud or Phong (in linear RGB), one instanced draw per mesh.
// FLAT, GOURAUD and PHONG, put in front from `render::pipelines::Shading`, choose the lighting
// code a pipeline carries: code behind a false one is compiled away, which matters on software
// rasterizers, where each shader's compile costs tens of milliseconds at start.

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

//// vertex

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

//// fragment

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
