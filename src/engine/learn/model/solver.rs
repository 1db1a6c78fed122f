//! Learning from one epoch's weighted samples: reduce the weighted command error (eq. 14)
//!   E_w^Q(M) = Σ_v Σ_t w_t^v · ‖M·Φ(x_t^v) − q_t^v‖².
//!
//! Both solvers work from the same sufficient statistics, accumulated sample by sample:
//!   G = Σ w·Φ·Φᵀ (p × p), C = Σ w·Φ·qᵀ (p × m), W = Σ w,
//! so that ∇E_w^Q = 2·(M·G − Cᵀ).

use std::collections::HashMap;

use crate::engine::lanes::lane_sums::LaneSums;
use crate::engine::learn::model::conditioning::InputScaling;
use crate::engine::learn::model::features::PolynomialFeatures;
use crate::engine::learn::model::inverse::InverseModel;
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};
use wide::f64x4;

/// How M is updated once per epoch.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SolverKind {
    /// One step of gradient descent (the paper's III-A): M ← M − η·(M·G − Cᵀ)/S, with S chosen
    /// by [`GradientScale`].
    Gradient,
    /// The exact minimiser of the epoch's weighted error, with a small ridge term that pulls
    /// towards the current M: (M·G − Cᵀ) + λ·(M − M_old) = 0, solved by Cholesky. The ridge
    /// keeps directions the epoch's samples do not constrain (early on, the higher-order terms)
    /// where they were instead of letting them jump.
    LeastSquares,
}

impl SolverKind {
    /// The solver's name as configs write it: "gradient" or "least-squares".
    pub fn name(self) -> &'static str {
        match self {
            SolverKind::Gradient => "gradient",
            SolverKind::LeastSquares => "least-squares",
        }
    }
}

/// What the gradient step is divided by. The paper (III-A): "adapted by gradient descent in the
/// weighted command error as defined in (14). We use a learning rate of 0.2", with (14) a plain
/// sum over the epoch's samples; the scale of that sum is left open.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GradientScale {
    /// S = Σw, the sum of the epoch's weights: the step is that of the weighted mean error, the
    /// same for any overall scale of the weights (the efficiency weights are not normalised), so
    /// noise that inflates every weight leaves the step unchanged. The default: noise-free
    /// learning bootstraps faster than under `Samples`, whose step shrinks with the small early
    /// weights (see `babble figure conventions`).
    #[default]
    WeightSum,
    /// S = N, the number of the epoch's samples (home and zero-weight samples included): one
    /// batch step on the mean of (14) over D. Larger weights make larger steps, so the step
    /// grows as the weights do (during expansion, and under effector noise).
    Samples,
}

impl GradientScale {
    /// The scale's name as configs write it: "weight_sum" or "samples".
    pub fn name(self) -> &'static str {
        match self {
            GradientScale::WeightSum => "weight_sum",
            GradientScale::Samples => "samples",
        }
    }
}

/// Ridge λ of the least-squares solver, relative to the mean diagonal of G.
pub const RIDGE_RELATIVE: f64 = 1e-3;

/// The gradient solver's step: η and what the gradient is divided by.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GradientStep {
    pub learning_rate: f64,
    pub scale: GradientScale,
}

/// Weighted sufficient statistics of one epoch.
///
/// G is not accumulated entry by entry: G_ij = Σ w·Φ_i·Φ_j is the weighted moment Σ w·x^(e_i + e_j)
/// of the monomial whose exponents are the sum of terms i and j, so accumulating the C(n + 2P, 2P)
/// moments of degree ≤ 2P (28 for n = 2, P = 3, instead of 55 distinct entries) gives all of G.
/// Φ(x) itself is the first p of those monomials, because both are in graded order.
#[derive(Clone, Debug)]
pub struct WeightedStats {
    features: usize,
    joints: usize,
    /// For G_ij (row-major p × p), the index of its moment.
    gram_index: Vec<usize>,
    moments: Vec<f64>,
    /// Cᵀ, row-major m × p: Σ w·q_j·Φ_k.
    cross_t: Vec<f64>,
    weight_sum: f64,
    samples: usize,
    /// Per-lane sums and scratch of `accumulate`.
    lanes: LaneSums,
    /// The gradient step's scratch, kept so an epoch allocates nothing after the first.
    gram: DenseGram,
    gradient: Vec<f64>,
}

