//! `babble bench --online`: the online learner's single-threaded throughput on planar
//! position tasks, each learned from scratch for a fixed number of samples, and the setup a
//! peer implementation needs to run the same loop.

use std::time::Instant;

use serde::Serialize;

use super::config_source::ConfigSource;
use super::error::ConfigError;
use crate::engine::Robot;
use crate::engine::learn::noise::SensoryNoise;
use crate::engine::learn::online::online_learner::{OnlineLearner, OnlineParams};
use crate::engine::learn::online::online_model::OnlineModel;

/// A planar position setup learned online: m joints, exploration σ in radians.
pub struct OnlineBenchCase {
    pub name: &'static str,
    pub joints: usize,
    pub sigma_rad: f64,
}

/// The two setups of the online agreement figures: m = 20 with σ = 0.05, m = 5 with σ = 0.1.
pub const ONLINE_CASES: &[OnlineBenchCase] = &[
    OnlineBenchCase {
        name: "online llm m=20",
        joints: 20,
        sigma_rad: 0.05,
    },
    OnlineBenchCase {
        name: "online llm m=5",
        joints: 5,
        sigma_rad: 0.1,
    },
];

/// Samples of one measured run, as in the agreement figures.
pub const SAMPLES_PER_RUN: u64 = 50_000;

#[derive(Clone, Debug, Serialize)]
pub struct OnlineBenchResult {
    pub case: String,
    pub runs: u64,
    pub samples: u64,
    pub wall_secs: f64,
    pub samples_per_sec: f64,
    /// The mean error on X* before and after learning, over the runs.
    pub start_error_m: f64,
    pub final_error_m: f64,
    /// The most prototypes any run ended with.
    pub prototypes: usize,
}

/// The fig8-position arm with `case`'s joints, the online parameters of the figures (σ_Δ 0.1,
/// 25 steps, home 0.1, radius 0.1 m, η 0.5).
pub fn online_params(case: &OnlineBenchCase) -> Result<OnlineParams, ConfigError> {
    let joints = format!("joints={}", case.joints);
    let config = ConfigSource::preset("fig8-position", &[&joints]).load()?;
    let learner = config.learner_params();
    Ok(OnlineParams {
        goals: learner.targets.evaluation_points(),
        robot: learner.robot,
        observation: learner.observation,
        home: learner.home,
        exploration_sigma: case.sigma_rad,
        sigma_delta: 0.1,
        movement_steps: 25,
        home_probability: 0.1,
        model: OnlineModel::Llm { radius_m: 0.1 },
        learning_rate: 0.5,
        noise: SensoryNoise::default(),
    })
}

/// Learns `case` from scratch `runs` times (seeds 1, 2, …) for [`SAMPLES_PER_RUN`] samples
/// each, timing the learning alone.
pub fn measure_online(case: &OnlineBenchCase, runs: u64) -> Result<OnlineBenchResult, ConfigError> {
    let params = online_params(case)?;
    let (mut wall_secs, mut start_error_m, mut final_error_m, mut prototypes) = (0.0, 0.0, 0.0, 0);
    for seed in 1..=runs {
        let mut learner = OnlineLearner::new(params.clone(), seed, 0);
        start_error_m += learner.error().mean_m / runs as f64;
        let clock = Instant::now();
        learner.run(SAMPLES_PER_RUN);
        wall_secs += clock.elapsed().as_secs_f64();
        final_error_m += learner.error().mean_m / runs as f64;
        let grown = learner.model().llm().map_or(0, |map| map.prototypes());
        prototypes = prototypes.max(grown);
    }
    let samples = runs * SAMPLES_PER_RUN;
    Ok(OnlineBenchResult {
        case: case.name.to_string(),
        runs,
        samples,
        wall_secs,
        samples_per_sec: samples as f64 / wall_secs,
        start_error_m,
        final_error_m,
        prototypes,
    })
}

/// The setup as JSON for `scripts/online-goal-babbling.py`: the arm's segments and limits,
/// home, X*'s points and the online parameters; `None` for a robot that is not a planar arm.
pub fn peer_setup(params: &OnlineParams) -> Option<serde_json::Value> {
    let Robot::Planar(arm) = &params.robot else {
        return None;
    };
    let OnlineModel::Llm { radius_m } = params.model else {
        return None;
    };
    let n = params.observation.dims();
    let goals: Vec<&[f64]> = params.goals.chunks_exact(n).collect();
    Some(serde_json::json!({
        "segments_m": arm.segments_m(),
        "limits_rad": arm.limits().map(|l| [l.min_rad, l.max_rad]),
        "home": params.home,
        "goals": goals,
        "exploration_sigma": params.exploration_sigma,
        "sigma_delta": params.sigma_delta,
        "movement_steps": params.movement_steps,
        "home_probability": params.home_probability,
        "radius_m": radius_m,
        "learning_rate": params.learning_rate,
    }))
}
