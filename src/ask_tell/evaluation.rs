//! g(x*) for targets as the robot is to execute it, and the performance error (eq. 3) from
//! what those postures reached, for a learner that cannot compute f itself.

use super::checks;
use super::error::AskTellError;
use super::joints::JointUnits;
use crate::engine::learn::metrics::DistanceSums;
use crate::engine::robot::command_space::CommandSpace;
use crate::engine::{InverseEstimate, PerformanceError};

/// g(x*) for each of `targets`' rows of n, joint limits applied, rows of m in the robot's
/// units.
pub(crate) fn postures(
    model: &dyn InverseEstimate,
    units: &JointUnits,
    targets: &[f64],
    n: usize,
) -> Result<Vec<f64>, AskTellError> {
    let rows = checks::rows("the targets", targets, n, None)?;
    let m = units.joints();
    let mut postures = vec![0.0; checks::capacity("the postures", rows, m)?];
    let mut scratch = Vec::new();
    for (target, q) in targets.chunks_exact(n).zip(postures.chunks_exact_mut(m)) {
        model.estimate(target, &mut scratch, q);
        units.space.clamp(q);
    }
    Ok(units.to_robot(&postures))
}

/// The performance error of points `reached`, one row of n per row of `targets`.
pub(crate) fn error(
    reached: &[f64],
    targets: &[f64],
    n: usize,
) -> Result<PerformanceError, AskTellError> {
    checks::rows("the reached points", reached, n, Some(targets.len() / n))?;
    let mut distances = DistanceSums::default();
    for (x, target) in reached.chunks_exact(n).zip(targets.chunks_exact(n)) {
        distances.add(x, target);
    }
    Ok(distances.error())
}
