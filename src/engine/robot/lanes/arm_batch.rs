//! A planar arm observing many samples at once, rows or lanes: the entry points of the batched
//! forward kinematics, which take the eight-lane chain ([`super::arm_x8`]) where the CPU has
//! AVX-512 and the four-lane one ([`super::arm_x4`]) elsewhere, the same bits either way.

use wide::f64x4;

use crate::engine::avx512::Avx512;
use crate::engine::robot::arm::Arm;
use crate::engine::robot::task::Observation;

impl Arm {
    /// Observes many commands at once: `commands` holds rows of m angles, `out` receives rows
    /// of n observed values. Four rows go through the chain together so that the sines and
    /// cosines, where a learner would otherwise spend most of its time, run as SIMD lanes.
    /// (Eight rows at a time, two vectors sharing each loaded constant, measured slower.)
    pub(crate) fn observe_batch(
        &self,
        observation: Observation,
        commands: &[f64],
        out: &mut [f64],
    ) {
        let (m, n) = (self.joints(), observation.dims());
        let rows = out.len() / n;
        let x8 = Avx512::detect();
        let mut r = 0;
        while r + 4 <= rows {
            let lanes = self.chain_lanes(x8, &commands[r * m..(r + 4) * m]);
            write_lanes(observation, lanes, &mut out[r * n..(r + 4) * n]);
            r += 4;
        }
        for r in r..rows {
            self.observe(
                observation,
                &commands[r * m..(r + 1) * m],
                &mut out[r * n..(r + 1) * n],
            );
        }
    }

    /// The effector (x, y) of four rows of m angles, one row per lane: the sums of the same
    /// terms in the same order as [`Arm::effector`]'s, each product added unrounded (a fused
    /// multiply-add).
    #[inline(always)]
    fn chain_lanes(&self, x8: Option<Avx512>, commands: &[f64]) -> (f64x4, f64x4) {
        let m = self.joints();
        let rows: [&[f64]; 4] = std::array::from_fn(|k| &commands[k * m..(k + 1) * m]);
        self.chain(x8, |i| f64x4::new(rows.map(|row| row[i])))
    }

    /// Observes groups of four samples held in lanes: `q` holds m vectors per group (joint
    /// i's four angles), `out` receives n vectors per group. With AVX-512 the groups go two at
    /// a time (`observe_lanes_x8`); the bits are the four-lane chain's.
    pub(crate) fn observe_lanes(&self, observation: Observation, q: &[f64x4], out: &mut [f64x4]) {
        #[cfg(target_arch = "x86_64")]
        if let Some(proof) = Avx512::detect() {
            // SAFETY: `proof` exists only where the CPU runs AVX-512F.
            unsafe { self.observe_lanes_x8(proof, observation, q, out) };
            return;
        }
        self.observe_lanes_x4(observation, q, out);
    }

    /// The effector (x, y) of four samples, joint i's angles given by `angles(i)`, with
    /// eight-lane sines where `x8` is given and four-lane ones otherwise: the same bits either
    /// way. Callers ask the CPU once, before their loop over the groups.
    #[inline(always)]
    fn chain(&self, x8: Option<Avx512>, angles: impl Fn(usize) -> f64x4) -> (f64x4, f64x4) {
        #[cfg(target_arch = "x86_64")]
        if let Some(proof) = x8 {
            // SAFETY: `proof` exists only where the CPU runs AVX-512F.
            return unsafe { self.chain_by_pairs(proof, &angles) }
                .unwrap_or_else(|| self.chain_exact(&angles));
        }
        #[cfg(not(target_arch = "x86_64"))]
        let _ = x8;
        self.chain_x4(angles)
    }
}

/// Four rows' effector points (x, y lanes) written as rows of the observed coordinates. The two
/// planar tasks are written directly: this runs for every sample a learner observes.
#[inline(always)]
fn write_lanes(observation: Observation, (x, y): (f64x4, f64x4), out: &mut [f64]) {
    let (x, y) = (x.to_array(), y.to_array());
    match observation {
        Observation::PLANAR_HEIGHT => out[..4].copy_from_slice(&y),
        Observation::PLANAR_POSITION => {
            for (point, (x, y)) in out.chunks_exact_mut(2).zip(x.into_iter().zip(y)) {
                point.copy_from_slice(&[x, y]);
            }
        }
        _ => {
            for (k, point) in out.chunks_exact_mut(observation.dims()).enumerate() {
                observation.pick([x[k], y[k], 0.0], point);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batch_matches_one_at_a_time() {
        let arm = Arm::uniform(3, 1.0);
        let commands: Vec<f64> = (0..7 * 3).map(|k| (k as f64 * 0.37).sin() * 3.0).collect();
        for observation in [
            Observation::PLANAR_HEIGHT,
            Observation::PLANAR_POSITION,
            Observation::SPATIAL,
        ] {
            let n = observation.dims();
            let mut out = vec![0.0; 7 * n];
            arm.observe_batch(observation, &commands, &mut out);
            for (q, x) in commands.chunks(3).zip(out.chunks(n)) {
                let mut expected = [0.0; 3];
                arm.observe(observation, q, &mut expected[..n]);
                for (a, b) in x.iter().zip(&expected) {
                    assert!((a - b).abs() < 1e-14, "{a} vs {b}");
                }
            }
        }
    }

    #[test]
    fn lanes_past_the_fast_sines_range_are_wides_bit_for_bit() {
        let arm = Arm::with_segments(vec![0.5, 0.3, 0.2]);
        // Lane 1's angle passes 2⁵¹·π/2 at the second joint and lane 2's is not a number; the
        // other two are ordinary and are recomputed with them.
        let q = [
            f64x4::new([0.3, 1.0, 0.2, -0.4]),
            f64x4::new([0.5, 4e15, f64::NAN, 0.1]),
            f64x4::new([-0.2, 0.7, 0.3, 2.0]),
        ];
        let (x, y) = arm.chain_exact(&|i| q[i]);
        // As the CPU runs it (eight lanes where it has AVX-512), and on four lanes.
        let (mut here, mut four) = ([f64x4::ZERO; 2], [f64x4::ZERO; 2]);
        arm.observe_lanes(Observation::PLANAR_POSITION, &q, &mut here);
        arm.observe_lanes_x4(Observation::PLANAR_POSITION, &q, &mut four);
        for out in [here, four] {
            for (got, want) in [(out[0], x), (out[1], y)] {
                for (k, (got, want)) in got.to_array().into_iter().zip(want.to_array()).enumerate()
                {
                    let same = got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan());
                    assert!(same, "lane {k}: {got} vs {want}");
                }
            }
        }
    }
}
