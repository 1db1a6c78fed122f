//! The lanes engine against the reference epoch, the plain definition of Algorithm 1
//! (`src/engine/learn/reference.rs`).
//!
//! Both read the trial's random stream in the same order, so for the same seed they must read
//! the same number of words and draw the same target paths, disturbances and noise; the
//! commands g(x*) + E^v(x*), clamped, noise added, are the same arithmetic in the same order,
//! and must be the same bits. The lanes round differently in three places, which set the
//! tolerances below (each about 30 times the largest difference seen over these setups, on
//! both SIMD paths):
//! - the forward kinematics' sines and cosines are polynomials of their own, summed with fused
//!   multiply-adds, where the reference calls the C library's (each within an ulp or two, so
//!   a sample's x differs by an ulp or two of the arm's reach: [`SAMPLE_TOLERANCE`]);
//! - the weights use eqs. (9)–(11) folded into one expression without the angle, whose
//!   rounding differs from the step-by-step definition's by a few ulps of the quotient, and
//!   both divide by ‖Δq‖, a difference of commands, which can turn the samples' absolute
//!   error into a larger relative one: [`WEIGHT_TOLERANCE`], relative to the epoch's largest
//!   weight;
//! - the statistics are summed as moments, four or eight samples per lane, where the reference
//!   sums G entry by entry in row order; a model after one update differs by what that order
//!   changes in sums of hundreds of terms, more where the least-squares solve amplifies it in
//!   a poorly conditioned G: [`MODEL_TOLERANCE`], relative to the largest coefficient. Over
//!   several epochs apart, each model's next paths start from a model that differs that much,
//!   and the differences grow as the learner amplifies them (most where joint limits bind and
//!   the exact solver follows every sample): [`FREE_RUN_TOLERANCE`].
//!
//! On a CPU with AVX-512 every comparison also runs in a child process with `BABBLE_SIMD=avx2`,
//! so the four-lane paths are checked too.

use babble::engine::{EngineKind, EpochSamples, Learner, LearnerParams, SampleKind};
use babble::experiment::ConfigSource;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Metres, absolute: an ulp or two of a metre-sized reach (3.3e-16 seen), with room for sums
/// of up to 60 joints' terms.
const SAMPLE_TOLERANCE: f64 = 1e-14;
/// Relative to the epoch's largest weight (7.4e-12 seen, for a one-joint arm whose small
/// ‖Δq‖ divides the samples' difference).
const WEIGHT_TOLERANCE: f64 = 2e-10;
/// Relative to the model's largest coefficient, after one update from the same model
/// (3.4e-12 seen).
const MODEL_TOLERANCE: f64 = 1e-10;
/// Relative to the model's largest coefficient, after the engines ran five epochs apart
/// (1.5e-9 seen).
const FREE_RUN_TOLERANCE: f64 = 5e-8;

/// The setups, as `--set`s from the defaults: every strategy, both solvers and amplitudes,
/// both gradient scales, noise on and off, limits that bind, m from 1 to 60, V that is not a
/// multiple of four or eight, the height and position tasks, the humanoid and a URDF, and
/// weightings by fewer factors than the paper's.
const SETUPS: &[&[&str]] = &[
    &[],
    &[
        "solver=least-squares",
        "variations=3",
        "noise_effector_m=0.01",
    ],
    &["task=position", "joints=3"],
    &["task=position", "joints=1", "variations=5"],
    &[
        "task=position",
        "joints=7",
        "variations=7",
        "noise_effector_m=0.02",
        "noise_joint_rad=0.01",
        "joint_limits_rad=[-0.2, 0.4]",
    ],
    &["task=position", "joints=60", "variations=13", "waypoints=4"],
    &[
        "task=position",
        "joints=10",
        "variation_amplitude=peak",
        "gradient_scale=samples",
        "solver=least-squares",
    ],
    &[
        "task=position",
        "joints=3",
        "strategy=motor",
        "noise_joint_rad=0.02",
    ],
    &[
        "task=position",
        "joints=4",
        "strategy=direct",
        "variations=9",
    ],
    &[
        "robot=humanoid15",
        "waypoints=4",
        "steps=5",
        "variations=25",
        "noise_effector_m=0.005",
    ],
    &[
        "robot=humanoid15",
        "waypoints=3",
        "steps=4",
        "solver=least-squares",
    ],
    &[
        "robot=tests/robots/arm4.urdf",
        "variations=6",
        "waypoints=4",
    ],
    &[
        "task=position",
        "joints=5",
        "variations=11",
        "weighting=[\"direction\"]",
    ],
    &[
        "joints=4",
        "weighting=[\"efficiency\"]",
        "noise_effector_m=0.01",
    ],
    &["robot=humanoid15", "waypoints=3", "steps=4", "weighting=[]"],
];

/// Random setups beyond the list: this many, drawn from a fixed seed.
const RANDOM_SETUPS: usize = 12;

