//! Figures of a few learner states (Figs. 2, 3, 5, 6, 9): each panel is one snapshot drawn in
//! joint space over the contours of f (2-DOF height task) or in the workspace (position task).
//! What is drawn is first collected as named point series, so `ID.csv` holds exactly the
//! points of the picture.

use std::f64::consts::{FRAC_PI_2, PI};

use plotters::coord::Shift;
use plotters::prelude::*;

use super::canvas::{Drawing, draw_error, font, tick, titled};
use super::contours::contour_lines;
pub use super::snapshot_legend::Mark;
use super::snapshot_legend::{draw_legend, legend_strip_px};
use super::{Figure, FigureError, Scale, SnapshotPlan};
use crate::engine::learn::stages::StageBounds;
use crate::engine::{SampleKind, Snapshot, TargetSet, Task};
use crate::experiment::Config;
use crate::experiment::csv_text::CsvText;
use crate::experiment::record::RecordedTrial;
use crate::render::colormap::viridis;
use crate::render::views::joint_space::wrap;
use crate::render::views::marker_targets;

#[derive(Clone, Debug)]
pub struct Series {
    pub name: String,
    pub mark: Mark,
    pub points: Vec<(f64, f64)>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum View {
    /// q1 × q2 over the contours of f (2-DOF height task).
    JointSpace,
    /// The plane of the arm, in metres.
    Workspace,
}

pub struct Panel {
    pub caption: String,
    pub view: View,
    pub snapshot: Snapshot,
    pub series: Vec<Series>,
}

pub struct SnapshotFigure {
    pub figure: &'static Figure,
    /// How the panels were chosen, for the subtitle and the report.
    pub note: String,
    /// The configs run, named.
    pub configs: Vec<(String, Config)>,
    pub panels: Vec<Panel>,
}

const SAMPLE: RGBColor = RGBColor(0, 158, 115);
const ARM: RGBColor = RGBColor(0, 114, 178);
const GREY: RGBColor = RGBColor(170, 170, 170);
const HOME_POSTURE: RGBColor = RGBColor(120, 120, 120);
/// Contour levels of the height field, every 10 cm as in the window's joint-space view.
const CONTOUR_STEP_M: f64 = 0.1;
/// Trials searched for a panel that shows a particular outcome.
const CANDIDATE_TRIALS: u64 = 8;

fn config(preset: &str, sets: &[&str], scale: &Scale) -> Result<Config, FigureError> {
    let mut table = scale.source(preset, sets).table()?;
    scale.apply_seed(&mut table);
    table.insert("trials".into(), toml::Value::Integer(1));
    Ok(Config::from_table(&table)?)
}

/// Snapshots of trial `trial` of `config` at each of `epochs` (increasing).
fn capture(
    config: &Config,
    trial: u64,
    epochs: &[u64],
    progress: &(dyn Fn(u64) + Sync),
) -> Vec<Snapshot> {
    let mut run = RecordedTrial::new(config, trial);
    epochs
        .iter()
        .map(|&e| {
            let before = run.epoch();
            run.advance_to(e);
            run.record_now();
            progress(e.saturating_sub(before));
            Snapshot::capture(run.learner(), run.history())
        })
        .collect()
}

fn cm(snap: &Snapshot) -> f64 {
    100.0 * snap.error.mean_m
}

/// Epochs a plan runs in its full form and `--quick`.
fn epochs_of(plan: SnapshotPlan, quick: bool) -> Vec<u64> {
    let (height, position) = (
        Scale::quick_epochs(Task::Height),
        Scale::quick_epochs(Task::Position),
    );
    match (plan, quick) {
        (SnapshotPlan::DirectDrift, false) => vec![10, 100, 1000, 10_000],
        (SnapshotPlan::DirectDrift, true) => vec![10, 50, 200, height],
        (SnapshotPlan::Redundant, false) => vec![100_000],
        (SnapshotPlan::Redundant, true) => vec![position],
        (_, false) => vec![10_000],
        (_, true) => vec![height],
    }
}

/// Epochs run, for a progress bar (trials searched for an outcome count as run).
pub fn planned_epochs(plan: SnapshotPlan, scale: &Scale) -> u64 {
    let last = epochs_of(plan, scale.quick).last().copied().unwrap_or(0);
    match plan {
        SnapshotPlan::MotorVsGoal | SnapshotPlan::Stages => 2 * last,
        SnapshotPlan::DirectDrift | SnapshotPlan::HomePostures => (CANDIDATE_TRIALS + 1) * last,
        SnapshotPlan::Redundant => last,
    }
}

/// The config most of a plan's epochs run, for estimating its cost.
pub fn main_config(plan: SnapshotPlan, scale: &Scale) -> Result<Config, FigureError> {
    match plan {
        SnapshotPlan::Redundant => config("fig8-position", &["joints=10"], scale),
        _ => config("fig7-height", &[], scale),
    }
}

impl SnapshotFigure {
    pub fn run(
        figure: &'static Figure,
        plan: SnapshotPlan,
        scale: &Scale,
        progress: &(dyn Fn(u64) + Sync),
    ) -> Result<Self, FigureError> {
        let epochs = epochs_of(plan, scale.quick);
        let last = *epochs.last().unwrap_or(&0);
        let mut configs = Vec::new();
        let mut panels = Vec::new();
        let note;
        match plan {
            SnapshotPlan::MotorVsGoal => {
                let motor = config("fig7-height", &["strategy=motor"], scale)?;
                let goal = config("fig7-height", &[], scale)?;
                for (name, c, letter) in [
                    ("motor babbling", &motor, 'a'),
                    ("goal babbling", &goal, 'b'),
                ] {
                    let snap = capture(c, 0, &[last], progress).remove(0);
                    panels.push(Panel::joint_space(
                        format!("({letter}) {name}: {:.1} cm after {last} epochs", cm(&snap)),
                        snap,
                    ));
                    configs.push((name.to_string(), c.clone()));
                }
                note = "Trial 0 of each; crosses: the last epoch's samples.".into();
            }
            SnapshotPlan::DirectDrift => {
                let c = config("fig7-height", &["strategy=direct"], scale)?;
                // Plain goal-directed exploration fails in most trials but not all (II-A: it may
                // succeed from a lucky start); show the first trial that fails, and say so.
                let mut chosen = None;
                for trial in 0..CANDIDATE_TRIALS {
                    let end = capture(&c, trial, &[last], progress).remove(0);
                    if end.error.mean_m > 0.1 {
                        chosen = Some(trial);
                        break;
                    }
                }
                let trial = chosen.unwrap_or(0);
                note = match chosen {
                    Some(t) => format!(
                        "Trial {t}: the first of trials 0–{} whose error stays above 10 cm.",
                        CANDIDATE_TRIALS - 1
                    ),
                    None => format!(
                        "None of trials 0–{} stayed above 10 cm; trial 0 shown.",
                        CANDIDATE_TRIALS - 1
                    ),
                };
                for (k, snap) in capture(&c, trial, &epochs, progress)
                    .into_iter()
                    .enumerate()
                {
                    let letter = (b'a' + k as u8) as char;
                    panels.push(Panel::joint_space(
                        format!("({letter}) epoch {}: {:.1} cm", snap.epoch, cm(&snap)),
                        snap,
                    ));
                }
                configs.push(("plain goal-directed exploration".into(), c));
            }
            SnapshotPlan::Stages => {
                let c = config("fig7-height", &[], scale)?;
                // The stages are known only once the curve is: run the trial once to read them,
                // then again (same seed, same numbers) to stop at each.
                let whole = capture(&c, 0, &[last], progress).remove(0);
                let bounds = StageBounds::detect(&whole.history);
                let expansion = bounds.expansion_from.unwrap_or((last / 100).max(1));
                let tuning = bounds.tuning_from.unwrap_or(last / 4).max(expansion + 1);
                let middle = ((expansion as f64 * tuning as f64).sqrt().round() as u64)
                    .clamp(expansion + 1, tuning);
                let moments = [0, expansion, middle, last];
                let names = ["initial", "orientation", "expansion", "tuning"];
                for (k, snap) in capture(&c, 0, &moments, progress).into_iter().enumerate() {
                    let letter = (b'a' + k as u8) as char;
                    panels.push(Panel::joint_space(
                        format!(
                            "({letter}) {}, epoch {}: {:.1} cm",
                            names[k],
                            snap.epoch,
                            cm(&snap)
                        ),
                        snap,
                    ));
                }
                note = format!(
                    "Trial 0. Stages read off its error curve by babble's stage rule: expansion \
                     from epoch {expansion}, tuning from epoch {}.",
                    bounds
                        .tuning_from
                        .map_or("— (not reached)".to_string(), |t| t.to_string())
                );
                configs.push(("goal babbling".into(), c));
            }
            SnapshotPlan::HomePostures => {
                let bent = config(
                    "fig7-height",
                    &[&format!("home_rad=[0.0, {FRAC_PI_2}]")],
                    scale,
                )?;
                let singular = config(
                    "fig7-height",
                    &[&format!("home_rad=[{FRAC_PI_2}, 0.0]")],
                    scale,
                )?;
                let snap = capture(&bent, 0, &[last], progress).remove(0);
                panels.push(Panel::joint_space(
                    format!("(a) home (0, π/2): {:.1} cm", cm(&snap)),
                    snap,
                ));
                // From the singular posture the estimate can leave to either side; find one
                // trial of each among the first few.
                let mut outcomes: Vec<Snapshot> = Vec::new();
                for trial in 0..CANDIDATE_TRIALS {
                    let snap = capture(&singular, trial, &[last], progress).remove(0);
                    let side = |s: &Snapshot| wrap(s.posture(&[0.0])[1]) > 0.0;
                    if outcomes.iter().all(|o| side(o) != side(&snap)) {
                        outcomes.push(snap);
                    }
                    if outcomes.len() == 2 {
                        break;
                    }
                }
                let found_both = outcomes.len() == 2;
                for (k, snap) in outcomes.into_iter().enumerate() {
                    let letter = (b'b' + k as u8) as char;
                    panels.push(Panel::joint_space(
                        format!("({letter}) home (π/2, 0): {:.1} cm", cm(&snap)),
                        snap,
                    ));
                }
                note = if found_both {
                    "(a) trial 0; (b), (c): the first trials, among 0–7, that left the singular \
                     home posture to each side."
                        .into()
                } else {
                    "(a) trial 0; (b): every one of trials 0–7 left the singular home posture \
                     to the same side."
                        .into()
                };
                configs.push(("home (0, pi/2)".into(), bent));
                configs.push(("home (pi/2, 0)".into(), singular));
            }
            SnapshotPlan::Redundant => {
                let c = config("fig8-position", &["joints=10"], scale)?;
                let snap = capture(&c, 0, &[last], progress).remove(0);
                panels.push(Panel::workspace(
                    "(a) target grid X* and the home posture".into(),
                    snap.clone(),
                    false,
                ));
                panels.push(Panel::workspace(
                    format!(
                        "(b) reached f(g(x*)) after {last} epochs: {:.2} cm",
                        cm(&snap)
                    ),
                    snap,
                    true,
                ));
                note = "Trial 0; grey: targets, black: reached, blue: postures g(x*).".into();
                configs.push(("position, m = 10".into(), c));
            }
        }
        Ok(Self {
            figure,
            note,
            configs,
            panels,
        })
    }

