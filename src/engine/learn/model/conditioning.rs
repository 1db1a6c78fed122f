//! Conditioning of the model's inputs: the features Φ are computed on x centred on X* and
//! scaled by twice its half-widths, x̃ = (x − c)/(2h), instead of on x itself.
//!
//! A target set far from the root (the humanoid's cube is 45 cm away and 20 cm wide) makes the
//! raw monomials nearly collinear: the weighted Gram matrix of eq. (14) then has a condition
//! number in the millions, and a gradient step that is stable for its largest eigenvalue crawls
//! along the smallest. On x̃ every monomial ranges over about [−½, ½]^P on X*. The model is the
//! same family of polynomials either way (an affine change of the input is a linear change of
//! M), so this changes how fast the solvers get there, not what they can reach.

use serde::Serialize;
use wide::f64x4;

/// What the polynomial features are computed on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum InputConditioning {
    /// Φ(x): the raw coordinates, as for the planar figures.
    #[default]
    Raw,
    /// Φ((x − c)/(2h)), with c the centre and h the half-widths of X*'s bounding box.
    Targets,
}

impl InputConditioning {
    /// The conditioning's name as configs write it: "raw" or "targets".
    pub fn name(self) -> &'static str {
        match self {
            InputConditioning::Raw => "raw",
            InputConditioning::Targets => "targets",
        }
    }
}

/// How many of X*'s half-widths x̃ = ±1 lies from the centre. Exploration carries the observed
/// effector up to about three half-widths out (the humanoid at R = 0.2), and a sample's
/// monomials grow as |x̃|^P: at a span of 1 those few samples dominate the weighted Gram
/// matrix, the gradient step has to shrink for them and P = 5 crawls (2.7 cm after 3000
/// epochs); at 3 the terms of degree P hardly vary on X* itself (0.7 cm); 2 keeps X* at
/// |x̃| ≤ ½ and nearly every sample at |x̃| ≤ 1.5 (0.4 cm).
pub const TARGET_SPAN: f64 = 2.0;

/// The affine map x ↦ (x − c)/(TARGET_SPAN·h), up to three inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct InputScaling {
    centre: [f64; 3],
    inv_half: [f64; 3],
    inputs: usize,
}

impl InputScaling {
    /// Centred on the box `bounds` (min, max per input) and scaled by `TARGET_SPAN` times its
    /// half-widths; an axis of zero width is only centred.
    pub fn from_bounds(bounds: &[(f64, f64)]) -> Self {
        let (mut centre, mut inv_half) = ([0.0; 3], [1.0; 3]);
        for (k, &(lo, hi)) in bounds.iter().enumerate().take(3) {
            centre[k] = 0.5 * (lo + hi);
            let half = 0.5 * (hi - lo) * TARGET_SPAN;
            inv_half[k] = if half > 0.0 { 1.0 / half } else { 1.0 };
        }
        Self {
            centre,
            inv_half,
            inputs: bounds.len().min(3),
        }
    }

    /// The map x ↦ (x − centre)·scale for the given centre and scale per input (at most three),
    /// as a model file writes them.
    pub fn from_parts(centre: &[f64], scale: &[f64]) -> Self {
        let (mut c, mut s) = ([0.0; 3], [1.0; 3]);
        let inputs = centre.len().min(scale.len()).min(3);
        c[..inputs].copy_from_slice(&centre[..inputs]);
        s[..inputs].copy_from_slice(&scale[..inputs]);
        Self {
            centre: c,
            inv_half: s,
            inputs,
        }
    }

    pub fn inputs(&self) -> usize {
        self.inputs
    }

    /// c, per input.
    pub fn centre(&self) -> &[f64] {
        &self.centre[..self.inputs]
    }

    /// 1/(TARGET_SPAN·h), the factor x − c is multiplied by, per input.
    pub fn inverse_half_widths(&self) -> &[f64] {
        &self.inv_half[..self.inputs]
    }

    /// x̃ for one input row.
    #[inline]
    pub fn apply(&self, x: &[f64], out: &mut [f64]) {
        for k in 0..self.inputs {
            out[k] = (x[k] - self.centre[k]) * self.inv_half[k];
        }
    }

    /// x̃_k for four values of input k, one per lane.
    #[inline(always)]
    pub fn apply_lanes(&self, k: usize, x: f64x4) -> f64x4 {
        (x - f64x4::splat(self.centre[k])) * f64x4::splat(self.inv_half[k])
    }

    /// x̃ for rows of `inputs` values, into `out` (resized).
    pub fn apply_rows(&self, x: &[f64], out: &mut Vec<f64>) {
        out.resize(x.len(), 0.0);
        for (row, scaled) in x
            .chunks_exact(self.inputs)
            .zip(out.chunks_exact_mut(self.inputs))
        {
            self.apply(row, scaled);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_maps_onto_the_unit_box() {
        let s = InputScaling::from_bounds(&[(0.35, 0.55), (-0.4, -0.2), (0.2, 0.4)]);
        let mut out = [0.0; 3];
        s.apply(&[0.35, -0.2, 0.3], &mut out);
        for (a, b) in out.iter().zip([-0.5, 0.5, 0.0]) {
            assert!((a - b).abs() < 1e-12, "{out:?}");
        }
        let mut rows = Vec::new();
        s.apply_rows(&[0.55, -0.4, 0.4, 0.45, -0.3, 0.2], &mut rows);
        assert!((rows[0] - 0.5).abs() < 1e-12 && (rows[5] + 0.5).abs() < 1e-12);
    }

    #[test]
    fn flat_axis_is_only_centred() {
        let s = InputScaling::from_bounds(&[(0.5, 0.5)]);
        let mut out = [0.0];
        s.apply(&[0.75], &mut out);
        assert_eq!(out, [0.25]);
    }
}
