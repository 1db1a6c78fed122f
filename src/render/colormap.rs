//! The perceptual colour map used for the joint-space field, shared by the shader and by code
//! that needs the same colours on the CPU (legends, tests).

/// Polynomial fit of matplotlib's viridis, sRGB in [0, 1]; the same coefficients as
/// `shaders/field.wgsl`.
pub fn viridis(t: f64) -> [f64; 3] {
    const C: [[f64; 3]; 7] = [
        [0.2777273272234177, 0.005407344544966578, 0.3340998053353061],
        [0.1050930431085774, 1.404613529898575, 1.384590162594685],
        [-0.3308618287255563, 0.214847559468213, 0.09509516302823659],
        [-4.634230498983486, -5.799100973351585, -19.33244095627987],
        [6.228269936347081, 14.17993336680509, 56.69055260068105],
        [4.776384997670288, -13.74514537774601, -65.35303263337234],
        [-5.435455855934631, 4.645852612178535, 26.3124352495832],
    ];
    let t = t.clamp(0.0, 1.0);
    let mut out = [0.0; 3];
    for (channel, value) in out.iter_mut().enumerate() {
        *value = C
            .iter()
            .rev()
            .fold(0.0, |acc, c| acc * t + c[channel])
            .clamp(0.0, 1.0);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_match_viridis() {
        // viridis(0) ≈ #440154 (dark purple), viridis(1) ≈ #fde725 (yellow).
        let lo = viridis(0.0).map(|c| (c * 255.0).round());
        let hi = viridis(1.0).map(|c| (c * 255.0).round());
        assert!(
            (lo[0] - 68.0).abs() <= 4.0
                && (lo[1] - 1.0).abs() <= 4.0
                && (lo[2] - 84.0).abs() <= 4.0,
            "{lo:?}"
        );
        assert!(
            (hi[0] - 253.0).abs() <= 4.0
                && (hi[1] - 231.0).abs() <= 4.0
                && (hi[2] - 37.0).abs() <= 6.0,
            "{hi:?}"
        );
    }

    #[test]
    fn lightness_increases() {
        let luma = |t: f64| {
            let [r, g, b] = viridis(t);
            0.2126 * r + 0.7152 * g + 0.0722 * b
        };
        for k in 0..20 {
            assert!(luma(k as f64 / 20.0) < luma((k + 1) as f64 / 20.0));
        }
    }
}
