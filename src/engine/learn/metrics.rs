//! Performance error (eq. 3): how far f(g(x*)) lands from x*, over the evaluation set.

use crate::engine::learn::model::inverse_estimate::InverseEstimate;
use crate::engine::robot::kinematics::Robot;
use crate::engine::robot::task::Observation;

/// Distances ‖f(g(x*)) − x*‖ over the evaluation set, in metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PerformanceError {
    /// The mean distance over the evaluation set, in metres.
    pub mean_m: f64,
    /// The root mean square distance in metres, √(E^X / K) over the K targets (eq. 3).
    pub rms_m: f64,
}

impl PerformanceError {
    /// Whether both the mean and the root mean square are finite.
    pub fn is_finite(&self) -> bool {
        self.mean_m.is_finite() && self.rms_m.is_finite()
    }
}

/// ‖a − b‖, the Euclidean distance of two points, in their unit.
pub fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(a, b)| (a - b) * (a - b))
        .sum::<f64>()
        .sqrt()
}

/// The posture the estimate commands for `target`, as the robot executes it (joint limits
/// applied); `scratch` is the estimate's working memory, `q` receives m joint values.
pub fn commanded(
    robot: &Robot,
    model: &(impl InverseEstimate + ?Sized),
    target: &[f64],
    scratch: &mut Vec<f64>,
    q: &mut [f64],
) {
    model.estimate(target, scratch, q);
    robot.clamp(q);
}

/// Evaluates the estimate without noise or perturbation at every point of `points`
/// (flattened, n per point). Joint limits apply, as they would on the arm.
pub fn performance_error(
    robot: &Robot,
    observation: Observation,
    model: &(impl InverseEstimate + ?Sized),
    points: &[f64],
) -> PerformanceError {
    let n = observation.dims();
    let mut scratch = Vec::new();
    let mut q = vec![0.0; model.joints()];
    let mut x = [0.0; 3];
    let mut distances = DistanceSums::default();
    for target in points.chunks_exact(n) {
        commanded(robot, model, target, &mut scratch, &mut q);
        robot.observe(observation, &q, &mut x[..n]);
        distances.add(&x[..n], target);
    }
    distances.error()
}

/// The sums a [`PerformanceError`] is made of, one reached point and its target at a time.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct DistanceSums {
    sum: f64,
    sum_sq: f64,
    count: usize,
}

impl DistanceSums {
    /// Adds ‖reached − target‖.
    pub(crate) fn add(&mut self, reached: &[f64], target: &[f64]) {
        let d2: f64 = reached
            .iter()
            .zip(target)
            .map(|(a, b)| (a - b) * (a - b))
            .sum();
        self.sum += d2.sqrt();
        self.sum_sq += d2;
        self.count += 1;
    }

    /// The mean and root mean square of the distances added.
    pub(crate) fn error(&self) -> PerformanceError {
        let count = self.count as f64;
        PerformanceError {
            mean_m: self.sum / count,
            rms_m: (self.sum_sq / count).sqrt(),
        }
    }
}

/// What f(g(x*)) reaches at each point: for drawing the reached grid and for coverage checks.
pub fn reached(
    robot: &Robot,
    observation: Observation,
    model: &(impl InverseEstimate + ?Sized),
    points: &[f64],
) -> Vec<f64> {
    let n = observation.dims();
    let mut scratch = Vec::new();
    let mut q = vec![0.0; model.joints()];
    let mut out = vec![0.0; points.len()];
    for (target, x) in points.chunks_exact(n).zip(out.chunks_exact_mut(n)) {
        commanded(robot, model, target, &mut scratch, &mut q);
        robot.observe(observation, &q, x);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::learn::model::features::PolynomialFeatures;
    use crate::engine::learn::model::inverse::InverseModel;

    #[test]
    fn constant_estimate_error_is_mean_distance() {
        // g(x) = 0 stretches the arm: height 0 for every target.
        let robot = Robot::Planar(crate::engine::Arm::uniform(2, 1.0));
        let model = InverseModel::at_home(PolynomialFeatures::new(1, 3), &[0.0, 0.0]);
        let e = performance_error(
            &robot,
            Observation::PLANAR_HEIGHT,
            &model,
            &[-1.0, 0.0, 0.5],
        );
        assert!((e.mean_m - 0.5).abs() < 1e-12);
        assert!((e.rms_m - (1.25f64 / 3.0).sqrt()).abs() < 1e-12);
    }
}
