//! The config keys that choose a robot, how they load it, and the defaults a robot brings.
//!
//! `robot = "planar"` is the planar arm of `joints`, `segments_m` and `joint_limits_rad`.
//! Any other value is a built-in robot (`humanoid15`) or a path to a URDF file, read with
//! `effector_link`, `effector_point`, `active_joints` and `frozen_joints`. A built-in robot's
//! defaults for what a URDF cannot say (home posture, X*) are a TOML fragment of ordinary keys
//! in `assets/robots/NAME.toml`, applied before the user's keys (the home posture only when
//! the built-in active joints are used). A URDF of the user's gets the task its kinematics
//! suggest (`engine::robot::suggested_task`): a home posture of large manipulability in the
//! middle of its limits, and X* a 5 × 5 × 5 lattice around its effector that it can reach.

use std::path::Path;
use std::sync::Arc;

use super::config::{Config, PLANAR};
use super::error::ConfigError;
use super::toml_values::Axis;
use crate::engine::urdf::{self, RobotSpec};
use crate::engine::{LATTICE_POINTS, Robot, Task, TreeRobot, suggest};

/// Keys read before the robot is loaded, because loading it needs them.
pub const KEYS: &[&str] = &[
    "robot",
    "effector_link",
    "effector_point",
    "active_joints",
    "frozen_joints",
    "normalise_joints",
];

/// The first key of `table` that only a tree robot has (all of `KEYS` but `robot`).
/// `normalise_joints = true` is let through: it is the default every config holds, and so
/// what a planar config written out as a whole table states.
pub fn tree_only_key(table: &toml::Table) -> Option<&'static str> {
    KEYS.iter()
        .copied()
        .filter(|key| *key != "robot")
        .find(|key| match table.get(*key) {
            None => false,
            Some(toml::Value::Boolean(true)) => *key != "normalise_joints",
            Some(_) => true,
        })
}

/// Keys that describe the robot a preset or file was written for, and mean nothing, or
/// something else, on another robot: its planar arm's shape, the active and frozen joints, the
/// effector, the home posture, X*, what it observes, and R as a share of its joints' ranges.
pub const DESCRIBE_THE_ROBOT: &[&str] = &[
    "joints",
    "segments_m",
    "joint_limits_rad",
    "effector_link",
    "effector_point",
    "active_joints",
    "frozen_joints",
    "home_rad",
    "observe",
    "targets_x",
    "targets_y",
    "targets_z",
    "range_normalised",
];

/// When `overrides` set `robot` to another robot than `table`'s (the planar arm if unset),
/// removes from `table` the keys of [`DESCRIBE_THE_ROBOT`] that the overrides do not set
/// themselves, and returns them, in that order. None when nothing gave way.
pub fn give_way(
    table: &mut toml::Table,
    overrides: &[(String, toml::Value)],
) -> Option<Vec<String>> {
    let new_robot = overrides.iter().rev().find(|(key, _)| key == "robot")?;
    let old_robot = table
        .get("robot")
        .cloned()
        .unwrap_or_else(|| toml::Value::String(PLANAR.to_string()));
    if new_robot.1 == old_robot {
        return None;
    }
    let removed: Vec<String> = DESCRIBE_THE_ROBOT
        .iter()
        .filter(|key| !overrides.iter().any(|(set, _)| set == *key))
        .filter(|key| table.remove(**key).is_some())
        .map(|key| key.to_string())
        .collect();
    (!removed.is_empty()).then_some(removed)
}

/// Makes `robot`, when it is the relative path of a URDF file, absolute against `dir` (the
/// directory of the config file it came from; empty for the current one), so that a written
/// config names the same file wherever it runs from. Built-in names stay as they are.
pub fn resolve_robot_path(robot: &mut toml::Value, dir: &Path) {
    let toml::Value::String(name) = robot else {
        return;
    };
    let is_path = name.ends_with(".urdf") || name.contains('/');
    if urdf::built_in_spec(name).is_some() || !is_path || Path::new(name.as_str()).is_absolute() {
        return;
    }
    if let Some(absolute) = std::path::absolute(dir.join(name.as_str()))
        .ok()
        .and_then(|p| p.to_str().map(str::to_string))
    {
        *name = absolute;
    }
}

/// Built-in robots' default keys, by name.
const DEFAULTS: &[(&str, &str)] = &[(
    "humanoid15",
    include_str!("../../assets/robots/humanoid15.toml"),
)];

/// Every value `robot` can name without a path.
pub fn built_in_names() -> Vec<&'static str> {
    std::iter::once(PLANAR)
        .chain(urdf::BUILT_IN_ROBOTS.iter().copied())
        .collect()
}

