//! The reproduction report: for every figure, the paper's stated result, ours measured from the
//! data just plotted, a check of each claim the paper makes that our data can test, the figure,
//! and, where a check fails, what we think causes the difference. This file writes it as
//! Markdown; the checks are in `report_checks`, the explanations in `report_explanations`.

use std::path::{Path, PathBuf};

use super::conventions::{self, Outcome, combination_name};
use super::reach_figure::{self, ReachFigure};
use super::report_checks::{
    cm, conventions_checks, epochs_text, finals, reach_checks, snapshot_checks, spread_text,
    sweep_checks,
};
use super::report_explanations::explanation;
use super::report_samples::{samples_checks, samples_table};
use super::{Content, Made, Scale};
use crate::experiment::SweepRun;
use crate::experiment::figure_catalog::{Plan, SweepPlan};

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
            epochs_text(r.epochs_to(0.1)),
            epochs_text(r.epochs_to(0.02)),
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
            (Content::Sweep { runs, .. }, Plan::Samples(panels)) => {
                samples_checks(m.figure.id, panels, runs)
            }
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
            (Content::Sweep { runs, sweep }, Plan::Samples(panels)) => {
                if let Some(c) = sweep.points.first().map(|p| &p.config) {
                    sections.push_str(&format!(
                        "*babble:* {} trials per learner, seed {}; a batch learner's samples \
                         are its epochs times an epoch's samples. Each learner's keys are in \
                         `{}.toml`.\n\n",
                        c.trials, c.seed, m.figure.id
                    ));
                }
                sections.push_str(&samples_table(panels, runs));
                sections.push('\n');
            }
            (Content::Reach(reach), _) => {
                let c = &reach.config;
                sections.push_str(&format!(
                    "*babble:* one trial of `{}` ({} epochs, P = {}, R = {}, seed {}), mean \
                     error {} over X*.\n\n",
                    reach_figure::PRESET,
                    c.epochs,
                    c.degree,
                    c.range().0,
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
    let is_online =
        |part: &FigurePart| super::figure_catalog::find(&part.id).is_some_and(|f| f.is_online());
    let online = parts.iter().filter(|p| is_online(p)).count();
    let mut md = String::from(match (online, parts.len() - online) {
        (0, _) => "# Reproducing Rolf, Steil & Gienger (2010)\n\n",
        (_, 0) => "# Online goal babbling (Rolf, Steil & Gienger 2011) against batch\n\n",
        _ => "# Reproducing Rolf, Steil & Gienger (2010), and online goal babbling (2011)\n\n",
    });
    // The figures as they were asked for: `all`, `online`, or their IDs.
    let of_group = |online: bool| {
        super::FIGURES
            .iter()
            .filter(move |f| f.is_online() == online)
    };
    let ids = if parts
        .iter()
        .map(|p| p.id.as_str())
        .eq(of_group(false).map(|f| f.id))
    {
        "all".to_string()
    } else if parts
        .iter()
        .map(|p| p.id.as_str())
        .eq(of_group(true).map(|f| f.id))
    {
        "online".to_string()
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
        match (scale.quick, scale.trials) {
            (true, _) => "`--quick` (few trials and epochs: NOT the paper's scale, numbers are \
                          not comparable)"
                .to_string(),
            (false, Some(t)) => format!(
                "full length (each run's own epochs or samples), {t} trials per run instead of \
                 the paper's counts"
            ),
            (false, None) => "the paper's trial counts and epochs".to_string(),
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
