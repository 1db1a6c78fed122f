//! Online goal babbling (Rolf, Steil, Gienger, ICDL 2011), defined plainly: the robot moves
//! continuously from goal to goal, learning from every sample as it is made.
//!
//! A movement runs the targets on a straight line from the current target to a goal in S
//! equal steps, one sample each: q_t = g(x*_t) + A_t·x*_t + b_t (the exploration walk),
//! clamped to the limits and observed. Each sample is weighted against the previous one,
//! w = w_dir·w_eff with w_dir = ½(1 + cos∠(x_t − x_{t−1}, x*_t − x*_{t−1})) and
//! w_eff = min(1, ‖x_t − x_{t−1}‖ / ‖q_t − q_{t−1}‖), and learned from at once. After a goal,
//! with probability `home_probability` the robot returns home on a straight joint-space line
//! in S steps, learning those samples with w_eff alone; never twice in a row, and the next
//! movement starts from home. With sensory noise, the weights and the learning see the noisy
//! observations, as in batch learning; the arm moves as commanded.
//!
//! A sample's command never depends on what the sample will observe, so a learner told what
//! its commands reached (`crate::ask_tell`) runs the same learner: [`OnlineLearner::command`],
//! then [`OnlineLearner::learn_observed`], on a robot known only by its joints
//! ([`CommandSpace`]).

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::exploration_walk::ExplorationWalk;
use super::goal_selection::{GoalChooser, GoalSelection};
use super::online_model::{self, OnlineModel, StepScratch};
use crate::engine::learn::metrics::{PerformanceError, distance, performance_error};
use crate::engine::learn::model::learned_model::LearnedModel;
use crate::engine::learn::noise::SensoryNoise;
use crate::engine::robot::command_space::CommandSpace;
use crate::engine::{Observation, Robot};

/// What defines an online learner.
#[derive(Clone, Debug, PartialEq)]
pub struct OnlineParams<R = Robot> {
    /// The robot, in learner units: a [`Robot`], or only its joints when the learner is told
    /// what its commands reach.
    pub robot: R,
    /// Which effector coordinates x consists of.
    pub observation: Observation,
    /// The goals: X*'s points, n values each.
    pub goals: Vec<f64>,
    /// The home posture, learner units.
    pub home: Vec<f64>,
    /// σ of the exploration walk, learner units.
    pub exploration_sigma: f64,
    /// σ_Δ as a share of σ.
    pub sigma_delta: f64,
    /// S, the samples of one movement.
    pub movement_steps: usize,
    /// The chance of returning home after a goal.
    pub home_probability: f64,
    /// What g is and how it starts.
    pub model: OnlineModel,
    /// η.
    pub learning_rate: f64,
    /// The sensory noise on what the learner observes.
    pub noise: SensoryNoise,
}

/// Where the current movement is.
#[derive(Clone, Debug, PartialEq)]
enum Movement {
    /// From target `from` to goal `to`, `done` of S steps made.
    ToGoal {
        from: Vec<f64>,
        to: Vec<f64>,
        done: usize,
    },
    /// From posture `from` to home, `done` of S steps made.
    Home { from: Vec<f64>, done: usize },
}

/// An online goal-babbling learner.
pub struct OnlineLearner<R = Robot> {
    params: OnlineParams<R>,
    model: LearnedModel,
    rng: ChaCha8Rng,
    walk: ExplorationWalk,
    movement: Movement,
    /// The previous sample: target, observed point, observed posture.
    last_target: Vec<f64>,
    last_x: Vec<f64>,
    last_q: Vec<f64>,
    /// The previous sample's commanded posture, where a way home starts.
    last_command: Vec<f64>,
    samples: u64,
    scratch: StepScratch,
    /// This sample's command, target and observed point, and the posture observed.
    q: Vec<f64>,
    target: Vec<f64>,
    x: Vec<f64>,
    q_seen: Vec<f64>,
    goal_chooser: GoalChooser,
}

impl OnlineLearner {
    /// A learner at home, its model g(x) = q_home (see [`OnlineModel::at_home`]).
    pub fn new(params: OnlineParams, seed: u64, trial: u64) -> Self {
        let home_x = home_effector(&params);
        Self::at_home(params, &home_x, seed, trial)
    }