impl WeightedStats {
    pub fn new(features: &PolynomialFeatures, joints: usize) -> Self {
        let (n, p) = (features.inputs(), features.len());
        let moment_features = PolynomialFeatures::new(n, 2 * features.degree());
        let index: HashMap<Vec<u32>, usize> = (0..moment_features.len())
            .map(|k| (moment_features.exponents(k).to_vec(), k))
            .collect();
        let mut gram_index = Vec::with_capacity(p * p);
        for i in 0..p {
            for j in 0..p {
                let sum: Vec<u32> = features
                    .exponents(i)
                    .iter()
                    .zip(features.exponents(j))
                    .map(|(a, b)| a + b)
                    .collect();
                gram_index.push(index[&sum]);
            }
        }
        let moments = vec![0.0; moment_features.len()];
        Self {
            lanes: LaneSums::new(&moment_features, p, joints),
            features: p,
            joints,
            gram_index,
            moments,
            cross_t: vec![0.0; p * joints],
            weight_sum: 0.0,
            samples: 0,
            gram: DenseGram::default(),
            gradient: Vec::new(),
        }
    }

    pub fn clear(&mut self) {
        self.moments.fill(0.0);
        self.cross_t.fill(0.0);
        self.weight_sum = 0.0;
        self.samples = 0;
    }

    #[cfg(test)]
    pub fn weight_sum(&self) -> f64 {
        self.weight_sum
    }

    /// Samples added, zero-weight ones included.
    pub fn samples(&self) -> usize {
        self.samples
    }

    #[cfg(test)]
    /// Adds a batch of samples: rows of observed x (n each), rows of observed q (m each), and
    /// one weight per row. The monomials are evaluated already multiplied by the weight, so a
    /// zero-weight row adds exactly nothing.
    pub fn accumulate(&mut self, observed: &[f64], commands: &[f64], weights: &[f64]) {
        self.accumulate_conditioned(observed, commands, weights, None);
    }

    /// The same, with x conditioned by `scaling` first (as the model's features see it).
    pub fn accumulate_conditioned(
        &mut self,
        observed: &[f64],
        commands: &[f64],
        weights: &[f64],
        scaling: Option<&InputScaling>,
    ) {
        self.accumulate_blocks(weights.len(), |lanes| {
            lanes.add_rows(observed, commands, weights, scaling)
        });
    }

    /// Adds `samples` samples that `fill` hands to the lane sums, as rows or as blocks of four
    /// (padding lanes included in neither count nor sums: they carry weight 0).
    pub fn accumulate_blocks(&mut self, samples: usize, fill: impl FnOnce(&mut LaneSums)) {
        self.samples += samples;
        self.lanes.clear();
        fill(&mut self.lanes);
        self.lanes.finish();
        for (total, lanes) in self.moments.iter_mut().zip(&self.lanes.moments) {
            *total += lanes.reduce_add();
        }
        for (total, lanes) in self.cross_t.iter_mut().zip(self.lanes.cross()) {
            *total += lanes.reduce_add();
        }
        self.weight_sum = self.moments[0];
    }

    /// G\[i\]\[j\].
    #[inline]
    fn g(&self, i: usize, j: usize) -> f64 {
        self.moments[self.gram_index[i * self.features + j]]
    }

    /// C\[k\]\[j\] = Σ w·Φ_k·q_j.
    #[inline]
    fn c(&self, k: usize, j: usize) -> f64 {
        self.cross_t[j * self.features + k]
    }

    /// Applies the chosen update to `model`. Does nothing when every weight was zero.
    pub fn update(&mut self, model: &mut InverseModel, solver: SolverKind, gradient: GradientStep) {
        if self.weight_sum <= 0.0 {
            return;
        }
        match solver {
            SolverKind::Gradient => self.gradient_step(model, gradient),
            SolverKind::LeastSquares => self.least_squares(model),
        }
    }

    /// The factor the gradient (M·G − Cᵀ) is multiplied by: η / S.
    pub fn step_size(&self, gradient: GradientStep) -> f64 {
        let scale = match gradient.scale {
            GradientScale::WeightSum => self.weight_sum,
            GradientScale::Samples => self.samples as f64,
        };
        gradient.learning_rate / scale
    }

