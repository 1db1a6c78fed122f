//! The engine's random stream with words already read from it in front. An epoch reads its
//! perturbations' and its noise's words in one go ([`crate::engine::random::chacha_words`], sixteen
//! ChaCha blocks at a time where the CPU has AVX-512) and then draws from them through the same
//! `rand` and `rand_distr` code, which reads the same words in the same order as from the generator
//! itself.

use std::convert::Infallible;

use rand::{Rng, TryRng};

/// `rng`, already moved past `words`, with `words[next..]` in front of it: reads take those
/// first, then go on to `rng`. A 64-bit read is two 32-bit words, the first the low half, as
/// ChaCha's own.
pub struct ReadAhead<'a, R: ?Sized> {
    words: &'a [u32],
    next: usize,
    rng: &'a mut R,
}

impl<'a, R: Rng + ?Sized> ReadAhead<'a, R> {
    /// The stream of `words[next..]` (`next` at most their length), then `rng`.
    pub fn new(words: &'a [u32], next: usize, rng: &'a mut R) -> Self {
        debug_assert!(next <= words.len());
        Self { words, next, rng }
    }

    /// The position in `words` of the next word read ahead (their length once all are read:
    /// reads move it only over words they take).
    pub fn next(&self) -> usize {
        self.next
    }

    /// The words read ahead that no read has taken.
    pub fn unread(&self) -> usize {
        self.words.len() - self.next
    }
}

impl<R: Rng + ?Sized> TryRng for ReadAhead<'_, R> {
    type Error = Infallible;

    #[inline(always)]
    fn try_next_u32(&mut self) -> Result<u32, Infallible> {
        Ok(match self.words.get(self.next) {
            Some(&word) => {
                self.next += 1;
                u32::from_le(word)
            }
            None => self.rng.next_u32(),
        })
    }

    #[inline(always)]
    fn try_next_u64(&mut self) -> Result<u64, Infallible> {
        if let Some(&[low, high]) = self.words.get(self.next..self.next + 2) {
            self.next += 2;
            return Ok(u64::from(u32::from_le(low)) | (u64::from(u32::from_le(high)) << 32));
        }
        // The last word read ahead, or none, and then the generator's.
        let low = self.try_next_u32()?;
        let high = self.try_next_u32()?;
        Ok(u64::from(low) | (u64::from(high) << 32))
    }

    /// Whole words, as the generator's own `fill_bytes` takes them.
    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Infallible> {
        let ahead = self.unread().min(dst.len().div_ceil(4));
        let (head, tail) = dst.split_at_mut((4 * ahead).min(dst.len()));
        for chunk in head.chunks_mut(4) {
            chunk.copy_from_slice(&self.try_next_u32()?.to_le_bytes()[..chunk.len()]);
        }
        self.rng.fill_bytes(tail);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    /// Bytes, then mixed 32- and 64-bit reads, from several starts, across the words' end (one
    /// left, none left) and on into the generator, give what the generator gives.
    #[test]
    fn reads_are_the_generators_across_the_words_read_ahead() {
        for ahead in [0, 1, 2, 3, 8, 9] {
            for start in 0..ahead.min(3) + 1 {
                let mut ours = ChaCha8Rng::seed_from_u64(ahead as u64);
                let mut theirs = ours.clone();
                let mut words = vec![0u32; ahead];
                ours.fill_bytes(bytemuck::cast_slice_mut(&mut words));
                (0..start).for_each(|_| {
                    theirs.next_u32();
                });
                let mut stream = ReadAhead::new(&words, start, &mut ours);
                let (mut got, mut expected) = ([0u8; 7], [0u8; 7]);
                stream.fill_bytes(&mut got);
                theirs.fill_bytes(&mut expected);
                assert_eq!(got, expected, "{ahead} {start}");
                for read in 0..12 {
                    if read % 3 == 1 {
                        assert_eq!(
                            stream.next_u32(),
                            theirs.next_u32(),
                            "{ahead} {start} {read}"
                        );
                    } else {
                        assert_eq!(
                            stream.next_u64(),
                            theirs.next_u64(),
                            "{ahead} {start} {read}"
                        );
                    }
                }
                assert_eq!(stream.unread(), 0);
                assert_eq!(ours.get_word_pos(), theirs.get_word_pos());
            }
        }
    }
}
