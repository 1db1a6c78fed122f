//! The report's checks: each claim the paper makes that our data can test, tested on the data
//! just plotted, and what to measure should it not hold.

use super::conventions::{NOISE_M, Outcome, combination_name};
use crate::engine::learn::joint_use::{JointUse, irrelevant_range, relevant_used};
use crate::experiment::SweepRun;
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
    /// A missed order of speeds against samples: how each (faster, slower) pair of runs, by
    /// label, compares at this later threshold and at the end.
    LaterOrder(Vec<(String, String)>, f64),
    /// Fig. 12a's speed-up under effector noise: the gradient scale decides it.
    NoiseSpeedup,
    /// Fig. 12a's final error under effector noise: regression dilution on this grid.
    NoiseAttenuation,
}

pub(super) fn cm(m: f64) -> String {
    format!("{:.2} cm", 100.0 * m)
}

pub(super) fn spread_text(s: &Spread) -> String {
    format!(
        "{:.2} / {:.2} / {:.2} cm",
        100.0 * s.min,
        100.0 * s.mean,
        100.0 * s.max
    )
}

pub(super) fn finals(run: &SweepRun) -> Option<Spread> {
    Spread::of(&run.finals_m())
}

/// The mean curve at the first evaluation at or after `epoch`.
pub(super) fn error_at(run: &SweepRun, epoch: u64) -> Option<f64> {
    run.mean_curve_m()
        .into_iter()
        .find(|(t, _)| *t >= epoch)
        .map(|(_, e)| e)
}

pub(super) fn epochs_text(e: Option<u64>) -> String {
    e.map_or("never".to_string(), |t| t.to_string())
}

pub(super) fn run<'a>(runs: &'a [SweepRun], label: &str) -> Option<&'a SweepRun> {
    runs.iter().find(|r| r.label == label)
}

pub(super) fn mean_of(runs: &[SweepRun], label: &str) -> f64 {
    run(runs, label)
        .and_then(finals)
        .map_or(f64::INFINITY, |s| s.mean)
}

pub(super) fn max_of(runs: &[SweepRun], label: &str) -> f64 {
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
        .map(|l| run(runs, l).and_then(|r| r.epochs_to(threshold_m)))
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
    let to = |l: &str| run(runs, l).and_then(|r| r.epochs_to(threshold_m));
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

pub(super) fn sweep_checks(id: &str, runs: &[SweepRun]) -> Vec<Check> {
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
        .map(|r| (r.label.clone(), r.epochs_to(threshold_m)))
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
pub(super) fn reach_checks(joints: &[JointUse], corner_errors_m: &[f64]) -> Vec<Check> {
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

/// The snapshot figures' claims, on each panel's mean error (in panel order).
pub(super) fn snapshot_checks(id: &str, errors_m: &[f64]) -> Vec<Check> {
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
pub(super) const FIG12A_CLOSE_UP_TO: &str = "0.04";

/// The paper's words for each claim the conventions decide.
const FIG7A_WORDS: &str = "Fig. 7a: \"For R = 0.15 or higher, all trials have converged and show \
    a very low performance error [of] 1 to 2 cm\" (R = 1.0 included)";
const FIG8A_WORDS: &str = "Fig. 8a: \"In all cases, the error converges below 2 cm\"";
const FIG12A_WORDS: &str = "Fig. 12a: \"The noise speeds up the initial bootstrapping \
    significantly\"";

/// Per combination: R = 1.0 within 2 cm for both tasks, and noise speeding up bootstrapping.
pub(super) fn conventions_checks(runs: &[SweepRun]) -> Vec<Check> {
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

#[cfg(test)]
#[path = "report_checks_tests.rs"]
mod checks_tests;
