//! Run configuration: the TOML keys of presets, `--config` files and `--set` overrides as one
//! struct, its defaults, and the checks that span several keys.
//!
//! A key is stated in [`keys::SPECS`](super::keys::SPECS) (default, range, meaning), held in a
//! field of [`Config`] with its default in `Config::defaults`, parsed in `Config::apply`
//! (config_load.rs), and handed to the engine in `Config::learner_params` (config_engine.rs);
//! key_spec_tests.rs holds the specs and the loader together.
//!
//! Why the position task's X* and home posture are what they are: 45 targets 10 cm apart, at
//! most 0.81 m from the base, so none needs the 1 m arm stretched to its singular boundary, and
//! a uniform arc whose effector lies at their centre.

use std::collections::BTreeMap;
use std::sync::Arc;

use serde::Serialize;

use super::budget::Sizes;
use super::error::ConfigError;
use super::learning::{InverseModel, Learning};
use super::online_stop::StopRule;
use super::toml_values::{check_axis, check_joint_list, check_number};
use crate::engine::learn::model::features::term_count;
use crate::engine::learn::online::goal_selection::GoalSelection;
use crate::engine::{
    EngineKind, GradientScale, InputConditioning, Observation, RangeUnit, SolverKind, Strategy,
    Task, TreeRobot, VariationAmplitude, Weighting,
};

pub use super::keys::KEYS;
pub use super::toml_values::{Axis, parse_override};

/// The value of `robot` that means the planar arm.
pub const PLANAR: &str = "planar";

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
    /// R in radians (see `engine::RangeUnit`); None when `range_normalised` gives it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub range_rad: Option<f64>,
    /// R as a share of each joint's half-range; None when `range_rad` gives it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub range_normalised: Option<f64>,
    pub variation_amplitude: VariationAmplitude,
    pub variations: usize,
    pub epochs: u64,
    pub learning_rate: f64,
    pub gradient_scale: GradientScale,
    pub weighting: Weighting,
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
    /// Batch epochs or online; the online keys below are None in batch learning.
    pub learning: Learning,
    /// None in batch learning unless set: then the polynomial.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub inverse_model: Option<InverseModel>,
    /// σ of the online exploration walk, radians (normalised units on a tree robot).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub exploration_sigma: Option<f64>,
    /// σ_Δ as a share of σ.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sigma_delta: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub movement_steps: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub home_probability: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub llm_radius_m: Option<f64>,
    /// An online trial's length.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub samples: Option<u64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub eval_every_samples: Option<u64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub goal_selection: Option<GoalSelection>,
    /// When an online trial stops.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stop: Option<StopRule>,
    /// The tree robot `robot` names, loaded once when the config is read.
    #[serde(skip)]
    pub loaded_robot: Option<Arc<TreeRobot>>,
}

/// The keys of the target lattice's axes, by coordinate.
const TARGET_KEYS: [&str; 3] = ["targets_x", "targets_y", "targets_z"];

impl Config {
    /// The defaults of `task`, before any key is applied.
    pub fn defaults(task: Task) -> Self {
        let (joints, targets_y, epochs, eval_every) = match task {
            Task::Height => (2, Axis(-1.0, 1.0, 101), 10_000, 100),
            Task::Position => (3, Axis(0.3, 0.7, 5), 100_000, 1000),
        };
        Self {
            robot: PLANAR.to_string(),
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
            range_rad: Some(0.2),
            range_normalised: None,
            variation_amplitude: VariationAmplitude::default(),
            variations: 20,
            epochs,
            learning_rate: 0.2,
            gradient_scale: GradientScale::default(),
            weighting: Weighting::PAPER,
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
            learning: Learning::Batch,
            inverse_model: None,
            exploration_sigma: None,
            sigma_delta: None,
            movement_steps: None,
            home_probability: None,
            llm_radius_m: None,
            samples: None,
            eval_every_samples: None,
            goal_selection: None,
            stop: None,
            loaded_robot: None,
        }
    }

    /// R and what it is measured in: the one of `range_rad` and `range_normalised` given.
    pub fn range(&self) -> (f64, RangeUnit) {
        match (self.range_rad, self.range_normalised) {
            (_, Some(r)) => (r, RangeUnit::Normalised),
            (r, None) => (r.unwrap_or(0.0), RangeUnit::Radians),
        }
    }

    /// R, to change in its own unit.
    pub fn range_mut(&mut self) -> &mut f64 {
        match self.range_normalised.as_mut() {
            Some(r) => r,
            None => self.range_rad.get_or_insert(0.0),
        }
    }

    /// Sets R in `unit`; the other key is unset.
    pub fn set_range(&mut self, range: f64, unit: RangeUnit) {
        (self.range_rad, self.range_normalised) = match unit {
            RangeUnit::Radians => (Some(range), None),
            RangeUnit::Normalised => (None, Some(range)),
        };
    }

    /// `range_normalised` needs joints with finite limits to take a share of.
    fn check_range_unit(&self) -> Result<(), ConfigError> {
        if self.range().1 != RangeUnit::Normalised {
            return Ok(());
        }
        let Some(robot) = &self.loaded_robot else {
            return Err(ConfigError::range(
                "range_normalised",
                "the planar arm's R is given in radians, with range_rad",
            ));
        };
        let unlimited = robot
            .tree
            .active()
            .iter()
            .find(|joint| joint.limits.is_none());
        match unlimited {
            Some(joint) if !robot.space.is_normalised() => Err(ConfigError::range(
                "range_normalised",
                format!(
                    "joint {:?} has no limits to take a share of; give R in radians with range_rad",
                    joint.name
                ),
            )),
            _ => Ok(()),
        }
    }

    /// Checks what single keys cannot: finiteness, ranges and lengths that depend on `joints`.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let (range, unit) = self.range();
        for (key, x) in [
            (unit.key(), range),
            ("learning_rate", self.learning_rate),
            ("noise_effector_m", self.noise_effector_m),
            ("noise_joint_rad", self.noise_joint_rad),
        ] {
            check_number(key, x)?;
        }
        self.check_range_unit()?;
        self.check_learning()?;
        // A config holding NaN is not one that could be written out and read back equal.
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
        if self.learning == super::learning::Learning::Online {
            // A sample blends and updates the dozen or two prototypes around it.
            return self.trial_length() as f64 * (s.joints as f64 * 40.0 + 100.0);
        }
        let samples = (s.variations * (s.path_len + 1)) as f64 * s.epochs as f64;
        samples * (s.joints as f64 * (s.features as f64 + 10.0) + 20.0)
    }

    /// The samples one batch epoch makes: V paths and the home sample each.
    pub fn epoch_samples(&self) -> u64 {
        self.observation().map_or(0, |observation| {
            let s = self.sizes(observation);
            (s.variations * (s.path_len + 1)) as u64
        })
    }

    /// Values one trial's epoch holds (see `budget::trials_at_once`).
    pub fn epoch_values(&self) -> u128 {
        self.observation()
            .map_or(0, |observation| self.sizes(observation).epoch_values())
    }

    /// Points of this config's learning curves, all trials together.
    pub fn curve_points(&self) -> u128 {
        if let Some(points) = self.online_curve_points() {
            return points;
        }
        self.observation()
            .map_or(0, |observation| self.sizes(observation).curve_points())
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
    pub(super) fn target_axis(&self, axis: usize) -> Axis {
        match axis {
            0 => self.targets_x,
            1 => self.targets_y,
            _ => self.targets_z,
        }
    }
}
