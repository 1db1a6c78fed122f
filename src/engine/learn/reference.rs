//! One epoch of Algorithm 1, written to be read beside the paper: **this is the definition**.
//!
//! Every step is one short function, in the order the paper gives them, one sample at a time, with
//! no lanes, no `unsafe` and nothing read ahead. The engine's fast path (`engine/lanes/`, four or
//! eight samples per SIMD lane) is an optimisation of this code: its samples, weights and models
//! are tested against the ones computed here (`tests/engine_reference.rs`), and `--set
//! engine=reference` runs any command on this code instead, so a number that looks wrong can be
//! recomputed on the plain version.
//!
//! Both read the trial's random stream in the same order, so they draw the same numbers:
//! first the epoch's target path (eq. 17), then the V disturbances (eq. 16), then, row by row,
//! the sensory noise (III-E). Motor babbling draws all its postures before their noise.
//!
//! The paths are open-loop, so an epoch plans every command before executing any
//! ([`plan`]), executes them ([`observe`]), then adds the noise and weights the samples
//! ([`perceive`]): a learner told what its commands reached (`crate::ask_tell`) runs the same
//! three steps with the robot's answers in place of [`observe`].

use nalgebra::{DMatrix, DVector};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

use super::exploration::{Exploration, new_exploration};
use super::model::inverse_estimate::InverseEstimate;

use super::epoch_setup::EpochSetup;
use super::samples::{EpochSamples, SampleKind};
use crate::engine::learn::model::solver::{GradientScale, GradientStep, RIDGE_RELATIVE};
use crate::engine::robot::command_space::CommandSpace;
use crate::engine::{InverseModel, SolverKind, Strategy};

/// The weighted sufficient statistics of eq. (14) over one epoch's samples D:
/// G = Σ w·Φ(x)·Φ(x)ᵀ, C = Σ w·Φ(x)·qᵀ, W = Σ w, and N = |D|.
#[derive(Clone, Debug, PartialEq)]
pub struct EpochStatistics {
    /// p × p, row-major.
    pub gram: Vec<f64>,
    /// p × m, row-major.
    pub cross: Vec<f64>,
    /// W = Σ w, the sum of the epoch's weights.
    pub weight_sum: f64,
    /// N = |D|, the number of the epoch's samples, home and zero-weight ones included.
    pub samples: usize,
}

/// Algorithm 1's inner loop and update: explores with `setup.strategy`, weights the samples,
/// and updates `model` from them with `solver`. Returns the epoch's samples.
pub fn epoch(
    setup: &EpochSetup,
    model: &mut InverseModel,
    rng: &mut ChaCha8Rng,
    solver: SolverKind,
    step: GradientStep,
) -> EpochSamples {
    let samples = explore(setup, &*model, rng);
    let stats = statistics(&samples, model);
    update(model, &stats, solver, step);
    samples
}

/// The epoch's samples, for the chosen strategy: its commands, executed and observed, the
/// sensory noise added and the samples weighted.
pub fn explore(
    setup: &EpochSetup,
    model: &dyn InverseEstimate,
    rng: &mut ChaCha8Rng,
) -> EpochSamples {
    let mut samples = plan(setup, model, rng);
    observe(setup, &mut samples);
    perceive(setup, rng, &mut samples);
    samples
}

/// The epoch's commands, every one of them before any is executed (the paths are open-loop):
/// rows of the executed postures (joint limits applied) in `commands`, their targets and
/// kinds, `observed` and `weights` still zero.
pub fn plan<R: CommandSpace + ?Sized>(
    setup: &EpochSetup<R>,
    model: &dyn InverseEstimate,
    rng: &mut ChaCha8Rng,
) -> EpochSamples {
    match setup.strategy {
        Strategy::Goal => goal_babbling(setup, model, rng),
        Strategy::Motor => motor_babbling(setup, rng),
        Strategy::Direct => goal_directed(setup, model, rng),
    }
}

/// Executes every planned command: x = f(q), row by row.
pub fn observe(setup: &EpochSetup, samples: &mut EpochSamples) {
    let (n, m) = (samples.inputs, samples.joints);
    for (q, x) in samples
        .commands
        .chunks_exact(m)
        .zip(samples.observed.chunks_exact_mut(n))
    {
        setup.robot.observe(setup.observation, q, x);
    }
}

