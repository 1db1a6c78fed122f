//! Experiments on top of the engine: configs and presets, trials run in parallel, their output.

pub mod bench;
pub mod budget;
pub mod cleanup;
pub mod config;
mod config_engine;
mod config_load;
pub mod config_source;
mod config_toml;
pub mod csv_text;
pub mod curve;
pub mod error;
pub mod figure_catalog;
#[cfg(feature = "ik-baseline")]
pub mod ik_baseline;
pub mod ik_bench;
pub mod ik_bench_methods;
pub mod ik_bench_stats;
pub mod key_spec;
#[cfg(test)]
mod key_spec_tests;
pub mod keys;
pub mod learning;
pub mod online_bench;
mod online_keys;
pub mod online_record;
pub mod online_stop;
pub mod online_trial;
pub mod output;
pub mod output_dir;
pub mod output_files;
pub mod output_manifest;
pub mod preset;
pub mod record;
pub mod restart;
pub mod robot_cache;
pub mod robot_keys;
pub mod runner;
pub mod session;
pub mod shard;
pub mod shard_slices;
pub mod shard_trials;
pub mod stepped_trial;
pub mod suggest;
pub mod sweep;
pub mod sweep_shard;
pub mod toml_values;
pub mod trial;
pub mod trial_record;
pub mod waves;

pub use config::Config;
pub use config_source::ConfigSource;
pub use error::ConfigError;
pub use runner::{RunResult, run_trials, run_trials_until_cancelled, run_trials_with, write_run};
pub use sweep::{Sweep, SweepRun, SweepSummary};
pub use trial::{
    CurvePoint, TrialResult, run_trial, run_trial_keeping_model, run_trial_until_cancelled,
};
