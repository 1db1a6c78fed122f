//! Exploration: how a learner departs from its own estimate to find out more.
//!
//! The paper's exploration is a linear disturbance E^v(x) = A^v·x + b^v, drawn anew for every
//! variation and fixed along its path (eqs. 7, 16): [`LinearPerturbation`]. Another rule is one
//! more implementation of [`Exploration`], which [`new_exploration`] returns for the setups that
//! ask for it. The lanes engine computes the linear perturbation only, many variations at a
//! time.

use rand_chacha::ChaCha8Rng;

use crate::engine::VariationAmplitude;
use crate::engine::learn::variation::Perturbation;

/// A disturbance of the inverse estimate's command, q = g(x*) + e(x*).
pub trait Exploration: std::fmt::Debug + Send {
    /// Draws a fresh disturbance: a new variation's.
    fn draw(&mut self, rng: &mut ChaCha8Rng);

    /// Adds e(x*) to each joint's command in `q`.
    fn disturb(&self, target: &[f64], q: &mut [f64]);
}

/// What the paper's exploration is drawn from: R, the box of X* that bounds it, and how the
/// draws spread below R.
#[derive(Clone, Debug, PartialEq)]
pub struct LinearPerturbation {
    /// R_i, the largest disturbance of each joint on X* (eq. 16), in learner units.
    pub ranges: Vec<f64>,
    /// The bounding box of X*, (min, max) per coordinate in metres, on which |e_i| ≤ R.
    pub bounds: Vec<(f64, f64)>,
    /// How the draws spread below R.
    pub amplitude: VariationAmplitude,
    current: Perturbation,
}

impl LinearPerturbation {
    /// The zero disturbance of m joints over n inputs, until the first draw.
    pub fn new(
        (joints, inputs): (usize, usize),
        ranges: &[f64],
        bounds: &[(f64, f64)],
        amplitude: VariationAmplitude,
    ) -> Self {
        Self {
            ranges: ranges.to_vec(),
            bounds: bounds.to_vec(),
            amplitude,
            current: Perturbation::zero(joints, inputs),
        }
    }
}

impl Exploration for LinearPerturbation {
    /// A^v and b^v with |e_i(x)| ≤ R_i for every joint on X* (eq. 16).
    fn draw(&mut self, rng: &mut ChaCha8Rng) {
        self.current
            .draw(rng, &self.ranges, &self.bounds, self.amplitude);
    }

    /// q_i += b_i + a_i1·x*_1 + … + a_in·x*_n (eq. 7).
    fn disturb(&self, target: &[f64], q: &mut [f64]) {
        for (i, qi) in q.iter_mut().enumerate() {
            *qi += self.current.disturbance(i, target);
        }
    }
}

/// The exploration a learner's epoch draws its variations from.
pub fn new_exploration(
    dims: (usize, usize),
    ranges: &[f64],
    bounds: &[(f64, f64)],
    amplitude: VariationAmplitude,
) -> Box<dyn Exploration> {
    Box::new(LinearPerturbation::new(dims, ranges, bounds, amplitude))
}
