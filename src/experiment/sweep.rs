//! A sweep: one config run at several values of one key. All trials of all values share one
//! rayon pool, so a slow value (m = 50) runs beside the fast ones instead of after them; each
//! trial keeps its own random stream, so the numbers do not depend on the thread count.

use std::time::Instant;

use serde::Serialize;

use super::budget::{check_sweep_curves, trials_at_once};
use super::config::{Config, KEYS, parse_override};
use super::config_source::set_key;
use super::csv_text::{CsvText, csv_rows};
use super::error::ConfigError;
use super::output::Spread;
use super::output_files::{SWEEP_FILES, sweep_model_file};
use super::robot_cache::RobotCache;
use super::trial::{CurvePoint, TrialResult, run_trial, run_trial_keeping_model};
use super::waves::map_in_waves;
use crate::engine::LearnedModel;
use crate::engine::PerformanceError;
use crate::ik::IkModel;

/// One value of the swept key and the config it gives.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepPoint {
    /// The value as written (`0.05`, `least-squares`).
    pub label: String,
    pub config: Config,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    pub key: String,
    pub points: Vec<SweepPoint>,
}

/// The trials of one value.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepRun {
    pub label: String,
    pub trials: Vec<TrialResult>,
}

impl Sweep {
    /// `base` with `key` set to each of `values` (written as for `--set`), each checked as a
    /// whole config.
    pub fn new(base: &toml::Table, key: &str, values: &[String]) -> Result<Self, ConfigError> {
        if key == "task" {
            return Err(ConfigError::range(
                key,
                "cannot be swept: each task has its own targets and defaults, so run one sweep \
                 per task (--set task=height or --set task=position)",
            ));
        }
        if !KEYS.contains(&key) {
            let sweepable: Vec<&str> = KEYS.iter().filter(|k| **k != "task").copied().collect();
            return Err(ConfigError::unknown_key(key, &sweepable));
        }
        if values.is_empty() {
            return Err(ConfigError::range(key, "a sweep needs at least one value"));
        }
        let mut tables = Vec::with_capacity(values.len());
        for raw in values {
            let label = raw.trim().to_string();
            let (_, value) = parse_override(&format!("{key}={label}"))?;
            let mut table = base.clone();
            set_key(&mut table, key.to_string(), value);
            tables.push((label, table));
        }
        Self::from_tables(key, tables)
    }

    /// Runs named by `label`, each a whole table of keys (for sweeps over more than one key at
    /// once); `key` names what varies in the output.
    pub fn from_tables(key: &str, tables: Vec<(String, toml::Table)>) -> Result<Self, ConfigError> {
        let mut points: Vec<SweepPoint> = Vec::with_capacity(tables.len());
        // The values share a robot they all name, loaded once.
        let mut robots = RobotCache::default();
        for (label, table) in tables {
            if points.iter().any(|p| p.label == label) {
                return Err(ConfigError::range(
                    key,
                    format!("value `{label}` is listed twice"),
                ));
            }
            points.push(SweepPoint {
                label,
                config: Config::from_table_sharing(&table, &mut robots)?,
            });
        }
        let curves: Vec<u128> = points.iter().map(|p| p.config.curve_points()).collect();
        check_sweep_curves(&curves)?;
        Ok(Self {
            key: key.to_string(),
            points,
        })
    }

    pub fn total_epochs(&self) -> u64 {
        self.points
            .iter()
            .map(|p| p.config.trials as u64 * p.config.trial_length())
            .sum()
    }

    /// Every trial of every value; `progress` receives epochs completed, from any thread.
    pub fn run(&self, progress: &(dyn Fn(u64) + Sync)) -> Vec<SweepRun> {
        let results = self.run_units(&self.units(), progress);
        self.assemble(results).expect("every unit was run")
    }

    /// Every (value index, trial) pair, value by value.
    pub fn units(&self) -> Vec<(usize, usize)> {
        self.points
            .iter()
            .enumerate()
            .flat_map(|(i, p)| (0..p.config.trials).map(move |t| (i, t)))
            .collect()
    }

    /// The estimated cost of each of [`units`](Self::units), for sharing them out.
    pub fn unit_costs(&self) -> Vec<f64> {
        self.units()
            .iter()
            .map(|&(i, _)| self.points[i].config.trial_cost())
            .collect()
    }

