//! The inverse model a learner learns, of whichever kind: the one value a learner, its
//! snapshots and its saved state hold.
//!
//! The paper's model is a polynomial, g(x) = M·Φ(x) (eq. 15, [`InverseModel`]); online goal
//! babbling's is a local linear map ([`LocalLinearMap`]). Another kind is one more file with
//! its own type, implementing [`InverseEstimate`], and one more variant here with its arm in
//! each method. Everything that only asks for
//! g(x*) (the performance error, the reached grid, postures) goes through
//! [`InverseEstimate`]; what learns the model asks for the kind it learns: the batch epoch of
//! Algorithm 1 fits M by the statistics of eq. (14), so it asks for
//! [`LearnedModel::polynomial_mut`].

use crate::engine::learn::model::inverse::InverseModel;
use crate::engine::learn::model::inverse_estimate::InverseEstimate;
use crate::engine::learn::online::local_linear_map::LocalLinearMap;
use std::borrow::Cow;

/// The inverse estimate g: X → Q a learner has learned so far.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum LearnedModel {
    /// g(x) = M·Φ(x), polynomial features of the (conditioned) inputs (eq. 15).
    Polynomial(InverseModel),
    /// Local linear models blended by Gaussian responsibilities (online goal babbling).
    Llm(LocalLinearMap),
}

impl LearnedModel {
    /// The kind's name, as a config and a model file write it.
    pub fn kind(&self) -> &'static str {
        match self {
            LearnedModel::Polynomial(_) => "polynomial",
            LearnedModel::Llm(_) => "llm",
        }
    }

    /// Every learned parameter, in the kind's own order (M row by row for the polynomial; the
    /// centres, offsets and matrices for the local linear map): what a saved state holds to
    /// restore the model bit for bit.
    pub fn parameters(&self) -> Cow<'_, [f64]> {
        match self {
            LearnedModel::Polynomial(model) => Cow::Borrowed(model.weights()),
            LearnedModel::Llm(map) => Cow::Owned(map.parameters()),
        }
    }

    /// Sets every learned parameter from `parameters` (as [`LearnedModel::parameters`] gives
    /// them). False, changing nothing, when they are not this model's size (for the local
    /// linear map, a whole number of its prototypes, however many).
    pub fn restore(&mut self, parameters: &[f64]) -> bool {
        match self {
            LearnedModel::Polynomial(model) => {
                let weights = model.weights_mut();
                if weights.len() != parameters.len() {
                    return false;
                }
                weights.copy_from_slice(parameters);
                true
            }
            LearnedModel::Llm(map) => {
                let (n, m, r) = (map.inputs(), map.outputs(), map.radius_m());
                match LocalLinearMap::from_parameters(n, m, r, parameters) {
                    Some(restored) => {
                        *map = restored;
                        true
                    }
                    None => false,
                }
            }
        }
    }

    /// The local linear map, if this model is one.
    pub fn llm(&self) -> Option<&LocalLinearMap> {
        match self {
            LearnedModel::Llm(map) => Some(map),
            LearnedModel::Polynomial(_) => None,
        }
    }

    /// The polynomial, if this model is one.
    pub fn polynomial(&self) -> Option<&InverseModel> {
        match self {
            LearnedModel::Polynomial(model) => Some(model),
            LearnedModel::Llm(_) => None,
        }
    }

    /// The polynomial to learn, if this model is one.
    pub fn polynomial_mut(&mut self) -> Option<&mut InverseModel> {
        match self {
            LearnedModel::Polynomial(model) => Some(model),
            LearnedModel::Llm(_) => None,
        }
    }

    fn estimate_of(&self) -> &dyn InverseEstimate {
        match self {
            LearnedModel::Polynomial(model) => model,
            LearnedModel::Llm(map) => map,
        }
    }
}

impl From<InverseModel> for LearnedModel {
    fn from(model: InverseModel) -> Self {
        LearnedModel::Polynomial(model)
    }
}

impl InverseEstimate for LearnedModel {
    fn inputs(&self) -> usize {
        self.estimate_of().inputs()
    }

    fn joints(&self) -> usize {
        self.estimate_of().joints()
    }

    fn estimate(&self, target: &[f64], scratch: &mut Vec<f64>, q: &mut [f64]) {
        self.estimate_of().estimate(target, scratch, q)
    }

    fn is_finite(&self) -> bool {
        self.estimate_of().is_finite()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::learn::model::features::PolynomialFeatures;

    #[test]
    fn restores_its_own_size_only_and_answers_as_its_kind() {
        let polynomial = InverseModel::at_home(PolynomialFeatures::new(1, 2), &[0.1, -0.2]);
        let mut model = LearnedModel::from(polynomial.clone());
        assert_eq!(model.kind(), "polynomial");
        assert_eq!(&*model.parameters(), polynomial.weights());
        let changed: Vec<f64> = (0..polynomial.weights().len()).map(|k| k as f64).collect();
        assert!(!model.restore(&changed[1..]), "one parameter short");
        assert_eq!(
            &*model.parameters(),
            polynomial.weights(),
            "nothing changed"
        );
        assert!(model.restore(&changed));
        assert_eq!(&*model.parameters(), &changed[..]);
        let (mut scratch, mut q) = (Vec::new(), [0.0; 2]);
        model.estimate(&[0.5], &mut scratch, &mut q);
        let mut expected = [0.0; 2];
        let polynomial = model.polynomial().expect("a polynomial");
        polynomial.eval(&[0.5], &mut [0.0; 3], &mut expected);
        assert_eq!(q, expected);
        assert_eq!((model.inputs(), model.joints()), (1, 2));
    }
}
