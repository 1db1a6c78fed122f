//! The goal-babbling engine: pure Rust, no GPU, no UI. Equation numbers refer to Rolf, Steil,
//! Gienger, "Goal Babbling Permits Direct Learning of Inverse Kinematics", IEEE TAMD 2010.

pub mod arm;
#[cfg(target_arch = "x86_64")]
mod arm_x8;
pub mod avx512;
pub mod chacha_words;
pub mod conditioning;
pub mod cross_sums_x8;
pub mod epoch;
pub mod features;
pub mod goal_lanes;
pub mod home;
pub mod inverse;
pub mod joint_use;
pub mod kinematics;
pub mod lane_sums;
pub mod learn;
pub mod learner;
pub mod metrics;
pub mod noise;
pub mod posing;
pub mod read_ahead;
pub mod sin_cos;
pub mod sin_cos_x8;
pub mod snapshot;
pub mod solver;
pub mod stages;
pub mod standard_normals;
pub mod strategy;
pub mod tail_rows;
pub mod targets;
pub mod text_file;
pub mod tree;
pub mod urdf;
pub mod variation;
pub mod variation_lanes;
pub mod weights;

pub use arm::{Arm, JointLimits, Task};
pub use conditioning::InputConditioning;
pub use epoch::{EpochSamples, SampleKind};
pub use features::PolynomialFeatures;
pub use inverse::InverseModel;
pub use joint_use::{JointUse, joint_uses};
pub use kinematics::{JointSpace, Observation, Robot, TreeRobot};
pub use learn::engine_kind::EngineKind;
pub use learner::{Learner, LearnerParams, StepOutcome};
pub use metrics::PerformanceError;
pub use noise::SensoryNoise;
pub use snapshot::Snapshot;
pub use solver::{GradientScale, SolverKind};
pub use strategy::Strategy;
pub use targets::{GridAxis, TargetSet};
pub use tree::{ActiveJoint, JointKind, KinematicTree};
pub use urdf::{RobotSpec, UrdfError};
pub use variation::VariationAmplitude;
