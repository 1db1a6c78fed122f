//! Many words of the engine's ChaCha8 stream at a time. An epoch's perturbations and sensory
//! noise read hundreds to thousands of words; rand_chacha makes them four blocks per AVX2
//! pass. Where the CPU has AVX-512 this makes them sixteen blocks per pass, one block per
//! 32-bit lane, with the rotations as single instructions. ChaCha's words depend only on the
//! key, the stream, and the block's counter, so they are the same bits `ChaCha8Rng::fill_bytes`
//! gives; the generator is then moved past them.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

#[cfg(target_arch = "x86_64")]
use crate::engine::avx512::Avx512;

/// Fills `words` with the stream's next 32-bit words and moves `rng` past them. Cast to 64-bit
/// words they are those `next_u64` gives (the first of each two the low half).
pub fn fill_words(rng: &mut ChaCha8Rng, words: &mut [u32]) {
    #[cfg(target_arch = "x86_64")]
    if let Some(proof) = Avx512::detect() {
        return fill_words_with(Some(proof), rng, words);
    }
    fill_words_with(None, rng, words)
}

/// `fill_words`, sixteen blocks at a time if `proof` is given and the words fill at least a
/// pass (fewer are not worth moving the generator for).
#[cfg(target_arch = "x86_64")]
fn fill_words_with(proof: Option<Avx512>, rng: &mut ChaCha8Rng, words: &mut [u32]) {
    match proof {
        Some(proof) if words.len() >= x86::PASS_WORDS => x86::fill(proof, rng, words),
        _ => rng.fill_bytes(bytemuck::cast_slice_mut(words)),
    }
}

