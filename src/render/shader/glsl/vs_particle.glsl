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

layout(std140) uniform Frame_block_0Vertex { Frame _group_0_binding_0_vs; };

layout(location = 0) in float _p2vs_location0;
layout(location = 1) in float _p2vs_location1;
layout(location = 2) in float _p2vs_location2;
layout(location = 3) in float _p2vs_location3;
layout(location = 4) in float _p2vs_location4;
layout(location = 5) in float _p2vs_location5;
smooth out vec3 _vs2fs_location0;
smooth out vec2 _vs2fs_location1;

vec2 quad_corner(uint vertex) {
    bool local = false;
    bool local_1 = false;
    bool local_2 = false;
    bool local_3 = false;
    if (!((vertex == 1u))) {
        local = (vertex == 4u);
    } else {
        local = true;
    }
    bool _e9 = local;
    if (!(_e9)) {
        local_1 = (vertex == 5u);
    } else {
        local_1 = true;
    }
    bool right = local_1;
    if (!((vertex == 2u))) {
        local_2 = (vertex == 3u);
    } else {
        local_2 = true;
    }
    bool _e25 = local_2;
    if (!(_e25)) {
        local_3 = (vertex == 5u);
    } else {
        local_3 = true;
    }
    bool top = local_3;
    return vec2((right ? 1.0 : -1.0), (top ? 1.0 : -1.0));
}

vec3 speed_ramp(float t) {
    float scaled = (clamp(t, 0.0, 1.0) * 3.0);
    uint i = min(uint(floor(scaled)), 2u);
    float f = (scaled - float(i));
    return mix(SPEED_RAMP[i], SPEED_RAMP[(i + 1u)], f);
}

void main() {
    ParticleIn in_ = ParticleIn(uint(gl_VertexID), _p2vs_location0, _p2vs_location1, _p2vs_location2, _p2vs_location3, _p2vs_location4, _p2vs_location5);
    ParticleOut out_ = ParticleOut(vec4(0.0), vec3(0.0), vec2(0.0));
    float speed = length(vec3(in_.vx, in_.vy, in_.vz));
    float _e11 = _group_0_binding_0_vs.particle_style.y;
    vec3 _e13 = speed_ramp((speed * _e11));
    out_.color = _e13;
    vec2 _e15 = quad_corner(in_.corner);
    out_.offset = _e15;
    mat4x4 _e19 = _group_0_binding_0_vs.clip_from_world;
    vec4 c = (_e19 * vec4(in_.x, in_.y, in_.z, 1.0));
    if ((c.w < 0.0001)) {
        out_.clip = vec4(2.0, 2.0, 2.0, 1.0);
        ParticleOut _e35 = out_;
        gl_Position = _e35.clip;
        _vs2fs_location0 = _e35.color;
        _vs2fs_location1 = _e35.offset;
        gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
        gl_PointSize = 1.0;
        return;
    }
    float _e39 = _group_0_binding_0_vs.particle_style.x;
    float radius_px = (0.5 * max(_e39, 1.0));
    vec4 _e48 = _group_0_binding_0_vs.viewport;
    out_.clip = (c + vec4((((_e15 * radius_px) / (0.5 * _e48.xy)) * c.w), 0.0, 0.0));
    ParticleOut _e59 = out_;
    gl_Position = _e59.clip;
    _vs2fs_location0 = _e59.color;
    _vs2fs_location1 = _e59.offset;
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    gl_PointSize = 1.0;
    return;
}

