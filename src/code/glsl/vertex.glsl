const VERTEX_SHADER = `#version 300 es
uniform mat4 uP;
uniform mat4 uV;
uniform mat4 uM;
// @code_mode_uniform
uniform int uMode;
{PHONG}
in vec3 aPosition;
in vec3 aNormal;
out vec3 vPosition;
out vec3 vNormal;
out vec3 vGouraud;
void main() {
    vec4 world = uM * vec4(aPosition, 1.0);
    gl_Position = uP * uV * uM * vec4(aPosition, 1.0);  // @code_gl_position
    gl_PointSize = 2.0;
    vPosition = world.xyz / (abs(world.w) < 1e-6 ? 1e-6 : world.w);
    vNormal = mat3(transpose(inverse(uM))) * aNormal;  // @code_normal_matrix
    vGouraud = uMode == 2 ? phong(vPosition, normalize(vNormal)) : vec3(0.0);  // @code_gouraud
}`;
