//! Joint-space view (Fig. 1 left, Figs. 2, 3, 5, 6): for the 2-DOF height task, the field f(q)
//! over [−π, π]² with its contours, the estimate {g(x*)} as a curve with markers coloured like
//! their contours, the samples and the home posture. Otherwise the same estimate and samples
//! are projected onto a chosen pair of joints, without the field, in a box fitted to what is
//! drawn (`fit_box`); for the position task the image g(X*) of the target grid is drawn.

use std::f64::consts::PI;

use egui::{Pos2, Rect};

use super::drawn::{self, DrawnLattice};
use super::key_strip::Key;
use super::legend::{self, Entry, Swatch};
use super::view_context::ViewContext;
use super::{height_colour, marker_targets, weight_shades};
use crate::engine::learn::online::online_marks::MovementMarks;
use crate::engine::{Snapshot, TargetSet, Task};
use crate::render::field::{FieldCallback, FieldView};
use crate::render::frame_options::{FrameOptions, JointPlot};
use crate::render::plot::Plot;
use crate::render::primitives::Primitives;
use crate::render::style::{self, with_alpha};

/// Angle wrapped into [−π, π): the field is periodic, so this is where a posture is drawn.
pub fn wrap(q: f64) -> f64 {
    (q + PI).rem_euclid(2.0 * PI) - PI
}

/// The field's box: [−π, π]², one radian as long across as up, angles wrapped (the field is
/// periodic).
fn field_plot(rect: Rect) -> Plot {
    Plot::equal_aspect(data_area(rect), (-PI, PI), (-PI, PI))
}

/// Where a view's data goes inside its rectangle: room for the title, ticks and axis titles.
fn data_area(rect: Rect) -> Rect {
    rect.shrink2(egui::vec2(34.0, 40.0))
        .translate(egui::vec2(8.0, 6.0))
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

/// One axis of the box a pair of joints is drawn in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FittedAxis {
    /// The values the axis spans, in learner units.
    pub range: (f64, f64),
    /// Values are drawn wrapped into [−π, π) (and `range` is that).
    pub wrapped: bool,
}

/// An axis spans at least this share of the other one's span, so that a joint that barely
/// moves is seen to barely move next to one that moves a lot, rather than blown up to fill
/// the view.
const LEAST_SPAN_SHARE: f64 = 0.25;
/// Least span of an axis, in learner units: a joint that does not move at all.
const LEAST_SPAN: f64 = 0.02;
/// Room around the data on each side, as a share of the axis's span.
const MARGIN_SHARE: f64 = 0.08;

/// The box that fits `points` (joint values i and j of everything drawn: samples, g(X*),
/// markers and home). A planar arm's angle axis (`periodic`) is wrapped only when its values
/// span more than a full turn: wrapped, they then fit in [−π, π]; unwrapped, a posture near
/// ±π stays in one piece instead of being torn across the view. Without finite values an axis
/// spans the joint's usual range.
pub fn fit_box(points: &[[f64; 2]], periodic: bool) -> [FittedAxis; 2] {
    let data: [Option<(f64, f64)>; 2] = std::array::from_fn(|k| {
        points
            .iter()
            .map(|p| p[k])
            .filter(|v| v.is_finite())
            .fold(None, |acc, v| match acc {
                None => Some((v, v)),
                Some((lo, hi)) => Some((f64::min(lo, v), f64::max(hi, v))),
            })
    });
    let fallback = if periodic { (-PI, PI) } else { (-1.0, 1.0) };
    let spans = data.map(|d| d.map_or(0.0, |(lo, hi)| hi - lo));
    std::array::from_fn(|k| {
        let Some((lo, hi)) = data[k] else {
            return FittedAxis {
                range: fallback,
                wrapped: false,
            };
        };
        if periodic && hi - lo > 2.0 * PI {
            return FittedAxis {
                range: (-PI, PI),
                wrapped: true,
            };
        }
        // The other axis as it is drawn: a wrapped one spans a full turn.
        let other = spans[1 - k].min(2.0 * PI);
        let span = (hi - lo).max(LEAST_SPAN_SHARE * other).max(LEAST_SPAN);
        let centre = 0.5 * (lo + hi);
        let half = 0.5 * span * (1.0 + 2.0 * MARGIN_SHARE);
        FittedAxis {
            range: (centre - half, centre + half),
            wrapped: false,
        }
    })
}

