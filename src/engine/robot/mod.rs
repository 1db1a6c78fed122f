//! The robots the learner drives, and what it observes of them:
//!
//! - `task`: the task ([`Task`]) and the observed coordinates of the effector ([`Observation`]);
//! - `arm`: the planar arm ([`Arm`]) and its forward kinematics f(q), eq. (1);
//! - `tree`: robots described by a kinematic tree ([`KinematicTree`]);
//! - `urdf`: kinematic trees loaded from URDF files;
//! - `kinematics`: [`Robot`], either kind in the learner's joint units;
//! - `joint_space`: those units ([`JointSpace`]); `clamp_limits`: the limits as vectors;
//!   `command_space`: the joints without their kinematics, as commands need them;
//! - `home`: default home postures; `posing`: posing a robot by hand; `suggested_task`: a home
//!   posture and a reachable X* chosen from a robot's kinematics;
//! - `lanes`: kernels, the forward kinematics of many samples at once on SIMD lanes.
//!
//! [`Task`]: task::Task
//! [`Observation`]: task::Observation
//! [`Arm`]: arm::Arm
//! [`KinematicTree`]: tree::kinematic_tree::KinematicTree
//! [`Robot`]: kinematics::Robot
//! [`JointSpace`]: joint_space::JointSpace

pub(crate) mod arm;
pub(crate) mod clamp_limits;
pub(crate) mod command_space;
pub(crate) mod home;
pub(crate) mod joint_space;
pub(crate) mod kinematics;
pub(crate) mod lanes;
pub(crate) mod posing;
pub(crate) mod suggested_task;
pub(crate) mod task;
#[cfg(test)]
pub(crate) mod test_robots;
pub(crate) mod tree;
pub mod urdf;
