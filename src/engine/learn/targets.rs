//! The target set X*: where the learner tries to reach, how each epoch's target sequence x*_t
//! is chosen (III-B and eq. 17), and the evaluation set of the performance error.

use rand::{Rng, RngExt};

/// One axis of a rectangular grid: `count` evenly spaced values from `min` to `max`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GridAxis {
    /// The first value, in metres.
    pub min: f64,
    /// The last value, in metres.
    pub max: f64,
    /// The number of values.
    pub count: usize,
}

impl GridAxis {
    /// The `i`-th value, counting from 0; the midpoint of `min` and `max` when `count` ≤ 1.
    pub fn value(&self, i: usize) -> f64 {
        if self.count <= 1 {
            0.5 * (self.min + self.max)
        } else {
            self.min + (self.max - self.min) * i as f64 / (self.count - 1) as f64
        }
    }
}

/// Where the learner is asked to reach.
#[derive(Clone, Debug, PartialEq)]
pub enum TargetSet {
    /// Height task: one linear target motion from `range.min` to `range.max` in `path_steps`
    /// steps every epoch; the error is evaluated on `range.count` evenly spaced heights.
    Height {
        /// The heights: the path runs from `min` to `max`, and `count` of them are evaluated.
        range: GridAxis,
        /// T, the number of targets on each epoch's path (25 in III-B).
        path_steps: usize,
    },
    /// Position task: a lattice X*, one axis per observed coordinate. Every epoch, `waypoints`
    /// lattice points are drawn at random (no two consecutive ones equal) and joined by straight
    /// target motions of `steps` intermediate targets each (eq. 17), so one epoch's path has
    /// (K − 1)·L + 1 targets.
    Lattice {
        /// The lattice's axes, one per observed coordinate.
        axes: Vec<GridAxis>,
        /// K, the number of lattice points each epoch's path joins.
        waypoints: usize,
        /// L, the number of targets per straight motion between two waypoints.
        steps: usize,
    },
}

impl TargetSet {
    /// n, the dimension of a target.
    pub fn dims(&self) -> usize {
        match self {
            TargetSet::Height { .. } => 1,
            TargetSet::Lattice { axes, .. } => axes.len(),
        }
    }

    /// The bounding box of X*: per dimension (min, max). Perturbations are bounded on it.
    pub fn bounds(&self) -> Vec<(f64, f64)> {
        match self {
            TargetSet::Height { range, .. } => vec![(range.min, range.max)],
            TargetSet::Lattice { axes, .. } => axes.iter().map(|a| (a.min, a.max)).collect(),
        }
    }

    /// Whether `x` lies in the box X* spans (its range, or its lattice's bounds).
    pub fn contains(&self, x: &[f64]) -> bool {
        let bounds = self.bounds();
        bounds.len() == x.len()
            && bounds
                .iter()
                .zip(x)
                .all(|((lo, hi), v)| (lo - 1e-9..=hi + 1e-9).contains(v))
    }

    /// Points per axis of the lattice (for height, the evaluation heights).
    pub fn counts(&self) -> Vec<usize> {
        match self {
            TargetSet::Height { range, .. } => vec![range.count],
            TargetSet::Lattice { axes, .. } => axes.iter().map(|a| a.count).collect(),
        }
    }

    /// Number of points in X* (for height, the evaluation heights).
    pub fn point_count(&self) -> usize {
        match self {
            TargetSet::Height { range, .. } => range.count,
            TargetSet::Lattice { axes, .. } => axes.iter().map(|a| a.count).product(),
        }
    }

    /// Targets of the performance error, flattened (count × n).
    pub fn evaluation_points(&self) -> Vec<f64> {
        match self {
            TargetSet::Height { range, .. } => (0..range.count).map(|i| range.value(i)).collect(),
            TargetSet::Lattice { .. } => self.grid_points(),
        }
    }

