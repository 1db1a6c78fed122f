//! Fig. 11: one learned estimate of the humanoid reaching the corners of its target cube, drawn
//! in front, side and top projections, and each joint's range of g_i(x*) over X* (normalised)
//! so that the joints irrelevant to the task are seen to stay put.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::canvas::{Drawing, draw_error, font, tick, titled};
use super::{Figure, FigureError, Scale};
use crate::engine::learn::targets::lattice_edges;
use crate::engine::robot::task::AXIS_NAMES;
use crate::engine::{JointUse, Learner, Snapshot, StepOutcome, joint_uses};
use crate::experiment::Config;
use crate::experiment::csv_text::CsvText;
use crate::render::views::marker_targets;
use crate::render::views::workspace::lift;

/// The preset Fig. 11 learns on, with the paper's default P = 3 and R = 0.2.
pub const PRESET: &str = "fig10-humanoid";

pub struct ReachFigure {
    pub figure: &'static Figure,
    pub config: Config,
    pub snapshot: Snapshot,
    pub joints: Vec<JointUse>,
    /// ‖f(g(x*)) − x*‖ at the cube's corners, in metres.
    pub corner_errors_m: Vec<f64>,
}

const TARGET: RGBColor = RGBColor(170, 170, 170);
const POSTURE: RGBColor = RGBColor(0, 114, 178);
const HOME: RGBColor = RGBColor(120, 120, 120);
const RELEVANT: RGBColor = RGBColor(0, 114, 178);
const IRRELEVANT: RGBColor = RGBColor(213, 94, 0);

/// Epochs the figure runs at `scale`, for a progress bar.
pub fn planned_epochs(scale: &Scale) -> Result<u64, FigureError> {
    Ok(config(scale)?.epochs)
}

/// The one config the figure runs.
pub fn config(scale: &Scale) -> Result<Config, FigureError> {
    let mut table = scale.source(PRESET, &[]).table()?;
    scale.apply(&mut table);
    table.insert("trials".into(), toml::Value::Integer(1));
    Ok(Config::from_table(&table)?)
}

impl ReachFigure {
    pub fn run(
        figure: &'static Figure,
        scale: &Scale,
        progress: &(dyn Fn(u64) + Sync),
    ) -> Result<Self, FigureError> {
        let config = config(scale)?;
        let mut learner = Learner::new(config.learner_params(), config.seed, 0);
        let chunk = 100;
        let mut done = 0;
        while done < config.epochs {
            let epochs = chunk.min(config.epochs - done);
            if learner.run(epochs) == StepOutcome::Diverged {
                break;
            }
            done += epochs;
            progress(epochs);
        }
        let snapshot = Snapshot::capture(&learner, &[]);
        Ok(Self::from_snapshot(figure, config, snapshot))
    }

    /// What the figure shows of a learned estimate.
    pub fn from_snapshot(figure: &'static Figure, config: Config, snapshot: Snapshot) -> Self {
        let p = &snapshot.params;
        let joints = joint_uses(&snapshot, &p.targets.grid_points());
        let corner_errors_m = corners(&snapshot)
            .iter()
            .map(|t| {
                let reached = p.robot.effector(&snapshot.posture(t));
                p.observation
                    .axes()
                    .iter()
                    .zip(t)
                    .map(|(&a, v)| (reached[a] - v).powi(2))
                    .sum::<f64>()
                    .sqrt()
            })
            .collect();
        Self {
            figure,
            config,
            snapshot,
            joints,
            corner_errors_m,
        }
    }

    /// `ID.csv`: one row per joint, the numbers the joint panel and the report show.
    pub fn csv(&self) -> String {
        let mut out = CsvText::new(&[
            "joint",
            "name",
            "moves_effector",
            "home",
            "min",
            "max",
            "range",
        ]);
        for (i, j) in self.joints.iter().enumerate() {
            out.row([
                (i + 1).to_string(),
                j.name.clone(),
                j.moves_effector.to_string(),
                j.home.to_string(),
                j.min.to_string(),
                j.max.to_string(),
                j.range().to_string(),
            ]);
        }
        out.finish()
    }

    /// `ID.toml`: the config run, as one `[[run]]` table like every figure's.
    pub fn config_toml(&self) -> String {
        format!(
            "# {}: one trial of `{PRESET}`\n\n[[run]]\n{}",
            self.figure.id,
            self.config.to_toml()
        )
    }

