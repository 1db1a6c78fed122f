//! The inverse estimate as everything that asks it for postures sees it: g(x*) for a target,
//! whatever g is made of.
//!
//! The paper's estimate is a polynomial, g(x) = M·Φ(x) (eq. 15, [`InverseModel`]). The
//! performance error, the reached grid, snapshots and the reference epoch's commands ask for
//! g(x*) through [`InverseEstimate`] only, so another kind of estimate answers them as one more
//! implementation.

use crate::engine::learn::model::inverse::InverseModel;

/// g: X → Q, a posture for every target.
pub trait InverseEstimate: std::fmt::Debug + Send + Sync {
    /// n, the coordinates of a target x*.
    fn inputs(&self) -> usize;

    /// m, the joint values of a posture q.
    fn joints(&self) -> usize;

    /// q = g(x*) (m values, in learner units). `scratch` is working memory the estimate may
    /// size and reuse, so that a caller asking for many targets allocates once.
    fn estimate(&self, target: &[f64], scratch: &mut Vec<f64>, q: &mut [f64]);

    /// Whether every parameter is finite; a diverged estimate is not.
    fn is_finite(&self) -> bool;
}

impl InverseEstimate for InverseModel {
    fn inputs(&self) -> usize {
        self.features().inputs()
    }

    fn joints(&self) -> usize {
        InverseModel::joints(self)
    }

    /// M·Φ(x*), Φ computed into `scratch` (p values).
    fn estimate(&self, target: &[f64], scratch: &mut Vec<f64>, q: &mut [f64]) {
        let p = self.features().len();
        if scratch.len() < p {
            scratch.resize(p, 0.0);
        }
        self.eval(target, &mut scratch[..p], q);
    }

    fn is_finite(&self) -> bool {
        InverseModel::is_finite(self)
    }
}
