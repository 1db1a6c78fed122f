//! Whether this CPU runs AVX-512, asked once per batch. The eight-lane paths (the robots'
//! sines and forward kinematics in `robot/lanes/`, the statistics' cross terms in
//! `lanes/cross_sums_x8.rs`) put two four-lane vectors side by side in one 512-bit register and
//! give every lane the four-lane path's operations in its order, so their results are the same
//! bits; `random/chacha_words.rs` makes the noise's ChaCha blocks sixteen at a time, the same
//! words. Where the CPU lacks
//! AVX-512 (or under valgrind, which does not emulate it), [`Avx512::detect`] says so and the
//! four-lane paths run, and so they do where the environment sets `BABBLE_SIMD=avx2`: the
//! same numbers, for checking the four-lane paths on a CPU that has both.

use std::sync::OnceLock;

/// Proof that the CPU runs AVX-512F, obtained only from [`Avx512::detect`].
#[derive(Clone, Copy, Debug)]
pub struct Avx512 {
    _detected: (),
}

impl Avx512 {
    /// `Some` where this CPU runs AVX-512F and `BABBLE_SIMD` is not `avx2` (both asked once).
    #[inline(always)]
    pub fn detect() -> Option<Self> {
        static USABLE: OnceLock<bool> = OnceLock::new();
        let usable = *USABLE.get_or_init(|| {
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx512f") {
                return std::env::var("BABBLE_SIMD").as_deref() != Ok("avx2");
            }
            false
        });
        usable.then_some(Self { _detected: () })
    }

    /// How many lanes the forward kinematics' sines and the statistics' cross terms run at a
    /// time on this CPU: 8 with AVX-512, 4 otherwise. For reports, beside figures that depend
    /// on it.
    pub fn lanes_here() -> usize {
        if Self::detect().is_some() { 8 } else { 4 }
    }
}
