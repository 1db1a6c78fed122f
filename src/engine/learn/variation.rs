//! Structured variation (eqs. 7 and 16): a linear disturbance E^v(x) = A·x + b added to the
//! inverse estimate, drawn anew for every variation v and bounded by the exploration range R.

use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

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
    /// The amplitude's name as configs write it: "peak" or "bounded".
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

    /// Draws A and b so that |e_i(x)| ≤ `ranges[i]` for every joint i over the box `bounds`
    /// (which contains X*). A linear function takes its extremes at the box's corners, so the
    /// bound holds everywhere on X*.
    pub fn draw(
        &mut self,
        rng: &mut impl Rng,
        ranges: &[f64],
        bounds: &[(f64, f64)],
        amplitude: VariationAmplitude,
    ) {
        debug_assert_eq!(ranges.len(), self.b.len(), "one range per joint");
        match amplitude {
            VariationAmplitude::Peak => self.draw_peak(rng, ranges, bounds),
            VariationAmplitude::Bounded => self.draw_bounded(rng, ranges, bounds),
        }
    }

    /// The stream's 32-bit words one [`Perturbation::draw`] reads over `bounds`: per joint,
    /// `Peak` a 64-bit word for each of the n + 1 coefficients; `Bounded` one for the radius
    /// and one for each of the d exponential draws (d = 1 + the axes of nonzero width), and a
    /// 32-bit word for each of the d signs.
    pub fn words_per_draw(&self, bounds: &[(f64, f64)], amplitude: VariationAmplitude) -> usize {
        let joints = self.b.len();
        match amplitude {
            VariationAmplitude::Peak => joints * 2 * (self.inputs + 1),
            VariationAmplitude::Bounded => joints * (2 + 3 * bounded_coefficients(bounds)),
        }
    }

    /// A and b uniform in [−1, 1], each joint's row scaled so its peak on the box is its range.
    fn draw_peak(&mut self, rng: &mut impl Rng, ranges: &[f64], bounds: &[(f64, f64)]) {
        let n = self.inputs;
        for (i, &range) in ranges.iter().enumerate().take(self.b.len()) {
            let row = &mut self.a[i * n..(i + 1) * n];
            for a in row.iter_mut() {
                *a = rng.random_range(-1.0..=1.0);
            }
            self.b[i] = rng.random_range(-1.0..=1.0);
            let peak = row_peak(row, self.b[i], bounds);
            let scale = if peak > 0.0 { range / peak } else { 0.0 };
            for a in row.iter_mut() {
                *a *= scale;
            }
            self.b[i] *= scale;
        }
    }

    /// Each joint's row uniform in { (a, b) : peak on the box ≤ its range R }. On the box's
    /// centred, half-width-scaled coordinates u ∈ [−1, 1]ⁿ the row is e = β + Σ α_j·u_j with peak
    /// |β| + Σ|α_j|, so that set is the cross-polytope (L1 ball) of radius R in the d = n + 1
    /// coefficients. A uniform point of it: radius R·U^(1/d) (volume grows as r^d), a direction
    /// uniform on the simplex (normalised exponential draws) with random signs. The map back to
    /// (a, b) is linear, so uniform stays uniform. An axis of zero width gets a_j = 0.
    fn draw_bounded(&mut self, rng: &mut impl Rng, ranges: &[f64], bounds: &[(f64, f64)]) {
        let n = self.inputs;
        let d = bounded_coefficients(bounds);
        for (i, &range) in ranges.iter().enumerate().take(self.b.len()) {
            let radius = range * rng.random::<f64>().powf(1.0 / d as f64);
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
            for (a, bound @ (lo, hi)) in row.iter_mut().zip(bounds) {
                if is_wide(bound) {
                    let (centre, half) = (0.5 * (lo + hi), 0.5 * (hi - lo));
                    *a = sign() * *a * scale / half;
                    b -= *a * centre;
                }
            }
            self.b[i] = b;
        }
    }

    /// Joint i's row of the disturbance: b_i and a_i1..a_in.
    pub fn row(&self, i: usize) -> (f64, &[f64]) {
        let n = self.inputs;
        (self.b[i], &self.a[i * n..(i + 1) * n])
    }

    /// e_i(x) = b_i + a_i1·x_1 + … + a_in·x_n, added in that order.
    pub fn disturbance(&self, i: usize, x: &[f64]) -> f64 {
        let (b, a) = self.row(i);
        let mut e = b;
        for (a, xj) in a.iter().zip(x) {
            e += a * xj;
        }
        e
    }

    #[cfg(test)]
    /// max over the box of max_i |e_i(x)|.
    pub fn peak_on(&self, bounds: &[(f64, f64)]) -> f64 {
        let n = self.inputs;
        (0..self.b.len())
            .map(|i| row_peak(&self.a[i * n..(i + 1) * n], self.b[i], bounds))
            .fold(0.0, f64::max)
    }
}

