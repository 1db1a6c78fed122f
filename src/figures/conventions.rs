//! The ablation of the two conventions the paper leaves open: how the disturbances spread
//! within R (`variation_amplitude`, eq. 16) and what the gradient step is divided by
//! (`gradient_scale`, eq. 14). Every combination runs the experiments behind the claims they
//! decide: the final error at R = 1.0 (height, Fig. 7a; position, Fig. 8a), the bootstrapping
//! speed under effector noise σ = 0, 1, 2, 4 cm (Fig. 12a) and the noise-free speed.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::canvas::{Drawing, draw_error, font, series_colour, tick, titled};
use super::error::FigureError;
use super::scale::Scale;
use super::sweep_figure::{LOG_TICKS, tick_label};
use crate::engine::{GradientScale, VariationAmplitude};
use crate::experiment::figure_catalog::Figure;
use crate::experiment::output::Spread;
use crate::experiment::{Sweep, SweepRun};

/// The swept "key" of the conventions figure, as its CSV and JSON name it.
pub const KEY: &str = "convention";

/// The four combinations in a fixed order, so the runs (and a cached run's data) do not
/// depend on which combination is the default.
pub fn combinations() -> Vec<(VariationAmplitude, GradientScale)> {
    let amplitudes = [VariationAmplitude::Peak, VariationAmplitude::Bounded];
    let scales = [GradientScale::WeightSum, GradientScale::Samples];
    amplitudes
        .iter()
        .flat_map(|a| scales.iter().map(move |s| (*a, *s)))
        .collect()
}

/// The combinations as tables and legends show them: the defaults first.
pub fn display_order() -> Vec<(VariationAmplitude, GradientScale)> {
    let default = (VariationAmplitude::default(), GradientScale::default());
    let mut all = combinations();
    all.sort_by_key(|c| *c != default);
    all
}

/// `bounded + weight_sum`.
pub fn combination_name(c: (VariationAmplitude, GradientScale)) -> String {
    format!("{} + {}", c.0.name(), c.1.name())
}

/// One experiment every combination runs.
pub struct Experiment {
    pub name: &'static str,
    preset: &'static str,
    sets: &'static [&'static str],
}

/// Effector noise levels of the bootstrapping panel, in metres.
pub const NOISE_M: [f64; 4] = [0.0, 0.01, 0.02, 0.04];

/// The bootstrapping runs stop here: the claim is about the first few thousand epochs.
const NOISE_EPOCHS: &str = "epochs=10000";

pub const EXPERIMENTS: &[Experiment] = &[
    Experiment {
        name: "height-R1",
        preset: "fig7-height",
        sets: &["range_rad=1.0", "eval_every=10"],
    },
    Experiment {
        name: "position-R1",
        preset: "fig8-position",
        sets: &["range_rad=1.0", "eval_every=100"],
    },
    Experiment {
        name: "noise-0",
        preset: "fig8-position",
        sets: &["noise_effector_m=0.0", NOISE_EPOCHS, "eval_every=50"],
    },
    Experiment {
        name: "noise-1",
        preset: "fig8-position",
        sets: &["noise_effector_m=0.01", NOISE_EPOCHS, "eval_every=50"],
    },
    Experiment {
        name: "noise-2",
        preset: "fig8-position",
        sets: &["noise_effector_m=0.02", NOISE_EPOCHS, "eval_every=50"],
    },
    Experiment {
        name: "noise-4",
        preset: "fig8-position",
        sets: &["noise_effector_m=0.04", NOISE_EPOCHS, "eval_every=50"],
    },
];

/// The name of the noise experiment for `NOISE_M[k]`.
fn noise_experiment(k: usize) -> &'static str {
    EXPERIMENTS[2 + k].name
}

/// `bounded+weight_sum:height-R1`: a CSV-safe label for one run.
pub fn label(c: (VariationAmplitude, GradientScale), experiment: &str) -> String {
    format!("{}+{}:{experiment}", c.0.name(), c.1.name())
}

/// Every combination × experiment, at `scale`.
pub fn sweep(scale: &Scale) -> Result<Sweep, FigureError> {
    let mut points = Vec::new();
    for c in combinations() {
        for e in EXPERIMENTS {
            let mut table = scale.source(e.preset, e.sets).table()?;
            scale.apply(&mut table);
            table.insert(
                "variation_amplitude".into(),
                toml::Value::String(c.0.name().into()),
            );
            table.insert(
                "gradient_scale".into(),
                toml::Value::String(c.1.name().into()),
            );
            points.push((label(c, e.name), table));
        }
    }
    Ok(Sweep::from_tables(KEY, points)?)
}

/// The runs of one combination, looked up by experiment.
pub struct Outcome<'a> {
    pub combination: (VariationAmplitude, GradientScale),
    runs: &'a [SweepRun],
}