    /// This learner choosing its goals by `rule` from the next goal on (the first movement,
    /// drawn when it was made, is uniform).
    pub fn with_goal_selection(self, rule: GoalSelection) -> Self {
        let home_x = home_effector(&self.params);
        self.with_goal_selection_at(rule, &home_x)
    }

    /// The performance error on X*, as batch learning measures it.
    pub fn error(&self) -> PerformanceError {
        performance_error(
            &self.params.robot,
            self.params.observation,
            &self.model,
            &self.params.goals,
        )
    }

    /// Learns from `count` more samples.
    pub fn run(&mut self, count: u64) {
        for _ in 0..count {
            self.sample();
        }
    }

    /// One sample of the current movement, executed, observed and learned from.
    fn sample(&mut self) {
        // x has at most three coordinates.
        let mut reached = [0.0; 3];
        let x = &mut reached[..self.params.observation.dims()];
        self.command();
        observe(&self.params.robot, self.params.observation, &self.q, x);
        self.learn_observed(x);
    }
}

impl<R: CommandSpace> OnlineLearner<R> {
    /// A learner at home, its model g(x) = q_home, where `home_x` is what the robot observes
    /// at its home posture.
    pub(crate) fn at_home(params: OnlineParams<R>, home_x: &[f64], seed: u64, trial: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(trial);
        let n = params.observation.dims();
        let m = params.robot.joints();
        let home_x = home_x.to_vec();
        let model = params.model.at_home(&home_x, &params.home);
        let walk = ExplorationWalk::new(
            (m, n),
            params.exploration_sigma,
            params.sigma_delta,
            &mut rng,
        );
        let mut learner = Self {
            movement: Movement::Home {
                from: params.home.clone(),
                done: 0,
            },
            last_target: home_x.clone(),
            last_x: home_x,
            last_q: params.home.clone(),
            last_command: params.home.clone(),
            model,
            rng,
            walk,
            samples: 0,
            scratch: StepScratch::default(),
            q: vec![0.0; m],
            q_seen: vec![0.0; m],
            target: vec![0.0; n],
            x: vec![0.0; n],
            goal_chooser: GoalChooser::new(GoalSelection::Random, &[], &[]),
            params,
        };
        learner.movement = learner.next_goal();
        learner
    }

    /// [`OnlineLearner::with_goal_selection`], `home_x` observed at the home posture.
    pub(crate) fn with_goal_selection_at(mut self, rule: GoalSelection, home_x: &[f64]) -> Self {
        let params = &self.params;
        self.goal_chooser = GoalChooser::new(rule, &params.goals, home_x);
        if let Movement::ToGoal { to, .. } = &self.movement {
            let k = params.goals.chunks(to.len().max(1)).position(|g| g == to);
            self.goal_chooser.going_to(k.unwrap_or(0));
        }
        self
    }

    /// The samples learned from so far.
    pub fn samples(&self) -> u64 {
        self.samples
    }

    /// The model learned so far.
    pub fn model(&self) -> &LearnedModel {
        &self.model
    }

    /// A goal movement from the current target to a goal of X* other than it.
    fn next_goal(&mut self) -> Movement {
        let n = self.params.observation.dims();
        let goals = self.params.goals.len() / n;
        let to = loop {
            let k = self.goal_chooser.choose(goals, &mut self.rng);
            let goal = &self.params.goals[k * n..(k + 1) * n];
            if goals == 1 || goal != self.last_target.as_slice() {
                break goal.to_vec();
            }
        };
        Movement::ToGoal {
            from: self.last_target.clone(),
            to,
            done: 0,
        }
    }