pub fn paint(cx: ViewContext<'_>) {
    let ViewContext {
        back,
        prims,
        mid,
        fg,
        rect,
        snap,
        opts,
        keys,
        ..
    } = cx;
    let m = snap.params.robot.joints();
    let [i, j] = match opts.joint_view.resolve(m) {
        JointPlot::Pair(pair) => pair,
        // Asked for with no pair to show: the first two joints.
        JointPlot::Usage => [0, 1.min(m - 1)],
    };
    let planar = snap.params.robot.is_planar();
    let names = snap.params.robot.joint_names();
    let title = match (m, planar) {
        (2, true) => "Joint space".to_string(),
        (_, true) => format!("Joint space (q{} × q{} of {m})", i + 1, j + 1),
        (_, false) => format!("Joint space ({} × {} of {m})", names[i], names[j]),
    };
    super::panel_title(fg, rect, title);
    let whole_rect = rect;

    // What is drawn, in joint values, so that the box can fit it.
    let s = &snap.samples;
    let (stride, drawn_samples) = drawn::explored_samples(s);
    let drawn_lattice = DrawnLattice::of(&snap.params.targets);
    let postures = estimate_postures(snap, snap, drawn_lattice.as_ref());
    let edges = drawn_lattice
        .as_ref()
        .map_or(Vec::new(), DrawnLattice::edges);
    let markers: Vec<(Vec<f64>, [f32; 4])> = marker_targets(&snap.params.targets)
        .into_iter()
        .map(|target| {
            let colour = if snap.params.task == Task::Height {
                height_colour(snap, target[0])
            } else {
                style::ARM
            };
            (snap.posture(&target), colour)
        })
        .collect();

    // The 2-DOF height task keeps the field's fixed, periodic box; everything else is fitted.
    let field = has_field(snap) && [i, j] == [0, 1];
    let key = Key {
        entries: legend_entries(snap, opts, field),
        captions: drawn::note(stride, drawn_lattice.as_ref()),
        ..Key::default()
    };
    let rect = super::key(fg, rect, key, opts, keys);
    // The field's colour bar goes beside it, with the legend.
    let colour_bar = field && opts.show_field && opts.show_legend;
    let (plot, axes) = if field {
        let whole = FittedAxis {
            range: (-PI, PI),
            wrapped: true,
        };
        let room = if colour_bar {
            Rect::from_min_max(
                rect.min,
                rect.max - egui::vec2(legend::COLOUR_BAR_WIDTH_PT, 0.0),
            )
        } else {
            rect
        };
        (field_plot(room), [whole; 2])
    } else {
        let pick = |q: &[f64]| [q[i], q[j]];
        let points: Vec<[f64; 2]> = drawn_samples
            .iter()
            .map(|&k| pick(&s.commands[k * m..(k + 1) * m]))
            .chain(postures.iter().map(|q| pick(q)))
            .chain(markers.iter().map(|(q, _)| pick(q)))
            .chain(std::iter::once(pick(&snap.params.home)))
            .chain(online_postures(snap).iter().map(|q| pick(q)))
            .collect();
        let axes = fit_box(&points, planar);
        let plot = Plot {
            rect: data_area(rect),
            x: axes[0].range,
            y: axes[1].range,
            log_x: false,
            log_y: false,
        };
        (plot, axes)
    };
    back.rect_around(whole_rect, plot.rect, style::PANEL);
    if let Some(arm) = snap.params.robot.as_planar().filter(|_| field)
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
    let label = |k: usize, axis: &FittedAxis| {
        let name = if planar {
            format!("q{}", k + 1)
        } else {
            names[k].clone()
        };
        // The field's angles are always wrapped, as its title says nothing else.
        let wrapped = if axis.wrapped && !field {
            ", wrapped"
        } else {
            ""
        };
        format!("{name} ({unit}{wrapped})")
    };
    plot.axes(fg, &label(i, &axes[0]), &label(j, &axes[1]));
    let fold = |v: f64, axis: &FittedAxis| if axis.wrapped { wrap(v) } else { v };
    let to = |q: &[f64]| plot.to_screen(fold(q[i], &axes[0]), fold(q[j], &axes[1]));
    let wrapped = [axes[0].wrapped, axes[1].wrapped];

    // Samples.
    let shades = weight_shades(snap);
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
            with_alpha(opts.samples_colour(), alpha),
        );
    }

    // The estimate, and in slow motion the one before this epoch's update under it.
    let pair = [i, j];
    let draw = |prims: &mut Primitives, postures: &[Vec<f64>], width: f32, colour| {
        if edges.is_empty() {
            wrapped_path(prims, postures, &to, pair, wrapped, width, colour);
        }
        for &(a, b) in &edges {
            let line = [postures[a].clone(), postures[b].clone()];
            wrapped_path(prims, &line, &to, pair, wrapped, width, colour);
        }
    };
    if let Some(before) = &opts.estimate_before {
        let earlier = estimate_postures(snap, before, drawn_lattice.as_ref());
        draw(prims, &earlier, 3.0, style::ESTIMATE_BEFORE);
    }
    if edges.is_empty() {
        draw(prims, &postures, 3.0, style::WHITE_HALO);
        draw(prims, &postures, 1.8, style::ESTIMATE);
    } else {
        draw(prims, &postures, 1.4, style::ESTIMATE);
    }
    for (q, colour) in &markers {
        let centre = to(q);
        prims.disc(centre, 6.5, style::ESTIMATE);
        prims.disc(centre, 5.0, *colour);
    }
    let home = to(&snap.params.home);
    prims.ring(home, 8.0, 4.0, style::WHITE_HALO);
    prims.ring(home, 8.0, 2.2, style::SAMPLE);
    if let Some(marks) = &snap.online {
        if let MovementMarks::Home { from, .. } = &marks.movement {
            let line = [from.clone(), snap.params.home.clone()];
            wrapped_path(prims, &line, &to, pair, wrapped, 2.0, style::HOME_LINE);
        } else {
            prims.line(
                to(&marks.unperturbed),
                to(&marks.commanded),
                2.0,
                style::PUSH,
            );
            prims.disc(to(&marks.unperturbed), 4.0, style::UNPERTURBED);
        }
        prims.disc(to(&marks.commanded), 6.0, style::ESTIMATE);
        prims.disc(to(&marks.commanded), 4.5, style::ARM);
    }
    if colour_bar {
        let room = Rect::from_min_max(
            egui::pos2(plot.rect.right(), plot.rect.top()),
            egui::pos2(
                plot.rect.right() + legend::COLOUR_BAR_WIDTH_PT + 8.0,
                plot.rect.bottom(),
            ),
        );
        let reach = snap.params.robot.reach_m(&snap.params.home);
        keys.push(legend::colour_bar(fg, room, -reach, reach));
    }
}

