const int MAX_LIGHTS = {MAX_LIGHTS};
uniform vec3 uAmbient;
// @code_eye_uniform
uniform vec4 uEye;
uniform int uLightCount;
// @code_light_uniforms
uniform vec4 uLightPosition[MAX_LIGHTS];
uniform vec3 uLightColor[MAX_LIGHTS];
uniform vec3 uLightAttenuation[MAX_LIGHTS];
uniform vec4 uSpot[MAX_LIGHTS];
uniform float uSpotExponent[MAX_LIGHTS];
uniform vec3 uKa;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;
vec3 phong(vec3 p, vec3 n) {
    vec3 color = uKa * uAmbient;
    vec3 v = uEye.w > 0.5 ? normalize(uEye.xyz - p) : normalize(uEye.xyz);
    for (int i = 0; i < MAX_LIGHTS; i++) {
        if (i >= uLightCount) break;
        vec3 l = normalize(uLightPosition[i].xyz);
        float factor = 1.0;
        if (uLightPosition[i].w > 0.5) {
            // @code_attenuation
            vec3 toLight = uLightPosition[i].xyz - p;
            float d = length(toLight);
            l = toLight / max(d, 1e-6);
            vec3 k = uLightAttenuation[i];
            factor = 1.0 / max(k.x + k.y * d + k.z * d * d, 1e-6);
        }
        if (uSpot[i].w > -1.5) {
            // @code_spot
            float cosAngle = dot(-l, normalize(uSpot[i].xyz));
            factor = cosAngle < uSpot[i].w ? 0.0 : factor * pow(max(cosAngle, 1e-6), uSpotExponent[i]);
        }
        float lDotN = max(dot(l, n), 0.0);
        float specular = 0.0;
        if (lDotN > 0.0) {
            vec3 r = reflect(-l, n);
            specular = pow(max(dot(r, v), 1e-6), max(uShininess, 1e-3));
        }
        color += factor * uLightColor[i] * (uKd * lDotN + uKs * specular);
    }
    return color;
}
