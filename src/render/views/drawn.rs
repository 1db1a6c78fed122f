//! What the views draw of a snapshot that holds more than a frame can show: every k-th of the
//! epoch's samples, at most `MAX_DRAWN_SAMPLES`, and a sub-lattice of X* with at most
//! `MAX_DRAWN_LATTICE_POINTS` points (its own points, ends included). Any config within the
//! budgets then stays far inside the GPU's buffer limits and a frame's time, and the view says
//! what it left out.

use crate::engine::learn::targets::lattice_edges;
use crate::engine::{EpochSamples, GridAxis, SampleKind, TargetSet};

/// Samples a 2-D view draws at most; the paper's largest setup (the humanoid) has 12 300.
pub const MAX_DRAWN_SAMPLES: usize = 20_000;
/// Samples the 3-D workspace draws at most: in depth they pile up into one cloud, and each
/// costs a software rasterizer its pixels several times over (multisampling, blending).
pub const MAX_DRAWN_SAMPLES_3D: usize = 1_500;
/// Lattice points drawn at most: 4096 on a line, 64 × 64, 16 × 16 × 16.
pub const MAX_DRAWN_LATTICE_POINTS: usize = 4096;

/// Draw every `stride`-th of `total` samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleStride {
    pub stride: usize,
    pub total: usize,
}

impl SampleStride {
    pub fn of(total: usize) -> Self {
        Self::at_most(total, MAX_DRAWN_SAMPLES)
    }

    /// Every k-th of `total`, so that at most `limit` are drawn.
    pub fn at_most(total: usize, limit: usize) -> Self {
        Self {
            stride: total.div_ceil(limit.max(1)).max(1),
            total,
        }
    }

    fn note(&self) -> Option<String> {
        (self.stride > 1).then(|| {
            format!(
                "every {} of {} samples drawn",
                ordinal(self.stride),
                grouped(self.total)
            )
        })
    }
}

/// The explored samples a view draws (their indices, every `stride`-th of them) and the stride.
pub fn explored_samples(samples: &EpochSamples) -> (SampleStride, Vec<usize>) {
    explored_samples_at_most(samples, MAX_DRAWN_SAMPLES)
}

/// The same, at most `limit` of them.
pub fn explored_samples_at_most(
    samples: &EpochSamples,
    limit: usize,
) -> (SampleStride, Vec<usize>) {
    let explored: Vec<usize> = samples
        .kinds
        .iter()
        .enumerate()
        .filter(|(_, kind)| **kind == SampleKind::Explored)
        .map(|(k, _)| k)
        .collect();
    let stride = SampleStride::at_most(explored.len(), limit);
    let drawn = explored.into_iter().step_by(stride.stride).collect();
    (stride, drawn)
}

/// The lattice points a view draws, and how they join.
pub struct DrawnLattice {
    /// Each point's n coordinates, first axis fastest.
    pub points: Vec<f64>,
    pub counts: Vec<usize>,
    full_counts: Vec<usize>,
}

impl DrawnLattice {
    /// None for the height task, which has no lattice.
    pub fn of(targets: &TargetSet) -> Option<Self> {
        let TargetSet::Lattice { axes, .. } = targets else {
            return None;
        };
        let per_axis = per_axis_limit(axes.len());
        let chosen: Vec<Vec<usize>> = axes.iter().map(|a| spread(a.count, per_axis)).collect();
        let counts: Vec<usize> = chosen.iter().map(Vec::len).collect();
        let cells: usize = counts.iter().product();
        let mut points = Vec::with_capacity(cells * axes.len());
        for cell in 0..cells {
            let mut rest = cell;
            for (axis, picks) in axes.iter().zip(&chosen) {
                points.push(axis.value(picks[rest % picks.len()]));
                rest /= picks.len();
            }
        }
        Some(Self {
            points,
            counts,
            full_counts: axes.iter().map(|a| a.count).collect(),
        })
    }

    /// Pairs of neighbouring drawn points, as indices into the points.
    pub fn edges(&self) -> Vec<(usize, usize)> {
        lattice_edges(&self.counts)
    }

    fn note(&self) -> Option<String> {
        let times = |c: &[usize]| {
            c.iter()
                .map(|n| grouped(*n))
                .collect::<Vec<_>>()
                .join(" × ")
        };
        (self.counts != self.full_counts).then(|| {
            format!(
                "X* drawn as {} of its {} points",
                times(&self.counts),
                times(&self.full_counts)
            )
        })
    }
}

