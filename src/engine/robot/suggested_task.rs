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
//! - **Observed coordinates**: those the effector moves along at all (over the candidate
//!   postures); a robot whose effector stays in a plane, such as a double pendulum, observes
//!   the two coordinates of that plane, and its manipulability and reach are judged in them.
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
    /// The coordinates of the effector that move at all: the ones to observe.
    pub observation: Observation,
    /// √det(J·Jᵀ) of the observed coordinates at home, J in metres per radian (or per metre).
    pub manipulability: f64,
    /// X*'s box, (min, max) in metres for x, y and z.
    pub bounds: [(f64, f64); 3],
    /// The share of X*'s targets that are reachable (1 when shrinking found a box).
    pub reachable_share: f64,
}

/// The task [`SuggestedTask`] describes, for a tree robot (a planar arm keeps the paper's).
pub fn suggest(robot: &Robot) -> SuggestedTask {
    let candidates = home_candidates(robot);
    let observation = moving_axes(robot, &candidates);
    let home = best_home(robot, observation, candidates);
    let manipulability = manipulability(robot, observation, &home);
    let centre = robot.effector(&home);
    let mut half_m = (0.1 * robot.reach_m(&home)).clamp(1e-3, MAX_HALF_EDGE_M);
    let cube = |half_m: f64| -> [(f64, f64); 3] {
        std::array::from_fn(|k| (centre[k] - half_m, centre[k] + half_m))
    };
    let mut bounds = cube(half_m);
    let mut share = reachable_share(robot, observation, &home, &lattice(&bounds, observation));
    for _ in 0..SHRINK_STEPS {
        if share >= 1.0 {
            break;
        }
        half_m *= 0.75;
        bounds = cube(half_m);
        share = reachable_share(robot, observation, &home, &lattice(&bounds, observation));
    }
    SuggestedTask {
        home,
        observation,
        manipulability,
        bounds,
        reachable_share: share,
    }
}

/// The [`LATTICE_POINTS`]ⁿ targets spanning `bounds` on the observed axes, flattened.
fn lattice(bounds: &[(f64, f64); 3], observation: Observation) -> Vec<f64> {
    let at =
        |(lo, hi): (f64, f64), i: usize| lo + (hi - lo) * i as f64 / (LATTICE_POINTS - 1) as f64;
    let axes = observation.axes();
    let count = LATTICE_POINTS.pow(axes.len() as u32);
    let mut targets = Vec::with_capacity(axes.len() * count);
    for index in 0..count {
        let mut rest = index;
        for &axis in axes {
            targets.push(at(bounds[axis], rest % LATTICE_POINTS));
            rest /= LATTICE_POINTS;
        }
    }
    targets
}

/// q = 0 clamped into the limits, then [`HOME_CANDIDATES`] draws, in learner units.
fn home_candidates(robot: &Robot) -> Vec<Vec<f64>> {
    let Some(tree) = robot.as_tree() else {
        return vec![vec![0.0; robot.joints()]];
    };
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let mut candidates = vec![tree.space.to_learner(&tree.zero_posture())];
    for _ in 0..HOME_CANDIDATES {
        let physical: Vec<f64> = tree
            .tree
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
            .collect();
        candidates.push(tree.space.to_learner(&physical));
    }
    candidates
}

/// The coordinates the effector moves along at any of `candidates` (all three if none).
fn moving_axes(robot: &Robot, candidates: &[Vec<f64>]) -> Observation {
    let mut motion = [0.0f64; 3];
    for q in candidates {
        let jac = physical_jacobian(robot, q);
        for (k, row) in jac.chunks_exact(q.len().max(1)).enumerate() {
            motion[k] += row.iter().map(|d| d * d).sum::<f64>();
        }
    }
    let largest = motion.iter().copied().fold(0.0, f64::max);
    let axes: Vec<usize> = (0..3).filter(|&k| motion[k] > 1e-12 * largest).collect();
    Observation::new(&axes).unwrap_or(Observation::SPATIAL)
}

/// The candidate of largest manipulability in the observed coordinates; the first on a tie.
fn best_home(robot: &Robot, observation: Observation, candidates: Vec<Vec<f64>>) -> Vec<f64> {
    let mut best: Option<(Vec<f64>, f64)> = None;
    for q in candidates {
        let w = manipulability(robot, observation, &q);
        if best.as_ref().is_none_or(|(_, best_w)| w > *best_w) {
            best = Some((q, w));
        }
    }
    best.map(|(q, _)| q)
        .unwrap_or_else(|| vec![0.0; robot.joints()])
}

/// ∂p/∂q at `q` (learner units), row-major 3 × m, per radian or metre of each joint.
fn physical_jacobian(robot: &Robot, q: &[f64]) -> Vec<f64> {
    let m = q.len();
    let mut jac = robot.jacobian(q);
    if let Some(tree) = robot.as_tree() {
        for row in jac.chunks_exact_mut(m.max(1)) {
            for (d, (_, half)) in row.iter_mut().zip(tree.space.scale()) {
                *d /= half;
            }
        }
    }
    jac
}

/// √det(J·Jᵀ) of the observed coordinates at `q` (learner units), J per radian or metre.
pub fn manipulability(robot: &Robot, observation: Observation, q: &[f64]) -> f64 {
    let m = q.len();
    let jac = physical_jacobian(robot, q);
    let n = observation.dims();
    let row = |r: usize| &jac[observation.axes()[r] * m..][..m];
    let jjt = Matrix3::from_fn(|r, c| {
        if r < n && c < n {
            row(r).iter().zip(row(c)).map(|(a, b)| a * b).sum::<f64>()
        } else if r == c {
            1.0
        } else {
            0.0
        }
    });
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
    use crate::engine::robot::test_robots::normalised_test_file;

    fn arm4() -> Robot {
        normalised_test_file("arm4.urdf", "hand", [0.2, 0.0, 0.0])
    }

    #[test]
    fn the_suggested_home_bends_the_arm_and_its_cube_is_reachable() {
        let robot = arm4();
        let task = suggest(&robot);
        let zero_w = manipulability(&robot, Observation::SPATIAL, &vec![0.0; robot.joints()]);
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
        assert_eq!(task.observation, Observation::SPATIAL, "it moves in 3-D");
        let centre = robot.effector(&task.home);
        for (k, (lo, hi)) in task.bounds.iter().enumerate() {
            assert!((0.5 * (lo + hi) - centre[k]).abs() < 1e-12);
            assert!(hi > lo);
        }
        assert_eq!(suggest(&robot), task, "the same every time");
    }

    /// A robot whose effector stays in the x–y plane observes x and y, and its square of
    /// targets is reached; judged in 3-D, its manipulability would be 0 everywhere.
    #[test]
    fn a_planar_robot_observes_its_plane() {
        let robot = normalised_test_file("planar3.urdf", "tip", [0.0; 3]);
        let task = suggest(&robot);
        assert_eq!(task.observation, Observation::PLANAR_POSITION);
        assert!(task.manipulability > 0.0);
        assert_eq!(
            manipulability(&robot, Observation::SPATIAL, &task.home),
            0.0
        );
        assert_eq!(task.reachable_share, 1.0);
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
