//! One epoch on the lanes: generate samples with the chosen strategy, weight them, and
//! accumulate the weighted statistics the solver learns from (Algorithm 1, inner loop), as
//! [`crate::engine::learn::reference`] defines them.
//!
//! Goal babbling runs four variations per SIMD lane, step by step along the path (see
//! [`GoalLanes`]). The baselines generate their samples as rows (commands first, then all
//! observed at once by the batched forward kinematics), four rows per lane.

use std::cell::OnceCell;

use rand::{Rng, RngExt};
use rand_chacha::ChaCha8Rng;

use crate::engine::lanes::goal_lanes::GoalLanes;
use crate::engine::lanes::path_inputs::PathInputs;
use crate::engine::learn::epoch_setup::EpochSetup;
use crate::engine::learn::metrics::commanded;
use crate::engine::learn::model::inverse::{InverseModel, RowScratch};
use crate::engine::learn::model::solver::WeightedStats;
use crate::engine::learn::samples::{EpochSamples, SampleKind};
use crate::engine::learn::strategy::Strategy;
use crate::engine::learn::variation::Perturbation;
use crate::engine::learn::weights::{inverse_target_steps, target_steps};

/// Reusable buffers, so an epoch allocates nothing after the first.
#[derive(Clone, Debug)]
pub struct EpochWorkspace {
    rows: EpochSamples,
    base: Vec<f64>,
    phi: Vec<f64>,
    perturbation: Perturbation,
    model_scratch: RowScratch,
    target_steps: Vec<f64>,
    inv_target_steps: Vec<f64>,
    lanes: GoalLanes,
    /// The latest epoch's samples are still in `lanes`, not in `rows`.
    packed: bool,
    /// `rows` with the samples from `lanes`, made when first asked for.
    unpacked: OnceCell<EpochSamples>,
}

impl EpochWorkspace {
    pub fn new(inputs: usize, joints: usize, features: usize) -> Self {
        Self {
            rows: EpochSamples::default(),
            base: Vec::new(),
            phi: vec![0.0; features],
            perturbation: Perturbation::zero(joints, inputs),
            model_scratch: RowScratch::default(),
            target_steps: Vec::new(),
            inv_target_steps: Vec::new(),
            lanes: GoalLanes::default(),
            packed: false,
            unpacked: OnceCell::new(),
        }
    }

    /// The latest epoch's samples (none of goal babbling's after `discard_samples`).
    pub fn samples(&self) -> &EpochSamples {
        if !self.packed {
            return &self.rows;
        }
        self.unpacked.get_or_init(|| {
            if self.lanes.unrecorded {
                return EpochSamples::default();
            }
            let mut rows = self.rows.clone();
            self.lanes.unpack(&mut rows);
            rows
        })
    }

    /// Goal babbling's samples are summed and not kept from now on, for a learner that never
    /// shows them: keeping them writes every sample once more (a few percent of an epoch).
    pub fn discard_samples(&mut self) {
        self.lanes.unrecorded = true;
    }

    /// Runs one epoch's exploration and fills `stats` (cleared first).
    pub fn explore(
        &mut self,
        setup: &EpochSetup,
        model: &InverseModel,
        rng: &mut ChaCha8Rng,
        stats: &mut WeightedStats,
    ) {
        self.unpacked.take();
        self.packed = false;
        match setup.strategy {
            Strategy::Goal => return self.goal_babble(setup, model, rng, stats),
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
        rows.weights.fill(1.0);
        stats.clear();
        stats.accumulate_conditioned(
            &rows.observed,
            &rows.commands,
            &rows.weights,
            model.scaling(),
        );
    }

    /// Algorithm 1's inner loop: V variations g^v = g + E^v along the path (eqs. 7, 16), each
    /// variation's path of T rows followed by its home posture row (eq. 12), weighted along
    /// the path (eqs. 9–11). The variations run four at a time as SIMD lanes (see
    /// [`GoalLanes`]).
    fn goal_babble(
        &mut self,
        setup: &EpochSetup,
        model: &InverseModel,
        rng: &mut ChaCha8Rng,
        stats: &mut WeightedStats,
    ) {
        let (n, m) = (setup.observation.dims(), setup.robot.joints());
        let steps = setup.targets.path_len();
        let rows = setup.variations * (steps + 1);
        self.rows.reset(n, m, rows);
        setup.targets.fill_path(rng, &mut self.rows.targets);
        // g(x*_t) is the same for every variation: evaluate it once per epoch.
        self.base.resize(steps * m, 0.0);
        model.eval_rows(&self.rows.targets, &mut self.base, &mut self.model_scratch);
        self.lanes.draw(setup, &mut self.perturbation, rows, rng);
        target_steps(&self.rows.targets, n, &mut self.target_steps);
        inverse_target_steps(&self.rows.targets, n, &mut self.inv_target_steps);
        stats.clear();
        let path = PathInputs {
            setup,
            targets: &self.rows.targets,
            estimates: &self.base,
            target_steps: &self.target_steps,
            inv_target_steps: &self.inv_target_steps,
            scaling: model.scaling(),
        };
        let lanes = &mut self.lanes;
        stats.accumulate_blocks(rows, |sums| lanes.run(&path, sums));
        self.packed = true;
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
