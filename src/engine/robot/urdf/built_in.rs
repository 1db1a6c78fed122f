//! The robots babble brings along: their URDF text and what it learns on each.

use super::error::UrdfError;
use super::load::{RobotSpec, load_tree};
use crate::engine::robot::tree::kinematic_tree::KinematicTree;

/// The built-in robots (`assets/robots/NAME.urdf`).
pub const BUILT_IN_ROBOTS: &[&str] = &["humanoid15", "ur5", "panda"];

/// The text of a built-in robot's URDF.
pub fn built_in_urdf(name: &str) -> Option<&'static str> {
    match name {
        "humanoid15" => Some(include_str!("../../../../assets/robots/humanoid15.urdf")),
        "ur5" => Some(include_str!("../../../../assets/robots/ur5.urdf")),
        "panda" => Some(include_str!("../../../../assets/robots/panda.urdf")),
        _ => None,
    }
}

/// What each built-in robot learns with. The paper's humanoid: its right hand's thumb base,
/// off the forearm axis so that the forearm roll moves it, and the 15 joints of IV-D. The UR5:
/// its tool flange, all six joints. The Panda: the frame its hand is mounted by, the seven arm
/// joints (the fingers stay closed).
pub fn built_in_spec(name: &str) -> Option<RobotSpec> {
    match name {
        "ur5" => Some(RobotSpec {
            effector_link: "tool0".into(),
            effector_point: [0.0; 3],
            active_joints: None,
            frozen_joints: Vec::new(),
        }),
        "panda" => Some(RobotSpec {
            effector_link: "panda_hand".into(),
            effector_point: [0.0; 3],
            active_joints: Some((1..=7).map(|k| format!("panda_joint{k}")).collect()),
            frozen_joints: Vec::new(),
        }),
        "humanoid15" => Some(RobotSpec {
            effector_link: "r_wrist".into(),
            effector_point: [0.0, 0.033, -0.084],
            active_joints: Some(
                [
                    "hip_z",
                    "WAIST_Y",
                    "WAIST_P",
                    "WAIST_R",
                    "NECK_Y",
                    "R_SHOULDER_P",
                    "R_SHOULDER_R",
                    "R_SHOULDER_Y",
                    "R_ELBOW_P",
                    "R_ELBOW_Y",
                    "L_SHOULDER_P",
                    "L_SHOULDER_R",
                    "L_SHOULDER_Y",
                    "L_ELBOW_P",
                    "L_ELBOW_Y",
                ]
                .map(String::from)
                .to_vec(),
            ),
            frozen_joints: Vec::new(),
        }),
        _ => None,
    }
}

/// A built-in robot, loaded.
pub fn built_in_tree(name: &str) -> Option<Result<KinematicTree, UrdfError>> {
    Some(load_tree(built_in_urdf(name)?, &built_in_spec(name)?))
}
