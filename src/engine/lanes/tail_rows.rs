//! The variations past the last whole group of four (V mod 4 of them), their rows packed four
//! to a vector.
//!
//! The lanes run four variations side by side, so V = 25, the humanoid's, would leave three of
//! the last group's four lanes empty at every step: 3 of 28 lanes, 11% of the forward
//! kinematics and of the sums, padding. Here the last variations' rows (each variation's T
//! steps, then its home row) go through the forward kinematics and the sums four rows to a
//! vector instead, in row order. Every row is computed with the operations a lane of its own
//! would take, so the samples are bit for bit the same; only the order in which the sums add
//! them is another.

use wide::f64x4;

use crate::engine::lanes::lane_sums::LaneSums;
use crate::engine::lanes::path_inputs::PathInputs;
use crate::engine::lanes::step_weights::lane_step_weights;
use crate::engine::lanes::variation_lanes::VariationLanes;
use crate::engine::learn::noise::SensoryNoise;
use crate::engine::learn::samples::{EpochSamples, SampleKind};

/// The rows of the last variations and the scratch they are computed in, reused from epoch to
/// epoch.
#[derive(Clone, Debug, Default)]
pub struct TailRows {
    /// How many variations, and the first one's index v₀.
    variations: usize,
    first: usize,
    steps: usize,
    /// Row k·(T + 1) + t is variation v₀ + k's step t (t = T: its home row): observed x (n
    /// each), observed q (m each), weights.
    observed: Vec<f64>,
    commands: Vec<f64>,
    weights: Vec<f64>,
    /// Four rows to a vector: m (or n) vectors per block of four rows.
    q_lanes: Vec<f64x4>,
    x_lanes: Vec<f64x4>,
    /// One step's commands of the variations' group, as the lanes compute them.
    group_q: Vec<f64x4>,
    /// Each row's predecessor on its path, four rows to a vector, for the weights.
    previous_x_lanes: Vec<f64x4>,
    previous_q_lanes: Vec<f64x4>,
    /// A row of zeros, for the last block's spare lanes.
    zeros: Vec<f64>,
}

/// What the last variations take from the lanes' epoch besides the path.
pub struct TailInputs<'a> {
    pub disturbances: &'a VariationLanes,
    /// The group holding the last variations, in its lanes from 0.
    pub group: usize,
    pub variations: usize,
    /// The clamped home posture.
    pub home: &'a [f64],
    /// Every row's noise draws in row order (empty without noise): variation v's row t at
    /// (v·(T + 1) + t)·width.
    pub noise_draws: &'a [f64],
    pub noise: SensoryNoise,
}

impl TailRows {
    /// Computes the rows of `tail.variations` variations from the group `tail.group` and adds
    /// them to `sums`, four rows per block, in row order. A constant N or M unrolls the loops
    /// over the inputs or the joints, as in the lanes; 0 takes them from the setup.
    #[inline(always)]
    pub fn run<const N: usize, const M: usize>(
        &mut self,
        path: &PathInputs,
        tail: &TailInputs,
        sums: &mut LaneSums,
    ) {
        let setup = path.setup;
        let n = if N > 0 { N } else { setup.observation.dims() };
        let m = if M > 0 { M } else { setup.robot.joints() };
        let steps = setup.targets.path_len();
        let rows = tail.variations * (steps + 1);
        (self.variations, self.first, self.steps) = (tail.variations, 4 * tail.group, steps);
        self.observed.resize(rows * n, 0.0);
        self.zeros.resize(n.max(m), 0.0);
        self.commands.resize(rows * m, 0.0);
        self.weights.resize(rows, 0.0);
        self.commands_of_every_row::<N, M>(path, tail, (n, m));
        self.observe(path, rows, (n, m));
        self.add_noise(tail, (n, m));
        self.weigh_and_sum(path, rows, (n, m), sums);
    }

