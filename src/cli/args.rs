//! What several subcommands take alike: where the keys come from, the output directory, and
//! the error for arguments that do not fit together.

use std::path::PathBuf;

use clap::Args;

use babble::experiment::ConfigSource;
use babble::experiment::output_dir::{OutputDir, OutputError};
use babble::experiment::output_files::OutputKind;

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

/// A user error: printed as one line, exit status 2.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UsageError(pub String);