    /// The lattice X* with the first axis varying fastest (for n = 2: row by row, y outer and
    /// x inner), flattened; for height, the evaluation heights.
    pub fn grid_points(&self) -> Vec<f64> {
        match self {
            TargetSet::Height { .. } => self.evaluation_points(),
            TargetSet::Lattice { axes, .. } => {
                let cells = self.point_count();
                let mut points = vec![0.0; axes.len() * cells];
                for (c, point) in points.chunks_exact_mut(axes.len()).enumerate() {
                    lattice_point(axes, c, point);
                }
                points
            }
        }
    }

    /// Number of targets in one epoch's path.
    pub fn path_len(&self) -> usize {
        match self {
            TargetSet::Height { path_steps, .. } => *path_steps,
            TargetSet::Lattice {
                waypoints, steps, ..
            } => (waypoints - 1) * steps + 1,
        }
    }

    /// Writes this epoch's target sequence into `out` (path_len × n). The height path is the
    /// same every epoch and draws nothing from `rng`.
    pub fn fill_path(&self, rng: &mut impl Rng, out: &mut Vec<f64>) {
        out.clear();
        match self {
            TargetSet::Height { range, path_steps } => {
                let axis = GridAxis {
                    count: *path_steps,
                    ..*range
                };
                out.extend((0..*path_steps).map(|t| axis.value(t)));
            }
            TargetSet::Lattice {
                axes,
                waypoints,
                steps,
            } => {
                let n = axes.len();
                let cells = self.point_count();
                let (mut a, mut b) = ([0.0; 3], [0.0; 3]);
                let mut from = rng.random_range(0..cells);
                for _ in 1..*waypoints {
                    let mut to = rng.random_range(0..cells);
                    while to == from && cells > 1 {
                        to = rng.random_range(0..cells);
                    }
                    lattice_point(axes, from, &mut a[..n]);
                    lattice_point(axes, to, &mut b[..n]);
                    // eq. (17): x*_{kL+l} = (L−l)/L · x*_{kL} + l/L · x*_{(k+1)L}
                    for l in 0..*steps {
                        let s = l as f64 / *steps as f64;
                        for k in 0..n {
                            out.push((1.0 - s) * a[k] + s * b[k]);
                        }
                    }
                    from = to;
                }
                lattice_point(axes, from, &mut a[..n]);
                out.extend_from_slice(&a[..n]);
            }
        }
    }
}

/// Pairs of lattice neighbours (indices into the points, first axis fastest), one pair per
/// lattice edge: for drawing X* and its image as grids in any dimension.
pub fn lattice_edges(counts: &[usize]) -> Vec<(usize, usize)> {
    let cells: usize = counts.iter().product();
    let mut edges = Vec::new();
    for c in 0..cells {
        let (mut rest, mut stride) = (c, 1);
        for &count in counts {
            if rest % count + 1 < count {
                edges.push((c, c + stride));
            }
            rest /= count;
            stride *= count;
        }
    }
    edges
}

/// Point `cell` of the lattice, the first axis varying fastest.
fn lattice_point(axes: &[GridAxis], mut cell: usize, out: &mut [f64]) {
    for (o, axis) in out.iter_mut().zip(axes) {
        *o = axis.value(cell % axis.count);
        cell /= axis.count;
    }
}

#[cfg(test)]
mod tests {

    #[test]
    fn x_star_contains_its_box_and_nothing_outside_it() {
        let height = TargetSet::Height {
            range: GridAxis {
                min: -0.5,
                max: 0.5,
                count: 11,
            },
            path_steps: 10,
        };
        assert!(height.contains(&[0.5]) && height.contains(&[-0.2]));
        assert!(!height.contains(&[0.6]) && !height.contains(&[0.1, 0.1]));
    }

    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn height_path_is_linear_from_min_to_max() {
        let set = TargetSet::Height {
            range: GridAxis {
                min: -1.0,
                max: 1.0,
                count: 101,
            },
            path_steps: 25,
        };
        let mut path = Vec::new();
        set.fill_path(&mut ChaCha8Rng::seed_from_u64(0), &mut path);
        assert_eq!(path.len(), 25);
        assert_eq!(path[0], -1.0);
        assert_eq!(path[24], 1.0);
        assert!((path[12]).abs() < 1e-12);
        assert_eq!(set.evaluation_points().len(), 101);
    }

