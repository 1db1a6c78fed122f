//! Learning curve: performance error against epochs, both on log axes by default (the error
//! linear on request), the current epoch marked, and the stages of II-E shaded (rule in
//! `engine::stages`) where the error falls; in the window, also the
//! run before the last restart as a grey ghost, where a setting changed, and in compare mode
//! the other learner's curve on the same axes.

use egui::Rect;

use super::curve_overlays::{ComparedCurve, CurveMark, CurveSteps, GhostCurve};
use super::curve_range::CurveAxes;
use super::error_axis::{self, ErrorScale};
use super::key_strip::Key;
use super::legend::{Entry, Swatch};
use super::view_context::ViewContext;
use crate::engine::PerformanceError;
use crate::engine::learn::stages::{Stage, StageBounds};
use crate::render::plot::Plot;
use crate::render::primitives::Primitives;
use crate::render::style;

/// What the curve needs under its key: the room above the plot (its axis title and the
/// setting changes' row), a plot tall enough to read and the x axis under it.
const CURVE_ROOM_BELOW_PT: f32 = 50.0 + 60.0 + 40.0;

/// Marks written out at most; older ones keep only their line.
const MARKS_WRITTEN: usize = 4;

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
    let ghost = opts.ghost_curve.as_ref();
    let compared = opts.compared_curve.as_ref();
    let own = CurveSteps::of(snap);
    // Online curves count samples; beside one, a batch curve counts them too.
    let on_samples = own.online || compared.is_some_and(|c| c.steps.online);
    let own_x = |t: u64| own.x(t, on_samples).unwrap_or(t as f64);
    let stages = StageBounds::detect(&snap.history);
    let stage = stages.stage_at(snap.epoch);
    let staged = !on_samples && !error_rises(&snap.history);
    let title = match (on_samples, staged) {
        (true, _) => "Learning curve · online, sample by sample".to_string(),
        (false, true) => format!("Learning curve · stage: {}", stage.name()),
        (false, false) => "Learning curve · the error rises: no stages".to_string(),
    };
    super::panel_title(fg, rect, title);
    let axes = CurveAxes::of(snap, ghost, compared, on_samples, opts.error_scale);
    let x_max = axes.x_max;
    let marks = &opts.curve_marks;
    let (own_colour, other_colour) = compared.map_or(
        (style::CURVE, style::COMPARED_CURVE),
        ComparedCurve::colours,
    );
    let key = Key {
        entries: legend_entries(LegendFacts {
            own_colour,
            other_colour,
            compared,
            ghost,
            on_samples,
            own_online: own.online,
            staged,
            marked: !marks.is_empty(),
        }),
        captions: Vec::new(),
        room_below_pt: CURVE_ROOM_BELOW_PT,
    };
    let body = super::key(fg, rect, key, opts, keys);
    let area = Rect::from_min_max(
        body.min + egui::vec2(58.0, 50.0),
        rect.max - egui::vec2(16.0, 40.0),
    );
    let log_error = opts.error_scale == ErrorScale::Log;
    // The stage bands' names sit in a row of their own at the plot's top, over no curve.
    let y = match staged {
        true => with_headroom(
            axes.error_cm,
            log_error,
            BAND_LABEL_ROW_PT / area.height().max(1.0),
        ),
        false => axes.error_cm,
    };
    let plot = Plot {
        rect: area,
        x: (1.0, x_max),
        y,
        log_x: true,
        log_y: log_error,
    };
    back.rect_around(rect, plot.rect, style::PANEL);

    // Stage shading (the stages are batch learning's, by epoch).
    let bounds = [Some(1), stages.expansion_from, stages.tuning_from, None];
    let shaded = match staged {
        false => &[][..],
        true => &[Stage::Orientation, Stage::Expansion, Stage::Tuning][..],
    };
    for (k, stage) in shaded.iter().enumerate() {
        let Some(from) = bounds[k] else { continue };
        let until = bounds[k + 1..]
            .iter()
            .flatten()
            .next()
            .copied()
            .map_or(x_max, |t| t as f64);
        let (a, b) = (
            plot.to_screen((from as f64).max(1.0), 0.0),
            plot.to_screen(until, 0.0),
        );
        let band = Rect::from_min_max(
            egui::pos2(a.x, plot.rect.top()),
            egui::pos2(b.x, plot.rect.bottom()),
        );
        back.rect(band, style::STAGES[k]);
        if let Some(label) = band_label(stage.name(), band.width()) {
            fg.text(
                band.left_top() + egui::vec2(BAND_LABEL_INSET_PT, 3.0),
                egui::Align2::LEFT_TOP,
                label,
                style::font(BAND_LABEL_PT),
                style::AXIS,
            );
        }
    }

    // Epoch 0 has no place on a log axis; a curve starts at epoch 1.
    let curve = |steps: CurveSteps, history: &[(u64, PerformanceError)]| -> Vec<egui::Pos2> {
        history
            .iter()
            .filter(|(t, e)| *t >= 1 && e.mean_m.is_finite())
            .filter_map(|(t, e)| Some(plot.to_screen(steps.x(*t, on_samples)?, 100.0 * e.mean_m)))
            .collect()
    };
    if let Some(g) = ghost {
        prims.path(&curve(g.steps, &g.history), 2.0, style::GHOST_CURVE);
    }
    let xs: Vec<f32> = marks
        .iter()
        .map(|mark| epoch_line(prims, &plot, own_x(mark.epoch), 1.0, style::SETTING_CHANGE))
        .collect();
    mark_labels(fg, &plot, marks, &xs);
    if let Some(c) = compared {
        prims.path(&curve(c.steps, &c.history), 2.0, other_colour);
    }
    prims.path(&curve(own, &snap.history), 2.0, own_colour);
    epoch_line(prims, &plot, own_x(snap.epoch), 1.5, style::CURRENT_EPOCH);
    let x_title = match on_samples {
        true => "samples",
        false => "epoch",
    };
    match log_error {
        true => {
            let decade_pt = plot.rect.height() / (plot.y.1 / plot.y.0).log10() as f32;
            plot.x_axis(fg, x_title, 6);
            plot.y_axis_labelled(fg, &error_axis::log_ticks_cm(plot.y, decade_pt), "error");
        }
        false => plot.axes(fg, x_title, "error (cm)"),
    }
}

