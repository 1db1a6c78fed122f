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

/// Responsibilities below this share of the largest are left out of an update: they would
/// change nothing measurable, and skipping them keeps a step local.
const NOTICEABLE: f64 = 1e-3;

/// Responsibilities whose exponent relative to the nearest prototype's is below this are 0.
const FAR_EXPONENT: f64 = -40.0;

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
    /// W_k, m × n row-major per prototype.
    matrices: Vec<f64>,
}

/// Working memory for evaluating and updating a map, reused from sample to sample.
#[derive(Clone, Debug, Default)]
pub struct MapScratch {
    responsibilities: Vec<f64>,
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

    /// Every learned parameter: the centres, then the offsets, then the matrices.
    pub fn parameters(&self) -> Vec<f64> {
        let mut all = self.centres.clone();
        all.extend_from_slice(&self.offsets);
        all.extend_from_slice(&self.matrices);
        all
    }

    /// Squared distance from x to prototype k.
    fn distance_sq(&self, k: usize, x: &[f64]) -> f64 {
        let c = &self.centres[k * self.inputs..(k + 1) * self.inputs];
        c.iter().zip(x).map(|(c, x)| (x - c) * (x - c)).sum()
    }

    /// The normalised responsibilities b_k(x) into `out` (one per prototype). Computed
    /// relative to the nearest prototype, so that a point far from all of them still has
    /// responsibilities that sum to 1; one below e^−40 of the nearest's (a share under 1e-17)
    /// is 0, which spares the exponentials of the far prototypes.
    fn responsibilities(&self, x: &[f64], out: &mut Vec<f64>) {
        let count = self.prototypes();
        out.clear();
        out.extend((0..count).map(|k| self.distance_sq(k, x)));
        let nearest = out.iter().copied().fold(f64::INFINITY, f64::min);
        let scale = -0.5 / (self.radius_m * self.radius_m);
        let mut sum = 0.0;
        for d in out.iter_mut() {
            let exponent = (*d - nearest) * scale;
            *d = if exponent > FAR_EXPONENT {
                exponent.exp()
            } else {
                0.0
            };
            sum += *d;
        }
        for b in out.iter_mut() {
            *b /= sum;
        }
    }

    /// q = g(x); `responsibilities` is working memory.
    pub fn eval(&self, x: &[f64], q: &mut [f64], responsibilities: &mut Vec<f64>) {
        self.responsibilities(x, responsibilities);
        self.blend(x, responsibilities, q);
    }

    fn blend(&self, x: &[f64], responsibilities: &[f64], q: &mut [f64]) {
        let (n, m) = (self.inputs, self.outputs);
        q.fill(0.0);
        for (k, &b) in responsibilities.iter().enumerate() {
            if b == 0.0 {
                continue;
            }
            let c = &self.centres[k * n..(k + 1) * n];
            let o = &self.offsets[k * m..(k + 1) * m];
            let w = &self.matrices[k * m * n..(k + 1) * m * n];
            for i in 0..m {
                let mut local = o[i];
                for j in 0..n {
                    local += w[i * n + j] * (x[j] - c[j]);
                }
                q[i] += b * local;
            }
        }
    }

    /// Adds a prototype at `x` if `x` is farther than the radius from every one: its offset
    /// g(x), its matrix the nearest prototype's. Whether one was added.
    pub fn grow(&mut self, x: &[f64], scratch: &mut MapScratch) -> bool {
        let (n, m) = (self.inputs, self.outputs);
        let (nearest, d2) = (0..self.prototypes())
            .map(|k| (k, self.distance_sq(k, x)))
            .fold((0, f64::INFINITY), |best, this| {
                if this.1 < best.1 { this } else { best }
            });
        if d2 <= self.radius_m * self.radius_m {
            return false;
        }
        let mut offset = vec![0.0; m];
        self.eval(x, &mut offset, &mut scratch.responsibilities);
        let matrix = self.matrices[nearest * m * n..(nearest + 1) * m * n].to_vec();
        self.centres.extend_from_slice(x);
        self.offsets.extend_from_slice(&offset);
        self.matrices.extend_from_slice(&matrix);
        true
    }

    /// One gradient step of rate `rate` (η·w) on ½‖q − g(x)‖² for every prototype with a
    /// noticeable responsibility: o_k += rate·b_k·e, W_k += rate·b_k·e·(x − c_k)ᵀ.
    pub fn learn(&mut self, x: &[f64], q: &[f64], rate: f64, scratch: &mut MapScratch) {
        let (n, m) = (self.inputs, self.outputs);
        self.responsibilities(x, &mut scratch.responsibilities);
        scratch.estimate.resize(m, 0.0);
        let mut estimate = std::mem::take(&mut scratch.estimate);
        self.blend(x, &scratch.responsibilities, &mut estimate);
        let largest = scratch.responsibilities.iter().copied().fold(0.0, f64::max);
        for (k, &b) in scratch.responsibilities.iter().enumerate() {
            if b < NOTICEABLE * largest {
                continue;
            }
            let step = rate * b;
            let c = &self.centres[k * n..(k + 1) * n];
            let o = &mut self.offsets[k * m..(k + 1) * m];
            let w = &mut self.matrices[k * m * n..(k + 1) * m * n];
            for i in 0..m {
                let e = step * (q[i] - estimate[i]);
                o[i] += e;
                for j in 0..n {
                    w[i * n + j] += e * (x[j] - c[j]);
                }
            }
        }
        scratch.estimate = estimate;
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
        map.eval(&[0.9], &mut q, &mut scratch.responsibilities);
        assert_eq!(q, [0.2, -0.1], "W = 0: the offset everywhere");
        // q = (x, −x) near the centre: the offset and the matrix learn it.
        for t in 0..2000 {
            let x = 0.45 + 0.1 * ((t % 11) as f64 / 10.0);
            map.learn(&[x], &[x, -x], 0.5, &mut scratch);
        }
        map.eval(&[0.52], &mut q, &mut scratch.responsibilities);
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
        map.eval(&[0.3, 0.0], &mut q, &mut scratch.responsibilities);
        assert!((q[0] - 1.0).abs() < 1e-12, "{q:?}");
        map.responsibilities(&[5.0, 5.0], &mut scratch.responsibilities);
        let sum: f64 = scratch.responsibilities.iter().sum();
        assert!((sum - 1.0).abs() < 1e-12, "far from both, still a blend");
    }
}

impl crate::engine::InverseEstimate for LocalLinearMap {
    fn inputs(&self) -> usize {
        self.inputs
    }

    fn joints(&self) -> usize {
        self.outputs
    }

    fn estimate(&self, target: &[f64], scratch: &mut Vec<f64>, q: &mut [f64]) {
        self.eval(target, q, scratch);
    }

    fn is_finite(&self) -> bool {
        self.offsets
            .iter()
            .chain(&self.matrices)
            .all(|v| v.is_finite())
    }
}
