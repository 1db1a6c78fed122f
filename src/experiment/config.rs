//! Run configuration: the TOML keys of presets, `--config` files and `--set` overrides, their
//! defaults, their validation, and the engine parameters they resolve to.
//!
//! Defaults that depend on the task:
//! - `height`: targets_y = [-1.0, 1.0, 101] is the height range (the path goes from min to max
//!   in `path_steps` steps; the error is evaluated at `count` evenly spaced heights); targets_x is
//!   unused. home_rad = 0 (the stretched arm, Fig. 5).
//! - `position`: X* is the grid targets_x × targets_y = [-0.4, 0.4, 9] × [0.3, 0.7, 5] (45 points
//!   10 cm apart, in front of the base, at most 0.81 m from it, so every point is reachable
//!   without stretching the 1 m arm to its singular boundary). home_rad is a uniform arc
//!   (q_1 = θ0, q_2..m = β) whose effector lies at the grid's centre (0, 0.5).

use serde::Serialize;

use super::error::ConfigError;
use super::preset;
use crate::engine::{
    Arm, GradientScale, GridAxis, JointLimits, LearnerParams, SensoryNoise, SolverKind, Strategy,
    TargetSet, Task, VariationAmplitude, home,
};

/// One axis of the target grid as written in TOML: [min, max, count].
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Axis(pub f64, pub f64, pub usize);

