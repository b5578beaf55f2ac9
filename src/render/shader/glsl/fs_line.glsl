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

smooth in vec4 _vs2fs_location0;
smooth in float _vs2fs_location1;
flat in float _vs2fs_location2;
smooth in vec2 _vs2fs_location3;
flat in float _vs2fs_location4;
layout(location = 0) out vec4 _fs2p_location0;

void main() {
    LineOut in_ = LineOut(gl_FragCoord, _vs2fs_location0, _vs2fs_location1, _vs2fs_location2, _vs2fs_location3, _vs2fs_location4);
    vec3 color = vec3(0.0);
    color = in_.color.xyz;
    if ((in_.radius_px > 0.0)) {
        float r = length(in_.offset_px);
        if ((r > in_.radius_px)) {
            discard;
        }
        if ((r > (in_.radius_px - 1.5))) {
            vec3 _e15 = color;
            color = (_e15 * RIM_DARKENING);
        }
    } else {
        if ((in_.dash_px > 0.5)) {
            float phase = fract((in_.along_px / (2.0 * in_.dash_px)));
            if ((phase > 0.5)) {
                discard;
            }
        }
    }
    vec3 _e29 = color;
    _fs2p_location0 = vec4(_e29, in_.color.w);
    return;
}

