//! Runs a config's trials in parallel and writes `config.toml`, `curves.csv`, each trial's model
//! file and `summary.json`.

use std::sync::atomic::AtomicBool;
use std::time::Instant;

use super::budget::trials_at_once;
use super::config::Config;
use super::learning::Learning;
use super::output::{Summary, curves_csv};
use super::output_dir::OutputDir;
use super::output_files::{RUN_FILES, trial_model_file};
use super::trial::{TrialResult, run_trial_until_cancelled};
use super::waves::map_in_waves;
use crate::engine::LearnedModel;
use crate::ik::{IkModel, ModelError};

pub struct RunResult {
    pub trials: Vec<TrialResult>,
    pub summary: Summary,
    /// The model each trial learned by its end (batch or online), in trial order.
    pub models: Vec<LearnedModel>,
}

/// Every trial of `config`, in trial order whatever the thread count (each trial has its own
/// random stream), as many at once as the epoch budget allows. `progress` receives epochs completed, from any thread.
pub fn run_trials(config: &Config, progress: &(dyn Fn(u64) + Sync)) -> RunResult {
    run_trials_with(config, config.reachable_share(), progress)
}

/// [`run_trials`] for a caller that already knows `config.reachable_share()`, which the summary
/// gives.
pub fn run_trials_with(
    config: &Config,
    reachable_share: Option<f64>,
    progress: &(dyn Fn(u64) + Sync),
) -> RunResult {
    let never = AtomicBool::new(false);
    run_trials_until_cancelled(config, reachable_share, progress, &never)
}

/// [`run_trials_with`] for a caller that may stop it: once `cancel` is set every trial ends at
/// its next evaluation, and trials not yet begun end at epoch 0. The result is then the
/// trials as far as they got; `cancel` says whether it was set.
pub fn run_trials_until_cancelled(
    config: &Config,
    reachable_share: Option<f64>,
    progress: &(dyn Fn(u64) + Sync),
    cancel: &AtomicBool,
) -> RunResult {
    let start = Instant::now();
    let trials: Vec<usize> = (0..config.trials).collect();
    let at_once = trials_at_once(config.epoch_values());
    let (trials, models): (Vec<TrialResult>, Vec<LearnedModel>) =
        map_in_waves(&trials, at_once, |&trial| {
            run_trial_until_cancelled(config, trial, progress, cancel)
        })
        .into_iter()
        .unzip();
    let mut summary = Summary::new(
        &trials,
        config.trial_length(),
        start.elapsed().as_secs_f64(),
    )
    .with_reachable_share(reachable_share);
    if config.learning == Learning::Online {
        let stop = config.stop.unwrap_or_default();
        let reasons = trials
            .iter()
            .map(|t| stop.reason(t, config.trial_length()))
            .collect();
        summary = summary.online(config.trial_length(), reasons);
    }
    RunResult {
        trials,
        summary,
        models,
    }
}

/// Writes the run's files (`RUN_FILES`, and `model-trial-K.json` for each trial that did not
/// diverge) into `out`, each atomically, as one group: if one cannot be written, those already
/// written are removed again. An earlier run's model files go, so none of a trial this run
/// does not have survives. A model larger than a model file may be (a local linear map of
/// too many prototypes) is left out rather than the run lost: what is returned says which.
pub fn write_run(
    out: &OutputDir,
    config: &Config,
    result: &RunResult,
) -> std::io::Result<Vec<String>> {
    let (mut models, mut left_out) = (Vec::new(), Vec::new());
    for (trial, model) in result.trials.iter().zip(&result.models) {
        if trial.diverged_at.is_some() {
            continue;
        }
        // Epochs, or samples online: what the curve counts.
        let learned_for = trial.curve.last().map_or(0, |p| p.epoch);
        let json = IkModel::from_learned(config, model, trial.trial, learned_for)
            .and_then(|file| file.to_json());
        match json {
            Ok(json) => models.push((trial_model_file(trial.trial), json)),
            Err(ModelError::TooLarge(reason)) => left_out.push(format!(
                "{} is not written: {reason}",
                trial_model_file(trial.trial)
            )),
            Err(e) => return Err(std::io::Error::other(e)),
        }
    }
    let mut replaced = out.earlier_output()?;
    replaced.extend(RUN_FILES.iter().map(|name| name.to_string()));
    replaced.extend(models.iter().map(|(name, _)| name.clone()));
    let mut group = out.begin(&replaced.iter().map(String::as_str).collect::<Vec<_>>())?;
    let [config_file, curves_file, summary_file] = RUN_FILES;
    group.write(config_file, config.to_toml().as_bytes())?;
    group.write(curves_file, curves_csv(&result.trials).as_bytes())?;
    for (name, json) in &models {
        group.write(name, json.as_bytes())?;
    }
    let json = serde_json::to_string_pretty(&result.summary).map_err(std::io::Error::other)?;
    group.write(summary_file, json.as_bytes())?;
    group.finish();
    Ok(left_out)
}
