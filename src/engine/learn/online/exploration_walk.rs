//! The exploration of online goal babbling: a linear perturbation of the command that varies
//! slowly, q = g(x*) + A·x* + b, with A and b taking a step of a random walk after every sample
//! that keeps their spread at σ: A ← ν·(A + N(0, σ_Δ²)), b ← ν·(b + N(0, σ_Δ²)),
//! ν = √(σ² / (σ² + σ_Δ²)).

use rand::{Rng, RngExt};
use rand_distr::StandardNormal;

/// A and b, m × n and m, and the walk's step.
#[derive(Clone, Debug, PartialEq)]
pub struct ExplorationWalk {
    inputs: usize,
    a: Vec<f64>,
    b: Vec<f64>,
    sigma: f64,
    sigma_delta: f64,
    nu: f64,
}

impl ExplorationWalk {
    /// A and b drawn from N(0, σ²) for m joints and n inputs; each step adds N(0, σ_Δ²) with
    /// σ_Δ = `delta_share`·σ before shrinking by ν.
    pub fn new(
        (joints, inputs): (usize, usize),
        sigma: f64,
        delta_share: f64,
        rng: &mut impl Rng,
    ) -> Self {
        let sigma_delta = delta_share * sigma;
        let nu = if sigma > 0.0 {
            (sigma * sigma / (sigma * sigma + sigma_delta * sigma_delta)).sqrt()
        } else {
            1.0
        };
        let mut draw = |count: usize| -> Vec<f64> {
            (0..count)
                .map(|_| sigma * rng.sample::<f64, _>(StandardNormal))
                .collect()
        };
        let a = draw(joints * inputs);
        let b = draw(joints);
        Self {
            inputs,
            a,
            b,
            sigma,
            sigma_delta,
            nu,
        }
    }

    /// One step of the walk.
    pub fn step(&mut self, rng: &mut impl Rng) {
        for v in self.a.iter_mut().chain(self.b.iter_mut()) {
            *v = self.nu * (*v + self.sigma_delta * rng.sample::<f64, _>(StandardNormal));
        }
    }

    /// q_i += b_i + Σ_j A_ij·x*_j.
    pub fn disturb(&self, target: &[f64], q: &mut [f64]) {
        for (i, qi) in q.iter_mut().enumerate() {
            let row = &self.a[i * self.inputs..(i + 1) * self.inputs];
            *qi += self.b[i] + row.iter().zip(target).map(|(a, x)| a * x).sum::<f64>();
        }
    }

    /// A (m × n, row by row) and b (m), where the walk is.
    pub fn perturbation(&self) -> (&[f64], &[f64]) {
        (&self.a, &self.b)
    }

    /// Puts the walk at A = `a`, b = `b`; false, changing nothing, if they are not its sizes.
    pub fn set_perturbation(&mut self, a: &[f64], b: &[f64]) -> bool {
        if a.len() != self.a.len() || b.len() != self.b.len() {
            return false;
        }
        self.a.copy_from_slice(a);
        self.b.copy_from_slice(b);
        true
    }

    /// σ, the spread the walk keeps.
    pub fn sigma(&self) -> f64 {
        self.sigma
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn the_walk_keeps_its_spread_and_moves_slowly() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut walk = ExplorationWalk::new((1, 1), 0.1, 0.1, &mut rng);
        let (mut sum_sq, mut largest_step, steps) = (0.0, 0.0f64, 200_000);
        let mut before = walk.b[0];
        for _ in 0..steps {
            walk.step(&mut rng);
            sum_sq += walk.b[0] * walk.b[0];
            largest_step = largest_step.max((walk.b[0] - before).abs());
            before = walk.b[0];
        }
        let spread = (sum_sq / steps as f64).sqrt();
        assert!((spread - 0.1).abs() < 0.01, "spread {spread}");
        assert!(
            largest_step < 0.06,
            "steps of about σ_Δ = 0.01: {largest_step}"
        );
    }
}
