// Joint-space field of the 2-DOF arm (the paper's Fig. 1 left, Figs. 2, 3, 5, 6): every pixel is
// a posture q = (q1, q2) in [-pi, pi]^2, coloured by the effector height f(q) of eq. (1) through
// viridis, with contour lines at evenly spaced heights (the redundancy manifolds).

struct Field {
    // x: segment 1 length, y: segment 2 length, z: contour spacing in metres, w: line width in px
    // (0: no contours).
    arm: vec4<f32>,
    // The posture at the bottom-left and top-right corners of the view.
    q_min: vec2<f32>,
    q_max: vec2<f32>,
};

@group(0) @binding(0) var<uniform> field: Field;

struct VertexOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

// One triangle covering the viewport; uv runs 0..1 left to right and bottom to top.
@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> VertexOut {
    let corner = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    var out: VertexOut;
    out.position = vec4<f32>(corner * 2.0 - 1.0, 0.0, 1.0);
    out.uv = corner;
    return out;
}

// Polynomial fit of matplotlib's viridis (sRGB), t in [0, 1].
fn viridis(t: f32) -> vec3<f32> {
    let c0 = vec3<f32>(0.2777273272234177, 0.005407344544966578, 0.3340998053353061);
    let c1 = vec3<f32>(0.1050930431085774, 1.404613529898575, 1.384590162594685);
    let c2 = vec3<f32>(-0.3308618287255563, 0.214847559468213, 0.09509516302823659);
    let c3 = vec3<f32>(-4.634230498983486, -5.799100973351585, -19.33244095627987);
    let c4 = vec3<f32>(6.228269936347081, 14.17993336680509, 56.69055260068105);
    let c5 = vec3<f32>(4.776384997670288, -13.74514537774601, -65.35303263337234);
    let c6 = vec3<f32>(-5.435455855934631, 4.645852612178535, 26.3124352495832);
    return c0 + t * (c1 + t * (c2 + t * (c3 + t * (c4 + t * (c5 + t * c6)))));
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    let q = mix(field.q_min, field.q_max, in.uv);
    let height = field.arm.x * sin(q.x) + field.arm.y * sin(q.x + q.y);
    let reach = field.arm.x + field.arm.y;
    var colour = viridis(clamp(0.5 + 0.5 * height / reach, 0.0, 1.0));
    // Distance to the nearest contour in pixels, from the field's screen-space gradient.
    let spacing = field.arm.z;
    let cycles = height / spacing;
    let to_line = abs(fract(cycles + 0.5) - 0.5) / max(fwidth(cycles), 1e-6);
    // A width of zero turns the contours off.
    let line = select(0.0, 1.0 - smoothstep(0.5 * field.arm.w - 0.5, 0.5 * field.arm.w + 0.5, to_line), field.arm.w > 0.0);
    colour = mix(colour, vec3<f32>(1.0, 1.0, 1.0), 0.65 * line);
    return vec4<f32>(to_target(clamp(colour, vec3<f32>(0.0), vec3<f32>(1.0))), 1.0);
}
