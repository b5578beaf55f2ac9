// The Phong model: ambient + Σ attenuation · spot · I · (kd (l·n) + ks (r·v)^α).
// The CPU reference in the shading lesson implements the same formula; the MIN_* guards
// and MAX_LIGHTS are put in front of this file from `scene::lighting`.
//
// A shader is written for the lights of its scene (`render::pipelines::LightSet`): the
// constant LIGHT_COUNT, and the parts between `//// if NAME` and `//// end NAME` kept only
// where NAME holds (ONE_LIGHT, SEVERAL_LIGHTS, POSITIONAL_LIGHTS, SPOT_LIGHTS). A scene lit
// by one directional light then compiles no loop, attenuation or cone, which a software
// rasterizer pays for at start. Every kept test still runs: the result is the same.
fn phong(position: vec3<f32>, normal: vec3<f32>, ka: vec3<f32>, kd: vec3<f32>, ks: vec3<f32>, shininess: f32) -> vec3<f32> {
    var color = ka * frame.ambient.rgb;
    var v = normalize(frame.eye.xyz);
    if (frame.eye.w > 0.5) {
        v = normalize(frame.eye.xyz - position);
    }
    //// if ONE_LIGHT
    color = color + light_term(frame.lights[0], position, normal, v, kd, ks, shininess);
    //// end ONE_LIGHT
    //// if SEVERAL_LIGHTS
    for (var i = 0; i < LIGHT_COUNT; i = i + 1) {
        color = color + light_term(frame.lights[i], position, normal, v, kd, ks, shininess);
    }
    //// end SEVERAL_LIGHTS
    return color;
}

// One light's share: attenuation · spot · I · (kd (l·n) + ks (r·v)^α).
fn light_term(light: Light, position: vec3<f32>, normal: vec3<f32>, v: vec3<f32>, kd: vec3<f32>, ks: vec3<f32>, shininess: f32) -> vec3<f32> {
    var l = normalize(light.position.xyz);
    var factor = 1.0;
    //// if POSITIONAL_LIGHTS
    if (light.position.w > 0.5) {
        let to_light = light.position.xyz - position;
        let dist = length(to_light);
        l = to_light / max(dist, MIN_DISTANCE);
        let a = light.attenuation;
        factor = 1.0 / max(a.x + a.y * dist + a.z * dist * dist, MIN_ATTENUATION);
    }
    //// end POSITIONAL_LIGHTS
    //// if SPOT_LIGHTS
    if (light.spot.w > -1.5) {
        let cos_angle = dot(-l, normalize(light.spot.xyz));
        if (cos_angle < light.spot.w) {
            factor = 0.0;
        } else {
            factor = factor * pow(max(cos_angle, MIN_COSINE), light.attenuation.w);
        }
    }
    //// end SPOT_LIGHTS
    let l_dot_n = max(dot(l, normal), 0.0);
    var specular = 0.0;
    if (l_dot_n > 0.0) {
        let r = reflect(-l, normal);
        specular = pow(max(dot(r, v), MIN_COSINE), max(shininess, MIN_SHININESS));
    }
    return factor * light.color.rgb * (kd * l_dot_n + ks * specular);
}
