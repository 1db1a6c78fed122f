//! Many standard normal draws in a row, bit for bit `rand_distr::StandardNormal`'s from the same
//! stream, reading the same words.
//!
//! An epoch's sensory noise is thousands of draws. `StandardNormal` is a ziggurat (Doornik's
//! ZIGNOR): one 64-bit word picks a layer i (its low 8 bits) and a point u in [−1, 1) (its top 52
//! bits), and x = u·x_i is the draw whenever |x| < x_{i+1}, about 99 times in 100. That case runs
//! here, in line, with the layers' edges x_i read out of `rand_distr` itself (so there is one
//! table). Every other case (a wedge's test, the tail, the top two layers) goes to
//! `StandardNormal` with the word put back in front of the stream, so it is drawn there as it
//! always was.

use std::convert::Infallible;
use std::sync::OnceLock;

use rand::{RngExt, TryRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

use crate::engine::random::chacha_words::fill_words;
use crate::engine::random::read_ahead::ReadAhead;

/// The layers drawn in line: the top two (whose x_{i+1} are x_255, and x_256 = 0) are left to
/// `StandardNormal`, which keeps the probe below to one word per layer.
const FAST_LAYERS: usize = 254;

/// Per layer i of the 256: its edge x_i, and x_{i+1}, the bound of the in-line case (0 for the
/// top two layers, so that none of their draws is in line).
struct Layers {
    edge: [f64; 256],
    inner: [f64; 256],
}

/// Draws standard normals many at a time; holds the words read ahead, so that filling again
/// allocates nothing.
#[derive(Clone, Debug, Default)]
pub struct StandardNormals {
    words: Vec<u64>,
}

impl StandardNormals {
    /// Fills `out` with standard normal draws from `rng`, in order: bit for bit what
    /// `rng.sample(StandardNormal)` gives one after another.
    pub fn fill(&mut self, rng: &mut ChaCha8Rng, out: &mut [f64]) {
        let Some(layers) = layers() else {
            out.iter_mut()
                .for_each(|value| *value = rng.sample(StandardNormal));
            return;
        };
        // Every draw reads at least one word, so reading one per draw ahead never reads past
        // the last; the generator's bookkeeping is paid once for all of them.
        self.words.resize(out.len(), 0);
        fill_words(rng, bytemuck::cast_slice_mut(&mut self.words));
        let mut next = 0;
        let mut written = 0;
        while written < out.len() {
            let drawn = in_line(layers, &self.words[next..], &mut out[written..]);
            next += drawn;
            written += drawn;
            if written == out.len() {
                break;
            }
            // The word at `next` is not in line (or the words read ahead are used up):
            // `StandardNormal` draws from there.
            let mut stream = ReadAhead::new(bytemuck::cast_slice(&self.words), 2 * next, rng);
            out[written] = drawn_by_rand_distr(&mut stream);
            // It reads whole 64-bit words.
            next = stream.next() / 2;
            written += 1;
        }
    }
}

/// Draws from `words` into `out`, one word each, up to the first word whose draw is not in
/// line; returns how many it drew. The position stays in a register here, where a stream
/// handed to the uncommon cases' call would keep it in memory.
#[inline(always)]
fn in_line(layers: &Layers, words: &[u64], out: &mut [f64]) -> usize {
    for (drawn, (value, &word)) in out.iter_mut().zip(words).enumerate() {
        let word = u64::from_le(word);
        let layer = layer_of(word);
        let x = point(word) * layers.edge[layer];
        // x is finite (u in [−1, 1), x_i finite), so this is "not |x| < x_{i+1}".
        if x.abs() >= layers.inner[layer] {
            return drawn;
        }
        *value = x;
    }
    out.len().min(words.len())
}

/// The layer a word picks: its low 8 bits.
#[inline(always)]
fn layer_of(word: u64) -> usize {
    (word & 0xff) as usize
}

/// The uncommon cases: `StandardNormal`'s own draw.
#[cold]
#[inline(never)]
fn drawn_by_rand_distr(stream: &mut ReadAhead<'_, ChaCha8Rng>) -> f64 {
    stream.sample(StandardNormal)
}

/// u in [−1, 1) as `rand_distr` makes it: the word's top 52 bits as the fraction of a float in
/// [2, 4), less 3.
#[inline(always)]
fn point(word: u64) -> f64 {
    const EXPONENT_OF_TWO: u64 = 1024 << 52;
    f64::from_bits((word >> 12) | EXPONENT_OF_TWO) - 3.0
}

/// The layers, read once; None if `rand_distr` did not answer the probe as its ziggurat does,
/// and then every draw is its own.
fn layers() -> Option<&'static Layers> {
    static LAYERS: OnceLock<Option<Layers>> = OnceLock::new();
    LAYERS.get_or_init(read_layers).as_ref()
}

