//! Default home postures (II-F): where exploration starts and what the learner returns to.
//!
//! - height task: q_home = 0, the stretched arm at height 0 (III-B, Fig. 5);
//! - position task: the stretched arm is a singularity of the 2-D task, so the default is a
//!   slightly curved posture: a uniform arc (q_1 = θ0, q_2 = … = q_m = β, β > 0) whose effector
//!   lies at the centre of the target grid X*.

use super::arm::Arm;
use super::task::Task;

/// The default home posture for `task` on `arm`, reaching towards `centre` for the position
/// task (for the height task, `centre` is ignored).
pub(crate) fn default_home(task: Task, arm: &Arm, centre: [f64; 2]) -> Vec<f64> {
    let m = arm.joints();
    match task {
        Task::Height => vec![0.0; m],
        Task::Position => uniform_arc_reaching(arm, centre),
    }
}

/// Uniform arc whose effector is at `goal` (or as close as the arm reaches along its direction).
pub(crate) fn uniform_arc_reaching(arm: &Arm, goal: [f64; 2]) -> Vec<f64> {
    let m = arm.joints();
    let distance_m = goal[0].hypot(goal[1]);
    let direction = goal[1].atan2(goal[0]);
    let arc = |bend: f64| -> Vec<f64> {
        let mut q = vec![bend; m];
        q[0] = 0.0;
        q
    };
    if m == 1 {
        return vec![direction];
    }
    // The chord of the arc shrinks monotonically as the bend grows from 0 to the bend that folds
    // the arc into a closed polygon (2π/m); bisect for the bend whose chord is `distance_m`.
    let chord = |bend: f64| {
        let p = arm.effector(&arc(bend));
        p[0].hypot(p[1])
    };
    let (mut lo, mut hi) = (0.0, 2.0 * std::f64::consts::PI / m as f64);
    if distance_m < chord(0.0) {
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if chord(mid) > distance_m {
                lo = mid
            } else {
                hi = mid
            }
        }
    }
    let mut q = arc(lo);
    let p = arm.effector(&q);
    q[0] = direction - p[1].atan2(p[0]);
    q
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arc_reaches_the_goal_for_any_m() {
        for m in [2, 3, 10, 50] {
            let arm = Arm::uniform(m, 1.0);
            let q = uniform_arc_reaching(&arm, [0.0, 0.6]);
            let p = arm.effector(&q);
            assert!(
                p[0].abs() < 1e-9 && (p[1] - 0.6).abs() < 1e-9,
                "m={m}: {p:?}"
            );
            assert!(
                q[1..].iter().all(|&b| b > 0.0 && b == q[1]),
                "a uniform bend"
            );
        }
    }

    #[test]
    fn height_home_is_stretched() {
        assert_eq!(
            default_home(Task::Height, &Arm::uniform(3, 1.0), [0.0, 0.0]),
            vec![0.0; 3]
        );
    }
}
