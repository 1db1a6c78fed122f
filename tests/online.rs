//! Online goal babbling as described (Rolf, Steil, Gienger, ICDL 2011): from every movement's
//! samples, with a local linear map, on the planar arm's position task.

use babble::engine::learn::online::online_learner::{OnlineLearner, OnlineParams};
use babble::experiment::ConfigSource;

fn params(joints: usize, sigma: f64) -> OnlineParams {
    let config = ConfigSource::preset("fig8-position", &[&format!("joints={joints}")])
        .load()
        .expect("config");
    let learner = config.learner_params();
    OnlineParams {
        goals: learner.targets.evaluation_points(),
        robot: learner.robot,
        observation: learner.observation,
        home: learner.home,
        exploration_sigma: sigma,
        sigma_delta: 0.1,
        movement_steps: 25,
        home_probability: 0.1,
        radius_m: 0.1,
        learning_rate: 0.5,
    }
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
            learner.map().prototypes()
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
            learner.map().prototypes(),
            50_000.0 / secs
        );
        assert!(end < 0.03, "seed {seed}: {end}");
    }
}