impl Axis {
    fn grid(self) -> GridAxis {
        GridAxis {
            min: self.0,
            max: self.1,
            count: self.2,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Config {
    pub task: Task,
    pub strategy: Strategy,
    pub solver: SolverKind,
    pub joints: usize,
    pub degree: usize,
    pub range_rad: f64,
    pub variation_amplitude: VariationAmplitude,
    pub variations: usize,
    pub epochs: u64,
    pub learning_rate: f64,
    pub gradient_scale: GradientScale,
    pub waypoints: usize,
    pub steps: usize,
    pub path_steps: usize,
    /// None until resolved: then the task's default home posture.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub home_rad: Option<Vec<f64>>,
    pub targets_x: Axis,
    pub targets_y: Axis,
    pub noise_effector_m: f64,
    pub noise_joint_rad: f64,
    pub seed: u64,
    pub trials: usize,
    pub eval_every: u64,
    /// Segment lengths; None means `joints` equal segments adding up to 1 m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub segments_m: Option<Vec<f64>>,
    /// [min, max] for every joint; None means no limits.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub joint_limits_rad: Option<[f64; 2]>,
}

/// Every key a config may contain, in the order they are documented.
pub const KEYS: &[&str] = &[
    "task",
    "strategy",
    "solver",
    "joints",
    "degree",
    "range_rad",
    "variation_amplitude",
    "variations",
    "epochs",
    "learning_rate",
    "gradient_scale",
    "waypoints",
    "steps",
    "path_steps",
    "home_rad",
    "targets_x",
    "targets_y",
    "noise_effector_m",
    "noise_joint_rad",
    "seed",
    "trials",
    "eval_every",
    "segments_m",
    "joint_limits_rad",
];

impl Config {
    /// The defaults of `task`, before any key is applied.
    pub fn defaults(task: Task) -> Self {
        let (joints, targets_y, epochs, eval_every) = match task {
            Task::Height => (2, Axis(-1.0, 1.0, 101), 10_000, 100),
            Task::Position => (3, Axis(0.3, 0.7, 5), 100_000, 1000),
        };
        Self {
            task,
            strategy: Strategy::Goal,
            solver: SolverKind::Gradient,
            joints,
            degree: 3,
            range_rad: 0.2,
            variation_amplitude: VariationAmplitude::default(),
            variations: 20,
            epochs,
            learning_rate: 0.2,
            gradient_scale: GradientScale::default(),
            waypoints: 15,
            steps: 7,
            path_steps: 25,
            home_rad: None,
            targets_x: Axis(-0.4, 0.4, 9),
            targets_y,
            noise_effector_m: 0.0,
            noise_joint_rad: 0.0,
            seed: 1,
            trials: 1,
            eval_every,
            segments_m: None,
            joint_limits_rad: None,
        }
    }

    /// Builds a config from a table of keys: task defaults first (the task key picks them),
    /// then every key applied and checked, then the whole validated and resolved.
    pub fn from_table(table: &toml::Table) -> Result<Self, ConfigError> {
        let task = match table.get("task") {
            Some(v) => parse_enum(
                "task",
                v,
                &[("height", Task::Height), ("position", Task::Position)],
            )?,
            None => Task::Height,
        };
        let mut config = Self::defaults(task);
        for (key, value) in table {
            config.apply(key, value)?;
        }
        config.validate()?;
        config.resolve();
        Ok(config)
    }

    fn apply(&mut self, key: &str, v: &toml::Value) -> Result<(), ConfigError> {
        match key {
            "task" => {} // chosen first, in from_table
            "strategy" => {
                self.strategy = parse_enum(
                    key,
                    v,
                    &[
                        ("goal", Strategy::Goal),
                        ("motor", Strategy::Motor),
                        ("direct", Strategy::Direct),
                    ],
                )?
            }
            "solver" => {
                self.solver = parse_enum(
                    key,
                    v,
                    &[
                        ("gradient", SolverKind::Gradient),
                        ("least-squares", SolverKind::LeastSquares),
                    ],
                )?
            }
            "joints" => self.joints = parse_count(key, v, 1, 1000)?,
            "degree" => self.degree = parse_count(key, v, 1, 20)?,
            "range_rad" => self.range_rad = parse_number(key, v)?,
            "variation_amplitude" => {
                self.variation_amplitude = parse_enum(
                    key,
                    v,
                    &[
                        ("peak", VariationAmplitude::Peak),
                        ("bounded", VariationAmplitude::Bounded),
                    ],
                )?
            }
            "gradient_scale" => {
                self.gradient_scale = parse_enum(
                    key,
                    v,
                    &[
                        ("weight_sum", GradientScale::WeightSum),
                        ("samples", GradientScale::Samples),
                    ],
                )?
            }
            "variations" => self.variations = parse_count(key, v, 1, 10_000)?,
            "epochs" => self.epochs = parse_count(key, v, 1, 1_000_000_000)? as u64,
            "learning_rate" => self.learning_rate = parse_number(key, v)?,
            "waypoints" => self.waypoints = parse_count(key, v, 2, 100_000)?,
            "steps" => self.steps = parse_count(key, v, 1, 100_000)?,
            "path_steps" => self.path_steps = parse_count(key, v, 2, 100_000)?,
            "home_rad" => self.home_rad = Some(parse_list(key, v)?),
            "targets_x" => self.targets_x = parse_axis(key, v)?,
            "targets_y" => self.targets_y = parse_axis(key, v)?,
            "noise_effector_m" => self.noise_effector_m = parse_number(key, v)?,
            "noise_joint_rad" => self.noise_joint_rad = parse_number(key, v)?,
            "seed" => self.seed = parse_count(key, v, 0, i64::MAX as usize)? as u64,
            "trials" => self.trials = parse_count(key, v, 1, 100_000)?,
            "eval_every" => self.eval_every = parse_count(key, v, 1, 1_000_000_000)? as u64,
            "segments_m" => self.segments_m = Some(parse_list(key, v)?),
            "joint_limits_rad" => {
                let list = parse_list(key, v)?;
                let [lo, hi] = list[..] else {
                    return Err(ConfigError::range(
                        key,
                        format!("expected [min, max], got {} numbers", list.len()),
                    ));
                };
                self.joint_limits_rad = Some([lo, hi]);
            }
            _ => {
                return Err(ConfigError::UnknownKey {
                    key: key.to_string(),
                    allowed: KEYS.join(", "),
                });
            }
        }
        Ok(())
    }

    /// Checks what single keys cannot: finiteness, ranges and lengths that depend on `joints`.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let non_negative = |key: &str, x: f64| {
            if x.is_finite() && x >= 0.0 {
                Ok(())
            } else {
                Err(ConfigError::range(
                    key,
                    format!("must be a finite number ≥ 0, got {x}"),
                ))
            }
        };
        non_negative("range_rad", self.range_rad)?;
        non_negative("noise_effector_m", self.noise_effector_m)?;
        non_negative("noise_joint_rad", self.noise_joint_rad)?;
        if !(self.learning_rate.is_finite() && self.learning_rate > 0.0) {
            return Err(ConfigError::range(
                "learning_rate",
                format!("must be a finite number > 0, got {}", self.learning_rate),
            ));
        }
        if let Some(home) = &self.home_rad {
            check_joint_list("home_rad", home, self.joints, |_| true)?;
        }
        if let Some(segments) = &self.segments_m {
            check_joint_list("segments_m", segments, self.joints, |s| s > 0.0)?;
        }
        if let Some([lo, hi]) = self.joint_limits_rad
            && !(lo.is_finite() && hi.is_finite() && lo < hi)
        {
            return Err(ConfigError::range(
                "joint_limits_rad",
                format!("needs finite min < max, got [{lo}, {hi}]"),
            ));
        }
        match self.task {
            Task::Height => check_axis("targets_y", self.targets_y)?,
            Task::Position => {
                check_axis("targets_x", self.targets_x)?;
                check_axis("targets_y", self.targets_y)?;
            }
        }
        Ok(())
    }

    /// Fills in the defaults that depend on other keys (the home posture, when unset).
    pub fn resolve(&mut self) {
        if self.home_rad.is_none() {
            let centre = [
                0.5 * (self.targets_x.0 + self.targets_x.1),
                0.5 * (self.targets_y.0 + self.targets_y.1),
            ];
            self.home_rad = Some(home::default_home(self.task, &self.arm(), centre));
        }
    }

    pub fn arm(&self) -> Arm {
        let arm = match &self.segments_m {
            Some(segments) => Arm::with_segments(segments.clone()),
            None => Arm::uniform(self.joints, 1.0),
        };
        arm.with_limits(
            self.joint_limits_rad
                .map(|[min_rad, max_rad]| JointLimits { min_rad, max_rad }),
        )
    }

    pub fn targets(&self) -> TargetSet {
        match self.task {
            Task::Height => TargetSet::Height {
                range: self.targets_y.grid(),
                path_steps: self.path_steps,
            },
            Task::Position => TargetSet::Grid {
                x: self.targets_x.grid(),
                y: self.targets_y.grid(),
                waypoints: self.waypoints,
                steps: self.steps,
            },
        }
    }

    /// The engine's view of this config.
    pub fn learner_params(&self) -> LearnerParams {
        let arm = self.arm();
        let home_rad = self
            .home_rad
            .clone()
            .unwrap_or_else(|| vec![0.0; arm.joints()]);
        LearnerParams {
            task: self.task,
            strategy: self.strategy,
            solver: self.solver,
            degree: self.degree,
            targets: self.targets(),
            home_rad,
            range_rad: self.range_rad,
            variation_amplitude: self.variation_amplitude,
            variations: self.variations,
            learning_rate: self.learning_rate,
            gradient_scale: self.gradient_scale,
            noise: SensoryNoise {
                effector_m: self.noise_effector_m,
                joint_rad: self.noise_joint_rad,
            },
            arm,
        }
    }

    /// The fully resolved config as TOML, every key written out.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_else(|e| format!("# could not write the config: {e}\n"))
    }
}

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

    /// The keys as written: the preset's or file's, with the `--set`s applied, not yet checked.
    pub fn table(&self) -> Result<toml::Table, ConfigError> {
        let mut table = self.base_table()?;
        for assignment in &self.overrides {
            let (key, value) = parse_override(assignment)?;
            table.insert(key, value);
        }
        Ok(table)
    }

    fn base_table(&self) -> Result<toml::Table, ConfigError> {
        if let Some(name) = &self.preset {
            let preset = preset::find(name)?;
            return parse_toml(preset.toml, &format!("preset `{name}`"));
        }
        if let Some(path) = &self.file {
            let text = std::fs::read_to_string(path).map_err(|source| ConfigError::Unreadable {
                path: path.clone(),
                source,
            })?;
            return parse_toml(&text, &path.display().to_string());
        }
        Ok(toml::Table::new())
    }
}

