//! Reading a model file without trusting it: its size bounded before reading, its format and
//! version first, then every field checked against the others before anything is built.

use std::path::Path;

use crate::engine::Observation;
use crate::engine::learn::model::features::{PolynomialFeatures, term_count};
use crate::engine::text_file::read_text_file;
use crate::experiment::budget::MAX_MODEL_WEIGHTS;
use crate::experiment::keys::MAX_DEGREE;

use super::error::ModelError;
use super::model_file::{
    LlmEntry, MODEL_FILE_LIMIT_BYTES, MODEL_FORMAT, MODEL_PROTOTYPES_LIMIT, ModelEntry, ModelFile,
    PolynomialEntry,
};

/// The kinds of `model.kind` this babble reads.
const MODEL_KINDS: [&str; 2] = ["polynomial", "llm"];

/// Reads `path` as a model file of [`MODEL_FORMAT`] and checks it is whole.
pub(super) fn read_model_file(path: &Path) -> Result<ModelFile, ModelError> {
    let text = read_text_file(path, MODEL_FILE_LIMIT_BYTES, "model")?;
    parse_model_file(&text, &path.display().to_string())
}

/// [`read_model_file`] on text already read; `origin` names it in messages.
pub(super) fn parse_model_file(text: &str, origin: &str) -> Result<ModelFile, ModelError> {
    let json = |e: serde_json::Error| ModelError::Json {
        path: origin.to_string(),
        reason: e.to_string(),
    };
    // The format first: a file of another version is named as such, not by a missing field;
    // then the model's kind, so that a kind this babble does not know is named as such too.
    #[derive(serde::Deserialize)]
    struct Kind {
        kind: Option<serde_json::Value>,
    }
    #[derive(serde::Deserialize)]
    struct Model {
        model: Option<Kind>,
    }
    #[derive(serde::Deserialize)]
    struct Format {
        format: Option<serde_json::Value>,
    }
    let format: Format = serde_json::from_str(text).map_err(json)?;
    match format.format {
        Some(serde_json::Value::String(f)) if f == MODEL_FORMAT => {}
        Some(found) => {
            return Err(ModelError::Format {
                path: origin.to_string(),
                found: found.as_str().map_or(found.to_string(), String::from),
                expected: MODEL_FORMAT,
            });
        }
        None => {
            return Err(ModelError::Json {
                path: origin.to_string(),
                reason: format!("it has no \"format\" field (expected {MODEL_FORMAT:?})"),
            });
        }
    }
    // A model that is not an object with a kind is left to the whole file's parse to name.
    let kind = serde_json::from_str::<Model>(text)
        .ok()
        .and_then(|m| m.model?.kind);
    if let Some(kind) = kind
        && !kind.as_str().is_some_and(|k| MODEL_KINDS.contains(&k))
    {
        return Err(ModelError::Field {
            path: origin.to_string(),
            field: "model.kind".into(),
            reason: format!(
                "{kind} is not a kind this babble reads ({})",
                quoted_list(&MODEL_KINDS)
            ),
        });
    }
    let file: ModelFile = serde_json::from_str(text).map_err(json)?;
    check_fields(&file).map_err(|(field, reason)| ModelError::Field {
        path: origin.to_string(),
        field: field.to_string(),
        reason,
    })?;
    Ok(file)
}

/// `"a" or "b"`, `"a", "b" or "c"`.
fn quoted_list(names: &[&str]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("{n:?}")).collect();
    match quoted.split_last() {
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}

/// The observation a model file's axes name.
pub(super) fn observation_of(file: &ModelFile) -> Option<Observation> {
    Observation::from_names(&file.observed.axes)
}

