//! The inverse estimate g(x) = M·Φ(x) (eq. 15) and its initialisation (III-A).

use rand::{Rng, RngExt};
use wide::f64x4;

use crate::engine::learn::model::conditioning::InputScaling;
use crate::engine::learn::model::features::PolynomialFeatures;

/// Polynomial inverse model. `weights` is M, row-major m × p: row i maps Φ(x) to q_i, or
/// Φ(x̃) when the inputs are conditioned (x̃ = (x − c)/h, see `conditioning`).
#[derive(Clone, Debug, PartialEq)]
pub struct InverseModel {
    features: PolynomialFeatures,
    joints: usize,
    weights: Vec<f64>,
    scaling: Option<InputScaling>,
}

/// Scratch of [`InverseModel::eval_rows`].
#[derive(Clone, Debug, Default)]
pub struct RowScratch {
    scaled: Vec<f64>,
    phi: Vec<f64x4>,
}

/// Largest initial deviation from the home posture on the target set (III-A).
pub const INITIAL_SPREAD_RAD: f64 = 0.1;

impl InverseModel {
    /// M = 0 except for the constant term, which is the home posture: g(x) = q_home.
    pub fn at_home(features: PolynomialFeatures, home_rad: &[f64]) -> Self {
        let p = features.len();
        let joints = home_rad.len();
        let mut weights = vec![0.0; joints * p];
        for (i, h) in home_rad.iter().enumerate() {
            weights[i * p] = *h;
        }
        Self {
            features,
            joints,
            weights,
            scaling: None,
        }
    }

    /// The same model computing its features on conditioned inputs.
    pub fn with_scaling(mut self, scaling: Option<InputScaling>) -> Self {
        self.scaling = scaling;
        self
    }

    /// The map applied to x before the features, if any.
    pub fn scaling(&self) -> Option<&InputScaling> {
        self.scaling.as_ref()
    }

    /// III-A: start at the home posture, then add random terms of every non-constant feature,
    /// scaled per joint so that g stays within `INITIAL_SPREAD_RAD` of the home posture on
    /// `points` (the target set, flattened).
    pub fn initialise(
        features: PolynomialFeatures,
        scaling: Option<InputScaling>,
        home_rad: &[f64],
        points: &[f64],
        rng: &mut impl Rng,
    ) -> Self {
        let mut model = Self::at_home(features, home_rad).with_scaling(scaling);
        let (p, n) = (model.features.len(), model.features.inputs());
        let mut phi = vec![0.0; p];
        let mut scaled = [0.0; 3];
        for i in 0..model.joints {
            let row = &mut model.weights[i * p..(i + 1) * p];
            for w in row.iter_mut().skip(1) {
                *w = rng.random_range(-1.0..=1.0);
            }
            let mut peak: f64 = 0.0;
            for x in points.chunks_exact(n) {
                match &model.scaling {
                    Some(s) => {
                        s.apply(x, &mut scaled);
                        model.features.eval(&scaled[..n], &mut phi)
                    }
                    None => model.features.eval(x, &mut phi),
                }
                let deviation: f64 = row.iter().zip(&phi).skip(1).map(|(w, f)| w * f).sum();
                peak = peak.max(deviation.abs());
            }
            let scale = if peak > 0.0 {
                INITIAL_SPREAD_RAD / peak
            } else {
                0.0
            };
            for w in row.iter_mut().skip(1) {
                *w *= scale;
            }
        }
        model
    }

    /// Φ^P, the feature map the model is linear in.
    pub fn features(&self) -> &PolynomialFeatures {
        &self.features
    }

    /// m, the number of joint values g returns.
    pub fn joints(&self) -> usize {
        self.joints
    }

    /// M, row-major m × p.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// M, row-major m × p, to write.
    pub fn weights_mut(&mut self) -> &mut [f64] {
        &mut self.weights
    }

    /// q = M·phi for precomputed features.
    #[inline]
    pub fn eval_features(&self, phi: &[f64], q: &mut [f64]) {
        let p = phi.len();
        for (qi, row) in q.iter_mut().zip(self.weights.chunks_exact(p)) {
            *qi = row.iter().zip(phi).map(|(w, f)| w * f).sum();
        }
    }

    /// q = g(x); `phi` is scratch space of length p.
    pub fn eval(&self, x: &[f64], phi: &mut [f64], q: &mut [f64]) {
        match &self.scaling {
            Some(s) => {
                let mut scaled = [0.0; 3];
                let n = s.inputs();
                s.apply(x, &mut scaled);
                self.features.eval(&scaled[..n], phi);
            }
            None => self.features.eval(x, phi),
        }
        self.eval_features(phi, q);
    }

