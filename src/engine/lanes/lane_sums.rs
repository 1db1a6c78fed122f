//! The inner sums of the weighted statistics: the moments Σ w·x^e and the cross terms
//! Σ w·q_j·Φ_k, four samples per SIMD lane.
//!
//! Samples come as rows, gathered a chunk at a time into structure-of-arrays scratch, or as blocks
//! of four already in lanes, written straight into it. Each sum then runs over the whole chunk with
//! its accumulators held in registers: a tile of cross terms reads every loaded value several
//! times, where summing one block at a time loads and stores each of the p·m accumulators once per
//! block. Every accumulator still adds its blocks in order, so the sums are bit for bit those of
//! one block at a time. Products are added unrounded (fused multiply-adds) wherever a sum adds
//! them. Where the CPU has AVX-512, the cross terms of two joints run in one eight-lane instruction
//! ([`crate::engine::lanes::cross_sums_x8`]), with the same bits.

use wide::f64x4;

use crate::engine::avx512::Avx512;
use crate::engine::lanes::chunk::{CHUNK_BLOCKS, Chunk, PairChunk};
#[cfg(target_arch = "x86_64")]
use crate::engine::lanes::cross_sums_x8::sum_cross_by_pairs;
use crate::engine::learn::model::conditioning::InputScaling;
use crate::engine::learn::model::features::PolynomialFeatures;

/// Where joint j sits among the pairs: (pair, half).
#[inline(always)]
const fn pair_slot(j: usize) -> (usize, usize) {
    (j / 2, j % 2)
}

/// Features per cross-term tile, the widest first: one joint's value is loaded once per block
/// and multiplied into up to eight accumulators, each feature read straight from memory as the
/// multiply-add's operand (within the 16 vector registers of AVX2). Two joints per tile
/// would load every feature into a register of its own: more instructions for the same
/// multiply-adds.
const TILE_FEATURES: [usize; 4] = [8, 4, 2, 1];

/// Top-degree moment accumulators per pass over a chunk.
const TILE_MOMENTS: usize = 8;

/// Per-lane sums of one batch and the scratch they are computed in.
#[derive(Clone, Debug)]
pub struct LaneSums {
    /// The moment monomials: term k = term parent · x_var, as in [`PolynomialFeatures`].
    recipe: Vec<(usize, usize)>,
    inputs: usize,
    features: usize,
    joints: usize,
    /// Σ w·x^e per moment, one sum per lane.
    pub moments: Vec<f64x4>,
    /// Σ w·q_j·Φ_k, one sum per lane, in joint pairs: entry i·p + k holds joints 2i and
    /// 2i + 1's sums for feature k side by side (an odd m's last second half is unused).
    /// [`LaneSums::cross`] reads them row-major.
    cross: Vec<[f64x4; 2]>,
    /// Chunk scratch, one array of blocks per input, weighted monomial and joint. A chunk is
    /// always whole: blocks past the rows are zero, which adds exactly nothing (the sums start
    /// at +0 and so never are −0, the one value that adding +0 would change).
    x: Vec<Chunk>,
    monomials: Vec<Chunk>,
    /// Joints in pairs; an odd m's last pair stays zero in its second half.
    q: Vec<PairChunk>,
    /// Terms below the top degree, the only ones stored: the top-degree terms are nobody's
    /// lower term and not in Φ, so each is summed as it is computed. Keeping them out of the
    /// scratch keeps it in the first-level cache.
    stored: usize,
    /// Blocks written into the chunk by [`LaneSums::push_block`] and not yet summed.
    pending: usize,
    /// The eight-lane cross terms, where this CPU runs them.
    avx512: Option<Avx512>,
}

impl LaneSums {
    /// Sums for the moments of `moment_features`, whose first `features` terms are Φ.
    pub fn new(moment_features: &PolynomialFeatures, features: usize, joints: usize) -> Self {
        let (n, terms) = (moment_features.inputs(), moment_features.len());
        let top = moment_features.degree() as u32;
        let stored = (0..terms)
            .take_while(|&k| moment_features.exponents(k).iter().sum::<u32>() < top)
            .count()
            .max(1);
        Self {
            recipe: moment_features.recipe().to_vec(),
            inputs: n,
            features,
            joints,
            moments: vec![f64x4::ZERO; terms],
            cross: vec![[f64x4::ZERO; 2]; features * joints.div_ceil(2)],
            x: vec![[f64x4::ZERO; CHUNK_BLOCKS]; n],
            monomials: vec![[f64x4::ZERO; CHUNK_BLOCKS]; stored],
            q: vec![[[f64x4::ZERO; 2]; CHUNK_BLOCKS]; joints.div_ceil(2)],
            stored,
            pending: 0,
            avx512: Avx512::detect(),
        }
    }

