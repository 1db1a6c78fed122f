//! What the window's frame shows of compare mode: the second learner at the moment shown (the
//! same epoch, or as many samples when the two learn differently), and the two learners named
//! by the keys their configs differ in.

use std::sync::Arc;

use crate::engine::Snapshot;
use crate::render::compare_frame::ComparedFrame;

use super::config_difference::Naming;
use super::history::History;
use super::learner_thread::Published;

pub struct ComparedView {
    pub snapshot: Arc<Snapshot>,
    pub first_name: String,
    pub second_name: String,
    /// What differs, both values side by side.
    pub differs: String,
}

impl ComparedView {
    /// The second learner of `published` beside `shown` (the first learner's moment on
    /// screen): at `shown_epoch` from its `history` when the timeline shows a kept moment,
    /// else its newest; the two named by `naming`. None unless comparing.
    pub fn of(
        published: &Published,
        shown: &Snapshot,
        shown_epoch: Option<u64>,
        history: impl FnOnce() -> History,
        naming: &mut Naming,
    ) -> Option<Self> {
        let compared = published.compared.as_ref()?;
        let kept = shown_epoch.and_then(|epoch| {
            history()
                .kept()
                .iter()
                .rev()
                .find(|s| match s.is_online() == shown.is_online() {
                    true => s.epoch <= epoch,
                    false => {
                        s.epoch.saturating_mul(s.samples_per_step)
                            <= epoch.saturating_mul(shown.samples_per_step)
                    }
                })
                .cloned()
        });
        let names = naming.of(&published.config, &compared.config).clone();
        Some(Self {
            snapshot: kept.unwrap_or_else(|| Arc::clone(&compared.snapshot)),
            first_name: names.first,
            second_name: names.second,
            differs: names.differs,
        })
    }

    /// The frame's view of the pair.
    pub fn frame(&self) -> ComparedFrame<'_> {
        ComparedFrame {
            second: &self.snapshot,
            first_name: &self.first_name,
            second_name: &self.second_name,
            differs: &self.differs,
        }
    }
}
