//! The panel's robot: a built-in one chosen from a list, or a robot file (URDF) opened by its
//! path. Either starts from that robot's own defaults, as `babble gui --set robot=...` does:
//! a tree robot's task, targets and home posture are chosen for it; the planar arm starts
//! from the window's default demo.

use crate::experiment::config::PLANAR;
use crate::experiment::{Config, ConfigError, ConfigSource, robot_keys};
use crate::render::views::header::robot_label;

/// The preset the planar arm starts from, as the window does without flags.
pub const PLANAR_PRESET: &str = "fig7-height";

/// The robot's controls; returns the config a new choice starts from (the caller restarts
/// the learner with it, once agreed), or why that robot cannot be loaded.
pub fn show(ui: &mut egui::Ui, draft: &Config) -> Option<Result<Config, ConfigError>> {
    let mut chosen: Option<String> = None;
    egui::ComboBox::from_label("robot")
        .selected_text(robot_label(&draft.robot))
        .show_ui(ui, |ui| {
            for name in robot_keys::built_in_names() {
                if ui.selectable_label(draft.robot == name, name).clicked() {
                    chosen = Some(name.to_string());
                }
            }
        })
        .response
        .on_hover_text("A built-in robot, with its own task, targets and home posture");
    let id = ui.make_persistent_id("robot file");
    let mut path: String = ui.data_mut(|d| d.get_temp(id)).unwrap_or_default();
    ui.horizontal(|ui| {
        let label = ui.label("robot file");
        ui.text_edit_singleline(&mut path)
            .labelled_by(label.id)
            .on_hover_text("A URDF file's path; Open starts from its own task and defaults");
        if ui.button("Open").clicked() && !path.trim().is_empty() {
            chosen = Some(path.trim().to_string());
        }
    });
    ui.data_mut(|d| d.insert_temp(id, path));
    let robot = chosen.filter(|r| *r != draft.robot)?;
    Some(config_for(&robot))
}

/// The config a robot starts from: its own defaults, as `--set robot=...` alone gives them.
pub fn config_for(robot: &str) -> Result<Config, ConfigError> {
    if robot == PLANAR {
        return ConfigSource::preset(PLANAR_PRESET, &[]).load();
    }
    ConfigSource {
        preset: None,
        file: None,
        overrides: vec![format!("robot={}", toml::Value::String(robot.to_string()))],
    }
    .load()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::Task;

    #[test]
    fn a_robot_starts_from_its_own_defaults() {
        let arm = config_for("tests/robots/arm4.urdf").expect("a robot file");
        assert!(arm.loaded_robot.is_some());
        assert_eq!(arm.task, Task::Position);
        let humanoid = config_for("humanoid15").expect("built in");
        assert_eq!(
            humanoid.loaded_robot.as_ref().map(|r| r.tree.joints()),
            Some(15)
        );
        let planar = config_for(PLANAR).expect("the planar arm");
        assert!(planar.loaded_robot.is_none());
        assert_eq!(planar.task, Task::Height);
        assert!(config_for("tests/robots/no-such.urdf").is_err());
    }
}
