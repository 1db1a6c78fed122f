//! The reproduction report: for every figure, the paper's stated result, ours measured from the
//! data just plotted, a check of each claim the paper makes that our data can test, the figure,
//! and, where a check fails, what we think causes the difference.

use std::path::{Path, PathBuf};

use super::conventions::{self, NOISE_M, Outcome, combination_name};
use super::reach_figure::{self, ReachFigure};
use super::{Content, Made, Scale};
use crate::engine::joint_use::{JointUse, irrelevant_range, relevant_used};
use crate::experiment::SweepRun;
use crate::experiment::figure_catalog::{Plan, SweepPlan};
use crate::experiment::output::Spread;

/// One claim of the paper, tested on our data.
pub struct Check {
    pub claim: String,
    pub measured: String,
    pub holds: bool,
    /// What to measure, should the claim not hold.
    pub explain: Explain,
}

/// How a missed claim is explained from the data.
#[derive(Clone, Debug, PartialEq)]
pub enum Explain {
    /// Nothing measured to add.
    Nothing,
    /// A bound on the final error of these values: the worst trial among them and its trend.
    Bound(Vec<String>),
    /// An ordering of speeds over these values: which ones never reach the threshold.
    Speed(Vec<String>, f64),
    /// Fig. 12a's speed-up under effector noise: the gradient scale decides it.
    NoiseSpeedup,
    /// Fig. 12a's final error under effector noise: regression dilution on this grid.
    NoiseAttenuation,
}

fn cm(m: f64) -> String {
    format!("{:.2} cm", 100.0 * m)
}

fn spread_text(s: &Spread) -> String {
    format!(
        "{:.2} / {:.2} / {:.2} cm",
        100.0 * s.min,
        100.0 * s.mean,
        100.0 * s.max
    )
}

fn finals(run: &SweepRun) -> Option<Spread> {
    Spread::of(&run.finals_m())
}

/// The first epoch at which the mean curve is at or below `threshold_m`.
pub fn epochs_to(run: &SweepRun, threshold_m: f64) -> Option<u64> {
    run.mean_curve_m()
        .into_iter()
        .find(|(_, e)| *e <= threshold_m)
        .map(|(t, _)| t)
}

/// The mean curve at the first evaluation at or after `epoch`.
fn error_at(run: &SweepRun, epoch: u64) -> Option<f64> {
    run.mean_curve_m()
        .into_iter()
        .find(|(t, _)| *t >= epoch)
        .map(|(_, e)| e)
}

fn epochs_text(e: Option<u64>) -> String {
    e.map_or("never".to_string(), |t| t.to_string())
}

fn run<'a>(runs: &'a [SweepRun], label: &str) -> Option<&'a SweepRun> {
    runs.iter().find(|r| r.label == label)
}

fn mean_of(runs: &[SweepRun], label: &str) -> f64 {
    run(runs, label)
        .and_then(finals)
        .map_or(f64::INFINITY, |s| s.mean)
}

fn max_of(runs: &[SweepRun], label: &str) -> f64 {
    run(runs, label)
        .and_then(finals)
        .map_or(f64::INFINITY, |s| s.max)
}

/// All trials of the listed values end below `limit_m`, none diverged.
fn all_below(runs: &[SweepRun], labels: &[&str], limit_m: f64, claim: &str) -> Check {
    let worst = labels
        .iter()
        .map(|l| max_of(runs, l))
        .fold(0.0f64, f64::max);
    let diverged: usize = labels
        .iter()
        .filter_map(|l| run(runs, l))
        .map(|r| r.diverged())
        .sum();
    Check {
        explain: Explain::Bound(labels.iter().map(|l| l.to_string()).collect()),
        claim: claim.to_string(),
        measured: format!("worst trial {}, {diverged} diverged", cm(worst)),
        holds: worst < limit_m && diverged == 0,
    }
}

