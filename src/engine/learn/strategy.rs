//! Exploration strategies: goal babbling and the two baselines the paper argues against.

use serde::{Deserialize, Serialize};

/// How a learner explores: goal babbling or one of the baselines.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Strategy {
    /// Goal babbling, Algorithm 1: V perturbed attempts along the epoch's target path, weighted
    /// by direction × efficiency (eqs. 9–11), plus the home posture sample in every variation.
    Goal,
    /// Motor babbling (I-A): joint angles drawn uniformly from the joint range, their outcomes
    /// observed, all samples weight 1; the same number of samples per epoch as goal babbling.
    Motor,
    /// Plain goal-directed exploration (II-A): the unperturbed estimate along the target path,
    /// every sample weight 1, no home posture sample.
    Direct,
}

impl Strategy {
    /// The strategy's name as configs write it: "goal", "motor" or "direct".
    pub fn name(self) -> &'static str {
        match self {
            Strategy::Goal => "goal",
            Strategy::Motor => "motor",
            Strategy::Direct => "direct",
        }
    }
}
