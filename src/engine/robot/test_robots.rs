//! Robots the tests share: the built-in humanoid, as a tree and as the learner drives it, the
//! files of `tests/robots`, and a small chain with a prismatic joint, a general axis and
//! rotated origins.

use std::sync::Arc;

use super::joint_space::JointSpace;
use super::kinematics::{Robot, TreeRobot};
use super::tree::kinematic_tree::KinematicTree;
use super::urdf::built_in::built_in_tree;
use super::urdf::load::{RobotSpec, load_tree};

/// The built-in humanoid.
pub(crate) fn humanoid_tree() -> KinematicTree {
    match built_in_tree("humanoid15") {
        Some(Ok(tree)) => tree,
        other => panic!("humanoid15 does not load: {other:?}"),
    }
}

/// The built-in humanoid in normalised units.
pub(crate) fn humanoid_normalised() -> Robot {
    let tree = humanoid_tree();
    let limits: Vec<(f64, f64)> = tree
        .active()
        .iter()
        .map(|j| j.limits.expect("limited"))
        .collect();
    Robot::Tree(Arc::new(TreeRobot {
        name: "humanoid15".into(),
        space: JointSpace::normalised(&limits),
        tree,
    }))
}

/// A file of `tests/robots`, observed at `point_m` in `effector_link`, in normalised units.
pub(crate) fn normalised_test_file(file: &str, effector_link: &str, point_m: [f64; 3]) -> Robot {
    let path = format!("tests/robots/{file}");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let spec = RobotSpec {
        effector_link: effector_link.into(),
        effector_point: point_m,
        active_joints: None,
        frozen_joints: Vec::new(),
    };
    let tree = load_tree(&text, &spec).unwrap_or_else(|e| panic!("{path}: {e}"));
    let limits: Vec<(f64, f64)> = tree
        .active()
        .iter()
        .map(|j| j.limits.expect("limited"))
        .collect();
    Robot::Tree(Arc::new(TreeRobot {
        name: file.into(),
        space: JointSpace::normalised(&limits),
        tree,
    }))
}

/// A chain with a prismatic joint, a general axis and rotated origins, for the Jacobian
/// and the batch.
const SKEW: &str = r#"<robot name="skew">
  <link name="a"/><link name="b"/><link name="c"/><link name="d"/><link name="e"/>
  <joint name="slide" type="prismatic"><parent link="a"/><child link="b"/>
    <origin xyz="0.1 0 0.2" rpy="0.3 -0.2 0.5"/><axis xyz="1 1 0"/>
    <limit lower="-0.2" upper="0.3" effort="1" velocity="1"/></joint>
  <joint name="tilt" type="revolute"><parent link="b"/><child link="c"/>
    <origin xyz="0 0.3 0" rpy="0 0.4 0"/><axis xyz="0.2 -0.5 1"/>
    <limit lower="-2" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="bolt" type="fixed"><parent link="c"/><child link="d"/>
    <origin xyz="0.05 0 -0.1" rpy="0.1 0.2 0.3"/></joint>
  <joint name="spin" type="continuous"><parent link="d"/><child link="e"/>
    <origin xyz="0.2 0 0" rpy="0 0 -0.7"/><axis xyz="0 1 0"/></joint>
</robot>"#;

/// The chain of [`SKEW`], loaded.
pub(crate) fn skew_tree() -> KinematicTree {
    let spec = RobotSpec {
        effector_link: "e".into(),
        effector_point: [0.1, 0.05, -0.02],
        active_joints: None,
        frozen_joints: Vec::new(),
    };
    match load_tree(SKEW, &spec) {
        Ok(tree) => tree,
        Err(e) => panic!("{e}"),
    }
}
