//! How an estimate uses each joint over a set of targets: the least and greatest g_i(x*), the
//! home value, and whether the joint moves the effector at all (the paper's Fig. 11, where the
//! task-irrelevant joints stay put and the relevant ones are used). The figure and the
//! window's joint-usage view both read it from here, so they cannot disagree.

use crate::engine::learn::snapshot::Snapshot;

/// How one joint is used by the estimate over the given targets.
#[derive(Clone, Debug, PartialEq)]
pub struct JointUse {
    /// The joint's name: its URDF name, or q1, q2, ... for a planar arm.
    pub name: String,
    /// Whether the joint moves the effector: it lies between the root and the effector link
    /// (every joint of a planar arm does).
    pub moves_effector: bool,
    /// The joint's value in the home posture, in learner units.
    pub home: f64,
    /// The least g_i(x*) over the targets, joint limits applied, in learner units.
    pub min: f64,
    /// The greatest g_i(x*) over the targets, joint limits applied, in learner units.
    pub max: f64,
}

impl JointUse {
    /// How far g_i(x*) spans over the targets, max − min, in learner units.
    pub fn range(&self) -> f64 {
        self.max - self.min
    }
}

/// Each joint's use by the estimate over `targets` (flattened, n per target), in the learner's
/// joint order. A planar arm's joints all move its effector. With no targets, min is +∞ and max
/// −∞ (an empty range).
pub fn joint_uses(snap: &Snapshot, targets: &[f64]) -> Vec<JointUse> {
    let p = &snap.params;
    let n = p.observation.dims();
    let names = p.robot.joint_names();
    let moves: Vec<bool> = match p.robot.as_tree() {
        Some(t) => t.tree.active().iter().map(|j| j.moves_effector).collect(),
        None => vec![true; names.len()],
    };
    let mut uses: Vec<JointUse> = names
        .into_iter()
        .zip(moves)
        .zip(&p.home)
        .map(|((name, moves_effector), &home)| JointUse {
            name,
            moves_effector,
            home,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
        })
        .collect();
    for target in targets.chunks_exact(n) {
        for (u, q) in uses.iter_mut().zip(snap.posture(target)) {
            u.min = u.min.min(q);
            u.max = u.max.max(q);
        }
    }
    uses
}

/// Largest range among the joints that do not move the effector (0 if there are none).
pub fn irrelevant_range(joints: &[JointUse]) -> f64 {
    joints
        .iter()
        .filter(|j| !j.moves_effector)
        .map(JointUse::range)
        .fold(0.0, f64::max)
}

/// (joints moving the effector that range over more than `threshold`, joints moving it).
pub fn relevant_used(joints: &[JointUse], threshold: f64) -> (usize, usize) {
    let relevant: Vec<&JointUse> = joints.iter().filter(|j| j.moves_effector).collect();
    (
        relevant.iter().filter(|j| j.range() > threshold).count(),
        relevant.len(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::learn::learner::height_params;
    use crate::engine::learn::model::features::PolynomialFeatures;
    use crate::engine::learn::model::inverse::InverseModel;
    use crate::engine::{Arm, Learner, Robot};

    /// A 3-joint arm on the height task whose estimate is g_i(x) = home_i + c_i·x: over the
    /// heights −1, 0.5, 1 joint i ranges over home_i ± |c_i|.
    #[test]
    fn a_linear_estimate_ranges_over_home_plus_minus_its_slope() {
        let mut params = height_params();
        params.robot = Robot::Planar(Arm::uniform(3, 1.0));
        params.home = vec![0.1, -0.2, 0.3];
        params.degree = 1;
        let mut snap = Snapshot::capture(&Learner::new(params, 1, 0), &[]);
        let mut model = InverseModel::at_home(PolynomialFeatures::new(1, 1), &[0.1, -0.2, 0.3]);
        // Row i is [constant, slope] (row-major m × p).
        let slopes = [0.5, -0.25, 0.0];
        for (i, c) in slopes.iter().enumerate() {
            model.weights_mut()[2 * i + 1] = *c;
        }
        snap.model = model.into();
        let uses = joint_uses(&snap, &[-1.0, 0.5, 1.0]);
        let expected = [
            ("q1", 0.1, -0.4, 0.6),
            ("q2", -0.2, -0.45, 0.05),
            ("q3", 0.3, 0.3, 0.3),
        ];
        assert_eq!(uses.len(), 3);
        for (u, (name, home, min, max)) in uses.iter().zip(expected) {
            assert_eq!(u.name, name);
            assert!(u.moves_effector, "a planar arm's joints all move it");
            assert_eq!(u.home, home);
            assert!((u.min - min).abs() < 1e-12, "{u:?}");
            assert!((u.max - max).abs() < 1e-12, "{u:?}");
        }
        assert!((uses[0].range() - 1.0).abs() < 1e-12);
        assert_eq!(uses[2].range(), 0.0);
        assert_eq!(relevant_used(&uses, 0.3), (2, 3));
        assert_eq!(irrelevant_range(&uses), 0.0);
    }

    #[test]
    fn a_tree_robot_says_which_joints_move_its_effector() {
        let mut params = height_params();
        params.robot = crate::engine::robot::test_robots::humanoid_normalised();
        let moves: Vec<bool> = params
            .robot
            .as_tree()
            .expect("a tree")
            .tree
            .active()
            .iter()
            .map(|j| j.moves_effector)
            .collect();
        params.home = vec![0.0; 15];
        let snap = Snapshot::capture(&Learner::new(params, 1, 0), &[]);
        let uses = joint_uses(&snap, &[0.2, 0.3]);
        assert_eq!(
            uses.iter().map(|u| u.moves_effector).collect::<Vec<_>>(),
            moves
        );
        assert_eq!(uses.iter().filter(|u| u.moves_effector).count(), 9);
        assert_eq!(uses[5].name, "R_SHOULDER_P");
    }
}