    /// `panel,series,x,y`: every point drawn (joint angles in rad, positions in m).
    pub fn csv(&self) -> String {
        let mut csv = CsvText::new(&["panel", "series", "x", "y"]);
        for (k, panel) in self.panels.iter().enumerate() {
            for s in &panel.series {
                for (x, y) in &s.points {
                    if x.is_finite() && y.is_finite() {
                        csv.row([k.to_string(), s.name.clone(), x.to_string(), y.to_string()]);
                    }
                }
            }
        }
        csv.finish()
    }

    pub fn configs_toml(&self) -> String {
        let mut text = format!("# {}: {}\n", self.figure.id, self.note);
        for (name, c) in &self.configs {
            text.push_str(&format!("\n[[run]]\n# {name}\n{}", c.to_toml()));
        }
        text
    }
}

/// Postures along the height range as (q1, q2) points, wrapped, with a NaN break wherever
/// wrapping jumps across the view.
fn estimate_curve(snap: &Snapshot) -> Vec<(f64, f64)> {
    let TargetSet::Height { range, .. } = &snap.params.targets else {
        return Vec::new();
    };
    let mut points: Vec<(f64, f64)> = Vec::new();
    for k in 0..=200 {
        let x = range.min + (range.max - range.min) * k as f64 / 200.0;
        let q = snap.posture(&[x]);
        let p = (wrap(q[0]), wrap(q[1]));
        if let Some(&(a, b)) = points.last()
            && ((p.0 - a).abs() > PI || (p.1 - b).abs() > PI)
        {
            points.push((f64::NAN, f64::NAN));
        }
        points.push(p);
    }
    points
}

fn viridis_rgb(t: f64) -> RGBColor {
    let [r, g, b] = viridis(t);
    RGBColor((r * 255.0) as u8, (g * 255.0) as u8, (b * 255.0) as u8)
}

impl Panel {
    fn joint_space(caption: String, snapshot: Snapshot) -> Self {
        let s = &snapshot.samples;
        let m = s.joints;
        let samples = s
            .kinds
            .iter()
            .enumerate()
            .filter(|(_, k)| **k == SampleKind::Explored)
            .map(|(i, _)| (wrap(s.commands[i * m]), wrap(s.commands[i * m + 1])))
            .collect();
        let mut series = vec![
            Series {
                name: "sample".into(),
                mark: Mark::Crosses(SAMPLE),
                points: samples,
            },
            Series {
                name: "estimate".into(),
                mark: Mark::Line(BLACK, 2),
                points: estimate_curve(&snapshot),
            },
        ];
        let reach = snapshot.params.robot.reach_m(&snapshot.params.home);
        for target in marker_targets(&snapshot.params.targets) {
            let q = snapshot.posture(&target);
            series.push(Series {
                name: format!("marker {:.1} m", target[0]),
                mark: Mark::Discs(viridis_rgb(0.5 + 0.5 * target[0] / reach)),
                points: vec![(wrap(q[0]), wrap(q[1]))],
            });
        }
        let home = &snapshot.params.home;
        series.push(Series {
            name: "home".into(),
            mark: Mark::Ring(SAMPLE),
            points: vec![(wrap(home[0]), wrap(home[1]))],
        });
        Self {
            caption,
            view: View::JointSpace,
            snapshot,
            series,
        }
    }

