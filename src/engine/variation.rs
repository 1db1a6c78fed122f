//! Structured variation (eqs. 7 and 16): a linear disturbance E^v(x) = A·x + b added to the
//! inverse estimate, drawn anew for every variation v and bounded by the exploration range R.

use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};
use wide::f64x4;

use super::kinematics::ClampLimits;

/// How large a drawn disturbance is within the bound R. The paper (III-A): A and b "are chosen
/// randomly, such that the disturbance of any joint-angle never exceeds a range R within the
/// bounded set of target positions X*"; it does not say how the draws are spread below R.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VariationAmplitude {
    /// A random direction for each joint's row, scaled so that its peak |e_i| on X* is exactly
    /// R: every variation explores as far as the paper allows.
    Peak,
    /// Each joint's row drawn uniformly from all rows that respect |e_i| ≤ R on X*, the
    /// distribution of drawing A and b from a box and rejecting those over the bound, sampled
    /// directly (no loop). The peaks spread below R: their mean is R·d/(d + 1) with d = n + 1
    /// coefficients a row (2R/3 for n = 1, 3R/4 for n = 2). The default: it keeps the paper's
    /// accuracy at R = 1.0 (Figs. 7a, 8a; see `babble figure conventions`).
    #[default]
    Bounded,
}

impl VariationAmplitude {
    pub fn name(self) -> &'static str {
        match self {
            VariationAmplitude::Peak => "peak",
            VariationAmplitude::Bounded => "bounded",
        }
    }
}

/// E(x) = A·x + b with A ∈ R^{m×n} (row-major) and b ∈ R^m.
#[derive(Clone, Debug, PartialEq)]
pub struct Perturbation {
    a: Vec<f64>,
    b: Vec<f64>,
    /// A again, column-major (n × m).
    columns: Vec<f64>,
    inputs: usize,
}

impl Perturbation {
    pub fn zero(joints: usize, inputs: usize) -> Self {
        Self {
            a: vec![0.0; joints * inputs],
            columns: vec![0.0; joints * inputs],
            b: vec![0.0; joints],
            inputs,
        }
    }

    /// Draws A and b so that |e_i(x)| ≤ `range_rad` for every joint i over the box `bounds`
    /// (which contains X*). A linear function takes its extremes at the box's corners, so the
    /// bound holds everywhere on X*.
    pub fn draw(
        &mut self,
        rng: &mut impl Rng,
        range_rad: f64,
        bounds: &[(f64, f64)],
        amplitude: VariationAmplitude,
    ) {
        match amplitude {
            VariationAmplitude::Peak => self.draw_peak(rng, range_rad, bounds),
            VariationAmplitude::Bounded => self.draw_bounded(rng, range_rad, bounds),
        }
        self.refresh_columns();
    }

