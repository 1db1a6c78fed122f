//! What each mark of a view means: its swatch and words (laid out by `key_strip`), and the
//! field's colour bar. Drawn with egui's own shapes on the text layer.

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
    /// A short filled bar (a joint's range in the joint-usage view).
    Bar(Rgba),
    /// A horizontal stroke with end caps (the joint-usage whisker).
    Whisker(Rgba),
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

pub fn colour(c: Rgba) -> Color32 {
    let byte = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    Color32::from_rgba_unmultiplied(byte(c[0]), byte(c[1]), byte(c[2]), byte(c[3]))
}

/// Paints `swatch` into the cell `r` (about 22 × 12 points).
pub fn paint_swatch(fg: &Painter, r: Rect, swatch: Swatch) {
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
        Swatch::Bar(rgba) => {
            fg.rect_filled(
                Rect::from_center_size(c, vec2(16.0, 8.0)),
                0.0,
                colour(rgba),
            );
        }
        Swatch::Whisker(rgba) => {
            let (a, b) = (c - vec2(8.0, 0.0), c + vec2(8.0, 0.0));
            let stroke = Stroke::new(1.5, colour(rgba));
            fg.line_segment([a, b], stroke);
            for end in [a, b] {
                fg.line_segment([end - vec2(0.0, 4.0), end + vec2(0.0, 4.0)], stroke);
            }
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
/// The colour bar's labels, points.
const FONT_PT: f32 = 12.0;

/// A vertical colour bar for the field at the right of `room` (as wide as
/// [`COLOUR_BAR_WIDTH_PT`]): viridis from `low` to `high` metres of height, a tick at each end
/// and at zero, and its title and unit.
/// Returns the box it drew in.
pub fn colour_bar(fg: &Painter, room: Rect, low_m: f64, high_m: f64) -> Rect {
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
    Rect::from_min_max(pos2(bar.left() - 4.0, room.top()), room.max)
}
