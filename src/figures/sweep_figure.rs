//! A sweep drawn as the paper draws Figs. 7, 8 and 12: on the left the performance error over
//! epochs, averaged over trials, one curve per value; on the right the final error's minimum,
//! mean and maximum over trials against the value. For `solvers` the right panel is the error
//! over each trial's own wall time instead.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::canvas::{Drawing, draw_error, font, series_colour, titled};
use super::error::FigureError;
use crate::experiment::SweepRun;
use crate::experiment::figure_catalog::{Figure, SweepPlan};
use crate::experiment::output::Spread;

pub struct SweepFigure<'a> {
    pub figure: &'a Figure,
    pub plan: &'a SweepPlan,
    pub runs: &'a [SweepRun],
    pub epochs: u64,
    /// The right panel shows error against time (the `solvers` figure).
    pub against_time: bool,
}

const CM_PER_M: f64 = 100.0;

/// A log axis range (cm) covering every value, with a margin; positive by construction.
fn log_range_cm(values: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    log_range(values, 0.1..100.0)
}

/// A log axis range covering every positive finite value, with a margin; `fallback` when
/// there is none.
pub(super) fn log_range(
    values: impl Iterator<Item = f64>,
    fallback: std::ops::Range<f64>,
) -> std::ops::Range<f64> {
    let (lo, hi) = values
        .filter(|v| v.is_finite() && *v > 0.0)
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if hi == 0.0 {
        return fallback;
    }
    (lo / 1.3).max(1e-4)..hi * 1.3
}

/// Ticks on a log axis: asked for densely (every 1…9 × 10^k gets a light grid line), labelled
/// only at 1, 2 and 5 × 10^k so the labels stay readable.
pub(super) const LOG_TICKS: usize = 20;

pub(super) fn tick_label(v: f64) -> String {
    let mantissa = v / 10f64.powf(v.log10().floor());
    if ![1.0, 2.0, 5.0].iter().any(|m| (mantissa - m).abs() < 1e-6) {
        return String::new();
    }
    if v >= 1.0 {
        format!("{v:.0}")
    } else {
        format!("{v:.4}").trim_end_matches('0').to_string()
    }
}

