//! Goal babbling's epoch with one variation per SIMD lane (Algorithm 1, inner loop).
//!
//! Four variations of the epoch's path run side by side: at step t every lane shares the target
//! x*_t and the estimate g(x*_t), so the perturbation, the forward kinematics, the weights and
//! the weighted sums all run as vector operations on the lanes as they are, with nothing
//! transposed, and the previous step still at hand. Each lane computes its sample exactly as a
//! sample on its own would; the sums add the samples four variations at a time, step by step.
//! The variations past the last whole group of four (V mod 4) follow, four rows to a vector
//! (see [`TailRows`]), rather than leave lanes empty.

use rand_chacha::ChaCha8Rng;
use wide::f64x4;

use super::path_inputs::PathInputs;
use crate::engine::lanes::lane_sums::LaneSums;
use crate::engine::lanes::step_weights::step_weights;
use crate::engine::lanes::tail_rows::{TailInputs, TailRows};
use crate::engine::lanes::variation_lanes::VariationLanes;
use crate::engine::learn::epoch_setup::EpochSetup;
use crate::engine::learn::noise::SensoryNoise;
use crate::engine::learn::samples::{EpochSamples, SampleKind};
use crate::engine::learn::variation::Perturbation;
use crate::engine::random::chacha_words::fill_words;
use crate::engine::random::read_ahead::ReadAhead;
use crate::engine::random::standard_normals::StandardNormals;

/// The scratch of one lanes epoch, reused from epoch to epoch.
#[derive(Clone, Debug, Default)]
pub struct GoalLanes {
    disturbances: VariationLanes,
    /// Commands and observed inputs of the current and the previous step, m and n vectors per
    /// group of four variations.
    q: Vec<f64x4>,
    x: Vec<f64x4>,
    previous_q: Vec<f64x4>,
    previous_x: Vec<f64x4>,
    /// Every sample of the latest epoch as it was summed, (n + m + 1) vectors (x, q, weight)
    /// per step t (t = T: the home rows) and group: rows are unpacked only when asked for.
    recorded: Vec<f64x4>,
    /// Nothing will ask for the samples (a headless trial's learner): none is recorded.
    pub(super) unrecorded: bool,
    steps: usize,
    /// V, the variations recorded.
    variations: usize,
    /// Sensory noise of every row as standard normal draws, in row order before any is used:
    /// per row n effector values, then m joint values, each kind only if it has noise (empty
    /// without noise).
    noise: Vec<f64>,
    normals: StandardNormals,
    /// The stream's words the epoch's perturbations read.
    perturbation_words: Vec<u32>,
    /// The clamped home posture, kept so an epoch allocates nothing after the first.
    home: Vec<f64>,
    /// The variations past the last whole group of four, four rows to a vector.
    tail: TailRows,
}

impl GoalLanes {
    /// Draws the V disturbances (and the noise of every row, in row order) from `rng`.
    pub fn draw(
        &mut self,
        setup: &EpochSetup,
        perturbation: &mut Perturbation,
        rows: usize,
        rng: &mut ChaCha8Rng,
    ) {
        let (n, m) = (setup.observation.dims(), setup.robot.joints());
        self.disturbances.reset(m, n, setup.variations);
        // Their words in one go; each draw then reads them as it would the generator's.
        let words_per_draw = perturbation.words_per_draw(setup.bounds, setup.amplitude);
        self.perturbation_words
            .resize(setup.variations * words_per_draw, 0);
        fill_words(rng, &mut self.perturbation_words);
        let mut stream = ReadAhead::new(&self.perturbation_words, 0, rng);
        for v in 0..setup.variations {
            perturbation.draw(&mut stream, setup.ranges, setup.bounds, setup.amplitude);
            self.disturbances.set(v, perturbation);
        }
        // Words the draws did not read go back to the stream (none, while `words_per_draw`
        // counts right).
        let unread = stream.unread() as u128;
        if unread > 0 {
            rng.set_word_pos(rng.get_word_pos() - unread);
        }
        // Every value is drawn over: the buffer is only sized.
        self.noise
            .resize(rows * setup.noise.draws_per_row(n, m), 0.0);
        self.normals.fill(rng, &mut self.noise);
    }

    /// Every sample of the epoch: for each step of the path, each group of four variations'
    /// commands, observations and weights, added to `sums` and (unless `unrecorded`) recorded
    /// for [`GoalLanes::unpack`].
    pub fn run(&mut self, path: &PathInputs, sums: &mut LaneSums) {
        if self.unrecorded {
            self.run_sized::<false>(path, sums)
        } else {
            self.run_sized::<true>(path, sums)
        }
    }

