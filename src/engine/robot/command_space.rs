//! What the learner's commands need to know of a robot, and nothing of its kinematics: how
//! many joints it has, the limits a command is clamped to and the ranges motor babbling draws
//! from, all in learner units. A [`Robot`] has them, and so has a bare [`JointSpace`]: the
//! joints of a robot whose forward kinematics the learner is told rather than computes.

use super::joint_space::{JointSpace, clamp_to};
use super::kinematics::Robot;

/// The joints a learner commands, in learner units, without their kinematics.
pub trait CommandSpace {
    /// m, the joints the learner commands.
    fn joints(&self) -> usize;

    /// Clamps a command to the joint limits: the executed (and observed) posture is the
    /// clamped one.
    fn clamp(&self, q: &mut [f64]);

    /// The interval motor babbling draws joint `i` from.
    fn motor_range(&self, i: usize) -> (f64, f64);
}

impl CommandSpace for Robot {
    fn joints(&self) -> usize {
        Robot::joints(self)
    }

    fn clamp(&self, q: &mut [f64]) {
        Robot::clamp(self, q)
    }

    fn motor_range(&self, i: usize) -> (f64, f64) {
        Robot::motor_range(self, i)
    }
}

impl CommandSpace for JointSpace {
    fn joints(&self) -> usize {
        self.bounds().len()
    }

    fn clamp(&self, q: &mut [f64]) {
        clamp_to(q, self.bounds());
    }

    fn motor_range(&self, i: usize) -> (f64, f64) {
        JointSpace::motor_range(self, i)
    }
}
