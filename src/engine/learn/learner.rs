//! A goal-babbling learner: the model, its random stream and the epoch loop of Algorithm 1.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::engine::learn::engine_kind::EngineKind;
use crate::engine::learn::epoch_setup::EpochSetup;
use crate::engine::learn::exploration_range::{RangeUnit, joint_ranges};
use crate::engine::learn::learning_loop::{LearningLoop, UpdateRule, new_loop};
use crate::engine::learn::metrics::{PerformanceError, performance_error};
use crate::engine::learn::model::conditioning::{InputConditioning, InputScaling};
use crate::engine::learn::model::features::PolynomialFeatures;
use crate::engine::learn::model::inverse::InverseModel;
use crate::engine::learn::model::inverse_estimate::InverseEstimate;
use crate::engine::learn::model::learned_model::LearnedModel;
use crate::engine::learn::model::solver::{GradientScale, GradientStep, SolverKind};
use crate::engine::learn::noise::SensoryNoise;
use crate::engine::learn::samples::EpochSamples;
use crate::engine::learn::strategy::Strategy;
use crate::engine::learn::targets::TargetSet;
use crate::engine::learn::variation::VariationAmplitude;
use crate::engine::learn::weights::Weighting;
use crate::engine::robot::clamp_limits::ClampLimits;
use crate::engine::robot::kinematics::Robot;
use crate::engine::robot::task::{Observation, Task};

/// Everything that defines a run. Validated by the experiment layer before it gets here.
#[derive(Clone, Debug, PartialEq)]
pub struct LearnerParams {
    /// The kind of task: heights along a line or positions on a lattice.
    pub task: Task,
    /// Which effector coordinates x consists of; n = `observation.dims()`.
    pub observation: Observation,
    /// How the learner explores: goal babbling or one of its baselines.
    pub strategy: Strategy,
    /// How each epoch reduces the weighted command error (eq. 14).
    pub solver: SolverKind,
    /// The robot whose inverse kinematics is learned, with its forward kinematics f(q).
    pub robot: Robot,
    /// P, the polynomial degree.
    pub degree: usize,
    /// What the features are computed on.
    pub conditioning: InputConditioning,
    /// X*, the targets: each epoch's path through them and the evaluation set.
    pub targets: TargetSet,
    /// The home posture, in learner units (radians for a planar arm, normalised joints for a
    /// tree robot).
    pub home: Vec<f64>,
    /// R, the largest perturbation of a joint on X*, in `range_unit`.
    pub range: f64,
    /// What R is measured in; the learner perturbs each joint by its share of R (see
    /// [`joint_ranges`]).
    pub range_unit: RangeUnit,
    /// How the disturbances spread within R.
    pub variation_amplitude: VariationAmplitude,
    /// V, the number of variations per epoch.
    pub variations: usize,
    /// The factors of eq. (11) that weight a goal-babbling sample.
    pub weighting: Weighting,
    /// η, the gradient solver's learning rate (0.2 in the paper, III-A).
    pub learning_rate: f64,
    /// What the gradient step is divided by.
    pub gradient_scale: GradientScale,
    /// The sensory noise on what the learner observes (III-E).
    pub noise: SensoryNoise,
    /// The code the epochs run on.
    pub engine: EngineKind,
}

/// Result of one call to `Learner::step`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepOutcome {
    /// Every epoch asked for ran, and the model is still finite.
    Learned,
    /// The model became non-finite; the learner stops here and keeps reporting this.
    Diverged,
}

/// What a learner needs, beyond its parameters, seed and trial, to go on exactly where it was:
/// its model, its random stream's position and its epoch.
#[derive(Clone, Debug, PartialEq)]
pub struct LearnerState {
    /// The number of epochs learned so far.
    pub epoch: u64,
    /// The model's learned parameters, as [`LearnedModel::parameters`] gives them.
    pub parameters: Vec<f64>,
    /// Words of the trial's ChaCha stream used so far.
    pub stream_position: u128,
    /// The epoch, counted from 1, whose update made the model non-finite, if one did.
    pub diverged_at: Option<u64>,
}

