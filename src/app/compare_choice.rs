//! Compare mode's controls: turning it on; which learner the panel's settings edit (the
//! first or the second: the same controls set either); quick choices that fill the second's
//! settings with one difference; and starting both learners again with the second's settings,
//! which asks first, since both restart. Turning it off leaves the first learner as it is.

use crate::experiment::Config;

use super::compare::Variant;
use super::config_difference::{Naming, carried_over};
use super::controls;
use super::curve_notes::CurveNotes;
use super::learner_thread::{Command, LearnerThread, Published};

/// The compare checkbox's label.
pub const TURN_ON: &str = "run a second learner beside this one (same seed, in step)";

#[derive(Default)]
pub struct CompareChoice {
    /// The second learner's settings as the panel edits them; None while compare mode is off.
    draft: Option<Config>,
    /// The first learner's config the draft was last shown beside: a change to it reaches the
    /// draft as it reaches the second learner (`carried_over`).
    first: Option<Config>,
    /// Why the panel's last edit of the second learner's settings was undone.
    refused: Option<String>,
    /// Compare mode asked for and not yet running.
    asked: bool,
    /// The settings sent to the learner thread last, until it runs with them.
    sent: Option<Config>,
    /// The panel's settings edit the second learner.
    editing_second: bool,
    /// The draft waits for the user to agree that both learners restart with it.
    waiting: bool,
    /// What the draft differs in from the first learner's settings.
    naming: Naming,
}

impl CompareChoice {
    /// Compare mode with the second learner's `config`, asked for before the window opened
    /// (`babble gui --compare`): sent as is, nothing to agree to.
    pub fn starting_with(config: Config, learner: &LearnerThread) -> Self {
        learner.send(Command::Compare(Some(Box::new(config.clone()))));
        Self {
            draft: Some(config.clone()),
            asked: true,
            sent: Some(config),
            ..Self::default()
        }
    }

    /// The second learner's settings while they wait for the user to agree that both
    /// learners restart with them.
    pub fn prompt(&self) -> Option<&Config> {
        self.draft.as_ref().filter(|_| self.waiting)
    }

    /// Whether the panel's settings edit the second learner (else the first).
    pub fn editing_second(&self) -> bool {
        self.editing_second && self.draft.is_some()
    }

    /// The checkbox, which learner the settings edit, the quick choices, what differs, and
    /// (when the second's settings are not the ones it runs with) the question to start both.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        published: &Published,
        learner: &LearnerThread,
        notes: &mut CurveNotes,
    ) {
        let running = published.compared.as_ref().map(|c| &c.config);
        if running.is_some() {
            self.asked = false;
        }
        if self.sent.as_ref().is_some_and(|s| Some(s) == running) {
            self.sent = None;
        }
        let was_on = running.is_some() || self.asked;
        let mut on = was_on;
        ui.checkbox(&mut on, TURN_ON);
        if on != was_on {
            if on {
                self.asked = true;
                self.editing_second = true;
                self.refused = None;
                let offered = Variant::offered(published.config.learning);
                self.draft = Some(offered[0].apply(&published.config));
            } else {
                if running.is_some() {
                    learner.send(Command::Compare(None));
                }
                *self = Self::default();
                return;
            }
        }
        if !on {
            *self = Self::default();
            return;
        }
        let draft = self
            .draft
            .get_or_insert_with(|| running.cloned().unwrap_or_else(|| published.config.clone()));
        // The first learner's change reaches the draft as the learner thread carries it to the
        // second learner, so an unedited draft stays the config the second runs with.
        if self.first.as_ref() != Some(&published.config) {
            if let Some(before) = &self.first
                && let Some(carried) = carried_over(before, &published.config, draft)
            {
                *draft = carried;
            }
            self.first = Some(published.config.clone());
        }
        ui.horizontal(|ui| {
            ui.label("set:");
            ui.selectable_value(&mut self.editing_second, false, "first");
            ui.selectable_value(&mut self.editing_second, true, "second");
        })
        .response
        .on_hover_text("Which learner the settings below edit");
        ui.horizontal_wrapped(|ui| {
            ui.label("second differs in:");
            for &v in Variant::offered(published.config.learning) {
                if ui.small_button(v.label()).clicked() {
                    *draft = v.apply(&published.config);
                    self.refused = None;
                    self.editing_second = true;
                }
            }
        });
        let differs = self.naming.of(&published.config, draft).differs.clone();
        ui.label(format!("differs in {differs}"));
        self.waiting = running != Some(&*draft) && self.sent.as_ref() != Some(&*draft);
        if !self.waiting {
            return;
        }
        let question = ui.label(
            "Both learners start again from the start, side by side and in step: the first \
             with its settings, the second with these. The run so far stays as the curve's \
             ghost.",
        );
        let answers = ui.horizontal(|ui| {
            let start = ui.button("Start both").clicked();
            (start, ui.button("Cancel").clicked())
        });
        if !was_on {
            // The question may open below the panel's fold: bring it and its answers into view.
            question
                .union(answers.response)
                .scroll_to_me(Some(egui::Align::BOTTOM));
        }
        match answers.inner {
            (true, _) => {
                let why = format!("before compare ({differs})");
                notes.restarted(&published.snapshot, why);
                learner.send(Command::Compare(Some(Box::new(draft.clone()))));
                self.sent = Some(draft.clone());
                self.waiting = false;
            }
            (false, true) => match running {
                Some(r) => *draft = r.clone(),
                None => *self = Self::default(),
            },
            (false, false) => {}
        }
    }

    /// The second learner's settings, edited with the same controls as the first's; an edit
    /// the config's rules refuse is undone and said why.
    pub fn edit_second(&mut self, ui: &mut egui::Ui) {
        let Some(draft) = &mut self.draft else { return };
        ui.heading("Settings of the second learner");
        ui.label("Applied with Start both, under Compare above: both learners restart.");
        controls::show_checked(ui, draft, &mut self.refused);
    }
}

