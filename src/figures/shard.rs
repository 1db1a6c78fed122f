//! `babble figure … --shard I/N` and the merge of figures' shards (see `experiment::shard` for
//! the rules). A sweep figure's (value, trial) pairs are shared out one by one; a figure that
//! runs one trial as a whole (the snapshots, the humanoid's reach) goes to one shard, which
//! draws it and writes its part of the report beside it.

use std::collections::BTreeMap;
use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::report::FigurePart;
use super::{
    Figure, FigureError, Made, Plan, Scale, Sweep, make, reach_figure, snapshot_figure, sweep_made,
    sweep_of_figure, write_figure,
};
use crate::engine::text_file::{Links, TextFileError, read_regular_file};
use crate::experiment::output_dir::OutputDir;
use crate::experiment::output_files::{FIGURE_EXTENSIONS, REPORT_PART_SUFFIX};
use crate::experiment::shard::{
    Manifest, MergeError, Part, ShardError, ShardSpec, TrialRecord, assign, write_shard,
};
use crate::experiment::shard_slices::{PlannedTrial, PlannedUnit, check_slices};

/// What `babble figure` was asked: enough for the merge to plan it again.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FigureRequest {
    pub command: String,
    pub ids: Vec<String>,
    pub scale: Scale,
}

/// The figures asked for, each with its sweep if it runs one, and every unit of work.
pub struct FigurePlan {
    pub figures: Vec<(&'static Figure, Option<Sweep>)>,
    units: Vec<FigureUnit>,
}

/// One unit of a plan: a sweep figure's (value, trial), or a whole figure (`trial` None).
struct FigureUnit {
    /// Index into the plan's figures.
    figure: usize,
    trial: Option<(usize, usize)>,
    name: String,
    cost: f64,
}

impl FigurePlan {
    pub fn new(chosen: &[&'static Figure], scale: &Scale) -> Result<Self, FigureError> {
        let mut figures = Vec::with_capacity(chosen.len());
        let mut units = Vec::new();
        for (index, &figure) in chosen.iter().enumerate() {
            let sweep = sweep_of_figure(figure, scale)?;
            match &sweep {
                Some(sweep) => units.extend(sweep.units().into_iter().zip(sweep.unit_costs()).map(
                    |(trial, cost)| FigureUnit {
                        figure: index,
                        trial: Some(trial),
                        name: unit_name(figure, sweep, trial),
                        cost,
                    },
                )),
                None => units.push(FigureUnit {
                    figure: index,
                    trial: None,
                    name: figure.id.to_string(),
                    cost: whole_cost(figure, scale)?,
                }),
            }
            figures.push((figure, sweep));
        }
        Ok(Self { figures, units })
    }

    /// Every config the figures run, as text: the sweeps' configs, and for the others the
    /// figure and scale that decide theirs.
    pub fn text(&self, scale: &Scale) -> String {
        let mut text = format!("# {scale:?}\n");
        for (figure, sweep) in &self.figures {
            text.push_str(&format!("\n# figure {}\n", figure.id));
            if let Some(sweep) = sweep {
                text.push_str(&sweep.to_toml());
            }
        }
        text
    }

    /// Every unit, as a shard must hold it.
    fn planned_units(&self) -> Vec<PlannedUnit> {
        self.units
            .iter()
            .map(|u| {
                let (figure, sweep) = &self.figures[u.figure];
                let trial = u.trial.zip(sweep.as_ref()).map(|((point, trial), sweep)| {
                    let config = &sweep.points[point].config;
                    PlannedTrial {
                        run: figure.id,
                        point,
                        trial,
                        epochs: config.trial_length(),
                        eval_every: config.evaluation_interval(),
                        may_stop_early: config.may_stop_early(),
                    }
                });
                PlannedUnit {
                    name: u.name.clone(),
                    cost: u.cost,
                    trial,
                }
            })
            .collect()
    }

    fn costs(&self) -> Vec<f64> {
        self.units.iter().map(|u| u.cost).collect()
    }

    /// The units of slice `spec`.
    fn slice(&self, spec: ShardSpec) -> Vec<&FigureUnit> {
        let shard_of = assign(&self.costs(), spec.count);
        self.units
            .iter()
            .zip(shard_of)
            .filter(|(_, s)| *s == spec.index)
            .map(|(u, _)| u)
            .collect()
    }
}

fn unit_name(figure: &Figure, sweep: &Sweep, unit: (usize, usize)) -> String {
    format!("{}:{}", figure.id, sweep.unit_name(unit))
}

/// A whole figure's estimated cost: its epochs at the cost of the config most of them run.
fn whole_cost(figure: &Figure, scale: &Scale) -> Result<f64, FigureError> {
    let config = match figure.plan {
        Plan::Snapshots(plan) => snapshot_figure::main_config(plan, scale)?,
        _ => reach_figure::config(scale)?,
    };
    let per_epoch = config.trial_cost() / config.epochs.max(1) as f64;
    Ok(per_epoch * super::planned_epochs(figure, scale)? as f64)
}

/// Runs shard `spec` of `chosen` at `scale` and writes it into `out`; returns the seconds it
/// spent.
pub fn run_shard(
    chosen: &[&'static Figure],
    scale: &Scale,
    spec: ShardSpec,
    out: &OutputDir,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<f64, FigureError> {
    let plan = FigurePlan::new(chosen, scale)?;
    let slice = plan.slice(spec);
    out.remove_earlier_output().map_err(FigureError::Output)?;
    let mut trials = Vec::new();
    let mut seconds = BTreeMap::new();
    for (index, (figure, sweep)) in plan.figures.iter().enumerate() {
        let mine = slice.iter().filter(|u| u.figure == index);
        match sweep {
            Some(sweep) => {
                let units: Vec<(usize, usize)> = mine.filter_map(|u| u.trial).collect();
                if units.is_empty() {
                    continue;
                }
                let start = Instant::now();
                let results = sweep.run_units(&units, progress);
                seconds.insert(figure.id.to_string(), start.elapsed().as_secs_f64());
                trials.extend(
                    results
                        .iter()
                        .map(|(i, r)| TrialRecord::new(figure.id, *i, r)),
                );
            }
            None if mine.count() > 0 => {
                let made = make(figure, scale, out, true, progress)?;
                let part = FigurePart::of(&made, None);
                let mut group = out
                    .begin(&[&report_part_name(figure.id)])
                    .map_err(FigureError::Output)?;
                group
                    .write(&report_part_name(figure.id), &to_json(&part)?)
                    .map_err(FigureError::Output)?;
                group.finish();
                seconds.insert(figure.id.to_string(), made.wall_secs);
            }
            None => {}
        }
    }
    let request = FigureRequest {
        command: "figure".into(),
        ids: chosen.iter().map(|f| f.id.to_string()).collect(),
        scale: scale.clone(),
    };
    // Folded from +0.0: an empty float sum is −0.0, printed as "-0.0 s".
    let total = seconds.values().fold(0.0, |a, b| a + b);
    let manifest = Manifest {
        babble: Manifest::version(),
        shard: spec,
        request: serde_json::to_value(&request).map_err(|e| FigureError::Draw(e.to_string()))?,
        plan: plan.text(scale),
        units: slice.iter().map(|u| u.name.clone()).collect(),
        seconds,
    };
    write_shard(out, &trials, &manifest).map_err(FigureError::Output)?;
    Ok(total)
}

fn to_json(value: &impl Serialize) -> Result<Vec<u8>, FigureError> {
    serde_json::to_vec_pretty(value).map_err(|e| FigureError::Draw(e.to_string()))
}

fn report_part_name(id: &str) -> String {
    format!("{id}{REPORT_PART_SUFFIX}")
}

/// What a merge of figures' shards gives: the request they ran and each figure's part of the
/// report, in the order asked for.
pub struct Merged {
    pub request: FigureRequest,
    pub parts: Vec<FigurePart>,
    /// Each figure's time: the shards' seconds on it added up.
    pub seconds: Vec<(&'static str, f64)>,
}

/// The request `part` ran and the figures it names.
fn request_of(part: &Part) -> Result<(FigureRequest, Vec<&'static Figure>), MergeError> {
    let damaged = |what: String| MergeError::Damaged {
        dir: part.dir.clone(),
        what,
    };
    let request: FigureRequest = serde_json::from_value(part.manifest.request.clone())
        .map_err(|e| damaged(format!("its request is not babble figure's ({e})")))?;
    let mut chosen: Vec<&'static Figure> = Vec::with_capacity(request.ids.len().min(64));
    for id in &request.ids {
        let figure = crate::experiment::figure_catalog::find(id)
            .ok_or_else(|| damaged(format!("it names no figure `{id}`")))?;
        // `babble figure` plans each figure once, however often it is named.
        if chosen.iter().any(|f| f.id == figure.id) {
            return Err(damaged(format!(
                "it names figure `{id}` twice, where a shard's request names each once"
            )));
        }
        chosen.push(figure);
    }
    Ok((request, chosen))
}

/// What figures' shards ran, checked against their plan: every shard holds its slice, and
/// the files of each whole figure, read.
pub struct CheckedPlan {
    pub request: FigureRequest,
    plan: FigurePlan,
    wholes: Vec<WholeFigure>,
}

/// A whole figure as the shard that ran it holds it: its part of the report and its files.
struct WholeFigure {
    id: &'static str,
    report: FigurePart,
    files: Vec<(String, Vec<u8>)>,
}

/// The files a shard holds for a whole figure, beside its part of the report: all of its
/// `make`'s (a whole figure has no JSON).
const WHOLE_FIGURE_EXTENSIONS: [&str; 4] = ["csv", "toml", "png", "svg"];

/// The largest file of a whole figure read back from a shard: its images and data are a few
/// MB, but a file is bounded before it is read.
pub const FIGURE_FILE_LIMIT_BYTES: u64 = 64 << 20;

/// Plans again what `parts` (as `shard::read_parts` gives them) ran and checks that they are
/// its shards, without writing anything.
pub fn check(parts: &[Part]) -> Result<CheckedPlan, FigureError> {
    let first = parts
        .first()
        .ok_or(MergeError::Shard(ShardError::NoParts))?;
    let (request, chosen) = request_of(first)?;
    let plan = FigurePlan::new(&chosen, &request.scale)?;
    if first.manifest.plan != plan.text(&request.scale) {
        return Err(MergeError::Damaged {
            dir: first.dir.clone(),
            what: "its figures give other configs here (a preset or robot changed since?)".into(),
        }
        .into());
    }
    check_slices(parts, &plan.planned_units()).map_err(MergeError::from)?;
    let wholes = plan
        .figures
        .iter()
        .filter(|(_, sweep)| sweep.is_none())
        .map(|(figure, _)| read_whole(parts, figure))
        .collect::<Result<_, _>>()?;
    Ok(CheckedPlan {
        request,
        plan,
        wholes,
    })
}

/// Merges the figures' shards `parts` of `checked` into `out`, writing exactly the files one
/// run of the same command writes there.
pub fn merge(parts: &[Part], checked: CheckedPlan, out: &OutputDir) -> Result<Merged, FigureError> {
    let CheckedPlan {
        request,
        plan,
        wholes,
    } = checked;
    let seconds_of = |id: &str| -> f64 {
        parts
            .iter()
            .filter_map(|p| p.manifest.seconds.get(id))
            .fold(0.0, |a, b| a + b)
    };
    // Sweep figures first: the conventions figure's runs explain other figures' misses.
    let mut made: Vec<Made> = Vec::new();
    for (figure, sweep) in &plan.figures {
        let Some(sweep) = sweep else { continue };
        let results = parts
            .iter()
            .flat_map(|p| {
                p.trials_of(figure.id).map(|t| {
                    let epoch_samples = sweep
                        .points
                        .get(t.point)
                        .map_or(0, |p| p.config.samples_per_step());
                    (t.point, t.result(epoch_samples))
                })
            })
            .collect();
        let runs = sweep.assemble(results).ok_or_else(|| MergeError::Damaged {
            dir: parts[0].dir.clone(),
            what: format!(
                "the shards' trials of {} are not exactly its sweep's",
                figure.id
            ),
        })?;
        let (m, data, images) =
            sweep_made(figure, sweep.clone(), runs, seconds_of(figure.id), false)?;
        write_figure(out, figure.id, data.as_ref(), &images)?;
        made.push(m);
    }
    let conventions_runs = made.iter().find_map(|m| match (&m.content, m.figure.plan) {
        (super::Content::Sweep { runs, .. }, Plan::Conventions) => Some(runs.as_slice()),
        _ => None,
    });
    let mut report_parts = Vec::with_capacity(plan.figures.len());
    let mut seconds = Vec::with_capacity(plan.figures.len());
    for (figure, sweep) in &plan.figures {
        let part = match sweep {
            Some(_) => {
                let m = made
                    .iter()
                    .find(|m| m.figure.id == figure.id)
                    .ok_or_else(|| FigureError::Draw(format!("{} was not merged", figure.id)))?;
                FigurePart::of(m, conventions_runs)
            }
            None => {
                let whole = wholes
                    .iter()
                    .find(|w| w.id == figure.id)
                    .ok_or_else(|| FigureError::Draw(format!("{} was not read", figure.id)))?;
                write_whole(whole, out)?
            }
        };
        seconds.push((figure.id, part.wall_secs));
        report_parts.push(part);
    }
    Ok(Merged {
        request,
        parts: report_parts,
        seconds,
    })
}

/// Reads a whole figure's part of the report and files from the shard that ran it: every one
/// present, a regular file (not a link, FIFO or device) of at most [`FIGURE_FILE_LIMIT_BYTES`].
fn read_whole(parts: &[Part], figure: &'static Figure) -> Result<WholeFigure, FigureError> {
    let part = parts
        .iter()
        .find(|p| p.manifest.units.iter().any(|u| u == figure.id))
        .ok_or_else(|| FigureError::Draw(format!("no shard ran {}", figure.id)))?;
    let damaged = |what: String| {
        FigureError::from(MergeError::Damaged {
            dir: part.dir.clone(),
            what,
        })
    };
    let read = |name: &str| {
        read_regular_file(
            &part.dir.join(name),
            FIGURE_FILE_LIMIT_BYTES,
            "figure",
            Links::Refuse,
        )
        .map_err(|e| damaged(refusal(name, e)))
    };
    let report_name = report_part_name(figure.id);
    let report: FigurePart = serde_json::from_slice(&read(&report_name)?)
        .map_err(|e| damaged(format!("{report_name} does not read ({e})")))?;
    let files = WHOLE_FIGURE_EXTENSIONS
        .iter()
        .map(|ext| {
            let name = format!("{}.{ext}", figure.id);
            read(&name).map(|bytes| (name, bytes))
        })
        .collect::<Result<_, _>>()?;
    Ok(WholeFigure {
        id: figure.id,
        report,
        files,
    })
}

/// Why shard file `name` can't be merged, and what a shard's file must be.
fn refusal(name: &str, error: TextFileError) -> String {
    let allowed = format!(
        "a shard's figure files are regular files of at most {FIGURE_FILE_LIMIT_BYTES} bytes"
    );
    match error {
        TextFileError::Io { source, .. } if source.kind() == std::io::ErrorKind::NotFound => {
            format!("{name} is missing, where the shard ran its figure")
        }
        TextFileError::Io { source, .. } => format!("cannot read {name}: {source}"),
        TextFileError::NotRegular { kind, .. } => format!("{name} is {kind}; {allowed}"),
        TextFileError::TooLarge { .. } => format!("{name} is too large; {allowed}"),
    }
}

/// Writes a whole figure's files, read from its shard, into `out`; returns its part of the
/// report.
fn write_whole(whole: &WholeFigure, out: &OutputDir) -> Result<FigurePart, FigureError> {
    // All five names are replaced, so none of an earlier run's survives beside them.
    let names: Vec<String> = FIGURE_EXTENSIONS
        .iter()
        .map(|ext| format!("{}.{ext}", whole.id))
        .collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut group = out.begin(&names).map_err(FigureError::Output)?;
    for (name, bytes) in &whole.files {
        group.write(name, bytes).map_err(FigureError::Output)?;
    }
    group.finish();
    Ok(whole.report.clone())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::FIGURES;

    #[test]
    fn every_unit_of_every_figure_goes_to_exactly_one_shard() {
        let scale = Scale {
            quick: true,
            ..Scale::default()
        };
        let chosen: Vec<&'static Figure> = FIGURES.iter().collect();
        let plan = FigurePlan::new(&chosen, &scale).expect("plan");
        // Sweep figures share out their trials; the others are one unit each.
        let whole = chosen
            .iter()
            .filter(|f| {
                !matches!(
                    f.plan,
                    Plan::Sweep(_) | Plan::Solvers(_) | Plan::Conventions | Plan::Samples(_)
                )
            })
            .count();
        let trials: usize = plan
            .figures
            .iter()
            .filter_map(|(_, s)| s.as_ref())
            .map(|s| s.units().len())
            .sum();
        assert_eq!(plan.units.len(), whole + trials);
        assert!(plan.costs().iter().all(|c| *c > 0.0), "{:?}", plan.costs());
        for count in [1, 2, 5, 64, plan.units.len() + 3] {
            let mut all: Vec<String> = (1..=count)
                .flat_map(|index| plan.slice(ShardSpec { index, count }))
                .map(|u| u.name.clone())
                .collect();
            all.sort();
            let mut names: Vec<String> = plan.units.iter().map(|u| u.name.clone()).collect();
            names.sort();
            assert_eq!(all, names, "{count} shards");
        }
        // The plan's text changes with what decides the configs.
        let seeded = Scale {
            seed: Some(7),
            ..scale.clone()
        };
        let other = FigurePlan::new(&chosen, &seeded).expect("plan");
        assert_ne!(plan.text(&scale), other.text(&seeded));
    }
}
