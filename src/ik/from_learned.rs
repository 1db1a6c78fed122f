//! A model file for the model a learner holds, batch or online: its robot, what it observes,
//! its polynomial or local linear map, the region it was trained on with its error there, and
//! what learned it.

use crate::engine::learn::metrics::commanded;
use crate::engine::learn::online::local_linear_map::LocalLinearMap;
use crate::engine::{
    InverseEstimate, InverseModel, JointKind, LearnedModel, LearnerParams, Robot, TreeRobot, urdf,
};
use crate::experiment::budget::MAX_MODEL_WEIGHTS;
use crate::experiment::learning::Learning;
use crate::experiment::{Config, robot_keys};

use super::digest::sha256_hex;
use super::error::ModelError;
use super::model_file::{
    ConditioningEntry, JointEntry, LlmEntry, MODEL_FORMAT, MODEL_PROTOTYPES_LIMIT, ModelEntry,
    ModelFile, ObservedEntry, PolynomialEntry, Provenance, RegionEntry, RegionError, RobotEntry,
};
use super::read_model::check_fields;

/// The file of `model`, learned with `config` (as loaded) in trial `trial` for `learned_for`
/// epochs, or samples if `config` learns online. A model this babble would not read back (too
/// many prototypes, say) is refused.
pub fn model_file_of(
    config: &Config,
    model: &LearnedModel,
    trial: usize,
    learned_for: u64,
) -> Result<ModelFile, ModelError> {
    let params = config.learner_params();
    if !model.is_finite() {
        return Err(ModelError::NotSavable(
            "the model has diverged: some coefficients are not finite".into(),
        ));
    }
    if model.joints() != params.robot.joints() || model.inputs() != params.observation.dims() {
        return Err(ModelError::NotSavable(
            "the model was learned for another robot or task than this config's".into(),
        ));
    }
    let n = model.inputs();
    if let LearnedModel::Llm(map) = model {
        check_llm_size(map)?;
    }
    let (entry, conditioning) = match model {
        LearnedModel::Polynomial(polynomial) => polynomial_entry(polynomial),
        LearnedModel::Llm(map) => (
            ModelEntry::Llm(llm_entry(map)),
            ConditioningEntry {
                kind: "raw".into(),
                centre: vec![0.0; n],
                scale: vec![1.0; n],
            },
        ),
    };
    let region = region_entry(&params, model);
    let error = &region.error;
    if !(error.mean_m.is_finite() && error.rms_m.is_finite() && error.max_m.is_finite()) {
        return Err(ModelError::NotSavable(
            "the robot does not reach a finite point with it on X*".into(),
        ));
    }
    let online = config.learning == Learning::Online;
    let file = ModelFile {
        format: MODEL_FORMAT.to_string(),
        robot: robot_entry(config, &params.robot)?,
        observed: ObservedEntry {
            axes: params
                .observation
                .names()
                .into_iter()
                .map(String::from)
                .collect(),
            unit: "m".into(),
        },
        input_conditioning: conditioning,
        model: entry,
        region,
        provenance: Provenance {
            babble_version: env!("CARGO_PKG_VERSION").into(),
            config: config.to_toml(),
            seed: config.seed,
            trial,
            epochs: if online { 0 } else { learned_for },
            learning: online.then(|| "online".into()),
            samples: online.then_some(learned_for),
        },
    };
    check_fields(&file).map_err(|(field, reason)| {
        ModelError::NotSavable(format!("its {field} would be refused: {reason}"))
    })?;
    Ok(file)
}

/// The polynomial's entry and its input conditioning.
fn polynomial_entry(polynomial: &InverseModel) -> (ModelEntry, ConditioningEntry) {
    let features = polynomial.features();
    let (n, p) = (features.inputs(), features.len());
    let (centre, scale, kind) = match polynomial.scaling() {
        Some(s) => (
            s.centre().to_vec(),
            s.inverse_half_widths().to_vec(),
            "targets",
        ),
        None => (vec![0.0; n], vec![1.0; n], "raw"),
    };
    let entry = PolynomialEntry {
        degree: features.degree(),
        exponents: (0..p).map(|k| features.exponents(k).to_vec()).collect(),
        coefficients: polynomial
            .weights()
            .chunks_exact(p)
            .map(<[f64]>::to_vec)
            .collect(),
    };
    let conditioning = ConditioningEntry {
        kind: kind.into(),
        centre,
        scale,
    };
    (ModelEntry::Polynomial(entry), conditioning)
}

/// A map a model file may hold: at most [`MODEL_PROTOTYPES_LIMIT`] prototypes and
/// [`MAX_MODEL_WEIGHTS`] values.
fn check_llm_size(map: &LocalLinearMap) -> Result<(), ModelError> {
    let (n, m, k) = (map.inputs(), map.outputs(), map.prototypes());
    let values = k as u128 * (n + m + m * n) as u128;
    if k > MODEL_PROTOTYPES_LIMIT || values > MAX_MODEL_WEIGHTS {
        return Err(ModelError::TooLarge(format!(
            "its local linear map has {k} prototypes ({values} values), more than a model file \
             holds ({MODEL_PROTOTYPES_LIMIT} prototypes, {MAX_MODEL_WEIGHTS} values)"
        )));
    }
    Ok(())
}

