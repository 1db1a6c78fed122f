//! The window's history: snapshots kept at log-spaced epochs (every epoch up to 10, then about
//! `KEPT_PER_DECADE` a decade), so the timeline can show any of those moments again. It is
//! bounded: at most `MAX_KEPT` snapshots and `MAX_BYTES` of them; past either, the kept moment
//! whose neighbours lie closest on a log-epoch axis gives way, so the history thins evenly
//! rather than losing its start or its end. With each moment of a batch learner it keeps its
//! random stream's position, so the epoch after the moment can be learned again exactly.

use std::sync::Arc;

use crate::engine::{PerformanceError, SampleKind, Snapshot};
use crate::experiment::session::MomentBound;
use crate::experiment::stepped_trial::{SteppedTrial, TrialState};

/// Snapshots kept per tenfold of epochs, once past epoch 10.
pub const KEPT_PER_DECADE: f64 = 20.0;
/// At most this many snapshots...
pub const MAX_KEPT: usize = 240;
/// ...taking at most this much memory (the humanoid's take about 2 MB each).
pub const MAX_BYTES: usize = 256 << 20;
/// What a loaded session's moments may take: the history's bounds, less room for the learner's
/// own moment, which follows them.
pub const SESSION_MOMENTS: MomentBound = MomentBound {
    count: MAX_KEPT - 1,
    bytes: MAX_BYTES,
};

/// Kept snapshots, oldest first, of one learner (cleared when it restarts).
#[derive(Clone, Debug, Default)]
pub struct History {
    kept: Vec<Arc<Snapshot>>,
    /// For each kept moment, the position of its learner's random stream, where known (not for
    /// a loaded session's earlier moments, nor online).
    stream_positions: Vec<Option<u128>>,
    bytes: usize,
}

/// Where on the log-epoch axis an epoch lies (epoch 0 at 0).
fn log_epoch(epoch: u64) -> f64 {
    (epoch as f64 + 1.0).log10()
}

impl History {
    /// Whether the history keeps `epoch`: each epoch up to 10, then the first epoch of each
    /// 1/`KEPT_PER_DECADE` of a decade.
    pub fn keeps(epoch: u64) -> bool {
        if epoch <= 10 {
            return true;
        }
        let bucket = |e: u64| ((e as f64).log10() * KEPT_PER_DECADE).floor();
        bucket(epoch) > bucket(epoch - 1)
    }

    /// A history of `moments` (oldest first), whatever their epochs, within the bounds.
    pub fn restore(&mut self, moments: Vec<Snapshot>) {
        self.clear();
        for snapshot in moments {
            self.push(snapshot, None);
        }
    }

    /// Keeps `snapshot` if its epoch is one `keeps` names and comes after the last kept.
    pub fn offer(&mut self, snapshot: impl FnOnce() -> Snapshot, epoch: u64) {
        if self.takes(epoch) {
            self.push(snapshot(), None);
        }
    }

    /// Keeps `trial`'s moment as `offer` does, with its random stream's position.
    pub fn offer_trial(&mut self, trial: &SteppedTrial) {
        if !self.takes(trial.steps()) {
            return;
        }
        let stream_position = match trial.state() {
            TrialState::Batch(state) => Some(state.stream_position),
            TrialState::Online(_) => None,
        };
        self.push(trial.snapshot(), stream_position);
    }

    fn takes(&self, epoch: u64) -> bool {
        Self::keeps(epoch) && self.kept.last().is_none_or(|s| s.epoch < epoch)
    }

    fn push(&mut self, snapshot: Snapshot, stream_position: Option<u128>) {
        self.bytes += bytes_of(&snapshot);
        self.kept.push(Arc::new(snapshot));
        self.stream_positions.push(stream_position);
        while self.kept.len() > MAX_KEPT || (self.bytes > MAX_BYTES && self.kept.len() > 2) {
            self.thin();
        }
    }

    /// Drops the kept moment (not the first or the last) whose neighbours are closest.
    fn thin(&mut self) {
        let gap = |i: usize| log_epoch(self.kept[i + 1].epoch) - log_epoch(self.kept[i - 1].epoch);
        let Some(i) =
            (1..self.kept.len().saturating_sub(1)).min_by(|&a, &b| gap(a).total_cmp(&gap(b)))
        else {
            return;
        };
        let gone = self.kept.remove(i);
        self.stream_positions.remove(i);
        self.bytes = self.bytes.saturating_sub(bytes_of(&gone));
    }

    pub fn clear(&mut self) {
        self.kept.clear();
        self.stream_positions.clear();
        self.bytes = 0;
    }

    pub fn kept(&self) -> &[Arc<Snapshot>] {
        &self.kept
    }

    /// The random stream's position at the kept moment `index`, if known.
    pub fn stream_position(&self, index: usize) -> Option<u128> {
        self.stream_positions.get(index).copied().flatten()
    }

    /// About how much memory the kept snapshots take.
    pub fn bytes(&self) -> usize {
        self.bytes
    }
}