    /// The next sample's command, joint limits applied: the current movement's next step.
    pub(crate) fn command(&mut self) -> &[f64] {
        let steps = self.params.movement_steps;
        let (q, target) = (&mut self.q, &mut self.target);
        match &mut self.movement {
            Movement::ToGoal { from, to, done } => {
                *done += 1;
                let share = *done as f64 / steps as f64;
                for ((t, a), b) in target.iter_mut().zip(from.iter()).zip(to.iter()) {
                    *t = a + share * (b - a);
                }
                online_model::estimate(&self.model, target, q, &mut self.scratch);
                self.walk.disturb(target, q);
            }
            Movement::Home { from, done } => {
                *done += 1;
                let share = *done as f64 / steps as f64;
                for ((qi, a), b) in q.iter_mut().zip(from.iter()).zip(&self.params.home) {
                    *qi = a + share * (b - a);
                }
            }
        }
        self.params.robot.clamp(q);
        &self.q
    }

    /// Learns the sample of the latest [`OnlineLearner::command`], which reached `x` (n
    /// observed coordinates); then the next movement if this one is over.
    pub(crate) fn learn_observed(&mut self, x_reached: &[f64]) {
        let steps = self.params.movement_steps;
        let (going_home, finished) = match &self.movement {
            Movement::ToGoal { done, .. } => (false, *done == steps),
            Movement::Home { done, .. } => (true, *done == steps),
        };
        let (mut x, mut q_seen) = (
            std::mem::take(&mut self.x),
            std::mem::take(&mut self.q_seen),
        );
        x.copy_from_slice(x_reached);
        q_seen.copy_from_slice(&self.q);
        self.params
            .noise
            .corrupt(&mut self.rng, &mut x, &mut q_seen);
        let weight = self.weight(&x, &q_seen, &self.target, going_home);
        online_model::learn(
            &mut self.model,
            &x,
            &q_seen,
            self.params.learning_rate * weight,
            &mut self.scratch,
        );
        if going_home {
            self.last_target.copy_from_slice(&x);
        } else {
            self.walk.step(&mut self.rng);
            self.last_target.copy_from_slice(&self.target);
        }
        self.last_x.copy_from_slice(&x);
        self.last_q.copy_from_slice(&q_seen);
        self.last_command.copy_from_slice(&self.q);
        (self.x, self.q_seen) = (x, q_seen);
        self.samples += 1;
        if finished {
            if let Movement::ToGoal { to, .. } = &self.movement {
                self.goal_chooser.arrived(&self.last_x, to);
            }
            let home = !going_home && self.rng.random::<f64>() < self.params.home_probability;
            self.movement = match home {
                true => Movement::Home {
                    from: self.last_command.clone(),
                    done: 0,
                },
                false => self.next_goal(),
            };
        }
    }

    /// w_dir·w_eff against the previous sample (w_eff alone on the way home).
    fn weight(&self, x: &[f64], q: &[f64], target: &[f64], going_home: bool) -> f64 {
        let moved_m = distance(x, &self.last_x);
        let joints_moved = distance(q, &self.last_q);
        let efficiency = if joints_moved > 0.0 {
            (moved_m / joints_moved).min(1.0)
        } else {
            0.0
        };
        if going_home {
            return efficiency;
        }
        let intended_m = distance(target, &self.last_target);
        let direction = if moved_m > 0.0 && intended_m > 0.0 {
            let dot: f64 = (0..x.len())
                .map(|k| (x[k] - self.last_x[k]) * (target[k] - self.last_target[k]))
                .sum();
            0.5 * (1.0 + dot / (moved_m * intended_m))
        } else {
            0.0
        };
        direction * efficiency
    }
}

/// x = f(q_home), what the robot observes at home.
fn home_effector(params: &OnlineParams) -> Vec<f64> {
    let mut home_x = vec![0.0; params.observation.dims()];
    params
        .robot
        .observe(params.observation, &params.home, &mut home_x);
    home_x
}

/// x = f(q); a planar arm's position through its joints in SIMD lanes (within rounding of
/// `Robot::observe`), which a single posture's many sines make worth it.
fn observe(robot: &Robot, observation: Observation, q: &[f64], x: &mut [f64]) {
    match robot {
        Robot::Planar(arm) if observation != Observation::PLANAR_HEIGHT => {
            let [ex, ey] = arm.effector_joint_lanes(q);
            observation.pick([ex, ey, 0.0], x);
        }
        _ => robot.observe(observation, q, x),
    }
}