/// The map's prototypes as rows: centres, offsets, and each matrix row by row (joint i's row).
fn llm_entry(map: &LocalLinearMap) -> LlmEntry {
    let (n, m, k) = (map.inputs(), map.outputs(), map.prototypes());
    LlmEntry {
        radius_m: map.radius_m(),
        prototypes: k,
        centres: map.centres().chunks_exact(n).map(<[f64]>::to_vec).collect(),
        offsets: map.offsets().chunks_exact(m).map(<[f64]>::to_vec).collect(),
        matrices: (0..k)
            .map(|p| {
                (0..m)
                    .map(|i| (0..n).map(|j| map.matrix_entry(p, i, j)).collect())
                    .collect()
            })
            .collect(),
    }
}

fn robot_entry(config: &Config, robot: &Robot) -> Result<RobotEntry, ModelError> {
    match robot {
        Robot::Planar(arm) => {
            let limits = arm.limits().map(|l| [l.min_rad, l.max_rad]);
            Ok(RobotEntry {
                kind: "planar".into(),
                name: "planar".into(),
                built_in: true,
                path: None,
                sha256: None,
                segments_m: Some(arm.segments_m().to_vec()),
                effector_link: None,
                effector_point_m: None,
                joints: robot
                    .joint_names()
                    .into_iter()
                    .map(|name| JointEntry {
                        name,
                        kind: JointKind::Revolute.name().into(),
                        unit: "rad".into(),
                        limits,
                        mid: 0.0,
                        half: 1.0,
                    })
                    .collect(),
                frozen_joints: Default::default(),
            })
        }
        Robot::Tree(tree_robot) => tree_entry(config, tree_robot),
    }
}

fn tree_entry(config: &Config, robot: &TreeRobot) -> Result<RobotEntry, ModelError> {
    // The file is read again for its digest; it must still be the robot that was learned on.
    let (spec, text) =
        robot_keys::request(config).map_err(|e| ModelError::NotSavable(e.to_string()))?;
    let again = robot_keys::load_text(config, spec.clone(), &text)
        .map_err(|e| ModelError::NotSavable(e.to_string()))?;
    if again.tree != robot.tree || again.space != robot.space {
        return Err(ModelError::NotSavable(format!(
            "{} has changed since the model was learned on it",
            config.robot
        )));
    }
    let built_in = urdf::built_in_urdf(&config.robot).is_some();
    let path = std::path::Path::new(&config.robot);
    let name = match built_in {
        true => config.robot.clone(),
        false => path
            .file_name()
            .map_or(config.robot.clone(), |f| f.to_string_lossy().into_owned()),
    };
    let tree = &robot.tree;
    let joints = tree
        .active()
        .iter()
        .zip(robot.space.scale().iter().zip(robot.space.bounds()))
        .map(|(joint, (&(mid, half), &(lo, hi)))| {
            // Where commands are clamped to: the normalised interval's ends are the joint's
            // limits (one turn for a continuous joint); physical bounds are the limits.
            let limits = match robot.space.is_normalised() {
                true => urdf::normalising_limits(joint).map(|(lo, hi)| [lo, hi]),
                false => (lo.is_finite() && hi.is_finite()).then_some([lo, hi]),
            };
            JointEntry {
                name: joint.name.clone(),
                kind: joint.kind.name().into(),
                unit: match joint.kind {
                    JointKind::Prismatic => "m",
                    _ => "rad",
                }
                .into(),
                limits,
                mid,
                half,
            }
        })
        .collect();
    Ok(RobotEntry {
        kind: "urdf".into(),
        name,
        built_in,
        path: (!built_in).then(|| config.robot.clone()),
        sha256: Some(sha256_hex(text.as_bytes())),
        segments_m: None,
        effector_link: Some(tree.effector_link().to_string()),
        effector_point_m: Some(tree.effector_point_m()),
        joints,
        frozen_joints: spec.frozen_joints.into_iter().collect(),
    })
}

fn region_entry(params: &LearnerParams, model: &LearnedModel) -> RegionEntry {
    let points = params.targets.evaluation_points();
    let n = params.observation.dims();
    let (mut scratch, mut q, mut x) = (Vec::new(), vec![0.0; model.joints()], vec![0.0; n]);
    let (mut sum, mut sum_sq, mut max) = (0.0, 0.0, 0.0f64);
    for target in points.chunks_exact(n) {
        commanded(&params.robot, model, target, &mut scratch, &mut q);
        params.robot.observe(params.observation, &q, &mut x);
        let d2: f64 = x.iter().zip(target).map(|(a, b)| (a - b) * (a - b)).sum();
        sum += d2.sqrt();
        sum_sq += d2;
        max = max.max(d2.sqrt());
    }
    let count = points.len() / n;
    RegionEntry {
        bounds: params
            .targets
            .bounds()
            .into_iter()
            .map(|(lo, hi)| [lo, hi])
            .collect(),
        lattice_points: params.targets.counts(),
        error: RegionError {
            mean_m: sum / count as f64,
            rms_m: (sum_sq / count as f64).sqrt(),
            max_m: max,
            points: count,
        },
    }
}