/// What the legend needs to know of the curves drawn.
struct LegendFacts<'a> {
    own_colour: style::Rgba,
    other_colour: style::Rgba,
    compared: Option<&'a ComparedCurve>,
    ghost: Option<&'a GhostCurve>,
    /// The x axis counts samples.
    on_samples: bool,
    own_online: bool,
    staged: bool,
    /// A setting-change line is drawn.
    marked: bool,
}

/// The learning curve's legend, the curves first.
fn legend_entries(f: LegendFacts<'_>) -> Vec<Entry> {
    let error = "error: mean |f(g(x*)) − x*| on X* (eq. 3)";
    let mut entries = match f.compared {
        Some(c) => vec![
            Entry::new(
                Swatch::Line(f.own_colour, 2.0),
                format!("{}'s {error}", c.this),
            ),
            Entry::new(Swatch::Line(f.other_colour, 2.0), c.other.clone()),
        ],
        None => vec![Entry::new(Swatch::Line(f.own_colour, 2.0), error)],
    };
    if let Some(g) = f.ghost {
        entries.push(Entry::new(
            Swatch::Line(style::GHOST_CURVE, 2.0),
            format!("the run {}", g.label),
        ));
    }
    match f.on_samples {
        true => entries.push(Entry::new(
            Swatch::Upright(style::CURRENT_EPOCH, 1.5),
            match f.own_online && f.compared.is_none_or(|c| c.steps.online) {
                true => "sample shown",
                false => "sample shown (batch: epochs × an epoch's samples)",
            },
        )),
        false => {
            entries.push(Entry::new(
                Swatch::Upright(style::CURRENT_EPOCH, 1.5),
                "epoch shown",
            ));
            if f.staged {
                entries.push(Entry::new(
                    Swatch::Stages,
                    "stages: orientation · expansion · tuning",
                ));
            }
        }
    }
    if f.marked {
        entries.push(Entry::new(
            Swatch::Upright(style::SETTING_CHANGE, 1.0),
            "a setting changed",
        ));
    }
    entries
}

