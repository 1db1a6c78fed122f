//! The inverse estimate g(x) = M·Φ(x) (eq. 15): its features, their conditioning, and the
//! solvers that fit M to an epoch's weighted samples.

pub mod conditioning;
pub mod features;
pub mod inverse;
pub mod inverse_estimate;
pub mod solver;
