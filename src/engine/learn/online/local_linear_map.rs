//! The local linear map of online goal babbling (Rolf, Steil, Gienger, ICDL 2011): prototypes
//! c_k in X, each with an offset o_k and a matrix W_k, blended by normalised Gaussian
//! responsibilities,
//!
//!   g(x) = Σ_k b_k(x)·(o_k + W_k·(x − c_k)),  b_k(x) = a_k(x) / Σ_j a_j(x),
//!   a_k(x) = exp(−‖x − c_k‖² / (2r²)),
//!
//! r the radius. A sample farther than r from every prototype adds one there, its offset g(x)
//! and its matrix copied from the nearest prototype; every sample then moves each prototype
//! with a noticeable responsibility by a gradient step on ½·w·‖q − g(x)‖².
//!
//! The kernel is truncated at three radii: a_k is 0 where ‖x − c_k‖² > ‖x − c_near‖² + 9r²,
//! that is where its share is below e^−4.5 ≈ 1.1% of the nearest prototype's. The blend and
//! the update then run over the dozen or two prototypes around x, whatever the size of the
//! map, and g stays a blend of local models (the shares of those left sum to 1).
//!
//! The exponentials are `wide`'s four-lane ones (within a unit or two in the last place of
//! the C library's), four prototypes at a time.
//!
//! W_k is stored column by column (the m values of column j together), so that the blend
//! and the update run over the m outputs in SIMD lanes.

/// Responsibilities below this share of the largest are left out of an update: they would
/// change nothing measurable, and skipping them keeps a step local.
const NOTICEABLE: f64 = 1e-3;

/// Responsibilities whose exponent relative to the nearest prototype's is below this are 0:
/// the truncation of the kernel at three radii (module doc).
const FAR_EXPONENT: f64 = -4.5;

use wide::f64x4;

/// A local linear map from n inputs to m outputs.
#[derive(Clone, Debug, PartialEq)]
pub struct LocalLinearMap {
    inputs: usize,
    outputs: usize,
    radius_m: f64,
    /// c_k, n per prototype.
    centres: Vec<f64>,
    /// o_k, m per prototype.
    offsets: Vec<f64>,
    /// W_k, m × n per prototype, column-major: entry (i, j) at j·m + i.
    matrices: Vec<f64>,
}

/// The prototypes within the kernel's reach of a point and their normalised
/// responsibilities b_k, in the prototypes' order.
#[derive(Clone, Debug, Default)]
struct Kernel {
    prototypes: Vec<usize>,
    shares: Vec<f64>,
}

/// Working memory for evaluating and updating a map, reused from sample to sample.
#[derive(Clone, Debug, Default)]
pub struct MapScratch {
    distances: Vec<f64>,
    kernel: Kernel,
    estimate: Vec<f64>,
}

impl LocalLinearMap {
    /// One prototype at `centre` with offset `offset` and W = 0.
    pub fn new(centre: &[f64], offset: &[f64], radius_m: f64) -> Self {
        let (n, m) = (centre.len(), offset.len());
        Self {
            inputs: n,
            outputs: m,
            radius_m,
            centres: centre.to_vec(),
            offsets: offset.to_vec(),
            matrices: vec![0.0; m * n],
        }
    }

    /// n, the coordinates of an input.
    pub fn inputs(&self) -> usize {
        self.inputs
    }

    /// m, the values of an output.
    pub fn outputs(&self) -> usize {
        self.outputs
    }

    /// How many prototypes the map has.
    pub fn prototypes(&self) -> usize {
        self.centres.len() / self.inputs
    }

    /// r, the prototypes' radius in metres.
    pub fn radius_m(&self) -> f64 {
        self.radius_m
    }

    /// c_k, n values per prototype.
    pub fn centres(&self) -> &[f64] {
        &self.centres
    }

    /// o_k, m values per prototype.
    pub fn offsets(&self) -> &[f64] {
        &self.offsets
    }

