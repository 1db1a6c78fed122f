//! Posing a robot by hand: damped least squares on the true kinematics, used by tools (the
//! window's drag of the home posture), never by the learner, which knows nothing of f but
//! what it observes.

use nalgebra::{DMatrix, DVector};

use super::kinematics::Robot;

/// λ of Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e, in metres: keeps steps bounded near singular postures.
const DAMPING_M: f64 = 0.05;

/// Moves `q` (learner units) so that the effector's coordinates `axes` approach `goal`
/// (metres, indexed by coordinate), with `iterations` half steps of damped least squares.
/// Planar angles stay in [−π, π]; a tree robot's joints stay inside their limits.
pub fn pose_towards(
    robot: &Robot,
    q: &mut [f64],
    goal: [f64; 3],
    axes: &[usize],
    iterations: usize,
) {
    let m = q.len();
    for _ in 0..iterations {
        let tip = robot.effector(q);
        let jac = robot.jacobian(q);
        let j = DMatrix::from_fn(axes.len(), m, |r, c| jac[axes[r] * m + c]);
        let e = DVector::from_iterator(axes.len(), axes.iter().map(|&a| goal[a] - tip[a]));
        let gram =
            &j * j.transpose() + DMatrix::identity(axes.len(), axes.len()) * DAMPING_M.powi(2);
        let Some(u) = gram.lu().solve(&e) else {
            break;
        };
        let step = j.transpose() * u;
        for (qi, d) in q.iter_mut().zip(step.iter()) {
            *qi += 0.5 * d;
            if robot.is_planar() {
                *qi = qi.clamp(-std::f64::consts::PI, std::f64::consts::PI);
            }
        }
        robot.clamp(q);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::robot::arm::Arm;
    use crate::engine::robot::test_robots::humanoid_normalised;

    /// ∂p/∂q of `robot` at `q` against central differences, in every coordinate.
    fn assert_jacobian_matches(robot: &Robot, q: &[f64]) {
        let m = q.len();
        let jac = robot.jacobian(q);
        let h = 1e-6;
        for i in 0..m {
            let (mut up, mut down) = (q.to_vec(), q.to_vec());
            up[i] += h;
            down[i] -= h;
            let (a, b) = (robot.effector(&up), robot.effector(&down));
            for k in 0..3 {
                let numeric = (a[k] - b[k]) / (2.0 * h);
                assert!(
                    (numeric - jac[k * m + i]).abs() < 1e-6,
                    "∂p{k}/∂q{i}: {numeric} vs {}",
                    jac[k * m + i]
                );
            }
        }
    }

    #[test]
    fn planar_jacobian_matches_finite_differences() {
        let robot = Robot::Planar(Arm::with_segments(vec![0.5, 0.3, 0.2]));
        assert_jacobian_matches(&robot, &[0.4, 0.7, -0.2]);
    }

    #[test]
    fn tree_jacobian_in_normalised_units_matches_finite_differences() {
        let robot = humanoid_normalised();
        let q: Vec<f64> = (0..15).map(|i| (0.37 * i as f64).sin() * 0.8).collect();
        assert_jacobian_matches(&robot, &q);
    }

    #[test]
    fn posing_reaches_a_reachable_goal() {
        let robot = Robot::Planar(Arm::uniform(3, 1.0));
        let mut q = vec![0.3, 0.5, 0.4];
        let goal = [0.2, 0.6, 0.0];
        for _ in 0..20 {
            pose_towards(&robot, &mut q, goal, &[0, 1], 5);
        }
        let p = robot.effector(&q);
        assert!(
            (p[0] - 0.2).abs() < 1e-3 && (p[1] - 0.6).abs() < 1e-3,
            "{p:?}"
        );
    }
}
