// The frame uniform every scene shader reads: the camera, the eye, the viewport, the lights.
// Put in front of each scene shader module (see `render::shaders`), after the constants
// shared with the CPU (`MAX_LIGHTS`, the `MIN_*` guards).
// Stays inside WebGL2: uniforms and vertex buffers only.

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
    // Ambient light rgb (w unused: each shader is written for its number of lights).
    ambient: vec4<f32>,
    // Particles: diameter in pixels, 1 / full speed (x, y).
    particle_style: vec4<f32>,
    lights: array<Light, MAX_LIGHTS>,
}

@group(0) @binding(0) var<uniform> frame: Frame;
