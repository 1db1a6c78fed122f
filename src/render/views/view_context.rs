//! What every view paints with: its three layers, its rectangle, the snapshot and the options.

use egui::{Painter, Rect};

use crate::engine::Snapshot;
use crate::render::frame_options::FrameOptions;
use crate::render::primitives::Primitives;

/// One view's share of a frame.
pub struct ViewContext<'a> {
    /// Fills, drawn first, under the field.
    pub back: &'a mut Primitives,
    /// Lines and markers, drawn over the field.
    pub prims: &'a mut Primitives,
    /// Paint callbacks between the fills and the marks (the field, the 3-D scene), clipped to
    /// the view.
    pub mid: &'a Painter,
    /// Text and axes, on top.
    pub fg: &'a Painter,
    /// Where the view goes.
    pub rect: Rect,
    pub snap: &'a Snapshot,
    pub opts: &'a FrameOptions,
    /// Where the view put its key and anything else that explains the data (a colour bar),
    /// all outside the data's area.
    pub keys: &'a mut Vec<Rect>,
    /// Differs between frames: the 3-D scene gives back the targets of views no longer drawn.
    pub frame: u64,
}
