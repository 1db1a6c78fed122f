//! The robot a model file describes, rebuilt: a planar arm from its segments, a URDF robot from
//! its file (the one it names, with the same SHA-256) as the model's joints say, and checked to
//! be the robot the model was learned on.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::engine::urdf::{self, RobotSpec};
use crate::engine::{Arm, JointLimits, JointSpace, Robot, TreeRobot};

use super::digest::sha256_hex;
use super::error::ModelError;
use super::model_file::RobotEntry;

/// The robot, and the URDF file it was read from (None for built-in robots).
pub(super) struct RebuiltRobot {
    pub robot: Robot,
    pub file: Option<PathBuf>,
}

/// Rebuilds `entry`'s robot. A URDF file is `robot_file` if given, else the path the model
/// recorded, else the file of that name beside the model (`model_path`).
pub(super) fn rebuild(
    entry: &RobotEntry,
    model_path: &Path,
    robot_file: Option<&Path>,
) -> Result<RebuiltRobot, ModelError> {
    let refuse = |reason: String| refusal(model_path, reason);
    match entry.kind.as_str() {
        "planar" => planar(entry)
            .map_err(refuse)
            .map(|robot| RebuiltRobot { robot, file: None }),
        "urdf" => tree(entry, model_path, robot_file),
        other => Err(refuse(format!(
            "robot.kind {other:?} is not one of \"planar\", \"urdf\""
        ))),
    }
}

fn planar(entry: &RobotEntry) -> Result<Robot, String> {
    let segments = entry
        .segments_m
        .clone()
        .ok_or("a planar robot needs robot.segments_m")?;
    if segments.len() != entry.joints.len() {
        return Err(format!(
            "robot.segments_m has {} lengths for {} joints",
            segments.len(),
            entry.joints.len()
        ));
    }
    if segments.iter().any(|s| !s.is_finite() || *s <= 0.0) {
        return Err("robot.segments_m must be positive lengths".into());
    }
    let first = entry.joints.first().and_then(|j| j.limits);
    for joint in &entry.joints {
        if joint.kind != "revolute" || joint.unit != "rad" || joint.mid != 0.0 || joint.half != 1.0
        {
            return Err(format!(
                "joint {:?}: a planar arm's joints are revolute, in radians, with mid 0 and half 1",
                joint.name
            ));
        }
        if joint.limits != first {
            return Err("a planar arm's joints all have the same limits".into());
        }
    }
    let limits = match first {
        Some([min_rad, max_rad]) if min_rad <= max_rad => Some(JointLimits { min_rad, max_rad }),
        Some(_) => return Err("a planar arm's limits must be [min, max] with min ≤ max".into()),
        None => None,
    };
    Ok(Robot::Planar(
        Arm::with_segments(segments).with_limits(limits),
    ))
}

fn tree(
    entry: &RobotEntry,
    model_path: &Path,
    robot_file: Option<&Path>,
) -> Result<RebuiltRobot, ModelError> {
    let refuse = |reason: String| refusal(model_path, reason);
    let expected = entry
        .sha256
        .as_deref()
        .ok_or_else(|| refuse("a URDF robot needs robot.sha256".into()))?;
    let (text, file) =
        match (entry.built_in, robot_file) {
            (true, None) => {
                let text = urdf::built_in_urdf(&entry.name).ok_or_else(|| {
                    refuse(format!(
                        "robot {:?} is not a built-in robot of this babble ({})",
                        entry.name,
                        urdf::BUILT_IN_ROBOTS.join(", ")
                    ))
                })?;
                (text.to_string(), None)
            }
            _ => {
                let path = find_file(entry, model_path, robot_file).ok_or_else(|| {
                refuse(format!(
                    "robot file {:?} is not at {} nor beside the model; give it with --robot FILE",
                    entry.name,
                    entry.path.as_deref().unwrap_or("the path it was learned from")
                ))
            })?;
                let text = urdf::read_urdf_file(&path).map_err(|e| refuse(e.to_string()))?;
                (text, Some(path))
            }
        };
    let found = sha256_hex(text.as_bytes());
    if found != expected {
        let which = file
            .as_ref()
            .map_or(format!("built-in {}", entry.name), |f| {
                f.display().to_string()
            });
        return Err(refuse(format!(
            "{which} has SHA-256 {found}, not {expected}, the robot the model was learned on"
        )));
    }
    let spec = RobotSpec {
        effector_link: entry
            .effector_link
            .clone()
            .ok_or_else(|| refuse("a URDF robot needs robot.effector_link".into()))?,
        effector_point: entry
            .effector_point_m
            .ok_or_else(|| refuse("a URDF robot needs robot.effector_point_m".into()))?,
        active_joints: Some(entry.joints.iter().map(|j| j.name.clone()).collect()),
        frozen_joints: entry
            .frozen_joints
            .iter()
            .map(|(k, v)| (k.clone(), *v))
            .collect(),
    };
    let tree = urdf::load_tree(&text, &spec).map_err(|source| ModelError::Urdf {
        path: model_path.display().to_string(),
        source,
    })?;
    let space = joint_space(entry, &tree).map_err(refuse)?;
    let name = file
        .as_ref()
        .map_or(entry.name.clone(), |f| f.display().to_string());
    Ok(RebuiltRobot {
        robot: Robot::Tree(Arc::new(TreeRobot { name, tree, space })),
        file,
    })
}

/// The joint units the model was learned in, checked against the joints the URDF has.
fn joint_space(
    entry: &RobotEntry,
    tree: &crate::engine::KinematicTree,
) -> Result<JointSpace, String> {
    let normalised = entry.joints.iter().any(|j| (j.mid, j.half) != (0.0, 1.0));
    for (joint, active) in entry.joints.iter().zip(tree.active()) {
        if joint.kind != active.kind.name() {
            return Err(format!(
                "joint {:?} is {} in the URDF, not {}",
                joint.name,
                active.kind.name(),
                joint.kind
            ));
        }
    }
    let space = urdf::joint_space(tree, normalised);
    for (joint, &(mid, half)) in entry.joints.iter().zip(space.scale()) {
        if (joint.mid, joint.half) != (mid, half) {
            return Err(format!(
                "joint {:?}: the URDF's limits give mid {mid} and half {half}, the model has \
                 mid {} and half {}",
                joint.name, joint.mid, joint.half
            ));
        }
    }
    Ok(space)
}

/// The URDF file a model names: given, recorded, or beside the model.
fn find_file(entry: &RobotEntry, model_path: &Path, given: Option<&Path>) -> Option<PathBuf> {
    if let Some(given) = given {
        return Some(given.to_path_buf());
    }
    let recorded = entry.path.as_ref().map(PathBuf::from);
    let beside = model_path
        .parent()
        .map(|dir| dir.join(&entry.name))
        .filter(|_| Path::new(&entry.name).file_name() == Some(entry.name.as_ref()));
    recorded.into_iter().chain(beside).find(|p| p.is_file())
}

/// The model at `model_path` does not fit the robot it names, for `reason`.
fn refusal(model_path: &Path, reason: String) -> ModelError {
    ModelError::Robot {
        path: model_path.display().to_string(),
        reason,
    }
}