fn params(sets: &[String], engine: EngineKind) -> (LearnerParams, u64) {
    let config = ConfigSource {
        overrides: sets.to_vec(),
        ..Default::default()
    }
    .load()
    .unwrap_or_else(|e| panic!("{sets:?}: {e}"));
    let params = LearnerParams {
        engine,
        ..config.learner_params()
    };
    (params, config.seed)
}

/// A planar setup drawn at random: task, m, V, solver, amplitude, noise, limits and
/// weighting.
fn random_setup(rng: &mut ChaCha8Rng) -> Vec<String> {
    let mut sets = Vec::new();
    if rng.random_bool(0.7) {
        sets.push("task=position".to_string());
        sets.push(format!("waypoints={}", rng.random_range(2..6)));
    }
    sets.push(format!("joints={}", rng.random_range(1..=60)));
    sets.push(format!("variations={}", rng.random_range(1..=17)));
    if rng.random_bool(0.5) {
        sets.push("solver=least-squares".to_string());
    }
    if rng.random_bool(0.3) {
        sets.push("variation_amplitude=peak".to_string());
    }
    if rng.random_bool(0.5) {
        sets.push(format!(
            "noise_effector_m={}",
            rng.random_range(0.001..0.03)
        ));
    }
    if rng.random_bool(0.3) {
        sets.push(format!("noise_joint_rad={}", rng.random_range(0.001..0.03)));
    }
    if rng.random_bool(0.4) {
        let lo: f64 = rng.random_range(-0.6..-0.05);
        sets.push(format!(
            "joint_limits_rad=[{lo}, {}]",
            rng.random_range(0.05..0.6)
        ));
    }
    sets.push(format!("range_rad={}", rng.random_range(0.05..0.6)));
    sets.push(format!("seed={}", rng.random_range(0..1000)));
    if rng.random_bool(0.3) {
        let factors = ["[\"direction\"]", "[\"efficiency\"]", "[]"];
        sets.push(format!("weighting={}", factors[rng.random_range(0..3)]));
    }
    sets
}

fn every_setup() -> Vec<Vec<String>> {
    let mut rng = ChaCha8Rng::seed_from_u64(35);
    let listed = SETUPS
        .iter()
        .map(|sets| sets.iter().map(|s| s.to_string()).collect());
    listed
        .chain((0..RANDOM_SETUPS).map(|_| random_setup(&mut rng)))
        .collect()
}

/// The largest |a − b| over two equally long slices.
fn largest_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(a, b)| if a == b { 0.0 } else { (a - b).abs() })
        .fold(0.0, f64::max)
}

fn largest_magnitude(values: &[f64]) -> f64 {
    values.iter().map(|v| v.abs()).fold(0.0, f64::max)
}

/// Where two epochs' samples disagree beyond the tolerances, or None.
fn samples_disagree(lanes: &EpochSamples, reference: &EpochSamples) -> Option<String> {
    if lanes.len() != reference.len() || lanes.kinds != reference.kinds {
        return Some(format!(
            "{} samples against {}, or other kinds",
            lanes.len(),
            reference.len()
        ));
    }
    let bits = |values: &[f64]| values.iter().map(|v| v.to_bits()).collect::<Vec<u64>>();
    if bits(&lanes.targets) != bits(&reference.targets) {
        return Some("another target path".into());
    }
    if bits(&lanes.commands) != bits(&reference.commands) {
        let by = largest_difference(&lanes.commands, &reference.commands);
        return Some(format!(
            "the observed commands are other bits (by up to {by:e})"
        ));
    }
    let observed = largest_difference(&lanes.observed, &reference.observed);
    let scale = largest_magnitude(&reference.weights).max(f64::MIN_POSITIVE);
    let weights = largest_difference(&lanes.weights, &reference.weights) / scale;
    let within = observed <= SAMPLE_TOLERANCE && weights <= WEIGHT_TOLERANCE;
    (!within).then(|| format!("x differs by {observed:e}, weights by {weights:e} (relative)"))
}

/// The models' largest difference relative to the reference's largest coefficient.
fn model_difference(lanes: &Learner, reference: &Learner) -> f64 {
    let (a, b) = (lanes.model().parameters(), reference.model().parameters());
    largest_difference(&a, &b) / largest_magnitude(&b).max(f64::MIN_POSITIVE)
}