/// Epochs to reach `threshold_m` fall (weakly) from the first to the last label.
fn faster_with(runs: &[SweepRun], labels: &[&str], threshold_m: f64, claim: &str) -> Check {
    let times: Vec<Option<u64>> = labels
        .iter()
        .map(|l| run(runs, l).and_then(|r| epochs_to(r, threshold_m)))
        .collect();
    // Never slower from one value to the next, and faster from the first to the last.
    let never_slower = times
        .windows(2)
        .all(|w| matches!((w[0], w[1]), (Some(a), Some(b)) if b <= a) || w[0].is_none());
    let faster_overall = matches!(
        (times.first(), times.last()),
        (Some(Some(a)), Some(Some(b))) if b < a
    );
    let holds = never_slower && faster_overall;
    let measured = labels
        .iter()
        .zip(&times)
        .map(|(l, t)| format!("{l}: {}", epochs_text(*t)))
        .collect::<Vec<_>>()
        .join(", ");
    Check {
        explain: Explain::Speed(labels.iter().map(|l| l.to_string()).collect(), threshold_m),
        claim: claim.to_string(),
        measured: format!(
            "epochs until the mean error ≤ {}: {measured}",
            cm(threshold_m)
        ),
        holds,
    }
}

/// Epochs until `fast` and `slow` reach `threshold_m`, and whether `fast` gets there first
/// (also when `slow` never does).
fn sooner(
    runs: &[SweepRun],
    fast: &str,
    slow: &str,
    threshold_m: f64,
) -> (Option<u64>, Option<u64>, bool) {
    let to = |l: &str| run(runs, l).and_then(|r| epochs_to(r, threshold_m));
    let (f, s) = (to(fast), to(slow));
    let holds = match (f, s) {
        (Some(f), Some(s)) => f < s,
        (Some(_), None) => true,
        _ => false,
    };
    (f, s, holds)
}

fn greater(a_label: &str, a: f64, b_label: &str, b: f64, claim: &str) -> Check {
    Check {
        explain: Explain::Nothing,
        claim: claim.to_string(),
        measured: format!(
            "mean final error {a_label}: {}, {b_label}: {}",
            cm(a),
            cm(b)
        ),
        holds: a > b,
    }
}

