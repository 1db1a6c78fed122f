//! The planar chain of [`Arm::chain_x4`] on eight lanes, where the CPU has AVX-512: the same
//! operations on every lane in the same order, so the same bits, twice as wide.
//!
//! One group of four samples goes through [`Arm::chain_by_pairs`], two joints per eight-lane
//! sine (both halves for an odd chain's last joint). Two groups go through
//! [`Arm::observe_lanes_x8`]: one group's angles in the low half of a 512-bit register, the next
//! group's in the high half, so each joint is one eight-lane sine and two eight-lane
//! multiply-adds for both groups.

use std::arch::x86_64::*;

use wide::f64x4;

use super::arm_x4::write_effector;
use super::sin_cos_x8::{Guarded8, halves, join};
use crate::engine::avx512::Avx512;
use crate::engine::robot::arm::Arm;
use crate::engine::robot::task::Observation;

impl Arm {
    /// [`Arm::chain_x4`] with the sines and cosines of two joints at a time in one eight-lane
    /// evaluation: the same operations on every lane, so the same bits. `None` where a lane
    /// fell outside the fast sine's range.
    #[target_feature(enable = "avx512f")]
    pub(crate) fn chain_by_pairs(
        &self,
        proof: Avx512,
        angles: &impl Fn(usize) -> f64x4,
    ) -> Option<(f64x4, f64x4)> {
        let mut fast = Guarded8::new(proof);
        let mut angle = f64x4::ZERO;
        let (mut x, mut y) = (f64x4::ZERO, f64x4::ZERO);
        let pairs = self.segments_m().chunks_exact(2);
        let last = pairs.remainder().first();
        for (p, pair) in pairs.enumerate() {
            let first = angle + angles(2 * p);
            angle = first + angles(2 * p + 1);
            let ((s0, c0), (s1, c1)) = fast.eval_pair(first, angle);
            let (l0, l1) = (f64x4::splat(pair[0]), f64x4::splat(pair[1]));
            x = c0.mul_add(l0, x);
            y = s0.mul_add(l0, y);
            x = c1.mul_add(l1, x);
            y = s1.mul_add(l1, y);
        }
        if let Some(&l) = last {
            angle += angles(self.segments_m().len() - 1);
            let ((s, c), _) = fast.eval_pair(angle, angle);
            let l = f64x4::splat(l);
            x = c.mul_add(l, x);
            y = s.mul_add(l, y);
        }
        fast.all_in_range().then_some((x, y))
    }

    /// [`Arm::observe_lanes`] with the groups paired; an odd last group goes through
    /// [`Arm::chain_by_pairs`]. A pair with a lane past the fast sine's range is computed again
    /// with `wide`'s sine, whose bits the fast one's are wherever it is in range.
    ///
    /// # Safety
    /// Only where the CPU runs AVX-512F, as `proof` shows.
    #[target_feature(enable = "avx512f")]
    pub(crate) fn observe_lanes_x8(
        &self,
        proof: Avx512,
        observation: Observation,
        q: &[f64x4],
        out: &mut [f64x4],
    ) {
        let (m, n) = (self.joints(), observation.dims());
        let groups = (q.len() / m).min(out.len() / n);
        let (q, out) = (&q[..groups * m], &mut out[..groups * n]);
        let mut fast = Guarded8::new(proof);
        let mut q_pairs = q.chunks_exact(2 * m);
        let mut out_pairs = out.chunks_exact_mut(2 * n);
        for (q, out) in (&mut q_pairs).zip(&mut out_pairs) {
            let (q_first, q_second) = q.split_at(m);
            let (x, y) = self.chain_two(&mut fast, q_first, q_second);
            let (out_first, out_second) = out.split_at_mut(n);
            if fast.take_all_in_range() {
                let ((x_first, x_second), (y_first, y_second)) = (halves(x), halves(y));
                write_effector(observation, (x_first, y_first), out_first);
                write_effector(observation, (x_second, y_second), out_second);
            } else {
                write_effector(observation, self.chain_exact(&|i| q_first[i]), out_first);
                write_effector(observation, self.chain_exact(&|i| q_second[i]), out_second);
            }
        }
        let (q, out) = (q_pairs.remainder(), out_pairs.into_remainder());
        for (q, out) in q.chunks_exact(m).zip(out.chunks_exact_mut(n)) {
            let effector = self
                .chain_by_pairs(proof, &|i| q[i])
                .unwrap_or_else(|| self.chain_exact(&|i| q[i]));
            write_effector(observation, effector, out);
        }
    }

