//! Workspace view (the paper's Fig. 1 right, Fig. 9): the arm, its home posture, the targets
//! and what the estimate reaches, and the latest samples.

use egui::{Painter, Pos2, Rect};

use super::drawn::{self, DrawnLattice};
use super::legend::{self, Corner, Entry, Swatch};
use super::{default_target, height_colour, left_out, marker_targets, weight_shades};
use crate::engine::metrics::reached;
use crate::engine::robot::task::AXIS_NAMES;
use crate::engine::{Robot, Snapshot, TargetSet};
use crate::render::frame::FrameOptions;
use crate::render::plot::Plot;
use crate::render::primitives::Primitives;
use crate::render::style::{self, with_alpha};

/// The plane the workspace is drawn in: x–y for a planar arm; for a 3-D robot the front view
/// y–z (looking back along x), where the two arms and the target cube don't overlap.
pub fn view_axes(snap: &Snapshot) -> [usize; 2] {
    if snap.params.robot.is_planar() {
        [0, 1]
    } else {
        [1, 2]
    }
}

/// Axis labels of the view plane.
fn axis_label(axis: usize) -> String {
    format!("{} (m)", AXIS_NAMES[axis])
}

/// A target (n observed coordinates) as a 3-D point: the coordinates not observed are taken
/// from the home posture's effector.
pub fn lift(snap: &Snapshot, target: &[f64]) -> [f64; 3] {
    let mut p = snap.params.robot.effector(&snap.params.home);
    for (&axis, v) in snap.params.observation.axes().iter().zip(target) {
        p[axis] = *v;
    }
    p
}