    /// `run`, recording the samples if RECORD.
    fn run_sized<const RECORD: bool>(&mut self, path: &PathInputs, sums: &mut LaneSums) {
        // A constant n unrolls the loops over the inputs: they run for every sample. So does
        // a constant m, for the paper's robots: the planar tasks' arms (most of its figures'
        // samples) and the humanoid.
        match (path.setup.observation.dims(), path.setup.robot.joints()) {
            (1, 2) => self.run_with::<1, 2, RECORD>(path, sums),
            (2, 3) => self.run_with::<2, 3, RECORD>(path, sums),
            (3, 15) => self.run_with::<3, 15, RECORD>(path, sums),
            (1, _) => self.run_with::<1, 0, RECORD>(path, sums),
            (2, _) => self.run_with::<2, 0, RECORD>(path, sums),
            (3, _) => self.run_with::<3, 0, RECORD>(path, sums),
            _ => self.run_with::<0, 0, RECORD>(path, sums),
        }
    }

    /// `run` for n = N inputs and m = M joints; N = 0 or M = 0 takes them from the setup.
    #[inline(always)]
    fn run_with<const N: usize, const M: usize, const RECORD: bool>(
        &mut self,
        path: &PathInputs,
        sums: &mut LaneSums,
    ) {
        let n = if N > 0 {
            N
        } else {
            path.setup.observation.dims()
        };
        let PathInputs {
            setup,
            targets,
            estimates,
            target_steps,
            inv_target_steps,
            scaling,
        } = *path;
        let m = if M > 0 { M } else { setup.robot.joints() };
        let (steps, variations) = (setup.targets.path_len(), setup.variations);
        // The whole groups of four run in the lanes; the variations past them, in `tail`.
        let groups = variations / 4;
        for buffer in [&mut self.q, &mut self.previous_q] {
            buffer.resize(groups * m, f64x4::ZERO);
        }
        for buffer in [&mut self.x, &mut self.previous_x] {
            buffer.resize(groups * n, f64x4::ZERO);
        }
        (self.steps, self.variations) = (steps, variations);
        let width = n + m + 1;
        // Unrecorded, the loops still walk one step's slots, which are never written.
        let recorded_steps = if RECORD { steps + 1 } else { 1 };
        self.recorded
            .resize(recorded_steps * groups * width, f64x4::ZERO);
        let step_start = |t: usize| if RECORD { t * groups * width } else { 0 };
        for t in 0..steps {
            let (target, estimate) = (&targets[t * n..(t + 1) * n], &estimates[t * m..(t + 1) * m]);
            for (g, q) in self.q.chunks_exact_mut(m).enumerate() {
                self.disturbances
                    .commands::<N, M>(g, estimate, target, setup.limits, q);
            }
            setup
                .robot
                .observe_lanes(setup.observation, &self.q, &mut self.x);
            self.add_noise(setup.noise, t, steps, n, m);
            let step_recorded = &mut self.recorded[step_start(t)..][..groups * width];
            let current = self.x.chunks_exact(n).zip(self.q.chunks_exact(m));
            let previous = self
                .previous_x
                .chunks_exact(n)
                .zip(self.previous_q.chunks_exact(m));
            for (((x, q), (previous_x, previous_q)), slot) in current
                .zip(previous)
                .zip(step_recorded.chunks_exact_mut(width))
            {
                let weight = if t == 0 {
                    f64x4::ZERO
                } else {
                    step_weights(
                        setup.weighting,
                        &target_steps[t * n..(t + 1) * n],
                        inv_target_steps[t],
                        x,
                        previous_x,
                        q,
                        previous_q,
                    )
                };
                sums.push_block(x, q, weight, scaling);
                if RECORD {
                    record(slot, x, q, weight);
                }
            }
            std::mem::swap(&mut self.q, &mut self.previous_q);
            std::mem::swap(&mut self.x, &mut self.previous_x);
        }
        // The home posture of every variation (eq. 12), weight 1.
        self.home.clear();
        self.home.extend_from_slice(setup.home);
        if let Some(limits) = setup.limits {
            limits.clamp(&mut self.home);
        }
        for q in self.q.chunks_exact_mut(m) {
            for (lanes, &value) in q.iter_mut().zip(&self.home) {
                *lanes = f64x4::splat(value);
            }
        }
        setup
            .robot
            .observe_lanes(setup.observation, &self.q, &mut self.x);
        self.add_noise(setup.noise, steps, steps, n, m);
        let home_recorded = &mut self.recorded[step_start(steps)..][..groups * width];
        for ((x, q), slot) in self
            .x
            .chunks_exact(n)
            .zip(self.q.chunks_exact(m))
            .zip(home_recorded.chunks_exact_mut(width))
        {
            sums.push_block(x, q, f64x4::ONE, scaling);
            if RECORD {
                record(slot, x, q, f64x4::ONE);
            }
        }
        if variations % 4 == 0 {
            self.tail.clear();
        } else {
            let tail = TailInputs {
                disturbances: &self.disturbances,
                group: groups,
                variations: variations % 4,
                home: &self.home,
                noise_draws: &self.noise,
                noise: setup.noise,
            };
            self.tail.run::<N, M>(path, &tail, sums);
        }
    }