/// What the learner perceives of the executed commands: the sensory noise on x and on q
/// (III-E), row by row, then each sample's weight for the chosen strategy.
pub fn perceive<R: ?Sized>(
    setup: &EpochSetup<R>,
    rng: &mut ChaCha8Rng,
    samples: &mut EpochSamples,
) {
    let (n, m) = (samples.inputs, samples.joints);
    for (x, q) in samples
        .observed
        .chunks_exact_mut(n)
        .zip(samples.commands.chunks_exact_mut(m))
    {
        setup.noise.corrupt(rng, x, q);
    }
    if setup.strategy != Strategy::Goal {
        samples.weights.fill(1.0);
        return;
    }
    let steps = setup.targets.path_len();
    for path_start in (0..samples.len()).step_by(steps + 1) {
        weigh_path(setup, samples, path_start, steps, (n, m));
        // eq. (12): the home sample weighs 1.
        samples.weights[path_start + steps] = 1.0;
    }
}

/// Goal babbling (II-D, III-A): V variations g^v = g + E^v follow the epoch's target path,
/// each path followed by the home posture (eq. 12). Variation v's step t is row v·(T + 1) + t,
/// its home sample row v·(T + 1) + T.
fn goal_babbling<R: CommandSpace + ?Sized>(
    setup: &EpochSetup<R>,
    model: &dyn InverseEstimate,
    rng: &mut ChaCha8Rng,
) -> EpochSamples {
    let mut samples = empty_samples(setup);
    let targets = target_path(setup, rng);
    samples.targets.clone_from(&targets);
    let variations = draw_variations(setup, rng);
    let home = home_posture(setup);
    let n = setup.observation.dims();
    for variation in &variations {
        for target in targets.chunks_exact(n) {
            let q = perturbed_command(setup, model, variation.as_ref(), target);
            push_command(&mut samples, &q, SampleKind::Explored);
        }
        push_command(&mut samples, &home, SampleKind::Home);
    }
    samples
}

/// Motor babbling, the baseline of III-C: as many postures as goal babbling's epoch has
/// samples, V·(T + 1), each joint uniform in its range, every sample weighing 1.
fn motor_babbling<R: CommandSpace + ?Sized>(
    setup: &EpochSetup<R>,
    rng: &mut ChaCha8Rng,
) -> EpochSamples {
    let mut samples = empty_samples(setup);
    let rows = setup.variations * (setup.targets.path_len() + 1);
    let m = setup.robot.joints();
    let postures: Vec<f64> = (0..rows * m)
        .map(|k| {
            let (lo, hi) = setup.robot.motor_range(k % m);
            rng.random_range(lo..=hi)
        })
        .collect();
    for q in postures.chunks_exact(m) {
        push_command(&mut samples, q, SampleKind::Explored);
    }
    samples
}

/// Plain goal-directed exploration, the baseline of III-C: the unperturbed estimate
/// q_t = g(x*_t) along the path, no home sample, every sample weighing 1.
fn goal_directed<R: CommandSpace + ?Sized>(
    setup: &EpochSetup<R>,
    model: &dyn InverseEstimate,
    rng: &mut ChaCha8Rng,
) -> EpochSamples {
    let mut samples = empty_samples(setup);
    let targets = target_path(setup, rng);
    samples.targets.clone_from(&targets);
    for target in targets.chunks_exact(setup.observation.dims()) {
        let mut q = estimate(model, target);
        setup.robot.clamp(&mut q);
        push_command(&mut samples, &q, SampleKind::Explored);
    }
    samples
}

fn empty_samples<R: CommandSpace + ?Sized>(setup: &EpochSetup<R>) -> EpochSamples {
    EpochSamples {
        inputs: setup.observation.dims(),
        joints: setup.robot.joints(),
        ..EpochSamples::default()
    }
}

