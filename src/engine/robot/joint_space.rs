//! The units the learner sees a robot's joints in, and the clamp of commands to their limits.
//!
//! The learner never sees radians of a tree robot: its joints are normalised, q = mid + q_n·half
//! with q_n ∈ [−1, 1] spanning each joint's limits (the paper's IV-D), so R, the home posture
//! and joint noise mean the same for every joint. Commands are clamped to the limits before they
//! are executed, and the executed (clamped) posture is what is observed, weighted and learned
//! from: a perturbation that pushes a joint into its limit yields a smaller Δq, and eq. (10)
//! rates the motion the joints really made.

/// How the learner's joint values map to the robot's: physical q_i = mid_i + half_i·q_learner,
/// and the interval commands are clamped to, in learner units.
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpace {
    scale: Vec<(f64, f64)>,
    bounds: Vec<(f64, f64)>,
    normalised: bool,
}

impl JointSpace {
    /// Normalised joints: every joint needs finite limits lo < hi.
    pub fn normalised(limits: &[(f64, f64)]) -> Self {
        Self {
            scale: limits
                .iter()
                .map(|&(lo, hi)| (0.5 * (lo + hi), 0.5 * (hi - lo)))
                .collect(),
            bounds: vec![(-1.0, 1.0); limits.len()],
            normalised: true,
        }
    }

    /// Physical units; joints without limits are not clamped.
    pub fn physical(limits: &[Option<(f64, f64)>]) -> Self {
        Self {
            scale: vec![(0.0, 1.0); limits.len()],
            bounds: limits
                .iter()
                .map(|l| l.unwrap_or((f64::NEG_INFINITY, f64::INFINITY)))
                .collect(),
            normalised: false,
        }
    }

    /// Whether the learner sees normalised joint values in [−1, 1] rather than physical ones.
    pub fn is_normalised(&self) -> bool {
        self.normalised
    }

    /// (mid, half) per joint.
    pub fn scale(&self) -> &[(f64, f64)] {
        &self.scale
    }

    /// Where commands are clamped to, per joint, in learner units.
    pub fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }

    /// The interval motor babbling draws joint `i` from, in learner units: its limits, and
    /// −π or π on a side without one.
    pub fn motor_range(&self, i: usize) -> (f64, f64) {
        let (lo, hi) = self.bounds[i];
        let finite = |v: f64, fallback: f64| if v.is_finite() { v } else { fallback };
        (
            finite(lo, -std::f64::consts::PI),
            finite(hi, std::f64::consts::PI),
        )
    }

    /// The robot's joint values (radians, or metres for prismatic joints) for the learner's
    /// values `q`: mid + half·q per joint.
    pub fn to_physical(&self, q: &[f64]) -> Vec<f64> {
        q.iter()
            .zip(&self.scale)
            .map(|(v, (mid, half))| mid + half * v)
            .collect()
    }

    /// The learner's joint values for the robot's values `q`: (q − mid) / half per joint, the
    /// inverse of [`to_physical`](Self::to_physical).
    pub fn to_learner(&self, q: &[f64]) -> Vec<f64> {
        q.iter()
            .zip(&self.scale)
            .map(|(v, (mid, half))| (v - mid) / half)
            .collect()
    }
}

/// Clamps each joint value to its (lo, hi), which must have lo ≤ hi (as [`JointSpace`]'s do).
#[inline]
pub(crate) fn clamp_to(q: &mut [f64], bounds: &[(f64, f64)]) {
    for (qi, (lo, hi)) in q.iter_mut().zip(bounds) {
        *qi = clamp_value(*qi, *lo, *hi);
    }
}

/// `f64::clamp` (NaN stays NaN) without its check that lo ≤ hi, which the callers' bounds
/// satisfy, so that loops of it run as vectors.
#[inline(always)]
pub(crate) fn clamp_value(v: f64, lo: f64, hi: f64) -> f64 {
    let mut v = v;
    if v < lo {
        v = lo;
    }
    if v > hi {
        v = hi;
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalised_joints_span_the_limits() {
        let space = JointSpace::normalised(&[(-1.0, 3.0), (0.0, 0.5)]);
        assert_eq!(space.to_physical(&[-1.0, 1.0]), vec![-1.0, 0.5]);
        assert_eq!(space.to_physical(&[0.0, 0.0]), vec![1.0, 0.25]);
        assert_eq!(space.to_learner(&[3.0, 0.0]), vec![1.0, -1.0]);
        assert_eq!(space.bounds(), &[(-1.0, 1.0), (-1.0, 1.0)]);
    }
}
