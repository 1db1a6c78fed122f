//! The numeric inverse kinematics `bench --ik` compares the learned model against: the `k`
//! crate's `JacobianIkSolver` (openrr) on the chain babble learns, position-only, from the home
//! posture. Planar arms are handed to k as URDF text of revolute z joints with segments along x;
//! URDF robots as their own text, with a fixed link added at the effector point, the joints
//! babble holds still held by k too.

use std::collections::BTreeMap;
use std::path::Path;

use k::nalgebra as na;
use k::prelude::InverseKinematicsSolver;

use super::config::Config;
use super::ik_bench_methods::NumericIk;
use crate::engine::urdf::{built_in_urdf, read_urdf_file};
use crate::engine::{Arm, Observation, Robot, TreeRobot};

/// The link added at the effector point, the end of the chain k solves for.
const EFFECTOR_LINK: &str = "babble_effector_point";

/// Why a config's robot cannot be handed to k.
#[derive(Debug, thiserror::Error)]
pub enum BaselineError {
    #[error("the robot's URDF cannot be read: {0}")]
    Unreadable(String),
    #[error("k does not read the robot's URDF: {0}")]
    Urdf(String),
    #[error("joint {0:?} on the effector's path is a mimic joint, which the comparison leaves out")]
    MimicOnPath(String),
    #[error("the config's robot is not a position task babble can compare with k: {0}")]
    Unsupported(String),
}

/// Where each of k's movable joints on the chain takes its value from.
#[derive(Clone, Copy, Debug, PartialEq)]
enum JointSource {
    /// Babble's active joint with this index.
    Active(usize),
    /// A joint babble holds at this value (radians or metres).
    Held(f64),
}

/// The same chain as babble's robot, in k, and the solver settings of the comparison.
pub struct KBaseline {
    chain: k::SerialChain<f64>,
    sources: Vec<JointSource>,
    constraints: k::Constraints,
    solver: k::JacobianIkSolver<f64>,
    observation: Observation,
    /// k's joint values, reused between queries.
    positions: Vec<f64>,
}

impl KBaseline {
    /// k's chain for `config`'s robot, with `JacobianIkSolver`'s defaults except the tolerance
    /// (`tolerance_m`) and the iterations (`max_steps`), as for babble's damped least squares.
    pub fn new(config: &Config, tolerance_m: f64, max_steps: usize) -> Result<Self, BaselineError> {
        let observation = config
            .observation()
            .map_err(|e| BaselineError::Unsupported(e.to_string()))?;
        let (urdf_text, end_link, names) = match config.robot() {
            Robot::Planar(arm) => (planar_urdf(&arm), "effector".to_string(), None),
            Robot::Tree(tree) => (
                tree_urdf(config, &tree)?,
                EFFECTOR_LINK.to_string(),
                Some(tree),
            ),
        };
        let robot = k_urdf_rs::read_from_string(&urdf_text)
            .map_err(|e| BaselineError::Urdf(e.to_string()))?;
        let mimics: Vec<String> = robot
            .joints
            .iter()
            .filter(|j| j.mimic.is_some())
            .map(|j| j.name.clone())
            .collect();
        let whole: k::Chain<f64> = k::Chain::from(&robot);
        let end = whole
            .find_link(&end_link)
            .ok_or_else(|| BaselineError::Urdf(format!("no link {end_link:?}")))?;
        let chain = k::SerialChain::from_end(end);
        let mut sources = Vec::new();
        let mut ignored = Vec::new();
        for (i, joint) in chain.iter_joints().enumerate() {
            if mimics.contains(&joint.name) {
                return Err(BaselineError::MimicOnPath(joint.name.clone()));
            }
            let source = match &names {
                None => JointSource::Active(i),
                Some(tree) => tree_source(config, tree, &joint.name),
            };
            if let JointSource::Held(_) = source {
                ignored.push(joint.name.clone());
            }
            sources.push(source);
        }
        let axes = observation.axes();
        let constraints = k::Constraints {
            position_x: axes.contains(&0),
            position_y: axes.contains(&1),
            position_z: axes.contains(&2),
            rotation_x: false,
            rotation_y: false,
            rotation_z: false,
            ignored_joint_names: ignored,
        };
        let defaults = k::JacobianIkSolver::<f64>::default();
        let solver = k::JacobianIkSolver::new(
            tolerance_m,
            defaults.allowable_target_angle,
            defaults.jacobian_multiplier,
            max_steps,
        );
        let positions = vec![0.0; sources.len()];
        Ok(Self {
            chain,
            sources,
            constraints,
            solver,
            observation,
            positions,
        })
    }

