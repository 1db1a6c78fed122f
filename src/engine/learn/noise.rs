//! Sensory noise (III-E): Gaussian white noise on what the learner observes, the effector
//! position x_t^v and the joint angles q_t^v. The arm itself moves exactly as commanded; the
//! noisy observations feed both the weights (eqs. 9–10) and the learning (eq. 14).

use rand::{Rng, RngExt};
use rand_distr::StandardNormal;

/// Gaussian white noise on the observed effector position and joint angles (III-E).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SensoryNoise {
    /// σ of the noise on each effector coordinate, in metres.
    pub effector_m: f64,
    /// σ of the noise on each joint value, in learner units: radians on a planar arm,
    /// normalised units on a tree robot, as the key `noise_joint_rad` says.
    pub joint_rad: f64,
}

impl SensoryNoise {
    /// Whether both σ are zero, so observations are exact.
    pub fn is_zero(&self) -> bool {
        self.effector_m == 0.0 && self.joint_rad == 0.0
    }

    /// Adds noise to an observation in place. Draws nothing when both σ are zero, so a
    /// noise-free run consumes exactly the same random numbers as if this did not exist.
    #[inline]
    pub fn corrupt(&self, rng: &mut impl Rng, effector: &mut [f64], joints: &mut [f64]) {
        for (sigma, values) in self.noisy_kinds(effector, joints) {
            for value in values {
                *value += sigma * rng.sample::<f64, _>(StandardNormal);
            }
        }
    }

    /// The standard normal draws `corrupt` takes for a row of n effector values and m joint
    /// values.
    pub fn draws_per_row(&self, n: usize, m: usize) -> usize {
        let (effector, joints) = self.draws_per_kind(n, m);
        effector + joints
    }

    /// Of a row's draws, how many are the effector's (n, or 0 without effector noise) and how
    /// many the joints' (m, or 0), which follow them, in the order of [`Self::noisy_kinds`].
    pub fn draws_per_kind(&self, n: usize, m: usize) -> (usize, usize) {
        let count = |n, m| self.noisy_kinds(n, m).map(|(_, count)| count).sum();
        (count(n, 0), count(0, m))
    }

    /// The kinds of observation that have noise, each with its σ and `effector` or `joints`,
    /// in the order their draws are taken: the effector's, then the joints'.
    pub fn noisy_kinds<T>(&self, effector: T, joints: T) -> impl Iterator<Item = (f64, T)> {
        [(self.effector_m, effector), (self.joint_rad, joints)]
            .into_iter()
            .filter(|(sigma, _)| *sigma > 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn a_row_draws_only_for_the_kinds_with_noise() {
        let noise = |effector_m, joint_rad| SensoryNoise {
            effector_m,
            joint_rad,
        };
        assert_eq!(noise(0.0, 0.0).draws_per_kind(2, 3), (0, 0));
        assert_eq!(noise(0.1, 0.0).draws_per_kind(2, 3), (2, 0));
        assert_eq!(noise(0.0, 0.1).draws_per_kind(2, 3), (0, 3));
        assert_eq!(noise(0.1, 0.1).draws_per_kind(2, 3), (2, 3));
        assert_eq!(noise(0.1, 0.1).draws_per_row(2, 3), 5);
    }

    #[test]
    fn noise_has_the_requested_spread() {
        let noise = SensoryNoise {
            effector_m: 0.05,
            joint_rad: 0.0,
        };
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let (mut sum, mut sum_sq) = (0.0, 0.0);
        let count = 20_000;
        for _ in 0..count {
            let mut x = [1.0];
            let mut q = [0.5, 0.5];
            noise.corrupt(&mut rng, &mut x, &mut q);
            assert_eq!(q, [0.5, 0.5], "joint noise is off");
            sum += x[0] - 1.0;
            sum_sq += (x[0] - 1.0).powi(2);
        }
        let mean = sum / count as f64;
        let sd = (sum_sq / count as f64 - mean * mean).sqrt();
        assert!(mean.abs() < 0.002);
        assert!((sd - 0.05).abs() < 0.002);
    }
}
