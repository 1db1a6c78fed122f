//! One drawing routine, two outputs: an RGB bitmap saved as PNG and an SVG document. The font
//! is compiled into the binary (Ubuntu Light, the same bytes egui embeds), so a figure renders
//! the same on a machine with no fonts installed.

use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::error::FigureError;
use crate::experiment::figure_catalog::Figure;

/// The family name figures ask for; registered once with the embedded font.
pub const FONT: &str = "babble-sans";

fn register_font() -> Result<(), FigureError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font(FONT, FontStyle::Normal, epaint_default_fonts::UBUNTU_LIGHT)
            .is_ok()
    });
    if ok {
        Ok(())
    } else {
        Err(FigureError::Draw(
            "the embedded font could not be read".into(),
        ))
    }
}

/// A drawing error of either backend, as text.
pub fn draw_error<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> FigureError {
    FigureError::Draw(e.to_string())
}

/// A figure that can draw itself on any plotters backend.
pub trait Drawing {
    /// Size in pixels (the SVG uses the same user units).
    fn size_px(&self) -> (u32, u32);
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static;
}

/// The PNG bytes and the SVG text of `drawing`.
pub fn render(drawing: &impl Drawing) -> Result<(Vec<u8>, String), FigureError> {
    register_font()?;
    let (w, h) = drawing.size_px();
    let mut rgb = vec![255u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        drawing.draw(&root)?;
        root.present().map_err(draw_error)?;
    }
    let image = image::RgbImage::from_raw(w, h, rgb)
        .ok_or_else(|| FigureError::Draw("bitmap has the wrong size".into()))?;
    let mut png = Vec::new();
    image
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .map_err(|e| FigureError::Draw(format!("PNG encoding: {e}")))?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        drawing.draw(&root)?;
        root.present().map_err(draw_error)?;
    }
    Ok((png, svg))
}

/// A white page with the figure's ID and title on top; returns the area below the title.
pub fn titled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    figure: &Figure,
) -> Result<DrawingArea<DB, Shift>, FigureError>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(draw_error)?;
    root.titled(&format!("{}: {}", figure.id, figure.title), font(22.0))
        .map_err(draw_error)
}

/// A tick value with `decimals` places, never "-0.0": a value that rounds to zero is
/// written without a sign.
pub fn tick(v: f64, decimals: usize) -> String {
    let text = format!("{v:.decimals$}");
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => text,
    }
}

/// Text in the embedded font.
pub fn font(size_px: f64) -> FontDesc<'static> {
    FontDesc::new(FontFamily::Name(FONT), size_px, FontStyle::Normal)
}

/// Okabe–Ito, in order, for one series per value (distinguishable with colour-vision
/// deficiencies and in greyscale print order).
pub const SERIES: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
];

pub fn series_colour(k: usize) -> RGBColor {
    SERIES[k % SERIES.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_near_zero_carry_no_sign() {
        assert_eq!(tick(-0.0001, 1), "0.0");
        assert_eq!(tick(-0.04, 2), "-0.04");
        assert_eq!(tick(-0.004, 2), "0.00");
        assert_eq!(tick(0.25, 1), "0.2");
        assert_eq!(tick(-1.5, 1), "-1.5");
    }
}
