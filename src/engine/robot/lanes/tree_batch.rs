//! A kinematic tree observing many samples at once, rows or lanes: the entry points of its
//! batched forward kinematics, which take the eight-lane sines ([`super::tree_x8`]) where the
//! CPU has AVX-512 and the four-lane ones ([`super::tree_x4`]) elsewhere, the same bits either
//! way.

use wide::f64x4;

use crate::engine::avx512::Avx512;
use crate::engine::robot::tree::kinematic_tree::KinematicTree;

/// Groups of four rows the batched forward kinematics runs side by side.
const FK_GROUPS: usize = 2;

impl KinematicTree {
    /// Batched: `commands` holds rows of m values in the learner's units; the physical value is
    /// q_i = scale\[i\].0 + scale\[i\].1 · command_i ((mid, half) for normalised joints, (0, 1)
    /// otherwise). `axes` picks coordinates (x = 0, y = 1, z = 2); `out` receives rows of
    /// `axes.len()` values. Rows go through the path four at a time as SIMD lanes (FK_GROUPS
    /// such groups side by side), walking the effector point from the hand back to the root;
    /// joints off the path cost nothing.
    pub(crate) fn observe_batch(
        &self,
        commands: &[f64],
        scale: &[(f64, f64)],
        axes: &[usize],
        out: &mut [f64],
    ) {
        let (m, n) = (self.joints(), axes.len());
        if n == 0 {
            return;
        }
        let rows = out.len() / n;
        let x8 = Avx512::detect();
        for r in (0..rows).step_by(4 * FK_GROUPS) {
            // Past the last row, lanes repeat the final row.
            let offsets: [usize; 4 * FK_GROUPS] =
                std::array::from_fn(|k| (r + k).min(rows - 1) * m);
            let p = self.points_lanes::<FK_GROUPS>(x8, scale, |g, a| {
                f64x4::new(std::array::from_fn(|k| commands[offsets[4 * g + k] + a]))
            });
            for (g, p) in p.iter().enumerate() {
                let p = p.map(|c| c.to_array());
                let first = r + 4 * g;
                for k in 0..rows.saturating_sub(first).min(4) {
                    let slots = &mut out[(first + k) * n..(first + k + 1) * n];
                    for (slot, &axis) in slots.iter_mut().zip(axes) {
                        *slot = p[axis][k];
                    }
                }
            }
        }
    }

    /// Observes groups of four samples held in lanes: `q` holds m vectors per group (joint
    /// a's four commands), `out` receives `axes.len()` vectors per group.
    pub(crate) fn observe_lanes(
        &self,
        q: &[f64x4],
        scale: &[(f64, f64)],
        axes: &[usize],
        out: &mut [f64x4],
    ) {
        let (m, n) = (self.joints(), axes.len());
        let groups = out.len() / n.max(1);
        let write = |out: &mut [f64x4], first: usize, points: &[[f64x4; 3]]| {
            for (g, p) in points.iter().enumerate() {
                let slots = &mut out[(first + g) * n..(first + g + 1) * n];
                for (slot, &axis) in slots.iter_mut().zip(axes) {
                    *slot = p[axis];
                }
            }
        };
        let whole = groups - groups % FK_GROUPS;
        let x8 = Avx512::detect();
        for first in (0..whole).step_by(FK_GROUPS) {
            let p = self.points_lanes::<FK_GROUPS>(x8, scale, |g, a| q[(first + g) * m + a]);
            write(out, first, &p);
        }
        // The groups left over go alone rather than beside a repeated one.
        for first in whole..groups {
            let p = self.points_lanes::<1>(x8, scale, |_, a| q[first * m + a]);
            write(out, first, &p);
        }
    }

