//! The panel's top, never scrolled away: Run / Pause / Step / Reset, slow motion, the
//! learner's epoch, error and stage, what went wrong if anything did, and its speed.

use crate::engine::{STAGE_RULE, StageBounds};
use crate::render::views::online_marks;

use super::learner_thread::{Command, LearnerThread, Published, Speed};
use super::slow_motion_control::SlowMotionControl;
use super::speed_picker;
use super::timeline::Timeline;

/// Draws the strip; returns whether the user asked for a fresh learner.
pub fn show(
    ui: &mut egui::Ui,
    published: &Published,
    stages: &StageBounds,
    learner: &LearnerThread,
    speed: &mut Speed,
    slow_motion: &mut SlowMotionControl,
    timeline: &mut Timeline,
) -> bool {
    let mut reset = false;
    ui.heading("babble");
    ui.horizontal(|ui| {
        if published.running {
            if ui.button("Pause").on_hover_text("Space").clicked() {
                learner.send(Command::Pause);
            }
        } else if ui.button("Run").on_hover_text("Space").clicked() {
            learner.send(Command::Run);
        }
        if ui
            .button("Step")
            .on_hover_text("Right arrow: one epoch (online: one sample), then pause")
            .clicked()
        {
            learner.send(Command::Step);
        }
        if ui
            .button("Reset")
            .on_hover_text("R: a fresh learner with these settings")
            .clicked()
        {
            reset = true;
        }
    });
    slow_motion.controls(ui, learner, timeline);
    let snap = &published.snapshot;
    let (step, steps) = match snap.is_online() {
        true => ("sample", "samples"),
        false => ("epoch", "epochs"),
    };
    ui.label(if published.running {
        format!(
            "{step} {} · {:.0} {steps}/s",
            snap.epoch, published.epochs_per_sec
        )
    } else {
        format!("{step} {} · paused", snap.epoch)
    });
    match &snap.online {
        Some(marks) => {
            let prototypes = snap.model.llm().map_or(String::new(), |map| {
                format!(" · {} prototypes", map.prototypes())
            });
            ui.label(format!(
                "error {:.2} cm{prototypes} · {}",
                100.0 * snap.error.mean_m,
                online_marks::status(marks)
            ));
        }
        None => {
            let stage = stages.stage_at(snap.epoch);
            ui.label(format!(
                "error {:.2} cm · stage: {}",
                100.0 * snap.error.mean_m,
                stage.name()
            ))
            .on_hover_text(STAGE_RULE.replace("**", ""));
        }
    }
    if let Some(epoch) = snap.diverged_at {
        ui.colored_label(
            egui::Color32::RED,
            format!("Diverged at {step} {epoch}: the model is no longer finite."),
        );
        reset |= ui.button("Reset the learner").clicked();
    }
    if let Some(panic) = &published.panic {
        ui.colored_label(egui::Color32::RED, format!("The learner stopped: {panic}"));
        reset |= ui.button("Reset the learner").clicked();
    }
    if speed_picker::show(ui, speed, steps) {
        learner.send(Command::Speed(*speed));
    }
    reset
}
