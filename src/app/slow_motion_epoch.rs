//! The epoch after a kept moment, learned again for slow motion exactly as the learner learned
//! it (or would have): resumed from the moment's model at its random stream's position, or,
//! where the history does not know that position, learned again from epoch 0. Either runs on a
//! thread of its own, so the window goes on drawing and can say how far it got.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, TryRecvError, channel};

use thiserror::Error;

use crate::engine::{Learner, LearnerState, Snapshot};
use crate::experiment::record::RecordedTrial;

/// The trial a window's learner runs (`SteppedTrial::new(config, 0)`).
const WINDOW_TRIAL: u64 = 0;

#[derive(Clone, Debug, Error, PartialEq)]
pub enum NextEpochError {
    #[error("stopped")]
    Stopped,
    #[error("epoch {0}'s model does not fit the learner's settings")]
    DoesNotFit(u64),
    #[error(
        "the settings changed before epoch {0}: learned again from epoch 0 they give another \
         model, so the epoch after it cannot be shown as it was learned"
    )]
    SettingsChanged(u64),
    #[error("the model diverged at epoch {0}: no epoch follows it")]
    Diverged(u64),
    #[error("the learning thread stopped unexpectedly")]
    Lost,
}

/// The snapshot of the epoch after `before`, a moment of a window's learner seeded with
/// `seed`, as that learner computed it: resumed from `before`'s model at `stream_position`
/// when known, otherwise learned again from epoch 0 with `before`'s settings (and refused if
/// that does not reach `before`'s model bit for bit). `going_on(epoch)` hears of each epoch
/// learned again and stops the work by returning false.
pub fn next_epoch(
    before: &Snapshot,
    seed: u64,
    stream_position: Option<u128>,
    mut going_on: impl FnMut(u64) -> bool,
) -> Result<Snapshot, NextEpochError> {
    if before.diverged_at.is_some() {
        return Err(NextEpochError::Diverged(before.epoch));
    }
    let mut trial = match stream_position {
        Some(stream_position) => {
            let state = LearnerState {
                epoch: before.epoch,
                parameters: before.model.parameters().into_owned(),
                stream_position,
                diverged_at: None,
            };
            let learner = Learner::resume(before.params.clone(), seed, WINDOW_TRIAL, &state)
                .ok_or(NextEpochError::DoesNotFit(before.epoch))?;
            RecordedTrial::resume(learner, before.history.clone())
        }
        None => {
            // As `RecordedTrial::new` starts it.
            let learner = Learner::new(before.params.clone(), seed, WINDOW_TRIAL);
            let start = vec![(0, learner.error())];
            let mut trial = RecordedTrial::resume(learner, start);
            for epoch in 1..=before.epoch {
                if !going_on(epoch) {
                    return Err(NextEpochError::Stopped);
                }
                trial.advance_to(epoch);
            }
            if !same_bits(
                &trial.learner().model().parameters(),
                &before.model.parameters(),
            ) {
                return Err(NextEpochError::SettingsChanged(before.epoch));
            }
            trial
        }
    };
    trial.advance_to(before.epoch + 1);
    Ok(trial.snapshot())
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// `next_epoch` on a thread of its own; dropped, it stops the work.
pub struct NextEpochWork {
    before: Arc<Snapshot>,
    /// Whether it learns again from epoch 0 (rather than one epoch from `before`).
    from_start: bool,
    learned: Arc<AtomicU64>,
    stop: Arc<AtomicBool>,
    result: Receiver<Result<Snapshot, NextEpochError>>,
}

impl NextEpochWork {
    pub fn start(before: Arc<Snapshot>, seed: u64, stream_position: Option<u128>) -> Self {
        let learned = Arc::new(AtomicU64::new(0));
        let stop = Arc::new(AtomicBool::new(false));
        let (send, result) = channel();
        let (thread_before, thread_learned, thread_stop) =
            (Arc::clone(&before), Arc::clone(&learned), Arc::clone(&stop));
        // Should the thread not start, its sender goes with it and `finished` says so.
        let _ = std::thread::Builder::new()
            .name("babble-slow-motion".into())
            .spawn(move || {
                let next = next_epoch(&thread_before, seed, stream_position, |epoch| {
                    thread_learned.store(epoch, Ordering::Relaxed);
                    !thread_stop.load(Ordering::Relaxed)
                });
                // The window may have stopped waiting for it.
                let _ = send.send(next);
            });
        Self {
            before,
            from_start: stream_position.is_none(),
            learned,
            stop,
            result,
        }
    }

    /// The moment the epoch follows.
    pub fn before(&self) -> &Arc<Snapshot> {
        &self.before
    }

    /// The epoch being learned.
    pub fn epoch(&self) -> u64 {
        self.before.epoch + 1
    }

    /// What the window says while it waits.
    pub fn progress(&self) -> String {
        let epoch = self.epoch();
        match self.from_start {
            true => format!(
                "computing epoch {epoch}… from epoch 0: {} of {}",
                self.learned.load(Ordering::Relaxed),
                self.before.epoch
            ),
            false => format!("computing epoch {epoch}…"),
        }
    }

    /// The epoch's snapshot once learned, or why it cannot be; None while still learning.
    pub fn finished(&self) -> Option<Result<Snapshot, NextEpochError>> {
        match self.result.try_recv() {
            Ok(next) => Some(next),
            Err(TryRecvError::Empty) => None,
            Err(TryRecvError::Disconnected) => Some(Err(NextEpochError::Lost)),
        }
    }
}

impl Drop for NextEpochWork {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
    }
}

