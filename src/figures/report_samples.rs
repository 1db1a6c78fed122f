//! The report's part for the figures against samples: each learner's numbers, and the claims
//! about online goal babbling tested on them.

use super::report_checks::{Check, Explain, cm, finals, spread_text};
use super::samples_figure::panel_runs;
use crate::experiment::SweepRun;
use crate::experiment::figure_catalog::SamplesPanel;

/// "A few hundred movements": the samples of 500 movements of 25 steps.
const FEW_HUNDRED_MOVEMENTS_SAMPLES: u64 = 500 * 25;

/// The error at which a missed order of speeds is looked at again, later in the runs.
const LATER_THRESHOLD_M: f64 = 0.02;

fn samples_text(s: Option<u64>) -> String {
    s.map_or("never".to_string(), |s| s.to_string())
}

/// One row per learner: trials, divergences, final errors, samples to 10 cm and to 2 cm.
pub(super) fn samples_table(panels: &[SamplesPanel], runs: &[SweepRun]) -> String {
    let mut t = String::from(
        "| panel | learner | trials | diverged | samples per trial | final error min / mean / \
         max | samples to 10 cm | samples to 2 cm |\n|---|---|---|---|---|---|---|---|\n",
    );
    for panel in panels {
        for (series, run) in panel.series.iter().zip(panel_runs(panel, runs)) {
            let f = finals(run).map_or("—".to_string(), |s| spread_text(&s));
            let length = run
                .mean_curve_by_samples_m()
                .last()
                .map_or("—".to_string(), |(s, _)| s.to_string());
            t.push_str(&format!(
                "| {} | {} | {} | {} | {length} | {f} | {} | {} |\n",
                panel.name,
                series.label,
                run.trials.len(),
                run.diverged(),
                samples_text(run.samples_to(0.1)),
                samples_text(run.samples_to(0.02)),
            ));
        }
    }
    t
}

/// The run of the series labelled `series` in `panel`.
fn series_run<'a>(
    panel: &SamplesPanel,
    series: &str,
    runs: &'a [SweepRun],
) -> Option<&'a SweepRun> {
    let s = panel.series.iter().find(|s| s.label == series)?;
    runs.iter().find(|r| r.label == panel.run_label(s))
}

/// The mean curve at the first evaluation at or after `samples`.
fn error_at_samples(run: &SweepRun, samples: u64) -> Option<f64> {
    run.mean_curve_by_samples_m()
        .into_iter()
        .find(|(s, _)| *s >= samples)
        .map(|(_, e)| e)
}

/// Every trial of `series`, in every panel, ends below `limit_m`, none diverged.
fn every_panel_below(
    panels: &[SamplesPanel],
    runs: &[SweepRun],
    series: &str,
    limit_m: f64,
    claim: &str,
) -> Check {
    let mut holds = true;
    let mut measured = Vec::new();
    for panel in panels {
        let run = series_run(panel, series, runs);
        let worst = run.and_then(finals).map_or(f64::INFINITY, |s| s.max);
        let diverged = run.map_or(0, |r| r.diverged());
        holds &= worst < limit_m && diverged == 0;
        measured.push(format!(
            "{}: worst trial {}, {diverged} diverged",
            panel.name,
            cm(worst)
        ));
    }
    Check {
        explain: Explain::Nothing,
        claim: claim.to_string(),
        measured: measured.join("; "),
        holds,
    }
}

/// How each (fast, slow) pair of runs compares later on: the samples each takes to
/// `threshold_m` and its mean error at the end.
pub(super) fn later_order_explanation(
    runs: &[SweepRun],
    pairs: &[(String, String)],
    threshold_m: f64,
) -> String {
    let find = |label: &str| runs.iter().find(|r| r.label == label);
    let described: Vec<String> = pairs
        .iter()
        .map(|(fast, slow)| {
            let about = |label: &str| {
                let run = find(label);
                let to = run.and_then(|r| r.samples_to(threshold_m));
                let end = run.and_then(finals).map_or(f64::INFINITY, |s| s.mean);
                format!("{label} {} (ending at {})", samples_text(to), cm(end))
            };
            format!("{}, {}", about(fast), about(slow))
        })
        .collect();
    format!(
        "Later the order is this, in samples to {}: {}.",
        cm(threshold_m),
        described.join("; ")
    )
}

