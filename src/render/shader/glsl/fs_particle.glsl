#version 300 es

precision highp float;
precision highp int;

struct Light {
    vec4 position;
    vec4 color;
    vec4 attenuation;
    vec4 spot;
};
struct Frame {
    mat4x4 clip_from_world;
    vec4 eye;
    vec4 viewport;
    vec4 ambient;
    vec4 particle_style;
    Light lights[4];
};
struct ParticleIn {
    uint corner;
    float x;
    float y;
    float z;
    float vx;
    float vy;
    float vz;
};
struct ParticleOut {
    vec4 clip;
    vec3 color;
    vec2 offset;
};
const float MIN_DISTANCE = 1e-6;
const float MIN_ATTENUATION = 1e-6;
const float MIN_COSINE = 1e-6;
const float MIN_SHININESS = 0.001;
const int MAX_LIGHTS = 4;
const vec3 SPEED_RAMP[4] = vec3[4](vec3(0.05, 0.2, 0.9), vec3(0.05, 0.75, 0.8), vec3(0.95, 0.85, 0.1), vec3(0.9, 0.1, 0.05));

smooth in vec3 _vs2fs_location0;
smooth in vec2 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

vec3 srgb_from_linear(vec3 c) {
    vec3 x = clamp(c, vec3(0.0), vec3(1.0));
    vec3 low = (x * 12.92);
    vec3 high = ((1.055 * pow(x, vec3(0.41666666))) - vec3(0.055));
    return mix(high, low, lessThanEqual(x, vec3(0.0031308)));
}

void main() {
    ParticleOut in_ = ParticleOut(gl_FragCoord, _vs2fs_location0, _vs2fs_location1);
    if ((dot(in_.offset, in_.offset) > 1.0)) {
        discard;
    }
    vec3 _e7 = srgb_from_linear(in_.color);
    _fs2p_location0 = vec4(_e7, 1.0);
    return;
}

