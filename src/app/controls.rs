//! The control panel: the settings being edited (`draft`). Every control shows the draft's value
//! as it is and changes it only when used (`span_slider`, `seed_field`); whether a change
//! restarts the learner is `restart::needs_new_learner`'s answer.

use std::f64::consts::PI;

use egui::Ui;

use super::draft::{DraftError, check, reshaped};
use super::key_help::{self, Effect};
use super::online_controls;
use super::robot_picker;
use super::seed_field;
use super::span_slider::SpanSlider;
use crate::engine::{
    GradientScale, RangeUnit, SolverKind, Strategy, Task, VariationAmplitude, WeightFactor,
};
use crate::experiment::Config;
use crate::experiment::learning::Learning;

/// A tooltip for a key that applies at the next epoch.
fn live(key: &str) -> String {
    key_help::text(key, Effect::NextEpoch)
}

/// A tooltip for a key whose change restarts the learner.
fn restarts(key: &str) -> String {
    key_help::text(key, Effect::Restarts)
}

/// The home posture's sliders scroll in a list this tall (points).
const HOME_LIST_HEIGHT: f32 = 240.0;

/// Edits `draft` in place. A new task or joint count re-derives what follows from it
/// (`draft::reshaped`); if the result breaks a rule, that change is undone and the error says
/// why.
pub fn show(ui: &mut Ui, draft: &mut Config) -> Result<(), DraftError> {
    // A tree robot's joints are learned in normalised units.
    let unit = match draft.loaded_robot {
        Some(_) => "normalised",
        None => "rad",
    };
    online_controls::learning(ui, draft)?;
    if draft.learning == Learning::Online {
        online_controls::show(ui, draft);
    } else {
        batch_exploration(ui, draft, unit);
    }
    home_and_model(ui, draft)
}

/// [`show`], then the config's rules (`draft::check`): an edit they refuse is undone, and
/// `refused` says why (shown under the controls until the next edit that passes).
pub fn show_checked(ui: &mut Ui, draft: &mut Config, refused: &mut Option<String>) {
    let before = draft.clone();
    let edited = show(ui, draft).and_then(|()| match *draft == before {
        true => Ok(()),
        false => check(draft),
    });
    match edited {
        Ok(()) if *draft != before => *refused = None,
        Ok(()) => {}
        Err(why) => {
            *draft = before;
            *refused = Some(why.to_string());
        }
    }
    if let Some(why) = refused {
        ui.colored_label(egui::Color32::RED, format!("Not applied: {why}"));
    }
}

/// Batch learning's exploration: R, V, η, the strategy, the weights, the solver, the paper's
/// conventions, the paths and the noise.
fn batch_exploration(ui: &mut Ui, draft: &mut Config, unit: &str) {
    ui.heading("Exploration");
    let range_unit = draft.range().1;
    let range_label = match range_unit {
        RangeUnit::Radians => "R (rad)",
        RangeUnit::Normalised => "R (normalised)",
    };
    ui.add(SpanSlider::new(draft.range_mut(), 0.0..=1.0, range_label))
        .on_hover_text(live(range_unit.key()));
    ui.add(SpanSlider::new(&mut draft.variations, 1..=100, "V"))
        .on_hover_text(live("variations"));
    ui.add(SpanSlider::new(&mut draft.learning_rate, 0.01..=1.0, "learning rate").logarithmic())
        .on_hover_text(live("learning_rate"));
    egui::ComboBox::from_label("strategy")
        .selected_text(draft.strategy.name())
        .show_ui(ui, |ui| {
            for s in [Strategy::Goal, Strategy::Motor, Strategy::Direct] {
                ui.selectable_value(&mut draft.strategy, s, s.name());
            }
        })
        .response
        .on_hover_text(live("strategy"));
    // Leaving a factor of eq. (11) out shows what it is for.
    ui.horizontal(|ui| {
        ui.label("weights:");
        for factor in WeightFactor::ALL {
            let mut included = draft.weighting.has(factor);
            if ui.checkbox(&mut included, factor.name()).changed() {
                draft.weighting = draft.weighting.with(factor, included);
            }
        }
    })
    .response
    .on_hover_text(live("weighting"));
    egui::ComboBox::from_label("solver")
        .selected_text(draft.solver.name())
        .show_ui(ui, |ui| {
            for s in [SolverKind::Gradient, SolverKind::LeastSquares] {
                ui.selectable_value(&mut draft.solver, s, s.name());
            }
        })
        .response
        .on_hover_text(live("solver"));
    // The paper's two open conventions (see `babble figure conventions`).
    egui::ComboBox::from_label("variation amplitude")
        .selected_text(draft.variation_amplitude.name())
        .show_ui(ui, |ui| {
            for a in [VariationAmplitude::Peak, VariationAmplitude::Bounded] {
                ui.selectable_value(&mut draft.variation_amplitude, a, a.name());
            }
        })
        .response
        .on_hover_text(live("variation_amplitude"));
    egui::ComboBox::from_label("gradient scale")
        .selected_text(draft.gradient_scale.name())
        .show_ui(ui, |ui| {
            for g in [GradientScale::WeightSum, GradientScale::Samples] {
                ui.selectable_value(&mut draft.gradient_scale, g, g.name());
            }
        })
        .response
        .on_hover_text(live("gradient_scale"));
    if draft.task == Task::Position {
        ui.add(SpanSlider::new(&mut draft.waypoints, 2..=50, "K waypoints"))
            .on_hover_text(live("waypoints"));
        ui.add(SpanSlider::new(&mut draft.steps, 1..=30, "L steps"))
            .on_hover_text(live("steps"));
    }
    ui.add(SpanSlider::new(
        &mut draft.noise_effector_m,
        0.0..=0.1,
        "effector noise (m)",
    ))
    .on_hover_text(live("noise_effector_m"));
    ui.add(SpanSlider::new(
        &mut draft.noise_joint_rad,
        0.0..=0.3,
        format!("joint noise ({unit})"),
    ))
    .on_hover_text(live("noise_joint_rad"));
}

