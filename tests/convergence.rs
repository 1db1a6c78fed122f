//! Reduced versions of the paper's results (fewer trials and epochs, fixed seeds); the
//! full-scale numbers are measured with `babble run`. Each test states the result it would fail
//! to show.

use babble::engine::reached;
use babble::engine::{Learner, StepOutcome};
use babble::experiment::{Config, ConfigSource, RunResult, run_trials};

fn config(preset: &str, sets: &[&str]) -> Config {
    ConfigSource {
        preset: Some(preset.to_string()),
        file: None,
        overrides: sets.iter().map(|s| s.to_string()).collect(),
    }
    .load()
    .unwrap_or_else(|e| panic!("{preset} {sets:?}: {e}"))
}

fn finals_m(result: &RunResult) -> Vec<f64> {
    result
        .trials
        .iter()
        .map(|t| t.final_error().expect("no trial diverges here").mean_m)
        .collect()
}

fn run(preset: &str, sets: &[&str]) -> Vec<f64> {
    finals_m(&run_trials(&config(preset, sets), &|_| {}))
}

#[test]
fn fig7_height_every_trial_below_2cm() {
    let finals = run(
        "fig7-height",
        &["trials=4", "epochs=2000", "eval_every=500"],
    );
    assert!(finals.iter().all(|&e| e < 0.02), "{finals:?}");
}

#[test]
fn height_with_50_joints_below_3cm() {
    let finals = run(
        "fig7-height",
        &["joints=50", "trials=2", "epochs=2000", "eval_every=1000"],
    );
    assert!(finals.iter().all(|&e| e < 0.03), "{finals:?}");
}

#[test]
fn fig8_position_gradient_below_2cm() {
    let finals = run(
        "fig8-position",
        &["trials=2", "epochs=20000", "eval_every=5000"],
    );
    assert!(finals.iter().all(|&e| e < 0.02), "{finals:?}");
}

#[test]
fn fig8_position_least_squares_below_2_5cm_within_500_epochs() {
    let finals = run(
        "fig8-position",
        &[
            "solver=least-squares",
            "trials=4",
            "epochs=500",
            "eval_every=100",
        ],
    );
    assert!(finals.iter().all(|&e| e < 0.025), "{finals:?}");
}

#[test]
fn motor_babbling_is_at_least_five_times_worse() {
    // Same sample budget: motor babbling draws V·(T + 1) random postures per epoch.
    let sets = ["trials=4", "epochs=2000", "eval_every=500"];
    let goal = run("fig7-height", &sets);
    let motor = run("fig7-height", &[&sets[..], &["strategy=motor"]].concat());
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    assert!(
        mean(&motor) >= 5.0 * mean(&goal),
        "motor {motor:?} vs goal {goal:?}"
    );
    // Averaging over the non-convex redundancy manifolds, not slow learning: it is far off.
    assert!(motor.iter().all(|&e| e > 0.1), "{motor:?}");
}

#[test]
fn direct_exploration_fails_to_cover_the_target_range() {
    // Plain goal-directed exploration can get lucky from some initialisations (II-A: "no
    // success can be guaranteed"), so look at the typical trial of a fixed set.
    let c = config(
        "fig7-height",
        &["strategy=direct", "trials=8", "epochs=2000"],
    );
    let mut covered = Vec::new();
    for trial in 0..c.trials {
        let mut learner = Learner::new(c.learner_params(), c.seed, trial as u64);
        assert_eq!(learner.run(c.epochs), StepOutcome::Learned);
        let heights = reached(
            &c.robot(),
            c.learner_params().observation,
            learner.model(),
            learner.evaluation_points(),
        );
        let span = heights.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            - heights.iter().copied().fold(f64::INFINITY, f64::min);
        covered.push(span / 2.0);
    }
    let failing = covered.iter().filter(|&&c| c < 0.75).count();
    assert!(
        failing * 2 > covered.len(),
        "most trials reach less than 75% of [-1, 1]: {covered:?}"
    );
    let goal = config("fig7-height", &["epochs=2000"]);
    let mut learner = Learner::new(goal.learner_params(), goal.seed, 0);
    learner.run(goal.epochs);
    let heights = reached(
        &goal.robot(),
        goal.learner_params().observation,
        learner.model(),
        learner.evaluation_points(),
    );
    let span = heights.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - heights.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(span / 2.0 > 0.95, "goal babbling covers the range: {span}");
}

#[test]
fn effector_noise_still_learns_and_changes_the_run() {
    let clean = run(
        "fig8-position",
        &["solver=least-squares", "trials=2", "epochs=300"],
    );
    let noisy = run(
        "fig12-noise",
        &["solver=least-squares", "trials=2", "epochs=300"],
    );
    assert!(noisy.iter().all(|&e| e < 0.05), "{noisy:?}");
    assert_ne!(clean, noisy, "noise acts on learning");
}

#[test]
fn joint_noise_acts_on_learning() {
    let clean = run("fig7-height", &["trials=2", "epochs=500"]);
    let noisy = run(
        "fig7-height",
        &["trials=2", "epochs=500", "noise_joint_rad=0.1"],
    );
    assert_ne!(clean, noisy);
}

