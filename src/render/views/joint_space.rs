//! Joint-space view (Fig. 1 left, Figs. 2, 3, 5, 6): for the 2-DOF height task, the field f(q)
//! with its contours, the estimate {g(x*)} as a curve with markers coloured like their
//! contours, the samples and the home posture. For more joints the same estimate and samples
//! are projected onto a chosen pair of joints, without the field; for the position task the
//! image g(X*) of the target grid is drawn.

use std::f64::consts::PI;

use egui::{Painter, Pos2, Rect};

use super::drawn::{self, DrawnLattice};
use super::{height_colour, left_out, marker_targets, weight_shades};
use crate::engine::{Snapshot, TargetSet, Task};
use crate::render::field::{FieldCallback, FieldView};
use crate::render::frame::FrameOptions;
use crate::render::plot::Plot;
use crate::render::primitives::Primitives;
use crate::render::style::{self, with_alpha};

/// Angle wrapped into [−π, π): the field is periodic, so this is where a posture is drawn.
pub fn wrap(q: f64) -> f64 {
    (q + PI).rem_euclid(2.0 * PI) - PI
}

/// The joint box drawn: [−π, π]² for a planar arm's angles (wrapped, the field is periodic),
/// the normalised range [−1, 1]² (with a margin) for a tree robot's joints.
fn joint_box(snap: &Snapshot) -> f64 {
    if snap.params.robot.is_planar() {
        PI
    } else {
        1.05
    }
}

/// The rectangle the field fills, for layouts that need it.
pub fn plot_for(rect: Rect, snap: &Snapshot) -> Plot {
    let half = joint_box(snap);
    Plot::equal_aspect(
        rect.shrink2(egui::vec2(34.0, 40.0))
            .translate(egui::vec2(8.0, 6.0)),
        (-half, half),
        (-half, half),
    )
}

/// Whether the field is shown for this snapshot: the 2-DOF planar height task.
pub fn has_field(snap: &Snapshot) -> bool {
    snap.params.task == Task::Height
        && snap
            .params
            .robot
            .as_planar()
            .is_some_and(|arm| arm.joints() == 2)
}

pub fn paint(
    back: &mut Primitives,
    mid: &Painter,
    fg: &Painter,
    rect: Rect,
    snap: &Snapshot,
    opts: &FrameOptions,
    prims: &mut Primitives,
) {
    let m = snap.params.robot.joints();
    let [i, j] = opts.joint_pair.map(|k| k.min(m - 1));
    let planar = snap.params.robot.is_planar();
    let names = snap.params.robot.joint_names();
    let title = match (m, planar) {
        (2, true) => "Joint space".to_string(),
        (_, true) => format!("Joint space (q{} × q{} of {m})", i + 1, j + 1),
        (_, false) => format!("Joint space ({} × {} of {m})", names[i], names[j]),
    };
    super::panel_title(fg, rect, title);
    let plot = plot_for(rect, snap);
    back.rect_around(rect, plot.rect, style::PANEL);
    if let Some(arm) = snap.params.robot.as_planar().filter(|_| has_field(snap))
        && opts.show_field
    {
        let segments = arm.segments_m();
        let view = FieldView::paper([segments[0], segments[1]]);
        mid.add(egui_wgpu::Callback::new_paint_callback(
            plot.rect,
            FieldCallback::new(view),
        ));
    }
    let unit = if planar { "rad" } else { "normalised" };
    let (name_i, name_j) = if planar {
        (format!("q{}", i + 1), format!("q{}", j + 1))
    } else {
        (names[i].clone(), names[j].clone())
    };
    plot.axes(
        fg,
        &format!("{name_i} ({unit})"),
        &format!("{name_j} ({unit})"),
    );
    // Planar angles wrap; normalised joints stay inside their limits.
    let fold = |v: f64| if planar { wrap(v) } else { v };
    let to = |q: &[f64]| plot.to_screen(fold(q[i]), fold(q[j]));

    // Samples.
    let shades = weight_shades(snap);
    let s = &snap.samples;
    let (stride, drawn_samples) = drawn::explored_samples(s);
    for k in drawn_samples {
        let alpha = if opts.shade_weights {
            0.15 + 0.85 * shades[k]
        } else {
            1.0
        };
        prims.cross(
            to(&s.commands[k * m..(k + 1) * m]),
            2.5,
            1.2,
            with_alpha(style::SAMPLE, alpha),
        );
    }

    // The estimate.
    let drawn_lattice = DrawnLattice::of(&snap.params.targets);
    match &snap.params.targets {
        TargetSet::Height { range, .. } => {
            let postures: Vec<Vec<f64>> = (0..=100)
                .map(|k| snap.posture(&[range.min + (range.max - range.min) * k as f64 / 100.0]))
                .collect();
            wrapped_path(prims, &postures, &to, [i, j], 3.0, style::WHITE_HALO);
            wrapped_path(prims, &postures, &to, [i, j], 1.8, style::ESTIMATE);
        }
        TargetSet::Lattice { .. } => {
            if let Some(drawn) = &drawn_lattice {
                let n = snap.params.observation.dims();
                let postures: Vec<Vec<f64>> = drawn
                    .points
                    .chunks_exact(n)
                    .map(|t| snap.posture(t))
                    .collect();
                for (a, b) in drawn.edges() {
                    let line = [postures[a].clone(), postures[b].clone()];
                    wrapped_path(prims, &line, &to, [i, j], 1.4, style::ESTIMATE);
                }
            }
        }
    }
    left_out(fg, plot.rect, &drawn::note(stride, drawn_lattice.as_ref()));
    for target in marker_targets(&snap.params.targets) {
        let centre = to(&snap.posture(&target));
        let colour = if snap.params.task == Task::Height {
            height_colour(snap, target[0])
        } else {
            style::ARM
        };
        prims.disc(centre, 6.5, style::ESTIMATE);
        prims.disc(centre, 5.0, colour);
    }
    let home = to(&snap.params.home);
    prims.ring(home, 8.0, 4.0, style::WHITE_HALO);
    prims.ring(home, 8.0, 2.2, style::SAMPLE);
}

/// A polyline through wrapped postures, broken where wrapping jumps across the view.
fn wrapped_path(
    prims: &mut Primitives,
    postures: &[Vec<f64>],
    to: &impl Fn(&[f64]) -> Pos2,
    [i, j]: [usize; 2],
    width: f32,
    colour: [f32; 4],
) {
    for pair in postures.windows(2) {
        let (a, b) = (&pair[0], &pair[1]);
        let jumps = (wrap(a[i]) - wrap(b[i])).abs() > PI || (wrap(a[j]) - wrap(b[j])).abs() > PI;
        if !jumps {
            prims.line(to(a), to(b), width, colour);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapping_keeps_angles_in_range() {
        assert!((wrap(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert!((wrap(-PI) + PI).abs() < 1e-12);
        assert!((wrap(0.3) - 0.3).abs() < 1e-12);
    }
}
