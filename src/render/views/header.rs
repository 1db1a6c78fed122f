//! The header line: task, strategy, m, P, R, V, epoch and the current error.

use egui::{Align2, Painter, Rect};

use crate::engine::Snapshot;
use crate::render::style;

pub fn text(snap: &Snapshot) -> String {
    let p = &snap.params;
    let status = match snap.diverged_at {
        Some(epoch) => format!("diverged at epoch {epoch}"),
        None => format!("error {:.2} cm", 100.0 * snap.error.mean_m),
    };
    format!(
        "{} · {} · {} · m = {} · P = {} · R = {:.2} rad · V = {} · epoch {} · {status}",
        p.task.name(),
        p.strategy.name(),
        p.solver.name(),
        p.arm.joints(),
        p.degree,
        p.range_rad,
        p.variations,
        snap.epoch,
    )
}

pub fn paint(fg: &Painter, rect: Rect, snap: &Snapshot) {
    fg.text(
        rect.left_center() + egui::vec2(12.0, 0.0),
        Align2::LEFT_CENTER,
        text(snap),
        style::font(16.0),
        style::TEXT,
    );
}
