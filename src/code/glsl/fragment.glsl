const FRAGMENT_SHADER = `#version 300 es
precision highp float;
precision highp int;
uniform int uMode;
uniform float uOpacity;
{PHONG}
in vec3 vPosition;
in vec3 vNormal;
in vec3 vGouraud;
out vec4 fragColor;
void main() {
    vec3 color = uKd;
    if (uMode == 2) {
        color = vGouraud;
    } else if (uMode == 1 || uMode == 3) {
        vec3 n = normalize(gl_FrontFacing ? vNormal : -vNormal);
        if (uMode == 1) {
            // @code_flat
            n = normalize(cross(dFdx(vPosition), dFdy(vPosition)));
            vec3 toEye = uEye.w > 0.5 ? uEye.xyz - vPosition : uEye.xyz;
            if (dot(n, toEye) < 0.0) n = -n;
        }
        // @code_phong
        color = phong(vPosition, n);
    }
    fragColor = vec4(pow(max(color, 0.0), vec3(1.0 / 2.2)), uOpacity);  // @code_srgb
}`;