/// A goal-babbling learner: the inverse estimate g(x*), its random stream and the epoch
/// loop of Algorithm 1 (or of a baseline).
pub struct Learner {
    params: LearnerParams,
    bounds: Vec<(f64, f64)>,
    evaluation_points: Vec<f64>,
    /// R_i per joint, in learner units.
    ranges: Vec<f64>,
    model: LearnedModel,
    rng: ChaCha8Rng,
    epoch: u64,
    /// How each epoch explores and learns.
    learning: Box<dyn LearningLoop>,
    /// Whether [`Learner::samples`] shows the latest epoch's samples.
    keeps_samples: bool,
    /// The robot's limits as the epoch clamps to them.
    limits: Option<ClampLimits>,
    diverged_at: Option<u64>,
}

impl Learner {
    /// A fresh learner for trial `trial` of a run seeded with `seed`. Each trial draws from its
    /// own ChaCha stream, so results do not depend on which thread runs which trial.
    pub fn new(params: LearnerParams, seed: u64, trial: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(trial);
        let n = params.observation.dims();
        let m = params.robot.joints();
        let evaluation_points = params.targets.evaluation_points();
        let model = LearnedModel::Polynomial(initial_model(
            InitialModel {
                inputs: n,
                degree: params.degree,
                conditioning: params.conditioning,
                targets: &params.targets,
                evaluation_points: &evaluation_points,
                home: &params.home,
            },
            &mut rng,
        ));
        debug_assert_eq!((model.inputs(), model.joints()), (n, m));
        let learning = new_loop(params.engine, &model);
        Self {
            bounds: params.targets.bounds(),
            evaluation_points,
            ranges: joint_ranges(params.range, params.range_unit, &params.robot),
            model,
            rng,
            epoch: 0,
            learning,
            keeps_samples: true,
            limits: ClampLimits::of(&params.robot),
            diverged_at: None,
            params,
        }
    }

    /// One epoch of Algorithm 1 (or of the chosen baseline).
    pub fn step(&mut self) -> StepOutcome {
        if self.diverged_at.is_some() {
            return StepOutcome::Diverged;
        }
        let p = &self.params;
        let setup = EpochSetup {
            observation: p.observation,
            strategy: p.strategy,
            robot: &p.robot,
            limits: self.limits.as_ref(),
            targets: &p.targets,
            bounds: &self.bounds,
            home: &p.home,
            ranges: &self.ranges,
            amplitude: p.variation_amplitude,
            variations: p.variations,
            weighting: p.weighting,
            noise: p.noise,
        };
        let update = UpdateRule {
            solver: p.solver,
            step: GradientStep {
                learning_rate: p.learning_rate,
                scale: p.gradient_scale,
            },
        };
        self.learning
            .learn(&setup, &mut self.model, &mut self.rng, update);
        self.epoch += 1;
        if self.model.is_finite() {
            StepOutcome::Learned
        } else {
            self.diverged_at = Some(self.epoch);
            StepOutcome::Diverged
        }
    }

    /// Where this learner is (see [`LearnerState`]).
    pub fn state(&self) -> LearnerState {
        LearnerState {
            epoch: self.epoch,
            parameters: self.model.parameters().to_vec(),
            stream_position: self.rng.get_word_pos(),
            diverged_at: self.diverged_at,
        }
    }

    /// The learner of `params`, `seed` and `trial` as it was in `state`: the epochs after it
    /// are the ones the uninterrupted learner runs, bit for bit. None when `state`'s model
    /// does not have this setup's size. The latest epoch's samples are not part of the state:
    /// they are empty until the next epoch.
    pub fn resume(
        params: LearnerParams,
        seed: u64,
        trial: u64,
        state: &LearnerState,
    ) -> Option<Self> {
        let mut learner = Self::new(params, seed, trial);
        if !learner.model.restore(&state.parameters) {
            return None;
        }
        learner.rng.set_word_pos(state.stream_position);
        learner.epoch = state.epoch;
        learner.diverged_at = state.diverged_at;
        Some(learner)
    }