/// About how much memory a snapshot takes: its samples, model and curve.
fn bytes_of(s: &Snapshot) -> usize {
    let f64s = s.samples.targets.len()
        + s.samples.observed.len()
        + s.samples.commands.len()
        + s.samples.weights.len()
        + s.model.parameters().len();
    let curve = s.history.len() * std::mem::size_of::<(u64, PerformanceError)>();
    std::mem::size_of::<Snapshot>()
        + 8 * f64s
        + s.samples.kinds.len() * std::mem::size_of::<SampleKind>()
        + curve
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::ConfigSource;
    use crate::experiment::record::RecordedTrial;

    #[test]
    fn the_window_page_states_the_historys_bounds() {
        let page = include_str!("../../docs/window.md").replace('\n', " ");
        // The bounds themselves are docs/limits.md's table (`babble limits`).
        let stated = format!(
            "then {KEPT_PER_DECADE} a decade (about {} by epoch 1 000 000)",
            (0..=1_000_000).filter(|&e| History::keeps(e)).count() / 10 * 10,
        );
        assert!(
            page.contains(&stated),
            "docs/window.md should say `{stated}`"
        );
    }

    #[test]
    fn the_first_ten_epochs_then_about_twenty_a_decade_are_kept() {
        let kept: Vec<u64> = (0..=100_000).filter(|&e| History::keeps(e)).collect();
        assert_eq!(&kept[..11], &(0..=10).collect::<Vec<_>>()[..]);
        let in_decade = |lo: u64| kept.iter().filter(|&&e| e > lo && e <= 10 * lo).count();
        for lo in [100, 1000, 10_000] {
            assert_eq!(in_decade(lo), 20, "epochs {lo} to {}", 10 * lo);
        }
        assert!(!History::keeps(11) && History::keeps(12));
    }

    #[test]
    fn the_history_keeps_log_spaced_snapshots_within_its_bounds() {
        let config = ConfigSource::preset("fig7-height", &[])
            .load()
            .expect("preset");
        let mut trial = RecordedTrial::new(&config, 0);
        let mut history = History::default();
        history.offer(|| trial.snapshot(), 0);
        for epoch in 1..=2000 {
            trial.advance_to(epoch);
            history.offer(|| trial.snapshot(), epoch);
        }
        let epochs: Vec<u64> = history.kept().iter().map(|s| s.epoch).collect();
        let expected: Vec<u64> = (0..=2000).filter(|&e| History::keeps(e)).collect();
        assert_eq!(epochs, expected);
        // Each is the learner as it was then: its curve ends at its own epoch.
        for s in history.kept() {
            assert!(s.history.last().is_none_or(|(t, _)| *t <= s.epoch));
        }
        assert!(history.bytes() > 0);
        // An epoch offered twice, or out of order, is not kept again.
        let n = history.kept().len();
        history.offer(|| trial.snapshot(), 2000);
        assert_eq!(history.kept().len(), n);
    }

    #[test]
    fn each_moment_keeps_its_learners_stream_position() {
        let config = ConfigSource::preset("fig7-height", &[])
            .load()
            .expect("preset");
        let mut trial = SteppedTrial::new(&config, 0);
        let mut history = History::default();
        let mut positions = Vec::new();
        for epoch in 0..=200 {
            trial.advance_to(epoch);
            if let TrialState::Batch(state) = trial.state() {
                positions.push(state.stream_position);
            }
            history.offer_trial(&trial);
        }
        for (i, moment) in history.kept().iter().enumerate() {
            let at = usize::try_from(moment.epoch).expect("small");
            assert_eq!(history.stream_position(i), Some(positions[at]));
        }
        // A moment offered without its learner has none.
        history.restore(vec![trial.snapshot()]);
        assert_eq!(history.stream_position(0), None);
    }

    #[test]
    fn past_its_bound_the_history_thins_evenly_and_keeps_its_ends() {
        let config = ConfigSource::preset("fig7-height", &[])
            .load()
            .expect("preset");
        let trial = RecordedTrial::new(&config, 0);
        let mut history = History::default();
        // Snapshots labelled with every kept epoch up to 10^14: more than MAX_KEPT.
        // Every epoch up to 10, then the first epoch of each later twentieth of a decade, up
        // to 10^14.
        let mut epochs: Vec<u64> = (0..=10).collect();
        for i in 21..=14 * 20 {
            let mut epoch = 10f64.powf(f64::from(i) / KEPT_PER_DECADE).floor() as u64;
            while !History::keeps(epoch) {
                epoch += 1;
            }
            if epochs.last().is_some_and(|&l| epoch > l) {
                epochs.push(epoch);
            }
        }
        for &epoch in &epochs {
            let mut s = trial.snapshot();
            s.epoch = epoch;
            history.offer(|| s, epoch);
        }
        let (offered, last) = (epochs.len(), *epochs.last().expect("epochs"));
        assert!(offered > MAX_KEPT + 10, "{offered}");
        let kept: Vec<u64> = history.kept().iter().map(|s| s.epoch).collect();
        assert_eq!(kept.len(), MAX_KEPT);
        assert_eq!(kept[0], 0, "the start stays");
        assert_eq!(*kept.last().expect("kept"), last, "the newest stays");
        // Even on the log axis: no gap more than three times the typical one.
        let gaps: Vec<f64> = kept
            .windows(2)
            .skip(11)
            .map(|w| log_epoch(w[1]) - log_epoch(w[0]))
            .collect();
        let mean = gaps.iter().sum::<f64>() / gaps.len() as f64;
        assert!(gaps.iter().all(|g| *g < 3.0 * mean), "{gaps:?}");
    }
}
