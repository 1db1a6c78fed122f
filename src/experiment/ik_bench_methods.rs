//! The inverse-kinematics methods `bench --ik` times, each answering every target of a set on
//! this thread: the learned g(x*) alone, damped least squares from the home posture, the two
//! together, and a numeric solver from elsewhere (see [`NumericIk`]).

use std::time::Instant;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::ik_bench_stats::Answers;
use crate::engine::Robot;
use crate::ik::{IkModel, RefineOptions, SolveScratch, refine};

/// A numeric IK solver to compare with, on the same robot.
pub trait NumericIk {
    /// Moves the physical posture `q` (radians, metres for prismatic joints) towards `target`,
    /// starting from it; whether the solver says it converged.
    fn solve_from(&mut self, target: &[f64], q: &mut [f64]) -> bool;
}

/// A method's answers: the errors and steps, and the postures (physical units, m per target).
#[derive(Clone, Debug, Default)]
pub struct MethodRun {
    pub answers: Answers,
    pub postures: Vec<f64>,
}

/// Runs `pass` once, then again until `min_seconds` have gone by; seconds per pass.
fn seconds_per_pass(min_seconds: f64, mut pass: impl FnMut()) -> f64 {
    let start = Instant::now();
    let mut passes = 0u32;
    loop {
        pass();
        passes += 1;
        let elapsed = start.elapsed().as_secs_f64();
        if elapsed >= min_seconds {
            return elapsed / f64::from(passes);
        }
    }
}

/// How far the effector at each physical posture is from its target, metres.
pub fn errors_m(model: &IkModel, targets: &[f64], postures: &[f64]) -> Vec<f64> {
    let (n, m) = (model.inputs(), model.joints());
    let mut x = vec![0.0; n];
    targets
        .chunks_exact(n)
        .zip(postures.chunks_exact(m))
        .map(|(target, q)| {
            model.reached(q, &mut x);
            x.iter()
                .zip(target)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .collect()
}

fn run(
    model: &IkModel,
    targets: &[f64],
    postures: Vec<f64>,
    steps: Option<Vec<usize>>,
    seconds: f64,
) -> MethodRun {
    let count = targets.len() / model.inputs();
    MethodRun {
        answers: Answers {
            errors_m: errors_m(model, targets, &postures),
            steps,
            seconds_per_query: seconds / count.max(1) as f64,
        },
        postures,
    }
}

/// g(x*) alone, all targets in one `solve_batch`, repeated for at least `min_seconds`.
pub fn learned(model: &IkModel, targets: &[f64], min_seconds: f64) -> MethodRun {
    let count = targets.len() / model.inputs();
    let mut postures = vec![0.0; count * model.joints()];
    let mut scratch = SolveScratch::default();
    let seconds = seconds_per_pass(min_seconds, || {
        model.solve_batch(targets, &mut postures, &mut scratch)
    });
    run(model, targets, postures, None, seconds)
}

/// Damped least squares from the home posture, each target on its own.
pub fn dls_from_home(
    model: &IkModel,
    targets: &[f64],
    options: &RefineOptions,
    min_seconds: f64,
) -> MethodRun {
    let (n, m) = (model.inputs(), model.joints());
    let robot = model.robot();
    let observation = model.observation();
    let mut home = vec![0.0; m];
    model.to_learner(&model.home(), &mut home);
    let count = targets.len() / n;
    let mut learner_postures = vec![0.0; count * m];
    let mut steps = vec![0; count];
    let seconds = seconds_per_pass(min_seconds, || {
        for ((target, q), s) in targets
            .chunks_exact(n)
            .zip(learner_postures.chunks_exact_mut(m))
            .zip(&mut steps)
        {
            q.copy_from_slice(&home);
            *s = refine(robot, observation, target, q, options).steps;
        }
    });
    let mut postures = vec![0.0; count * m];
    for (q, v) in postures
        .chunks_exact_mut(m)
        .zip(learner_postures.chunks_exact(m))
    {
        model.to_physical(v, q);
    }
    run(model, targets, postures, Some(steps), seconds)
}

/// g(x*), then damped least squares from there, each target on its own.
pub fn learned_and_refined(
    model: &IkModel,
    targets: &[f64],
    options: &RefineOptions,
    min_seconds: f64,
) -> MethodRun {
    let (n, m) = (model.inputs(), model.joints());
    let count = targets.len() / n;
    let mut postures = vec![0.0; count * m];
    let mut steps = vec![0; count];
    let seconds = seconds_per_pass(min_seconds, || {
        for ((target, q), s) in targets
            .chunks_exact(n)
            .zip(postures.chunks_exact_mut(m))
            .zip(&mut steps)
        {
            model.solve(target, q);
            *s = model.refine(target, q, options).steps;
        }
    });
    run(model, targets, postures, Some(steps), seconds)
}

/// `solver` from the home posture, each target on its own.
pub fn numeric_from_home(
    model: &IkModel,
    solver: &mut dyn NumericIk,
    targets: &[f64],
    min_seconds: f64,
) -> MethodRun {
    let (n, m) = (model.inputs(), model.joints());
    let home = model.home();
    let count = targets.len() / n;
    let mut postures = vec![0.0; count * m];
    let seconds = seconds_per_pass(min_seconds, || {
        for (target, q) in targets.chunks_exact(n).zip(postures.chunks_exact_mut(m)) {
            q.copy_from_slice(&home);
            solver.solve_from(target, q);
        }
    });
    run(model, targets, postures, None, seconds)
}

/// The smallest error damped least squares leaves from any of `restarts` random postures
/// (uniform within the joints' ranges, `seed`), stopping at the first within the tolerance,
/// for the targets `wanted` says; infinity for the others.
pub fn dls_from_random_starts(
    model: &IkModel,
    targets: &[f64],
    wanted: &[bool],
    restarts: usize,
    seed: u64,
    options: &RefineOptions,
) -> Vec<f64> {
    let (n, m) = (model.inputs(), model.joints());
    let robot = model.robot();
    let observation = model.observation();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut q = vec![0.0; m];
    let mut x = vec![0.0; n];
    targets
        .chunks_exact(n)
        .zip(wanted)
        .map(|(target, &wanted)| {
            let mut best = f64::INFINITY;
            for _ in 0..if wanted { restarts } else { 0 } {
                for (i, qi) in q.iter_mut().enumerate() {
                    let (lo, hi) = robot.motor_range(i);
                    *qi = rng.random_range(lo..=hi);
                }
                refine(robot, observation, target, &mut q, options);
                robot.observe(observation, &q, &mut x);
                let error = x
                    .iter()
                    .zip(target)
                    .map(|(a, b)| (a - b).powi(2))
                    .sum::<f64>()
                    .sqrt();
                best = best.min(error);
                if best <= options.tolerance_m {
                    break;
                }
            }
            best
        })
        .collect()
}

/// Whether each joint of the model's robot slides (prismatic) rather than turns.
pub fn prismatic_joints(robot: &Robot) -> Vec<bool> {
    match robot {
        Robot::Planar(arm) => vec![false; arm.joints()],
        Robot::Tree(t) => t
            .tree
            .active()
            .iter()
            .map(|j| j.kind == crate::engine::JointKind::Prismatic)
            .collect(),
    }
}
