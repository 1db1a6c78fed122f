//! The joints of a robot the learner only commands: their limits and home posture in the
//! robot's units, and the units the learner sees them in.

use super::checks;
use super::error::AskTellError;
use crate::engine::JointSpace;

/// A robot's joints as its user describes them, in the robot's units: radians for a revolute
/// joint, metres for a prismatic one.
#[derive(Clone, Debug, PartialEq)]
pub struct Joints {
    /// Each joint's lower limit; `f64::NEG_INFINITY` for none.
    pub lower: Vec<f64>,
    /// Each joint's upper limit; `f64::INFINITY` for none.
    pub upper: Vec<f64>,
    /// The home posture (II-F), one value per joint.
    pub home: Vec<f64>,
    /// Whether the learner sees each joint normalised, q_n ∈ [−1, 1] spanning its limits (as
    /// for the built-in tree robots; needs finite limits), rather than in the robot's units
    /// (as for the planar arm). It sets what `range_normalised`, `noise_joint_rad` and the
    /// learned model's outputs mean.
    pub normalised: bool,
}

impl Joints {
    /// Joints in the robot's units without limits, at home at `home`.
    pub fn unlimited(home: Vec<f64>) -> Self {
        Self {
            lower: vec![f64::NEG_INFINITY; home.len()],
            upper: vec![f64::INFINITY; home.len()],
            home,
            normalised: false,
        }
    }
}

/// Validated joints: the learner's units and its home posture in them.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct JointUnits {
    pub space: JointSpace,
    /// The home posture in learner units.
    pub home: Vec<f64>,
}

impl JointUnits {
    pub fn new(joints: &Joints) -> Result<Self, AskTellError> {
        let m = joints.home.len();
        if m == 0 {
            return Err(AskTellError::NoJoints);
        }
        for (what, values) in [("lower", &joints.lower), ("upper", &joints.upper)] {
            if values.len() != m {
                return Err(AskTellError::WrongLength {
                    what,
                    expected: m,
                    got: values.len(),
                });
            }
        }
        checks::finite("home", &joints.home)?;
        let limits: Vec<(f64, f64)> = joints
            .lower
            .iter()
            .copied()
            .zip(joints.upper.iter().copied())
            .collect();
        for (joint, &(lower, upper)) in limits.iter().enumerate() {
            let refuse = |problem| {
                Err(AskTellError::JointLimits {
                    joint,
                    lower,
                    upper,
                    problem,
                })
            };
            if lower.is_nan()
                || upper.is_nan()
                || lower == f64::INFINITY
                || upper == f64::NEG_INFINITY
            {
                return refuse("are not numbers or infinite on the wrong side");
            }
            if lower > upper {
                return refuse("are reversed");
            }
            if joints.normalised && !(lower.is_finite() && upper.is_finite() && lower < upper) {
                return refuse("must be finite and apart for normalised joints");
            }
        }
        let (space, home) = if joints.normalised {
            let space = JointSpace::normalised(&limits);
            let home = space.to_learner(&joints.home);
            (space, home)
        } else {
            let limits: Vec<Option<(f64, f64)>> = limits.into_iter().map(Some).collect();
            (JointSpace::physical(&limits), joints.home.clone())
        };
        Ok(Self { space, home })
    }

    /// m.
    pub fn joints(&self) -> usize {
        self.home.len()
    }

    /// Rows of learner values as the robot's values.
    pub fn to_robot(&self, rows: &[f64]) -> Vec<f64> {
        if !self.space.is_normalised() {
            return rows.to_vec();
        }
        let scale = self.space.scale();
        rows.chunks_exact(scale.len())
            .flat_map(|q| self.space.to_physical(q))
            .collect()
    }
}
