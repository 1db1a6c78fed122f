//! Sample weights along a path (eqs. 9–11): direction × efficiency.
//!
//! Each sample t ≥ 1 is compared with its predecessor t − 1 on the same path:
//! - direction (eq. 9): w_dir = ½ (1 + cos ∠(x*_t − x*_{t−1}, x_t − x_{t−1}));
//! - efficiency (eq. 10): w_eff = ‖x_t − x_{t−1}‖ / ‖q_t − q_{t−1}‖;
//! - weight (eq. 11): w = w_dir · w_eff.
//!
//! Edge cases, chosen so that a sample never gains weight from information it does not have:
//! - the **first sample of a path** has no predecessor, so neither its direction nor its
//!   efficiency can be observed: it gets weight 0 (it still shapes its successor's weight);
//! - joints that did not move (‖Δq‖ = 0) give w_eff = 0;
//! - if the observed effector did not move, the angle is undefined, but w_eff = 0 already;
//! - if the intended motion is zero (two equal consecutive targets), no direction is intended:
//!   w_dir = ½, the value for a motion orthogonal to the intended one.

use wide::f64x4;

/// eq. (9): ½ (1 + cos of the angle between intended and observed motion).
#[inline]
pub fn direction_weight(intended: &[f64], observed: &[f64]) -> f64 {
    let (mut dot, mut ii, mut oo) = (0.0, 0.0, 0.0);
    for (a, b) in intended.iter().zip(observed) {
        dot += a * b;
        ii += a * a;
        oo += b * b;
    }
    let norms = (ii * oo).sqrt();
    if norms > 0.0 {
        0.5 * (1.0 + (dot / norms).clamp(-1.0, 1.0))
    } else {
        0.5
    }
}

/// eq. (10): effector motion per joint motion; 0 when the joints did not move.
#[inline]
pub fn efficiency_weight(observed: &[f64], commanded: &[f64]) -> f64 {
    let dx: f64 = observed.iter().map(|d| d * d).sum::<f64>().sqrt();
    let dq: f64 = commanded.iter().map(|d| d * d).sum::<f64>().sqrt();
    if dq > 0.0 { dx / dq } else { 0.0 }
}

/// Weights of every sample on a path, in one pass: eqs. (9)–(11) with the edge cases above,
/// folded into w = ½ (‖Δx‖ + Δx·Δx*/‖Δx*‖) / ‖Δq‖, which needs no angle and no division by
/// ‖Δx‖ (tested against the step-by-step definition). `inv_target_steps[t]` is 1/‖x*_t − x*_{t−1}‖ (0 where the targets repeat),
/// shared by every variation of an epoch; rows are observed x (n each) and q (m each).
pub fn weigh_path(
    targets: &[f64],
    inv_target_steps: &[f64],
    observed: &[f64],
    commands: &[f64],
    n: usize,
    m: usize,
    weights: &mut [f64],
) {
    // A fixed n unrolls the effector's part: this runs for every explored sample.
    let path = Path {
        targets,
        inv_target_steps,
        observed,
        commands,
        m,
    };
    match n {
        1 => path.weigh::<1>(weights),
        2 => path.weigh::<2>(weights),
        3 => path.weigh::<3>(weights),
        _ => path.weigh_any(n, weights),
    }
}

/// The rows `weigh_path` reads.
struct Path<'a> {
    targets: &'a [f64],
    inv_target_steps: &'a [f64],
    observed: &'a [f64],
    commands: &'a [f64],
    m: usize,
}

impl Path<'_> {
    #[inline]
    fn weigh<const N: usize>(&self, weights: &mut [f64]) {
        let m = self.m;
        let rows = weights.len();
        let (targets, observed) = (&self.targets[..rows * N], &self.observed[..rows * N]);
        let (commands, inv) = (&self.commands[..rows * m], &self.inv_target_steps[..rows]);
        weights[0] = 0.0;
        let effector = |t: usize| {
            let (mut dot, mut dx2) = (0.0, 0.0);
            for k in 0..N {
                let dx = observed[t * N + k] - observed[(t - 1) * N + k];
                dot += dx * (targets[t * N + k] - targets[(t - 1) * N + k]);
                dx2 += dx * dx;
            }
            (dx2, dot * inv[t])
        };
        // ‖Δq‖² of ROWS_TOGETHER rows at once: each is a chain of m dependent additions, and
        // running several side by side keeps the core busy while they wait on each other.
        let mut t = 1;
        while t + ROWS_TOGETHER <= rows {
            let dq2 = squared_steps_4(&commands[(t - 1) * m..(t + ROWS_TOGETHER) * m], m);
            for (k, dq2) in dq2.into_iter().enumerate() {
                let (dx2, projected) = effector(t + k);
                weights[t + k] = folded_weight(dx2, projected, dq2);
            }
            t += ROWS_TOGETHER;
        }
        for t in t..rows {
            let [dq2] = squared_steps::<1>(&commands[(t - 1) * m..(t + 1) * m], m);
            let (dx2, projected) = effector(t);
            weights[t] = folded_weight(dx2, projected, dq2);
        }
    }

    fn weigh_any(&self, n: usize, weights: &mut [f64]) {
        let m = self.m;
        weights[0] = 0.0;
        for (t, weight) in weights.iter_mut().enumerate().skip(1) {
            let (mut dot, mut dx2) = (0.0, 0.0);
            for k in 0..n {
                let dx = self.observed[t * n + k] - self.observed[(t - 1) * n + k];
                dot += dx * (self.targets[t * n + k] - self.targets[(t - 1) * n + k]);
                dx2 += dx * dx;
            }
            let [dq2] = squared_steps::<1>(&self.commands[(t - 1) * m..(t + 1) * m], m);
            *weight = folded_weight(dx2, dot * self.inv_target_steps[t], dq2);
        }
    }
}

