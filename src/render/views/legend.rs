//! What each mark of a view means: a boxed list of swatches and words in a corner of its plot,
//! and the field's colour bar. Drawn with egui's own shapes on the text layer, so a legend
//! covers the data under it and is read in full.

use egui::{Align2, Color32, Painter, Pos2, Rect, Shape, Stroke, pos2, vec2};

use crate::render::colormap::viridis;
use crate::render::style::{self, Rgba};

/// How one kind of mark looks in the legend.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Swatch {
    /// A horizontal stroke of this width.
    Line(Rgba, f32),
    /// A vertical stroke (an epoch marked on the learning curve).
    Upright(Rgba, f32),
    /// A sample's cross, at full weight and faded.
    Crosses(Rgba),
    /// The 3-D view's samples: points, at full weight and faded.
    Dots(Rgba),
    Ring(Rgba),
    /// A ring with a cross in it: a target chosen to reach for.
    Target(Rgba),
    /// A disc with a dark rim, as the joint-space markers.
    Marker(Rgba),
    /// The height task's fan: a line ending in a dot.
    Fan(Rgba),
    /// The three stages' shading side by side.
    Stages,
    /// The field's colours with a white contour line across.
    Contour,
}

/// One line of a legend.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub swatch: Swatch,
    pub text: String,
}

impl Entry {
    pub fn new(swatch: Swatch, text: impl Into<String>) -> Self {
        Self {
            swatch,
            text: text.into(),
        }
    }
}

/// Which corner of the plot the legend sits in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Corner {
    TopLeft,
    BottomLeft,
}

const ROW_PT: f32 = 15.0;
const SWATCH_PT: f32 = 22.0;
const PAD_PT: f32 = 6.0;
const FONT_PT: f32 = 11.0;
/// Text is wrapped no narrower than this, however small the view.
const MIN_WRAP_PT: f32 = 90.0;
/// The box lets a hint of the data through, so nothing seems to vanish under it.
const BOX_FILL: Color32 = Color32::from_rgba_premultiplied(243, 243, 243, 243);

pub fn colour(c: Rgba) -> Color32 {
    let byte = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    Color32::from_rgba_unmultiplied(byte(c[0]), byte(c[1]), byte(c[2]), byte(c[3]))
}

/// Paints `entries` in a box in `corner` of `plot`; returns the box, or None when the plot is
/// too small to hold it.
pub fn paint(fg: &Painter, plot: Rect, corner: Corner, entries: &[Entry]) -> Option<Rect> {
    // Lines wrap rather than run past the plot in a small view.
    let wrap_pt = (plot.width() - 12.0 - 2.0 * PAD_PT - SWATCH_PT - 6.0).max(MIN_WRAP_PT);
    let galleys: Vec<_> = entries
        .iter()
        .map(|e| fg.layout(e.text.clone(), style::font(FONT_PT), style::TEXT, wrap_pt))
        .collect();
    let rows: Vec<f32> = galleys
        .iter()
        .map(|g| g.size().y.max(ROW_PT - 3.0) + 3.0)
        .collect();
    let text_width = galleys.iter().map(|g| g.size().x).fold(0.0, f32::max);
    let size = vec2(
        2.0 * PAD_PT + SWATCH_PT + 6.0 + text_width,
        2.0 * PAD_PT + rows.iter().sum::<f32>(),
    );
    // A view too small for its legend shows none (a view alone, keys 1 2 3, has room).
    if size.x > plot.width() - 12.0 || size.y > plot.height() - 12.0 {
        return None;
    }
    let min = match corner {
        Corner::TopLeft => plot.left_top() + vec2(6.0, 6.0),
        Corner::BottomLeft => plot.left_bottom() + vec2(6.0, -6.0 - size.y),
    };
    let frame = Rect::from_min_size(min, size);
    fg.rect(
        frame,
        3.0,
        BOX_FILL,
        Stroke::new(1.0, style::AXIS),
        egui::StrokeKind::Inside,
    );
    let mut top = frame.top() + PAD_PT;
    for ((entry, galley), row) in entries.iter().zip(galleys).zip(rows) {
        // The swatch beside the first line of its text.
        let y = top + 0.5 * ROW_PT;
        let swatch = Rect::from_center_size(
            pos2(frame.left() + PAD_PT + 0.5 * SWATCH_PT, y),
            vec2(SWATCH_PT, ROW_PT - 3.0),
        );
        paint_swatch(fg, swatch, entry.swatch);
        fg.galley(pos2(swatch.right() + 6.0, top + 1.5), galley, style::TEXT);
        top += row;
    }
    Some(frame)
}