    /// One step of gradient descent on eq. (14): M ← M − s·(M·G − Cᵀ), with s = η / S, except
    /// where that would overshoot: s is at most the exact line-search step along the gradient,
    /// s* = ‖∇‖² / Σ_i ∇_i·G·∇_iᵀ, the step that minimises this epoch's weighted error in
    /// that direction. Beyond 2·s* a step increases the error it descends and the model
    /// diverges, which happens when a few samples far outside X* inflate G (large R, high P).
    /// Where η / S ≤ s*, as on the planar tasks, the step is the plain one.
    fn gradient_step(&mut self, model: &mut InverseModel, gradient: GradientStep) {
        let (p, m) = (self.features, self.joints);
        let (mut gram, mut grads) = (
            std::mem::take(&mut self.gram),
            std::mem::take(&mut self.gradient),
        );
        gram.fill(self);
        grads.resize(m * p, 0.0);
        let weights = model.weights_mut();
        for (i, (row, grad)) in weights
            .chunks_exact(p)
            .zip(grads.chunks_exact_mut(p))
            .enumerate()
        {
            // (M·G)_ij = Σ_k M_ik·G_kj for four j at once, each lane adding over k in order.
            let mg = gram.times(row);
            for (j, g) in grad.iter_mut().enumerate() {
                *g = mg[j] - self.c(j, i);
            }
        }
        let step = self
            .step_size(gradient)
            .min(self.line_search_along(&mut gram, &grads));
        for (w, g) in weights.iter_mut().zip(&grads) {
            *w -= step * g;
        }
        (self.gram, self.gradient) = (gram, grads);
    }

    #[cfg(test)]
    /// s* along the gradient `grads` (row-major m × p); infinite when the curvature is zero.
    pub fn line_search_step(&self, grads: &[f64]) -> f64 {
        let mut gram = DenseGram::default();
        gram.fill(self);
        self.line_search_along(&mut gram, grads)
    }

    fn line_search_along(&self, gram: &mut DenseGram, grads: &[f64]) -> f64 {
        let p = self.features;
        let (mut norm2, mut curvature) = (0.0, 0.0);
        for grad in grads.chunks_exact(p) {
            // (G·∇_i)_k = Σ_j G_kj·∇_ij, G symmetric: the same sums as row by row.
            let gg = gram.times(grad);
            for (gi, gg) in grad.iter().zip(gg) {
                norm2 += gi * gi;
                curvature += gi * gg;
            }
        }
        if curvature > 0.0 {
            norm2 / curvature
        } else {
            f64::INFINITY
        }
    }

    fn least_squares(&self, model: &mut InverseModel) {
        let (p, m) = (self.features, self.joints);
        let mut g = DMatrix::from_fn(p, p, |i, j| self.g(i, j));
        let lambda = RIDGE_RELATIVE * g.trace() / p as f64;
        for i in 0..p {
            g[(i, i)] += lambda;
        }
        let Some(cholesky) = g.cholesky() else {
            // Only possible with non-finite statistics; the caller's divergence check sees them.
            model.weights_mut().fill(f64::NAN);
            return;
        };
        let weights = model.weights_mut();
        for i in 0..m {
            let rhs = DVector::from_fn(p, |j, _| self.c(j, i) + lambda * weights[i * p + j]);
            let solution = cholesky.solve(&rhs);
            weights[i * p..(i + 1) * p].copy_from_slice(solution.as_slice());
        }
    }
}

/// G written out row by row from its moments, each row padded to whole groups of four columns
/// with zeros, so that a vector times G runs on four columns at a time.
#[derive(Clone, Debug, Default)]
struct DenseGram {
    /// Groups of four columns per row.
    column_groups: usize,
    rows: Vec<f64x4>,
    /// The last product [`DenseGram::times`] computed.
    product: Vec<f64x4>,
}

impl DenseGram {
    /// G of `stats`' moments.
    fn fill(&mut self, stats: &WeightedStats) {
        let p = stats.features;
        self.column_groups = p.div_ceil(4);
        self.rows.clear();
        self.rows.resize(p * self.column_groups, f64x4::ZERO);
        let moment_rows = stats.gram_index.chunks_exact(p);
        for (row, moments) in self
            .rows
            .chunks_exact_mut(self.column_groups)
            .zip(moment_rows)
        {
            let row: &mut [f64] = bytemuck::cast_slice_mut(row);
            for (g, &moment) in row.iter_mut().zip(moments) {
                *g = stats.moments[moment];
            }
        }
    }

