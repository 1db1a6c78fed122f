//! A robot's joint limits laid out for clamping every sample's command in the learner's loops,
//! four joints per vector.

use wide::f64x4;

use super::joint_space::clamp_value;
use super::kinematics::Robot;

/// [`clamp_value`] lane by lane.
#[inline(always)]
fn clamp_lanes(v: f64x4, lo: f64x4, hi: f64x4) -> f64x4 {
    let v = v.simd_lt(lo).select(lo, v);
    v.simd_gt(hi).select(hi, v)
}

/// Per-joint lower and upper limits as two arrays, for clamping every sample's command: the
/// same result as [`clamp_to`](super::joint_space::clamp_to), four joints per vector. `pub`
/// because the learner's epoch setup, itself `pub`, holds one.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ClampLimits {
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// The same, four joints per vector (whole groups of four only).
    lo4: Vec<f64x4>,
    hi4: Vec<f64x4>,
}

impl ClampLimits {
    /// The limits `robot` clamps to, or `None` when it clamps nothing.
    pub(crate) fn of(robot: &Robot) -> Option<ClampLimits> {
        let bounds: Vec<(f64, f64)> = match robot {
            Robot::Planar(arm) => {
                let limits = arm.limits()?;
                vec![(limits.min_rad, limits.max_rad); arm.joints()]
            }
            Robot::Tree(t) => t.space.bounds().to_vec(),
        };
        let lo: Vec<f64> = bounds.iter().map(|b| b.0).collect();
        let hi: Vec<f64> = bounds.iter().map(|b| b.1).collect();
        let vectors = |v: &[f64]| {
            v.as_chunks::<4>()
                .0
                .iter()
                .map(|c| f64x4::new(*c))
                .collect()
        };
        Some(ClampLimits {
            lo4: vectors(&lo),
            hi4: vectors(&hi),
            lo,
            hi,
        })
    }

    #[inline]
    pub(crate) fn clamp(&self, q: &mut [f64]) {
        let (q4, _) = q.as_chunks_mut::<4>();
        for (c, q) in q4.iter_mut().enumerate() {
            *q = self.clamp4(c, f64x4::new(*q)).to_array();
        }
        let m = q.len();
        for (i, qi) in q.iter_mut().enumerate().skip(m - m % 4) {
            *qi = self.clamp_one(i, *qi);
        }
    }

    /// Joints 4c..4c + 4 clamped.
    #[inline(always)]
    fn clamp4(&self, c: usize, v: f64x4) -> f64x4 {
        clamp_lanes(v, self.lo4[c], self.hi4[c])
    }

    /// Each joint's (lower, upper) limit, in joint order.
    pub(crate) fn bounds(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.lo.iter().copied().zip(self.hi.iter().copied())
    }

    /// Four values clamped to (lower, upper) of one joint, as from [`ClampLimits::bounds`].
    #[inline(always)]
    pub(crate) fn clamp_to_lanes(v: f64x4, (lo, hi): (f64, f64)) -> f64x4 {
        clamp_lanes(v, f64x4::splat(lo), f64x4::splat(hi))
    }

    /// Joint i clamped.
    #[inline(always)]
    fn clamp_one(&self, i: usize, v: f64) -> f64 {
        clamp_value(v, self.lo[i], self.hi[i])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::robot::arm::{Arm, JointLimits};

    #[test]
    fn vector_clamp_is_the_scalar_clamp_nan_included() {
        let limits = Arm::uniform(7, 0.1).with_limits(Some(JointLimits {
            min_rad: -0.5,
            max_rad: 0.25,
        }));
        let clamp = ClampLimits::of(&Robot::Planar(limits)).expect("the arm has limits");
        let q = [-3.0, -0.5, 0.1, f64::NAN, 0.25, 9.0, -0.0];
        let mut vector = q;
        clamp.clamp(&mut vector);
        for (v, qi) in vector.iter().zip(q) {
            assert_eq!(v.to_bits(), qi.clamp(-0.5, 0.25).to_bits(), "{qi}");
        }
        assert_eq!(ClampLimits::of(&Robot::Planar(Arm::uniform(3, 0.1))), None);
    }
}