/// The postures the online marks draw in joint space: q_t, g(x*_t) and where the way home
/// started.
fn online_postures(snap: &Snapshot) -> Vec<Vec<f64>> {
    let Some(marks) = &snap.online else {
        return Vec::new();
    };
    let mut postures = vec![marks.commanded.clone(), marks.unperturbed.clone()];
    if let MovementMarks::Home { from, .. } = &marks.movement {
        postures.push(from.clone());
    }
    postures
}

/// What the marks of the joint-space view mean, as drawn for `snap`.
fn legend_entries(snap: &Snapshot, opts: &FrameOptions, field: bool) -> Vec<Entry> {
    let is_height = matches!(snap.params.targets, TargetSet::Height { .. });
    let mut entries = Vec::new();
    if let Some(arm) = snap
        .params
        .robot
        .as_planar()
        .filter(|_| field && opts.show_field)
    {
        let segments = arm.segments_m();
        let spacing_m = FieldView::paper([segments[0], segments[1]]).contour_spacing_m;
        entries.push(Entry::new(
            Swatch::Contour,
            format!(
                "redundancy manifolds (equal height), {:.0} cm apart",
                100.0 * spacing_m
            ),
        ));
    }
    let estimate = if is_height {
        "g(X*): the estimate"
    } else {
        "g(X*): the target grid's image"
    };
    entries.push(Entry::new(Swatch::Line(style::ESTIMATE, 1.8), estimate));
    let marker = if is_height {
        Entry::new(
            Swatch::Marker(height_colour(snap, 0.0)),
            "g(x*) at five heights",
        )
    } else {
        Entry::new(
            Swatch::Marker(style::ARM),
            "g(x*) at X*'s corners and centre",
        )
    };
    entries.push(marker);
    entries.push(Entry::new(Swatch::Ring(style::SAMPLE), "home posture"));
    if let Some(marks) = &snap.online {
        entries.push(Entry::new(
            Swatch::Marker(style::ARM),
            "q_t: this sample's command",
        ));
        entries.push(match marks.homing() {
            true => Entry::new(
                Swatch::Line(style::HOME_LINE, 2.0),
                "returning home on a straight line",
            ),
            false => Entry::new(
                Swatch::Line(style::PUSH, 2.0),
                "from g(x*_t) to q_t: the walk's push",
            ),
        });
        return entries;
    }
    let samples = if opts.shade_weights {
        "commands, faded by weight"
    } else {
        "commands"
    };
    entries.push(Entry::new(Swatch::Crosses(opts.samples_colour()), samples));
    if opts.estimate_before.is_some() {
        entries.push(Entry::new(
            Swatch::Line(style::ESTIMATE_BEFORE, 3.0),
            "g(X*) before this epoch's update",
        ));
    }
    entries
}