#[cfg(not(target_arch = "x86_64"))]
fn fill_words_with(_proof: Option<()>, rng: &mut ChaCha8Rng, words: &mut [u32]) {
    rng.fill_bytes(bytemuck::cast_slice_mut(words));
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use std::arch::x86_64::*;

    use rand_chacha::ChaCha8Rng;

    use crate::engine::avx512::Avx512;

    /// 32-bit words per block.
    const BLOCK_WORDS: usize = 16;
    /// Blocks per pass: one per lane of a 512-bit register of 32-bit words.
    const PASS_BLOCKS: usize = 16;
    /// 32-bit words per pass.
    pub(super) const PASS_WORDS: usize = BLOCK_WORDS * PASS_BLOCKS;
    /// ChaCha8: eight rounds, four double rounds.
    const DOUBLE_ROUNDS: usize = 4;
    /// "expand 32-byte k", ChaCha's first four words.
    const SIGMA: [u32; 4] = [0x6170_7865, 0x3320_646e, 0x7962_2d32, 0x6b20_6574];

    /// `super::fill_words`, a pass at a time.
    pub(super) fn fill(proof: Avx512, rng: &mut ChaCha8Rng, out: &mut [u32]) {
        let start = rng.get_word_pos();
        let key = bytemuck::cast::<[u8; 32], [u32; 8]>(rng.get_seed()).map(u32::from_le);
        let stream = rng.get_stream();
        // The counter is 64 bits, as rand_chacha's, which drops a position's higher bits.
        let mut block = (start / BLOCK_WORDS as u128) as u64;
        let mut skip = (start % BLOCK_WORDS as u128) as usize;
        let mut pass = [0u32; PASS_WORDS];
        let mut written = 0;
        while written < out.len() {
            // SAFETY: `proof` exists only where the CPU runs AVX-512F.
            unsafe { sixteen_blocks(proof, &key, stream, block, &mut pass) };
            let made = &pass[skip..];
            let count = made.len().min(out.len() - written);
            out[written..written + count].copy_from_slice(&made[..count]);
            written += count;
            skip = 0;
            block = block.wrapping_add(PASS_BLOCKS as u64);
        }
        rng.set_word_pos(start + out.len() as u128);
    }

    /// Blocks `block` to `block + 15` of the stream into `out`, one after another.
    #[target_feature(enable = "avx512f")]
    fn sixteen_blocks(
        _proof: Avx512,
        key: &[u32; 8],
        stream: u64,
        block: u64,
        out: &mut [u32; PASS_WORDS],
    ) {
        let counters: [u64; PASS_BLOCKS] = std::array::from_fn(|j| block.wrapping_add(j as u64));
        let low = counters.map(|c| c as u32);
        let high = counters.map(|c| (c >> 32) as u32);
        let splat = |word: u32| _mm512_set1_epi32(word as i32);
        // SAFETY: sixteen u32 in a row; the load needs no alignment.
        let lanes = |words: &[u32; 16]| unsafe { _mm512_loadu_si512(words.as_ptr().cast()) };
        // The constants, the key, the counter (low and high halves) and the stream.
        let mut start = [_mm512_setzero_si512(); BLOCK_WORDS];
        for (word, value) in start.iter_mut().zip(SIGMA.iter().chain(key)) {
            *word = splat(*value);
        }
        start[12] = lanes(&low);
        start[13] = lanes(&high);
        start[14] = splat(stream as u32);
        start[15] = splat((stream >> 32) as u32);
        let mut x = start;
        for _ in 0..DOUBLE_ROUNDS {
            quarter_round(&mut x, 0, 4, 8, 12);
            quarter_round(&mut x, 1, 5, 9, 13);
            quarter_round(&mut x, 2, 6, 10, 14);
            quarter_round(&mut x, 3, 7, 11, 15);
            quarter_round(&mut x, 0, 5, 10, 15);
            quarter_round(&mut x, 1, 6, 11, 12);
            quarter_round(&mut x, 2, 7, 8, 13);
            quarter_round(&mut x, 3, 4, 9, 14);
        }
        for (word, start) in x.iter_mut().zip(start) {
            *word = _mm512_add_epi32(*word, start);
        }
        for (j, block) in transpose(x).iter().enumerate() {
            // SAFETY: block j's sixteen words, inside `out`.
            unsafe { _mm512_storeu_si512(out[BLOCK_WORDS * j..].as_mut_ptr().cast(), *block) };
        }
    }

    /// ChaCha's quarter round on words a, b, c and d, in all sixteen blocks at once.
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn quarter_round(x: &mut [__m512i; 16], a: usize, b: usize, c: usize, d: usize) {
        x[a] = _mm512_add_epi32(x[a], x[b]);
        x[d] = _mm512_rol_epi32::<16>(_mm512_xor_si512(x[d], x[a]));
        x[c] = _mm512_add_epi32(x[c], x[d]);
        x[b] = _mm512_rol_epi32::<12>(_mm512_xor_si512(x[b], x[c]));
        x[a] = _mm512_add_epi32(x[a], x[b]);
        x[d] = _mm512_rol_epi32::<8>(_mm512_xor_si512(x[d], x[a]));
        x[c] = _mm512_add_epi32(x[c], x[d]);
        x[b] = _mm512_rol_epi32::<7>(_mm512_xor_si512(x[b], x[c]));
    }

    /// Rows of words (row i: word i of the sixteen blocks) to rows of blocks (row j: block j's
    /// sixteen words): 32-bit, then 64-bit interleaves within each 128-bit quarter, which leave
    /// quarter L of row 4q + s holding words 4q..4q + 3 of block 4L + s; then a 4×4 transpose
    /// of the quarters.
    #[target_feature(enable = "avx512f")]
    #[inline]
    fn transpose(r: [__m512i; 16]) -> [__m512i; 16] {
        let mut a = r;
        for k in 0..8 {
            a[2 * k] = _mm512_unpacklo_epi32(r[2 * k], r[2 * k + 1]);
            a[2 * k + 1] = _mm512_unpackhi_epi32(r[2 * k], r[2 * k + 1]);
        }
        let mut b = a;
        for q in 0..4 {
            b[4 * q] = _mm512_unpacklo_epi64(a[4 * q], a[4 * q + 2]);
            b[4 * q + 1] = _mm512_unpackhi_epi64(a[4 * q], a[4 * q + 2]);
            b[4 * q + 2] = _mm512_unpacklo_epi64(a[4 * q + 1], a[4 * q + 3]);
            b[4 * q + 3] = _mm512_unpackhi_epi64(a[4 * q + 1], a[4 * q + 3]);
        }
        let mut blocks = b;
        for s in 0..4 {
            let quarters = [b[s], b[4 + s], b[8 + s], b[12 + s]];
            // Quarters 0, 1 of two rows, then 2, 3; then every other quarter of those.
            let c0 = _mm512_shuffle_i32x4::<0x44>(quarters[0], quarters[1]);
            let c1 = _mm512_shuffle_i32x4::<0xEE>(quarters[0], quarters[1]);
            let c2 = _mm512_shuffle_i32x4::<0x44>(quarters[2], quarters[3]);
            let c3 = _mm512_shuffle_i32x4::<0xEE>(quarters[2], quarters[3]);
            blocks[s] = _mm512_shuffle_i32x4::<0x88>(c0, c2);
            blocks[4 + s] = _mm512_shuffle_i32x4::<0xDD>(c0, c2);
            blocks[8 + s] = _mm512_shuffle_i32x4::<0x88>(c1, c3);
            blocks[12 + s] = _mm512_shuffle_i32x4::<0xDD>(c1, c3);
        }
        blocks
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    /// Both widths (where the CPU has AVX-512) give what `fill_bytes` gives, from any position
    /// in a block, for lengths around a pass, and leave the generator where it leaves it.
    #[test]
    fn the_words_and_the_stream_after_them_are_rand_chachas() {
        #[cfg(target_arch = "x86_64")]
        let widths = [None, Avx512::detect()];
        #[cfg(not(target_arch = "x86_64"))]
        let widths = [None];
        if widths.iter().flatten().next().is_none() {
            eprintln!("this CPU lacks AVX-512: sixteen blocks at a time are not exercised");
        }
        let mut case = ChaCha8Rng::seed_from_u64(9);
        for proof in widths {
            for (trial, count) in [0, 1, 255, 256, 257, 511, 2000, 6003]
                .into_iter()
                .enumerate()
            {
                let mut ours = ChaCha8Rng::seed_from_u64(case.random());
                ours.set_stream(case.random());
                // Odd and even starts, inside and on a block's edge, and near the counter's
                // 32-bit carry.
                let start: u128 = match trial % 3 {
                    0 => case.random_range(0..10_000),
                    1 => (u128::from(u32::MAX) - 5) * 16 + case.random_range(0..16),
                    _ => 16 * case.random_range(0..1000),
                };
                ours.set_word_pos(start);
                let mut theirs = ours.clone();
                let mut got = vec![0u32; count];
                fill_words_with(proof, &mut ours, &mut got);
                let mut expected = vec![0u32; count];
                theirs.fill_bytes(bytemuck::cast_slice_mut(&mut expected));
                assert_eq!(got, expected, "{count} words from {start}, {proof:?}");
                assert_eq!(ours.get_word_pos(), theirs.get_word_pos());
                assert_eq!(ours.next_u64(), theirs.next_u64(), "the word after them");
            }
        }
    }
}