    /// (v·G)_j = Σ_k v_k·G_kj for every column j (and zeros past the last), each sum from −0
    /// over k in order with every product rounded, as `(0..p).map(|k| v[k] * g(k, j)).sum()`
    /// adds it.
    fn times(&mut self, v: &[f64]) -> &[f64] {
        self.product.clear();
        self.product.resize(self.column_groups, f64x4::splat(-0.0));
        for (vk, row) in v.iter().zip(self.rows.chunks_exact(self.column_groups)) {
            let vk = f64x4::splat(*vk);
            for (o, g) in self.product.iter_mut().zip(row) {
                *o += vk * *g;
            }
        }
        bytemuck::cast_slice(&self.product)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::learn::model::features::PolynomialFeatures;

    const BY_WEIGHT_SUM: GradientStep = GradientStep {
        learning_rate: 0.2,
        scale: GradientScale::WeightSum,
    };

    /// Samples of an exactly linear map q = (1 + 2x, −x): least squares recovers it.
    fn linear_samples(stats: &mut WeightedStats) {
        let (mut x, mut q, mut w) = (vec![], vec![], vec![]);
        for k in 0..21 {
            let xk = -1.0 + 0.1 * k as f64;
            x.push(xk);
            q.extend([1.0 + 2.0 * xk, -xk]);
            w.push(0.5 + 0.02 * k as f64);
        }
        // Two batches add up like one.
        stats.accumulate(&x[..10], &q[..20], &w[..10]);
        stats.accumulate(&x[10..], &q[20..], &w[10..]);
    }

    #[test]
    fn least_squares_recovers_an_exact_map() {
        let mut stats = WeightedStats::new(&PolynomialFeatures::new(1, 1), 2);
        linear_samples(&mut stats);
        let mut model = InverseModel::at_home(PolynomialFeatures::new(1, 1), &[1.0, 0.0]);
        stats.update(&mut model, SolverKind::LeastSquares, BY_WEIGHT_SUM);
        let w = model.weights();
        for (got, want) in w.iter().zip([1.0, 2.0, 0.0, -1.0]) {
            assert!((got - want).abs() < 1e-2, "{w:?}");
        }
    }

    /// The weighted error of eq. (14) of `model` on one batch: Σ w·‖q − M·Φ(x)‖².
    fn weighted_error(model: &InverseModel, x: &[f64], q: &[f64], w: &[f64]) -> f64 {
        let m = model.joints();
        let mut phi = vec![0.0; model.features().len()];
        let mut g = vec![0.0; m];
        x.iter()
            .zip(q.chunks(m))
            .zip(w)
            .map(|((xk, qk), wk)| {
                model.eval(&[*xk], &mut phi, &mut g);
                wk * qk.iter().zip(&g).map(|(a, b)| (a - b).powi(2)).sum::<f64>()
            })
            .sum()
    }

    #[test]
    fn step_is_capped_where_the_plain_one_would_overshoot() {
        // Features up to x⁵ on x ∈ [−3, 3]: G/Σw has an eigenvalue in the thousands, so
        // η/Σw = 0.2/Σw is far past 2·s*, and the plain step would blow the error up.
        let (x, q, w): (Vec<f64>, Vec<f64>, Vec<f64>) = (0..31)
            .map(|k| {
                let x = -3.0 + 0.2 * k as f64;
                (x, x.sin(), 1.0)
            })
            .fold(
                (vec![], vec![], vec![]),
                |(mut a, mut b, mut c), (x, q, w)| {
                    a.push(x);
                    b.push(q);
                    c.push(w);
                    (a, b, c)
                },
            );
        let features = PolynomialFeatures::new(1, 5);
        let mut stats = WeightedStats::new(&features, 1);
        stats.accumulate(&x, &q, &w);
        let start = InverseModel::at_home(features, &[0.0]);
        let before = weighted_error(&start, &x, &q, &w);
        let mut capped = start.clone();
        stats.update(&mut capped, SolverKind::Gradient, BY_WEIGHT_SUM);
        assert!(
            weighted_error(&capped, &x, &q, &w) < before,
            "the capped step descends"
        );
        // The plain step, by hand: M − (η/Σw)·(M·G − Cᵀ), for comparison.
        let mut plain = start.clone();
        let step = stats.step_size(BY_WEIGHT_SUM);
        let p = stats.features;
        let grads: Vec<f64> = (0..p).map(|j| -stats.c(j, 0)).collect();
        assert!(
            step > 2.0 * stats.line_search_step(&grads),
            "the case needs the cap"
        );
        for (wgt, g) in plain.weights_mut().iter_mut().zip(&grads) {
            *wgt -= step * g;
        }
        assert!(
            weighted_error(&plain, &x, &q, &w) > before,
            "the plain step overshoots"
        );
    }

    #[test]
    fn step_is_plain_where_it_does_not_overshoot() {
        let mut stats = WeightedStats::new(&PolynomialFeatures::new(1, 1), 2);
        linear_samples(&mut stats);
        let model = InverseModel::at_home(PolynomialFeatures::new(1, 1), &[0.0, 0.0]);
        let mut stepped = model.clone();
        stats.update(&mut stepped, SolverKind::Gradient, BY_WEIGHT_SUM);
        let step = stats.step_size(BY_WEIGHT_SUM);
        for (i, w) in stepped.weights().iter().enumerate() {
            let (row, j) = (i / 2, i % 2);
            assert_eq!(*w, step * stats.c(j, row), "M = 0: M − s·(0·G − Cᵀ) = s·Cᵀ");
        }
    }

    #[test]
    fn gradient_steps_descend_to_the_same_map() {
        let mut stats = WeightedStats::new(&PolynomialFeatures::new(1, 1), 2);
        linear_samples(&mut stats);
        let mut model = InverseModel::at_home(PolynomialFeatures::new(1, 1), &[0.0, 0.0]);
        for _ in 0..500 {
            stats.update(&mut model, SolverKind::Gradient, BY_WEIGHT_SUM);
        }
        for (got, want) in model.weights().iter().zip([1.0, 2.0, 0.0, -1.0]) {
            assert!((got - want).abs() < 1e-6);
        }
    }

    #[test]
    fn the_written_out_gram_multiplies_as_the_scalar_sums_do_bit_for_bit() {
        // p = 10: two whole groups of four columns and a padded one.
        let f = PolynomialFeatures::new(2, 3);
        let mut stats = WeightedStats::new(&f, 2);
        let x = [0.3, -0.5, 0.9, 0.2, -0.1, 0.7, 0.45, -0.8];
        let q = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0];
        stats.accumulate(&x, &q, &[0.5, 1.5, 0.25, 0.75]);
        let p = f.len();
        let v: Vec<f64> = (0..p).map(|k| (k as f64 * 0.37).sin() * 1e3).collect();
        let mut gram = DenseGram::default();
        gram.fill(&stats);
        let product = gram.times(&v).to_vec();
        assert_eq!(product.len(), 12);
        for (j, got) in product[..p].iter().enumerate() {
            let want: f64 = (0..p).map(|k| v[k] * stats.g(k, j)).sum();
            assert_eq!(got.to_bits(), want.to_bits(), "column {j}");
        }
        assert!(product[p..].iter().all(|z| *z == 0.0));
    }