impl<'a> Outcome<'a> {
    /// One per combination, the defaults first.
    pub fn all(runs: &'a [SweepRun]) -> Vec<Outcome<'a>> {
        display_order()
            .into_iter()
            .map(|combination| Outcome { combination, runs })
            .collect()
    }

    pub fn run(&self, experiment: &str) -> Option<&'a SweepRun> {
        let want = label(self.combination, experiment);
        self.runs.iter().find(|r| r.label == want)
    }

    pub fn finals(&self, experiment: &str) -> Option<Spread> {
        self.run(experiment).and_then(|r| Spread::of(&r.finals_m()))
    }

    /// Epochs until the mean error is at most 10 cm, per noise level.
    pub fn bootstrap_epochs(&self) -> Vec<Option<u64>> {
        (0..NOISE_M.len())
            .map(|k| self.run(noise_experiment(k)).and_then(|r| r.epochs_to(0.1)))
            .collect()
    }

    /// Every noise level above zero reaches 10 cm sooner than the noise-free run.
    pub fn noise_speeds_up(&self) -> bool {
        let e = self.bootstrap_epochs();
        match e.first() {
            Some(Some(clean)) => e[1..].iter().all(|n| matches!(n, Some(n) if n < clean)),
            Some(None) => e[1..].iter().all(Option::is_some),
            None => false,
        }
    }
}

pub struct ConventionsFigure<'a> {
    pub figure: &'a Figure,
    pub runs: &'a [SweepRun],
}

const CM_PER_M: f64 = 100.0;

impl ConventionsFigure<'_> {
    fn draw_finals<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        let outcomes = Outcome::all(self.runs);
        let groups = [
            ("height, n = 1", "height-R1"),
            ("position, n = 2", "position-R1"),
        ];
        let top = outcomes
            .iter()
            .flat_map(|o| groups.iter().filter_map(|(_, e)| o.finals(e)))
            .map(|s| CM_PER_M * s.max)
            .fold(2.5f64, f64::max);
        let mut chart = ChartBuilder::on(area)
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(56)
            .caption("final error at R = 1.0 (min / mean / max)", font(17.0))
            .build_cartesian_2d(-0.5f64..1.5, 0.0..top * 1.1)
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(3)
            .x_label_formatter(&|v| {
                groups
                    .iter()
                    .enumerate()
                    .find(|(k, _)| (*v - *k as f64).abs() < 1e-6)
                    .map_or(String::new(), |(_, (name, _))| name.to_string())
            })
            .y_desc("performance error (cm)")
            .y_label_formatter(&|v| tick(*v, 1))
            .label_style(font(14.0))
            .axis_desc_style(font(16.0))
            .bold_line_style(RGBColor(228, 228, 228))
            .light_line_style(TRANSPARENT)
            .draw()
            .map_err(draw_error)?;
        // The paper's bound: 1–2 cm (Fig. 7a), below 2 cm (Fig. 8a).
        chart
            .draw_series(DashedLineSeries::new(
                [(-0.5, 2.0), (1.5, 2.0)],
                6,
                4,
                RGBColor(120, 120, 120).stroke_width(1),
            ))
            .map_err(draw_error)?;
        chart
            .draw_series(std::iter::once(Text::new(
                "the paper's bound, 2 cm",
                (-0.45, 2.0 + 0.03 * top),
                font(13.0),
            )))
            .map_err(draw_error)?;
        let width = 0.8 / outcomes.len() as f64;
        for (k, o) in outcomes.iter().enumerate() {
            let colour = series_colour(k);
            for (g, (_, experiment)) in groups.iter().enumerate() {
                let Some(s) = o.finals(experiment) else {
                    continue;
                };
                let x = g as f64 - 0.4 + width * (k as f64 + 0.5);
                chart
                    .draw_series(std::iter::once(ErrorBar::new_vertical(
                        x,
                        CM_PER_M * s.min,
                        CM_PER_M * s.mean,
                        CM_PER_M * s.max,
                        colour.filled().stroke_width(2),
                        10,
                    )))
                    .map_err(draw_error)?;
            }
        }
        Ok(())
    }

    fn draw_bootstrap<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        let outcomes = Outcome::all(self.runs);
        let top = outcomes
            .iter()
            .flat_map(|o| o.bootstrap_epochs())
            .flatten()
            .max()
            .unwrap_or(1000) as f64;
        let mut chart = ChartBuilder::on(area)
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(64)
            .caption("epochs to 10 cm under effector noise", font(17.0))
            .build_cartesian_2d(-0.3f64..4.3, 0.0..top * 1.15)
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .x_desc("σ (cm), position task, m = 3")
            .y_desc("epochs until mean error ≤ 10 cm")
            .x_labels(6)
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .label_style(font(14.0))
            .axis_desc_style(font(16.0))
            .bold_line_style(RGBColor(228, 228, 228))
            .light_line_style(TRANSPARENT)
            .draw()
            .map_err(draw_error)?;
        for (k, o) in outcomes.iter().enumerate() {
            let colour = series_colour(k);
            let points: Vec<(f64, f64)> = NOISE_M
                .iter()
                .zip(o.bootstrap_epochs())
                .filter_map(|(s, e)| e.map(|e| (CM_PER_M * s, e as f64)))
                .collect();
            chart
                .draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))
                .map_err(draw_error)?
                .label(combination_name(o.combination))
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2))
                });
            chart
                .draw_series(points.iter().map(|p| Circle::new(*p, 4, colour.filled())))
                .map_err(draw_error)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font(font(14.0))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(180, 180, 180))
            .draw()
            .map_err(draw_error)?;
        Ok(())
    }

    fn draw_noise_free<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        let outcomes = Outcome::all(self.runs);
        let curves: Vec<Vec<(f64, f64)>> = outcomes
            .iter()
            .map(|o| {
                o.run(noise_experiment(0)).map_or(Vec::new(), |r| {
                    r.mean_curve_m()
                        .into_iter()
                        .filter(|(t, _)| *t > 0)
                        .map(|(t, e)| (t as f64, CM_PER_M * e))
                        .collect()
                })
            })
            .collect();
        let all = || curves.iter().flatten();
        let (t_lo, t_hi) = all().fold((f64::INFINITY, 1.0f64), |(lo, hi), (t, _)| {
            (lo.min(*t), hi.max(*t))
        });
        let (e_lo, e_hi) = all().fold((f64::INFINITY, 0.0f64), |(lo, hi), (_, e)| {
            (lo.min(*e), hi.max(*e))
        });
        if !(t_lo.is_finite() && e_lo.is_finite() && e_lo > 0.0) {
            return Ok(());
        }
        let mut chart = ChartBuilder::on(area)
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(56)
            .caption("noise-free speed (σ = 0, mean of trials)", font(17.0))
            .build_cartesian_2d(
                (t_lo..t_hi.max(t_lo * 2.0)).log_scale(),
                (e_lo / 1.3..e_hi * 1.3).log_scale(),
            )
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .x_desc("epochs")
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
        for (k, curve) in curves.iter().enumerate() {
            chart
                .draw_series(LineSeries::new(
                    curve.iter().copied(),
                    series_colour(k).stroke_width(2),
                ))
                .map_err(draw_error)?;
        }
        Ok(())
    }
}

