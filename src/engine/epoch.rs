//! One epoch: generate samples with the chosen strategy, weight them, and accumulate the
//! weighted statistics the solver learns from (Algorithm 1, inner loop).
//!
//! Samples are generated as rows (commands first, then all observed at once by the batched
//! forward kinematics, then weighted along their paths), which keeps the hot loop simple and
//! lets the sines and the regression statistics run as vector operations.

use rand::{Rng, RngExt};

use super::inverse::{InverseModel, RowScratch};
use super::kinematics::{ClampLimits, Observation, Robot};
use super::metrics::commanded;
use super::noise::SensoryNoise;
use super::solver::WeightedStats;
use super::strategy::Strategy;
use super::targets::TargetSet;
use super::variation::{Perturbation, VariationAmplitude};
use super::weights::{inverse_target_steps, weigh_path};

/// Everything an epoch needs to know about the setup, borrowed from the learner.
pub struct EpochSetup<'a> {
    pub observation: Observation,
    pub strategy: Strategy,
    pub robot: &'a Robot,
    /// What commands are clamped to: the robot's limits, if it has any.
    pub limits: Option<&'a ClampLimits>,
    pub targets: &'a TargetSet,
    pub bounds: &'a [(f64, f64)],
    /// The home posture in learner units.
    pub home: &'a [f64],
    pub range_rad: f64,
    pub amplitude: VariationAmplitude,
    pub variations: usize,
    pub noise: SensoryNoise,
}

/// Where a sample came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SampleKind {
    /// Along the target path (goal, direct) or drawn at random (motor).
    Explored,
    /// The home posture sample of eq. (12).
    Home,
}

/// The samples of one epoch: observed x (n per row), observed q (m per row), weights, kinds,
/// and the epoch's target path (n per target; empty for motor babbling).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EpochSamples {
    pub inputs: usize,
    pub joints: usize,
    pub targets: Vec<f64>,
    pub observed: Vec<f64>,
    pub commands: Vec<f64>,
    pub weights: Vec<f64>,
    pub kinds: Vec<SampleKind>,
}

impl EpochSamples {
    pub fn len(&self) -> usize {
        self.weights.len()
    }

    pub fn is_empty(&self) -> bool {
        self.weights.is_empty()
    }

    /// Sets up `rows` rows (contents unspecified until written).
    fn reset(&mut self, inputs: usize, joints: usize, rows: usize) {
        self.inputs = inputs;
        self.joints = joints;
        self.targets.clear();
        self.observed.resize(rows * inputs, 0.0);
        self.commands.resize(rows * joints, 0.0);
        self.weights.resize(rows, 0.0);
        self.kinds.resize(rows, SampleKind::Explored);
    }
}

/// Reusable buffers, so an epoch allocates nothing after the first.
#[derive(Clone, Debug)]
pub struct EpochWorkspace {
    rows: EpochSamples,
    base: Vec<f64>,
    phi: Vec<f64>,
    perturbation: Perturbation,
    model_scratch: RowScratch,
    inv_target_steps: Vec<f64>,
}

impl EpochWorkspace {
    pub fn new(inputs: usize, joints: usize, features: usize) -> Self {
        Self {
            rows: EpochSamples::default(),
            base: Vec::new(),
            phi: vec![0.0; features],
            perturbation: Perturbation::zero(joints, inputs),
            model_scratch: RowScratch::default(),
            inv_target_steps: Vec::new(),
        }
    }

    /// The latest epoch's samples.
    pub fn samples(&self) -> &EpochSamples {
        &self.rows
    }

    /// Runs one epoch's exploration and fills `stats` (cleared first).
    pub fn explore(
        &mut self,
        setup: &EpochSetup,
        model: &InverseModel,
        rng: &mut impl Rng,
        stats: &mut WeightedStats,
    ) {
        match setup.strategy {
            Strategy::Goal => self.goal_commands(setup, model, rng),
            Strategy::Motor => self.motor_commands(setup, rng),
            Strategy::Direct => self.direct_commands(setup, model, rng),
        }
        let rows = &mut self.rows;
        setup
            .robot
            .observe_batch(setup.observation, &rows.commands, &mut rows.observed);
        if !setup.noise.is_zero() {
            for (x, q) in rows
                .observed
                .chunks_exact_mut(rows.inputs)
                .zip(rows.commands.chunks_exact_mut(rows.joints))
            {
                setup.noise.corrupt(rng, x, q);
            }
        }
        match setup.strategy {
            Strategy::Goal => self.weigh_paths(setup),
            Strategy::Motor | Strategy::Direct => self.rows.weights.fill(1.0),
        }
        stats.clear();
        stats.accumulate_conditioned(
            &self.rows.observed,
            &self.rows.commands,
            &self.rows.weights,
            model.scaling(),
        );
    }