    fn workspace(caption: String, snapshot: Snapshot, reached: bool) -> Self {
        let (TargetSet::Lattice { axes, .. }, Some(arm)) =
            (&snapshot.params.targets, snapshot.params.robot.as_planar())
        else {
            return Self {
                caption,
                view: View::Workspace,
                snapshot,
                series: Vec::new(),
            };
        };
        let [x, y] = axes[..] else {
            return Self {
                caption,
                view: View::Workspace,
                snapshot,
                series: Vec::new(),
            };
        };
        let (nx, ny) = (x.count, y.count);
        let targets: Vec<(f64, f64)> = (0..ny)
            .flat_map(|j| (0..nx).map(move |i| (x.value(i), y.value(j))))
            .collect();
        let lattice = |points: &[(f64, f64)]| {
            // Rows, then columns, each a polyline; NaN between them.
            let mut line = Vec::new();
            for j in 0..ny {
                line.extend((0..nx).map(|i| points[j * nx + i]));
                line.push((f64::NAN, f64::NAN));
            }
            for i in 0..nx {
                line.extend((0..ny).map(|j| points[j * nx + i]));
                line.push((f64::NAN, f64::NAN));
            }
            line
        };
        let arm_line = |q: &[f64]| -> Vec<(f64, f64)> {
            arm.joint_positions(q)
                .iter()
                .map(|p| (p[0], p[1]))
                .collect()
        };
        let mut series = vec![Series {
            name: "target grid".into(),
            mark: Mark::Line(GREY, 2),
            points: lattice(&targets),
        }];
        if reached {
            for (k, (i, j)) in [
                (0, 0),
                (nx / 2, 0),
                (nx - 1, 0),
                (0, ny / 2),
                (nx / 2, ny / 2),
            ]
            .into_iter()
            .chain([
                (nx - 1, ny / 2),
                (0, ny - 1),
                (nx / 2, ny - 1),
                (nx - 1, ny - 1),
            ])
            .enumerate()
            {
                let q = snapshot.posture(&[x.value(i), y.value(j)]);
                series.push(Series {
                    name: format!("posture {k}"),
                    mark: Mark::Line(ARM, 2),
                    points: arm_line(&q),
                });
            }
            // Over the postures, so the grid stays readable.
            let reached: Vec<(f64, f64)> = targets
                .iter()
                .map(|&(tx, ty)| {
                    let p = arm.effector(&snapshot.posture(&[tx, ty]));
                    (p[0], p[1])
                })
                .collect();
            series.push(Series {
                name: "reached grid".into(),
                mark: Mark::Line(BLACK, 2),
                points: lattice(&reached),
            });
        } else {
            series.push(Series {
                name: "home posture".into(),
                mark: Mark::Line(HOME_POSTURE, 3),
                points: arm_line(&snapshot.params.home),
            });
        }
        Self {
            caption,
            view: View::Workspace,
            snapshot,
            series,
        }
    }

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        let (x_range, y_range, x_desc, y_desc) = match self.view {
            View::JointSpace => (-PI..PI, -PI..PI, "q1 (rad)", "q2 (rad)"),
            View::Workspace => (-0.9..0.9, -0.25..1.3, "x (m)", "y (m)"),
        };
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(48)
            .caption(&self.caption, font(16.0))
            .build_cartesian_2d(x_range.clone(), y_range.clone())
            .map_err(draw_error)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(x_desc)
            .y_desc(y_desc)
            .label_style(font(13.0))
            .axis_desc_style(font(14.0))
            .x_labels(7)
            .y_labels(7)
            .x_label_formatter(&|v| tick(*v, 1))
            .y_label_formatter(&|v| tick(*v, 1))
            .draw()
            .map_err(draw_error)?;
        if self.view == View::JointSpace
            && let Some(arm) = self.snapshot.params.robot.as_planar()
        {
            let reach = arm.length_m();
            let f = |q1: f64, q2: f64| arm.height(&[q1, q2]);
            let levels = (reach / CONTOUR_STEP_M).floor() as i32;
            for level in -levels..=levels {
                let h = level as f64 * CONTOUR_STEP_M;
                let colour = viridis_rgb(0.5 + 0.5 * h / reach);
                let lines = contour_lines(&f, (-PI, PI), (-PI, PI), 91, h);
                chart
                    .draw_series(
                        lines
                            .into_iter()
                            .map(|line| PathElement::new(line, colour.stroke_width(1))),
                    )
                    .map_err(draw_error)?;
            }
        }
        for s in &self.series {
            match s.mark {
                Mark::Line(colour, width) => {
                    for piece in s.points.split(|(x, _)| x.is_nan()) {
                        chart
                            .draw_series(LineSeries::new(
                                piece.iter().copied(),
                                colour.stroke_width(width),
                            ))
                            .map_err(draw_error)?;
                    }
                }
                Mark::Crosses(colour) => {
                    chart
                        .draw_series(
                            s.points
                                .iter()
                                .map(|&p| Cross::new(p, 3, colour.mix(0.8).stroke_width(1))),
                        )
                        .map_err(draw_error)?;
                }
                Mark::Discs(colour) => {
                    for &p in &s.points {
                        chart
                            .draw_series([
                                Circle::new(p, 7, BLACK.filled()),
                                Circle::new(p, 5, colour.filled()),
                            ])
                            .map_err(draw_error)?;
                    }
                }
                Mark::Ring(colour) => {
                    chart
                        .draw_series(
                            s.points
                                .iter()
                                .map(|&p| Circle::new(p, 9, colour.stroke_width(3))),
                        )
                        .map_err(draw_error)?;
                }
            }
        }
        if self.view == View::Workspace {
            chart
                .draw_series([Circle::new((0.0, 0.0), 5, BLACK.filled())])
                .map_err(draw_error)?;
        }
        Ok(())
    }
}

