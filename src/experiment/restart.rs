//! When a change of settings needs a new learner: the rule the window warns by and the
//! learner thread acts on.

use super::config::Config;

/// Whether going from `applied` to `next` needs a new learner rather than a live update at the
/// next epoch: another seed (another random stream), or parameters the learner cannot carry
/// its model over to (`LearnerParams::carries_over_to`). Keys the learner does not see (epochs,
/// trials, eval_every) never restart it.
pub fn needs_new_learner(applied: &Config, next: &Config) -> bool {
    applied.seed != next.seed
        || !applied
            .learner_params()
            .carries_over_to(&next.learner_params())
}
