//! The `babble` command line. Each subcommand lives in its own file.

pub mod bench;
pub mod figure;
pub mod gui;
pub mod keys;
pub mod merge;
pub mod presets;
pub mod render;
pub mod robot;
pub mod run;
pub mod sweep;

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

use babble::experiment::ConfigSource;
use babble::experiment::output_dir::{OutputDir, OutputError, OutputKind};
use babble::experiment::shard::ShardSpec;

#[derive(Parser)]
#[command(
    name = "babble",
    version,
    about = "Goal babbling: learn inverse kinematics by trying to reach"
)]
pub struct Cli {
    /// Without a subcommand, babble opens the visualizer on its default demo.
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Subcommand)]
pub enum Command {
    /// Open the interactive visualizer (the default).
    Gui(gui::GuiArgs),
    /// List the built-in presets.
    Presets,
    /// List every config key: its type, allowed values, default and meaning.
    Keys(keys::KeysArgs),
    /// Run trials of a config in parallel and write config.toml, curves.csv, summary.json.
    Run(run::RunArgs),
    /// Measure single-threaded epochs/s and samples/s on standard setups.
    Bench(bench::BenchArgs),
    /// Run one trial and write its frames as PNG, with no display (software rendering if need be).
    Render(render::RenderArgs),
    /// Run one value of a config key after another and write sweep.csv and summary.json.
    Sweep(sweep::SweepArgs),
    /// Reproduce the paper's figures (some, or `all`) as PNG, SVG, CSV and TOML.
    Figure(figure::FigureArgs),
    /// Combine the shards of a sweep or of figures (`--shard I/N`) into the files one run writes.
    Merge(merge::MergeArgs),
    /// Inspect robots: list the built-ins, show a robot's joints, compute its forward kinematics.
    Robot(robot::RobotArgs),
}

/// Where the config comes from: exactly one of a preset or a file, then `--set`s.
#[derive(Args, Clone, Debug)]
#[group(required = true, multiple = false, id = "source")]
pub struct SourceArgs {
    /// A built-in preset (see `babble presets`).
    #[arg(long, value_name = "NAME", group = "source")]
    pub preset: Option<String>,
    /// A TOML config file.
    #[arg(long, value_name = "FILE", group = "source")]
    pub config: Option<PathBuf>,
}

impl SourceArgs {
    pub fn with_overrides(&self, overrides: &[String]) -> ConfigSource {
        ConfigSource {
            preset: self.preset.clone(),
            file: self.config.clone(),
            overrides: overrides.to_vec(),
        }
    }
}

/// `--out DIR` and `--force`, as `run`, `sweep` and `render` take them.
#[derive(Args, Clone, Debug)]
pub struct OutArgs {
    /// Output directory (created if needed).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Write into DIR even if it holds other files: babble's files from other commands are
    /// removed, files babble did not write are left alone.
    #[arg(long)]
    pub force: bool,
}

impl OutArgs {
    /// Claims the directory for `kind` (see `output_dir`), before any work.
    pub fn claim(&self, kind: OutputKind) -> Result<OutputDir, OutputError> {
        OutputDir::claim(&self.out, kind, &[], self.force)
    }
}

/// A progress bar over `epochs`.
pub fn epochs_bar(epochs: u64) -> indicatif::ProgressBar {
    indicatif::ProgressBar::new(epochs).with_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {percent:>3}% {human_pos}/{human_len} epochs, {eta} left",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    )
}

/// What a `--shard` run prints once its shard is written.
pub fn print_shard_written(spec: ShardSpec, what: &str, out: &std::path::Path, secs: f64) {
    println!(
        "shard {spec}{what} in {} ({secs:.1} s); merge the {} shards with `babble merge DIR... \
         --out DIR`",
        out.display(),
        spec.count
    );
}

/// A user error: printed as one line, exit status 2.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UsageError(pub String);