/// Rows weighed side by side: the four lanes of `squared_steps_4`.
const ROWS_TOGETHER: usize = 4;

/// ‖q_k+1 − q_k‖² for the R steps between R + 1 consecutive rows of m values, each summed in
/// joint order.
#[inline(always)]
fn squared_steps<const R: usize>(rows: &[f64], m: usize) -> [f64; R] {
    let rows: [&[f64]; R] = std::array::from_fn(|k| &rows[k * m..(k + 2) * m]);
    let mut sums = [0.0; R];
    for j in 0..m {
        for k in 0..R {
            let d = rows[k][m + j] - rows[k][j];
            sums[k] += d * d;
        }
    }
    sums
}

/// `squared_steps::<4>`, four joints of the four steps per vector: the squares of a 4 × 4 tile
/// are transposed so that each lane is one step and adds its joints in order, as the scalar
/// sum does, bit for bit.
#[inline(always)]
fn squared_steps_4(rows: &[f64], m: usize) -> [f64; 4] {
    let rows: [&[f64]; 5] = std::array::from_fn(|k| &rows[k * m..(k + 1) * m]);
    let chunks: [&[[f64; 4]]; 5] = rows.map(|row| row.as_chunks::<4>().0);
    let mut lanes = f64x4::ZERO;
    for c in 0..m / 4 {
        let v: [f64x4; 5] = chunks.map(|row| f64x4::new(row[c]));
        let squares: [f64x4; 4] = std::array::from_fn(|k| {
            let d = v[k + 1] - v[k];
            d * d
        });
        for joint in f64x4::transpose(squares) {
            lanes += joint;
        }
    }
    let mut sums = lanes.to_array();
    // Joint j of five rows: an iterator per row would hide the pattern.
    #[allow(clippy::needless_range_loop)]
    for j in m - m % 4..m {
        for (k, sum) in sums.iter_mut().enumerate() {
            let d = rows[k + 1][j] - rows[k][j];
            *sum += d * d;
        }
    }
    sums
}

/// w = ½ (‖Δx‖ + Δx·Δx*/‖Δx*‖)⁺ / ‖Δq‖, or 0 when the joints did not move.
#[inline]
fn folded_weight(dx2: f64, projected: f64, dq2: f64) -> f64 {
    if dq2 > 0.0 {
        (0.5 * (dx2.sqrt() + projected)).max(0.0) / dq2.sqrt()
    } else {
        0.0
    }
}

