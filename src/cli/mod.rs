//! The `babble` command line. Each subcommand lives in its own file.

pub mod args;
pub mod bench;
pub mod bench_ik;
pub mod bench_online;
#[cfg(test)]
mod doc_table;
pub mod figure;
pub mod gui;
pub mod ik;
pub mod ik_targets;
pub mod keys;
pub mod limits;
pub mod merge;
pub mod model;
pub mod presets;
pub mod progress;
mod reach_arg;
pub mod render;
pub mod robot;
pub mod robot_task;
pub mod run;
pub mod stdout;
pub mod sweep;

use clap::{Parser, Subcommand};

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
    /// List the limits inputs and outputs are held to (file sizes, nesting, budgets, shards).
    Limits,
    /// Run trials of a config in parallel and write config.toml, curves.csv, each trial's model,
    /// summary.json.
    Run(run::RunArgs),
    /// Measure single-threaded epochs/s and samples/s on standard setups.
    Bench(bench::BenchArgs),
    /// Run one trial and write its frames as PNG, with no display (software rendering if need be).
    Render(render::RenderArgs),
    /// Run one value of a config key after another and write sweep.csv, config.toml and
    /// summary.json (and, with --models, each trial's model).
    Sweep(sweep::SweepArgs),
    /// Reproduce the paper's figures (some, or `all`) as PNG, SVG, CSV and TOML.
    Figure(figure::FigureArgs),
    /// Combine the shards of a sweep or of figures (`--shard I/N`) into the files one run writes.
    Merge(merge::MergeArgs),
    /// Inspect robots: list the built-ins, show a robot's joints, compute its forward kinematics.
    Robot(robot::RobotArgs),
    /// Ask a learned model (a model file) for the joint values that reach targets.
    Ik(ik::IkArgs),
    /// Describe a model file, or export a session's model as one.
    Model(model::ModelArgs),
}
