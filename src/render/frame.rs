//! A whole frame: the header over the workspace view (left) and the joint-space slot (a pair of
//! joints, over the field for the 2-DOF height task, or each joint's usage) and learning curve
//! (right), or any one view alone. Painted through an egui context, so the window and headless
//! rendering share it.

use egui::{Id, LayerId, Order, Rect};

use super::frame_options::{FrameOptions, JointPlot};
use super::primitives::{Primitives, PrimitivesCallback};
use super::views::view_box_2d::ViewBox2d;
use super::views::{header, joint_space, joint_usage, learning_curve, workspace, workspace3d};
use crate::engine::Snapshot;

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
