//! One trial stepped epoch by epoch with its error history, for drawing: the history is denser
//! early on (every epoch up to 100, every 10 up to 1000, ...) so a log-epoch curve is smooth.

use crate::engine::{Learner, PerformanceError, Snapshot};

use super::config::Config;

pub struct RecordedTrial {
    learner: Learner,
    history: Vec<(u64, PerformanceError)>,
}

impl RecordedTrial {
    pub fn new(config: &Config, trial: u64) -> Self {
        let learner = Learner::new(config.learner_params(), config.seed, trial);
        let history = vec![(0, learner.error())];
        Self { learner, history }
    }

    pub fn epoch(&self) -> u64 {
        self.learner.epoch()
    }

    pub fn learner(&self) -> &Learner {
        &self.learner
    }

    /// Applies live parameters (see `Learner::retune`); false if they need a restart.
    pub fn retune(&mut self, config: &Config) -> bool {
        self.learner.retune(config.learner_params())
    }

    /// The error history so far, (epoch, error), oldest first.
    pub fn history(&self) -> &[(u64, PerformanceError)] {
        &self.history
    }

    /// Steps to `epoch` (no further if it diverges), recording the error on the way.
    pub fn advance_to(&mut self, epoch: u64) {
        while self.learner.epoch() < epoch && self.learner.diverged_at().is_none() {
            let now = self.learner.epoch();
            let spacing = spacing_after(now);
            let next = ((now / spacing + 1) * spacing).min(epoch);
            self.learner.run(next - now);
            // Only on the schedule, so stepping one epoch at a time costs no extra evaluations.
            if self.learner.epoch().is_multiple_of(spacing) {
                self.record();
            }
        }
    }

    /// Records the error now, on the schedule or not (e.g. at a frame's epoch).
    pub fn record_now(&mut self) {
        self.record();
    }

    fn record(&mut self) {
        let error = self.learner.error();
        if error.is_finite() && self.history.last().map(|(t, _)| *t) != Some(self.learner.epoch()) {
            self.history.push((self.learner.epoch(), error));
        }
    }

    pub fn snapshot(&self) -> Snapshot {
        Snapshot::capture(&self.learner, &self.history)
    }
}

/// Evaluation spacing after epoch `now`: 1 below 100, 10 below 1000, and so on.
fn spacing_after(now: u64) -> u64 {
    10u64.pow(now.max(1).ilog10().saturating_sub(1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::ConfigSource;

    #[test]
    fn history_is_dense_early_and_sparse_late() {
        let config = ConfigSource {
            preset: Some("fig7-height".into()),
            ..Default::default()
        }
        .load()
        .expect("preset");
        let mut trial = RecordedTrial::new(&config, 0);
        trial.advance_to(250);
        let epochs: Vec<u64> = trial.snapshot().history.iter().map(|(t, _)| *t).collect();
        assert_eq!(&epochs[..4], &[0, 1, 2, 3]);
        assert!(epochs.contains(&99) && epochs.contains(&110) && !epochs.contains(&105));
        assert_eq!(epochs.last(), Some(&250));
        assert_eq!(trial.epoch(), 250);
    }
}
