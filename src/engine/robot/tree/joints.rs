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

/// A joint that follows another instead of being commanded, as its URDF `<mimic>` says: its
/// value is multiplier · (the master's value) + offset.
#[derive(Clone, Debug, PartialEq)]
pub struct MimicJoint {
    /// The joint's name in the URDF.
    pub name: String,
    /// The joint it follows, as the URDF names it (itself perhaps a mimic joint).
    pub master: String,
    /// 1 unless the URDF gives another.
    pub multiplier: f64,
    /// Radians or metres; 0 unless the URDF gives another.
    pub offset: f64,
}

/// How a mimic joint follows an active joint, its chain of masters composed into one line:
/// value = multiplier · q\[active\] + offset.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Follow {
    pub(crate) active: usize,
    pub(crate) multiplier: f64,
    pub(crate) offset: f64,
}

impl Follow {
    /// The mimic joint's value for its active master's value `q`.
    #[inline(always)]
    pub(crate) fn value(&self, q: f64) -> f64 {
        self.multiplier * q + self.offset
    }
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
    /// The active joint a mimic joint follows, if its chain of masters ends at one.
    pub(crate) follows: Option<Follow>,
    /// The value of a joint that is neither active nor fixed and follows no active joint.
    pub(crate) frozen: f64,
}

impl TreeJoint {
    /// The joint's value at active joint values `q`.
    pub(crate) fn value(&self, q: &[f64]) -> f64 {
        match (self.active, self.follows) {
            (Some(a), _) => q[a],
            (None, Some(follow)) => follow.value(q[follow.active]),
            (None, None) => self.frozen,
        }
    }
}

/// A joint's motion, given its value q (radians or metres).
pub(crate) fn motion(kind: JointKind, axis: [f64; 3], q: f64) -> Affine {
    match kind {
        JointKind::Revolute | JointKind::Continuous => Affine::rotation(axis, q),
        JointKind::Prismatic => Affine::translation([axis[0] * q, axis[1] * q, axis[2] * q]),
        JointKind::Fixed => Affine::IDENTITY,
    }
}
