//! Run configuration: the TOML keys of presets, `--config` files and `--set` overrides, their
//! defaults, their validation, and the engine parameters they resolve to.
//!
//! `Config::defaults` holds the defaults; `keys::SPECS` states every key's default, range and
//! meaning, and its tests hold the two together. Why the position task's X* and home posture
//! are what they are: 45 targets 10 cm apart, at most 0.81 m from the base, so none needs the
//! 1 m arm stretched to its singular boundary, and a uniform arc whose effector lies at their
//! centre.

use std::collections::BTreeMap;
use std::sync::Arc;

use serde::Serialize;

use super::budget::Sizes;
use super::error::{ConfigError, one_line};
use super::keys;
use super::preset;
use super::robot_keys;
use crate::engine::learn::model::features::term_count;
use crate::engine::robot::home;
use crate::engine::text_file::read_text_file;
use crate::engine::{
    Arm, EngineKind, GradientScale, GridAxis, InputConditioning, JointLimits, LearnerParams,
    Observation, Robot, SensoryNoise, SolverKind, Strategy, TargetSet, Task, TreeRobot,
    VariationAmplitude,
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
    /// `planar`, a built-in robot's name, or a path to a URDF file.
    pub robot: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub effector_link: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub effector_point: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub active_joints: Option<Vec<String>>,
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub frozen_joints: BTreeMap<String, f64>,
    pub normalise_joints: bool,
    pub task: Task,
    /// The effector coordinates the task controls; None until resolved.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub observe: Option<Vec<String>>,
    pub strategy: Strategy,
    pub solver: SolverKind,
    pub joints: usize,
    pub degree: usize,
    /// None until resolved: raw for planar arms, conditioned on X* for tree robots.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub input_conditioning: Option<InputConditioning>,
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
    pub targets_z: Axis,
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
    /// The code the epochs run on.
    pub engine: EngineKind,
    /// The tree robot `robot` names, loaded once when the config is read.
    #[serde(skip)]
    pub loaded_robot: Option<Arc<TreeRobot>>,
}

/// The keys of the target lattice's axes, by coordinate.
const TARGET_KEYS: [&str; 3] = ["targets_x", "targets_y", "targets_z"];

pub use super::keys::KEYS;

impl Config {
    /// The defaults of `task`, before any key is applied.
    pub fn defaults(task: Task) -> Self {
        let (joints, targets_y, epochs, eval_every) = match task {
            Task::Height => (2, Axis(-1.0, 1.0, 101), 10_000, 100),
            Task::Position => (3, Axis(0.3, 0.7, 5), 100_000, 1000),
        };
        Self {
            robot: robot_keys::PLANAR.to_string(),
            effector_link: None,
            effector_point: None,
            active_joints: None,
            frozen_joints: BTreeMap::new(),
            normalise_joints: true,
            task,
            observe: None,
            strategy: Strategy::Goal,
            solver: SolverKind::Gradient,
            joints,
            degree: 3,
            input_conditioning: None,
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
            targets_z: Axis(-0.1, 0.1, 5),
            noise_effector_m: 0.0,
            noise_joint_rad: 0.0,
            seed: 1,
            trials: 1,
            eval_every,
            segments_m: None,
            joint_limits_rad: None,
            engine: EngineKind::default(),
            loaded_robot: None,
        }
    }