    /// A name for unit (`point`, `trial`), unique within the sweep.
    pub fn unit_name(&self, (point, trial): (usize, usize)) -> String {
        format!("{}={}#{trial}", self.key, self.points[point].label)
    }

    /// The trials `units` name, in parallel; each with the index of its value.
    pub fn run_units(
        &self,
        units: &[(usize, usize)],
        progress: &(dyn Fn(u64) + Sync),
    ) -> Vec<(usize, TrialResult)> {
        map_in_waves(units, self.trials_at_once(), |&(i, t)| {
            (i, run_trial(&self.points[i].config, t, progress))
        })
    }

    /// The runs of every value from its trials' results, given in any order; None unless each
    /// of [`units`](Self::units) is there exactly once.
    pub fn assemble(&self, mut results: Vec<(usize, TrialResult)>) -> Option<Vec<SweepRun>> {
        results.sort_by_key(|(i, r)| (*i, r.trial));
        let found: Vec<(usize, usize)> = results.iter().map(|(i, r)| (*i, r.trial)).collect();
        if found != self.units() {
            return None;
        }
        Some(
            self.points
                .iter()
                .enumerate()
                .map(|(i, p)| SweepRun {
                    label: p.label.clone(),
                    trials: results
                        .iter()
                        .filter(|(j, _)| *j == i)
                        .map(|(_, r)| r.clone())
                        .collect(),
                })
                .collect(),
        )
    }

    /// [`Sweep::run`], and the model each trial learned by its end: one list per value, in
    /// trial order.
    pub fn run_keeping_models(
        &self,
        progress: &(dyn Fn(u64) + Sync),
    ) -> (Vec<SweepRun>, Vec<Vec<LearnedModel>>) {
        let units = self.units();
        let (results, models): (Vec<(usize, TrialResult)>, Vec<LearnedModel>) =
            map_in_waves(&units, self.trials_at_once(), |&(i, t)| {
                let (result, model) = run_trial_keeping_model(&self.points[i].config, t, progress);
                ((i, result), model)
            })
            .into_iter()
            .unzip();
        let runs = self.assemble(results).expect("every unit was run");
        let mut by_value: Vec<Vec<LearnedModel>> = vec![Vec::new(); self.points.len()];
        for ((i, _), model) in units.into_iter().zip(models) {
            by_value[i].push(model);
        }
        (runs, by_value)
    }

    /// How many trials may run at once: as many of the value with the largest epochs as fit
    /// the epoch budget together.
    fn trials_at_once(&self) -> usize {
        let largest = self.points.iter().map(|p| p.config.epoch_values()).max();
        trials_at_once(largest.unwrap_or(0))
    }

    /// `run`, timed.
    pub fn run_timed(&self, progress: &(dyn Fn(u64) + Sync)) -> (Vec<SweepRun>, f64) {
        let start = Instant::now();
        let runs = self.run(progress);
        (runs, start.elapsed().as_secs_f64())
    }

    /// The configs run, as one TOML document with a table per value.
    pub fn to_toml(&self) -> String {
        let mut text = format!("# sweep over `{}`\n", self.key);
        for p in &self.points {
            text.push_str(&format!("\n[[run]]\n# {} = {}\n", self.key, p.label));
            text.push_str(&p.config.to_toml());
        }
        text
    }
}

impl SweepRun {
    /// Final mean errors of the trials that did not diverge.
    pub fn finals_m(&self) -> Vec<f64> {
        self.trials
            .iter()
            .filter_map(|t| t.final_error())
            .map(|e| e.mean_m)
            .collect()
    }

    pub fn diverged(&self) -> usize {
        self.trials
            .iter()
            .filter(|t| t.diverged_at.is_some())
            .count()
    }

    /// (epoch, mean over the trials that did not diverge of their mean error), at every
    /// evaluation; empty if all diverged.
    pub fn mean_curve_m(&self) -> Vec<(u64, f64)> {
        self.mean_over_trials(|p| p.error.mean_m)
    }

