//! The inverse estimate: the kinds a learner can learn ([`learned_model`]), the paper's
//! g(x) = M·Φ(x) (eq. 15) with its features, their conditioning, and the solvers that fit M to
//! an epoch's weighted samples.

pub mod conditioning;
pub mod features;
pub mod inverse;
pub mod inverse_estimate;
pub mod learned_model;
pub mod solver;
