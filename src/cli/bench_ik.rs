//! `babble bench --ik`: learns each setup, then prints every IK method's figures side by side
//! and how they compare with the goals.

use babble::experiment::ik_bench::{
    DLS_FROM_HOME, IK_SETUPS, IkBenchOptions, IkSetupReport, K_FROM_HOME, LEARNED,
    LEARNED_AND_REFINED, LearnedSetup, learn_all, measure,
};
use babble::experiment::ik_bench_methods::NumericIk;
use babble::experiment::ik_bench_stats::MethodStats;

use super::stdout;

/// How to get the `k` rows in a build without them.
#[cfg(not(feature = "ik-baseline"))]
const BASELINE_HINT: &str = "build with the `ik-baseline` feature for these rows: \
                             cargo run --release --features ik-baseline -- bench --ik";

/// The goals the figures are read against.
const LEARNED_QUERIES_PER_SEC_GOAL: f64 = 5e6;
const REFINED_SHARE_GOAL: f64 = 0.99;
const TIME_RATIO_GOAL: f64 = 1.0 / 3.0;
const JUMP_GOAL_RAD: f64 = 0.05;

pub fn main(epochs: Option<u64>, json: bool) -> anyhow::Result<()> {
    let options = IkBenchOptions {
        epochs,
        ..IkBenchOptions::default()
    };
    eprintln!(
        "learning {} setups, {} at a time ...",
        IK_SETUPS.len(),
        rayon::current_num_threads()
    );
    let learned = learn_all(IK_SETUPS, options.epochs)?;
    let mut reports = Vec::new();
    let mut notes = Vec::new();
    for setup in &learned {
        eprintln!("measuring {} on one thread ...", setup.setup.name);
        let mut numeric = match baseline(setup, &options) {
            Ok(b) => Some(b),
            Err(note) => {
                notes.push((setup.setup.name, note));
                None
            }
        };
        let numeric = numeric.as_mut().map(|b| &mut **b as &mut dyn NumericIk);
        reports.push(measure(setup, &options, numeric));
    }
    if json {
        let json = serde_json::json!({
            "cpu": cpu_model(),
            "tolerance_m": options.refine.tolerance_m,
            "setups": reports,
            "baseline_missing": notes.iter().map(|(s, n)| serde_json::json!({"setup": s, "why": n})).collect::<Vec<_>>(),
        });
        return stdout::line(format_args!("{}", serde_json::to_string_pretty(&json)?));
    }
    print_header(&options)?;
    for report in &reports {
        print_setup(report, &notes)?;
    }
    print_goals(&reports)
}

#[cfg(feature = "ik-baseline")]
fn baseline(setup: &LearnedSetup, options: &IkBenchOptions) -> Result<Box<dyn NumericIk>, String> {
    babble::experiment::ik_baseline::KBaseline::new(
        &setup.config,
        options.refine.tolerance_m,
        options.refine.max_steps,
    )
    .map(|b| Box::new(b) as Box<dyn NumericIk>)
    .map_err(|e| e.to_string())
}

#[cfg(not(feature = "ik-baseline"))]
fn baseline(
    _setup: &LearnedSetup,
    _options: &IkBenchOptions,
) -> Result<Box<dyn NumericIk>, String> {
    Err(BASELINE_HINT.to_string())
}

/// The CPU's model name as Linux reports it.
pub(super) fn cpu_model() -> Option<String> {
    let info = std::fs::read_to_string("/proc/cpuinfo").ok()?;
    info.lines()
        .find(|l| l.starts_with("model name"))
        .and_then(|l| l.split_once(':'))
        .map(|(_, name)| name.trim().to_string())
}

fn print_header(options: &IkBenchOptions) -> anyhow::Result<()> {
    let r = &options.refine;
    stdout::line(format_args!(
        "single thread{}; success: within {:.1} mm; DLS: at most {} steps, damping {} m; \
         {} random targets in X*'s box (seed {}); reachable: reached by some method, or by \
         DLS from one of {} random postures",
        cpu_model().map(|c| format!(" on {c}")).unwrap_or_default(),
        r.tolerance_m * 1e3,
        r.max_steps,
        r.damping_m,
        options.random_targets,
        options.random_seed,
        options.restarts,
    ))
}