    /// Steps up to `epochs` epochs; stops early on divergence.
    pub fn run(&mut self, epochs: u64) -> StepOutcome {
        for _ in 0..epochs {
            if self.step() == StepOutcome::Diverged {
                return StepOutcome::Diverged;
            }
        }
        StepOutcome::Learned
    }

    /// Performance error of the current estimate on the evaluation set.
    pub fn error(&self) -> PerformanceError {
        performance_error(
            &self.params.robot,
            self.params.observation,
            &self.model,
            &self.evaluation_points,
        )
    }

    /// The number of epochs learned so far.
    pub fn epoch(&self) -> u64 {
        self.epoch
    }

    /// The epoch, counted from 1, whose update made the model non-finite, if one did.
    pub fn diverged_at(&self) -> Option<u64> {
        self.diverged_at
    }

    /// The current inverse estimate g(x*) (eq. 15).
    pub fn model(&self) -> &LearnedModel {
        &self.model
    }

    /// The parameters the learner runs with.
    pub fn params(&self) -> &LearnerParams {
        &self.params
    }

    /// The targets the performance error is measured on, flattened (n per target).
    pub fn evaluation_points(&self) -> &[f64] {
        &self.evaluation_points
    }

    /// The latest epoch's samples (empty before the first epoch, and for goal babbling in a
    /// learner made [`Learner::without_samples`]).
    pub fn samples(&self) -> &EpochSamples {
        self.learning.samples()
    }

    /// This learner, keeping no goal-babbling samples for [`Learner::samples`]: for a trial that
    /// only needs its curve. It learns exactly as it would have.
    pub fn without_samples(mut self) -> Self {
        self.learning.discard_samples();
        self.keeps_samples = false;
        self
    }

    /// Samples the latest epoch generated (zero-weight ones included).
    pub fn samples_per_epoch(&self) -> usize {
        self.learning.samples_per_round()
    }

    /// Changes parameters that a learner carries over (see [`LearnerParams::carries_over_to`])
    /// from the next epoch on. Returns false, changing nothing, when `params` needs a new
    /// learner.
    pub fn retune(&mut self, params: LearnerParams) -> bool {
        if !self.params.carries_over_to(&params) {
            return false;
        }
        self.bounds = params.targets.bounds();
        self.evaluation_points = params.targets.evaluation_points();
        self.ranges = joint_ranges(params.range, params.range_unit, &params.robot);
        if params.engine != self.params.engine {
            self.learning = new_loop(params.engine, &self.model);
            if !self.keeps_samples {
                self.learning.discard_samples();
            }
        }
        self.params = params;
        true
    }
}

/// What a learner's first model is made of.
pub(crate) struct InitialModel<'a> {
    /// n, the observed coordinates.
    pub inputs: usize,
    /// P, the polynomial degree.
    pub degree: usize,
    /// What the features are computed on.
    pub conditioning: InputConditioning,
    /// X*, whose box conditions the features.
    pub targets: &'a TargetSet,
    /// X*'s points, flattened, on which the first model stays near home.
    pub evaluation_points: &'a [f64],
    /// The home posture, in learner units.
    pub home: &'a [f64],
}

/// The model a learner starts from (III-A), its random terms drawn from `rng`.
pub(crate) fn initial_model(setup: InitialModel, rng: &mut ChaCha8Rng) -> InverseModel {
    let scaling = match setup.conditioning {
        InputConditioning::Raw => None,
        InputConditioning::Targets => Some(InputScaling::from_bounds(&setup.targets.bounds())),
    };
    InverseModel::initialise(
        PolynomialFeatures::new(setup.inputs, setup.degree),
        scaling,
        setup.home,
        setup.evaluation_points,
        rng,
    )
}