#[cfg(test)]
mod tests {
    use egui::accesskit::Role;
    use egui_kittest::Harness;
    use egui_kittest::kittest::Queryable;

    use super::*;
    use crate::engine::Strategy;
    use crate::experiment::ConfigSource;
    use crate::experiment::learning::Learning;

    fn editing_second(first: &Config) -> Harness<'static, CompareChoice> {
        let choice = CompareChoice {
            draft: Some(first.clone()),
            editing_second: true,
            ..CompareChoice::default()
        };
        Harness::builder()
            .with_size([400.0, 1600.0])
            .build_ui_state(|ui, c: &mut CompareChoice| c.edit_second(ui), choice)
    }

    fn draft(harness: &Harness<'_, CompareChoice>) -> Config {
        harness.state().draft.clone().expect("a draft")
    }

    fn choose(harness: &mut Harness<'_, CompareChoice>, combo: &str, item: &str) {
        harness.get_by_role_and_label(Role::ComboBox, combo).click();
        harness.step();
        harness.step();
        harness.get_by_label(item).click();
        // The popup closes over the next frames; until then it takes the next click.
        for _ in 0..3 {
            harness.step();
        }
    }

    #[test]
    fn the_first_learners_controls_set_any_key_of_the_second_learner() {
        let first = ConfigSource::preset("fig7-height", &[])
            .load()
            .expect("preset");
        let mut harness = editing_second(&first);
        harness.step();
        harness
            .get_by_role_and_label(Role::Slider, "V")
            .set_value_accesskit(40.0);
        harness.step();
        harness.get_by_label("direction").click();
        harness.step();
        choose(&mut harness, "strategy", "motor");
        choose(&mut harness, "solver", "least-squares");
        harness
            .get_by_role_and_label(Role::Slider, "m (joints)")
            .set_value_accesskit(3.0);
        harness.step();
        let second = draft(&harness);
        assert_eq!(second.variations, 40);
        assert_eq!(second.strategy, Strategy::Motor);
        assert_eq!(second.joints, 3, "a key that restarts the learner too");
        assert_eq!(second.home_rad.as_ref().map(Vec::len), Some(3));
        assert_eq!(second.seed, first.seed, "the same seed unless set");
        let keys: Vec<String> = crate::app::config_difference::differing_keys(&first, &second)
            .into_iter()
            .map(|d| d.key)
            .collect();
        for key in ["variations", "strategy", "solver", "weighting", "joints"] {
            assert!(keys.iter().any(|k| k == key), "{key} in {keys:?}");
        }

        // Another learning, with its own controls.
        choose(&mut harness, "learning", "online (sample by sample)");
        let online = draft(&harness);
        assert_eq!(online.learning, Learning::Online);
        assert!(online.validate().is_ok());
        assert!(harness.query_by_label("V").is_none(), "batch's V is gone");
    }
}