pub fn paint(
    back: &mut Primitives,
    fg: &Painter,
    rect: Rect,
    snap: &Snapshot,
    opts: &FrameOptions,
    prims: &mut Primitives,
) {
    super::panel_title(fg, rect, "Workspace");
    let robot = &snap.params.robot;
    let is_height = matches!(snap.params.targets, TargetSet::Height { .. });
    let [ha, va] = view_axes(snap);
    let plot = plot_for(rect, snap, &opts.workspace_view);
    back.rect_around(rect, plot.rect, style::PANEL);
    plot.axes(fg, &axis_label(ha), &axis_label(va));
    let to = |p: [f64; 3]| plot.to_screen(p[ha], p[va]);
    let observation = snap.params.observation;
    let axes = observation.axes();
    let seen = [ha, va].map(|a| axes.iter().position(|b| *b == a));

    // Samples of the latest epoch, where the effector went (as observed, when the view's
    // coordinates are observed).
    let shades = weight_shades(snap);
    let s = &snap.samples;
    let (stride, drawn_samples) = drawn::explored_samples(s);
    for k in drawn_samples {
        let p = match seen {
            [Some(i), Some(j)] => {
                let x = &s.observed[k * s.inputs..(k + 1) * s.inputs];
                let mut p = [0.0; 3];
                p[ha] = x[i];
                p[va] = x[j];
                p
            }
            _ => robot.effector(&s.commands[k * s.joints..(k + 1) * s.joints]),
        };
        let alpha = if opts.shade_weights {
            0.15 + 0.85 * shades[k]
        } else {
            1.0
        };
        prims.cross(to(p), 2.5, 1.2, with_alpha(opts.samples_colour(), alpha));
    }

    let drawn_lattice = DrawnLattice::of(&snap.params.targets);
    left_out(fg, plot.rect, &drawn::note(stride, drawn_lattice.as_ref()));

    // The height task's target bar in the strip on the right, and how far right of it the
    // reached heights are marked.
    let (bar_x, reached_dx) = match robot.as_planar() {
        Some(arm) => (1.2 * arm.length_m(), 0.12),
        None => {
            let strip = (plot.x.1 - plot.x.0) * 0.1;
            (plot.x.1 - 0.75 * strip, 0.4 * strip)
        }
    };
    match &snap.params.targets {
        TargetSet::Lattice { .. } => {
            if let Some(drawn) = &drawn_lattice {
                let edges = drawn.edges();
                let n = observation.dims();
                let grid = drawn.points.chunks_exact(n);
                let lifted: Vec<[f64; 3]> = grid.clone().map(|t| lift(snap, t)).collect();
                lattice(prims, &lifted, &edges, &to, 1.5, style::TARGET_GRID);
                if opts.show_reached {
                    let got: Vec<[f64; 3]> =
                        grid.map(|t| robot.effector(&snap.posture(t))).collect();
                    lattice(prims, &got, &edges, &to, 1.5, style::REACHED_GRID);
                }
            }
        }
        TargetSet::Height { range, .. } => {
            let at = |h: f64, dx: f64| {
                let mut p = [0.0; 3];
                p[ha] = bar_x + dx;
                p[va] = h;
                p
            };
            prims.line(
                to(at(range.min, 0.0)),
                to(at(range.max, 0.0)),
                6.0,
                style::TARGET_GRID,
            );
            if opts.show_reached {
                let targets: Vec<f64> = (0..21)
                    .map(|k| range.min + (range.max - range.min) * k as f64 / 20.0)
                    .collect();
                let got = reached(robot, observation, &snap.model, &targets);
                for (t, h) in targets.iter().zip(&got) {
                    prims.line(
                        to(at(*t, 0.0)),
                        to(at(*h, reached_dx)),
                        1.0,
                        with_alpha(style::REACHED_GRID, 0.5),
                    );
                    prims.disc(to(at(*h, reached_dx)), 2.5, style::REACHED_GRID);
                }
            }
        }
    }

    // Several postures g(x*) overlaid (Fig. 9b), coloured like their joint-space markers.
    for target in marker_targets(&snap.params.targets) {
        let colour = if is_height {
            height_colour(snap, target[0])
        } else {
            style::ARM
        };
        robot_links(
            prims,
            robot,
            &snap.posture(&target),
            &to,
            2.5,
            with_alpha(colour, 0.45),
        );
    }
    robot_links(prims, robot, &snap.params.home, &to, 5.0, style::HOME);

    if opts.show_arm {
        let target = opts
            .target
            .clone()
            .unwrap_or_else(|| default_target(&snap.params.targets));
        let q = snap.posture(&target);
        let tip = to(robot.effector(&q));
        match robot.as_planar() {
            Some(arm) => {
                let points = arm.joint_positions(&q);
                let screen: Vec<Pos2> = points.iter().map(|p| to([p[0], p[1], 0.0])).collect();
                prims.path(&screen, 6.0, style::ARM);
                let joint_radius = (36.0 / arm.joints() as f32).clamp(2.0, 5.0);
                for p in &screen[1..screen.len() - 1] {
                    prims.disc(*p, joint_radius, style::JOINT);
                }
            }
            None => {
                robot_links(prims, robot, &q, &to, 6.0, style::ARM);
                for (from, _) in robot.skeleton(&q) {
                    prims.disc(to(from), 3.0, style::JOINT);
                }
            }
        }
        let base = to([0.0; 3]);
        prims.disc(base, 8.0, style::JOINT);
        prims.line(
            base - egui::vec2(14.0, -8.0),
            base + egui::vec2(14.0, 8.0),
            3.0,
            style::JOINT,
        );
        prims.disc(tip, 4.0, style::ARM);
        let goal = if is_height {
            let mut p = robot.effector(&q);
            p[va] = target[0];
            p
        } else {
            lift(snap, &target)
        };
        prims.ring(to(goal), 7.0, 2.0, style::CURVE);
    }
    if opts.show_legend {
        legend::paint(fg, plot.rect, Corner::TopLeft, &legend_entries(snap, opts));
    }
    super::note(fg, plot.rect, opts);
}

/// What the marks of the 2-D workspace mean, as drawn for `snap`.
fn legend_entries(snap: &Snapshot, opts: &FrameOptions) -> Vec<Entry> {
    let is_height = matches!(snap.params.targets, TargetSet::Height { .. });
    let mut entries = Vec::new();
    if opts.show_arm {
        entries.push(Entry::new(
            Swatch::Line(style::ARM, 5.0),
            "arm at g(x*), reaching for the ring",
        ));
        entries.push(Entry::new(Swatch::Ring(style::CURVE), "x*: the target"));
    }
    let (posture_colour, postures) = if is_height {
        (
            height_colour(snap, 0.0),
            "g(x*) at five heights (colours as the field)",
        )
    } else {
        (style::ARM, "g(x*) at X*'s corners and centre")
    };
    entries.push(Entry::new(
        Swatch::Line(with_alpha(posture_colour, 0.45), 2.5),
        postures,
    ));
    entries.push(Entry::new(Swatch::Line(style::HOME, 5.0), "home posture"));
    if is_height {
        entries.push(Entry::new(
            Swatch::Line(style::TARGET_GRID, 6.0),
            "X*: target heights",
        ));
        if opts.show_reached {
            entries.push(Entry::new(
                Swatch::Fan(style::REACHED_GRID),
                "height f(g(x*)) reached, per target",
            ));
        }
    } else {
        entries.extend(grid_entries(opts, "grid"));
    }
    entries.push(samples_entry(Swatch::Crosses, opts));
    entries
}

