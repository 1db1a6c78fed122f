//! What an epoch needs to know about the learner's setup: the robot, the targets, the
//! exploration's parameters and the noise, borrowed for the epoch.

use crate::engine::learn::noise::SensoryNoise;
use crate::engine::learn::strategy::Strategy;
use crate::engine::learn::targets::TargetSet;
use crate::engine::learn::variation::VariationAmplitude;
use crate::engine::robot::clamp_limits::ClampLimits;
use crate::engine::robot::kinematics::Robot;
use crate::engine::robot::task::Observation;

/// Everything an epoch needs to know about the setup, borrowed from the learner.
pub struct EpochSetup<'a> {
    pub observation: Observation,
    pub strategy: Strategy,
    pub robot: &'a Robot,
    /// What commands are clamped to: the robot's limits, if it has any.
    pub limits: Option<&'a ClampLimits>,
    pub targets: &'a TargetSet,
    pub bounds: &'a [(f64, f64)],
    /// The home posture in learner units.
    pub home: &'a [f64],
    pub range_rad: f64,
    pub amplitude: VariationAmplitude,
    pub variations: usize,
    pub noise: SensoryNoise,
}
