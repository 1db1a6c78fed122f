//! One trial: a learner run for the configured epochs, evaluated along the way.

use std::time::Instant;

use crate::engine::{LearnedModel, Learner, PerformanceError, StepOutcome};

use super::config::Config;
use super::learning::Learning;
use super::online_trial::run_online_trial;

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

/// Runs trial `trial` of `config`; `progress` is told how many epochs have passed since it was
/// last called.
pub fn run_trial(config: &Config, trial: usize, progress: &(dyn Fn(u64) + Sync)) -> TrialResult {
    run_trial_keeping_model(config, trial, progress).0
}

/// [`run_trial`], and the model the trial learned by its end (none online: the model format
/// has no local linear map yet). `progress` counts epochs, or samples online.
pub fn run_trial_keeping_model(
    config: &Config,
    trial: usize,
    progress: &(dyn Fn(u64) + Sync),
) -> (TrialResult, Option<LearnedModel>) {
    if config.learning == Learning::Online {
        return (run_online_trial(config, trial, progress), None);
    }
    let start = Instant::now();
    let mut learner =
        Learner::new(config.learner_params(), config.seed, trial as u64).without_samples();
    let epoch_samples = config.epoch_samples();
    let mut curve = vec![CurvePoint {
        epoch: 0,
        samples: 0,
        error: learner.error(),
        elapsed_secs: start.elapsed().as_secs_f64(),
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
            samples: learner.epoch() * epoch_samples,
            error,
            elapsed_secs: start.elapsed().as_secs_f64(),
        });
    }
    let result = TrialResult {
        trial,
        curve,
        diverged_at,
    };
    (result, Some(learner.model().clone()))
}
