//! What the data say about a claim the report's checks find missed: measured from the
//! figure's own runs and configs, and from the conventions figure when the report has it.

use super::Content;
use super::conventions::{Outcome, combination_name};
use super::report_checks::{Check, Explain, FIG12A_CLOSE_UP_TO, cm, epochs_text, finals, run};
use crate::experiment::SweepRun;

/// What the data say about a missed claim: computed from the figure's own runs and configs,
/// and from the conventions figure when the same report has it. None where we have nothing
/// measured to say.
pub(super) fn explanation(
    check: &Check,
    content: &Content,
    conventions: Option<&[SweepRun]>,
) -> Option<String> {
    let Content::Sweep { sweep, runs } = content else {
        return None;
    };
    match &check.explain {
        Explain::Nothing => None,
        Explain::Bound(labels) => bound_explanation(runs, labels, sweep),
        Explain::Speed(labels, threshold_m) => speed_explanation(runs, labels, *threshold_m, sweep),
        Explain::NoiseSpeedup => Some(speedup_explanation(sweep, conventions)),
        Explain::NoiseAttenuation => attenuation_explanation(sweep),
        Explain::LaterOrder(pairs, threshold_m) => Some(
            super::report_samples::later_order_explanation(runs, pairs, *threshold_m),
        ),
    }
}

/// For a missed ordering of speeds: the values that never reach the threshold in the run, and
/// each value's error at the end.
fn speed_explanation(
    runs: &[SweepRun],
    labels: &[String],
    threshold_m: f64,
    sweep: &crate::experiment::Sweep,
) -> Option<String> {
    let epochs = sweep.points.first()?.config.epochs;
    let never: Vec<String> = labels
        .iter()
        .filter_map(|l| run(runs, l))
        .filter(|r| r.epochs_to(threshold_m).is_none())
        .map(|r| {
            let last = r.mean_curve_m().last().map_or(f64::NAN, |(_, e)| *e);
            format!(
                "{} = {} (mean error {} at the end)",
                sweep.key,
                r.label,
                cm(last)
            )
        })
        .collect();
    if never.is_empty() {
        return Some(format!(
            "Every value reaches {} within {epochs} epochs; the order of their times differs \
             from the claim's, as listed.",
            cm(threshold_m)
        ));
    }
    Some(format!(
        "Within {epochs} epochs the mean error never reaches {} for {}, so their times cannot \
         be ordered.",
        cm(threshold_m),
        never.join(", ")
    ))
}

/// For a missed bound: which values and trials exceed it, and whether their error was still
/// falling over the last half of the run (not converged yet) or had settled (converged above
/// it), with the worst trial's range over that half.
fn bound_explanation(
    runs: &[SweepRun],
    labels: &[String],
    sweep: &crate::experiment::Sweep,
) -> Option<String> {
    let epochs = sweep.points.first()?.config.epochs;
    let (run, trial) = runs
        .iter()
        .filter(|r| labels.contains(&r.label))
        .flat_map(|r| r.trials.iter().map(move |t| (r, t)))
        .filter(|(_, t)| t.final_error().is_some())
        .max_by(|a, b| {
            let e = |t: &crate::experiment::TrialResult| t.final_error().map_or(0.0, |e| e.mean_m);
            e(a.1).total_cmp(&e(b.1))
        })?;
    let half: Vec<f64> = trial
        .curve
        .iter()
        .filter(|p| p.epoch >= epochs / 2)
        .map(|p| p.error.mean_m)
        .collect();
    let (first, last) = (*half.first()?, *half.last()?);
    let (lo, hi) = half.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), e| {
        (lo.min(*e), hi.max(*e))
    });
    let start = trial.curve.first()?.error.mean_m;
    let trend = if last < 0.9 * first {
        format!(
            "still falling over the second half of the run ({} at epoch {} → {} at the end): \
             it has not converged yet",
            cm(first),
            epochs / 2,
            cm(last)
        )
    } else {
        format!(
            "settled over the second half of the run, moving between {} and {}: it converged \
             above the bound",
            cm(lo),
            cm(hi)
        )
    };
    Some(format!(
        "The worst trial is trial {} at {} = {}: from {} at epoch 0 to {} after {epochs} epochs, \
         {trend}. Mean final error at that value: {}.",
        trial.trial,
        sweep.key,
        run.label,
        cm(start),
        cm(last),
        cm(finals(run).map_or(f64::NAN, |s| s.mean)),
    ))
}

/// The speed-up under noise depends on the gradient scale: say which one this run used, and
/// what the conventions figure measured under each.
fn speedup_explanation(
    sweep: &crate::experiment::Sweep,
    conventions: Option<&[SweepRun]>,
) -> String {
    let used = sweep
        .points
        .first()
        .map_or("?", |p| p.config.gradient_scale.name());
    let mut text = format!(
        "This run divides the gradient step by `gradient_scale = \"{used}\"`. Effector noise \
         makes the observed motions longer and the efficiency weights (eq. 11) larger; under \
         `weight_sum` the step is divided by the sum of those weights, so larger weights cannot \
         make a larger step, while under `samples` they do."
    );
    if let Some(runs) = conventions {
        let per = Outcome::all(runs)
            .iter()
            .map(|o| {
                let e = o.bootstrap_epochs();
                format!(
                    "{}: {}",
                    combination_name(o.combination),
                    e.iter()
                        .map(|t| epochs_text(*t))
                        .collect::<Vec<_>>()
                        .join(" → ")
                )
            })
            .collect::<Vec<_>>()
            .join("; ");
        text.push_str(&format!(
            " Measured in [conventions](#conventions), epochs to 10 cm at σ = 0 → 1 → 2 → 4 cm: \
             {per}."
        ));
    } else {
        text.push_str(" `babble figure conventions` measures it under both scales.");
    }
    text
}

/// Noise on the regression's input flattens the fitted map by about σ² / (σ² + var x) along
/// each axis (regression dilution); computed for this run's target grid.
fn attenuation_explanation(sweep: &crate::experiment::Sweep) -> Option<String> {
    // The largest σ the claim covers, as this run set it.
    let config = &sweep
        .points
        .iter()
        .find(|p| p.label == FIG12A_CLOSE_UP_TO)?
        .config;
    let points = config.targets().evaluation_points();
    let n = config.targets().dims();
    let sigma = config.noise_effector_m;
    let per_axis: Vec<String> = (0..n)
        .map(|axis| {
            let xs: Vec<f64> = points.iter().skip(axis).step_by(n).copied().collect();
            let mean = xs.iter().sum::<f64>() / xs.len() as f64;
            let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / xs.len() as f64;
            let half = xs.iter().map(|x| (x - mean).abs()).fold(0.0, f64::max);
            let shrink = sigma * sigma / (sigma * sigma + var);
            format!(
                "axis {} (std {:.2} m): {:.0}%, {} at the grid's edge",
                ["x", "y", "z"][axis.min(2)],
                var.sqrt(),
                100.0 * shrink,
                cm(shrink * half)
            )
        })
        .collect();
    Some(format!(
        "Noise on the observed effector is noise on the regression's input x, which biases a \
         least-squares fit towards a flatter map by about σ² / (σ² + var x) per axis. For \
         σ = {} on this run's target grid: {}. The paper does not give its grid's extent; a \
         wider grid is flattened less by the same σ.",
        cm(sigma),
        per_axis.join("; ")
    ))
}
