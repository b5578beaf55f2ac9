// Darkening resolve: multiplies every pixel by the light its alpha has kept. Darkening
// shadows subtract their fraction from the alpha (which is 1 everywhere before them); one
// triangle over the whole view then scales the colour by that alpha (the blend does it:
// colour × destination alpha) and writes the alpha back to 1.

//// vertex

@vertex
fn vs_fullscreen(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    let x = select(-1.0, 3.0, index == 1u);
    let y = select(-1.0, 3.0, index == 2u);
    return vec4<f32>(x, y, 0.0, 1.0);
}

//// fragment

@fragment
fn fs_darkening_resolve() -> @location(0) vec4<f32> {
    return vec4<f32>(0.0, 0.0, 0.0, 1.0);
}
