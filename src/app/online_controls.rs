//! The panel's choice of learning (batch epochs or online, sample by sample) and, online, the
//! controls of the keys online learning reads: σ of the exploration walk, the local linear
//! map's radius, the samples of a movement, the chance of going home, how goals are chosen
//! and what the inverse model is. An online learner takes no change live: each restarts it.

use egui::Ui;

use super::draft::{DraftError, with_learning};
use super::key_help::{self, Effect};
use super::span_slider::SpanSlider;
use crate::engine::learn::online::goal_selection::GoalSelection;
use crate::experiment::Config;
use crate::experiment::learning::{InverseModel, Learning};

fn restarts(key: &str) -> String {
    key_help::text(key, Effect::Restarts)
}

fn learning_name(learning: Learning) -> &'static str {
    match learning {
        Learning::Batch => "batch (epochs)",
        Learning::Online => "online (sample by sample)",
    }
}

/// The learning picker; a new choice re-derives the draft (`draft::with_learning`).
pub fn learning(ui: &mut Ui, draft: &mut Config) -> Result<(), DraftError> {
    let mut chosen = draft.learning;
    egui::ComboBox::from_label("learning")
        .selected_text(learning_name(chosen))
        .show_ui(ui, |ui| {
            for l in [Learning::Batch, Learning::Online] {
                ui.selectable_value(&mut chosen, l, learning_name(l));
            }
        })
        .response
        .on_hover_text(restarts("learning"));
    if chosen != draft.learning {
        *draft = with_learning(draft, chosen)?;
    }
    Ok(())
}

/// Online learning's controls.
pub fn show(ui: &mut Ui, draft: &mut Config) {
    ui.heading("Online exploration (restarts the learner)");
    if let Some(sigma) = draft.exploration_sigma.as_mut() {
        ui.add(SpanSlider::new(sigma, 0.001..=1.0, "σ exploration walk").logarithmic())
            .on_hover_text(restarts("exploration_sigma"));
    }
    if let Some(radius) = draft.llm_radius_m.as_mut() {
        ui.add(SpanSlider::new(radius, 0.01..=1.0, "map radius (m)").logarithmic())
            .on_hover_text(restarts("llm_radius_m"));
    }
    if let Some(steps) = draft.movement_steps.as_mut() {
        ui.add(SpanSlider::new(steps, 1..=200, "S samples a movement"))
            .on_hover_text(restarts("movement_steps"));
    }
    if let Some(p) = draft.home_probability.as_mut() {
        ui.add(SpanSlider::new(p, 0.0..=1.0, "chance of going home"))
            .on_hover_text(restarts("home_probability"));
    }
    ui.add(SpanSlider::new(
        &mut draft.learning_rate,
        0.01..=1.0,
        "learning rate",
    ))
    .on_hover_text(restarts("learning_rate"));
    if let Some(rule) = draft.goal_selection.as_mut() {
        let name = |g: GoalSelection| match g {
            GoalSelection::Random => "random",
            GoalSelection::Error => "by error",
        };
        egui::ComboBox::from_label("goal selection")
            .selected_text(name(*rule))
            .show_ui(ui, |ui| {
                for g in [GoalSelection::Random, GoalSelection::Error] {
                    ui.selectable_value(rule, g, name(g));
                }
            })
            .response
            .on_hover_text(restarts("goal_selection"));
    }
    if let Some(model) = draft.inverse_model.as_mut() {
        let name = |m: InverseModel| match m {
            InverseModel::Llm => "local linear map",
            InverseModel::Polynomial => "polynomial",
        };
        egui::ComboBox::from_label("inverse model")
            .selected_text(name(*model))
            .show_ui(ui, |ui| {
                for m in [InverseModel::Llm, InverseModel::Polynomial] {
                    ui.selectable_value(model, m, name(m));
                }
            })
            .response
            .on_hover_text(restarts("inverse_model"));
    }
}
