#![warn(missing_docs)]

//! The goal-babbling engine: pure Rust, no GPU, no UI. Equation numbers refer to Rolf, Steil,
//! Gienger, "Goal Babbling Permits Direct Learning of Inverse Kinematics", IEEE TAMD 2010.

pub mod avx512;
pub(crate) mod lanes;
pub mod learn;
pub(crate) mod random;
pub(crate) mod robot;
pub mod text_file;

// Learning (`learn/`): the learner, what it is made of, and what it reports.
pub use learn::engine_kind::EngineKind;
pub use learn::epoch_setup::EpochSetup;
pub use learn::exploration_range::{RangeUnit, joint_ranges};
pub use learn::joint_use::{JointUse, irrelevant_range, joint_uses, relevant_used};
pub use learn::learner::{Learner, LearnerParams, LearnerState, StepOutcome};
pub use learn::metrics::{PerformanceError, commanded, distance, reached};
pub use learn::model::conditioning::InputConditioning;
pub use learn::model::features::PolynomialFeatures;
pub use learn::model::inverse::InverseModel;
pub use learn::model::inverse_estimate::InverseEstimate;
pub use learn::model::learned_model::LearnedModel;
pub use learn::model::solver::{GradientScale, SolverKind};
pub use learn::noise::SensoryNoise;
pub use learn::samples::{EpochSamples, SampleKind};
pub use learn::snapshot::Snapshot;
pub use learn::stages::{STAGE_RULE, Stage, StageBounds};
pub use learn::strategy::Strategy;
pub use learn::targets::{GridAxis, TargetSet, lattice_edges};
pub use learn::variation::VariationAmplitude;
pub use learn::weights::{WeightFactor, Weighting, sample_weight};

// The robot models (`robot/`): what the learner drives and observes.
pub use robot::arm::{Arm, JointLimits};
pub use robot::command_space::CommandSpace;
pub use robot::joint_space::JointSpace;
pub use robot::kinematics::{Robot, TreeRobot};
pub use robot::posing::pose_towards;
pub use robot::suggested_task::{
    LATTICE_POINTS, REACHED_M, SuggestedTask, manipulability, reachable_share, suggest,
};
pub use robot::task::{Observation, Task};
pub use robot::tree::joints::{ActiveJoint, JointKind};
pub use robot::tree::kinematic_tree::KinematicTree;
pub use robot::urdf::{self, RobotSpec, UrdfError};
