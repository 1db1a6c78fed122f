//! Compare mode's frame: what differs between the two learners across the top, their
//! workspaces side by side under it (each under a label naming its learner in its curve's
//! colour, with its header line), and one learning curve across the bottom with both learners'
//! curves on the same axes. A maximised view (the window's keys 1, 2 and 3) shows both
//! learners' workspaces or joint spaces side by side, or the shared curve, under the top line.

use std::sync::Arc;

use egui::{Align2, Id, LayerId, Order, Painter, Rect};

use super::frame::{self, HEADER_HEIGHT, View};
use super::frame_layout::FrameLayout;
use super::frame_options::FrameOptions;
use super::style;
use super::views::curve_overlays::{ComparedCurve, CurveSteps};
use super::views::header;
use crate::engine::Snapshot;

/// The second learner and how to name the two.
#[derive(Clone, Copy, Debug)]
pub struct ComparedFrame<'a> {
    pub second: &'a Snapshot,
    /// Each learner named by what differs ("first (strategy goal)").
    pub first_name: &'a str,
    pub second_name: &'a str,
    /// What differs, both values side by side ("strategy: goal vs motor").
    pub differs: &'a str,
}

/// Where compare mode's frame puts what.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CompareLayout {
    pub header: Rect,
    /// Each learner's view (workspace or joint space) under its label, side by side.
    pub learners: Option<[LearnerSlot; 2]>,
    pub learning_curve: Option<Rect>,
}

/// One learner's label and the view under it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LearnerSlot {
    pub label: Rect,
    pub view: Rect,
}

/// The share of the frame under the top line that the two learners' views take; the shared
/// learning curve has the rest.
const VIEWS_SHARE: f32 = 0.58;
/// A learner's label: its name, and its header line under it.
const LABEL_HEIGHT: f32 = 40.0;
const GAP: f32 = 6.0;

/// Compare mode's layout of `screen`, with `maximised` (if any) alone under the top line.
pub fn layout(screen: Rect, maximised: Option<View>) -> CompareLayout {
    let (header, body) = screen.split_top_bottom_at_y(screen.top() + HEADER_HEIGHT);
    let (views, curve) = match maximised {
        None | Some(View::Frame) => {
            let (top, bottom) = body.split_top_bottom_at_fraction(VIEWS_SHARE);
            (Some(top), Some(bottom.shrink(GAP * 0.5)))
        }
        Some(View::LearningCurve) => (None, Some(body.shrink(GAP * 0.5))),
        Some(View::Workspace | View::JointSpace) => (Some(body), None),
    };
    let learners = views.map(|views| {
        let (left, right) = views.split_left_right_at_x(views.center().x);
        [left, right].map(|half| {
            let half = half.shrink(GAP * 0.5);
            let (label, view) = half.split_top_bottom_at_y(half.top() + LABEL_HEIGHT);
            LearnerSlot { label, view }
        })
    });
    CompareLayout {
        header,
        learners,
        learning_curve: curve,
    }
}

/// Paints compare mode's frame of `first` and `pair.second` filling `screen`, and says where it
/// put the first learner's views (the window's input goes to them). `frame` must differ
/// between frames.
pub fn paint(
    ctx: &egui::Context,
    screen: Rect,
    first: &Snapshot,
    opts: &FrameOptions,
    pair: &ComparedFrame<'_>,
    maximised: Option<View>,
    frame: u64,
) -> FrameLayout {
    let l = layout(screen, maximised);
    let fg = ctx
        .layer_painter(LayerId::new(
            Order::Foreground,
            Id::unique("babble-compare"),
        ))
        .with_clip_rect(screen);
    fit_line(
        &fg,
        l.header,
        &format!("Compare · the two learners differ in {}", pair.differs),
        16.0,
        style::TEXT,
    );
    let mut laid_out = FrameLayout {
        header: Some(l.header),
        ..FrameLayout::default()
    };
    if let Some([a, b]) = l.learners {
        let view = match maximised {
            Some(View::JointSpace) => View::JointSpace,
            _ => View::Workspace,
        };
        let learners = [
            (a, first, pair.first_name, style::CURVE),
            (b, pair.second, pair.second_name, style::COMPARED_CURVE),
        ];
        for (k, (slot, snap, name, colour)) in learners.into_iter().enumerate() {
            label(&fg, slot.label, snap, name, colour);
            let drawn = frame::paint(ctx, slot.view, snap, opts, view, frame);
            if k == 0 {
                laid_out.workspace = drawn.workspace;
                laid_out.joint_space = drawn.joint_space;
            }
            laid_out.keys.extend(drawn.keys);
            laid_out.data.extend(drawn.data);
        }
    }
    if let Some(rect) = l.learning_curve {
        let both = with_compared_curve(opts, pair);
        let drawn = frame::paint(ctx, rect, first, &both, View::LearningCurve, frame);
        laid_out.learning_curve = Some(rect);
        laid_out.keys.extend(drawn.keys);
        laid_out.data.extend(drawn.data);
    }
    laid_out
}