/// The setting changes' notes in a row just above the plot, each at its line; the newest are
/// written first and an older one that would overlap them is left to its line alone.
fn mark_labels(fg: &egui::Painter, plot: &Plot, marks: &[CurveMark], xs: &[f32]) {
    let mut taken: Vec<Rect> = Vec::new();
    for (mark, &x) in marks.iter().zip(xs).rev().take(MARKS_WRITTEN) {
        let galley = fg.layout_no_wrap(mark.text.clone(), style::font(MARK_PT), style::AXIS);
        let size = galley.size();
        let left = x.min(plot.rect.right() - size.x).max(plot.rect.left());
        let at = Rect::from_min_size(egui::pos2(left, plot.rect.top() - 2.0 - size.y), size);
        if taken.iter().any(|t| t.expand(3.0).intersects(at)) {
            continue;
        }
        fg.galley(at.min, galley, style::AXIS);
        taken.push(at);
    }
}

/// The setting changes' notes, points.
const MARK_PT: f32 = 12.0;

/// Whether the error has risen over the run (as it does under motor babbling): the
/// stages of II-E describe a falling error, and shading them on a rising one misleads.
pub fn error_rises(history: &[(u64, PerformanceError)]) -> bool {
    let mut finite = history
        .iter()
        .map(|(_, e)| e.mean_m)
        .filter(|e| e.is_finite());
    let first = finite.next();
    match (first, finite.next_back()) {
        (Some(first), Some(last)) => last > RISEN_ABOVE_START * first,
        _ => false,
    }
}

/// The latest error above this many times the first counts as risen: orientation's small
/// wobbles do not.
const RISEN_ABOVE_START: f64 = 1.1;

/// `range` raised so that its old top lies `share` of the axis's length below the new one.
fn with_headroom(range: (f64, f64), log: bool, share: f32) -> (f64, f64) {
    let share = f64::from(share.clamp(0.0, 0.25));
    let grow = share / (1.0 - share);
    match log {
        true => {
            let (a, b) = (range.0.log10(), range.1.log10());
            (range.0, 10f64.powf(b + grow * (b - a)))
        }
        false => (range.0, range.1 + grow * (range.1 - range.0)),
    }
}

/// The row the bands' names take at the plot's top, points.
const BAND_LABEL_ROW_PT: f32 = BAND_LABEL_PT + 8.0;

/// Room a band's label leaves at its left edge.
const BAND_LABEL_INSET_PT: f32 = 4.0;
/// The stage bands' names' size, points.
const BAND_LABEL_PT: f32 = 12.0;
/// Width of one character of the band's labels, generously.
const BAND_CHAR_PT: f32 = 0.6 * BAND_LABEL_PT;

/// A stage band's label for its width: the name where it fits, else its first letter (the
/// legend and the panel name the stage in full), else nothing.
fn band_label(name: &str, width_pt: f32) -> Option<String> {
    let fits = |text: &str| {
        2.0 * BAND_LABEL_INSET_PT + BAND_CHAR_PT * text.chars().count() as f32 <= width_pt
    };
    let initial: String = name.chars().take(1).flat_map(char::to_uppercase).collect();
    [name.to_string(), initial]
        .into_iter()
        .find(|t| !t.is_empty() && fits(t))
}

/// A vertical line across the plot at step `x` (0 at 1, the log axis's start); returns its
/// x on screen.
fn epoch_line(prims: &mut Primitives, plot: &Plot, x: f64, width: f32, colour: style::Rgba) -> f32 {
    let at = plot.to_screen(x.max(1.0), 0.0);
    prims.line(
        egui::pos2(at.x, plot.rect.top()),
        egui::pos2(at.x, plot.rect.bottom()),
        width,
        colour,
    );
    at.x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headroom_puts_the_old_top_its_share_below_the_new() {
        let plot = |y: (f64, f64), log_y: bool| Plot {
            rect: Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(100.0, 200.0)),
            x: (1.0, 10.0),
            y,
            log_x: true,
            log_y,
        };
        for log in [true, false] {
            let y = with_headroom((0.5, 60.0), log, 0.1);
            let top = plot(y, log).to_screen(1.0, 60.0).y;
            assert!((top - 20.0).abs() < 1e-3, "log {log}: {top}");
        }
    }

    #[test]
    fn a_band_too_narrow_for_its_name_shows_its_initial_then_nothing() {
        assert_eq!(band_label("expansion", 200.0).as_deref(), Some("expansion"));
        assert_eq!(band_label("expansion", 30.0).as_deref(), Some("E"));
        assert_eq!(band_label("expansion", 8.0), None);
    }
}