    /// W_k as rows: entry (i, j) of prototype k's matrix.
    pub fn matrix_entry(&self, k: usize, i: usize, j: usize) -> f64 {
        let (n, m) = (self.inputs, self.outputs);
        self.matrices[k * m * n + j * m + i]
    }

    /// The values of one prototype among [`Self::parameters`]: n + m + m·n.
    pub fn parameters_per_prototype(inputs: usize, outputs: usize) -> usize {
        inputs + outputs + outputs * inputs
    }

    /// The map of `parameters` (as [`Self::parameters`] lists them): None unless they are a
    /// whole number, at least one, of prototypes of n inputs and m outputs.
    pub fn from_parameters(
        inputs: usize,
        outputs: usize,
        radius_m: f64,
        parameters: &[f64],
    ) -> Option<Self> {
        let (n, m) = (inputs, outputs);
        let per = Self::parameters_per_prototype(n, m);
        if n == 0 || m == 0 || parameters.is_empty() || !parameters.len().is_multiple_of(per) {
            return None;
        }
        let count = parameters.len() / per;
        let (centres, rest) = parameters.split_at(count * n);
        let (offsets, rows) = rest.split_at(count * m);
        let mut matrices = vec![0.0; count * m * n];
        for (w, row_major) in matrices
            .chunks_exact_mut(m * n)
            .zip(rows.chunks_exact(m * n))
        {
            for (e, value) in row_major.iter().enumerate() {
                w[(e % n) * m + e / n] = *value;
            }
        }
        Some(Self {
            inputs: n,
            outputs: m,
            radius_m,
            centres: centres.to_vec(),
            offsets: offsets.to_vec(),
            matrices,
        })
    }

    /// Every learned parameter: the centres, then the offsets, then the matrices (each
    /// row-major).
    pub fn parameters(&self) -> Vec<f64> {
        let (n, m) = (self.inputs, self.outputs);
        let mut all = self.centres.clone();
        all.extend_from_slice(&self.offsets);
        for w in self.matrices.chunks_exact(m * n) {
            all.extend((0..m * n).map(|e| w[(e % n) * m + e / n]));
        }
        all
    }

    /// ‖x − c_k‖² for every prototype into `out`.
    fn distances_sq(&self, x: &[f64], out: &mut Vec<f64>) {
        match self.inputs {
            1 => self.distances_sq_n::<1>(x, out),
            2 => self.distances_sq_n::<2>(x, out),
            3 => self.distances_sq_n::<3>(x, out),
            _ => self.distances_sq_any(x, out),
        }
    }

    /// `distances_sq` for N inputs known at compile time, the terms summed in the same order.
    fn distances_sq_n<const N: usize>(&self, x: &[f64], out: &mut Vec<f64>) {
        let x: [f64; N] = std::array::from_fn(|j| x[j]);
        out.clear();
        out.extend(self.centres.chunks_exact(N).map(|c| {
            let mut sum = 0.0;
            for (c, x) in c.iter().zip(x) {
                sum += (x - c) * (x - c);
            }
            sum
        }));
    }

    fn distances_sq_any(&self, x: &[f64], out: &mut Vec<f64>) {
        out.clear();
        out.extend(
            self.centres
                .chunks_exact(self.inputs)
                .map(|c| c.iter().zip(x).map(|(c, x)| (x - c) * (x - c)).sum::<f64>()),
        );
    }

