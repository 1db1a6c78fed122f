//! Where a run's keys come from: a built-in preset or a `--config` file, then `--set`
//! overrides.

use std::path::Path;

use super::config::Config;
use super::error::ConfigError;
use super::preset;
use super::robot_keys;
use super::toml_values::{parse_override, parse_toml};
use crate::engine::text_file::{TextFileError, read_text_file};

/// The table a session adds to its config; a config loader skips it.
pub const SESSION_TABLE: &str = "session";

/// Where a run's keys come from, applied in this order: a preset or a file, then `--set`s.
#[derive(Clone, Debug, Default)]
pub struct ConfigSource {
    pub preset: Option<String>,
    pub file: Option<std::path::PathBuf>,
    pub overrides: Vec<String>,
}

impl ConfigSource {
    /// A built-in preset with `--set`-style overrides (`"joints=10"`).
    pub fn preset(name: &str, overrides: &[&str]) -> Self {
        Self {
            preset: Some(name.to_string()),
            file: None,
            overrides: overrides.iter().map(|s| s.to_string()).collect(),
        }
    }

    pub fn load(&self) -> Result<Config, ConfigError> {
        Config::from_table(&self.table()?)
    }

    /// The config, and a note to show the user when keys of the preset or file gave way to
    /// another robot given with `--set robot=` (see [`ConfigSource::table_with_note`]).
    pub fn load_with_note(&self) -> Result<(Config, Option<String>), ConfigError> {
        let (table, note) = self.table_with_note()?;
        Ok((Config::from_table(&table)?, note))
    }

    /// The keys as written: the preset's or file's, with the `--set`s applied, not yet checked.
    pub fn table(&self) -> Result<toml::Table, ConfigError> {
        Ok(self.table_with_note()?.0)
    }

    /// [`ConfigSource::table`], and what gave way: when the `--set`s name another robot than
    /// the preset's or file's, the keys that describe the old robot (its joints, home posture,
    /// X*, ...; `robot_keys::DESCRIBE_THE_ROBOT`) are left to the new robot's defaults, and the
    /// note names them.
    pub fn table_with_note(&self) -> Result<(toml::Table, Option<String>), ConfigError> {
        let mut table = self.base_table()?;
        let mut overrides = self
            .overrides
            .iter()
            .map(|assignment| parse_override(assignment))
            .collect::<Result<Vec<_>, _>>()?;
        // A robot file given on the command line is where the user stands.
        for (_, robot) in overrides.iter_mut().filter(|(key, _)| key == "robot") {
            robot_keys::resolve_robot_path(robot, Path::new(""));
        }
        let note = robot_keys::give_way(&mut table, &overrides).map(|keys| {
            format!(
                "{} was written for another robot; with `robot` set here, its {} give way to \
                 the new robot's defaults",
                self.origin(),
                keys.join(", ")
            )
        });
        for (key, value) in overrides {
            set_key(&mut table, key, value);
        }
        Ok((table, note))
    }

    /// The preset or file the keys start from, as a note names it.
    fn origin(&self) -> String {
        match (&self.preset, &self.file) {
            (Some(name), _) => format!("preset `{name}`"),
            (None, Some(path)) => format!("`{}`", path.display()),
            (None, None) => "the defaults".to_string(),
        }
    }

    fn base_table(&self) -> Result<toml::Table, ConfigError> {
        if let Some(name) = &self.preset {
            let preset = preset::find(name)?;
            return parse_toml(preset.toml, &format!("preset `{name}`"));
        }
        if let Some(path) = &self.file {
            // A session is a config too, and may be as large as a session file.
            let text = read_text_file(path, SESSION_FILE_LIMIT_BYTES, "config")?;
            let mut table = parse_toml(&text, &path.display().to_string())?;
            // A session file holds its learner's state beside the config; the config alone
            // runs from the start.
            let session = table.remove(SESSION_TABLE);
            // A robot file the config names lies beside the config.
            if let Some(robot) = table.get_mut("robot") {
                let dir = path.parent().unwrap_or(Path::new(""));
                robot_keys::resolve_robot_path(robot, dir);
            }
            if session.is_none() && text.len() as u64 > CONFIG_FILE_LIMIT_BYTES {
                return Err(TextFileError::TooLarge {
                    path: path.display().to_string(),
                    limit_bytes: CONFIG_FILE_LIMIT_BYTES,
                    what: "config",
                }
                .into());
            }
            return Ok(table);
        }
        Ok(toml::Table::new())
    }
}

