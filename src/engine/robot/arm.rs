//! A planar arm with revolute joints and its forward kinematics f(q) (eq. 1 for m = 2): the
//! definition the batched kernels in [`super::lanes`] are checked against.

use super::task::Observation;

/// Lower and upper bound applied to every joint angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    /// The smallest angle every joint can take, in radians.
    pub min_rad: f64,
    /// The largest angle every joint can take, in radians.
    pub max_rad: f64,
}

/// A planar serial arm: joint i rotates the rest of the chain; angles are relative, so the
/// absolute direction of segment i is q_1 + ... + q_i. The base sits at the origin and q = 0
/// stretches the arm along +x.
#[derive(Clone, Debug, PartialEq)]
pub struct Arm {
    segments_m: Vec<f64>,
    limits: Option<JointLimits>,
}

impl Arm {
    /// `joints` equal segments adding up to `length_m`.
    pub fn uniform(joints: usize, length_m: f64) -> Self {
        let segment_m = length_m / joints as f64;
        Self {
            segments_m: vec![segment_m; joints],
            limits: None,
        }
    }

    /// An arm with these segment lengths in metres, from base to tip, and no joint limits.
    pub fn with_segments(segments_m: Vec<f64>) -> Self {
        Self {
            segments_m,
            limits: None,
        }
    }

    /// This arm with `limits` on every joint, or with none.
    pub fn with_limits(mut self, limits: Option<JointLimits>) -> Self {
        self.limits = limits;
        self
    }

    /// m, the number of joints, one per segment.
    pub fn joints(&self) -> usize {
        self.segments_m.len()
    }

    /// The segment lengths in metres, from base to tip.
    pub fn segments_m(&self) -> &[f64] {
        &self.segments_m
    }

    /// The limits on every joint, if there are any.
    pub fn limits(&self) -> Option<JointLimits> {
        self.limits
    }

    /// The arm's total length in metres, the sum of its segments.
    pub fn length_m(&self) -> f64 {
        self.segments_m.iter().sum()
    }

    /// The interval motor babbling draws joint angles from: the limits, or [-π, π].
    pub fn joint_range_rad(&self) -> (f64, f64) {
        match self.limits {
            Some(l) => (l.min_rad, l.max_rad),
            None => (-std::f64::consts::PI, std::f64::consts::PI),
        }
    }

    /// Clamps a command to the joint limits: the arm cannot go further, so the executed (and
    /// observed) posture is the clamped one.
    pub fn clamp(&self, q: &mut [f64]) {
        if let Some(l) = self.limits {
            for qi in q {
                *qi = qi.clamp(l.min_rad, l.max_rad);
            }
        }
    }

    /// Effector position (x, y) in metres: f(q) = Σ_i l_i·(cos, sin)(q_1 + … + q_i).
    pub fn effector(&self, q: &[f64]) -> [f64; 2] {
        self.segment_ends(q).last().unwrap_or([0.0, 0.0])
    }

    /// Effector height in metres, `effector(q)[1]` to the bit; cheaper because it needs no
    /// cosines.
    pub fn height(&self, q: &[f64]) -> f64 {
        let mut angle = 0.0;
        let mut y = 0.0;
        for (qi, li) in q.iter().zip(&self.segments_m) {
            angle += qi;
            y += li * angle.sin();
        }
        y
    }

    /// The observed coordinates x = f(q) written into `out` (length `observation.dims()`; z is 0).
    pub fn observe(&self, observation: Observation, q: &[f64], out: &mut [f64]) {
        if observation == Observation::PLANAR_HEIGHT {
            out[0] = self.height(q);
        } else {
            let [x, y] = self.effector(q);
            observation.pick([x, y, 0.0], out);
        }
    }

    /// The end of each segment in turn, the last one the effector: the partial sums of f(q).
    fn segment_ends<'a>(&'a self, q: &'a [f64]) -> impl Iterator<Item = [f64; 2]> + 'a {
        let (mut angle, mut pos) = (0.0, [0.0, 0.0]);
        q.iter().zip(&self.segments_m).map(move |(qi, li)| {
            angle += qi;
            let (s, c) = angle.sin_cos();
            pos = [pos[0] + li * c, pos[1] + li * s];
            pos
        })
    }

    /// Base, every joint and the effector, in order: m + 1 points, for drawing the arm.
    pub fn joint_positions(&self, q: &[f64]) -> Vec<[f64; 2]> {
        std::iter::once([0.0, 0.0])
            .chain(self.segment_ends(q))
            .collect()
    }

