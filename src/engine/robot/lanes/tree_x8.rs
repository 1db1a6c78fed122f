//! The forward kinematics of [`KinematicTree::points_x4`] with the sines of two groups of four
//! samples in one eight-lane evaluation, where the CPU has AVX-512: the same operations on
//! every lane in the same order, so the same bits.

use wide::f64x4;

use super::sin_cos_x8::Guarded8;
use crate::engine::avx512::Avx512;
use crate::engine::robot::tree::kinematic_tree::KinematicTree;

impl KinematicTree {
    /// [`KinematicTree::points_x4`] with groups 2k and 2k + 1's sines in one eight-lane
    /// evaluation (a lone last group fills both halves). `None` where a lane fell outside the
    /// fast sine's range.
    #[target_feature(enable = "avx512f")]
    pub(crate) fn points_by_pairs<const G: usize>(
        &self,
        proof: Avx512,
        scale: &[(f64, f64)],
        command: &impl Fn(usize, usize) -> f64x4,
    ) -> Option<[[f64x4; 3]; G]> {
        let mut fast = Guarded8::new(proof);
        let p = self.points_with(scale, command, |v: [f64x4; G]| {
            let mut out = [(f64x4::ZERO, f64x4::ZERO); G];
            for (out, v) in out.chunks_mut(2).zip(v.chunks(2)) {
                let (first, second) = fast.eval_pair(v[0], *v.last().unwrap_or(&v[0]));
                out[0] = first;
                if let Some(slot) = out.get_mut(1) {
                    *slot = second;
                }
            }
            out
        });
        fast.all_in_range().then_some(p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::robot::test_robots::humanoid_tree;
    use crate::engine::robot::urdf::load::normalising_scales;

    fn bits(points: &[[f64x4; 3]]) -> Vec<[u64; 4]> {
        points
            .iter()
            .flatten()
            .map(|v| v.to_array().map(f64::to_bits))
            .collect()
    }

    /// [`KinematicTree::points_by_pairs`] as the batch runs it: `wide`'s sine where it fails.
    fn points_x8<const G: usize>(
        tree: &KinematicTree,
        x8: Avx512,
        scale: &[(f64, f64)],
        command: impl Fn(usize, usize) -> f64x4,
    ) -> [[f64x4; 3]; G] {
        // SAFETY: `x8` exists only where the CPU runs AVX-512F.
        unsafe { tree.points_by_pairs::<G>(x8, scale, &command) }
            .unwrap_or_else(|| tree.points_exact::<G>(scale, &command))
    }

    #[test]
    fn eight_lane_sines_give_the_four_lane_bits() {
        let Some(x8) = Avx512::detect() else {
            eprintln!("this CPU has no AVX-512: the eight-lane tree is not exercised");
            return;
        };
        let tree = humanoid_tree();
        let scale = match normalising_scales(&tree) {
            Ok(scale) => scale,
            Err(e) => panic!("humanoid15 scales: {e}"),
        };
        for seed in 0..200u64 {
            // Commands of growing size; the last seeds put lanes past the fast sine's range.
            let size = if seed < 190 {
                0.5 + seed as f64 * 0.05
            } else {
                1e16
            };
            let command = |g: usize, a: usize| {
                f64x4::new(std::array::from_fn(|k| {
                    size * ((seed as usize * 97 + g * 31 + a * 4 + k) as f64 * 0.73).sin()
                }))
            };
            assert_eq!(
                bits(&tree.points_x4::<2>(&scale, command)),
                bits(&points_x8::<2>(&tree, x8, &scale, command)),
                "two groups, seed {seed}"
            );
            assert_eq!(
                bits(&tree.points_x4::<1>(&scale, command)),
                bits(&points_x8::<1>(&tree, x8, &scale, command)),
                "one group, seed {seed}"
            );
        }
    }
}
