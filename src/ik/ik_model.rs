//! A model file loaded and checked: g(x*) for a target in the robot's own units, where the
//! robot arrives there, and refinement from it.

use std::path::{Path, PathBuf};

use crate::engine::learn::model::conditioning::InputScaling;
use crate::engine::learn::model::features::PolynomialFeatures;
use crate::engine::learn::model::inverse::{InverseModel, RowScratch};
use crate::engine::learn::online::local_linear_map::{LocalLinearMap, MapScratch};
use crate::engine::{LearnedModel, Observation, Robot};
use crate::experiment::Config;
use crate::experiment::toml_values::parse_toml;

use super::error::ModelError;
use super::from_learned::model_file_of;
use super::model_file::{LlmEntry, MODEL_FILE_LIMIT_BYTES, ModelEntry, ModelFile, PolynomialEntry};
use super::read_model::{observation_of, parse_model_file, read_model_file};
use super::refine::{RefineOptions, Refined, refine};
use super::robot_of_file::rebuild;

/// A learned inverse kinematics: g(x*) in radians (metres for prismatic joints) for targets x*
/// in metres, with the robot it commands.
#[derive(Clone, Debug)]
pub struct IkModel {
    file: ModelFile,
    robot: Robot,
    robot_file: Option<PathBuf>,
    observation: Observation,
    /// g, in the learner's units.
    learned: LearnedModel,
    joint_names: Vec<String>,
    limits: Vec<Option<(f64, f64)>>,
    /// (mid, half) per joint: q = mid + half·v for the model's output v.
    scale: Vec<(f64, f64)>,
}

/// Working memory of [`IkModel::solve_batch`], reused between calls.
#[derive(Clone, Debug, Default)]
pub struct SolveScratch {
    rows: RowScratch,
    map: MapScratch,
}

impl IkModel {
    /// Reads and checks the model file at `path`. A URDF robot's file is the one the model
    /// recorded, else the file of its name beside the model; its SHA-256 must be the model's.
    pub fn load(path: &Path) -> Result<Self, ModelError> {
        Self::load_with_robot_file(path, None)
    }

    /// [`IkModel::load`], the robot's URDF read from `robot_file` if given.
    pub fn load_with_robot_file(
        path: &Path,
        robot_file: Option<&Path>,
    ) -> Result<Self, ModelError> {
        let file = read_model_file(path)?;
        Self::from_file(file, path, robot_file)
    }

    /// A model from a model file's text; `path` is where a URDF robot's file is looked for
    /// beside, and how messages name the model.
    pub fn from_json(text: &str, path: &Path) -> Result<Self, ModelError> {
        let file = parse_model_file(text, &path.display().to_string())?;
        Self::from_file(file, path, None)
    }

    /// The model `model` a learner learned with `config` (as loaded), in trial `trial`, after
    /// `learned_for` epochs, or samples if `config` learns online (its `length_unit`).
    pub fn from_learned(
        config: &Config,
        model: &LearnedModel,
        trial: usize,
        learned_for: u64,
    ) -> Result<Self, ModelError> {
        let file = model_file_of(config, model, trial, learned_for)?;
        let robot_file = config.loaded_robot.as_ref().and_then(|_| {
            (crate::engine::urdf::built_in_urdf(&config.robot).is_none())
                .then(|| PathBuf::from(&config.robot))
        });
        let mut built = Self::from_file(file, Path::new("model"), robot_file.as_deref())?;
        built.robot_file = robot_file;
        Ok(built)
    }

    fn from_file(
        file: ModelFile,
        path: &Path,
        robot_file: Option<&Path>,
    ) -> Result<Self, ModelError> {
        let rebuilt = rebuild(&file.robot, path, robot_file)?;
        let observation = observation_of(&file).ok_or_else(|| ModelError::Field {
            path: path.display().to_string(),
            field: "observed.axes".into(),
            reason: "not an observation".into(),
        })?;
        let learned = match &file.model {
            ModelEntry::Polynomial(polynomial) => polynomial_of(&file, polynomial, observation),
            ModelEntry::Llm(llm) => llm_of(llm, observation, file.robot.joints.len()),
        }
        .ok_or_else(|| ModelError::Field {
            path: path.display().to_string(),
            field: "model".into(),
            reason: "its sizes do not make a model".into(),
        })?;
        let joints = &file.robot.joints;
        Ok(Self {
            robot: rebuilt.robot,
            robot_file: rebuilt.file,
            observation,
            learned,
            joint_names: joints.iter().map(|j| j.name.clone()).collect(),
            limits: joints
                .iter()
                .map(|j| j.limits.map(|[lo, hi]| (lo, hi)))
                .collect(),
            scale: joints.iter().map(|j| (j.mid, j.half)).collect(),
            file,
        })
    }

