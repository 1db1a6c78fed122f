//! Refinement: damped-least-squares steps on the robot's kinematics from a posture towards a
//! target, within the joint limits. From g(x*) it polishes a learned answer; from the home
//! posture it is the numeric IK a learned model is compared with.

use nalgebra::{DMatrix, DVector};

use crate::engine::{Observation, Robot, distance};

/// How far refinement goes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefineOptions {
    /// The most damped-least-squares steps taken.
    pub max_steps: usize,
    /// Stop once the effector is this close to the target, metres.
    pub tolerance_m: f64,
    /// λ of Δq = Jᵀ(JJᵀ + λ²I)⁻¹e, metres: keeps steps bounded near singular postures.
    pub damping_m: f64,
}

impl Default for RefineOptions {
    /// 100 steps, to 0.1 mm, λ = 1 cm.
    fn default() -> Self {
        Self {
            max_steps: 100,
            tolerance_m: 1e-4,
            damping_m: 1e-2,
        }
    }
}

/// Where refinement stopped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Refined {
    /// The steps taken (0 when the start was within the tolerance).
    pub steps: usize,
    /// ‖f(q) − x*‖ at the posture returned, metres.
    pub error_m: f64,
    /// Whether that is within the tolerance.
    pub converged: bool,
}

/// The largest change of one joint in one step, in the robot's learner units: a step stays
/// where the linearisation holds, so refinement does not leap to another branch of solutions.
const MAX_STEP: f64 = 0.25;

/// Refines `q` (the robot's learner units, as `robot.observe` takes them) towards `target` (the
/// observed coordinates) by damped least squares, clamping every step to the joint limits. A
/// joint held at a limit that the step would push further is left out of that step.
pub fn refine(
    robot: &Robot,
    observation: Observation,
    target: &[f64],
    q: &mut [f64],
    options: &RefineOptions,
) -> Refined {
    let (n, m) = (observation.dims(), q.len());
    let mut x = [0.0; 3];
    robot.observe(observation, q, &mut x[..n]);
    let mut error_m = distance(&x[..n], target);
    let mut steps = 0;
    let mut free = vec![true; m];
    let mut moved = q.to_vec();
    // A NaN error (a target of NaN) is not within the tolerance and takes no step.
    while steps < options.max_steps && error_m > options.tolerance_m {
        let jac3 = robot.jacobian(q);
        let e = DVector::from_iterator(n, (0..n).map(|r| target[r] - x[r]));
        free.fill(true);
        let mut dq = DVector::zeros(m);
        // Twice at most: a second time without the joints the first step pushed past a limit.
        for _ in 0..2 {
            let j = DMatrix::from_fn(n, m, |r, c| {
                if free[c] {
                    jac3[observation.axes()[r] * m + c]
                } else {
                    0.0
                }
            });
            let damped = &j * j.transpose()
                + DMatrix::identity(n, n) * (options.damping_m * options.damping_m);
            let Some(y) = damped.lu().solve(&e) else {
                break;
            };
            dq = j.transpose() * y;
            let blocked = held_at_limit(robot, q, &dq, &mut free);
            if !blocked {
                break;
            }
        }
        let largest = dq.amax();
        if !largest.is_finite() || largest == 0.0 {
            break;
        }
        let shrink = (MAX_STEP / largest).min(1.0);
        for ((qi, mi), d) in q.iter().zip(moved.iter_mut()).zip(dq.iter()) {
            *mi = qi + shrink * d;
        }
        robot.clamp(&mut moved);
        q.copy_from_slice(&moved);
        steps += 1;
        robot.observe(observation, q, &mut x[..n]);
        error_m = distance(&x[..n], target);
    }
    Refined {
        steps,
        error_m,
        converged: error_m <= options.tolerance_m,
    }
}

/// Marks the joints at a limit that `dq` pushes further as not free; whether any was newly
/// marked.
fn held_at_limit(robot: &Robot, q: &[f64], dq: &DVector<f64>, free: &mut [bool]) -> bool {
    let mut stepped = q.to_vec();
    for (s, d) in stepped.iter_mut().zip(dq.iter()) {
        *s += d;
    }
    let mut clamped = stepped.clone();
    robot.clamp(&mut clamped);
    let mut newly = false;
    for (c, (s, k)) in stepped.iter().zip(&clamped).enumerate() {
        if free[c] && s != k && q[c] == *k {
            free[c] = false;
            newly = true;
        }
    }
    newly
}
