//! Joint-usage view (the paper's Fig. 11, live): one row per joint, inside the joint's limits,
//! a bar for the range of g_i(x*) over X*, a tick at its home value and a whisker over the
//! commands of the epoch's samples. Joints that move the effector are drawn in one colour and
//! the others in another, so the task-irrelevant ones are seen to stay put while the relevant
//! ones are used. When rows get too thin for a label each, every k-th is labelled.

use crate::engine::learn::online::online_marks::MovementMarks;
use egui::{Align2, Rect, pos2, vec2};

use super::drawn::{self, DrawnLattice};
use super::key_strip::Key;
use super::legend::{Entry, Swatch};
use super::panel_title;
use super::view_context::ViewContext;
use crate::engine::learn::joint_use::{JointUse, joint_uses};
use crate::engine::{EpochSamples, Robot};
use crate::render::plot::{Plot, axis_stroke};
use crate::render::style;

/// Names longer than this are shortened, so that the label column leaves room for the rows.
const MAX_LABEL_CHARS: usize = 24;
/// Room around the limits on each side, as a share of their span.
const MARGIN_SHARE: f64 = 0.03;

pub fn paint(cx: ViewContext<'_>) {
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
    let robot = &snap.params.robot;
    let m = robot.joints();
    let plural = if m == 1 { "" } else { "s" };
    panel_title(fg, rect, format!("Joint usage ({m} joint{plural})"));

    let lattice = DrawnLattice::of(&snap.params.targets);
    let uses = joint_uses(
        snap,
        &drawn::targets(&snap.params.targets, lattice.as_ref()),
    );
    let (stride, drawn_samples) = drawn::explored_samples(&snap.samples);
    // Online, the whisker spans this sample's push, from g(x*_t) to q_t, or the way home.
    let online_span = |a: &[f64], b: &[f64]| -> Vec<Option<(f64, f64)>> {
        a.iter()
            .zip(b)
            .map(|(a, b)| Some((a.min(*b), a.max(*b))))
            .collect()
    };
    let spread = match &snap.online {
        Some(marks) => match &marks.movement {
            MovementMarks::Home { from, .. } => online_span(from, &snap.params.home),
            MovementMarks::ToGoal { .. } => online_span(&marks.unperturbed, &marks.commanded),
        },
        None => sample_spread(&snap.samples, &drawn_samples, m),
    };
    // The limits commands are clamped to; [−π, π] for a planar arm without limits.
    let limits: Vec<(f64, f64)> = (0..m).map(|i| robot.motor_range(i)).collect();

    let irrelevant = uses.iter().any(|u| !u.moves_effector);
    let whisker = match &snap.online {
        Some(marks) if marks.homing() => "the way home",
        Some(_) => "from g(x*_t) to q_t",
        None => "this epoch's samples",
    };
    let key = Key {
        entries: legend_entries(irrelevant, whisker),
        captions: drawn::note(stride, lattice.as_ref()),
        ..Key::default()
    };
    let body = super::key(fg, rect, key, opts, keys);

    let font = style::font(11.0);
    let label_height = fg
        .layout_no_wrap("Ag".into(), font.clone(), style::TEXT)
        .size()
        .y;
    let (top, bottom) = (body.top() + 36.0, rect.bottom() - 40.0);
    let row_height = (bottom - top) / m as f32;
    let labelled = labelled_rows(m, row_height, label_height);
    let names: Vec<String> = uses.iter().map(|u| short_name(&u.name)).collect();
    let label_width = labelled
        .iter()
        .map(|&i| {
            fg.layout_no_wrap(names[i].clone(), font.clone(), style::TEXT)
                .size()
                .x
        })
        .fold(0.0, f32::max);
    let area = Rect::from_min_max(
        pos2(rect.left() + 22.0 + label_width, top),
        pos2(rect.right() - 16.0, bottom),
    );
    if !area.is_positive() {
        return; // too small to hold a row
    }
    let plot = Plot {
        rect: area,
        x: value_range(&limits, &uses, &spread),
        y: (0.0, 1.0),
        log_x: false,
        log_y: false,
    };
    back.rect_around(rect, plot.rect, style::PANEL);
    // A tick about every 60 points: −3 … 3 rad or halves of the normalised range on a frame.
    let ticks = ((plot.rect.width() / 60.0) as usize).clamp(3, 12);
    plot.x_axis(fg, &format!("joint value ({})", unit(robot)), ticks);

    let x = |v: f64| plot.to_screen(v.clamp(plot.x.0, plot.x.1), 0.0).x;
    let h = row_height;
    let track = (0.12 * h).clamp(1.0, 2.0);
    let bar = (0.5 * h).clamp(1.0, 12.0);
    let whisker = (0.15 * h).clamp(1.0, 2.0);
    let cap = (0.7 * h).clamp(2.0, 12.0);
    let tick = (0.85 * h).clamp(2.0, 18.0);
    let mut labels = labelled.iter().peekable();
    for (i, u) in uses.iter().enumerate() {
        let y = plot.rect.top() + (i as f32 + 0.5) * h;
        let span = |a: f64, b: f64, height: f32| {
            Rect::from_min_max(pos2(x(a), y - 0.5 * height), pos2(x(b), y + 0.5 * height))
        };
        back.rect(span(limits[i].0, limits[i].1, track), style::LIMITS_TRACK);
        if u.min.is_finite() && u.max.is_finite() {
            // At least two points wide, so that a joint that stays put still shows where.
            let r = span(u.min, u.max, bar);
            let r = r.union(Rect::from_center_size(r.center(), vec2(2.0, bar)));
            let colour = if u.moves_effector {
                style::MOVES_EFFECTOR
            } else {
                style::LEAVES_EFFECTOR
            };
            back.rect(r, colour);
        }
        if let Some((lo, hi)) = spread[i] {
            let (a, b) = (pos2(x(lo), y), pos2(x(hi), y));
            prims.line(a, b, whisker, style::SAMPLE);
            for end in [a, b] {
                prims.line(
                    end - vec2(0.0, 0.5 * cap),
                    end + vec2(0.0, 0.5 * cap),
                    whisker,
                    style::SAMPLE,
                );
            }
        }
        if u.home.is_finite() {
            let at = pos2(x(u.home), y);
            prims.line(
                at - vec2(0.0, 0.5 * tick),
                at + vec2(0.0, 0.5 * tick),
                2.0,
                style::JOINT,
            );
        }
        let left = pos2(plot.rect.left(), y);
        if labels.next_if_eq(&&i).is_some() {
            fg.line_segment([left, left - vec2(4.0, 0.0)], axis_stroke());
            fg.text(
                left - vec2(7.0, 0.0),
                Align2::RIGHT_CENTER,
                &names[i],
                font.clone(),
                style::TEXT,
            );
        } else {
            fg.line_segment([left, left - vec2(2.0, 0.0)], axis_stroke());
        }
    }
}

