//! Asking for one epoch in slow motion and moving through it: the learner pauses, learns one
//! epoch, and the window shows it path by path (`slow_motion`); it leaves slow motion when the
//! learner runs again or restarts.

use std::sync::Arc;

use crate::engine::Snapshot;
use crate::render::FrameOptions;

use super::learner_thread::{Command, LearnerThread, Published};
use super::slow_motion::SlowMotion;
use super::timeline::Timeline;

/// On the way to one epoch in slow motion.
enum SlowPending {
    None,
    /// Waiting for the learner to pause.
    Pausing,
    /// Waiting for the epoch after this one.
    Stepping(Arc<Snapshot>),
}

pub struct SlowMotionControl {
    /// One epoch in slow motion, when shown.
    shown: Option<SlowMotion>,
    /// Slow motion asked for: the learner pausing, or stepping from this snapshot.
    pending: SlowPending,
}

impl Default for SlowMotionControl {
    fn default() -> Self {
        Self {
            shown: None,
            pending: SlowPending::None,
        }
    }
}

impl SlowMotionControl {
    /// Slow motion's step and its number of steps (the paths, then the update), if shown.
    pub fn step(&self) -> Option<(usize, usize)> {
        self.shown.as_ref().map(|s| (s.step(), s.steps()))
    }

    /// Pauses, then learns one epoch to show in slow motion.
    pub fn start(&mut self, learner: &LearnerThread, timeline: &mut Timeline) {
        self.shown = None;
        timeline.go_live();
        learner.send(Command::Pause);
        self.pending = SlowPending::Pausing;
    }

    pub fn leave(&mut self) {
        self.shown = None;
    }

    pub fn next(&mut self) {
        if let Some(s) = &mut self.shown {
            s.next();
        }
    }

    pub fn previous(&mut self) {
        if let Some(s) = &mut self.shown {
            s.previous();
        }
    }

    /// Moves a request on as the learner answers; leaves slow motion when the learner runs
    /// again or restarts. Returns why the epoch cannot be shown, if it cannot.
    pub fn follow(&mut self, published: &Published, learner: &LearnerThread) -> Option<String> {
        let snap = &published.snapshot;
        let mut refused = None;
        match std::mem::replace(&mut self.pending, SlowPending::None) {
            SlowPending::None => {}
            SlowPending::Pausing if published.running => self.pending = SlowPending::Pausing,
            SlowPending::Pausing => {
                learner.send(Command::Step);
                self.pending = SlowPending::Stepping(Arc::clone(snap));
            }
            SlowPending::Stepping(before) if snap.epoch == before.epoch => {
                self.pending = SlowPending::Stepping(before);
            }
            SlowPending::Stepping(before) => {
                self.shown = SlowMotion::new(before, Arc::clone(snap));
                if self.shown.is_none() {
                    refused = Some(match snap.is_online() {
                        true => "slow motion shows a batch epoch's paths; online, Step already \
                                 learns one sample at a time"
                            .into(),
                        false => {
                            "slow motion shows an epoch's paths; motor babbling draws none".into()
                        }
                    });
                }
            }
        }
        let left = self
            .shown
            .as_ref()
            .is_some_and(|s| published.running || snap.epoch != s.epoch());
        if left {
            self.shown = None;
        }
        refused
    }

    /// What the frame shows: slow motion's epoch at its step, or `shown` with nothing of slow
    /// motion left in `opts`.
    pub fn shown(&self, shown: Arc<Snapshot>, opts: &mut FrameOptions) -> Arc<Snapshot> {
        match &self.shown {
            Some(slow) => slow.shown(opts),
            None => {
                opts.sample_colour = None;
                opts.note = None;
                opts.estimate_before = None;
                shown
            }
        }
    }

    /// The status strip's slow-motion row.
    pub fn controls(
        &mut self,
        ui: &mut egui::Ui,
        learner: &LearnerThread,
        timeline: &mut Timeline,
    ) {
        ui.horizontal(|ui| {
            let Some(slow) = &mut self.shown else {
                if ui
                    .button("Slow motion")
                    .on_hover_text("S: pause, learn one epoch and show it path by path")
                    .clicked()
                {
                    self.start(learner, timeline);
                }
                return;
            };
            if ui.button("previous").on_hover_text(",").clicked() {
                slow.previous();
            }
            if ui.button("next").on_hover_text(".").clicked() {
                slow.next();
            }
            let at = if slow.step() + 1 == slow.steps() {
                "the update".to_string()
            } else {
                format!("path {} of {}", slow.step() + 1, slow.steps() - 1)
            };
            ui.label(at);
            if ui.button("leave").on_hover_text("Esc").clicked() {
                self.shown = None;
            }
        });
    }
}