    #[test]
    fn moments_give_the_gram_matrix() {
        let f = PolynomialFeatures::new(2, 3);
        let mut stats = WeightedStats::new(&f, 2);
        let x = [0.3, -0.5, 0.9, 0.2, -0.1, 0.7];
        let q = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let w = [0.5, 1.5, 0.25];
        stats.accumulate(&x, &q, &w);
        let mut phi = vec![0.0; f.len()];
        let mut gram = vec![0.0; f.len() * f.len()];
        let mut cross = vec![0.0; f.len() * 2];
        for s in 0..3 {
            f.eval(&x[2 * s..2 * s + 2], &mut phi);
            for i in 0..f.len() {
                for j in 0..f.len() {
                    gram[i * f.len() + j] += w[s] * phi[i] * phi[j];
                }
                for j in 0..2 {
                    cross[i * 2 + j] += w[s] * phi[i] * q[2 * s + j];
                }
            }
        }
        for i in 0..f.len() {
            for j in 0..f.len() {
                assert!((stats.g(i, j) - gram[i * f.len() + j]).abs() < 1e-12);
            }
            for j in 0..2 {
                assert!((stats.c(i, j) - cross[i * 2 + j]).abs() < 1e-12);
            }
        }
        assert!((stats.weight_sum() - 2.25).abs() < 1e-12);
    }