    /// Builds a config from a table of keys: task defaults first (the task key picks them),
    /// then the robot's keys and the robot's defaults, then every other key applied and
    /// checked, then the whole validated and resolved.
    pub fn from_table(table: &toml::Table) -> Result<Self, ConfigError> {
        let robot = match table.get("robot") {
            Some(toml::Value::String(name)) => name.clone(),
            Some(v) => return Err(wrong("robot", "a robot name or a path to a URDF file", v)),
            None => robot_keys::PLANAR.to_string(),
        };
        let planar = robot == robot_keys::PLANAR;
        let task = match table.get("task") {
            Some(v) => parse_enum(
                "task",
                v,
                &[("height", Task::Height), ("position", Task::Position)],
            )?,
            None if planar => Task::Height,
            None => Task::Position,
        };
        let mut config = Self::defaults(task);
        config.robot = robot;
        for key in robot_keys::KEYS {
            if let Some(value) = table.get(*key) {
                config.apply(key, value)?;
            }
        }
        if !planar {
            let loaded = robot_keys::load(&config)?;
            robot_keys::apply_defaults(&mut config, &loaded)?;
            if table.contains_key("joints") {
                return Err(ConfigError::range(
                    "joints",
                    format!(
                        "is set by the robot `{}` ({} active joints); choose them with active_joints",
                        config.robot,
                        loaded.tree.joints()
                    ),
                ));
            }
            if table.contains_key("segments_m") || table.contains_key("joint_limits_rad") {
                return Err(ConfigError::range(
                    "robot",
                    "segments_m and joint_limits_rad describe the planar arm; a tree robot's \
                     links and limits come from its URDF",
                ));
            }
            config.joints = loaded.tree.joints();
            config.loaded_robot = Some(Arc::new(loaded));
        }
        for (key, value) in table {
            if !robot_keys::KEYS.contains(&key.as_str()) {
                config.apply(key, value)?;
            }
        }
        config.validate()?;
        config.resolve();
        Ok(config)
    }

    /// A config from TOML text; `origin` names the text in a syntax error (a path, a preset).
    pub fn from_toml(text: &str, origin: &str) -> Result<Self, ConfigError> {
        Self::from_table(&parse_toml(text, origin)?)
    }

    /// Applies one key. The robot's keys (`robot_keys::KEYS`) only reach here before the robot
    /// is loaded.
    pub(crate) fn apply(&mut self, key: &str, v: &toml::Value) -> Result<(), ConfigError> {
        match key {
            "task" => {}  // chosen first, in from_table
            "robot" => {} // chosen first, in from_table
            "effector_link" => self.effector_link = Some(parse_string(key, v)?),
            "effector_point" => {
                let list = parse_list(key, v)?;
                let [x, y, z] = list[..] else {
                    return Err(ConfigError::range(
                        key,
                        format!("expected [x, y, z] in metres, got {} numbers", list.len()),
                    ));
                };
                self.effector_point = Some([x, y, z]);
            }
            "active_joints" => self.active_joints = Some(parse_strings(key, v)?),
            "frozen_joints" => {
                let toml::Value::Table(t) = v else {
                    return Err(wrong(key, "a table { joint = value }", v));
                };
                self.frozen_joints = t
                    .iter()
                    .map(|(name, value)| Ok((name.clone(), parse_number(key, value)?)))
                    .collect::<Result<_, ConfigError>>()?;
            }
            "normalise_joints" => {
                let toml::Value::Boolean(b) = v else {
                    return Err(wrong(key, "true or false", v));
                };
                self.normalise_joints = *b;
            }
            "observe" => self.observe = Some(parse_strings(key, v)?),
            "input_conditioning" => {
                self.input_conditioning = Some(parse_enum(
                    key,
                    v,
                    &[
                        ("raw", InputConditioning::Raw),
                        ("targets", InputConditioning::Targets),
                    ],
                )?)
            }
            "targets_z" => self.targets_z = parse_axis(key, v)?,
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
            "joints" => self.joints = parse_count(key, v)? as usize,
            "degree" => self.degree = parse_count(key, v)? as usize,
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
            "variations" => self.variations = parse_count(key, v)? as usize,
            "engine" => {
                self.engine = parse_enum(
                    key,
                    v,
                    &[
                        ("lanes", EngineKind::Lanes),
                        ("reference", EngineKind::Reference),
                    ],
                )?
            }
            "epochs" => self.epochs = parse_count(key, v)?,
            "learning_rate" => self.learning_rate = parse_number(key, v)?,
            "waypoints" => self.waypoints = parse_count(key, v)? as usize,
            "steps" => self.steps = parse_count(key, v)? as usize,
            "path_steps" => self.path_steps = parse_count(key, v)? as usize,
            "home_rad" => self.home_rad = Some(parse_list(key, v)?),
            "targets_x" => self.targets_x = parse_axis(key, v)?,
            "targets_y" => self.targets_y = parse_axis(key, v)?,
            "noise_effector_m" => self.noise_effector_m = parse_number(key, v)?,
            "noise_joint_rad" => self.noise_joint_rad = parse_number(key, v)?,
            "seed" => self.seed = parse_count(key, v)?,
            "trials" => self.trials = parse_count(key, v)? as usize,
            "eval_every" => self.eval_every = parse_count(key, v)?,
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
            _ => return Err(ConfigError::unknown_key(key, KEYS)),
        }
        Ok(())
    }

