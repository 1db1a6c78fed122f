//! The model file, `babble-ik/1`: everything needed to evaluate g(x*) and to know what it is
//! for, as JSON (specified in docs/model-format.md). g is a polynomial or a local linear map
//! (`model.kind`). These types are the file as written; a loaded, checked model is an
//! [`IkModel`](super::IkModel).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// The format this version of babble writes and reads.
pub const MODEL_FORMAT: &str = "babble-ik/1";

/// The largest model file read, in bytes. A polynomial of degree 9 on three coordinates for
/// 100 joints is 22 000 coefficients, about 600 kB of JSON.
pub const MODEL_FILE_LIMIT_BYTES: u64 = 16 << 20;

/// The most prototypes a model file's local linear map may have. Online learning on X*'s box
/// with the default radius grows tens to hundreds; this bounds what a hand-made file asks a
/// reader to build and every query to visit.
pub const MODEL_PROTOTYPES_LIMIT: usize = 100_000;

/// A model file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModelFile {
    /// [`MODEL_FORMAT`].
    pub format: String,
    pub robot: RobotEntry,
    pub observed: ObservedEntry,
    pub input_conditioning: ConditioningEntry,
    pub model: ModelEntry,
    pub region: RegionEntry,
    pub provenance: Provenance,
}

/// The robot the model commands.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RobotEntry {
    /// "planar" or "urdf".
    pub kind: String,
    /// "planar", a built-in robot's name, or the URDF's file name.
    pub name: String,
    /// Whether `name` is one of babble's built-in robots.
    pub built_in: bool,
    /// A URDF robot's file as it was loaded (absolute), where a reader looks for it first.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub path: Option<String>,
    /// SHA-256 of the URDF's bytes, hexadecimal; a built-in robot's too.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sha256: Option<String>,
    /// A planar arm's segment lengths, root first.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub segments_m: Option<Vec<f64>>,
    /// The link that carries the effector point.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub effector_link: Option<String>,
    /// The effector point in that link's frame.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub effector_point_m: Option<[f64; 3]>,
    /// The joints g(x*) gives values for, in its order.
    pub joints: Vec<JointEntry>,
    /// Joints held at a value (radians or metres) that are neither commanded nor fixed.
    #[serde(default)]
    pub frozen_joints: BTreeMap<String, f64>,
}

/// One commanded joint.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointEntry {
    pub name: String,
    /// "revolute", "continuous" or "prismatic".
    #[serde(rename = "type")]
    pub kind: String,
    /// "rad" or "m".
    pub unit: String,
    /// The interval the joint is clamped to, in `unit`; null when it is not clamped.
    pub limits: Option<[f64; 2]>,
    /// q = mid + half · v, v the model's output for this joint.
    pub mid: f64,
    pub half: f64,
}

/// The coordinates of the effector point a target gives.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ObservedEntry {
    /// Out of "x", "y", "z", in the target's order.
    pub axes: Vec<String>,
    /// "m".
    pub unit: String,
}

/// The map applied to a target before the features: u = (x − centre) · scale.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ConditioningEntry {
    /// "raw" (u = x, centre 0 and scale 1) or "targets" (centred on X*'s box).
    pub kind: String,
    pub centre: Vec<f64>,
    pub scale: Vec<f64>,
}

/// g, of the kind `model.kind` names.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum ModelEntry {
    /// `"polynomial"`.
    Polynomial(PolynomialEntry),
    /// `"llm"`.
    Llm(LlmEntry),
}

impl ModelEntry {
    /// The kind's name, as `model.kind` writes it.
    pub fn kind(&self) -> &'static str {
        match self {
            ModelEntry::Polynomial(_) => "polynomial",
            ModelEntry::Llm(_) => "llm",
        }
    }
}

/// g as a polynomial: v_i = Σ_k coefficients\[i\]\[k\] · Π_j u_j^exponents\[k\]\[j\].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PolynomialEntry {
    /// P.
    pub degree: usize,
    /// Each feature's exponent of each coordinate, in the features' order.
    pub exponents: Vec<Vec<u32>>,
    /// One row per joint, one coefficient per feature.
    pub coefficients: Vec<Vec<f64>>,
}

/// g as a local linear map of K prototypes: v = Σ_k b_k(x)·(o_k + W_k·(x − c_k)), b_k the
/// normalised Gaussian responsibilities of radius r, truncated at three radii
/// (docs/model-format.md).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LlmEntry {
    /// r, metres.
    pub radius_m: f64,
    /// K, stated before the arrays so that a reader can check it before allocating them.
    pub prototypes: usize,
    /// c_k: K rows of n coordinates, metres.
    pub centres: Vec<Vec<f64>>,
    /// o_k: K rows of m values, the learner's units.
    pub offsets: Vec<Vec<f64>>,
    /// W_k: K matrices of m rows (one per joint) of n values, the learner's units per metre.
    pub matrices: Vec<Vec<Vec<f64>>>,
}

/// Where the model was trained, and how well it did there.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RegionEntry {
    /// X*'s bounding box, [min, max] per observed coordinate, metres.
    #[serde(rename = "box")]
    pub bounds: Vec<[f64; 2]>,
    /// X*'s lattice: points per observed coordinate.
    pub lattice_points: Vec<usize>,
    /// ‖f(g(x*)) − x*‖ over X*'s evaluation points when the model was saved.
    pub error: RegionError,
}

/// The performance error on the trained region, metres.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RegionError {
    pub mean_m: f64,
    pub rms_m: f64,
    pub max_m: f64,
    pub points: usize,
}

/// What learned the model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    pub babble_version: String,
    /// The config, as `babble run` writes `config.toml`.
    pub config: String,
    pub seed: u64,
    pub trial: usize,
    /// The epochs learned; 0 for a model learned online, which has none.
    pub epochs: u64,
    /// `"online"` for a model learned online; absent (or `"batch"`) for one learned in epochs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub learning: Option<String>,
    /// The samples a model learned online was learned from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub samples: Option<u64>,
}

impl Provenance {
    /// Whether the model was learned online.
    pub fn is_online(&self) -> bool {
        self.learning.as_deref() == Some("online")
    }
}
