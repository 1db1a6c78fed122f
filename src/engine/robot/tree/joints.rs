//! The joints of a kinematic tree: what each does, the ones the learner commands, and a joint's
//! motion at a given value.

use super::affine::Affine;

/// What a joint does, as URDF names it (floating and planar joints are refused or, off the
/// effector's path, shown as fixed).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum JointKind {
    /// Turns about its axis between limits, its value in radians.
    Revolute,
    /// Turns about its axis without limits, its value in radians.
    Continuous,
    /// Slides along its axis, its value in metres.
    Prismatic,
    /// Does not move.
    Fixed,
}

impl JointKind {
    /// The kind's name as URDF writes it, such as "revolute".
    pub fn name(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Continuous => "continuous",
            JointKind::Prismatic => "prismatic",
            JointKind::Fixed => "fixed",
        }
    }
}

/// A joint the learner commands.
#[derive(Clone, Debug, PartialEq)]
pub struct ActiveJoint {
    /// The joint's name in the URDF.
    pub name: String,
    /// Never `Fixed`.
    pub kind: JointKind,
    /// Unit vector in the joint's frame.
    pub axis: [f64; 3],
    /// (lower, upper) in radians or metres; None for continuous joints and unlimited ones.
    pub limits: Option<(f64, f64)>,
    /// On the path from the root to the effector link.
    pub moves_effector: bool,
}

/// One joint of the whole tree, as the builder hands it over.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct TreeJoint {
    pub(crate) name: String,
    /// Floating and planar joints off the effector's path come as `Fixed`.
    pub(crate) kind: JointKind,
    pub(crate) parent: usize,
    pub(crate) child: usize,
    pub(crate) origin: Affine,
    /// Unit vector.
    pub(crate) axis: [f64; 3],
    pub(crate) limits: Option<(f64, f64)>,
    /// Index into the active joints, if the learner commands this joint.
    pub(crate) active: Option<usize>,
    /// The value of a joint that is neither active nor fixed.
    pub(crate) frozen: f64,
}

/// A joint's motion, given its value q (radians or metres).
pub(crate) fn motion(kind: JointKind, axis: [f64; 3], q: f64) -> Affine {
    match kind {
        JointKind::Revolute | JointKind::Continuous => Affine::rotation(axis, q),
        JointKind::Prismatic => Affine::translation([axis[0] * q, axis[1] * q, axis[2] * q]),
        JointKind::Fixed => Affine::IDENTITY,
    }
}