    /// k's movable joints on the chain.
    pub fn chain_joints(&self) -> usize {
        self.sources.len()
    }

    /// Puts k's chain at babble's physical posture `q` (radians, metres for prismatic joints).
    pub fn set_posture(&mut self, q: &[f64]) {
        for (p, source) in self.positions.iter_mut().zip(&self.sources) {
            *p = match *source {
                JointSource::Active(a) => q[a],
                JointSource::Held(v) => v,
            };
        }
        self.chain.set_joint_positions_clamped(&self.positions);
    }

    /// The effector point in metres where k's chain has it now.
    pub fn effector_m(&self) -> [f64; 3] {
        let v = self.chain.end_transform().translation.vector;
        [v[0], v[1], v[2]]
    }

    /// Solves for `target` (the observed coordinates) from babble's physical posture `q`,
    /// which holds the answer afterwards (the start again if k did not converge; joints off
    /// the chain keep their values). Whether k says it reached the tolerance.
    pub fn solve(&mut self, target: &[f64], q: &mut [f64]) -> bool {
        self.set_posture(q);
        let mut goal = self.effector_m();
        for (&axis, &t) in self.observation.axes().iter().zip(target) {
            goal[axis] = t;
        }
        let pose = na::Isometry3::translation(goal[0], goal[1], goal[2]);
        let converged = self
            .solver
            .solve_with_constraints(&self.chain, &pose, &self.constraints)
            .is_ok();
        for (value, source) in self.chain.joint_positions().iter().zip(&self.sources) {
            if let JointSource::Active(a) = *source {
                q[a] = *value;
            }
        }
        converged
    }
}

impl NumericIk for KBaseline {
    fn solve_from(&mut self, target: &[f64], q: &mut [f64]) -> bool {
        self.solve(target, q)
    }
}

/// Where babble takes a tree joint's value from: an active joint, a frozen value, or 0.
fn tree_source(config: &Config, tree: &TreeRobot, name: &str) -> JointSource {
    match tree.tree.active().iter().position(|j| j.name == name) {
        Some(a) => JointSource::Active(a),
        None => JointSource::Held(config.frozen_joints.get(name).copied().unwrap_or(0.0)),
    }
}

/// The URDF text of a planar arm: revolute joints about z, each segment along x, the arm's
/// limits (continuous joints without them), and a link named `effector` at the tip.
pub fn planar_urdf(arm: &Arm) -> String {
    let mut text = String::from("<robot name=\"planar\">\n  <link name=\"link0\"/>\n");
    let mut offset_m = 0.0;
    for (i, &segment_m) in arm.segments_m().iter().enumerate() {
        let (kind, limit) = match arm.limits() {
            Some(l) => (
                "revolute",
                format!(
                    "<limit lower=\"{}\" upper=\"{}\" effort=\"1\" velocity=\"1\"/>",
                    l.min_rad, l.max_rad
                ),
            ),
            None => ("continuous", String::new()),
        };
        text += &format!(
            "  <joint name=\"q{n}\" type=\"{kind}\">\n    <parent link=\"link{i}\"/>\n    \
             <child link=\"link{n}\"/>\n    <origin xyz=\"{offset_m} 0 0\"/>\n    \
             <axis xyz=\"0 0 1\"/>\n    {limit}\n  </joint>\n  <link name=\"link{n}\"/>\n",
            n = i + 1
        );
        offset_m = segment_m;
    }
    text += &format!(
        "  <joint name=\"tip\" type=\"fixed\">\n    <parent link=\"link{m}\"/>\n    \
         <child link=\"effector\"/>\n    <origin xyz=\"{offset_m} 0 0\"/>\n  </joint>\n  \
         <link name=\"effector\"/>\n</robot>\n",
        m = arm.joints()
    );
    text
}

/// The robot's own URDF text with a fixed link at babble's effector point.
fn tree_urdf(config: &Config, tree: &TreeRobot) -> Result<String, BaselineError> {
    let text = match built_in_urdf(&config.robot) {
        Some(text) => text.to_string(),
        None => read_urdf_file(Path::new(&config.robot))
            .map_err(|e| BaselineError::Unreadable(e.to_string()))?,
    };
    let close = text
        .rfind("</robot>")
        .ok_or_else(|| BaselineError::Urdf("no closing </robot>".into()))?;
    let [x, y, z] = tree.tree.effector_point_m();
    let extra = format!(
        "  <link name=\"{EFFECTOR_LINK}\"/>\n  <joint name=\"{EFFECTOR_LINK}_joint\" \
         type=\"fixed\">\n    <parent link=\"{}\"/>\n    <child link=\"{EFFECTOR_LINK}\"/>\n    \
         <origin xyz=\"{x} {y} {z}\"/>\n  </joint>\n",
        tree.tree.effector_link()
    );
    Ok(format!("{}{extra}{}", &text[..close], &text[close..]))
}

