//! A trial of either learning, stepped for drawing: batch learning steps an epoch at a time,
//! online learning a sample at a time. Both count the samples they have learned from, so two
//! trials of different learning can be kept on one sample axis.

use super::config::Config;
use super::learning::Learning;
use super::online_record::OnlineRecord;
use super::record::RecordedTrial;
use crate::engine::learn::learner::LearnerState;
use crate::engine::learn::online::online_state::OnlineState;
use crate::engine::{PerformanceError, Snapshot};

pub enum SteppedTrial {
    Batch {
        trial: Box<RecordedTrial>,
        /// The samples one epoch makes.
        epoch_samples: u64,
    },
    Online(Box<OnlineRecord>),
}

/// Where a trial's learner is, to save and resume it.
#[derive(Clone, Debug, PartialEq)]
pub enum TrialState {
    Batch(LearnerState),
    Online(Box<OnlineState>),
}

impl TrialState {
    /// The learner's own steps: epochs, or samples online.
    pub fn steps(&self) -> u64 {
        match self {
            TrialState::Batch(s) => s.epoch,
            TrialState::Online(s) => s.samples,
        }
    }
}

impl SteppedTrial {
    /// Trial `trial` of `config`, at its start.
    pub fn new(config: &Config, trial: u64) -> Self {
        match config.learning {
            Learning::Batch => Self::batch(config, RecordedTrial::new(config, trial)),
            Learning::Online => Self::Online(Box::new(OnlineRecord::new(config, trial))),
        }
    }

    /// `trial`, a batch trial of `config`.
    pub fn batch(config: &Config, trial: RecordedTrial) -> Self {
        Self::Batch {
            trial: Box::new(trial),
            epoch_samples: config.epoch_samples(),
        }
    }

    pub fn learning(&self) -> Learning {
        match self {
            Self::Batch { .. } => Learning::Batch,
            Self::Online(_) => Learning::Online,
        }
    }

    /// Epochs, or samples online.
    pub fn steps(&self) -> u64 {
        match self {
            Self::Batch { trial, .. } => trial.epoch(),
            Self::Online(record) => record.samples(),
        }
    }

    /// The samples learned from so far.
    pub fn samples(&self) -> u64 {
        match self {
            Self::Batch {
                trial,
                epoch_samples,
            } => trial.epoch().saturating_mul(*epoch_samples),
            Self::Online(record) => record.samples(),
        }
    }

    /// What one step learns from: an epoch's samples, or one.
    pub fn samples_per_step(&self) -> u64 {
        match self {
            Self::Batch { epoch_samples, .. } => *epoch_samples,
            Self::Online(_) => 1,
        }
    }

    /// Steps to `steps` (no further if it diverges), recording the error on the way.
    pub fn advance_to(&mut self, steps: u64) {
        match self {
            Self::Batch { trial, .. } => trial.advance_to(steps),
            Self::Online(record) => record.advance_to(steps),
        }
    }

    /// Steps on to the last step at or before `samples` learned from.
    pub fn advance_to_samples(&mut self, samples: u64) {
        let per_step = self.samples_per_step().max(1);
        self.advance_to(samples / per_step);
    }

    /// Records the error now, on the schedule or not.
    pub fn record_now(&mut self) {
        match self {
            Self::Batch { trial, .. } => trial.record_now(),
            Self::Online(record) => record.record_now(),
        }
    }

    /// The step at which the model became non-finite, if it did.
    pub fn diverged_at(&self) -> Option<u64> {
        match self {
            Self::Batch { trial, .. } => trial.learner().diverged_at(),
            Self::Online(record) => record.diverged_at(),
        }
    }

    /// Applies `config` live if it can (batch: see `Learner::retune`); false if it needs a
    /// new learner. An online learner takes no change live, so it is asked only when
    /// `restart::needs_new_learner` found nothing it reads changed: it goes on as it is.
    pub fn retune(&mut self, config: &Config) -> bool {
        match self {
            Self::Batch { trial, .. } => trial.retune(config),
            Self::Online(_) => true,
        }
    }

    /// The error history, (step, error), oldest first.
    pub fn history(&self) -> &[(u64, PerformanceError)] {
        match self {
            Self::Batch { trial, .. } => trial.history(),
            Self::Online(record) => record.history(),
        }
    }

    pub fn snapshot(&self) -> Snapshot {
        let mut snapshot = match self {
            Self::Batch { trial, .. } => trial.snapshot(),
            Self::Online(record) => record.snapshot(),
        };
        snapshot.samples_per_step = self.samples_per_step();
        snapshot
    }

    /// Where the learner is, to save it.
    pub fn state(&self) -> TrialState {
        match self {
            Self::Batch { trial, .. } => TrialState::Batch(trial.learner().state()),
            Self::Online(record) => TrialState::Online(Box::new(record.learner().state())),
        }
    }
}