impl Drawing for SnapshotFigure {
    fn size_px(&self) -> (u32, u32) {
        let per_panel = match self.panels.first().map(|p| p.view) {
            Some(View::Workspace) => 560,
            _ => 440,
        };
        let width = per_panel * self.panels.len().max(1) as u32;
        (width, 560 + legend_strip_px(width))
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), FigureError>
    where
        DB::ErrorType: 'static,
    {
        let body = titled(root, self.figure)?;
        let (note, body) = body.split_vertically(26);
        note.draw_text(
            &self.note,
            &font(14.0).color(&RGBColor(80, 80, 80)),
            (12, 4),
        )
        .map_err(draw_error)?;
        let strip_px = legend_strip_px(root.dim_in_pixel().0);
        let (body, strip) = body.split_vertically(body.dim_in_pixel().1 - strip_px);
        let panels = body.split_evenly((1, self.panels.len().max(1)));
        for (panel, area) in self.panels.iter().zip(&panels) {
            panel.draw(area)?;
        }
        let reach_m = self
            .panels
            .iter()
            .find_map(|p| p.snapshot.params.robot.as_planar())
            .map(|arm| arm.length_m());
        let colour = |h: f64| viridis_rgb(0.5 + 0.5 * h / reach_m.unwrap_or(1.0));
        let marks: Vec<(&str, Mark)> = self
            .panels
            .iter()
            .flat_map(|p| &p.series)
            .map(|s| (s.name.as_str(), s.mark))
            .collect();
        let joint_space = self.panels.iter().any(|p| p.view == View::JointSpace);
        let scale = reach_m
            .filter(|_| joint_space)
            .map(|r| (&colour as &dyn Fn(f64) -> RGBColor, r));
        draw_legend(&strip, &marks, scale)
    }
}