    /// Writes the model file to `path` atomically: a reader never sees half a file.
    pub fn save(&self, path: &Path) -> Result<(), ModelError> {
        crate::experiment::output::write_atomic(path, self.to_json()?.as_bytes())?;
        Ok(())
    }

    /// The model file's JSON text.
    pub fn to_json(&self) -> Result<String, ModelError> {
        let mut text = serde_json::to_string_pretty(&self.file)
            .map_err(|e| ModelError::NotSavable(e.to_string()))?;
        text.push('\n');
        if text.len() as u64 > MODEL_FILE_LIMIT_BYTES {
            return Err(ModelError::TooLarge(format!(
                "its file would be {} bytes, more than the {MODEL_FILE_LIMIT_BYTES} a model file \
                 may have",
                text.len()
            )));
        }
        Ok(text)
    }

    /// The model file as read or made.
    pub fn file(&self) -> &ModelFile {
        &self.file
    }

    /// n, the coordinates of a target.
    pub fn inputs(&self) -> usize {
        self.observation.dims()
    }

    /// m, the joint values g(x*) gives.
    pub fn joints(&self) -> usize {
        self.joint_names.len()
    }

    /// The joints' names, in the order of g(x*)'s values.
    pub fn joint_names(&self) -> &[String] {
        &self.joint_names
    }

    /// Each joint's unit: "rad" or "m".
    pub fn joint_units(&self) -> Vec<&str> {
        self.file
            .robot
            .joints
            .iter()
            .map(|j| j.unit.as_str())
            .collect()
    }

    /// The interval each joint is clamped to (radians or metres); None where it is not.
    pub fn joint_limits(&self) -> &[Option<(f64, f64)>] {
        &self.limits
    }

