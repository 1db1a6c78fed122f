//! Tree robots loaded while a set of configs is built, such as the values of one sweep: a URDF
//! that every value names is parsed once, and the values share the one robot.

use std::sync::Arc;

use super::config::Config;
use super::error::ConfigError;
use super::robot_keys;
use crate::engine::TreeRobot;
use crate::engine::urdf::RobotSpec;

/// One robot loaded, and everything it was loaded from.
struct Loaded {
    name: String,
    spec: RobotSpec,
    normalise_joints: bool,
    text: Arc<str>,
    robot: Arc<TreeRobot>,
}

/// The robots loaded so far. The file is read again for each config and its text compared, so
/// a file changed between two configs is loaded anew; only the parsing is saved.
#[derive(Default)]
pub struct RobotCache {
    loaded: Vec<Loaded>,
}

impl RobotCache {
    /// The tree robot `config.robot` names, loaded unless a config with the same robot keys and
    /// the same URDF text loaded it before.
    pub fn load(&mut self, config: &Config) -> Result<Arc<TreeRobot>, ConfigError> {
        let (spec, text) = robot_keys::request(config)?;
        let hit = self.loaded.iter().find(|l| {
            l.name == config.robot
                && l.spec == spec
                && l.normalise_joints == config.normalise_joints
                && *l.text == *text
        });
        if let Some(hit) = hit {
            return Ok(Arc::clone(&hit.robot));
        }
        // Configs that differ only in their robot keys (a sweep over effector_point) keep one
        // copy of the text.
        let text: Arc<str> = match self.loaded.iter().find(|l| *l.text == *text) {
            Some(l) => Arc::clone(&l.text),
            None => text.into(),
        };
        let robot = Arc::new(robot_keys::load_text(config, spec.clone(), &text)?);
        self.loaded.push(Loaded {
            name: config.robot.clone(),
            spec,
            normalise_joints: config.normalise_joints,
            text,
            robot: Arc::clone(&robot),
        });
        Ok(robot)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_changed_between_two_configs_is_loaded_anew() {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("arm.urdf");
        let arm4 = include_str!("../../tests/robots/arm4.urdf");
        std::fs::write(&path, arm4).expect("write");
        let mut table = toml::Table::new();
        table.insert(
            "robot".into(),
            toml::Value::from(path.to_string_lossy().as_ref()),
        );
        table.insert("effector_link".into(), toml::Value::from("hand"));
        let mut robots = RobotCache::default();
        let config = |robots: &mut RobotCache| {
            let config = Config::from_table_sharing(&table, robots).expect("config");
            config.loaded_robot.expect("a tree robot")
        };
        let (first, again) = (config(&mut robots), config(&mut robots));
        assert!(Arc::ptr_eq(&first, &again));
        // The same file with the shoulder's limits widened.
        let widened = arm4.replace(r#"lower="-1.5" upper="0.5""#, r#"lower="-1.5" upper="0.6""#);
        assert_ne!(widened, arm4);
        std::fs::write(&path, widened).expect("write");
        let changed = config(&mut robots);
        assert_eq!(changed.tree.active()[1].limits, Some((-1.5, 0.6)));
        assert_eq!(first.tree.active()[1].limits, Some((-1.5, 0.5)));
    }
}
