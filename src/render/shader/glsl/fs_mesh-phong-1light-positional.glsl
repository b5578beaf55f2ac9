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
const float MIN_DISTANCE = 1e-6;
const float MIN_ATTENUATION = 1e-6;
const float MIN_COSINE = 1e-6;
const float MIN_SHININESS = 0.001;
const int MAX_LIGHTS = 4;
const bool FLAT = false;
const bool GOURAUD = false;
const bool PHONG = true;
const int LIGHT_COUNT = 1;

layout(std140) uniform Frame_block_0Fragment { Frame _group_0_binding_0_fs; };

smooth in vec3 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
smooth in vec3 _vs2fs_location2;
flat in vec4 _vs2fs_location3;
flat in vec4 _vs2fs_location4;
flat in vec4 _vs2fs_location5;
flat in vec4 _vs2fs_location6;
layout(location = 0) out vec4 _fs2p_location0;

vec3 srgb_from_linear(vec3 c) {
    vec3 x = clamp(c, vec3(0.0), vec3(1.0));
    vec3 low = (x * 12.92);
    vec3 high = ((1.055 * pow(x, vec3(0.41666666))) - vec3(0.055));
    return mix(high, low, lessThanEqual(x, vec3(0.0031308)));
}

vec3 light_term(Light light, vec3 position, vec3 normal, vec3 v, vec3 kd, vec3 ks, float shininess) {
    vec3 l = vec3(0.0);
    float factor = 1.0;
    float specular = 0.0;
    l = normalize(light.position.xyz);
    if ((light.position.w > 0.5)) {
        vec3 to_light = (light.position.xyz - position);
        float dist = length(to_light);
        l = (to_light / vec3(max(dist, MIN_DISTANCE)));
        vec4 a = light.attenuation;
        factor = (1.0 / max(((a.x + (a.y * dist)) + ((a.z * dist) * dist)), MIN_ATTENUATION));
    }
    vec3 _e38 = l;
    float l_dot_n = max(dot(_e38, normal), 0.0);
    if ((l_dot_n > 0.0)) {
        vec3 _e46 = l;
        vec3 r = reflect(-(_e46), normal);
        specular = pow(max(dot(r, v), MIN_COSINE), max(shininess, MIN_SHININESS));
    }
    float _e55 = factor;
    float _e60 = specular;
    return ((_e55 * light.color.xyz) * ((kd * l_dot_n) + (ks * _e60)));
}

vec3 phong(vec3 position_1, vec3 normal_1, vec3 ka, vec3 kd_1, vec3 ks_1, float shininess_1) {
    vec3 color_1 = vec3(0.0);
    vec3 v_1 = vec3(0.0);
    vec4 _e8 = _group_0_binding_0_fs.ambient;
    color_1 = (ka * _e8.xyz);
    vec4 _e14 = _group_0_binding_0_fs.eye;
    v_1 = normalize(_e14.xyz);
    float _e21 = _group_0_binding_0_fs.eye.w;
    if ((_e21 > 0.5)) {
        vec4 _e26 = _group_0_binding_0_fs.eye;
        v_1 = normalize((_e26.xyz - position_1));
    }
    vec3 _e30 = color_1;
    Light _e34 = _group_0_binding_0_fs.lights[0];
    vec3 _e35 = v_1;
    vec3 _e36 = light_term(_e34, position_1, normal_1, _e35, kd_1, ks_1, shininess_1);
    color_1 = (_e30 + _e36);
    vec3 _e38 = color_1;
    return _e38;
}

void main() {
    MeshOut in_ = MeshOut(gl_FragCoord, _vs2fs_location0, _vs2fs_location1, _vs2fs_location2, _vs2fs_location3, _vs2fs_location4, _vs2fs_location5, _vs2fs_location6);
    bool front = gl_FrontFacing;
    vec3 color = vec3(0.0);
    bool local = false;
    bool local_1 = false;
    bool local_2 = false;
    bool local_3 = false;
    bool local_4 = false;
    bool local_5 = false;
    vec3 n = vec3(0.0);
    vec3 to_eye = vec3(0.0);
    float mode = in_.diffuse.w;
    color = in_.diffuse.xyz;
    if (FLAT) {
        local = (mode > 0.5);
    } else {
        local = false;
    }
    bool _e13 = local;
    if (_e13) {
        local_1 = (mode < 1.5);
    } else {
        local_1 = false;
    }
    bool flat_mode = local_1;
    if (PHONG) {
        local_2 = (mode > 2.5);
    } else {
        local_2 = false;
    }
    bool phong_mode = local_2;
    if (GOURAUD) {
        local_3 = (mode > 1.5);
    } else {
        local_3 = false;
    }
    bool _e33 = local_3;
    if (_e33) {
        local_4 = (mode < 2.5);
    } else {
        local_4 = false;
    }
    bool _e39 = local_4;
    if (_e39) {
        color = in_.gouraud;
    } else {
        if (!(flat_mode)) {
            local_5 = phong_mode;
        } else {
            local_5 = true;
        }
        bool _e45 = local_5;
        if (_e45) {
            n = normalize(in_.world_normal);
            if (!(front)) {
                vec3 _e50 = n;
                n = -(_e50);
            }
            if (flat_mode) {
                vec3 _e53 = dFdx(in_.world_position);
                vec3 _e55 = dFdy(in_.world_position);
                n = normalize(cross(_e53, _e55));
                vec4 _e60 = _group_0_binding_0_fs.eye;
                to_eye = _e60.xyz;
                float _e66 = _group_0_binding_0_fs.eye.w;
                if ((_e66 > 0.5)) {
                    vec4 _e71 = _group_0_binding_0_fs.eye;
                    to_eye = (_e71.xyz - in_.world_position);
                }
                vec3 _e75 = n;
                vec3 _e76 = to_eye;
                if ((dot(_e75, _e76) < 0.0)) {
                    vec3 _e80 = n;
                    n = -(_e80);
                }
            }
            vec3 _e83 = n;
            vec3 _e92 = phong(in_.world_position, _e83, in_.ambient.xyz, in_.diffuse.xyz, in_.specular.xyz, in_.specular.w);
            color = _e92;
        }
    }
    if ((in_.grid.x > 0.0)) {
        vec2 cell = (in_.world_position.xz / vec2(in_.grid.x));
        vec2 _e111 = fwidth(cell);
        vec2 distance_ = (abs((fract((cell - vec2(0.5))) - vec2(0.5))) / max(_e111, vec2(1e-6)));
        float on_line = (1.0 - min(min(distance_.x, distance_.y), 1.0));
        vec3 _e123 = color;
        color = (_e123 * (1.0 - (in_.grid.y * on_line)));
    }
    vec3 _e130 = color;
    vec3 _e131 = srgb_from_linear(_e130);
    _fs2p_location0 = vec4(_e131, in_.ambient.w);
    return;
}