impl SweepFigure<'_> {
    /// The first evaluation after epoch 0: where a log-epoch axis starts.
    fn first_epoch(&self) -> f64 {
        self.runs
            .iter()
            .flat_map(|r| r.trials.iter())
            .filter_map(|t| t.curve.iter().find(|p| p.epoch > 0))
            .map(|p| p.epoch as f64)
            .fold(self.epochs.max(2) as f64 / 2.0, f64::min)
    }

    fn curves_cm(&self) -> Vec<Vec<(f64, f64)>> {
        self.runs
            .iter()
            .map(|r| {
                r.mean_curve_m()
                    .into_iter()
                    .map(|(t, e)| (t as f64, CM_PER_M * e))
                    .collect()
            })
            .collect()
    }

    fn spreads_cm(&self) -> Vec<Option<Spread>> {
        self.runs
            .iter()
            .map(|r| {
                Spread::of(&r.finals_m()).map(|s| Spread {
                    min: CM_PER_M * s.min,
                    mean: CM_PER_M * s.mean,
                    max: CM_PER_M * s.max,
                })
            })
            .collect()
    }

    fn legend(&self, run: &SweepRun) -> String {
        let diverged = run.diverged();
        let name = self.plan.legend(&run.label);
        if diverged > 0 {
            format!("{name} ({diverged} of {} diverged)", run.trials.len())
        } else {
            name
        }
    }

    /// One curve per value on log–log axes, with a legend: the shape of both curve panels.
    #[allow(clippy::too_many_arguments)]
    fn draw_log_log<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        caption: &str,
        x_desc: &str,
        x: std::ops::Range<f64>,
        y: std::ops::Range<f64>,
        curves: &[Vec<(f64, f64)>],
        legend_at: SeriesLabelPosition,
    ) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        let mut chart = ChartBuilder::on(area)
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(64)
            .caption(caption, font(17.0))
            .build_cartesian_2d(x.log_scale(), y.log_scale())
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .x_desc(x_desc)
            .y_desc("performance error (cm)")
            .label_style(font(14.0))
            .axis_desc_style(font(16.0))
            .x_labels(LOG_TICKS)
            .y_labels(LOG_TICKS)
            .x_label_formatter(&|v| tick_label(*v))
            .y_label_formatter(&|v| tick_label(*v))
            .max_light_lines(0)
            .bold_line_style(RGBColor(228, 228, 228))
            .draw()
            .map_err(draw_error)?;
        for (k, (run, curve)) in self.runs.iter().zip(curves).enumerate() {
            let colour = series_colour(k);
            chart
                .draw_series(LineSeries::new(
                    curve.iter().copied(),
                    colour.stroke_width(2),
                ))
                .map_err(draw_error)?
                .label(self.legend(run))
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .position(legend_at)
            .label_font(font(14.0))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(180, 180, 180))
            .draw()
            .map_err(draw_error)?;
        Ok(())
    }

    fn draw_curves<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        curves: &[Vec<(f64, f64)>],
        y: std::ops::Range<f64>,
    ) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        // Epoch 0 has no place on a log axis.
        let curves: Vec<Vec<(f64, f64)>> = curves
            .iter()
            .map(|c| c.iter().copied().filter(|(t, _)| *t > 0.0).collect())
            .collect();
        self.draw_log_log(
            area,
            "error over time (mean of trials)",
            "epochs",
            self.first_epoch()..self.epochs.max(2) as f64,
            y,
            &curves,
            SeriesLabelPosition::LowerLeft,
        )
    }

    fn draw_spread<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        spreads: &[Option<Spread>],
        y: std::ops::Range<f64>,
    ) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        let n = self.runs.len() as i32;
        let mut chart = ChartBuilder::on(area)
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(64)
            .caption(
                format!(
                    "final error after {} epochs (min / mean / max)",
                    self.epochs
                ),
                font(17.0),
            )
            .build_cartesian_2d((0..n).into_segmented(), y.log_scale())
            .map_err(draw_error)?;
        let labels: Vec<String> = self
            .runs
            .iter()
            .map(|r| self.plan.display_value(&r.label))
            .collect();
        chart
            .configure_mesh()
            .x_desc(self.plan.axis_label())
            .y_desc("performance error (cm)")
            .label_style(font(14.0))
            .axis_desc_style(font(16.0))
            .x_labels(labels.len())
            .y_labels(LOG_TICKS)
            .x_label_formatter(&|v| match v {
                SegmentValue::CenterOf(i) => labels.get(*i as usize).cloned().unwrap_or_default(),
                _ => String::new(),
            })
            .y_label_formatter(&|v| tick_label(*v))
            // No light lines: asking a segmented axis for zero of them never ends in plotters
            // 0.3.7 (its integer tick search overflows), so they are drawn invisibly instead.
            .light_line_style(TRANSPARENT)
            .bold_line_style(RGBColor(228, 228, 228))
            .disable_x_mesh()
            .draw()
            .map_err(draw_error)?;
        for (k, spread) in spreads.iter().enumerate() {
            let Some(s) = spread else { continue };
            let x = SegmentValue::CenterOf(k as i32);
            let colour = series_colour(k);
            chart
                .draw_series(std::iter::once(ErrorBar::new_vertical(
                    x.clone(),
                    s.min,
                    s.mean,
                    s.max,
                    colour.filled().stroke_width(2),
                    12,
                )))
                .map_err(draw_error)?;
        }
        Ok(())
    }

    fn draw_time<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        curves: &[Vec<(f64, f64)>],
        y: std::ops::Range<f64>,
    ) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        let timed: Vec<Vec<(f64, f64)>> = self
            .runs
            .iter()
            .zip(curves)
            .map(|(run, curve)| {
                run.mean_elapsed_secs()
                    .iter()
                    .zip(curve)
                    .filter(|((epoch, _), _)| *epoch > 0)
                    .map(|((_, secs), (_, e))| (*secs, *e))
                    .collect()
            })
            .collect();
        let t_max = timed.iter().flatten().map(|(s, _)| *s).fold(1e-3, f64::max);
        let t_min = timed
            .iter()
            .flatten()
            .map(|(s, _)| *s)
            .fold(t_max, f64::min);
        self.draw_log_log(
            area,
            "error over one trial's wall time (mean of trials)",
            "wall time per trial (s)",
            t_min..t_max * 1.05,
            y,
            &timed,
            SeriesLabelPosition::UpperRight,
        )
    }
}

impl Drawing for SweepFigure<'_> {
    fn size_px(&self) -> (u32, u32) {
        (1280, 520)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        let body = titled(root, self.figure)?;
        let (left, right) = body.split_horizontally(700);
        let curves = self.curves_cm();
        let spreads = self.spreads_cm();
        let y = log_range_cm(
            curves
                .iter()
                .flatten()
                .map(|(_, e)| *e)
                .chain(spreads.iter().flatten().flat_map(|s| [s.min, s.max])),
        );
        self.draw_curves(&left, &curves, y.clone())?;
        if self.against_time {
            self.draw_time(&right, &curves, y)
        } else {
            self.draw_spread(&right, &spreads, y)
        }
    }
}
