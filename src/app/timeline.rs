//! The timeline under the views: drag back to any moment the history kept and every view shows
//! it; jump to where orientation, expansion or tuning began; replay the run from its start; or
//! go back to live.

use std::sync::Arc;
use std::time::{Duration, Instant};

use super::history::{History, MAX_BYTES, MAX_KEPT};
use crate::engine::Snapshot;
use crate::engine::learn::stages::StageBounds;

/// A replay shows each kept moment this long.
pub const REPLAY_STEP: Duration = Duration::from_millis(100);

#[derive(Clone, Debug, Default)]
pub struct Timeline {
    /// The epoch shown, or None for the newest (live).
    shown_epoch: Option<u64>,
    /// Replaying: when the moment shown was first shown.
    replay_since: Option<Instant>,
    /// The epoch slow motion shows from the moment shown, if it does.
    slow_motion_epoch: Option<u64>,
}

impl Timeline {
    /// The epoch shown, or None when the views follow the learner.
    pub fn shown_epoch(&self) -> Option<u64> {
        self.shown_epoch
    }

    /// Back to following the learner (a restart does this).
    pub fn go_live(&mut self) {
        self.shown_epoch = None;
        self.replay_since = None;
    }

    /// Stops a replay at the moment it shows.
    pub fn hold(&mut self) {
        self.replay_since = None;
    }

    /// Where in `history` the moment shown is kept, unless the views are live.
    pub fn moment(&self, history: &History) -> Option<usize> {
        at_or_before(history.kept(), self.shown_epoch?)
    }

    /// Says on the strip which epoch slow motion shows from the moment shown (None: none).
    pub fn mark_slow_motion(&mut self, epoch: Option<u64>) {
        self.slow_motion_epoch = epoch;
    }

    /// The kept snapshot to draw instead of the newest, if any, after advancing a replay.
    pub fn snapshot(&mut self, history: &History) -> Option<Arc<Snapshot>> {
        let kept = history.kept();
        let epoch = self.shown_epoch?;
        let mut i = at_or_before(kept, epoch)?;
        if let Some(since) = self.replay_since
            && since.elapsed() >= REPLAY_STEP
        {
            if i + 1 < kept.len() {
                i += 1;
                self.shown_epoch = Some(kept[i].epoch);
                self.replay_since = Some(Instant::now());
            } else {
                // The replay has caught up with the learner.
                self.go_live();
                return None;
            }
        }
        Some(Arc::clone(&kept[i]))
    }

    /// Whether a replay is running (the window keeps drawing for it).
    pub fn replaying(&self) -> bool {
        self.replay_since.is_some()
    }

    /// The strip: a slider over the kept moments, jumps, replay and live.
    /// `stages`: where the newest snapshot's stages begin.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        history: &History,
        latest: &Snapshot,
        stages: &StageBounds,
    ) {
        let kept = history.kept();
        if kept.is_empty() {
            return;
        }
        let last = kept.len() - 1;
        let mut index = self
            .shown_epoch
            .and_then(|e| at_or_before(kept, e))
            .unwrap_or(last);
        // Wrapped: at a large text scale the jumps go on a second row rather than off screen.
        ui.horizontal_wrapped(|ui| {
            let live = self.shown_epoch.is_none();
            if ui
                .selectable_label(live, "live")
                .on_hover_text("follow the learner")
                .clicked()
            {
                self.go_live();
            }
            let step = match latest.is_online() {
                true => "sample",
                false => "epoch",
            };
            let label = match (live, self.slow_motion_epoch) {
                (true, _) => format!("{step} {} (live)", latest.epoch),
                (false, None) => format!("{step} {} (kept)", kept[index].epoch),
                (false, Some(slow)) => format!(
                    "{step} {} (kept) · epoch {slow} in slow motion",
                    kept[index].epoch
                ),
            };
            // Room for the label, the jumps and the memory note after it.
            let room = match self.slow_motion_epoch {
                Some(_) => 720.0,
                None => 560.0,
            };
            ui.spacing_mut().slider_width = (ui.available_width() - room).max(120.0);
            let slider = ui
                .add(
                    egui::Slider::new(&mut index, 0..=last)
                        .show_value(false)
                        .text(label),
                )
                .on_hover_text("drag back to any kept moment: every view shows it");
            if slider.changed() {
                self.shown_epoch = Some(kept[index].epoch);
                self.replay_since = None;
            }
            // The stages are batch learning's, by epoch.
            let jumps = match latest.is_online() {
                true => Vec::new(),
                false => vec![
                    ("orientation", Some(0)),
                    ("expansion", stages.expansion_from),
                    ("tuning", stages.tuning_from),
                ],
            };
            for (name, from) in jumps {
                let target = from.and_then(|e| kept.iter().position(|s| s.epoch >= e));
                let button = ui.add_enabled(target.is_some(), egui::Button::new(name));
                if let Some(i) = target
                    && button
                        .on_hover_text(format!("show where {name} began"))
                        .clicked()
                {
                    self.shown_epoch = Some(kept[i].epoch);
                    self.replay_since = None;
                }
            }
            if ui
                .button("replay")
                .on_hover_text("every kept moment from the start, ten a second")
                .clicked()
            {
                self.shown_epoch = Some(kept[0].epoch);
                self.replay_since = Some(Instant::now());
            }
            ui.label(format!(
                "{} kept, {:.1} MiB",
                kept.len(),
                history.bytes() as f64 / f64::from(1u32 << 20),
            ))
            .on_hover_text(format!(
                "moments kept at log-spaced epochs: at most {MAX_KEPT}, taking at most {} MiB",
                MAX_BYTES >> 20
            ));
        });
    }
}

/// The last kept snapshot at or before `epoch`.
fn at_or_before(kept: &[Arc<Snapshot>], epoch: u64) -> Option<usize> {
    kept.iter().rposition(|s| s.epoch <= epoch)
}
