//! What an online learner learns, and its one step per sample.
//!
//! The local linear map grows where no prototype is near and moves its prototypes by a
//! gradient step (see `local_linear_map`). The polynomial g(x) = M·Φ(x) takes the same kind
//! of step on M, normalised by the features' length, M += η·w·(q − g(x))·Φᵀ/(ΦᵀΦ): the error
//! at x shrinks by the share η·w whatever the features' scale, which keeps a step of η ≤ 1
//! stable for any degree and conditioning.

use crate::engine::learn::model::conditioning::InputScaling;
use crate::engine::learn::model::features::PolynomialFeatures;
use crate::engine::learn::model::inverse::InverseModel;
use crate::engine::learn::model::learned_model::LearnedModel;
use crate::engine::learn::online::local_linear_map::{LocalLinearMap, MapScratch};

/// The inverse model an online learner learns.
#[derive(Clone, Debug, PartialEq)]
pub enum OnlineModel {
    /// A local linear map.
    Llm {
        /// The prototypes' radius, metres.
        radius_m: f64,
    },
    /// The polynomial M·Φ^P(x).
    Polynomial {
        /// P.
        degree: usize,
        /// The map applied to x before the features, if any.
        scaling: Option<InputScaling>,
    },
}

impl OnlineModel {
    /// The model before any sample: g(x) = q_home everywhere (one prototype at the home
    /// effector `home_x`, or M's constant term).
    pub fn at_home(&self, home_x: &[f64], home: &[f64]) -> LearnedModel {
        match self {
            OnlineModel::Llm { radius_m } => {
                LearnedModel::Llm(LocalLinearMap::new(home_x, home, *radius_m))
            }
            OnlineModel::Polynomial { degree, scaling } => {
                let features = PolynomialFeatures::new(home_x.len(), *degree);
                LearnedModel::Polynomial(
                    InverseModel::at_home(features, home).with_scaling(scaling.clone()),
                )
            }
        }
    }
}

/// Working memory of the online step, reused from sample to sample.
#[derive(Clone, Debug, Default)]
pub struct StepScratch {
    map: MapScratch,
    phi: Vec<f64>,
    estimate: Vec<f64>,
}

/// q = g(x).
pub fn estimate(model: &LearnedModel, x: &[f64], q: &mut [f64], scratch: &mut StepScratch) {
    match model {
        LearnedModel::Llm(map) => map.eval(x, q, &mut scratch.map),
        LearnedModel::Polynomial(polynomial) => {
            scratch.phi.resize(polynomial.features().len(), 0.0);
            polynomial.eval(x, &mut scratch.phi, q);
        }
    }
}

/// Learns the sample (x, q) with rate `rate` (η·w).
pub fn learn(model: &mut LearnedModel, x: &[f64], q: &[f64], rate: f64, scratch: &mut StepScratch) {
    match model {
        LearnedModel::Llm(map) => {
            map.grow_and_learn(x, q, rate, &mut scratch.map);
        }
        LearnedModel::Polynomial(polynomial) => {
            let p = polynomial.features().len();
            scratch.phi.resize(p, 0.0);
            scratch.estimate.resize(q.len(), 0.0);
            polynomial.eval(x, &mut scratch.phi, &mut scratch.estimate);
            let length_sq: f64 = scratch.phi.iter().map(|f| f * f).sum();
            if length_sq <= 0.0 {
                return;
            }
            let share = rate / length_sq;
            let phi = &scratch.phi;
            for ((row, g), q) in polynomial
                .weights_mut()
                .chunks_exact_mut(p)
                .zip(&scratch.estimate)
                .zip(q)
            {
                let step = share * (q - g);
                for (w, f) in row.iter_mut().zip(phi) {
                    *w += step * f;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_polynomial_step_of_rate_one_answers_the_sample_exactly() {
        let model = OnlineModel::Polynomial {
            degree: 2,
            scaling: None,
        };
        let mut g = model.at_home(&[0.1, 0.2], &[0.3, -0.4, 0.5]);
        let mut scratch = StepScratch::default();
        let mut q = [0.0; 3];
        estimate(&g, &[0.7, -0.2], &mut q, &mut scratch);
        assert_eq!(q, [0.3, -0.4, 0.5], "at home everywhere");
        learn(&mut g, &[0.7, -0.2], &[1.0, 2.0, 3.0], 1.0, &mut scratch);
        estimate(&g, &[0.7, -0.2], &mut q, &mut scratch);
        for (got, want) in q.iter().zip([1.0, 2.0, 3.0]) {
            assert!((got - want).abs() < 1e-12, "{q:?}");
        }
        learn(&mut g, &[0.1, 0.1], &[0.0; 3], 0.5, &mut scratch);
        let before = q;
        estimate(&g, &[0.1, 0.1], &mut q, &mut scratch);
        assert!(q.iter().zip(before).any(|(a, b)| a != &b), "it learned");
    }

    #[test]
    fn the_map_starts_with_one_prototype_at_home() {
        let g = OnlineModel::Llm { radius_m: 0.1 }.at_home(&[0.1, 0.2], &[0.3, -0.4]);
        let map = g.llm().expect("a map");
        assert_eq!((map.prototypes(), map.centres()), (1, &[0.1, 0.2][..]));
        assert_eq!(map.offsets(), &[0.3, -0.4]);
    }
}
