//! One trial: a learner run for the configured epochs, evaluated along the way.

use crate::engine::{Learner, PerformanceError, StepOutcome};

use super::config::Config;

/// The performance error at one epoch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurvePoint {
    pub epoch: u64,
    pub error: PerformanceError,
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

/// Runs trial `trial` of `config`; `progress` is told how many epochs have passed since it was
/// last called.
pub fn run_trial(config: &Config, trial: usize, progress: &(dyn Fn(u64) + Sync)) -> TrialResult {
    let mut learner = Learner::new(config.learner_params(), config.seed, trial as u64);
    let mut curve = vec![CurvePoint {
        epoch: 0,
        error: learner.error(),
    }];
    let mut diverged_at = None;
    while learner.epoch() < config.epochs {
        let chunk = config.eval_every.min(config.epochs - learner.epoch());
        let outcome = learner.run(chunk);
        progress(chunk);
        let error = learner.error();
        if outcome == StepOutcome::Diverged || !error.is_finite() {
            diverged_at = Some(learner.diverged_at().unwrap_or(learner.epoch()));
            progress(config.epochs - learner.epoch().min(config.epochs));
            break;
        }
        curve.push(CurvePoint {
            epoch: learner.epoch(),
            error,
        });
    }
    TrialResult {
        trial,
        curve,
        diverged_at,
    }
}
