// Anti-aliased 2-D primitives, one instance each: a capsule from `a` to `b` (a thick line with
// round caps; a disc when a == b), or its outline when `ring` > 0, or, when `ring` < 0, the
// axis-aligned box with corners `a` and `b` (cheap fills: large areas drawn through egui's
// textured shader cost several times more on software rasterizers). Positions and sizes are in
// egui points; the screen size in points maps them to clip space.

struct Screen {
    size_points: vec2<f32>,
    pixels_per_point: f32,
    _pad: f32,
};

@group(0) @binding(0) var<uniform> screen: Screen;

struct Instance {
    @location(0) a: vec2<f32>,
    @location(1) b: vec2<f32>,
    // x: radius (half the line width), y: ring width (0: filled).
    @location(2) size: vec2<f32>,
    @location(3) colour: vec4<f32>,
};

struct VertexOut {
    @builtin(position) position: vec4<f32>,
    @location(0) point: vec2<f32>,
    @location(1) a: vec2<f32>,
    @location(2) b: vec2<f32>,
    @location(3) size: vec2<f32>,
    @location(4) colour: vec4<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) index: u32, inst: Instance) -> VertexOut {
    // A quad around the capsule, one pixel larger on every side for the anti-aliased edge.
    let along = select(vec2<f32>(1.0, 0.0), normalize(inst.b - inst.a), distance(inst.a, inst.b) > 1e-6);
    let across = vec2<f32>(-along.y, along.x);
    let pad = inst.size.x + 0.5 * inst.size.y + 1.0 / screen.pixels_per_point;
    let corner = vec2<f32>(f32(index & 1u), f32((index >> 1u) & 1u)) * 2.0 - 1.0;
    let base = select(inst.a, inst.b, corner.x > 0.0);
    var point = base + along * corner.x * pad + across * corner.y * pad;
    if inst.size.y < 0.0 {
        point = mix(inst.a, inst.b, 0.5 * (corner + 1.0));
    }
    var out: VertexOut;
    let ndc = point / screen.size_points * 2.0 - 1.0;
    out.position = vec4<f32>(ndc.x, -ndc.y, 0.0, 1.0);
    out.point = point;
    out.a = inst.a;
    out.b = inst.b;
    out.size = inst.size;
    // Colour is constant per instance: convert it here, once per vertex, not per pixel.
    out.colour = vec4<f32>(to_target(inst.colour.rgb), inst.colour.a);
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    if in.size.y < 0.0 {
        return in.colour;
    }
    let ab = in.b - in.a;
    let t = clamp(dot(in.point - in.a, ab) / max(dot(ab, ab), 1e-12), 0.0, 1.0);
    let d = distance(in.point, in.a + t * ab);
    // Distance outside the shape, in pixels.
    var outside = (d - in.size.x) * screen.pixels_per_point;
    if in.size.y > 0.0 {
        outside = (abs(d - in.size.x) - 0.5 * in.size.y) * screen.pixels_per_point;
    }
    let coverage = clamp(0.5 - outside, 0.0, 1.0);
    if coverage <= 0.0 {
        discard;
    }
    return vec4<f32>(in.colour.rgb, in.colour.a * coverage);
}
