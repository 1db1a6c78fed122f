//! The compared learner of compare mode: stepped by the learner thread in lockstep with the
//! main one, epoch for epoch, so both are always shown at the same epoch and the same pace;
//! a learner of the other learning (batch beside online) keeps up sample for sample instead,
//! an epoch whenever the main learner has learned from as many samples as it holds.

use std::sync::{Arc, Mutex};

use crate::engine::Snapshot;
use crate::experiment::Config;
use crate::experiment::restart::needs_new_learner;
use crate::experiment::stepped_trial::SteppedTrial;

use super::config_difference::carried_over;
use super::history::History;

pub struct ComparedLearner {
    pub config: Config,
    pub trial: SteppedTrial,
    /// Shared with the window's timeline, kept at the same epochs as the main history.
    pub history: Arc<Mutex<History>>,
}

impl ComparedLearner {
    /// A learner of `config`, at epoch 0.
    pub fn new(config: Config, history: Arc<Mutex<History>>) -> Self {
        let trial = SteppedTrial::new(&config, 0);
        let mut compared = Self {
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

    /// Takes the main learner's change from `before` to `after`, except in the keys the two
    /// differ in (`carried_over`). Returns whether the model carried over (else the caller
    /// restarts both, to keep them in step).
    pub fn retune(&mut self, before: &Config, after: &Config) -> bool {
        let next = carried_over(before, after, &self.config).unwrap_or_else(|| self.config.clone());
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::config_difference::differing_keys;
    use crate::experiment::ConfigSource;
    use crate::experiment::learning::Learning;

    fn load(preset: &str, sets: &[&str]) -> Config {
        ConfigSource::preset(preset, sets).load().expect("valid")
    }

    #[test]
    fn a_second_learner_of_any_keys_keeps_up_with_the_first() {
        let first = load("fig7-height", &[]);
        let mut main = SteppedTrial::new(&first, 0);
        main.advance_to(3);
        let seconds = [
            load("fig7-height", &["strategy=motor"]),
            load("fig7-height", &["variations=40", "range_rad=0.4"]),
            load("fig7-height", &["joints=3", "degree=5", "seed=9"]),
            load(
                "fig7-height",
                &["solver=least-squares", "noise_joint_rad=0.01"],
            ),
            load("fig7-height", &["learning=online"]),
            load("fig8-position", &[]),
            load("fig10-humanoid", &[]),
        ];
        for second in seconds {
            assert!(!differing_keys(&first, &second).is_empty());
            let history = Arc::new(Mutex::new(History::default()));
            let mut compared = ComparedLearner::new(second.clone(), history);
            compared.keep_up_with(&main);
            assert_eq!(compared.config, second);
            match second.learning {
                Learning::Batch => assert_eq!(compared.trial.steps(), 3, "epoch for epoch"),
                Learning::Online => assert_eq!(compared.trial.samples(), main.samples()),
            }
        }
    }

    #[test]
    fn a_change_to_the_first_learner_keeps_the_seconds_difference() {
        let first = load("fig7-height", &[]);
        let second = load("fig7-height", &["strategy=motor"]);
        let history = Arc::new(Mutex::new(History::default()));
        let mut compared = ComparedLearner::new(second, history);
        let after = load("fig7-height", &["variations=7"]);
        assert!(
            compared.retune(&first, &after),
            "a live key keeps the model"
        );
        assert_eq!(
            compared.config,
            load("fig7-height", &["strategy=motor", "variations=7"])
        );
    }
}
