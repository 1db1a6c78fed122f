//! `babble merge`: shards of one sweep or of figures, combined into the files one run writes.

use std::path::PathBuf;

use clap::Args;

use babble::experiment::output::{check_writable_target, write_atomic};
use babble::experiment::output_files::OutputKind;
use babble::experiment::shard::{MergeError, read_parts};
use babble::experiment::sweep::write_sweep;
use babble::experiment::sweep_shard::merge_sweep;
use babble::figures;

use super::args::UsageError;
use super::figure::{check_report_dir, claim_figure_dir};
use super::stdout;
use super::sweep::summary_text;

#[derive(Args)]
pub struct MergeArgs {
    /// The shards' directories (each `--out` of a `--shard I/N` run), every one of 1..N once.
    #[arg(value_name = "PART_DIR", required = true)]
    pub parts: Vec<PathBuf>,
    /// Also write the figures' Markdown report, as `babble figure --report` does.
    #[arg(long, value_name = "FILE")]
    pub report: Option<PathBuf>,
    #[command(flatten)]
    pub output: super::args::OutArgs,
}

pub fn main(args: MergeArgs) -> anyhow::Result<()> {
    // Every shard is read and checked to belong with the others before anything is written.
    let parts = read_parts(&args.parts).map_err(MergeError::from)?;
    let command = parts[0]
        .manifest
        .request
        .get("command")
        .and_then(|c| c.as_str())
        .map(str::to_string);
    match command.as_deref() {
        Some("sweep") => {
            if args.report.is_some() {
                return Err(UsageError(
                    "--report is for figures' shards; these are a sweep's".into(),
                )
                .into());
            }
            let (sweep, runs, wall_secs) = merge_sweep(&parts)?;
            let out = args.output.claim(OutputKind::Sweep)?;
            let summary = write_sweep(&out, &sweep, &runs, None, wall_secs)?;
            stdout::print(&summary_text(&sweep.key, &summary))?;
        }
        Some("figure") => {
            if let Some(report) = &args.report {
                check_writable_target(report).map_err(|e| UsageError(e.to_string()))?;
                check_report_dir(report, &args.output.out)?;
            }
            // Checked before the directory is claimed, so a bad set of shards leaves it alone.
            let checked = figures::shard::check(&parts)?;
            let out_dir =
                claim_figure_dir(&args.output.out, args.report.as_deref(), args.output.force)?;
            let merged = figures::shard::merge(&parts, checked, &out_dir)?;
            for (id, secs) in &merged.seconds {
                stdout::line(format_args!(
                    "{:<8} {} ({secs:.1} s in the shards)",
                    id,
                    args.output.out.join(format!("{id}.png")).display()
                ))?;
            }
            if let Some(path) = &args.report {
                let text = figures::report::assemble(
                    &merged.parts,
                    &merged.request.scale,
                    &args.output.out,
                    path,
                );
                write_atomic(path, text.as_bytes())?;
                stdout::line(format_args!("report   {}", path.display()))?;
            }
        }
        _ => {
            return Err(MergeError::Damaged {
                dir: parts[0].dir.clone(),
                what: "its shard.json names no command babble merges".into(),
            }
            .into());
        }
    }
    Ok(())
}