fn robot_error(config: &Config, message: impl std::fmt::Display) -> ConfigError {
    ConfigError::range("robot", format!("`{}`: {message}", config.robot))
}

/// What loading `config.robot` starts from: the spec its keys give (an empty effector link
/// for a file given without one) and the URDF's text.
pub fn request(config: &Config) -> Result<(RobotSpec, String), ConfigError> {
    let name = config.robot.as_str();
    let built_in = urdf::built_in_spec(name);
    let is_path = name.ends_with(".urdf") || name.contains('/');
    if built_in.is_none() && !is_path {
        return Err(ConfigError::range(
            "robot",
            format!(
                "unknown robot `{name}`; expected one of {} or a path to a .urdf file",
                built_in_names().join(", ")
            ),
        ));
    }
    let mut spec = built_in.clone().unwrap_or(RobotSpec {
        effector_link: String::new(),
        effector_point: [0.0; 3],
        active_joints: None,
        frozen_joints: Vec::new(),
    });
    if let Some(link) = &config.effector_link {
        spec.effector_link = link.clone();
    }
    if let Some(point) = config.effector_point {
        spec.effector_point = point;
    }
    if let Some(active) = &config.active_joints {
        spec.active_joints = Some(active.clone());
    }
    if !config.frozen_joints.is_empty() {
        spec.frozen_joints = config
            .frozen_joints
            .iter()
            .map(|(k, v)| (k.clone(), *v))
            .collect();
    }
    let text = match urdf::built_in_urdf(name).filter(|_| built_in.is_some()) {
        Some(text) => text.to_string(),
        None => urdf::read_urdf_file(Path::new(name)).map_err(|e| robot_error(config, e))?,
    };
    Ok((spec, text))
}

/// Loads the tree robot `config.robot` names from what [`request`] gave, with the joint units
/// the learner will see.
pub fn load_text(
    config: &Config,
    mut spec: RobotSpec,
    text: &str,
) -> Result<TreeRobot, ConfigError> {
    let name = config.robot.as_str();
    let parsed = urdf::ParsedUrdf::parse(text).map_err(|e| robot_error(config, e))?;
    // A file given without an effector link observes its only leaf link.
    if spec.effector_link.is_empty() {
        let leaves = parsed.leaf_links();
        let [leaf] = &leaves[..] else {
            return Err(ConfigError::range(
                "effector_link",
                format!(
                    "robot `{name}` has {} leaf links ({}); name the link whose point the task \
                     observes",
                    leaves.len(),
                    leaves.join(", ")
                ),
            ));
        };
        spec.effector_link = leaf.clone();
    }
    let tree = parsed
        .into_tree(&spec)
        .map_err(|e| robot_error(config, e))?;
    if config.normalise_joints {
        urdf::check_limits_for_normalising(&tree).map_err(|e| robot_error(config, e))?;
    }
    let space = urdf::joint_space(&tree, config.normalise_joints);
    Ok(TreeRobot {
        name: name.to_string(),
        tree,
        space,
    })
}

/// The robot's defaults: a built-in robot's keys, or those derived from the model.
pub fn apply_defaults(config: &mut Config, robot: &Arc<TreeRobot>) -> Result<(), ConfigError> {
    if let Some((_, text)) = DEFAULTS.iter().find(|(n, _)| *n == robot.name) {
        let table: toml::Table = text.parse().map_err(|e: toml::de::Error| {
            robot_error(config, format!("built-in defaults: {}", e.message()))
        })?;
        for (key, value) in &table {
            // The built-in home posture is one value per built-in active joint.
            if key == "home_rad" && config.active_joints.is_some() {
                config.home_rad = Some(robot.zero_posture());
                continue;
            }
            config.apply(key, value)?;
        }
        return Ok(());
    }
    let wrapped = Robot::Tree(Arc::clone(robot));
    let task = suggest(&wrapped);
    let axis = |(lo, hi): (f64, f64)| Axis(lo, hi, LATTICE_POINTS);
    config.targets_x = axis(task.bounds[0]);
    config.targets_y = axis(task.bounds[1]);
    config.targets_z = axis(task.bounds[2]);
    config.home_rad = Some(robot.space.to_physical(&task.home));
    // A robot that moves its effector in a plane observes that plane's coordinates.
    if config.task == Task::Position && task.observation.dims() < 3 {
        let names = task.observation.names();
        config.observe = Some(names.iter().map(|n| n.to_string()).collect());
    }
    Ok(())
}