/// The epoch's targets x*_1..x*_T (eq. 17: straight lines between random lattice points of
/// X*; the height task's path is the same every epoch).
fn target_path<R: ?Sized>(setup: &EpochSetup<R>, rng: &mut ChaCha8Rng) -> Vec<f64> {
    let mut targets = Vec::new();
    setup.targets.fill_path(rng, &mut targets);
    targets
}

/// E^1..E^V, each E^v(x) = A^v·x + b^v bounded by R on X* (eq. 16).
fn draw_variations<R: CommandSpace + ?Sized>(
    setup: &EpochSetup<R>,
    rng: &mut ChaCha8Rng,
) -> Vec<Box<dyn Exploration>> {
    let (n, m) = (setup.observation.dims(), setup.robot.joints());
    (0..setup.variations)
        .map(|_| {
            let mut e = new_exploration((m, n), setup.ranges, setup.bounds, setup.amplitude);
            e.draw(rng);
            e
        })
        .collect()
}

/// g(x*): the inverse estimate's posture for a target (eq. 15).
fn estimate(model: &dyn InverseEstimate, target: &[f64]) -> Vec<f64> {
    let mut q = vec![0.0; model.joints()];
    model.estimate(target, &mut Vec::new(), &mut q);
    q
}

/// q = g(x*) + E^v(x*) (eq. 7), clamped to the joint limits: the posture the robot executes.
fn perturbed_command<R: CommandSpace + ?Sized>(
    setup: &EpochSetup<R>,
    model: &dyn InverseEstimate,
    variation: &dyn Exploration,
    target: &[f64],
) -> Vec<f64> {
    let mut q = estimate(model, target);
    variation.disturb(target, &mut q);
    setup.robot.clamp(&mut q);
    q
}

/// q_home (II-F), clamped to the joint limits.
fn home_posture<R: CommandSpace + ?Sized>(setup: &EpochSetup<R>) -> Vec<f64> {
    let mut home = setup.home.to_vec();
    setup.robot.clamp(&mut home);
    home
}

/// Adds the command `q` as a row still to be observed; its weight is set once it is.
fn push_command(samples: &mut EpochSamples, q: &[f64], kind: SampleKind) {
    samples
        .observed
        .extend(std::iter::repeat_n(0.0, samples.inputs));
    samples.commands.extend(q);
    samples.weights.push(0.0);
    samples.kinds.push(kind);
}

/// The weights of one path's `steps` samples, rows `start..` (eqs. 9–11, with the factors of
/// `setup.weighting`), each against the sample before it on the path. The first sample has no
/// predecessor: neither its direction nor its efficiency can be observed, so it weighs 0.
fn weigh_path<R: ?Sized>(
    setup: &EpochSetup<R>,
    samples: &mut EpochSamples,
    start: usize,
    steps: usize,
    (n, m): (usize, usize),
) {
    for t in 1..steps {
        let (row, before) = (start + t, start + t - 1);
        let difference = |values: &[f64], width: usize| -> Vec<f64> {
            (0..width)
                .map(|k| values[row * width + k] - values[before * width + k])
                .collect()
        };
        let intended = (0..n)
            .map(|k| samples.targets[t * n + k] - samples.targets[(t - 1) * n + k])
            .collect::<Vec<f64>>();
        let moved = difference(&samples.observed, n);
        let turned = difference(&samples.commands, m);
        samples.weights[row] = setup.weighting.weight(&intended, &moved, &turned);
    }
}

/// Φ(x) on the model's conditioned inputs (eq. 13's features).
fn features(model: &InverseModel, x: &[f64]) -> Vec<f64> {
    let mut phi = vec![0.0; model.features().len()];
    match model.scaling() {
        Some(scaling) => {
            let mut scaled = vec![0.0; x.len()];
            scaling.apply(x, &mut scaled);
            model.features().eval(&scaled, &mut phi);
        }
        None => model.features().eval(x, &mut phi),
    }
    phi
}

