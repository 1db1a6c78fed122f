//! An online learner's whole state as plain data, to save and resume it bit for bit: the
//! samples learned from, the random stream's position, the model's parameters and, in
//! [`OnlineMotion`], the movement under way, the exploration walk's A and b, the previous
//! sample and the goal chooser's memory. The working buffers are rewritten by every sample
//! before they are read, so they are not state.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::goal_selection::GoalSelection;
use super::online_learner::{Movement, OnlineLearner, OnlineParams};

/// An online learner's state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OnlineState {
    /// The samples learned from.
    pub samples: u64,
    /// The random stream's position, in 32-bit words.
    pub stream_position: u128,
    /// The model's parameters, as `LearnedModel::parameters` gives them.
    pub model: Vec<f64>,
    /// The rest.
    pub motion: OnlineMotion,
}

/// What an online learner holds beyond its model, samples and random stream.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OnlineMotion {
    /// The movement under way.
    pub movement: Movement,
    /// The walk's A, m × n row by row.
    pub walk_a: Vec<f64>,
    /// The walk's b, m.
    pub walk_b: Vec<f64>,
    /// The previous sample's target.
    pub last_target: Vec<f64>,
    /// The previous sample's observed point.
    pub last_x: Vec<f64>,
    /// The previous sample's observed posture.
    pub last_q: Vec<f64>,
    /// The previous sample's commanded posture.
    pub last_command: Vec<f64>,
    /// Whether the previous sample was one of a movement home.
    pub went_home: bool,
    /// The error last seen at each goal (error-driven goal selection only).
    pub goal_errors_m: Vec<f64>,
    /// The current movement's goal, an index into X*.
    pub goal: usize,
}

/// Why a saved state does not fit the learner its config builds; each names the field.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum OnlineStateError {
    /// A list of the wrong length.
    #[error("online.{field} holds {got} numbers where this learner has {want}")]
    Length {
        /// The field, as saved.
        field: &'static str,
        /// Its length.
        got: usize,
        /// The learner's.
        want: usize,
    },
    /// Model parameters that do not fit.
    #[error("its {got} model numbers are not a {kind} of this learner's shape")]
    Model {
        /// The model's kind.
        kind: &'static str,
        /// How many numbers there were.
        got: usize,
    },
    /// A movement past its last step.
    #[error("online.movement has made {done} steps of a movement of {steps}")]
    Movement {
        /// Steps made.
        done: usize,
        /// Steps of a movement.
        steps: usize,
    },
    /// A goal X* does not have.
    #[error("online.goal is {goal}, but X* has {goals} goals")]
    Goal {
        /// The goal saved.
        goal: usize,
        /// X*'s goals.
        goals: usize,
    },
}

impl OnlineLearner {
    /// Where this learner is (see [`OnlineState`]).
    pub fn state(&self) -> OnlineState {
        let (a, b) = self.walk.perturbation();
        let (errors_m, goal) = self.goal_chooser.memory();
        OnlineState {
            samples: self.samples,
            stream_position: self.rng.get_word_pos(),
            model: self.model.parameters().into_owned(),
            motion: OnlineMotion {
                movement: self.movement.clone(),
                walk_a: a.to_vec(),
                walk_b: b.to_vec(),
                last_target: self.last_target.clone(),
                last_x: self.last_x.clone(),
                last_q: self.last_q.clone(),
                last_command: self.last_command.clone(),
                went_home: self.went_home,
                goal_errors_m: errors_m.to_vec(),
                goal,
            },
        }
    }

    /// The learner of `params` (seed, trial and goal rule as it was made with) at `state`,
    /// going on exactly as the one that saved it; why not, if `state` does not fit it.
    pub fn resume(
        params: OnlineParams,
        seed: u64,
        trial: u64,
        rule: GoalSelection,
        state: &OnlineState,
    ) -> Result<Self, OnlineStateError> {
        let mut learner = OnlineLearner::new(params, seed, trial).with_goal_selection(rule);
        let n = learner.params.observation.dims();
        let m = learner.params.robot.joints();
        let goals = learner.params.goals.len() / n.max(1);
        let motion = &state.motion;
        let length = |field, got: &[f64], want| match got.len() == want {
            true => Ok(()),
            false => Err(OnlineStateError::Length {
                field,
                got: got.len(),
                want,
            }),
        };
        length("walk_a", &motion.walk_a, m * n)?;
        length("walk_b", &motion.walk_b, m)?;
        length("last_target", &motion.last_target, n)?;
        length("last_x", &motion.last_x, n)?;
        length("last_q", &motion.last_q, m)?;
        length("last_command", &motion.last_command, m)?;
        let steps = learner.params.movement_steps;
        match &motion.movement {
            Movement::ToGoal { from, to, done } => {
                length("movement.from", from, n)?;
                length("movement.to", to, n)?;
                check_done(*done, steps)?;
            }
            Movement::Home { from, done } => {
                length("movement.from", from, m)?;
                check_done(*done, steps)?;
            }
        }
        if motion.goal >= goals {
            return Err(OnlineStateError::Goal {
                goal: motion.goal,
                goals,
            });
        }
        let kept = learner.goal_chooser.memory().0.len();
        length("goal_errors_m", &motion.goal_errors_m, kept)?;
        if !learner.model.restore(&state.model) {
            return Err(OnlineStateError::Model {
                kind: learner.model.kind(),
                got: state.model.len(),
            });
        }
        learner
            .walk
            .set_perturbation(&motion.walk_a, &motion.walk_b);
        learner
            .goal_chooser
            .restore(&motion.goal_errors_m, motion.goal);
        learner.movement = motion.movement.clone();
        learner.last_target.clone_from(&motion.last_target);
        learner.last_x.clone_from(&motion.last_x);
        learner.last_q.clone_from(&motion.last_q);
        learner.last_command.clone_from(&motion.last_command);
        learner.went_home = motion.went_home;
        learner.samples = state.samples;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(trial);
        rng.set_word_pos(state.stream_position);
        learner.rng = rng;
        Ok(learner)
    }
}

