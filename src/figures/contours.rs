//! Contour lines of a scalar field on a regular grid (marching squares), for drawing the
//! redundancy manifolds f(q) = x* of the 2-DOF height task as the paper does.

/// Line segments where `f` crosses `level` over [x0, x1] × [y0, y1] sampled `n` × `n`.
pub fn contour_segments(
    f: &dyn Fn(f64, f64) -> f64,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    n: usize,
    level: f64,
) -> Vec<[(f64, f64); 2]> {
    let n = n.max(2);
    let dx = (x1 - x0) / (n - 1) as f64;
    let dy = (y1 - y0) / (n - 1) as f64;
    let values: Vec<f64> = (0..n * n)
        .map(|k| f(x0 + (k % n) as f64 * dx, y0 + (k / n) as f64 * dy))
        .collect();
    let at = |i: usize, j: usize| values[j * n + i];
    let mut segments = Vec::new();
    for j in 0..n - 1 {
        for i in 0..n - 1 {
            // Corners counter-clockwise from the lower left, with their positions.
            let corners = [
                (x0 + i as f64 * dx, y0 + j as f64 * dy, at(i, j)),
                (x0 + (i + 1) as f64 * dx, y0 + j as f64 * dy, at(i + 1, j)),
                (
                    x0 + (i + 1) as f64 * dx,
                    y0 + (j + 1) as f64 * dy,
                    at(i + 1, j + 1),
                ),
                (x0 + i as f64 * dx, y0 + (j + 1) as f64 * dy, at(i, j + 1)),
            ];
            // Where the level crosses each edge, by linear interpolation.
            let mut crossings = Vec::with_capacity(4);
            for e in 0..4 {
                let (ax, ay, av) = corners[e];
                let (bx, by, bv) = corners[(e + 1) % 4];
                if (av < level) != (bv < level) {
                    let t = (level - av) / (bv - av);
                    crossings.push((ax + t * (bx - ax), ay + t * (by - ay)));
                }
            }
            // Two crossings: one segment; four (a saddle): pair them in order, which is
            // ambiguous only at a grid cell's resolution.
            for pair in crossings.chunks_exact(2) {
                segments.push([pair[0], pair[1]]);
            }
        }
    }
    segments
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_contour_lies_on_the_circle() {
        let f = |x: f64, y: f64| (x * x + y * y).sqrt();
        let segs = contour_segments(&f, (-1.0, 1.0), (-1.0, 1.0), 101, 0.5);
        assert!(segs.len() > 50, "{}", segs.len());
        for s in &segs {
            for (x, y) in s {
                assert!(((x * x + y * y).sqrt() - 0.5).abs() < 1e-3);
            }
        }
        assert!(contour_segments(&f, (-1.0, 1.0), (-1.0, 1.0), 101, 2.0).is_empty());
    }
}
