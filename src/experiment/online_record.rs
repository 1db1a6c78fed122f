//! One online trial stepped sample by sample for drawing: the learner, its error history on the
//! same dense-early schedule as a batch trial's (every sample up to 100, every 10 up to 1000,
//! ...), and where the effector went in the latest samples, for the view's trail.

use std::collections::VecDeque;

use super::config::Config;
use super::record::next_on_schedule;
use crate::engine::learn::online::online_learner::OnlineLearner;
use crate::engine::learn::online::online_marks::TRAIL_SAMPLES;
use crate::engine::{LearnerParams, PerformanceError, Snapshot};

pub struct OnlineRecord {
    learner: OnlineLearner,
    /// The config's batch view of the same robot, targets and home, which the views draw.
    params: LearnerParams,
    history: Vec<(u64, PerformanceError)>,
    trail: VecDeque<[f64; 3]>,
    /// The first evaluation, in samples, at which the model was non-finite.
    diverged_at: Option<u64>,
}

impl OnlineRecord {
    pub fn new(config: &Config, trial: u64) -> Self {
        let learner = OnlineLearner::new(config.online_params(), config.seed, trial)
            .with_goal_selection(config.goal_selection.unwrap_or_default());
        let history = vec![(0, learner.error())];
        Self::resume(config, learner, history)
    }

    /// The trial as it was: `learner` (resumed from its state) and its error history.
    pub fn resume(
        config: &Config,
        learner: OnlineLearner,
        history: Vec<(u64, PerformanceError)>,
    ) -> Self {
        Self {
            learner,
            params: config.learner_params(),
            history,
            trail: VecDeque::with_capacity(TRAIL_SAMPLES),
            diverged_at: None,
        }
    }

    pub fn samples(&self) -> u64 {
        self.learner.samples()
    }

    pub fn learner(&self) -> &OnlineLearner {
        &self.learner
    }

    pub fn history(&self) -> &[(u64, PerformanceError)] {
        &self.history
    }

    pub fn diverged_at(&self) -> Option<u64> {
        self.diverged_at
    }

    /// Learns up to `samples` (no further once diverged), recording the error on the
    /// schedule; the last [`TRAIL_SAMPLES`] one at a time, for the trail.
    pub fn advance_to(&mut self, samples: u64) {
        while self.learner.samples() < samples && self.diverged_at.is_none() {
            let now = self.learner.samples();
            let scheduled = next_on_schedule(now);
            let until = scheduled.min(samples);
            let trailing = samples.saturating_sub(TRAIL_SAMPLES as u64).max(now);
            if trailing < until {
                // Skipped samples are followed by a whole trail of remembered ones, so the
                // trail is always of consecutive samples.
                self.learner.run(trailing - now);
                while self.learner.samples() < until {
                    self.learner.run(1);
                    self.remember_effector();
                }
            } else {
                self.learner.run(until - now);
            }
            if self.learner.samples() == scheduled {
                self.record();
            }
        }
    }

    /// Records the error now, on the schedule or not (e.g. at a frame's sample).
    pub fn record_now(&mut self) {
        self.record();
    }

    fn record(&mut self) {
        let error = self.learner.error();
        let samples = self.learner.samples();
        if !error.is_finite() {
            self.diverged_at.get_or_insert(samples);
            return;
        }
        if self.history.last().map(|(t, _)| *t) != Some(samples) {
            self.history.push((samples, error));
        }
    }

    fn remember_effector(&mut self) {
        if self.trail.len() == TRAIL_SAMPLES {
            self.trail.pop_front();
        }
        let effector = self.params.robot.effector(self.learner.last_command());
        self.trail.push_back(effector);
    }

    pub fn snapshot(&self) -> Snapshot {
        let marks = self.learner.marks(self.trail.iter().copied().collect());
        Snapshot::of_online(
            self.params.clone(),
            &self.learner,
            marks,
            &self.history,
            self.diverged_at,
        )
    }
}
