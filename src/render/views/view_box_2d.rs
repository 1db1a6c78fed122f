//! How the 2-D workspace is zoomed and panned, relative to the box that fits the arm and X*.

use crate::render::plot::Plot;

/// How the 2-D workspace is zoomed and panned from the box that fits the arm and X*; the
/// default is that box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewBox2d {
    /// How many times larger than fitted things are drawn.
    pub zoom: f64,
    /// The view's centre from the fitted box's centre, metres.
    pub pan_m: [f64; 2],
}

impl Default for ViewBox2d {
    fn default() -> Self {
        Self {
            zoom: 1.0,
            pan_m: [0.0; 2],
        }
    }
}

impl ViewBox2d {
    pub const MIN_ZOOM: f64 = 0.25;
    pub const MAX_ZOOM: f64 = 50.0;

    /// The plot this box shows of `fitted` (same screen area).
    pub fn apply(&self, fitted: &Plot) -> Plot {
        let centre = |r: (f64, f64), pan: f64| 0.5 * (r.0 + r.1) + pan;
        let half = |r: (f64, f64)| 0.5 * (r.1 - r.0) / self.zoom;
        let (cx, cy) = (
            centre(fitted.x, self.pan_m[0]),
            centre(fitted.y, self.pan_m[1]),
        );
        Plot {
            rect: fitted.rect,
            x: (cx - half(fitted.x), cx + half(fitted.x)),
            y: (cy - half(fitted.y), cy + half(fitted.y)),
            log_x: false,
            log_y: false,
        }
    }

    /// Zooms by `factor` (within the limits) keeping the data point `at` where it is on screen.
    pub fn zoom_about(&mut self, fitted: &Plot, at: [f64; 2], factor: f64) {
        let before = self.apply(fitted);
        self.zoom = (self.zoom * factor).clamp(Self::MIN_ZOOM, Self::MAX_ZOOM);
        let after = self.apply(fitted);
        // The point's share of the view along each axis stays the same.
        for (k, (b, a)) in [(before.x, after.x), (before.y, after.y)]
            .into_iter()
            .enumerate()
        {
            let share = (at[k] - b.0) / (b.1 - b.0);
            let centre = at[k] - (share - 0.5) * (a.1 - a.0);
            let fitted_range = if k == 0 { fitted.x } else { fitted.y };
            self.pan_m[k] = centre - 0.5 * (fitted_range.0 + fitted_range.1);
        }
    }

    /// Moves the view with a drag of `delta` points on screen.
    pub fn pan_by(&mut self, fitted: &Plot, delta: egui::Vec2) {
        let plot = self.apply(fitted);
        let per_point_x = (plot.x.1 - plot.x.0) / f64::from(plot.rect.width().max(1.0));
        let per_point_y = (plot.y.1 - plot.y.0) / f64::from(plot.rect.height().max(1.0));
        self.pan_m[0] -= f64::from(delta.x) * per_point_x;
        // Screen y grows downwards.
        self.pan_m[1] += f64::from(delta.y) * per_point_y;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::Rect;

    fn fitted() -> Plot {
        Plot {
            rect: Rect::from_min_size(egui::pos2(0.0, 0.0), egui::vec2(200.0, 200.0)),
            x: (-1.0, 1.0),
            y: (-1.0, 1.0),
            log_x: false,
            log_y: false,
        }
    }

    #[test]
    fn zooming_keeps_the_point_under_the_pointer_and_panning_follows_the_drag() {
        let mut view = ViewBox2d::default();
        assert_eq!(view.apply(&fitted()), fitted());
        let at = [0.5, -0.25];
        let before = view.apply(&fitted()).to_screen(at[0], at[1]);
        view.zoom_about(&fitted(), at, 4.0);
        let plot = view.apply(&fitted());
        assert!((plot.x.1 - plot.x.0 - 0.5).abs() < 1e-12, "{plot:?}");
        assert!(plot.to_screen(at[0], at[1]).distance(before) < 1e-3);
        // Dragged 100 points right and down: the data moves with the pointer.
        let before = plot.to_screen(0.5, -0.25);
        view.pan_by(&fitted(), egui::vec2(100.0, 100.0));
        let after = view.apply(&fitted()).to_screen(0.5, -0.25);
        assert!((after - before - egui::vec2(100.0, 100.0)).length() < 1e-3);
        // The zoom stays within its limits.
        view.zoom_about(&fitted(), at, 1e9);
        assert_eq!(view.zoom, ViewBox2d::MAX_ZOOM);
        view.zoom_about(&fitted(), at, 1e-9);
        assert_eq!(view.zoom, ViewBox2d::MIN_ZOOM);
    }
}