fn parse_toml(text: &str, origin: &str) -> Result<toml::Table, ConfigError> {
    text.parse::<toml::Table>()
        .map_err(|e| ConfigError::Syntax {
            origin: origin.to_string(),
            message: e.message().replace('\n', " "),
        })
}

/// `KEY=VALUE`, VALUE read as a TOML value (`0.2`, `[0.1, 0.2]`, `"goal"`), or as a plain string
/// when it is not one (`task=position`).
pub fn parse_override(assignment: &str) -> Result<(String, toml::Value), ConfigError> {
    let Some((key, raw)) = assignment.split_once('=') else {
        return Err(ConfigError::BadOverride(assignment.to_string()));
    };
    let key = key.trim();
    if key.is_empty() {
        return Err(ConfigError::BadOverride(assignment.to_string()));
    }
    let raw = raw.trim();
    let value = match format!("value = {raw}").parse::<toml::Table>() {
        Ok(mut t) => t
            .remove("value")
            .unwrap_or_else(|| toml::Value::String(raw.to_string())),
        Err(_) => toml::Value::String(raw.to_string()),
    };
    Ok((key.to_string(), value))
}

fn describe(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => format!("the string \"{s}\""),
        toml::Value::Integer(i) => format!("the integer {i}"),
        toml::Value::Float(f) => format!("the number {f}"),
        toml::Value::Boolean(b) => format!("{b}"),
        toml::Value::Datetime(d) => format!("the date {d}"),
        toml::Value::Array(a) => format!("a list of {} items", a.len()),
        toml::Value::Table(_) => "a table".to_string(),
    }
}

