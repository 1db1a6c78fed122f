//! Experiments on top of the engine: configs and presets, trials run in parallel, their output.

pub mod bench;
pub mod budget;
pub mod cleanup;
pub mod config;
pub mod error;
pub mod figure_catalog;
pub mod keys;
pub mod output;
pub mod output_dir;
pub mod preset;
pub mod record;
pub mod restart;
pub mod robot_keys;
pub mod runner;
pub mod session;
pub mod shard;
pub mod suggest;
pub mod sweep;
pub mod sweep_shard;
pub mod trial;

pub use config::{Config, ConfigSource};
pub use error::ConfigError;
pub use runner::{RunResult, run_trials, write_run};
pub use sweep::{Sweep, SweepRun, SweepSummary};
pub use trial::{CurvePoint, TrialResult, run_trial};
