//! Joint-space view (Fig. 1 left, Figs. 2, 3, 5, 6): for the 2-DOF height task, the field f(q)
//! with its contours, the estimate {g(x*)} as a curve with markers coloured like their
//! contours, the samples and the home posture. For more joints the same estimate and samples
//! are projected onto a chosen pair of joints, without the field; for the position task the
//! image g(X*) of the target grid is drawn.

use std::f64::consts::PI;

use egui::{Painter, Pos2, Rect};

use super::{height_colour, marker_targets, weight_shades};
use crate::engine::{SampleKind, Snapshot, TargetSet, Task};
use crate::render::field::{FieldCallback, FieldView};
use crate::render::frame::FrameOptions;
use crate::render::plot::Plot;
use crate::render::primitives::Primitives;
use crate::render::style::{self, with_alpha};

/// Angle wrapped into [−π, π): the field is periodic, so this is where a posture is drawn.
pub fn wrap(q: f64) -> f64 {
    (q + PI).rem_euclid(2.0 * PI) - PI
}

/// The rectangle the field fills, for layouts that need it.
pub fn plot_for(rect: Rect) -> Plot {
    Plot::equal_aspect(
        rect.shrink2(egui::vec2(34.0, 40.0))
            .translate(egui::vec2(8.0, 6.0)),
        (-PI, PI),
        (-PI, PI),
    )
}

/// Whether the field is shown for this snapshot: the 2-DOF height task.
pub fn has_field(snap: &Snapshot) -> bool {
    snap.params.task == Task::Height && snap.params.arm.joints() == 2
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
    let m = snap.params.arm.joints();
    let [i, j] = opts.joint_pair.map(|k| k.min(m - 1));
    let title = if m == 2 {
        "Joint space".to_string()
    } else {
        format!("Joint space (q{} × q{} of {m})", i + 1, j + 1)
    };
    super::panel_title(fg, rect, title);
    let plot = plot_for(rect);
    back.rect_around(rect, plot.rect, style::PANEL);
    if has_field(snap) && opts.show_field {
        let segments = snap.params.arm.segments_m();
        let view = FieldView::paper([segments[0], segments[1]]);
        mid.add(egui_wgpu::Callback::new_paint_callback(
            plot.rect,
            FieldCallback { view },
        ));
    }
    plot.axes(
        fg,
        &format!("q{} (rad)", i + 1),
        &format!("q{} (rad)", j + 1),
    );
    let to = |q: &[f64]| plot.to_screen(wrap(q[i]), wrap(q[j]));

    // Samples.
    let shades = weight_shades(snap);
    let s = &snap.samples;
    for (k, kind) in s.kinds.iter().enumerate() {
        if *kind == SampleKind::Explored {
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
    }

    // The estimate.
    match &snap.params.targets {
        TargetSet::Height { range, .. } => {
            let postures: Vec<Vec<f64>> = (0..=100)
                .map(|k| snap.posture(&[range.min + (range.max - range.min) * k as f64 / 100.0]))
                .collect();
            wrapped_path(prims, &postures, &to, [i, j], 3.0, style::WHITE_HALO);
            wrapped_path(prims, &postures, &to, [i, j], 1.8, style::ESTIMATE);
        }
        TargetSet::Grid { x, y, .. } => {
            let grid = snap.params.targets.grid_points();
            let postures: Vec<Vec<f64>> = grid.chunks_exact(2).map(|t| snap.posture(t)).collect();
            for row in 0..y.count {
                let line: Vec<Vec<f64>> = postures[row * x.count..(row + 1) * x.count].to_vec();
                wrapped_path(prims, &line, &to, [i, j], 1.4, style::ESTIMATE);
            }
            for col in 0..x.count {
                let line: Vec<Vec<f64>> = (0..y.count)
                    .map(|row| postures[row * x.count + col].clone())
                    .collect();
                wrapped_path(prims, &line, &to, [i, j], 1.4, style::ESTIMATE);
            }
        }
    }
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
    let home = to(&snap.params.home_rad);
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
