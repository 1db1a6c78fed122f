//! R, the exploration range (eq. 16): the largest disturbance of a joint on X*, as a config
//! states it, and what it is for each joint in the learner's units.
//!
//! One rule: R is given in radians (metres for a prismatic joint) with `range_rad`, which
//! means the same on any robot, or, as the paper does for its humanoid (IV-D), as a share of
//! each joint's half-range with `range_normalised`. A learner that sees normalised joints
//! perturbs joint i by R / half_i in the first case and by R in the second.

use serde::{Deserialize, Serialize};

use crate::engine::robot::joint_space::JointSpace;
use crate::engine::robot::kinematics::Robot;

/// What R is measured in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RangeUnit {
    /// Radians, metres for a prismatic joint: the same size on any robot.
    #[default]
    Radians,
    /// A share of each joint's half-range (q_n ∈ [−1, 1] spans the limits).
    Normalised,
}

impl RangeUnit {
    /// The config key that gives R in this unit.
    pub fn key(self) -> &'static str {
        match self {
            RangeUnit::Radians => "range_rad",
            RangeUnit::Normalised => "range_normalised",
        }
    }

    /// The unit as a frame's header writes it.
    pub fn symbol(self) -> &'static str {
        match self {
            RangeUnit::Radians => "rad",
            RangeUnit::Normalised => "(normalised)",
        }
    }
}

/// R_i for each joint of `robot`, in the learner's units, for R = `range` in `unit`. A joint
/// without finite limits takes R as it is under `Normalised` (the config refuses that case).
pub fn joint_ranges(range: f64, unit: RangeUnit, robot: &Robot) -> Vec<f64> {
    let m = robot.joints();
    let Some(tree) = robot.as_tree() else {
        return vec![range; m];
    };
    space_ranges(range, unit, &tree.space)
}

/// R_i for each joint of `space`, in its units, for R = `range` in `unit`: as for a tree
/// robot's joints in that space.
pub(crate) fn space_ranges(range: f64, unit: RangeUnit, space: &JointSpace) -> Vec<f64> {
    let normalised = space.is_normalised();
    let halves = space.scale().iter().zip(space.bounds());
    halves
        .map(|(&(_, scale_half), &(lo, hi))| match (unit, normalised) {
            (RangeUnit::Radians, true) => range / scale_half,
            (RangeUnit::Normalised, false) if (hi - lo).is_finite() => range * 0.5 * (hi - lo),
            _ => range,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::robot::test_robots::humanoid_normalised;

    /// In radians, a normalised joint is perturbed by R over its half-range, so a joint with
    /// a wide range moves by a smaller share of it; as a share, every joint by R.
    #[test]
    fn radians_are_shared_out_by_each_joints_half_range() {
        let robot = humanoid_normalised();
        let halves: Vec<f64> = robot
            .as_tree()
            .expect("a tree")
            .space
            .scale()
            .iter()
            .map(|&(_, half)| half)
            .collect();
        let radians = joint_ranges(0.2, RangeUnit::Radians, &robot);
        for (range, half) in radians.iter().zip(&halves) {
            assert_eq!(*range, 0.2 / half);
        }
        assert!(radians.iter().any(|r| *r != radians[0]), "joints differ");
        assert_eq!(
            joint_ranges(0.2, RangeUnit::Normalised, &robot),
            vec![0.2; 15]
        );
        let planar = Robot::Planar(crate::engine::Arm::uniform(3, 1.0));
        assert_eq!(joint_ranges(0.2, RangeUnit::Radians, &planar), vec![0.2; 3]);
    }
}
