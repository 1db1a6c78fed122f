//! A snapshot of a learner: plain data, `Clone + Send`, everything a view needs to draw one
//! frame (the model, the latest epoch's samples and weights, the error history) and nothing
//! tied to the learner's thread.

use crate::engine::learn::learner::{Learner, LearnerParams};
use crate::engine::learn::metrics::{PerformanceError, commanded};
use crate::engine::learn::model::inverse_estimate::InverseEstimate;
use crate::engine::learn::model::learned_model::LearnedModel;
use crate::engine::learn::online::online_learner::OnlineLearner;
use crate::engine::learn::online::online_marks::OnlineMarks;
use crate::engine::learn::samples::EpochSamples;

/// What a learner shows at one epoch, copied out of it so another thread can draw it.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    /// The parameters the learner runs with.
    pub params: LearnerParams,
    /// The inverse estimate g(x*) after epoch `epoch`.
    pub model: LearnedModel,
    /// The number of epochs learned so far.
    pub epoch: u64,
    /// The epoch, counted from 1, whose update made the model non-finite, if one did.
    pub diverged_at: Option<u64>,
    /// The samples of epoch `epoch` (empty at epoch 0).
    pub samples: EpochSamples,
    /// The performance error now.
    pub error: PerformanceError,
    /// (epoch, error) at every evaluation so far, oldest first.
    pub history: Vec<(u64, PerformanceError)>,
    /// The samples one step learns from: an epoch's, or 1 online, where `epoch` counts
    /// samples.
    pub samples_per_step: u64,
    /// Online learning's marks at the latest sample; None in batch learning.
    pub online: Option<OnlineMarks>,
}

impl Snapshot {
    /// Copies what `learner` shows now; `history` is the owner's record of past evaluations.
    pub fn capture(learner: &Learner, history: &[(u64, PerformanceError)]) -> Self {
        Self {
            params: learner.params().clone(),
            model: learner.model().clone(),
            epoch: learner.epoch(),
            diverged_at: learner.diverged_at(),
            samples: learner.samples().clone(),
            error: learner.error(),
            history: history.to_vec(),
            samples_per_step: learner.samples_per_epoch() as u64,
            online: None,
        }
    }

    /// What an online learner shows now, drawn with `params` (the same robot, targets and
    /// home in batch terms); its epoch counts samples and it holds no epoch samples.
    pub fn of_online(
        params: LearnerParams,
        learner: &OnlineLearner,
        marks: OnlineMarks,
        history: &[(u64, PerformanceError)],
        diverged_at: Option<u64>,
    ) -> Self {
        Self {
            params,
            model: learner.model().clone(),
            epoch: learner.samples(),
            diverged_at,
            samples: EpochSamples::default(),
            error: learner.error(),
            history: history.to_vec(),
            samples_per_step: 1,
            online: Some(marks),
        }
    }

    /// Whether this is an online learner's, counting samples rather than epochs.
    pub fn is_online(&self) -> bool {
        self.online.is_some()
    }

    /// g(x*) for one target: the posture the estimate commands, joint limits applied.
    pub fn posture(&self, target: &[f64]) -> Vec<f64> {
        let mut q = vec![0.0; self.model.joints()];
        commanded(
            &self.params.robot,
            &self.model,
            target,
            &mut Vec::new(),
            &mut q,
        );
        q
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_send<T: Send + Clone + 'static>() {}

    #[test]
    fn snapshot_is_plain_data_of_the_latest_epoch() {
        assert_send::<Snapshot>();
        let mut learner = Learner::new(crate::engine::learn::learner::height_params(), 1, 0);
        let before = Snapshot::capture(&learner, &[]);
        assert!(before.samples.is_empty() && before.epoch == 0);
        learner.run(5);
        let history = [(0, before.error), (5, learner.error())];
        let after = Snapshot::capture(&learner, &history);
        assert_eq!(after.epoch, 5);
        assert_eq!(after.samples.len(), 20 * 26);
        assert_eq!(after.history.len(), 2);
        assert_ne!(after.model, before.model);
        // The posture at the home height is close to the home posture early on.
        let q = after.posture(&[0.0]);
        assert!(q.iter().all(|qi| qi.abs() < 0.3), "{q:?}");
    }
}
