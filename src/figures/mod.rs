//! The paper's figures as static plots: each figure runs its experiment (in parallel), writes
//! the data it plots (`ID.csv`), the exact configs (`ID.toml`), and the figure as `ID.png` and
//! `ID.svg`, drawn with plotters in an embedded font.
//!
//! A figure whose `ID.toml` in the output directory already equals the configs it would run
//! (same keys, same seed) is redrawn from its `ID.csv` instead of being run again: the numbers
//! would be the same bit for bit. `force` runs it anyway.

pub mod canvas;
pub mod catalog;
pub mod contours;
pub mod conventions;
pub mod error;
pub mod reach_figure;
pub mod report;
pub mod scale;
pub mod snapshot_figure;
pub mod sweep_figure;

use std::path::{Path, PathBuf};

use crate::experiment::output::write_atomic;
use crate::experiment::sweep::{parse_sweep_csv, sweep_csv};
use crate::experiment::{Sweep, SweepRun, SweepSummary};

pub use catalog::{FIGURES, Figure, Plan, SnapshotPlan, SweepPlan};
pub use error::FigureError;
use reach_figure::ReachFigure;
pub use scale::Scale;
use snapshot_figure::SnapshotFigure;
use sweep_figure::SweepFigure;

/// What a figure showed.
pub enum Content {
    Sweep { sweep: Sweep, runs: Vec<SweepRun> },
    Snapshots(SnapshotFigure),
    Reach(Box<ReachFigure>),
}

pub struct Made {
    pub figure: &'static Figure,
    pub content: Content,
    /// Time the experiment took when it was run (also when it was reused from an earlier run).
    pub wall_secs: f64,
    pub reused: bool,
    pub files: Vec<PathBuf>,
}

pub fn find(id: &str) -> Result<&'static Figure, FigureError> {
    catalog::find(id).ok_or_else(|| FigureError::UnknownFigure {
        id: id.to_string(),
        // The error's text ends with its list, so the suggestion follows it.
        available: format!(
            "{}{}",
            catalog::ids().join(", "),
            crate::experiment::suggest::did_you_mean(id, catalog::ids())
        ),
    })
}

/// The sweep a sweep figure runs at `scale`.
pub fn sweep_of(plan: &SweepPlan, scale: &Scale) -> Result<Sweep, FigureError> {
    let mut table = scale.source(plan.preset, plan.fixed).table()?;
    scale.apply(&mut table);
    let values: Vec<String> = plan.values.iter().map(|s| s.to_string()).collect();
    Ok(Sweep::new(&table, plan.key, &values)?)
}

/// Epochs the figure will run, for a progress bar.
pub fn planned_epochs(figure: &Figure, scale: &Scale) -> Result<u64, FigureError> {
    match figure.plan {
        Plan::Sweep(plan) | Plan::Solvers(plan) => Ok(sweep_of(&plan, scale)?.total_epochs()),
        Plan::Conventions => Ok(conventions::sweep(scale)?.total_epochs()),
        Plan::Snapshots(plan) => Ok(snapshot_figure::planned_epochs(plan, scale)),
        Plan::Reach => reach_figure::planned_epochs(scale),
    }
}

fn write(path: PathBuf, contents: &[u8], files: &mut Vec<PathBuf>) -> Result<(), FigureError> {
    write_atomic(&path, contents).map_err(FigureError::Output)?;
    files.push(path);
    Ok(())
}

/// The runs of an earlier identical sweep in `dir`, and the time it took.
fn reuse(dir: &Path, id: &str, toml: &str, sweep: &Sweep) -> Option<(Vec<SweepRun>, f64)> {
    let old_toml = std::fs::read_to_string(dir.join(format!("{id}.toml"))).ok()?;
    if old_toml != toml {
        return None;
    }
    let csv = std::fs::read_to_string(dir.join(format!("{id}.csv"))).ok()?;
    let runs = parse_sweep_csv(&csv, sweep)?;
    let json = std::fs::read_to_string(dir.join(format!("{id}.json"))).ok()?;
    let summary: serde_json::Value = serde_json::from_str(&json).ok()?;
    let wall_secs = summary["wall_secs"].as_f64()?;
    // The summary was written from the same runs as the CSV, and both print floats exactly:
    // a CSV cut short or edited since gives other trials, divergences or final errors.
    let recomputed = serde_json::to_value(SweepSummary::new(&sweep.key, &runs, wall_secs)).ok()?;
    (recomputed == summary).then_some((runs, wall_secs))
}