fn check_done(done: usize, steps: usize) -> Result<(), OnlineStateError> {
    // A movement whose last step is made gives way to the next at once.
    match done < steps.max(1) {
        true => Ok(()),
        false => Err(OnlineStateError::Movement { done, steps }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::Observation;
    use crate::engine::learn::noise::SensoryNoise;
    use crate::engine::learn::online::online_model::OnlineModel;

    fn params(model: OnlineModel) -> OnlineParams {
        let goals: Vec<f64> = (0..5)
            .flat_map(|i| (0..5).map(move |j| [0.2 * i as f64 - 0.4, 0.5 + 0.1 * j as f64]))
            .flatten()
            .collect();
        OnlineParams {
            robot: crate::engine::Robot::Planar(crate::engine::Arm::uniform(3, 1.0)),
            observation: Observation::PLANAR_POSITION,
            goals,
            home: vec![0.3, 0.6, 0.4],
            exploration_sigma: 0.1,
            sigma_delta: 0.1,
            movement_steps: 7,
            home_probability: 0.3,
            model,
            learning_rate: 0.5,
            noise: SensoryNoise::default(),
        }
    }

    /// Stopped anywhere (mid-movement, on the way home, just after a goal) and resumed from
    /// its state through JSON, a learner goes on with the very numbers of one that never
    /// stopped.
    #[test]
    fn a_resumed_learner_goes_on_bit_for_bit() {
        let models = [
            OnlineModel::Llm { radius_m: 0.1 },
            OnlineModel::Polynomial {
                degree: 2,
                scaling: None,
            },
        ];
        for model in models {
            for rule in [GoalSelection::Random, GoalSelection::Error] {
                let p = params(model.clone());
                let mut through = OnlineLearner::new(p.clone(), 5, 2).with_goal_selection(rule);
                through.run(900);
                for stop in [0, 1, 7, 93, 400] {
                    let mut saved = OnlineLearner::new(p.clone(), 5, 2).with_goal_selection(rule);
                    saved.run(stop);
                    let text = serde_json::to_string(&saved.state()).expect("json");
                    let state: OnlineState = serde_json::from_str(&text).expect("read back");
                    assert_eq!(state, saved.state());
                    let mut resumed =
                        OnlineLearner::resume(p.clone(), 5, 2, rule, &state).expect("fits");
                    resumed.run(900 - stop);
                    assert_eq!(
                        resumed.state(),
                        through.state(),
                        "{model:?} {rule:?} from {stop}"
                    );
                    let bits = |l: &OnlineLearner| {
                        l.model()
                            .parameters()
                            .iter()
                            .map(|v| v.to_bits())
                            .collect::<Vec<_>>()
                    };
                    assert_eq!(bits(&resumed), bits(&through));
                }
            }
        }
    }

    #[test]
    fn a_state_that_does_not_fit_is_refused_by_field() {
        let p = params(OnlineModel::Llm { radius_m: 0.1 });
        let mut learner = OnlineLearner::new(p.clone(), 1, 0);
        learner.run(50);
        let good = learner.state();
        let resume = |s: &OnlineState| {
            OnlineLearner::resume(p.clone(), 1, 0, GoalSelection::Random, s)
                .err()
                .map(|e| e.to_string())
        };
        assert_eq!(resume(&good), None);
        let mut bad = good.clone();
        bad.motion.walk_a.pop();
        assert!(resume(&bad).is_some_and(|e| e.contains("walk_a")));
        let mut bad = good.clone();
        bad.model.push(1.0);
        assert!(resume(&bad).is_some_and(|e| e.contains("model numbers")));
        let mut bad = good.clone();
        bad.motion.goal = 25;
        assert!(resume(&bad).is_some_and(|e| e.contains("25 goals")));
        let mut bad = good;
        bad.motion.movement = Movement::Home {
            from: vec![0.0; 3],
            done: 7,
        };
        assert!(resume(&bad).is_some_and(|e| e.contains("7 steps")));
    }
}
