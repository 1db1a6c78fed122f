//! `babble figure`

use std::path::PathBuf;

use anyhow::Context;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};

use babble::experiment::config::parse_override;
use babble::experiment::output_dir::OutputDir;
use babble::experiment::output_files::OutputKind;
use babble::experiment::shard::ShardSpec;
use babble::figures::{self, FIGURES, Figure, Made, Scale};

use super::args::UsageError;
use super::progress::{epochs_bar, print_shard_written};
use super::stdout;

#[derive(Args)]
pub struct FigureArgs {
    /// One or more figure IDs (see `--list`), `all` (the 2010 paper's figures) or `online`
    /// (online goal babbling's).
    #[arg(value_name = "ID", required_unless_present = "list")]
    pub ids: Vec<String>,
    /// List the figure IDs and what each shows.
    #[arg(long)]
    pub list: bool,
    /// Few trials and epochs: every figure in a few minutes (for tests and a first look). A
    /// value given with --trials or --set (trials, epochs, eval_every) is kept.
    #[arg(long)]
    pub quick: bool,
    /// Trials per value, instead of the paper's (or --quick's) count.
    #[arg(long, value_name = "N")]
    pub trials: Option<usize>,
    /// Base seed; trial k of every run uses stream k of it.
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// KEY=VALUE applied to every config the figure runs (as for `babble run`; a sweep figure's
    /// own key still takes each of its values). Repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// Run again even if the output directory holds the same experiment's data, and write into
    /// DIR even if it holds other files (babble's from other commands are removed, files babble
    /// did not write are left alone).
    #[arg(long)]
    pub force: bool,
    /// Also write a Markdown report that sets the paper's results beside ours.
    #[arg(long, value_name = "FILE")]
    pub report: Option<PathBuf>,
    /// Run only the I-th of N balanced slices of the figures' (config, trial) pairs (a figure
    /// that runs one trial goes whole to one slice) and write them as a shard into --out;
    /// `babble merge` combines the N shards into the figures' files and the report.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Output directory (created if needed).
    #[arg(long, value_name = "DIR", required_unless_present = "list")]
    pub out: Option<PathBuf>,
}