    /// Checks what single keys cannot: finiteness, ranges and lengths that depend on `joints`.
    pub fn validate(&self) -> Result<(), ConfigError> {
        for (key, x) in [
            ("range_rad", self.range_rad),
            ("learning_rate", self.learning_rate),
            ("noise_effector_m", self.noise_effector_m),
            ("noise_joint_rad", self.noise_joint_rad),
        ] {
            check_number(key, x)?;
        }
        // Checked for the planar arm too, which ignores them: a config holding NaN is not one
        // that could be written out and read back equal.
        if let Some((joint, value)) = self.frozen_joints.iter().find(|(_, v)| !v.is_finite()) {
            return Err(ConfigError::range(
                "frozen_joints",
                format!("joint {joint:?} is frozen at {value}; values must be finite"),
            ));
        }
        if let Some(point) = self.effector_point
            && point.iter().any(|x| !x.is_finite())
        {
            return Err(ConfigError::range(
                "effector_point",
                format!("needs finite x, y, z, got {point:?}"),
            ));
        }
        if let Some(home) = &self.home_rad {
            check_joint_list("home_rad", home, self.joints, |_| true)?;
        }
        if let Some(segments) = &self.segments_m {
            check_joint_list("segments_m", segments, self.joints, |s| s > 0.0)?;
        }
        // The span too must be finite: motor babbling draws from it.
        if let Some([lo, hi]) = self.joint_limits_rad
            && !(lo.is_finite() && hi.is_finite() && lo < hi && (hi - lo).is_finite())
        {
            return Err(ConfigError::range(
                "joint_limits_rad",
                format!("needs finite min < max with a finite span max − min, got [{lo}, {hi}]"),
            ));
        }
        let observation = self.observation()?;
        if self.loaded_robot.is_none() && observation.axes().contains(&2) {
            return Err(ConfigError::range(
                "observe",
                "the planar arm moves in x and y (z is always 0); observe x and/or y",
            ));
        }
        if self.task == Task::Height && observation.dims() != 1 {
            return Err(ConfigError::range(
                "observe",
                format!(
                    "the height task observes one coordinate, got {}",
                    observation.dims()
                ),
            ));
        }
        // Every axis, used or not: a value the task ignores is still checked, so a typo in it
        // is not silently carried into a config that another task would use.
        for (axis, key) in TARGET_KEYS.iter().enumerate() {
            check_axis(key, self.target_axis(axis))?;
        }
        self.sizes(observation).check()
    }

    /// A rough cost of one trial, for sharing trials out between machines: samples over the
    /// run times a sample's work, which grows with the joints (forward kinematics, the
    /// perturbation) and with features × joints (the model). The weights follow `babble
    /// bench`'s times per sample: a joint's kinematics cost about as much as ten features.
    pub fn trial_cost(&self) -> f64 {
        let Ok(observation) = self.observation() else {
            return 0.0;
        };
        let s = self.sizes(observation);
        let samples = (s.variations * (s.path_len + 1)) as f64 * s.epochs as f64;
        samples * (s.joints as f64 * (s.features as f64 + 10.0) + 20.0)
    }

