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
struct LineIn {
    uint corner;
    vec3 start;
    vec3 end;
    vec4 color;
    vec3 style;
};
struct LineOut {
    vec4 clip;
    vec4 color;
    float along_px;
    float dash_px;
    vec2 offset_px;
    float radius_px;
};
const float MIN_DISTANCE = 1e-6;
const float MIN_ATTENUATION = 1e-6;
const float MIN_COSINE = 1e-6;
const float MIN_SHININESS = 0.001;
const int MAX_LIGHTS = 4;
const float RIM_DARKENING = 0.646;

layout(std140) uniform Frame_block_0Vertex { Frame _group_0_binding_0_vs; };

layout(location = 0) in vec3 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
layout(location = 2) in vec4 _p2vs_location2;
layout(location = 3) in vec3 _p2vs_location3;
smooth out vec4 _vs2fs_location0;
smooth out float _vs2fs_location1;
flat out float _vs2fs_location2;
smooth out vec2 _vs2fs_location3;
flat out float _vs2fs_location4;

vec2 quad_corner(uint vertex) {
    bool local_1 = false;
    bool local_2 = false;
    bool local_3 = false;
    bool local_4 = false;
    if (!((vertex == 1u))) {
        local_1 = (vertex == 4u);
    } else {
        local_1 = true;
    }
    bool _e9 = local_1;
    if (!(_e9)) {
        local_2 = (vertex == 5u);
    } else {
        local_2 = true;
    }
    bool right = local_2;
    if (!((vertex == 2u))) {
        local_3 = (vertex == 3u);
    } else {
        local_3 = true;
    }
    bool _e25 = local_3;
    if (!(_e25)) {
        local_4 = (vertex == 5u);
    } else {
        local_4 = true;
    }
    bool top = local_4;
    return vec2((right ? 1.0 : -1.0), (top ? 1.0 : -1.0));
}

void main() {
    LineIn in_ = LineIn(uint(gl_VertexID), _p2vs_location0, _p2vs_location1, _p2vs_location2, _p2vs_location3);
    vec4 a = vec4(0.0);
    vec4 b = vec4(0.0);
    LineOut out_ = LineOut(vec4(0.0), vec4(0.0), 0.0, 0.0, vec2(0.0), 0.0);
    bool local = false;
    vec2 dir = vec2(1.0, 0.0);
    vec4 base = vec4(0.0);
    mat4x4 _e3 = _group_0_binding_0_vs.clip_from_world;
    a = (_e3 * vec4(in_.start, 1.0));
    mat4x4 _e11 = _group_0_binding_0_vs.clip_from_world;
    b = (_e11 * vec4(in_.end, 1.0));
    out_.color = in_.color;
    out_.dash_px = in_.style.y;
    out_.radius_px = in_.style.z;
    float _e28 = a.w;
    if ((_e28 < 0.0001)) {
        float _e33 = b.w;
        local = (_e33 < 0.0001);
    } else {
        local = false;
    }
    bool _e36 = local;
    if (_e36) {
        out_.clip = vec4(2.0, 2.0, 2.0, 1.0);
        out_.along_px = 0.0;
        out_.offset_px = vec2(0.0);
        LineOut _e48 = out_;
        gl_Position = _e48.clip;
        _vs2fs_location0 = _e48.color;
        _vs2fs_location1 = _e48.along_px;
        _vs2fs_location2 = _e48.dash_px;
        _vs2fs_location3 = _e48.offset_px;
        _vs2fs_location4 = _e48.radius_px;
        gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
        gl_PointSize = 1.0;
        return;
    }
    float _e50 = a.w;
    if ((_e50 < 0.0001)) {
        vec4 _e52 = a;
        vec4 _e53 = b;
        float _e55 = a.w;
        float _e58 = b.w;
        float _e60 = a.w;
        a = mix(_e52, _e53, ((0.0001 - _e55) / (_e58 - _e60)));
    }
    float _e65 = b.w;
    if ((_e65 < 0.0001)) {
        vec4 _e67 = b;
        vec4 _e68 = a;
        float _e70 = b.w;
        float _e73 = a.w;
        float _e75 = b.w;
        b = mix(_e67, _e68, ((0.0001 - _e70) / (_e73 - _e75)));
    }
    vec4 _e81 = _group_0_binding_0_vs.viewport;
    vec2 half_size = (0.5 * _e81.xy);
    vec4 _e85 = a;
    float _e88 = a.w;
    vec2 sa = ((_e85.xy / vec2(_e88)) * half_size);
    vec4 _e92 = b;
    float _e95 = b.w;
    vec2 sb = ((_e92.xy / vec2(_e95)) * half_size);
    vec2 delta = (sb - sa);
    float length_px = length(delta);
    if ((length_px > 0.0001)) {
        dir = (delta / vec2(length_px));
    }
    float _e110 = dir.y;
    float _e113 = dir.x;
    vec2 side = vec2(-(_e110), _e113);
    vec2 _e116 = quad_corner(in_.corner);
    float t = (0.5 * (_e116.x + 1.0));
    float s = _e116.y;
    float half_width = (0.5 * max(in_.style.x, 1.0));
    vec4 _e129 = a;
    base = _e129;
    if ((t > 0.5)) {
        vec4 _e133 = b;
        base = _e133;
    }
    vec2 _e136 = dir;
    vec2 offset_px = (((side * s) * half_width) + ((_e136 * ((t * 2.0) - 1.0)) * half_width));
    vec2 offset_ndc = (offset_px / half_size);
    vec4 _e146 = base;
    float _e148 = base.w;
    out_.clip = (_e146 + vec4((offset_ndc * _e148), 0.0, 0.0));
    out_.along_px = (t * length_px);
    out_.offset_px = offset_px;
    LineOut _e157 = out_;
    gl_Position = _e157.clip;
    _vs2fs_location0 = _e157.color;
    _vs2fs_location1 = _e157.along_px;
    _vs2fs_location2 = _e157.dash_px;
    _vs2fs_location3 = _e157.offset_px;
    _vs2fs_location4 = _e157.radius_px;
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    gl_PointSize = 1.0;
    return;
}

