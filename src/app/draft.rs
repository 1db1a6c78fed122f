//! What an edit in the panel makes of the draft config: it is checked by the rules a config
//! file or `--set` meets, and a new task or joint count re-derives only the keys that follow
//! from them.

use crate::engine::Task;
use crate::experiment::learning::Learning;
use crate::experiment::{Config, ConfigError};

#[derive(Debug, thiserror::Error)]
pub enum DraftError {
    #[error(transparent)]
    Config(#[from] ConfigError),
    #[error("the settings cannot be written as config keys: {0}")]
    Unwritable(String),
}

/// The draft's keys as `Config::from_table` reads them.
pub fn keys_of(config: &Config) -> Result<toml::Table, DraftError> {
    let mut table =
        toml::Table::try_from(config).map_err(|e| DraftError::Unwritable(e.to_string()))?;
    if config.loaded_robot.is_some() {
        // A tree robot's joint count is the robot's, and may not be given as a key.
        table.remove("joints");
    }
    Ok(table)
}

/// Checks `draft` by the config's own rules (each key's range, lengths per joint, budgets), so
/// a value typed into the panel meets the same rules as one given with `--set`.
pub fn check(draft: &Config) -> Result<(), DraftError> {
    Config::from_table(&keys_of(draft)?)?;
    Ok(())
}

/// The draft's keys that differ from the defaults the others give them.
fn changed_keys(draft: &Config) -> Result<toml::Table, DraftError> {
    let table = keys_of(draft)?;
    let current = Config::from_table(&table)?;
    let mut kept = toml::Table::new();
    for (key, value) in &table {
        let mut without = table.clone();
        without.remove(key);
        let at_default = Config::from_table(&without).is_ok_and(|c| c == current);
        if !at_default {
            kept.insert(key.clone(), value.clone());
        }
    }
    Ok(kept)
}

/// `draft` with task `task` and `joints` joints (a planar arm). A key at the default the old
/// task and joint count gave it takes the new default (the home posture, the target grid, the
/// observed coordinates, ...); a key that was changed is kept, except that a home posture of
/// another length is re-derived and a segment list becomes `joints` equal segments of the same
/// total length.
pub fn reshaped(draft: &Config, task: Task, joints: usize) -> Result<Config, DraftError> {
    let mut kept = changed_keys(draft)?;
    kept.insert(
        "task".into(),
        toml::Value::try_from(task).map_err(|e| DraftError::Unwritable(e.to_string()))?,
    );
    kept.insert("joints".into(), toml::Value::Integer(joints as i64));
    if draft.home_rad.as_ref().is_some_and(|h| h.len() != joints) {
        kept.remove("home_rad");
    }
    if let Some(segments) = draft.segments_m.as_ref().filter(|s| s.len() != joints) {
        let length_m: f64 = segments.iter().sum();
        let equal = toml::Value::Float(length_m / joints as f64);
        kept.insert("segments_m".into(), toml::Value::Array(vec![equal; joints]));
    }
    Ok(Config::from_table(&kept)?)
}

/// The keys only online learning reads, which a batch config refuses.
const ONLINE_KEYS: [&str; 10] = [
    "exploration_sigma",
    "sigma_delta",
    "movement_steps",
    "home_probability",
    "llm_radius_m",
    "samples",
    "eval_every_samples",
    "goal_selection",
    "stop",
    "inverse_model",
];

/// `draft` learning by `learning`: a key at the default the old learning gave it takes the
/// new learning's (the learning rate, the input conditioning, ...); going online, the
/// exploration is goal babbling; going to batch, the online keys go.
pub fn with_learning(draft: &Config, learning: Learning) -> Result<Config, DraftError> {
    if draft.learning == learning {
        return Ok(draft.clone());
    }
    let mut table = changed_keys(draft)?;
    match learning {
        Learning::Online => {
            table.insert("strategy".into(), toml::Value::String("goal".into()));
        }
        Learning::Batch => {
            for key in ONLINE_KEYS {
                table.remove(key);
            }
        }
    }
    table.insert(
        "learning".into(),
        toml::Value::try_from(learning).map_err(|e| DraftError::Unwritable(e.to_string()))?,
    );
    Ok(Config::from_table(&table)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::ConfigSource;
    use crate::experiment::config::Axis;
    use crate::experiment::learning::ONLINE_LEARNING_RATE;

    fn load(preset: &str, sets: &[&str]) -> Config {
        ConfigSource::preset(preset, sets).load().expect("valid")
    }

    #[test]
    fn keys_that_were_set_survive_a_new_task() {
        let draft = load(
            "fig7-height",
            &[
                "path_steps=40",
                "waypoints=9",
                "steps=3",
                "eval_every=7",
                "targets_x=[-0.3, 0.3, 7]",
                "joint_limits_rad=[-2.0, 2.0]",
                "gradient_scale=samples",
                "epochs=1234",
                "trials=3",
            ],
        );
        let position = reshaped(&draft, Task::Position, draft.joints).expect("reshaped");
        assert_eq!(position.task, Task::Position);
        assert_eq!(
            (
                position.path_steps,
                position.waypoints,
                position.steps,
                position.eval_every,
                position.epochs,
                position.trials
            ),
            (40, 9, 3, 7, 1234, 3)
        );
        assert_eq!(position.targets_x, Axis(-0.3, 0.3, 7));
        assert_eq!(position.joint_limits_rad, Some([-2.0, 2.0]));
        assert_eq!(position.gradient_scale, draft.gradient_scale);
        assert_eq!((position.seed, position.joints), (draft.seed, draft.joints));
        // What followed the height task's defaults follows the position task's.
        let defaults = load("fig8-position", &["joints=2"]);
        assert_eq!(position.targets_y, defaults.targets_y);
        assert_eq!(position.observe, defaults.observe);
        assert_ne!(position.home_rad, draft.home_rad, "the position task's arc");
    }

    #[test]
    fn keys_that_were_set_survive_a_new_joint_count() {
        let draft = load(
            "fig8-position",
            &[
                "targets_y=[0.2, 0.6, 4]",
                "path_steps=40",
                "segments_m=[0.5, 0.3, 0.2]",
                "variations=200",
            ],
        );
        let five = reshaped(&draft, Task::Position, 5).expect("reshaped");
        assert_eq!(five.joints, 5);
        assert_eq!(five.home_rad.as_ref().map(Vec::len), Some(5));
        let segments = five.segments_m.clone().expect("segments");
        assert_eq!(segments.len(), 5);
        assert!(
            segments.iter().all(|s| (s - 0.2).abs() < 1e-12),
            "the same 1 m in 5 equal segments: {segments:?}"
        );
        assert_eq!(
            (five.targets_y, five.path_steps, five.variations, five.task),
            (Axis(0.2, 0.6, 4), 40, 200, Task::Position)
        );
        assert!(check(&five).is_ok());
    }

    #[test]
    fn a_home_posture_that_was_posed_is_kept_for_a_new_task() {
        let draft = load("fig7-height", &["home_rad=[0.3, 0.4]"]);
        let position = reshaped(&draft, Task::Position, 2).expect("reshaped");
        assert_eq!(position.home_rad, Some(vec![0.3, 0.4]));
    }

    #[test]
    fn check_uses_the_configs_own_ranges() {
        let mut draft = load("fig7-height", &[]);
        assert!(check(&draft).is_ok());
        draft.variations = 0;
        let m = check(&draft).expect_err("V = 0").to_string();
        assert!(m.contains("variations") && m.contains("between 1"), "{m}");
        draft.variations = 10_000;
        assert!(check(&draft).is_ok(), "the config's upper bound");
        *draft.range_mut() = -0.1;
        assert!(check(&draft).is_err());
        let humanoid = load("fig10-humanoid", &[]);
        assert!(
            check(&humanoid).is_ok(),
            "a tree robot's joints are its own"
        );
    }

    #[test]
    fn switching_learning_there_and_back_gives_the_config_again() {
        for preset in ["fig7-height", "fig8-position"] {
            let batch = load(preset, &[]);
            let online = with_learning(&batch, Learning::Online).expect("online");
            let rate = format!("learning_rate={ONLINE_LEARNING_RATE}");
            assert_eq!(
                online,
                load(preset, &["learning=online", &rate]),
                "{preset}"
            );
            assert_eq!(
                with_learning(&online, Learning::Batch).expect("batch"),
                batch
            );
        }
        let motor = load("fig7-height", &["strategy=motor"]);
        let online = with_learning(&motor, Learning::Online).expect("goal babbling");
        assert_eq!(online.strategy, crate::engine::Strategy::Goal);
    }
}