impl Drawing for ConventionsFigure<'_> {
    fn size_px(&self) -> (u32, u32) {
        (1500, 520)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        let body = titled(root, self.figure)?;
        let panels = body.split_evenly((1, 3));
        self.draw_finals(&panels[0])?;
        self.draw_bootstrap(&panels[1])?;
        self.draw_noise_free(&panels[2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_come_first_and_every_combination_once() {
        let all = display_order();
        assert_eq!(combinations().len(), 4);
        assert_eq!(all.len(), 4);
        assert_eq!(
            all[0],
            (VariationAmplitude::default(), GradientScale::default())
        );
        for (k, c) in all.iter().enumerate() {
            assert!(!all[k + 1..].contains(c));
        }
    }

    #[test]
    fn quick_sweep_sets_both_keys_on_every_run() {
        let scale = Scale {
            quick: true,
            ..Scale::default()
        };
        let sweep = sweep(&scale).expect("sweep");
        assert_eq!(sweep.points.len(), 4 * EXPERIMENTS.len());
        for p in &sweep.points {
            let (combination, _) = p.label.split_once(':').expect("label");
            let want = format!(
                "{}+{}",
                p.config.variation_amplitude.name(),
                p.config.gradient_scale.name()
            );
            assert_eq!(combination, want);
        }
    }

    #[test]
    fn speed_up_needs_every_noise_level_faster_than_none() {
        let c = display_order()[0];
        // Epochs to 10 cm = two thirds of `to_zero`.
        let runs = |to_zero: [u64; 4]| -> Vec<SweepRun> {
            (0..4)
                .map(|k| {
                    crate::figures::made_up::falling(&label(c, noise_experiment(k)), to_zero[k])
                })
                .collect()
        };
        let faster = runs([1500, 1200, 900, 600]);
        let o = &Outcome::all(&faster)[0];
        assert_eq!(
            o.bootstrap_epochs(),
            vec![Some(1000), Some(800), Some(600), Some(400)]
        );
        assert!(o.noise_speeds_up());
        let one_slower = runs([1500, 1200, 1800, 600]);
        assert!(!Outcome::all(&one_slower)[0].noise_speeds_up());
        let equal = runs([1500, 1500, 1500, 1500]);
        assert!(!Outcome::all(&equal)[0].noise_speeds_up());
    }
}