/// The statistics of eq. (14) over the epoch's samples, one sample at a time.
pub fn statistics(samples: &EpochSamples, model: &InverseModel) -> EpochStatistics {
    let (n, m, p) = (samples.inputs, samples.joints, model.features().len());
    let mut stats = EpochStatistics {
        gram: vec![0.0; p * p],
        cross: vec![0.0; p * m],
        weight_sum: 0.0,
        samples: samples.len(),
    };
    let rows = samples
        .observed
        .chunks_exact(n)
        .zip(samples.commands.chunks_exact(m));
    for ((x, q), &w) in rows.zip(&samples.weights) {
        let phi = features(model, x);
        for (i, phi_i) in phi.iter().enumerate() {
            for (g, phi_j) in stats.gram[i * p..][..p].iter_mut().zip(&phi) {
                *g += w * phi_i * phi_j;
            }
            for (c, q_j) in stats.cross[i * m..][..m].iter_mut().zip(q) {
                *c += w * phi_i * q_j;
            }
        }
        stats.weight_sum += w;
    }
    stats
}

/// Learns from the epoch (III-A): one step of the chosen solver on eq. (14). Nothing is
/// learned from an epoch whose weights are all zero.
pub fn update(
    model: &mut InverseModel,
    stats: &EpochStatistics,
    solver: SolverKind,
    step: GradientStep,
) {
    if stats.weight_sum <= 0.0 {
        return;
    }
    match solver {
        SolverKind::Gradient => gradient_step(model, stats, step),
        SolverKind::LeastSquares => least_squares(model, stats),
    }
}

/// ∇E_w^Q / 2 = M·G − Cᵀ, m × p row-major.
fn gradient(model: &InverseModel, stats: &EpochStatistics) -> Vec<f64> {
    let (p, m) = (model.features().len(), model.joints());
    let weights = model.weights();
    let mut grads = vec![0.0; m * p];
    for i in 0..m {
        for j in 0..p {
            let mg: f64 = (0..p)
                .map(|k| weights[i * p + k] * stats.gram[k * p + j])
                .sum();
            grads[i * p + j] = mg - stats.cross[j * m + i];
        }
    }
    grads
}

/// M ← M − s·(M·G − Cᵀ) with s = η / S (S = W or N, see [`GradientScale`]), but never past
/// s* = ‖∇‖² / Σ_i ∇_i·G·∇_iᵀ, the step that minimises the epoch's error along ∇: beyond
/// 2·s* a step would increase the error it descends.
fn gradient_step(model: &mut InverseModel, stats: &EpochStatistics, step: GradientStep) {
    let p = model.features().len();
    let grads = gradient(model, stats);
    let scale = match step.scale {
        GradientScale::WeightSum => stats.weight_sum,
        GradientScale::Samples => stats.samples as f64,
    };
    let (mut norm2, mut curvature) = (0.0, 0.0);
    for row in grads.chunks_exact(p) {
        for (j, gj) in row.iter().enumerate() {
            let g_row: f64 = (0..p).map(|k| stats.gram[j * p + k] * row[k]).sum();
            norm2 += gj * gj;
            curvature += gj * g_row;
        }
    }
    let line_search = if curvature > 0.0 {
        norm2 / curvature
    } else {
        f64::INFINITY
    };
    let s = (step.learning_rate / scale).min(line_search);
    for (w, g) in model.weights_mut().iter_mut().zip(&grads) {
        *w -= s * g;
    }
}

/// The exact minimiser of eq. (14) with a ridge λ = 10⁻³ · tr(G)/p towards the current M:
/// (G + λI)·M_iᵀ = C_i + λ·M_iᵀ for every joint i.
fn least_squares(model: &mut InverseModel, stats: &EpochStatistics) {
    let (p, m) = (model.features().len(), model.joints());
    let mut g = DMatrix::from_row_slice(p, p, &stats.gram);
    let lambda = RIDGE_RELATIVE * g.trace() / p as f64;
    for i in 0..p {
        g[(i, i)] += lambda;
    }
    let weights = model.weights_mut();
    let Some(cholesky) = g.cholesky() else {
        // Only non-finite statistics get here; the learner's divergence check sees the NaN.
        weights.fill(f64::NAN);
        return;
    };
    for i in 0..m {
        let rhs = DVector::from_fn(p, |j, _| {
            stats.cross[j * m + i] + lambda * weights[i * p + j]
        });
        weights[i * p..(i + 1) * p].copy_from_slice(cholesky.solve(&rhs).as_slice());
    }
}
