//! `babble bench --ik`: the learned inverse kinematics g(x*) against the numeric IK a
//! roboticist would use instead, on the paper's planar arms, the humanoid and a URDF arm.
//!
//! Each setup is learned first, then every method answers the same targets on this thread:
//! X* and random points in X*'s box (fixed seed). A target is reachable if some method reached
//! it within the tolerance, damped least squares from a few random postures included, so a
//! target no method reaches counts against none.

use std::time::Instant;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::Serialize;

use super::config::Config;
use super::config_source::ConfigSource;
use super::error::ConfigError;
use super::ik_bench_methods::{
    MethodRun, NumericIk, dls_from_home, dls_from_random_starts, learned, learned_and_refined,
    numeric_from_home, prismatic_joints,
};
use super::ik_bench_stats::{Answers, JointJumps, MethodStats, diagonal, reached_by_any};
use crate::engine::Learner;
use crate::ik::{IkModel, ModelError, RefineOptions};

/// A setup to learn and then measure: a preset, the `--set`s on it, and its epochs.
#[derive(Clone, Copy, Debug)]
pub struct IkSetup {
    pub name: &'static str,
    pub preset: &'static str,
    pub overrides: &'static [&'static str],
    /// Enough for an accurate model (about 1 mm on X* for the humanoid) while the whole bench
    /// stays within a minute or two.
    pub epochs: u64,
}

/// Planar m = 10 and m = 50 (Fig. 8's task), the humanoid at P = 3 (Fig. 10) and the UR5.
pub const IK_SETUPS: &[IkSetup] = &[
    IkSetup {
        name: "planar m=10",
        preset: "fig8-position",
        overrides: &["joints=10"],
        epochs: 50_000,
    },
    IkSetup {
        name: "planar m=50",
        preset: "fig8-position",
        overrides: &["joints=50"],
        epochs: 20_000,
    },
    IkSetup {
        name: "humanoid15 P=3",
        preset: "fig10-humanoid",
        overrides: &[],
        epochs: 50_000,
    },
    IkSetup {
        name: "ur5",
        preset: "ur5",
        overrides: &[],
        epochs: 20_000,
    },
];

/// The names of the methods, in the order reported.
pub const LEARNED: &str = "learned g(x*)";
pub const DLS_FROM_HOME: &str = "DLS from home";
pub const LEARNED_AND_REFINED: &str = "learned + refine";
pub const K_FROM_HOME: &str = "k from home";

/// How the measurement runs.
#[derive(Clone, Debug)]
pub struct IkBenchOptions {
    /// Learn every setup for this many epochs instead of its own.
    pub epochs: Option<u64>,
    pub random_targets: usize,
    pub random_seed: u64,
    /// Targets on the line through X*'s box.
    pub line_targets: usize,
    /// Random postures damped least squares starts from for targets no method reached.
    pub restarts: usize,
    /// Each method's pass over a target set is repeated until this much time has gone by.
    pub min_seconds: f64,
    /// Damped least squares, for refining and from home; its tolerance is the success's.
    pub refine: RefineOptions,
}

