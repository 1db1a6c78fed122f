//! A whole frame: the header over the workspace view (left) and the joint-space slot (a pair of
//! joints, over the field for the 2-DOF height task, or each joint's usage) and learning curve
//! (right), or any one view alone. Painted through an egui context, so the window and headless
//! rendering share it.

use egui::{Id, LayerId, Order, Rect};

use super::frame_layout::{FrameLayout, WorkspaceLayout};
use super::frame_options::{FrameOptions, JointPlot};
use super::primitives::{Primitives, PrimitivesCallback};
use super::views::view_box_2d::ViewBox2d;
use super::views::view_context::ViewContext;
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

/// Paints `view` of `snap` filling `screen`, and says where it put what. `frame` must differ
/// between frames.
pub fn paint(
    ctx: &egui::Context,
    screen: Rect,
    snap: &Snapshot,
    opts: &FrameOptions,
    view: View,
    frame: u64,
) -> FrameLayout {
    let bg = ctx
        .layer_painter(LayerId::new(Order::Background, Id::unique("babble-bg")))
        .with_clip_rect(screen);
    let mid = ctx
        .layer_painter(LayerId::new(Order::Middle, Id::unique("babble-mid")))
        .with_clip_rect(screen);
    let fg = ctx
        .layer_painter(LayerId::new(Order::Foreground, Id::unique("babble-fg")))
        .with_clip_rect(screen);
    let mut laid_out = FrameLayout::default();
    // No fill of the whole screen: the render pass clears to `style::BACKGROUND` (headless and
    // window alike), and every pixel filled twice costs a software rasterizer real time.
    // Fills go on the background layer, the field and the data between, text and axes on top.
    let mut draw = |rect: Rect, which: View| {
        let (mut back, mut prims) = (Primitives::default(), Primitives::default());
        let mid = mid.with_clip_rect(rect);
        let cx = ViewContext {
            back: &mut back,
            prims: &mut prims,
            mid: &mid,
            fg: &fg,
            rect,
            snap,
            opts,
            keys: &mut laid_out.keys,
            frame,
        };
        let mut marks_clip = rect;
        match which {
            View::Workspace => {
                let workspace = if workspace3d::is_3d(snap) {
                    workspace3d::paint(cx)
                } else {
                    workspace::paint(cx)
                };
                // A zoomed 2-D workspace keeps its marks inside its plot.
                if let WorkspaceLayout::Plane { plot, .. } = workspace
                    && opts.workspace_view != ViewBox2d::default()
                {
                    marks_clip = plot.rect;
                }
                if let WorkspaceLayout::Scene { scene, .. } = workspace {
                    laid_out.data.push(scene);
                }
                laid_out.workspace = Some(workspace);
            }
            View::JointSpace => {
                match opts.joint_view.resolve(snap.params.robot.joints()) {
                    JointPlot::Usage => joint_usage::paint(cx),
                    JointPlot::Pair(_) => joint_space::paint(cx),
                }
                laid_out.joint_space = Some(rect);
            }
            View::LearningCurve => {
                learning_curve::paint(cx);
                laid_out.learning_curve = Some(rect);
            }
            View::Frame => {}
        }
        laid_out
            .data
            .extend(prims.bounds().map(|b| b.intersect(marks_clip)));
        bg.add(egui_wgpu::Callback::new_paint_callback(
            rect,
            PrimitivesCallback::fills(back, frame),
        ));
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
            laid_out.header = Some(l.header);
        }
        single => draw(screen, single),
    }
    laid_out
}

/// The header over one view filling the rest (the window's keys 1, 2 and 3).
fn paint_maximised(
    ctx: &egui::Context,
    screen: Rect,
    snap: &Snapshot,
    opts: &FrameOptions,
    view: View,
    frame: u64,
) -> FrameLayout {
    let (header_rect, body) = screen.split_top_bottom_at_y(screen.top() + HEADER_HEIGHT);
    let fg = ctx
        .layer_painter(LayerId::new(Order::Foreground, Id::unique("babble-header")))
        .with_clip_rect(screen);
    header::paint(&fg, header_rect, snap);
    FrameLayout {
        header: Some(header_rect),
        ..paint(ctx, body, snap, opts, view, frame)
    }
}