fn sweep_checks(id: &str, runs: &[SweepRun]) -> Vec<Check> {
    let labels: Vec<&str> = runs.iter().map(|r| r.label.as_str()).collect();
    match id {
        "fig7a" => vec![
            all_below(
                runs,
                &["0.15", "0.2", "0.5", "1.0"],
                0.02,
                "R ≥ 0.15: all trials converge, 1–2 cm after 10 000 epochs",
            ),
            faster_with(runs, &labels, 0.1, "higher R converges faster"),
            greater(
                "R = 1.0",
                mean_of(runs, "1.0"),
                "R = 0.2",
                mean_of(runs, "0.2"),
                "higher R leaves a higher residual error",
            ),
        ],
        "fig7b" => vec![
            less_accurate_than_p3(runs, "1"),
            less_accurate_than_p3(runs, "2"),
            similar_speed(
                runs,
                0.1,
                "the speed of convergence hardly differs between degrees",
            ),
        ],
        "fig7c" => vec![
            all_below(
                runs,
                &labels,
                0.03,
                "every m converges in every trial (< 3 cm)",
            ),
            all_below(
                runs,
                &["50"],
                0.025,
                "m = 50: about 2 cm after 10 000 epochs",
            ),
        ],
        "fig8a" => vec![
            all_below(
                runs,
                &["0.1", "0.15", "0.2", "0.5", "1.0"],
                0.02,
                "every R but the smallest converges below 2 cm within 100 000 epochs",
            ),
            faster_with(runs, &labels, 0.1, "higher R converges faster"),
        ],
        "fig8b" => vec![
            less_accurate_than_p3(runs, "1"),
            similar_speed(
                runs,
                0.1,
                "the speed of convergence hardly differs between degrees",
            ),
        ],
        "fig8c" => vec![all_below(
            runs,
            &labels,
            0.03,
            "every m up to 50 converges in every trial (< 3 cm)",
        )],
        "fig10a" => vec![
            faster_with(runs, &labels, 0.05, "higher R converges faster"),
            greater(
                "R = 1.0",
                mean_of(runs, "1.0"),
                "R = 0.2",
                mean_of(runs, "0.2"),
                "higher R leaves a higher residual error",
            ),
        ],
        "fig10b" => vec![
            all_below(
                runs,
                &["1"],
                0.02,
                "P = 1: about 1.5 cm inside the cube (every trial < 2 cm)",
            ),
            all_below(
                runs,
                &["3"],
                0.01,
                "P = 3: every trial < 1 cm after 100 000 epochs",
            ),
            less_accurate_than_p3(runs, "1"),
            similar_speed(
                runs,
                0.05,
                "the speed of convergence does not differ significantly between degrees",
            ),
        ],
        "fig12a" => {
            // Early on: the mean error after a tenth of the epochs or 1000, whichever is less.
            let early = run(runs, "0.0")
                .and_then(|r| r.trials.first())
                .and_then(|t| t.curve.last())
                .map_or(1000, |p| (p.epoch / 10).clamp(1, 1000));
            let at = |l: &str| run(runs, l).and_then(|r| error_at(r, early));
            let (clean, noisy) = (at("0.0"), at("0.02"));
            vec![
                Check {
                    explain: Explain::NoiseSpeedup,
                    claim: FIG12A_SPEEDUP.into(),
                    measured: format!(
                        "mean error at epoch {early}: σ = 0: {}, σ = 2 cm: {}",
                        clean.map_or("—".into(), cm),
                        noisy.map_or("—".into(), cm)
                    ),
                    holds: matches!((clean, noisy), (Some(c), Some(n)) if n < c),
                },
                Check {
                    explain: Explain::NoiseAttenuation,
                    claim: FIG12A_CLOSE.into(),
                    measured: format!(
                        "mean final error σ = 0: {}, σ = 4 cm: {}",
                        cm(mean_of(runs, "0.0")),
                        cm(mean_of(runs, FIG12A_CLOSE_UP_TO))
                    ),
                    holds: mean_of(runs, FIG12A_CLOSE_UP_TO) < 1.25 * mean_of(runs, "0.0"),
                },
                greater(
                    "σ = 10 cm",
                    mean_of(runs, "0.1"),
                    "σ = 4 cm",
                    mean_of(runs, "0.04"),
                    "the error rises for σ above 4 cm",
                ),
            ]
        }
        "fig12b" => {
            let (clean, noisy, holds) = sooner(runs, "0.0", "0.3", 0.1);
            vec![
                Check {
                    explain: Explain::Nothing,
                    claim: "joint noise slows down the initial bootstrapping".into(),
                    measured: format!(
                        "epochs until the mean error ≤ 10 cm: σ = 0: {}, σ = 0.3 rad: {}",
                        epochs_text(clean),
                        epochs_text(noisy)
                    ),
                    holds,
                },
                all_below(
                    runs,
                    &labels,
                    0.04,
                    "the final error stays low, rising only slowly with the noise (< 4 cm)",
                ),
            ]
        }
        "solvers" => {
            let (exact, gradient, holds) = sooner(runs, "least-squares", "gradient", 0.02);
            vec![Check {
                explain: Explain::Nothing,
                claim: "least squares reaches 2 cm in fewer epochs than the gradient step".into(),
                measured: format!(
                    "epochs until the mean error ≤ 2 cm: gradient {}, least squares {}",
                    epochs_text(gradient),
                    epochs_text(exact)
                ),
                holds,
            }]
        }
        _ => Vec::new(),
    }
}

/// Degree `p` ends with a higher mean error than the paper's default P = 3.
fn less_accurate_than_p3(runs: &[SweepRun], p: &str) -> Check {
    greater(
        &format!("P = {p}"),
        mean_of(runs, p),
        "P = 3",
        mean_of(runs, "3"),
        &format!("P = {p} is less accurate than P = 3"),
    )
}

