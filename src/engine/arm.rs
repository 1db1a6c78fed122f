//! Planar arm with revolute joints: forward kinematics f(q) (eq. 1 for m = 2).

use serde::{Deserialize, Serialize};
use wide::f64x4;

use super::avx512::Avx512;
use super::kinematics::Observation;
use super::sin_cos::{GuardedSinCos, exact_sin_cos};
#[cfg(target_arch = "x86_64")]
use super::sin_cos_x8::Guarded8;

/// What the learner is asked to do: reach heights along a line (n = 1) or points of a target
/// lattice (n = 1 to 3, the coordinates chosen by an `Observation`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Task {
    /// The effector's height (the paper's Fig. 1 and III-B): y of a planar arm, z in 3-D.
    Height,
    /// The effector's position on the observed coordinates (III-C, IV-D).
    Position,
}

impl Task {
    pub fn name(self) -> &'static str {
        match self {
            Task::Height => "height",
            Task::Position => "position",
        }
    }
}

/// Lower and upper bound applied to every joint angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    pub min_rad: f64,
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

    pub fn with_segments(segments_m: Vec<f64>) -> Self {
        Self {
            segments_m,
            limits: None,
        }
    }

    pub fn with_limits(mut self, limits: Option<JointLimits>) -> Self {
        self.limits = limits;
        self
    }

    pub fn joints(&self) -> usize {
        self.segments_m.len()
    }

    pub fn segments_m(&self) -> &[f64] {
        &self.segments_m
    }

    pub fn limits(&self) -> Option<JointLimits> {
        self.limits
    }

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

    /// Effector position (x, y) in metres.
    pub fn effector(&self, q: &[f64]) -> [f64; 2] {
        let mut angle = 0.0;
        let mut pos = [0.0, 0.0];
        for (qi, li) in q.iter().zip(&self.segments_m) {
            angle += qi;
            let (s, c) = angle.sin_cos();
            pos[0] += li * c;
            pos[1] += li * s;
        }
        pos
    }

    /// Effector height in metres; cheaper than `effector` because it needs no cosines.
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

    /// Observes many commands at once: `commands` holds rows of m angles, `out` receives rows
    /// of n observed values. Four rows go through the chain together so that the sines and
    /// cosines, where a learner would otherwise spend most of its time, run as SIMD lanes.
    /// (Eight rows at a time, two vectors sharing each loaded constant, measured slower.)
    pub fn observe_batch(&self, observation: Observation, commands: &[f64], out: &mut [f64]) {
        let (m, n) = (self.joints(), observation.dims());
        let rows = out.len() / n;
        let x8 = Avx512::detect();
        let mut r = 0;
        while r + 4 <= rows {
            let lanes = self.chain_lanes(x8, &commands[r * m..(r + 4) * m]);
            write_lanes(observation, lanes, &mut out[r * n..(r + 4) * n]);
            r += 4;
        }
        for r in r..rows {
            self.observe(
                observation,
                &commands[r * m..(r + 1) * m],
                &mut out[r * n..(r + 1) * n],
            );
        }
    }

    /// The effector (x, y) of four rows of m angles, one row per lane: the sums of the same
    /// terms in the same order as [`Arm::effector`]'s, each product added unrounded (a fused
    /// multiply-add).
    #[inline(always)]
    fn chain_lanes(&self, x8: Option<Avx512>, commands: &[f64]) -> (f64x4, f64x4) {
        let m = self.joints();
        let rows: [&[f64]; 4] = std::array::from_fn(|k| &commands[k * m..(k + 1) * m]);
        self.chain(x8, |i| f64x4::new(rows.map(|row| row[i])))
    }

    /// Observes groups of four samples held in lanes: `q` holds m vectors per group (joint
    /// i's four angles), `out` receives n vectors per group. With AVX-512 the groups go two at
    /// a time (`observe_lanes_x8`); the bits are the four-lane chain's.
    pub fn observe_lanes(&self, observation: Observation, q: &[f64x4], out: &mut [f64x4]) {
        #[cfg(target_arch = "x86_64")]
        if let Some(proof) = Avx512::detect() {
            // SAFETY: `proof` exists only where the CPU runs AVX-512F.
            unsafe { self.observe_lanes_x8(proof, observation, q, out) };
            return;
        }
        self.observe_lanes_x4(observation, q, out);
    }

    /// [`Arm::observe_lanes`] on four lanes, a group at a time.
    pub(super) fn observe_lanes_x4(
        &self,
        observation: Observation,
        q: &[f64x4],
        out: &mut [f64x4],
    ) {
        let (m, n) = (self.joints(), observation.dims());
        for (q, out) in q.chunks_exact(m).zip(out.chunks_exact_mut(n)) {
            write_effector(observation, self.chain(None, |i| q[i]), out);
        }
    }

    /// The effector (x, y) of four samples, joint i's angles given by `angles(i)`, with
    /// eight-lane sines where `x8` is given and four-lane ones otherwise: the same bits either
    /// way. Callers ask the CPU once, before their loop over the groups.
    ///
    /// (The bounds check of `angles(i)` also keeps the compiler from loading the sine's
    /// constants into registers before the loop, which it would then spill: without it the
    /// loop takes more instructions, not fewer.)
    #[inline(always)]
    fn chain(&self, x8: Option<Avx512>, angles: impl Fn(usize) -> f64x4) -> (f64x4, f64x4) {
        #[cfg(target_arch = "x86_64")]
        if let Some(proof) = x8 {
            // SAFETY: `proof` exists only where the CPU runs AVX-512F.
            return unsafe { self.chain_by_pairs(proof, &angles) }
                .unwrap_or_else(|| self.chain_exact(&angles));
        }
        #[cfg(not(target_arch = "x86_64"))]
        let _ = x8;
        let mut fast = GuardedSinCos::default();
        let effector = self.chain_with(&angles, |angle| fast.eval(angle));
        if fast.all_in_range() {
            effector
        } else {
            self.chain_exact(&angles)
        }
    }

    /// [`Arm::chain_with`] with the sines and cosines of two joints at a time in one
    /// eight-lane evaluation: the same operations on every lane, so the same bits. `None`
    /// where a lane fell outside the fast sine's range.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f")]
    pub(super) fn chain_by_pairs(
        &self,
        proof: Avx512,
        angles: &impl Fn(usize) -> f64x4,
    ) -> Option<(f64x4, f64x4)> {
        let mut fast = Guarded8::new(proof);
        let mut angle = f64x4::ZERO;
        let (mut x, mut y) = (f64x4::ZERO, f64x4::ZERO);
        let pairs = self.segments_m.chunks_exact(2);
        let last = pairs.remainder().first();
        for (p, pair) in pairs.enumerate() {
            let first = angle + angles(2 * p);
            angle = first + angles(2 * p + 1);
            let ((s0, c0), (s1, c1)) = fast.eval_pair(first, angle);
            let (l0, l1) = (f64x4::splat(pair[0]), f64x4::splat(pair[1]));
            x = c0.mul_add(l0, x);
            y = s0.mul_add(l0, y);
            x = c1.mul_add(l1, x);
            y = s1.mul_add(l1, y);
        }
        if let Some(&l) = last {
            angle += angles(self.segments_m.len() - 1);
            let ((s, c), _) = fast.eval_pair(angle, angle);
            let l = f64x4::splat(l);
            x = c.mul_add(l, x);
            y = s.mul_add(l, y);
        }
        fast.all_in_range().then_some((x, y))
    }

    /// The chain again with `wide`'s own sine, for angles past the fast path's range.
    #[cold]
    #[inline(never)]
    pub(super) fn chain_exact(&self, angles: &dyn Fn(usize) -> f64x4) -> (f64x4, f64x4) {
        self.chain_with(angles, exact_sin_cos)
    }

    #[inline(always)]
    fn chain_with(
        &self,
        angles: impl Fn(usize) -> f64x4,
        mut sin_cos: impl FnMut(f64x4) -> (f64x4, f64x4),
    ) -> (f64x4, f64x4) {
        let mut angle = f64x4::ZERO;
        let (mut x, mut y) = (f64x4::ZERO, f64x4::ZERO);
        for (i, &li) in self.segments_m.iter().enumerate() {
            angle += angles(i);
            let (s, c) = sin_cos(angle);
            let li = f64x4::splat(li);
            x = c.mul_add(li, x);
            y = s.mul_add(li, y);
        }
        (x, y)
    }

    /// Base, every joint and the effector, in order: m + 1 points, for drawing the arm.
    pub fn joint_positions(&self, q: &[f64]) -> Vec<[f64; 2]> {
        let mut angle = 0.0;
        let mut pos = [0.0, 0.0];
        let mut points = Vec::with_capacity(q.len() + 1);
        points.push(pos);
        for (qi, li) in q.iter().zip(&self.segments_m) {
            angle += qi;
            let (s, c) = angle.sin_cos();
            pos = [pos[0] + li * c, pos[1] + li * s];
            points.push(pos);
        }
        points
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

/// A group's effector (x, y lanes) written as the n vectors of the observed coordinates. The
/// two planar tasks are written directly, the others through a match, where indexing an array
/// of x, y and 0 by the axis would put them in memory first, for every group.
#[inline(always)]
pub(super) fn write_effector(observation: Observation, (x, y): (f64x4, f64x4), out: &mut [f64x4]) {
    match (observation, out) {
        (Observation::PLANAR_POSITION, [out_x, out_y]) => (*out_x, *out_y) = (x, y),
        (Observation::PLANAR_HEIGHT, [out_y]) => *out_y = y,
        (_, out) => {
            for (slot, &axis) in out.iter_mut().zip(observation.axes()) {
                *slot = match axis {
                    0 => x,
                    1 => y,
                    _ => f64x4::ZERO,
                };
            }
        }
    }
}

/// Four rows' effector points (x, y lanes) written as rows of the observed coordinates. The two
/// planar tasks are written directly: this runs for every sample a learner observes.
#[inline(always)]
fn write_lanes(observation: Observation, (x, y): (f64x4, f64x4), out: &mut [f64]) {
    let (x, y) = (x.to_array(), y.to_array());
    match observation {
        Observation::PLANAR_HEIGHT => out[..4].copy_from_slice(&y),
        Observation::PLANAR_POSITION => {
            for (point, (x, y)) in out.chunks_exact_mut(2).zip(x.into_iter().zip(y)) {
                point.copy_from_slice(&[x, y]);
            }
        }
        _ => {
            for (k, point) in out.chunks_exact_mut(observation.dims()).enumerate() {
                observation.pick([x[k], y[k], 0.0], point);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;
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
    fn batch_matches_one_at_a_time() {
        let arm = Arm::uniform(3, 1.0);
        let commands: Vec<f64> = (0..7 * 3).map(|k| (k as f64 * 0.37).sin() * 3.0).collect();
        for observation in [
            Observation::PLANAR_HEIGHT,
            Observation::PLANAR_POSITION,
            Observation::SPATIAL,
        ] {
            let n = observation.dims();
            let mut out = vec![0.0; 7 * n];
            arm.observe_batch(observation, &commands, &mut out);
            for (q, x) in commands.chunks(3).zip(out.chunks(n)) {
                let mut expected = [0.0; 3];
                arm.observe(observation, q, &mut expected[..n]);
                for (a, b) in x.iter().zip(&expected) {
                    assert!((a - b).abs() < 1e-14, "{a} vs {b}");
                }
            }
        }
    }

    #[test]
    fn lanes_past_the_fast_sines_range_are_wides_bit_for_bit() {
        let arm = Arm::with_segments(vec![0.5, 0.3, 0.2]);
        // Lane 1's angle passes 2⁵¹·π/2 at the second joint and lane 2's is not a number; the
        // other two are ordinary and are recomputed with them.
        let q = [
            f64x4::new([0.3, 1.0, 0.2, -0.4]),
            f64x4::new([0.5, 4e15, f64::NAN, 0.1]),
            f64x4::new([-0.2, 0.7, 0.3, 2.0]),
        ];
        let mut out = [f64x4::ZERO; 2];
        arm.observe_lanes(Observation::PLANAR_POSITION, &q, &mut out);
        for k in 0..4 {
            // Lane k on its own, through `wide`'s sine.
            let (mut angle, mut x, mut y) = (0.0, 0.0, 0.0);
            for (qi, &li) in q.iter().zip(arm.segments_m()) {
                angle += qi.to_array()[k];
                let (s, c) = f64x4::splat(angle).sin_cos();
                x = c.to_array()[0].mul_add(li, x);
                y = s.to_array()[0].mul_add(li, y);
            }
            for (got, want) in [(out[0].to_array()[k], x), (out[1].to_array()[k], y)] {
                let same = got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan());
                assert!(same, "lane {k}: {got} vs {want}");
            }
        }
    }

    #[test]
    fn eight_lane_sines_give_the_four_lane_bits() {
        let Some(x8) = Avx512::detect() else {
            eprintln!("this CPU has no AVX-512: the eight-lane chain is not exercised");
            return;
        };
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        // Odd and even chains; the last scale puts some loops past the fast sine's range.
        for joints in [1, 2, 3, 4, 7, 50] {
            let arm = Arm::with_segments((0..joints).map(|i| 0.1 + 0.03 * i as f64).collect());
            for scale in [0.5, 3.0, 40.0, 1e15] {
                for _ in 0..200 {
                    let q: Vec<f64x4> = (0..joints)
                        .map(|_| {
                            f64x4::new(std::array::from_fn(|_| rng.random_range(-scale..scale)))
                        })
                        .collect();
                    let four = arm.chain(None, |i| q[i]);
                    let eight = arm.chain(Some(x8), |i| q[i]);
                    for (a, b) in [(four.0, eight.0), (four.1, eight.1)] {
                        let (a, b) = (
                            a.to_array().map(f64::to_bits),
                            b.to_array().map(f64::to_bits),
                        );
                        assert_eq!(a, b, "{joints} joints, angles up to {scale}");
                    }
                }
            }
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
