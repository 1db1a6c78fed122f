//! The panel's exports: screenshot, curves and config into the chosen folder, named by the
//! epoch on screen and never over an existing file (`exports`); the session and the model file
//! as the learner is now; the config to the clipboard; and a session file to go on from.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::engine::Snapshot;
use crate::experiment::output::write_atomic;
use crate::experiment::session::{self, Session};
use crate::ik::IkModel;

use super::exports;
use super::learner_thread::{LearnerThread, Published};
use super::screenshots::Screenshots;

/// The moment a frame shows, and the compared learner's at the same epoch with its name.
pub type OnScreen = (Arc<Snapshot>, Option<(String, Arc<Snapshot>)>);

pub struct ExportPanel {
    /// Where exports go, as typed.
    folder: String,
    /// The session file to load, as typed.
    session_file: String,
}

impl Default for ExportPanel {
    fn default() -> Self {
        Self {
            folder: ".".into(),
            session_file: String::new(),
        }
    }
}

impl ExportPanel {
    /// The export controls, and what they said last (`message`). `on_screen` is what the last
    /// frame showed. Returns a session loaded to go on from.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        published: &Published,
        on_screen: Option<&OnScreen>,
        learner: &LearnerThread,
        shots: &mut Screenshots,
        message: &mut Option<String>,
    ) -> Option<Session> {
        // Loading first: the exports' buttons and what they said stay together below.
        let loaded = ui
            .horizontal(|ui| {
                let label = ui.label("session file");
                ui.text_edit_singleline(&mut self.session_file)
                    .labelled_by(label.id);
                if !ui.button("Load").clicked() {
                    return None;
                }
                match self.load_session() {
                    Ok((session, origin)) => {
                        *message = Some(format!("loaded {origin}"));
                        Some(session)
                    }
                    Err(e) => {
                        *message = Some(e);
                        None
                    }
                }
            })
            .inner;
        ui.horizontal(|ui| {
            let label = ui.label("export folder");
            ui.text_edit_singleline(&mut self.folder)
                .labelled_by(label.id)
                .on_hover_text(
                    "Exports go here, named by the epoch on screen; none replaces a file",
                );
        });
        let (shown, compared) = match on_screen {
            Some((snap, compared)) => (Arc::clone(snap), compared.clone()),
            None => (Arc::clone(&published.snapshot), None),
        };
        let dir = PathBuf::from(&self.folder);
        // Wrapped: the row is wider than the panel is by default.
        ui.horizontal_wrapped(|ui| {
            let screenshot = ui.button("Screenshot (PNG)").clicked();
            let curves = ui.button("Curves (CSV)").clicked();
            let config = ui.button("Config (TOML)").clicked();
            let session = ui
                .button("Session")
                .on_hover_text(
                    "The config, the model, where its random stream is and the learning \
                     curve, as the learner is now: loaded, it goes on exactly as it would have",
                )
                .clicked();
            let model = ui
                .button("Export model")
                .on_hover_text(
                    "The learned inverse kinematics g(x*) as the learner holds it now, as a \
                     model file (JSON) that `babble gui --model` and `babble ik` read",
                )
                .clicked();
            if ui
                .button("Copy config")
                .on_hover_text("The config as TOML, as `babble run --config` takes it")
                .clicked()
            {
                ui.ctx().copy_text(published.config.to_toml());
                *message = Some("copied the config (TOML) to the clipboard".into());
            }
            if (screenshot || curves || config || session || model)
                && let Err(e) = exports::check_folder(&dir)
            {
                *message = Some(e);
                return;
            }
            if screenshot {
                let path = exports::free_path(&dir, "screenshot", shown.epoch, "png");
                shots.request(ui.ctx(), path, false);
            }
            if curves {
                let mut runs = vec![("this", &*shown)];
                let label = compared.as_ref().map(|(name, _)| name.as_str());
                if let (Some((_, other)), Some(label)) = (&compared, label) {
                    runs.push((label, &**other));
                }
                let path = exports::free_path(&dir, "curves", shown.epoch, "csv");
                *message = Some(saved(&path, exports::curves_csv(&runs).as_bytes()));
            }
            if config {
                let path = exports::free_path(&dir, "config", shown.epoch, "toml");
                *message = Some(saved(&path, published.config.to_toml().as_bytes()));
            }
            if session {
                let live = &published.snapshot;
                let session = Session::new(
                    &published.config,
                    (*published.state).clone(),
                    live.history.clone(),
                )
                .with_moments(learner.history().kept());
                let path = exports::free_path(&dir, "session", live.epoch, "toml");
                *message = Some(saved(&path, session.to_toml().as_bytes()));
            }
            if model {
                let live = &published.snapshot;
                let path = exports::free_path(&dir, "model", live.epoch, "json");
                *message = Some(
                    match IkModel::from_learned(&published.config, &live.model, 0, live.epoch)
                        .and_then(|m| m.save(&path))
                    {
                        Ok(()) => format!("saved {}", path.display()),
                        Err(e) => e.to_string(),
                    },
                );
            }
        });
        // Right under the buttons, where the eye is after a click.
        if let Some(m) = message {
            ui.label(m.as_str());
        }
        loaded
    }

    /// The session file named in the panel, checked, with the name it was given.
    fn load_session(&self) -> Result<(Session, String), String> {
        let path = PathBuf::from(&self.session_file);
        let origin = path.display().to_string();
        let text =
            crate::engine::text_file::read_text_file(&path, session::FILE_LIMIT_BYTES, "session")
                .map_err(|e| e.to_string())?;
        let session = Session::from_toml(&text, &origin).map_err(|e| e.to_string())?;
        session.trial(&origin).map_err(|e| e.to_string())?;
        Ok((session, origin))
    }
}

/// Writes `contents` to `path`, saying where or why not (the error names the path).
fn saved(path: &Path, contents: &[u8]) -> String {
    match write_atomic(path, contents) {
        Ok(()) => format!("saved {}", path.display()),
        Err(e) => e.to_string(),
    }
}
