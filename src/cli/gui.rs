//! `babble gui` (and `babble` alone): the interactive visualizer.

use std::path::PathBuf;

use clap::Args;

use babble::app::{self, AutoExit};
use babble::experiment::ConfigSource;

#[derive(Args, Default)]
pub struct GuiArgs {
    /// A built-in preset (default: fig7-height, the 2-DOF height task of Fig. 5).
    #[arg(long, value_name = "NAME", conflicts_with = "config")]
    pub preset: Option<String>,
    /// A TOML config file.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Override a config key (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Save a screenshot of the window here once `--exit-after-epochs` is reached, then exit.
    #[arg(long, value_name = "PATH", requires = "exit_after_epochs")]
    pub screenshot: Option<PathBuf>,
    /// Stop learning after N epochs; with `--screenshot`, save it and exit with status 0.
    #[arg(long, value_name = "N", requires = "screenshot")]
    pub exit_after_epochs: Option<u64>,
}

pub fn main(args: GuiArgs) -> anyhow::Result<()> {
    let preset = match (&args.preset, &args.config) {
        (None, None) => Some("fig7-height".to_string()),
        (p, _) => p.clone(),
    };
    let config = ConfigSource {
        preset,
        file: args.config.clone(),
        overrides: args.set.clone(),
    }
    .load()?;
    let auto = AutoExit {
        screenshot: args.screenshot.clone(),
        after_epochs: args.exit_after_epochs,
    };
    app::run(config, auto)?;
    Ok(())
}
