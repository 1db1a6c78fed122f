//! What the learner drives: a planar arm or a kinematic tree, in the learner's joint units
//! (see [`JointSpace`]), with the effector's forward kinematics, its Jacobian and its shape.

use std::sync::Arc;

use wide::f64x4;

use super::arm::Arm;
use super::joint_space::{JointSpace, clamp_to};
use super::task::Observation;
use super::tree::kinematic_tree::KinematicTree;

/// A robot described by a kinematic tree, with the joint units the learner sees.
#[derive(Clone, Debug, PartialEq)]
pub struct TreeRobot {
    /// A built-in name or the file it came from.
    pub name: String,
    /// The robot's links and joints.
    pub tree: KinematicTree,
    /// The units the learner commands the tree's active joints in.
    pub space: JointSpace,
}

impl TreeRobot {
    /// q = 0 clamped into each active joint's limits, in radians or metres.
    pub fn zero_posture(&self) -> Vec<f64> {
        self.tree
            .active()
            .iter()
            .map(|j| j.limits.map_or(0.0, |(lo, hi)| 0.0f64.clamp(lo, hi)))
            .collect()
    }
}

/// Everything the learner can drive. Dispatch happens once per batch, so the loops inside stay
/// monomorphic.
#[derive(Clone, Debug, PartialEq)]
pub enum Robot {
    /// A planar arm, its joint angles commanded in radians.
    Planar(Arm),
    /// A kinematic tree, built in or loaded from a URDF file.
    Tree(Arc<TreeRobot>),
}

impl Robot {
    /// m, the joints the learner commands.
    pub fn joints(&self) -> usize {
        match self {
            Robot::Planar(arm) => arm.joints(),
            Robot::Tree(t) => t.tree.joints(),
        }
    }

    /// The planar arm, if this robot is one.
    pub fn as_planar(&self) -> Option<&Arm> {
        match self {
            Robot::Planar(arm) => Some(arm),
            Robot::Tree(_) => None,
        }
    }

    /// The tree robot, if this robot is one.
    pub fn as_tree(&self) -> Option<&TreeRobot> {
        match self {
            Robot::Planar(_) => None,
            Robot::Tree(t) => Some(t),
        }
    }

    /// Whether the effector moves in a plane (z = 0).
    pub fn is_planar(&self) -> bool {
        matches!(self, Robot::Planar(_))
    }

    /// A name for headers and reports.
    pub fn name(&self) -> String {
        match self {
            Robot::Planar(_) => "planar".to_string(),
            Robot::Tree(t) => t.name.clone(),
        }
    }

    /// Joint names in the learner's order.
    pub fn joint_names(&self) -> Vec<String> {
        match self {
            Robot::Planar(arm) => (1..=arm.joints()).map(|i| format!("q{i}")).collect(),
            Robot::Tree(t) => t.tree.active().iter().map(|j| j.name.clone()).collect(),
        }
    }

    /// Clamps a command to the joint limits: the robot cannot go further, so the executed (and
    /// observed) posture is the clamped one.
    #[inline]
    pub fn clamp(&self, q: &mut [f64]) {
        match self {
            Robot::Planar(arm) => arm.clamp(q),
            Robot::Tree(t) => clamp_to(q, t.space.bounds()),
        }
    }

    /// The interval motor babbling draws joint `i` from, in learner units.
    pub fn motor_range(&self, i: usize) -> (f64, f64) {
        match self {
            Robot::Planar(arm) => arm.joint_range_rad(),
            Robot::Tree(t) => t.space.motor_range(i),
        }
    }

    /// x = f(q) for many commands at once: rows of m learner values in, rows of n observed
    /// coordinates out.
    pub(crate) fn observe_batch(
        &self,
        observation: Observation,
        commands: &[f64],
        out: &mut [f64],
    ) {
        match self {
            Robot::Planar(arm) => arm.observe_batch(observation, commands, out),
            Robot::Tree(t) => {
                t.tree
                    .observe_batch(commands, t.space.scale(), observation.axes(), out)
            }
        }
    }

    /// x = f(q) for groups of four samples in lanes: m vectors of commands per group in,
    /// n vectors of observed coordinates per group out.
    pub(crate) fn observe_lanes(&self, observation: Observation, q: &[f64x4], out: &mut [f64x4]) {
        match self {
            Robot::Planar(arm) => arm.observe_lanes(observation, q, out),
            Robot::Tree(t) => t
                .tree
                .observe_lanes(q, t.space.scale(), observation.axes(), out),
        }
    }

    /// x = f(q) for one command.
    pub fn observe(&self, observation: Observation, q: &[f64], out: &mut [f64]) {
        match self {
            Robot::Planar(arm) => arm.observe(observation, q, out),
            Robot::Tree(_) => observation.pick(self.effector(q), out),
        }
    }

    /// The effector point in metres for a command in learner units (z = 0 for planar arms).
    pub fn effector(&self, q: &[f64]) -> [f64; 3] {
        match self {
            Robot::Planar(arm) => {
                let [x, y] = arm.effector(q);
                [x, y, 0.0]
            }
            Robot::Tree(t) => t.tree.effector(&t.space.to_physical(q)),
        }
    }

    /// ∂p/∂q in metres per learner unit, row-major 3 × m.
    pub fn jacobian(&self, q: &[f64]) -> Vec<f64> {
        match self {
            Robot::Planar(arm) => {
                let mut jac = arm.jacobian(q);
                jac.resize(3 * q.len(), 0.0);
                jac
            }
            Robot::Tree(t) => {
                let mut jac = t.tree.jacobian(&t.space.to_physical(q));
                let m = q.len();
                for row in jac.chunks_exact_mut(m) {
                    for (d, (_, half)) in row.iter_mut().zip(t.space.scale()) {
                        *d *= half;
                    }
                }
                jac
            }
        }
    }

    /// The robot's links as 3-D segments for drawing, at a command in learner units.
    pub fn skeleton(&self, q: &[f64]) -> Vec<([f64; 3], [f64; 3])> {
        match self {
            Robot::Planar(arm) => arm
                .joint_positions(q)
                .windows(2)
                .map(|w| ([w[0][0], w[0][1], 0.0], [w[1][0], w[1][1], 0.0]))
                .collect(),
            Robot::Tree(t) => t.tree.segments(&t.space.to_physical(q)),
        }
    }

    /// How far the effector can be from the root, in metres: for framing views.
    pub fn reach_m(&self, q_home: &[f64]) -> f64 {
        match self {
            Robot::Planar(arm) => arm.length_m(),
            Robot::Tree(_) => self
                .skeleton(q_home)
                .iter()
                .map(|(a, b)| {
                    let d: f64 = (0..3).map(|k| (a[k] - b[k]).powi(2)).sum();
                    d.sqrt()
                })
                .sum(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planar_robot_is_the_arm() {
        let arm = Arm::uniform(3, 1.0);
        let robot = Robot::Planar(arm.clone());
        let q = [0.3, -0.2, 0.9];
        let p = arm.effector(&q);
        assert_eq!(robot.effector(&q), [p[0], p[1], 0.0]);
        let mut y = [0.0];
        robot.observe(Observation::PLANAR_HEIGHT, &q, &mut y);
        assert_eq!(y[0], arm.height(&q));
        assert_eq!(robot.skeleton(&q).len(), 3);
        assert_eq!(robot.joint_names(), vec!["q1", "q2", "q3"]);
    }
}
