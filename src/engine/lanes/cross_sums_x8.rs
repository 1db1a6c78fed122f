//! The statistics' cross terms Σ w·q_j·Φ_k of [`crate::engine::lanes::lane_sums`] eight lanes at a
//! time, for CPUs with AVX-512: joints 2i and 2i + 1 share one 512-bit accumulator per feature, the
//! feature's four lanes in both halves. Each half does the four-lane path's fused multiply-add,
//! block after block in the same order, so every sum is the same bits; one instruction does two
//! joints' work.

#[cfg(target_arch = "x86_64")]
pub(super) use x86::sum_cross_by_pairs;

#[cfg(target_arch = "x86_64")]
mod x86 {
    use std::arch::x86_64::*;

    use wide::f64x4;

    use crate::engine::avx512::Avx512;
    use crate::engine::lanes::chunk::{CHUNK_BLOCKS, Chunk, PairChunk};

    /// Joint pairs per tile, the widest first, each tile with up to four features (eight for
    /// a lone pair): per block it broadcasts each feature's value once and loads each pair
    /// once, for P·F independent multiply-adds. Eight pairs by one feature, each pair read as
    /// the multiply-add's memory operand, takes fewer instructions but loads more per
    /// multiply-add, and measured slower (docs/speed.md).
    const TILE_PAIRS: [usize; 3] = [4, 2, 1];

    /// Adds the chunk's cross terms into `cross` (entry i·p + k: joints 2i and 2i + 1's sums
    /// for feature k, p = `phi.len()`), from the joints' values in pairs (`q[i]` holds joints
    /// 2i and 2i + 1).
    ///
    /// # Safety
    /// Only where the CPU runs AVX-512F, as `_proof` shows.
    #[target_feature(enable = "avx512f")]
    pub fn sum_cross_by_pairs(
        _proof: Avx512,
        q: &[PairChunk],
        phi: &[Chunk],
        cross: &mut [[f64x4; 2]],
    ) {
        let p = phi.len();
        let mut first = 0;
        for pairs in TILE_PAIRS {
            while q.len() - first >= pairs {
                let mut k = 0;
                let mut features = if pairs == 1 { 8 } else { 4 };
                while k < p {
                    while p - k < features {
                        features /= 2;
                    }
                    let (q, phi, sums) = (&q[first..], &phi[k..], &mut cross[first * p + k..]);
                    match (pairs, features) {
                        (4, 4) => cross_tile::<4, 4>(q, phi, p, sums),
                        (4, 2) => cross_tile::<4, 2>(q, phi, p, sums),
                        (4, _) => cross_tile::<4, 1>(q, phi, p, sums),
                        (2, 4) => cross_tile::<2, 4>(q, phi, p, sums),
                        (2, 2) => cross_tile::<2, 2>(q, phi, p, sums),
                        (2, _) => cross_tile::<2, 1>(q, phi, p, sums),
                        (_, 8) => cross_tile::<1, 8>(q, phi, p, sums),
                        (_, 4) => cross_tile::<1, 4>(q, phi, p, sums),
                        (_, 2) => cross_tile::<1, 2>(q, phi, p, sums),
                        _ => cross_tile::<1, 1>(q, phi, p, sums),
                    }
                    k += features;
                }
                first += pairs;
            }
        }
    }

    /// The sums of the first P joint pairs of `q` with the first F features of `phi`, over
    /// the chunk; pair t's sum for feature f is `sums[t·p + f]`.
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn cross_tile<const P: usize, const F: usize>(
        q: &[PairChunk],
        phi: &[Chunk],
        p: usize,
        sums: &mut [[f64x4; 2]],
    ) {
        let q: &[PairChunk; P] = q.first_chunk().expect("P pairs");
        let phi: &[Chunk; F] = phi.first_chunk().expect("F features");
        assert!((P - 1) * p + F <= sums.len(), "the tile's sums");
        let sum = |t: usize, f: usize| sums[t * p + f].as_ptr().cast::<f64>();
        // SAFETY: a pair of f64x4 is eight f64 in a row; these loads need no alignment.
        let mut acc: [[__m512d; F]; P] =
            std::array::from_fn(|t| std::array::from_fn(|f| unsafe { _mm512_loadu_pd(sum(t, f)) }));
        for b in 0..CHUNK_BLOCKS {
            let phi: [__m512d; F] =
                std::array::from_fn(|f| _mm512_broadcast_f64x4(bytemuck::cast(phi[f][b])));
            for t in 0..P {
                // SAFETY: as above.
                let q = unsafe { _mm512_loadu_pd(q[t][b].as_ptr().cast()) };
                for f in 0..F {
                    acc[t][f] = _mm512_fmadd_pd(q, phi[f], acc[t][f]);
                }
            }
        }
        for (t, acc) in acc.iter().enumerate() {
            for (f, acc) in acc.iter().enumerate() {
                // SAFETY: as above, into the sums this tile owns.
                unsafe { _mm512_storeu_pd(sums[t * p + f].as_mut_ptr().cast(), *acc) };
            }
        }
    }
}
