//! How a snapshot figure's series are drawn, and the key below its panels: one entry per kind
//! of mark the panels draw, and for joint space the colour scale of the height contours and
//! the markers. Drawn in a strip of its own, so it never covers what the panels show.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::canvas::{draw_error, font, tick};
use super::error::FigureError;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mark {
    /// A polyline (broken where the points are `NaN`).
    Line(RGBColor, u32),
    /// Small crosses: the training samples.
    Crosses(RGBColor),
    /// Filled discs with a black rim: the estimate at a few targets.
    Discs(RGBColor),
    /// An open circle: the home posture.
    Ring(RGBColor),
}

/// The height of one row of the key, in pixels.
const ROW_PX: i32 = 34;

/// The strip's height for a figure `width_px` wide: a second row where one would not hold the
/// key of a joint-space figure with its colour scale.
pub fn legend_strip_px(width_px: u32) -> u32 {
    match width_px < 1400 {
        true => 2 * ROW_PX as u32 + 6,
        false => ROW_PX as u32 + 6,
    }
}

const TEXT: RGBColor = RGBColor(60, 60, 60);

/// What a series is called in the key (all of a panel's postures or markers are one entry).
fn entry_name(series_name: &str) -> String {
    match series_name {
        "sample" => "the epoch's samples".into(),
        "estimate" => "g(x*) over the target heights".into(),
        "home" | "home posture" => "home posture".into(),
        "reached grid" => "reached grid f(g(x*))".into(),
        name if name.starts_with("marker") => "g(x*) at marked heights".into(),
        name if name.starts_with("posture") => "postures g(x*) at nine targets".into(),
        name => name.into(),
    }
}

/// The kinds of mark drawn, each once, in the order they first appear.
fn entries(series: &[(&str, Mark)]) -> Vec<(String, Mark)> {
    let mut entries: Vec<(String, Mark)> = Vec::new();
    for (name, mark) in series {
        let name = entry_name(name);
        if !entries.iter().any(|(n, _)| *n == name) {
            entries.push((name, *mark));
        }
    }
    entries
}

/// A mark's glyph centred on (x, y).
fn glyph<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    mark: Mark,
    (x, y): (i32, i32),
) -> Result<(), FigureError>
where
    DB::ErrorType: 'static,
{
    match mark {
        Mark::Line(colour, width) => area
            .draw(&PathElement::new(
                [(x - 12, y), (x + 12, y)],
                colour.stroke_width(width),
            ))
            .map_err(draw_error),
        Mark::Crosses(colour) => area
            .draw(&Cross::new((x, y), 4, colour.stroke_width(1)))
            .map_err(draw_error),
        Mark::Discs(colour) => {
            area.draw(&Circle::new((x, y), 7, BLACK.filled()))
                .map_err(draw_error)?;
            area.draw(&Circle::new((x, y), 5, colour.filled()))
                .map_err(draw_error)
        }
        Mark::Ring(colour) => area
            .draw(&Circle::new((x, y), 7, colour.stroke_width(3)))
            .map_err(draw_error),
    }
}

/// Draws the key of the panels' `series` (name and mark) into `strip`; `height_scale` is
/// (colour of a height, the arm's reach in metres) for joint-space panels.
pub fn draw_legend<DB: DrawingBackend>(
    strip: &DrawingArea<DB, Shift>,
    series: &[(&str, Mark)],
    height_scale: Option<(&dyn Fn(f64) -> RGBColor, f64)>,
) -> Result<(), FigureError>
where
    DB::ErrorType: 'static,
{
    let style = font(14.0).color(&TEXT);
    let strip_width = strip.dim_in_pixel().0 as i32;
    let (mut x, mut y) = (24, ROW_PX / 2);
    // The next item, `width` wide, on this row or the next.
    let mut place = |width: i32| {
        if x > 24 && x + width > strip_width - 12 {
            (x, y) = (24, y + ROW_PX);
        }
        let at = (x, y);
        x += width + 40;
        at
    };
    for (name, mark) in entries(series) {
        let width = strip
            .estimate_text_size(&name, &style)
            .map_err(draw_error)?
            .0 as i32;
        let (x, y) = place(width + 18);
        glyph(strip, mark, (x, y))?;
        strip
            .draw_text(&name, &style, (x + 18, y - 8))
            .map_err(draw_error)?;
    }
    if let Some((colour, reach_m)) = height_scale {
        const BAR_PX: i32 = 200;
        let label = "contours and discs: effector height (m)";
        let label_px = strip
            .estimate_text_size(label, &style)
            .map_err(draw_error)?
            .0 as i32;
        let (x, y) = place(label_px + 12 + BAR_PX);
        strip
            .draw_text(label, &style, (x, y - 8))
            .map_err(draw_error)?;
        let x = x + label_px + 12;
        for k in 0..BAR_PX {
            let h = -reach_m + 2.0 * reach_m * k as f64 / (BAR_PX - 1) as f64;
            strip
                .draw(&Rectangle::new(
                    [(x + k, y - 6), (x + k + 1, y + 6)],
                    colour(h).filled(),
                ))
                .map_err(draw_error)?;
        }
        let small = font(12.0).color(&TEXT);
        for (k, h) in [(0, -reach_m), (BAR_PX / 2, 0.0), (BAR_PX, reach_m)] {
            let text = tick(h, 1);
            let w = strip
                .estimate_text_size(&text, &small)
                .map_err(draw_error)?
                .0 as i32;
            strip
                .draw_text(&text, &small, (x + k - w / 2, y + 8))
                .map_err(draw_error)?;
        }
    }
    Ok(())
}
