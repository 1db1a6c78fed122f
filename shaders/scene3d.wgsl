// The 3-D workspace: shaded solids (tubes, spheres) and depth-tested lines and markers whose
// widths are in screen points, drawn into the view's own colour and depth targets in the
// frame's format (the painter copies the picture into the frame, or `blit.wgsl` draws it).

const MARK_LINE: u32 = 0u;
const MARK_RING: u32 = 1u;
const MARK_CROSS: u32 = 3u;

struct View {
    view_projection: mat4x4<f32>,
    // Towards the light, in the scene: it sits above and behind the camera's left shoulder.
    light: vec4<f32>,
    // The screen's right and up and the direction towards the eye, in the scene.
    right: vec4<f32>,
    up: vec4<f32>,
    toward_eye: vec4<f32>,
    size_points: vec2<f32>,
    pixels_per_point: f32,
    _pad: f32,
};

@group(0) @binding(0) var<uniform> view: View;

// Our colours are sRGB; light adds up in linear values. Gamma 2 stands in for the sRGB curve:
// a square and a square root per pixel instead of three powers, which a software rasterizer
// would pay for on every pixel of every solid, and shading looks the same.
fn to_linear(c: vec3<f32>) -> vec3<f32> {
    return c * c;
}

fn to_srgb(c: vec3<f32>) -> vec3<f32> {
    return sqrt(clamp(c, vec3<f32>(0.0), vec3<f32>(1.0)));
}

struct SolidIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) colour: vec4<f32>,
};

struct SolidOut {
    @builtin(position) position: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) @interpolate(flat) colour: vec4<f32>,
};

@vertex
fn vs_solid(v: SolidIn) -> SolidOut {
    var out: SolidOut;
    out.position = view.view_projection * vec4<f32>(v.position, 1.0);
    out.normal = v.normal;
    out.colour = vec4<f32>(to_linear(v.colour.rgb), v.colour.a);
    return out;
}

@fragment
fn fs_solid(in: SolidOut) -> @location(0) vec4<f32> {
    let n = normalize(in.normal);
    // Two-sided: a tube seen from inside is lit like its outside.
    let lambert = abs(dot(n, view.light.xyz));
    let shade = 0.38 + 0.62 * lambert;
    return vec4<f32>(to_target(to_srgb(in.colour.rgb * shade)), in.colour.a);
}

// A sphere: a square facing the camera through its centre, shaded and given depth per pixel as
// the sphere's front. Small spheres under perspective look the same.
struct BallIn {
    @location(0) corner: vec2<f32>,
    @location(1) centre: vec3<f32>,
    @location(2) radius: f32,
    @location(3) colour: vec4<f32>,
};

struct BallOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) @interpolate(flat) centre: vec3<f32>,
    @location(2) @interpolate(flat) radius: f32,
    @location(3) @interpolate(flat) colour: vec4<f32>,
};

@vertex
fn vs_ball(b: BallIn) -> BallOut {
    let p = b.centre + (b.corner.x * view.right.xyz + b.corner.y * view.up.xyz) * b.radius;
    var out: BallOut;
    out.position = view.view_projection * vec4<f32>(p, 1.0);
    out.uv = b.corner;
    out.centre = b.centre;
    out.radius = b.radius;
    out.colour = vec4<f32>(to_linear(b.colour.rgb), 1.0);
    return out;
}

struct BallFragment {
    @location(0) colour: vec4<f32>,
    @builtin(frag_depth) depth: f32,
};

@fragment
fn fs_ball(in: BallOut) -> BallFragment {
    let r2 = dot(in.uv, in.uv);
    if r2 > 1.0 {
        discard;
    }
    let n = in.uv.x * view.right.xyz + in.uv.y * view.up.xyz + sqrt(1.0 - r2) * view.toward_eye.xyz;
    let clip = view.view_projection * vec4<f32>(in.centre + in.radius * n, 1.0);
    let shade = 0.38 + 0.62 * max(dot(n, view.light.xyz), 0.0);
    var out: BallFragment;
    out.colour = vec4<f32>(to_target(to_srgb(in.colour.rgb * shade)), 1.0);
    out.depth = clip.z / clip.w;
    return out;
}

// One corner of a mark's quad; all four carry the whole mark.
struct MarkIn {
    @location(0) corner: vec2<f32>,
    @location(1) a: vec3<f32>,
    @location(2) b: vec3<f32>,
    @location(3) size: vec2<f32>,
    @location(4) colour: vec4<f32>,
    @location(5) shape: u32,
};

struct MarkOut {
    @builtin(position) position: vec4<f32>,
    @location(0) point: vec2<f32>,
    @location(1) @interpolate(flat) a: vec2<f32>,
    @location(2) @interpolate(flat) b: vec2<f32>,
    @location(3) @interpolate(flat) size: vec2<f32>,
    @location(4) @interpolate(flat) colour: vec4<f32>,
    @location(5) @interpolate(flat) shape: u32,
};

// A scene point in view points (y down) and its depth; w <= 0 behind the camera.
fn to_points(p: vec3<f32>) -> vec4<f32> {
    let clip = view.view_projection * vec4<f32>(p, 1.0);
    let w = max(clip.w, 1e-6);
    let ndc = clip.xyz / w;
    return vec4<f32>((ndc.x * 0.5 + 0.5) * view.size_points.x, (0.5 - ndc.y * 0.5) * view.size_points.y, ndc.z, clip.w);
}

@vertex
fn vs_mark(m: MarkIn) -> MarkOut {
    let pa = to_points(m.a);
    let pb = to_points(m.b);
    let a = pa.xy;
    let b = pb.xy;
    let corner = m.corner;
    let pad = m.size.x + 0.5 * m.size.y + 0.5 / view.pixels_per_point;
    var point: vec2<f32>;
    var depth: f32;
    if m.shape == MARK_CROSS {
        point = a + corner * pad;
        depth = pa.z;
    } else {
        let along = select(vec2<f32>(1.0, 0.0), normalize(b - a), distance(a, b) > 1e-6);
        let across = vec2<f32>(-along.y, along.x);
        let at_b = corner.x > 0.0;
        point = select(a, b, at_b) + along * corner.x * pad + across * corner.y * pad;
        depth = select(pa.z, pb.z, at_b);
    }
    var out: MarkOut;
    let ndc = point / view.size_points * 2.0 - 1.0;
    // A mark with an end behind the camera is dropped (outside the depth range).
    let behind = pa.w <= 0.0 || pb.w <= 0.0;
    out.position = vec4<f32>(ndc.x, -ndc.y, select(depth, 2.0, behind), 1.0);
    out.point = point;
    out.a = a;
    out.b = select(b, a + vec2<f32>(m.size.x, m.size.x), m.shape == MARK_CROSS);
    out.size = select(m.size, vec2<f32>(0.5 * m.size.y, 0.0), m.shape == MARK_CROSS);
    // Converted once per vertex for the target, as the 2-D primitives are.
    out.colour = vec4<f32>(to_target(m.colour.rgb), m.colour.a);
    out.shape = m.shape;
    return out;
}

@fragment
fn fs_mark(in: MarkOut) -> @location(0) vec4<f32> {
    let covered = coverage(in.point, in.a, in.b, in.size, in.shape == MARK_RING, in.shape == MARK_CROSS, view.pixels_per_point);
    if covered <= 0.0 {
        discard;
    }
    return vec4<f32>(in.colour.rgb, in.colour.a * covered);
}
