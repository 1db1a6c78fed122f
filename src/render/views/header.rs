//! The header line: task, strategy, m, P, R, V, a convention or engine that is not the default,
//! epoch and the current error.

use egui::{Align2, Painter, Rect};

use crate::engine::{GradientScale, Snapshot, VariationAmplitude};
use crate::render::style;

pub fn text(snap: &Snapshot) -> String {
    let p = &snap.params;
    let status = match snap.diverged_at {
        Some(epoch) => format!("diverged at epoch {epoch}"),
        None => format!("error {:.2} cm", 100.0 * snap.error.mean_m),
    };
    // The paper's open conventions are named only when a run departs from the defaults.
    let mut conventions = String::new();
    if p.variation_amplitude != VariationAmplitude::default() {
        conventions.push_str(&format!(" · {} amplitude", p.variation_amplitude.name()));
    }
    if p.gradient_scale != GradientScale::default() {
        conventions.push_str(&format!(" · {} scale", p.gradient_scale.name()));
    }
    // So is the engine, when a frame was learned on the reference epoch.
    if !p.engine.is_lanes() {
        conventions.push_str(&format!(" · {} engine", p.engine.name()));
    }
    // A planar arm is the default and goes unnamed; a robot file by its name, not its path.
    let robot = match &p.robot {
        crate::engine::Robot::Planar(_) => String::new(),
        other => format!("{} · ", robot_label(&other.name())),
    };
    if let Some(marks) = &snap.online {
        let status = match snap.diverged_at {
            Some(sample) => format!("diverged at sample {sample}"),
            None => format!("error {:.2} cm", 100.0 * snap.error.mean_m),
        };
        let model = match snap.model.llm() {
            Some(map) => format!("local linear map of {} prototypes", map.prototypes()),
            None => format!("polynomial, P = {}", p.degree),
        };
        return format!(
            "{robot}{} · online · {model} · m = {} · S = {} · sample {} · {status}",
            p.task.name(),
            p.robot.joints(),
            marks.movement_steps,
            snap.epoch,
        );
    }
    format!(
        "{}{} · {} · {} · m = {} · P = {} · R = {:.2} {} · V = {}{conventions} · epoch {} · {status}",
        robot,
        p.task.name(),
        p.strategy.name(),
        p.solver.name(),
        p.robot.joints(),
        p.degree,
        p.range,
        p.range_unit.symbol(),
        p.variations,
        snap.epoch,
    )
}

/// A robot as the header names it: a built-in by its name, a robot file by its file name.
pub fn robot_label(name: &str) -> String {
    std::path::Path::new(name)
        .file_name()
        .map_or(name.to_string(), |file| file.to_string_lossy().into_owned())
}

/// The header's type size, and the least it shrinks to so the whole line fits a narrow window.
const FONT_PT: f32 = 16.0;
const LEAST_FONT_PT: f32 = 10.0;

pub fn paint(fg: &Painter, rect: Rect, snap: &Snapshot) {
    let line = text(snap);
    let room = (rect.width() - 24.0).max(1.0);
    let wide = fg
        .layout_no_wrap(line.clone(), style::font(FONT_PT), style::TEXT)
        .size()
        .x;
    let size = if wide > room {
        (FONT_PT * room / wide).max(LEAST_FONT_PT)
    } else {
        FONT_PT
    };
    fg.text(
        rect.left_center() + egui::vec2(12.0, 0.0),
        Align2::LEFT_CENTER,
        line,
        style::font(size),
        style::TEXT,
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::Learner;
    use crate::engine::learn::learner::height_params;

    fn header(params: crate::engine::LearnerParams) -> String {
        text(&Snapshot::capture(&Learner::new(params, 1, 0), &[]))
    }

    #[test]
    fn a_robot_file_is_named_by_its_file_name() {
        assert_eq!(
            robot_label("/home/me/robots/ur5_robot.urdf"),
            "ur5_robot.urdf"
        );
        assert_eq!(robot_label("tests/robots/arm4.urdf"), "arm4.urdf");
        assert_eq!(robot_label("humanoid15"), "humanoid15");
    }

    #[test]
    fn names_a_convention_only_when_it_is_not_the_default() {
        let plain = header(height_params());
        assert!(
            !plain.contains("amplitude") && !plain.contains("scale"),
            "{plain}"
        );
        let mut params = height_params();
        params.variation_amplitude = VariationAmplitude::Peak;
        params.gradient_scale = GradientScale::Samples;
        let other = header(params);
        assert!(
            other.contains("peak amplitude") && other.contains("samples scale"),
            "{other}"
        );
        assert!(!other.contains("engine"), "{other}");
        let reference = header(crate::engine::LearnerParams {
            engine: crate::engine::EngineKind::Reference,
            ..height_params()
        });
        assert!(reference.contains("· reference engine ·"), "{reference}");
    }
}
