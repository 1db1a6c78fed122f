//! One online trial: an online learner run for the configured samples, evaluated along the way.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use super::config::Config;
use super::curve::{CurvePoint, TrialResult};
use super::learning::{self, InverseModel};
use crate::engine::LearnedModel;
use crate::engine::learn::model::conditioning::{InputConditioning, InputScaling};
use crate::engine::learn::online::online_learner::{OnlineLearner, OnlineParams};
use crate::engine::learn::online::online_model::OnlineModel;

impl Config {
    /// The online learner's view of this config.
    pub fn online_params(&self) -> OnlineParams {
        let params = self.learner_params();
        OnlineParams {
            goals: params.targets.evaluation_points(),
            robot: params.robot,
            observation: params.observation,
            home: params.home,
            exploration_sigma: self
                .exploration_sigma
                .unwrap_or(learning::EXPLORATION_SIGMA),
            sigma_delta: self.sigma_delta.unwrap_or(learning::SIGMA_DELTA),
            movement_steps: self.movement_steps.unwrap_or(learning::MOVEMENT_STEPS),
            home_probability: self.home_probability.unwrap_or(learning::HOME_PROBABILITY),
            model: match self.inverse_model.unwrap_or(InverseModel::Llm) {
                InverseModel::Llm => OnlineModel::Llm {
                    radius_m: self.llm_radius_m.unwrap_or(learning::LLM_RADIUS_M),
                },
                InverseModel::Polynomial => OnlineModel::Polynomial {
                    degree: params.degree,
                    scaling: match params.conditioning {
                        InputConditioning::Raw => None,
                        InputConditioning::Targets => {
                            Some(InputScaling::from_bounds(&params.targets.bounds()))
                        }
                    },
                },
            },
            learning_rate: self.learning_rate,
            noise: params.noise,
        }
    }
}

/// Runs online trial `trial` of `config`: errors at sample 0, every `eval_every_samples` and
/// the last, or up to where its `stop` rule ends it; `progress` is told the samples since it was last called. Each curve point's
/// epoch is its sample count, online learning having no epochs. With the result, the model
/// learned by the end. Once `cancel` is set it ends at the next evaluation.
pub fn run_online_trial(
    config: &Config,
    trial: usize,
    progress: &(dyn Fn(u64) + Sync),
    cancel: &AtomicBool,
) -> (TrialResult, LearnedModel) {
    let start = Instant::now();
    let total = config.trial_length();
    let every = config.evaluation_interval();
    let stop = config.stop.unwrap_or_default();
    let mut learner = OnlineLearner::new(config.online_params(), config.seed, trial as u64)
        .with_goal_selection(config.goal_selection.unwrap_or_default());
    let point = |learner: &OnlineLearner, error| CurvePoint {
        epoch: learner.samples(),
        samples: learner.samples(),
        error,
        elapsed_secs: start.elapsed().as_secs_f64(),
    };
    let mut curve = vec![point(&learner, learner.error())];
    let mut diverged_at = None;
    while learner.samples() < total && !cancel.load(Ordering::Relaxed) {
        let chunk = every.min(total - learner.samples());
        learner.run(chunk);
        progress(chunk);
        let error = learner.error();
        if !error.is_finite() {
            diverged_at = Some(learner.samples());
            progress(total - learner.samples());
            break;
        }
        curve.push(point(&learner, error));
        if stop.stops(&curve) {
            progress(total - learner.samples());
            break;
        }
    }
    let result = TrialResult {
        trial,
        curve,
        diverged_at,
    };
    (result, learner.model().clone())
}
