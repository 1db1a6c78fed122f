//! Which learning a config runs: batch epochs (the 2010 algorithm) or online goal babbling,
//! learning from every sample as it is made; and the online keys' defaults.

use serde::Serialize;

/// `learning`: how the inverse model learns.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Learning {
    /// Epochs of V perturbed paths, fitted together (Rolf, Steil, Gienger 2010).
    #[default]
    Batch,
    /// One sample at a time along continuous movements (Rolf, Steil, Gienger 2011).
    Online,
}

/// `inverse_model`: what g(x*) is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum InverseModel {
    /// g(x*) = M·Φ^P(x*).
    Polynomial,
    /// A local linear map.
    Llm,
}

/// The online keys' defaults, filled in by `resolve` when learning is online.
pub const ONLINE_LEARNING_RATE: f64 = 0.5;
/// η of the polynomial online: a global model's step moves g everywhere, so it is smaller.
pub const ONLINE_POLYNOMIAL_LEARNING_RATE: f64 = 0.01;
pub const EXPLORATION_SIGMA: f64 = 0.1;
pub const SIGMA_DELTA: f64 = 0.1;
pub const MOVEMENT_STEPS: usize = 25;
pub const HOME_PROBABILITY: f64 = 0.1;
pub const LLM_RADIUS_M: f64 = 0.1;
pub const SAMPLES: u64 = 50_000;
pub const EVAL_EVERY_SAMPLES: u64 = 1000;
