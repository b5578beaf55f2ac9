// In place of `lighting.wgsl` where a stage's shading lights nothing (no Gouraud in a vertex
// stage, neither flat nor Phong in a fragment stage): the calls to it sit behind a false
// constant, and the shader compilers need not see the model at all.
fn phong(position: vec3<f32>, normal: vec3<f32>, ka: vec3<f32>, kd: vec3<f32>, ks: vec3<f32>, shininess: f32) -> vec3<f32> {
    return kd;
}
