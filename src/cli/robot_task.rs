//! `babble robot task`: the task babble chooses for a robot, as a config to edit and run, with
//! how much of X* the robot can reach and how well it can move at home.

use clap::Args;

use babble::engine::{REACHED_M, manipulability};
use babble::experiment::{Config, ConfigSource};

use super::stdout;

#[derive(Args)]
pub struct TaskArgs {
    /// A built-in robot (see `babble robot list`) or a URDF file.
    #[arg(value_name = "NAME|PATH")]
    pub robot: String,
    /// Override a config key, e.g. `--set effector_link=tool0` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

/// The keys that make up a robot's task, in the order they are printed.
const TASK_KEYS: &[&str] = &[
    "robot",
    "effector_link",
    "effector_point",
    "active_joints",
    "frozen_joints",
    "task",
    "observe",
    "home_rad",
    "targets_x",
    "targets_y",
    "targets_z",
    "range_rad",
    "range_normalised",
];

pub fn task(args: &TaskArgs) -> anyhow::Result<()> {
    let mut overrides = vec![format!("robot={}", toml_string(&args.robot))];
    overrides.extend(args.set.iter().cloned());
    let config = ConfigSource {
        overrides,
        ..Default::default()
    }
    .load()?;
    stdout::print(&task_text(&config))
}

/// A TOML string literal, so that any path survives `--set` parsing.
fn toml_string(text: &str) -> String {
    toml::Value::String(text.to_string()).to_string()
}

/// How many targets `config`'s X* has.
pub fn target_count(config: &Config) -> usize {
    let params = config.learner_params();
    params.targets.evaluation_points().len() / params.observation.dims()
}

/// The config's task keys as TOML, under comments on reach and manipulability.
fn task_text(config: &Config) -> String {
    let params = config.learner_params();
    let (share, count) = (
        config.reachable_share().unwrap_or(1.0),
        target_count(config),
    );
    let written: toml::Table = config.to_toml().parse().unwrap_or_default();
    let effector_link = config
        .loaded_robot
        .as_ref()
        .map(|robot| toml::Value::String(robot.tree.effector_link().to_string()));
    let mut table = toml::Table::new();
    for key in TASK_KEYS {
        let value = match *key {
            "effector_link" => effector_link.clone(),
            _ => written.get(*key).cloned(),
        };
        if let Some(value) = value {
            table.insert(key.to_string(), value);
        }
    }
    let body = toml::to_string(&table).unwrap_or_default();
    format!(
        "# The task babble learns `{}` on unless told otherwise.\n\
         # Edit it, save it as a file and run it with `babble run --config FILE`.\n\
         # X*: {count} targets, {:.0} % reachable from home (to {:.0} mm by damped least squares).\n\
         # Manipulability at home: {:.4} (√det(J·Jᵀ) of the observed coordinates, m per rad).\n\
         {body}",
        config.robot,
        100.0 * share,
        REACHED_M * 1e3,
        manipulability(&params.robot, params.observation, &params.home),
    )
}