/// The rows (0-based) that get a label when each row is `row_height` tall and a label
/// `label_height`: all of them when they fit, else the first and every k-th (k = 2, 5, 10,
/// 20, 50, …) counted from one, leaving out any too close to the first, so that no two labels
/// overlap.
pub fn labelled_rows(rows: usize, row_height: f32, label_height: f32) -> Vec<usize> {
    if rows == 0 || row_height <= 0.0 {
        return Vec::new();
    }
    let fits = |k: usize| k as f32 * row_height >= label_height;
    let k = (0u32..)
        .flat_map(|decade| [1, 2, 5].map(|s| s * 10usize.saturating_pow(decade)))
        .find(|&k| fits(k) || k >= rows)
        .unwrap_or(rows);
    if k == 1 {
        return (0..rows).collect();
    }
    std::iter::once(0)
        .chain((k - 1..rows).step_by(k).filter(|&i| fits(i)))
        .collect()
}

/// Per joint (of `m`), the least and greatest command among the drawn samples; None without
/// samples.
fn sample_spread(samples: &EpochSamples, drawn: &[usize], m: usize) -> Vec<Option<(f64, f64)>> {
    let width = samples.joints;
    let mut spread = vec![None; m];
    for &k in drawn {
        let command = &samples.commands[k * width..(k + 1) * width];
        for (s, &q) in spread.iter_mut().zip(command) {
            if q.is_finite() {
                *s = Some(match *s {
                    None => (q, q),
                    Some((lo, hi)) => (f64::min(lo, q), f64::max(hi, q)),
                });
            }
        }
    }
    spread
}

/// The values the rows span: every joint's limits, widened (by at most one span of the limits
/// on each side) to what is drawn beyond them, as a planar arm without limits can go past
/// ±π, with a margin.
fn value_range(
    limits: &[(f64, f64)],
    uses: &[JointUse],
    spread: &[Option<(f64, f64)>],
) -> (f64, f64) {
    let lo = limits.iter().map(|l| l.0).fold(f64::INFINITY, f64::min);
    let hi = limits.iter().map(|l| l.1).fold(f64::NEG_INFINITY, f64::max);
    let (lo, hi) = if lo < hi { (lo, hi) } else { (-1.0, 1.0) };
    let reach = (lo - (hi - lo), hi + (hi - lo));
    let drawn = uses
        .iter()
        .flat_map(|u| [u.min, u.max, u.home])
        .chain(spread.iter().flatten().flat_map(|&(a, b)| [a, b]))
        .filter(|v| v.is_finite())
        .map(|v| v.clamp(reach.0, reach.1));
    let (lo, hi) = drawn.fold((lo, hi), |(a, b), v| (a.min(v), b.max(v)));
    let margin = MARGIN_SHARE * (hi - lo);
    (lo - margin, hi + margin)
}