fn print_setup(report: &IkSetupReport, notes: &[(&str, String)]) -> anyhow::Result<()> {
    stdout::line(format_args!(
        "\n{} ({}): m = {}, n = {}, learned for {} epochs in {:.1} s",
        report.setup,
        report.robot,
        report.joints,
        report.inputs,
        report.epochs,
        report.learn_seconds
    ))?;
    stdout::line(format_args!(
        "  {:<18} {:>12} {:>9} {:>10} {:>7} {:>10} {:>10}",
        "method", "queries/s", "success", "reachable", "steps", "mean mm", "worst mm"
    ))?;
    let note = notes.iter().find(|(s, _)| *s == report.setup);
    for set in &report.target_sets {
        stdout::line(format_args!(
            "  {}: {} targets, {} reachable ({} only from a random start)",
            set.targets, set.count, set.reachable, set.reachable_from_random_starts
        ))?;
        for stats in &set.methods {
            print_method(stats)?;
        }
        if let Some((_, why)) = note {
            stdout::line(format_args!("  {:<18} {why}", K_FROM_HOME))?;
        }
    }
    stdout::line(format_args!(
        "  line of {} targets through X*'s box, corner to corner: largest joint jump between \
         neighbours",
        report.line_targets
    ))?;
    for line in &report.line {
        let prismatic = line
            .jumps
            .largest_m
            .map(|m| format!(", prismatic {:.1} mm", m * 1e3))
            .unwrap_or_default();
        stdout::line(format_args!(
            "  {:<18} {:.4} rad{prismatic} ({} of {} reached)",
            line.method, line.jumps.largest_rad, line.reached, report.line_targets
        ))?;
    }
    if let Some((_, why)) = note {
        stdout::line(format_args!("  {:<18} {why}", K_FROM_HOME))?;
    }
    Ok(())
}

fn print_method(stats: &MethodStats) -> anyhow::Result<()> {
    let steps = stats
        .mean_steps
        .map(|s| format!("{s:.1}"))
        .unwrap_or_else(|| "-".into());
    stdout::line(format_args!(
        "  {:<18} {:>12.0} {:>8.1}% {:>9.1}% {:>7} {:>10.4} {:>10.4}",
        stats.method,
        stats.queries_per_sec,
        stats.success_share * 1e2,
        stats.reachable_success_share * 1e2,
        steps,
        stats.mean_error_m * 1e3,
        stats.worst_error_m * 1e3
    ))
}

/// One method's figures on the random targets in the box.
fn random_stats<'a>(report: &'a IkSetupReport, method: &str) -> Option<&'a MethodStats> {
    report
        .target_sets
        .iter()
        .find(|s| s.targets == "random in box")?
        .methods
        .iter()
        .find(|m| m.method == method)
}

fn verdict(met: bool) -> &'static str {
    if met { "met" } else { "MISSED" }
}

fn print_goals(reports: &[IkSetupReport]) -> anyhow::Result<()> {
    stdout::line(format_args!("\ngoals (random targets in the box)"))?;
    for report in reports {
        let name = report.setup;
        if let Some(learned) = random_stats(report, LEARNED)
            && name.starts_with("humanoid15")
        {
            stdout::line(format_args!(
                "  {name}: g(x*) {:.2} M queries/s, goal ≥ {:.0} M: {}",
                learned.queries_per_sec / 1e6,
                LEARNED_QUERIES_PER_SEC_GOAL / 1e6,
                verdict(learned.queries_per_sec >= LEARNED_QUERIES_PER_SEC_GOAL)
            ))?;
        }
        let Some(refined) = random_stats(report, LEARNED_AND_REFINED) else {
            continue;
        };
        stdout::line(format_args!(
            "  {name}: learned + refine reaches {:.2}% of the reachable targets, goal ≥ {:.0}%: {}",
            refined.reachable_success_share * 1e2,
            REFINED_SHARE_GOAL * 1e2,
            verdict(refined.reachable_success_share >= REFINED_SHARE_GOAL)
        ))?;
        for baseline in [K_FROM_HOME, DLS_FROM_HOME] {
            if let Some(b) = random_stats(report, baseline) {
                let ratio = b.queries_per_sec / refined.queries_per_sec;
                stdout::line(format_args!(
                    "  {name}: learned + refine takes {ratio:.3} of {baseline}'s time per \
                     query, goal ≤ 1/3: {}",
                    verdict(ratio <= TIME_RATIO_GOAL)
                ))?;
            }
        }
        if let Some(line) = report.line.iter().find(|l| l.method == LEARNED_AND_REFINED) {
            let learned = report.line.iter().find(|l| l.method == LEARNED);
            stdout::line(format_args!(
                "  {name}: largest jump along the line: learned {:.4} rad, learned + refine \
                 {:.4} rad, goal ≤ {JUMP_GOAL_RAD} rad: {}",
                learned.map_or(f64::NAN, |l| l.jumps.largest_rad),
                line.jumps.largest_rad,
                verdict(
                    line.jumps.largest_rad <= JUMP_GOAL_RAD
                        && learned.is_some_and(|l| l.jumps.largest_rad <= JUMP_GOAL_RAD)
                )
            ))?;
        }
    }
    Ok(())
}