/// g(x*) of `model`'s estimate at the targets `snap`'s view draws: the heights along the
/// range, or the drawn lattice's points (first axis fastest).
fn estimate_postures(
    snap: &Snapshot,
    model: &Snapshot,
    drawn_lattice: Option<&DrawnLattice>,
) -> Vec<Vec<f64>> {
    match (&snap.params.targets, drawn_lattice) {
        (TargetSet::Height { range, .. }, _) => drawn::heights(range)
            .iter()
            .map(|h| model.posture(&[*h]))
            .collect(),
        (TargetSet::Lattice { .. }, Some(drawn)) => drawn
            .points
            .chunks_exact(snap.params.observation.dims())
            .map(|t| model.posture(t))
            .collect(),
        (TargetSet::Lattice { .. }, None) => Vec::new(),
    }
}

/// A polyline through postures, broken where a wrapped axis jumps across the view.
fn wrapped_path(
    prims: &mut Primitives,
    postures: &[Vec<f64>],
    to: &impl Fn(&[f64]) -> Pos2,
    [i, j]: [usize; 2],
    wrapped: [bool; 2],
    width: f32,
    colour: [f32; 4],
) {
    let jumps = |a: f64, b: f64, w: bool| w && (wrap(a) - wrap(b)).abs() > PI;
    for pair in postures.windows(2) {
        let (a, b) = (&pair[0], &pair[1]);
        if !(jumps(a[i], b[i], wrapped[0]) || jumps(a[j], b[j], wrapped[1])) {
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

    fn close(a: (f64, f64), b: (f64, f64)) -> bool {
        (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12
    }

    #[test]
    fn the_box_fits_the_data_with_a_margin() {
        let [x, y] = fit_box(&[[0.0, 0.4], [1.0, 0.9], [0.5, 0.6]], false);
        assert!(!x.wrapped && !y.wrapped);
        assert!(close(x.range, (-0.08, 1.08)), "{x:?}");
        assert!(close(y.range, (0.36, 0.94)), "{y:?}");
    }

    #[test]
    fn a_joint_that_barely_moves_gets_a_quarter_of_the_others_span() {
        let [x, y] = fit_box(&[[0.0, 0.5], [2.0, 0.52]], false);
        assert!(close(x.range, (-0.16, 2.16)), "{x:?}");
        // 0.02 wide, widened to 0.5 around its centre 0.51, plus the margin.
        assert!(close(y.range, (0.51 - 0.29, 0.51 + 0.29)), "{y:?}");
        // A joint that does not move at all still gets a box.
        let [still, _] = fit_box(&[[0.3, 0.0], [0.3, 0.0]], false);
        assert!(still.range.1 - still.range.0 > 0.0, "{still:?}");
    }

    #[test]
    fn planar_angles_wrap_only_beyond_a_full_turn() {
        // Near ±π but within a turn: drawn as they are, in one piece.
        let [x, _] = fit_box(&[[3.0, 0.0], [3.4, 1.0]], true);
        assert!(!x.wrapped);
        assert!(
            x.range.0 < 3.0 && x.range.1 > 3.4 && x.range.1 < 3.6,
            "{x:?}"
        );
        // More than a turn: wrapped into [−π, π], and the other axis measured against that.
        let [x, y] = fit_box(&[[-3.0, 0.0], [3.5, 1.0]], true);
        assert_eq!(
            x,
            FittedAxis {
                range: (-PI, PI),
                wrapped: true
            }
        );
        let span = y.range.1 - y.range.0;
        assert!((span - 0.25 * 2.0 * PI * 1.16).abs() < 1e-12, "{y:?}");
        // Normalised joints never wrap.
        let [x, _] = fit_box(&[[-3.0, 0.0], [3.5, 1.0]], false);
        assert!(!x.wrapped);
    }

    #[test]
    fn without_finite_values_an_axis_spans_the_usual_range() {
        let [x, y] = fit_box(&[[f64::NAN, 0.2], [f64::INFINITY, 0.4]], true);
        assert_eq!(x.range, (-PI, PI));
        assert!(y.range.0 < 0.2 && y.range.1 > 0.4);
        assert_eq!(fit_box(&[], false)[0].range, (-1.0, 1.0));
    }
}