fn wrong(key: &str, expected: &'static str, v: &toml::Value) -> ConfigError {
    ConfigError::WrongType {
        key: key.to_string(),
        expected,
        got: describe(v),
    }
}

fn parse_enum<T: Copy>(
    key: &str,
    v: &toml::Value,
    choices: &[(&str, T)],
) -> Result<T, ConfigError> {
    let names = || {
        choices
            .iter()
            .map(|(n, _)| *n)
            .collect::<Vec<_>>()
            .join(", ")
    };
    let toml::Value::String(s) = v else {
        return Err(ConfigError::range(
            key,
            format!("expected one of {}, got {}", names(), describe(v)),
        ));
    };
    choices
        .iter()
        .find(|(n, _)| n == s)
        .map(|(_, t)| *t)
        .ok_or_else(|| ConfigError::range(key, format!("expected one of {}, got \"{s}\"", names())))
}

fn parse_count(key: &str, v: &toml::Value, min: usize, max: usize) -> Result<usize, ConfigError> {
    let toml::Value::Integer(i) = v else {
        return Err(wrong(key, "a whole number", v));
    };
    if *i < min as i64 || *i > max as i64 {
        return Err(ConfigError::range(
            key,
            format!("must be between {min} and {max}, got {i}"),
        ));
    }
    Ok(*i as usize)
}

fn parse_number(key: &str, v: &toml::Value) -> Result<f64, ConfigError> {
    match v {
        toml::Value::Float(f) => Ok(*f),
        toml::Value::Integer(i) => Ok(*i as f64),
        _ => Err(wrong(key, "a number", v)),
    }
}

fn parse_list(key: &str, v: &toml::Value) -> Result<Vec<f64>, ConfigError> {
    let toml::Value::Array(items) = v else {
        return Err(wrong(key, "a list of numbers", v));
    };
    items.iter().map(|item| parse_number(key, item)).collect()
}

fn parse_axis(key: &str, v: &toml::Value) -> Result<Axis, ConfigError> {
    let toml::Value::Array(items) = v else {
        return Err(wrong(key, "[min, max, count]", v));
    };
    let [min, max, count] = &items[..] else {
        return Err(ConfigError::range(
            key,
            format!("expected [min, max, count], got {} items", items.len()),
        ));
    };
    Ok(Axis(
        parse_number(key, min)?,
        parse_number(key, max)?,
        parse_count(key, count, 2, 10_000)?,
    ))
}

fn check_joint_list(
    key: &str,
    list: &[f64],
    joints: usize,
    ok: impl Fn(f64) -> bool,
) -> Result<(), ConfigError> {
    if list.len() != joints {
        return Err(ConfigError::range(
            key,
            format!("needs one value per joint ({joints}), got {}", list.len()),
        ));
    }
    if let Some(bad) = list.iter().find(|x| !x.is_finite() || !ok(**x)) {
        return Err(ConfigError::range(
            key,
            format!("contains {bad}, which is not allowed"),
        ));
    }
    Ok(())
}

fn check_axis(key: &str, axis: Axis) -> Result<(), ConfigError> {
    let Axis(min, max, _) = axis;
    if !(min.is_finite() && max.is_finite() && min < max) {
        return Err(ConfigError::range(
            key,
            format!("needs finite min < max, got [{min}, {max}]"),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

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
        assert_eq!(fig7.range_rad, 0.2);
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
            (0.5, 5, Strategy::Motor)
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

    #[test]
    fn resolved_toml_round_trips() {
        let c = load(Some("fig8-position"), &["joints=4"]).expect("valid");
        let table: toml::Table = c.to_toml().parse().expect("valid TOML");
        for key in KEYS
            .iter()
            .filter(|k| !matches!(**k, "segments_m" | "joint_limits_rad"))
        {
            assert!(table.contains_key(*key), "resolved config lists `{key}`");
        }
        assert_eq!(Config::from_table(&table).expect("reloads"), c);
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
