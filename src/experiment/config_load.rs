//! A config from a table of keys: the order keys are applied in, each key's parsing
//! (`Config::apply`, where a new key is read), and the defaults that depend on other keys.

use super::config::{Config, KEYS, PLANAR};
use super::error::ConfigError;
use super::learning::{
    InverseModel, Learning, ONLINE_LEARNING_RATE, ONLINE_POLYNOMIAL_LEARNING_RATE,
};
use super::online_stop::StopRule;
use super::robot_cache::RobotCache;
use super::robot_keys;
use super::toml_values::{
    parse_axis, parse_count, parse_enum, parse_list, parse_number, parse_string, parse_strings,
    parse_toml, wrong,
};
use crate::engine::learn::online::goal_selection::GoalSelection;
use crate::engine::robot::home;
use crate::engine::{
    EngineKind, GradientScale, InputConditioning, RangeUnit, SolverKind, Strategy, Task,
    VariationAmplitude, Weighting,
};

impl Config {
    /// Builds a config from a table of keys: task defaults first (the task key picks them),
    /// then the robot's keys and the robot's defaults, then every other key applied and
    /// checked, then the whole validated and resolved.
    pub fn from_table(table: &toml::Table) -> Result<Self, ConfigError> {
        Self::from_table_sharing(table, &mut RobotCache::default())
    }

    /// [`from_table`](Self::from_table), taking the robot from `robots` if a config built
    /// with it before loaded the same one.
    pub fn from_table_sharing(
        table: &toml::Table,
        robots: &mut RobotCache,
    ) -> Result<Self, ConfigError> {
        let robot = match table.get("robot") {
            Some(toml::Value::String(name)) => name.clone(),
            Some(v) => return Err(wrong("robot", "a robot name or a path to a URDF file", v)),
            None => PLANAR.to_string(),
        };
        let planar = robot == PLANAR;
        if planar && let Some(key) = robot_keys::tree_only_key(table) {
            return Err(ConfigError::range(
                key,
                "effector_link, effector_point, active_joints, frozen_joints and \
                 normalise_joints describe a tree robot (a built-in or a URDF given with \
                 `robot`); the planar arm does not have them",
            ));
        }
        let task = match table.get("task") {
            Some(v) => parse_enum(
                "task",
                v,
                &[("height", Task::Height), ("position", Task::Position)],
            )?,
            None if planar => Task::Height,
            None => Task::Position,
        };
        if table.contains_key("range_rad") && table.contains_key("range_normalised") {
            return Err(ConfigError::range(
                "range_normalised",
                "R is given once: in radians with range_rad, or as a share of each joint's \
                 half-range with range_normalised",
            ));
        }
        let mut config = Self::defaults(task);
        config.robot = robot;
        for key in robot_keys::KEYS {
            if let Some(value) = table.get(*key) {
                config.apply(key, value)?;
            }
        }
        if !planar {
            let loaded = robots.load(&config)?;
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
            config.loaded_robot = Some(loaded);
        }
        for (key, value) in table {
            if !robot_keys::KEYS.contains(&key.as_str()) {
                config.apply(key, value)?;
            }
        }
        if config.learning == Learning::Online && !table.contains_key("learning_rate") {
            config.learning_rate = match config.inverse_model {
                Some(InverseModel::Polynomial) => ONLINE_POLYNOMIAL_LEARNING_RATE,
                _ => ONLINE_LEARNING_RATE,
            };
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
            "range_rad" => self.set_range(parse_number(key, v)?, RangeUnit::Radians),
            "range_normalised" => self.set_range(parse_number(key, v)?, RangeUnit::Normalised),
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
            "weighting" => {
                self.weighting = Weighting::from_names(&parse_strings(key, v)?)
                    .map_err(|why| ConfigError::range(key, why))?
            }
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
            "learning" => {
                self.learning = parse_enum(
                    key,
                    v,
                    &[("batch", Learning::Batch), ("online", Learning::Online)],
                )?
            }
            "inverse_model" => {
                self.inverse_model = Some(parse_enum(
                    key,
                    v,
                    &[
                        ("polynomial", InverseModel::Polynomial),
                        ("llm", InverseModel::Llm),
                    ],
                )?)
            }
            "exploration_sigma" => self.exploration_sigma = Some(parse_number(key, v)?),
            "sigma_delta" => self.sigma_delta = Some(parse_number(key, v)?),
            "movement_steps" => self.movement_steps = Some(parse_count(key, v)? as usize),
            "home_probability" => self.home_probability = Some(parse_number(key, v)?),
            "llm_radius_m" => self.llm_radius_m = Some(parse_number(key, v)?),
            "samples" => self.samples = Some(parse_count(key, v)?),
            "eval_every_samples" => self.eval_every_samples = Some(parse_count(key, v)?),
            "goal_selection" => {
                self.goal_selection = Some(parse_enum(
                    key,
                    v,
                    &[
                        ("random", GoalSelection::Random),
                        ("error", GoalSelection::Error),
                    ],
                )?)
            }
            "stop" => self.stop = Some(StopRule::parse(key, &parse_string(key, v)?)?),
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

    /// Fills in the defaults that depend on other keys (the home posture, the observed
    /// coordinates and the conditioning, when unset).
    pub fn resolve(&mut self) {
        self.resolve_online();
        if self.observe.is_none()
            && let Ok(observation) = self.observation()
        {
            self.observe = Some(observation.names().iter().map(|n| n.to_string()).collect());
        }
        if self.input_conditioning.is_none() {
            // The online step weighs every feature alike, so it needs them on one scale.
            self.input_conditioning = Some(match (&self.loaded_robot, self.learning) {
                (None, Learning::Batch) => InputConditioning::Raw,
                _ => InputConditioning::Targets,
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
}