    /// (samples, mean over the trials that did not diverge of their mean error), at every
    /// evaluation: the curve on the axis batch and online learning share.
    pub fn mean_curve_by_samples_m(&self) -> Vec<(u64, f64)> {
        self.mean_by(|p| p.samples, |p| p.error.mean_m)
    }

    /// The samples learned from when the mean curve is first at or below `threshold_m`.
    pub fn samples_to(&self, threshold_m: f64) -> Option<u64> {
        self.mean_curve_by_samples_m()
            .into_iter()
            .find(|(_, e)| *e <= threshold_m)
            .map(|(s, _)| s)
    }

    /// The first epoch at which the mean curve is at or below `threshold_m`.
    pub fn epochs_to(&self, threshold_m: f64) -> Option<u64> {
        self.mean_curve_m()
            .into_iter()
            .find(|(_, e)| *e <= threshold_m)
            .map(|(t, _)| t)
    }

    /// (epoch, mean over the trials that did not diverge of their time to that epoch).
    pub fn mean_elapsed_secs(&self) -> Vec<(u64, f64)> {
        self.mean_over_trials(|p| p.elapsed_secs)
    }

    fn mean_over_trials(&self, value: impl Fn(&CurvePoint) -> f64) -> Vec<(u64, f64)> {
        self.mean_by(|p| p.epoch, value)
    }

    /// (`at` of each evaluation, the mean of `value` there over the trials that did not
    /// diverge), as far as the shortest of their curves.
    fn mean_by(
        &self,
        at: impl Fn(&CurvePoint) -> u64,
        value: impl Fn(&CurvePoint) -> f64,
    ) -> Vec<(u64, f64)> {
        let kept: Vec<&TrialResult> = self
            .trials
            .iter()
            .filter(|t| t.diverged_at.is_none())
            .collect();
        let Some(shortest) = kept.iter().map(|t| t.curve.len()).min() else {
            return Vec::new();
        };
        (0..shortest)
            .map(|k| {
                let sum: f64 = kept.iter().map(|t| value(&t.curve[k])).sum();
                (at(&kept[0].curve[k]), sum / kept.len() as f64)
            })
            .collect()
    }
}

/// Per value: the spread of final errors. Written as `summary.json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ValueSummary {
    pub value: String,
    pub trials: usize,
    pub diverged: usize,
    /// Over the trials that did not diverge; null when all did.
    pub final_error_m: Option<Spread>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepSummary {
    pub param: String,
    pub values: Vec<ValueSummary>,
    pub wall_secs: f64,
}

impl SweepSummary {
    pub fn new(key: &str, runs: &[SweepRun], wall_secs: f64) -> Self {
        Self {
            param: key.to_string(),
            values: runs
                .iter()
                .map(|r| ValueSummary {
                    value: r.label.clone(),
                    trials: r.trials.len(),
                    diverged: r.diverged(),
                    final_error_m: Spread::of(&r.finals_m()),
                })
                .collect(),
            wall_secs,
        }
    }
}

/// Writes `runs` of `sweep` into `out` as `babble sweep` does: the CSV, the configs, the model
/// of each trial that did not diverge if `models` are given (one list per value, as
/// [`Sweep::run_keeping_models`] gives them), and last the summary, as one group.
pub fn write_sweep(
    out: &super::output_dir::OutputDir,
    sweep: &Sweep,
    runs: &[SweepRun],
    models: Option<&[Vec<LearnedModel>]>,
    wall_secs: f64,
) -> std::io::Result<SweepSummary> {
    let summary = SweepSummary::new(&sweep.key, runs, wall_secs);
    let mut model_files = Vec::new();
    for (value, (run, models)) in runs.iter().zip(models.unwrap_or_default()).enumerate() {
        let config = &sweep.points[value].config;
        for (trial, model) in run.trials.iter().zip(models) {
            if trial.diverged_at.is_some() {
                continue;
            }
            // Epochs, or samples online: what the curve counts.
            let learned_for = trial.curve.last().map_or(0, |p| p.epoch);
            let file = IkModel::from_learned(config, model, trial.trial, learned_for)
                .map_err(std::io::Error::other)?;
            model_files.push((
                sweep_model_file(value, trial.trial),
                file.to_json().map_err(std::io::Error::other)?,
            ));
        }
    }
    let [csv_file, config_file, summary_file] = SWEEP_FILES;
    let mut replaced = out.earlier_output()?;
    replaced.extend(SWEEP_FILES.iter().map(|name| name.to_string()));
    replaced.extend(model_files.iter().map(|(name, _)| name.clone()));
    let mut group = out.begin(&replaced.iter().map(String::as_str).collect::<Vec<_>>())?;
    group.write(csv_file, sweep_csv(runs, false).as_bytes())?;
    group.write(config_file, sweep.to_toml().as_bytes())?;
    for (name, json) in &model_files {
        group.write(name, json.as_bytes())?;
    }
    group.write(
        summary_file,
        serde_json::to_string_pretty(&summary)
            .map_err(std::io::Error::other)?
            .as_bytes(),
    )?;
    group.finish();
    Ok(summary)
}