    /// g at every row of `x` (n values each) into `q` (m each): the same sums as
    /// [`InverseModel::eval`] in the same order, for four rows at a time as SIMD lanes.
    pub fn eval_rows(&self, x: &[f64], q: &mut [f64], scratch: &mut RowScratch) {
        let (n, m, p) = (self.features.inputs(), self.joints, self.features.len());
        let x = match &self.scaling {
            Some(s) => {
                s.apply_rows(x, &mut scratch.scaled);
                &scratch.scaled[..]
            }
            None => x,
        };
        let rows = x.len() / n;
        scratch.phi.resize(p, f64x4::ZERO);
        let phi = &mut scratch.phi;
        let recipe = self.features.recipe();
        for r in (0..rows).step_by(4) {
            // Past the last row, lanes repeat it.
            let row = |k: usize| (r + k).min(rows - 1);
            phi[0] = f64x4::ONE;
            for (k, &(parent, var)) in recipe.iter().enumerate().skip(1) {
                phi[k] = phi[parent] * f64x4::new(std::array::from_fn(|l| x[row(l) * n + var]));
            }
            for (i, weights) in self.weights.chunks_exact(p).enumerate() {
                // `Iterator::sum` of f64 starts from −0.0.
                let mut sum = f64x4::splat(-0.0);
                for (w, f) in weights.iter().zip(phi.iter()) {
                    sum += f64x4::splat(*w) * *f;
                }
                for (l, value) in sum.to_array().into_iter().enumerate().take(rows - r) {
                    q[(r + l) * m + i] = value;
                }
            }
        }
    }

    /// Whether every entry of M is finite.
    pub fn is_finite(&self) -> bool {
        self.weights.iter().all(|w| w.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn rows_in_lanes_equal_one_at_a_time_bit_for_bit() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let box3 = [(0.2, 0.6), (-0.7, -0.3), (0.1, 0.5)];
        for (n, degree, scaling) in [
            (1, 3, None),
            (2, 3, None),
            (3, 3, Some(&box3[..])),
            (3, 1, None),
        ] {
            let points: Vec<f64> = (0..5 * n).map(|_| rng.random_range(-1.0..1.0)).collect();
            let model = InverseModel::initialise(
                PolynomialFeatures::new(n, degree),
                scaling.map(|b| InputScaling::from_bounds(&b[..n])),
                &[0.3, -0.1, 0.8, 0.0],
                &points,
                &mut rng,
            );
            let mut scratch = RowScratch::default();
            for rows in [1, 4, 9] {
                let x: Vec<f64> = (0..rows * n).map(|_| rng.random_range(-1.0..1.0)).collect();
                let mut q = vec![f64::NAN; rows * 4];
                model.eval_rows(&x, &mut q, &mut scratch);
                let mut phi = vec![0.0; model.features().len()];
                for (row, q) in x.chunks_exact(n).zip(q.chunks_exact(4)) {
                    let mut one = [0.0; 4];
                    model.eval(row, &mut phi, &mut one);
                    assert_eq!(
                        q.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                        one.map(f64::to_bits).to_vec(),
                        "n={n} P={degree} rows={rows}"
                    );
                }
            }
        }
    }

    #[test]
    fn initial_estimate_stays_near_home() {
        let home = [0.4, -0.2, 0.9];
        let points: Vec<f64> = (0..9).flat_map(|i| [-0.4 + 0.1 * i as f64, 0.5]).collect();
        let model = InverseModel::initialise(
            PolynomialFeatures::new(2, 3),
            None,
            &home,
            &points,
            &mut ChaCha8Rng::seed_from_u64(1),
        );
        let mut phi = vec![0.0; 10];
        let mut q = [0.0; 3];
        let mut largest: f64 = 0.0;
        for x in points.chunks(2) {
            model.eval(x, &mut phi, &mut q);
            for (qi, hi) in q.iter().zip(&home) {
                largest = largest.max((qi - hi).abs());
            }
        }
        assert!(largest <= INITIAL_SPREAD_RAD + 1e-12);
        assert!(
            largest > 0.5 * INITIAL_SPREAD_RAD,
            "the initial terms are random, not zero"
        );
    }

    #[test]
    fn conditioned_model_computes_its_features_on_the_scaled_input() {
        use crate::engine::learn::model::conditioning::InputScaling;
        let scaling = InputScaling::from_bounds(&[(0.35, 0.55), (-0.4, -0.2)]);
        let features = PolynomialFeatures::new(2, 2);
        let mut model =
            InverseModel::at_home(features.clone(), &[0.0]).with_scaling(Some(scaling.clone()));
        model
            .weights_mut()
            .copy_from_slice(&[0.5, 1.0, -2.0, 0.25, 3.0, -1.0]);
        let (x, mut scaled) = ([0.5, -0.25], [0.0; 2]);
        scaling.apply(&x, &mut scaled);
        let (mut phi, mut q) = (vec![0.0; 6], [0.0]);
        model.eval(&x, &mut phi, &mut q);
        let mut expected_phi = vec![0.0; 6];
        features.eval(&scaled, &mut expected_phi);
        assert_eq!(phi, expected_phi);
        let raw = InverseModel {
            scaling: None,
            ..model.clone()
        };
        let mut q_raw = [0.0];
        raw.eval(&x, &mut phi, &mut q_raw);
        assert_ne!(q, q_raw, "the scaling is applied");
    }

    #[test]
    fn at_home_is_constant() {
        let model = InverseModel::at_home(PolynomialFeatures::new(1, 3), &[0.3, -0.1]);
        let mut phi = vec![0.0; 4];
        let mut q = [0.0; 2];
        model.eval(&[0.8], &mut phi, &mut q);
        assert_eq!(q, [0.3, -0.1]);
    }
}