/// The runs of `sweep`: an earlier identical run's from `dir` unless `force`, else run now and
/// written as `ID.csv`, `ID.json` and `ID.toml`. Also returns the time and whether it was reused.
fn run_or_reuse(
    sweep: &Sweep,
    id: &str,
    dir: &Path,
    force: bool,
    progress: &(dyn Fn(u64) + Sync),
    files: &mut Vec<PathBuf>,
) -> Result<(Vec<SweepRun>, f64, bool), FigureError> {
    let toml = sweep.to_toml();
    if !force && let Some((runs, wall_secs)) = reuse(dir, id, &toml, sweep) {
        return Ok((runs, wall_secs, true));
    }
    let path = |ext: &str| dir.join(format!("{id}.{ext}"));
    let (runs, wall_secs) = sweep.run_timed(progress);
    write(path("csv"), sweep_csv(&runs, true).as_bytes(), files)?;
    let summary = SweepSummary::new(&sweep.key, &runs, wall_secs);
    let json =
        serde_json::to_string_pretty(&summary).map_err(|e| FigureError::Draw(e.to_string()))?;
    write(path("json"), json.as_bytes(), files)?;
    write(path("toml"), toml.as_bytes(), files)?;
    Ok((runs, wall_secs, false))
}

/// Runs (or reuses) `figure` at `scale` and writes its files into `dir`.
pub fn make(
    figure: &'static Figure,
    scale: &Scale,
    dir: &Path,
    force: bool,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<Made, FigureError> {
    std::fs::create_dir_all(dir).map_err(|source| FigureError::Write {
        path: dir.to_path_buf(),
        source,
    })?;
    let id = figure.id;
    let mut files = Vec::new();
    let path = |ext: &str| dir.join(format!("{id}.{ext}"));
    let (content, wall_secs, reused, (png, svg)) = match figure.plan {
        Plan::Sweep(plan) | Plan::Solvers(plan) => {
            let sweep = sweep_of(&plan, scale)?;
            let (runs, wall_secs, reused) =
                run_or_reuse(&sweep, id, dir, force, progress, &mut files)?;
            let epochs = sweep.points.first().map_or(0, |p| p.config.epochs);
            let images = canvas::render(&SweepFigure {
                figure,
                plan: &plan,
                runs: &runs,
                epochs,
                against_time: matches!(figure.plan, Plan::Solvers(_)),
            })?;
            (Content::Sweep { sweep, runs }, wall_secs, reused, images)
        }
        Plan::Conventions => {
            let sweep = conventions::sweep(scale)?;
            let (runs, wall_secs, reused) =
                run_or_reuse(&sweep, id, dir, force, progress, &mut files)?;
            let images = canvas::render(&conventions::ConventionsFigure {
                figure,
                runs: &runs,
            })?;
            (Content::Sweep { sweep, runs }, wall_secs, reused, images)
        }
        Plan::Snapshots(plan) => {
            let start = std::time::Instant::now();
            let shots = SnapshotFigure::run(figure, plan, scale, progress)?;
            let wall_secs = start.elapsed().as_secs_f64();
            write(path("csv"), shots.csv().as_bytes(), &mut files)?;
            write(path("toml"), shots.configs_toml().as_bytes(), &mut files)?;
            let images = canvas::render(&shots)?;
            (Content::Snapshots(shots), wall_secs, false, images)
        }
        Plan::Reach => {
            let start = std::time::Instant::now();
            let reach = ReachFigure::run(figure, scale, progress)?;
            let wall_secs = start.elapsed().as_secs_f64();
            write(path("csv"), reach.csv().as_bytes(), &mut files)?;
            write(path("toml"), reach.config_toml().as_bytes(), &mut files)?;
            let images = canvas::render(&reach)?;
            (Content::Reach(Box::new(reach)), wall_secs, false, images)
        }
    };
    write(path("png"), &png, &mut files)?;
    write(path("svg"), svg.as_bytes(), &mut files)?;
    Ok(Made {
        figure,
        content,
        wall_secs,
        reused,
        files,
    })
}