/// Epochs to `threshold_m` within a factor of four across values.
fn similar_speed(runs: &[SweepRun], threshold_m: f64, claim: &str) -> Check {
    let times: Vec<(String, Option<u64>)> = runs
        .iter()
        .map(|r| (r.label.clone(), epochs_to(r, threshold_m)))
        .collect();
    let reached: Vec<u64> = times.iter().filter_map(|(_, t)| *t).collect();
    let (lo, hi) = (
        reached.iter().copied().min().unwrap_or(0),
        reached.iter().copied().max().unwrap_or(0),
    );
    Check {
        explain: Explain::Speed(times.iter().map(|(l, _)| l.clone()).collect(), threshold_m),
        claim: claim.to_string(),
        measured: format!(
            "epochs until the mean error ≤ {}: {}",
            cm(threshold_m),
            times
                .iter()
                .map(|(l, t)| format!("{l}: {}", epochs_text(*t)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        holds: reached.len() == times.len() && hi <= 4 * lo.max(1),
    }
}

/// Largest range of g_i over X* (normalised) for a joint to count as approximately fixed, and
/// least for a relevant one to count as used; at least this many relevant joints must be used.
const FIXED_RANGE: f64 = 0.05;
const USED_RANGE: f64 = 0.1;
const USED_AT_LEAST: usize = 6;

/// Fig. 11's claims on each joint's use and on the corners' errors.
fn reach_checks(joints: &[JointUse], corner_errors_m: &[f64]) -> Vec<Check> {
    let (used, relevant) = relevant_used(joints, USED_RANGE);
    let worst_corner = corner_errors_m
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let fixed: Vec<String> = joints
        .iter()
        .filter(|j| !j.moves_effector)
        .map(|j| format!("{} {:.3}", j.name, j.range()))
        .collect();
    vec![
        Check {
            explain: Explain::Nothing,
            claim: format!(
                "irrelevant degrees of freedom stay approximately fixed (range of g_i over X* \
                 < {FIXED_RANGE})"
            ),
            measured: format!("ranges: {}", fixed.join(", ")),
            holds: irrelevant_range(joints) < FIXED_RANGE,
        },
        Check {
            explain: Explain::Nothing,
            claim: format!(
                "all relevant degrees of freedom are effectively used (at least \
                 {USED_AT_LEAST} of the {relevant} range over more than {USED_RANGE})"
            ),
            measured: format!(
                "{used} of {relevant} relevant joints range over more than {USED_RANGE}"
            ),
            holds: used >= USED_AT_LEAST,
        },
        Check {
            explain: Explain::Nothing,
            claim: "the estimate reaches the cube's corners (worst corner < 2 cm)".into(),
            measured: format!("worst of the corners and centre: {}", cm(worst_corner)),
            holds: !corner_errors_m.is_empty() && worst_corner < 0.02,
        },
    ]
}

/// Each joint's use, as the figure's lower panel shows it.
fn reach_table(reach: &ReachFigure) -> String {
    let mut t = String::from(
        "| joint | moves the hand | home | min g_i | max g_i | range |\n|---|---|---|---|---|---|\n",
    );
    for j in &reach.joints {
        t.push_str(&format!(
            "| {} | {} | {:.3} | {:.3} | {:.3} | {:.3} |\n",
            j.name,
            if j.moves_effector { "yes" } else { "no" },
            j.home,
            j.min,
            j.max,
            j.range()
        ));
    }
    t
}

/// The snapshot figures' claims, on each panel's mean error (in panel order).
fn snapshot_checks(id: &str, errors_m: &[f64]) -> Vec<Check> {
    let err = |k: usize| errors_m.get(k).copied().unwrap_or(f64::INFINITY);
    let last = errors_m.len().saturating_sub(1);
    match id {
        "fig2" => vec![Check {
            explain: Explain::Nothing,
            claim: "motor babbling's estimate is far worse than goal babbling's".into(),
            measured: format!("motor {}, goal {}", cm(err(0)), cm(err(1))),
            holds: err(0) > 5.0 * err(1),
        }],
        "fig3" => vec![Check {
            explain: Explain::Nothing,
            claim: "plain goal-directed exploration does not reach the whole range".into(),
            measured: format!("error after the last snapshot {}", cm(err(last))),
            holds: err(last) > 0.1,
        }],
        "fig5" => vec![Check {
            explain: Explain::Nothing,
            claim: "the estimate reaches an accurate solution after the stages".into(),
            measured: format!(
                "error {} → {} → {} → {}",
                cm(err(0)),
                cm(err(1)),
                cm(err(2)),
                cm(err(3))
            ),
            holds: err(3) < 0.02 && err(0) > err(1) && err(1) > err(2) && err(2) > err(3),
        }],
        "fig6" => vec![Check {
            explain: Explain::Nothing,
            claim: "learning succeeds from both home postures, also the singular one".into(),
            measured: (0..errors_m.len())
                .map(|k| format!("{}: {}", (b'a' + k as u8) as char, cm(err(k))))
                .collect::<Vec<_>>()
                .join(", "),
            holds: !errors_m.is_empty() && errors_m.iter().all(|e| *e < 0.03),
        }],
        "fig9" => vec![Check {
            explain: Explain::Nothing,
            claim: "the reached grid lies close to the target grid (m = 10)".into(),
            measured: format!("mean error {}", cm(err(last))),
            holds: err(last) < 0.02,
        }],
        _ => Vec::new(),
    }
}

const FIG12A_SPEEDUP: &str = "effector noise speeds up the initial bootstrapping";
const FIG12A_CLOSE: &str = "up to σ = 4 cm the final error stays close to the noise-free one";
/// The largest σ (m, as the sweep labels it) of that claim.
const FIG12A_CLOSE_UP_TO: &str = "0.04";

/// What the data say about a missed claim: computed from the figure's own runs and configs,
/// and from the conventions figure when the same report has it. None where we have nothing
/// measured to say.
fn explanation(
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
        .filter(|r| epochs_to(r, threshold_m).is_none())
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

/// The paper's words for each claim the conventions decide.
const FIG7A_WORDS: &str = "Fig. 7a: \"For R = 0.15 or higher, all trials have converged and show \
    a very low performance error [of] 1 to 2 cm\" (R = 1.0 included)";
const FIG8A_WORDS: &str = "Fig. 8a: \"In all cases, the error converges below 2 cm\"";
const FIG12A_WORDS: &str = "Fig. 12a: \"The noise speeds up the initial bootstrapping \
    significantly\"";

/// Per combination: R = 1.0 within 2 cm for both tasks, and noise speeding up bootstrapping.
fn conventions_checks(runs: &[SweepRun]) -> Vec<Check> {
    let mut checks = Vec::new();
    for o in Outcome::all(runs) {
        let name = combination_name(o.combination);
        for (words, experiment) in [(FIG7A_WORDS, "height-R1"), (FIG8A_WORDS, "position-R1")] {
            let run = o.run(experiment);
            let worst = o.finals(experiment).map_or(f64::INFINITY, |s| s.max);
            let diverged = run.map_or(0, |r| r.diverged());
            checks.push(Check {
                explain: Explain::Nothing,
                claim: format!("{name}: {words}"),
                measured: format!("worst trial at R = 1.0 {}, {diverged} diverged", cm(worst)),
                holds: run.is_some() && worst <= 0.02 && diverged == 0,
            });
        }
        let epochs = o.bootstrap_epochs();
        checks.push(Check {
            explain: Explain::Nothing,
            claim: format!("{name}: {FIG12A_WORDS}"),
            measured: format!(
                "epochs to 10 cm at σ = {}",
                NOISE_M
                    .iter()
                    .zip(&epochs)
                    .map(|(s, e)| format!("{} cm: {}", 100.0 * s, epochs_text(*e)))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            holds: o.noise_speeds_up(),
        });
    }
    checks
}

fn conventions_table(runs: &[SweepRun]) -> String {
    let mut t = String::from(
        "| variation_amplitude + gradient_scale | height R = 1.0: final error min / mean / max | \
         position R = 1.0: final error | epochs to 10 cm at σ = 0 / 1 / 2 / 4 cm | \
         noise-free error at the last epoch |\n|---|---|---|---|---|\n",
    );
    for o in Outcome::all(runs) {
        let finals = |e: &str| o.finals(e).map_or("—".to_string(), |s| spread_text(&s));
        let epochs = o
            .bootstrap_epochs()
            .iter()
            .map(|e| epochs_text(*e))
            .collect::<Vec<_>>()
            .join(" / ");
        let clean = o
            .run("noise-0")
            .and_then(|r| r.mean_curve_m().last().copied())
            .map_or("—".to_string(), |(t, e)| {
                format!("{} at epoch {t}", cm(e))
            });
        t.push_str(&format!(
            "| {} | {} | {} | {epochs} | {clean} |\n",
            combination_name(o.combination),
            finals("height-R1"),
            finals("position-R1"),
        ));
    }
    t
}

fn sweep_table(plan: &SweepPlan, runs: &[SweepRun]) -> String {
    let mut t = format!(
        "| {} | trials | diverged | final error min / mean / max | epochs to 10 cm | epochs to 2 cm |\n|---|---|---|---|---|---|\n",
        plan.axis_label()
    );
    for r in runs {
        let f = finals(r).map_or("—".to_string(), |s| spread_text(&s));
        t.push_str(&format!(
            "| {} | {} | {} | {f} | {} | {} |\n",
            plan.display_value(&r.label),
            r.trials.len(),
            r.diverged(),
            epochs_text(epochs_to(r, 0.1)),
            epochs_text(epochs_to(r, 0.02)),
        ));
    }
    t
}

/// `to` relative to directory `from` when it lies inside it, else as given.
fn relative(from: &Path, to: &Path) -> PathBuf {
    let canon = |p: &Path| std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf());
    let (from, to_c) = (canon(from), canon(to));
    to_c.strip_prefix(&from)
        .map(Path::to_path_buf)
        .unwrap_or_else(|_| to.to_path_buf())
}

fn machine() -> String {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines().find_map(|l| {
                l.strip_prefix("model name")
                    .map(|r| r.trim_start_matches([' ', '\t', ':']).to_string())
            })
        })
        .unwrap_or_else(|| "unknown CPU".into());
    format!("{cores} threads, {cpu}")
}

/// The whole report, as Markdown; image links are relative to the report's directory.
/// One figure's part of the report: its line in the table and its section.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FigurePart {
    pub id: String,
    /// Claims that hold, of `claims`.
    pub held: usize,
    pub claims: usize,
    pub wall_secs: f64,
    /// The section from its heading to its checks, without the image (whose path depends on
    /// where the report is written).
    pub section: String,
}

/// The report of the figures `made`, as `babble figure --report` writes it.
pub fn markdown(made: &[Made], scale: &Scale, out_dir: &Path, report_path: &Path) -> String {
    let conventions_runs = made.iter().find_map(|m| match (&m.content, m.figure.plan) {
        (Content::Sweep { runs, .. }, Plan::Conventions) => Some(runs.as_slice()),
        _ => None,
    });
    let parts: Vec<FigurePart> = made
        .iter()
        .map(|m| FigurePart::of(m, conventions_runs))
        .collect();
    assemble(&parts, scale, out_dir, report_path)
}

impl FigurePart {
    /// `m`'s part; `conventions_runs`, when the conventions figure ran too, explain the misses
    /// its runs account for.
    pub fn of(m: &Made, conventions_runs: Option<&[SweepRun]>) -> Self {
        let mut sections = String::new();
        let checks = match (&m.content, m.figure.plan) {
            (Content::Sweep { runs, .. }, Plan::Conventions) => conventions_checks(runs),
            (Content::Sweep { runs, .. }, _) => sweep_checks(m.figure.id, runs),
            (Content::Snapshots(shots), _) => {
                let errors_m: Vec<f64> = shots
                    .panels
                    .iter()
                    .map(|p| p.snapshot.error.mean_m)
                    .collect();
                snapshot_checks(m.figure.id, &errors_m)
            }
            (Content::Reach(reach), _) => reach_checks(&reach.joints, &reach.corner_errors_m),
        };
        let held = checks.iter().filter(|c| c.holds).count();
        sections.push_str(&format!(
            "\n## {}\n\n**{}**\n\n",
            m.figure.id, m.figure.title
        ));
        sections.push_str(&format!("*Paper:* {}\n\n", m.figure.paper));
        match (&m.content, m.figure.plan) {
            (Content::Sweep { runs, sweep }, Plan::Sweep(plan) | Plan::Solvers(plan)) => {
                let c = sweep.points.first().map(|p| &p.config);
                if let Some(c) = c {
                    sections.push_str(&format!(
                        "*babble:* {} trials × {} epochs per value, seed {}.\n\n",
                        c.trials, c.epochs, c.seed
                    ));
                }
                sections.push_str(&sweep_table(&plan, runs));
                sections.push('\n');
            }
            (Content::Sweep { runs, sweep }, Plan::Conventions) => {
                let order = conventions::display_order();
                let height = sweep.points.first().map(|p| &p.config);
                let position = sweep.points.get(1).map(|p| &p.config);
                let noise = sweep.points.get(2).map(|p| &p.config);
                if let (Some(h), Some(p), Some(n)) = (height, position, noise) {
                    sections.push_str(&format!(
                        "*babble:* every combination runs the height task at R = 1.0 ({} trials × \
                         {} epochs), the position task at R = 1.0 ({} × {}) and the position task \
                         under effector noise ({} × {} epochs), seed {}. The defaults, used by \
                         the presets, the window and every other figure, are the first row: \
                         `variation_amplitude = \"{}\"`, `gradient_scale = \"{}\"`.\n\n",
                        h.trials,
                        h.epochs,
                        p.trials,
                        p.epochs,
                        n.trials,
                        n.epochs,
                        h.seed,
                        order[0].0.name(),
                        order[0].1.name(),
                    ));
                }
                sections.push_str(&conventions_table(runs));
                let checks = conventions_checks(runs);
                let per = checks.len() / order.len().max(1);
                let held: Vec<String> = order
                    .iter()
                    .zip(checks.chunks(per.max(1)))
                    .map(|(c, cs)| {
                        format!(
                            "{} {} of {}",
                            combination_name(*c),
                            cs.iter().filter(|c| c.holds).count(),
                            cs.len()
                        )
                    })
                    .collect();
                sections.push_str(&format!(
                    "\nDeciding claims that hold: {}.\n\n",
                    held.join("; ")
                ));
            }
            (Content::Reach(reach), _) => {
                let c = &reach.config;
                sections.push_str(&format!(
                    "*babble:* one trial of `{}` ({} epochs, P = {}, R = {}, seed {}), mean \
                     error {} over X*.\n\n",
                    reach_figure::PRESET,
                    c.epochs,
                    c.degree,
                    c.range_rad,
                    c.seed,
                    cm(reach.snapshot.error.mean_m)
                ));
                sections.push_str(&reach_table(reach));
                sections.push('\n');
            }
            (Content::Snapshots(shots), _) => {
                sections.push_str(&format!("*babble:* {}\n\n", shots.note));
                for p in &shots.panels {
                    sections.push_str(&format!("- {}\n", p.caption));
                }
                sections.push('\n');
            }
            _ => {}
        }
        for c in &checks {
            sections.push_str(&format!(
                "- {} **{}**: {}.\n",
                if c.holds { "✓" } else { "✗" },
                c.claim,
                c.measured
            ));
            // The conventions figure is itself the explanation of its misses.
            if !c.holds && !matches!(m.figure.plan, Plan::Conventions) {
                let why = explanation(c, &m.content, conventions_runs)
                    .unwrap_or_else(|| "We have no measured explanation for this yet.".into());
                sections.push_str(&format!("  *Differs.* {why}\n"));
            }
        }
        Self {
            id: m.figure.id.to_string(),
            held,
            claims: checks.len(),
            wall_secs: m.wall_secs,
            section: sections,
        }
    }
}

/// The report from each figure's part, in order.
pub fn assemble(parts: &[FigurePart], scale: &Scale, out_dir: &Path, report_path: &Path) -> String {
    let report_dir = report_path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let total_secs: f64 = parts.iter().map(|m| m.wall_secs).sum();
    let slowest = parts
        .iter()
        .max_by(|a, b| a.wall_secs.total_cmp(&b.wall_secs));
    let mut md = String::from("# Reproducing Rolf, Steil & Gienger (2010)\n\n");
    // The figures as they were asked for: `all`, or their IDs.
    let ids = if parts.len() == super::FIGURES.len() {
        "all".to_string()
    } else {
        parts
            .iter()
            .map(|m| m.id.as_str())
            .collect::<Vec<_>>()
            .join(" ")
    };
    md.push_str(&format!(
        "Generated by `babble figure {ids}{}{}{}{} --out {} --report {}`. Scale: {}. Machine: {}.\n\n",
        if scale.quick { " --quick" } else { "" },
        scale
            .trials
            .map_or(String::new(), |t| format!(" --trials {t}")),
        scale.seed.map_or(String::new(), |s| format!(" --seed {s}")),
        scale
            .sets
            .iter()
            .map(|s| format!(" --set {s}"))
            .collect::<String>(),
        out_dir.display(),
        report_path.display(),
        if scale.quick {
            "`--quick` (few trials and epochs: NOT the paper's scale, numbers are not comparable)"
        } else {
            "the paper's trial counts and epochs"
        },
        machine(),
    ));
    md.push_str(&format!(
        "Experiment time: {:.0} s in all{} (each figure's wall time when its experiment ran; a \
         figure redrawn from earlier data keeps that run's time). Each figure's configs are in `ID.toml` beside it, \
         its data in `ID.csv`; every number below is computed from that data.\n\n",
        total_secs,
        slowest.map_or(String::new(), |m| format!(
            "; slowest figure {} ({:.0} s)",
            m.id, m.wall_secs
        )),
    ));
    md.push_str("| figure | claims that hold | time |\n|---|---|---|\n");
    let mut sections = String::new();
    for part in parts {
        md.push_str(&format!(
            "| [{}](#{}) | {} of {} | {:.0} s |\n",
            part.id, part.id, part.held, part.claims, part.wall_secs
        ));
        sections.push_str(&part.section);
        let png = relative(report_dir, &out_dir.join(format!("{}.png", part.id)));
        sections.push_str(&format!("\n![{}]({})\n", part.id, png.display()));
    }
    md.push_str(&sections);
    md
}

#[cfg(test)]
#[path = "report_checks_tests.rs"]
mod checks_tests;
