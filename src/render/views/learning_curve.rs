//! Learning curve: performance error against epochs, both on log axes by default (the error
//! linear on request), the current epoch marked, and the stages of II-E shaded (rule in
//! `engine::stages`) where the error falls; in the window, also the
//! run before the last restart as a grey ghost, where a setting changed, and in compare mode
//! the other learner's curve on the same axes.

use egui::Rect;

use super::curve_overlays::{ComparedCurve, CurveSteps};
use super::curve_range::CurveAxes;
use super::error_axis::{self, ErrorScale};
use super::legend::{self, Corner, Entry, Swatch};
use super::view_context::ViewContext;
use crate::engine::PerformanceError;
use crate::engine::learn::stages::{Stage, StageBounds};
use crate::render::plot::Plot;
use crate::render::primitives::Primitives;
use crate::render::style;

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
    let area = Rect::from_min_max(
        rect.min + egui::vec2(58.0, 50.0),
        rect.max - egui::vec2(16.0, 40.0),
    );
    let log_error = opts.error_scale == ErrorScale::Log;
    let plot = Plot {
        rect: area,
        x: (1.0, x_max),
        y: axes.error_cm,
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
    let marks = &opts.curve_marks;
    for (k, mark) in marks.iter().enumerate() {
        let x = epoch_line(prims, &plot, own_x(mark.epoch), 1.0, style::SETTING_CHANGE);
        if k + MARKS_WRITTEN >= marks.len() {
            // Newest lowest, so the latest change reads next to the curve's end.
            let row = (k + MARKS_WRITTEN - marks.len()) as f32;
            fg.text(
                egui::pos2(x + 3.0, plot.rect.top() + 18.0 + 13.0 * row),
                egui::Align2::LEFT_TOP,
                &mark.text,
                style::font(10.0),
                style::AXIS,
            );
        }
    }
    let (own_colour, other_colour, other_name) = compared.map_or(
        (style::CURVE, style::COMPARED_CURVE, ""),
        ComparedCurve::colours,
    );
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
    let legend_drawn = opts.show_legend && {
        let error = "error: mean |f(g(x*)) − x*| on X* (cf. eq. 3)";
        let mut entries = match compared {
            Some(c) => vec![
                Entry::new(
                    Swatch::Line(own_colour, 2.0),
                    format!("{}'s {error}", c.this),
                ),
                Entry::new(Swatch::Line(other_colour, 2.0), c.other.clone()),
            ],
            None => vec![Entry::new(Swatch::Line(own_colour, 2.0), error)],
        };
        match on_samples {
            true => entries.push(Entry::new(
                Swatch::Upright(style::CURRENT_EPOCH, 1.5),
                match own.online && compared.is_none_or(|c| c.steps.online) {
                    true => "sample shown",
                    false => "sample shown (batch: epochs × an epoch's samples)",
                },
            )),
            false => {
                entries.push(Entry::new(
                    Swatch::Upright(style::CURRENT_EPOCH, 1.5),
                    "epoch shown",
                ));
                if staged {
                    entries.push(Entry::new(
                        Swatch::Stages,
                        "stages: orientation · expansion · tuning",
                    ));
                }
            }
        }
        if let Some(g) = ghost {
            entries.push(Entry::new(
                Swatch::Line(style::GHOST_CURVE, 2.0),
                format!("the run {}", g.label),
            ));
        }
        if !marks.is_empty() {
            entries.push(Entry::new(
                Swatch::Upright(style::SETTING_CHANGE, 1.0),
                "a setting changed",
            ));
        }
        legend::paint(fg, plot.rect, Corner::BottomLeft, &entries).is_some()
    };
    // Without a legend, the other curves are still named.
    if !legend_drawn {
        let names = [
            ghost.map(|g| format!("grey: {}", g.label)),
            compared.map(|c| format!("{other_name}: {}", c.other)),
        ];
        for (k, name) in names.into_iter().flatten().enumerate() {
            fg.text(
                plot.rect.right_top() + egui::vec2(-6.0, 4.0 + 14.0 * k as f32),
                egui::Align2::RIGHT_TOP,
                name,
                style::font(11.0),
                style::AXIS,
            );
        }
    }
}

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
    fn a_band_too_narrow_for_its_name_shows_its_initial_then_nothing() {
        assert_eq!(band_label("expansion", 200.0).as_deref(), Some("expansion"));
        assert_eq!(band_label("expansion", 30.0).as_deref(), Some("E"));
        assert_eq!(band_label("expansion", 8.0), None);
    }
}
