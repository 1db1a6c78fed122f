//! The control panel: the settings being edited (`draft`) and what they mean for the learner.

use std::f64::consts::PI;

use egui::Ui;

use crate::engine::{GradientScale, SolverKind, Strategy, Task, VariationAmplitude};
use crate::experiment::Config;

/// Whether going from `applied` to `draft` needs a new learner (the model's shape or the
/// random stream changes) rather than a live update at the next epoch.
pub fn needs_restart(applied: &Config, draft: &Config) -> bool {
    applied.task != draft.task
        || applied.degree != draft.degree
        || applied.joints != draft.joints
        || applied.seed != draft.seed
        || applied.segments_m != draft.segments_m
        || applied.robot != draft.robot
        || applied.observe != draft.observe
        || applied.input_conditioning != draft.input_conditioning
}

/// Edits `draft` in place.
pub fn show(ui: &mut Ui, draft: &mut Config) {
    // A tree robot's joints are learned in normalised units.
    let unit = match draft.loaded_robot {
        Some(_) => "normalised",
        None => "rad",
    };
    ui.heading("Exploration");
    ui.add(egui::Slider::new(&mut draft.range_rad, 0.0..=1.0).text(format!("R ({unit})")));
    ui.add(egui::Slider::new(&mut draft.variations, 1..=100).text("V"));
    ui.add(
        egui::Slider::new(&mut draft.learning_rate, 0.01..=1.0)
            .logarithmic(true)
            .text("learning rate"),
    );
    egui::ComboBox::from_label("strategy")
        .selected_text(draft.strategy.name())
        .show_ui(ui, |ui| {
            for s in [Strategy::Goal, Strategy::Motor, Strategy::Direct] {
                ui.selectable_value(&mut draft.strategy, s, s.name());
            }
        });
    egui::ComboBox::from_label("solver")
        .selected_text(draft.solver.name())
        .show_ui(ui, |ui| {
            for s in [SolverKind::Gradient, SolverKind::LeastSquares] {
                ui.selectable_value(&mut draft.solver, s, s.name());
            }
        });
    // The paper's two open conventions (see `babble figure conventions`).
    egui::ComboBox::from_label("variation amplitude")
        .selected_text(draft.variation_amplitude.name())
        .show_ui(ui, |ui| {
            for a in [VariationAmplitude::Peak, VariationAmplitude::Bounded] {
                ui.selectable_value(&mut draft.variation_amplitude, a, a.name());
            }
        });
    egui::ComboBox::from_label("gradient scale")
        .selected_text(draft.gradient_scale.name())
        .show_ui(ui, |ui| {
            for g in [GradientScale::WeightSum, GradientScale::Samples] {
                ui.selectable_value(&mut draft.gradient_scale, g, g.name());
            }
        });
    if draft.task == Task::Position {
        ui.add(egui::Slider::new(&mut draft.waypoints, 2..=50).text("K waypoints"));
        ui.add(egui::Slider::new(&mut draft.steps, 1..=30).text("L steps"));
    }
    ui.add(egui::Slider::new(&mut draft.noise_effector_m, 0.0..=0.1).text("effector noise (m)"));
    ui.add(
        egui::Slider::new(&mut draft.noise_joint_rad, 0.0..=0.3)
            .text(format!("joint noise ({unit})")),
    );

    ui.separator();
    ui.heading("Home posture");
    ui.label("Drag the arm's tip in the workspace to pose it (uses the true kinematics; only a way to pose the arm).");
    let tree = draft.loaded_robot.clone();
    if let (Some(home), Some(tree)) = (draft.home_rad.as_mut(), &tree) {
        // Each joint by name over its own limits (radians, metres for a prismatic one).
        for (q, joint) in home.iter_mut().zip(tree.tree.active()) {
            let (lo, hi) = joint.limits.unwrap_or((-PI, PI));
            let unit = match joint.kind {
                crate::engine::JointKind::Prismatic => "m",
                _ => "rad",
            };
            ui.add(egui::Slider::new(q, lo..=hi).text(format!("{} ({unit})", joint.name)));
        }
    } else if let Some(home) = draft.home_rad.as_mut() {
        for (i, q) in home.iter_mut().enumerate().take(12) {
            ui.add(egui::Slider::new(q, -PI..=PI).text(format!("q{} (rad)", i + 1)));
        }
        if home.len() > 12 {
            ui.label(format!("(joints 13–{} not shown)", home.len()));
        }
    }

    ui.separator();
    ui.heading("Model (restarts the learner)");
    if let Some(tree) = &tree {
        // Task, joints and targets come from the robot and its preset.
        ui.label(format!(
            "robot {} · {} joints · task {} ({})",
            tree.name,
            tree.tree.joints(),
            draft.task.name(),
            draft.observe.clone().unwrap_or_default().join(", ")
        ));
        ui.add(egui::Slider::new(&mut draft.degree, 1..=10).text("P (degree)"));
        ui.add(egui::DragValue::new(&mut draft.seed).prefix("seed "));
        return;
    }
    let before = (draft.task, draft.joints);
    egui::ComboBox::from_label("task")
        .selected_text(draft.task.name())
        .show_ui(ui, |ui| {
            for t in [Task::Height, Task::Position] {
                ui.selectable_value(&mut draft.task, t, t.name());
            }
        });
    ui.add(egui::Slider::new(&mut draft.degree, 1..=10).text("P (degree)"));
    ui.add(egui::Slider::new(&mut draft.joints, 2..=50).text("m (joints)"));
    ui.add(egui::DragValue::new(&mut draft.seed).prefix("seed "));
    if (draft.task, draft.joints) != before {
        // A new task or arm gets its own default home posture and targets.
        let mut fresh = Config::defaults(draft.task);
        fresh.joints = draft.joints;
        fresh.degree = draft.degree;
        fresh.seed = draft.seed;
        fresh.range_rad = draft.range_rad;
        fresh.variations = draft.variations;
        fresh.learning_rate = draft.learning_rate;
        fresh.strategy = draft.strategy;
        fresh.solver = draft.solver;
        fresh.variation_amplitude = draft.variation_amplitude;
        fresh.gradient_scale = draft.gradient_scale;
        fresh.noise_effector_m = draft.noise_effector_m;
        fresh.noise_joint_rad = draft.noise_joint_rad;
        fresh.resolve();
        *draft = Config {
            epochs: draft.epochs,
            trials: draft.trials,
            ..fresh
        };
    }
}
