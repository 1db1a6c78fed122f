//! Workspace view (the paper's Fig. 1 right, Fig. 9): the arm, its home posture, the targets
//! and what the estimate reaches, and the latest samples.

use egui::{Pos2, Rect};

use super::drawn::{self, DrawnLattice};
use super::key_strip::Key;
use super::legend::{Entry, Swatch};
use super::online_marks::{self, Canvas};
use super::reach_marks::{self, Reach};
use super::view_context::ViewContext;
use super::{default_target, height_colour, marker_targets, weight_shades};
use crate::engine::learn::metrics::reached;
use crate::engine::robot::task::AXIS_NAMES;
use crate::engine::{Robot, Snapshot, TargetSet};
use crate::render::frame_layout::WorkspaceLayout;
use crate::render::frame_options::FrameOptions;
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

/// Paints the 2-D workspace; returns where its data went.
pub fn paint(cx: ViewContext<'_>) -> WorkspaceLayout {
    let ViewContext {
        back,
        prims,
        fg,
        rect,
        snap,
        opts,
        keys,
        ..
    } = cx;
    super::panel_title(fg, rect, "Workspace");
    let robot = &snap.params.robot;
    let is_height = matches!(snap.params.targets, TargetSet::Height { .. });
    let [ha, va] = view_axes(snap);
    let reach = opts.reach.as_ref().map(|r| Reach::of(snap, r));
    let online = snap.online.as_ref().filter(|_| reach.is_none());
    let s = &snap.samples;
    let (stride, drawn_samples) = drawn::explored_samples(s);
    let drawn_lattice = DrawnLattice::of(&snap.params.targets);
    let mut captions: Vec<String> = online.map(online_marks::status).into_iter().collect();
    captions.extend(drawn::note(stride, drawn_lattice.as_ref()));
    let key = Key {
        entries: legend_entries(snap, opts, reach.as_ref()),
        captions: super::captions(opts, captions),
        ..Key::default()
    };
    let body = super::key(fg, rect, key, opts, keys);
    let fitted = fitted_plot(body, snap);
    let plot = opts.workspace_view.apply(&fitted);
    back.rect_around(rect, plot.rect, style::PANEL);
    plot.axes(fg, &axis_label(ha), &axis_label(va));
    let to = |p: [f64; 3]| plot.to_screen(p[ha], p[va]);
    let observation = snap.params.observation;
    let axes = observation.axes();
    let seen = [ha, va].map(|a| axes.iter().position(|b| *b == a));

    // Samples of the latest epoch, where the effector went (as observed, when the view's
    // coordinates are observed).
    let shades = weight_shades(snap);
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

    // Several postures g(x*) overlaid (Fig. 9b), coloured like their joint-space markers;
    // online, the movement's own marks take their place.
    let overlaid = match online {
        Some(_) => Vec::new(),
        None => marker_targets(&snap.params.targets),
    };
    for target in overlaid {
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

    if let Some(marks) = online {
        let beside = match is_height {
            true => {
                let mut p = [0.0; 3];
                p[ha] = bar_x - reached_dx;
                p
            }
            false => robot.effector(&snap.params.home),
        };
        let mut canvas = PlaneCanvas {
            prims: &mut *prims,
            to: &to,
            robot,
            px_per_m: (plot.to_screen(1.0, 0.0).x - plot.to_screen(0.0, 0.0).x).abs(),
        };
        online_marks::paint(&mut canvas, snap, marks, beside);
    } else if opts.show_arm || reach.is_some() {
        let target = match &reach {
            Some(r) => r.target.clone(),
            None => opts
                .target
                .clone()
                .unwrap_or_else(|| default_target(&snap.params.targets)),
        };
        let q = match &reach {
            Some(r) => r.commanded.posture.clone(),
            None => snap.posture(&target),
        };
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
        match &reach {
            Some(reach) => {
                let links = |p: &mut Primitives, q: &[f64], width: f32, colour: style::Rgba| {
                    robot_links(p, robot, q, &to, width, colour)
                };
                reach_marks::paint_2d(prims, reach, &to, &links);
            }
            None => prims.ring(to(goal), 7.0, 2.0, style::CURVE),
        }
    }
    if let Some(reach) = &reach {
        let over = fg.with_clip_rect(plot.rect);
        reach_marks::paint_label(&over, to(reach.goal_m), reach);
    }
    WorkspaceLayout::Plane { rect, fitted, plot }
}

/// What the marks of the 2-D workspace mean, as drawn for `snap`.
fn legend_entries(snap: &Snapshot, opts: &FrameOptions, reach: Option<&Reach>) -> Vec<Entry> {
    let is_height = matches!(snap.params.targets, TargetSet::Height { .. });
    if let (Some(marks), None) = (&snap.online, reach) {
        let mut entries = online_marks::legend_entries(snap, marks, "arm", true);
        entries.extend(match is_height {
            true => vec![Entry::new(
                Swatch::Line(style::TARGET_GRID, 6.0),
                "X*: target heights",
            )],
            false => grid_entries(opts, "grid"),
        });
        return entries;
    }
    let mut entries = Vec::new();
    if let Some(reach) = reach {
        entries.extend(reach_marks::legend_entries(reach, "arm"));
    } else if opts.show_arm {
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

/// The workspace's data area inside `rect`, one metre as long across as up, fitting the arm
/// and X*. The height task's planar arm gets its reach around the base (its samples sweep
/// it), with a strip on the right for the target range and reached heights; another planar
/// arm the box around its base, home posture and X* with room for the samples around it,
/// within its reach; a 3-D robot the box around its home posture and X*.
pub fn fitted_plot(rect: Rect, snap: &Snapshot) -> Plot {
    let inner = rect
        .shrink2(egui::vec2(34.0, 40.0))
        .translate(egui::vec2(8.0, 6.0));
    let is_height = matches!(snap.params.targets, TargetSet::Height { .. });
    let robot = &snap.params.robot;
    if let Some(arm) = robot.as_planar() {
        let length = arm.length_m();
        let reach = 1.1 * length;
        if is_height {
            return Plot::equal_aspect(inner, (-reach, reach + 0.35 * length), (-reach, reach));
        }
        let (lo, hi) = home_and_targets_box(snap, [0, 1]);
        let margin = PLANAR_MARGIN_OF_LENGTH * length;
        let within = |v: f64| v.clamp(-reach, reach);
        return Plot::equal_aspect(
            inner,
            (within(lo[0] - margin), within(hi[0] + margin)),
            (within(lo[1] - margin), within(hi[1] + margin)),
        );
    }
    let (lo, hi) = home_and_targets_box(snap, view_axes(snap));
    let margin = 0.15 * (hi[0] - lo[0]).max(hi[1] - lo[1]).max(0.1);
    let strip = if is_height { 2.0 * margin } else { 0.0 };
    Plot::equal_aspect(
        inner,
        (lo[0] - margin, hi[0] + margin + strip),
        (lo[1] - margin, hi[1] + margin),
    )
}

/// Room around a planar arm's home posture and X*, in arm lengths: where its samples and
/// estimate spread while it learns.
const PLANAR_MARGIN_OF_LENGTH: f64 = 0.25;

/// The box, on the view's axes, around the base, the home posture and X*.
fn home_and_targets_box(snap: &Snapshot, [ha, va]: [usize; 2]) -> ([f64; 2], [f64; 2]) {
    let (mut lo, mut hi) = ([0.0f64; 2], [0.0f64; 2]);
    let mut include = |p: [f64; 3]| {
        for (k, a) in [ha, va].into_iter().enumerate() {
            lo[k] = lo[k].min(p[a]);
            hi[k] = hi[k].max(p[a]);
        }
    };
    for (a, b) in snap.params.robot.skeleton(&snap.params.home) {
        include(a);
        include(b);
    }
    let n = snap.params.observation.dims();
    let bounds = snap.params.targets.bounds();
    for corner in [
        bounds.iter().map(|b| b.0).collect::<Vec<_>>(),
        bounds.iter().map(|b| b.1).collect::<Vec<_>>(),
    ] {
        for t in corner.chunks(n) {
            include(lift(snap, t));
        }
    }
    (lo, hi)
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

/// The plane view as the online marks' canvas: circles to scale.
struct PlaneCanvas<'a, F> {
    prims: &'a mut Primitives,
    to: &'a F,
    robot: &'a Robot,
    px_per_m: f32,
}

impl<F: Fn([f64; 3]) -> Pos2> Canvas for PlaneCanvas<'_, F> {
    fn line(&mut self, a: [f64; 3], b: [f64; 3], width_pt: f32, colour: style::Rgba) {
        self.prims
            .line((self.to)(a), (self.to)(b), width_pt, colour);
    }

    fn disc(&mut self, at: [f64; 3], radius_pt: f32, colour: style::Rgba) {
        self.prims.disc((self.to)(at), radius_pt, colour);
    }

    fn ring(&mut self, at: [f64; 3], radius_pt: f32, width_pt: f32, colour: style::Rgba) {
        self.prims.ring((self.to)(at), radius_pt, width_pt, colour);
    }

    fn circle(&mut self, at: [f64; 3], radius_m: f64, width_pt: f32, colour: style::Rgba) {
        let radius_pt = (radius_m as f32 * self.px_per_m).max(1.0);
        self.prims.ring((self.to)(at), radius_pt, width_pt, colour);
    }

    fn robot(&mut self, q: &[f64], width_pt: f32, colour: style::Rgba) {
        robot_links(self.prims, self.robot, q, self.to, width_pt, colour);
    }

    fn arm(&mut self, q: &[f64]) {
        robot_links(self.prims, self.robot, q, self.to, 6.0, style::ARM);
        for (from, _) in self.robot.skeleton(q).iter().skip(1) {
            self.prims.disc((self.to)(*from), 3.0, style::JOINT);
        }
        let base = (self.to)([0.0; 3]);
        self.prims.disc(base, 8.0, style::JOINT);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::ConfigSource;
    use crate::experiment::record::RecordedTrial;

    /// The position task's X* and home posture lie above the base: the view fits them rather
    /// than the arm's whole reach, half of which would stay empty.
    #[test]
    fn the_position_tasks_workspace_fills_its_view() {
        let config = ConfigSource::preset("fig8-position", &[])
            .load()
            .expect("preset");
        let snap = RecordedTrial::new(&config, 0).snapshot();
        let rect = Rect::from_min_size(egui::pos2(0.0, 0.0), egui::vec2(640.0, 680.0));
        let plot = fitted_plot(rect, &snap);
        let (lo, hi) = home_and_targets_box(&snap, [0, 1]);
        let data = Rect::from_two_pos(plot.to_screen(lo[0], lo[1]), plot.to_screen(hi[0], hi[1]));
        assert!(plot.rect.contains_rect(data), "{data:?} in {:?}", plot.rect);
        let share = data.area() / plot.rect.area();
        assert!(
            share > 0.3,
            "X* and the home posture fill {share:.2} of the view"
        );
    }
}