/// The rows' unit: radians for a planar arm, normalised for a tree robot learned so, else
/// each joint's own.
fn unit(robot: &Robot) -> &'static str {
    match robot.as_tree() {
        None => "rad",
        Some(t) if t.space.is_normalised() => "normalised",
        Some(_) => "rad; m for a prismatic joint",
    }
}

fn short_name(name: &str) -> String {
    if name.chars().count() <= MAX_LABEL_CHARS {
        name.to_string()
    } else {
        let kept: String = name.chars().take(MAX_LABEL_CHARS - 1).collect();
        format!("{kept}…")
    }
}

/// The legend under the title, from `at` (its left, top): what the bar, the tick and the
/// whisker (`whisker`) are, and (`irrelevant`: some joint does not move the effector) the colours. Returns
/// its height.
/// What the rows' marks mean; `whisker` says what the whisker spans.
fn legend_entries(irrelevant: bool, whisker: &str) -> Vec<Entry> {
    let mut entries = vec![Entry::new(
        Swatch::Bar(style::MOVES_EFFECTOR),
        match irrelevant {
            true => "range of g(x*) over X*, a joint that moves the effector",
            false => "range of g(x*) over X*",
        },
    )];
    if irrelevant {
        entries.push(Entry::new(
            Swatch::Bar(style::LEAVES_EFFECTOR),
            "a joint that does not",
        ));
    }
    entries.push(Entry::new(Swatch::Upright(style::JOINT, 2.0), "home"));
    entries.push(Entry::new(Swatch::Whisker(style::SAMPLE), whisker));
    entries
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Consecutive labelled rows, as distances in points.
    fn gaps(rows: &[usize], row_height: f32) -> Vec<f32> {
        rows.windows(2)
            .map(|w| (w[1] - w[0]) as f32 * row_height)
            .collect()
    }

    #[test]
    fn every_row_is_labelled_when_labels_fit() {
        assert_eq!(labelled_rows(15, 21.0, 14.0), (0..15).collect::<Vec<_>>());
        assert_eq!(labelled_rows(3, 14.0, 14.0), [0, 1, 2]);
    }

    #[test]
    fn thin_rows_are_labelled_every_kth_and_labels_never_overlap() {
        // Fifty joints in 320 points: q1, q5, q10, …, q50.
        let rows = labelled_rows(50, 6.4, 14.0);
        let expected: Vec<usize> = std::iter::once(0).chain((4..50).step_by(5)).collect();
        assert_eq!(rows, expected);
        for (m, height) in [(50, 6.4), (16, 13.0), (1000, 0.3), (7, 1.0), (100, 3.0)] {
            let rows = labelled_rows(m, height, 14.0);
            assert_eq!(rows[0], 0, "the first row is labelled");
            assert!(rows.iter().all(|&r| r < m));
            assert!(
                gaps(&rows, height).iter().all(|g| *g >= 14.0),
                "{m} rows of {height}: {rows:?}"
            );
        }
        // Two rows are labelled when they fit; counted from one: q1, q4, q6, …
        assert_eq!(labelled_rows(8, 10.0, 14.0), [0, 3, 5, 7]);
        assert!(labelled_rows(0, 10.0, 14.0).is_empty());
    }

    #[test]
    fn long_names_are_shortened() {
        assert_eq!(short_name("R_SHOULDER_P"), "R_SHOULDER_P");
        let long = short_name("a_very_long_joint_name_from_some_urdf");
        assert_eq!(long.chars().count(), MAX_LABEL_CHARS);
        assert!(long.ends_with('…'));
    }

    #[test]
    fn the_rows_span_the_limits_and_what_goes_past_them() {
        let uses = |min: f64, max: f64| {
            vec![JointUse {
                name: "q1".into(),
                moves_effector: true,
                home: 0.0,
                min,
                max,
            }]
        };
        let limits = [(-1.0, 1.0)];
        let (lo, hi) = value_range(&limits, &uses(-0.2, 0.3), &[Some((-0.5, 0.6))]);
        assert!((lo + 1.06).abs() < 1e-12 && (hi - 1.06).abs() < 1e-12);
        // Past the limits (a planar arm without any), at most one span of them further.
        let (lo, hi) = value_range(&limits, &uses(0.5, 1.5), &[Some((0.0, 99.0))]);
        assert!(
            (lo + 1.12).abs() < 1e-12 && (hi - 3.12).abs() < 1e-12,
            "{lo} {hi}"
        );
    }
}
