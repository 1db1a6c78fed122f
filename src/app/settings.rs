//! The panel's settings: the draft being edited, the config the learner last got, and why the
//! last edit was refused; applying them, live or by restarting the learner, and noting on the
//! learning curve what changed.

use crate::engine::Snapshot;
use crate::experiment::restart::needs_new_learner;
use crate::experiment::{Config, preset};

use super::controls;
use super::curve_notes::{self, CurveNotes};
use super::learner_thread::{Command, LearnerThread};

pub struct Settings {
    /// What the panel shows (and will apply).
    pub draft: Config,
    /// What the learner was last given.
    applied: Config,
    /// Why the panel's last edit was undone (it broke a rule of the config).
    refused: Option<String>,
}

impl Settings {
    pub fn new(config: Config) -> Self {
        Self {
            draft: config.clone(),
            applied: config,
            refused: None,
        }
    }

    /// The presets' menu: a choice is applied at once. Returns why a preset did not load.
    pub fn preset_menu(
        &mut self,
        ui: &mut egui::Ui,
        learner: &LearnerThread,
        notes: &mut CurveNotes,
    ) -> Option<String> {
        let mut failed = None;
        egui::ComboBox::from_label("preset")
            .selected_text("load…")
            .show_ui(ui, |ui| {
                for p in preset::all() {
                    if ui
                        .selectable_label(false, p.name)
                        .on_hover_text(p.description())
                        .clicked()
                    {
                        match crate::experiment::ConfigSource::preset(p.name, &[]).load() {
                            Ok(c) => {
                                self.refused = None;
                                self.draft = c.clone();
                                self.note_change(&learner.latest().snapshot, &c, notes, false);
                                self.applied = c.clone();
                                learner.send(Command::Apply(Box::new(c)));
                            }
                            Err(e) => failed = Some(e.to_string()),
                        }
                    }
                }
            });
        failed
    }

    /// The settings' controls: an edit the config's rules refuse is undone and the panel says
    /// why; edits that restart the learner wait for the user to agree, the others apply at
    /// once. Returns why applying failed, if it did.
    pub fn edit(
        &mut self,
        ui: &mut egui::Ui,
        learner: &LearnerThread,
        notes: &mut CurveNotes,
    ) -> Option<String> {
        controls::show_checked(ui, &mut self.draft, &mut self.refused);
        if self.draft == self.applied {
            return None;
        }
        if !needs_new_learner(&self.applied, &self.draft) {
            let held = ui.input(|i| i.pointer.any_down());
            return self.apply_draft(learner, notes, held).err();
        }
        ui.colored_label(
            egui::Color32::from_rgb(180, 90, 0),
            "These changes restart the learner.",
        );
        ui.horizontal(|ui| {
            let mut failed = None;
            if ui.button("Restart with them").clicked() {
                failed = self.apply_draft(learner, notes, false).err();
            }
            if ui.button("Discard").clicked() {
                self.draft = self.applied.clone();
                self.refused = None;
            }
            failed
        })
        .inner
    }

    /// A loaded session's config: the learner goes on with it.
    pub fn resumed_with(&mut self, config: &Config) {
        self.applied = config.clone();
        self.draft = config.clone();
    }

    /// Notes on the curve what applying `next` does: a restart (the run so far, up to `latest`,
    /// becomes the ghost) or a change at this epoch (`held`: as part of a drag).
    fn note_change(&self, latest: &Snapshot, next: &Config, notes: &mut CurveNotes, held: bool) {
        if needs_new_learner(&self.applied, next) {
            let keys = curve_notes::changed_keys(&self.applied, next);
            let why = format!("before {}", curve_notes::describe(&keys));
            notes.restarted(latest, why);
        } else {
            notes.changed(latest.epoch, &self.applied, next, held);
        }
    }

    fn apply_draft(
        &mut self,
        learner: &LearnerThread,
        notes: &mut CurveNotes,
        held: bool,
    ) -> Result<(), String> {
        self.draft.validate().map_err(|e| e.to_string())?;
        let next = self.draft.clone();
        self.note_change(&learner.latest().snapshot, &next, notes, held);
        self.applied = next.clone();
        learner.send(Command::Apply(Box::new(next)));
        Ok(())
    }
}
