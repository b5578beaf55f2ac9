// Copies a view's offscreen picture into egui's pass. The rectangle on screen may be
// clipped (scrolled panels), so the uniform says which part of the texture to show.

struct Composite {
    // uv of the visible part: min.xy, max.xy
    uv_rect: vec4<f32>,
}

@group(0) @binding(0) var<uniform> composite: Composite;
@group(0) @binding(1) var picture: texture_2d<f32>;
@group(0) @binding(2) var picture_sampler: sampler;

struct Out {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

//// vertex

@vertex
fn vs_composite(@builtin(vertex_index) index: u32) -> Out {
    // One triangle covering the viewport.
    let x = f32((index << 1u) & 2u);
    let y = f32(index & 2u);
    var out: Out;
    out.clip = vec4<f32>(x * 2.0 - 1.0, 1.0 - y * 2.0, 0.0, 1.0);
    let t = vec2<f32>(x, y);
    out.uv = mix(composite.uv_rect.xy, composite.uv_rect.zw, t);
    return out;
}

//// fragment

@fragment
fn fs_composite(in: Out) -> @location(0) vec4<f32> {
    let c = textureSample(picture, picture_sampler, in.uv);
    return vec4<f32>(c.rgb, 1.0);
}
