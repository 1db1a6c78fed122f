//! Robots described by a kinematic tree (URDF):
//!
//! - `kinematic_tree`: [`KinematicTree`], its accessors and the effector's forward kinematics;
//! - `joints`: what a joint is and does ([`JointKind`], [`ActiveJoint`]);
//! - `path`: the steps from the root to the effector that the forward kinematics walks;
//! - `build`: the tree assembled from its joints;
//! - `frames`: every link's frame, for the Jacobian and for drawing;
//! - `affine`: rigid transforms in URDF's convention.
//!
//! The batched forward kinematics on SIMD lanes is in [`super::lanes`].
//!
//! [`KinematicTree`]: kinematic_tree::KinematicTree
//! [`JointKind`]: joints::JointKind
//! [`ActiveJoint`]: joints::ActiveJoint

pub(crate) mod affine;
pub(crate) mod build;
pub(crate) mod frames;
pub(crate) mod joints;
pub(crate) mod kinematic_tree;
pub(crate) mod path;
#[cfg(test)]
mod tests;