/// Each epoch from the same model and stream position: the same stream read, the samples and
/// the updated model within the tolerances.
fn check_in_lockstep(sets: &[String], epochs: usize) -> Result<(), String> {
    let (lanes_params, seed) = params(sets, EngineKind::Lanes);
    let (reference_params, _) = params(sets, EngineKind::Reference);
    let mut lanes = Learner::new(lanes_params, seed, 2);
    for epoch in 1..=epochs {
        let state = lanes.state();
        let mut reference = Learner::resume(reference_params.clone(), seed, 2, &state)
            .ok_or("the reference refused the lanes' state")?;
        lanes.step();
        reference.step();
        let at = |what: String| format!("{sets:?}, epoch {epoch}: {what}");
        let (read, reference_read) = (
            lanes.state().stream_position,
            reference.state().stream_position,
        );
        if read != reference_read {
            return Err(at(format!(
                "the lanes read the stream to word {read}, the reference to {reference_read}"
            )));
        }
        if let Some(what) = samples_disagree(lanes.samples(), reference.samples()) {
            return Err(at(what));
        }
        if lanes.samples_per_epoch() != reference.samples_per_epoch() {
            return Err(at("another sample count".into()));
        }
        let model = model_difference(&lanes, &reference);
        if model > MODEL_TOLERANCE {
            return Err(at(format!(
                "the updated models differ by {model:e} (relative)"
            )));
        }
    }
    Ok(())
}

/// Both engines on their own for `epochs`: the models within [`FREE_RUN_TOLERANCE`].
fn check_free_running(sets: &[String], epochs: u64) -> Result<(), String> {
    let (lanes_params, seed) = params(sets, EngineKind::Lanes);
    let (reference_params, _) = params(sets, EngineKind::Reference);
    let mut lanes = Learner::new(lanes_params, seed, 0);
    let mut reference = Learner::new(reference_params, seed, 0);
    lanes.run(epochs);
    reference.run(epochs);
    let model = model_difference(&lanes, &reference);
    if model > FREE_RUN_TOLERANCE {
        return Err(format!(
            "{sets:?}: after {epochs} epochs the models differ by {model:e}"
        ));
    }
    let (a, b) = (lanes.error().mean_m, reference.error().mean_m);
    if (a - b).abs() > FREE_RUN_TOLERANCE * b.abs().max(1e-3) {
        return Err(format!("{sets:?}: errors {a} and {b}"));
    }
    Ok(())
}

#[test]
fn the_lanes_compute_the_reference_epoch() {
    let failures: Vec<String> = every_setup()
        .iter()
        .filter_map(|sets| {
            check_in_lockstep(sets, 3)
                .and_then(|()| check_free_running(sets, 5))
                .err()
        })
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The same comparison on the four-lane paths, where this CPU would take the eight-lane ones.
#[test]
fn the_four_lane_paths_compute_the_reference_epoch_too() {
    let avx512 = std::arch::is_x86_feature_detected!("avx512f");
    if !avx512 || std::env::var("BABBLE_SIMD").is_ok() {
        return;
    }
    let status = std::process::Command::new(std::env::current_exe().expect("test binary"))
        .args([
            "--exact",
            "the_lanes_compute_the_reference_epoch",
            "--test-threads=1",
        ])
        .env("BABBLE_SIMD", "avx2")
        .status()
        .expect("the test binary runs");
    assert!(status.success(), "with BABBLE_SIMD=avx2: {status}");
}

/// Rows of variation `v` in an epoch of `steps` + 1 rows per variation.
fn rows_of(v: usize, steps: usize) -> std::ops::Range<usize> {
    v * (steps + 1)..(v + 1) * (steps + 1)
}

/// Negative controls: one lane computed wrong must fail the comparison, whether its weights
/// are its neighbour's or its effector is off by a nanometre.
#[test]
fn a_broken_lane_fails_the_comparison() {
    let sets: Vec<String> = ["task=position", "joints=5", "variations=8"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let (lanes_params, seed) = params(&sets, EngineKind::Lanes);
    let (reference_params, _) = params(&sets, EngineKind::Reference);
    let mut lanes = Learner::new(lanes_params, seed, 0);
    let mut reference = Learner::new(reference_params, seed, 0);
    lanes.step();
    reference.step();
    let good = lanes.samples().clone();
    assert_eq!(samples_disagree(&good, reference.samples()), None);
    let steps = good.targets.len() / good.inputs;
    assert!(
        good.kinds[steps] == SampleKind::Home,
        "variation 0 ends at its home row"
    );

    // Lane 3 of the first group weighed as lane 2.
    let mut swapped = good.clone();
    let (lane2, lane3) = (rows_of(2, steps), rows_of(3, steps));
    let neighbour = good.weights[lane2].to_vec();
    swapped.weights[lane3].copy_from_slice(&neighbour);
    assert!(samples_disagree(&swapped, reference.samples()).is_some());

    // Lane 1 of the second group observed a nanometre off.
    let mut shifted = good.clone();
    let n = good.inputs;
    for row in rows_of(5, steps) {
        shifted.observed[row * n] += 1e-9;
    }
    assert!(samples_disagree(&shifted, reference.samples()).is_some());

    // Lane 0 of the first group commanded one ulp off at one step.
    let mut nudged = good.clone();
    let m = good.joints;
    let q = &mut nudged.commands[rows_of(0, steps).start * m + m + 1];
    *q = f64::from_bits(q.to_bits() + 1);
    assert!(samples_disagree(&nudged, reference.samples()).is_some());
}
