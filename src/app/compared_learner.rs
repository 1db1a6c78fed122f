//! The compared learner of compare mode: stepped by the learner thread in lockstep with the
//! main one, epoch for epoch, so both are always shown at the same epoch and the same pace;
//! a learner of the other learning (batch beside online) keeps up sample for sample instead,
//! an epoch whenever the main learner has learned from as many samples as it holds.

use std::sync::{Arc, Mutex};

use crate::engine::Snapshot;
use crate::experiment::Config;
use crate::experiment::restart::needs_new_learner;
use crate::experiment::stepped_trial::SteppedTrial;

use super::compare::Variant;
use super::history::History;

pub struct ComparedLearner {
    pub variant: Variant,
    pub config: Config,
    pub trial: SteppedTrial,
    /// Shared with the window's timeline, kept at the same epochs as the main history.
    pub history: Arc<Mutex<History>>,
}

impl ComparedLearner {
    /// A learner for the main learner's `base` config with `variant`'s change, at epoch 0.
    pub fn new(variant: Variant, base: &Config, history: Arc<Mutex<History>>) -> Self {
        let config = variant.apply(base);
        let trial = SteppedTrial::new(&config, 0);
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
        self.trial = SteppedTrial::new(&self.config, 0);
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

    /// Steps on to where `main` is (the same step, or as many samples when the two learn
    /// differently), and keeps the snapshot if the history keeps that step. A learner that
    /// diverged stays where it stopped.
    pub fn keep_up_with(&mut self, main: &SteppedTrial) {
        if self.config.learning == main.learning() {
            self.trial.advance_to(main.steps());
        } else {
            self.trial.advance_to_samples(main.samples());
        }
        let at = self.trial.steps();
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
