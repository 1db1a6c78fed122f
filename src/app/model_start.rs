//! A model file opened in the window (`babble gui --model`): the config it was learned with and
//! a learner holding its model at the epoch it was saved, as a session the window resumes.

use crate::engine::Learner;
use crate::engine::learn::learner::LearnerState;
use crate::engine::learn::online::online_learner::OnlineLearner;
use crate::experiment::learning::Learning;
use crate::experiment::session::Session;
use crate::experiment::stepped_trial::TrialState;
use crate::ik::IkModel;

/// The session that starts the window on `model`; why not, naming `origin`, if its model does
/// not fit the learner its config builds.
pub fn session_of_model(model: &IkModel, origin: &str) -> Result<Session, String> {
    let config = model.config().map_err(|e| e.to_string())?;
    let provenance = &model.file().provenance;
    if config.learning == Learning::Online {
        return online_session_of_model(model, origin);
    }
    let state = LearnerState {
        epoch: provenance.epochs,
        parameters: model.learned().parameters().to_vec(),
        // Where the random stream was is not in a model file: running on explores afresh.
        stream_position: 0,
        diverged_at: None,
    };
    let learner =
        Learner::resume(config.learner_params(), config.seed, 0, &state).ok_or_else(|| {
            format!(
                "{origin}: its model has {} numbers, which its config's learner does not",
                state.parameters.len()
            )
        })?;
    let curve = vec![(state.epoch, learner.error())];
    Ok(Session::new(&config, TrialState::Batch(state), curve))
}

/// An online learner's session: a fresh learner of the model's config and seed, at home, with
/// the file's model and sample count (where it was in its movements is not in a model file).
fn online_session_of_model(model: &IkModel, origin: &str) -> Result<Session, String> {
    let config = model.config().map_err(|e| e.to_string())?;
    let rule = config.goal_selection.unwrap_or_default();
    let fresh =
        OnlineLearner::new(config.online_params(), config.seed, 0).with_goal_selection(rule);
    let mut state = fresh.state();
    state.model = model.learned().parameters().into_owned();
    state.samples = model.file().provenance.samples.unwrap_or(0);
    let learner = OnlineLearner::resume(config.online_params(), config.seed, 0, rule, &state)
        .map_err(|e| format!("{origin}: its model does not fit its config's learner: {e}"))?;
    let curve = vec![(state.samples, learner.error())];
    Ok(Session::new(
        &config,
        TrialState::Online(Box::new(state)),
        curve,
    ))
}