/// The joints k holds still, by name, and their values: for reports.
pub fn held_joints(baseline: &KBaseline) -> BTreeMap<String, f64> {
    baseline
        .chain
        .iter_joints()
        .zip(&baseline.sources)
        .filter_map(|(j, s)| match *s {
            JointSource::Held(v) => Some((j.name.clone(), v)),
            JointSource::Active(_) => None,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::ConfigSource;

    fn config(preset: &str, overrides: &[&str]) -> Config {
        ConfigSource::preset(preset, overrides)
            .load()
            .expect("preset loads")
    }

    /// k's forward kinematics agrees with babble's on every chain the bench compares, at
    /// postures spread over the joint limits.
    #[test]
    fn k_forward_kinematics_agrees_with_babbles() {
        let setups = [
            config("fig8-position", &["joints=10"]),
            config("fig8-position", &["joints=50"]),
            config(
                "fig8-position",
                &["joints=4", "joint_limits_rad=[-2.0, 2.0]"],
            ),
            config("fig10-humanoid", &[]),
            config("ur5", &[]),
            config("panda", &[]),
            ur5_with_a_frozen_elbow(),
        ];
        for config in &setups {
            let robot = config.robot();
            let mut baseline = KBaseline::new(config, 1e-4, 100).expect("k reads the robot");
            let m = robot.joints();
            for k in 0..5 {
                // Learner units, spread over each joint's motor range.
                let q_learner: Vec<f64> = (0..m)
                    .map(|i| {
                        let (lo, hi) = robot.motor_range(i);
                        let u = 0.5 + 0.45 * ((k * m + i) as f64 * 0.77).sin();
                        lo + u * (hi - lo)
                    })
                    .collect();
                let q_physical = match &robot {
                    Robot::Planar(_) => q_learner.clone(),
                    Robot::Tree(t) => t.space.to_physical(&q_learner),
                };
                baseline.set_posture(&q_physical);
                let k_point = baseline.effector_m();
                let babble_point = robot.effector(&q_learner);
                let gap_m: f64 = (0..3)
                    .map(|a| (k_point[a] - babble_point[a]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                assert!(
                    gap_m < 1e-9,
                    "{}: k {k_point:?}, babble {babble_point:?}",
                    config.robot
                );
            }
        }
    }

    /// The UR5 with its elbow held at 0.7 rad instead of learned.
    fn ur5_with_a_frozen_elbow() -> Config {
        config(
            "ur5",
            &[
                "active_joints=[\"shoulder_pan_joint\", \"shoulder_lift_joint\", \"wrist_1_joint\", \
                 \"wrist_2_joint\", \"wrist_3_joint\"]",
                "frozen_joints={elbow_joint = 0.7}",
            ],
        )
    }

    #[test]
    fn k_holds_the_joints_babble_holds() {
        let baseline = KBaseline::new(&ur5_with_a_frozen_elbow(), 1e-4, 100).expect("k");
        assert_eq!(baseline.chain_joints(), 6);
        assert_eq!(
            held_joints(&baseline).into_iter().collect::<Vec<_>>(),
            vec![("elbow_joint".to_string(), 0.7)]
        );
    }

    #[test]
    fn the_humanoid_chain_holds_no_joint_and_skips_the_left_arm() {
        let baseline = KBaseline::new(&config("fig10-humanoid", &[]), 1e-4, 100).expect("k");
        assert!(held_joints(&baseline).is_empty());
        // hip, waist (3) and the right arm (5): the neck and left arm are off the path.
        assert_eq!(baseline.chain_joints(), 9);
    }

    #[test]
    fn k_reaches_a_target_on_the_planar_arm() {
        let config = config("fig8-position", &["joints=10"]);
        let mut baseline = KBaseline::new(&config, 1e-4, 100).expect("k");
        let home = config.learner_params().home;
        let mut q = home.clone();
        assert!(baseline.solve(&[0.3, 0.5], &mut q));
        let p = config.robot().effector(&q);
        assert!((p[0] - 0.3).hypot(p[1] - 0.5) < 1e-4, "{p:?}");
    }
}
