//! One trial stepped epoch by epoch with its error history, for drawing: the history is denser
//! early on (every epoch up to 100, every 10 up to 1000, ...) so a log-epoch curve is smooth.
//!
//! The history is bounded however long the trial runs (a window runs past `epochs`): 100
//! points below epoch 100, then 90 per decade, so 461 by epoch 10⁶ and fewer than 1640 by any
//! epoch a u64 holds. `record_now` adds points off the schedule; the window never calls it.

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

    /// The trial as it was: `learner` (resumed from its state) and its error history.
    pub fn resume(learner: Learner, history: Vec<(u64, PerformanceError)>) -> Self {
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
            let scheduled = next_on_schedule(now);
            self.learner.run(scheduled.min(epoch) - now);
            // Only on the schedule, so stepping one epoch at a time costs no extra evaluations.
            if self.learner.epoch() == scheduled {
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

/// The first epoch after `now` at which the history records the error.
pub(super) fn next_on_schedule(now: u64) -> u64 {
    let spacing = spacing_after(now);
    (now / spacing + 1).saturating_mul(spacing)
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

    /// Epochs on the schedule from 0 to `last`, as `advance_to` visits them.
    fn schedule_up_to(last: u64) -> Vec<u64> {
        std::iter::successors(Some(0), |&now| Some(next_on_schedule(now)))
            .take_while(|&t| t <= last)
            .collect()
    }

    #[test]
    fn history_follows_the_schedule_and_stays_bounded() {
        let config = ConfigSource::preset("fig7-height", &[])
            .load()
            .expect("preset");
        let mut trial = RecordedTrial::new(&config, 0);
        trial.advance_to(1200);
        let epochs: Vec<u64> = trial.history().iter().map(|(t, _)| *t).collect();
        assert_eq!(
            epochs,
            schedule_up_to(1200),
            "one point per scheduled epoch"
        );
        // So the history's length by epoch E is the schedule's.
        assert_eq!(schedule_up_to(99).len(), 100);
        assert_eq!(schedule_up_to(999).len(), 190, "90 in the decade 100..1000");
        assert_eq!(schedule_up_to(1_000_000).len(), 461);
        assert_eq!(schedule_up_to(1_000_000_000_000_000_000).len(), 1541);
        assert!(schedule_up_to(u64::MAX - 1).len() < 1640);
    }
}
