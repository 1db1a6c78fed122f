// Anti-aliased 2-D primitives, one quad each: a capsule from `a` to `b` (a thick line with
// round caps; a disc when a == b), its outline (a ring), an × (a capsule folded into the four
// quadrants around `a`), or the axis-aligned box with corners `a` and `b`. Positions and sizes
// are in egui points; the screen size in points maps them to clip space.
//
// The shapes share one distance computation, `coverage` (shaders/coverage.wgsl), with the 3-D
// workspace's marks.

const SHAPE_CAPSULE: u32 = 0u;
const SHAPE_RING: u32 = 1u;
const SHAPE_BOX: u32 = 2u;
const SHAPE_CROSS: u32 = 3u;

struct Screen {
    size_points: vec2<f32>,
    pixels_per_point: f32,
    _pad: f32,
};

@group(0) @binding(0) var<uniform> screen: Screen;

// One corner of a primitive's quad; all four carry the whole primitive.
struct Corner {
    // (±1, ±1): which corner.
    @location(0) corner: vec2<f32>,
    @location(1) a: vec2<f32>,
    @location(2) b: vec2<f32>,
    // x: radius (half the line width), y: ring width (rings only).
    @location(3) size: vec2<f32>,
    @location(4) colour: vec4<f32>,
    @location(5) shape: u32,
};

// Only `point` varies across a quad; the rest is the primitive's and is passed flat, which
// spares a software rasterizer setting up and interpolating a dozen values per pixel.
struct VertexOut {
    @builtin(position) position: vec4<f32>,
    @location(0) point: vec2<f32>,
    @location(1) @interpolate(flat) a: vec2<f32>,
    @location(2) @interpolate(flat) b: vec2<f32>,
    @location(3) @interpolate(flat) size: vec2<f32>,
    @location(4) @interpolate(flat) colour: vec4<f32>,
    @location(5) @interpolate(flat) shape: u32,
};

@vertex
fn vs_main(inst: Corner) -> VertexOut {
    let corner = inst.corner;
    let pad = inst.size.x + 0.5 * inst.size.y + 1.0 / screen.pixels_per_point;
    var point: vec2<f32>;
    if inst.shape == SHAPE_BOX {
        point = mix(inst.a, inst.b, 0.5 * (corner + 1.0));
    } else if inst.shape == SHAPE_CROSS {
        // The box around the ×, one pixel larger on every side for the anti-aliased edge.
        point = inst.a + corner * (abs(inst.b - inst.a) + pad);
    } else {
        // A quad along the capsule, likewise one pixel larger.
        let along = select(vec2<f32>(1.0, 0.0), normalize(inst.b - inst.a), distance(inst.a, inst.b) > 1e-6);
        let across = vec2<f32>(-along.y, along.x);
        let base = select(inst.a, inst.b, corner.x > 0.0);
        point = base + along * corner.x * pad + across * corner.y * pad;
    }
    var out: VertexOut;
    let ndc = point / screen.size_points * 2.0 - 1.0;
    out.position = vec4<f32>(ndc.x, -ndc.y, 0.0, 1.0);
    out.point = point;
    out.a = inst.a;
    out.b = inst.b;
    out.size = inst.size;
    // Colour is constant per primitive: convert it here, once per vertex, not per pixel.
    out.colour = vec4<f32>(to_target(inst.colour.rgb), inst.colour.a);
    out.shape = inst.shape;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    let shape = coverage(in.point, in.a, in.b, in.size, in.shape == SHAPE_RING, in.shape == SHAPE_CROSS, screen.pixels_per_point);
    let covered = select(shape, 1.0, in.shape == SHAPE_BOX);
    if covered <= 0.0 {
        discard;
    }
    return vec4<f32>(in.colour.rgb, in.colour.a * covered);
}

// Opaque boxes (`PrimitivesCallback::fills`): the colour, nothing to blend.
@fragment
fn fs_fill(in: VertexOut) -> @location(0) vec4<f32> {
    return vec4<f32>(in.colour.rgb, 1.0);
}
