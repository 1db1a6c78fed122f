//! What a config builds for the engine: the robot, the planar arm, X* and the learner's
//! parameters.

use super::config::Config;
use crate::engine::{
    Arm, JointLimits, LearnerParams, Observation, Robot, SensoryNoise, TargetSet, Task,
    reachable_share,
};

impl Config {
    /// The robot the learner drives.
    pub fn robot(&self) -> Robot {
        match &self.loaded_robot {
            Some(tree) => Robot::Tree(tree.clone()),
            None => Robot::Planar(self.arm()),
        }
    }

    /// The planar arm of the keys `joints`, `segments_m` and `joint_limits_rad`.
    pub fn arm(&self) -> Arm {
        let arm = match &self.segments_m {
            Some(segments) => Arm::with_segments(segments.clone()),
            None => Arm::uniform(self.joints, 1.0),
        };
        arm.with_limits(
            self.joint_limits_rad
                .map(|[min_rad, max_rad]| JointLimits { min_rad, max_rad }),
        )
    }

    /// X*: the height range or the lattice on the observed coordinates.
    pub fn targets(&self) -> TargetSet {
        let observation = self.observation().unwrap_or(Observation::PLANAR_HEIGHT);
        match self.task {
            Task::Height => TargetSet::Height {
                range: self.target_axis(observation.axes()[0]).grid(),
                path_steps: self.path_steps,
            },
            Task::Position => TargetSet::Lattice {
                axes: observation
                    .axes()
                    .iter()
                    .map(|&a| self.target_axis(a).grid())
                    .collect(),
                waypoints: self.waypoints,
                steps: self.steps,
            },
        }
    }

    /// The engine's view of this config.
    pub fn learner_params(&self) -> LearnerParams {
        let robot = self.robot();
        let home_rad = self
            .home_rad
            .clone()
            .unwrap_or_else(|| vec![0.0; robot.joints()]);
        let home = match &self.loaded_robot {
            Some(tree) => tree.space.to_learner(&home_rad),
            None => home_rad,
        };
        LearnerParams {
            task: self.task,
            observation: self.observation().unwrap_or(Observation::PLANAR_HEIGHT),
            strategy: self.strategy,
            solver: self.solver,
            degree: self.degree,
            conditioning: self.input_conditioning.unwrap_or_default(),
            targets: self.targets(),
            home,
            range: self.range().0,
            range_unit: self.range().1,
            variation_amplitude: self.variation_amplitude,
            variations: self.variations,
            learning_rate: self.learning_rate,
            gradient_scale: self.gradient_scale,
            weighting: self.weighting,
            noise: SensoryNoise {
                effector_m: self.noise_effector_m,
                joint_rad: self.noise_joint_rad,
            },
            engine: self.engine,
            robot,
        }
    }

    /// For a tree robot, the share of X*'s targets it reaches from home (see
    /// `engine::reachable_share`); None for the planar arm, whose X* the paper chose.
    pub fn reachable_share(&self) -> Option<f64> {
        self.loaded_robot.as_ref()?;
        let params = self.learner_params();
        let targets = params.targets.evaluation_points();
        Some(reachable_share(
            &params.robot,
            params.observation,
            &params.home,
            &targets,
        ))
    }
}
