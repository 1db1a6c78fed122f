//! `babble sweep --shard I/N` and the merge of a sweep's shards (see `shard` for the rules).

use std::collections::BTreeMap;
use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::error::ConfigError;
use super::output_dir::OutputDir;
use super::shard::{
    Manifest, MergeError, Part, ShardError, ShardSpec, TrialRecord, assign, write_shard,
};
use super::shard_slices::{PlannedTrial, PlannedUnit, check_slices};
use super::sweep::{Sweep, SweepRun};

/// The run name of a sweep's trials in a shard.
const RUN: &str = "sweep";

/// What `babble sweep` was asked: enough for the merge to rebuild the sweep.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepRequest {
    pub command: String,
    /// Every key before the swept one is set (preset or file, then `--set`s), as TOML.
    pub base: String,
    pub param: String,
    pub values: Vec<String>,
}

impl SweepRequest {
    pub fn new(base: &toml::Table, param: &str, values: &[String]) -> Self {
        Self {
            command: "sweep".into(),
            base: toml::to_string(base).unwrap_or_default(),
            param: param.to_string(),
            values: values.to_vec(),
        }
    }

    pub fn sweep(&self) -> Result<Sweep, ConfigError> {
        let base: toml::Table =
            self.base
                .parse()
                .map_err(|e: toml::de::Error| ConfigError::Syntax {
                    origin: "a shard's sweep".into(),
                    message: e.message().to_string(),
                })?;
        Sweep::new(&base, &self.param, &self.values)
    }
}

/// Every unit of `sweep`, in the order of its units, as a shard must hold it.
fn planned_units(sweep: &Sweep) -> Vec<PlannedUnit> {
    sweep
        .units()
        .into_iter()
        .zip(sweep.unit_costs())
        .map(|((point, trial), cost)| {
            let config = &sweep.points[point].config;
            PlannedUnit {
                name: sweep.unit_name((point, trial)),
                cost,
                trial: Some(PlannedTrial {
                    run: RUN,
                    point,
                    trial,
                    epochs: config.trial_length(),
                    eval_every: config.evaluation_interval(),
                    may_stop_early: config.may_stop_early(),
                }),
            }
        })
        .collect()
}

/// Runs shard `spec` of `sweep` and writes it into `out`; returns the seconds it took.
pub fn run_sweep_shard(
    sweep: &Sweep,
    request: &SweepRequest,
    spec: ShardSpec,
    out: &OutputDir,
    progress: &(dyn Fn(u64) + Sync),
) -> std::io::Result<f64> {
    let shard_of = assign(&sweep.unit_costs(), spec.count);
    let units: Vec<(usize, usize)> = sweep
        .units()
        .into_iter()
        .zip(shard_of)
        .filter(|(_, s)| *s == spec.index)
        .map(|(u, _)| u)
        .collect();
    let names: Vec<String> = units.iter().map(|&u| sweep.unit_name(u)).collect();
    let start = Instant::now();
    let results = sweep.run_units(&units, progress);
    let secs = start.elapsed().as_secs_f64();
    let trials: Vec<TrialRecord> = results
        .iter()
        .map(|(i, r)| TrialRecord::new(RUN, *i, r))
        .collect();
    let manifest = Manifest {
        babble: Manifest::version(),
        shard: spec,
        request: serde_json::to_value(request).map_err(std::io::Error::other)?,
        plan: sweep.to_toml(),
        units: names,
        seconds: BTreeMap::from([(RUN.to_string(), secs)]),
    };
    out.remove_earlier_output()?;
    write_shard(out, &trials, &manifest)?;
    Ok(secs)
}

/// The sweep the shards in `parts` (as `shard::read_parts` gives them) ran, and its runs
/// merged; the time is the shards' added up.
pub fn merge_sweep(parts: &[Part]) -> Result<(Sweep, Vec<SweepRun>, f64), MergeError> {
    let first = parts.first().ok_or(ShardError::NoParts)?;
    let request: SweepRequest =
        serde_json::from_value(first.manifest.request.clone()).map_err(|e| {
            MergeError::Damaged {
                dir: first.dir.clone(),
                what: format!("its request is not a sweep's ({e})"),
            }
        })?;
    let sweep = request.sweep()?;
    if sweep.to_toml() != first.manifest.plan {
        return Err(MergeError::Damaged {
            dir: first.dir.clone(),
            what: "its sweep gives other configs here (a config file or robot changed since?)"
                .into(),
        });
    }
    check_slices(parts, &planned_units(&sweep))?;
    let mut results = Vec::new();
    let mut secs = 0.0;
    for part in parts {
        secs += part.manifest.seconds.get(RUN).copied().unwrap_or(0.0);
        results.extend(part.trials_of(RUN).map(|t| {
            let epoch_samples = sweep
                .points
                .get(t.point)
                .map_or(0, |p| p.config.samples_per_step());
            (t.point, t.result(epoch_samples))
        }));
    }
    let runs = sweep.assemble(results).ok_or_else(|| MergeError::Damaged {
        dir: parts[0].dir.clone(),
        what: "the shards' trials are not exactly the sweep's".into(),
    })?;
    Ok((sweep, runs, secs))
}
