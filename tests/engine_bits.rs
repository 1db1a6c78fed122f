//! The learner's numbers, bit for bit. Each case runs a fixed number of epochs and compares a
//! fingerprint of every model weight's bits and of the performance error with the one recorded
//! when goal babbling's sums last changed order (for V not a multiple of four, to the last
//! variations' rows four to a vector after the groups of four; before that, to four variations
//! per lane, step by step, with fused multiply-adds; `tests/engine_order.rs` checks that every
//! curve stays within 1e-9 of row order): a faster loop that sums in another order, or a sine
//! that rounds differently, changes a fingerprint and fails here.

use babble::engine::Learner;
use babble::experiment::{ConfigSource, bench};

/// FNV-1a over the bits of every value, in order.
fn fingerprint(values: impl IntoIterator<Item = f64>) -> u64 {
    let mut hash = 0xcbf2_9ce4_8422_2325_u64;
    for v in values {
        for byte in v.to_bits().to_le_bytes() {
            hash ^= u64::from(byte);
            hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    hash
}

/// Every `babble bench` case (by name): epochs, fingerprint.
const BENCH_CASES: &[(&str, u64, u64)] = &[
    ("height m=2 gradient", 300, 0x9f04_f514_c8b9_bf05),
    ("height m=2 least-squares", 300, 0x06f6_754b_6342_5a08),
    ("position m=3 gradient", 100, 0x9a1e_0edb_f81e_d84e),
    ("position m=3 least-squares", 100, 0x5d1e_aace_7d19_be02),
    ("position m=50 gradient", 20, 0x3813_821c_a54f_d728),
    ("position m=50 least-squares", 20, 0xf154_6cb0_3c9a_7d64),
    ("humanoid15 gradient", 5, 0xfaef_9ee8_59dc_914b),
    ("humanoid15 least-squares", 5, 0xefb0_9cac_4337_2a68),
];

/// Setups the bench does not cover: (case, `--set`s from the defaults, epochs, fingerprint).
const OTHER_CASES: &[(&str, &[&str], u64, u64)] = &[
    (
        "position m=3 least-squares, peak amplitude",
        &[
            "task=position",
            "joints=3",
            "solver=least-squares",
            "variation_amplitude=peak",
        ],
        100,
        0x40d5_12cf_ea86_b1fc,
    ),
    (
        "position m=7 gradient, joint limits, both noises",
        &[
            "task=position",
            "joints=7",
            "joint_limits_rad=[-1.0, 1.5]",
            "noise_effector_m=0.02",
            "noise_joint_rad=0.01",
        ],
        100,
        0x54a2_cc3d_f59a_2042,
    ),
    (
        "position m=7 gradient, V=5 (one variation past the groups of four), both noises",
        &[
            "task=position",
            "joints=7",
            "variations=5",
            "noise_effector_m=0.02",
            "noise_joint_rad=0.01",
        ],
        100,
        0x448a_72eb_7d85_a71e,
    ),
    (
        "position m=3 gradient, degree 10 (the solver's largest Gram matrix in a figure)",
        &["task=position", "joints=3", "degree=10"],
        100,
        0x94aa_646a_1c8c_1c7d,
    ),
    (
        "position m=3 motor babbling",
        &["task=position", "joints=3", "strategy=motor"],
        50,
        0x4de4_d28d_f74f_bef4,
    ),
    (
        "position m=3 direct",
        &["task=position", "joints=3", "strategy=direct"],
        50,
        0xfe5f_c98e_1080_d005,
    ),
];

/// A learner of `sets` from the defaults, trial 1 of their seed, and V.
fn learner_of(sets: &[&str]) -> (Learner, usize) {
    let config = ConfigSource {
        overrides: sets.iter().map(|s| s.to_string()).collect(),
        ..Default::default()
    }
    .load()
    .unwrap_or_else(|e| panic!("{sets:?}: {e}"));
    let learner = Learner::new(config.learner_params(), config.seed, 1);
    (learner, config.variations)
}

/// The fingerprint of what a learner of `sets` has learned after `epochs`, keeping its samples
/// (as a window's learner does) or not (as `babble run`'s trials do).
fn learned(sets: &[&str], epochs: u64, keeps_samples: bool) -> u64 {
    let (mut learner, _) = learner_of(sets);
    if !keeps_samples {
        learner = learner.without_samples();
    }
    learner.run(epochs);
    let error = learner.error();
    let parameters = learner.model().parameters();
    let weights = parameters.iter().copied();
    fingerprint(weights.chain([error.mean_m, error.rms_m]))
}

#[test]
fn every_case_learns_the_recorded_bits() {
    let mut wrong = Vec::new();
    let mut check = |name: &str, sets: &[&str], epochs: u64, expected: u64| {
        for keeps_samples in [true, false] {
            let got = learned(sets, epochs, keeps_samples);
            if got != expected {
                wrong.push(format!(
                    "{name} (keeping samples: {keeps_samples}): {got:#018x}, recorded {expected:#018x}"
                ));
            }
        }
    };
    for case in bench::CASES {
        let Some((_, epochs, expected)) = BENCH_CASES.iter().find(|(n, ..)| *n == case.name) else {
            panic!("no fingerprint recorded for the bench case {}", case.name);
        };
        check(case.name, case.overrides, *epochs, *expected);
    }
    for (name, sets, epochs, expected) in OTHER_CASES {
        check(name, sets, *epochs, *expected);
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn the_fingerprint_sees_one_bit() {
    let a = fingerprint([0.1, 0.2]);
    assert_ne!(a, fingerprint([0.1, f64::from_bits(0.2f64.to_bits() ^ 1)]));
    assert_ne!(a, fingerprint([0.2, 0.1]), "and the order");
}

/// Setups whose V is not a multiple of four: (case, `--set`s, fingerprint of the first epoch's
/// samples). The rows themselves (observed x and q, weights) are recorded from the lanes engine
/// that left the last group's spare lanes empty; the rows of the variations past the last whole
/// group, now computed four rows to a vector, must be the same bits. (Only the first epoch: the
/// second starts from a model whose sums added the rows in another order.)
const FIRST_EPOCH_ROWS: &[(&str, &[&str], u64)] = &[
    (
        "position m=7, V=5, both noises",
        &[
            "task=position",
            "joints=7",
            "variations=5",
            "noise_effector_m=0.02",
            "noise_joint_rad=0.01",
        ],
        0x8e11_132b_ddb5_694a,
    ),
    (
        "height m=2, V=3, effector noise",
        &["variations=3", "noise_effector_m=0.01"],
        0xba75_849c_c57f_4ede,
    ),
    (
        "humanoid, V=25",
        &[
            "robot=humanoid15",
            "waypoints=50",
            "steps=10",
            "variations=25",
        ],
        0x5c67_c88a_0208_e2c2,
    ),
];

#[test]
fn the_rows_of_every_variation_are_the_recorded_bits() {
    let mut wrong = Vec::new();
    for (name, sets, expected) in FIRST_EPOCH_ROWS {
        let (mut learner, variations) = learner_of(sets);
        learner.step();
        let rows = learner.samples();
        assert_eq!(
            rows.len(),
            variations * (rows.targets.len() / rows.inputs + 1)
        );
        let got = fingerprint(
            rows.observed
                .iter()
                .chain(&rows.commands)
                .chain(&rows.weights)
                .copied(),
        );
        if got != *expected {
            wrong.push(format!("{name}: {got:#018x}, recorded {expected:#018x}"));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// Every preset as `babble run` runs it, shortened (`epochs`, `eval_every`, and for the
/// humanoid fewer variations): (preset, `--set`s, fingerprint of every trial's curve and
/// final model). The paper's presets were recorded before the engine's files were laid out
/// anew, so a move that changes what any preset learns fails here; the arms' when they came.
const PRESETS: &[(&str, &[&str], u64)] = &[
    (
        "fig7-height",
        &["epochs=400", "eval_every=100", "trials=2"],
        0x3118_5bb4_47d3_2702,
    ),
    (
        "fig8-position",
        &["epochs=200", "eval_every=50", "trials=2"],
        0xef13_e924_b0ee_c690,
    ),
    (
        "fig12-noise",
        &["epochs=200", "eval_every=50", "trials=2"],
        0x923f_78b6_b3cf_bd30,
    ),
    (
        "fig10-humanoid",
        &["epochs=20", "eval_every=10", "trials=2"],
        0x6bc8_83cf_84c6_a858,
    ),
    (
        "ur5",
        &["epochs=100", "eval_every=50", "trials=2"],
        0x1612_678e_a6d2_7cba,
    ),
    (
        "panda",
        &["epochs=100", "eval_every=50", "trials=2"],
        0x26f5_5bf2_0626_3bcb,
    ),
];

/// The fingerprint of `preset`'s curves (epoch and both errors at every evaluation) and final
/// models, trial by trial, as `babble run` computes them.
fn preset_digest(preset: &str, sets: &[&str]) -> u64 {
    let config = ConfigSource::preset(preset, sets)
        .load()
        .unwrap_or_else(|e| panic!("{preset}: {e}"));
    let mut values = Vec::new();
    for trial in 0..config.trials {
        let result = babble::experiment::run_trial(&config, trial, &|_| {});
        for point in &result.curve {
            values.extend([point.epoch as f64, point.error.mean_m, point.error.rms_m]);
        }
        let mut learner = Learner::new(config.learner_params(), config.seed, trial as u64);
        learner.run(config.epochs);
        values.extend(learner.model().parameters().iter());
    }
    fingerprint(values)
}

#[test]
fn every_preset_learns_the_recorded_bits() {
    let names: Vec<&str> = babble::experiment::preset::all().map(|p| p.name).collect();
    let mut wrong = Vec::new();
    for name in &names {
        let Some((_, sets, expected)) = PRESETS.iter().find(|(n, ..)| n == name) else {
            panic!("no digest recorded for the preset {name}");
        };
        let got = preset_digest(name, sets);
        if got != *expected {
            wrong.push(format!("{name}: {got:#018x}, recorded {expected:#018x}"));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// Online learning's recorded bits: (preset, keys, digest of each trial's curve and model).
/// The local linear map and the polynomial, with and without sensory noise, planar and tree.
const ONLINE: &[(&str, &[&str], u64)] = &[
    (
        "fig8-position",
        &["learning=online", "joints=5", "samples=8000", "trials=2"],
        0x1979_637d_1808_7c25,
    ),
    (
        "fig8-position",
        &[
            "learning=online",
            "inverse_model=polynomial",
            "samples=8000",
            "trials=2",
        ],
        0x63a6_cd86_2450_2f1b,
    ),
    (
        "fig8-position",
        &[
            "learning=online",
            "noise_effector_m=0.01",
            "noise_joint_rad=0.01",
            "samples=8000",
            "trials=2",
        ],
        0x307b_3a6a_998e_6eff,
    ),
    (
        "fig10-humanoid",
        &["learning=online", "samples=4000", "trials=2"],
        0xbc86_c9ff_b1f8_60ef,
    ),
];

#[test]
fn online_learning_learns_the_recorded_bits() {
    let mut wrong = Vec::new();
    for (preset, sets, expected) in ONLINE {
        let config = ConfigSource::preset(preset, sets)
            .load()
            .unwrap_or_else(|e| panic!("{preset}: {e}"));
        let mut values = Vec::new();
        for trial in 0..config.trials {
            let (result, model) =
                babble::experiment::run_trial_keeping_model(&config, trial, &|_| {});
            for point in &result.curve {
                values.extend([point.samples as f64, point.error.mean_m, point.error.rms_m]);
            }
            values.extend(model.parameters().iter());
        }
        let got = fingerprint(values);
        if got != *expected {
            wrong.push(format!("{preset} {sets:?}: {got:#x}"));
        }
    }
    assert!(
        wrong.is_empty(),
        "online digests changed:\n{}",
        wrong.join("\n")
    );
}