pub(super) type FieldError = (&'static str, String);

/// Every field of `file` against the others: the field at fault and what is wrong.
pub(super) fn check_fields(file: &ModelFile) -> Result<(), FieldError> {
    let observation = observation_of(file).ok_or((
        "observed.axes",
        format!(
            "{:?} is not 1 to 3 distinct names out of \"x\", \"y\", \"z\"",
            file.observed.axes
        ),
    ))?;
    let n = observation.dims();
    if file.observed.unit != "m" {
        return Err(("observed.unit", "must be \"m\"".into()));
    }
    let conditioning = &file.input_conditioning;
    if !["raw", "targets"].contains(&conditioning.kind.as_str()) {
        return Err((
            "input_conditioning.kind",
            "must be \"raw\" or \"targets\"".into(),
        ));
    }
    for (field, values) in [
        ("input_conditioning.centre", &conditioning.centre),
        ("input_conditioning.scale", &conditioning.scale),
    ] {
        if values.len() != n || values.iter().any(|v| !v.is_finite()) {
            return Err((
                field,
                format!("must be {n} finite numbers, one per observed axis"),
            ));
        }
    }
    let unconditioned = conditioning.centre.iter().all(|c| *c == 0.0)
        && conditioning.scale.iter().all(|s| *s == 1.0);
    if conditioning.kind == "raw" && !unconditioned {
        return Err((
            "input_conditioning",
            "\"raw\" inputs have centre 0 and scale 1".into(),
        ));
    }
    let m = file.robot.joints.len();
    match &file.model {
        ModelEntry::Polynomial(polynomial) => check_polynomial(polynomial, n, m)?,
        ModelEntry::Llm(llm) => {
            if conditioning.kind != "raw" {
                return Err((
                    "input_conditioning.kind",
                    "must be \"raw\" for an \"llm\" model: its centres and radius are in metres"
                        .into(),
                ));
            }
            check_joint_count(m)?;
            check_llm(llm, n, m)?;
        }
    }
    for joint in &file.robot.joints {
        let unit = match joint.kind.as_str() {
            "revolute" | "continuous" => "rad",
            "prismatic" => "m",
            _ => {
                return Err((
                    "robot.joints",
                    format!(
                        "joint {:?}: type {:?} is not revolute, continuous or prismatic",
                        joint.name, joint.kind
                    ),
                ));
            }
        };
        if joint.unit != unit {
            return Err((
                "robot.joints",
                format!(
                    "joint {:?}: a {} joint's unit is {unit:?}",
                    joint.name, joint.kind
                ),
            ));
        }
        let limits_ok = joint
            .limits
            .is_none_or(|[lo, hi]| lo.is_finite() && hi.is_finite() && lo <= hi);
        if !(limits_ok && joint.mid.is_finite() && joint.half.is_finite() && joint.half > 0.0) {
            return Err((
                "robot.joints",
                format!(
                    "joint {:?}: limits must be finite [min, max] or null, mid finite, half positive",
                    joint.name
                ),
            ));
        }
    }
    let region = &file.region;
    if region.bounds.len() != n
        || region
            .bounds
            .iter()
            .any(|[lo, hi]| !(lo.is_finite() && hi.is_finite() && lo <= hi))
    {
        return Err(("region.box", format!("must be {n} finite [min, max] pairs")));
    }
    if region.lattice_points.len() != n {
        return Err(("region.lattice_points", format!("must be {n} counts")));
    }
    if let Some(learning) = &file.provenance.learning
        && !["batch", "online"].contains(&learning.as_str())
    {
        return Err((
            "provenance.learning",
            "must be \"batch\" or \"online\"".into(),
        ));
    }
    Ok(())
}

fn check_joint_count(m: usize) -> Result<(), FieldError> {
    match m {
        0 => Err(("robot.joints", "must name at least one joint".into())),
        _ => Ok(()),
    }
}

fn check_polynomial(model: &PolynomialEntry, n: usize, m: usize) -> Result<(), FieldError> {
    if model.degree > MAX_DEGREE {
        return Err(("model.degree", format!("must be at most {MAX_DEGREE}")));
    }
    let p = term_count(n, model.degree);
    let features = PolynomialFeatures::new(n, model.degree);
    let in_order = model.exponents.len() == p
        && model
            .exponents
            .iter()
            .enumerate()
            .all(|(k, e)| e.as_slice() == features.exponents(k));
    if !in_order {
        return Err((
            "model.exponents",
            format!(
                "must be the {p} monomials of degree ≤ {} in {n} coordinates, ordered by degree, \
                 then lexicographically (docs/model-format.md)",
                model.degree
            ),
        ));
    }
    check_joint_count(m)?;
    if (m as u128) * (p as u128) > MAX_MODEL_WEIGHTS {
        return Err((
            "model.coefficients",
            format!(
                "{m} joints × {p} features is more than the {MAX_MODEL_WEIGHTS} weights a model may have"
            ),
        ));
    }
    if model.coefficients.len() != m
        || model
            .coefficients
            .iter()
            .any(|row| row.len() != p || row.iter().any(|c| !c.is_finite()))
    {
        return Err((
            "model.coefficients",
            format!("must be {m} rows (one per joint) of {p} finite numbers (one per feature)"),
        ));
    }
    Ok(())
}

/// A local linear map's radius, its prototype count against the limits, then each array's
/// shape and values.
fn check_llm(llm: &LlmEntry, n: usize, m: usize) -> Result<(), FieldError> {
    if !(llm.radius_m.is_finite() && llm.radius_m > 0.0) {
        return Err(("model.radius_m", "must be a finite number > 0".into()));
    }
    let k = llm.prototypes;
    if k == 0 || k > MODEL_PROTOTYPES_LIMIT {
        return Err((
            "model.prototypes",
            format!("must be 1 to {MODEL_PROTOTYPES_LIMIT} (docs/limits.md)"),
        ));
    }
    let per_prototype = (n + m + m * n) as u128;
    if k as u128 * per_prototype > MAX_MODEL_WEIGHTS {
        return Err((
            "model.prototypes",
            format!(
                "{k} prototypes × {per_prototype} values (n + m + m·n) is more than the \
                 {MAX_MODEL_WEIGHTS} weights a model may have"
            ),
        ));
    }
    let rows_ok = |rows: &[Vec<f64>], width: usize| {
        rows.iter()
            .all(|row| row.len() == width && row.iter().all(|v| v.is_finite()))
    };
    if llm.centres.len() != k || !rows_ok(&llm.centres, n) {
        return Err((
            "model.centres",
            format!("must be {k} rows (one per prototype) of {n} finite numbers (one per axis)"),
        ));
    }
    if llm.offsets.len() != k || !rows_ok(&llm.offsets, m) {
        return Err((
            "model.offsets",
            format!("must be {k} rows (one per prototype) of {m} finite numbers (one per joint)"),
        ));
    }
    if llm.matrices.len() != k || llm.matrices.iter().any(|w| w.len() != m || !rows_ok(w, n)) {
        return Err((
            "model.matrices",
            format!(
                "must be {k} matrices (one per prototype) of {m} rows (one per joint) of {n} \
                 finite numbers (one per axis)"
            ),
        ));
    }
    Ok(())
}
