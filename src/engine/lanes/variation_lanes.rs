//! The disturbances of four variations side by side, one per SIMD lane (eqs. 7 and 16): at a
//! path's step every variation perturbs the same estimate g(x*_t) at the same target, each
//! with its own A and b.

use std::ops::Mul;

use wide::f64x4;

use crate::engine::learn::variation::Perturbation;
use crate::engine::robot::clamp_limits::ClampLimits;

/// b and A of `groups` groups of four variations, lane k of group g holding variation 4g + k.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VariationLanes {
    inputs: usize,
    joints: usize,
    /// Per group: b (m vectors), then A row by row (m × n vectors).
    coefficients: Vec<f64x4>,
}

impl VariationLanes {
    /// Room for `variations` variations; lanes past the last hold the zero disturbance.
    pub fn reset(&mut self, joints: usize, inputs: usize, variations: usize) {
        self.inputs = inputs;
        self.joints = joints;
        self.coefficients.clear();
        self.coefficients
            .resize(variations.div_ceil(4) * self.per_group(), f64x4::ZERO);
    }

    fn per_group(&self) -> usize {
        self.joints * (self.inputs + 1)
    }

    /// Variation v's disturbance, into its lane.
    pub fn set(&mut self, v: usize, perturbation: &Perturbation) {
        let (m, n, lane) = (self.joints, self.inputs, v % 4);
        let per_group = self.per_group();
        let group: &mut [f64] =
            bytemuck::cast_slice_mut(&mut self.coefficients[v / 4 * per_group..][..per_group]);
        // Lane `lane` of vector c is value 4c + lane.
        for i in 0..m {
            let (b, a) = perturbation.row(i);
            group[4 * i + lane] = b;
            for (j, &a) in a.iter().enumerate() {
                group[4 * (m + i * n + j) + lane] = a;
            }
        }
    }

    /// Group g's commands at one step: g(x*_t) + E^v(x*_t) per lane, clamped to `limits`.
    /// Each lane adds b_i + a_i1·x*_1 + … + a_in·x*_n and then the estimate, as
    /// [`Perturbation::disturbance`] does for one variation. A constant N (the inputs, n = N)
    /// unrolls the sum and a constant M (the joints) the loop over them; 0 takes either from
    /// the lanes.
    #[inline(always)]
    pub fn commands<const N: usize, const M: usize>(
        &self,
        g: usize,
        estimate: &[f64],
        target: &[f64],
        limits: Option<&ClampLimits>,
        out: &mut [f64x4],
    ) {
        let m = if M > 0 { M } else { self.joints };
        let n = self.inputs;
        let group = &self.coefficients[g * self.per_group()..][..self.per_group()];
        let (b, a) = group.split_at(m);
        let (out, estimate) = (&mut out[..m], &estimate[..m]);
        if N > 0 {
            let target: &[f64; N] = target.first_chunk().expect("n targets");
            // Splat once for all m joints, where each joint would load it again.
            let target = target.map(f64x4::splat);
            let rows = a.as_chunks::<N>().0.iter().map(|row| row.as_slice());
            perturb(out, b, estimate, rows, &target, limits);
        } else {
            perturb(out, b, estimate, a.chunks_exact(n), target, limits);
        }
    }
}

/// q_i = estimate_i + b_i + Σ_j a_ij·x*_j per lane for every joint i (A's rows from `rows`),
/// clamped to `limits`; x*_j as a value or already in every lane (the same product).
#[inline(always)]
fn perturb<'a, X: Copy>(
    out: &mut [f64x4],
    b: &[f64x4],
    estimate: &[f64],
    rows: impl Iterator<Item = &'a [f64x4]>,
    target: &[X],
    limits: Option<&ClampLimits>,
) where
    f64x4: Mul<X, Output = f64x4>,
{
    let joints = out.iter_mut().zip(b).zip(estimate).zip(rows);
    let perturbed = |b: f64x4, a: &[f64x4], estimate: f64| {
        let mut e = b;
        for (a, &x) in a.iter().zip(target) {
            e += *a * x;
        }
        f64x4::splat(estimate) + e
    };
    match limits {
        Some(limits) => {
            for ((((q, b), &estimate), a), bounds) in joints.zip(limits.bounds()) {
                *q = ClampLimits::clamp_to_lanes(perturbed(*b, a, estimate), bounds);
            }
        }
        None => {
            for (((q, b), &estimate), a) in joints {
                *q = perturbed(*b, a, estimate);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::learn::variation::VariationAmplitude;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn every_lane_is_its_variation_on_its_own_bit_for_bit() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for (m, n, variations) in [(1, 1, 1), (2, 2, 4), (7, 3, 6), (15, 3, 25), (5, 4, 9)] {
            let bounds: Vec<(f64, f64)> = (0..n).map(|j| (-0.3 - j as f64, 0.6)).collect();
            let mut lanes = VariationLanes::default();
            lanes.reset(m, n, variations);
            let drawn: Vec<Perturbation> = (0..variations)
                .map(|v| {
                    let mut e = Perturbation::zero(m, n);
                    e.draw(
                        &mut rng,
                        &vec![0.4; m],
                        &bounds,
                        VariationAmplitude::Bounded,
                    );
                    lanes.set(v, &e);
                    e
                })
                .collect();
            let x: Vec<f64> = (0..n).map(|j| 0.1 * j as f64 - 0.05).collect();
            let estimate: Vec<f64> = (0..m).map(|i| 0.3 * i as f64 - 1.0).collect();
            let mut q = vec![f64x4::ZERO; m];
            for g in 0..variations.div_ceil(4) {
                lanes.commands::<0, 0>(g, &estimate, &x, None, &mut q);
                for (k, i) in (0..4).flat_map(|k| (0..m).map(move |i| (k, i))) {
                    let lane = q[i].to_array()[k];
                    let want = match drawn.get(4 * g + k) {
                        Some(e) => estimate[i] + e.disturbance(i, &x),
                        None => estimate[i],
                    };
                    assert_eq!(
                        lane.to_bits(),
                        want.to_bits(),
                        "m={m} n={n} v={} i={i}",
                        4 * g + k
                    );
                }
            }
        }
    }
}
