//! A task chosen from a robot's kinematics, for a robot that brings none: a home posture away
//! from singularities and limits, and a box X* around its effector that the robot can reach.
//!
//! - **Home**: of [`HOME_CANDIDATES`] postures drawn with a fixed seed in the middle half of
//!   each joint's limits (±π/2 for a joint without limits, ±5 cm for a prismatic one), and the
//!   posture q = 0 clamped into the limits, the one of largest manipulability √det(J·Jᵀ) of the
//!   effector position, J in metres per radian (per metre for prismatic joints). A stretched
//!   arm (det = 0) is never chosen while any posture bends it.
//! - **X***: a cube of [`LATTICE_POINTS`]³ targets centred on the home effector, half-edge a
//!   tenth of the robot's reach but at most [`MAX_HALF_EDGE_M`] (the paper's humanoid cube is
//!   20 cm), shrunk by a quarter at a time (at most [`SHRINK_STEPS`] times) until every target
//!   is reachable.
//! - **Reachable**: a target is, when damped least squares from the home posture, within the
//!   joint limits, brings the effector to [`REACHED_M`] of it. This finds postures near the home
//!   posture's branch, which is where goal babbling from that home looks for them.

use nalgebra::{Matrix3, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::engine::robot::kinematics::Robot;
use crate::engine::robot::task::Observation;
use crate::engine::robot::tree::joints::JointKind;

/// Postures drawn for the home posture, besides q = 0.
pub const HOME_CANDIDATES: usize = 128;

/// Targets per axis of the suggested X*.
pub const LATTICE_POINTS: usize = 5;

/// The largest half-edge of the suggested cube, in metres.
pub const MAX_HALF_EDGE_M: f64 = 0.1;

/// How many times the cube is shrunk, at most, to make every target reachable.
pub const SHRINK_STEPS: usize = 6;

/// How close the effector must come to a target for it to count as reachable, in metres.
pub const REACHED_M: f64 = 1e-3;

/// Damped least-squares steps per target.
const IK_STEPS: usize = 100;

/// The damping λ of each step, in metres.
const IK_DAMPING_M: f64 = 1e-3;

/// What a robot's kinematics suggest for learning its inverse kinematics.
#[derive(Clone, Debug, PartialEq)]
pub struct SuggestedTask {
    /// The home posture, in learner units.
    pub home: Vec<f64>,
    /// √det(J·Jᵀ) of the effector position at home, J in metres per radian (or per metre).
    pub manipulability: f64,
    /// X*'s box, (min, max) in metres for x, y and z.
    pub bounds: [(f64, f64); 3],
    /// The share of X*'s targets that are reachable (1 when shrinking found a box).
    pub reachable_share: f64,
}

/// The task [`SuggestedTask`] describes, for a tree robot (a planar arm keeps the paper's).
pub fn suggest(robot: &Robot) -> SuggestedTask {
    let home = suggest_home(robot);
    let manipulability = manipulability(robot, &home);
    let centre = robot.effector(&home);
    let mut half_m = (0.1 * robot.reach_m(&home)).clamp(1e-3, MAX_HALF_EDGE_M);
    let cube = |half_m: f64| -> [(f64, f64); 3] {
        std::array::from_fn(|k| (centre[k] - half_m, centre[k] + half_m))
    };
    let mut bounds = cube(half_m);
    let mut share = reachable_share(robot, Observation::SPATIAL, &home, &lattice(&bounds));
    for _ in 0..SHRINK_STEPS {
        if share >= 1.0 {
            break;
        }
        half_m *= 0.75;
        bounds = cube(half_m);
        share = reachable_share(robot, Observation::SPATIAL, &home, &lattice(&bounds));
    }
    SuggestedTask {
        home,
        manipulability,
        bounds,
        reachable_share: share,
    }
}

/// The [`LATTICE_POINTS`]³ targets spanning `bounds`, flattened (x, y, z per target).
fn lattice(bounds: &[(f64, f64); 3]) -> Vec<f64> {
    let at =
        |(lo, hi): (f64, f64), i: usize| lo + (hi - lo) * i as f64 / (LATTICE_POINTS - 1) as f64;
    let mut targets = Vec::with_capacity(3 * LATTICE_POINTS.pow(3));
    for i in 0..LATTICE_POINTS {
        for j in 0..LATTICE_POINTS {
            for k in 0..LATTICE_POINTS {
                targets.extend([at(bounds[0], i), at(bounds[1], j), at(bounds[2], k)]);
            }
        }
    }
    targets
}

/// The candidate of largest manipulability: q = 0 clamped, then [`HOME_CANDIDATES`] draws.
fn suggest_home(robot: &Robot) -> Vec<f64> {
    let Some(tree) = robot.as_tree() else {
        return vec![0.0; robot.joints()];
    };
    let mut zero = vec![0.0f64; robot.joints()];
    for (q, joint) in zero.iter_mut().zip(tree.tree.active()) {
        if let Some((lo, hi)) = joint.limits {
            *q = q.clamp(lo, hi);
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let draws = (0..HOME_CANDIDATES).map(|_| {
        tree.tree
            .active()
            .iter()
            .map(|joint| {
                let u: f64 = rng.random_range(-0.5..=0.5);
                match (joint.limits, joint.kind) {
                    (Some((lo, hi)), _) => 0.5 * (lo + hi) + u * (hi - lo) * 0.5,
                    (None, JointKind::Prismatic) => 0.1 * u,
                    (None, _) => std::f64::consts::PI * u,
                }
            })
            .collect::<Vec<f64>>()
    });
    let mut best = tree.space.to_learner(&zero);
    let mut best_w = manipulability(robot, &best);
    for physical in draws.collect::<Vec<_>>() {
        let q = tree.space.to_learner(&physical);
        let w = manipulability(robot, &q);
        if w > best_w {
            (best, best_w) = (q, w);
        }
    }
    best
}

/// √det(J·Jᵀ) of the effector position at `q` (learner units), J per radian or metre.
pub fn manipulability(robot: &Robot, q: &[f64]) -> f64 {
    let m = q.len();
    let mut jac = robot.jacobian(q);
    if let Some(tree) = robot.as_tree() {
        for row in jac.chunks_exact_mut(m) {
            for (d, (_, half)) in row.iter_mut().zip(tree.space.scale()) {
                *d /= half;
            }
        }
    }
    let jjt = Matrix3::from_fn(|r, c| (0..m).map(|k| jac[r * m + k] * jac[c * m + k]).sum::<f64>());
    jjt.determinant().max(0.0).sqrt()
}

/// The share of `targets` (n = `observation.dims()` values each) that damped least squares
/// from `home` reaches within [`REACHED_M`], keeping the joints within their limits.
pub fn reachable_share(
    robot: &Robot,
    observation: Observation,
    home: &[f64],
    targets: &[f64],
) -> f64 {
    let n = observation.dims();
    let count = targets.len() / n.max(1);
    if count == 0 {
        return 1.0;
    }
    let reached = targets
        .chunks_exact(n)
        .filter(|target| reach_error_m(robot, observation, home, target) <= REACHED_M)
        .count();
    reached as f64 / count as f64
}

/// How close damped least squares from `home` brings the observed coordinates to `target`.
fn reach_error_m(robot: &Robot, observation: Observation, home: &[f64], target: &[f64]) -> f64 {
    let (n, m) = (observation.dims(), home.len());
    let mut q = home.to_vec();
    let mut x = vec![0.0; n];
    let mut error_m = f64::INFINITY;
    for _ in 0..IK_STEPS {
        robot.observe(observation, &q, &mut x);
        let e = Vector3::from_fn(|r, _| if r < n { target[r] - x[r] } else { 0.0 });
        error_m = e.norm();
        if error_m <= 0.1 * REACHED_M {
            break;
        }
        let jac = robot.jacobian(&q);
        let row = |r: usize| &jac[observation.axes()[r] * m..][..m];
        let damping = IK_DAMPING_M * IK_DAMPING_M;
        let a = Matrix3::from_fn(|r, c| {
            if r < n && c < n {
                let dot: f64 = row(r).iter().zip(row(c)).map(|(a, b)| a * b).sum();
                dot + if r == c { damping } else { 0.0 }
            } else if r == c {
                1.0
            } else {
                0.0
            }
        });
        let Some(y) = a.lu().solve(&e) else { break };
        for (k, qk) in q.iter_mut().enumerate() {
            *qk += (0..n).map(|r| row(r)[k] * y[r]).sum::<f64>();
        }
        robot.clamp(&mut q);
    }
    error_m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::urdf::{self, RobotSpec};
    use crate::engine::{JointSpace, TreeRobot};

    fn arm4() -> Robot {
        let text = std::fs::read_to_string("tests/robots/arm4.urdf").expect("test robot");
        let spec = RobotSpec {
            effector_link: "hand".into(),
            effector_point: [0.2, 0.0, 0.0],
            active_joints: None,
            frozen_joints: Vec::new(),
        };
        let tree = urdf::load_tree(&text, &spec).expect("loads");
        let limits: Vec<(f64, f64)> = tree
            .active()
            .iter()
            .map(|j| j.limits.unwrap_or((-1.0, 1.0)))
            .collect();
        let space = JointSpace::normalised(&limits);
        Robot::Tree(std::sync::Arc::new(TreeRobot {
            name: "arm4".into(),
            tree,
            space,
        }))
    }

    #[test]
    fn the_suggested_home_bends_the_arm_and_its_cube_is_reachable() {
        let robot = arm4();
        let task = suggest(&robot);
        let zero_w = manipulability(&robot, &vec![0.0; robot.joints()]);
        assert!(
            task.manipulability > zero_w,
            "{} ≤ {zero_w}",
            task.manipulability
        );
        assert!(
            task.home.iter().all(|q| q.abs() <= 0.5 + 1e-12),
            "{:?}",
            task.home
        );
        assert_eq!(task.reachable_share, 1.0);
        let centre = robot.effector(&task.home);
        for (k, (lo, hi)) in task.bounds.iter().enumerate() {
            assert!((0.5 * (lo + hi) - centre[k]).abs() < 1e-12);
            assert!(hi > lo);
        }
        assert_eq!(suggest(&robot), task, "the same every time");
    }

    #[test]
    fn targets_out_of_reach_are_counted_as_such() {
        let robot = arm4();
        let home = vec![0.1; robot.joints()];
        let near = robot.effector(&home);
        let far = [near[0] + 100.0, near[1], near[2]];
        let targets: Vec<f64> = near.iter().chain(&far).copied().collect();
        assert_eq!(
            reachable_share(&robot, Observation::SPATIAL, &home, &targets),
            0.5
        );
    }
}
