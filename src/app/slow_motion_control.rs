//! Asking for one epoch in slow motion and moving through it, shown path by path
//! (`slow_motion`). Live, the learner pauses and learns one epoch; slow motion ends when it runs
//! again or restarts. On a moment the timeline went back to, it is the epoch after that moment,
//! from the history when it kept both, otherwise learned again exactly (`slow_motion_epoch`)
//! while the learner goes on as it was; slow motion ends when the timeline moves.

use std::sync::Arc;

use crate::engine::{Snapshot, Strategy};
use crate::render::FrameOptions;

use super::learner_thread::{Command, LearnerThread, Published};
use super::slow_motion::SlowMotion;
use super::slow_motion_epoch::{NextEpochError, NextEpochWork};
use super::timeline::Timeline;

/// On the way to one epoch in slow motion.
enum SlowPending {
    None,
    /// Waiting for the learner to pause.
    Pausing,
    /// Waiting for the epoch after this one.
    Stepping(Arc<Snapshot>),
    /// Learning the epoch after a kept moment again.
    Computing(NextEpochWork),
}

pub struct SlowMotionControl {
    /// One epoch in slow motion, when shown.
    shown: Option<SlowMotion>,
    /// Slow motion asked for: the learner pausing, stepping from this snapshot, or the epoch
    /// being learned again.
    pending: SlowPending,
    /// The timeline's moment slow motion is from; None when it is from the live learner.
    from_moment: Option<u64>,
    /// Why slow motion could not start, until `follow` reports it.
    refused: Option<String>,
}

impl Default for SlowMotionControl {
    fn default() -> Self {
        Self {
            shown: None,
            pending: SlowPending::None,
            from_moment: None,
            refused: None,
        }
    }
}

/// Why an epoch has no paths to show.
fn no_paths(snapshot: &Snapshot) -> String {
    match snapshot.is_online() {
        true => "slow motion shows a batch epoch's paths; online, Step already learns one sample \
                 at a time"
            .into(),
        false => "slow motion shows an epoch's paths; motor babbling draws none".into(),
    }
}

impl SlowMotionControl {
    /// Slow motion's step and its number of steps (the paths, then the update), if shown.
    pub fn step(&self) -> Option<(usize, usize)> {
        self.shown.as_ref().map(|s| (s.step(), s.steps()))
    }

    /// The epoch in slow motion, before and after it, if shown.
    pub fn moments(&self) -> Option<(&Arc<Snapshot>, &Arc<Snapshot>)> {
        self.shown.as_ref().map(SlowMotion::moments)
    }

    /// Whether the epoch after a kept moment is being learned again (the window keeps
    /// drawing to say how far it got).
    pub fn computing(&self) -> bool {
        matches!(self.pending, SlowPending::Computing(_))
    }

    /// One epoch in slow motion: live, the learner pauses and learns it; on a kept moment, the
    /// epoch after that moment.
    pub fn start(&mut self, learner: &LearnerThread, timeline: &mut Timeline) {
        self.shown = None;
        self.refused = None;
        self.from_moment = timeline.shown_epoch();
        if self.from_moment.is_some() {
            self.pending = SlowPending::None;
            self.start_from_moment(learner, timeline);
            return;
        }
        learner.send(Command::Pause);
        self.pending = SlowPending::Pausing;
    }

    /// The epoch after the timeline's moment: the next kept one if the history has it,
    /// otherwise learned again on a thread of its own.
    fn start_from_moment(&mut self, learner: &LearnerThread, timeline: &mut Timeline) {
        timeline.hold();
        let history = learner.history();
        let Some(at) = timeline.moment(&history) else {
            return;
        };
        let kept = history.kept();
        let before = Arc::clone(&kept[at]);
        if before.is_online() || before.params.strategy == Strategy::Motor {
            self.refused = Some(no_paths(&before));
            return;
        }
        let next_kept = kept
            .get(at + 1)
            .filter(|next| next.epoch == before.epoch + 1)
            .and_then(|next| SlowMotion::new(Arc::clone(&before), Arc::clone(next)));
        if next_kept.is_some() {
            self.shown = next_kept;
            return;
        }
        let seed = learner.latest().config.seed;
        let work = NextEpochWork::start(before, seed, history.stream_position(at));
        self.pending = SlowPending::Computing(work);
    }

    pub fn leave(&mut self) {
        self.shown = None;
        if self.computing() {
            self.pending = SlowPending::None;
        }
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

    /// Moves a request on as the learner (or the epoch learned again) answers; leaves slow
    /// motion when the learner runs again or restarts, or, from a kept moment, when the
    /// timeline moves. Returns why the epoch cannot be shown, if it cannot.
    pub fn follow(
        &mut self,
        published: &Published,
        learner: &LearnerThread,
        timeline: &mut Timeline,
    ) -> Option<String> {
        let snap = &published.snapshot;
        let mut refused = self.refused.take();
        let moved = self.from_moment.is_some() && timeline.shown_epoch() != self.from_moment;
        match std::mem::replace(&mut self.pending, SlowPending::None) {
            SlowPending::Computing(_) if moved => {}
            SlowPending::Computing(work) => match work.finished() {
                None => self.pending = SlowPending::Computing(work),
                Some(Ok(after)) => {
                    self.shown = SlowMotion::new(Arc::clone(work.before()), Arc::new(after));
                    if self.shown.is_none() {
                        refused = Some(no_paths(work.before()));
                    }
                }
                Some(Err(NextEpochError::Stopped)) => {}
                Some(Err(why)) => {
                    refused = Some(format!("no slow motion of epoch {}: {why}", work.epoch()))
                }
            },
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
                    refused = Some(no_paths(snap));
                }
            }
        }
        let left = self.shown.as_ref().is_some_and(|s| match self.from_moment {
            None => published.running || snap.epoch != s.epoch(),
            Some(_) => moved,
        });
        if left {
            self.shown = None;
        }
        let from_moment = self.shown.as_ref().filter(|_| self.from_moment.is_some());
        timeline.mark_slow_motion(from_moment.map(SlowMotion::epoch));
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
            if let SlowPending::Computing(work) = &self.pending {
                let progress = work.progress();
                if ui.button("stop").on_hover_text("Esc").clicked() {
                    self.leave();
                }
                ui.add(egui::Label::new(progress).wrap());
                return;
            }
            let Some(slow) = &mut self.shown else {
                if ui
                    .button("Slow motion")
                    .on_hover_text(
                        "S: one epoch path by path: live, pause and learn it; on a kept \
                         moment, the epoch after it",
                    )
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