    /// The prototypes within reach and their normalised responsibilities b_k, from the
    /// squared distances, into `kernel`. Computed relative to the nearest prototype, so that a
    /// point far from all of them still has responsibilities that sum to 1.
    fn weigh(&self, distances_sq: &[f64], kernel: &mut Kernel) {
        let nearest = distances_sq.iter().copied().fold(f64::INFINITY, f64::min);
        let scale = -0.5 / (self.radius_m * self.radius_m);
        let count = distances_sq.len();
        kernel.prototypes.resize(count, 0);
        kernel.shares.resize(count, 0.0);
        // Every prototype is written at the next place, which only those within reach keep:
        // no branch to mispredict at the edge of the kernel.
        let mut kept = 0;
        for (k, &d) in distances_sq.iter().enumerate() {
            let exponent = (d - nearest) * scale;
            kernel.prototypes[kept] = k;
            kernel.shares[kept] = exponent;
            kept += usize::from(exponent > FAR_EXPONENT);
        }
        kernel.prototypes.truncate(kept);
        kernel.shares.truncate(kept);
        let mut sum = 0.0;
        for lanes in kernel.shares.chunks_mut(4) {
            let mut exponents = [0.0; 4];
            exponents[..lanes.len()].copy_from_slice(lanes);
            let a = f64x4::new(exponents).exp().to_array();
            lanes.copy_from_slice(&a[..lanes.len()]);
            sum += lanes.iter().sum::<f64>();
        }
        for b in kernel.shares.iter_mut() {
            *b /= sum;
        }
    }

    /// q = g(x).
    pub fn eval(&self, x: &[f64], q: &mut [f64], scratch: &mut MapScratch) {
        self.distances_sq(x, &mut scratch.distances);
        self.weigh(&scratch.distances, &mut scratch.kernel);
        self.blend(x, &scratch.kernel, q);
    }

    fn blend(&self, x: &[f64], kernel: &Kernel, q: &mut [f64]) {
        match self.inputs {
            1 => self.blend_n::<1>(x, kernel, q),
            2 => self.blend_n::<2>(x, kernel, q),
            3 => self.blend_n::<3>(x, kernel, q),
            _ => self.blend_any(x, kernel, q),
        }
    }

    /// The blend for N inputs known at compile time, over the m outputs in SIMD lanes: each
    /// output's terms in the order of `blend_any`, so the two agree to the bit.
    fn blend_n<const N: usize>(&self, x: &[f64], kernel: &Kernel, q: &mut [f64]) {
        let m = self.outputs;
        let q = &mut q[..m];
        q.fill(0.0);
        let lanes = m - m % 4;
        for (&k, &b) in kernel.prototypes.iter().zip(&kernel.shares) {
            let dx = offset_from::<N>(x, &self.centres[k * N..(k + 1) * N]);
            let o = &self.offsets[k * m..(k + 1) * m];
            let w = &self.matrices[k * m * N..(k + 1) * m * N];
            let columns: [&[f64]; N] = std::array::from_fn(|j| &w[j * m..(j + 1) * m]);
            let bv = f64x4::splat(b);
            let dxv = dx.map(f64x4::splat);
            for i in (0..lanes).step_by(4) {
                let mut local = load(&o[i..]);
                for (column, dxj) in columns.iter().zip(dxv) {
                    local += load(&column[i..]) * dxj;
                }
                add_into(&mut q[i..], bv * local);
            }
            for i in lanes..m {
                let mut local = o[i];
                for (column, dxj) in columns.iter().zip(dx) {
                    local += column[i] * dxj;
                }
                q[i] += b * local;
            }
        }
    }

    fn blend_any(&self, x: &[f64], kernel: &Kernel, q: &mut [f64]) {
        let (n, m) = (self.inputs, self.outputs);
        q.fill(0.0);
        for (&k, &b) in kernel.prototypes.iter().zip(&kernel.shares) {
            let c = &self.centres[k * n..(k + 1) * n];
            let o = &self.offsets[k * m..(k + 1) * m];
            let w = &self.matrices[k * m * n..(k + 1) * m * n];
            for i in 0..m {
                let mut local = o[i];
                for j in 0..n {
                    local += w[j * m + i] * (x[j] - c[j]);
                }
                q[i] += b * local;
            }
        }
    }

    /// The nearest prototype to the point of `distances_sq` and its squared distance.
    fn nearest(distances_sq: &[f64]) -> (usize, f64) {
        distances_sq
            .iter()
            .copied()
            .enumerate()
            .fold((0, f64::INFINITY), |best, this| {
                if this.1 < best.1 { this } else { best }
            })
    }