    /// g(x*_t) + E^v(x*_t), clamped, as the group's lanes compute it, and the home rows.
    #[inline(always)]
    fn commands_of_every_row<const N: usize, const M: usize>(
        &mut self,
        path: &PathInputs,
        tail: &TailInputs,
        (n, m): (usize, usize),
    ) {
        let steps = self.steps;
        self.group_q.resize(m, f64x4::ZERO);
        for t in 0..steps {
            let (target, estimate) = (
                &path.targets[t * n..(t + 1) * n],
                &path.estimates[t * m..(t + 1) * m],
            );
            tail.disturbances.commands::<N, M>(
                tail.group,
                estimate,
                target,
                path.setup.limits,
                &mut self.group_q,
            );
            for k in 0..self.variations {
                let row = k * (steps + 1) + t;
                for (slot, q) in self.commands[row * m..][..m].iter_mut().zip(&self.group_q) {
                    *slot = q.to_array()[k];
                }
            }
        }
        for k in 0..self.variations {
            let row = k * (steps + 1) + steps;
            self.commands[row * m..][..m].copy_from_slice(tail.home);
        }
    }

    /// The forward kinematics of every row, four rows to a vector (the last block's spare lanes
    /// at q = 0, observed and dropped).
    #[inline(always)]
    fn observe(&mut self, path: &PathInputs, rows: usize, (n, m): (usize, usize)) {
        pack(
            (&self.commands, &self.zeros),
            m,
            rows,
            |row| row,
            &mut self.q_lanes,
        );
        self.x_lanes.resize(rows.div_ceil(4) * n, f64x4::ZERO);
        path.setup
            .robot
            .observe_lanes(path.setup.observation, &self.q_lanes, &mut self.x_lanes);
        for (b, x) in self.x_lanes.chunks_exact(n).enumerate() {
            for k in 0..(rows - 4 * b).min(4) {
                let row = 4 * b + k;
                for (slot, x) in self.observed[row * n..][..n].iter_mut().zip(x) {
                    *slot = x.to_array()[k];
                }
            }
        }
    }

    /// Each row's pre-drawn noise, σ times each draw, added to its observed x and q.
    #[inline(always)]
    fn add_noise(&mut self, tail: &TailInputs, (n, m): (usize, usize)) {
        if tail.noise_draws.is_empty() {
            return;
        }
        let (effector_draws, joint_draws) = tail.noise.draws_per_kind(n, m);
        let width = effector_draws + joint_draws;
        let per_variation = self.steps + 1;
        for k in 0..self.variations {
            for t in 0..per_variation {
                let (row, global) = (k * per_variation + t, (self.first + k) * per_variation + t);
                let draws = &tail.noise_draws[global * width..][..width];
                let (effector, joints) = draws.split_at(effector_draws);
                let x = &mut self.observed[row * n..][..effector_draws];
                for (value, draw) in x.iter_mut().zip(effector) {
                    *value += tail.noise.effector_m * draw;
                }
                let q = &mut self.commands[row * m..][..joint_draws];
                for (value, draw) in q.iter_mut().zip(joints) {
                    *value += tail.noise.joint_rad * draw;
                }
            }
        }
    }