/// In every panel, `fast` reaches `threshold_m` in fewer samples than `slow` (or `slow` never
/// does); with `or_same`, in no more.
fn sooner_in_every_panel(
    panels: &[SamplesPanel],
    runs: &[SweepRun],
    (fast, slow): (&str, &str),
    threshold_m: f64,
    or_same: bool,
    claim: &str,
) -> Check {
    let mut holds = true;
    let mut measured = Vec::new();
    for panel in panels {
        let to = |s| series_run(panel, s, runs).and_then(|r| r.samples_to(threshold_m));
        let (f, s) = (to(fast), to(slow));
        holds &= match (f, s) {
            (Some(f), Some(s)) => f < s || (or_same && f == s),
            (Some(_), None) => true,
            _ => false,
        };
        measured.push(format!(
            "{}: {fast} {}, {slow} {}",
            panel.name,
            samples_text(f),
            samples_text(s)
        ));
    }
    let pairs = panels
        .iter()
        .filter_map(|panel| {
            let label = |name| {
                panel
                    .series
                    .iter()
                    .find(|s| s.label == name)
                    .map(|s| panel.run_label(s))
            };
            Some((label(fast)?, label(slow)?))
        })
        .collect();
    Check {
        explain: Explain::LaterOrder(pairs, LATER_THRESHOLD_M),
        claim: claim.to_string(),
        measured: format!("samples to {}: {}", cm(threshold_m), measured.join("; ")),
        holds,
    }
}

/// In every panel, `series`'s mean error ends at least `factor` times below where it starts.
fn falls_by_in_every_panel(
    panels: &[SamplesPanel],
    runs: &[SweepRun],
    series: &str,
    factor: f64,
    claim: &str,
) -> Check {
    let mut holds = true;
    let mut measured = Vec::new();
    for panel in panels {
        let curve = series_run(panel, series, runs).map(|r| r.mean_curve_by_samples_m());
        let ends = curve.and_then(|c| Some((c.first()?.1, c.last()?.1)));
        let Some((start, end)) = ends else {
            holds = false;
            measured.push(format!("{}: no curve", panel.name));
            continue;
        };
        holds &= end * factor <= start;
        measured.push(format!("{}: {} → {}", panel.name, cm(start), cm(end)));
    }
    Check {
        explain: Explain::Nothing,
        claim: claim.to_string(),
        measured: format!("mean error {}", measured.join(", ")),
        holds,
    }
}

/// The claims of the figure `id` against samples.
pub(super) fn samples_checks(id: &str, panels: &[SamplesPanel], runs: &[SweepRun]) -> Vec<Check> {
    match id {
        "online-batch" => {
            let few_hundred = {
                let mut holds = true;
                let mut measured = Vec::new();
                for panel in panels {
                    let e = series_run(panel, "online", runs)
                        .and_then(|r| error_at_samples(r, FEW_HUNDRED_MOVEMENTS_SAMPLES))
                        .unwrap_or(f64::INFINITY);
                    holds &= e < 0.05;
                    measured.push(format!("{}: {}", panel.name, cm(e)));
                }
                Check {
                    explain: Explain::Nothing,
                    claim: format!(
                        "online goal babbling bootstraps within a few hundred movements: mean \
                         error below 5 cm after 500 movements ({FEW_HUNDRED_MOVEMENTS_SAMPLES} \
                         samples) on every arm"
                    ),
                    measured: format!("mean error then: {}", measured.join(", ")),
                    holds,
                }
            };
            vec![
                few_hundred,
                every_panel_below(
                    panels,
                    runs,
                    "online",
                    0.02,
                    "online, every trial on every arm ends below 2 cm",
                ),
                sooner_in_every_panel(
                    panels,
                    runs,
                    ("online", "batch"),
                    0.02,
                    false,
                    "online learning reaches 2 cm from fewer samples than batch learning, on \
                     every arm",
                ),
            ]
        }
        "online-models" => vec![
            sooner_in_every_panel(
                panels,
                runs,
                ("local linear map", "polynomial"),
                0.05,
                false,
                "online, the local linear map bootstraps faster than the polynomial",
            ),
            falls_by_in_every_panel(
                panels,
                runs,
                "polynomial",
                5.0,
                "the polynomial learns online too: its mean error falls to a fifth of where it \
                 starts, or less, on every arm",
            ),
        ],
        "online-goals" => vec![
            sooner_in_every_panel(
                panels,
                runs,
                ("error", "random"),
                0.05,
                true,
                "goals chosen by their error bootstrap at least as fast as random goals",
            ),
            every_panel_below(
                panels,
                runs,
                "error",
                0.02,
                "with goals chosen by their error, every trial ends below 2 cm",
            ),
        ],
        _ => Vec::new(),
    }
}
