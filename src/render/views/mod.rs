//! The views of a frame. Each paints into a rectangle: its fills into `back` (drawn first), its
//! lines and markers into `prims` (drawn over the field), and text and axes on `fg` (on top).

pub mod curve_overlays;
pub mod curve_range;
pub mod drawn;
pub mod error_axis;
pub mod header;
pub mod joint_space;
pub mod joint_usage;
pub mod key_strip;
pub mod learning_curve;
pub mod legend;
pub mod online_marks;
pub mod reach_marks;
pub mod reach_refine;
pub mod view_box_2d;
pub mod view_context;
pub mod workspace;
pub mod workspace3d;

use crate::engine::Snapshot;
use crate::engine::TargetSet;
use crate::render::frame_options::FrameOptions;

/// sRGB of the colour map at a target height, so markers match the field's contours.
pub fn height_colour(snap: &Snapshot, height_m: f64) -> [f32; 4] {
    let reach = snap.params.robot.reach_m(&snap.params.home);
    let [r, g, b] = super::colormap::viridis(0.5 + 0.5 * height_m / reach);
    [r as f32, g as f32, b as f32, 1.0]
}

/// A few targets to show postures and markers for: five heights across the range, or the
/// lattice's corners (first axis fastest) with its centre in the middle of the list.
pub fn marker_targets(targets: &TargetSet) -> Vec<Vec<f64>> {
    match targets {
        TargetSet::Height { range, .. } => (0..5)
            .map(|k| vec![range.min + (range.max - range.min) * (0.1 + 0.2 * k as f64)])
            .collect(),
        TargetSet::Lattice { axes, .. } => {
            let mut marks: Vec<Vec<f64>> = (0..1usize << axes.len())
                .map(|corner| {
                    axes.iter()
                        .enumerate()
                        .map(|(k, a)| if corner >> k & 1 == 0 { a.min } else { a.max })
                        .collect()
                })
                .collect();
            let centre = axes.iter().map(|a| 0.5 * (a.min + a.max)).collect();
            marks.insert(marks.len() / 2, centre);
            marks
        }
    }
}

/// The target the arm is drawn reaching for when none is chosen.
pub fn default_target(targets: &TargetSet) -> Vec<f64> {
    match targets {
        TargetSet::Height { range, .. } => vec![range.min + 0.8 * (range.max - range.min)],
        TargetSet::Lattice { axes, .. } => axes
            .iter()
            .map(|a| a.min + 0.75 * (a.max - a.min))
            .collect(),
    }
}

/// Sample weights scaled to [0, 1] by the epoch's largest explored weight.
pub fn weight_shades(snap: &Snapshot) -> Vec<f32> {
    let top = snap.samples.weights.iter().copied().fold(0.0f64, f64::max);
    snap.samples
        .weights
        .iter()
        .map(|w| {
            if top > 0.0 {
                (w / top).clamp(0.0, 1.0) as f32
            } else {
                1.0
            }
        })
        .collect()
}

/// A view's title in its top-left corner.
pub fn panel_title(fg: &egui::Painter, rect: egui::Rect, title: impl ToString) {
    use crate::render::style;
    fg.text(
        rect.left_top() + egui::vec2(10.0, 6.0),
        egui::Align2::LEFT_TOP,
        title,
        style::font(14.0),
        style::TEXT,
    );
}

/// What a workspace view says about the moment under its key: `opts.note` (slow motion's step,
/// shown once, beside the paths it explains), then the view's own lines (what it did not draw,
/// see `drawn`).
pub fn captions(opts: &FrameOptions, own: Vec<String>) -> Vec<String> {
    opts.note.iter().cloned().chain(own).collect()
}

/// Paints `key` under the title of the view in `rect` (its entries only while legends are
/// shown), records where it went in `keys`, and returns the room left for the view's plot.
pub fn key(
    fg: &egui::Painter,
    rect: egui::Rect,
    mut key: key_strip::Key,
    opts: &FrameOptions,
    keys: &mut Vec<egui::Rect>,
) -> egui::Rect {
    if !opts.show_legend {
        key.entries.clear();
    }
    let placed = key_strip::paint(fg, rect, &key);
    keys.extend(placed.strip);
    placed.body
}