    /// The effector points of G groups of four lanes, group g's command of active
    /// joint a given by `command(g, a)`. Each group's point goes through the steps one after
    /// another, so the independent groups keep the core busy while one waits; the point walks
    /// from the hand back to the root, and joints off the path cost nothing. The sines of two
    /// groups go through one eight-lane evaluation where `x8` is given, each group's through
    /// four lanes otherwise: the same bits either way. Callers ask the CPU once, before their
    /// loop over the groups.
    #[inline(always)]
    fn points_lanes<const G: usize>(
        &self,
        x8: Option<Avx512>,
        scale: &[(f64, f64)],
        command: impl Fn(usize, usize) -> f64x4,
    ) -> [[f64x4; 3]; G] {
        #[cfg(target_arch = "x86_64")]
        if let Some(proof) = x8 {
            // SAFETY: `proof` exists only where the CPU runs AVX-512F.
            return unsafe { self.points_by_pairs::<G>(proof, scale, &command) }
                .unwrap_or_else(|| self.points_exact::<G>(scale, &command));
        }
        #[cfg(not(target_arch = "x86_64"))]
        let _ = x8;
        self.points_x4::<G>(scale, command)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::robot::test_robots::{humanoid_tree, skew_tree};
    use crate::engine::robot::urdf::load::normalising_scales;

    #[test]
    fn batch_matches_one_at_a_time() {
        for tree in [humanoid_tree(), skew_tree()] {
            let m = tree.joints();
            let scale: Vec<(f64, f64)> = match normalising_scales(&tree) {
                Ok(s) => s,
                // The continuous joint has no limits: command it in radians.
                Err(_) => tree
                    .active()
                    .iter()
                    .map(|j| {
                        j.limits
                            .map_or((0.0, 1.0), |(l, u)| ((l + u) / 2.0, (u - l) / 2.0))
                    })
                    .collect(),
            };
            let commands: Vec<f64> = (0..7 * m).map(|k| (k as f64 * 0.61).sin()).collect();
            for axes in [&[0, 1, 2][..], &[0, 2], &[2], &[1, 0]] {
                let n = axes.len();
                let mut out = vec![f64::NAN; 7 * n];
                tree.observe_batch(&commands, &scale, axes, &mut out);
                for (row, x) in commands.chunks(m).zip(out.chunks(n)) {
                    let q: Vec<f64> = row
                        .iter()
                        .zip(&scale)
                        .map(|(c, (mid, half))| mid + half * c)
                        .collect();
                    let p = tree.effector(&q);
                    for (a, &axis) in x.iter().zip(axes) {
                        assert!((a - p[axis]).abs() < 1e-12, "{a} vs {}", p[axis]);
                    }
                }
            }
        }
    }

    #[test]
    fn lanes_past_the_fast_sines_range_are_wides_bit_for_bit() {
        let tree = humanoid_tree();
        let scale = match normalising_scales(&tree) {
            Ok(scale) => scale,
            Err(e) => panic!("humanoid15 scales: {e}"),
        };
        let ordinary = |g: usize, a: usize| {
            f64x4::new(std::array::from_fn(|k| {
                ((g * 31 + a * 4 + k) as f64 * 0.37).sin()
            }))
        };
        let huge = |g: usize, a: usize| {
            let v = ordinary(g, a);
            let mut lanes = v.to_array();
            if (g, a) == (1, 3) {
                lanes[2] = 1e17;
            }
            f64x4::new(lanes)
        };
        // The four-lane sines, and the eight-lane ones where this CPU has them.
        for x8 in [None, Avx512::detect()] {
            // In range, the fast sine is wide's to the bit.
            let fast = tree.points_lanes::<2>(x8, &scale, ordinary);
            assert_eq!(
                bits(&fast),
                bits(&tree.points_exact::<2>(&scale, &ordinary))
            );
            // One huge command in one lane of one joint: every lane is wide's.
            let past = tree.points_lanes::<2>(x8, &scale, huge);
            assert_eq!(bits(&past), bits(&tree.points_exact::<2>(&scale, &huge)));
            assert_ne!(bits(&past), bits(&fast));
        }
    }

    fn bits(points: &[[f64x4; 3]]) -> Vec<[u64; 4]> {
        points
            .iter()
            .flatten()
            .map(|v| v.to_array().map(f64::to_bits))
            .collect()
    }
}