fn paint_swatch(fg: &Painter, r: Rect, swatch: Swatch) {
    let (left, right, c) = (r.left_center(), r.right_center(), r.center());
    match swatch {
        Swatch::Line(rgba, width) => {
            fg.line_segment([left, right], Stroke::new(width.min(6.0), colour(rgba)));
        }
        Swatch::Upright(rgba, width) => {
            fg.line_segment(
                [c - vec2(0.0, 6.0), c + vec2(0.0, 6.0)],
                (width, colour(rgba)),
            );
        }
        Swatch::Crosses(rgba) => {
            for (dx, alpha) in [(-6.0, 1.0), (6.0, 0.3)] {
                cross(
                    fg,
                    c + vec2(dx, 0.0),
                    colour(style::with_alpha(rgba, alpha)),
                );
            }
        }
        Swatch::Dots(rgba) => {
            for (dx, alpha) in [(-6.0, 1.0), (6.0, 0.3)] {
                let c = colour(style::with_alpha(rgba, alpha));
                fg.circle_filled(c_at(r, dx), 2.0, c);
            }
        }
        Swatch::Ring(rgba) => {
            fg.circle_stroke(c, 6.0, Stroke::new(2.0, colour(rgba)));
        }
        Swatch::Target(rgba) => {
            fg.circle_stroke(c, 6.0, Stroke::new(2.0, colour(rgba)));
            for d in [vec2(4.0, 0.0), vec2(0.0, 4.0)] {
                fg.line_segment([c - d, c + d], Stroke::new(1.5, colour(rgba)));
            }
        }
        Swatch::Marker(rgba) => {
            fg.circle_filled(c, 6.5, colour(style::ESTIMATE));
            fg.circle_filled(c, 5.0, colour(rgba));
        }
        Swatch::Fan(rgba) => {
            let end = right - vec2(3.0, 4.0);
            fg.line_segment([left + vec2(0.0, 4.0), end], (1.0, colour(rgba)));
            fg.circle_filled(end, 2.5, colour(rgba));
        }
        Swatch::Stages => {
            let r = r.shrink2(vec2(0.0, 1.0));
            let third = r.width() / 3.0;
            for (k, band) in style::STAGES.iter().enumerate() {
                let left = r.left() + third * k as f32;
                let cell = Rect::from_min_max(pos2(left, r.top()), pos2(left + third, r.bottom()));
                fg.rect_filled(cell, 0.0, colour(*band));
            }
        }
        Swatch::Contour => {
            let r = r.shrink2(vec2(0.0, 1.0));
            let [red, green, blue] = viridis(0.55);
            fg.rect_filled(r, 0.0, colour([red as f32, green as f32, blue as f32, 1.0]));
            let white = colour(style::with_alpha([1.0; 4], 0.65));
            fg.line_segment([r.left_center(), r.right_center()], (1.5, white));
        }
    }
}

fn c_at(r: Rect, dx: f32) -> Pos2 {
    r.center() + vec2(dx, 0.0)
}

fn cross(fg: &Painter, at: Pos2, c: Color32) {
    for d in [vec2(3.0, 3.0), vec2(3.0, -3.0)] {
        fg.line_segment([at - d, at + d], (1.2, c));
    }
}

/// Width the field's colour bar takes beside its plot, labels included.
pub const COLOUR_BAR_WIDTH_PT: f32 = 64.0;

/// A vertical colour bar for the field at the right of `room` (as wide as
/// [`COLOUR_BAR_WIDTH_PT`]): viridis from `low` to `high` metres of height, a tick at each end
/// and at zero, and its title and unit.
pub fn colour_bar(fg: &Painter, room: Rect, low_m: f64, high_m: f64) {
    let bar = Rect::from_min_max(
        pos2(room.right() - COLOUR_BAR_WIDTH_PT + 8.0, room.top() + 18.0),
        pos2(
            room.right() - COLOUR_BAR_WIDTH_PT + 22.0,
            room.bottom() - 4.0,
        ),
    );
    // Bands of the map, bottom (low) to top (high), as one mesh.
    const BANDS: usize = 32;
    let mut mesh = egui::Mesh::default();
    for k in 0..=BANDS {
        let t = k as f64 / BANDS as f64;
        let [r, g, b] = viridis(t);
        let c = colour([r as f32, g as f32, b as f32, 1.0]);
        let y = bar.bottom() - bar.height() * t as f32;
        mesh.colored_vertex(pos2(bar.left(), y), c);
        mesh.colored_vertex(pos2(bar.right(), y), c);
        if k > 0 {
            let i = 2 * k as u32;
            mesh.add_triangle(i - 2, i - 1, i);
            mesh.add_triangle(i - 1, i + 1, i);
        }
    }
    fg.add(Shape::mesh(mesh));
    fg.rect_stroke(
        bar,
        0.0,
        Stroke::new(1.0, style::AXIS),
        egui::StrokeKind::Outside,
    );
    let font = style::font(FONT_PT);
    for value in [low_m, 0.0, high_m] {
        let t = ((value - low_m) / (high_m - low_m)) as f32;
        let y = bar.bottom() - bar.height() * t;
        fg.line_segment(
            [pos2(bar.right(), y), pos2(bar.right() + 4.0, y)],
            (1.0, style::AXIS),
        );
        fg.text(
            pos2(bar.right() + 6.0, y),
            Align2::LEFT_CENTER,
            format!("{value:+.1}"),
            font.clone(),
            style::TEXT,
        );
    }
    fg.text(
        pos2(bar.left() - 4.0, bar.top() - 4.0),
        Align2::LEFT_BOTTOM,
        "f(q) (m)",
        font,
        style::TEXT,
    );
}