/// 1/‖x*_t − x*_{t−1}‖ for t ≥ 1 (0 for t = 0 and where consecutive targets are equal).
pub fn inverse_target_steps(targets: &[f64], n: usize, out: &mut Vec<f64>) {
    out.clear();
    out.push(0.0);
    for pair in targets.windows(2 * n).step_by(n) {
        let d2: f64 = (0..n).map(|k| (pair[n + k] - pair[k]).powi(2)).sum();
        out.push(if d2 > 0.0 { 1.0 / d2.sqrt() } else { 0.0 });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The weights straight from eqs. (9)–(11), one sample at a time: the reference that
    /// `weigh_path` is checked against.
    #[derive(Clone, Debug, Default)]
    pub struct PathWeigher {
        previous_target: Vec<f64>,
        previous_observed: Vec<f64>,
        previous_command: Vec<f64>,
        has_previous: bool,
        d_target: Vec<f64>,
        d_observed: Vec<f64>,
        d_command: Vec<f64>,
    }

    impl PathWeigher {
        pub fn new(inputs: usize, joints: usize) -> Self {
            Self {
                previous_target: vec![0.0; inputs],
                previous_observed: vec![0.0; inputs],
                previous_command: vec![0.0; joints],
                has_previous: false,
                d_target: vec![0.0; inputs],
                d_observed: vec![0.0; inputs],
                d_command: vec![0.0; joints],
            }
        }

        /// Starts a new path: the next sample is a first sample.
        pub fn restart(&mut self) {
            self.has_previous = false;
        }

        /// Weight of the sample (target, observed effector, observed command) following the
        /// previous one; remembers it for the next call.
        #[inline]
        pub fn weigh(&mut self, target: &[f64], observed: &[f64], command: &[f64]) -> f64 {
            let weight = if self.has_previous {
                diff(target, &self.previous_target, &mut self.d_target);
                diff(observed, &self.previous_observed, &mut self.d_observed);
                diff(command, &self.previous_command, &mut self.d_command);
                direction_weight(&self.d_target, &self.d_observed)
                    * efficiency_weight(&self.d_observed, &self.d_command)
            } else {
                0.0
            };
            self.previous_target.copy_from_slice(target);
            self.previous_observed.copy_from_slice(observed);
            self.previous_command.copy_from_slice(command);
            self.has_previous = true;
            weight
        }
    }

    #[inline]
    fn diff(a: &[f64], b: &[f64], out: &mut [f64]) {
        for ((o, x), y) in out.iter_mut().zip(a).zip(b) {
            *o = x - y;
        }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn vector_squared_steps_are_the_scalar_ones_bit_for_bit() {
        for m in 1..=13 {
            let rows: Vec<f64> = (0..5 * m).map(|k| (k as f64 * 0.731).sin() * 2.5).collect();
            let vector = squared_steps_4(&rows, m);
            let scalar = squared_steps::<4>(&rows, m);
            assert_eq!(vector.map(f64::to_bits), scalar.map(f64::to_bits), "m={m}");
        }
    }

    #[test]
    fn same_direction_is_one_opposite_is_zero() {
        assert!(close(direction_weight(&[1.0, 0.0], &[3.0, 0.0]), 1.0));
        assert!(close(direction_weight(&[1.0, 0.0], &[-0.2, 0.0]), 0.0));
        assert!(close(direction_weight(&[0.5], &[0.1]), 1.0));
        assert!(close(direction_weight(&[0.5], &[-0.1]), 0.0));
        // 90° gives one half, 60° gives ¾.
        assert!(close(direction_weight(&[1.0, 0.0], &[0.0, 2.0]), 0.5));
        let sixty = [0.5, 3f64.sqrt() / 2.0];
        assert!(close(direction_weight(&[1.0, 0.0], &sixty), 0.75));
    }

    #[test]
    fn efficiency_is_effector_motion_per_joint_motion() {
        assert!(close(efficiency_weight(&[0.3, 0.4], &[1.0, 0.0, 0.0]), 0.5));
        // Joints move, effector does not: a redundancy manifold, weight 0.
        assert!(close(efficiency_weight(&[0.0, 0.0], &[0.2, -0.2]), 0.0));
        // Nothing moves at all.
        assert!(close(efficiency_weight(&[0.0], &[0.0, 0.0]), 0.0));
    }

    #[test]
    fn path_weights_hand_computed() {
        let mut w = PathWeigher::new(1, 2);
        // First sample of a path: no predecessor, weight 0.
        assert_eq!(w.weigh(&[0.0], &[0.0], &[0.0, 0.0]), 0.0);
        // Intended +0.1, observed +0.05, joints moved by (0.3, 0.4) → ‖Δq‖ = 0.5.
        assert!(close(
            w.weigh(&[0.1], &[0.05], &[0.3, 0.4]),
            1.0 * 0.05 / 0.5
        ));
        // Intended +0.1 again, observed −0.05 (wrong way): 0.
        assert!(close(w.weigh(&[0.2], &[0.0], &[0.6, 0.8]), 0.0));
        // Joints move, effector stays: 0.
        assert!(close(w.weigh(&[0.3], &[0.0], &[0.9, 0.8]), 0.0));
        // A restart makes the next sample a first sample again.
        w.restart();
        assert_eq!(w.weigh(&[0.4], &[0.4], &[1.0, 1.0]), 0.0);
    }

    #[test]
    fn one_pass_matches_the_definition() {
        let (n, m) = (2, 3);
        let targets = [0.0, 0.0, 0.1, 0.0, 0.1, 0.0, 0.1, 0.2, 0.3, 0.1, 0.2, -0.1];
        let observed = [
            0.0, 0.0, 0.05, 0.01, 0.07, -0.02, 0.06, 0.1, 0.06, 0.1, 0.3, 0.2,
        ];
        let commands = [
            0.0, 0.0, 0.0, 0.1, 0.0, 0.1, 0.2, 0.1, 0.1, 0.2, 0.1, 0.1, 0.2, 0.1, 0.1, 0.3, 0.2,
            0.0,
        ];
        let mut inv = Vec::new();
        inverse_target_steps(&targets, n, &mut inv);
        assert_eq!(inv.len(), 6);
        let mut fast = [0.0; 6];
        weigh_path(&targets, &inv, &observed, &commands, n, m, &mut fast);
        let mut weigher = PathWeigher::new(n, m);
        for t in 0..6 {
            let slow = weigher.weigh(
                &targets[t * n..][..n],
                &observed[t * n..][..n],
                &commands[t * m..][..m],
            );
            assert!(
                (fast[t] - slow).abs() < 1e-12,
                "t={t}: {} vs {slow}",
                fast[t]
            );
        }
        // The case list: t=2 repeats a target, t=4 keeps the joints still.
        assert_eq!(inv[2], 0.0);
        assert_eq!(fast[4], 0.0);
    }

    #[test]
    fn repeated_target_has_no_intended_direction() {
        assert!(close(direction_weight(&[0.0, 0.0], &[0.1, 0.0]), 0.5));
    }
}