impl Default for IkBenchOptions {
    fn default() -> Self {
        Self {
            epochs: None,
            random_targets: 10_000,
            random_seed: 1,
            line_targets: 100,
            restarts: 8,
            min_seconds: 0.5,
            refine: RefineOptions {
                tolerance_m: 1e-4,
                ..RefineOptions::default()
            },
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum IkBenchError {
    #[error(transparent)]
    Config(#[from] ConfigError),
    #[error(transparent)]
    Model(#[from] ModelError),
}

/// A setup after learning.
pub struct LearnedSetup {
    pub setup: IkSetup,
    pub config: Config,
    pub model: IkModel,
    pub epochs: u64,
    pub learn_seconds: f64,
}

/// Learns `setup` (its first trial) for its epochs or `epochs`.
pub fn learn(setup: &IkSetup, epochs: Option<u64>) -> Result<LearnedSetup, IkBenchError> {
    let config = ConfigSource::preset(setup.preset, setup.overrides).load()?;
    let epochs = epochs.unwrap_or(setup.epochs);
    let start = Instant::now();
    let mut learner = Learner::new(config.learner_params(), config.seed, 0).without_samples();
    learner.run(epochs);
    let learn_seconds = start.elapsed().as_secs_f64();
    let model = IkModel::from_learned(&config, learner.model(), 0, epochs)?;
    Ok(LearnedSetup {
        setup: *setup,
        config,
        model,
        epochs,
        learn_seconds,
    })
}

/// Learns every setup, as many at once as there are cores.
pub fn learn_all(
    setups: &[IkSetup],
    epochs: Option<u64>,
) -> Result<Vec<LearnedSetup>, IkBenchError> {
    setups.par_iter().map(|s| learn(s, epochs)).collect()
}

/// Every method's figures on one set of targets.
#[derive(Clone, Debug, Serialize)]
pub struct TargetSetReport {
    /// "X*" or "random in box".
    pub targets: &'static str,
    pub count: usize,
    pub reachable: usize,
    /// Reachable only from a random start: no method in the table reached them.
    pub reachable_from_random_starts: usize,
    pub methods: Vec<MethodStats>,
}

/// The largest joint jump along the line through X*'s box, per method.
#[derive(Clone, Debug, Serialize)]
pub struct LineReport {
    pub method: &'static str,
    /// Of the line's targets, the ones the method reached within the tolerance.
    pub reached: usize,
    pub jumps: JointJumps,
}

/// One setup's results.
#[derive(Clone, Debug, Serialize)]
pub struct IkSetupReport {
    pub setup: &'static str,
    pub robot: String,
    pub joints: usize,
    pub inputs: usize,
    pub epochs: u64,
    pub learn_seconds: f64,
    pub target_sets: Vec<TargetSetReport>,
    pub line_targets: usize,
    pub line: Vec<LineReport>,
}

/// `count` points uniform in the box `bounds` (seeded), flattened.
pub fn random_targets(bounds: &[(f64, f64)], count: usize, seed: u64) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..count)
        .flat_map(|_| {
            bounds
                .iter()
                .map(|&(lo, hi)| rng.random_range(lo..=hi))
                .collect::<Vec<_>>()
        })
        .collect()
}

/// Every method's answers to `targets`, in the order reported (the numeric solver's last).
fn answer_all(
    model: &IkModel,
    targets: &[f64],
    options: &IkBenchOptions,
    numeric: Option<&mut dyn NumericIk>,
) -> Vec<(&'static str, MethodRun)> {
    let t = options.min_seconds;
    let mut runs = vec![
        (LEARNED, learned(model, targets, t)),
        (
            DLS_FROM_HOME,
            dls_from_home(model, targets, &options.refine, t),
        ),
        (
            LEARNED_AND_REFINED,
            learned_and_refined(model, targets, &options.refine, t),
        ),
    ];
    if let Some(numeric) = numeric {
        runs.push((K_FROM_HOME, numeric_from_home(model, numeric, targets, t)));
    }
    runs
}

/// Every method on `targets` (n each), and which of them are reachable.
pub fn measure_targets(
    model: &IkModel,
    name: &'static str,
    targets: &[f64],
    options: &IkBenchOptions,
    numeric: Option<&mut dyn NumericIk>,
) -> TargetSetReport {
    let count = targets.len() / model.inputs();
    let tolerance_m = options.refine.tolerance_m;
    let runs = answer_all(model, targets, options, numeric);
    let answers: Vec<&Answers> = runs.iter().map(|(_, r)| &r.answers).collect();
    let mut reachable = reached_by_any(&answers, count, tolerance_m);
    let unreached: Vec<bool> = reachable.iter().map(|r| !r).collect();
    let from_random = dls_from_random_starts(
        model,
        targets,
        &unreached,
        options.restarts,
        options.random_seed,
        &options.refine,
    );
    let mut reachable_from_random_starts = 0;
    for (r, error) in reachable.iter_mut().zip(&from_random) {
        if !*r && *error <= tolerance_m {
            *r = true;
            reachable_from_random_starts += 1;
        }
    }
    TargetSetReport {
        targets: name,
        count,
        reachable: reachable.iter().filter(|&&r| r).count(),
        reachable_from_random_starts,
        methods: runs
            .iter()
            .map(|(method, run)| MethodStats::new(method, &run.answers, &reachable, tolerance_m))
            .collect(),
    }
}

/// The joint jumps of every method along `count` targets on the diagonal of X*'s box.
fn measure_line(
    model: &IkModel,
    bounds: &[(f64, f64)],
    options: &IkBenchOptions,
    numeric: Option<&mut dyn NumericIk>,
) -> Vec<LineReport> {
    let targets = diagonal(bounds, options.line_targets);
    let once = IkBenchOptions {
        min_seconds: 0.0,
        ..options.clone()
    };
    let prismatic = prismatic_joints(model.robot());
    answer_all(model, &targets, &once, numeric)
        .into_iter()
        .map(|(method, run)| LineReport {
            method,
            reached: run
                .answers
                .errors_m
                .iter()
                .filter(|&&e| e <= options.refine.tolerance_m)
                .count(),
            jumps: JointJumps::along(&run.postures, &prismatic),
        })
        .collect()
}

/// The solver again, for one more measurement.
fn reborrow<'a>(numeric: &'a mut Option<&mut dyn NumericIk>) -> Option<&'a mut dyn NumericIk> {
    numeric.as_mut().map(|n| &mut **n as &mut dyn NumericIk)
}

/// Every method on X*, on random targets in its box, and along the line through it.
pub fn measure(
    learned: &LearnedSetup,
    options: &IkBenchOptions,
    mut numeric: Option<&mut dyn NumericIk>,
) -> IkSetupReport {
    let model = &learned.model;
    let lattice = learned.config.targets();
    let bounds = lattice.bounds();
    let random = random_targets(&bounds, options.random_targets, options.random_seed);
    let target_sets = vec![
        measure_targets(
            model,
            "X*",
            &lattice.evaluation_points(),
            options,
            reborrow(&mut numeric),
        ),
        measure_targets(
            model,
            "random in box",
            &random,
            options,
            reborrow(&mut numeric),
        ),
    ];
    let line = measure_line(model, &bounds, options, numeric);
    IkSetupReport {
        setup: learned.setup.name,
        robot: learned.config.robot.clone(),
        joints: model.joints(),
        inputs: model.inputs(),
        epochs: learned.epochs,
        learn_seconds: learned.learn_seconds,
        target_sets,
        line_targets: options.line_targets,
        line,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 3-joint arm after a short run, on targets inside and outside its reach: successes come
    /// from the errors, and a target out of reach is neither reachable nor a success.
    #[test]
    fn a_target_out_of_reach_counts_as_no_success() {
        let setup = IkSetup {
            name: "tiny",
            preset: "fig8-position",
            overrides: &["joints=3"],
            epochs: 300,
        };
        let learned = learn(&setup, None).expect("learns");
        let options = IkBenchOptions {
            min_seconds: 0.0,
            restarts: 2,
            ..IkBenchOptions::default()
        };
        // Two targets within the 1 m arm's reach, one 1.5 m from its base.
        let targets = [0.3, 0.4, 0.0, 0.6, 1.5, 0.0];
        let report = measure_targets(&learned.model, "tiny", &targets, &options, None);
        assert_eq!(report.count, 3);
        assert_eq!(report.reachable, 2, "{report:?}");
        assert_eq!(report.methods.len(), 3);
        for stats in &report.methods {
            assert!(stats.successes <= 2, "{stats:?}");
            assert!(
                stats.worst_error_m >= 0.5 - 1e-9,
                "the far target stays far"
            );
            assert_eq!(stats.success_share, stats.successes as f64 / 3.0);
            assert_eq!(stats.reachable_success_share, stats.successes as f64 / 2.0);
        }
        let refined = &report.methods[2];
        assert_eq!(refined.method, LEARNED_AND_REFINED);
        assert_eq!(refined.successes, 2, "{refined:?}");
        assert!(refined.mean_steps.is_some());
        assert_eq!(report.methods[0].mean_steps, None);
    }

    #[test]
    fn random_targets_fill_the_box_and_repeat_with_the_seed() {
        let bounds = [(0.0, 1.0), (-2.0, -1.0)];
        let a = random_targets(&bounds, 50, 7);
        assert_eq!(a.len(), 100);
        assert_eq!(a, random_targets(&bounds, 50, 7));
        assert!(
            a.chunks_exact(2)
                .all(|p| (0.0..=1.0).contains(&p[0]) && (-2.0..=-1.0).contains(&p[1]))
        );
    }
}