    /// The rows into `sums`, four to a block in row order, each weighed against the row
    /// before it by [`lane_step_weights`] as a lane of its own would be (0 at t = 0, 1 for the
    /// home row). The last block's spare lanes weigh 0 with x = 0 and q = 0, and add exactly
    /// nothing.
    #[inline(always)]
    fn weigh_and_sum(
        &mut self,
        path: &PathInputs,
        rows: usize,
        (n, m): (usize, usize),
        sums: &mut LaneSums,
    ) {
        let (steps, per_variation) = (self.steps, self.steps + 1);
        // Row t − 1 of each row's path (t = 0: the row itself, whose weight is 0 anyway).
        let before = |row: usize| {
            if row.is_multiple_of(per_variation) {
                row
            } else {
                row - 1
            }
        };
        pack(
            (&self.observed, &self.zeros),
            n,
            rows,
            |row| row,
            &mut self.x_lanes,
        );
        pack(
            (&self.commands, &self.zeros),
            m,
            rows,
            |row| row,
            &mut self.q_lanes,
        );
        pack(
            (&self.observed, &self.zeros),
            n,
            rows,
            before,
            &mut self.previous_x_lanes,
        );
        pack(
            (&self.commands, &self.zeros),
            m,
            rows,
            before,
            &mut self.previous_q_lanes,
        );
        for b in 0..rows.div_ceil(4) {
            // Lane k's step t along its path; a spare lane counts as a path's first step.
            let t: [usize; 4] = std::array::from_fn(|k| {
                let row = 4 * b + k;
                if row < rows { row % per_variation } else { 0 }
            });
            // The home row (t = T) reads step 0's zeros: its weight is set whatever the formula
            // gives, as are those of t = 0 and the spare lanes.
            let step = t.map(|t| if t == steps { 0 } else { t });
            let target_step = |i: usize| f64x4::new(step.map(|t| path.target_steps[t * n + i]));
            let inv_target_step = f64x4::new(step.map(|t| path.inv_target_steps[t]));
            let (x, q) = (&self.x_lanes[b * n..][..n], &self.q_lanes[b * m..][..m]);
            let mut weight = lane_step_weights(
                path.setup.weighting,
                target_step,
                inv_target_step,
                x,
                &self.previous_x_lanes[b * n..][..n],
                q,
                &self.previous_q_lanes[b * m..][..m],
            )
            .to_array();
            for (k, w) in weight.iter_mut().enumerate() {
                let row = 4 * b + k;
                if row >= rows || t[k] == 0 {
                    *w = 0.0;
                } else if t[k] == steps {
                    *w = 1.0;
                }
                if row < rows {
                    self.weights[row] = *w;
                }
            }
            sums.push_block(x, q, f64x4::new(weight), path.scaling);
        }
    }

    /// The rows into `samples` (V paths of T + 1 rows, variation v's step t at row
    /// v·(T + 1) + t).
    pub fn unpack(&self, samples: &mut EpochSamples) {
        let (n, m, per_variation) = (samples.inputs, samples.joints, self.steps + 1);
        for k in 0..self.variations {
            for t in 0..per_variation {
                let (row, global) = (k * per_variation + t, (self.first + k) * per_variation + t);
                samples.observed[global * n..][..n].copy_from_slice(&self.observed[row * n..][..n]);
                samples.commands[global * m..][..m].copy_from_slice(&self.commands[row * m..][..m]);
                samples.weights[global] = self.weights[row];
                samples.kinds[global] = if t == self.steps {
                    SampleKind::Home
                } else {
                    SampleKind::Explored
                };
            }
        }
    }

    /// No rows: V is a multiple of four.
    pub fn clear(&mut self) {
        self.variations = 0;
    }
}

/// `rows` rows of `width` values, four rows to a block: block b's vector i holds value i of
/// rows `source(4b)`..`source(4b + 3)`, and of `zeros` (at least `width` zeros) past the last
/// row.
#[inline(always)]
fn pack(
    (values, zeros): (&[f64], &[f64]),
    width: usize,
    rows: usize,
    source: impl Fn(usize) -> usize,
    out: &mut Vec<f64x4>,
) {
    out.resize(rows.div_ceil(4) * width, f64x4::ZERO);
    for (b, block) in out.chunks_exact_mut(width.max(1)).enumerate() {
        let [r0, r1, r2, r3]: [&[f64]; 4] = std::array::from_fn(|k| {
            let row = 4 * b + k;
            if row < rows {
                &values[source(row) * width..][..width]
            } else {
                &zeros[..width]
            }
        });
        let columns = block.iter_mut().zip(r0).zip(r1).zip(r2).zip(r3);
        for ((((slot, &a), &b), &c), &d) in columns {
            *slot = f64x4::new([a, b, c, d]);
        }
    }
}
