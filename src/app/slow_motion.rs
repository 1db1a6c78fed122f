//! One epoch in slow motion: its V perturbed paths one at a time, each in its own colour with
//! its samples faded by weight and the weights written out, then the model update (the
//! estimate before it in grey under the one after it).

use std::sync::Arc;

use crate::engine::{EpochSamples, Snapshot, Strategy};
use crate::render::FrameOptions;
use crate::render::style;

pub struct SlowMotion {
    before: Arc<Snapshot>,
    after: Arc<Snapshot>,
    /// 0..V: path `step`; V: the update.
    step: usize,
    variations: usize,
    /// Targets on one path (T): a path's rows are T explored ones and its home row.
    path_len: usize,
}

impl SlowMotion {
    /// The epoch that took `before` to `after`. None unless `after` is the next epoch and its
    /// samples are paths (motor babbling draws no paths).
    pub fn new(before: Arc<Snapshot>, after: Arc<Snapshot>) -> Option<Self> {
        let s = &after.samples;
        let variations = after.params.variations;
        if after.epoch != before.epoch + 1
            || after.params.strategy == Strategy::Motor
            || s.inputs == 0
            || variations == 0
        {
            return None;
        }
        let path_len = s.targets.len() / s.inputs;
        (s.len() == variations * (path_len + 1)).then_some(Self {
            before,
            after,
            step: 0,
            variations,
            path_len,
        })
    }

    /// The epoch shown.
    pub fn epoch(&self) -> u64 {
        self.after.epoch
    }

    /// The moment before the epoch, and the one after it.
    pub fn moments(&self) -> (&Arc<Snapshot>, &Arc<Snapshot>) {
        (&self.before, &self.after)
    }

    /// Steps: the V paths, then the update.
    pub fn steps(&self) -> usize {
        self.variations + 1
    }

    pub fn step(&self) -> usize {
        self.step
    }

    pub fn next(&mut self) {
        self.step = (self.step + 1).min(self.variations);
    }

    pub fn previous(&mut self) {
        self.step = self.step.saturating_sub(1);
    }

    /// What to draw at this step, and how: the snapshot, with `opts` set for it.
    pub fn shown(&self, opts: &mut FrameOptions) -> Arc<Snapshot> {
        let epoch = self.after.epoch;
        if self.step >= self.variations {
            opts.sample_colour = None;
            opts.estimate_before = Some(Arc::clone(&self.before));
            opts.note = Some(format!(
                "epoch {epoch} in slow motion · the model update (eq. 14): learned from all {} \
                 paths' weighted samples, the estimate moves from grey to black",
                self.variations
            ));
            return Arc::clone(&self.after);
        }
        let v = self.step;
        let rows = v * (self.path_len + 1)..v * (self.path_len + 1) + self.path_len;
        let weights = &self.after.samples.weights[rows.clone()];
        let epoch_top = self
            .after
            .samples
            .weights
            .iter()
            .copied()
            .fold(0.0, f64::max);
        let (low, high) = weights.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), w| {
            (lo.min(*w), hi.max(*w))
        });
        let mean = weights.iter().sum::<f64>() / weights.len().max(1) as f64;
        opts.sample_colour = Some(style::PATHS[v % style::PATHS.len()]);
        opts.estimate_before = None;
        opts.note = Some(format!(
            "epoch {epoch} in slow motion · path {} of {}: g(x*) perturbed (eq. 7) along the \
             target path; weights w (eq. 11) from {low:.2} to {high:.2}, mean {mean:.2} (the \
             epoch's largest: {epoch_top:.2})",
            v + 1,
            self.variations
        ));
        let mut only = (*self.after).clone();
        only.samples = path_rows(&self.after.samples, rows);
        Arc::new(only)
    }
}

/// The samples of `rows` alone.
fn path_rows(s: &EpochSamples, rows: std::ops::Range<usize>) -> EpochSamples {
    let (n, m) = (s.inputs, s.joints);
    EpochSamples {
        inputs: n,
        joints: m,
        targets: s.targets.clone(),
        observed: s.observed[rows.start * n..rows.end * n].to_vec(),
        commands: s.commands[rows.start * m..rows.end * m].to_vec(),
        weights: s.weights[rows.clone()].to_vec(),
        kinds: s.kinds[rows].to_vec(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::ConfigSource;
    use crate::experiment::record::RecordedTrial;

    fn epochs(preset: &str, sets: &[&str], at: u64) -> (Arc<Snapshot>, Arc<Snapshot>) {
        let config = ConfigSource::preset(preset, sets).load().expect("preset");
        let mut trial = RecordedTrial::new(&config, 0);
        trial.advance_to(at);
        let before = Arc::new(trial.snapshot());
        trial.advance_to(at + 1);
        (before, Arc::new(trial.snapshot()))
    }

    #[test]
    fn each_path_is_shown_alone_in_its_colour_then_the_update() {
        let (before, after) = epochs("fig7-height", &[], 30);
        let mut slow = SlowMotion::new(Arc::clone(&before), Arc::clone(&after)).expect("paths");
        let v = after.params.variations;
        assert_eq!(slow.steps(), v + 1);
        let t = after.samples.targets.len();
        let mut opts = FrameOptions::default();
        let first = slow.shown(&mut opts);
        assert_eq!(first.samples.len(), t, "one path's T samples");
        assert_eq!(first.samples.commands[..], after.samples.commands[..t * 2]);
        assert_eq!(opts.sample_colour, Some(style::PATHS[0]));
        assert!(
            opts.note
                .as_deref()
                .is_some_and(|n| n.contains("path 1 of 20"))
        );
        slow.next();
        let second = slow.shown(&mut opts);
        let from = t + 1;
        assert_eq!(
            second.samples.commands[..],
            after.samples.commands[from * 2..(from + t) * 2]
        );
        assert_eq!(opts.sample_colour, Some(style::PATHS[1]));
        for _ in 0..v + 5 {
            slow.next();
        }
        assert_eq!(slow.step(), v, "the update is the last step");
        let update = slow.shown(&mut opts);
        assert_eq!(update.samples, after.samples);
        assert_eq!(opts.estimate_before.as_deref(), Some(&*before));
        assert!(
            opts.note
                .as_deref()
                .is_some_and(|n| n.contains("model update"))
        );
        slow.previous();
        slow.shown(&mut opts);
        assert!(opts.estimate_before.is_none());
    }

    #[test]
    fn motor_babbling_and_epochs_apart_have_no_slow_motion() {
        let (before, after) = epochs("fig7-height", &["strategy=motor"], 5);
        assert!(SlowMotion::new(before, after).is_none());
        let (before, _) = epochs("fig7-height", &[], 5);
        let (_, later) = epochs("fig7-height", &[], 7);
        assert!(SlowMotion::new(before, later).is_none());
    }
}