pub fn main(args: FigureArgs) -> anyhow::Result<()> {
    if args.list {
        let width = FIGURES.iter().map(|f| f.id.len()).max().unwrap_or(0);
        for f in FIGURES {
            stdout::line(format_args!("{:<width$}  {}", f.id, f.title))?;
        }
        return Ok(());
    }
    let (false, Some(out)) = (args.ids.is_empty(), args.out.as_ref()) else {
        return Err(
            UsageError("give figure IDs (or `all`, or `online`) and --out DIR".into()).into(),
        );
    };
    let mut chosen: Vec<&'static Figure> = Vec::new();
    for id in &args.ids {
        let group: Vec<&'static Figure> = match id.as_str() {
            "all" => FIGURES.iter().filter(|f| !f.is_online()).collect(),
            "online" => FIGURES.iter().filter(|f| f.is_online()).collect(),
            _ => vec![figures::find(id)?],
        };
        // Each figure once, in the order given.
        for figure in group {
            if !chosen.iter().any(|f| f.id == figure.id) {
                chosen.push(figure);
            }
        }
    }
    if args.trials == Some(0) {
        return Err(UsageError("--trials must be at least 1".into()).into());
    }
    if let Some(report) = &args.report {
        babble::experiment::output::check_writable_target(report)
            .map_err(|e| UsageError(e.to_string()))?;
        check_report_dir(report, out)?;
    }
    refuse_learning_sets(&args.sets)?;
    let scale = Scale {
        quick: args.quick,
        trials: args.trials,
        seed: args.seed,
        sets: args.sets.clone(),
    };
    // Check every figure's configs before running any, so a bad value fails at once.
    let planned: Vec<u64> = chosen
        .iter()
        .map(|f| figures::planned_epochs(f, &scale))
        .collect::<Result<_, _>>()?;
    let shard: Option<ShardSpec> = args.shard.as_deref().map(str::parse).transpose()?;
    if shard.is_some() && args.report.is_some() {
        return Err(UsageError(
            "--shard writes no report: give --report to `babble merge`, which writes it from \
             every shard"
                .into(),
        )
        .into());
    }
    if let Some(spec) = shard {
        let out_dir = OutputDir::claim(out, OutputKind::Shard, &[], args.force)?;
        let total: u64 = planned.iter().sum();
        let bar = epochs_bar(total.div_ceil(spec.count as u64));
        let secs = figures::shard::run_shard(&chosen, &scale, spec, &out_dir, &|n| bar.inc(n))?;
        bar.finish_and_clear();
        print_shard_written(spec, "", out, secs)?;
        return Ok(());
    }
    let out_dir = claim_figure_dir(out, args.report.as_deref(), args.force)?;
    let mut made: Vec<Made> = Vec::new();
    for (figure, epochs) in chosen.iter().zip(planned) {
        let bar = ProgressBar::new(epochs).with_style(
            ProgressStyle::with_template(
                "{prefix:>8} {bar:40} {percent:>3}% {human_pos}/{human_len} epochs, {eta} left",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar.set_prefix(figure.id);
        let result = figures::make(figure, &scale, &out_dir, args.force, &|n| bar.inc(n));
        bar.finish_and_clear();
        let m = result.with_context(|| format!("figure {}", figure.id))?;
        let how = if m.reused {
            format!(
                "redrawn from the same experiment's data ({:.1} s when run; --force to rerun)",
                m.wall_secs
            )
        } else {
            format!("{:.1} s", m.wall_secs)
        };
        stdout::line(format_args!(
            "{:<8} {} ({how})",
            figure.id,
            out.join(format!("{}.png", figure.id)).display()
        ))?;
        made.push(m);
    }
    if let Some(path) = &args.report {
        let text = figures::report::markdown(&made, &scale, out, path);
        babble::experiment::output::write_atomic(path, text.as_bytes())?;
        stdout::line(format_args!("report   {}", path.display()))?;
    }
    Ok(())
}

/// Refuses a report whose directory is missing or not a directory, before the figures run:
/// otherwise the report fails only after all the drawing. `out`, and the directories above it,
/// are created when it is claimed, so a report there is fine.
pub fn check_report_dir(report: &std::path::Path, out: &std::path::Path) -> Result<(), UsageError> {
    let dir = report
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    let problem = match std::fs::metadata(dir) {
        Ok(m) if m.is_dir() => return Ok(()),
        Ok(_) => "is not a directory",
        Err(_) if lexical(out).starts_with(lexical(dir)) => return Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => "does not exist",
        Err(_) => "cannot be read",
    };
    Err(UsageError(format!(
        "cannot write {}: its directory {} {problem}",
        report.display(),
        dir.display()
    )))
}

/// `path` without its `.` components, so `./figs` and `figs` compare equal.
fn lexical(path: &std::path::Path) -> std::path::PathBuf {
    path.components()
        .filter(|c| !matches!(c, std::path::Component::CurDir))
        .collect()
}

/// Claims `out` for figures; a report written into it is one of this command's files there.
pub fn claim_figure_dir(
    out: &std::path::Path,
    report: Option<&std::path::Path>,
    force: bool,
) -> Result<OutputDir, babble::experiment::output_dir::OutputError> {
    let report_here: Vec<String> = report
        .iter()
        .filter(|r| same_dir(r.parent(), out))
        .filter_map(|r| r.file_name().map(|n| n.to_string_lossy().into_owned()))
        .collect();
    OutputDir::claim(out, OutputKind::Figure, &report_here, force)
}

/// Whether `parent` (of a file path) is the directory `dir`.
fn same_dir(parent: Option<&std::path::Path>, dir: &std::path::Path) -> bool {
    let parent = parent
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    match (parent.canonicalize(), dir.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => parent == dir,
    }
}

/// Each figure says how its learners learn: `--set learning=…` is refused before anything runs.
fn refuse_learning_sets(sets: &[String]) -> anyhow::Result<()> {
    for set in sets {
        let (key, _) = parse_override(set)?;
        if key == "learning" {
            return Err(UsageError(
                "`learning`: each figure sets how its learners learn; the 2010 paper's figures \
                 learn in batch, and `babble figure online` draws online goal babbling against \
                 it"
                .into(),
            )
            .into());
        }
    }
    Ok(())
}
