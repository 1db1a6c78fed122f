//! What several subcommands take alike: where the keys come from, the output directory, and
//! the error for arguments that do not fit together.

use std::path::PathBuf;

use clap::Args;

use babble::experiment::output_dir::{OutputDir, OutputError};
use babble::experiment::output_files::OutputKind;

use super::robot_task::target_count;
use babble::experiment::{Config, ConfigError, ConfigSource};

/// Where the config comes from: a preset or a file, or neither (the defaults, e.g. with
/// `--set robot=FILE`), then `--set`s.
#[derive(Args, Clone, Debug)]
#[group(required = false, multiple = false, id = "source")]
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

    /// The config of these sources and `overrides`, and for a tree robot the share of X* it
    /// reaches from home, saying on stderr which keys gave way to a robot set with
    /// `--set robot=` and how many targets are out of reach.
    pub fn load(&self, overrides: &[String]) -> Result<(Config, Option<f64>), ConfigError> {
        let (config, note) = self.with_overrides(overrides).load_with_note()?;
        print_note(note);
        let share = config.reachable_share();
        print_note(unreachable_note(&config, share));
        Ok((config, share))
    }

    /// [`SourceArgs::load`]'s table, not yet checked, for a command that varies keys first.
    pub fn table(&self, overrides: &[String]) -> Result<toml::Table, ConfigError> {
        let (table, note) = self.with_overrides(overrides).table_with_note()?;
        print_note(note);
        Ok(table)
    }
}

/// A note when some of a tree robot's targets are out of its reach from home, `share` of them
/// (`Config::reachable_share`) being within it.
pub fn unreachable_note(config: &Config, share: Option<f64>) -> Option<String> {
    let share = share?;
    let count = target_count(config);
    (share < 1.0).then(|| {
        let out = count - (share * count as f64).round() as usize;
        format!(
            "{out} of the {count} targets of X* are out of the robot's reach from home; \
             `babble robot task {}` suggests a reachable X*",
            config.robot
        )
    })
}

/// One line on stderr, beside the results on stdout.
pub fn print_note(note: Option<String>) {
    if let Some(note) = note {
        eprintln!("note: {note}");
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

/// A user error: printed as one line, exit status 2.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UsageError(pub String);
