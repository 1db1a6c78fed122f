//! When a change of settings needs a new learner: the rule the window warns by and the
//! learner thread acts on.

use super::config::Config;
use super::learning::Learning;

/// Whether going from `applied` to `next` needs a new learner rather than a live update at the
/// next epoch: another seed (another random stream), or parameters the learner cannot carry
/// its model over to (`LearnerParams::carries_over_to`), another learning, or any change an
/// online learner reads (it takes none live). Keys the learner does not see (epochs,
/// trials, eval_every) never restart it.
pub fn needs_new_learner(applied: &Config, next: &Config) -> bool {
    applied.seed != next.seed
        || applied.learning != next.learning
        || online_change(applied, next)
        || !applied
            .learner_params()
            .carries_over_to(&next.learner_params())
}

/// Whether an online learner would learn differently under `next`.
fn online_change(applied: &Config, next: &Config) -> bool {
    next.learning == Learning::Online
        && (applied.online_params() != next.online_params()
            || applied.goal_selection != next.goal_selection
            || applied.inverse_model != next.inverse_model)
}
