//! Kernels: the robots' forward kinematics on many samples at once, as SIMD lanes. Each is an
//! optimisation of a scalar definition, [`Arm::effector`] or [`KinematicTree::effector`], and
//! is tested against it: the four-lane paths within rounding (fused multiply-adds, `wide`'s
//! sine), the eight-lane (AVX-512) paths against the four-lane ones bit for bit.
//!
//! - `sin_cos_x4`, `sin_cos_x8`: sine and cosine on four and eight lanes, `wide`'s bits;
//! - `arm_x4`, `arm_x8`: the planar chain; `arm_batch`: its entry points, rows or lanes;
//! - `arm_joints_x4`: the planar chain of one posture, its joints in lanes;
//! - `tree_x4`, `tree_x8`: a kinematic tree's path; `tree_batch`: its entry points.
//!
//! [`Arm::effector`]: super::arm::Arm::effector
//! [`KinematicTree::effector`]: super::tree::kinematic_tree::KinematicTree::effector

pub(crate) mod arm_batch;
pub(crate) mod arm_joints_x4;
pub(crate) mod arm_x4;
#[cfg(target_arch = "x86_64")]
pub(crate) mod arm_x8;
pub(crate) mod sin_cos_x4;
pub(crate) mod sin_cos_x8;
pub(crate) mod tree_batch;
pub(crate) mod tree_x4;
#[cfg(target_arch = "x86_64")]
pub(crate) mod tree_x8;
