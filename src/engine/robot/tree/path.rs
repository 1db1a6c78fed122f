//! The effector's path through a kinematic tree, as the forward kinematics walks it: one step
//! per active joint between the root and the effector link, the fixed and frozen joints folded
//! into the steps' constant transforms.

use super::affine::Affine;
use super::joints::Follow;

/// How a path joint moves the point beyond it; axis-aligned rotations are the common case in
/// URDF and need no Rodrigues.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Move {
    RotX,
    RotY,
    RotZ,
    Rot([f64; 3]),
    Slide([f64; 3]),
}

/// p ← fixed · Motion(v) · p, v the active joint's value, or the value of a mimic joint that
/// follows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Step {
    pub(crate) fixed: Affine,
    /// `fixed` has no rotation (URDF origins mostly have rpy = 0), so applying it is adding t.
    /// The products with the identity's zeros and ones would change nothing but a zero's sign.
    pub(crate) translation_only: bool,
    pub(crate) motion: Move,
    pub(crate) active: usize,
    /// The step's joint is a mimic joint following the active one.
    pub(crate) follow: Option<Follow>,
}

impl Step {
    /// The step's joint value for its active joint's value `q`.
    #[inline(always)]
    pub(crate) fn value(&self, q: f64) -> f64 {
        match &self.follow {
            None => q,
            Some(follow) => follow.value(q),
        }
    }
}