    pub fn clear(&mut self) {
        self.moments.fill(f64x4::ZERO);
        self.cross.fill([f64x4::ZERO; 2]);
        self.pending = 0;
    }

    /// Σ w·q_j·Φ_k, row-major m × p, one sum per lane.
    pub fn cross(&self) -> impl Iterator<Item = f64x4> + '_ {
        let p = self.features;
        (0..self.joints).flat_map(move |j| {
            let (pair, half) = pair_slot(j);
            (0..p).map(move |k| self.cross[pair * p + k][half])
        })
    }

    /// Adds rows of observed x (n each), observed q (m each) and one weight per row. Lanes
    /// past the last row get weight 0, x = 0 and q = 0, and add exactly nothing.
    /// With `scaling`, x is conditioned as it is gathered.
    pub fn add_rows(
        &mut self,
        observed: &[f64],
        commands: &[f64],
        weights: &[f64],
        scaling: Option<&InputScaling>,
    ) {
        let blocks = weights.len().div_ceil(4);
        for first in (0..blocks).step_by(CHUNK_BLOCKS) {
            let count = (blocks - first).min(CHUNK_BLOCKS);
            self.gather(observed, commands, weights, first, count);
            if let Some(scaling) = scaling {
                for (v, x) in self.x.iter_mut().enumerate() {
                    for x in &mut x[..count] {
                        *x = scaling.apply_lanes(v, *x);
                    }
                }
            }
            self.sum_chunk();
        }
    }

    /// Adds one block of four samples already in lanes: n observed inputs, m observed joints
    /// and the weights. A lane of weight 0 with x = 0 and q = 0 adds exactly nothing. The
    /// block is summed with its chunk, when the chunk is full or at [`LaneSums::finish`].
    #[inline]
    pub fn push_block(
        &mut self,
        x: &[f64x4],
        q: &[f64x4],
        weight: f64x4,
        scaling: Option<&InputScaling>,
    ) {
        let b = self.pending;
        self.monomials[0][b] = weight;
        for (v, (chunk, &x)) in self.x.iter_mut().zip(x).enumerate() {
            chunk[b] = scaling.map_or(x, |s| s.apply_lanes(v, x));
        }
        let pairs = q.chunks_exact(2);
        if let ([last], Some(pair)) = (pairs.remainder(), self.q.last_mut()) {
            pair[b][0] = *last;
        }
        for (pair, q) in self.q.iter_mut().zip(pairs) {
            pair[b] = [q[0], q[1]];
        }
        self.pending += 1;
        if self.pending == CHUNK_BLOCKS {
            self.sum_chunk();
            self.pending = 0;
        }
    }

    /// Sums the blocks pushed since the last full chunk.
    pub fn finish(&mut self) {
        if self.pending > 0 {
            self.zero_from(self.pending);
            self.sum_chunk();
            self.pending = 0;
        }
    }

    /// Blocks `first..` of the chunk zeroed: weight, inputs and joints, so they add nothing.
    fn zero_from(&mut self, first: usize) {
        for b in first..CHUNK_BLOCKS {
            self.monomials[0][b] = f64x4::ZERO;
            for chunk in &mut self.x {
                chunk[b] = f64x4::ZERO;
            }
            for pair in &mut self.q {
                pair[b] = [f64x4::ZERO; 2];
            }
        }
    }

    /// Every sum over the chunk's blocks (a partial chunk is zero past its blocks).
    fn sum_chunk(&mut self) {
        self.evaluate_and_sum_moments();
        self.sum_top_moments();
        self.sum_cross();
    }

    /// Transposes `count` row blocks from `first` into lanes. The monomials' constant term is
    /// the weight, so every term comes out multiplied by it.
    fn gather(
        &mut self,
        observed: &[f64],
        commands: &[f64],
        weights: &[f64],
        first: usize,
        count: usize,
    ) {
        let (n, m, rows) = (self.inputs, self.joints, weights.len());
        self.zero_from(count);
        for b in 0..count {
            let r = (first + b) * 4;
            if r + 4 <= rows {
                // A whole block: each input's and joint's four values straight from the rows.
                self.monomials[0][b] = f64x4::new(std::array::from_fn(|k| weights[r + k]));
                transpose_block(&observed[r * n..(r + 4) * n], n, |v, x| self.x[v][b] = x);
                transpose_block(&commands[r * m..(r + 4) * m], m, |j, q| {
                    let (pair, half) = pair_slot(j);
                    self.q[pair][b][half] = q;
                });
            } else {
                let lane = |k: usize, f: &dyn Fn(usize) -> f64| {
                    if r + k < rows { f(r + k) } else { 0.0 }
                };
                self.monomials[0][b] = f64x4::new([0, 1, 2, 3].map(|k| lane(k, &|s| weights[s])));
                for (v, x) in self.x.iter_mut().enumerate() {
                    x[b] = f64x4::new([0, 1, 2, 3].map(|k| lane(k, &|s| observed[s * n + v])));
                }
                for j in 0..m {
                    let (pair, half) = pair_slot(j);
                    self.q[pair][b][half] =
                        f64x4::new([0, 1, 2, 3].map(|k| lane(k, &|s| commands[s * m + j])));
                }
            }
        }
    }

    /// Every stored monomial of the chunk, term by term (one multiplication per term and block),
    /// each summed into its moment as it is computed: the constant term, the weight, first.
    /// Summing in a second pass read the whole scratch again, which at P = 10 (210 stored terms,
    /// 105 KiB) is three times the first-level cache. Each moment still adds its blocks in order.
    fn evaluate_and_sum_moments(&mut self) {
        self.moments[0] = sum_blocks(self.moments[0], &self.monomials[0]);
        for (k, &(parent, var)) in self.recipe[..self.stored].iter().enumerate().skip(1) {
            // parent < k: the lower-degree term is already done.
            let (done, rest) = self.monomials.split_at_mut(k);
            let (term, lower, x): (&mut Chunk, &Chunk, &Chunk) =
                (&mut rest[0], &done[parent], &self.x[var]);
            let mut acc = self.moments[k];
            // Indexed over whole chunks, so the loop unrolls with no bounds checks.
            for b in 0..CHUNK_BLOCKS {
                term[b] = lower[b] * x[b];
                acc += term[b];
            }
            self.moments[k] = acc;
        }
    }

    /// The top-degree moments, each term computed from its lower term and summed at once.
    fn sum_top_moments(&mut self) {
        let terms = self.moments.len();
        let whole = terms - (terms - self.stored) % TILE_MOMENTS;
        for k in (self.stored..whole).step_by(TILE_MOMENTS) {
            self.top_moment_tile::<TILE_MOMENTS>(k);
        }
        for k in whole..terms {
            self.top_moment_tile::<1>(k);
        }
    }

    /// Top-degree moments k0..k0 + T summed over the chunk.
    #[inline(always)]
    fn top_moment_tile<const T: usize>(&mut self, k0: usize) {
        let lower: [&Chunk; T] = std::array::from_fn(|t| &self.monomials[self.recipe[k0 + t].0]);
        let x: [&Chunk; T] = std::array::from_fn(|t| &self.x[self.recipe[k0 + t].1]);
        let mut acc: [f64x4; T] = std::array::from_fn(|t| self.moments[k0 + t]);
        #[allow(clippy::needless_range_loop)]
        for b in 0..CHUNK_BLOCKS {
            for t in 0..T {
                acc[t] = lower[t][b].mul_add(x[t][b], acc[t]);
            }
        }
        self.moments[k0..k0 + T].copy_from_slice(&acc);
    }

    /// Tile by tile, every joint's cross terms with the tile's features: the tile's monomials
    /// stay in the first-level cache while each joint reads them. With AVX-512, two joints at
    /// a time instead.
    fn sum_cross(&mut self) {
        #[cfg(target_arch = "x86_64")]
        if let Some(proof) = self.avx512 {
            let phi = &self.monomials[..self.features];
            // SAFETY: `proof` exists only where the CPU runs AVX-512F.
            unsafe { sum_cross_by_pairs(proof, &self.q, phi, &mut self.cross) };
            return;
        }
        let mut k = 0;
        for width in TILE_FEATURES {
            while self.features - k >= width {
                for j in 0..self.joints {
                    match width {
                        8 => self.cross_tile::<8>(j, k),
                        4 => self.cross_tile::<4>(j, k),
                        2 => self.cross_tile::<2>(j, k),
                        _ => self.cross_tile::<1>(j, k),
                    }
                }
                k += width;
            }
        }
    }

    /// Cross terms of joint j and features k0..k0 + T summed over the chunk.
    #[inline(always)]
    fn cross_tile<const T: usize>(&mut self, j: usize, k0: usize) {
        let (pair, half) = pair_slot(j);
        let (start, q): (usize, &PairChunk) = (pair * self.features + k0, &self.q[pair]);
        let phi: &[Chunk; T] = self.monomials[k0..k0 + T]
            .first_chunk()
            .expect("T features");
        let sums: &mut [[f64x4; 2]; T] = (&mut self.cross[start..start + T])
            .try_into()
            .expect("T sums");
        let mut acc: [f64x4; T] = std::array::from_fn(|t| sums[t][half]);
        for b in 0..CHUNK_BLOCKS {
            let qj = q[b][half];
            for t in 0..T {
                acc[t] = qj.mul_add(phi[t][b], acc[t]);
            }
        }
        for (sum, acc) in sums.iter_mut().zip(acc) {
            sum[half] = acc;
        }
    }
}