    /// The latest epoch's samples as rows of `samples` (sized for them already): V paths of T
    /// rows, each followed by its home row (eq. 12); variation v's step t at row v·(T + 1) + t.
    pub fn unpack(&self, samples: &mut EpochSamples) {
        let (n, m) = (samples.inputs, samples.joints);
        let (steps, variations) = (self.steps, self.variations);
        let groups = variations / 4;
        let blocks = groups * (steps + 1);
        for (block, recorded) in self
            .recorded
            .chunks_exact(n + m + 1)
            .take(blocks)
            .enumerate()
        {
            let (t, g) = (block / groups, block % groups);
            let lanes: Vec<[f64; 4]> = recorded.iter().map(|v| v.to_array()).collect();
            for k in 0..4 {
                let row = (4 * g + k) * (steps + 1) + t;
                for (slot, x) in samples.observed[row * n..(row + 1) * n]
                    .iter_mut()
                    .zip(&lanes)
                {
                    *slot = x[k];
                }
                let q = &lanes[n..n + m];
                for (slot, q) in samples.commands[row * m..(row + 1) * m].iter_mut().zip(q) {
                    *slot = q[k];
                }
                samples.weights[row] = lanes[n + m][k];
                samples.kinds[row] = if t == steps {
                    SampleKind::Home
                } else {
                    SampleKind::Explored
                };
            }
        }
        self.tail.unpack(samples);
    }

    /// The pre-drawn noise of step t's rows, σ times each draw, added to the observed x and q
    /// of every lane. In line, so that a constant n and m (see `run_with`) unroll the loops:
    /// the indexing around the additions cost several times the additions themselves.
    #[inline(always)]
    fn add_noise(&mut self, noise: SensoryNoise, t: usize, steps: usize, n: usize, m: usize) {
        if self.noise.is_empty() {
            return;
        }
        let (effector_draws, joint_draws) = noise.draws_per_kind(n, m);
        let width = effector_draws + joint_draws;
        // Variation v's row of step t starts at (v·(T + 1) + t)·width.
        let between_variations = (steps + 1) * width;
        for (g, (x, q)) in self
            .x
            .chunks_exact_mut(n)
            .zip(self.q.chunks_exact_mut(m))
            .enumerate()
        {
            let start = (4 * g * (steps + 1) + t) * width;
            let rows: [&[f64]; 4] =
                std::array::from_fn(|k| &self.noise[start + k * between_variations..][..width]);
            let (effector, joints) = (
                rows.map(|row| &row[..effector_draws]),
                rows.map(|row| &row[effector_draws..]),
            );
            add_scaled(&mut x[..effector_draws], noise.effector_m, effector);
            add_scaled(&mut q[..joint_draws], noise.joint_rad, joints);
        }
    }
}

/// values\[i\] += σ·(rows\[0\]\[i\], …, rows\[3\]\[i\]), lane k's draw from row k.
#[inline(always)]
fn add_scaled(values: &mut [f64x4], sigma: f64, rows: [&[f64]; 4]) {
    let sigma = f64x4::splat(sigma);
    let [r0, r1, r2, r3] = rows;
    for ((((value, &a), &b), &c), &d) in values.iter_mut().zip(r0).zip(r1).zip(r2).zip(r3) {
        *value += sigma * f64x4::new([a, b, c, d]);
    }
}

/// One block's inputs, joints and weights, in that order.
#[inline(always)]
fn record(slot: &mut [f64x4], x: &[f64x4], q: &[f64x4], weight: f64x4) {
    let (xs, rest) = slot.split_at_mut(x.len());
    let (qs, w) = rest.split_at_mut(q.len());
    xs.copy_from_slice(x);
    qs.copy_from_slice(q);
    w[0] = weight;
}
