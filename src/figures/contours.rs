//! Contour lines of a scalar field on a regular grid (marching squares), for drawing the
//! redundancy manifolds f(q) = x* of the 2-DOF height task as the paper does.

use std::collections::HashMap;

/// A grid edge: horizontal from (i, j) to (i + 1, j), or vertical from (i, j) to (i, j + 1).
type EdgeKey = (bool, usize, usize);

/// The cells' segments as pairs of edge keys, and each key's crossing point.
type KeyedSegments = (Vec<[EdgeKey; 2]>, HashMap<EdgeKey, (f64, f64)>);

/// The contour lines where `f` crosses `level` over [x0, x1] × [y0, y1] sampled `n` × `n`, as
/// polylines: the cells' segments joined where they share a crossing, so a line is drawn as
/// one stroke rather than as hundreds of separate pieces.
pub fn contour_lines(
    f: &dyn Fn(f64, f64) -> f64,
    x: (f64, f64),
    y: (f64, f64),
    n: usize,
    level: f64,
) -> Vec<Vec<(f64, f64)>> {
    let (segments, points) = keyed_segments(f, x, y, n, level);
    let mut at: HashMap<EdgeKey, Vec<usize>> = HashMap::new();
    for (k, [a, b]) in segments.iter().enumerate() {
        at.entry(*a).or_default().push(k);
        at.entry(*b).or_default().push(k);
    }
    let mut used = vec![false; segments.len()];
    let mut lines = Vec::new();
    // Open lines from their ends first, then the closed ones from anywhere.
    let mut starts: Vec<EdgeKey> = at
        .iter()
        .filter(|(_, s)| s.len() == 1)
        .map(|(key, _)| *key)
        .collect();
    starts.sort_unstable();
    let mut rest: Vec<EdgeKey> = segments.iter().map(|s| s[0]).collect();
    rest.sort_unstable();
    for start in starts.into_iter().chain(rest) {
        let mut key = start;
        let mut line = vec![points[&key]];
        while let Some(&next) = at[&key].iter().find(|&&s| !used[s]) {
            used[next] = true;
            let [a, b] = segments[next];
            key = if a == key { b } else { a };
            line.push(points[&key]);
        }
        if line.len() > 1 {
            lines.push(line);
        }
    }
    lines
}

/// The cells' segments as pairs of edge keys, and each key's crossing point.
fn keyed_segments(
    f: &dyn Fn(f64, f64) -> f64,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    n: usize,
    level: f64,
) -> KeyedSegments {
    let n = n.max(2);
    let dx = (x1 - x0) / (n - 1) as f64;
    let dy = (y1 - y0) / (n - 1) as f64;
    let values: Vec<f64> = (0..n * n)
        .map(|k| f(x0 + (k % n) as f64 * dx, y0 + (k / n) as f64 * dy))
        .collect();
    let value = |i: usize, j: usize| values[j * n + i];
    let position = |i: usize, j: usize| (x0 + i as f64 * dx, y0 + j as f64 * dy);
    let mut points = HashMap::new();
    let mut segments = Vec::new();
    for j in 0..n - 1 {
        for i in 0..n - 1 {
            let corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let edges: [EdgeKey; 4] = [
                (true, i, j),
                (false, i + 1, j),
                (true, i, j + 1),
                (false, i, j),
            ];
            let mut crossings = Vec::with_capacity(4);
            for e in 0..4 {
                let (a, b) = (corners[e], corners[(e + 1) % 4]);
                let (av, bv) = (value(a.0, a.1), value(b.0, b.1));
                if (av < level) != (bv < level) {
                    let t = (level - av) / (bv - av);
                    let (pa, pb) = (position(a.0, a.1), position(b.0, b.1));
                    points
                        .entry(edges[e])
                        .or_insert((pa.0 + t * (pb.0 - pa.0), pa.1 + t * (pb.1 - pa.1)));
                    crossings.push(edges[e]);
                }
            }
            for pair in crossings.chunks_exact(2) {
                segments.push([pair[0], pair[1]]);
            }
        }
    }
    (segments, points)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_contour_lies_on_the_circle() {
        let f = |x: f64, y: f64| (x * x + y * y).sqrt();
        let lines = contour_lines(&f, (-1.0, 1.0), (-1.0, 1.0), 101, 0.5);
        assert!(lines.iter().map(Vec::len).sum::<usize>() > 50);
        for (x, y) in lines.iter().flatten() {
            assert!(((x * x + y * y).sqrt() - 0.5).abs() < 1e-3);
        }
        assert!(contour_lines(&f, (-1.0, 1.0), (-1.0, 1.0), 101, 2.0).is_empty());
    }

    #[test]
    fn a_circle_is_one_closed_line_of_every_segment() {
        let f = |x: f64, y: f64| (x * x + y * y).sqrt();
        let (segments, _) = keyed_segments(&f, (-1.0, 1.0), (-1.0, 1.0), 101, 0.5);
        let lines = contour_lines(&f, (-1.0, 1.0), (-1.0, 1.0), 101, 0.5);
        assert_eq!(lines.len(), 1);
        assert_eq!(lines[0].len(), segments.len() + 1);
        assert_eq!(lines[0].first(), lines[0].last(), "closed");
        // A line cut by the square's edge stays open: a circle of radius 1.2 at a corner.
        let g = |x: f64, y: f64| ((x - 1.0).powi(2) + (y - 1.0).powi(2)).sqrt();
        let open = contour_lines(&g, (-1.0, 1.0), (-1.0, 1.0), 101, 1.2);
        assert_eq!(open.len(), 1);
        assert_ne!(open[0].first(), open[0].last());
    }
}