/// The columns of `sweep.csv`; figures add `elapsed_secs` (a trial's own time to that epoch).
const COLUMNS: [&str; 6] = [
    "value",
    "trial",
    "epoch",
    "samples",
    "error_mean_m",
    "error_rms_m",
];

/// `value,trial,epoch,samples,error_mean_m,error_rms_m[,elapsed_secs]`, one row per evaluation; a value
/// holding a comma or a quote (`[0, 0.5]`) is quoted.
pub fn sweep_csv(runs: &[SweepRun], with_elapsed: bool) -> String {
    let elapsed: &[&str] = if with_elapsed { &["elapsed_secs"] } else { &[] };
    let mut csv = CsvText::new(&[&COLUMNS[..], elapsed].concat());
    for run in runs {
        for t in &run.trials {
            for p in &t.curve {
                let mut row = vec![
                    run.label.clone(),
                    t.trial.to_string(),
                    p.epoch.to_string(),
                    p.samples.to_string(),
                    p.error.mean_m.to_string(),
                    p.error.rms_m.to_string(),
                ];
                if with_elapsed {
                    row.push(format!("{:.6}", p.elapsed_secs));
                }
                csv.row(row);
            }
        }
    }
    csv.finish()
}

/// Reads back what `sweep_csv(…, true)` wrote for `sweep`; None if it does not fit (other
/// values, trials, or a cut-off file). A trial whose curve stops before the last epoch diverged
/// after its last row.
pub fn parse_sweep_csv(text: &str, sweep: &Sweep) -> Option<Vec<SweepRun>> {
    let rows = csv_rows(text)?;
    let (header, rows) = rows.split_first()?;
    if !header
        .iter()
        .eq(COLUMNS.iter().copied().chain(["elapsed_secs"]))
    {
        return None;
    }
    let mut runs: Vec<SweepRun> = sweep
        .points
        .iter()
        .map(|p| SweepRun {
            label: p.label.clone(),
            trials: (0..p.config.trials)
                .map(|trial| TrialResult {
                    trial,
                    curve: Vec::new(),
                    diverged_at: None,
                })
                .collect(),
        })
        .collect();
    for row in rows {
        let f: Vec<&str> = row.iter().collect();
        let [label, trial, epoch, samples, mean, rms, elapsed] = f[..] else {
            return None;
        };
        let run = runs.iter_mut().find(|r| r.label == label)?;
        let trial = run.trials.get_mut(trial.parse::<usize>().ok()?)?;
        trial.curve.push(CurvePoint {
            epoch: epoch.parse().ok()?,
            samples: samples.parse().ok()?,
            error: PerformanceError {
                mean_m: mean.parse().ok()?,
                rms_m: rms.parse().ok()?,
            },
            elapsed_secs: elapsed.parse().ok()?,
        });
    }
    for (run, point) in runs.iter_mut().zip(&sweep.points) {
        for t in &mut run.trials {
            let last = t.curve.last()?.epoch;
            if last < point.config.trial_length() {
                t.diverged_at = Some(last + 1);
            }
        }
    }
    Some(runs)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn base() -> toml::Table {
        "task = \"height\"\nepochs = 200\ntrials = 2\neval_every = 50"
            .parse()
            .expect("toml")
    }

    #[test]
    fn values_that_each_fit_the_curve_budget_are_refused_together() {
        let mut table = base();
        table.insert("epochs".into(), toml::Value::Integer(4_000_000));
        table.insert("eval_every".into(), toml::Value::Integer(1));
        table.insert("trials".into(), toml::Value::Integer(1));
        let one = Sweep::new(&table, "range_rad", &["0.1".to_string()]);
        assert!(one.is_ok(), "one value of 4 000 002 points fits");
        let values = ["0.1", "0.2", "0.3"].map(String::from);
        let e = Sweep::new(&table, "range_rad", &values).expect_err("three do not");
        assert!(
            e.to_string().contains("every value of the sweep together"),
            "{e}"
        );
    }

    #[test]
    fn values_become_checked_configs() {
        let values = ["0.1".to_string(), "0.5".to_string()];
        let sweep = Sweep::new(&base(), "range_rad", &values).expect("sweep");
        assert_eq!(sweep.points.len(), 2);
        assert_eq!(sweep.points[1].config.range_rad, Some(0.5));
        assert_eq!(sweep.total_epochs(), 800);
        let bad = ["-1".to_string()];
        assert!(Sweep::new(&base(), "range_rad", &bad).is_err());
        assert!(Sweep::new(&base(), "no_such_key", &values).is_err());
        assert!(Sweep::new(&base(), "range_rad", &[]).is_err());
        let twice = ["0.1".to_string(), "0.1".to_string()];
        assert!(Sweep::new(&base(), "range_rad", &twice).is_err());
    }

    #[test]
    fn list_values_round_trip_through_the_csv() {
        let values = ["[0, 0]".to_string(), "[0.5, 0.5]".to_string()];
        let sweep = Sweep::new(&base(), "home_rad", &values).expect("sweep");
        let runs = sweep.run(&|_| {});
        let csv = sweep_csv(&runs, true);
        assert!(csv.contains("\n\"[0.5, 0.5]\",1,200,"), "{csv}");
        let back = parse_sweep_csv(&csv, &sweep).expect("parses");
        for (a, b) in runs.iter().zip(&back) {
            assert_eq!(a.label, b.label);
            assert_eq!(a.mean_curve_m(), b.mean_curve_m());
        }
    }

    #[test]
    fn the_values_share_one_robot_loaded_once() {
        let arm4 = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/robots/arm4.urdf");
        let mut table = base();
        table.remove("task");
        table.insert("robot".into(), toml::Value::from(arm4));
        let seeds = ["1".to_string(), "2".to_string(), "3".to_string()];
        let sweep = Sweep::new(&table, "seed", &seeds).expect("sweep");
        let robots: Vec<_> = sweep
            .points
            .iter()
            .filter_map(|p| p.config.loaded_robot.clone())
            .collect();
        assert_eq!(robots.len(), 3);
        assert!(robots.iter().all(|r| std::sync::Arc::ptr_eq(r, &robots[0])));
        // Another effector point is another robot.
        let points = ["[0, 0, 0]".to_string(), "[0, 0, 0.1]".to_string()];
        let sweep = Sweep::new(&table, "effector_point", &points).expect("sweep");
        let [a, b] = &sweep.points[..] else {
            panic!("two values");
        };
        assert_ne!(a.config.loaded_robot, b.config.loaded_robot);
    }

    #[test]
    fn csv_round_trips_and_rejects_another_sweep() {
        let values = ["goal".to_string(), "motor".to_string()];
        let sweep = Sweep::new(&base(), "strategy", &values).expect("sweep");
        let runs = sweep.run(&|_| {});
        assert_eq!(runs[1].trials.len(), 2);
        assert_eq!(runs[0].mean_curve_m().len(), 5);
        let csv = sweep_csv(&runs, true);
        let back = parse_sweep_csv(&csv, &sweep).expect("parses");
        for (a, b) in runs.iter().zip(&back) {
            assert_eq!(a.finals_m(), b.finals_m());
            assert_eq!(a.mean_curve_m(), b.mean_curve_m());
        }
        let other = Sweep::new(&base(), "strategy", &["direct".to_string()]).expect("sweep");
        assert!(parse_sweep_csv(&csv, &other).is_none());
        let cut = &csv[..csv.len() / 2];
        let cut = &cut[..cut.rfind('\n').expect("a line")];
        assert!(parse_sweep_csv(cut, &sweep).is_none_or(|r| r != back));
    }
}
