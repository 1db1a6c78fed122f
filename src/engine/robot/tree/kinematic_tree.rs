//! A serial chain read out of a kinematic tree (a robot described by URDF): the effector's
//! forward kinematics f(q), which the batched kernels in [`super::super::lanes`] are checked
//! against, and what the tree is made of.
//!
//! URDF convention: child = parent · Trans(xyz) · Rz(yaw)·Ry(pitch)·Rx(roll) · motion, with the
//! motion Rot(axis, q) for revolute and continuous joints, Trans(axis · q) for prismatic ones and
//! the identity for fixed ones. A mimic joint's q is its master's times its multiplier plus its
//! offset. Built by `engine::urdf`, which checks the file first.

use super::affine::Affine;
use super::joints::{ActiveJoint, MimicJoint, TreeJoint};
use super::path::{Move, Step};

/// A robot described by URDF, read as the serial chain from its root to one effector point,
/// with the rest of the tree kept for drawing.
#[derive(Clone, Debug, PartialEq)]
pub struct KinematicTree {
    pub(in crate::engine::robot) name: String,
    pub(in crate::engine::robot) links: Vec<String>,
    pub(in crate::engine::robot) root: usize,
    /// Parents before children.
    pub(in crate::engine::robot) joints: Vec<TreeJoint>,
    pub(in crate::engine::robot) active: Vec<ActiveJoint>,
    /// For each active joint, its index into `joints`.
    pub(in crate::engine::robot) active_index: Vec<usize>,
    pub(in crate::engine::robot) effector_link: usize,
    pub(in crate::engine::robot) effector_point_m: [f64; 3],
    /// The active joints between root and effector, root first.
    pub(in crate::engine::robot) steps: Vec<Step>,
    /// The effector point in the frame after the last step.
    pub(in crate::engine::robot) tail_m: [f64; 3],
    /// The joints from the root to the effector link, root first, as indices into `joints`.
    pub(in crate::engine::robot) path: Vec<usize>,
    /// The joints that follow another, in file order.
    pub(in crate::engine::robot) mimics: Vec<MimicJoint>,
}

impl KinematicTree {
    /// m, the active joints in the learner's order.
    pub fn joints(&self) -> usize {
        self.active.len()
    }

    /// The joints the learner commands, in its order.
    pub fn active(&self) -> &[ActiveJoint] {
        &self.active
    }

    /// The joints that follow another instead of being commanded, in file order.
    pub fn mimic_joints(&self) -> &[MimicJoint] {
        &self.mimics
    }

    /// The robot's name in its URDF.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The name of the root link, the one that is no joint's child.
    pub fn root_link(&self) -> &str {
        &self.links[self.root]
    }

    /// The name of the link that carries the effector point.
    pub fn effector_link(&self) -> &str {
        &self.links[self.effector_link]
    }

    /// The effector point in the effector link's frame, metres.
    pub fn effector_point_m(&self) -> [f64; 3] {
        self.effector_point_m
    }

    /// Effector position (x, y, z) in metres in the root frame for active joint values `q`
    /// (radians, or metres for prismatic joints): f(q), the point carried from the hand back to
    /// the root one step at a time. The batched kernels are checked against it, and it against
    /// the product of every link's frame.
    pub fn effector(&self, q: &[f64]) -> [f64; 3] {
        let mut p = self.tail_m;
        for step in self.steps.iter().rev() {
            let v = step.value(q[step.active]);
            p = match step.motion {
                Move::RotX => {
                    let (s, c) = v.sin_cos();
                    [p[0], c * p[1] - s * p[2], s * p[1] + c * p[2]]
                }
                Move::RotY => {
                    let (s, c) = v.sin_cos();
                    [c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2]]
                }
                Move::RotZ => {
                    let (s, c) = v.sin_cos();
                    [c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]]
                }
                Move::Rot(axis) => Affine::rotation(axis, v).apply(p),
                Move::Slide(axis) => [p[0] + axis[0] * v, p[1] + axis[1] * v, p[2] + axis[2] * v],
            };
            p = step.fixed.apply(p);
        }
        p
    }
}
