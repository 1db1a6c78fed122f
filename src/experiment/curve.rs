//! A trial's learning curve: its errors at each evaluation, and where it diverged.

use crate::engine::PerformanceError;

/// The performance error at one epoch (online: at one sample, `epoch` counting samples too).
#[derive(Clone, Copy, Debug)]
pub struct CurvePoint {
    pub epoch: u64,
    /// The samples learned from by then: epochs × an epoch's samples in batch learning.
    pub samples: u64,
    pub error: PerformanceError,
    /// The trial's own time from its start to this evaluation (evaluations included).
    pub elapsed_secs: f64,
}

/// Equal results are equal whatever the time they took: the time is a measurement of the
/// machine, the rest is determined by the config and seed.
impl PartialEq for CurvePoint {
    fn eq(&self, other: &Self) -> bool {
        self.epoch == other.epoch && self.samples == other.samples && self.error == other.error
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct TrialResult {
    pub trial: usize,
    /// Errors at epoch 0, every `eval_every` epochs and the last epoch.
    pub curve: Vec<CurvePoint>,
    /// The epoch at which the model became non-finite; the curve ends before it.
    pub diverged_at: Option<u64>,
}

impl TrialResult {
    /// The error after the last epoch, unless the trial diverged.
    pub fn final_error(&self) -> Option<PerformanceError> {
        match self.diverged_at {
            Some(_) => None,
            None => self.curve.last().map(|p| p.error),
        }
    }
}
