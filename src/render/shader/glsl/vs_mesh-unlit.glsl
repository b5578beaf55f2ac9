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
struct MeshOut {
    vec4 clip;
    vec3 world_position;
    vec3 world_normal;
    vec3 gouraud;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 grid;
};
struct MeshIn {
    vec3 position;
    vec3 normal;
    vec4 model_0_;
    vec4 model_1_;
    vec4 model_2_;
    vec4 model_3_;
    vec3 normal_0_;
    vec3 normal_1_;
    vec3 normal_2_;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 grid;
};
const float MIN_DISTANCE = 1e-6;
const float MIN_ATTENUATION = 1e-6;
const float MIN_COSINE = 1e-6;
const float MIN_SHININESS = 0.001;
const int MAX_LIGHTS = 4;
const bool FLAT = false;
const bool GOURAUD = false;
const bool PHONG = false;
const int LIGHT_COUNT = 0;

layout(std140) uniform Frame_block_0Vertex { Frame _group_0_binding_0_vs; };

layout(location = 0) in vec3 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
layout(location = 2) in vec4 _p2vs_location2;
layout(location = 3) in vec4 _p2vs_location3;
layout(location = 4) in vec4 _p2vs_location4;
layout(location = 5) in vec4 _p2vs_location5;
layout(location = 6) in vec3 _p2vs_location6;
layout(location = 7) in vec3 _p2vs_location7;
layout(location = 8) in vec3 _p2vs_location8;
layout(location = 9) in vec4 _p2vs_location9;
layout(location = 10) in vec4 _p2vs_location10;
layout(location = 11) in vec4 _p2vs_location11;
layout(location = 12) in vec4 _p2vs_location12;
smooth out vec3 _vs2fs_location0;
smooth out vec3 _vs2fs_location1;
smooth out vec3 _vs2fs_location2;
flat out vec4 _vs2fs_location3;
flat out vec4 _vs2fs_location4;
flat out vec4 _vs2fs_location5;
flat out vec4 _vs2fs_location6;

vec3 phong(vec3 position, vec3 normal, vec3 ka, vec3 kd, vec3 ks, float shininess) {
    return kd;
}

void main() {
    MeshIn in_ = MeshIn(_p2vs_location0, _p2vs_location1, _p2vs_location2, _p2vs_location3, _p2vs_location4, _p2vs_location5, _p2vs_location6, _p2vs_location7, _p2vs_location8, _p2vs_location9, _p2vs_location10, _p2vs_location11, _p2vs_location12);
    MeshOut out_ = MeshOut(vec4(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0));
    bool local = false;
    bool local_1 = false;
    mat4x4 world_from_object = mat4x4(in_.model_0_, in_.model_1_, in_.model_2_, in_.model_3_);
    mat3x3 normal_matrix = mat3x3(in_.normal_0_, in_.normal_1_, in_.normal_2_);
    vec4 world = (world_from_object * vec4(in_.position, 1.0));
    mat4x4 _e18 = _group_0_binding_0_vs.clip_from_world;
    out_.clip = (_e18 * world);
    out_.world_position = (world.xyz / vec3(((abs(world.w) < 1e-6) ? 1e-6 : world.w)));
    out_.world_normal = (normal_matrix * in_.normal);
    out_.ambient = in_.ambient;
    out_.diffuse = in_.diffuse;
    out_.specular = in_.specular;
    out_.grid = in_.grid;
    out_.gouraud = vec3(0.0);
    if (GOURAUD) {
        local = (in_.diffuse.w > 1.5);
    } else {
        local = false;
    }
    bool _e53 = local;
    if (_e53) {
        local_1 = (in_.diffuse.w < 2.5);
    } else {
        local_1 = false;
    }
    bool _e61 = local_1;
    if (_e61) {
        vec3 _e63 = out_.world_normal;
        vec3 n = normalize(_e63);
        vec3 _e67 = out_.world_position;
        vec3 _e76 = phong(_e67, n, in_.ambient.xyz, in_.diffuse.xyz, in_.specular.xyz, in_.specular.w);
        out_.gouraud = _e76;
    }
    MeshOut _e77 = out_;
    gl_Position = _e77.clip;
    _vs2fs_location0 = _e77.world_position;
    _vs2fs_location1 = _e77.world_normal;
    _vs2fs_location2 = _e77.gouraud;
    _vs2fs_location3 = _e77.ambient;
    _vs2fs_location4 = _e77.diffuse;
    _vs2fs_location5 = _e77.specular;
    _vs2fs_location6 = _e77.grid;
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    gl_PointSize = 1.0;
    return;
}

