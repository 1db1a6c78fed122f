//! Online goal babbling's figures: learners compared on one axis, the samples learned from,
//! panel by panel. A batch learner's epoch counts as its samples (an epoch's paths times
//! their points), so batch and online curves share the axis. The runs of all panels are one
//! sweep (each labelled `panel: series`), so they run in parallel, shard and are redrawn
//! from `ID.csv` like any sweep figure's.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::canvas::{Drawing, draw_error, font, series_colour, titled};
use super::error::FigureError;
use super::scale::Scale;
use super::sweep_figure::{LOG_TICKS, log_range, tick_label};
use crate::experiment::figure_catalog::{Figure, SamplesPanel};
use crate::experiment::{Sweep, SweepRun};

const CM_PER_M: f64 = 100.0;

/// The sweep of every panel's learners at `scale`: the panel's preset, its keys, the
/// learner's keys, then the scale (`--quick`, `--trials`, `--seed`, `--set`).
pub fn sweep(panels: &[SamplesPanel], scale: &Scale) -> Result<Sweep, FigureError> {
    let mut tables = Vec::new();
    for panel in panels {
        for series in panel.series {
            let keys: Vec<&str> = panel
                .fixed
                .iter()
                .chain(series.sets)
                .flat_map(|group| group.iter().copied())
                .collect();
            let mut table = scale.source(panel.preset, &keys).table()?;
            scale.apply(&mut table);
            tables.push((panel.run_label(series), table));
        }
    }
    Ok(Sweep::from_tables("learner", tables)?)
}

/// The runs of `panel`, in its series' order (missing ones skipped).
pub fn panel_runs<'a>(panel: &SamplesPanel, runs: &'a [SweepRun]) -> Vec<&'a SweepRun> {
    panel
        .series
        .iter()
        .filter_map(|s| runs.iter().find(|r| r.label == panel.run_label(s)))
        .collect()
}

pub struct SamplesFigure<'a> {
    pub figure: &'a Figure,
    pub panels: &'a [SamplesPanel],
    pub runs: &'a [SweepRun],
}

/// The mean curve in cm against samples, sample 0 left out (it has no place on a log axis).
fn curve_cm(run: &SweepRun) -> Vec<(f64, f64)> {
    run.mean_curve_by_samples_m()
        .into_iter()
        .filter(|(s, e)| *s > 0 && e.is_finite() && *e > 0.0)
        .map(|(s, e)| (s as f64, CM_PER_M * e))
        .collect()
}

impl SamplesFigure<'_> {
    fn draw_panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        panel: &SamplesPanel,
        y: std::ops::Range<f64>,
    ) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        let runs = panel_runs(panel, self.runs);
        let curves: Vec<Vec<(f64, f64)>> = runs.iter().map(|r| curve_cm(r)).collect();
        let x = log_range(curves.iter().flatten().map(|(s, _)| *s), 1.0..1e6);
        let mut chart = ChartBuilder::on(area)
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(64)
            .caption(panel.name, font(17.0))
            .build_cartesian_2d(x.log_scale(), y.log_scale())
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .x_desc("samples learned from")
            .y_desc("performance error (cm)")
            .label_style(font(14.0))
            .axis_desc_style(font(16.0))
            .x_labels(LOG_TICKS)
            .y_labels(LOG_TICKS)
            .x_label_formatter(&|v| samples_label(*v))
            .y_label_formatter(&|v| tick_label(*v))
            .max_light_lines(0)
            .bold_line_style(RGBColor(228, 228, 228))
            .draw()
            .map_err(draw_error)?;
        for (k, (run, curve)) in runs.iter().zip(&curves).enumerate() {
            let colour = series_colour(k);
            let series = panel
                .series
                .iter()
                .find(|s| panel.run_label(s) == run.label);
            let mut name = series.map_or(run.label.clone(), |s| s.label.to_string());
            if run.diverged() > 0 {
                name = format!(
                    "{name} ({} of {} diverged)",
                    run.diverged(),
                    run.trials.len()
                );
            }
            chart
                .draw_series(LineSeries::new(
                    curve.iter().copied(),
                    colour.stroke_width(2),
                ))
                .map_err(draw_error)?
                .label(name)
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2))
                });
        }
        // The curves fall from the upper left: the lower left is where they are not.
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerLeft)
            .label_font(font(14.0))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(180, 180, 180))
            .draw()
            .map_err(draw_error)?;
        Ok(())
    }
}

/// Sample counts at the decades only (1k, 10k, 1M), so the labels never crowd.
fn samples_label(v: f64) -> String {
    let exponent = v.log10();
    if (exponent - exponent.round()).abs() > 1e-6 {
        return String::new();
    }
    match exponent.round() as i32 {
        e if e < 3 => format!("{v:.0}"),
        e if e < 6 => format!("{}k", 10f64.powi(e - 3)),
        e if e < 9 => format!("{}M", 10f64.powi(e - 6)),
        _ => format!("{v:.0e}"),
    }
}

impl Drawing for SamplesFigure<'_> {
    fn size_px(&self) -> (u32, u32) {
        let columns = self.panels.len().min(2) as u32;
        let rows = self.panels.len().div_ceil(2) as u32;
        (640 * columns.max(1), 40 + 440 * rows.max(1))
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        let body = titled(root, self.figure)?;
        let columns = self.panels.len().clamp(1, 2);
        let rows = self.panels.len().div_ceil(2).max(1);
        // One error axis for every panel, so the panels compare at a glance.
        let y = log_range(
            self.runs.iter().flat_map(curve_cm).map(|(_, e)| e),
            0.1..100.0,
        );
        let areas = body.split_evenly((rows, columns));
        for (panel, area) in self.panels.iter().zip(&areas) {
            self.draw_panel(area, panel, y.clone())?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sample_ticks_are_labelled_at_decades_only() {
        assert_eq!(samples_label(1000.0), "1k");
        assert_eq!(samples_label(1e5), "100k");
        assert_eq!(samples_label(1e7), "10M");
        assert_eq!(samples_label(100.0), "100");
        assert_eq!(samples_label(2000.0), "");
    }
}
