//! One trial: a learner run for the configured epochs, evaluated along the way.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

pub use super::curve::{CurvePoint, TrialResult};
use crate::engine::{LearnedModel, Learner, StepOutcome};

use super::config::Config;
use super::learning::Learning;
use super::online_trial::run_online_trial;

/// Runs trial `trial` of `config`; `progress` is told how many epochs have passed since it was
/// last called.
pub fn run_trial(config: &Config, trial: usize, progress: &(dyn Fn(u64) + Sync)) -> TrialResult {
    run_trial_keeping_model(config, trial, progress).0
}

/// [`run_trial`], and the model the trial learned by its end, batch or online. `progress`
/// counts epochs, or samples online.
pub fn run_trial_keeping_model(
    config: &Config,
    trial: usize,
    progress: &(dyn Fn(u64) + Sync),
) -> (TrialResult, LearnedModel) {
    run_trial_until_cancelled(config, trial, progress, &NEVER_CANCELLED)
}

/// Never set: a trial that runs to its end.
static NEVER_CANCELLED: AtomicBool = AtomicBool::new(false);

/// [`run_trial_keeping_model`] that ends at the first evaluation after `cancel` is set, its
/// curve and model as they are by then.
pub fn run_trial_until_cancelled(
    config: &Config,
    trial: usize,
    progress: &(dyn Fn(u64) + Sync),
    cancel: &AtomicBool,
) -> (TrialResult, LearnedModel) {
    if config.learning == Learning::Online {
        return run_online_trial(config, trial, progress, cancel);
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
    while learner.epoch() < config.epochs && !cancel.load(Ordering::Relaxed) {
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
    (result, learner.model().clone())
}