impl LearnerParams {
    /// Whether a learner built for `self` can go on with `next` from its next epoch, keeping
    /// its model, rather than needing a new learner. The one rule for what applies live.
    ///
    /// It cannot when the model's shape changes (task, observed coordinates, degree,
    /// conditioning, one output per home joint), when the robot changes in any way (the model
    /// was learned on its kinematics, and its joint limits are fixed when the learner is
    /// built), or, for a conditioned model, when the box of X* changes (its features are
    /// scaled to it). Strategy, solver, R, V, the weighting, η, the conventions, noise, the home posture and
    /// the targets of an unconditioned model carry over.
    pub fn carries_over_to(&self, next: &LearnerParams) -> bool {
        let same_shape = next.task == self.task
            && next.observation == self.observation
            && next.degree == self.degree
            && next.conditioning == self.conditioning
            && next.home.len() == self.home.len()
            && next.home.len() == next.robot.joints();
        let same_box = next.conditioning == InputConditioning::Raw
            || next.targets.bounds() == self.targets.bounds();
        same_shape && next.robot == self.robot && same_box
    }
}

/// The 2-DOF height task of Fig. 5 with the paper's parameters, for tests.
#[cfg(test)]
pub(crate) fn height_params() -> LearnerParams {
    use crate::engine::learn::targets::GridAxis;

    LearnerParams {
        task: Task::Height,
        observation: Observation::PLANAR_HEIGHT,
        strategy: Strategy::Goal,
        solver: SolverKind::Gradient,
        robot: Robot::Planar(crate::engine::Arm::uniform(2, 1.0)),
        degree: 3,
        conditioning: InputConditioning::Raw,
        targets: TargetSet::Height {
            range: GridAxis {
                min: -1.0,
                max: 1.0,
                count: 101,
            },
            path_steps: 25,
        },
        home: vec![0.0, 0.0],
        range: 0.2,
        range_unit: RangeUnit::Radians,
        variation_amplitude: VariationAmplitude::default(),
        variations: 20,
        weighting: Weighting::PAPER,
        learning_rate: 0.2,
        gradient_scale: GradientScale::default(),
        noise: SensoryNoise::default(),
        engine: EngineKind::Lanes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_model_bit_for_bit() {
        let mut a = Learner::new(height_params(), 7, 3);
        let mut b = Learner::new(height_params(), 7, 3);
        a.run(200);
        b.run(200);
        assert_eq!(a.model().parameters(), b.model().parameters());
        let mut c = Learner::new(height_params(), 7, 4);
        c.run(200);
        assert_ne!(
            a.model().parameters(),
            c.model().parameters(),
            "another trial is another stream"
        );
    }

    /// A learner keeping no samples learns the same model, bit for bit, with noise too, and
    /// has none to show.
    #[test]
    fn a_learner_without_samples_learns_the_same_bits() {
        let params = LearnerParams {
            noise: SensoryNoise {
                effector_m: 0.01,
                joint_rad: 0.02,
            },
            ..height_params()
        };
        let mut kept = Learner::new(params.clone(), 7, 3);
        let mut discarded = Learner::new(params, 7, 3).without_samples();
        kept.run(50);
        discarded.run(50);
        let bits = |learner: &Learner| -> Vec<u64> {
            learner
                .model()
                .parameters()
                .iter()
                .map(|w| w.to_bits())
                .collect()
        };
        assert_eq!(bits(&kept), bits(&discarded));
        assert_eq!(kept.samples().len(), 20 * 26);
        assert!(discarded.samples().is_empty());
    }

    #[test]
    fn goal_babbling_learns_height() {
        let mut learner = Learner::new(height_params(), 1, 0);
        let start = learner.error().mean_m;
        learner.run(2000);
        let end = learner.error().mean_m;
        assert!(start > 0.3, "starts near the home posture: {start}");
        assert!(end < 0.05, "after 2000 epochs: {end}");
    }

    #[test]
    fn retune_applies_live_values_and_refuses_new_shapes() {
        let mut learner = Learner::new(height_params(), 1, 0);
        learner.run(3);
        let model = learner.model().clone();
        let wider = LearnerParams {
            range: 0.5,
            variations: 7,
            ..height_params()
        };
        assert!(learner.retune(wider));
        assert_eq!(learner.model(), &model, "the model is kept");
        learner.step();
        assert_eq!(
            learner.samples_per_epoch(),
            7 * 26,
            "V applies at the next epoch"
        );
        let deeper = LearnerParams {
            degree: 4,
            ..height_params()
        };
        assert!(!learner.retune(deeper));
        assert_eq!(learner.params().degree, 3);
    }

    #[test]
    fn another_robot_or_home_length_needs_a_new_learner() {
        let base = height_params();
        let posed = LearnerParams {
            home: vec![0.3, -0.1],
            ..height_params()
        };
        assert!(base.carries_over_to(&posed), "a posture of the same arm");
        let other_arm = LearnerParams {
            robot: Robot::Planar(crate::engine::Arm::with_segments(vec![0.6, 0.4])),
            ..height_params()
        };
        assert!(
            !base.carries_over_to(&other_arm),
            "the model was learned on the old one"
        );
        let three = LearnerParams {
            home: vec![0.0; 3],
            ..height_params()
        };
        assert!(!base.carries_over_to(&three));
        let mut learner = Learner::new(height_params(), 1, 0);
        assert!(!learner.retune(other_arm), "retune follows the same rule");
    }

    /// The lanes' sums are the sums of the rows they unpack to (in another order, so within
    /// rounding), with or without variations past the last whole group of four (V = 1 and 3:
    /// no whole group at all), with noise on both kinds of observation: the update from the
    /// rows' statistics is the update the lanes made.
    #[test]
    fn lane_sums_are_the_sums_of_the_unpacked_rows() {
        use crate::engine::learn::model::solver::WeightedStats;

        for variations in [1, 3, 5, 6, 7, 20] {
            let params = LearnerParams {
                variations,
                noise: SensoryNoise {
                    effector_m: 0.01,
                    joint_rad: 0.02,
                },
                ..height_params()
            };
            let mut learner = Learner::new(params.clone(), 3, 0);
            learner.run(2);
            let before = learner.state();
            learner.step();
            let s = learner.samples();
            let resumed = Learner::resume(params.clone(), 3, 0, &before).expect("same shape");
            let mut model = resumed.model().polynomial().expect("a polynomial").clone();
            let mut rows = WeightedStats::new(model.features(), params.robot.joints());
            rows.accumulate_conditioned(&s.observed, &s.commands, &s.weights, model.scaling());
            assert_eq!(learner.samples_per_epoch(), rows.samples());
            assert!(rows.weight_sum() > 0.0, "the test needs weighted samples");
            let step = GradientStep {
                learning_rate: params.learning_rate,
                scale: params.gradient_scale,
            };
            rows.update(&mut model, params.solver, step);
            for (a, b) in learner.model().parameters().iter().zip(model.weights()) {
                assert!(
                    (a - b).abs() <= 1e-12 * b.abs().max(1.0),
                    "V={variations}: {a} vs {b}"
                );
            }
            assert_ne!(
                model.weights(),
                &*resumed.model().parameters(),
                "it learned"
            );
        }
    }

    #[test]
    fn samples_per_epoch_counts_home() {
        let mut learner = Learner::new(height_params(), 1, 0);
        learner.step();
        assert_eq!(learner.samples_per_epoch(), 20 * 26);
        let s = learner.samples();
        assert_eq!(s.len(), 20 * 26);
        assert_eq!(s.targets.len(), 25);
    }
}