/// Heights a view evaluates the estimate at: 101 across the target range, ends included.
pub fn heights(range: &GridAxis) -> Vec<f64> {
    (0..=100)
        .map(|k| range.min + (range.max - range.min) * k as f64 / 100.0)
        .collect()
}

/// The targets a view evaluates the estimate at (flattened, n per target): the drawn lattice,
/// or the heights across the range.
pub fn targets(targets: &TargetSet, lattice: Option<&DrawnLattice>) -> Vec<f64> {
    match (targets, lattice) {
        (TargetSet::Height { range, .. }, _) => heights(range),
        (TargetSet::Lattice { .. }, Some(drawn)) => drawn.points.clone(),
        (TargetSet::Lattice { .. }, None) => Vec::new(),
    }
}

/// What a view left out, a line each; empty if it drew everything.
pub fn note(samples: SampleStride, lattice: Option<&DrawnLattice>) -> Vec<String> {
    [samples.note(), lattice.and_then(DrawnLattice::note)]
        .into_iter()
        .flatten()
        .collect()
}

/// `990000` as `990 000`, for reading at a glance.
fn grouped(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (k, c) in digits.chars().enumerate() {
        if k > 0 && (digits.len() - k).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

/// Points per axis so that their product stays within `MAX_DRAWN_LATTICE_POINTS`.
fn per_axis_limit(dims: usize) -> usize {
    let mut k = (MAX_DRAWN_LATTICE_POINTS as f64)
        .powf(1.0 / dims.max(1) as f64)
        .round() as usize;
    while k > 2
        && k.checked_pow(dims as u32)
            .is_none_or(|p| p > MAX_DRAWN_LATTICE_POINTS)
    {
        k -= 1;
    }
    k.max(2)
}

/// `limit` indices spread evenly over 0..count, both ends included (all of them if fewer).
fn spread(count: usize, limit: usize) -> Vec<usize> {
    if count <= limit {
        return (0..count).collect();
    }
    let steps = limit - 1;
    (0..limit)
        .map(|i| (i * (count - 1) + steps / 2) / steps)
        .collect()
}

fn ordinal(n: usize) -> String {
    let suffix = match (n % 10, n % 100) {
        (_, 11..=13) => "th",
        (1, _) => "st",
        (2, _) => "nd",
        (3, _) => "rd",
        _ => "th",
    };
    format!("{n}{suffix}")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lattice(counts: &[usize]) -> TargetSet {
        TargetSet::Lattice {
            axes: counts
                .iter()
                .map(|&count| GridAxis {
                    min: 0.0,
                    max: 1.0,
                    count,
                })
                .collect(),
            waypoints: 2,
            steps: 1,
        }
    }

    #[test]
    fn small_snapshots_are_drawn_whole() {
        assert_eq!(SampleStride::of(12_300).stride, 1);
        let drawn = DrawnLattice::of(&lattice(&[9, 5])).expect("lattice");
        assert_eq!(drawn.counts, [9, 5]);
        assert!(note(SampleStride::of(990), Some(&drawn)).is_empty());
    }

    #[test]
    fn large_ones_are_thinned_to_the_limits_and_say_so() {
        let samples = SampleStride::of(990_000);
        assert_eq!(samples.stride, 50);
        assert!((0..990_000).step_by(samples.stride).count() <= MAX_DRAWN_SAMPLES);
        let drawn = DrawnLattice::of(&lattice(&[1000, 1000])).expect("lattice");
        assert_eq!(drawn.counts, [64, 64]);
        assert_eq!(drawn.points.len(), 2 * 64 * 64);
        // The ends are X*'s own ends, and every drawn value is one of X*'s.
        assert_eq!(drawn.points[0], 0.0);
        assert_eq!(drawn.points[2 * 63], 1.0);
        assert_eq!(
            note(samples, Some(&drawn)),
            [
                "every 50th of 990 000 samples drawn",
                "X* drawn as 64 × 64 of its 1 000 × 1 000 points"
            ]
        );
        let cube = DrawnLattice::of(&lattice(&[100, 100, 100])).expect("lattice");
        assert_eq!(cube.counts, [16, 16, 16]);
        assert_eq!(
            DrawnLattice::of(&lattice(&[100_000])).expect("line").counts,
            [4096]
        );
    }

    #[test]
    fn spread_picks_distinct_indices_with_both_ends() {
        for (count, limit) in [(10, 3), (1000, 64), (65, 64), (4097, 4096)] {
            let picks = spread(count, limit);
            assert_eq!(picks.len(), limit);
            assert_eq!((picks[0], picks[limit - 1]), (0, count - 1));
            assert!(picks.windows(2).all(|w| w[0] < w[1]), "{picks:?}");
        }
    }
}
