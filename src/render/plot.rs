//! A plot area: the map from data coordinates to screen points, and its axes (drawn by egui).

use egui::{Align2, Painter, Pos2, Rect, Stroke, pos2};

use super::style;

/// Tick labels' size, points: 12 px at 100%, readable at 1280×800.
pub const TICK_PT: f32 = 12.0;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plot {
    /// The data area on screen, in points.
    pub rect: Rect,
    pub x: (f64, f64),
    pub y: (f64, f64),
    /// x is drawn on a log10 scale (x must then be > 0).
    pub log_x: bool,
    /// y is drawn on a log10 scale (y must then be > 0).
    pub log_y: bool,
}

impl Plot {
    /// The largest area inside `outer` where one unit of x is as long as one unit of y.
    pub fn equal_aspect(outer: Rect, x: (f64, f64), y: (f64, f64)) -> Self {
        let (dx, dy) = (x.1 - x.0, y.1 - y.0);
        let scale = (outer.width() as f64 / dx).min(outer.height() as f64 / dy);
        let size = egui::vec2((dx * scale) as f32, (dy * scale) as f32);
        Self {
            rect: Rect::from_center_size(outer.center(), size),
            x,
            y,
            log_x: false,
            log_y: false,
        }
    }

    fn fx(&self, x: f64) -> f64 {
        if self.log_x {
            let (a, b) = (self.x.0.log10(), self.x.1.log10());
            (x.max(self.x.0).log10() - a) / (b - a)
        } else {
            (x - self.x.0) / (self.x.1 - self.x.0)
        }
    }

    fn fy(&self, y: f64) -> f64 {
        if self.log_y {
            let (a, b) = (self.y.0.log10(), self.y.1.log10());
            (y.max(self.y.0).log10() - a) / (b - a)
        } else {
            (y - self.y.0) / (self.y.1 - self.y.0)
        }
    }

    pub fn to_screen(&self, x: f64, y: f64) -> Pos2 {
        let fx = self.fx(x);
        let fy = self.fy(y);
        pos2(
            self.rect.left() + (fx as f32) * self.rect.width(),
            self.rect.bottom() - (fy as f32) * self.rect.height(),
        )
    }

    /// The data coordinates under a screen point (linear axes).
    pub fn from_screen(&self, p: Pos2) -> [f64; 2] {
        let fx = ((p.x - self.rect.left()) / self.rect.width()) as f64;
        let fy = ((self.rect.bottom() - p.y) / self.rect.height()) as f64;
        [
            self.x.0 + fx * (self.x.1 - self.x.0),
            self.y.0 + fy * (self.y.1 - self.y.0),
        ]
    }

    /// Frame, ticks with labels, and axis titles.
    pub fn axes(&self, painter: &Painter, x_title: &str, y_title: &str) {
        self.frame(painter);
        self.x_ticks(painter, 6);
        self.y_ticks(painter);
        self.x_title(painter, x_title);
        self.y_title(painter, y_title);
    }

    /// Frame, about `ticks` x ticks and the x title: for views that label their rows
    /// themselves.
    pub fn x_axis(&self, painter: &Painter, x_title: &str, ticks: usize) {
        self.frame(painter);
        self.x_ticks(painter, ticks);
        self.x_title(painter, x_title);
    }

    /// Ticks at the given y values with their labels, and the y title: for axes that choose
    /// their own ticks.
    pub fn y_axis_labelled(&self, painter: &Painter, ticks: &[(f64, String)], y_title: &str) {
        for (t, label) in ticks {
            self.y_tick(painter, *t, label);
        }
        self.y_title(painter, y_title);
    }

    fn frame(&self, painter: &Painter) {
        painter.rect_stroke(self.rect, 0.0, axis_stroke(), egui::StrokeKind::Outside);
    }

    fn x_ticks(&self, painter: &Painter, count: usize) {
        let x_ticks = if self.log_x {
            log_ticks(self.x)
        } else {
            nice_ticks(self.x, count)
        };
        for t in x_ticks {
            let p = self.to_screen(t, self.y.0);
            painter.line_segment([p, p + egui::vec2(0.0, 4.0)], axis_stroke());
            painter.text(
                p + egui::vec2(0.0, 5.0),
                Align2::CENTER_TOP,
                format_tick(t, self.log_x),
                style::font(TICK_PT),
                style::TEXT,
            );
        }
    }

    fn y_ticks(&self, painter: &Painter) {
        for t in nice_ticks(self.y, 6) {
            self.y_tick(painter, t, &format_tick(t, false));
        }
    }

