//! The paper's figures as static plots: each figure runs its experiment (in parallel), writes
//! the data it plots (`ID.csv`), the exact configs (`ID.toml`), and the figure as `ID.png` and
//! `ID.svg`, drawn with plotters in an embedded font.
//!
//! A figure whose `ID.toml` in the output directory already equals the configs it would run
//! (same keys, same seed) is redrawn from its `ID.csv` instead of being run again: the numbers
//! would be the same bit for bit (`cache`, which reads those files bounded). `force` runs it
//! anyway.

mod cache;
pub use cache::FIGURE_CACHE_LIMIT_BYTES;
pub mod canvas;
pub mod contours;
pub mod conventions;
pub mod error;
#[cfg(test)]
pub(crate) mod made_up;
pub mod reach_figure;
pub mod report;
mod report_checks;
mod report_explanations;
mod report_samples;
pub mod samples_figure;
pub mod scale;
pub mod shard;
pub mod snapshot_figure;
mod snapshot_legend;
pub mod sweep_figure;

use std::path::Path;

use crate::experiment::figure_catalog;
use crate::experiment::output_dir::OutputDir;
use crate::experiment::output_files::FIGURE_EXTENSIONS;
use crate::experiment::sweep::sweep_csv;
use crate::experiment::{Sweep, SweepRun, SweepSummary};

pub use crate::experiment::figure_catalog::{FIGURES, Figure, Plan, SnapshotPlan, SweepPlan};
use cache::reuse;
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
}

