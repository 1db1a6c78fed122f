//! The planar chain of [`Arm::effector`] for one posture, its joints four at a time in SIMD
//! lanes: the partial angle sums as the scalar chain forms them, their sines and cosines by
//! [`super::sin_cos_x4`], the segments' terms summed per lane and the lanes at the end. The
//! sum's order and `wide`'s sine make it f(q) within a few units in the last place (tested),
//! not to the bit; it is for a learner that observes one posture at a time.
//!
//! [`Arm::effector`]: crate::engine::robot::arm::Arm::effector

use wide::f64x4;

use super::sin_cos_x4::{GuardedSinCos, exact_sin_cos};
use crate::engine::robot::arm::Arm;

impl Arm {
    /// The effector (x, y) of posture `q` in metres, the joints in lanes.
    pub(crate) fn effector_joint_lanes(&self, q: &[f64]) -> [f64; 2] {
        let mut fast = GuardedSinCos::default();
        let effector = self.joint_lanes_with(q, |v| fast.eval(v));
        if fast.all_in_range() {
            effector
        } else {
            self.joint_lanes_with(q, exact_sin_cos)
        }
    }

    #[inline(always)]
    fn joint_lanes_with(
        &self,
        q: &[f64],
        mut sin_cos: impl FnMut(f64x4) -> (f64x4, f64x4),
    ) -> [f64; 2] {
        let segments = self.segments_m();
        let (mut x, mut y) = (f64x4::ZERO, f64x4::ZERO);
        let mut angle = 0.0;
        for (q, l) in q.chunks(4).zip(segments.chunks(4)) {
            let (mut angles, mut lengths) = ([0.0; 4], [0.0; 4]);
            for (lane, (qi, li)) in q.iter().zip(l).enumerate() {
                angle += qi;
                angles[lane] = angle;
                lengths[lane] = *li;
            }
            let (s, c) = sin_cos(f64x4::new(angles));
            let l = f64x4::new(lengths);
            x = c.mul_add(l, x);
            y = s.mul_add(l, y);
        }
        [x.reduce_add(), y.reduce_add()]
    }
}

#[cfg(test)]
mod tests {
    use crate::engine::robot::arm::Arm;

    #[test]
    fn the_joint_lanes_give_the_effector_within_rounding() {
        for joints in [1, 2, 3, 4, 5, 7, 20, 50] {
            let arm = Arm::uniform(joints, 1.0);
            for t in 0..200 {
                let q: Vec<f64> = (0..joints)
                    .map(|i| ((t * 31 + i * 17) as f64 * 0.61).sin() * 2.5)
                    .collect();
                let [x, y] = arm.effector_joint_lanes(&q);
                let [ex, ey] = arm.effector(&q);
                assert!(
                    (x - ex).abs() < 1e-12 && (y - ey).abs() < 1e-12,
                    "m = {joints}"
                );
            }
        }
        let far = Arm::uniform(3, 1.0);
        let q = [1e17, 2.0, f64::NAN];
        let [x, _] = far.effector_joint_lanes(&q);
        assert!(x.is_nan(), "outside the fast range, wide's own sine");
        let q = [4e15, 0.5, -0.25];
        let ([x, y], [ex, ey]) = (far.effector_joint_lanes(&q), far.effector(&q));
        assert!(
            (x - ex).abs() < 1e-9 && (y - ey).abs() < 1e-9,
            "{x} {ex} {y} {ey}"
        );
    }
}
