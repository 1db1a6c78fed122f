//! The planar chain of [`Arm::effector`] on four samples at once, one per lane, with the fast
//! sine of [`super::sin_cos_x4`]: the same terms summed in the same order, each product added
//! unrounded (a fused multiply-add), so the results are f(q) to within a few units in the last
//! place of the arm's length (tested below), not its bits.

use wide::f64x4;

use super::sin_cos_x4::{GuardedSinCos, exact_sin_cos};
use crate::engine::robot::arm::Arm;
use crate::engine::robot::task::Observation;

impl Arm {
    /// Observes groups of four samples held in lanes, a group at a time: `q` holds m vectors
    /// per group (joint i's four angles), `out` receives n vectors per group.
    pub(crate) fn observe_lanes_x4(
        &self,
        observation: Observation,
        q: &[f64x4],
        out: &mut [f64x4],
    ) {
        let (m, n) = (self.joints(), observation.dims());
        for (q, out) in q.chunks_exact(m).zip(out.chunks_exact_mut(n)) {
            write_effector(observation, self.chain_x4(|i| q[i]), out);
        }
    }

    /// The effector (x, y) of four samples, joint i's angles given by `angles(i)`, with the
    /// fast four-lane sines, or `wide`'s where a lane fell outside their range.
    ///
    /// (The bounds check of `angles(i)` also keeps the compiler from loading the sine's
    /// constants into registers before the loop, which it would then spill: without it the
    /// loop takes more instructions, not fewer.)
    #[inline(always)]
    pub(crate) fn chain_x4(&self, angles: impl Fn(usize) -> f64x4) -> (f64x4, f64x4) {
        let mut fast = GuardedSinCos::default();
        let effector = self.chain_with(&angles, |angle| fast.eval(angle));
        if fast.all_in_range() {
            effector
        } else {
            self.chain_exact(&angles)
        }
    }

    /// The chain again with `wide`'s own sine, for angles past the fast path's range.
    #[cold]
    #[inline(never)]
    pub(crate) fn chain_exact(&self, angles: &dyn Fn(usize) -> f64x4) -> (f64x4, f64x4) {
        self.chain_with(angles, exact_sin_cos)
    }

    #[inline(always)]
    fn chain_with(
        &self,
        angles: impl Fn(usize) -> f64x4,
        mut sin_cos: impl FnMut(f64x4) -> (f64x4, f64x4),
    ) -> (f64x4, f64x4) {
        let mut angle = f64x4::ZERO;
        let (mut x, mut y) = (f64x4::ZERO, f64x4::ZERO);
        for (i, &li) in self.segments_m().iter().enumerate() {
            angle += angles(i);
            let (s, c) = sin_cos(angle);
            let li = f64x4::splat(li);
            x = c.mul_add(li, x);
            y = s.mul_add(li, y);
        }
        (x, y)
    }
}

/// A group's effector (x, y lanes) written as the n vectors of the observed coordinates. The
/// two planar tasks are written directly, the others through a match, where indexing an array
/// of x, y and 0 by the axis would put them in memory first, for every group.
#[inline(always)]
pub(crate) fn write_effector(observation: Observation, (x, y): (f64x4, f64x4), out: &mut [f64x4]) {
    match (observation, out) {
        (Observation::PLANAR_POSITION, [out_x, out_y]) => (*out_x, *out_y) = (x, y),
        (Observation::PLANAR_HEIGHT, [out_y]) => *out_y = y,
        (_, out) => {
            for (slot, &axis) in out.iter_mut().zip(observation.axes()) {
                *slot = match axis {
                    0 => x,
                    1 => y,
                    _ => f64x4::ZERO,
                };
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// Each lane against [`Arm::effector`]: the fused multiply-adds and `wide`'s sine round
    /// differently from the scalar sum, by at most a few units in the last place per joint.
    #[test]
    fn four_lanes_are_the_scalar_chain_within_rounding() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        for joints in [1, 2, 3, 7, 50] {
            let arm = Arm::with_segments((0..joints).map(|i| 0.1 + 0.03 * i as f64).collect());
            let tolerance_m = 4.0 * joints as f64 * f64::EPSILON * arm.length_m();
            for scale in [0.5, 3.0, 40.0] {
                for _ in 0..200 {
                    let q: Vec<f64x4> = (0..joints)
                        .map(|_| {
                            f64x4::new(std::array::from_fn(|_| rng.random_range(-scale..scale)))
                        })
                        .collect();
                    for (x, y) in [arm.chain_x4(|i| q[i]), arm.chain_exact(&|i| q[i])] {
                        for k in 0..4 {
                            let lane: Vec<f64> = q.iter().map(|v| v.to_array()[k]).collect();
                            let [want_x, want_y] = arm.effector(&lane);
                            let (got_x, got_y) = (x.to_array()[k], y.to_array()[k]);
                            assert!(
                                (got_x - want_x).abs() <= tolerance_m
                                    && (got_y - want_y).abs() <= tolerance_m,
                                "{joints} joints, lane {k}: ({got_x}, {got_y}) vs \
                                 ({want_x}, {want_y})"
                            );
                        }
                    }
                }
            }
        }
    }
}