    /// Adds a prototype at `x` if `x` is farther than the radius from every one: its offset
    /// g(x), its matrix the nearest prototype's. Whether one was added.
    pub fn grow(&mut self, x: &[f64], scratch: &mut MapScratch) -> bool {
        self.distances_sq(x, &mut scratch.distances);
        self.grow_from_distances(x, scratch)
    }

    /// `grow` with `scratch.distances` already x's; keeps them x's, the new prototype's too.
    fn grow_from_distances(&mut self, x: &[f64], scratch: &mut MapScratch) -> bool {
        let (n, m) = (self.inputs, self.outputs);
        let (nearest, d2) = Self::nearest(&scratch.distances);
        if d2 <= self.radius_m * self.radius_m {
            return false;
        }
        self.weigh(&scratch.distances, &mut scratch.kernel);
        let mut offset = vec![0.0; m];
        self.blend(x, &scratch.kernel, &mut offset);
        self.centres.extend_from_slice(x);
        self.offsets.extend_from_slice(&offset);
        self.matrices
            .extend_from_within(nearest * m * n..(nearest + 1) * m * n);
        scratch.distances.push(0.0);
        true
    }

    /// `grow`, then `learn`, sharing the distances to x. Whether a prototype was added.
    pub fn grow_and_learn(
        &mut self,
        x: &[f64],
        q: &[f64],
        rate: f64,
        scratch: &mut MapScratch,
    ) -> bool {
        self.distances_sq(x, &mut scratch.distances);
        let grown = self.grow_from_distances(x, scratch);
        self.learn_from_distances(x, q, rate, scratch);
        grown
    }

    /// One gradient step of rate `rate` (η·w) on ½‖q − g(x)‖² for every prototype with a
    /// noticeable responsibility: o_k += rate·b_k·e, W_k += rate·b_k·e·(x − c_k)ᵀ.
    pub fn learn(&mut self, x: &[f64], q: &[f64], rate: f64, scratch: &mut MapScratch) {
        self.distances_sq(x, &mut scratch.distances);
        self.learn_from_distances(x, q, rate, scratch);
    }

    fn learn_from_distances(&mut self, x: &[f64], q: &[f64], rate: f64, scratch: &mut MapScratch) {
        self.weigh(&scratch.distances, &mut scratch.kernel);
        scratch.estimate.resize(self.outputs, 0.0);
        self.blend(x, &scratch.kernel, &mut scratch.estimate);
        for (g, q) in scratch.estimate.iter_mut().zip(q) {
            *g = q - *g;
        }
        let errors = &scratch.estimate;
        match self.inputs {
            1 => self.update_n::<1>(x, rate, &scratch.kernel, errors),
            2 => self.update_n::<2>(x, rate, &scratch.kernel, errors),
            3 => self.update_n::<3>(x, rate, &scratch.kernel, errors),
            _ => self.update_any(x, rate, &scratch.kernel, errors),
        }
    }