    /// Positional Jacobian ∂(x, y)/∂q, row-major 2 × m. Used only by tools that pose the arm
    /// by hand (never by the learner, which knows nothing of f but what it observes).
    pub fn jacobian(&self, q: &[f64]) -> Vec<f64> {
        let m = self.joints();
        let points = self.joint_positions(q);
        let tip = points[m];
        let mut jac = vec![0.0; 2 * m];
        for i in 0..m {
            // Joint i turns everything beyond it about its own position.
            let pivot = points[i];
            jac[i] = -(tip[1] - pivot[1]);
            jac[m + i] = tip[0] - pivot[0];
        }
        jac
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn stretched_arm_reaches_along_x() {
        let arm = Arm::uniform(2, 1.0);
        let p = arm.effector(&[0.0, 0.0]);
        assert!(close(p[0], 1.0) && close(p[1], 0.0));
    }

    #[test]
    fn height_matches_equation_one() {
        // f(q) = 0.5 sin(q1) + 0.5 sin(q1 + q2)
        let arm = Arm::uniform(2, 1.0);
        for &(q1, q2) in &[(0.3, -1.1), (FRAC_PI_2, 0.0), (-2.0, 2.5), (PI, PI)] {
            let expected = 0.5 * q1.sin() + 0.5 * (q1 + q2).sin();
            assert!(close(arm.height(&[q1, q2]), expected));
            assert!(close(arm.effector(&[q1, q2])[1], expected));
        }
    }

    #[test]
    fn height_is_the_effectors_y_to_the_bit() {
        let arm = Arm::with_segments(vec![0.5, 0.3, 0.2, 0.4]);
        for k in 0..200 {
            let q: Vec<f64> = (0..4)
                .map(|i| ((k * 4 + i) as f64 * 0.71).sin() * 4.0)
                .collect();
            assert_eq!(
                arm.height(&q).to_bits(),
                arm.effector(&q)[1].to_bits(),
                "{q:?}"
            );
        }
    }

    #[test]
    fn known_poses() {
        let arm = Arm::uniform(2, 1.0);
        // Straight up.
        let p = arm.effector(&[FRAC_PI_2, 0.0]);
        assert!(close(p[0], 0.0) && close(p[1], 1.0));
        // Elbow bent 90°: first segment along x, second up.
        let p = arm.effector(&[0.0, FRAC_PI_2]);
        assert!(close(p[0], 0.5) && close(p[1], 0.5));
        // Folded back onto the base.
        let p = arm.effector(&[0.7, PI]);
        assert!(p[0].abs() < 1e-12 && p[1].abs() < 1e-12);
        // Three unequal segments.
        let arm = Arm::with_segments(vec![0.5, 0.3, 0.2]);
        let p = arm.effector(&[FRAC_PI_2, -FRAC_PI_2, -FRAC_PI_2]);
        assert!(close(p[0], 0.3) && close(p[1], 0.3));
    }

    #[test]
    fn joint_positions_end_at_effector() {
        let arm = Arm::uniform(5, 1.0);
        let q = [0.1, -0.4, 0.9, 0.2, -0.3];
        let points = arm.joint_positions(&q);
        assert_eq!(points.len(), 6);
        assert_eq!(points[0], [0.0, 0.0]);
        let p = arm.effector(&q);
        assert!(close(points[5][0], p[0]) && close(points[5][1], p[1]));
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let arm = Arm::uniform(3, 1.0);
        let q = [0.4, 0.7, -0.2];
        let jac = arm.jacobian(&q);
        let h = 1e-6;
        for i in 0..3 {
            let mut qp = q;
            qp[i] += h;
            let (a, b) = (arm.effector(&qp), arm.effector(&q));
            assert!(((a[0] - b[0]) / h - jac[i]).abs() < 1e-5);
            assert!(((a[1] - b[1]) / h - jac[3 + i]).abs() < 1e-5);
        }
    }

    #[test]
    fn limits_clamp_commands() {
        let arm = Arm::uniform(2, 1.0).with_limits(Some(JointLimits {
            min_rad: -1.0,
            max_rad: 1.0,
        }));
        let mut q = [2.0, -3.0];
        arm.clamp(&mut q);
        assert_eq!(q, [1.0, -1.0]);
        assert_eq!(arm.joint_range_rad(), (-1.0, 1.0));
    }
}
