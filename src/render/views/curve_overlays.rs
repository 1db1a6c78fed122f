//! What the window adds to a learning curve: the run before its last restart (the ghost), the
//! epochs where a setting changed, and in compare mode the other learner's curve.

use std::sync::Arc;

use crate::engine::PerformanceError;
use crate::render::style;

/// An earlier run's curve, drawn under this one.
#[derive(Clone, Debug, PartialEq)]
pub struct GhostCurve {
    /// What it was, for the legend ("before the reset").
    pub label: String,
    pub history: Arc<[(u64, PerformanceError)]>,
    /// How its steps count: see [`CurveSteps`].
    pub steps: CurveSteps,
}

/// Compare mode: the other learner's curve on the same axes, and what each run is.
#[derive(Clone, Debug, PartialEq)]
pub struct ComparedCurve {
    /// This frame's run ("first (strategy goal)").
    pub this: String,
    /// The other run ("second (strategy motor)").
    pub other: String,
    pub history: Arc<[(u64, PerformanceError)]>,
    /// How its steps count: see [`CurveSteps`].
    pub steps: CurveSteps,
    /// This frame's run is the compared learner: the main learner's curve keeps its colour
    /// in both frames, and so does the compared one's.
    pub this_is_compared: bool,
}

impl ComparedCurve {
    /// The colours of this frame's curve and of the other one.
    pub fn colours(&self) -> (style::Rgba, style::Rgba) {
        if self.this_is_compared {
            (style::COMPARED_CURVE, style::CURVE)
        } else {
            (style::CURVE, style::COMPARED_CURVE)
        }
    }
}

/// What a curve's steps are: epochs of `samples_per_step` samples each, or samples
/// (online learning, `samples_per_step` 1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CurveSteps {
    pub online: bool,
    pub samples_per_step: u64,
}

impl CurveSteps {
    /// The steps of `snap`'s curve.
    pub fn of(snap: &crate::engine::Snapshot) -> Self {
        Self {
            online: snap.is_online(),
            samples_per_step: snap.samples_per_step,
        }
    }

    /// Where step `t` lies on an axis of samples (`on_samples`) or of epochs; None for an
    /// online curve on an axis of epochs.
    pub fn x(self, t: u64, on_samples: bool) -> Option<f64> {
        match (on_samples, self.online) {
            (true, true) | (false, false) => Some(t as f64),
            (true, false) => Some(t as f64 * self.samples_per_step as f64),
            (false, true) => None,
        }
    }
}

/// An epoch at which a setting changed, and what changed.
#[derive(Clone, Debug, PartialEq)]
pub struct CurveMark {
    pub epoch: u64,
    pub text: String,
}