    /// What this config asks to allocate, for the budgets (before any of it is).
    fn sizes(&self, observation: Observation) -> Sizes {
        let path_len = match self.task {
            Task::Height => self.path_steps as u128,
            Task::Position => (self.waypoints as u128 - 1) * self.steps as u128 + 1,
        };
        let target_points = match self.task {
            Task::Height => self.target_axis(observation.axes()[0]).2 as u128,
            Task::Position => observation
                .axes()
                .iter()
                .map(|&a| self.target_axis(a).2 as u128)
                .product(),
        };
        let joints = match &self.loaded_robot {
            Some(tree) => tree.tree.joints(),
            None => self.joints,
        };
        Sizes {
            variations: self.variations as u128,
            path_len,
            inputs: observation.dims() as u128,
            joints: joints as u128,
            target_points,
            features: term_count(observation.dims(), self.degree) as u128,
            epochs: u128::from(self.epochs),
            eval_every: u128::from(self.eval_every.max(1)),
            trials: self.trials as u128,
        }
    }

    /// Which effector coordinates the task controls: `observe`, or the default for the task and
    /// robot (planar: y for height, x and y for position; in 3-D: z for height, x, y, z).
    pub fn observation(&self) -> Result<Observation, ConfigError> {
        match &self.observe {
            Some(names) => Observation::from_names(names).ok_or_else(|| {
                ConfigError::range(
                    "observe",
                    format!(
                        "expected 1 to 3 distinct names out of \"x\", \"y\", \"z\", got {names:?}"
                    ),
                )
            }),
            None => Ok(match (self.task, self.loaded_robot.is_some()) {
                (Task::Height, false) => Observation::PLANAR_HEIGHT,
                (Task::Position, false) => Observation::PLANAR_POSITION,
                (Task::Height, true) => Observation::SPATIAL_HEIGHT,
                (Task::Position, true) => Observation::SPATIAL,
            }),
        }
    }

    /// The `targets_x`, `targets_y` or `targets_z` axis.
    fn target_axis(&self, axis: usize) -> Axis {
        match axis {
            0 => self.targets_x,
            1 => self.targets_y,
            _ => self.targets_z,
        }
    }

    /// Fills in the defaults that depend on other keys (the home posture, the observed
    /// coordinates and the conditioning, when unset).
    pub fn resolve(&mut self) {
        if self.observe.is_none()
            && let Ok(observation) = self.observation()
        {
            self.observe = Some(observation.names().iter().map(|n| n.to_string()).collect());
        }
        if self.input_conditioning.is_none() {
            self.input_conditioning = Some(match self.loaded_robot {
                Some(_) => InputConditioning::Targets,
                None => InputConditioning::Raw,
            });
        }
        if self.home_rad.is_none() {
            let centre = [
                0.5 * (self.targets_x.0 + self.targets_x.1),
                0.5 * (self.targets_y.0 + self.targets_y.1),
            ];
            self.home_rad = Some(home::default_home(self.task, &self.arm(), centre));
        }
    }

    /// The robot the learner drives.
    pub fn robot(&self) -> Robot {
        match &self.loaded_robot {
            Some(tree) => Robot::Tree(tree.clone()),
            None => Robot::Planar(self.arm()),
        }
    }

    /// The planar arm of the keys `joints`, `segments_m` and `joint_limits_rad`.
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

    /// X*: the height range or the lattice on the observed coordinates.
    pub fn targets(&self) -> TargetSet {
        let observation = self.observation().unwrap_or(Observation::PLANAR_HEIGHT);
        match self.task {
            Task::Height => TargetSet::Height {
                range: self.target_axis(observation.axes()[0]).grid(),
                path_steps: self.path_steps,
            },
            Task::Position => TargetSet::Lattice {
                axes: observation
                    .axes()
                    .iter()
                    .map(|&a| self.target_axis(a).grid())
                    .collect(),
                waypoints: self.waypoints,
                steps: self.steps,
            },
        }
    }

