//! The compared learner of compare mode: stepped by the learner thread in lockstep with the
//! main one, epoch for epoch, so both are always shown at the same epoch and the same pace.

use std::sync::{Arc, Mutex};

use crate::engine::Snapshot;
use crate::experiment::Config;
use crate::experiment::record::RecordedTrial;
use crate::experiment::restart::needs_new_learner;

use super::compare::Variant;
use super::history::History;

pub struct ComparedLearner {
    pub variant: Variant,
    pub config: Config,
    pub trial: RecordedTrial,
    /// Shared with the window's timeline, kept at the same epochs as the main history.
    pub history: Arc<Mutex<History>>,
}

impl ComparedLearner {
    /// A learner for the main learner's `base` config with `variant`'s change, at epoch 0.
    pub fn new(variant: Variant, base: &Config, history: Arc<Mutex<History>>) -> Self {
        let config = variant.apply(base);
        let trial = RecordedTrial::new(&config, 0);
        let mut compared = Self {
            variant,
            config,
            trial,
            history,
        };
        compared.restart();
        compared
    }

    /// Back to epoch 0 with its config; its history starts again.
    pub fn restart(&mut self) {
        self.trial = RecordedTrial::new(&self.config, 0);
        if let Ok(mut h) = self.history.lock() {
            h.clear();
            h.offer(|| self.trial.snapshot(), 0);
        }
    }

    /// Takes the main learner's new `base` config with its change. Returns whether the model
    /// carried over (else the caller restarts both, to keep them in step).
    pub fn retune(&mut self, base: &Config) -> bool {
        let next = self.variant.apply(base);
        let kept = !needs_new_learner(&self.config, &next) && self.trial.retune(&next);
        self.config = next;
        kept
    }

    /// One epoch, and the snapshot kept if the history keeps that epoch. A learner that
    /// diverged stays where it stopped.
    pub fn advance_to(&mut self, epoch: u64) {
        self.trial.advance_to(epoch);
        let at = self.trial.epoch();
        if History::keeps(at)
            && let Ok(mut h) = self.history.lock()
        {
            h.offer(|| self.trial.snapshot(), at);
        }
    }

    pub fn snapshot(&self) -> Snapshot {
        self.trial.snapshot()
    }
}
