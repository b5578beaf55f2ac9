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
const float MIN_DISTANCE = 1e-6;
const float MIN_ATTENUATION = 1e-6;
const float MIN_COSINE = 1e-6;
const float MIN_SHININESS = 0.001;
const int MAX_LIGHTS = 4;


void main() {
    uint index = uint(gl_VertexID);
    float x = ((index == 1u) ? 3.0 : -1.0);
    float y = ((index == 2u) ? 3.0 : -1.0);
    gl_Position = vec4(x, y, 0.0, 1.0);
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    gl_PointSize = 1.0;
    return;
}