/// `sum` plus the chunk's blocks, in order.
#[inline(always)]
fn sum_blocks(mut sum: f64x4, chunk: &Chunk) -> f64x4 {
    for block in chunk {
        sum += *block;
    }
    sum
}

/// Four rows of `width` values, column by column: `set(column, its four values)`.
#[inline(always)]
fn transpose_block(rows: &[f64], width: usize, mut set: impl FnMut(usize, f64x4)) {
    let (r0, rest) = rows.split_at(width);
    let (r1, rest) = rest.split_at(width);
    let (r2, r3) = rest.split_at(width);
    for (column, (((a, b), c), d)) in r0.iter().zip(r1).zip(r2).zip(r3).enumerate() {
        set(column, f64x4::new([*a, *b, *c, *d]));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The sums one row block at a time, each accumulator loaded and stored per block.
    fn block_by_block(
        features: &PolynomialFeatures,
        p: usize,
        observed: &[f64],
        commands: &[f64],
        weights: &[f64],
    ) -> (Vec<f64x4>, Vec<f64x4>) {
        let (n, m, rows) = (
            features.inputs(),
            commands.len() / weights.len(),
            weights.len(),
        );
        let mut moments = vec![f64x4::ZERO; features.len()];
        let mut cross = vec![f64x4::ZERO; p * m];
        let value = |s: usize, f: &dyn Fn(usize) -> f64| if s < rows { f(s) } else { 0.0 };
        for r in (0..rows).step_by(4) {
            let mut terms = vec![f64x4::new(
                [0, 1, 2, 3].map(|k| value(r + k, &|s| weights[s])),
            )];
            let x: Vec<f64x4> = (0..n)
                .map(|v| f64x4::new([0, 1, 2, 3].map(|k| value(r + k, &|s| observed[s * n + v]))))
                .collect();
            for &(parent, var) in &features.recipe()[1..] {
                let term = terms[parent] * x[var];
                terms.push(term);
            }
            let top = features.degree() as u32;
            for (k, (sum, term)) in moments.iter_mut().zip(&terms).enumerate() {
                // A top-degree term is added as it is computed, its product unrounded.
                *sum = if features.exponents(k).iter().sum::<u32>() == top && k > 0 {
                    let (parent, var) = features.recipe()[k];
                    terms[parent].mul_add(x[var], *sum)
                } else {
                    *sum + *term
                };
            }
            for j in 0..m {
                let q = f64x4::new([0, 1, 2, 3].map(|k| value(r + k, &|s| commands[s * m + j])));
                for k in 0..p {
                    cross[j * p + k] = q.mul_add(terms[k], cross[j * p + k]);
                }
            }
        }
        (moments, cross)
    }

    #[test]
    fn chunked_sums_equal_block_by_block_sums_bit_for_bit() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        // Row counts below a block, across partial blocks and across several chunks.
        for (n, degree, m, rows) in [
            (1, 3, 2, 1),
            (2, 3, 3, 130),
            (3, 3, 15, 4 * CHUNK_BLOCKS * 2 + 7),
            (3, 1, 7, 9),
            (2, 5, 50, 257),
            (2, 3, 16, 64),
            (1, 3, 31, 70),
        ] {
            let phi = PolynomialFeatures::new(n, degree);
            let moment_features = PolynomialFeatures::new(n, 2 * degree);
            let observed: Vec<f64> = (0..rows * n).map(|_| rng.random_range(-2.0..2.0)).collect();
            let commands: Vec<f64> = (0..rows * m).map(|_| rng.random_range(-1.0..1.0)).collect();
            let weights: Vec<f64> = (0..rows).map(|_| rng.random_range(0.0..3.0)).collect();
            let bits = |v: &[f64x4]| -> Vec<[u64; 4]> {
                v.iter().map(|x| x.to_array().map(f64::to_bits)).collect()
            };
            let (moments, cross) =
                block_by_block(&moment_features, phi.len(), &observed, &commands, &weights);
            let bounds: Vec<(f64, f64)> = (0..n).map(|v| (0.1 * v as f64, 0.7)).collect();
            let scaling = InputScaling::from_bounds(&bounds);
            let mut scaled = Vec::new();
            scaling.apply_rows(&observed, &mut scaled);
            let (scaled_moments, scaled_cross) =
                block_by_block(&moment_features, phi.len(), &scaled, &commands, &weights);
            // Both widths of the cross terms, where this CPU has both.
            let eight = Avx512::detect();
            if eight.is_none() {
                eprintln!("this CPU has no AVX-512: the eight-lane cross terms are not exercised");
            }
            for avx512 in std::iter::once(None).chain(eight.map(Some)) {
                let lanes = if avx512.is_some() { 8 } else { 4 };
                let new_sums = || LaneSums {
                    avx512,
                    ..LaneSums::new(&moment_features, phi.len(), m)
                };
                let mut sums = new_sums();
                sums.add_rows(&observed, &commands, &weights, None);
                let case = format!("n={n} P={degree} m={m}, {lanes} lanes");
                assert_eq!(bits(&sums.moments), bits(&moments), "moments, {case}");
                let sums_cross: Vec<f64x4> = sums.cross().collect();
                assert_eq!(bits(&sums_cross), bits(&cross), "cross, {case}");
                // Blocks pushed in lanes sum as their rows do.
                let mut pushed = new_sums();
                let lane = |r: usize, f: &dyn Fn(usize) -> f64| {
                    f64x4::new([0, 1, 2, 3].map(|k| if r + k < rows { f(r + k) } else { 0.0 }))
                };
                for r in (0..rows).step_by(4) {
                    let x: Vec<f64x4> = (0..n).map(|v| lane(r, &|s| observed[s * n + v])).collect();
                    let q: Vec<f64x4> = (0..m).map(|j| lane(r, &|s| commands[s * m + j])).collect();
                    pushed.push_block(&x, &q, lane(r, &|s| weights[s]), None);
                }
                pushed.finish();
                assert_eq!(
                    bits(&pushed.moments),
                    bits(&moments),
                    "pushed moments, {case}"
                );
                let pushed_cross: Vec<f64x4> = pushed.cross().collect();
                assert_eq!(bits(&pushed_cross), bits(&cross), "pushed cross, {case}");
                // Conditioning while gathering equals conditioning the rows first.
                let mut conditioned = new_sums();
                conditioned.add_rows(&observed, &commands, &weights, Some(&scaling));
                assert_eq!(
                    bits(&conditioned.moments),
                    bits(&scaled_moments),
                    "conditioned moments, {case}"
                );
                assert_eq!(
                    bits(&conditioned.cross().collect::<Vec<_>>()),
                    bits(&scaled_cross),
                    "conditioned cross, {case}"
                );
            }
            let mut sums = LaneSums::new(&moment_features, phi.len(), m);
            sums.add_rows(&observed, &commands, &weights, None);
            // Clearing starts the next batch from zero.
            sums.clear();
            assert!(
                sums.moments
                    .iter()
                    .chain(sums.cross.iter().flatten())
                    .all(|v| *v == f64x4::ZERO)
            );
        }
    }
}
