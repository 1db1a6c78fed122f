//! Batch goal babbling (Algorithm 1) by ask and tell: the learner asks for one epoch's
//! commands, every one at once (its paths are open-loop), is told what each reached, and
//! learns the epoch as the reference epoch defines it (`engine::learn::reference`).

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::checks;
use super::error::AskTellError;
use super::evaluation;
use super::joints::{JointUnits, Joints};
use crate::engine::learn::exploration_range::space_ranges;
use crate::engine::learn::learner::{InitialModel, initial_model};
use crate::engine::learn::model::solver::GradientStep;
use crate::engine::learn::reference;
use crate::engine::{
    EpochSamples, EpochSetup, InverseModel, JointSpace, LearnedModel, LearnerState, Observation,
    PerformanceError, SensoryNoise, SolverKind, Strategy, TargetSet, VariationAmplitude, Weighting,
};
use crate::experiment::Config;

/// The config's keys an epoch learns by.
#[derive(Clone, Debug)]
struct LearningKeys {
    observation: Observation,
    strategy: Strategy,
    solver: SolverKind,
    step: GradientStep,
    targets: TargetSet,
    amplitude: VariationAmplitude,
    variations: usize,
    weighting: Weighting,
    noise: SensoryNoise,
}

/// What the learner is waiting to be told.
#[derive(Clone, Debug)]
enum Asked {
    /// The epoch's samples, their commands planned, what they reached still to come; with the
    /// stream's position before they were planned.
    Epoch(EpochSamples, u128),
    /// What g(X*) reaches.
    Evaluation,
}

/// A batch goal-babbling learner driven by ask and tell: [`BatchAskTell::ask`] gives the
/// postures of one epoch, [`BatchAskTell::tell`] takes what the robot reached at each.
///
/// Postures are in the robot's units (see [`Joints`]), rows of m, row-major; reached points
/// are rows of n effector coordinates in metres, the config's observed coordinates (its
/// `observe` key, or its task's default), in the order the postures were asked.
pub struct BatchAskTell {
    keys: LearningKeys,
    units: JointUnits,
    n: usize,
    bounds: Vec<(f64, f64)>,
    ranges: Vec<f64>,
    evaluation_points: Vec<f64>,
    model: InverseModel,
    rng: ChaCha8Rng,
    epoch: u64,
    diverged_at: Option<u64>,
    asked: Option<Asked>,
    samples: EpochSamples,
}

impl BatchAskTell {
    /// A fresh learner for `joints`, learning by `config`'s keys (its robot keys aside), trial
    /// `trial` of a run seeded with `seed`: the same stream a `Learner` of that seed and trial
    /// draws from.
    pub fn new(
        config: &Config,
        joints: &Joints,
        seed: u64,
        trial: u64,
    ) -> Result<Self, AskTellError> {
        let units = JointUnits::new(joints)?;
        let params = config.learner_params();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(trial);
        let n = params.observation.dims();
        let evaluation_points = params.targets.evaluation_points();
        let model = initial_model(
            InitialModel {
                inputs: n,
                degree: params.degree,
                conditioning: params.conditioning,
                targets: &params.targets,
                evaluation_points: &evaluation_points,
                home: &units.home,
            },
            &mut rng,
        );
        Ok(Self {
            n,
            bounds: params.targets.bounds(),
            ranges: space_ranges(params.range, params.range_unit, &units.space),
            evaluation_points,
            model,
            rng,
            epoch: 0,
            diverged_at: None,
            asked: None,
            samples: EpochSamples::default(),
            units,
            keys: LearningKeys {
                observation: params.observation,
                strategy: params.strategy,
                solver: params.solver,
                step: GradientStep {
                    learning_rate: params.learning_rate,
                    scale: params.gradient_scale,
                },
                targets: params.targets,
                amplitude: params.variation_amplitude,
                variations: params.variations,
                weighting: params.weighting,
                noise: params.noise,
            },
        })
    }

    /// The learner of `config`, `joints`, `seed` and `trial` as it was in `state`: it asks
    /// what the uninterrupted learner asks, bit for bit.
    pub fn resume(
        config: &Config,
        joints: &Joints,
        seed: u64,
        trial: u64,
        state: &LearnerState,
    ) -> Result<Self, AskTellError> {
        let mut learner = Self::new(config, joints, seed, trial)?;
        let weights = learner.model.weights_mut();
        if weights.len() != state.parameters.len() {
            return Err(AskTellError::StateMismatch {
                expected: weights.len(),
                got: state.parameters.len(),
            });
        }
        weights.copy_from_slice(&state.parameters);
        learner.rng.set_word_pos(state.stream_position);
        learner.epoch = state.epoch;
        learner.diverged_at = state.diverged_at;
        Ok(learner)
    }

    /// m, the joints of each posture.
    pub fn joints(&self) -> usize {
        self.units.joints()
    }

    /// n, the coordinates of each reached point.
    pub fn dims(&self) -> usize {
        self.n
    }