/// x_i from the draw that a word of layer i and u = ½ gives: ½·x_i exactly (halving rounds
/// nothing), and inside x_{i+1} for every layer up to 254, so that one word is all it reads.
fn read_layers() -> Option<Layers> {
    if point(HALF) != 0.5 {
        return None;
    }
    let mut edges = [0.0; FAST_LAYERS + 1];
    for (layer, edge) in edges.iter_mut().enumerate() {
        let mut script = Script {
            word: HALF | layer as u64,
            reads: 0,
        };
        let x: f64 = script.sample(StandardNormal);
        if script.reads != 1 || !(x > 0.0 && x.is_finite()) {
            return None;
        }
        *edge = 2.0 * x;
    }
    // The edges narrow upwards, as a ziggurat's do.
    if !edges.windows(2).all(|pair| pair[0] > pair[1]) {
        return None;
    }
    let mut layers = Layers {
        edge: [0.0; 256],
        inner: [0.0; 256],
    };
    layers.edge[..=FAST_LAYERS].copy_from_slice(&edges);
    layers.inner[..FAST_LAYERS].copy_from_slice(&edges[1..]);
    Some(layers)
}

/// The word of layer 0 and u = ½ (3.5 − 3): ORed with a layer, the probe's word for it.
const HALF: u64 = 0xC000_0000_0000_0000;

/// A stream that gives one word and then `HALF`, which a ziggurat of this shape takes at once
/// (½·x_0 < x_1), so a probe that goes astray still ends.
struct Script {
    word: u64,
    reads: usize,
}

impl TryRng for Script {
    type Error = Infallible;

    fn try_next_u32(&mut self) -> Result<u32, Infallible> {
        Ok(self.try_next_u64()? as u32)
    }

    fn try_next_u64(&mut self) -> Result<u64, Infallible> {
        self.reads += 1;
        Ok(if self.reads == 1 { self.word } else { HALF })
    }

    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Infallible> {
        for chunk in dst.chunks_mut(8) {
            let word = self.try_next_u64()?.to_le_bytes();
            chunk.copy_from_slice(&word[..chunk.len()]);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn the_layer_edges_are_read_out_of_rand_distr() {
        let edges = &layers()
            .expect("rand_distr's ziggurat answers the probe")
            .edge;
        // Doornik's ZIGNOR for 256 layers: x_1 = r ≈ 3.6542, and x_0 = v / f(r) ≈ 3.9108.
        assert!(
            (edges[1] - 3.654_152_885_361_009).abs() < 1e-12,
            "{}",
            edges[1]
        );
        assert!(
            (edges[0] - 3.910_757_959_537_09).abs() < 1e-12,
            "{}",
            edges[0]
        );
    }

    /// Millions of draws put every layer, the wedges and the tail through both paths: each draw
    /// and the stream after them are rand_distr's.
    #[test]
    fn draws_and_the_stream_after_them_are_rand_distrs_bit_for_bit() {
        for (seed, count) in [(1, 1), (2, 7), (4, 1000), (3, 2_000_003)] {
            let mut ours = ChaCha8Rng::seed_from_u64(seed);
            let mut theirs = ours.clone();
            let mut drawn = vec![0.0; count];
            StandardNormals::default().fill(&mut ours, &mut drawn);
            for (k, value) in drawn.iter().enumerate() {
                let expected: f64 = theirs.sample(StandardNormal);
                assert_eq!(
                    value.to_bits(),
                    expected.to_bits(),
                    "draw {k} of seed {seed}"
                );
            }
            assert_eq!(ours.get_word_pos(), theirs.get_word_pos(), "seed {seed}");
        }
    }

    /// The tail is in the test above: its draws come only from `StandardNormal` (the in-line
    /// case keeps |x| < x_{i+1} ≤ x_1).
    #[test]
    fn the_test_stream_reaches_the_tail() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut drawn = vec![0.0; 2_000_003];
        StandardNormals::default().fill(&mut rng, &mut drawn);
        let edges = &layers().expect("probed").edge;
        assert!(drawn.iter().any(|x| x.abs() > edges[1]), "no tail draw");
    }
}