/// Whether an axis of the target box has nonzero width: only those get a drawn a_j.
fn is_wide((lo, hi): &(f64, f64)) -> bool {
    hi > lo
}

/// d, a bounded row's coefficients drawn: b and one a_j for each axis of nonzero width.
fn bounded_coefficients(bounds: &[(f64, f64)]) -> usize {
    1 + bounds.iter().filter(|b| is_wide(b)).count()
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
            e.draw(&mut rng, &[0.2; 5], &bounds, VariationAmplitude::Peak);
            assert!((e.peak_on(&bounds) - 0.2).abs() < 1e-12);
            // Check densely, corners included.
            for i in 0..=20 {
                for j in 0..=20 {
                    let x = [-0.4 + 0.04 * i as f64, 0.3 + 0.02 * j as f64];
                    for qi in (0..5).map(|i| e.disturbance(i, &x)) {
                        assert!(qi.abs() <= 0.2 + 1e-12);
                        worst = worst.max(qi.abs());
                    }
                }
            }
        }
        // The bound is reached, not merely respected: the range R is really explored.
        assert!(worst > 0.2 - 1e-9);
    }

    /// A draw reads exactly the words `words_per_draw` counts, for both amplitudes, with an
    /// axis of zero width and without: the epoch reads that many ahead.
    #[test]
    fn a_draw_reads_the_words_counted() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        for bounds in [
            vec![(-1.0, 1.0)],
            vec![(-0.4, 0.4), (0.3, 0.7)],
            vec![(-0.4, 0.4), (0.5, 0.5), (0.0, 1.0)],
        ] {
            for amplitude in [VariationAmplitude::Peak, VariationAmplitude::Bounded] {
                let mut e = Perturbation::zero(5, bounds.len());
                for _ in 0..3 {
                    let start = rng.get_word_pos();
                    e.draw(&mut rng, &[0.3; 5], &bounds, amplitude);
                    let read = (rng.get_word_pos() - start) as usize;
                    assert_eq!(
                        read,
                        e.words_per_draw(&bounds, amplitude),
                        "{bounds:?} {amplitude:?}"
                    );
                }
            }
        }
    }

    /// Each joint's row peaks at its own range, under both amplitudes.
    #[test]
    fn each_joint_keeps_to_its_own_range() {
        let bounds = [(-1.0, 1.0)];
        let ranges = [0.5, 0.05];
        for amplitude in [VariationAmplitude::Peak, VariationAmplitude::Bounded] {
            let mut e = Perturbation::zero(2, 1);
            let mut rng = ChaCha8Rng::seed_from_u64(9);
            let mut largest = [0.0f64; 2];
            for _ in 0..200 {
                e.draw(&mut rng, &ranges, &bounds, amplitude);
                for (i, top) in largest.iter_mut().enumerate() {
                    let peak = (e.a[i] + e.b[i]).abs().max((-e.a[i] + e.b[i]).abs());
                    assert!(peak <= ranges[i] * (1.0 + 1e-12), "{amplitude:?} joint {i}");
                    *top = top.max(peak);
                }
            }
            for (top, range) in largest.iter().zip(ranges) {
                assert!(*top > 0.8 * range, "{amplitude:?}: {top} of {range}");
            }
        }
    }

    #[test]
    fn height_bound_on_unit_interval() {
        let bounds = [(-1.0, 1.0)];
        let mut e = Perturbation::zero(2, 1);
        e.draw(
            &mut ChaCha8Rng::seed_from_u64(5),
            &[0.5; 2],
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
            e.draw(&mut rng, &[0.2; 3], bounds, VariationAmplitude::Bounded);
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
            e.draw(&mut rng, &[0.3; 4], &bounds, VariationAmplitude::Bounded);
            for i in 0..=8 {
                for j in 0..=4 {
                    let x = [-0.4 + 0.1 * i as f64, 0.3 + 0.1 * j as f64];
                    let q: Vec<f64> = (0..4).map(|i| e.disturbance(i, &x)).collect();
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