pub fn find(id: &str) -> Result<&'static Figure, FigureError> {
    figure_catalog::find(id).ok_or_else(|| FigureError::UnknownFigure {
        id: id.to_string(),
        // The error's text ends with its list, so the suggestion follows it.
        available: format!(
            "{}{}",
            figure_catalog::ids().join(", "),
            crate::experiment::suggest::did_you_mean(id, figure_catalog::ids())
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
    if let Some(sweep) = sweep_of_figure(figure, scale)? {
        return Ok(sweep.total_epochs());
    }
    match figure.plan {
        Plan::Snapshots(plan) => Ok(snapshot_figure::planned_epochs(plan, scale)),
        _ => reach_figure::planned_epochs(scale),
    }
}

/// The runs of `sweep`: an earlier identical run's from `dir` unless `force`, else run now.
/// Also returns the time and whether they were reused.
fn run_or_reuse(
    sweep: &Sweep,
    id: &str,
    dir: &Path,
    force: bool,
    progress: &(dyn Fn(u64) + Sync),
) -> (Vec<SweepRun>, f64, bool) {
    if !force && let Some((runs, wall_secs)) = reuse(dir, id, &sweep.to_toml(), sweep) {
        return (runs, wall_secs, true);
    }
    let (runs, wall_secs) = sweep.run_timed(progress);
    (runs, wall_secs, false)
}

/// A figure drawn: its PNG and its SVG.
pub type Images = (Vec<u8>, String);

/// A figure's data files (what `reuse` reads back for a sweep) and how they are written.
pub struct DataFiles {
    csv: String,
    json: Option<String>,
    toml: String,
}

/// Runs (or reuses) `figure` at `scale` and writes its files into `out`: its data first, the
/// images last, as one group, so an interrupted figure leaves none of its files (a reused
/// figure's data stay: only its images are rewritten).
pub fn make(
    figure: &'static Figure,
    scale: &Scale,
    out: &OutputDir,
    force: bool,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<Made, FigureError> {
    let dir = out.path();
    let id = figure.id;
    let (made, data, images) = match (sweep_of_figure(figure, scale)?, figure.plan) {
        (Some(sweep), _) => {
            let (runs, wall_secs, reused) = run_or_reuse(&sweep, id, dir, force, progress);
            sweep_made(figure, sweep, runs, wall_secs, reused)?
        }
        (None, Plan::Snapshots(plan)) => {
            let start = std::time::Instant::now();
            let shots = SnapshotFigure::run(figure, plan, scale, progress)?;
            let wall_secs = start.elapsed().as_secs_f64();
            let data = DataFiles {
                csv: shots.csv(),
                json: None,
                toml: shots.configs_toml(),
            };
            let images = canvas::render(&shots)?;
            let made = Made {
                figure,
                content: Content::Snapshots(shots),
                wall_secs,
                reused: false,
            };
            (made, Some(data), images)
        }
        (None, _) => {
            let start = std::time::Instant::now();
            let reach = ReachFigure::run(figure, scale, progress)?;
            let wall_secs = start.elapsed().as_secs_f64();
            let data = DataFiles {
                csv: reach.csv(),
                json: None,
                toml: reach.config_toml(),
            };
            let images = canvas::render(&reach)?;
            let made = Made {
                figure,
                content: Content::Reach(Box::new(reach)),
                wall_secs,
                reused: false,
            };
            (made, Some(data), images)
        }
    };
    write_figure(out, id, data.as_ref(), &images)?;
    Ok(made)
}

/// The sweep a figure runs at `scale` (a sweep figure, the solvers, the conventions: their
/// trials can go to different shards); None for the figures that run as a whole.
pub fn sweep_of_figure(figure: &Figure, scale: &Scale) -> Result<Option<Sweep>, FigureError> {
    match figure.plan {
        Plan::Sweep(plan) | Plan::Solvers(plan) => sweep_of(&plan, scale).map(Some),
        Plan::Conventions => conventions::sweep(scale).map(Some),
        Plan::Samples(panels) => samples_figure::sweep(panels, scale).map(Some),
        Plan::Snapshots(_) | Plan::Reach => Ok(None),
    }
}

/// A sweep figure drawn from its runs: what it shows, its data files (unless `reused`, whose
/// data are already in place) and its PNG and SVG.
pub fn sweep_made(
    figure: &'static Figure,
    sweep: Sweep,
    runs: Vec<SweepRun>,
    wall_secs: f64,
    reused: bool,
) -> Result<(Made, Option<DataFiles>, Images), FigureError> {
    let data = if reused {
        None
    } else {
        let summary = SweepSummary::new(&sweep.key, &runs, wall_secs);
        let json =
            serde_json::to_string_pretty(&summary).map_err(|e| FigureError::Draw(e.to_string()))?;
        Some(DataFiles {
            csv: sweep_csv(&runs, true),
            json: Some(json),
            toml: sweep.to_toml(),
        })
    };
    let images = match figure.plan {
        Plan::Sweep(plan) | Plan::Solvers(plan) => canvas::render(&SweepFigure {
            figure,
            plan: &plan,
            runs: &runs,
            epochs: sweep.points.first().map_or(0, |p| p.config.epochs),
            against_time: matches!(figure.plan, Plan::Solvers(_)),
        })?,
        Plan::Samples(panels) => canvas::render(&samples_figure::SamplesFigure {
            figure,
            panels,
            runs: &runs,
        })?,
        _ => canvas::render(&conventions::ConventionsFigure {
            figure,
            runs: &runs,
        })?,
    };
    let made = Made {
        figure,
        content: Content::Sweep { sweep, runs },
        wall_secs,
        reused,
    };
    Ok((made, data, images))
}

/// Writes a figure's files into `out` as one group: its data (if given: a reused figure keeps
/// its own), then the images.
pub fn write_figure(
    out: &OutputDir,
    id: &str,
    data: Option<&DataFiles>,
    (png, svg): &Images,
) -> Result<(), FigureError> {
    let name = |ext: &str| format!("{id}.{ext}");
    // A reused figure keeps its data files; a rerun one replaces all five.
    let replaced: Vec<String> = match data {
        Some(_) => FIGURE_EXTENSIONS.iter().map(|e| name(e)).collect(),
        None => vec![name("png"), name("svg")],
    };
    let replaced: Vec<&str> = replaced.iter().map(String::as_str).collect();
    let mut group = out.begin(&replaced).map_err(FigureError::Output)?;
    let mut write = |ext: &str, contents: &[u8]| group.write(&name(ext), contents);
    if let Some(data) = data {
        write("csv", data.csv.as_bytes()).map_err(FigureError::Output)?;
        if let Some(json) = &data.json {
            write("json", json.as_bytes()).map_err(FigureError::Output)?;
        }
        write("toml", data.toml.as_bytes()).map_err(FigureError::Output)?;
    }
    write("png", png).map_err(FigureError::Output)?;
    write("svg", svg.as_bytes()).map_err(FigureError::Output)?;
    group.finish();
    Ok(())
}
