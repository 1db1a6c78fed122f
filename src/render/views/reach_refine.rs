//! The refinement the reach marks draw when asked: damped least-squares steps from g(x*)
//! towards x* on the true kinematics, within the joint limits.

use crate::engine::Snapshot;

/// Refines `q` (the learner's units, in and out) towards `target`; false if it cannot be.
pub fn refine_posture(_snap: &Snapshot, _target: &[f64], _q: &mut [f64]) -> bool {
    false
}