#[cfg(test)]
mod tests {
    use std::time::{Duration, Instant};

    use super::*;
    use crate::app::history::History;
    use crate::experiment::ConfigSource;
    use crate::experiment::stepped_trial::SteppedTrial;

    fn bits(values: &[f64]) -> Vec<u64> {
        values.iter().map(|v| v.to_bits()).collect()
    }

    /// `next` is `reference` bit for bit.
    fn assert_same(next: &Snapshot, reference: &Snapshot) {
        assert_eq!(next, reference);
        assert_eq!(
            bits(&next.model.parameters()),
            bits(&reference.model.parameters())
        );
        for (a, b) in [
            (&next.samples.observed, &reference.samples.observed),
            (&next.samples.commands, &reference.samples.commands),
            (&next.samples.weights, &reference.samples.weights),
        ] {
            assert_eq!(bits(a), bits(b));
        }
        assert_eq!(
            next.error.mean_m.to_bits(),
            reference.error.mean_m.to_bits()
        );
    }

    #[test]
    fn the_epoch_after_a_kept_moment_is_the_one_the_learner_learned() {
        let config = ConfigSource::preset("fig7-height", &[])
            .load()
            .expect("preset");
        // The window's learner, its history kept as the learner thread keeps it.
        let mut trial = SteppedTrial::new(&config, 0);
        let mut history = History::default();
        history.offer_trial(&trial);
        for epoch in 1..=300 {
            trial.advance_to(epoch);
            history.offer_trial(&trial);
        }
        let kept = history.kept();
        let at = (0..kept.len() - 1)
            .find(|&i| kept[i].epoch > 100 && kept[i + 1].epoch != kept[i].epoch + 1)
            .expect("a kept moment past epoch 100 with no kept epoch after it");
        let before = Arc::clone(&kept[at]);
        let epoch = before.epoch;
        // The epoch as the learner learned it, from a learner that went through it.
        let mut reference = SteppedTrial::new(&config, 0);
        reference.advance_to(epoch);
        assert_eq!(
            reference.snapshot(),
            *before,
            "the kept moment is epoch {epoch}"
        );
        reference.advance_to(epoch + 1);
        let reference = reference.snapshot();

        let stream = history.stream_position(at);
        assert!(
            stream.is_some(),
            "the history knows the stream at epoch {epoch}"
        );
        let resumed = next_epoch(&before, config.seed, stream, |_| true).expect("resumed");
        assert_same(&resumed, &reference);
        let mut heard = 0;
        let again = next_epoch(&before, config.seed, None, |e| {
            heard = e;
            true
        })
        .expect("learned again from epoch 0");
        assert_eq!(heard, epoch);
        assert_same(&again, &reference);

        // On a thread of its own, as the window asks for it.
        let work = NextEpochWork::start(Arc::clone(&before), config.seed, stream);
        assert_eq!(work.epoch(), epoch + 1);
        let begun = Instant::now();
        let next = loop {
            if let Some(next) = work.finished() {
                break next.expect("learned");
            }
            assert!(begun.elapsed() < Duration::from_secs(20), "never finished");
            std::thread::sleep(Duration::from_millis(5));
        };
        assert_same(&next, &reference);
        // Without the stream's position it learns again from epoch 0, and says how far it got.
        let work = NextEpochWork::start(before, config.seed, None);
        assert!(
            work.progress()
                .starts_with(&format!("computing epoch {}… from epoch 0", epoch + 1)),
            "{}",
            work.progress()
        );
    }

    #[test]
    fn what_cannot_be_learned_again_exactly_is_refused() {
        let config = ConfigSource::preset("fig7-height", &[])
            .load()
            .expect("preset");
        let mut trial = SteppedTrial::new(&config, 0);
        trial.advance_to(20);
        let before = trial.snapshot();
        // Settings other than those the epochs before it ran with.
        let mut changed = before.clone();
        changed.params.learning_rate /= 2.0;
        assert_eq!(
            next_epoch(&changed, config.seed, None, |_| true),
            Err(NextEpochError::SettingsChanged(20))
        );
        assert_eq!(
            next_epoch(&before, config.seed, None, |epoch| epoch < 5),
            Err(NextEpochError::Stopped)
        );
        let mut diverged = before;
        diverged.diverged_at = Some(20);
        assert_eq!(
            next_epoch(&diverged, config.seed, Some(0), |_| true),
            Err(NextEpochError::Diverged(20))
        );
    }
}