/// X* and, if shown, f(g(X*)), in either workspace view, which calls its grid `noun`.
pub fn grid_entries(opts: &FrameOptions, noun: &str) -> Vec<Entry> {
    let mut entries = vec![Entry::new(
        Swatch::Line(style::TARGET_GRID, 1.5),
        format!("X*: target {noun}"),
    )];
    if opts.show_reached {
        entries.push(Entry::new(
            Swatch::Line(style::REACHED_GRID, 1.5),
            format!("f(g(X*)): {noun} reached"),
        ));
    }
    entries
}

/// The latest epoch's samples, in either workspace view, as `swatch` draws them.
pub fn samples_entry(swatch: fn(style::Rgba) -> Swatch, opts: &FrameOptions) -> Entry {
    let text = if opts.shade_weights {
        "samples, faded by weight (eq. 11)"
    } else {
        "samples"
    };
    Entry::new(swatch(opts.samples_colour()), text)
}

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

/// The workspace's data area inside `rect` as `view` shows it.
pub fn plot_for(rect: Rect, snap: &Snapshot, view: &ViewBox2d) -> Plot {
    view.apply(&fitted_plot(rect, snap))
}

/// The workspace's data area inside `rect`, one metre as long across as up, fitting the arm
/// and X*. A planar arm gets its reach around the base; a 3-D robot the box around its home
/// posture and X*. The height task keeps a strip on the right for the target range and
/// reached heights.
pub fn fitted_plot(rect: Rect, snap: &Snapshot) -> Plot {
    let inner = rect
        .shrink2(egui::vec2(34.0, 40.0))
        .translate(egui::vec2(8.0, 6.0));
    let is_height = matches!(snap.params.targets, TargetSet::Height { .. });
    let robot = &snap.params.robot;
    if let Some(arm) = robot.as_planar() {
        let length = arm.length_m();
        let reach = 1.1 * length;
        let x_max = if is_height {
            reach + 0.35 * length
        } else {
            reach
        };
        return Plot::equal_aspect(inner, (-reach, x_max), (-reach, reach));
    }
    let [ha, va] = view_axes(snap);
    let (mut lo, mut hi) = ([0.0f64; 2], [0.0f64; 2]);
    let mut include = |p: [f64; 3]| {
        for (k, a) in [ha, va].into_iter().enumerate() {
            lo[k] = lo[k].min(p[a]);
            hi[k] = hi[k].max(p[a]);
        }
    };
    for (a, b) in robot.skeleton(&snap.params.home) {
        include(a);
        include(b);
    }
    let n = snap.params.observation.dims();
    for t in snap
        .params
        .targets
        .bounds()
        .iter()
        .map(|b| b.0)
        .collect::<Vec<_>>()
        .chunks(n)
    {
        include(lift(snap, t));
    }
    for t in snap
        .params
        .targets
        .bounds()
        .iter()
        .map(|b| b.1)
        .collect::<Vec<_>>()
        .chunks(n)
    {
        include(lift(snap, t));
    }
    let margin = 0.15 * (hi[0] - lo[0]).max(hi[1] - lo[1]).max(0.1);
    let strip = if is_height { 2.0 * margin } else { 0.0 };
    Plot::equal_aspect(
        inner,
        (lo[0] - margin, hi[0] + margin + strip),
        (lo[1] - margin, hi[1] + margin),
    )
}

fn robot_links(
    prims: &mut Primitives,
    robot: &Robot,
    q: &[f64],
    to: &impl Fn([f64; 3]) -> Pos2,
    width: f32,
    colour: [f32; 4],
) {
    match robot.as_planar() {
        Some(arm) => {
            let screen: Vec<Pos2> = arm
                .joint_positions(q)
                .iter()
                .map(|p| to([p[0], p[1], 0.0]))
                .collect();
            prims.path(&screen, width, colour);
        }
        None => {
            for (a, b) in robot.skeleton(q) {
                prims.line(to(a), to(b), width, colour);
            }
        }
    }
}

/// Joins lattice neighbours (`edges`, from `lattice_edges`) with lines.
pub fn lattice(
    prims: &mut Primitives,
    points: &[[f64; 3]],
    edges: &[(usize, usize)],
    to: &impl Fn([f64; 3]) -> Pos2,
    width: f32,
    colour: [f32; 4],
) {
    for &(a, b) in edges {
        prims.line(to(points[a]), to(points[b]), width, colour);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fitted() -> Plot {
        Plot {
            rect: Rect::from_min_size(egui::pos2(0.0, 0.0), egui::vec2(200.0, 200.0)),
            x: (-1.0, 1.0),
            y: (-1.0, 1.0),
            log_x: false,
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