    #[test]
    fn grid_path_joins_grid_points_with_eq17() {
        let x = GridAxis {
            min: -0.4,
            max: 0.4,
            count: 5,
        };
        let y = GridAxis {
            min: 0.3,
            max: 0.7,
            count: 3,
        };
        let set = TargetSet::Lattice {
            axes: vec![x, y],
            waypoints: 15,
            steps: 7,
        };
        let mut path = Vec::new();
        set.fill_path(&mut ChaCha8Rng::seed_from_u64(3), &mut path);
        assert_eq!(path.len(), 2 * set.path_len());
        assert_eq!(set.path_len(), 14 * 7 + 1);
        let grid = set.grid_points();
        let on_grid = |p: &[f64]| {
            grid.chunks(2)
                .any(|g| (g[0] - p[0]).abs() < 1e-12 && (g[1] - p[1]).abs() < 1e-12)
        };
        for k in 0..15 {
            let t = k * 7;
            assert!(on_grid(&path[2 * t..2 * t + 2]), "waypoint {k} lies on X*");
        }
        for k in 0..14 {
            let (a, b) = (&path[2 * k * 7..], &path[2 * (k + 1) * 7..]);
            assert!(a[0] != b[0] || a[1] != b[1], "consecutive waypoints differ");
            for l in 0..7 {
                let s = l as f64 / 7.0;
                let p = &path[2 * (k * 7 + l)..];
                assert!((p[0] - ((1.0 - s) * a[0] + s * b[0])).abs() < 1e-12);
                assert!((p[1] - ((1.0 - s) * a[1] + s * b[1])).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn lattice_in_three_dimensions() {
        let axis = |min: f64, max: f64, count| GridAxis { min, max, count };
        let set = TargetSet::Lattice {
            axes: vec![axis(0.35, 0.55, 5), axis(-0.4, -0.2, 3), axis(0.2, 0.4, 2)],
            waypoints: 50,
            steps: 10,
        };
        assert_eq!(set.dims(), 3);
        assert_eq!(set.point_count(), 30);
        let grid = set.grid_points();
        assert_eq!(grid.len(), 90);
        assert_eq!(&grid[..3], &[0.35, -0.4, 0.2]);
        assert_eq!(&grid[3..6], &[0.4, -0.4, 0.2], "x varies fastest");
        assert_eq!(&grid[87..], &[0.55, -0.2, 0.4]);
        let mut path = Vec::new();
        set.fill_path(&mut ChaCha8Rng::seed_from_u64(5), &mut path);
        assert_eq!(path.len(), 3 * (49 * 10 + 1));
        let on_grid = |p: &[f64]| {
            grid.chunks(3)
                .any(|g| (0..3).all(|k| (g[k] - p[k]).abs() < 1e-12))
        };
        for k in 0..50 {
            assert!(on_grid(&path[3 * k * 10..3 * k * 10 + 3]), "waypoint {k}");
        }
        let visited: std::collections::HashSet<u64> =
            (0..50).map(|k| path[3 * k * 10 + 2].to_bits()).collect();
        assert_eq!(visited.len(), 2, "both z layers are drawn");
        // 5·3·2 points: 4·3·2 x-edges, 5·2·2 y-edges, 5·3·1 z-edges.
        let edges = lattice_edges(&set.counts());
        assert_eq!(edges.len(), 24 + 20 + 15);
        assert!(edges.contains(&(0, 1)) && edges.contains(&(0, 5)) && edges.contains(&(0, 15)));
        assert!(!edges.contains(&(4, 5)), "no edge wraps around a row");
    }
}