    fn y_tick(&self, painter: &Painter, t: f64, label: &str) {
        let p = self.to_screen(self.x.0, t);
        painter.line_segment([p, p - egui::vec2(4.0, 0.0)], axis_stroke());
        painter.text(
            p - egui::vec2(6.0, 0.0),
            Align2::RIGHT_CENTER,
            label,
            style::font(TICK_PT),
            style::TEXT,
        );
    }

    fn x_title(&self, painter: &Painter, title: &str) {
        painter.text(
            pos2(self.rect.center().x, self.rect.bottom() + 20.0),
            Align2::CENTER_TOP,
            title,
            style::font(12.0),
            style::TEXT,
        );
    }

    fn y_title(&self, painter: &Painter, title: &str) {
        painter.text(
            pos2(self.rect.left() - 42.0, self.rect.top() - 6.0),
            Align2::LEFT_BOTTOM,
            title,
            style::font(12.0),
            style::TEXT,
        );
    }
}

/// The axes' lines.
pub fn axis_stroke() -> Stroke {
    Stroke::new(1.0, style::AXIS)
}

/// Ticks at 1, 2 or 5 × 10^k, about `count` of them.
pub fn nice_ticks(range: (f64, f64), count: usize) -> Vec<f64> {
    let span = range.1 - range.0;
    if span.is_nan() || span <= 0.0 || !span.is_finite() {
        return Vec::new();
    }
    let raw = span / count as f64;
    let magnitude = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * magnitude)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * magnitude);
    // A range too narrow for f64 (a step that underflows) gets no ticks rather than a
    // step of zero and billions of them.
    let (first, last) = ((range.0 / step).ceil(), (range.1 / step).floor());
    if !(step > 0.0 && first.is_finite() && last.is_finite() && last - first <= MAX_TICKS) {
        return Vec::new();
    }
    (first as i64..=last as i64)
        .map(|k| k as f64 * step)
        .collect()
}

/// More ticks than an axis could ever show: the sign of a degenerate range.
const MAX_TICKS: f64 = 1000.0;

/// Decades inside the range.
fn log_ticks(range: (f64, f64)) -> Vec<f64> {
    let (first, last) = (range.0.log10().ceil(), range.1.log10().floor());
    if !(first.is_finite() && last.is_finite() && last - first <= MAX_TICKS) {
        return Vec::new();
    }
    (first as i32..=last as i32)
        .map(|k| 10f64.powi(k))
        .collect()
}

fn format_tick(t: f64, log: bool) -> String {
    if log {
        let k = t.log10().round() as i32;
        return if (0..=5).contains(&k) {
            format!("{}", 10u64.pow(k as u32))
        } else {
            format!("1e{k}")
        };
    }
    let s = format!("{t:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_numbers() {
        assert_eq!(nice_ticks((-1.0, 1.0), 4), vec![-1.0, -0.5, 0.0, 0.5, 1.0]);
        assert_eq!(
            nice_ticks((0.0, 10.0), 5),
            vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]
        );
        assert!(nice_ticks((1.0, 1.0), 5).is_empty());
        // Ranges f64 cannot divide into steps, and log ranges touching zero: no ticks, no panic.
        assert!(nice_ticks((0.0, 1e-323), 5).is_empty());
        assert!(nice_ticks((5e-324, 1e-323), 4).is_empty());
        assert!(log_ticks((0.0, 10.0)).is_empty());
        assert!(log_ticks((f64::MIN_POSITIVE, 1e300)).len() > 100);
        assert_eq!(
            log_ticks((1.0, 10_000.0)),
            vec![1.0, 10.0, 100.0, 1000.0, 10_000.0]
        );
        assert_eq!(format_tick(0.5, false), "0.5");
        assert_eq!(format_tick(-0.0, false), "0");
        assert_eq!(format_tick(1000.0, true), "1000");
        assert_eq!(format_tick(1e7, true), "1e7");
    }

    #[test]
    fn equal_aspect_keeps_a_metre_a_metre() {
        let p = Plot::equal_aspect(
            Rect::from_min_size(pos2(0.0, 0.0), egui::vec2(400.0, 200.0)),
            (-1.0, 1.0),
            (0.0, 1.0),
        );
        let a = p.to_screen(0.0, 0.0);
        let b = p.to_screen(1.0, 1.0);
        assert!(((b.x - a.x) - (a.y - b.y)).abs() < 1e-3);
        let back = p.from_screen(p.to_screen(0.25, 0.75));
        assert!((back[0] - 0.25).abs() < 1e-4 && (back[1] - 0.75).abs() < 1e-4);
    }
}
