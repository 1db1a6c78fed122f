//! What an epoch needs to know about the learner's setup: the robot, the targets, the
//! exploration's parameters and the noise, borrowed for the epoch. The robot is a [`Robot`]
//! when the epoch computes what it observes, or only its joints
//! ([`CommandSpace`](crate::engine::CommandSpace)) when the epoch's commands are planned and
//! what they reached is told (`crate::ask_tell`).

use crate::engine::learn::noise::SensoryNoise;
use crate::engine::learn::strategy::Strategy;
use crate::engine::learn::targets::TargetSet;
use crate::engine::learn::variation::VariationAmplitude;
use crate::engine::learn::weights::Weighting;
use crate::engine::robot::clamp_limits::ClampLimits;
use crate::engine::robot::kinematics::Robot;
use crate::engine::robot::task::Observation;

/// Everything an epoch needs to know about the setup, borrowed from the learner.
pub struct EpochSetup<'a, R: ?Sized = Robot> {
    /// Which effector coordinates x consists of.
    pub observation: Observation,
    /// How the epoch explores.
    pub strategy: Strategy,
    /// The robot the epoch drives (and observes, if it is a [`Robot`]).
    pub robot: &'a R,
    /// What commands are clamped to: the robot's limits, if it has any.
    pub limits: Option<&'a ClampLimits>,
    /// X*, which the epoch's target path runs through.
    pub targets: &'a TargetSet,
    /// The bounding box of X*, (min, max) per coordinate in metres, on which disturbances
    /// are bounded.
    pub bounds: &'a [(f64, f64)],
    /// The home posture in learner units.
    pub home: &'a [f64],
    /// R_i, the largest disturbance of each joint on X*, in learner units.
    pub ranges: &'a [f64],
    /// How the disturbances spread within R.
    pub amplitude: VariationAmplitude,
    /// V, the number of variations per epoch.
    pub variations: usize,
    /// The factors of eq. (11) that weight a goal-babbling sample.
    pub weighting: Weighting,
    /// The sensory noise on what the epoch observes (III-E).
    pub noise: SensoryNoise,
}
