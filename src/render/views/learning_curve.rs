//! Learning curve: performance error (cm) against epochs on a log axis, the current epoch
//! marked, and the stages of II-E shaded (rule in `engine::stages`).

use egui::{Painter, Rect};

use crate::engine::Snapshot;
use crate::engine::stages::{Stage, StageBounds};
use crate::render::plot::Plot;
use crate::render::primitives::Primitives;
use crate::render::style;

pub fn paint(
    back: &mut Primitives,
    fg: &Painter,
    rect: Rect,
    snap: &Snapshot,
    prims: &mut Primitives,
) {
    let stages = StageBounds::detect(&snap.history);
    let stage = stages.stage_at(snap.epoch);
    super::panel_title(
        fg,
        rect,
        format!("Learning curve · stage: {}", stage.name()),
    );
    let last_epoch = snap
        .history
        .last()
        .map_or(snap.epoch, |(t, _)| *t)
        .max(snap.epoch);
    let x_max = (last_epoch as f64 * 1.2).max(10.0);
    let top_cm = snap
        .history
        .iter()
        .map(|(_, e)| 100.0 * e.mean_m)
        .filter(|e| e.is_finite())
        .fold(1.0, f64::max);
    let area = Rect::from_min_max(
        rect.min + egui::vec2(58.0, 50.0),
        rect.max - egui::vec2(16.0, 40.0),
    );
    let plot = Plot {
        rect: area,
        x: (1.0, x_max),
        y: (0.0, 1.08 * top_cm),
        log_x: true,
    };
    back.rect_around(rect, plot.rect, style::PANEL);

    // Stage shading.
    let bounds = [Some(1), stages.expansion_from, stages.tuning_from, None];
    for (k, stage) in [Stage::Orientation, Stage::Expansion, Stage::Tuning]
        .iter()
        .enumerate()
    {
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
        // Label only bands wide enough to hold the word.
        if band.width() > 60.0 {
            fg.text(
                band.left_top() + egui::vec2(4.0, 3.0),
                egui::Align2::LEFT_TOP,
                stage.name(),
                style::font(10.0),
                style::AXIS,
            );
        }
    }

    // Epoch 0 has no place on a log axis; the curve starts at epoch 1.
    let points: Vec<egui::Pos2> = snap
        .history
        .iter()
        .filter(|(t, _)| *t >= 1)
        .map(|(t, e)| plot.to_screen(*t as f64, 100.0 * e.mean_m))
        .collect();
    prims.path(&points, 2.0, style::CURVE);
    let now = plot.to_screen((snap.epoch as f64).max(1.0), 0.0);
    prims.line(
        egui::pos2(now.x, plot.rect.top()),
        egui::pos2(now.x, plot.rect.bottom()),
        1.5,
        style::CURRENT_EPOCH,
    );
    plot.axes(fg, "epoch", "error (cm)");
}