    /// The names ("x", "y", "z") of a target's coordinates, in order.
    pub fn axis_names(&self) -> Vec<&'static str> {
        self.observation.names()
    }

    /// The robot, in the units the model was learned in (see [`IkModel::to_learner`]).
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// The URDF file the robot was read from; None for a built-in robot or the planar arm.
    pub fn robot_file(&self) -> Option<&Path> {
        self.robot_file.as_deref()
    }

    /// Which coordinates of the effector a target gives.
    pub fn observation(&self) -> Observation {
        self.observation
    }

    /// The model in the learner's units, as a learner holds it.
    pub fn learned(&self) -> &LearnedModel {
        &self.learned
    }

    /// X*'s box, (min, max) per coordinate: the region the model was trained on.
    pub fn region(&self) -> Vec<(f64, f64)> {
        self.file
            .region
            .bounds
            .iter()
            .map(|[lo, hi]| (*lo, *hi))
            .collect()
    }

    /// Whether `target` lies inside the trained region (X*'s box, bounds included).
    pub fn in_region(&self, target: &[f64]) -> bool {
        target.len() == self.inputs()
            && target
                .iter()
                .zip(&self.file.region.bounds)
                .all(|(x, [lo, hi])| lo <= x && x <= hi)
    }

    /// The config the model was learned with, its robot read from where this model found it.
    pub fn config(&self) -> Result<Config, ModelError> {
        let origin = "the model's provenance.config";
        let config_error = |source| ModelError::Config {
            path: origin.into(),
            source,
        };
        let mut table = parse_toml(&self.file.provenance.config, origin).map_err(config_error)?;
        if let Some(file) = &self.robot_file {
            table.insert(
                "robot".into(),
                toml::Value::from(file.display().to_string()),
            );
        }
        Config::from_table(&table).map_err(config_error)
    }

    /// The learner's values for physical joint values `q`.
    pub fn to_learner(&self, q: &[f64], v: &mut [f64]) {
        for ((vi, qi), (mid, half)) in v.iter_mut().zip(q).zip(&self.scale) {
            *vi = (qi - mid) / half;
        }
    }

    /// Physical joint values for the learner's values `v`.
    pub fn to_physical(&self, v: &[f64], q: &mut [f64]) {
        for ((qi, vi), (mid, half)) in q.iter_mut().zip(v).zip(&self.scale) {
            *qi = mid + half * vi;
        }
    }

    /// q = g(x*) for one target (n values) into `q` (m values, radians or metres), clamped to
    /// the joint limits as the robot executes it.
    pub fn solve(&self, target: &[f64], q: &mut [f64]) {
        let mut v = vec![0.0; self.joints()];
        match &self.learned {
            LearnedModel::Polynomial(polynomial) => {
                let mut phi = vec![0.0; polynomial.features().len()];
                polynomial.eval(target, &mut phi, &mut v);
            }
            LearnedModel::Llm(map) => map.eval(target, &mut v, &mut MapScratch::default()),
        }
        self.robot.clamp(&mut v);
        self.to_physical(&v, q);
    }

    /// g(x*) for every target of `targets` (n values each) into `q` (m values each), as
    /// [`IkModel::solve`] gives them, bit for bit.
    pub fn solve_batch(&self, targets: &[f64], q: &mut [f64], scratch: &mut SolveScratch) {
        let m = self.joints();
        match &self.learned {
            LearnedModel::Polynomial(polynomial) => {
                polynomial.eval_rows(targets, q, &mut scratch.rows);
            }
            LearnedModel::Llm(map) => {
                for (target, row) in targets
                    .chunks_exact(self.inputs())
                    .zip(q.chunks_exact_mut(m))
                {
                    map.eval(target, row, &mut scratch.map);
                }
            }
        }
        for row in q.chunks_exact_mut(m) {
            self.robot.clamp(row);
            for (qi, (mid, half)) in row.iter_mut().zip(&self.scale) {
                *qi = mid + half * *qi;
            }
        }
    }

    /// The target coordinates the robot's effector reaches at physical joint values `q`.
    pub fn reached(&self, q: &[f64], x: &mut [f64]) {
        let mut v = vec![0.0; q.len()];
        self.to_learner(q, &mut v);
        self.robot.observe(self.observation, &v, x);
    }

    /// Damped-least-squares steps from `q` (physical, changed in place) towards `target`,
    /// within the joint limits (see [`refine`]).
    pub fn refine(&self, target: &[f64], q: &mut [f64], options: &RefineOptions) -> Refined {
        let mut v = vec![0.0; q.len()];
        self.to_learner(q, &mut v);
        let refined = refine(&self.robot, self.observation, target, &mut v, options);
        if refined.steps > 0 {
            self.to_physical(&v, q);
        }
        refined
    }

    /// The home posture the model was learned from, physical units: its config's `home_rad`
    /// (a config babble writes always gives it), or q = 0 if a hand-written file's does not.
    pub fn home(&self) -> Vec<f64> {
        let written = parse_toml(&self.file.provenance.config, "provenance.config")
            .ok()
            .and_then(|table| match table.get("home_rad") {
                Some(toml::Value::Array(values)) => values
                    .iter()
                    .map(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)))
                    .collect::<Option<Vec<f64>>>(),
                _ => None,
            })
            .filter(|home| home.len() == self.joints());
        written.unwrap_or_else(|| vec![0.0; self.joints()])
    }
}

/// The polynomial of a checked file's `model`.
fn polynomial_of(
    file: &ModelFile,
    polynomial: &PolynomialEntry,
    observation: Observation,
) -> Option<LearnedModel> {
    let features = PolynomialFeatures::new(observation.dims(), polynomial.degree);
    let conditioning = &file.input_conditioning;
    let scaling = (conditioning.kind == "targets")
        .then(|| InputScaling::from_parts(&conditioning.centre, &conditioning.scale));
    let home: Vec<f64> = vec![0.0; file.robot.joints.len()];
    let mut model = InverseModel::at_home(features, &home).with_scaling(scaling);
    let coefficients: Vec<f64> = polynomial.coefficients.iter().flatten().copied().collect();
    let weights = model.weights_mut();
    if weights.len() != coefficients.len() {
        return None;
    }
    weights.copy_from_slice(&coefficients);
    Some(LearnedModel::from(model))
}

/// The local linear map of a checked file's `model`, for `joints` outputs.
fn llm_of(llm: &LlmEntry, observation: Observation, joints: usize) -> Option<LearnedModel> {
    // The map's parameters: the centres, then the offsets, then each matrix row by row.
    let parameters: Vec<f64> = llm
        .centres
        .iter()
        .chain(&llm.offsets)
        .chain(llm.matrices.iter().flatten())
        .flatten()
        .copied()
        .collect();
    let map =
        LocalLinearMap::from_parameters(observation.dims(), joints, llm.radius_m, &parameters)?;
    Some(LearnedModel::Llm(map))
}