    /// The update for N inputs known at compile time, over the m outputs in SIMD lanes, to
    /// the bit `update_any`; `errors` is q − g(x).
    fn update_n<const N: usize>(&mut self, x: &[f64], rate: f64, kernel: &Kernel, errors: &[f64]) {
        let m = self.outputs;
        let largest = kernel.shares.iter().copied().fold(0.0, f64::max);
        let (error_lanes, error_tail) = errors.split_at(m - m % 4);
        for (&k, &b) in kernel.prototypes.iter().zip(&kernel.shares) {
            if b < NOTICEABLE * largest {
                continue;
            }
            let step = rate * b;
            let stepv = f64x4::splat(step);
            let dx = offset_from::<N>(x, &self.centres[k * N..(k + 1) * N]);
            let o = &mut self.offsets[k * m..(k + 1) * m];
            let (o_lanes, o_tail) = o.split_at_mut(error_lanes.len());
            for (o, e) in o_lanes.chunks_exact_mut(4).zip(error_lanes.chunks_exact(4)) {
                add_into(o, stepv * load(e));
            }
            for (o, e) in o_tail.iter_mut().zip(error_tail) {
                *o += step * e;
            }
            let w = &mut self.matrices[k * m * N..(k + 1) * m * N];
            for (column, dxj) in w.chunks_exact_mut(m).zip(dx) {
                let (w_lanes, w_tail) = column.split_at_mut(error_lanes.len());
                let dxv = f64x4::splat(dxj);
                for (w, e) in w_lanes.chunks_exact_mut(4).zip(error_lanes.chunks_exact(4)) {
                    add_into(w, stepv * load(e) * dxv);
                }
                for (w, e) in w_tail.iter_mut().zip(error_tail) {
                    *w += step * e * dxj;
                }
            }
        }
    }

    fn update_any(&mut self, x: &[f64], rate: f64, kernel: &Kernel, errors: &[f64]) {
        let (n, m) = (self.inputs, self.outputs);
        let largest = kernel.shares.iter().copied().fold(0.0, f64::max);
        for (&k, &b) in kernel.prototypes.iter().zip(&kernel.shares) {
            if b < NOTICEABLE * largest {
                continue;
            }
            let step = rate * b;
            let c = &self.centres[k * n..(k + 1) * n];
            let o = &mut self.offsets[k * m..(k + 1) * m];
            let w = &mut self.matrices[k * m * n..(k + 1) * m * n];
            for i in 0..m {
                let e = step * errors[i];
                o[i] += e;
                for j in 0..n {
                    w[j * m + i] += e * (x[j] - c[j]);
                }
            }
        }
    }
}

/// Four values from the start of `v`.
#[inline(always)]
fn load(v: &[f64]) -> f64x4 {
    let four: [f64; 4] = v[..4].try_into().unwrap_or_default();
    f64x4::new(four)
}

/// Adds four values to the start of `v`.
#[inline(always)]
fn add_into(v: &mut [f64], lanes: f64x4) {
    let sum = load(v) + lanes;
    v[..4].copy_from_slice(&sum.to_array());
}

/// x − c for N coordinates.
fn offset_from<const N: usize>(x: &[f64], c: &[f64]) -> [f64; N] {
    std::array::from_fn(|j| x[j] - c[j])
}

impl crate::engine::InverseEstimate for LocalLinearMap {
    fn inputs(&self) -> usize {
        self.inputs
    }

    fn joints(&self) -> usize {
        self.outputs
    }

    fn estimate(&self, target: &[f64], _scratch: &mut Vec<f64>, q: &mut [f64]) {
        self.eval(target, q, &mut MapScratch::default());
    }