    /// The effectors (x, y) of two groups, joint i's angles `first[i]` in lanes 0–3 and
    /// `second[i]` in lanes 4–7; the range of every lane is kept in `fast`.
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn chain_two(
        &self,
        fast: &mut Guarded8,
        first: &[f64x4],
        second: &[f64x4],
    ) -> (__m512d, __m512d) {
        let mut angle = _mm512_setzero_pd();
        let (mut x, mut y) = (angle, angle);
        for ((&length_m, &a), &b) in self.segments_m().iter().zip(first).zip(second) {
            angle = _mm512_add_pd(angle, join(a, b));
            let (sin, cos) = fast.eval(angle);
            let length_m = _mm512_set1_pd(length_m);
            x = _mm512_fmadd_pd(cos, length_m, x);
            y = _mm512_fmadd_pd(sin, length_m, y);
        }
        (x, y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn bits(lanes: &[f64x4]) -> Vec<[u64; 4]> {
        lanes
            .iter()
            .map(|v| v.to_array().map(f64::to_bits))
            .collect()
    }

    #[test]
    fn eight_lane_sines_give_the_four_lane_bits() {
        let Some(x8) = Avx512::detect() else {
            eprintln!("this CPU has no AVX-512: the eight-lane chain is not exercised");
            return;
        };
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        // Odd and even chains; the last scale puts some loops past the fast sine's range.
        for joints in [1, 2, 3, 4, 7, 50] {
            let arm = Arm::with_segments((0..joints).map(|i| 0.1 + 0.03 * i as f64).collect());
            for scale in [0.5, 3.0, 40.0, 1e15] {
                for _ in 0..200 {
                    let q: Vec<f64x4> = (0..joints)
                        .map(|_| {
                            f64x4::new(std::array::from_fn(|_| rng.random_range(-scale..scale)))
                        })
                        .collect();
                    let four = arm.chain_x4(|i| q[i]);
                    // SAFETY: `x8` exists only where the CPU runs AVX-512F.
                    let eight = unsafe { arm.chain_by_pairs(x8, &|i| q[i]) }
                        .unwrap_or_else(|| arm.chain_exact(&|i| q[i]));
                    assert_eq!(
                        bits(&[four.0, four.1]),
                        bits(&[eight.0, eight.1]),
                        "{joints} joints, angles up to {scale}"
                    );
                }
            }
        }
    }

    #[test]
    fn paired_groups_give_the_four_lane_bits() {
        let Some(proof) = Avx512::detect() else {
            eprintln!("this CPU has no AVX-512: the paired groups are not exercised");
            return;
        };
        let mut rng = ChaCha8Rng::seed_from_u64(8);
        for joints in [1, 2, 3, 4, 7, 50] {
            let arm = Arm::with_segments((0..joints).map(|i| 0.2 + 0.05 * i as f64).collect());
            // Odd and even numbers of groups; the last scale puts some groups past the fast
            // sine's range, and one group is sent past it on its own below.
            for groups in 1..=5 {
                for scale in [0.5, 3.0, 1e15] {
                    let mut q: Vec<f64x4> = (0..groups * joints)
                        .map(|_| {
                            f64x4::new(std::array::from_fn(|_| rng.random_range(-scale..scale)))
                        })
                        .collect();
                    if scale == 3.0 && groups > 1 {
                        // One lane of the second group only.
                        q[joints] = f64x4::new([0.1, 4e15, -0.2, 0.3]);
                    }
                    for observation in [
                        Observation::PLANAR_HEIGHT,
                        Observation::PLANAR_POSITION,
                        Observation::SPATIAL,
                    ] {
                        let n = observation.dims();
                        let (mut eight, mut four) =
                            (vec![f64x4::ZERO; groups * n], vec![f64x4::ZERO; groups * n]);
                        // SAFETY: `proof` exists only where the CPU runs AVX-512F.
                        unsafe { arm.observe_lanes_x8(proof, observation, &q, &mut eight) };
                        arm.observe_lanes_x4(observation, &q, &mut four);
                        assert_eq!(
                            bits(&eight),
                            bits(&four),
                            "{joints} joints, {groups} groups, angles up to {scale}, {n} axes"
                        );
                    }
                }
            }
        }
    }
}