    /// A and b uniform in [−1, 1], each joint's row scaled so its peak on the box is `range_rad`.
    fn draw_peak(&mut self, rng: &mut impl Rng, range_rad: f64, bounds: &[(f64, f64)]) {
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

    /// Each joint's row uniform in { (a, b) : peak on the box ≤ `range_rad` }. On the box's
    /// centred, half-width-scaled coordinates u ∈ [−1, 1]ⁿ the row is e = β + Σ α_j·u_j with peak
    /// |β| + Σ|α_j|, so that set is the cross-polytope (L1 ball) of radius R in the d = n + 1
    /// coefficients. A uniform point of it: radius R·U^(1/d) (volume grows as r^d), a direction
    /// uniform on the simplex (normalised exponential draws) with random signs. The map back to
    /// (a, b) is linear, so uniform stays uniform. An axis of zero width gets a_j = 0.
    fn draw_bounded(&mut self, rng: &mut impl Rng, range_rad: f64, bounds: &[(f64, f64)]) {
        let n = self.inputs;
        let is_wide = |(lo, hi): &(f64, f64)| hi > lo;
        let d = 1 + bounds.iter().filter(|b| is_wide(b)).count();
        for i in 0..self.b.len() {
            let radius = range_rad * rng.random::<f64>().powf(1.0 / d as f64);
            // 1 − U lies in (0, 1], so the logarithm is finite.
            let mut exp = || -(1.0 - rng.random::<f64>()).ln();
            let beta = exp();
            let mut total = beta;
            let row = &mut self.a[i * n..(i + 1) * n];
            for (a, bound) in row.iter_mut().zip(bounds) {
                *a = if is_wide(bound) { exp() } else { 0.0 };
                total += *a;
            }
            let scale = if total > 0.0 { radius / total } else { 0.0 };
            let mut sign = || if rng.random::<bool>() { 1.0 } else { -1.0 };
            let mut b = sign() * beta * scale;
            for (a, (lo, hi)) in row.iter_mut().zip(bounds) {
                if hi > lo {
                    let (centre, half) = (0.5 * (lo + hi), 0.5 * (hi - lo));
                    *a = sign() * *a * scale / half;
                    b -= *a * centre;
                }
            }
            self.b[i] = b;
        }
    }

    /// Writes base + E(x), clamped to `limits` if given, for every row of a path: the
    /// commands of perturbed samples from the estimate's rows. Rows of m estimates in `base`,
    /// of n targets in `targets`, of m commands out in `commands`. One call per path keeps the
    /// dispatch on n and the column slicing out of the per-sample loop.
    pub fn perturb_path(
        &self,
        base: &[f64],
        targets: &[f64],
        limits: Option<&ClampLimits>,
        commands: &mut [f64],
    ) {
        // A fixed n lets the compiler run the joints as vectors: this runs for every explored
        // sample. Each joint still adds b + a_1·x_1 + … + a_n·x_n in that order.
        match self.inputs {
            1 => self.perturb_fixed::<1>(base, targets, limits, commands),
            2 => self.perturb_fixed::<2>(base, targets, limits, commands),
            3 => self.perturb_fixed::<3>(base, targets, limits, commands),
            n => {
                let m = self.b.len();
                let rows = base.chunks_exact(m).zip(targets.chunks_exact(n));
                for (q, (base, x)) in commands.chunks_exact_mut(m).zip(rows) {
                    let joints = self.a.chunks_exact(n).zip(&self.b);
                    for ((qi, base), (row, b)) in q.iter_mut().zip(base).zip(joints) {
                        let mut e = *b;
                        for (a, xj) in row.iter().zip(x) {
                            e += a * xj;
                        }
                        *qi = base + e;
                    }
                    if let Some(limits) = limits {
                        limits.clamp(q);
                    }
                }
            }
        }
    }

    #[inline]
    fn perturb_fixed<const N: usize>(
        &self,
        base: &[f64],
        targets: &[f64],
        limits: Option<&ClampLimits>,
        commands: &mut [f64],
    ) {
        let m = self.b.len();
        let columns: [&[f64]; N] = std::array::from_fn(|j| &self.columns[j * m..(j + 1) * m]);
        // Four joints per vector (m is often below the 16 a compiler's own vector loop wants);
        // below four joints, one by one. Clamping before the store saves reading q back.
        let (b4, _) = self.b.as_chunks::<4>();
        let columns4: [&[[f64; 4]]; N] = std::array::from_fn(|j| columns[j].as_chunks::<4>().0);
        let rows = base.chunks_exact(m).zip(targets.chunks_exact(N));
        for (q, (base, x)) in commands.chunks_exact_mut(m).zip(rows) {
            let x: [f64; N] = std::array::from_fn(|j| x[j]);
            let (q4, _) = q.as_chunks_mut::<4>();
            let (base4, _) = base.as_chunks::<4>();
            for (c, ((q, b), base)) in q4.iter_mut().zip(b4).zip(base4).enumerate() {
                let mut e = f64x4::new(*b);
                for j in 0..N {
                    e += f64x4::new(columns4[j][c]) * f64x4::splat(x[j]);
                }
                let v = f64x4::new(*base) + e;
                *q = limits.map_or(v, |l| l.clamp4(c, v)).to_array();
            }
            if m >= 4 && !m.is_multiple_of(4) {
                // The last four joints as one vector, overlapping the last whole group: its
                // joints are computed again the same way, to the same bits.
                let first = m - 4;
                let four = |v: &[f64]| f64x4::new(std::array::from_fn(|k| v[first + k]));
                let mut e = four(&self.b);
                for j in 0..N {
                    e += four(columns[j]) * f64x4::splat(x[j]);
                }
                let v = four(base) + e;
                let v = limits.map_or(v, |l| l.clamp_last4(v)).to_array();
                q[first..].copy_from_slice(&v);
            } else if m < 4 {
                for i in 0..m {
                    let mut e = self.b[i];
                    for j in 0..N {
                        e += columns[j][i] * x[j];
                    }
                    let v = base[i] + e;
                    q[i] = limits.map_or(v, |l| l.clamp_one(i, v));
                }
            }
        }
    }

    /// A in column-major order, for `perturb_path`.
    fn refresh_columns(&mut self) {
        let (n, m) = (self.inputs, self.b.len());
        for i in 0..m {
            for j in 0..n {
                self.columns[j * m + i] = self.a[i * n + j];
            }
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
    fn perturb_adds_each_row_in_order_for_any_size() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for (m, n) in [(1, 1), (2, 2), (4, 3), (7, 3), (15, 3), (17, 2), (5, 4)] {
            let bounds: Vec<(f64, f64)> = (0..n).map(|j| (-0.3 - j as f64, 0.6)).collect();
            let mut e = Perturbation::zero(m, n);
            e.draw(&mut rng, 0.4, &bounds, VariationAmplitude::Bounded);
            // A path of several rows: every row is its own target and estimate.
            let steps = 5;
            let x: Vec<f64> = (0..steps * n).map(|j| 0.1 * j as f64 - 0.05).collect();
            let base: Vec<f64> = (0..steps * m).map(|i| 0.3 * i as f64 - 1.0).collect();
            let mut q = vec![0.0; steps * m];
            e.perturb_path(&base, &x, None, &mut q);
            for t in 0..steps {
                for i in 0..m {
                    let mut row = e.b[i];
                    for (a, xj) in e.a[i * n..(i + 1) * n].iter().zip(&x[t * n..]) {
                        row += a * xj;
                    }
                    assert_eq!(
                        q[t * m + i].to_bits(),
                        (base[t * m + i] + row).to_bits(),
                        "m={m} n={n} t={t} i={i}"
                    );
                }
            }
        }
    }

    #[test]
    fn never_exceeds_range_on_the_target_set() {
        let bounds = [(-0.4, 0.4), (0.3, 0.7)];
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let mut e = Perturbation::zero(5, 2);
        let mut worst: f64 = 0.0;
        for _ in 0..200 {
            e.draw(&mut rng, 0.2, &bounds, VariationAmplitude::Peak);
            assert!((e.peak_on(&bounds) - 0.2).abs() < 1e-12);
            // Check densely, corners included.
            for i in 0..=20 {
                for j in 0..=20 {
                    let x = [-0.4 + 0.04 * i as f64, 0.3 + 0.02 * j as f64];
                    let mut q = [0.0; 5];
                    e.perturb_path(&[0.0; 5], &x, None, &mut q);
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
        e.draw(
            &mut ChaCha8Rng::seed_from_u64(5),
            0.5,
            &bounds,
            VariationAmplitude::Peak,
        );
        for i in 0..2 {
            let peak = (e.a[i] + e.b[i]).abs().max((-e.a[i] + e.b[i]).abs());
            assert!((peak - 0.5).abs() < 1e-12);
        }
    }

    /// The bounded draw never exceeds R on X*, and its peaks spread below R with the mean of a
    /// uniform point in a d-dimensional cross-polytope: R·d/(d + 1).
    fn bounded_peaks(bounds: &[(f64, f64)], seed: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut e = Perturbation::zero(3, bounds.len());
        let mut peaks = Vec::new();
        for _ in 0..4000 {
            e.draw(&mut rng, 0.2, bounds, VariationAmplitude::Bounded);
            for i in 0..3 {
                let n = bounds.len();
                peaks.push(row_peak(&e.a[i * n..(i + 1) * n], e.b[i], bounds));
            }
        }
        peaks
    }

    #[test]
    fn bounded_never_exceeds_range_and_spreads_below_it() {
        for (bounds, d) in [
            (vec![(-1.0, 1.0)], 2.0),
            (vec![(-0.4, 0.4), (0.3, 0.7)], 3.0),
        ] {
            let peaks = bounded_peaks(&bounds, 3);
            let worst = peaks.iter().copied().fold(0.0, f64::max);
            let mean = peaks.iter().sum::<f64>() / peaks.len() as f64;
            let below_half = peaks.iter().filter(|p| **p < 0.1).count() as f64;
            assert!(worst <= 0.2 + 1e-12, "peak {worst} over R");
            assert!(worst > 0.199, "the bound is approached: {worst}");
            let want = 0.2 * d / (d + 1.0);
            assert!((mean - want).abs() < 0.004, "mean peak {mean}, want {want}");
            // P(peak < R/2) = 2^-d.
            let share = below_half / peaks.len() as f64;
            assert!(
                (share - 0.5f64.powf(d)).abs() < 0.02,
                "share below R/2: {share}"
            );
        }
    }

    #[test]
    fn bounded_checked_densely_on_the_grid() {
        let bounds = [(-0.4, 0.4), (0.3, 0.7)];
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let mut e = Perturbation::zero(4, 2);
        for _ in 0..200 {
            e.draw(&mut rng, 0.3, &bounds, VariationAmplitude::Bounded);
            for i in 0..=8 {
                for j in 0..=4 {
                    let x = [-0.4 + 0.1 * i as f64, 0.3 + 0.1 * j as f64];
                    let mut q = [0.0; 4];
                    e.perturb_path(&[0.0; 4], &x, None, &mut q);
                    assert!(q.iter().all(|qi| qi.abs() <= 0.3 + 1e-12), "{q:?}");
                }
            }
        }
    }

    #[test]
    fn bounded_and_peak_differ() {
        let bounds = [(-1.0, 1.0)];
        let peaks = bounded_peaks(&bounds, 9);
        // Under `peak` every row's peak is R; under `bounded` almost none is.
        let at_r = peaks.iter().filter(|p| (**p - 0.2).abs() < 1e-9).count();
        assert!(at_r < peaks.len() / 100);
    }
}
