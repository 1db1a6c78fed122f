//! What a frame is drawn with: the switches, the target, the joint-space slot's choice, the
//! camera and zoom, and what the window lays over the views.

use std::sync::Arc;

use super::scene3d::CameraChoice;
use super::style::Rgba;
use super::views::curve_overlays::{ComparedCurve, CurveMark, GhostCurve};
use super::views::error_axis::ErrorScale;
use super::views::reach_marks::ReachRequest;
use super::views::view_box_2d::ViewBox2d;
use crate::engine::Snapshot;

/// What to draw; the `show_*` switches exist so tests can prove a comparison notices them.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameOptions {
    /// The target the arm reaches for in the workspace view; None: a default one.
    pub target: Option<Vec<f64>>,
    /// Reaching for a chosen target, with its marks (overrides `target`).
    pub reach: Option<ReachRequest>,
    /// What the joint-space slot shows.
    pub joint_view: JointView,
    pub show_arm: bool,
    pub show_reached: bool,
    pub show_field: bool,
    /// Samples fade with lower weight.
    pub shade_weights: bool,
    /// How the 3-D workspace is looked at.
    pub camera: CameraChoice,
    /// The run before the window's last restart, drawn under the learning curve.
    pub ghost_curve: Option<GhostCurve>,
    /// Where a setting changed in this run, marked on the learning curve.
    pub curve_marks: Vec<CurveMark>,
    /// Each view says what its marks mean, and the field has its colour bar.
    pub show_legend: bool,
    /// Compare mode: the other learner's curve, on the same axes.
    pub compared_curve: Option<ComparedCurve>,
    /// How the 2-D workspace is zoomed and panned.
    pub workspace_view: ViewBox2d,
    /// Samples in this colour instead of the usual green (one epoch in slow motion gives each
    /// path its own).
    pub sample_colour: Option<Rgba>,
    /// A line written at the top of the workspace (what slow motion is showing).
    pub note: Option<String>,
    /// The estimate before the epoch's update, drawn in grey beside the one after it.
    pub estimate_before: Option<Arc<Snapshot>>,
    /// How the learning curve's error axis is scaled.
    pub error_scale: ErrorScale,
}

impl FrameOptions {
    /// The colour samples are drawn in.
    pub fn samples_colour(&self) -> Rgba {
        self.sample_colour.unwrap_or(super::style::SAMPLE)
    }
}

impl Default for FrameOptions {
    fn default() -> Self {
        Self {
            target: None,
            reach: None,
            joint_view: JointView::Auto,
            show_arm: true,
            show_reached: true,
            show_field: true,
            shade_weights: true,
            camera: CameraChoice::default(),
            ghost_curve: None,
            curve_marks: Vec::new(),
            show_legend: false,
            compared_curve: None,
            workspace_view: ViewBox2d::default(),
            sample_colour: None,
            note: None,
            estimate_before: None,
            error_scale: ErrorScale::default(),
        }
    }
}

/// What the joint-space slot shows: the choice as made (by default, or in the window).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum JointView {
    /// Decided by the robot: the pair (q1, q2) for m = 2, where it is all of joint space (and
    /// the height task's field is drawn over it); the joint-usage view for any other m, where
    /// one pair would hide the other joints (or, for m = 1, there is no pair).
    #[default]
    Auto,
    /// One row per joint: its range over X*, its home value and the epoch's samples.
    Usage,
    /// Joints i and j (0-based) projected against each other. A pair that is not two distinct
    /// joints of the robot shown falls back to `Auto`.
    Pair([usize; 2]),
}

/// What the joint-space slot draws for a robot: a [`JointView`] resolved for its m.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointPlot {
    Usage,
    Pair([usize; 2]),
}

impl JointView {
    pub fn resolve(self, joints: usize) -> JointPlot {
        match self {
            JointView::Usage => JointPlot::Usage,
            JointView::Pair([i, j]) if i < joints && j < joints && i != j => {
                JointPlot::Pair([i, j])
            }
            _ if joints == 2 => JointPlot::Pair([0, 1]),
            _ => JointPlot::Usage,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_error_axis_is_logarithmic_unless_asked_otherwise() {
        assert_eq!(FrameOptions::default().error_scale, ErrorScale::Log);
    }

    #[test]
    fn auto_is_the_pair_for_two_joints_and_the_usage_otherwise() {
        assert_eq!(JointView::Auto.resolve(2), JointPlot::Pair([0, 1]));
        assert_eq!(JointView::Auto.resolve(1), JointPlot::Usage);
        assert_eq!(JointView::Auto.resolve(15), JointPlot::Usage);
        assert_eq!(JointView::Usage.resolve(2), JointPlot::Usage);
        assert_eq!(JointView::Pair([4, 2]).resolve(15), JointPlot::Pair([4, 2]));
        // Not a pair of this robot's joints: as Auto.
        assert_eq!(JointView::Pair([4, 4]).resolve(15), JointPlot::Usage);
        assert_eq!(JointView::Pair([1, 9]).resolve(2), JointPlot::Pair([0, 1]));
        assert_eq!(JointView::Pair([1, 0]).resolve(2), JointPlot::Pair([1, 0]));
    }
}
