//! Made-up runs for testing the checks that decide ✓ or ✗: curves chosen so a check holds or
//! fails, with nothing run.

use crate::engine::PerformanceError;
use crate::experiment::{CurvePoint, SweepRun, TrialResult};

/// A trial with mean errors `curve_m` at the given epochs (RMS equal to the mean).
pub fn trial(trial: usize, curve_m: &[(u64, f64)], diverged_at: Option<u64>) -> TrialResult {
    TrialResult {
        trial,
        curve: curve_m
            .iter()
            .map(|&(epoch, mean_m)| CurvePoint {
                epoch,
                samples: 0,
                error: PerformanceError {
                    mean_m,
                    rms_m: mean_m,
                },
                elapsed_secs: 0.0,
            })
            .collect(),
        diverged_at,
    }
}

pub fn run(label: &str, trials: Vec<TrialResult>) -> SweepRun {
    SweepRun {
        label: label.to_string(),
        trials,
    }
}

/// One trial whose error falls linearly from 30 cm at epoch 0 to `end_m`, reached at epoch
/// `to_end` and kept until epoch 2000; evaluated every 100 epochs.
pub fn falling_to(label: &str, to_end: u64, end_m: f64) -> SweepRun {
    let curve: Vec<(u64, f64)> = (0..=20)
        .map(|k| {
            let epoch = k * 100;
            let f = (epoch as f64 / to_end as f64).min(1.0);
            (epoch, 0.3 + (end_m - 0.3) * f)
        })
        .collect();
    run(label, vec![trial(0, &curve, None)])
}

/// `falling_to(label, to_zero, 0)`: epochs to 10 cm are two thirds of `to_zero`.
pub fn falling(label: &str, to_zero: u64) -> SweepRun {
    falling_to(label, to_zero, 0.0)
}
