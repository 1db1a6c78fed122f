//! Workspace view (the paper's Fig. 1 right, Fig. 9): the arm, its home posture, the targets
//! and what the estimate reaches, and the latest samples.

use egui::{Painter, Pos2, Rect};

use super::{default_target, height_colour, marker_targets, weight_shades};
use crate::engine::metrics::reached;
use crate::engine::{Arm, SampleKind, Snapshot, TargetSet};
use crate::render::frame::FrameOptions;
use crate::render::plot::Plot;
use crate::render::primitives::Primitives;
use crate::render::style::{self, with_alpha};

pub fn paint(
    back: &mut Primitives,
    fg: &Painter,
    rect: Rect,
    snap: &Snapshot,
    opts: &FrameOptions,
    prims: &mut Primitives,
) {
    super::panel_title(fg, rect, "Workspace");
    let arm = &snap.params.arm;
    let reach = 1.1 * arm.length_m();
    let is_height = matches!(snap.params.targets, TargetSet::Height { .. });
    let plot = plot_for(rect, snap);
    back.rect_around(rect, plot.rect, style::PANEL);
    plot.axes(fg, "x (m)", "y (m)");
    let to = |p: [f64; 2]| plot.to_screen(p[0], p[1]);

    // Samples of the latest epoch, where the effector went.
    let shades = weight_shades(snap);
    let s = &snap.samples;
    for (k, kind) in s.kinds.iter().enumerate() {
        if *kind != SampleKind::Explored {
            continue;
        }
        let q = &s.commands[k * s.joints..(k + 1) * s.joints];
        let p = match is_height {
            true => arm.effector(q),
            false => [s.observed[2 * k], s.observed[2 * k + 1]],
        };
        let alpha = if opts.shade_weights {
            0.15 + 0.85 * shades[k]
        } else {
            1.0
        };
        prims.cross(to(p), 2.5, 1.2, with_alpha(style::SAMPLE, alpha));
    }

    match &snap.params.targets {
        TargetSet::Grid { x, y, .. } => {
            let grid = snap.params.targets.grid_points();
            lattice(prims, &grid, x.count, y.count, &to, 1.5, style::TARGET_GRID);
            if opts.show_reached {
                let got = reached(arm, snap.params.task, &snap.model, &grid);
                lattice(prims, &got, x.count, y.count, &to, 1.5, style::REACHED_GRID);
            }
        }
        TargetSet::Height { range, .. } => {
            let bar_x = reach + 0.1 * arm.length_m();
            prims.line(
                to([bar_x, range.min]),
                to([bar_x, range.max]),
                6.0,
                style::TARGET_GRID,
            );
            if opts.show_reached {
                let targets: Vec<f64> = (0..21)
                    .map(|k| range.min + (range.max - range.min) * k as f64 / 20.0)
                    .collect();
                let got = reached(arm, snap.params.task, &snap.model, &targets);
                for (t, h) in targets.iter().zip(&got) {
                    prims.line(
                        to([bar_x, *t]),
                        to([bar_x + 0.12, *h]),
                        1.0,
                        with_alpha(style::REACHED_GRID, 0.5),
                    );
                    prims.disc(to([bar_x + 0.12, *h]), 2.5, style::REACHED_GRID);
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
        arm_links(
            prims,
            arm,
            &snap.posture(&target),
            &to,
            2.5,
            with_alpha(colour, 0.45),
        );
    }
    arm_links(prims, arm, &snap.params.home_rad, &to, 5.0, style::HOME);

    if opts.show_arm {
        let target = opts
            .target
            .clone()
            .unwrap_or_else(|| default_target(&snap.params.targets));
        let q = snap.posture(&target);
        let points = arm.joint_positions(&q);
        let screen: Vec<Pos2> = points.iter().map(|p| to(*p)).collect();
        prims.path(&screen, 6.0, style::ARM);
        let joint_radius = (36.0 / arm.joints() as f32).clamp(2.0, 5.0);
        for p in &screen[1..screen.len() - 1] {
            prims.disc(*p, joint_radius, style::JOINT);
        }
        prims.disc(screen[0], 8.0, style::JOINT);
        prims.line(
            screen[0] - egui::vec2(14.0, -8.0),
            screen[0] + egui::vec2(14.0, 8.0),
            3.0,
            style::JOINT,
        );
        if let Some(tip) = screen.last() {
            prims.disc(*tip, 4.0, style::ARM);
        }
        let goal = if is_height {
            [points[points.len() - 1][0], target[0]]
        } else {
            [target[0], target[1]]
        };
        prims.ring(to(goal), 7.0, 2.0, style::CURVE);
    }
}

/// The workspace's data area inside `rect`: the arm's reach, one metre as long in x as in y;
/// the height task keeps a strip on the right for the target range and reached heights.
pub fn plot_for(rect: Rect, snap: &Snapshot) -> Plot {
    let length = snap.params.arm.length_m();
    let reach = 1.1 * length;
    let x_max = if matches!(snap.params.targets, TargetSet::Height { .. }) {
        reach + 0.35 * length
    } else {
        reach
    };
    Plot::equal_aspect(
        rect.shrink2(egui::vec2(34.0, 40.0))
            .translate(egui::vec2(8.0, 6.0)),
        (-reach, x_max),
        (-reach, reach),
    )
}

fn arm_links(
    prims: &mut Primitives,
    arm: &Arm,
    q: &[f64],
    to: &impl Fn([f64; 2]) -> Pos2,
    width: f32,
    colour: [f32; 4],
) {
    let screen: Vec<Pos2> = arm.joint_positions(q).iter().map(|p| to(*p)).collect();
    prims.path(&screen, width, colour);
}

/// Joins each grid point to its right and upper neighbour; `points` is row by row (y outer).
pub fn lattice(
    prims: &mut Primitives,
    points: &[f64],
    nx: usize,
    ny: usize,
    to: &impl Fn([f64; 2]) -> Pos2,
    width: f32,
    colour: [f32; 4],
) {
    let at = |i: usize, j: usize| to([points[2 * (j * nx + i)], points[2 * (j * nx + i) + 1]]);
    for j in 0..ny {
        for i in 0..nx {
            if i + 1 < nx {
                prims.line(at(i, j), at(i + 1, j), width, colour);
            }
            if j + 1 < ny {
                prims.line(at(i, j), at(i, j + 1), width, colour);
            }
        }
    }
}