/// Sets `key` in `table` as a `--set` or a sweep's value does: R is given once, so setting it
/// in one unit unsets it in the other.
pub fn set_key(table: &mut toml::Table, key: String, value: toml::Value) {
    let other_unit = match key.as_str() {
        "range_rad" => Some("range_normalised"),
        "range_normalised" => Some("range_rad"),
        _ => None,
    };
    if let Some(other) = other_unit {
        table.remove(other);
    }
    table.insert(key, value);
}

/// The largest config file read: configs are a few hundred bytes, so this only stops a wrong
/// path (a log, a device) from being read into memory.
pub const CONFIG_FILE_LIMIT_BYTES: u64 = 1 << 20;

/// The largest session file read: a model and a curve, far below this for every robot.
pub const SESSION_FILE_LIMIT_BYTES: u64 = 16 << 20;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::{
        GradientScale, InputConditioning, RangeUnit, Strategy, VariationAmplitude,
    };
    use crate::experiment::config::{Axis, KEYS};
    use crate::experiment::keys::ONLINE_KEYS;

    fn load(preset: Option<&str>, sets: &[&str]) -> Result<Config, ConfigError> {
        ConfigSource {
            preset: preset.map(String::from),
            file: None,
            overrides: sets.iter().map(|s| s.to_string()).collect(),
        }
        .load()
    }

    fn message(sets: &[&str]) -> String {
        load(Some("fig8-position"), sets)
            .expect_err("must be rejected")
            .to_string()
    }

    #[test]
    fn presets_load() {
        for p in preset::all() {
            let config = load(Some(p.name), &[]).unwrap_or_else(|e| panic!("{}: {e}", p.name));
            assert_eq!(config.home_rad.as_ref().map(Vec::len), Some(config.joints));
            assert!(!p.description().is_empty());
        }
        let fig7 = load(Some("fig7-height"), &[]).expect("fig7");
        assert_eq!(
            (
                fig7.joints,
                fig7.degree,
                fig7.variations,
                fig7.epochs,
                fig7.trials
            ),
            (2, 3, 20, 10_000, 20)
        );
        assert_eq!(fig7.range_rad, Some(0.2));
        let fig8 = load(Some("fig8-position"), &[]).expect("fig8");
        assert_eq!(
            (fig8.joints, fig8.waypoints, fig8.steps, fig8.epochs),
            (3, 15, 7, 100_000)
        );
        assert!(
            load(Some("fig12-noise"), &[])
                .expect("fig12")
                .noise_effector_m
                > 0.0
        );
    }

    #[test]
    fn overrides_apply_in_order() {
        let c = load(
            Some("fig7-height"),
            &[
                "range_rad=0.5",
                "joints=5",
                "strategy=motor",
                "home_rad=[0,0,0,0,1]",
            ],
        )
        .expect("valid");
        assert_eq!(
            (c.range_rad, c.joints, c.strategy),
            (Some(0.5), 5, Strategy::Motor)
        );
        assert_eq!(c.home_rad, Some(vec![0.0, 0.0, 0.0, 0.0, 1.0]));
        let c = load(None, &["task=position", "targets_x=[-0.2, 0.2, 3]"]).expect("valid");
        assert_eq!(c.targets_x, Axis(-0.2, 0.2, 3));
        assert_eq!(c.joints, 3, "position defaults");
    }

    #[test]
    fn conventions_are_keys_and_reach_the_engine() {
        let c = load(
            Some("fig8-position"),
            &["variation_amplitude=peak", "gradient_scale=samples"],
        )
        .expect("valid");
        let p = c.learner_params();
        assert_eq!(p.variation_amplitude, VariationAmplitude::Peak);
        assert_eq!(p.gradient_scale, GradientScale::Samples);
        let c = load(
            Some("fig8-position"),
            &["variation_amplitude=bounded", "gradient_scale=weight_sum"],
        )
        .expect("valid");
        let p = c.learner_params();
        assert_eq!(p.variation_amplitude, VariationAmplitude::Bounded);
        assert_eq!(p.gradient_scale, GradientScale::WeightSum);
        let toml = c.to_toml();
        assert!(toml.contains("variation_amplitude = \"bounded\""), "{toml}");
        assert!(toml.contains("gradient_scale = \"weight_sum\""), "{toml}");
    }

    /// Keys of the preset's planar arm give way to a robot set with `--set`, and the note
    /// names them; keys set beside the robot stay, and the same robot moves nothing.
    #[test]
    fn another_robot_takes_its_own_defaults_with_a_note() {
        let urdf = "robot=tests/robots/arm4.urdf";
        let (config, note) = ConfigSource::preset("fig8-position", &[urdf])
            .load_with_note()
            .expect("the arm's keys give way");
        assert!(config.loaded_robot.is_some());
        assert_eq!(config.waypoints, 15, "the preset's other keys stay");
        let note = note.expect("a note");
        assert!(
            note.contains("preset `fig8-position`") && note.contains("give way"),
            "{note}"
        );
        assert!(
            note.contains("joints") && !note.contains("targets_x"),
            "{note}"
        );
        let kept = ConfigSource::preset("fig8-position", &[urdf, "targets_x=[0.1, 0.2, 3]"])
            .load()
            .expect("valid");
        assert_eq!(kept.targets_x, Axis(0.1, 0.2, 3), "set beside the robot");
        let (_, same) = ConfigSource::preset("fig8-position", &["robot=planar"])
            .load_with_note()
            .expect("valid");
        assert_eq!(same, None, "the same robot");
        let (four, none) = ConfigSource::preset("fig8-position", &["joints=4"])
            .load_with_note()
            .expect("valid");
        assert_eq!(
            (four.joints, none),
            (4, None),
            "no robot set, nothing gives way"
        );
    }

    /// R is given once: the humanoid's in normalised units unless set in radians, which then
    /// replaces it; a table with both is refused.
    #[test]
    fn r_is_given_in_one_unit() {
        let paper = load(Some("fig10-humanoid"), &[]).expect("valid");
        assert_eq!(paper.range(), (0.2, RangeUnit::Normalised));
        let radians = load(Some("fig10-humanoid"), &["range_rad=0.1"]).expect("valid");
        assert_eq!(radians.range(), (0.1, RangeUnit::Radians));
        assert!(radians.to_toml().contains("range_rad = 0.1"));
        assert!(!radians.to_toml().contains("range_normalised"));
        let urdf = load(None, &["robot=tests/robots/arm4.urdf"]).expect("valid");
        assert_eq!(
            urdf.range(),
            (0.2, RangeUnit::Radians),
            "a URDF's R is in radians"
        );
        let both: toml::Table = "range_rad = 0.1\nrange_normalised = 0.2\nrobot = \"humanoid15\""
            .parse()
            .expect("TOML");
        let e = Config::from_table(&both).expect_err("R twice").to_string();
        assert!(
            e.contains("range_rad") && e.contains("range_normalised"),
            "{e}"
        );
        let planar = message(&["range_normalised=0.2"]);
        assert!(planar.contains("radians"), "{planar}");
    }

    #[test]
    fn resolved_toml_round_trips() {
        let c = load(Some("fig8-position"), &["joints=4"]).expect("valid");
        let table: toml::Table = c.to_toml().parse().expect("valid TOML");
        for key in KEYS.iter().filter(|k| {
            !matches!(
                **k,
                "segments_m"
                    | "joint_limits_rad"
                    | "effector_link"
                    | "effector_point"
                    | "active_joints"
                    | "frozen_joints"
                    | "robot"
                    | "normalise_joints"
                    | "targets_z"
                    | "observe"
                    | "input_conditioning"
                    | "engine"
                    | "weighting"
                    | "range_normalised"
                    | "learning"
                    | "inverse_model"
            ) && !ONLINE_KEYS.contains(k)
        }) {
            assert!(table.contains_key(*key), "resolved config lists `{key}`");
        }
        assert_eq!(Config::from_table(&table).expect("reloads"), c);
    }

    #[test]
    fn an_online_config_round_trips_with_its_keys() {
        let c = load(
            Some("fig8-position"),
            &["learning=\"online\"", "samples=2000"],
        )
        .expect("valid");
        let table: toml::Table = c.to_toml().parse().expect("valid TOML");
        for key in ONLINE_KEYS.iter().chain(&["learning", "inverse_model"]) {
            assert!(table.contains_key(*key), "resolved config lists `{key}`");
        }
        assert_eq!(table.get("samples"), Some(&toml::Value::Integer(2000)));
        assert_eq!(Config::from_table(&table).expect("reloads"), c);
    }

    /// A weighting other than the paper's is written, and reads back as itself; the paper's
    /// is left out, as the default.
    #[test]
    fn a_weighting_is_written_when_it_is_not_the_papers() {
        for (set, written) in [
            (
                "weighting=[\"direction\"]",
                Some("weighting = [\"direction\"]"),
            ),
            ("weighting=[]", Some("weighting = []")),
            ("weighting=[\"efficiency\", \"direction\"]", None),
        ] {
            let c = load(Some("fig8-position"), &[set]).expect("valid");
            let toml = c.to_toml();
            match written {
                Some(line) => assert!(toml.contains(line), "{set}: {toml}"),
                None => assert!(!toml.contains("weighting"), "{set}: {toml}"),
            }
            let table: toml::Table = toml.parse().expect("valid TOML");
            assert_eq!(Config::from_table(&table).expect("reloads"), c, "{set}");
        }
    }

    /// Found by the fuzz properties: a tree robot's written config named `joints`, which its
    /// robot sets, so it did not load again.
    #[test]
    fn written_configs_load_back_equal_for_every_robot() {
        for (preset, sets) in [
            ("fig10-humanoid", &[][..]),
            (
                "fig10-humanoid",
                &["task=height", "normalise_joints=false"][..],
            ),
            ("fig7-height", &["targets_z=[0, 1, 3]"][..]),
        ] {
            let c = load(Some(preset), sets).expect("valid");
            let written = c.to_toml();
            let again = Config::from_toml(&written, "config.toml")
                .unwrap_or_else(|e| panic!("{preset} {sets:?}: {e}\n{written}"));
            assert_eq!(again, c, "{preset} {sets:?}");
        }
    }

    #[test]
    fn bad_input_names_the_key_and_what_is_allowed() {
        let m = message(&["ragne_rad=0.2"]);
        assert!(
            m.contains("unknown key `ragne_rad`") && m.contains("range_rad"),
            "{m}"
        );
        let m = message(&["range_rad=-0.1"]);
        assert!(m.contains("range_rad") && m.contains("≥ 0"), "{m}");
        let m = message(&["range_rad=nan"]);
        assert!(m.contains("range_rad") && m.contains("NaN"), "{m}");
        let m = message(&["variations=0"]);
        assert!(m.contains("variations") && m.contains("between 1"), "{m}");
        let m = message(&["degree=0"]);
        assert!(m.contains("degree"), "{m}");
        let m = message(&["joints=0"]);
        assert!(m.contains("joints"), "{m}");
        let m = message(&["joints=2.5"]);
        assert!(m.contains("joints") && m.contains("whole number"), "{m}");
        let m = message(&["range_rad=wide"]);
        assert!(m.contains("range_rad") && m.contains("a number"), "{m}");
        let m = message(&["home_rad=[0.1, 0.2]"]);
        assert!(
            m.contains("home_rad") && m.contains("one value per joint (3)"),
            "{m}"
        );
        let m = message(&["solver=newton"]);
        assert!(m.contains("gradient, least-squares"), "{m}");
        let m = message(&["variation_amplitude=max"]);
        assert!(
            m.contains("variation_amplitude") && m.contains("peak, bounded"),
            "{m}"
        );
        let m = message(&["gradient_scale=mean"]);
        assert!(
            m.contains("gradient_scale") && m.contains("weight_sum, samples"),
            "{m}"
        );
        let m = message(&["targets_x=[0.5, 0.1, 3]"]);
        assert!(m.contains("targets_x"), "{m}");
        let m = message(&["justakey"]);
        assert!(m.contains("KEY=VALUE"), "{m}");
        for m in [message(&["range_rad=nan"]), message(&["ragne_rad=1"])] {
            assert!(!m.contains('\n'), "one line: {m}");
        }
    }

    #[test]
    fn observe_picks_the_lattice_axes() {
        let c = load(Some("fig8-position"), &["observe=[\"x\"]"]).expect("valid");
        let p = c.learner_params();
        assert_eq!(p.observation.axes(), &[0]);
        assert_eq!(p.targets.dims(), 1);
        assert_eq!(p.targets.point_count(), 9, "targets_x alone");
        let c = load(Some("fig8-position"), &[]).expect("valid");
        assert_eq!(c.observe, Some(vec!["x".to_string(), "y".to_string()]));
        assert_eq!(c.input_conditioning, Some(InputConditioning::Raw));
        let c = load(Some("fig7-height"), &[]).expect("valid");
        assert_eq!(c.observe, Some(vec!["y".to_string()]));
        let m = message(&["observe=[\"x\", \"z\"]"]);
        assert!(m.contains("observe") && m.contains("z is always 0"), "{m}");
        let m = message(&["observe=[\"x\", \"x\"]"]);
        assert!(m.contains("observe") && m.contains("distinct"), "{m}");
        let m = load(Some("fig7-height"), &["observe=[\"x\", \"y\"]"])
            .expect_err("height observes one coordinate")
            .to_string();
        assert!(m.contains("one coordinate"), "{m}");
    }

    #[test]
    fn robot_names_are_checked() {
        let m = message(&["robot=puma"]);
        assert!(
            m.contains("robot") && m.contains("planar, humanoid15") && m.contains(".urdf"),
            "{m}"
        );
        let m = message(&["robot=5"]);
        assert!(m.contains("robot") && m.contains("URDF"), "{m}");
        let m = message(&["robot=/nonexistent/arm.urdf"]);
        assert!(
            m.contains("/nonexistent/arm.urdf") && !m.contains('\n'),
            "{m}"
        );
    }

    /// A session is a config: one past the config limit runs, a config as large does not.
    #[test]
    fn a_session_file_past_the_config_limit_is_a_config() {
        let dir = tempfile::tempdir().expect("tempdir");
        let config = load(Some("fig7-height"), &[]).expect("preset");
        let curve: Vec<String> = (0..60_000).map(|t| format!("[{t}, 0.125, 0.25]")).collect();
        let state = format!(
            "[session]\nepoch = 60000\nstream_position = \"0\"\nweights = []\ncurve = [{}]\n",
            curve.join(", ")
        );
        let session = dir.path().join("session.toml");
        std::fs::write(&session, format!("{}\n{state}", config.to_toml())).expect("write");
        let size = std::fs::metadata(&session).expect("size").len();
        assert!(size > CONFIG_FILE_LIMIT_BYTES, "{size} bytes");
        let from_session = ConfigSource {
            file: Some(session),
            ..Default::default()
        };
        assert_eq!(from_session.load().expect("a session is a config"), config);
        let padding = format!("# {}\n", "x".repeat(CONFIG_FILE_LIMIT_BYTES as usize));
        let plain = dir.path().join("plain.toml");
        std::fs::write(&plain, format!("{}{padding}", config.to_toml())).expect("write");
        let m = ConfigSource {
            file: Some(plain),
            ..Default::default()
        }
        .load()
        .expect_err("a config past its limit")
        .to_string();
        assert!(
            m.contains("plain.toml") && m.contains(&CONFIG_FILE_LIMIT_BYTES.to_string()),
            "{m}"
        );
        assert!(!m.contains('\n'), "one line: {m}");
    }

    /// A relative robot file a config names lies beside the config, one given with `--set`
    /// in the current directory; either is named absolutely, and a built-in name stays.
    #[test]
    fn relative_robot_files_are_named_absolutely() {
        let dir = tempfile::tempdir().expect("tempdir");
        let arm4 = std::path::absolute("tests/robots/arm4.urdf").expect("absolute");
        std::fs::copy(&arm4, dir.path().join("arm.urdf")).expect("copy");
        let file = dir.path().join("arm.toml");
        std::fs::write(&file, "robot = \"arm.urdf\"\n").expect("write");
        let from_file = ConfigSource {
            file: Some(file),
            ..Default::default()
        };
        let beside = std::path::absolute(dir.path().join("arm.urdf")).expect("absolute");
        let robot = from_file.load().expect("the file beside the config").robot;
        assert_eq!(Path::new(&robot), beside);
        let set = load(None, &["robot=tests/robots/arm4.urdf"]).expect("valid");
        assert_eq!(Path::new(&set.robot), arm4);
        let built_in = load(None, &["robot=humanoid15"]).expect("valid");
        assert_eq!(built_in.robot, "humanoid15");
        assert!(built_in.to_toml().contains("robot = \"humanoid15\""));
    }

    #[test]
    fn unreadable_file_and_bad_toml() {
        let missing = ConfigSource {
            file: Some("/nonexistent/babble.toml".into()),
            ..Default::default()
        };
        assert!(
            missing
                .load()
                .expect_err("missing")
                .to_string()
                .contains("cannot read")
        );
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("bad.toml");
        std::fs::write(&path, "range_rad = = 2").expect("write");
        let bad = ConfigSource {
            file: Some(path),
            ..Default::default()
        };
        let m = bad.load().expect_err("syntax").to_string();
        assert!(m.contains("not valid TOML") && !m.contains('\n'), "{m}");
        let unknown = ConfigSource {
            preset: Some("fig99".into()),
            ..Default::default()
        };
        assert!(
            unknown
                .load()
                .expect_err("preset")
                .to_string()
                .contains("fig7-height")
        );
    }
}