    fn projection<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        [ha, va]: [usize; 2],
        caption: &str,
    ) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        let snap = &self.snapshot;
        let p = &snap.params;
        let n = p.observation.dims();
        let grid = p.targets.grid_points();
        let targets: Vec<[f64; 3]> = grid.chunks_exact(n).map(|t| lift(snap, t)).collect();
        let reached: Vec<[f64; 3]> = grid
            .chunks_exact(n)
            .map(|t| p.robot.effector(&snap.posture(t)))
            .collect();
        let postures: Vec<Vec<([f64; 3], [f64; 3])>> = corners(snap)
            .iter()
            .map(|t| p.robot.skeleton(&snap.posture(t)))
            .collect();
        let home = p.robot.skeleton(&p.home);
        // One box for every projection's content, the same span across and up.
        let (mut lo, mut hi) = ([0.0f64; 2], [0.0f64; 2]);
        let mut include = |q: [f64; 3]| {
            for (k, a) in [ha, va].into_iter().enumerate() {
                lo[k] = lo[k].min(q[a]);
                hi[k] = hi[k].max(q[a]);
            }
        };
        for (a, b) in postures.iter().flatten().chain(&home) {
            include(*a);
            include(*b);
        }
        targets.iter().for_each(|t| include(*t));
        let span = (hi[0] - lo[0]).max(hi[1] - lo[1]) * 1.1;
        let centre = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
        let range = |k: usize| (centre[k] - 0.5 * span)..(centre[k] + 0.5 * span);
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(46)
            .caption(caption, font(16.0))
            .build_cartesian_2d(range(0), range(1))
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(format!("{} (m)", AXIS_NAMES[ha]))
            .y_desc(format!("{} (m)", AXIS_NAMES[va]))
            .label_style(font(12.0))
            .axis_desc_style(font(13.0))
            .x_labels(6)
            .y_labels(6)
            .x_label_formatter(&|v| tick(*v, 1))
            .y_label_formatter(&|v| tick(*v, 1))
            .draw()
            .map_err(draw_error)?;
        let to = |q: [f64; 3]| (q[ha], q[va]);
        let edges = lattice_edges(&p.targets.counts());
        let segment = |points: &[[f64; 3]], colour: RGBColor, width: u32| {
            edges
                .iter()
                .map(|&(a, b)| {
                    PathElement::new(
                        vec![to(points[a]), to(points[b])],
                        colour.stroke_width(width),
                    )
                })
                .collect::<Vec<_>>()
        };
        chart
            .draw_series(segment(&targets, TARGET, 1))
            .map_err(draw_error)?;
        chart
            .draw_series(home.iter().map(|(a, b)| {
                PathElement::new(vec![to(*a), to(*b)], HOME.mix(0.8).stroke_width(4))
            }))
            .map_err(draw_error)?;
        for skeleton in &postures {
            chart
                .draw_series(skeleton.iter().map(|(a, b)| {
                    PathElement::new(vec![to(*a), to(*b)], POSTURE.mix(0.55).stroke_width(2))
                }))
                .map_err(draw_error)?;
        }
        chart
            .draw_series(segment(&reached, BLACK, 1))
            .map_err(draw_error)?;
        chart
            .draw_series(std::iter::once(Circle::new(
                to([0.0; 3]),
                5,
                BLACK.filled(),
            )))
            .map_err(draw_error)?;
        Ok(())
    }

    fn joint_panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        let count = self.joints.len();
        let names: Vec<String> = self.joints.iter().map(|j| j.name.clone()).collect();
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(130)
            .caption(
                "range of g_i(x*) over X* per joint (bar), home posture (tick); \
                 blue: moves the hand, orange: does not",
                font(16.0),
            )
            .build_cartesian_2d(-1.05..1.05, -0.5..(count as f64 - 0.5))
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("normalised joint value")
            .label_style(font(12.0))
            .axis_desc_style(font(13.0))
            .x_labels(9)
            .y_labels(count)
            .x_label_formatter(&|v| tick(*v, 2))
            .y_label_formatter(&|v| {
                let k = v.round();
                if (v - k).abs() < 1e-6 && k >= 0.0 {
                    // Top to bottom in the learner's order.
                    names
                        .get(count - 1 - k as usize)
                        .cloned()
                        .unwrap_or_default()
                } else {
                    String::new()
                }
            })
            .draw()
            .map_err(draw_error)?;
        for (i, j) in self.joints.iter().enumerate() {
            let y = (count - 1 - i) as f64;
            let colour = if j.moves_effector {
                RELEVANT
            } else {
                IRRELEVANT
            };
            // A bar at least a hair wide, so a fixed joint still shows where it sits.
            let (lo, hi) = (j.min.min(j.max - 0.004), j.max.max(j.min + 0.004));
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(lo, y - 0.3), (hi, y + 0.3)],
                    colour.filled(),
                )))
                .map_err(draw_error)?;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(j.home, y - 0.42), (j.home, y + 0.42)],
                    BLACK.stroke_width(2),
                )))
                .map_err(draw_error)?;
        }
        Ok(())
    }
}

/// The lattice's corners and centre, as the window's markers.
fn corners(snap: &Snapshot) -> Vec<Vec<f64>> {
    marker_targets(&snap.params.targets)
}

impl Drawing for ReachFigure {
    fn size_px(&self) -> (u32, u32) {
        (1500, 1060)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        let area = titled(root, self.figure)?;
        let (top, bottom) = area.split_vertically(520);
        let panels = top.split_evenly((1, 3));
        let views = [
            (
                [1, 2],
                "front (y–z): target cube grey, reached black, postures blue",
            ),
            ([0, 2], "side (x–z)"),
            ([0, 1], "top (x–y)"),
        ];
        for (panel, (axes, caption)) in panels.iter().zip(views) {
            self.projection(panel, axes, caption)?;
        }
        self.joint_panel(&bottom)
    }
}
