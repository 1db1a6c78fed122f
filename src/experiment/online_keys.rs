//! The keys that mean something for one kind of learning only: online keys are refused in a
//! batch config, filled in with their defaults in an online one, and checked there.

use super::budget::MAX_CURVE_POINTS;
use super::config::Config;
use super::error::ConfigError;
use super::learning::{
    EVAL_EVERY_SAMPLES, EXPLORATION_SIGMA, HOME_PROBABILITY, InverseModel, LLM_RADIUS_M, Learning,
    MOVEMENT_STEPS, SAMPLES, SIGMA_DELTA,
};
use super::toml_values::check_number;
use crate::engine::Strategy;

impl Config {
    /// The online-only keys this config sets, by name.
    fn online_keys_set(&self) -> Vec<&'static str> {
        [
            ("exploration_sigma", self.exploration_sigma.is_some()),
            ("sigma_delta", self.sigma_delta.is_some()),
            ("movement_steps", self.movement_steps.is_some()),
            ("home_probability", self.home_probability.is_some()),
            ("llm_radius_m", self.llm_radius_m.is_some()),
            ("samples", self.samples.is_some()),
            ("eval_every_samples", self.eval_every_samples.is_some()),
            ("goal_selection", self.goal_selection.is_some()),
            ("stop", self.stop.is_some()),
        ]
        .into_iter()
        .filter_map(|(key, set)| set.then_some(key))
        .collect()
    }

    /// Online keys in a batch config are refused (nothing would read them); batch keys in an
    /// online config are ignored, as presets and config files for batch learning state them.
    /// What online learning does not do yet is refused.
    pub(super) fn check_learning(&self) -> Result<(), ConfigError> {
        match self.learning {
            Learning::Batch => {
                if let Some(key) = self.online_keys_set().first() {
                    return Err(ConfigError::range(
                        key,
                        "is a key of online learning; set learning = \"online\" to use it",
                    ));
                }
                if self.inverse_model == Some(InverseModel::Llm) {
                    return Err(ConfigError::range(
                        "inverse_model",
                        "batch learning fits the polynomial; the local linear map (llm) \
                         learns with learning = \"online\"",
                    ));
                }
                Ok(())
            }
            Learning::Online => self.check_online(),
        }
    }

    fn check_online(&self) -> Result<(), ConfigError> {
        if self.strategy != Strategy::Goal {
            return Err(ConfigError::range(
                "strategy",
                "online learning is goal babbling (strategy = \"goal\"); motor and direct \
                 exploration learn with learning = \"batch\"",
            ));
        }
        for (key, x) in [
            ("exploration_sigma", self.exploration_sigma),
            ("sigma_delta", self.sigma_delta),
            ("home_probability", self.home_probability),
            ("llm_radius_m", self.llm_radius_m),
        ] {
            if let Some(x) = x {
                check_number(key, x)?;
            }
        }
        let points = self.online_curve_points().unwrap_or(0);
        if points > MAX_CURVE_POINTS {
            return Err(ConfigError::range(
                "eval_every_samples",
                format!(
                    "(samples / eval_every_samples + 2) × trials curve points come to {points}, \
                     more than the {MAX_CURVE_POINTS} allowed; raise eval_every_samples or \
                     lower samples or trials"
                ),
            ));
        }
        if let Some(p) = self.home_probability
            && p > 1.0
        {
            return Err(ConfigError::range(
                "home_probability",
                format!("is a probability, from 0 to 1; got {p}"),
            ));
        }
        Ok(())
    }

    /// Online, the points of the learning curves, all trials together.
    pub(super) fn online_curve_points(&self) -> Option<u128> {
        (self.learning == Learning::Online).then(|| {
            let every = self.eval_every_samples.unwrap_or(EVAL_EVERY_SAMPLES).max(1);
            (u128::from(self.trial_length() / every) + 2) * self.trials as u128
        })
    }

    /// The online keys' defaults, where a key is unset and learning is online.
    pub(super) fn resolve_online(&mut self) {
        if self.learning != Learning::Online {
            return;
        }
        self.inverse_model.get_or_insert(InverseModel::Llm);
        self.exploration_sigma.get_or_insert(EXPLORATION_SIGMA);
        self.sigma_delta.get_or_insert(SIGMA_DELTA);
        self.movement_steps.get_or_insert(MOVEMENT_STEPS);
        self.home_probability.get_or_insert(HOME_PROBABILITY);
        self.llm_radius_m.get_or_insert(LLM_RADIUS_M);
        self.samples.get_or_insert(SAMPLES);
        self.eval_every_samples.get_or_insert(EVAL_EVERY_SAMPLES);
        self.goal_selection.get_or_insert_default();
        self.stop.get_or_insert_default();
    }

    /// A trial's length in its own steps: epochs in batch learning, samples online.
    pub fn trial_length(&self) -> u64 {
        match self.learning {
            Learning::Batch => self.epochs,
            Learning::Online => self.samples.unwrap_or(SAMPLES),
        }
    }

    /// A trial's steps between evaluations of its error: `eval_every` epochs, or
    /// `eval_every_samples` samples online.
    pub fn evaluation_interval(&self) -> u64 {
        match self.learning {
            Learning::Batch => self.eval_every,
            Learning::Online => self.eval_every_samples.unwrap_or(EVAL_EVERY_SAMPLES).max(1),
        }
    }

    /// The samples one step of a trial makes: an epoch's, or one online.
    pub fn samples_per_step(&self) -> u64 {
        match self.learning {
            Learning::Batch => self.epoch_samples(),
            Learning::Online => 1,
        }
    }

    /// Whether a trial may end before its length without diverging: online, by its `stop`
    /// rule.
    pub fn may_stop_early(&self) -> bool {
        self.learning == Learning::Online
            && self.stop.unwrap_or_default() != super::online_stop::StopRule::Samples
    }

    /// What [`trial_length`](Self::trial_length) counts: "epochs" or "samples".
    pub fn length_unit(&self) -> &'static str {
        match self.learning {
            Learning::Batch => "epochs",
            Learning::Online => "samples",
        }
    }
}
