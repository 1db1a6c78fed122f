//! Runs a config's trials in parallel and writes `config.toml`, `curves.csv`, `summary.json`.

use std::time::Instant;

use rayon::prelude::*;

use super::config::Config;
use super::output::{Summary, curves_csv};
use super::output_dir::OutputDir;
use super::output_files::RUN_FILES;
use super::trial::{TrialResult, run_trial};

pub struct RunResult {
    pub trials: Vec<TrialResult>,
    pub summary: Summary,
}

/// Every trial of `config`, in trial order whatever the thread count (each trial has its own
/// random stream). `progress` receives epochs completed, from any thread.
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
    let start = Instant::now();
    let trials: Vec<TrialResult> = (0..config.trials)
        .into_par_iter()
        .map(|trial| run_trial(config, trial, progress))
        .collect();
    let summary = Summary::new(&trials, config.epochs, start.elapsed().as_secs_f64())
        .with_reachable_share(reachable_share);
    RunResult { trials, summary }
}

/// Writes the run's files (`RUN_FILES`) into `out`, each atomically, as one group: if one
/// cannot be written, those already written are removed again.
pub fn write_run(out: &OutputDir, config: &Config, result: &RunResult) -> std::io::Result<()> {
    let mut group = out.begin(&RUN_FILES)?;
    let [config_file, curves_file, summary_file] = RUN_FILES;
    group.write(config_file, config.to_toml().as_bytes())?;
    group.write(curves_file, curves_csv(&result.trials).as_bytes())?;
    let json = serde_json::to_string_pretty(&result.summary).map_err(std::io::Error::other)?;
    group.write(summary_file, json.as_bytes())?;
    group.finish();
    Ok(())
}