    /// Algorithm 1's inner loop: V variations g^v = g + E^v along the path (eqs. 7, 16); each
    /// variation's path of T rows is followed by its home posture row (eq. 12).
    fn goal_commands(&mut self, setup: &EpochSetup, model: &InverseModel, rng: &mut impl Rng) {
        let (n, m) = (setup.observation.dims(), setup.robot.joints());
        let steps = setup.targets.path_len();
        self.rows.reset(n, m, setup.variations * (steps + 1));
        setup.targets.fill_path(rng, &mut self.rows.targets);
        // g(x*_t) is the same for every variation: evaluate it once per epoch.
        self.base.resize(steps * m, 0.0);
        model.eval_rows(&self.rows.targets, &mut self.base, &mut self.model_scratch);
        self.perturbed_rows(setup, rng);
    }

    /// The V perturbed paths and their home rows, from g(x*_t) in `base`.
    fn perturbed_rows(&mut self, setup: &EpochSetup, rng: &mut impl Rng) {
        let m = setup.robot.joints();
        let steps = setup.targets.path_len();
        let rows = &mut self.rows;
        let paths = rows.commands.chunks_exact_mut((steps + 1) * m);
        let kinds = rows.kinds.chunks_exact_mut(steps + 1);
        for (path, kinds) in paths.zip(kinds).take(setup.variations) {
            self.perturbation
                .draw(rng, setup.range_rad, setup.bounds, setup.amplitude);
            let (explored, home) = path.split_at_mut(steps * m);
            self.perturbation
                .perturb_path(&self.base, &rows.targets, setup.limits, explored);
            home.copy_from_slice(setup.home);
            if let Some(limits) = setup.limits {
                limits.clamp(home);
            }
            kinds[..steps].fill(SampleKind::Explored);
            kinds[steps] = SampleKind::Home;
        }
    }

    /// eqs. (9)–(11) along each variation's path; the home row gets weight 1 (eq. 12).
    fn weigh_paths(&mut self, setup: &EpochSetup) {
        let rows = &mut self.rows;
        let (n, m) = (rows.inputs, rows.joints);
        let steps = setup.targets.path_len();
        inverse_target_steps(&rows.targets, n, &mut self.inv_target_steps);
        for v in 0..setup.variations {
            let (first, home) = (v * (steps + 1), v * (steps + 1) + steps);
            weigh_path(
                &rows.targets,
                &self.inv_target_steps,
                &rows.observed[first * n..home * n],
                &rows.commands[first * m..home * m],
                n,
                m,
                &mut rows.weights[first..home],
            );
            rows.weights[home] = 1.0;
        }
    }

    /// Random joint angles from the joint range: as many samples as goal babbling takes,
    /// V·(T + 1).
    fn motor_commands(&mut self, setup: &EpochSetup, rng: &mut impl Rng) {
        let (n, m) = (setup.observation.dims(), setup.robot.joints());
        self.rows
            .reset(n, m, setup.variations * (setup.targets.path_len() + 1));
        self.rows.kinds.fill(SampleKind::Explored);
        for q in self.rows.commands.chunks_exact_mut(m) {
            for (i, qi) in q.iter_mut().enumerate() {
                let (lo, hi) = setup.robot.motor_range(i);
                *qi = rng.random_range(lo..=hi);
            }
        }
    }

    /// The unperturbed estimate along the path: q_t = g(x*_t), no home sample.
    fn direct_commands(&mut self, setup: &EpochSetup, model: &InverseModel, rng: &mut impl Rng) {
        let (n, m) = (setup.observation.dims(), setup.robot.joints());
        self.rows.reset(n, m, setup.targets.path_len());
        self.rows.kinds.fill(SampleKind::Explored);
        setup.targets.fill_path(rng, &mut self.rows.targets);
        for (target, q) in self
            .rows
            .targets
            .chunks_exact(n)
            .zip(self.rows.commands.chunks_exact_mut(m))
        {
            commanded(setup.robot, model, target, &mut self.phi, q);
        }
    }
}
