//! A whole frame: the header over the workspace view (left) and the joint-space slot (a pair of
//! joints, over the field for the 2-DOF height task, or each joint's usage) and learning curve
//! (right), or any one view alone. Painted through an egui context, so the window and headless
//! rendering share it.

use std::sync::Arc;

use egui::{Id, LayerId, Order, Rect};

use super::primitives::{Primitives, PrimitivesCallback};
use super::scene3d::CameraChoice;
use super::style::Rgba;
use super::views::learning_curve::{ComparedCurve, CurveMark, GhostCurve};
use super::views::workspace::ViewBox2d;
use super::views::{header, joint_space, joint_usage, learning_curve, workspace, workspace3d};
use crate::engine::Snapshot;

/// What to draw; the `show_*` switches exist so tests can prove a comparison notices them.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameOptions {
    /// The target the arm reaches for in the workspace view; None: a default one.
    pub target: Option<Vec<f64>>,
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

/// Which part to draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum View {
    Frame,
    Workspace,
    /// The joint-space slot, showing what `FrameOptions::joint_view` chooses.
    JointSpace,
    LearningCurve,
}

pub const HEADER_HEIGHT: f32 = 32.0;

/// Paints `view` of `snap` filling `screen`. `frame` must differ between frames.
pub fn paint(
    ctx: &egui::Context,
    screen: Rect,
    snap: &Snapshot,
    opts: &FrameOptions,
    view: View,
    frame: u64,
) {
    let bg = ctx
        .layer_painter(LayerId::new(Order::Background, Id::unique("babble-bg")))
        .with_clip_rect(screen);
    let mid = ctx
        .layer_painter(LayerId::new(Order::Middle, Id::unique("babble-mid")))
        .with_clip_rect(screen);
    let fg = ctx
        .layer_painter(LayerId::new(Order::Foreground, Id::unique("babble-fg")))
        .with_clip_rect(screen);
    // No fill of the whole screen: the render pass clears to `style::BACKGROUND` (headless and
    // window alike), and every pixel filled twice costs a software rasterizer real time.
    // Fills go on the background layer, the field and the data between, text and axes on top.
    let draw = |rect: Rect, which: View| {
        let (mut back, mut prims) = (Primitives::default(), Primitives::default());
        let mid = mid.with_clip_rect(rect);
        match which {
            View::Workspace if workspace3d::is_3d(snap) => {
                workspace3d::paint(&mut back, &mid, &fg, rect, snap, opts, frame)
            }
            View::Workspace => workspace::paint(&mut back, &fg, rect, snap, opts, &mut prims),
            View::JointSpace => match opts.joint_view.resolve(snap.params.robot.joints()) {
                JointPlot::Usage => joint_usage::paint(&mut back, &fg, rect, snap, &mut prims),
                JointPlot::Pair(_) => {
                    joint_space::paint(&mut back, &mid, &fg, rect, snap, opts, &mut prims)
                }
            },
            View::LearningCurve => {
                learning_curve::paint(&mut back, &fg, rect, snap, opts, &mut prims)
            }
            View::Frame => {}
        }
        bg.add(egui_wgpu::Callback::new_paint_callback(
            rect,
            PrimitivesCallback::fills(back, frame),
        ));
        // A zoomed 2-D workspace keeps its marks inside its plot.
        let marks_clip = match which {
            View::Workspace
                if !workspace3d::is_3d(snap) && opts.workspace_view != ViewBox2d::default() =>
            {
                workspace::plot_for(rect, snap, &opts.workspace_view).rect
            }
            _ => rect,
        };
        // egui scissors a callback to its painter's clip rectangle.
        mid.with_clip_rect(marks_clip)
            .add(egui_wgpu::Callback::new_paint_callback(
                marks_clip,
                PrimitivesCallback::new(prims, frame),
            ));
    };
    match view {
        View::Frame => {
            let l = layout(screen);
            header::paint(&fg, l.header, snap);
            draw(l.workspace, View::Workspace);
            draw(l.joint_space, View::JointSpace);
            draw(l.learning_curve, View::LearningCurve);
        }
        single => draw(screen, single),
    }
}

/// The body under the header, where a maximised view goes.
pub fn maximised_body(screen: Rect) -> Rect {
    screen.split_top_bottom_at_y(screen.top() + HEADER_HEIGHT).1
}

/// The header over one view filling the rest (the window's keys 1, 2 and 3).
fn paint_maximised(
    ctx: &egui::Context,
    screen: Rect,
    snap: &Snapshot,
    opts: &FrameOptions,
    view: View,
    frame: u64,
) {
    let (header_rect, body) = screen.split_top_bottom_at_y(screen.top() + HEADER_HEIGHT);
    let fg = ctx
        .layer_painter(LayerId::new(Order::Foreground, Id::unique("babble-header")))
        .with_clip_rect(screen);
    header::paint(&fg, header_rect, snap);
    paint(ctx, body, snap, opts, view, frame);
}

/// What the window's frame area shows: all views, or one `maximised` under the header.
pub fn paint_arranged(
    ctx: &egui::Context,
    screen: Rect,
    snap: &Snapshot,
    opts: &FrameOptions,
    maximised: Option<View>,
    frame: u64,
) {
    match maximised {
        None | Some(View::Frame) => paint(ctx, screen, snap, opts, View::Frame, frame),
        Some(view) => paint_maximised(ctx, screen, snap, opts, view, frame),
    }
}

/// Where each view of a full frame goes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Layout {
    pub header: Rect,
    pub workspace: Rect,
    pub joint_space: Rect,
    pub learning_curve: Rect,
}

/// The header over the workspace (left half) and the joint space (60%) above the learning
/// curve (right half).
pub fn layout(screen: Rect) -> Layout {
    let (header, body) = screen.split_top_bottom_at_y(screen.top() + HEADER_HEIGHT);
    let gap = 6.0;
    let (left, right) = body.split_left_right_at_x(body.center().x);
    let (upper, lower) = right.shrink(gap * 0.5).split_top_bottom_at_fraction(0.6);
    Layout {
        header,
        workspace: left.shrink(gap * 0.5),
        joint_space: upper.shrink2(egui::vec2(0.0, gap * 0.5)),
        learning_curve: lower.shrink2(egui::vec2(0.0, gap * 0.5)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