#[test]
fn same_seed_same_curves_on_any_thread_count() {
    let c = config(
        "fig8-position",
        &["trials=4", "epochs=300", "eval_every=100"],
    );
    let on = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool");
        pool.install(|| run_trials(&c, &|_| {})).trials
    };
    let one = on(1);
    let two = on(2);
    assert_eq!(one, two, "bit-identical curves");
    let other = run_trials(
        &config(
            "fig8-position",
            &["trials=4", "epochs=300", "eval_every=100", "seed=2"],
        ),
        &|_| {},
    );
    assert_ne!(one, other.trials, "the seed matters");
}

/// The step is at most the exact line-search step along the gradient, so even an absurd learning
/// rate descends instead of diverging (without the cap, η = 10¹² diverges at once).
#[test]
fn an_absurd_learning_rate_is_capped_not_divergent() {
    let c = config(
        "fig7-height",
        &[
            "trials=1",
            "epochs=300",
            "learning_rate=1e12",
            "eval_every=100",
        ],
    );
    let result = run_trials(&c, &|_| {});
    assert_eq!(result.summary.diverged, 0);
    let finals = finals_m(&result);
    assert!(finals[0] < 0.3, "it still learns: {finals:?}");
}

#[test]
fn a_diverging_trial_is_reported_not_panicked() {
    let c = config(
        "fig7-height",
        &[
            "trials=2",
            "epochs=200",
            // Effector noise this large overflows the weighted moments: the model becomes
            // non-finite. (No learning rate does that any more: the step is capped at the exact
            // line-search step.)
            "noise_effector_m=1e300",
            "eval_every=10",
        ],
    );
    let result = run_trials(&c, &|_| {});
    assert_eq!(
        result.summary.diverged,
        2,
        "{:?}",
        result
            .trials
            .iter()
            .map(|t| t.diverged_at)
            .collect::<Vec<_>>()
    );
    assert!(result.summary.final_error_m.is_none());
    for t in &result.trials {
        assert!(
            t.curve.iter().all(|p| p.error.is_finite()),
            "no non-finite row is written"
        );
    }
}

#[test]
fn joint_limits_hold_in_every_sample() {
    let c = config(
        "fig7-height",
        &["joint_limits_rad=[-1.0, 1.0]", "range_rad=0.5"],
    );
    let mut learner = Learner::new(c.learner_params(), 3, 0);
    for _ in 0..300 {
        learner.step();
        assert!(
            learner
                .samples()
                .commands
                .iter()
                .all(|q| (-1.0..=1.0).contains(q))
        );
    }
}

/// The default `variation_amplitude = "bounded"` keeps the height task at R = 1.0 within the
/// paper's 1–2 cm, where every variation at its peak (`peak`) averages to a larger error.
#[test]
fn range_one_height_error_depends_on_the_amplitude_convention() {
    let sets = ["range_rad=1.0", "trials=2", "epochs=1000", "eval_every=500"];
    let default = run("fig7-height", &sets);
    assert!(default.iter().all(|&e| e < 0.015), "{default:?}");
    let peak = run(
        "fig7-height",
        &[&sets[..], &["variation_amplitude=peak"]].concat(),
    );
    assert!(peak.iter().all(|&e| e > 0.016), "{peak:?}");
}

/// Epochs until the mean curve of `sets` is at or below 10 cm.
fn epochs_to_10cm(sets: &[&str]) -> u64 {
    let result = run_trials(&config("fig8-position", sets), &|_| {});
    let trials = &result.trials;
    let points = trials[0].curve.len();
    (0..points)
        .find(|&k| {
            let mean: f64 =
                trials.iter().map(|t| t.curve[k].error.mean_m).sum::<f64>() / trials.len() as f64;
            mean <= 0.1
        })
        .map_or(u64::MAX, |k| trials[0].curve[k].epoch)
}

/// Fig. 12a's speed-up under effector noise appears when the gradient step is divided by the
/// number of samples (the noise inflates the weights, and so the step), not when it is divided
/// by their sum, which cancels that inflation.
#[test]
fn effector_noise_speeds_up_bootstrapping_only_under_the_samples_scale() {
    let base = [
        "variation_amplitude=peak",
        "trials=2",
        "epochs=2000",
        "eval_every=50",
    ];
    let with = |extra: &[&str]| epochs_to_10cm(&[&base[..], extra].concat());
    let samples_clean = with(&["gradient_scale=samples", "noise_effector_m=0.0"]);
    let samples_noisy = with(&["gradient_scale=samples", "noise_effector_m=0.02"]);
    assert!(
        samples_noisy < samples_clean,
        "samples: σ = 2 cm {samples_noisy} vs σ = 0 {samples_clean}"
    );
    let sum_clean = with(&["gradient_scale=weight_sum", "noise_effector_m=0.0"]);
    let sum_noisy = with(&["gradient_scale=weight_sum", "noise_effector_m=0.02"]);
    assert!(
        sum_noisy >= sum_clean,
        "weight_sum: σ = 2 cm {sum_noisy} vs σ = 0 {sum_clean}"
    );
    assert!(
        sum_clean < samples_clean,
        "weight_sum bootstraps faster without noise"
    );
}

/// The real arms' presets, on the X* babble chose for them, every trial within 1 mm after
/// 10 000 epochs of least squares.
#[test]
fn the_ur5_and_the_panda_reach_their_cube_to_a_millimetre() {
    for preset in ["ur5", "panda"] {
        let finals = run(preset, &["trials=2", "eval_every=10000"]);
        assert!(finals.iter().all(|&e| e < 1e-3), "{preset}: {finals:?}");
    }
}
