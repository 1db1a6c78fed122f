//! Online goal babbling as described (Rolf, Steil, Gienger, ICDL 2011): from every movement's
//! samples, with a local linear map, on the planar arm's position task.

use babble::engine::learn::online::online_learner::{OnlineLearner, OnlineParams};
use babble::experiment::ConfigSource;

/// The planar position task with `joints` joints learning online, the description's values
/// set out in full (σ_Δ 0.1, 25 steps, home 0.1, radius 0.1 m, η 0.5).
fn params_with(joints: usize, sigma: f64, more: &[&str]) -> OnlineParams {
    let rate = match more.iter().any(|s| s.starts_with("learning_rate=")) {
        true => None,
        false => Some("learning_rate=0.5".to_string()),
    };
    let mut sets = vec![
        format!("joints={joints}"),
        "learning=online".to_string(),
        format!("exploration_sigma={sigma}"),
        "sigma_delta=0.1".to_string(),
        "movement_steps=25".to_string(),
        "home_probability=0.1".to_string(),
        "llm_radius_m=0.1".to_string(),
    ];
    sets.extend(rate);
    sets.extend(more.iter().map(|s| s.to_string()));
    let sets: Vec<&str> = sets.iter().map(String::as_str).collect();
    ConfigSource::preset("fig8-position", &sets)
        .load()
        .expect("config")
        .online_params()
}

fn params(joints: usize, sigma: f64) -> OnlineParams {
    params_with(joints, sigma, &[])
}

fn prototypes(learner: &OnlineLearner) -> usize {
    learner.model().llm().map_or(0, |map| map.prototypes())
}

#[test]
fn five_joints_bootstrap_within_fifty_thousand_samples() {
    for seed in 1..=5 {
        let mut learner = OnlineLearner::new(params(5, 0.1), seed, 0);
        let start = learner.error().mean_m;
        learner.run(50_000);
        let end = learner.error().mean_m;
        eprintln!(
            "seed {seed}: {:.1} cm -> {:.2} cm, {} prototypes",
            start * 100.0,
            end * 100.0,
            prototypes(&learner)
        );
        assert!(start > 0.2, "{start}");
        assert!(end < 0.03, "seed {seed}: {end}");
    }
}

#[test]
fn twenty_joints_bootstrap_too() {
    for seed in 1..=5 {
        let mut learner = OnlineLearner::new(params(20, 0.05), seed, 0);
        let start = learner.error().mean_m;
        let clock = std::time::Instant::now();
        learner.run(50_000);
        let secs = clock.elapsed().as_secs_f64();
        let end = learner.error().mean_m;
        eprintln!(
            "m = 20, seed {seed}: {:.1} cm -> {:.2} cm, {} prototypes, {:.0} samples/s",
            start * 100.0,
            end * 100.0,
            prototypes(&learner),
            50_000.0 / secs
        );
        assert!(end < 0.03, "seed {seed}: {end}");
    }
}

/// The polynomial learns from the same movements, more slowly than the map: its step moves g
/// everywhere, so η is 0.01 (its online default) rather than the map's 0.5.
#[test]
fn the_polynomial_learns_online_too() {
    let sets = ["inverse_model=polynomial", "learning_rate=0.01"];
    for seed in 1..=3 {
        let mut learner = OnlineLearner::new(params_with(5, 0.1, &sets), seed, 0);
        assert!(learner.model().polynomial().is_some());
        let start = learner.error().mean_m;
        learner.run(50_000);
        let end = learner.error().mean_m;
        eprintln!(
            "polynomial, seed {seed}: {:.1} cm -> {:.2} cm",
            start * 100.0,
            end * 100.0
        );
        assert!(start > 0.2, "{start}");
        assert!(end < 0.08, "seed {seed}: {end}");
    }
}

/// Sensory noise reaches what is learned (the model differs from the noise-free one) and the
/// map still learns through it.
#[test]
fn the_map_learns_through_sensory_noise() {
    let mut quiet = OnlineLearner::new(params(5, 0.1), 1, 0);
    let mut noisy = OnlineLearner::new(params_with(5, 0.1, &["noise_effector_m=0.01"]), 1, 0);
    quiet.run(20_000);
    noisy.run(30_000);
    assert_ne!(quiet.model(), noisy.model());
    let end = noisy.error().mean_m;
    eprintln!("σ = 1 cm on x: {:.2} cm", end * 100.0);
    assert!(end < 0.03, "{end}");
}