    fn is_finite(&self) -> bool {
        self.offsets
            .iter()
            .chain(&self.matrices)
            .all(|v| v.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_prototype_answers_its_offset_and_learns_a_line() {
        let mut map = LocalLinearMap::new(&[0.5], &[0.2, -0.1], 0.1);
        let mut scratch = MapScratch::default();
        let mut q = [0.0; 2];
        map.eval(&[0.9], &mut q, &mut scratch);
        assert_eq!(q, [0.2, -0.1], "W = 0: the offset everywhere");
        // q = (x, −x) near the centre: the offset and the matrix learn it.
        for t in 0..2000 {
            let x = 0.45 + 0.1 * ((t % 11) as f64 / 10.0);
            map.learn(&[x], &[x, -x], 0.5, &mut scratch);
        }
        map.eval(&[0.52], &mut q, &mut scratch);
        assert!(
            (q[0] - 0.52).abs() < 1e-3 && (q[1] + 0.52).abs() < 1e-3,
            "{q:?}"
        );
    }

    #[test]
    fn prototypes_grow_where_no_one_is_near_and_blend_to_one() {
        let mut map = LocalLinearMap::new(&[0.0, 0.0], &[1.0], 0.1);
        let mut scratch = MapScratch::default();
        assert!(!map.grow(&[0.05, 0.05], &mut scratch), "within the radius");
        assert!(map.grow(&[0.3, 0.0], &mut scratch));
        assert_eq!(map.prototypes(), 2);
        // The new prototype's offset is g there, so the map is unchanged at first.
        let mut q = [0.0];
        map.eval(&[0.3, 0.0], &mut q, &mut scratch);
        assert!((q[0] - 1.0).abs() < 1e-12, "{q:?}");
        map.distances_sq(&[5.0, 5.0], &mut scratch.distances);
        map.weigh(&scratch.distances, &mut scratch.kernel);
        let sum: f64 = scratch.kernel.shares.iter().sum();
        assert!((sum - 1.0).abs() < 1e-12, "far from both, still a blend");
    }

    #[test]
    fn the_lane_blend_and_update_equal_the_plain_ones_to_the_bit() {
        let mut map = LocalLinearMap::new(&[0.0, 0.0], &[0.1, 0.2, 0.3, 0.4, 0.5], 0.1);
        let mut scratch = MapScratch::default();
        for t in 0..400 {
            let a = t as f64 * 0.37;
            let x = [0.3 * a.cos(), 0.3 * a.sin()];
            let q = [x[0], x[1], x[0] * x[1], -x[0], 0.5];
            map.grow_and_learn(&x, &q, 0.5, &mut scratch);
        }
        assert!(map.prototypes() > 5, "{}", map.prototypes());
        let x = [0.11, -0.07];
        let mut plain_distances = Vec::new();
        map.distances_sq_any(&x, &mut plain_distances);
        map.distances_sq(&x, &mut scratch.distances);
        assert_eq!(scratch.distances, plain_distances);
        map.weigh(&scratch.distances, &mut scratch.kernel);
        assert!(scratch.kernel.prototypes.len() > 1);
        let (mut lanes, mut plain) = ([0.0; 5], [0.0; 5]);
        map.blend_n::<2>(&x, &scratch.kernel, &mut lanes);
        map.blend_any(&x, &scratch.kernel, &mut plain);
        assert_eq!(lanes, plain);
        let mut other = map.clone();
        let errors = [0.3, 0.1, 0.0, -0.2, 0.4];
        map.update_n::<2>(&x, 0.5, &scratch.kernel, &errors);
        other.update_any(&x, 0.5, &scratch.kernel, &errors);
        assert_eq!(map, other);
    }

    #[test]
    fn parameters_list_each_matrix_row_by_row() {
        let mut map = LocalLinearMap::new(&[0.0, 0.0], &[0.0, 0.0, 0.0], 0.1);
        map.matrices = vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        assert_eq!(&map.parameters()[5..], &[1.0, 4.0, 2.0, 5.0, 3.0, 6.0]);
        assert_eq!(map.matrix_entry(0, 0, 1), 4.0);
    }

    #[test]
    fn a_map_rebuilt_from_its_parameters_is_the_same_map() {
        let mut map = LocalLinearMap::new(&[0.0, 0.0], &[0.1, 0.2, 0.3], 0.1);
        let mut scratch = MapScratch::default();
        for t in 0..200 {
            let a = t as f64 * 0.37;
            let x = [0.3 * a.cos(), 0.3 * a.sin()];
            map.grow_and_learn(&x, &[x[0], x[1], x[0] * x[1]], 0.5, &mut scratch);
        }
        let parameters = map.parameters();
        let rebuilt = LocalLinearMap::from_parameters(2, 3, 0.1, &parameters);
        assert_eq!(rebuilt.as_ref(), Some(&map));
        assert!(LocalLinearMap::from_parameters(2, 3, 0.1, &parameters[1..]).is_none());
        assert!(LocalLinearMap::from_parameters(2, 3, 0.1, &[]).is_none());
    }
}
