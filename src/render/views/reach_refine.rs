//! The refinement the reach marks draw when asked: damped least-squares steps from g(x*)
//! towards x* on the true kinematics, within the joint limits (`ik::refine`).

use crate::engine::Snapshot;
use crate::ik::{RefineOptions, refine};

/// Refines `q` (the learner's units, in and out) towards `target`; false if it cannot be.
pub fn refine_posture(snap: &Snapshot, target: &[f64], q: &mut [f64]) -> bool {
    let params = &snap.params;
    refine(
        &params.robot,
        params.observation,
        target,
        q,
        &RefineOptions::default(),
    );
    q.iter().all(|v| v.is_finite())
}