    #[test]
    fn zero_weights_change_nothing() {
        let f = PolynomialFeatures::new(1, 2);
        let mut stats = WeightedStats::new(&f, 1);
        stats.accumulate(&[0.5], &[3.0], &[0.0]);
        let mut model = InverseModel::at_home(f, &[0.2]);
        let before = model.clone();
        stats.update(&mut model, SolverKind::Gradient, BY_WEIGHT_SUM);
        stats.update(&mut model, SolverKind::LeastSquares, BY_WEIGHT_SUM);
        assert_eq!(model, before);
        assert_eq!(stats.samples(), 1);
    }

    #[test]
    fn gradient_is_normalised_by_weight_sum() {
        // Scaling every weight by 10 must not change the step.
        let f = PolynomialFeatures::new(1, 1);
        let mut a = WeightedStats::new(&f, 1);
        let mut b = WeightedStats::new(&f, 1);
        let x: Vec<f64> = (0..5).map(|k| k as f64 * 0.2).collect();
        let q: Vec<f64> = (0..5).map(|k| k as f64).collect();
        a.accumulate(&x, &q, &[0.3; 5]);
        b.accumulate(&x, &q, &[3.0; 5]);
        let mut ma = InverseModel::at_home(f.clone(), &[0.0]);
        let mut mb = InverseModel::at_home(f, &[0.0]);
        a.update(&mut ma, SolverKind::Gradient, BY_WEIGHT_SUM);
        b.update(&mut mb, SolverKind::Gradient, BY_WEIGHT_SUM);
        for (x, y) in ma.weights().iter().zip(mb.weights()) {
            assert!((x - y).abs() < 1e-12);
        }
    }

    #[test]
    fn samples_scale_is_weight_sum_scale_times_mean_weight() {
        // Hand case: 4 samples with weights 0.5, 1.5, 0 and 2 (W = 4, N = 4), then one more
        // with weight 0 (W = 4, N = 5): the samples step is the Σw step times W / N.
        let f = PolynomialFeatures::new(1, 1);
        let mut stats = WeightedStats::new(&f, 1);
        stats.accumulate(&[0.1, 0.2, 0.3, 0.4], &[1.0; 4], &[0.5, 1.5, 0.0, 2.0]);
        let by_samples = GradientStep {
            learning_rate: 0.2,
            scale: GradientScale::Samples,
        };
        assert!((stats.step_size(BY_WEIGHT_SUM) - 0.2 / 4.0).abs() < 1e-15);
        assert!((stats.step_size(by_samples) - 0.2 / 4.0).abs() < 1e-15);
        stats.accumulate(&[0.5], &[1.0], &[0.0]);
        assert!((stats.step_size(BY_WEIGHT_SUM) - 0.2 / 4.0).abs() < 1e-15);
        assert!((stats.step_size(by_samples) - 0.2 / 5.0).abs() < 1e-15);
        // Scaling every weight by 10 leaves the Σw step's update unchanged but makes the
        // samples step's update 10 times larger (the gradient scales with the weights).
        let x = [0.0, 0.5, 1.0];
        let q = [1.0, 2.0, 3.0];
        let update = |w: f64, gradient: GradientStep| {
            let mut s = WeightedStats::new(&f, 1);
            s.accumulate(&x, &q, &[w; 3]);
            let mut model = InverseModel::at_home(f.clone(), &[0.0]);
            s.update(&mut model, SolverKind::Gradient, gradient);
            model.weights()[0]
        };
        assert!((update(0.3, BY_WEIGHT_SUM) - update(3.0, BY_WEIGHT_SUM)).abs() < 1e-12);
        let (small, large) = (update(0.3, by_samples), update(3.0, by_samples));
        assert!((large - 10.0 * small).abs() < 1e-12, "{small} {large}");
        // With weights 0.3 the samples step is 0.3 times the Σw step.
        assert!((small - 0.3 * update(0.3, BY_WEIGHT_SUM)).abs() < 1e-12);
    }
}