/// `opts` with the second learner's curve drawn on the first's axes, each named.
pub fn with_compared_curve(opts: &FrameOptions, pair: &ComparedFrame<'_>) -> FrameOptions {
    FrameOptions {
        compared_curve: Some(ComparedCurve {
            this: pair.first_name.to_string(),
            other: pair.second_name.to_string(),
            history: Arc::from(pair.second.history.as_slice()),
            steps: CurveSteps::of(pair.second),
            this_is_compared: false,
        }),
        ..opts.clone()
    }
}

/// A learner's label: a swatch and its name in its curve's colour, its header line under it.
fn label(fg: &Painter, rect: Rect, snap: &Snapshot, name: &str, colour: style::Rgba) {
    let colour = colour32(colour);
    let (top, bottom) = rect.split_top_bottom_at_fraction(0.5);
    let swatch = Rect::from_center_size(
        top.left_center() + egui::vec2(16.0, 0.0),
        egui::vec2(18.0, 4.0),
    );
    fg.rect_filled(swatch, 1.0, colour);
    let name_rect = Rect::from_min_max(top.min + egui::vec2(18.0, 0.0), top.max);
    fit_line(fg, name_rect, name, 15.0, colour);
    fit_line(fg, bottom, &header::text(snap), 12.0, style::AXIS);
}

/// `text` on one line at the left of `rect`, at `size_pt` or smaller so that it fits.
fn fit_line(fg: &Painter, rect: Rect, text: &str, size_pt: f32, colour: egui::Color32) {
    const LEAST_PT: f32 = 9.0;
    let room = (rect.width() - 24.0).max(1.0);
    let wide = fg
        .layout_no_wrap(text.to_string(), style::font(size_pt), colour)
        .size()
        .x;
    let size = match wide > room {
        true => (size_pt * room / wide).max(LEAST_PT),
        false => size_pt,
    };
    fg.text(
        rect.left_center() + egui::vec2(12.0, 0.0),
        Align2::LEFT_CENTER,
        text,
        style::font(size),
        colour,
    );
}

fn colour32(c: style::Rgba) -> egui::Color32 {
    let byte = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    egui::Color32::from_rgba_unmultiplied(byte(c[0]), byte(c[1]), byte(c[2]), byte(c[3]))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The window's frame area at 1280×800: the panel (300 pt) at the left, the timeline
    /// (about 50 pt) at the bottom.
    fn frame_area_1280x800() -> Rect {
        Rect::from_min_max(egui::pos2(300.0, 0.0), egui::pos2(1280.0, 750.0))
    }

    #[test]
    fn the_shared_curve_is_readable_at_1280_by_800_and_the_workspaces_sit_side_by_side() {
        let l = layout(frame_area_1280x800(), None);
        let curve = l.learning_curve.expect("a shared curve");
        assert!(curve.height() >= 180.0, "{} pt tall", curve.height());
        assert!(
            curve.width() >= 900.0,
            "across the frame: {}",
            curve.width()
        );
        let [a, b] = l.learners.expect("both learners");
        assert_eq!(a.view.top(), b.view.top(), "side by side");
        assert!(a.view.right() <= b.view.left());
        assert!(a.view.bottom() <= curve.top() && b.view.bottom() <= curve.top());
        assert!(a.label.bottom() <= a.view.top() && a.label.top() >= l.header.bottom());
        assert!(
            a.view.height() >= 300.0 && a.view.width() >= 450.0,
            "{:?}",
            a.view
        );
    }

    #[test]
    fn the_window_gets_the_first_learners_workspace_and_the_shared_curve() {
        use crate::experiment::ConfigSource;
        use crate::experiment::record::RecordedTrial;
        use crate::render::frame_layout::WorkspaceLayout;
        let snap = |sets: &[&str]| {
            let config = ConfigSource::preset("fig7-height", sets).load();
            RecordedTrial::new(&config.expect("preset"), 0).snapshot()
        };
        let (first, second) = (snap(&[]), snap(&["strategy=motor"]));
        let pair = ComparedFrame {
            second: &second,
            first_name: "first (strategy goal)",
            second_name: "second (strategy motor)",
            differs: "strategy: goal vs motor",
        };
        let screen = frame_area_1280x800();
        let ctx = egui::Context::default();
        let mut drawn = None;
        let mut output = ctx.run_ui(egui::RawInput::default(), |ui| {
            let opts = FrameOptions::default();
            drawn = Some(paint(ui.ctx(), screen, &first, &opts, &pair, None, 1));
        });
        // No renderer takes the font atlas here.
        output.textures_delta.clear();
        let drawn = drawn.expect("painted");
        let l = layout(screen, None);
        assert_eq!(drawn.learning_curve, l.learning_curve);
        let Some(WorkspaceLayout::Plane { rect, .. }) = drawn.workspace else {
            panic!("a planar arm's workspace: {:?}", drawn.workspace);
        };
        assert_eq!(
            Some(rect),
            l.learners.map(|[a, _]| a.view),
            "the first's, on the left"
        );
    }

    #[test]
    fn a_maximised_view_shows_both_learners_or_the_shared_curve() {
        let screen = frame_area_1280x800();
        let curve = layout(screen, Some(View::LearningCurve));
        assert!(curve.learners.is_none());
        assert!(curve.learning_curve.expect("the curve").height() > 600.0);
        let workspaces = layout(screen, Some(View::Workspace));
        assert!(workspaces.learning_curve.is_none());
        assert!(workspaces.learners.is_some());
    }
}
