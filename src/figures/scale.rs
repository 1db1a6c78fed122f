//! How a figure's runs differ from the paper's: the paper's trial counts and epochs, or
//! `--quick`, and the user's `--trials` / `--seed` / `--set`.

use crate::engine::Task;
use crate::experiment::ConfigSource;
use crate::experiment::config::PLANAR;

#[derive(Clone, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Scale {
    /// Few trials and epochs, for tests and a first look: the whole set in a few minutes.
    pub quick: bool,
    pub trials: Option<usize>,
    pub seed: Option<u64>,
    /// `KEY=VALUE` applied to every config of the figure after the figure's own keys (the
    /// swept key of a sweep figure still takes each of its values).
    pub sets: Vec<String>,
}

/// Trials per value under `--quick`.
const QUICK_TRIALS: usize = 2;
/// Evaluations per curve under `--quick`, so a short run still draws a curve.
const QUICK_EVALUATIONS: u64 = 20;

impl Scale {
    /// Epochs under `--quick` for a planar arm's task: enough for goal babbling to pass its
    /// expansion.
    pub fn quick_epochs(task: Task) -> u64 {
        match task {
            Task::Height => 1000,
            Task::Position => 3000,
        }
    }

    /// Epochs under `--quick` for a 3-D robot. The humanoid is past its expansion by epoch
    /// 1000 (about 4 mm mean error, against 16 cm at the start) and each of its epochs costs
    /// twenty of the planar position task's.
    pub const QUICK_EPOCHS_3D: u64 = 1000;

    /// The keys of a figure's config: the preset, the figure's own `fixed` keys, then `--set`s.
    pub fn source(&self, preset: &str, fixed: &[&str]) -> ConfigSource {
        let mut source = ConfigSource::preset(preset, fixed);
        source.overrides.extend(self.sets.iter().cloned());
        source
    }

    /// Whether the user gave `key` with `--set`: such a key keeps the user's value under
    /// `--quick`, as `--trials` does.
    fn set_by_user(&self, key: &str) -> bool {
        self.sets
            .iter()
            .filter_map(|s| s.split_once('='))
            .any(|(k, _)| k.trim() == key)
    }

    /// Applies the scale to a table of keys (before the swept key is set).
    pub fn apply(&self, table: &mut toml::Table) {
        if self.quick {
            let task = match table.get("task").and_then(|v| v.as_str()) {
                Some("position") => Task::Position,
                _ => Task::Height,
            };
            let planar = table
                .get("robot")
                .and_then(|v| v.as_str())
                .is_none_or(|r| r == PLANAR);
            let quick_epochs = if planar {
                Self::quick_epochs(task)
            } else {
                Self::QUICK_EPOCHS_3D
            };
            if !self.set_by_user("trials") {
                table.insert("trials".into(), toml::Value::Integer(QUICK_TRIALS as i64));
            }
            let epochs = if self.set_by_user("epochs") {
                // The user's value; one that is not a count is left to the config check.
                table
                    .get("epochs")
                    .and_then(|v| v.as_integer())
                    .and_then(|e| u64::try_from(e).ok())
            } else {
                table.insert("epochs".into(), toml::Value::Integer(quick_epochs as i64));
                Some(quick_epochs)
            };
            if let Some(epochs) = epochs.filter(|_| !self.set_by_user("eval_every")) {
                let every = table
                    .get("eval_every")
                    .and_then(|v| v.as_integer())
                    .map_or(u64::MAX, |e| e.max(1) as u64)
                    .min((epochs / QUICK_EVALUATIONS).max(1));
                table.insert("eval_every".into(), toml::Value::Integer(every as i64));
            }
        }
        if let Some(trials) = self.trials {
            table.insert("trials".into(), toml::Value::Integer(trials as i64));
        }
        self.apply_seed(table);
    }

    /// Only `--seed` (snapshot figures choose their own trials and epochs). A seed beyond
    /// TOML's integers goes in as a number, so the config check rejects it by name.
    pub fn apply_seed(&self, table: &mut toml::Table) {
        if let Some(seed) = self.seed {
            let value =
                i64::try_from(seed).map_or(toml::Value::Float(seed as f64), toml::Value::Integer);
            table.insert("seed".into(), value);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quick_epochs_of(keys: &str) -> i64 {
        let mut table: toml::Table = keys.parse().expect("toml");
        let scale = Scale {
            quick: true,
            ..Scale::default()
        };
        scale.apply(&mut table);
        table["epochs"].as_integer().expect("epochs")
    }

    #[test]
    fn quick_runs_fewer_epochs_on_a_3d_robot_and_the_docs_say_how_many() {
        assert_eq!(quick_epochs_of("task = \"height\""), 1000);
        assert_eq!(quick_epochs_of("task = \"position\""), 3000);
        assert_eq!(
            quick_epochs_of("task = \"position\"\nrobot = \"planar\""),
            3000
        );
        let humanoid = "task = \"position\"\nrobot = \"humanoid15\"";
        assert_eq!(quick_epochs_of(humanoid) as u64, Scale::QUICK_EPOCHS_3D);
        let page = include_str!("../../docs/figures.md").replace('\n', " ");
        let stated = format!(
            "`--quick` runs 2 trials of {} (height) or {} (position) epochs, and {} on a 3-D robot",
            Scale::quick_epochs(Task::Height),
            Scale::quick_epochs(Task::Position),
            Scale::QUICK_EPOCHS_3D
        );
        assert!(page.contains(&stated), "docs/figures.md: {stated}");
        assert_eq!(QUICK_TRIALS, 2);
    }
}
