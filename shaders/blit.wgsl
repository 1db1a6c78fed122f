// The view's finished picture into egui's pass, where the painter cannot copy it: one triangle
// over the viewport. The picture is as large as the viewport and in the target's format, so
// each pixel loads its own texel, unconverted: no sampling.
@group(0) @binding(0) var picture: texture_2d<f32>;

struct BlitOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_blit(@builtin(vertex_index) i: u32) -> BlitOut {
    let uv = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    var out: BlitOut;
    out.position = vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0);
    out.uv = uv;
    return out;
}

@fragment
fn fs_blit(in: BlitOut) -> @location(0) vec4<f32> {
    let size = vec2<f32>(textureDimensions(picture));
    let texel = min(vec2<i32>(in.uv * size), vec2<i32>(size) - 1);
    return vec4<f32>(textureLoad(picture, texel, 0).rgb, 1.0);
}