    /// The engine's view of this config.
    pub fn learner_params(&self) -> LearnerParams {
        let robot = self.robot();
        let home_rad = self
            .home_rad
            .clone()
            .unwrap_or_else(|| vec![0.0; robot.joints()]);
        let home = match &self.loaded_robot {
            Some(tree) => tree.space.to_learner(&home_rad),
            None => home_rad,
        };
        LearnerParams {
            task: self.task,
            observation: self.observation().unwrap_or(Observation::PLANAR_HEIGHT),
            strategy: self.strategy,
            solver: self.solver,
            degree: self.degree,
            conditioning: self.input_conditioning.unwrap_or_default(),
            targets: self.targets(),
            home,
            range_rad: self.range_rad,
            variation_amplitude: self.variation_amplitude,
            variations: self.variations,
            learning_rate: self.learning_rate,
            gradient_scale: self.gradient_scale,
            noise: SensoryNoise {
                effector_m: self.noise_effector_m,
                joint_rad: self.noise_joint_rad,
            },
            engine: self.engine,
            robot,
        }
    }

    /// The fully resolved config as TOML, every key written out, so that it loads back equal.
    ///
    /// A planar arm's config leaves out the keys of tree robots (`robot`, `normalise_joints`,
    /// `targets_z`) and `observe` and `input_conditioning` where they hold their defaults, so
    /// it reads as it did before robots were keys and earlier results stay comparable by their
    /// config. A tree robot's leaves out `joints`, which its robot sets. Either leaves out
    /// `engine` where it is the default `lanes`, for the same reason.
    pub fn to_toml(&self) -> String {
        let mut table = match toml::Table::try_from(self) {
            Ok(table) => table,
            Err(e) => return format!("# could not write the config: {e}\n"),
        };
        if self.engine.is_lanes() {
            table.remove("engine");
        }
        if self.loaded_robot.is_some() {
            table.remove("joints");
        } else {
            let defaults = Self::defaults(self.task);
            table.remove("robot");
            if self.normalise_joints == defaults.normalise_joints {
                table.remove("normalise_joints");
            }
            if self.targets_z == defaults.targets_z {
                table.remove("targets_z");
            }
            let planar_default = Self {
                observe: None,
                ..self.clone()
            };
            if self.observation().ok() == planar_default.observation().ok() {
                table.remove("observe");
            }
            if self.input_conditioning.unwrap_or_default() == InputConditioning::Raw {
                table.remove("input_conditioning");
            }
        }
        toml::to_string(&table).unwrap_or_else(|e| format!("# could not write the config: {e}\n"))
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
            let text = read_text_file(path, CONFIG_FILE_LIMIT_BYTES, "config")?;
            let mut table = parse_toml(&text, &path.display().to_string())?;
            // A session file holds its learner's state beside the config; the config alone
            // runs from the start.
            table.remove(super::session::TABLE);
            return Ok(table);
        }
        Ok(toml::Table::new())
    }
}

/// The largest config file read: configs are a few hundred bytes, so this only stops a wrong
/// path (a log, a device) from being read into memory.
pub const CONFIG_FILE_LIMIT_BYTES: u64 = 1 << 20;

fn parse_toml(text: &str, origin: &str) -> Result<toml::Table, ConfigError> {
    text.parse::<toml::Table>()
        .map_err(|e| ConfigError::Syntax {
            origin: one_line(origin),
            message: one_line(&e.message().replace('\n', " ")),
        })
}

/// `KEY=VALUE`, VALUE read as a TOML value (`0.2`, `[0.1, 0.2]`, `"goal"`), or as a plain string
/// when it is not one (`task=position`).
pub fn parse_override(assignment: &str) -> Result<(String, toml::Value), ConfigError> {
    let Some((key, raw)) = assignment.split_once('=') else {
        return Err(ConfigError::BadOverride(one_line(assignment)));
    };
    let key = key.trim();
    if key.is_empty() {
        return Err(ConfigError::BadOverride(one_line(assignment)));
    }
    let raw = raw.trim();
    // A whole number TOML cannot hold would otherwise read as a string of digits.
    let digits = raw.strip_prefix(['-', '+']).unwrap_or(raw);
    if !digits.is_empty()
        && digits.bytes().all(|b| b.is_ascii_digit())
        && raw.parse::<i64>().is_err()
    {
        return Err(ConfigError::range(
            key,
            format!("{raw} is too large; whole numbers go up to {}", i64::MAX),
        ));
    }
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
        got: one_line(&describe(v)),
    }
}

