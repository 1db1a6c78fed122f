// Shared by our shaders: prepended at load time (WGSL has no includes).

// 1 when the target stores linear values that the hardware encodes to sRGB (an *Srgb
// surface); our colours are sRGB, so they are decoded first. 0 for a plain Unorm target.
override SRGB_TARGET: f32 = 0.0;

fn to_target(c: vec3<f32>) -> vec3<f32> {
    if SRGB_TARGET == 0.0 {
        return c;
    }
    let low = c / 12.92;
    let high = pow((c + 0.055) / 1.055, vec3<f32>(2.4));
    return select(high, low, c <= vec3<f32>(0.04045));
}
