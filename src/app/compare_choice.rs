//! Compare mode's controls: turning it on, or changing what differs while on, restarts both
//! learners, so it asks first; turning it off leaves this learner as it is.

use super::compare::Variant;
use super::curve_notes::CurveNotes;
use super::learner_thread::{Command, LearnerThread, Published};

pub struct CompareChoice {
    /// What the compared learner differs in (the picker's choice).
    variant: Variant,
    /// Compare mode asked for, waiting for the user to agree that both learners restart.
    prompt: Option<Variant>,
}

impl Default for CompareChoice {
    fn default() -> Self {
        Self {
            variant: Variant::Motor,
            prompt: None,
        }
    }
}

impl CompareChoice {
    /// Whether compare mode waits for the user to agree to restart both learners.
    pub fn prompt(&self) -> Option<Variant> {
        self.prompt
    }

    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        published: &Published,
        learner: &LearnerThread,
        notes: &mut CurveNotes,
    ) {
        let comparing = published.compared.as_ref().map(|c| c.variant);
        let offered = Variant::offered(published.config.learning);
        if !offered.contains(&self.variant) {
            self.variant = offered[0];
        }
        let was_on = comparing.is_some() || self.prompt.is_some();
        let mut on = was_on;
        ui.checkbox(
            &mut on,
            "run a second learner beside this one (same seed, in step)",
        );
        egui::ComboBox::from_label("differs in")
            .selected_text(self.variant.label())
            .show_ui(ui, |ui| {
                for &v in offered {
                    ui.selectable_value(&mut self.variant, v, v.label());
                }
            });
        if on != was_on {
            self.prompt = on.then_some(self.variant);
            if !on && comparing.is_some() {
                learner.send(Command::Compare(None));
            }
        } else if self.prompt.is_some() || (on && comparing != Some(self.variant)) {
            // The prompt follows the picker; a new difference while comparing asks again.
            self.prompt = Some(self.variant);
        }
        let Some(variant) = self.prompt else {
            return;
        };
        let asked_now = !was_on;
        let question = ui.label(format!(
            "Both learners start again from the start, side by side and in step: this one and \
             one with {}. The run so far stays as the curve's ghost.",
            variant.label()
        ));
        let answers = ui.horizontal(|ui| {
            if ui.button("Start both").clicked() {
                notes.restarted(
                    &published.snapshot,
                    format!("before compare ({})", variant.label()),
                );
                learner.send(Command::Compare(Some(variant)));
                self.prompt = None;
            }
            if ui.button("Cancel").clicked() {
                self.prompt = None;
                self.variant = comparing.unwrap_or(self.variant);
            }
        });
        if asked_now {
            // The question may open below the panel's fold: bring it and its answers into view.
            question
                .union(answers.response)
                .scroll_to_me(Some(egui::Align::BOTTOM));
        }
    }
}