    /// The next epoch's postures, rows of m in the robot's units: execute them all (in any
    /// order) and tell what each reached with [`BatchAskTell::tell`].
    pub fn ask(&mut self) -> Result<Vec<f64>, AskTellError> {
        self.check_can_ask()?;
        let stream_position = self.rng.get_word_pos();
        let setup = epoch_setup(&self.keys, &self.units, &self.bounds, &self.ranges);
        let samples = reference::plan(&setup, &self.model, &mut self.rng);
        let postures = self.units.to_robot(&samples.commands);
        self.asked = Some(Asked::Epoch(samples, stream_position));
        Ok(postures)
    }

    /// What each of the asked postures reached, rows of n in the order asked: learns the
    /// epoch (weights eqs. 9–11, the update of eq. 14, sensory noise if configured).
    pub fn tell(&mut self, reached: &[f64]) -> Result<(), AskTellError> {
        let Some(Asked::Epoch(samples, _)) = &self.asked else {
            return Err(AskTellError::NotAsked {
                expected: "an epoch's postures",
            });
        };
        checks::rows("the reached points", reached, self.n, Some(samples.len()))?;
        let Some(Asked::Epoch(mut samples, _)) = self.asked.take() else {
            unreachable!("checked above");
        };
        samples.observed.copy_from_slice(reached);
        let keys = &self.keys;
        let setup = epoch_setup(keys, &self.units, &self.bounds, &self.ranges);
        reference::perceive(&setup, &mut self.rng, &mut samples);
        let stats = reference::statistics(&samples, &self.model);
        reference::update(&mut self.model, &stats, keys.solver, keys.step);
        self.samples = samples;
        self.epoch += 1;
        if !self.model.is_finite() {
            self.diverged_at = Some(self.epoch);
        }
        Ok(())
    }

    /// The postures g(x*) of the evaluation set X* ([`BatchAskTell::evaluation_targets`]),
    /// rows of m in the robot's units, joint limits applied: tell what they reached with
    /// [`BatchAskTell::tell_evaluation`].
    pub fn ask_evaluation(&mut self) -> Result<Vec<f64>, AskTellError> {
        self.check_can_ask()?;
        let postures = self.estimate(&self.evaluation_points)?;
        self.asked = Some(Asked::Evaluation);
        Ok(postures)
    }

    /// The performance error (eq. 3) of what the evaluation postures reached, rows of n.
    pub fn tell_evaluation(&mut self, reached: &[f64]) -> Result<PerformanceError, AskTellError> {
        if !matches!(self.asked, Some(Asked::Evaluation)) {
            return Err(AskTellError::NotAsked {
                expected: "the evaluation postures",
            });
        }
        let error = evaluation::error(reached, &self.evaluation_points, self.n)?;
        self.asked = None;
        Ok(error)
    }

    /// g(x*) for rows of n targets: rows of m in the robot's units, joint limits applied.
    pub fn estimate(&self, targets: &[f64]) -> Result<Vec<f64>, AskTellError> {
        evaluation::postures(&self.model, &self.units, targets, self.n)
    }

    /// X*, the evaluation set, rows of n in metres.
    pub fn evaluation_targets(&self) -> &[f64] {
        &self.evaluation_points
    }

    /// The number of epochs learned so far.
    pub fn epoch(&self) -> u64 {
        self.epoch
    }

    /// The epoch, counted from 1, whose update made the model non-finite, if one did.
    pub fn diverged_at(&self) -> Option<u64> {
        self.diverged_at
    }

    /// Where this learner is; while an epoch is asked and not told, where it was before the
    /// ask (a learner resumed from it asks the same postures again).
    pub fn state(&self) -> LearnerState {
        let stream_position = match &self.asked {
            Some(Asked::Epoch(_, before)) => *before,
            _ => self.rng.get_word_pos(),
        };
        LearnerState {
            epoch: self.epoch,
            parameters: self.model.weights().to_vec(),
            stream_position,
            diverged_at: self.diverged_at,
        }
    }

    /// The model learned so far, in learner units (see [`Joints::normalised`]).
    pub fn model(&self) -> LearnedModel {
        LearnedModel::Polynomial(self.model.clone())
    }

    /// The latest epoch's samples as learned from (noise included), in learner units.
    pub fn samples(&self) -> &EpochSamples {
        &self.samples
    }

    fn check_can_ask(&self) -> Result<(), AskTellError> {
        if let Some(epoch) = self.diverged_at {
            return Err(AskTellError::Diverged { epoch });
        }
        match self.asked {
            Some(Asked::Epoch(..)) => Err(AskTellError::StillAsked {
                pending: "an epoch's postures",
            }),
            Some(Asked::Evaluation) => Err(AskTellError::StillAsked {
                pending: "the evaluation postures",
            }),
            None => Ok(()),
        }
    }
}

/// The epoch's setup on the learner's joints.
fn epoch_setup<'a>(
    keys: &'a LearningKeys,
    units: &'a JointUnits,
    bounds: &'a [(f64, f64)],
    ranges: &'a [f64],
) -> EpochSetup<'a, JointSpace> {
    EpochSetup {
        observation: keys.observation,
        strategy: keys.strategy,
        robot: &units.space,
        limits: None,
        targets: &keys.targets,
        bounds,
        home: &units.home,
        ranges,
        amplitude: keys.amplitude,
        variations: keys.variations,
        weighting: keys.weighting,
        noise: keys.noise,
    }
}
