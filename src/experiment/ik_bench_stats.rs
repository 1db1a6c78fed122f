//! What `bench --ik` reports of one inverse-kinematics method's answers: success against a
//! tolerance, counted from the errors the answers leave, over all targets and over the reachable
//! ones, and the largest joint jump between neighbouring targets of a line.

use serde::Serialize;

/// One method's figures on one set of targets.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MethodStats {
    /// What answered, e.g. "learned + refine".
    pub method: &'static str,
    pub targets: usize,
    pub queries_per_sec: f64,
    /// Targets whose answer reaches within the tolerance.
    pub successes: usize,
    /// `successes` over all targets.
    pub success_share: f64,
    /// Successes among the reachable targets over the reachable targets.
    pub reachable_success_share: f64,
    /// Damped-least-squares steps per query, where the method counts them.
    pub mean_steps: Option<f64>,
    pub mean_error_m: f64,
    pub worst_error_m: f64,
}

/// What a method answered for each target, and how long it took for all of them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Answers {
    /// The distance from each target to where the answer puts the effector, metres.
    pub errors_m: Vec<f64>,
    /// Steps per target, where the method counts them.
    pub steps: Option<Vec<usize>>,
    /// Wall time per query.
    pub seconds_per_query: f64,
}

impl MethodStats {
    /// The figures of `answers`; `reachable[i]` says whether target i was reached by any method.
    pub fn new(
        method: &'static str,
        answers: &Answers,
        reachable: &[bool],
        tolerance_m: f64,
    ) -> Self {
        let errors = &answers.errors_m;
        assert_eq!(errors.len(), reachable.len(), "one error per target");
        let targets = errors.len();
        let hit = |e: f64| e <= tolerance_m;
        let successes = errors.iter().filter(|&&e| hit(e)).count();
        let reachable_count = reachable.iter().filter(|&&r| r).count();
        let reachable_hits = errors
            .iter()
            .zip(reachable)
            .filter(|&(&e, &r)| r && hit(e))
            .count();
        let share = |part: usize, whole: usize| {
            if whole == 0 {
                0.0
            } else {
                part as f64 / whole as f64
            }
        };
        Self {
            method,
            targets,
            queries_per_sec: if answers.seconds_per_query > 0.0 {
                1.0 / answers.seconds_per_query
            } else {
                f64::INFINITY
            },
            successes,
            success_share: share(successes, targets),
            reachable_success_share: share(reachable_hits, reachable_count),
            mean_steps: answers
                .steps
                .as_ref()
                .map(|s| s.iter().sum::<usize>() as f64 / s.len().max(1) as f64),
            mean_error_m: errors.iter().sum::<f64>() / targets.max(1) as f64,
            worst_error_m: errors.iter().copied().fold(0.0, f64::max),
        }
    }
}

/// Which targets some method reached within the tolerance: the union of every method's
/// successes.
pub fn reached_by_any(answers: &[&Answers], targets: usize, tolerance_m: f64) -> Vec<bool> {
    (0..targets)
        .map(|i| answers.iter().any(|a| a.errors_m[i] <= tolerance_m))
        .collect()
}

/// The largest change of any joint between the answers to neighbouring targets (postures of
/// `m` joints each, in physical units), for revolute joints (radians) and prismatic ones
/// (metres, None without any).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct JointJumps {
    pub largest_rad: f64,
    pub largest_m: Option<f64>,
}

impl JointJumps {
    /// Over `postures` (m values each, one posture per target along the line), `prismatic[j]`
    /// saying whether joint j slides.
    pub fn along(postures: &[f64], prismatic: &[bool]) -> Self {
        let m = prismatic.len();
        let mut largest_rad: f64 = 0.0;
        let mut largest_m: Option<f64> = prismatic.iter().any(|&p| p).then_some(0.0);
        let rows: Vec<&[f64]> = postures.chunks_exact(m).collect();
        for pair in rows.windows(2) {
            for (j, &slides) in prismatic.iter().enumerate() {
                let jump = (pair[1][j] - pair[0][j]).abs();
                if slides {
                    largest_m = largest_m.map(|l| l.max(jump));
                } else {
                    largest_rad = largest_rad.max(jump);
                }
            }
        }
        Self {
            largest_rad,
            largest_m,
        }
    }
}

/// `count` targets evenly spaced on the diagonal of the box `bounds`, from its lower corner to
/// its upper one, flattened.
pub fn diagonal(bounds: &[(f64, f64)], count: usize) -> Vec<f64> {
    let mut points = Vec::with_capacity(count * bounds.len());
    for i in 0..count {
        let t = if count > 1 {
            i as f64 / (count - 1) as f64
        } else {
            0.5
        };
        points.extend(bounds.iter().map(|&(lo, hi)| lo + t * (hi - lo)));
    }
    points
}

#[cfg(test)]
mod tests {
    use super::*;

    fn answers(errors_m: &[f64]) -> Answers {
        Answers {
            errors_m: errors_m.to_vec(),
            steps: Some(vec![2; errors_m.len()]),
            seconds_per_query: 1e-6,
        }
    }

    #[test]
    fn success_is_counted_from_the_errors() {
        let a = answers(&[0.0, 0.5e-4, 1e-4, 2e-4, 0.3]);
        let reachable = [true, true, true, true, false];
        let s = MethodStats::new("m", &a, &reachable, 1e-4);
        assert_eq!(s.successes, 3);
        assert_eq!(s.success_share, 0.6);
        assert_eq!(s.reachable_success_share, 0.75);
        assert_eq!(s.mean_steps, Some(2.0));
        assert_eq!(s.worst_error_m, 0.3);
        assert!((s.queries_per_sec - 1e6).abs() < 1e-3);
    }

    #[test]
    fn only_a_reached_target_is_reachable() {
        let a = answers(&[1e-5, 0.2, 0.2]);
        let b = answers(&[0.1, 5e-5, 0.2]);
        assert_eq!(reached_by_any(&[&a, &b], 3, 1e-4), vec![true, true, false]);
    }

    #[test]
    fn jumps_are_per_joint_between_neighbours() {
        // Two joints, the second prismatic; three targets.
        let postures = [0.0, 0.0, 0.1, 0.02, -0.2, 0.01];
        let jumps = JointJumps::along(&postures, &[false, true]);
        assert!((jumps.largest_rad - 0.3).abs() < 1e-12);
        assert_eq!(jumps.largest_m, Some(0.02));
        assert_eq!(
            JointJumps::along(&postures[..4], &[false, false]).largest_m,
            None
        );
    }

    #[test]
    fn the_diagonal_runs_corner_to_corner() {
        let d = diagonal(&[(0.0, 1.0), (-1.0, 1.0)], 3);
        assert_eq!(d, vec![0.0, -1.0, 0.5, 0.0, 1.0, 1.0]);
    }
}
