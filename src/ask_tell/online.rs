//! Online goal babbling (Rolf, Steil, Gienger 2011) by ask and tell: the learner asks for one
//! posture at a time and learns from what it reached before it asks the next.

use super::checks;
use super::error::AskTellError;
use super::evaluation;
use super::joints::{JointUnits, Joints};
use crate::engine::learn::online::goal_selection::GoalSelection;
use crate::engine::learn::online::online_learner::{OnlineLearner, OnlineParams};
use crate::engine::{JointSpace, LearnedModel, PerformanceError};
use crate::experiment::Config;

/// Where the learner is.
enum Stage {
    /// Waiting for what the home posture reaches, which its first model is made from.
    AtHome {
        params: Box<OnlineParams<JointSpace>>,
        goal_selection: GoalSelection,
        seed: u64,
        trial: u64,
    },
    /// Learning, sample by sample.
    Learning(Box<OnlineLearner<JointSpace>>),
}

/// What the learner is waiting to be told.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Asked {
    Posture,
    Evaluation,
}

/// An online goal-babbling learner driven by ask and tell: [`OnlineAskTell::ask`] gives one
/// posture, [`OnlineAskTell::tell`] takes the effector point it reached.
///
/// The first posture asked is the home posture: what it reaches makes the learner's first
/// model (g(x) = q_home everywhere) and is not a sample; every later one is a sample, learned
/// from as it is told. Postures are m values in the robot's units (see [`Joints`]), points n
/// effector coordinates in metres, the config's observed coordinates.
pub struct OnlineAskTell {
    stage: Stage,
    units: JointUnits,
    n: usize,
    goals: Vec<f64>,
    asked: Option<Asked>,
}

impl OnlineAskTell {
    /// A learner for `joints`, learning online by `config`'s keys (its robot keys aside),
    /// trial `trial` of a run seeded with `seed`.
    pub fn new(
        config: &Config,
        joints: &Joints,
        seed: u64,
        trial: u64,
    ) -> Result<Self, AskTellError> {
        let units = JointUnits::new(joints)?;
        let params = config.online_params();
        let n = params.observation.dims();
        let goals = params.goals.clone();
        let params = OnlineParams {
            robot: units.space.clone(),
            observation: params.observation,
            goals: params.goals,
            home: units.home.clone(),
            exploration_sigma: params.exploration_sigma,
            sigma_delta: params.sigma_delta,
            movement_steps: params.movement_steps,
            home_probability: params.home_probability,
            model: params.model,
            learning_rate: params.learning_rate,
            noise: params.noise,
        };
        Ok(Self {
            stage: Stage::AtHome {
                params: Box::new(params),
                goal_selection: config.goal_selection.unwrap_or_default(),
                seed,
                trial,
            },
            units,
            n,
            goals,
            asked: None,
        })
    }

    /// m, the joints of each posture.
    pub fn joints(&self) -> usize {
        self.units.joints()
    }

    /// n, the coordinates of each reached point.
    pub fn dims(&self) -> usize {
        self.n
    }

    /// The next posture to execute, m values in the robot's units: tell what it reached with
    /// [`OnlineAskTell::tell`].
    pub fn ask(&mut self) -> Result<Vec<f64>, AskTellError> {
        self.check_can_ask()?;
        let posture = match &mut self.stage {
            Stage::AtHome { params, .. } => self.units.to_robot(&params.home),
            Stage::Learning(learner) => self.units.to_robot(learner.command()),
        };
        self.asked = Some(Asked::Posture);
        Ok(posture)
    }

    /// The effector point the asked posture reached, n values: learns from it.
    pub fn tell(&mut self, reached: &[f64]) -> Result<(), AskTellError> {
        if self.asked != Some(Asked::Posture) {
            return Err(AskTellError::NotAsked {
                expected: "a posture",
            });
        }
        checks::rows("the reached point", reached, self.n, Some(1))?;
        self.asked = None;
        match &mut self.stage {
            Stage::Learning(learner) => learner.learn_observed(reached),
            Stage::AtHome {
                params,
                goal_selection,
                seed,
                trial,
            } => {
                let learner = OnlineLearner::at_home((**params).clone(), reached, *seed, *trial)
                    .with_goal_selection_at(*goal_selection, reached);
                self.stage = Stage::Learning(Box::new(learner));
            }
        }
        Ok(())
    }

    /// The postures g(x*) of X* ([`OnlineAskTell::evaluation_targets`]), rows of m in the
    /// robot's units, joint limits applied: tell what they reached with
    /// [`OnlineAskTell::tell_evaluation`].
    pub fn ask_evaluation(&mut self) -> Result<Vec<f64>, AskTellError> {
        self.check_can_ask()?;
        let postures = self.estimate(&self.goals)?;
        self.asked = Some(Asked::Evaluation);
        Ok(postures)
    }

    /// The performance error (eq. 3) of what the evaluation postures reached, rows of n.
    pub fn tell_evaluation(&mut self, reached: &[f64]) -> Result<PerformanceError, AskTellError> {
        if self.asked != Some(Asked::Evaluation) {
            return Err(AskTellError::NotAsked {
                expected: "the evaluation postures",
            });
        }
        let error = evaluation::error(reached, &self.goals, self.n)?;
        self.asked = None;
        Ok(error)
    }

    /// g(x*) for rows of n targets: rows of m in the robot's units, joint limits applied.
    pub fn estimate(&self, targets: &[f64]) -> Result<Vec<f64>, AskTellError> {
        let model = self.model().ok_or(AskTellError::NotStarted)?;
        evaluation::postures(model, &self.units, targets, self.n)
    }

    /// X*, the goals and the evaluation set, rows of n in metres.
    pub fn evaluation_targets(&self) -> &[f64] {
        &self.goals
    }

    /// The samples learned from so far.
    pub fn samples(&self) -> u64 {
        match &self.stage {
            Stage::AtHome { .. } => 0,
            Stage::Learning(learner) => learner.samples(),
        }
    }

    /// The model learned so far, in learner units; none before the home posture's point was
    /// told.
    pub fn model(&self) -> Option<&LearnedModel> {
        match &self.stage {
            Stage::AtHome { .. } => None,
            Stage::Learning(learner) => Some(learner.model()),
        }
    }

    fn check_can_ask(&self) -> Result<(), AskTellError> {
        match self.asked {
            Some(Asked::Posture) => Err(AskTellError::StillAsked {
                pending: "a posture",
            }),
            Some(Asked::Evaluation) => Err(AskTellError::StillAsked {
                pending: "the evaluation postures",
            }),
            None => Ok(()),
        }
    }
}
