// Shared by our shaders: prepended at load time, after srgb.wgsl.

// How much of the pixel at `p` (points) a mark covers: a capsule from `a` to `b` of radius
// `size.x` (a disc when a == b), its outline `size.y` wide (`ring`), or an × folded into the
// four quadrants around `a` (`cross`, `b` the end of one arm). One distance computation for all
// of them: software rasterizers run both sides of a branch for every pixel.
fn coverage(p: vec2<f32>, a: vec2<f32>, b: vec2<f32>, size: vec2<f32>, ring: bool, cross: bool, pixels_per_point: f32) -> f32 {
    let point = select(p, a + abs(p - a), cross);
    let ab = b - a;
    let t = clamp(dot(point - a, ab) / max(dot(ab, ab), 1e-12), 0.0, 1.0);
    let d = distance(point, a + t * ab);
    // Distance outside the shape, in pixels.
    let outside = select(d - size.x, abs(d - size.x) - 0.5 * size.y, ring) * pixels_per_point;
    return clamp(0.5 - outside, 0.0, 1.0);
}
