//! `babble run`

use anyhow::Context;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};

use babble::experiment::output_files::OutputKind;
use babble::experiment::{run_trials_with, write_run};

use super::args::{OutArgs, SourceArgs, print_note};
use super::stdout;

#[derive(Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub source: SourceArgs,
    /// Override a config key, e.g. `--set range_rad=0.5` (repeatable, applied in order).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Number of trials (same as `--set trials=N`).
    #[arg(long)]
    pub trials: Option<String>,
    /// Epochs per trial (same as `--set epochs=N`).
    #[arg(long)]
    pub epochs: Option<String>,
    /// Base seed (same as `--set seed=S`); trial k uses stream k of it.
    #[arg(long)]
    pub seed: Option<String>,
    #[command(flatten)]
    pub output: OutArgs,
}

/// `--trials 4` is `--set trials=4` applied last, so both get the same checks and messages.
pub fn overrides(set: &[String], named: &[(&str, &Option<String>)]) -> Vec<String> {
    let mut all = set.to_vec();
    for (key, value) in named {
        if let Some(v) = value {
            all.push(format!("{key}={v}"));
        }
    }
    all
}

pub fn main(args: RunArgs) -> anyhow::Result<()> {
    let overrides = overrides(
        &args.set,
        &[
            ("trials", &args.trials),
            ("epochs", &args.epochs),
            ("seed", &args.seed),
        ],
    );
    let (config, reachable_share) = args.source.load(&overrides)?;
    let out = args.output.claim(OutputKind::Run)?;
    let total = config.trials as u64 * config.trial_length();
    let bar = ProgressBar::new(total).with_style(
        ProgressStyle::with_template(&format!(
            "{{bar:40}} {{percent:>3}}% {{human_pos}}/{{human_len}} {}, {{eta}} left",
            config.length_unit()
        ))
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let result = run_trials_with(&config, reachable_share, &|epochs| bar.inc(epochs));
    bar.finish_and_clear();
    let left_out = write_run(&out, &config, &result)
        .with_context(|| format!("writing results to {}", out.path().display()))?;
    for note in left_out {
        print_note(Some(note));
    }
    stdout::line(format_args!("{}", result.summary.line()))
}
