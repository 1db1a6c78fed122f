//! The learning loop: how a learner gathers samples and learns from them, a round at a time.
//!
//! A round of the paper's batch goal babbling is an epoch: Algorithm 1's inner loop, then one
//! update of the inverse estimate. It has two implementations that compute the same thing, the
//! reference (the definition, [`super::reference`]) and the lanes (the fast path,
//! `engine/lanes/`); [`EngineKind`] chooses. Another loop, such as learning from every
//! movement rather than from every epoch, is one more implementation and one more arm in
//! [`new_loop`].

use rand_chacha::ChaCha8Rng;

use super::engine_kind::EngineKind;
use super::epoch_setup::EpochSetup;
use super::reference;
use super::samples::EpochSamples;
use crate::engine::lanes::lanes_epoch::EpochWorkspace;
use crate::engine::learn::model::solver::{GradientStep, WeightedStats};
use crate::engine::{InverseModel, LearnedModel, SolverKind};

/// How a round's samples update the model: the solver, and the gradient solver's step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UpdateRule {
    /// The solver that reduces the weighted command error (eq. 14).
    pub solver: SolverKind,
    /// The gradient solver's learning rate and scale.
    pub step: GradientStep,
}

/// One way of learning: explore, weight, update.
pub trait LearningLoop: std::fmt::Debug + Send {
    /// One round: explores as `setup` says, drawing from `rng`, and updates `model`.
    fn learn(
        &mut self,
        setup: &EpochSetup,
        model: &mut LearnedModel,
        rng: &mut ChaCha8Rng,
        update: UpdateRule,
    );

    /// The latest round's samples (none before the first, or once discarded).
    fn samples(&self) -> &EpochSamples;

    /// How many samples the latest round learned from, zero-weight ones included.
    fn samples_per_round(&self) -> usize;

    /// Keeps no samples from now on, for a learner nobody watches; it learns the same bits.
    fn discard_samples(&mut self);
}

/// The loop for `engine`, sized for `model`'s n inputs and m joints.
pub fn new_loop(engine: EngineKind, model: &LearnedModel) -> Box<dyn LearningLoop> {
    match engine {
        EngineKind::Lanes => Box::new(LanesEpoch::new(polynomial(model))),
        EngineKind::Reference => Box::new(ReferenceEpoch::default()),
    }
}

/// Why a batch epoch can assume a polynomial: it fits M by the statistics of eq. (14), and the
/// config layer builds a batch learner only with a model that has an M.
const BATCH_LEARNS_A_POLYNOMIAL: &str = "a batch epoch learns a polynomial model (eq. 14)";

fn polynomial(model: &LearnedModel) -> &InverseModel {
    model.polynomial().expect(BATCH_LEARNS_A_POLYNOMIAL)
}

fn polynomial_mut(model: &mut LearnedModel) -> &mut InverseModel {
    model.polynomial_mut().expect(BATCH_LEARNS_A_POLYNOMIAL)
}

/// The batch epoch on the SIMD lanes: its samples summed as they are made.
#[derive(Clone, Debug)]
struct LanesEpoch {
    workspace: EpochWorkspace,
    stats: WeightedStats,
}

impl LanesEpoch {
    fn new(model: &InverseModel) -> Self {
        let (inputs, joints) = (model.features().inputs(), model.joints());
        Self {
            workspace: EpochWorkspace::new(inputs, joints, model.features().len()),
            stats: WeightedStats::new(model.features(), joints),
        }
    }
}

impl LearningLoop for LanesEpoch {
    fn learn(
        &mut self,
        setup: &EpochSetup,
        model: &mut LearnedModel,
        rng: &mut ChaCha8Rng,
        update: UpdateRule,
    ) {
        let model = polynomial_mut(model);
        self.workspace.explore(setup, model, rng, &mut self.stats);
        self.stats.update(model, update.solver, update.step);
    }

    fn samples(&self) -> &EpochSamples {
        self.workspace.samples()
    }

    fn samples_per_round(&self) -> usize {
        self.stats.samples()
    }

    fn discard_samples(&mut self) {
        self.workspace.discard_samples();
    }
}

/// The batch epoch as the reference defines it, one sample at a time.
#[derive(Clone, Debug, Default)]
struct ReferenceEpoch {
    samples: EpochSamples,
    samples_made: usize,
    discarding: bool,
}

impl LearningLoop for ReferenceEpoch {
    fn learn(
        &mut self,
        setup: &EpochSetup,
        model: &mut LearnedModel,
        rng: &mut ChaCha8Rng,
        update: UpdateRule,
    ) {
        let samples = reference::epoch(
            setup,
            polynomial_mut(model),
            rng,
            update.solver,
            update.step,
        );
        self.samples_made = samples.len();
        if !self.discarding {
            self.samples = samples;
        }
    }

    fn samples(&self) -> &EpochSamples {
        &self.samples
    }

    fn samples_per_round(&self) -> usize {
        self.samples_made
    }

    fn discard_samples(&mut self) {
        self.discarding = true;
        self.samples = EpochSamples::default();
    }
}