/// What the window's frame area shows: all views, or one `maximised` under the header.
pub fn paint_arranged(
    ctx: &egui::Context,
    screen: Rect,
    snap: &Snapshot,
    opts: &FrameOptions,
    maximised: Option<View>,
    frame: u64,
) -> FrameLayout {
    match maximised {
        None | Some(View::Frame) => paint(ctx, screen, snap, opts, View::Frame, frame),
        Some(view) => paint_maximised(ctx, screen, snap, opts, view, frame),
    }
}

/// Where `paint_arranged` puts each view and key for `snap` in `screen`, painted on a context of
/// its own and not shown: what a test or tool needs to map data onto a rendered frame.
pub fn laid_out(
    screen: Rect,
    snap: &Snapshot,
    opts: &FrameOptions,
    maximised: Option<View>,
) -> FrameLayout {
    let ctx = egui::Context::default();
    let mut laid_out = FrameLayout::default();
    let mut output = ctx.run_ui(egui::RawInput::default(), |ui| {
        laid_out = paint_arranged(ui.ctx(), screen, snap, opts, maximised, 1);
    });
    // No renderer takes the font atlas here.
    output.textures_delta.clear();
    laid_out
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
    use crate::experiment::ConfigSource;
    use crate::experiment::record::RecordedTrial;
    use crate::render::views::workspace3d;

    fn snapshot(preset: &str) -> Snapshot {
        let config = ConfigSource::preset(preset, &[]).load().expect("preset");
        RecordedTrial::new(&config, 0).snapshot()
    }

    #[test]
    fn paint_returns_where_it_put_each_view_and_how_it_drew_the_workspace() {
        let screen = Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1200.0, 800.0));
        let l = layout(screen);
        let snap = snapshot("fig7-height");
        let opts = FrameOptions::default();
        let all = laid_out(screen, &snap, &opts, None);
        assert_eq!(all.header, Some(l.header));
        assert_eq!(all.joint_space, Some(l.joint_space));
        assert_eq!(all.learning_curve, Some(l.learning_curve));
        let Some(WorkspaceLayout::Plane { rect, fitted, plot }) = all.workspace else {
            panic!("a planar arm's workspace is a plane: {:?}", all.workspace);
        };
        assert_eq!(rect, l.workspace);
        // The plot is fitted to the room the view's key leaves.
        let key_bottom = |view: Rect| {
            all.keys
                .iter()
                .filter(|k| view.contains_rect(**k))
                .map(|k| k.bottom())
                .fold(view.top(), f32::max)
        };
        let room = Rect::from_min_max(egui::pos2(rect.left(), key_bottom(rect)), rect.max);
        assert!(room.contains_rect(fitted.rect), "{fitted:?} in {room:?}");
        assert_eq!(plot, opts.workspace_view.apply(&fitted));

        let humanoid = snapshot("fig10-humanoid");
        let alone = laid_out(screen, &humanoid, &opts, Some(View::Workspace));
        assert!(alone.joint_space.is_none() && alone.learning_curve.is_none());
        let Some(WorkspaceLayout::Scene {
            rect,
            scene,
            camera,
        }) = alone.workspace
        else {
            panic!("a humanoid's workspace is a scene: {:?}", alone.workspace);
        };
        assert_eq!(rect.top(), screen.top() + HEADER_HEIGHT);
        let under_keys = alone.keys.iter().all(|k| k.bottom() <= scene.top());
        assert!(
            under_keys,
            "the scene {scene:?} under its key {:?}",
            alone.keys
        );
        assert_eq!(scene.max, workspace3d::scene_rect(rect).max);
        assert_eq!(camera, workspace3d::camera_for(&humanoid, &opts, scene));
    }
}
