//! One trial as a shard records it: its run, value and trial, every curve point (floats that
//! read back bit for bit) and where it diverged.

use serde::{Deserialize, Serialize};

use super::trial::{CurvePoint, TrialResult};
use crate::engine::PerformanceError;

/// One trial a shard ran: of run `run` (a figure ID, or `sweep`), value `point`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    pub run: String,
    pub point: usize,
    pub trial: usize,
    /// (epoch, mean error m, rms error m, elapsed s) at each evaluation.
    pub curve: Vec<(u64, f64, f64, f64)>,
    pub diverged_at: Option<u64>,
}

impl TrialRecord {
    pub fn new(run: &str, point: usize, result: &TrialResult) -> Self {
        Self {
            run: run.to_string(),
            point,
            trial: result.trial,
            curve: result
                .curve
                .iter()
                .map(|p| (p.epoch, p.error.mean_m, p.error.rms_m, p.elapsed_secs))
                .collect(),
            diverged_at: result.diverged_at,
        }
    }

    /// The trial, its samples worked out as epochs × `epoch_samples` (shards are batch only).
    pub fn result(&self, epoch_samples: u64) -> TrialResult {
        TrialResult {
            trial: self.trial,
            curve: self
                .curve
                .iter()
                .map(|&(epoch, mean_m, rms_m, elapsed_secs)| CurvePoint {
                    epoch,
                    samples: epoch * epoch_samples,
                    error: PerformanceError { mean_m, rms_m },
                    elapsed_secs,
                })
                .collect(),
            diverged_at: self.diverged_at,
        }
    }
}