/// One of the key's choices (from its spec) mapped through `values`; a name the spec does not
/// list is refused even if `values` has it, so the spec is what decides.
fn parse_enum<T: Copy>(key: &str, v: &toml::Value, values: &[(&str, T)]) -> Result<T, ConfigError> {
    let choices = keys::find(key)
        .and_then(|spec| spec.choices())
        .unwrap_or(&[]);
    let expected = || format!("expected one of {}", choices.join(", "));
    let toml::Value::String(s) = v else {
        return Err(ConfigError::range(
            key,
            format!("{}, got {}", expected(), describe(v)),
        ));
    };
    let listed = choices.contains(&s.as_str());
    values
        .iter()
        .find(|(n, _)| listed && n == s)
        .map(|(_, t)| *t)
        .ok_or_else(|| ConfigError::range(key, format!("{}, got \"{s}\"", expected())))
}

/// A whole number within the range the key's spec gives (a count's, or an axis's count).
fn parse_count(key: &str, v: &toml::Value) -> Result<u64, ConfigError> {
    let toml::Value::Integer(i) = v else {
        return Err(wrong(key, "a whole number", v));
    };
    let Some((min, max)) = keys::find(key).and_then(|spec| spec.count_range()) else {
        return Err(ConfigError::range(key, "takes no whole number"));
    };
    match u64::try_from(*i) {
        Ok(n) if (min..=max).contains(&n) => Ok(n),
        _ => Err(ConfigError::range(
            key,
            format!("must be between {min} and {max}, got {i}"),
        )),
    }
}

fn parse_number(key: &str, v: &toml::Value) -> Result<f64, ConfigError> {
    match v {
        toml::Value::Float(f) => Ok(*f),
        toml::Value::Integer(i) => Ok(*i as f64),
        _ => Err(wrong(key, "a number", v)),
    }
}

fn parse_string(key: &str, v: &toml::Value) -> Result<String, ConfigError> {
    match v {
        toml::Value::String(s) => Ok(s.clone()),
        _ => Err(wrong(key, "a string", v)),
    }
}

fn parse_strings(key: &str, v: &toml::Value) -> Result<Vec<String>, ConfigError> {
    let toml::Value::Array(items) = v else {
        return Err(wrong(key, "a list of names", v));
    };
    items.iter().map(|item| parse_string(key, item)).collect()
}

pub(crate) fn parse_list(key: &str, v: &toml::Value) -> Result<Vec<f64>, ConfigError> {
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
        parse_count(key, count)? as usize,
    ))
}

/// A number within the bound its key's spec gives.
fn check_number(key: &str, x: f64) -> Result<(), ConfigError> {
    let Some(lower) = keys::find(key).and_then(|spec| spec.lower()) else {
        return Err(ConfigError::range(key, "takes no number"));
    };
    if lower.admits(x) {
        Ok(())
    } else {
        Err(ConfigError::range(
            key,
            format!("must be a finite number {}, got {x}", lower.bound()),
        ))
    }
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
    if !(min.is_finite() && max.is_finite() && min < max && (max - min).is_finite()) {
        return Err(ConfigError::range(
            key,
            format!("needs finite min < max with a finite span max − min, got [{min}, {max}]"),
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
            )
        }) {
            assert!(table.contains_key(*key), "resolved config lists `{key}`");
        }
        assert_eq!(Config::from_table(&table).expect("reloads"), c);
    }

    /// Found by the fuzz properties: a tree robot's written config named `joints`, which its
    /// robot sets, so it did not load again; a planar one dropped tree-robot keys it had set.
    #[test]
    fn written_configs_load_back_equal_for_every_robot() {
        for (preset, sets) in [
            ("fig10-humanoid", &[][..]),
            (
                "fig10-humanoid",
                &["task=height", "normalise_joints=false"][..],
            ),
            (
                "fig7-height",
                &["normalise_joints=false", "targets_z=[0, 1, 3]"][..],
            ),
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
