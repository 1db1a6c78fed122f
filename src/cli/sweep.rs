//! `babble sweep`

use std::path::PathBuf;

use anyhow::Context;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};

use babble::experiment::output::{final_error_line, write_atomic};
use babble::experiment::sweep::sweep_csv;
use babble::experiment::{Sweep, SweepSummary};

use super::SourceArgs;

#[derive(Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub source: SourceArgs,
    /// Override a config key for every value (repeatable, applied in order).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// The config key to vary, e.g. `range_rad`.
    #[arg(long, value_name = "KEY")]
    pub param: String,
    /// Its values, comma-separated, each written as for `--set` (e.g. `0.05,0.1,0.2`).
    #[arg(long, value_name = "V1,V2,...", value_delimiter = ',', required = true)]
    pub values: Vec<String>,
    /// Output directory (created if needed).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
}

pub fn main(args: SweepArgs) -> anyhow::Result<()> {
    let table = args.source.with_overrides(&args.set).table()?;
    let sweep = Sweep::new(&table, &args.param, &args.values)?;
    let bar = ProgressBar::new(sweep.total_epochs()).with_style(
        ProgressStyle::with_template(
            "{bar:40} {percent:>3}% {human_pos}/{human_len} epochs, {eta} left",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let (runs, wall_secs) = sweep.run_timed(&|n| bar.inc(n));
    bar.finish_and_clear();
    let summary = SweepSummary::new(&sweep.key, &runs, wall_secs);
    let out = &args.out;
    let write = |name: &str, contents: &[u8]| write_atomic(&out.join(name), contents);
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    write("sweep.csv", sweep_csv(&runs, false).as_bytes())?;
    write(
        "summary.json",
        serde_json::to_string_pretty(&summary)?.as_bytes(),
    )?;
    write("config.toml", sweep.to_toml().as_bytes())?;
    for v in &summary.values {
        let errors = final_error_line(v.final_error_m);
        println!(
            "{} = {}: {errors}; {} of {} diverged",
            sweep.key, v.value, v.diverged, v.trials
        );
    }
    println!("{:.1} s", wall_secs);
    Ok(())
}
