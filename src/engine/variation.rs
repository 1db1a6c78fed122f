//! Structured variation (eqs. 7 and 16): a linear disturbance E^v(x) = A·x + b added to the
//! inverse estimate, drawn anew for every variation v and bounded by the exploration range R.

use rand::{Rng, RngExt};

/// E(x) = A·x + b with A ∈ R^{m×n} (row-major) and b ∈ R^m.
#[derive(Clone, Debug, PartialEq)]
pub struct Perturbation {
    pub a: Vec<f64>,
    pub b: Vec<f64>,
    inputs: usize,
}

impl Perturbation {
    pub fn zero(joints: usize, inputs: usize) -> Self {
        Self {
            a: vec![0.0; joints * inputs],
            b: vec![0.0; joints],
            inputs,
        }
    }

    /// Draws A and b uniformly in [−1, 1] and scales each joint's row so that the largest
    /// |e_i(x)| over the box `bounds` (which contains X*) equals `range_rad`. A linear function
    /// takes its extremes at the box's corners, so this bound holds everywhere on X*.
    pub fn draw(&mut self, rng: &mut impl Rng, range_rad: f64, bounds: &[(f64, f64)]) {
        let n = self.inputs;
        for i in 0..self.b.len() {
            let row = &mut self.a[i * n..(i + 1) * n];
            for a in row.iter_mut() {
                *a = rng.random_range(-1.0..=1.0);
            }
            self.b[i] = rng.random_range(-1.0..=1.0);
            let peak = row_peak(row, self.b[i], bounds);
            let scale = if peak > 0.0 { range_rad / peak } else { 0.0 };
            for a in row.iter_mut() {
                *a *= scale;
            }
            self.b[i] *= scale;
        }
    }

    /// Adds E(x) to the command q.
    #[inline]
    pub fn apply(&self, x: &[f64], q: &mut [f64]) {
        let n = self.inputs;
        for (i, qi) in q.iter_mut().enumerate() {
            let row = &self.a[i * n..(i + 1) * n];
            let mut e = self.b[i];
            for (a, xj) in row.iter().zip(x) {
                e += a * xj;
            }
            *qi += e;
        }
    }

    /// max over the box of max_i |e_i(x)|.
    pub fn peak_on(&self, bounds: &[(f64, f64)]) -> f64 {
        let n = self.inputs;
        (0..self.b.len())
            .map(|i| row_peak(&self.a[i * n..(i + 1) * n], self.b[i], bounds))
            .fold(0.0, f64::max)
    }
}

/// max over the box of |a·x + b|: at the centre c with half-widths h, |a·c + b| + Σ|a_j|·h_j.
fn row_peak(a: &[f64], b: f64, bounds: &[(f64, f64)]) -> f64 {
    let mut centre = b;
    let mut spread = 0.0;
    for (aj, (lo, hi)) in a.iter().zip(bounds) {
        centre += aj * 0.5 * (lo + hi);
        spread += aj.abs() * 0.5 * (hi - lo);
    }
    centre.abs() + spread
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn never_exceeds_range_on_the_target_set() {
        let bounds = [(-0.4, 0.4), (0.3, 0.7)];
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let mut e = Perturbation::zero(5, 2);
        let mut worst: f64 = 0.0;
        for _ in 0..200 {
            e.draw(&mut rng, 0.2, &bounds);
            assert!((e.peak_on(&bounds) - 0.2).abs() < 1e-12);
            // Check densely, corners included.
            for i in 0..=20 {
                for j in 0..=20 {
                    let x = [-0.4 + 0.04 * i as f64, 0.3 + 0.02 * j as f64];
                    let mut q = [0.0; 5];
                    e.apply(&x, &mut q);
                    for qi in q {
                        assert!(qi.abs() <= 0.2 + 1e-12);
                        worst = worst.max(qi.abs());
                    }
                }
            }
        }
        // The bound is reached, not merely respected: the range R is really explored.
        assert!(worst > 0.2 - 1e-9);
    }

    #[test]
    fn height_bound_on_unit_interval() {
        let bounds = [(-1.0, 1.0)];
        let mut e = Perturbation::zero(2, 1);
        e.draw(&mut ChaCha8Rng::seed_from_u64(5), 0.5, &bounds);
        for i in 0..2 {
            let peak = (e.a[i] + e.b[i]).abs().max((-e.a[i] + e.b[i]).abs());
            assert!((peak - 0.5).abs() < 1e-12);
        }
    }
}