/// The home posture's sliders and the keys that shape the model.
fn home_and_model(ui: &mut Ui, draft: &mut Config) -> Result<(), DraftError> {
    ui.separator();
    ui.heading("Home posture");
    if draft.loaded_robot.is_none() {
        // The 3-D workspace's drag turns the camera instead.
        ui.label("Drag the home posture's tip (the grey ghost) in the workspace to pose it (uses the true kinematics; only a way to pose the arm).");
    }
    let tree = draft.loaded_robot.clone();
    if let Some(home) = draft.home_rad.as_mut() {
        // A slider per joint, named, in a list of its own that scrolls once it is long (the
        // humanoid has 15 joints, a planar arm up to 1000).
        let rows = home.len();
        let row_height = ui.spacing().interact_size.y + ui.spacing().item_spacing.y;
        egui::ScrollArea::vertical()
            .id_salt("home posture")
            .max_height(HOME_LIST_HEIGHT)
            .auto_shrink([false, true])
            .show_rows(ui, row_height, rows, |ui, shown| {
                for i in shown {
                    let q = &mut home[i];
                    match tree.as_ref().and_then(|t| t.tree.active().get(i)) {
                        // Each joint by name over its own limits (radians, metres for a
                        // prismatic one).
                        Some(joint) => {
                            let (lo, hi) = joint.limits.unwrap_or((-PI, PI));
                            let unit = match joint.kind {
                                crate::engine::JointKind::Prismatic => "m",
                                _ => "rad",
                            };
                            ui.add(SpanSlider::new(
                                q,
                                lo..=hi,
                                format!("{} ({unit})", joint.name),
                            ));
                        }
                        None => {
                            ui.add(SpanSlider::new(q, -PI..=PI, format!("q{} (rad)", i + 1)));
                        }
                    }
                }
            });
    }

    ui.separator();
    ui.heading("Model (restarts the learner)");
    if let Some(picked) = robot_picker::show(ui, draft) {
        *draft = picked?;
        return Ok(());
    }
    if let Some(tree) = &tree {
        // Task, joints and targets come from the robot and its preset.
        ui.label(format!(
            "robot {} · {} joints · task {} ({})",
            tree.name,
            tree.tree.joints(),
            draft.task.name(),
            draft.observe.clone().unwrap_or_default().join(", ")
        ));
        ui.add(SpanSlider::new(&mut draft.degree, 1..=20, "P (degree)"))
            .on_hover_text(restarts("degree"));
        seed_field::show(ui, draft);
        return Ok(());
    }
    let (mut task, mut joints) = (draft.task, draft.joints);
    egui::ComboBox::from_label("task")
        .selected_text(task.name())
        .show_ui(ui, |ui| {
            for t in [Task::Height, Task::Position] {
                ui.selectable_value(&mut task, t, t.name());
            }
        })
        .response
        .on_hover_text(restarts("task"));
    ui.add(SpanSlider::new(&mut draft.degree, 1..=20, "P (degree)"))
        .on_hover_text(restarts("degree"));
    ui.add(SpanSlider::new(&mut joints, 1..=1000, "m (joints)").logarithmic())
        .on_hover_text(restarts("joints"));
    seed_field::show(ui, draft);
    if (task, joints) != (draft.task, draft.joints) {
        *draft = reshaped(draft, task, joints)?;
    }
    Ok(())
}
