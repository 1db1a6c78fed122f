//! The fast sine and cosine of [`super::sin_cos_x4`] on eight lanes at once, for CPUs with
//! AVX-512: two four-lane vectors of angles go through one 512-bit evaluation. Every lane
//! goes through the same operations in the same order as on four lanes (the same fused
//! multiply-adds, the same rounding, the same bit logic), so the results are the same bits;
//! only the instructions are twice as wide. Callers hold an [`Avx512`] proof, or run the
//! four-lane path.

#[cfg(target_arch = "x86_64")]
use std::arch::x86_64::*;

use wide::f64x4;

#[cfg(target_arch = "x86_64")]
use super::sin_cos_x4::{CONSTANTS, Constants};
#[cfg(target_arch = "x86_64")]
use crate::engine::avx512::Avx512;

#[cfg(target_arch = "x86_64")]
pub(crate) use x86::{Guarded8, halves, join};

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::*;

    /// Sines and cosines of pairs of four-lane vectors for a loop that checks the range once,
    /// at its end, as [`super::super::sin_cos_x4::GuardedSinCos`] does.
    pub(crate) struct Guarded8 {
        k: Constants<__m512d>,
        in_range: __mmask8,
    }

    #[inline(always)]
    fn to_m256d(v: f64x4) -> __m256d {
        // Both are four f64 lanes in the same order.
        bytemuck::cast(v)
    }

    #[inline(always)]
    fn from_m256d(v: __m256d) -> f64x4 {
        bytemuck::cast(v)
    }

    /// `a` in lanes 0–3 and `b` in lanes 4–7 of one register.
    ///
    /// # Safety
    /// Only where the CPU runs AVX-512F: callers hold an [`Avx512`] proof.
    #[target_feature(enable = "avx512f")]
    #[inline]
    pub(crate) fn join(a: f64x4, b: f64x4) -> __m512d {
        _mm512_insertf64x4::<1>(_mm512_castpd256_pd512(to_m256d(a)), to_m256d(b))
    }

    /// [`join`] undone: (lanes 0–3, lanes 4–7).
    ///
    /// # Safety
    /// As for [`join`].
    #[target_feature(enable = "avx512f")]
    #[inline]
    pub(crate) fn halves(v: __m512d) -> (f64x4, f64x4) {
        (
            from_m256d(_mm512_castpd512_pd256(v)),
            from_m256d(_mm512_extractf64x4_pd::<1>(v)),
        )
    }

    impl Guarded8 {
        /// # Safety
        /// Only where the CPU runs AVX-512F, as `_proof` shows; a caller compiled with it
        /// enabled inlines the whole evaluation.
        #[target_feature(enable = "avx512f")]
        pub(crate) fn new(_proof: Avx512) -> Self {
            Self {
                // Each four-lane constant in both halves.
                k: CONSTANTS.map(|v| _mm512_broadcast_f64x4(to_m256d(v))),
                in_range: 0xff,
            }
        }

        /// ((sin a, cos a), (sin b, cos b)).
        ///
        /// # Safety
        /// Only where the CPU runs AVX-512F, which `self`'s existence shows (see `new`).
        #[target_feature(enable = "avx512f")]
        #[inline]
        pub(crate) fn eval_pair(&mut self, a: f64x4, b: f64x4) -> ((f64x4, f64x4), (f64x4, f64x4)) {
            let (sin, cos) = self.eval(join(a, b));
            let ((sin_a, sin_b), (cos_a, cos_b)) = (halves(sin), halves(cos));
            ((sin_a, cos_a), (sin_b, cos_b))
        }

        /// (sin v, cos v) of eight lanes already in one register.
        ///
        /// # Safety
        /// As for `eval_pair`.
        #[target_feature(enable = "avx512f")]
        #[inline]
        pub(crate) fn eval(&mut self, v: __m512d) -> (__m512d, __m512d) {
            let (sin, cos, in_range) = sin_cos_unguarded(v, &self.k);
            self.in_range &= in_range;
            (sin, cos)
        }

        /// Whether every lane of every pair so far was in the fast path's range.
        #[inline(always)]
        pub(crate) fn all_in_range(&self) -> bool {
            self.in_range == 0xff
        }

        /// Whether every lane of every evaluation since the last call (or since `new`) was in
        /// the fast path's range; the count starts again.
        #[inline(always)]
        pub(crate) fn take_all_in_range(&mut self) -> bool {
            std::mem::replace(&mut self.in_range, 0xff) == 0xff
        }
    }

    /// [`super::super::sin_cos_x4`]'s fast path, operation for operation, on eight lanes.
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn sin_cos_unguarded(v: __m512d, k: &Constants<__m512d>) -> (__m512d, __m512d, __mmask8) {
        let xa = _mm512_abs_pd(v);
        let y = _mm512_roundscale_pd::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(
            _mm512_mul_pd(xa, k.two_over_pi),
        );
        // NaN and infinity fail the comparison too.
        let in_range = _mm512_cmp_pd_mask::<_CMP_LT_OQ>(y, k.quadrant_limit);
        let q = _mm512_castpd_si512(_mm512_add_pd(y, k.integer_magic));

        let [dp1, dp2, dp3] = k.half_pi;
        let x = _mm512_fnmadd_pd(
            y,
            dp3,
            _mm512_fnmadd_pd(y, dp2, _mm512_fnmadd_pd(y, dp1, xa)),
        );
        let x2 = _mm512_mul_pd(x, x);
        let s = polynomial_5(x2, &k.sin);
        let c = polynomial_5(x2, &k.cos);
        let s = _mm512_fmadd_pd(_mm512_mul_pd(x, x2), s, x);
        let c = _mm512_fmadd_pd(
            _mm512_mul_pd(x2, x2),
            c,
            _mm512_fnmadd_pd(x2, k.half, k.one),
        );

        let one = _mm512_set1_epi64(1);
        let swap = _mm512_test_epi64_mask(q, one);
        let sign_bit = _mm512_set1_epi64(i64::MIN);
        let sign_sin = _mm512_and_si512(
            _mm512_xor_si512(_mm512_slli_epi64::<62>(q), _mm512_castpd_si512(v)),
            sign_bit,
        );
        let sin = _mm512_xor_si512(
            _mm512_castpd_si512(_mm512_mask_blend_pd(swap, s, c)),
            sign_sin,
        );
        let sign_cos = _mm512_slli_epi64::<62>(_mm512_and_si512(
            _mm512_add_epi64(q, one),
            _mm512_set1_epi64(2),
        ));
        let cos = _mm512_xor_si512(
            _mm512_castpd_si512(_mm512_mask_blend_pd(swap, c, s)),
            sign_cos,
        );
        (_mm512_castsi512_pd(sin), _mm512_castsi512_pd(cos), in_range)
    }

    /// `wide`'s `polynomial_5!` in its order of operations, as in `sin_cos_x4`.
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn polynomial_5(x: __m512d, c: &[__m512d; 6]) -> __m512d {
        let x2 = _mm512_mul_pd(x, x);
        let x4 = _mm512_mul_pd(x2, x2);
        _mm512_fmadd_pd(
            _mm512_fmadd_pd(c[3], x, c[2]),
            x2,
            _mm512_fmadd_pd(
                _mm512_fmadd_pd(c[5], x, c[4]),
                x4,
                _mm512_fmadd_pd(c[1], x, c[0]),
            ),
        )
    }
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;
    use crate::engine::robot::lanes::sin_cos_x4::GuardedSinCos;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn bits(v: f64x4) -> [u64; 4] {
        v.to_array().map(f64::to_bits)
    }

    #[test]
    fn pairs_are_the_four_lane_bits() {
        let Some(proof) = Avx512::detect() else {
            eprintln!("this CPU has no AVX-512: the eight-lane sine is not exercised");
            return;
        };
        let pi = std::f64::consts::PI;
        let special = [
            0.0,
            -0.0,
            5e-324,
            pi / 4.0,
            pi / 2.0,
            -pi,
            1.5 * pi,
            1e14,
            -3e15,
        ];
        let mut rng = ChaCha8Rng::seed_from_u64(21);
        let mut cases: Vec<[f64; 4]> = special.iter().map(|&a| [a, -a, 0.3, a * 0.5]).collect();
        for scale in [1e-8, 0.5, 3.0, 20.0, 1e6] {
            cases.extend(
                (0..5_000).map(|_| std::array::from_fn(|_| rng.random_range(-scale..scale))),
            );
        }
        for pair in cases.chunks_exact(2) {
            let (a, b) = (f64x4::new(pair[0]), f64x4::new(pair[1]));
            // SAFETY: `proof` exists only where the CPU runs AVX-512F.
            let (eight, in_range) = unsafe {
                let mut guarded = Guarded8::new(proof);
                let eight = guarded.eval_pair(a, b);
                (eight, guarded.all_in_range())
            };
            let mut four = GuardedSinCos::default();
            let (fa, fb) = (four.eval(a), four.eval(b));
            assert_eq!(in_range, four.all_in_range(), "range of {pair:?}");
            if in_range {
                for (got, want) in [(eight.0, fa), (eight.1, fb)] {
                    assert_eq!(bits(got.0), bits(want.0), "sin of {pair:?}");
                    assert_eq!(bits(got.1), bits(want.1), "cos of {pair:?}");
                }
            }
        }
    }
}
