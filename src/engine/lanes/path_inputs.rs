//! What an epoch's path gives every variation on the lanes.

use crate::engine::learn::epoch_setup::EpochSetup;
use crate::engine::learn::model::conditioning::InputScaling;

/// What an epoch's path gives every variation.
#[derive(Clone, Copy)]
pub struct PathInputs<'a> {
    pub setup: &'a EpochSetup<'a>,
    /// x*_t, n per step.
    pub targets: &'a [f64],
    /// g(x*_t), m per step.
    pub estimates: &'a [f64],
    /// Δx*_t = x*_t − x*_{t−1}, n per step (0 at t = 0).
    pub target_steps: &'a [f64],
    /// 1/‖x*_t − x*_{t−1}‖ per step (0 at t = 0).
    pub inv_target_steps: &'a [f64],
    /// The model's input conditioning, applied to x as it is summed.
    pub scaling: Option<&'a InputScaling>,
}
