//! `babble bench`: single-threaded learner throughput on the paper's standard setups.

use std::time::{Duration, Instant};

use serde::Serialize;

use super::config_source::ConfigSource;
use super::error::ConfigError;
use crate::engine::Learner;

/// A setup to measure: a name and the `--set`s that make it from the defaults.
pub struct BenchCase {
    pub name: &'static str,
    pub overrides: &'static [&'static str],
}

/// height m = 2, position m = 3 and position m = 50, all P = 3, V = 20, and the humanoid's 3-D
/// hand position (m = 15, n = 3, K = 50, L = 10, V = 25), each with both solvers.
pub const CASES: &[BenchCase] = &[
    BenchCase {
        name: "height m=2 gradient",
        overrides: &["task=height", "joints=2", "solver=gradient"],
    },
    BenchCase {
        name: "height m=2 least-squares",
        overrides: &["task=height", "joints=2", "solver=least-squares"],
    },
    BenchCase {
        name: "position m=3 gradient",
        overrides: &["task=position", "joints=3", "solver=gradient"],
    },
    BenchCase {
        name: "position m=3 least-squares",
        overrides: &["task=position", "joints=3", "solver=least-squares"],
    },
    BenchCase {
        name: "position m=50 gradient",
        overrides: &["task=position", "joints=50", "solver=gradient"],
    },
    BenchCase {
        name: "position m=50 least-squares",
        overrides: &["task=position", "joints=50", "solver=least-squares"],
    },
    BenchCase {
        name: "humanoid15 gradient",
        overrides: HUMANOID_GRADIENT,
    },
    BenchCase {
        name: "humanoid15 least-squares",
        overrides: HUMANOID_LEAST_SQUARES,
    },
];

/// The fig10-humanoid setup from the defaults.
const HUMANOID_GRADIENT: &[&str] = &[
    "robot=humanoid15",
    "waypoints=50",
    "steps=10",
    "variations=25",
    "solver=gradient",
];
const HUMANOID_LEAST_SQUARES: &[&str] = &[
    "robot=humanoid15",
    "waypoints=50",
    "steps=10",
    "variations=25",
    "solver=least-squares",
];

#[derive(Clone, Debug, Serialize)]
pub struct BenchResult {
    pub case: String,
    pub epochs: u64,
    pub samples_per_epoch: usize,
    pub wall_secs: f64,
    pub epochs_per_sec: f64,
    pub samples_per_sec: f64,
}

/// How long a case is measured for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Budget {
    /// About this long, in batches of 50 epochs.
    Time(Duration),
    /// Exactly this many epochs: the same work on every run, for instruction counts
    /// (`valgrind --tool=callgrind`).
    Epochs(u64),
}

/// Epochs run before the measurement starts.
pub const WARM_UP_EPOCHS: u64 = 20;

/// The cases whose name contains `filter` (all without one).
pub fn cases_matching(filter: Option<&str>) -> Vec<&'static BenchCase> {
    CASES
        .iter()
        .filter(|c| filter.is_none_or(|f| c.name.contains(f)))
        .collect()
}

/// Runs one case on this thread for `budget`, after a short warm-up.
pub fn measure(case: &BenchCase, budget: Budget) -> Result<BenchResult, ConfigError> {
    let source = ConfigSource {
        overrides: case.overrides.iter().map(|s| s.to_string()).collect(),
        ..Default::default()
    };
    let config = source.load()?;
    // As a trial of `babble run` learns: keeping no samples.
    let mut learner = Learner::new(config.learner_params(), config.seed, 0).without_samples();
    learner.run(WARM_UP_EPOCHS);
    let start = Instant::now();
    let mut epochs = 0;
    match budget {
        // Batches of epochs between clock reads keep the timer out of the measurement.
        Budget::Time(budget) => {
            while start.elapsed() < budget {
                learner.run(50);
                epochs += 50;
            }
        }
        Budget::Epochs(n) => {
            learner.run(n);
            epochs = n;
        }
    }
    let wall_secs = start.elapsed().as_secs_f64();
    let samples_per_epoch = learner.samples_per_epoch();
    Ok(BenchResult {
        case: case.name.to_string(),
        epochs,
        samples_per_epoch,
        wall_secs,
        epochs_per_sec: epochs as f64 / wall_secs,
        samples_per_sec: (epochs as f64 * samples_per_epoch as f64) / wall_secs,
    })
}
